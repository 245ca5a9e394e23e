"""Which of the simulator's topic groups are published after a step: each group at its own rate, in sim time.

The groups (the topics of each are listed in :mod:`ship_sim_ros.nodes.simulator`):

- :data:`CONTROL`: what a controller reads (``odom``, ``heading``): at every lockstep exchange, one per control
  period, or at ``publish_rate_hz`` when not in lockstep;
- :data:`VIEWER`: ``pose``, ``twist``, ``rudder/angle`` and the wave topics (and the recorder's ``/tf``, composed
  from ``pose``) at ``viewer_rate_hz``;
- :data:`DIAGNOSTICS`: the per-force wrenches, the real-time factor and the step cost at ``diagnostics_rate_hz``.

The rates are in sim time, as a robotics simulator's sensor rates are (Gazebo's ``update_rate``): a log holds the
same messages at the same stamps whatever the pace of the run (real time, 40 times faster, or a paused and
resumed one), and a state is published at the stamps ``k/rate`` of every group. Rates in wall time would follow
what a live viewer can draw, but then a recorded run would depend on the machine's load.

Each group's period is a whole number of steps, and group ``g`` is due after the step that ends at step index
``n`` (t = n dt, counted from the start or the last reset) when ``n`` is a multiple of its steps.
"""

from __future__ import annotations

from collections.abc import Mapping

from ..physics.control.autopilot import control_steps

__all__ = ["ALL_GROUPS", "CONTROL", "DIAGNOSTICS", "GROUPS", "VIEWER", "PublicationSchedule", "steps_of_rate"]

CONTROL = "control"
VIEWER = "viewer"
DIAGNOSTICS = "diagnostics"
GROUPS = (CONTROL, VIEWER, DIAGNOSTICS)
ALL_GROUPS = frozenset(GROUPS)


def steps_of_rate(rate_hz: float, dt: float) -> int | None:
    """The steps of ``dt`` in one period ``1/rate_hz``; None when that is not a whole number of steps."""
    return control_steps(1.0 / rate_hz, dt)


class PublicationSchedule:
    """Every how many steps each group is published (``every``; a group left out: at every step)."""

    def __init__(self, every: Mapping[str, int] | None = None) -> None:
        self.every = {group: 1 for group in GROUPS}
        for group, steps in (every or {}).items():
            if group not in self.every:
                raise ValueError(f"unknown topic group {group!r}: expected one of {', '.join(GROUPS)}")
            if int(steps) != steps or steps < 1:
                raise ValueError(f"{group}: expected a whole number of steps >= 1, found {steps!r}")
            self.every[group] = int(steps)

    def due(self, step_index: int) -> frozenset[str]:
        """The groups due after the step that ends at ``step_index`` (t = step_index dt)."""
        return frozenset(group for group, steps in self.every.items() if step_index % steps == 0)
