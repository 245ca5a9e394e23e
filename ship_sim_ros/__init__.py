"""ship_sim_ros: ship motion in waves while manoeuvring, after Koskinen (KTH 2012), as a ROS 2 node suite.

The small public API (the rest lives in the domain folders, see docs/architecture.md)::

    from ship_sim_ros import load_scenario, build_simulation

    run = build_simulation(load_scenario("scenarios/default.yaml"))
    result = run.simulation.run(60.0)

- :func:`load_ship`, :func:`load_scenario`: read and validate a ship file or a scenario (one-line errors);
- :func:`build_simulation`: the scenario's model, waves, initial state and controllers, ready to step;
- :class:`Simulation`: the fixed-step RK4 integration of a model's force models;
- :class:`WaveField`: regular and irregular Airy waves;
- :data:`MODELS`: the equations of motion a scenario may name (3dof, 5dof, 6dof).

The names are imported on first use, so that ``import ship_sim_ros`` (done by every node) stays cheap.
"""

from __future__ import annotations

import importlib
from typing import Any

__version__ = "0.1.0"

_API = {
    "load_ship": "ship_sim_ros.io.ship_file",
    "load_scenario": "ship_sim_ros.io.scenario",
    "build_simulation": "ship_sim_ros.simulation",
    "Simulation": "ship_sim_ros.physics.dynamics.rigid_body",
    "WaveField": "ship_sim_ros.physics.sea.waves",
    "MODELS": "ship_sim_ros.physics.dynamics.assembly",
}
__all__ = ["__version__", *_API]


def __getattr__(name: str) -> Any:
    module = _API.get(name)
    if module is None:
        raise AttributeError(f"module 'ship_sim_ros' has no attribute {name!r}")
    return getattr(importlib.import_module(module), name)


def __dir__() -> list[str]:
    return sorted(__all__)
