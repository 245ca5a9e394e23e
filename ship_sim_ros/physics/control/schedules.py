"""Rudder schedules of the standard manoeuvres (IMO MSC.137(76)): a constant rudder and the zig-zag.

A schedule is a callable ``(t, [x, y, ψ, u, v, r]) -> δ`` [rad] (:data:`RudderSchedule`), positive rudder turning the
ship to starboard (:data:`..manoeuvring.hull_forces.RUDDER_ANGLE_CONVENTION`), ψ the REP 103 heading
(docs/conventions.md). The two standard schedules are plain classes whose logic is one compiled function
(:func:`schedule_command`), so that a compiled integrator (:func:`ship_sim_ros.analysis.manoeuvres.simulate_mmg_3dof`)
can run them inside its loop from their :meth:`kernel_parameters`, with the same results as calling them.
:class:`RudderScheduleController` drives a :class:`~..manoeuvring.rudder.RudderForce` from a schedule in a
``Simulation``.
"""

from __future__ import annotations

from collections.abc import Callable

import numba
import numpy as np

from ..common.kinematics import SURGE_VELOCITY, SWAY_VELOCITY, YAW, YAW_RATE, X, Y
from ..manoeuvring.rudder import RudderForce

__all__ = ["RudderSchedule", "ConstantRudder", "constant_rudder", "ZigzagSchedule", "RudderScheduleController",
           "CONSTANT_SCHEDULE", "ZIGZAG_SCHEDULE", "schedule_command"]

RudderSchedule = Callable[[float, np.ndarray], float]
"""A rudder command [rad] from the time and the 3-DOF state ``[x, y, ψ, u, v, r]``."""

CONSTANT_SCHEDULE, ZIGZAG_SCHEDULE = 0, 1
"""The ``kind`` of :func:`schedule_command`: :class:`ConstantRudder` or :class:`ZigzagSchedule`."""


@numba.njit(cache=True)
def schedule_command(kind: int, parameters: tuple, side: float, t: float, heading: float) -> tuple[float, float]:
    """``(command, side)`` of a standard schedule at time t and heading ψ: ``kind`` :data:`CONSTANT_SCHEDULE` with
    ``parameters = (angle, t_execute, 0, 0)``, or :data:`ZIGZAG_SCHEDULE` with ``(rudder_angle, heading_deviation,
    initial_heading, t_execute)`` and the current side ±1."""
    if kind == CONSTANT_SCHEDULE:
        return (parameters[0] if t >= parameters[1] else 0.0), side
    if t < parameters[3]:
        return 0.0, side
    change = heading - parameters[2]
    if side > 0 and change <= -parameters[1]:
        side = -1.0
    elif side < 0 and change >= parameters[1]:
        side = 1.0
    return side * parameters[0], side


class ConstantRudder:
    """Command 0 before ``t_execute`` and ``angle`` after (a turning test; positive = starboard).

    A plain class (rather than a closure) so that a compiled integrator can read ``angle`` and ``t_execute``
    (:meth:`kernel_parameters`) and run the schedule inside its loop.
    """

    def __init__(self, angle: float, t_execute: float = 0.0) -> None:
        self.angle = angle
        self.t_execute = t_execute

    def __call__(self, t: float, state: np.ndarray) -> float:
        return schedule_command(CONSTANT_SCHEDULE, self.kernel_parameters(), 0.0, float(t), 0.0)[0]

    def kernel_parameters(self) -> tuple[float, float, float, float]:
        """The ``parameters`` of :func:`schedule_command` with kind :data:`CONSTANT_SCHEDULE`."""
        return float(self.angle), float(self.t_execute), 0.0, 0.0


def constant_rudder(angle: float, t_execute: float = 0.0) -> RudderSchedule:
    """Command 0 before ``t_execute`` and ``angle`` after (a turning test; positive = starboard)."""
    return ConstantRudder(angle, t_execute)


class ZigzagSchedule:
    """Zig-zag rudder commands: ±``rudder_angle`` switched when the heading change reaches ∓``heading_deviation``.

    Positive rudder turns to starboard, which under REP 103 decreases the heading; the command flips to port when
    ψ − ψ0 ≤ −heading_deviation and back to starboard when ψ − ψ0 ≥ +heading_deviation. The schedule keeps the
    current side (``side``, ±1) between calls; a compiled integrator runs the same logic (:func:`schedule_command`)
    and leaves ``side`` where the Python calls would have left it.

    Args:
        rudder_angle: |δ| [rad].
        heading_deviation: switching heading change [rad].
        initial_heading: ψ0 [rad].
        starboard_first: first rudder to starboard (else to port).
        t_execute: first execute [s].
    """

    def __init__(self, rudder_angle: float, heading_deviation: float, initial_heading: float = 0.0,
                 starboard_first: bool = True, t_execute: float = 0.0) -> None:
        self.rudder_angle = abs(float(rudder_angle))
        self.heading_deviation = abs(float(heading_deviation))
        self.initial_heading = float(initial_heading)
        self.t_execute = float(t_execute)
        self.side = 1.0 if starboard_first else -1.0

    def __call__(self, t: float, state: np.ndarray) -> float:
        command, self.side = schedule_command(ZIGZAG_SCHEDULE, self.kernel_parameters(), self.side, float(t),
                                              float(state[2]))
        return command

    def kernel_parameters(self) -> tuple[float, float, float, float]:
        """The ``parameters`` of :func:`schedule_command` with kind :data:`ZIGZAG_SCHEDULE`."""
        return float(self.rudder_angle), float(self.heading_deviation), float(self.initial_heading), float(
            self.t_execute)


class RudderScheduleController:
    """A ``Simulation`` controller that sets the rudder command from a :data:`RudderSchedule` once per step.

    The schedule sees ``[x, y, ψ, u, v, r]`` taken from the 12-state (REP 103; ψ the ENU yaw).
    """

    def __init__(self, schedule: RudderSchedule, rudder: RudderForce) -> None:
        self.schedule = schedule
        self.rudder = rudder

    def before_step(self, state: np.ndarray, t: float, dt: float) -> None:
        planar = np.array([state[X], state[Y], state[YAW], state[SURGE_VELOCITY], state[SWAY_VELOCITY],
                           state[YAW_RATE]])
        self.rudder.command = self.schedule(t, planar)
