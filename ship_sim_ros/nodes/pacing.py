"""The simulator node's pacing, without ROS: how fast sim time runs against the wall clock, and when it changes.

A :class:`Schedule` maps sim time to wall-clock deadlines at a real-time factor (sim seconds per wall second;
``inf`` = as fast as possible). It is restarted, from the current sim time at the current wall time, whenever
the pace changes (``mode`` or ``real_time_factor`` set at runtime), after a pause, after a reset, or when the
simulation has fallen too far behind: the new pace applies from that moment on, and there is no burst of steps to
catch up on time that went by at another pace (or paused).
"""

from __future__ import annotations

import math

__all__ = ["MODES", "Schedule", "pace_factor"]

MODES = ("realtime", "fast", "rtf")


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
