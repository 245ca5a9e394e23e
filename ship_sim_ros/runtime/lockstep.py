"""The simulator's lockstep hand-shake, without ROS: which received command answers the published state.

In lockstep the simulator publishes the state stamped t_k, then waits (``lockstep_timeout_s`` of wall time) for
the command for that control period, which is either

- a stamped command (``rudder/command_stamped``) whose stamp equals t_k (exact; late answers to earlier states
  are dropped), or
- the first plain command (``rudder/command``, no stamp) received after the publication of state k (commands
  received earlier answer an earlier state and are dropped).

It then sets the rudder command, advances ``control_period_s`` (a whole number of steps, :func:`control_steps`)
and publishes state k+1. After a timeout the command timeout policy applies to that period
(:mod:`.command_timeout`).
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable

from ..physics.control.autopilot import control_steps

__all__ = ["POLL_SLICE_S", "Lockstep", "control_steps"]

POLL_SLICE_S = 0.05
"""Longest single poll while waiting for a command, so that an interruption (a signal) is seen promptly."""


class Lockstep:
    """The matching of commands to the published state, with its accounting (dropped commands, timeouts, the
    round trip from a state's publication to its command's arrival).

    ``wall_clock_ns`` is the clock of the publication and reception times (the middleware's reception stamps are
    system time, hence :func:`time.time_ns`).
    """

    def __init__(self, wall_clock_ns: Callable[[], int] = time.time_ns) -> None:
        self.wall_clock_ns = wall_clock_ns
        self.period_stamp_ns: int | None = None
        self.published_wall_ns = 0
        self.command: float | None = None
        self.dropped = 0
        self.timeouts = 0
        self.round_trips = 0
        self.round_trip_sum_ns = 0
        self.round_trip_max_ns = 0

    def open(self, stamp_ns: int, published_wall_ns: int | None = None) -> None:
        """State ``stamp_ns`` is being published now (at ``published_wall_ns``; None: now): wait for its command."""
        self.period_stamp_ns = stamp_ns
        self.published_wall_ns = self.wall_clock_ns() if published_wall_ns is None else published_wall_ns
        self.command = None

    def close(self) -> None:
        """The period's command has been used (or timed out)."""
        self.period_stamp_ns = None

    def offer_plain(self, value: float, received_wall_ns: int) -> bool:
        """A plain command received at ``received_wall_ns`` (0: unknown); True if it is the period's command."""
        if self.period_stamp_ns is None or self.command is not None:
            self.dropped += 1
            return False
        if received_wall_ns and received_wall_ns < self.published_wall_ns:
            self.dropped += 1
            return False
        self.command = value
        self._count_round_trip()
        return True

    def offer_stamped(self, value: float, stamp_ns: int) -> bool:
        """A stamped command; True if it answers the state now waiting for its command."""
        if self.period_stamp_ns is None or self.command is not None or stamp_ns != self.period_stamp_ns:
            self.dropped += 1
            return False
        self.command = value
        self._count_round_trip()
        return True

    def _count_round_trip(self) -> None:
        """Wall time from the state's publication to its command's arrival here (the lockstep round trip)."""
        if self.published_wall_ns:
            elapsed = self.wall_clock_ns() - self.published_wall_ns
            self.round_trips += 1
            self.round_trip_sum_ns += elapsed
            self.round_trip_max_ns = max(self.round_trip_max_ns, elapsed)

    def wait(self, timeout_s: float, poll: Callable[[float], None], interrupted: Callable[[], bool],
             clock: Callable[[], float] = time.monotonic) -> str:
        """Wait for the open period's command: ``poll(seconds)`` takes the commands that arrive within at most that
        wall time (they come back through :meth:`offer_plain` and :meth:`offer_stamped`).

        Returns ``"command"``, ``"timeout"`` (after ``timeout_s`` of wall time, 0 = never; counted in
        :attr:`timeouts`; the period is closed in both cases) or ``"interrupted"`` when ``interrupted()`` (a pause,
        a reset, a signal) came first: then the period stays open, and a new wait starts with a full timeout.
        ``interrupted`` is asked before the command: a pause taken in the same poll as the command comes first.
        """
        end = clock() + timeout_s if timeout_s > 0 else math.inf
        while True:
            if interrupted():
                return "interrupted"
            if self.command is not None:
                outcome = "command"
                break
            remaining = end - clock()
            if remaining <= 0.0:
                self.timeouts += 1
                outcome = "timeout"
                break
            poll(min(remaining, POLL_SLICE_S))
        self.close()
        return outcome

    def summary(self) -> str:
        """The lockstep statistics for the log at exit."""
        text = f"lockstep timeouts {self.timeouts}, commands dropped {self.dropped}"
        if self.round_trips:
            text += (f"; round trip mean {self.round_trip_sum_ns / self.round_trips / 1e6:.3f} ms, max "
                     f"{self.round_trip_max_ns / 1e6:.3f} ms")
        return text
