"""The simulator's main loop, without ROS: stepping, pacing, lockstep, command timeouts, pause and reset.

:class:`SimulationLoop` advances a simulation with fixed RK4 steps and decides when each state is published; the
transport (the ROS node, or a test's fake) is a :class:`LoopPort`: it publishes the state and the clock, takes the
rudder commands waiting for it (they come back through :meth:`SimulationLoop.offer_command`), gives the executor
(services, parameters) its turn, and says when a shutdown was requested.

- Unlocked: one step at a time; each topic group is published at its own whole number of steps
  (:class:`.publication.PublicationSchedule`) and the clock after every step; each step waits for its deadline on
  the real-time :class:`.pacing.Schedule` (none in ``fast`` mode), and the command timeout policy applies once
  the last command is older than its timeout (:mod:`.command_timeout`).
- Lockstep: the state is published, the loop waits for its command (:class:`.lockstep.Lockstep`), then steps one
  control period (``steps_per_period`` steps, the rudder command held) and publishes the next state: the
  controller's group (:data:`.publication.CONTROL`) and the clock once per period, the other groups at the steps
  they are due, within the period too (each publication with the clock at its time).
- :meth:`~SimulationLoop.pause` holds the simulation at the current step (in lockstep at the end of the period being
  stepped), :meth:`~SimulationLoop.resume` restarts the schedule from there, and :meth:`~SimulationLoop.reset` puts
  back a copy of the initial simulation (every force model's memory starts over) at t = 0 and publishes it.
"""

from __future__ import annotations

import copy
import math
import os
import time
from collections import deque
from typing import Any, Protocol

import numpy as np

from ..physics.dynamics.rigid_body import SimulationDiverged
from .command_timeout import RudderCommand
from .lockstep import POLL_SLICE_S, Lockstep
from .pacing import Schedule, ServiceSlot, paced_wait
from .publication import ALL_GROUPS, CONTROL, GROUPS, PublicationSchedule

__all__ = ["SERVICE_INTERVAL_S", "LoopPort", "SimulationLoop", "stamp_nanoseconds"]

SERVICE_INTERVAL_S = 0.01
"""While stepping, the executor (services, parameters) gets a turn every this much wall time; rudder commands are
taken every step."""
RTF_WINDOW_S = 1.0
"""The measured real-time factor is that of the last this many wall seconds."""


def stamp_nanoseconds(t: float) -> int:
    """Sim time [s] as integer nanoseconds (the stamps of every message)."""
    return int(round(t * 1e9))


class LoopPort(Protocol):
    """What the loop needs of its transport."""

    def take_commands(self) -> int:
        """Hand every rudder command waiting now to :meth:`SimulationLoop.offer_command`; how many there were."""

    def wait_for_commands(self, timeout_s: float) -> bool:
        """Block until a rudder command is waiting, or ``timeout_s``; True if one is."""

    def executor_turn(self, timeout_s: float) -> None:
        """Serve what else is waiting (services, parameters), waiting at most ``timeout_s`` for it."""

    def publish_state(self, groups: frozenset[str]) -> None:
        """Publish the loop's current state, the topics of ``groups`` (:mod:`.publication`); raises
        SimulationDiverged rather than publish a non-finite one."""

    def publish_clock(self) -> None:
        """Publish the current sim time as the clock."""

    def stop_requested(self) -> bool:
        """Whether the loop should end (a signal)."""

    def info(self, text: str) -> None:
        """Log ``text``."""

    def warning(self, text: str, throttle_s: float = 0.0) -> None:
        """Log ``text`` as a warning, at most once per ``throttle_s`` wall seconds."""


class SimulationLoop:
    """A :class:`Simulation` (and its rudder, None without one) stepped for a :class:`LoopPort`.

    Args:
        simulation, rudder: what is stepped; a deep copy of both is kept for :meth:`reset`.
        port: the transport.
        schedule: the real-time schedule (its pace changes with :meth:`change_pace`).
        command: the rudder command and its timeout policy.
        lockstep_timeout_s: in lockstep, the wall time to wait for a state's command (0: forever); None: no lockstep.
        steps_per_period: in lockstep, the steps of one control period (the control group's steps).
        publication: the steps between publications of each topic group; None: every group at the control
            group's steps (every period in lockstep, every step unlocked).
        duration: stop advancing at this sim time (0: never) and hold the final state.
    """

    def __init__(self, simulation: Any, rudder: Any, port: LoopPort, *, schedule: Schedule, command: RudderCommand,
                 lockstep_timeout_s: float | None, steps_per_period: int = 1,
                 publication: PublicationSchedule | None = None, duration: float = 0.0) -> None:
        self.sim = simulation
        self.rudder = rudder
        self.port = port
        self.schedule = schedule
        self.command = command
        self.lockstep = Lockstep() if lockstep_timeout_s is not None else None
        self.lockstep_timeout_s = lockstep_timeout_s or 0.0
        self.steps_per_period = steps_per_period
        control_every = steps_per_period if lockstep_timeout_s is not None else 1
        every = dict(publication.every) if publication is not None else dict.fromkeys(GROUPS, control_every)
        if lockstep_timeout_s is not None:
            every[CONTROL] = steps_per_period  # the exchange: once per control period
        self.publication = PublicationSchedule(every)
        self.duration = duration
        self.service = ServiceSlot(SERVICE_INTERVAL_S)
        self.steps = 0
        self.published_states = 0
        self.step_cost_sum = 0.0
        self.step_time_total = 0.0
        """Wall time spent in the RK4 steps since the start [s] (the physics' share of the run)."""
        self.step_cost_count = 0
        self.forces_time: float | None = None
        """Sim time of the start of the last step, at which ``sim.last_forces`` were evaluated (None: no step)."""
        self.rtf_window: deque[tuple[float, float]] = deque()
        self.real_time_factor_measured = 0.0
        # The initial simulation is kept (with its rudder, which the copy shares) and copied again at each reset, so
        # that every force model's state (the radiation memory) starts over exactly.
        self._initial = copy.deepcopy((simulation, rudder))
        self.started = False
        self.paused = False
        self.generation = 0
        """Incremented by each reset: a loop iteration of an older generation drops what it had computed."""
        self.resets = 0
        self.pauses = 0
        self.hold_time: float | None = None
        """Lockstep: the end of the control period being stepped (a pause takes effect there), else None."""

    # -- commands, pace, services -------------------------------------------------------------------------------

    def offer_command(self, value: float, topic: str, *, stamp_ns: int | None = None,
                      received_wall_ns: int = 0) -> None:
        """A rudder command from ``topic`` (stamped with the state it answers, or received at ``received_wall_ns``).

        Non-finite values are rejected with a throttled warning; in lockstep only the command for the published
        state is taken (:class:`.lockstep.Lockstep`)."""
        if self.command.rejects(value):
            self.port.warning(f"rejected a non-finite {topic} ({value}); the rudder keeps its last command "
                              f"({self.command.rejected} rejected so far)", throttle_s=2.0)
            return
        if self.lockstep is not None:
            matched = (self.lockstep.offer_plain(value, received_wall_ns) if stamp_ns is None
                       else self.lockstep.offer_stamped(value, stamp_ns))
            if not matched:
                return
        if self.command.accept(value, self.sim.t):
            self.port.info(f"rudder commands resumed at t = {self.sim.t:.2f} s")

    def change_pace(self, factor: float) -> None:
        """``factor`` sim seconds per wall second (``inf``: fast) from now on."""
        if factor != self.schedule.factor:
            self.schedule.change(factor, time.monotonic(), self.sim.t)
            self.rtf_window.clear()

    def reset(self) -> float:
        """Back to the initial state at t = 0; published at once when running. Returns the sim time left."""
        left = self.sim.t
        self.sim, self.rudder = copy.deepcopy(self._initial)
        self.command.reset(self.rudder.command if self.rudder is not None else 0.0)
        self.forces_time = None
        self.step_cost_sum, self.step_cost_count = 0.0, 0
        self.rtf_window.clear()
        if self.lockstep is not None:
            self.lockstep.close()
        self.hold_time = None
        self.generation += 1
        self.resets += 1
        self.schedule.restart(time.monotonic(), self.sim.t)
        if self.started:
            self.port.publish_clock()
            if self.lockstep is not None:
                self.lockstep.open(stamp_nanoseconds(self.sim.t))
            self._publish_state(ALL_GROUPS)
        return left

    def pause(self) -> tuple[bool, str]:
        """Hold at the current step (in lockstep: at the end of the period being stepped); (done, message)."""
        hold = self.sim.t if self.hold_time is None else self.hold_time
        if self.paused:
            return False, f"already paused at t = {hold:.6f} s"
        self.paused = True
        self.pauses += 1
        return True, f"paused at t = {hold:.6f} s"

    def resume(self) -> tuple[bool, str]:
        """Go on from the held step, on a schedule that starts now; (done, message)."""
        if not self.paused:
            return False, f"not paused (running at t = {self.sim.t:.6f} s)"
        self.paused = False
        self.schedule.restart(time.monotonic(), self.sim.t)
        self.rtf_window.clear()
        return True, f"resumed at t = {self.sim.t:.6f} s"

    # -- stepping -----------------------------------------------------------------------------------------------

    def step(self) -> None:
        """One RK4 step with the current rudder command."""
        if self.rudder is not None:
            self.rudder.command = self.command.value
        start_time = self.sim.t
        began = time.perf_counter()
        try:
            self.sim.step()
        except SimulationDiverged:
            raise
        except (ArithmeticError, ValueError, IndexError) as error:
            # A non-finite intermediate RK4 stage can fail inside a force model before the step's own check.
            raise SimulationDiverged(f"simulation diverged at t = {start_time:.3f} s ({type(error).__name__} in the "
                                     f"force models: {error})") from None
        cost = time.perf_counter() - began
        self.step_cost_sum += cost
        self.step_time_total += cost
        self.step_cost_count += 1
        self.forces_time = start_time
        self.steps += 1

    def finished(self) -> bool:
        """Whether ``duration`` of sim time has been simulated."""
        return self.duration > 0.0 and self.sim.t >= self.duration - 0.5 * self.sim.dt

    def check_state(self) -> np.ndarray:
        """The current state; SimulationDiverged when it is not finite (nothing non-finite is published)."""
        state = self.sim.state
        if not np.all(np.isfinite(state)):
            raise SimulationDiverged(f"simulation diverged at t = {self.sim.t:.3f} s: non-finite state {state}")
        return state

    def performance(self) -> tuple[float | None, float | None]:
        """(sim seconds per wall second over the last :data:`RTF_WINDOW_S`, mean wall time of a step since the last
        call [s]); None for what cannot be told yet. Called at each publication."""
        now = time.monotonic()
        window = self.rtf_window
        window.append((now, self.sim.t))
        while len(window) > 2 and now - window[1][0] >= RTF_WINDOW_S:
            window.popleft()
        factor = None
        if len(window) >= 2 and now > window[0][0]:
            self.real_time_factor_measured = factor = (window[-1][1] - window[0][1]) / (now - window[0][0])
        cost = None
        if self.step_cost_count:
            cost = self.step_cost_sum / self.step_cost_count
            self.step_cost_sum, self.step_cost_count = 0.0, 0
        return factor, cost

    def summary(self) -> str:
        """One line of statistics for the log at exit."""
        text = (f"stopped at t = {self.sim.t:.3f} s after {self.steps} steps ({self.step_time_total:.3f} s of wall "
                f"time in them; {self.published_states} states published); commands accepted "
                f"{self.command.accepted}, rejected {self.command.rejected}")
        if self.lockstep is not None:
            text += "; " + self.lockstep.summary()
        schedule = self.schedule
        if schedule.paced or schedule.missed_deadlines or schedule.lag_restarts:
            text += f"; missed deadlines {schedule.missed_deadlines}, schedule restarts {schedule.lag_restarts}"
        if self.resets or self.pauses:
            text += f"; resets {self.resets}, pauses {self.pauses}"
        return text

    # -- the loop -----------------------------------------------------------------------------------------------

    def run(self) -> None:
        """Publish the first state, then step and publish until the port asks to stop."""
        port = self.port
        self.started = True
        self.schedule.restart(time.monotonic(), self.sim.t)
        port.publish_clock()
        self._publish(ALL_GROUPS, self.lockstep is not None)
        announced_finish = False
        while not port.stop_requested():
            if self.paused or self.finished():
                if self.finished() and not announced_finish:
                    announced_finish = True
                    port.info(f"reached duration_s = {self.duration:g} s; holding the final state")
                self.spin_for(POLL_SLICE_S)  # services, parameters and commands go on
                continue
            announced_finish = False
            generation = self.generation
            if self.lockstep is not None:
                if not self.wait_for_command(generation):
                    continue
            elif self.command.check_age(self.sim.t):
                action = ("centring the rudder" if self.command.centre_on_timeout
                          else f"holding {math.degrees(self.command.value):.2f}°")
                port.warning(f"no rudder command for {self.command.timeout_s:g} s of sim time at t = "
                             f"{self.sim.t:.2f} s: {action}")
            steps = self.steps_per_period if self.lockstep is not None else 1
            if self.lockstep is not None:
                self.hold_time = self.sim.t + steps * self.sim.dt
            for k in range(steps):
                self.step()
                self.wait_until_due(generation)
                if self.generation != generation:
                    break  # reset while waiting: this step belonged to the run before it
                due = self.publication.due(self.step_index())
                if self.lockstep is None:
                    port.publish_clock()
                    if due:
                        self._publish(due, False)
                elif k < steps - 1 and not self.finished() and due:
                    port.publish_clock()  # within the period: the groups due here, with their clock
                    self._publish(due, False)
                if self.finished():
                    break
            if self.generation != generation:
                continue
            self.hold_time = None
            if self.lockstep is not None:
                port.publish_clock()
                self._publish(self.publication.due(self.step_index()) | {CONTROL}, not self.finished())

    def _interrupted(self, generation: int) -> bool:
        return self.port.stop_requested() or self.paused or self.generation != generation

    def wait_for_command(self, generation: int) -> bool:
        """Lockstep: wait for the command for the state just published, or time out (the policy applies); True when
        the period may be stepped. False when a pause, a reset or a signal came first: the period stays open (a
        reset opened a new one), and the wait starts over (with a full timeout) when the loop comes back to it."""
        outcome = self.lockstep.wait(self.lockstep_timeout_s, self.poll, lambda: self._interrupted(generation))
        if outcome == "timeout":
            self.command.time_out()
            self.port.warning(f"lockstep: no command for t = {self.sim.t:.3f} s within {self.lockstep_timeout_s:g} "
                              f"s; {self.command.policy} ({self.lockstep.timeouts} timeouts so far)", throttle_s=2.0)
        return outcome != "interrupted"

    def wait_until_due(self, generation: int) -> None:
        """After a step: count a missed deadline (or restart a schedule too far behind), then take callbacks
        until the step's state is due on the (current) schedule. A pause or a reset ends the wait at once."""
        schedule = self.schedule
        lag = schedule.account(time.monotonic(), self.sim.t, self.sim.dt)
        if lag is not None:
            self.port.warning(f"{lag:.2f} s behind the real-time schedule at t = {self.sim.t:.2f} s: restarting the "
                              "schedule", throttle_s=5.0)
        while True:
            # The deadline is read again after every slice: a new pace (a parameter) applies within one slice.
            if schedule.paced:
                self.paced_slice(schedule.deadline(self.sim.t))
            else:
                self.poll(0.0)
            if self._interrupted(generation):
                return
            if not schedule.paced or schedule.deadline(self.sim.t) <= time.monotonic():
                return

    def poll(self, timeout: float) -> None:
        """The rudder commands waiting now, the executor when its turn is due (:data:`SERVICE_INTERVAL_S`); if no
        command was waiting, a wait of at most ``timeout`` for one (cut short by the executor's next turn).

        A command taken ends the poll: the lockstep command for a state often arrives while the simulator still
        publishes that state (to a recorder), and a wait after it lasted until the executor's next turn, up to
        :data:`SERVICE_INTERVAL_S` a step (the demo's closed loop ran 6.9x real time instead of 14x).
        """
        port = self.port
        if self.service.due():
            port.executor_turn(0.0)
        if port.take_commands() == 0 and timeout > 0.0 and port.wait_for_commands(min(timeout, self.service.left())):
            port.take_commands()

    def spin_for(self, seconds: float) -> None:
        """Take callbacks for ``seconds`` of wall time (0: only those ready now)."""
        end = time.monotonic() + seconds
        while not self.port.stop_requested():
            remaining = end - time.monotonic()
            if remaining <= 0.0:
                if seconds == 0.0:
                    self.port.executor_turn(0.0)
                return
            self.port.executor_turn(min(remaining, POLL_SLICE_S))

    def paced_slice(self, deadline: float) -> None:
        """One slice of the wait for ``deadline`` (monotonic wall time), as :func:`.pacing.paced_wait` says."""
        port = self.port
        action, seconds = paced_wait(deadline - time.monotonic(), self.service.overdue())
        if action == "turn":
            self.service.take()
            port.executor_turn(0.0)
        elif action == "block":
            port.take_commands()
            if port.wait_for_commands(min(seconds, POLL_SLICE_S)):
                port.take_commands()
        elif action == "spin":
            port.take_commands()
            while time.monotonic() < deadline:
                pass

    def step_index(self) -> int:
        """The steps from t = 0 to the current time (a reset starts them over)."""
        return round(self.sim.t / self.sim.dt)

    def _publish(self, groups: frozenset[str], open_period: bool) -> None:
        if open_period:
            self.lockstep.open(stamp_nanoseconds(self.sim.t))
        self._publish_state(groups)
        if self.schedule.paced:
            # The process woken to take the state often runs on this core, and the scheduler lets it wait until
            # the simulator blocks again, after the next step (at 100 Hz, p99 delivery 2.1 ms); handing the core
            # over now lets it take the state at once (p99 1.5 ms).
            os.sched_yield()

    def _publish_state(self, groups: frozenset[str]) -> None:
        self.port.publish_state(groups)
        self.published_states += 1
