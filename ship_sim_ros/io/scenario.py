"""Scenario files (YAML): a ship, a sea, a speed and heading, and the run settings (the simulation they define is
:func:`ship_sim_ros.simulation.build_simulation`).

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
      rate_hz: 10.0                    # autopilot: commands per second, the rudder held in between
    duration_s: 300
    time_step_s: 0.05

Keys and their plausible ranges (a value outside is a :class:`~ship_sim_ros.io.config.ConfigError` naming the
file and the key). The ranges admit tank models (a 3 m Wigley hull, waves of 0.5 s) and full-scale ships in
any sea that exists; they reject unit slips and values no test or ship could have:

=============================  ==================================================================================
key                            range, and why
=============================  ==================================================================================
``ship``                       an existing ship file (:mod:`ship_sim_ros.io.ship_file`)
``model``                      3dof, 5dof or 6dof; 5dof and 6dof need the ship's ``manoeuvring`` block
``speed.froude``, ``.speed_mps``, ``.speed_kn``
                               exactly one; 0 <= Fn = U/sqrt(g L) <= 1 (:data:`MAX_FROUDE`): the strip theory and
                               the MMG model are for displacement speeds; beyond Fn 1 a hull planes
``heading_deg``                -360..360 (:data:`MAX_ANGLE_DEG`), likewise every other heading and direction
``water_depth_m``              > the ship's draught (it must float), up to .inf (deep water, the default)
``sea.type``                   calm, regular or irregular
``sea.amplitude_m``            >= 0, with a wave height 2A no steeper than Miche's breaking limit
                               2A/λ <= 0.142 tanh(k h) (Miche 1944; 1/7 in deep water), λ = 2π/k of the
                               linear dispersion relation at the water depth h
``sea.frequency_rad_s``        a wave period 2π/ω from 0.25 s (tank waves) to 40 s (the longest ocean swell)
                               (:data:`WAVE_PERIOD_RANGE_S`)
``sea.relative_heading_deg``   -360..360; μ of docs/conventions.md
``sea.spectrum``               jonswap, pierson_moskowitz, bretschneider or ittc
``sea.significant_height_m``   > 0, with a peak steepness S_p = 2π H_s/(g T_p²) of at most 1/15 for T_p <= 8 s
                               and 1/25 for T_p >= 15 s, linear in between (DNV-RP-C205, 2010, §3.5.5: the
                               steepest seas observed)
``sea.peak_period_s``          0.25..40 s, as the regular wave period
``sea.gamma``                  1..10 (JONSWAP peak enhancement; 1 is Pierson-Moskowitz, measured seas 1-7)
``sea.spreading_s``            0 < s <= 100 (cos-2s spreading; s = 75 is already a narrow swell)
``sea.components``             1..5000 wave components
``sea.seed``                   an integer >= 0
``initial.roll_deg``           -60..60; ``initial.pitch_deg`` -30..30 (a start, not a capsize)
``initial.heave_m``            within ± the draught: a larger jump lifts the hull out or puts it under
``forces.*``                   true or false
``control.mode``               autopilot, fixed_rudder or external
``control.heading_setpoint_deg``  -360..360
``control.c1``                 0..10 (:data:`MAX_GAIN`): rudder angle per heading error [rad/rad]; at 10 a
                               3.5° error already puts a 35° rudder hard over, any more is a bang-bang switch
``control.c2_s``               0..100 s: the derivative gain is of the order of c1 times the ship's time
                               constant L/U, 1 s for the thesis's model to about a minute for a slow large ship
``control.ci_per_s``           0..1 per s: the integral gain corrects a slow bias, over tens of seconds
``control.rudder_deg``         within ± the ship's ``max_angle_deg`` (±90 without a manoeuvring block): the
                               steering gear could not hold more
``control.rate_hz``            0.1..100 Hz (:data:`CONTROL_RATE_RANGE_HZ`), a period 1/rate of a whole number of
                               time steps (the rudder command is held between control instants); default: the
                               whole number of steps nearest to :data:`DEFAULT_CONTROL_PERIOD_S` (10 Hz). A
                               sampled controller needs ω_c h ≈ 0.15..0.5 for its crossover frequency ω_c (Åström
                               & Wittenmark, *Computer-Controlled Systems*, 3rd ed. 1997, §7.2): a heading loop
                               crosses over below 0.5 rad/s (the ship's time constant L/U is seconds to a minute),
                               so 10 Hz is ample, and 0.1 Hz would be too slow for any ship
``duration_s``                 0 < t <= 1e6 s (:data:`MAX_DURATION_S`, 11.6 days of ship time)
``time_step_s``                1e-4..1 s (:data:`TIME_STEP_RANGE_S`), no longer than ``duration_s``, and at least
                               :data:`STEPS_PER_WAVE_PERIOD` steps per wave period (the peak period in an
                               irregular sea): a coarser step aliases the wave excitation
=============================  ==================================================================================
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

from ..physics.common.constants import GRAVITY
from ..physics.control.autopilot import control_steps
from ..physics.dynamics.assembly import MODELS, ModelOptions
from ..physics.sea.spectra import SPECTRA
from ..physics.sea.waves import wavenumber
from ..physics.vessel.ship import Ship
from .config import ConfigError, ConfigNode, load_yaml, resolve_config_path
from .ship_file import load_ship

__all__ = ["SeaSpec", "ControlSpec", "Scenario", "CONTROL_MODES", "load_scenario"]

KNOT = 1852.0 / 3600.0
CONTROL_MODES = ("autopilot", "fixed_rudder", "external")

MAX_FROUDE = 1.0
"""The highest Froude number U/sqrt(g L) a scenario may ask for: displacement speeds only."""
MAX_ANGLE_DEG = 360.0
"""Headings and directions lie within ±360°; more is a typo or a unit slip (such as arc minutes)."""
WAVE_PERIOD_RANGE_S = (0.25, 40.0)
"""Wave periods from tank waves (a quarter second) to the longest ocean swell (40 s)."""
MICHE_STEEPNESS = 0.142
"""Miche's (1944) limiting steepness H/λ of a deep-water wave (the 1/7 of Stokes); times tanh(k h) at depth h."""
MAX_GAIN = 10.0
"""The largest autopilot proportional gain c1 [rad/rad]."""
MAX_DERIVATIVE_GAIN_S = 100.0
"""The largest autopilot derivative gain c2 [s]."""
MAX_INTEGRAL_GAIN_PER_S = 1.0
"""The largest autopilot integral gain ci [1/s]."""
CONTROL_RATE_RANGE_HZ = (0.1, 100.0)
"""The slowest and the fastest autopilot rate [Hz]."""
DEFAULT_CONTROL_PERIOD_S = 0.1
"""The autopilot's period without ``control.rate_hz`` [s]: 10 Hz, the autopilot node's default rate."""
MAX_DURATION_S = 1.0e6
"""The longest run [s], 11.6 days of ship time."""
TIME_STEP_RANGE_S = (1.0e-4, 1.0)
"""The shortest and the longest time step [s]."""
STEPS_PER_WAVE_PERIOD = 20
"""The fewest time steps per wave period (regular) or peak period (irregular)."""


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

    @property
    def period(self) -> float | None:
        """The wave period 2π/ω (regular) or the peak period (irregular) [s]; None in calm water."""
        if self.kind == "regular":
            return 2.0 * math.pi / self.frequency
        return self.peak_period if self.kind == "irregular" else None

    @property
    def representative_frequency(self) -> float | None:
        """The frequency that stands for the sea: ω (regular) or the spectral peak 2π/T_p (irregular) [rad/s]; None
        in calm water."""
        period = self.period
        return None if period is None else (self.frequency if self.kind == "regular" else 2.0 * math.pi / period)

    def direction(self, ship_heading: float) -> float:
        """The (mean) wave direction β = ψ + μ for a ship heading ψ = ``ship_heading``, world ENU (the direction the
        waves travel towards, docs/conventions.md) [rad]."""
        return ship_heading + self.relative_heading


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
    rate: float | None = None
    """The autopilot's rate [Hz]; None: :data:`DEFAULT_CONTROL_PERIOD_S` rounded to a whole number of steps."""

    def steps_per_command(self, time_step: float) -> int | None:
        """The steps of ``time_step`` [s] in one control period; None when ``rate`` does not give a whole number."""
        if self.rate is None:
            return max(1, round(DEFAULT_CONTROL_PERIOD_S / time_step))
        return control_steps(1.0 / self.rate, time_step)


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


def _angle(node: ConfigNode, key: str, default: float | None = None) -> float:
    """An angle in degrees within ±:data:`MAX_ANGLE_DEG`, in radians."""
    degrees = node.number(key, minimum=-MAX_ANGLE_DEG, maximum=MAX_ANGLE_DEG) if default is None else \
        node.number(key, default, minimum=-MAX_ANGLE_DEG, maximum=MAX_ANGLE_DEG)
    return math.radians(degrees)


def _period(node: ConfigNode, key: str, period: float, value: float) -> None:
    low, high = WAVE_PERIOD_RANGE_S
    node.check(low <= period <= high, key, f"a wave period from {low:g} to {high:g} s (found {period:.4g} s)", value)


def _steepest_significant_height(peak_period: float) -> float:
    """The largest H_s of a sea of peak period T_p: S_p = 2π H_s/(g T_p²) <= 1/15 .. 1/25 (DNV-RP-C205 §3.5.5)."""
    limit = 1.0 / 15.0 + (1.0 / 25.0 - 1.0 / 15.0) * min(max((peak_period - 8.0) / 7.0, 0.0), 1.0)
    return limit * GRAVITY * peak_period**2 / (2.0 * math.pi)


def _read_sea(node: ConfigNode, depth: float) -> SeaSpec:
    """The ``sea`` block; wave steepness is checked against the breaking limits at water depth ``depth``."""
    kind = node.string("type", choices=("calm", "regular", "irregular"))
    if kind == "calm":
        spec = SeaSpec("calm")
    elif kind == "regular":
        amplitude = node.number("amplitude_m", minimum=0.0)
        frequency = node.number("frequency_rad_s", positive=True)
        _period(node, "frequency_rad_s", 2.0 * math.pi / frequency, frequency)
        k = float(wavenumber(frequency, depth))
        steepest = MICHE_STEEPNESS * math.tanh(k * depth) * 2.0 * math.pi / k
        node.check(2.0 * amplitude <= steepest, "amplitude_m",
                   f"a wave height 2A below Miche's breaking limit, A <= {0.5 * steepest:.4g} m at "
                   f"{frequency:g} rad/s", amplitude)
        spec = SeaSpec("regular", amplitude=amplitude, frequency=frequency,
                       relative_heading=_angle(node, "relative_heading_deg"))
    else:
        spreading = node.number("spreading_s", None, positive=True, maximum=100.0) if node.has("spreading_s") \
            else None
        relative_heading = _angle(node, "relative_heading_deg")
        spectrum = node.string("spectrum", choices=sorted(SPECTRA))
        significant_height = node.number("significant_height_m", positive=True)
        peak_period = node.number("peak_period_s", positive=True)
        _period(node, "peak_period_s", peak_period, peak_period)
        steepest = _steepest_significant_height(peak_period)
        node.check(significant_height <= steepest, "significant_height_m",
                   f"a sea no steeper than DNV-RP-C205's limit, H_s <= {steepest:.4g} m at T_p {peak_period:g} s",
                   significant_height)
        spec = SeaSpec(
            "irregular",
            relative_heading=relative_heading,
            spectrum=spectrum,
            significant_height=significant_height,
            peak_period=peak_period,
            gamma=node.number("gamma", 3.3, minimum=1.0, maximum=10.0),
            spreading_s=spreading,
            components=node.integer("components", 100, minimum=1, maximum=5000),
            seed=node.integer("seed", 0, minimum=0),
        )
    node.finish()
    return spec


def load_scenario(path: str | Path) -> Scenario:
    """Load and validate a scenario file (errors name the file and the key; ranges in the module docstring)."""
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
    speed = {"froude": ship.speed_from_froude(value), "speed_mps": value, "speed_kn": value * KNOT}[speed_key]
    froude = speed / math.sqrt(GRAVITY * ship.length)
    speed_node.check(froude <= MAX_FROUDE, speed_key, f"a displacement speed, Froude number <= {MAX_FROUDE:g} "
                     f"(found Fn {froude:.3g} for L = {ship.length:g} m)", value)
    speed_node.finish()
    heading = _angle(root, "heading_deg", 0.0)
    if root.has("water_depth_m"):
        depth = root.number("water_depth_m", None, positive=True, infinite=True)
        root.check(depth > ship.draught, "water_depth_m", f"a depth greater than the draught ({ship.draught:g} m)",
                   depth)
    else:
        depth = math.inf
    sea = _read_sea(root.mapping("sea"), depth)
    initial_node = root.mapping("initial", {})
    initial = {
        "roll": math.radians(initial_node.number("roll_deg", 0.0, minimum=-60.0, maximum=60.0)),
        "pitch": math.radians(initial_node.number("pitch_deg", 0.0, minimum=-30.0, maximum=30.0)),
        "heave": initial_node.number("heave_m", 0.0, minimum=-ship.draught, maximum=ship.draught),
    }
    initial_node.finish()
    forces = root.mapping("forces", {})
    options = ModelOptions(radiation=forces.boolean("radiation", True), diffraction=forces.boolean("diffraction", True),
                           roll_damping=forces.boolean("roll_damping", True))
    forces.finish()
    max_rudder = math.degrees(ship.manoeuvring.max_rudder_angle) if ship.manoeuvring is not None else 90.0
    control = _read_control(root.mapping("control", {}), max_rudder)
    if root.has("control") and not MODELS[model].manoeuvring:
        raise root.error("control", f"no control block: the {model} model has no rudder (use 5dof or 6dof)",
                         "a control block")
    if MODELS[model].manoeuvring and ship.manoeuvring is None:
        raise root.error("model", f"3dof, since ship '{ship.name}' has no manoeuvring block", model)
    duration = root.number("duration_s", positive=True, maximum=MAX_DURATION_S)
    time_step = root.number("time_step_s", 0.05, minimum=TIME_STEP_RANGE_S[0], maximum=TIME_STEP_RANGE_S[1])
    root.finish()
    if time_step > duration:
        raise ConfigError(path, "time_step_s", f"a step no longer than duration_s ({duration})", time_step)
    if sea.period is not None:
        root.check(time_step <= sea.period / STEPS_PER_WAVE_PERIOD, "time_step_s",
                   f"at least {STEPS_PER_WAVE_PERIOD} steps per wave period ({sea.period:.4g} s), a step <= "
                   f"{sea.period / STEPS_PER_WAVE_PERIOD:.4g} s", time_step)
    if control.steps_per_command(time_step) is None:
        nearest = 1.0 / (max(1, round(1.0 / (control.rate * time_step))) * time_step)
        raise ConfigError(path, "control.rate_hz", f"a rate whose period is a whole number of time steps of "
                          f"{time_step:g} s (such as {nearest:.6g} Hz)", control.rate)
    return Scenario(path, ship, model, speed, heading, sea, duration, time_step, depth, initial, options, control)


def _read_control(node: ConfigNode, max_rudder_deg: float) -> ControlSpec:
    """The ``control`` block; a fixed rudder within ±``max_rudder_deg`` (the ship's steering-gear limit)."""
    mode = node.string("mode", "autopilot", choices=CONTROL_MODES)
    setpoint = _angle(node, "heading_setpoint_deg") if node.has("heading_setpoint_deg") else None
    spec = ControlSpec(mode=mode, heading_setpoint=setpoint, c1=node.number("c1", 0.88, minimum=0.0, maximum=MAX_GAIN),
                       c2=node.number("c2_s", 0.85, minimum=0.0, maximum=MAX_DERIVATIVE_GAIN_S),
                       ci=node.number("ci_per_s", 0.0, minimum=0.0, maximum=MAX_INTEGRAL_GAIN_PER_S),
                       rudder=math.radians(node.number("rudder_deg", 0.0, minimum=-max_rudder_deg,
                                                       maximum=max_rudder_deg)),
                       rate=node.number("rate_hz", None, minimum=CONTROL_RATE_RANGE_HZ[0],
                                        maximum=CONTROL_RATE_RANGE_HZ[1]) if node.has("rate_hz") else None)
    node.finish()
    return spec
