"""The simulator's pacing without ROS: the pace of the modes, the real-time schedule and its accounting, the paced
wait and the executor's turn."""

from __future__ import annotations

import math

import pytest

from ship_sim_ros.runtime.pacing import (
    EXECUTOR_ROOM_S,
    MAX_LAG_S,
    MAX_TURN_DELAY_S,
    SPIN_MARGIN_S,
    Schedule,
    ServiceSlot,
    pace_factor,
    paced_wait,
)


class FakeClock:
    def __init__(self) -> None:
        self.now = 100.0

    def __call__(self) -> float:
        return self.now


def test_pace_factors_of_the_modes():
    assert pace_factor("realtime", 7.0) == 1.0
    assert pace_factor("rtf", 7.0) == 7.0
    assert math.isinf(pace_factor("fast", 7.0))
    with pytest.raises(ValueError, match="mode"):
        pace_factor("warp", 1.0)
    with pytest.raises(ValueError, match="real_time_factor"):
        pace_factor("rtf", 0.0)


def test_schedule_deadlines_follow_a_new_pace_from_the_change_on():
    schedule = Schedule(2.0, wall_now=100.0, sim_now=0.0)
    assert schedule.paced
    assert schedule.deadline(10.0) == pytest.approx(105.0)  # 10 s of sim time at 2x: 5 wall seconds
    assert schedule.step_wall(0.02) == pytest.approx(0.01)
    # At wall time 103 (sim t = 6 s) the factor becomes 0.5: t = 8 s is due 4 wall seconds later, not at 104.
    schedule.change(0.5, wall_now=103.0, sim_now=6.0)
    assert schedule.deadline(6.0) == pytest.approx(103.0)
    assert schedule.deadline(8.0) == pytest.approx(107.0)
    assert schedule.restarts == 1
    schedule.change(math.inf, wall_now=107.0, sim_now=8.0)  # fast: everything is due now
    assert not schedule.paced and schedule.deadline(1e6) == -math.inf and schedule.step_wall(0.02) == 0.0


def test_schedule_restart_after_a_pause_has_no_catch_up():
    """Resumed after 60 wall seconds of pause, the next step is due one step later, not 60 s in the past."""
    schedule = Schedule(1.0, wall_now=0.0, sim_now=0.0)
    assert schedule.deadline(5.0) == pytest.approx(5.0)
    schedule.restart(wall_now=65.0, sim_now=5.0)
    assert schedule.deadline(5.02) == pytest.approx(65.02)


def test_a_late_step_is_a_missed_deadline_and_a_far_late_one_restarts_the_schedule():
    schedule = Schedule(1.0, wall_now=0.0, sim_now=0.0)
    assert schedule.account(1.015, sim_t=1.0, dt=0.02) is None  # 15 ms late: within one step
    assert schedule.missed_deadlines == 0
    assert schedule.account(1.045, sim_t=1.02, dt=0.02) is None  # 25 ms late: more than a step
    assert schedule.missed_deadlines == 1 and schedule.lag_restarts == 0
    lag = schedule.account(1.04 + MAX_LAG_S + 0.1, sim_t=1.04, dt=0.02)
    assert lag == pytest.approx(MAX_LAG_S + 0.1) and schedule.lag_restarts == 1
    assert schedule.deadline(1.06) == pytest.approx(1.04 + MAX_LAG_S + 0.1 + 0.02)  # no burst to catch up
    fast = Schedule(math.inf, wall_now=0.0, sim_now=0.0)
    assert fast.account(1e6, sim_t=0.02, dt=0.02) is None and fast.missed_deadlines == 0


def test_the_executor_turn_is_due_at_once_then_every_interval():
    clock = FakeClock()
    slot = ServiceSlot(0.01, clock)
    assert slot.due()  # the first turn at once
    assert not slot.due()
    assert slot.left() == pytest.approx(0.01)
    clock.now += 0.004
    assert not slot.due()
    assert slot.left() == pytest.approx(0.006)
    clock.now += 0.006
    assert slot.left() == 0.0
    assert slot.due()
    assert slot.left() == pytest.approx(0.01)


def test_a_late_turn_counts_the_interval_from_when_it_was_taken():
    clock = FakeClock()
    slot = ServiceSlot(0.01, clock)
    slot.due()
    clock.now += 0.5  # the loop was busy: one turn now, not fifty to catch up
    assert slot.due()
    assert not slot.due()
    assert slot.left() == pytest.approx(0.01)


def test_a_paced_wait_takes_the_turn_where_there_is_room_blocks_then_polls_the_clock():
    assert paced_wait(0.0, 1.0) == ("due", 0.0)
    assert paced_wait(-0.001, -1.0) == ("due", 0.0)
    assert paced_wait(0.009, 0.0) == ("turn", 0.0)  # due, and room for it
    assert paced_wait(0.009, -0.001) == ("block", pytest.approx(0.009 - SPIN_MARGIN_S))
    assert paced_wait(EXECUTOR_ROOM_S / 2, 0.01) == ("block", pytest.approx(EXECUTOR_ROOM_S / 2 - SPIN_MARGIN_S))
    assert paced_wait(EXECUTOR_ROOM_S / 2, MAX_TURN_DELAY_S * 2) == ("turn", 0.0)  # never starved
    assert paced_wait(SPIN_MARGIN_S / 2, -1.0) == ("spin", SPIN_MARGIN_S / 2)


def test_a_turn_taken_elsewhere_counts_from_then():
    clock = FakeClock()
    slot = ServiceSlot(0.01, clock)
    assert slot.overdue() == 0.0
    slot.take()
    assert slot.overdue() == pytest.approx(-0.01)
    clock.now += 0.015
    assert slot.overdue() == pytest.approx(0.005)
