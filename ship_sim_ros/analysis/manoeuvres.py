"""IMO manoeuvring measures from a trajectory, manoeuvres in calm water and in waves with the unified model, the drift
of a turning circle in waves, and a small calm-water 3-DOF MMG integrator.

Measures follow IMO Resolution MSC.137(76), "Standards for ship manoeuvrability" (2002), with the definitions of
MSC/Circ.1053 (explanatory notes):

* turning circle: **advance** (distance travelled along the original course, from the rudder execute to a heading
  change of 90°), **transfer** (lateral distance at 90°), **tactical diameter** (lateral distance at 180°), the
  **steady turning diameter** (of the circle once the turn is steady) and the times to 90° and 180°;
* zig-zag: the **first and second overshoot angles** (heading beyond the switching heading after the second and
  third rudder executes), the **initial turning time** (first to second execute), the **time to first check**
  (first execute to the first heading peak, i.e. until the counter-rudder has checked the yaw), and the **period**
  (second to fourth execute: one full cycle).

The measures take positions of whichever point the caller passes (IMO: midships; see
:meth:`Manoeuvre3DofResult.positions_of`), and work for turns either way and in either sign convention, since they
use the magnitude of the heading change. Angles are in radians.

**Manoeuvres in waves** (:func:`simulate_manoeuvre` with ``sea``): the unified model runs in a regular or irregular
sea (a :class:`WaveField`, or a scenario's :class:`~ship_sim_ros.io.scenario.SeaSpec` whose relative heading μ is
taken from the approach course), with the diffraction force on; the ship starts at its calm-water equilibrium on the
approach course at the approach speed, and the rudder is put over at ``t_execute``. The run measures the track; it
assumes nothing about the wave loads, which are whatever the model assembly sums (``ManoeuvreRun.force_models``).
Besides the IMO measures it gives

* the **speed loss**, ``1 − U/U0``, U the mean horizontal speed of G over the last full cycle (a turning circle's
  last 360° of heading change, a zig-zag's last two half-cycles; :func:`steady_speed`), U0 the approach speed;
* the **drift of a turning circle** (:func:`turning_circle_drift`, :class:`TurningDrift`): in waves a turning ship
  does not return to its circle; the mean (second-order) wave loads move the trajectory on, turn after turn,
  roughly along the waves' direction of travel, by a distance per turn that grows with the square of the wave
  amplitude. This is the drift that turning tests in waves report as a drift distance and direction per turn
  (Yasukawa 2006, "Simulations of ship maneuvering in waves (1st report: turning motion)", J. JASNAOE 4; Yasukawa &
  Nakayama 2009; cited from issue 22, the papers themselves were not available here).
  It is measured as the motion of the circle's centre: the first 180° of heading change are left out as the transient,
  the rest of the midship track is cut into full turns of 360°, a least-squares circle is fitted to each turn, and
  the drift velocity is the slope of the centres against the turns' mid-times (two turns: the difference of the
  centres over the time between them); its direction is where the circle moves to (world ENU, anticlockwise from
  east), its distance per turn the drift speed times the time per turn. In waves a turning circle therefore runs to
  180° + 2 × 360° = 900° of heading change (:data:`DRIFT_TURNS_IN_WAVES`). The same velocity is estimated a
  second way, as the mean over the track after 180° of (the position 360° of heading change later − the position)
  over the time taken (``TurningDrift.pairwise_velocity``): the procedure of IMO MSC/Circ.1053 (2002, explanatory
  notes to MSC.137(76)) §3.4.2.5, which estimates a current from a turning test recorded to at least 720° of heading
  change, from pairs of positions a 360° heading rotation apart after the first 180° — a steady turn in a current
  drifts in just this way (the text of §3.4.2 as published on imorules.com was read for this module). In calm
  water both estimates vanish once the turn is steady (0.13 m per turn for the KVLCC2 model: the last settling of
  the turn; test/test_manoeuvres_waves.py).

:func:`plot_manoeuvre` draws the track with the fitted circles, their centres, the drift arrow and the waves'
direction (``ship-sim manoeuvre --plot``).

The integrator (:func:`simulate_mmg_3dof`) solves the surge-sway-yaw equations at G in REP 103 axes (docs/
conventions.md) with fixed-step RK4, using the project's own force models (:class:`HullManoeuvringForce`,
:class:`PropellerForce`, :class:`RudderForce`), so that it checks them as used in 6 DOF:

    [m + m_x       0            0       ] [u̇]   [X + m v r]
    [  0       m + m_y       −x_G m_y    ] [v̇] = [Y − m u r]
    [  0       −x_G m_y   I_zG + J_z + x_G² m_y] [ṙ]   [N      ]

which is the midship equations of motion of Yasukawa & Yoshimura (2015) moved to G (v_m = v − x_G r). The rudder
command is evaluated once per step and the steering gear (:class:`RudderActuator`) is stepped with the time step.

The integrator is compiled with numba (``njit(cache=True)``, no fastmath). Per-call Python overhead dominated its
profile: about 33 µs per derivative evaluation (three force-model calls, their small numpy arrays and dataclasses),
four of them per RK4 step. The force formulas are therefore numba kernels in the physics modules
(:func:`~ship_sim_ros.physics.manoeuvring.hull_forces.hull_load_kernel`,
:func:`~..manoeuvring.propeller.propeller_load_kernel`, :func:`~..manoeuvring.rudder.rudder_load_kernel`,
:func:`~..manoeuvring.rudder.steering_gear_step`), which the force-model classes call as well, fed with the
force models' own :meth:`kernel_arguments`; :func:`_rk4_step` is one compiled RK4 step. For the standard schedules
(:func:`constant_rudder`, :class:`ZigzagSchedule`) and the plain :class:`RudderActuator`, the whole loop, with the
schedule, the steering gear and the finite-state check, runs compiled (:func:`_run_compiled`); any other schedule
callable (or actuator class) is called from Python once per step around the same compiled step, with the same
results. The kernels take their data as tuples of floats (the parameter classes' ``kernel_data``) rather than
arrays: compiled code passes tuples by value, while every array argument costs reference counting on each call,
which was about half the cost of the loop. Numba's on-disk cache does not notice edits of kernels in other files (see
:mod:`ship_sim_ros.physics.manoeuvring.hull_forces`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from pathlib import Path

import numba
import numpy as np

from ..io.cache import default_cache_directory
from ..io.scenario import SeaSpec
from ..physics.common.kinematics import HEAVE_VELOCITY, PITCH, ROLL, SURGE_VELOCITY, SWAY_VELOCITY, YAW, initial_state
from ..physics.control.schedules import (
    CONSTANT_SCHEDULE,
    ZIGZAG_SCHEDULE,
    ConstantRudder,
    RudderSchedule,
    RudderScheduleController,
    ZigzagSchedule,
    constant_rudder,
    schedule_command,
)
from ..physics.dynamics.assembly import ModelOptions, build_model, self_propulsion_revolutions
from ..physics.dynamics.rigid_body import Simulation, SimulationResult, rk4_combine
from ..physics.hydrodynamics.strip_theory import default_frequency_grid
from ..physics.manoeuvring.hull_forces import (
    KINEMATICS_MIN_SPEED,
    HullManoeuvringForce,
    hull_load_kernel,
    mmg_kinematics_kernel,
)
from ..physics.manoeuvring.propeller import PropellerForce, propeller_load_kernel, propeller_wake
from ..physics.manoeuvring.rudder import RudderActuator, RudderForce, rudder_load_kernel, steering_gear_step
from ..physics.sea.waves import WaveField
from ..physics.vessel.manoeuvring_data import MMGHullCoefficients, PropellerParameters, RudderParameters
from ..physics.vessel.ship import Ship
from ..simulation import wave_field

__all__ = [
    "TurningCircleMeasures",
    "ZigzagMeasures",
    "turning_circle_measures",
    "zigzag_measures",
    "MMGManoeuvringModel",
    "Manoeuvre3DofResult",
    "simulate_mmg_3dof",
    "surge_force",
    "ManoeuvreRun",
    "simulate_manoeuvre",
    "manoeuvre_time_step",
    "manoeuvre_waves",
    "wave_reference_period",
    "TurningDrift",
    "turning_circle_drift",
    "horizontal_speed",
    "steady_speed",
    "plot_manoeuvre",
    "DRIFT_TRANSIENT",
    "DRIFT_TURNS_IN_WAVES",
]

def _crossing(times: np.ndarray, values: np.ndarray, level: float, start: int = 0) -> tuple[float, int] | None:
    """First time at or after index ``start`` where ``values`` reaches ``level`` from below, linearly interpolated."""
    above = np.flatnonzero(values[start:] >= level)
    if above.size == 0:
        return None
    i = start + int(above[0])
    if i == 0 or values[i - 1] >= level:
        return float(times[i]), i
    f = (level - values[i - 1]) / (values[i] - values[i - 1])
    return float(times[i - 1] + f * (times[i] - times[i - 1])), i


def _interpolate(times: np.ndarray, values: np.ndarray, t: float) -> float:
    return float(np.interp(t, times, values))


@dataclass(frozen=True)
class TurningCircleMeasures:
    """Turning-circle measures (IMO MSC.137(76)); lengths in m, times in s from the rudder execute.

    ``steady_turning_diameter`` is None when the record has less than 450° of heading change; the times and
    distances at 90°/180° are None when the heading never changes that much.
    """

    advance: float | None
    transfer: float | None
    tactical_diameter: float | None
    steady_turning_diameter: float | None
    time_to_90: float | None
    time_to_180: float | None

    def in_lengths(self, length: float) -> dict[str, float | None]:
        """The four distances over ``length`` (for example L_pp)."""
        return {name: None if value is None else value / length for name, value in (
            ("advance", self.advance), ("transfer", self.transfer), ("tactical_diameter", self.tactical_diameter),
            ("steady_turning_diameter", self.steady_turning_diameter))}


def _fit_circle_diameter(x: np.ndarray, y: np.ndarray) -> float:
    """Diameter of the least-squares circle through points (algebraic fit, Kåsa 1976)."""
    return 2.0 * _fit_circle(x, y)[2]


def turning_circle_measures(times: np.ndarray, x: np.ndarray, y: np.ndarray, heading: np.ndarray,
                            t_execute: float = 0.0) -> TurningCircleMeasures:
    """Turning-circle measures from a trajectory (positions in a horizontal plane and heading, both frames alike).

    Args:
        times: (N,) increasing times [s].
        x, y: (N,) positions of the reference point (IMO: midships) [m], any right- or left-handed plane axes
            consistent with ``heading`` (the heading is the angle of the bow from the x axis in that plane).
        heading: (N,) heading [rad]; unwrapped internally.
        t_execute: time of the rudder execute [s].

    The original course is the heading at ``t_execute``; advance is measured along it and transfer/tactical
    diameter across it, towards the side of the turn, from the position at ``t_execute``.
    """
    times = np.asarray(times, float)
    psi = np.unwrap(np.asarray(heading, float))
    x = np.asarray(x, float)
    y = np.asarray(y, float)
    psi0 = _interpolate(times, psi, t_execute)
    x0, y0 = _interpolate(times, x, t_execute), _interpolate(times, y, t_execute)
    start = int(np.searchsorted(times, t_execute))
    change = np.abs(psi - psi0)
    along = (x - x0) * math.cos(psi0) + (y - y0) * math.sin(psi0)
    across = np.abs(-(x - x0) * math.sin(psi0) + (y - y0) * math.cos(psi0))

    def at(angle: float) -> tuple[float | None, float | None, float | None]:
        hit = _crossing(times, change, angle, start)
        if hit is None:
            return None, None, None
        t, _ = hit
        return t - t_execute, _interpolate(times, along, t), _interpolate(times, across, t)

    t90, advance, transfer = at(0.5 * math.pi)
    t180, _, tactical = at(math.pi)
    steady = None
    total = change[-1]
    if total >= 2.5 * math.pi:
        last = change >= total - 2.0 * math.pi
        steady = _fit_circle_diameter(x[last], y[last])
    return TurningCircleMeasures(advance, transfer, tactical, steady, t90, t180)


@dataclass(frozen=True)
class ZigzagMeasures:
    """Zig-zag measures (IMO MSC.137(76), MSC/Circ.1053) in rad and s; None where the record is too short.

    Attributes:
        first_overshoot: heading beyond the switching heading after the second execute [rad].
        second_overshoot: the same after the third execute [rad].
        initial_turning_time: first to second rudder execute [s].
        time_to_first_check: first execute to the first heading peak [s].
        period: second to fourth rudder execute, one full cycle [s].
        executes: times of the rudder executes found (the first is ``t_execute``) [s].
    """

    first_overshoot: float | None
    second_overshoot: float | None
    initial_turning_time: float | None
    time_to_first_check: float | None
    period: float | None
    executes: tuple[float, ...] = field(default_factory=tuple)


def _peak(times: np.ndarray, values: np.ndarray, lo: int, hi: int) -> tuple[float, float]:
    """Maximum of ``values[lo:hi]`` refined by a parabola through the three samples around it: (time, value)."""
    i = lo + int(np.argmax(values[lo:hi]))
    if 0 < i < len(values) - 1:
        y0, y1, y2 = values[i - 1], values[i], values[i + 1]
        denominator = y0 - 2.0 * y1 + y2
        if denominator < 0.0:
            s = 0.5 * (y0 - y2) / denominator
            h = 0.5 * (times[i + 1] - times[i - 1])
            return float(times[i] + s * h), float(y1 - 0.25 * (y0 - y2) * s)
    return float(times[i]), float(values[i])


def zigzag_measures(times: np.ndarray, heading: np.ndarray, heading_deviation: float,
                    t_execute: float = 0.0) -> ZigzagMeasures:
    """Zig-zag measures from a heading record.

    Args:
        times: (N,) increasing times [s].
        heading: (N,) heading [rad], either sign convention; unwrapped internally.
        heading_deviation: the switching heading change of the test (10° for a 10°/10° test) [rad].
        t_execute: time of the first rudder execute [s].

    The rudder executes are found from the heading: the second when the heading change first reaches
    ±heading_deviation, the third when it reaches the opposite value, and so on.
    """
    times = np.asarray(times, float)
    psi = np.unwrap(np.asarray(heading, float))
    start = int(np.searchsorted(times, t_execute))
    change = psi - _interpolate(times, psi, t_execute)
    first = np.flatnonzero(np.abs(change[start:]) >= heading_deviation)
    if first.size == 0:
        return ZigzagMeasures(None, None, None, None, None, (t_execute,))
    side = math.copysign(1.0, change[start + int(first[0])])
    executes = [t_execute]
    indices = [start]
    sign = side
    while True:
        hit = _crossing(times, sign * change, heading_deviation, indices[-1])
        if hit is None:
            break
        executes.append(hit[0])
        indices.append(hit[1])
        sign = -sign
    overshoots: list[float | None] = [None, None]
    peak_times: list[float | None] = [None, None]
    for k in range(2):
        if len(indices) >= k + 3:
            t_peak, value = _peak(times, (side if k == 0 else -side) * change, indices[k + 1], indices[k + 2])
            overshoots[k] = value - heading_deviation
            peak_times[k] = t_peak
    initial = executes[1] - executes[0] if len(executes) > 1 else None
    check = peak_times[0] - t_execute if peak_times[0] is not None else None
    period = executes[3] - executes[1] if len(executes) > 3 else None
    return ZigzagMeasures(overshoots[0], overshoots[1], initial, check, period, tuple(executes))


@dataclass(frozen=True)
class MMGManoeuvringModel:
    """Everything the calm-water MMG simulation needs: particulars, mass properties and MMG coefficients.

    Attributes:
        length: L_pp [m].
        draught: d [m].
        volume: displaced volume ∇ [m³]; the mass is ρ∇.
        x_g: G forward of midships [m].
        yaw_radius_of_gyration: k_zz about G [m].
        rho: water density [kg/m³].
        hull: non-dimensional hull coefficients and added masses.
        propeller: propeller data.
        rudder: rudder data.
        propeller_revolutions: n [1/s].
        approach_speed: initial surge speed [m/s].
        rudder_max_angle: steering-gear limit [rad].
        rudder_max_rate: steering-gear rate [rad/s] (None: instantaneous).
        propeller_count: number of screws (each at a lateral offset in ``propeller_offsets``).
        propeller_offsets: y of each screw, body frame [m].
    """

    length: float
    draught: float
    volume: float
    x_g: float
    yaw_radius_of_gyration: float
    rho: float
    hull: MMGHullCoefficients
    propeller: PropellerParameters
    rudder: RudderParameters
    propeller_revolutions: float
    approach_speed: float
    rudder_max_angle: float = math.radians(35.0)
    rudder_max_rate: float | None = math.radians(2.32)
    propeller_offsets: tuple[float, ...] = (0.0,)

    @property
    def mass(self) -> float:
        """ρ∇ [kg]."""
        return self.rho * self.volume

    @classmethod
    def from_ship(cls, ship: Ship, approach_speed: float) -> MMGManoeuvringModel:
        """The 3-DOF MMG model of a ship file's ``manoeuvring`` block (mass ρ∇ = the ship's mass).

        The propellers turn at the ship file's revolutions, or at the self-propulsion point of ``approach_speed``.
        """
        mmg = ship.manoeuvring
        if mmg is None:
            raise ValueError(f"ship '{ship.name}' has no manoeuvring block")
        model = cls(length=ship.length, draught=ship.draught, volume=ship.mass.mass / ship.rho,
                    x_g=ship.midship_to_g, yaw_radius_of_gyration=ship.mass.radii_of_gyration[2], rho=ship.rho,
                    hull=mmg.hull, propeller=mmg.propeller, rudder=mmg.rudder,
                    propeller_revolutions=mmg.revolutions or 0.0, approach_speed=float(approach_speed),
                    rudder_max_angle=mmg.max_rudder_angle, rudder_max_rate=mmg.max_rudder_rate,
                    propeller_offsets=tuple(p.y - ship.mass.tcg for p in ship.propellers))
        if mmg.revolutions is None:
            model = replace(model, propeller_revolutions=model.self_propulsion_revolutions())
        return model

    def self_propulsion_revolutions(self, speed: float | None = None,
                                    bracket: tuple[float, float] = (1e-3, 1e3)) -> float:
        """Propeller revolutions [1/s] for which the ship is in surge equilibrium at ``speed`` (default: approach).

        This model's force models handed to :func:`ship_sim_ros.physics.dynamics.assembly.self_propulsion_revolutions`,
        which solves ``X_H(U) + (1 − t_P) ρ n² D⁴ K_T(J) + X_R(δ = 0) = 0`` for n.
        """
        u = self.approach_speed if speed is None else float(speed)
        hull, propeller, rudder = self.force_models(RudderActuator(self.rudder_max_angle, None))
        return self_propulsion_revolutions(hull, propeller, rudder, u, bracket)

    def force_models(self, actuator: RudderActuator) -> tuple[HullManoeuvringForce, PropellerForce, RudderForce]:
        """The three force models of this ship (body frame about G), the rudder reading ``actuator``."""
        hull = HullManoeuvringForce(self.hull, self.length, self.draught, self.x_g, self.rho)
        propeller = PropellerForce(self.propeller, self.length, self.x_g, self.rho, self.propeller_revolutions,
                                   positions=[(0.0, y, 0.0) for y in self.propeller_offsets])
        rudder = RudderForce(self.rudder, actuator, propeller, self.length, self.x_g, self.rho)
        return hull, propeller, rudder

    def mass_matrix_3dof(self) -> np.ndarray:
        """Surge-sway-yaw mass matrix at G: rigid body plus the MMG added masses moved from midships."""
        m = self.mass
        scale = 0.5 * self.rho * self.length**2 * self.draught
        m_x, m_y = self.hull.m_x * scale, self.hull.m_y * scale
        j_z = self.hull.J_z * scale * self.length**2
        i_z = m * self.yaw_radius_of_gyration**2
        return np.array([[m + m_x, 0.0, 0.0], [0.0, m + m_y, -self.x_g * m_y],
                         [0.0, -self.x_g * m_y, i_z + j_z + self.x_g**2 * m_y]])


@dataclass(frozen=True)
class Manoeuvre3DofResult:
    """A 3-DOF run in REP 103 axes: G's position in the world (ENU), heading, body velocities at G, rudder.

    ``rudder[i]`` and ``command[i]`` are the rudder angle held and the command given over ``[times[i], times[i+1])``
    (the last entries repeat the final values).
    """

    times: np.ndarray
    x: np.ndarray
    y: np.ndarray
    heading: np.ndarray
    u: np.ndarray
    v: np.ndarray
    r: np.ndarray
    rudder: np.ndarray
    command: np.ndarray

    def positions_of(self, x_body: float) -> tuple[np.ndarray, np.ndarray]:
        """World (x, y) of the body point ``x_body`` forward of G (``−x_g`` is midships)."""
        return self.x + x_body * np.cos(self.heading), self.y + x_body * np.sin(self.heading)


@numba.njit(cache=True)
def _planar_derivative(psi: float, u: float, v: float, r: float, angle: float, x_g: float, length: float,
                       mass: float, inverse: tuple, hull: tuple, propeller: tuple,
                       rudder: tuple) -> tuple[float, float, float, float, float, float]:
    """``d/dt [x, y, ψ, u, v, r]`` of the 3-DOF equations (module docstring) at rudder angle δ.

    ``inverse`` is the inverse 3-DOF mass matrix as three row tuples; ``hull``, ``propeller`` and ``rudder`` are
    the force models' :meth:`kernel_arguments`. The MMG kinematics are evaluated once (the three force models
    share x_G and L) and the loads summed as hull + propeller + rudder.
    """
    kin = mmg_kinematics_kernel(u, v, r, x_g, length, KINEMATICS_MIN_SPEED)
    x_h, y_h, _, n_h = hull_load_kernel(kin, *hull)
    wake = propeller_wake(kin[4], kin[6], propeller[0])
    x_p, _, n_p = propeller_load_kernel(kin[0], wake, *propeller)
    x_r, y_r, _, n_r = rudder_load_kernel(kin, angle, wake, *rudder)
    b0 = x_h + x_p + x_r + mass * v * r
    b1 = y_h + 0.0 + y_r - mass * u * r
    b2 = n_h + n_p + n_r
    c, s = math.cos(psi), math.sin(psi)
    row0, row1, row2 = inverse
    return (u * c - v * s, u * s + v * c, r,
            row0[0] * b0 + row0[1] * b1 + row0[2] * b2,
            row1[0] * b0 + row1[1] * b1 + row1[2] * b2,
            row2[0] * b0 + row2[1] * b1 + row2[2] * b2)


@numba.njit(cache=True)
def _rk4_step(state: tuple, angle: float, dt: float, x_g: float, length: float, mass: float, inverse: tuple,
              hull: tuple, propeller: tuple, rudder: tuple) -> tuple[tuple, bool]:
    """One classical RK4 step of ``state = (x, y, ψ, u, v, r)`` at rudder angle δ: ``(new state, finite)``."""
    _, _, psi, u, v, r = state
    h = 0.5 * dt
    k1 = _planar_derivative(psi, u, v, r, angle, x_g, length, mass, inverse, hull, propeller, rudder)
    k2 = _planar_derivative(psi + h * k1[2], u + h * k1[3], v + h * k1[4], r + h * k1[5], angle, x_g, length, mass,
                            inverse, hull, propeller, rudder)
    k3 = _planar_derivative(psi + h * k2[2], u + h * k2[3], v + h * k2[4], r + h * k2[5], angle, x_g, length, mass,
                            inverse, hull, propeller, rudder)
    k4 = _planar_derivative(psi + dt * k3[2], u + dt * k3[3], v + dt * k3[4], r + dt * k3[5], angle, x_g, length,
                            mass, inverse, hull, propeller, rudder)
    new = (rk4_combine(state[0], dt, k1[0], k2[0], k3[0], k4[0]), rk4_combine(state[1], dt, k1[1], k2[1], k3[1], k4[1]),
           rk4_combine(state[2], dt, k1[2], k2[2], k3[2], k4[2]), rk4_combine(state[3], dt, k1[3], k2[3], k3[3], k4[3]),
           rk4_combine(state[4], dt, k1[4], k2[4], k3[4], k4[4]), rk4_combine(state[5], dt, k1[5], k2[5], k3[5], k4[5]))
    finite = True
    for value in new:
        finite = finite and math.isfinite(value)
    return new, finite


@numba.njit(cache=True)
def _run_compiled(states: np.ndarray, rudder_angles: np.ndarray, commands: np.ndarray, kind: int,
                  schedule: tuple, side: float, dt: float, angle: float, max_angle: float, max_rate: float,
                  rate_limited: bool, x_g: float, length: float, mass: float, inverse: tuple, hull: tuple,
                  propeller: tuple, rudder: tuple) -> tuple[float, float, int]:
    """The loop of :func:`simulate_mmg_3dof` for a standard schedule, filling ``states[1:]``, ``rudder_angles``
    and ``commands``: ``(final rudder angle, final zig-zag side, index of the step that diverged or −1)``."""
    n_steps = states.shape[0] - 1
    state = (states[0, 0], states[0, 1], states[0, 2], states[0, 3], states[0, 4], states[0, 5])
    t = 0.0
    for i in range(n_steps):
        command, side = schedule_command(kind, schedule, side, t, state[2])
        commands[i] = command
        angle = steering_gear_step(angle, command, dt, max_angle, max_rate, rate_limited)
        rudder_angles[i] = angle
        state, finite = _rk4_step(state, angle, dt, x_g, length, mass, inverse, hull, propeller, rudder)
        if not finite:
            return angle, side, i
        for j in range(6):
            states[i + 1, j] = state[j]
        t = (i + 1) * dt
    commands[n_steps], side = schedule_command(kind, schedule, side, t, state[2])
    rudder_angles[n_steps] = angle
    return angle, side, -1


def _diverged(step: int, dt: float) -> FloatingPointError:
    t = step * dt
    return FloatingPointError(f"3-DOF MMG simulation diverged at t = {t + dt:.3f} s")


def simulate_mmg_3dof(coefficients: MMGManoeuvringModel, rudder_schedule: RudderSchedule, duration: float,
                      dt: float, initial_state: np.ndarray | None = None,
                      actuator: RudderActuator | None = None) -> Manoeuvre3DofResult:
    """Calm-water surge-sway-yaw simulation of an MMG ship with fixed-step RK4 (see the module docstring).

    Args:
        coefficients: the ship (:class:`MMGManoeuvringModel`).
        rudder_schedule: rudder command from (t, [x, y, ψ, u, v, r]); called once per step. A
            :func:`constant_rudder` or :class:`ZigzagSchedule` runs inside the compiled loop (a zig-zag's
            ``side`` is left as the calls would leave it); anything else is called from Python.
        duration: simulated time [s].
        dt: time step [s].
        initial_state: ``[x, y, ψ, u, v, r]`` at t = 0 (default: at the origin, heading east at the approach
            speed).
        actuator: steering gear (default: the ship's limits, starting at 0); left at the final angle.

    Returns:
        The trajectory of G, sampled at every step (both ends included).
    """
    if not dt > 0 or not duration > 0:
        raise ValueError(f"duration and dt must be positive, found {duration}, {dt}")
    ship = coefficients
    if actuator is None:
        actuator = RudderActuator(ship.rudder_max_angle, ship.rudder_max_rate)
    hull, propeller, rudder_model = ship.force_models(actuator)
    inverse = tuple(tuple(row) for row in np.linalg.inv(ship.mass_matrix_3dof()).tolist())
    model = (hull.x_g, hull.length, float(ship.mass), inverse, hull.kernel_arguments(), propeller.kernel_arguments(),
             rudder_model.kernel_arguments())
    dt = float(dt)
    n_steps = int(round(duration / dt))
    states = np.empty((n_steps + 1, 6))
    states[0] = [0.0, 0.0, 0.0, ship.approach_speed, 0.0, 0.0] if initial_state is None else np.array(
        initial_state, float)
    rudder = np.empty(n_steps + 1)
    command = np.empty(n_steps + 1)
    schedule_type = type(rudder_schedule)
    if type(actuator) is RudderActuator and schedule_type in (ConstantRudder, ZigzagSchedule):
        if schedule_type is ConstantRudder:
            kind, parameters, side = CONSTANT_SCHEDULE, rudder_schedule.kernel_parameters(), 0.0
        else:
            kind, parameters, side = ZIGZAG_SCHEDULE, rudder_schedule.kernel_parameters(), rudder_schedule.side
        rate_limited = actuator.max_rate is not None
        angle, side, failed = _run_compiled(states, rudder, command, kind, parameters, float(side), dt,
                                            float(actuator.angle), float(actuator.max_angle),
                                            float(actuator.max_rate) if rate_limited else 0.0, rate_limited, *model)
        actuator.angle = angle
        if kind == ZIGZAG_SCHEDULE:
            rudder_schedule.side = side
        if failed >= 0:
            raise _diverged(failed, dt)
    else:
        t = 0.0
        for i in range(n_steps):
            command[i] = rudder_schedule(t, states[i].copy())
            rudder[i] = actuator.update(command[i], dt)
            new, finite = _rk4_step(tuple(states[i].tolist()), float(rudder[i]), dt, *model)
            if not finite:
                raise _diverged(i, dt)
            states[i + 1] = new
            t = (i + 1) * dt
        command[n_steps] = rudder_schedule(t, states[n_steps].copy())
        rudder[n_steps] = actuator.angle
    times = np.arange(n_steps + 1) * dt
    return Manoeuvre3DofResult(times, states[:, 0], states[:, 1], states[:, 2], states[:, 3], states[:, 4],
                               states[:, 5], rudder, command)


def surge_force(coefficients: MMGManoeuvringModel, speed: float, revolutions: float) -> float:
    """Total surge force [N] (hull + propeller + rudder at δ = 0) on a straight course at ``speed``."""
    hull, propeller, rudder = coefficients.force_models(RudderActuator(coefficients.rudder_max_angle, None))
    propeller.revolutions = revolutions
    state = initial_state(speed=speed)
    return float(hull.force(state, 0.0)[0] + propeller.force(state, 0.0)[0] + rudder.force(state, 0.0)[0])


DRIFT_TRANSIENT = math.pi
"""Heading change after the execute [rad] up to which a turn is transient and left out of the drift: 180°, the
part of a turning test that MSC/Circ.1053 §3.4.2.5 leaves out when it estimates a current from the test."""

DRIFT_TURNS_IN_WAVES = 2
"""Full turns after the transient that a turning circle in waves runs for by default: two circle centres, one drift
(the run ends at 180° + 2 × 360° = 900° of heading change)."""


@dataclass(frozen=True)
class TurningDrift:
    """The drift of a turning circle: how far, how fast and where the circle's centre moves, turn by turn.

    After the transient (the first :data:`DRIFT_TRANSIENT` of heading change), the track is cut into full turns of
    360° of heading change; a least-squares circle (Kåsa 1976) fitted to each turn's samples gives its centre, which
    belongs to the turn's mean sample time (for a circle of radius R that moves uniformly, ``c0 + V t + R e^{iωt}``,
    the fit over one revolution returns the centre at the revolution's mid-time). The drift velocity is the
    least-squares slope of the centres against those times: with two turns, the difference of the two centres over
    the time between them. See the module docstring for the literature.

    Attributes:
        centres: (x, y) of each full turn's fitted circle [m], in the frame of the positions given (world ENU).
        centre_times: the mean sample time of each turn [s].
        radii: the fitted radii [m].
        turn_starts: the times at which the heading change reaches 180°, 540°, 900°, ... [s] (one more than the
            turns: the end of the last).
        velocity: drift velocity ``(v_x, v_y)`` [m/s]; None with fewer than two full turns.
        pairwise_velocity: the cross-check of MSC/Circ.1053 §3.4.2.5: the mean, over the samples after the transient,
            of (the position 360° of heading change later − the position) / (the time taken) [m/s]; None when the
            record has less than one full turn after the transient.
    """

    centres: tuple[tuple[float, float], ...]
    centre_times: tuple[float, ...]
    radii: tuple[float, ...]
    turn_starts: tuple[float, ...]
    velocity: tuple[float, float] | None
    pairwise_velocity: tuple[float, float] | None

    @property
    def turn_period(self) -> float | None:
        """Mean time per 360° turn after the transient [s]; None without a full turn."""
        if len(self.turn_starts) < 2:
            return None
        return (self.turn_starts[-1] - self.turn_starts[0]) / (len(self.turn_starts) - 1)

    @property
    def speed(self) -> float | None:
        """Drift speed |V| [m/s]."""
        return None if self.velocity is None else math.hypot(*self.velocity)

    @property
    def direction(self) -> float | None:
        """Direction the circle moves to [rad], anticlockwise from +x (world ENU: 0 east, π/2 north), in [0, 2π)."""
        return None if self.velocity is None else math.atan2(self.velocity[1], self.velocity[0]) % (2.0 * math.pi)

    @property
    def distance_per_turn(self) -> float | None:
        """Displacement of the centre per 360° turn [m]: drift speed times the turn period."""
        return None if self.velocity is None else self.speed * self.turn_period

    @property
    def pairwise_speed(self) -> float | None:
        """|pairwise_velocity| [m/s]."""
        return None if self.pairwise_velocity is None else math.hypot(*self.pairwise_velocity)

    @property
    def pairwise_direction(self) -> float | None:
        """Direction of ``pairwise_velocity`` [rad] in [0, 2π)."""
        if self.pairwise_velocity is None:
            return None
        return math.atan2(self.pairwise_velocity[1], self.pairwise_velocity[0]) % (2.0 * math.pi)


def _fit_circle(x: np.ndarray, y: np.ndarray) -> tuple[float, float, float]:
    """Centre and radius ``(x_c, y_c, R)`` of the least-squares circle through points (algebraic fit, Kåsa 1976)."""
    a = np.column_stack([x, y, np.ones_like(x)])
    b = -(x**2 + y**2)
    (d, e, f), *_ = np.linalg.lstsq(a, b, rcond=None)
    return -0.5 * d, -0.5 * e, math.sqrt(max(d * d / 4.0 + e * e / 4.0 - f, 0.0))


def turning_circle_drift(times: np.ndarray, x: np.ndarray, y: np.ndarray, heading: np.ndarray,
                         t_execute: float = 0.0, transient: float = DRIFT_TRANSIENT) -> TurningDrift:
    """The drift of a turning circle from its track (:class:`TurningDrift`).

    Args:
        times: (N,) increasing times [s], uniformly sampled (the circle fits weight the samples alike).
        x, y: (N,) positions of the reference point (midships) [m], world frame.
        heading: (N,) heading [rad]; unwrapped internally.
        t_execute: time of the rudder execute [s].
        transient: heading change after the execute [rad] before which the turn is left out.

    The heading change counted is the largest reached so far, so that the wave-frequency yaw does not cut a turn
    twice.
    """
    times = np.asarray(times, float)
    x = np.asarray(x, float)
    y = np.asarray(y, float)
    psi = np.unwrap(np.asarray(heading, float))
    start = int(np.searchsorted(times, t_execute))
    t, xs, ys = times[start:], x[start:], y[start:]
    reached = np.maximum.accumulate(np.abs(psi[start:] - _interpolate(times, psi, t_execute)))
    turn = 2.0 * math.pi
    starts: list[float] = []
    while True:
        hit = _crossing(t, reached, transient + turn * len(starts))
        if hit is None:
            break
        starts.append(hit[0])
    centres, centre_times, radii = [], [], []
    for t0, t1 in zip(starts[:-1], starts[1:]):
        inside = (t >= t0) & (t < t1)
        if np.count_nonzero(inside) < 8:
            continue
        cx, cy, radius = _fit_circle(xs[inside], ys[inside])
        centres.append((cx, cy))
        centre_times.append(float(t[inside].mean()))
        radii.append(radius)
    velocity = None
    if len(centres) >= 2:
        c = np.array(centres)
        velocity = (float(np.polyfit(centre_times, c[:, 0], 1)[0]), float(np.polyfit(centre_times, c[:, 1], 1)[0]))
    pairwise = None
    if starts and reached[-1] >= transient + turn:
        first = np.flatnonzero((reached >= transient) & (reached + turn <= reached[-1]))
        increasing = np.concatenate(([True], np.diff(reached) > 0.0))  # strictly increasing abscissae for np.interp
        later = np.interp(reached[first] + turn, reached[increasing], t[increasing])
        elapsed = later - t[first]
        ok = elapsed > 0.0
        if np.any(ok):
            vx = (np.interp(later[ok], t, xs) - xs[first][ok]) / elapsed[ok]
            vy = (np.interp(later[ok], t, ys) - ys[first][ok]) / elapsed[ok]
            pairwise = (float(vx.mean()), float(vy.mean()))
    return TurningDrift(tuple(centres), tuple(centre_times), tuple(radii), tuple(starts), velocity, pairwise)


def horizontal_speed(states: np.ndarray) -> np.ndarray:
    """Speed of G over ground in the horizontal plane [m/s] from (N, 12) states: |(R ν)_xy| with R = Rz Ry Rx."""
    phi, theta, psi = states[:, ROLL], states[:, PITCH], states[:, YAW]
    u, v, w = states[:, SURGE_VELOCITY], states[:, SWAY_VELOCITY], states[:, HEAVE_VELOCITY]
    cf, sf, ct, st, cp, sp = np.cos(phi), np.sin(phi), np.cos(theta), np.sin(theta), np.cos(psi), np.sin(psi)
    vx = cp * ct * u + (cp * st * sf - sp * cf) * v + (cp * st * cf + sp * sf) * w
    vy = sp * ct * u + (sp * st * sf + cp * cf) * v + (sp * st * cf - cp * sf) * w
    return np.hypot(vx, vy)


def steady_speed(times: np.ndarray, speed: np.ndarray, heading: np.ndarray,
                 measures: TurningCircleMeasures | ZigzagMeasures, t_execute: float = 0.0) -> float | None:
    """The mean speed over the last full cycle of a manoeuvre [m/s]: a turning circle's last 360° of heading change,
    a zig-zag's last two half-cycles (third-last to last execute); None when the record has no full cycle.

    In waves the speed oscillates at the encounter frequency and over a turn; its mean over a whole cycle is the
    speed the ship keeps."""
    times = np.asarray(times, float)
    speed = np.asarray(speed, float)
    if isinstance(measures, ZigzagMeasures):
        if len(measures.executes) < 3:
            return None
        inside = (times >= measures.executes[-3]) & (times <= measures.executes[-1])
    else:
        psi = np.unwrap(np.asarray(heading, float))
        change = np.abs(psi - _interpolate(times, psi, t_execute))
        if change[-1] < 2.0 * math.pi:
            return None
        inside = (change >= change[-1] - 2.0 * math.pi) & (times >= t_execute)
    return float(speed[inside].mean()) if np.any(inside) else None


@dataclass(frozen=True)
class ManoeuvreRun:
    """A manoeuvre with the unified model, in calm water or in waves: the run, its measures, the midship track.

    Attributes:
        result: the simulation (states of G, the rudder angle signal).
        measures: the IMO measures.
        midship_x, midship_y: the midship track (world ENU) [m].
        revolutions: the propeller revolutions [1/s].
        waves: the incident wave field the ship ran in (calm: no components).
        approach_speed: U0 [m/s]; approach_heading: ψ0, the approach course (ENU yaw) [rad].
        drift: the drift of a turning circle (:class:`TurningDrift`); None for a zig-zag.
        steady_speed: :func:`steady_speed` [m/s] (None without a full cycle).
        force_models: the names of the force models the run summed (``wrench/<name>`` of the simulator), for
            example ``diffraction`` in waves.
        wave_direction: the waves' (mean) direction of travel β [rad], world ENU: a :class:`SeaSpec`'s ψ0 + μ, or
            the direction of a :class:`WaveField`'s largest component; None in calm water.
    """

    result: SimulationResult
    measures: TurningCircleMeasures | ZigzagMeasures
    midship_x: np.ndarray
    midship_y: np.ndarray
    revolutions: float
    waves: WaveField = field(default_factory=WaveField.calm)
    approach_speed: float = 0.0
    approach_heading: float = 0.0
    drift: TurningDrift | None = None
    steady_speed: float | None = None
    force_models: tuple[str, ...] = ()
    wave_direction: float | None = None

    @property
    def speed_loss_fraction(self) -> float | None:
        """``1 − U_steady/U0``: the fraction of the approach speed lost in the manoeuvre (negative with surge held,
        where the drift angle adds sway to the held surge speed)."""
        if self.steady_speed is None or not self.approach_speed > 0:
            return None
        return 1.0 - self.steady_speed / self.approach_speed


def manoeuvre_time_step(ship: Ship, longest: float = 0.05) -> float:
    """``min(longest, π / (10 ω_N))``: 20 RK4 steps in the period of the highest frequency ω_N of the ship's strip-
    theory grid, so that the step resolves the radiation kernels (a 7 m model's reach 15.7 rad/s: 0.02 s)."""
    return min(longest, math.pi / (10.0 * float(default_frequency_grid(ship)[-1])))


STEPS_PER_WAVE_PERIOD = 20
"""The fewest time steps per wave period (regular) or peak period (irregular) in waves, as for scenarios
(:data:`ship_sim_ros.io.scenario.STEPS_PER_WAVE_PERIOD`)."""


def wave_reference_period(waves: WaveField) -> float | None:
    """The period of a regular wave, or of an irregular sea's largest component (near its spectral peak) [s]; None
    in calm water."""
    if not waves.n_components:
        return None
    return 2.0 * math.pi / float(waves.omega[int(np.argmax(waves.amplitude))])


def manoeuvre_waves(sea: WaveField | SeaSpec | None, heading: float = 0.0,
                    water_depth: float = math.inf) -> WaveField:
    """The incident waves of a manoeuvre: a :class:`WaveField` as given (directions β absolute, world ENU), a
    scenario's :class:`SeaSpec` with its relative heading μ taken from the approach course ``heading`` (β = ψ0 + μ,
    :func:`ship_sim_ros.simulation.wave_field`) in water of depth ``water_depth``, or calm water (None)."""
    if sea is None:
        return WaveField.calm(water_depth)
    if isinstance(sea, WaveField):
        return sea
    if isinstance(sea, SeaSpec):
        return wave_field(sea, heading, water_depth)
    raise TypeError(f"sea: expected a WaveField, a SeaSpec or None, found {type(sea).__name__}")


def simulate_manoeuvre(ship: Ship, speed: float, *, turning_circle: float | None = None,
                       zigzag: float | None = None, model: str = "6dof", dt: float | None = None,
                       max_duration: float | None = None, t_execute: float = 0.0,
                       options: ModelOptions | None = None, sea: WaveField | SeaSpec | None = None,
                       heading: float = 0.0, water_depth: float = math.inf,
                       drift_turns: int | None = None) -> ManoeuvreRun:
    """A turning circle or zig-zag (IMO MSC.137(76)) with the unified model (``dynamics.assembly``), in calm water or
    in waves.

    Args:
        ship: a ship with a ``manoeuvring`` block.
        speed: approach speed [m/s]; the propellers turn at its self-propulsion point (or the ship file's rps).
        turning_circle: rudder angle of a turning test [rad], positive to starboard; the run lasts until the
            heading has changed by 540° (for the steady diameter), or by 180° + 360° × ``drift_turns`` if more, or
            ``max_duration``.
        zigzag: rudder angle = heading deviation of a zig-zag test [rad] (10° for 10°/10°), first to starboard;
            the run lasts until the fifth execute or ``max_duration``.
        model: ``5dof`` (speed held, as the thesis) or ``6dof`` (free surge: the ship slows in the turn).
        dt: time step [s]; default :func:`manoeuvre_time_step`, and at most 1/20 of the wave period in waves.
        max_duration: default ``60 L / U``, longer in proportion for a turn of more than 540°.
        t_execute: time of the (first) rudder execute [s]; the ship runs straight on its approach course before.
        options: the force models; default all (:class:`ModelOptions`): with waves the diffraction force is on.
        sea: the waves (:func:`manoeuvre_waves`): a :class:`WaveField` (absolute directions), a scenario's
            :class:`~ship_sim_ros.io.scenario.SeaSpec` (relative to the approach course), or None: calm water.
        heading: the approach course ψ0 [rad], ENU yaw (0 = east); the ship starts on it at its calm-water
            equilibrium.
        water_depth: the depth [m] of a :class:`SeaSpec`'s waves (a :class:`WaveField` carries its own).
        drift_turns: full turns after the transient for the drift of a turning circle (:class:`TurningDrift`);
            default :data:`DRIFT_TURNS_IN_WAVES` in waves, 0 in calm water (the drift is measured all the same when
            the record is long enough).

    Measures are taken at midships (IMO), from the execute at ``t_execute``. The run only integrates the model in
    the given sea and measures the track: whatever wave loads the model holds (the nonlinear Froude-Krylov force,
    the diffraction force, any mean drift force model) act through it.
    """
    if (turning_circle is None) == (zigzag is None):
        raise ValueError("give exactly one of turning_circle and zigzag")
    if model not in ("5dof", "6dof"):
        raise ValueError(f"manoeuvres need the manoeuvring forces: model 5dof or 6dof, found '{model}'")
    if not speed > 0:
        raise ValueError(f"approach speed must be positive, found {speed}")
    if not math.isfinite(heading):
        raise ValueError(f"approach heading must be finite, found {heading}")
    waves = manoeuvre_waves(sea, heading, water_depth)
    period = sea.period if isinstance(sea, SeaSpec) and waves.n_components else wave_reference_period(waves)
    if not waves.n_components:
        wave_direction = None
    elif isinstance(sea, SeaSpec):
        wave_direction = sea.direction(heading) % (2.0 * math.pi)
    else:
        wave_direction = float(waves.direction[int(np.argmax(waves.amplitude))]) % (2.0 * math.pi)
    if dt is None:
        dt = manoeuvre_time_step(ship)
        if period is not None:
            dt = min(dt, period / STEPS_PER_WAVE_PERIOD)
    elif period is not None and dt > period / STEPS_PER_WAVE_PERIOD * (1.0 + 1e-9):
        raise ValueError(f"time step {dt} s: expected at least {STEPS_PER_WAVE_PERIOD} steps per wave period "
                         f"({period:.4g} s), a step <= {period / STEPS_PER_WAVE_PERIOD:.4g} s")
    if drift_turns is None:
        drift_turns = DRIFT_TURNS_IN_WAVES if waves.n_components else 0
    if drift_turns < 0:
        raise ValueError(f"drift_turns must be >= 0, found {drift_turns}")
    built = build_model(ship, waves, speed, dt, model, options, cache_dir=default_cache_directory())
    eq = built.equilibrium
    state = initial_state(eq, speed=speed, heading=heading)
    if turning_circle is not None:
        schedule: RudderSchedule = constant_rudder(turning_circle, t_execute)
    else:
        schedule = ZigzagSchedule(zigzag, abs(zigzag), initial_heading=heading, starboard_first=zigzag > 0,
                                  t_execute=t_execute)
    simulation = Simulation(built.dynamics, state, dt=dt,
                            controllers=[RudderScheduleController(schedule, built.rudder)])
    final_change = max(3.0 * math.pi, DRIFT_TRANSIENT + 2.0 * math.pi * drift_turns)
    limit = 60.0 * ship.length / speed * max(1.0, final_change / (3.0 * math.pi)) if max_duration is None \
        else float(max_duration)
    x_mid = -ship.midship_to_g
    times, states, angles = [simulation.t], [simulation.state.copy()], [0.0]
    executes_needed = 5
    switches, side = 0, None
    while simulation.t < limit:
        simulation.step()
        times.append(simulation.t)
        states.append(simulation.state.copy())
        angles.append(built.rudder.angle)
        change = abs(simulation.state[YAW] - state[YAW])
        if turning_circle is not None and change >= final_change:
            break
        if zigzag is not None:
            current = math.copysign(1.0, built.rudder.command) if built.rudder.command else None
            if current is not None and current != side:
                switches += 1
                side = current
            if switches > executes_needed:
                break
    times_a, states_a = np.array(times), np.array(states)
    psi = states_a[:, 5]
    mx = states_a[:, 0] + x_mid * np.cos(psi)
    my = states_a[:, 1] + x_mid * np.sin(psi)
    drift = None
    if turning_circle is not None:
        measures: TurningCircleMeasures | ZigzagMeasures = turning_circle_measures(times_a, mx, my, psi, t_execute)
        drift = turning_circle_drift(times_a, mx, my, psi, t_execute)
    else:
        measures = zigzag_measures(times_a, psi, abs(zigzag), t_execute)
    result = SimulationResult(times_a, states_a, signals={"rudder_angle": np.array(angles)})
    steady = steady_speed(times_a, horizontal_speed(states_a), psi, measures, t_execute)
    return ManoeuvreRun(result, measures, mx, my, built.manoeuvring.revolutions, waves, float(speed), float(heading),
                        drift, steady, tuple(model.name for model in built.dynamics.force_models), wave_direction)


def plot_manoeuvre(run: ManoeuvreRun, path: str | Path, title: str = "") -> Path:
    """A PNG (matplotlib, Agg) of the midship track in the world frame (x east, y north), with the approach course,
    the fitted circles and their centres, the drift arrow (the centres' displacement over the turns measured) and
    the waves' direction of travel; returns the path."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.transforms import offset_copy

    figure, axis = plt.subplots(figsize=(7.5, 7.5))
    axis.plot(run.midship_x, run.midship_y, linewidth=1.0, label="midship track")
    axis.plot(run.midship_x[:1], run.midship_y[:1], "k>", label="execute")
    drift = run.drift
    if drift is not None and drift.centres:
        angles = np.linspace(0.0, 2.0 * math.pi, 181)
        for k, ((cx, cy), radius) in enumerate(zip(drift.centres, drift.radii)):
            axis.plot(cx + radius * np.cos(angles), cy + radius * np.sin(angles), "--", color="0.6", linewidth=0.8,
                      label="fitted circles" if k == 0 else None)
        centres = np.array(drift.centres)
        axis.plot(centres[:, 0], centres[:, 1], "o", color="C3", label="circle centres")
        if drift.velocity is not None:
            span = drift.centre_times[-1] - drift.centre_times[0]
            dx, dy = drift.velocity[0] * span, drift.velocity[1] * span
            axis.annotate("", xy=(centres[0, 0] + dx, centres[0, 1] + dy), xytext=(centres[0, 0], centres[0, 1]),
                          arrowprops={"arrowstyle": "-|>", "color": "C3", "linewidth": 2.0})
            axis.plot([], [], color="C3", linewidth=2.0,
                      label=f"drift {drift.speed:.3g} m/s towards {math.degrees(drift.direction):.0f}°, "
                            f"{drift.distance_per_turn:.3g} m per turn")
    if run.wave_direction is not None:
        beta = run.wave_direction
        # Centred in the lower left corner, sized in points (isotropic, as the equal-aspect data).
        half = 22.0
        head = offset_copy(axis.transAxes, figure, x=half * math.cos(beta), y=half * math.sin(beta), units="points")
        axis.annotate("", xy=(0.1, 0.1), xycoords=head,
                      xytext=(-2.0 * half * math.cos(beta), -2.0 * half * math.sin(beta)), textcoords="offset points",
                      arrowprops={"arrowstyle": "-|>", "color": "C2", "linewidth": 1.5})
        axis.plot([], [], color="C2", linewidth=1.5,
                  label=f"waves travel towards {math.degrees(beta) % 360.0:.0f}°")
    axis.set_aspect("equal", adjustable="datalim")
    axis.set_xlabel("x (east) [m]")
    axis.set_ylabel("y (north) [m]")
    axis.grid(True, alpha=0.4)
    axis.legend(loc="best", fontsize=8)
    if title:
        axis.set_title(title)
    figure.tight_layout()
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    figure.savefig(path, dpi=110)
    plt.close(figure)
    return path
