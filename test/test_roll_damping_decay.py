"""Roll decay tools: the damping that Froude's method extracts from a simulated decay is the model's damping."""

import dataclasses
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from ship_sim_ros.analysis.decay import decay_analysis, simulate_decay, single_dof_restoring_energy
from ship_sim_ros.physics.dynamics.assembly import ModelOptions
from ship_sim_ros.physics.vessel.ship import RollDampingSpecification

ROOT = Path(__file__).resolve().parent.parent


def test_round_trip_of_linear_and_quadratic_roll_damping(roro):
    """A roll-only decay (heave and pitch held, radiation off) with given B1, B2: Froude's energy method, with
    the restoring energy of the same pressure integration, recovers both within 5 %."""
    inertia = roro.mass.mass * roro.mass.radii_of_gyration[0] ** 2
    omega = 2 * math.pi / 13.045  # undamped roll period of the restoring model (test_dynamics_calm_water)
    b1 = 2 * 0.02 * inertia * omega
    b2 = 0.5 * inertia
    ship = dataclasses.replace(roro, roll_damping=RollDampingSpecification("coefficients", b1=b1, b2=b2))
    times, roll, stiffness = simulate_decay(ship, "roll", math.radians(15.0), 0.0, 400.0, dt=0.05,
                                            model_options=ModelOptions(radiation=False, diffraction=False),
                                            single_dof=True)
    energy = single_dof_restoring_energy(roro, "roll", math.radians(18.0))
    result = decay_analysis(times, roll, stiffness, energy=energy)
    print(f"B1 {result.linear_damping:.4e} vs {b1:.4e}, B2 {result.quadratic_damping:.4e} vs {b2:.4e},"
          f" period {result.natural_period_s:.3f} s, {result.half_cycles} half cycles")
    w = 2 * math.pi / result.natural_period_s
    for amplitude in np.radians([3.0, 8.0, 15.0]):
        model = b1 + 8 / (3 * math.pi) * omega * amplitude * b2
        extracted = result.linear_damping + 8 / (3 * math.pi) * w * amplitude * result.quadratic_damping
        assert extracted == pytest.approx(model, rel=0.05)
    assert result.linear_damping == pytest.approx(b1, rel=0.05)
    assert result.quadratic_damping == pytest.approx(b2, rel=0.05)


def test_ikeda_quadratic_decay_of_the_roro_returns_the_fitted_coefficients(roro):
    """The ship's Ikeda damping, fitted as B1 + B2 p|p| (mode ikeda_quadratic), comes back from its decay."""
    from ship_sim_ros.physics.dynamics.assembly import roll_damping_force
    from ship_sim_ros.physics.vessel.hydrostatics import HydrostaticModel

    ship = dataclasses.replace(roro, roll_damping=RollDampingSpecification(
        "ikeda_quadratic", amplitude_range=(math.radians(2.0), math.radians(16.0))))
    force = roll_damping_force(ship, HydrostaticModel(ship).equilibrium(), 0.0, ship.mass.mass_matrix()[3, 3])
    times, roll, stiffness = simulate_decay(ship, "roll", math.radians(15.0), 0.0, 400.0, dt=0.05,
                                            model_options=ModelOptions(radiation=False, diffraction=False),
                                            single_dof=True)
    result = decay_analysis(times, roll, stiffness, energy=single_dof_restoring_energy(ship, "roll", math.radians(18)))
    print(f"Ikeda fit B1 {force.b1:.4e} B2 {force.b2:.4e}; from the decay B1 {result.linear_damping:.4e}"
          f" B2 {result.quadratic_damping:.4e}")
    w = 2 * math.pi / result.natural_period_s
    for amplitude in np.radians([4.0, 8.0, 14.0]):
        model = force.b1 + 8 / (3 * math.pi) * w * amplitude * force.b2
        extracted = result.linear_damping + 8 / (3 * math.pi) * w * amplitude * result.quadratic_damping
        assert extracted == pytest.approx(model, rel=0.05)


def test_decay_cli_prints_period_and_damping(tmp_path):
    out = subprocess.run([sys.executable, "-m", "ship_sim_ros.cli", "decay", "config/ships/box_barge.yaml", "--dof",
                          "heave", "--initial", "0.2", "--duration", "40", "--json"], capture_output=True, text=True,
                         cwd=ROOT, timeout=300)
    assert out.returncode == 0, out.stderr
    import json

    data = json.loads(out.stdout)
    assert 4.0 < data["natural_period_s"] < 6.0  # heave with added mass (test_radiation_cummins_consistency)
    assert data["damping_ratio_at_first_amplitude"] > 0.05  # radiation damping, about 0.13 (heave decay test)
    assert len(data["time_s"]) == len(data["heave_m"])
    bad = subprocess.run([sys.executable, "-m", "ship_sim_ros.cli", "decay", "config/ships/box_barge.yaml", "--dof",
                          "roll", "--initial", "0"], capture_output=True, text=True, cwd=ROOT, timeout=120)
    assert bad.returncode == 2 and "--initial" in bad.stderr


def test_roll_damping_cli_reports_components():
    out = subprocess.run([sys.executable, "-m", "ship_sim_ros.cli", "roll-damping", "config/ships/sspa2733_roro.yaml",
                          "--omega", "0.48", "--amplitude-deg", "10", "--froude", "0.21", "--json"],
                         capture_output=True, text=True, cwd=ROOT, timeout=120)
    assert out.returncode == 0, out.stderr
    import json

    data = json.loads(out.stdout)
    parts = data["B44_Nms_per_rad"]
    total = sum(v for k, v in parts.items() if k != "total")
    assert parts["total"] == pytest.approx(total, rel=1e-9)
    assert data["B44_hat"]["total"] == pytest.approx(parts["total"] / parts["friction"] * data["B44_hat"]["friction"])
