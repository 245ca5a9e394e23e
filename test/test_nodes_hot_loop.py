"""The nodes' hot-loop helpers without ROS: the executor's turn, the paced wait, the frozen start-up garbage."""

from __future__ import annotations

import gc

import pytest

from ship_sim_ros.nodes.node_support import ServiceSlot, freeze_startup_garbage
from ship_sim_ros.runtime.pacing import EXECUTOR_ROOM_S, MAX_TURN_DELAY_S, SPIN_MARGIN_S, paced_wait


class FakeClock:
    def __init__(self) -> None:
        self.now = 100.0

    def __call__(self) -> float:
        return self.now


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


def test_freezing_moves_what_is_alive_out_of_the_collections():
    kept = [[index] for index in range(1000)]
    try:
        freeze_startup_garbage()
        assert gc.get_freeze_count() >= len(kept)
    finally:
        gc.unfreeze()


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
