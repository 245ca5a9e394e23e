"""The simulator's rudder command and its timeout policy, without ROS.

A command is accepted when finite (NaN and inf are rejected and counted; the rudder keeps its last command). Once
``timeout_s`` of sim time has passed without a command (0: never), the policy applies: ``hold`` keeps the last
command, ``centre`` sets it to midships (0). The next accepted command ends the timeout. In lockstep the policy
applies to each control period whose command did not come in time (:mod:`.lockstep`).
"""

from __future__ import annotations

import math

__all__ = ["TIMEOUT_POLICIES", "RudderCommand"]

TIMEOUT_POLICIES = ("hold", "centre")


class RudderCommand:
    """The rudder command in use [rad], when it was last given (sim time), and the timeout policy.

    ``initial``: the command before any is received (the steering gear's own initial command).
    """

    def __init__(self, initial: float, timeout_s: float, policy: str) -> None:
        if policy not in TIMEOUT_POLICIES:
            raise ValueError(f"command timeout policy must be one of {', '.join(TIMEOUT_POLICIES)}, got {policy!r}")
        self.timeout_s = timeout_s
        self.centre_on_timeout = policy == "centre"
        self.policy = policy
        self.accepted = 0
        self.rejected = 0
        self.reset(initial)

    def reset(self, initial: float) -> None:
        """Back to ``initial``, as if no command had been received (the counters go on)."""
        self.value = initial
        self.last_time: float | None = None
        self.timed_out = False

    def rejects(self, value: float) -> bool:
        """True (and counted) when ``value`` is not finite: it is not a command."""
        if math.isfinite(value):
            return False
        self.rejected += 1
        return True

    def accept(self, value: float, t: float) -> bool:
        """``value`` is the command from sim time ``t`` on; True when it ends a timeout."""
        self.value = value
        self.accepted += 1
        self.last_time = t
        if self.timed_out:
            self.timed_out = False
            return True
        return False

    def time_out(self) -> None:
        """Apply the policy (hold: nothing changes; centre: midships)."""
        if self.centre_on_timeout:
            self.value = 0.0

    def check_age(self, t: float) -> bool:
        """At sim time ``t``: True when the last command has just become older than ``timeout_s`` (the policy is
        then applied, once, until the next command)."""
        if self.timeout_s <= 0.0 or self.last_time is None or self.timed_out:
            return False
        if t - self.last_time > self.timeout_s + 1e-9:
            self.timed_out = True
            self.time_out()
            return True
        return False
