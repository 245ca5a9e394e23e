"""Scenario files (YAML): a ship, a sea, a speed and heading, and the run settings; and the simulation they define.

Layout::

    ship: ships/sspa2733_roro.yaml     # relative to this file, or to config/
    model: 5dof                        # 3dof | 5dof | 6dof (physics.dynamics.assembly.MODELS)
    speed: {froude: 0.21}              # or {speed_mps: 7.64} or {speed_kn: 14.9}
    heading_deg: 0.0                   # initial ship heading, ENU yaw (0 = bow east)
    water_depth_m: .inf                # optional, default deep water
    sea:
      type: regular                    # calm | regular | irregular
      amplitude_m: 2.0
      frequency_rad_s: 0.55
      relative_heading_deg: 180        # 0 following, 180 head (docs/conventions.md)
      # irregular: spectrum (jonswap | pierson_moskowitz | bretschneider | ittc), significant_height_m,
      #            peak_period_s, gamma, spreading_s (short-crested when given), components, seed
    initial: {roll_deg: 0.0, pitch_deg: 0.0, heave_m: 0.0}   # optional disturbance from equilibrium
    forces: {radiation: true, diffraction: true, roll_damping: true}   # optional, all on by default
    control:                           # 5dof and 6dof only; default: the autopilot on the initial heading
      mode: autopilot                  # autopilot | fixed_rudder | external (a ROS controller sets the command)
      heading_setpoint_deg: 0.0        # autopilot: default the initial heading
      c1: 0.88                         # autopilot gains (thesis eq. 12, Appendix B test 2)
      c2_s: 0.85
      ci_per_s: 0.0
      rudder_deg: 10.0                 # fixed_rudder: positive turns to starboard
    duration_s: 300
    time_step_s: 0.05
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..physics.control.autopilot import AutopilotController, HeadingAutopilot
from ..physics.dynamics.assembly import MODELS, ModelOptions, WaveInducedModel, build_model
from ..physics.dynamics.rigid_body import Simulation
from ..physics.sea.spectra import SPECTRA, irregular_sea
from ..physics.sea.waves import WaveField
from ..physics.vessel.hydrostatics import Equilibrium
from ..physics.vessel.ship import Ship
from .config import ConfigError, ConfigNode, load_yaml, resolve_config_path
from .ship_file import load_ship

__all__ = ["SeaSpec", "ControlSpec", "Scenario", "ScenarioSimulation", "CONTROL_MODES", "load_scenario",
           "build_simulation", "wave_field"]

KNOT = 1852.0 / 3600.0
CONTROL_MODES = ("autopilot", "fixed_rudder", "external")


@dataclass(frozen=True)
class SeaSpec:
    """The sea of a scenario; ``relative_heading`` is μ of docs/conventions.md [rad]."""

    kind: str
    amplitude: float = 0.0
    frequency: float = 0.0
    relative_heading: float = 0.0
    spectrum: str = "jonswap"
    significant_height: float = 0.0
    peak_period: float = 0.0
    gamma: float = 3.3
    spreading_s: float | None = None
    components: int = 100
    seed: int = 0


@dataclass(frozen=True)
class ControlSpec:
    """Who steers: the library autopilot, a fixed rudder angle, or an external controller over ROS.

    Angles in radians; ``heading_setpoint`` ``None`` means the scenario's initial heading.
    """

    mode: str = "autopilot"
    heading_setpoint: float | None = None
    c1: float = 0.88
    c2: float = 0.85
    ci: float = 0.0
    rudder: float = 0.0


@dataclass(frozen=True)
class Scenario:
    source: Path
    ship: Ship
    model: str
    speed: float
    heading: float
    sea: SeaSpec
    duration: float
    time_step: float
    water_depth: float = math.inf
    initial: dict[str, float] = field(default_factory=dict)
    options: ModelOptions = field(default_factory=ModelOptions)
    control: ControlSpec = field(default_factory=ControlSpec)


def _read_sea(node: ConfigNode) -> SeaSpec:
    kind = node.string("type", choices=("calm", "regular", "irregular"))
    if kind == "calm":
        spec = SeaSpec("calm")
    elif kind == "regular":
        spec = SeaSpec(
            "regular",
            amplitude=node.number("amplitude_m", minimum=0.0),
            frequency=node.number("frequency_rad_s", positive=True),
            relative_heading=math.radians(node.number("relative_heading_deg")),
        )
    else:
        spreading = node.number("spreading_s", None, positive=True) if node.has("spreading_s") else None
        spec = SeaSpec(
            "irregular",
            relative_heading=math.radians(node.number("relative_heading_deg")),
            spectrum=node.string("spectrum", choices=sorted(SPECTRA)),
            significant_height=node.number("significant_height_m", positive=True),
            peak_period=node.number("peak_period_s", positive=True),
            gamma=node.number("gamma", 3.3, minimum=1.0, maximum=10.0),
            spreading_s=spreading,
            components=node.integer("components", 100, minimum=1, maximum=5000),
            seed=node.integer("seed", 0, minimum=0),
        )
    node.finish()
    return spec


def load_scenario(path: str | Path) -> Scenario:
    """Load and validate a scenario file (errors name the file and the key)."""
    path = resolve_config_path(str(path))
    root = load_yaml(path)
    ship_value = root.string("ship")
    ship_path = resolve_config_path(ship_value, path)
    if not ship_path.is_file():
        raise root.error("ship", "the path of an existing ship file", ship_value)
    ship = load_ship(ship_path)
    model = root.string("model", "3dof", choices=tuple(MODELS))
    speed_node = root.mapping("speed")
    speed_key = speed_node.exactly_one("froude", "speed_mps", "speed_kn")
    value = speed_node.number(speed_key, minimum=0.0)
    speed_node.finish()
    speed = {"froude": ship.speed_from_froude(value), "speed_mps": value, "speed_kn": value * KNOT}[speed_key]
    heading = math.radians(root.number("heading_deg", 0.0))
    depth = root.number("water_depth_m", math.inf, positive=True) if root.has("water_depth_m") else math.inf
    sea = _read_sea(root.mapping("sea"))
    initial_node = root.mapping("initial", {})
    initial = {
        "roll": math.radians(initial_node.number("roll_deg", 0.0, minimum=-60.0, maximum=60.0)),
        "pitch": math.radians(initial_node.number("pitch_deg", 0.0, minimum=-30.0, maximum=30.0)),
        "heave": initial_node.number("heave_m", 0.0),
    }
    initial_node.finish()
    forces = root.mapping("forces", {})
    options = ModelOptions(radiation=forces.boolean("radiation", True), diffraction=forces.boolean("diffraction", True),
                           roll_damping=forces.boolean("roll_damping", True))
    forces.finish()
    control = _read_control(root.mapping("control", {}))
    if root.has("control") and not MODELS[model].manoeuvring:
        raise root.error("control", f"no control block: the {model} model has no rudder (use 5dof or 6dof)",
                         "a control block")
    if MODELS[model].manoeuvring and ship.manoeuvring is None:
        raise root.error("model", f"3dof, since ship '{ship.name}' has no manoeuvring block", model)
    duration = root.number("duration_s", positive=True)
    time_step = root.number("time_step_s", 0.05, positive=True, maximum=1.0)
    root.finish()
    if time_step > duration:
        raise ConfigError(path, "time_step_s", f"a step no longer than duration_s ({duration})", time_step)
    return Scenario(path, ship, model, speed, heading, sea, duration, time_step, depth, initial, options, control)


def _read_control(node: ConfigNode) -> ControlSpec:
    mode = node.string("mode", "autopilot", choices=CONTROL_MODES)
    setpoint = math.radians(node.number("heading_setpoint_deg")) if node.has("heading_setpoint_deg") else None
    spec = ControlSpec(mode=mode, heading_setpoint=setpoint, c1=node.number("c1", 0.88, minimum=0.0),
                       c2=node.number("c2_s", 0.85, minimum=0.0), ci=node.number("ci_per_s", 0.0, minimum=0.0),
                       rudder=math.radians(node.number("rudder_deg", 0.0, minimum=-90.0, maximum=90.0)))
    node.finish()
    return spec


def wave_field(sea: SeaSpec, ship_heading: float, depth: float = math.inf) -> WaveField:
    """The incident wave field of ``sea`` for a ship heading ``ship_heading`` (β = ψ + μ)."""
    direction = ship_heading + sea.relative_heading
    if sea.kind == "calm":
        return WaveField.calm()
    if sea.kind == "regular":
        return WaveField.regular(sea.amplitude, sea.frequency, direction, depth=depth)
    return irregular_sea(sea.spectrum, sea.significant_height, sea.peak_period, direction, gamma=sea.gamma,
                         spreading_s=sea.spreading_s, n_components=sea.components, seed=sea.seed, depth=depth)


@dataclass
class ScenarioSimulation:
    """A scenario's simulation, with the wave field it runs in and the calm-water equilibrium it starts from.

    ``model.rudder`` (5dof, 6dof) is the rudder whose ``command`` steers the ship: the ``autopilot`` sets it
    before every step in the autopilot mode; in the external mode the caller (the simulator node) sets it.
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
    model = build_model(ship, waves, scenario.speed, scenario.time_step, scenario.model, scenario.options)
    eq = model.equilibrium
    state = np.zeros(12)
    state[2] = eq.z + scenario.initial.get("heave", 0.0)
    state[3] = eq.roll + scenario.initial.get("roll", 0.0)
    state[4] = eq.pitch + scenario.initial.get("pitch", 0.0)
    state[5] = scenario.heading
    state[6] = scenario.speed
    controllers = []
    autopilot = None
    control = scenario.control
    if model.rudder is not None:
        if control.mode == "autopilot":
            setpoint = scenario.heading if control.heading_setpoint is None else control.heading_setpoint
            autopilot = HeadingAutopilot(control.c1, control.c2, control.ci, setpoint,
                                         max_rudder=model.rudder.actuator.max_angle)
            controllers.append(AutopilotController(autopilot, model.rudder))
        elif control.mode == "fixed_rudder":
            model.rudder.command = control.rudder
    simulation = Simulation(model.dynamics, state, dt=scenario.time_step, controllers=controllers)
    return ScenarioSimulation(scenario, simulation, waves, eq, model, autopilot)
