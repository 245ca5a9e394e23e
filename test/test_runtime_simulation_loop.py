"""The simulator's loop without ROS: lockstep stepping, the command timeout policy, the poll and reset, on a fake
transport and a one-line simulation (x' = rudder command)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from ship_sim_ros.runtime.command_timeout import RudderCommand
from ship_sim_ros.runtime.pacing import Schedule, ServiceSlot
from ship_sim_ros.runtime.publication import ALL_GROUPS, CONTROL, DIAGNOSTICS, VIEWER, PublicationSchedule
from ship_sim_ros.runtime.simulation_loop import SimulationLoop, stamp_nanoseconds

DT = 0.02


class Rudder:
    def __init__(self, command: float) -> None:
        self.command = command
        self.angle = command


class Drift:
    """x' = the rudder command, Euler steps: each state tells which commands were used."""

    def __init__(self, rudder: Rudder) -> None:
        self.rudder, self.t, self.dt = rudder, 0.0, DT
        self.state = np.zeros(12)
        self.last_forces: dict = {}

    def step(self) -> None:
        self.state[0] += self.dt * self.rudder.command
        self.t += self.dt


class Port:
    """A transport whose controller answers each published state (``answer(state)``; None: never) at once."""

    def __init__(self, answer=None) -> None:
        self.answer = answer
        self.loop: SimulationLoop | None = None
        self.published: list[tuple[float, np.ndarray]] = []
        self.groups: list[frozenset[str]] = []
        self.clocks: list[float] = []
        self.pending: list[tuple[float, int]] = []
        self.warnings: list[str] = []

    def publish_state(self, groups: frozenset[str] = ALL_GROUPS) -> None:
        sim = self.loop.sim
        self.groups.append(groups)
        if CONTROL not in groups:
            return
        self.published.append((sim.t, self.loop.check_state().copy()))
        if self.answer is not None:
            self.pending.append((self.answer(sim.state), stamp_nanoseconds(sim.t)))

    def take_commands(self) -> int:
        taken, self.pending = self.pending, []
        for value, stamp in taken:
            self.loop.offer_command(value, "rudder/command_stamped", stamp_ns=stamp)
        return len(taken)

    def wait_for_commands(self, timeout_s: float) -> bool:
        return bool(self.pending)

    def executor_turn(self, timeout_s: float) -> None:
        pass

    def publish_clock(self) -> None:
        self.clocks.append(self.loop.sim.t)

    def stop_requested(self) -> bool:
        return self.loop.finished()

    def info(self, text: str) -> None:
        pass

    def warning(self, text: str, throttle_s: float = 0.0) -> None:
        self.warnings.append(text)


def make_loop(port: Port, *, lockstep_timeout_s: float | None, steps_per_period: int = 1, duration: float = 0.2,
              policy: str = "hold", command_timeout_s: float = 1.0, initial: float = 0.3,
              publication: PublicationSchedule | None = None) -> SimulationLoop:
    rudder = Rudder(initial)
    loop = SimulationLoop(Drift(rudder), rudder, port, schedule=Schedule(math.inf, 0.0, 0.0),
                          command=RudderCommand(initial, command_timeout_s, policy),
                          lockstep_timeout_s=lockstep_timeout_s, steps_per_period=steps_per_period,
                          publication=publication, duration=duration)
    port.loop = loop
    return loop


def law(state: np.ndarray) -> float:
    return 0.1 - 0.5 * float(state[0])


def test_lockstep_steps_each_period_with_the_command_for_its_state():
    """Bit for bit the offline loop: command from the state, then a control period of steps."""
    port = Port(law)
    loop = make_loop(port, lockstep_timeout_s=1.0, steps_per_period=2)
    loop.run()
    offline = Drift(Rudder(0.0))
    expected = [(offline.t, offline.state.copy())]
    while offline.t < 0.2 - 0.5 * DT:
        offline.rudder.command = law(offline.state)
        for _ in range(2):
            offline.step()
        expected.append((offline.t, offline.state.copy()))
    assert len(port.published) == len(expected) == 6
    for (t, state), (t_offline, state_offline) in zip(port.published, expected):
        assert t == t_offline and np.array_equal(state, state_offline)
    assert loop.lockstep.timeouts == 0 and loop.lockstep.dropped == 0 and loop.command.accepted == 5
    assert "lockstep timeouts 0, commands dropped 0" in loop.summary()


def test_each_topic_group_goes_out_at_its_own_steps_and_the_exchange_once_per_period():
    """Lockstep, a period of 4 steps: the controller's group (and its command) once per period, the viewer group
    every 2 steps (within the period too), diagnostics every 8; each publication with the clock at its time; the
    trajectory is still the offline one with the command held for the period."""
    port = Port(law)
    loop = make_loop(port, lockstep_timeout_s=1.0, steps_per_period=4, duration=0.32,
                     publication=PublicationSchedule({VIEWER: 2, DIAGNOSTICS: 8}))
    loop.run()
    indices = [round(t / DT) for t in port.clocks]
    assert indices == list(range(0, 17, 2))  # a clock at each publication, none between them
    assert [sorted(g) for g in port.groups] == [sorted(ALL_GROUPS)] + [
        sorted({VIEWER} | ({CONTROL} if n % 4 == 0 else set()) | ({DIAGNOSTICS} if n % 8 == 0 else set()))
        for n in range(2, 17, 2)]
    offline = Drift(Rudder(0.0))
    for _ in range(4):
        offline.rudder.command = law(offline.state)
        for _ in range(4):
            offline.step()
    assert np.array_equal(port.published[-1][1], offline.state) and loop.command.accepted == 4


def test_unlocked_each_group_at_its_steps_and_the_clock_after_every_step():
    port = Port()
    loop = make_loop(port, lockstep_timeout_s=None, duration=0.2,
                     publication=PublicationSchedule({CONTROL: 1, VIEWER: 2, DIAGNOSTICS: 5}))
    loop.run()
    assert len(port.clocks) == 11
    counts = {g: sum(g in groups for groups in port.groups) for g in (CONTROL, VIEWER, DIAGNOSTICS)}
    assert counts == {CONTROL: 11, VIEWER: 6, DIAGNOSTICS: 3}


def test_a_lockstep_timeout_applies_the_policy_to_the_period():
    port = Port(answer=None)  # no controller answers
    loop = make_loop(port, lockstep_timeout_s=0.001, duration=0.06, policy="centre", initial=0.3)
    loop.run()
    assert loop.lockstep.timeouts == 3 and loop.sim.state[0] == 0.0  # every period stepped at midships
    assert "lockstep: no command for t = 0.000 s within 0.001 s; centre (1 timeouts so far)" in port.warnings


def test_unlocked_the_rudder_centres_once_the_last_command_is_too_old():
    port = Port()
    loop = make_loop(port, lockstep_timeout_s=None, duration=0.2, policy="centre", command_timeout_s=0.05)
    loop.offer_command(0.5, "rudder/command")
    loop.run()
    # 0.5 for the steps from t = 0, 0.02 and 0.04; at t = 0.06 it is 0.06 s old (more than 0.05): midships.
    assert loop.sim.state[0] == pytest.approx(0.5 * 3 * DT)
    assert any(w.startswith("no rudder command for 0.05 s of sim time at t = 0.06 s: centring") for w in port.warnings)


def test_non_finite_commands_are_rejected():
    port = Port()
    loop = make_loop(port, lockstep_timeout_s=None)
    loop.offer_command(math.nan, "rudder/command")
    assert loop.command.value == 0.3 and loop.command.rejected == 1
    assert port.warnings[0].startswith("rejected a non-finite rudder/command (nan)")


def test_a_reset_goes_back_to_the_initial_state_and_publishes_it():
    port = Port(law)
    loop = make_loop(port, lockstep_timeout_s=1.0)
    loop.run()
    assert loop.sim.t > 0.0
    loop.reset()
    assert loop.sim.t == 0.0 and not loop.sim.state.any() and loop.rudder.command == 0.3
    assert port.published[-1][0] == 0.0 and loop.generation == 1
    assert loop.lockstep.period_stamp_ns == 0  # the initial state waits for its command again


def test_a_poll_that_takes_a_command_does_not_wait_for_another():
    """The lockstep command for a state often arrives while the simulator still publishes that state; a poll that
    took it must return at once, not wait on until the executor's next turn (the demo's loop ran at 6.9x instead of
    14x real time). A poll that took nothing waits, at most ``timeout``, for one."""

    class Commands(Port):
        def __init__(self, waiting: int) -> None:
            super().__init__()
            self.waiting, self.waits = waiting, []

        def take_commands(self) -> int:
            taken, self.waiting = self.waiting, 0
            return taken

        def wait_for_commands(self, timeout: float) -> bool:
            self.waits.append(timeout)
            return False

    loop = make_loop(Port(), lockstep_timeout_s=1.0)
    loop.service = ServiceSlot(3600.0)
    loop.service.take()  # the executor's turn is an hour away: it plays no part
    for waiting, expected_waits in ((1, 0), (0, 1)):
        loop.port = Commands(waiting)
        loop.poll(0.5)
        assert len(loop.port.waits) == expected_waits
    assert loop.port.waits[0] == pytest.approx(0.5)
