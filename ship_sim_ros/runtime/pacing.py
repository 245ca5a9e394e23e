"""The simulator's pacing, without ROS: how fast sim time runs against the wall clock, and when it changes.

A :class:`Schedule` maps sim time to wall-clock deadlines at a real-time factor (sim seconds per wall second;
``inf`` = as fast as possible). It is restarted, from the current sim time at the current wall time, whenever
the pace changes (``mode`` or ``real_time_factor`` set at runtime), after a pause, after a reset, or when the
simulation has fallen too far behind: the new pace applies from that moment on, and there is no burst of steps to
catch up on time that went by at another pace (or paused).

:func:`paced_wait` says how the node spends the wall time left before a deadline: the executor's turn (services,
parameters) while there is room for it, then a blocking wait on the rudder commands until just before the
deadline, and the last :data:`SPIN_MARGIN_S` polling the clock, so that the state goes out at its deadline and not
when the operating system next wakes the process (a sleep can end a scheduler tick late).

After each step, :meth:`Schedule.account` counts a missed deadline (the step's state went out more than one step's
wall time late) or, past :data:`MAX_LAG_S`, restarts the schedule. :class:`ServiceSlot` tells a hot loop when the
executor (services, parameters) is due a turn.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable

__all__ = ["EXECUTOR_ROOM_S", "MAX_LAG_S", "MAX_TURN_DELAY_S", "MODES", "SPIN_MARGIN_S", "Schedule", "ServiceSlot",
           "pace_factor", "paced_wait"]

MODES = ("realtime", "fast", "rtf")
MAX_LAG_S = 0.5
"""In paced modes, a simulation more than this far (wall seconds) behind its schedule restarts the schedule."""
SPIN_MARGIN_S = 0.0005
"""The last stretch before a deadline is spent polling the clock instead of blocking [s]."""
EXECUTOR_ROOM_S = 0.002
"""The executor's turn (about half a millisecond, more on a loaded machine) is taken only this far from a deadline."""
MAX_TURN_DELAY_S = 0.05
"""A turn that has waited this long for room is taken anyway: services and parameters are never starved."""


def paced_wait(remaining: float, turn_overdue: float) -> tuple[str, float]:
    """What to do with ``remaining`` wall seconds to the next deadline, the executor's turn due since
    ``turn_overdue`` seconds (negative: not due yet).

    Returns ``("due", 0)`` (the deadline has come), ``("turn", 0)`` (give the executor its turn now),
    ``("block", s)`` (wait on the commands for at most ``s``) or ``("spin", remaining)`` (poll the clock).
    """
    if remaining <= 0.0:
        return "due", 0.0
    if turn_overdue >= 0.0 and (remaining > EXECUTOR_ROOM_S or turn_overdue > MAX_TURN_DELAY_S):
        return "turn", 0.0
    if remaining > SPIN_MARGIN_S:
        return "block", remaining - SPIN_MARGIN_S
    return "spin", remaining


def pace_factor(mode: str, real_time_factor: float) -> float:
    """Sim seconds per wall second of ``mode``: 1 (``realtime``), ``inf`` (``fast``) or ``real_time_factor``."""
    if mode == "realtime":
        return 1.0
    if mode == "fast":
        return math.inf
    if mode == "rtf":
        if not (math.isfinite(real_time_factor) and real_time_factor > 0.0):
            raise ValueError(f"real_time_factor must be a positive number, got {real_time_factor!r}")
        return float(real_time_factor)
    raise ValueError(f"mode must be one of {', '.join(MODES)}, got {mode!r}")


class Schedule:
    """Wall-clock deadlines for sim times at ``factor`` sim seconds per wall second, from an origin.

    The state at sim time ``t`` is due at ``wall_origin + (t - sim_origin) / factor``; unpaced (``factor`` =
    ``inf``), everything is due at once.
    """

    def __init__(self, factor: float, wall_now: float, sim_now: float) -> None:
        self.factor = factor
        self.wall_origin = wall_now
        self.sim_origin = sim_now
        self.restarts = 0
        self.missed_deadlines = 0
        """Steps whose state was due more than one step's wall time before it was ready (see :meth:`account`)."""
        self.lag_restarts = 0
        """Restarts because the simulation fell more than :data:`MAX_LAG_S` behind (see :meth:`account`)."""

    @property
    def paced(self) -> bool:
        """Whether states wait for their wall-clock deadline (not ``fast``)."""
        return math.isfinite(self.factor)

    def deadline(self, sim_t: float) -> float:
        """Wall time at which the state at ``sim_t`` is due (``-inf`` when unpaced: due now)."""
        if not self.paced:
            return -math.inf
        return self.wall_origin + (sim_t - self.sim_origin) / self.factor

    def step_wall(self, dt: float) -> float:
        """Wall time one step of ``dt`` takes at this pace (0 unpaced)."""
        return dt / self.factor if self.paced else 0.0

    def restart(self, wall_now: float, sim_now: float) -> None:
        """Count deadlines from now: the state at ``sim_now`` is due at ``wall_now``."""
        self.wall_origin, self.sim_origin = wall_now, sim_now
        self.restarts += 1

    def change(self, factor: float, wall_now: float, sim_now: float) -> None:
        """A new pace from now on (the time already simulated keeps the deadlines it had)."""
        self.factor = factor
        self.restart(wall_now, sim_now)

    def account(self, wall_now: float, sim_t: float, dt: float) -> float | None:
        """A step to ``sim_t`` is done at ``wall_now``: count it as a missed deadline when its state is more than one
        step (``dt``) of wall time late, or restart the schedule from now when it is more than :data:`MAX_LAG_S`
        late (no burst of steps to catch up). Returns the lag [s] when it restarted, else None."""
        if not self.paced:
            return None
        lag = wall_now - self.deadline(sim_t)
        if lag > MAX_LAG_S:
            self.lag_restarts += 1
            self.restart(wall_now, sim_t)
            return lag
        if lag > self.step_wall(dt):
            self.missed_deadlines += 1
        return None


class ServiceSlot:
    """When a hot loop should hand the executor a turn (services, parameters): every ``interval_s`` of wall time."""

    def __init__(self, interval_s: float, clock: Callable[[], float] = time.monotonic) -> None:
        self.interval = interval_s
        self.clock = clock
        self.next = clock()

    def due(self) -> bool:
        """True (and the next turn scheduled) when a turn is due."""
        now = self.clock()
        if now < self.next:
            return False
        self.next = now + self.interval
        return True

    def left(self) -> float:
        """Wall time until the next turn [s] (0 when due)."""
        return max(0.0, self.next - self.clock())

    def overdue(self) -> float:
        """How long the next turn has been due [s] (negative: due in that much)."""
        return self.clock() - self.next

    def take(self) -> None:
        """A turn taken now: the next one an interval from now."""
        self.next = self.clock() + self.interval
