"""The package's curated API: each name resolves to its one definition, cheaply, and the documented example runs."""

import subprocess
import sys

import numpy as np
import pytest

import ship_sim_ros


def test_every_public_name_resolves_to_the_module_that_defines_it():
    from ship_sim_ros.io.scenario import load_scenario
    from ship_sim_ros.io.ship_file import load_ship
    from ship_sim_ros.physics.dynamics.assembly import MODELS
    from ship_sim_ros.physics.dynamics.rigid_body import Simulation
    from ship_sim_ros.physics.sea.waves import WaveField
    from ship_sim_ros.simulation import build_simulation

    expected = {"load_ship": load_ship, "load_scenario": load_scenario, "build_simulation": build_simulation,
                "Simulation": Simulation, "WaveField": WaveField, "MODELS": MODELS}
    for name, value in expected.items():
        assert getattr(ship_sim_ros, name) is value
        assert name in dir(ship_sim_ros)
    with pytest.raises(AttributeError, match="no attribute 'nothing_here'"):
        ship_sim_ros.nothing_here  # noqa: B018


def test_importing_the_package_loads_no_numerical_library():
    """Every node imports the package; the physics (scipy, numba) loads only when a name is used."""
    code = "import sys, ship_sim_ros; print(sorted(m for m in ('scipy', 'numba', 'yaml') if m in sys.modules))"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip().splitlines()[-1] == "[]"


def test_the_docstring_example_runs_the_default_scenario():
    run = ship_sim_ros.build_simulation(ship_sim_ros.load_scenario("scenarios/default.yaml"))
    result = run.simulation.run(1.0)
    assert result.times[-1] == pytest.approx(1.0)
    assert np.all(np.isfinite(result.states))
