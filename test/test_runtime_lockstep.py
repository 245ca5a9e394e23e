"""The lockstep hand-shake without ROS: which command answers the published state, timeouts, the round trip."""

from __future__ import annotations

import pytest

from ship_sim_ros.runtime.lockstep import Lockstep, control_steps


class FakeClock:
    """A wall clock that moves only when told to."""

    def __init__(self, now: float = 0.0) -> None:
        self.now = now

    def __call__(self) -> float:
        return self.now


def test_lockstep_matching_rules():
    """Which received command is the command for the state just published (README, "Lockstep")."""
    lockstep = Lockstep()
    assert not lockstep.offer_plain(0.1, received_wall_ns=5)  # no state is waiting: dropped
    lockstep.open(stamp_ns=40_000_000, published_wall_ns=1_000)
    assert not lockstep.offer_plain(0.1, received_wall_ns=999)  # received before the state was published
    assert not lockstep.offer_stamped(0.2, stamp_ns=20_000_000)  # a late answer to the previous state
    assert lockstep.offer_stamped(0.3, stamp_ns=40_000_000) and lockstep.command == 0.3
    assert not lockstep.offer_plain(0.4, received_wall_ns=2_000)  # the period has its command already
    lockstep.close()
    lockstep.open(stamp_ns=60_000_000, published_wall_ns=3_000)
    assert lockstep.offer_plain(0.5, received_wall_ns=3_001) and lockstep.command == 0.5
    assert lockstep.dropped == 4


def test_the_round_trip_runs_from_the_publication_to_the_command():
    wall_ns = FakeClock(1_000_000)
    lockstep = Lockstep(wall_clock_ns=wall_ns)
    for delay_ns in (2_000_000, 4_000_000):
        lockstep.open(stamp_ns=wall_ns.now)  # published now
        wall_ns.now += delay_ns
        assert lockstep.offer_stamped(0.1, stamp_ns=wall_ns.now - delay_ns)
        lockstep.close()
    assert (lockstep.round_trips, lockstep.round_trip_sum_ns, lockstep.round_trip_max_ns) == (2, 6_000_000, 4_000_000)
    assert "round trip mean 3.000 ms, max 4.000 ms" in lockstep.summary()


def test_a_wait_ends_with_the_command_that_a_poll_brings():
    lockstep, clock = Lockstep(), FakeClock()
    lockstep.open(stamp_ns=20_000_000)
    polls: list[float] = []

    def poll(seconds: float) -> None:
        polls.append(seconds)
        clock.now += seconds
        if len(polls) == 3:
            lockstep.offer_stamped(-0.2, stamp_ns=20_000_000)

    assert lockstep.wait(1.0, poll, lambda: False, clock) == "command"
    assert lockstep.command == -0.2 and lockstep.timeouts == 0 and lockstep.period_stamp_ns is None
    assert polls == [0.05, 0.05, 0.05]  # short polls: a signal is seen promptly


def test_a_wait_times_out_after_its_wall_time_and_closes_the_period():
    lockstep, clock = Lockstep(), FakeClock()
    lockstep.open(stamp_ns=20_000_000)

    def poll(seconds: float) -> None:
        clock.now += seconds

    assert lockstep.wait(0.12, poll, lambda: False, clock) == "timeout"
    assert clock.now == pytest.approx(0.12) and lockstep.timeouts == 1
    assert not lockstep.offer_stamped(0.1, stamp_ns=20_000_000)  # too late: the period is closed


def test_an_interruption_comes_before_a_command_of_the_same_poll_and_keeps_the_period_open():
    lockstep, clock = Lockstep(), FakeClock()
    lockstep.open(stamp_ns=20_000_000)
    paused = []

    def poll(seconds: float) -> None:  # a pause request and the command arrive in the same poll
        lockstep.offer_stamped(0.3, stamp_ns=20_000_000)
        paused.append(True)

    assert lockstep.wait(0.0, poll, lambda: bool(paused), clock) == "interrupted"
    assert lockstep.period_stamp_ns == 20_000_000 and lockstep.command == 0.3


@pytest.mark.parametrize(("period", "dt", "steps"), [(0.1, 0.02, 5), (0.02, 0.02, 1), (0.3, 0.1, 3),
                                                     (0.05, 0.02, None), (0.01, 0.02, None)])
def test_a_control_period_is_a_whole_number_of_steps(period, dt, steps):
    assert control_steps(period, dt) == steps
