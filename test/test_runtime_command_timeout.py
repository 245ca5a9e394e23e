"""The rudder command's timeout policy without ROS: hold or centre after ``command_timeout_s`` of sim time."""

from __future__ import annotations

import math

import pytest

from ship_sim_ros.runtime.command_timeout import RudderCommand


def test_centre_puts_the_rudder_midships_once_the_last_command_is_too_old():
    command = RudderCommand(0.0, timeout_s=0.5, policy="centre")
    command.accept(0.2, t=1.0)
    assert not command.check_age(1.5)  # exactly the timeout: not older than it yet
    assert command.value == 0.2
    assert command.check_age(1.52) and command.value == 0.0 and command.timed_out
    assert not command.check_age(2.0)  # applied once
    assert command.accept(-0.1, t=2.0)  # the next command ends the timeout
    assert command.value == -0.1 and not command.timed_out


def test_hold_keeps_the_last_command():
    command = RudderCommand(0.05, timeout_s=0.5, policy="hold")
    command.accept(0.2, t=0.0)
    assert command.check_age(1.0) and command.value == 0.2


def test_no_timeout_before_the_first_command_nor_with_a_zero_timeout():
    assert not RudderCommand(0.0, timeout_s=0.5, policy="centre").check_age(100.0)
    command = RudderCommand(0.0, timeout_s=0.0, policy="centre")
    command.accept(0.2, t=0.0)
    assert not command.check_age(100.0) and command.value == 0.2


def test_non_finite_commands_are_rejected_and_counted():
    command = RudderCommand(0.1, timeout_s=1.0, policy="hold")
    assert command.rejects(math.nan) and command.rejects(math.inf) and not command.rejects(0.3)
    assert command.rejected == 2 and command.value == 0.1


def test_a_reset_forgets_the_commands_but_keeps_the_counts():
    command = RudderCommand(0.1, timeout_s=0.5, policy="centre")
    command.accept(0.3, t=1.0)
    command.check_age(2.0)
    command.reset(0.1)
    assert (command.value, command.last_time, command.timed_out, command.accepted) == (0.1, None, False, 1)


def test_an_unknown_policy_is_refused():
    with pytest.raises(ValueError, match="hold, centre"):
        RudderCommand(0.0, timeout_s=1.0, policy="drift")
