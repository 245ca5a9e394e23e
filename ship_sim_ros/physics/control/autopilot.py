"""Heading autopilot of Koskinen (2012, §4.3.1, eq. 12), in REP 103 axes, with an optional integral term.

The thesis writes, in the manoeuvring model's axes (yaw positive to starboard) with a positive rudder angle
turning the ship to starboard:

    δ = −c1 ψ_mmg − c2 r_mmg.

Here the heading and yaw rate are REP 103 (ψ positive bow to port, docs/conventions.md) and the rudder angle keeps
the MMG sign (positive = starboard turn; :data:`..manoeuvring.hull_forces.RUDDER_ANGLE_CONVENTION`). With
ψ_mmg − ψ_ref,mmg = −(ψ − ψ_ref) and r_mmg = −r the same law reads

    δ = c1 e + c2 r + c_i ∫ e dt,        e = wrap(ψ − ψ_ref) ∈ [−π, π):

a ship whose bow is to port of the reference (e > 0) or swinging to port (r > 0) gets starboard rudder (δ > 0),
which turns it back. The error is wrapped so that the shorter way round is taken. Defaults are the thesis's test
gains c1 = 0.88 and c2 = 0.85 s (Appendix B, test 2) and no integral action.

Anti-windup: the integral state is clamped so that ``|c_i ∫e| ≤ integral_limit``, and it is not advanced while the
output is saturated in the direction the error would push it (conditional integration).
"""

from __future__ import annotations

import math

from ..common.kinematics import YAW, YAW_RATE, wrap_angle
from ..vessel.manoeuvring_data import DEFAULT_MAX_RUDDER_ANGLE

__all__ = ["HeadingAutopilot", "AutopilotController", "control_steps"]


def control_steps(period: float, dt: float) -> int | None:
    """``period/dt`` when it is a whole number of steps (within round-off), else None."""
    count = round(period / dt)
    if count >= 1 and abs(count * dt - period) <= 1e-9 * max(period, dt):
        return int(count)
    return None


class HeadingAutopilot:
    """PD(+I) heading autopilot returning a rudder command (positive = starboard turn).

    Args:
        c1: heading gain [rad of rudder per rad of heading error] (0.88, thesis).
        c2: yaw-rate gain [s] (0.85, thesis).
        ci: integral gain [1/s] (0: off).
        heading_reference: ψ_ref, REP 103 [rad].
        max_rudder: output saturation [rad] (35°).
        integral_limit: bound on the integral contribution ``|c_i ∫e|`` [rad]; default ``max_rudder``.
    """

    def __init__(self, c1: float = 0.88, c2: float = 0.85, ci: float = 0.0, heading_reference: float = 0.0,
                 max_rudder: float = DEFAULT_MAX_RUDDER_ANGLE, integral_limit: float | None = None) -> None:
        if not max_rudder > 0:
            raise ValueError(f"max_rudder must be positive, found {max_rudder}")
        self.c1 = float(c1)
        self.c2 = float(c2)
        self.ci = float(ci)
        self.heading_reference = float(heading_reference)
        self.max_rudder = float(max_rudder)
        self.integral_limit = self.max_rudder if integral_limit is None else float(integral_limit)
        if self.integral_limit < 0:
            raise ValueError(f"integral_limit must be non-negative, found {self.integral_limit}")
        self.integral = 0.0

    def reset(self) -> None:
        """Clear the integral state."""
        self.integral = 0.0

    def error(self, heading: float) -> float:
        """Wrapped heading error ``e = ψ − ψ_ref`` in [−π, π) [rad]."""
        return float(wrap_angle(heading - self.heading_reference))

    @property
    def integral_term(self) -> float:
        """The integral contribution ``c_i ∫e dt`` to the command [rad]."""
        return self.ci * self.integral

    def command(self, heading: float, yaw_rate: float, dt: float) -> float:
        """Rudder command [rad] for REP 103 heading ψ and yaw rate r, advancing the integral by ``dt`` [s]."""
        if dt < 0:
            raise ValueError(f"time step must be non-negative, found {dt}")
        e = self.error(heading)
        proportional = self.c1 * e + self.c2 * yaw_rate
        if self.ci != 0.0:
            trial = self.integral + e * dt
            bound = self.integral_limit / abs(self.ci)
            trial = min(max(trial, -bound), bound)
            unsaturated = proportional + self.ci * trial
            pushing_further = abs(unsaturated) > self.max_rudder and math.copysign(1.0, self.ci * e) == math.copysign(
                1.0, unsaturated)
            if not pushing_further:
                self.integral = trial
        output = proportional + self.integral_term
        return min(max(output, -self.max_rudder), self.max_rudder)


class AutopilotController:
    """Closes the loop in a ``Simulation``: at each control instant, the autopilot sets the rudder's command.

    ``target`` is anything with a ``command`` attribute [rad] (a ``RudderForce``). The autopilot sees
    the REP 103 heading ψ = ``state[YAW]`` and the body yaw rate r = ``state[YAW_RATE]``. It acts every
    ``steps_per_command`` steps (the steps of t = 0, n h, 2 n h, ...: a sampled controller at the rate 1/(n h)), is
    advanced by its period n h, and the command holds in between (a zero-order hold, as the steering gear of a ship
    receives it from an autopilot running at its own rate; the simulator node's lockstep does the same with a
    controller node).
    """

    def __init__(self, autopilot: HeadingAutopilot, target, steps_per_command: int = 1) -> None:
        if steps_per_command < 1:
            raise ValueError(f"steps_per_command must be a positive whole number, found {steps_per_command}")
        self.autopilot = autopilot
        self.target = target
        self.steps_per_command = int(steps_per_command)

    def before_step(self, state, t: float, dt: float) -> None:
        if round(t / dt) % self.steps_per_command == 0:
            self.target.command = self.autopilot.command(float(state[YAW]), float(state[YAW_RATE]),
                                                         self.steps_per_command * dt)
