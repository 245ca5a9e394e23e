"""The nodes' hot-loop helpers without ROS: when the executor gets its turn, and the frozen start-up garbage."""

from __future__ import annotations

import gc

import pytest

from ship_sim_ros.nodes.node_support import ServiceSlot, freeze_startup_garbage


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
