"""The simulation a scenario defines: its wave field, its model, its initial state and its controllers.

:mod:`ship_sim_ros.io.scenario` reads and validates the file into a :class:`~ship_sim_ros.io.scenario.Scenario`;
this module builds what the physics needs from it, for ``ship-sim run``, the simulator node and the analyses::

    from ship_sim_ros import build_simulation, load_scenario

    run = build_simulation(load_scenario("scenarios/default.yaml"))
    result = run.simulation.run(60.0)
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from .io.cache import default_cache_directory
from .io.scenario import Scenario, SeaSpec
from .physics.common.kinematics import initial_state
from .physics.control.autopilot import AutopilotController, HeadingAutopilot
from .physics.dynamics.assembly import WaveInducedModel, build_model
from .physics.dynamics.rigid_body import Simulation
from .physics.sea.spectra import irregular_sea
from .physics.sea.waves import WaveField
from .physics.vessel.hydrostatics import Equilibrium

__all__ = ["ScenarioSimulation", "build_simulation", "wave_field"]


def wave_field(sea: SeaSpec, ship_heading: float, depth: float = math.inf) -> WaveField:
    """The incident wave field of ``sea`` for a ship heading ``ship_heading`` (β = ψ + μ, :meth:`SeaSpec.direction`)."""
    direction = sea.direction(ship_heading)
    if sea.kind == "calm":
        return WaveField.calm()
    if sea.kind == "regular":
        return WaveField.regular(sea.amplitude, sea.frequency, direction, depth=depth)
    return irregular_sea(sea.spectrum, sea.significant_height, sea.peak_period, direction, gamma=sea.gamma,
                         spreading_s=sea.spreading_s, n_components=sea.components, seed=sea.seed, depth=depth)


@dataclass
class ScenarioSimulation:
    """A scenario's simulation, with the wave field it runs in and the calm-water equilibrium it starts from.

    ``model.rudder`` (5dof, 6dof) is the rudder whose ``command`` steers the ship: in the autopilot mode the
    ``autopilot`` sets it at each control instant (``control.rate_hz``) and it holds in between; in the external
    mode the caller (the simulator node) sets it.
    """

    scenario: Scenario
    simulation: Simulation
    waves: WaveField
    equilibrium: Equilibrium
    model: WaveInducedModel
    autopilot: HeadingAutopilot | None = None


def build_simulation(scenario: Scenario) -> ScenarioSimulation:
    """The simulation of a scenario, started from the calm-water equilibrium plus the initial disturbance."""
    ship = scenario.ship
    waves = wave_field(scenario.sea, scenario.heading, scenario.water_depth)
    model = build_model(ship, waves, scenario.speed, scenario.time_step, scenario.model, scenario.options,
                        cache_dir=default_cache_directory())
    eq = model.equilibrium
    state = initial_state(eq, speed=scenario.speed, heading=scenario.heading,
                          heave=scenario.initial.get("heave", 0.0), roll=scenario.initial.get("roll", 0.0),
                          pitch=scenario.initial.get("pitch", 0.0))
    controllers = []
    autopilot = None
    control = scenario.control
    if model.rudder is not None:
        if control.mode == "autopilot":
            setpoint = scenario.heading if control.heading_setpoint is None else control.heading_setpoint
            autopilot = HeadingAutopilot(control.c1, control.c2, control.ci, setpoint,
                                         max_rudder=model.rudder.actuator.max_angle)
            steps = control.steps_per_command(scenario.time_step)
            if steps is None:
                raise ValueError(f"control rate {control.rate:g} Hz: expected a period of a whole number of time "
                                 f"steps of {scenario.time_step:g} s")
            controllers.append(AutopilotController(autopilot, model.rudder, steps))
        elif control.mode == "fixed_rudder":
            model.rudder.command = control.rudder
    simulation = Simulation(model.dynamics, state, dt=scenario.time_step, controllers=controllers)
    return ScenarioSimulation(scenario, simulation, waves, eq, model, autopilot)
