"""``simulator``: the unified seakeeping-manoeuvring model as a ROS 2 node.

Usage (defaults in config/simulator.yaml)::

    ros2 run ship_sim_ros simulator --ros-args -r __ns:=/ship1 --params-file config/simulator.yaml \
        -p scenario:=config/scenarios/default.yaml -p mode:=fast

It builds the scenario's simulation (:func:`ship_sim_ros.io.scenario.build_simulation`, control mode forced to
``external``: the rudder follows ``rudder/command``) with the time step ``dt`` and integrates it with fixed RK4
steps, paced in ``realtime``, at ``real_time_factor`` (``rtf``) or as fast as possible (``fast``). Every message
is stamped with sim time (0 at the start). Topics are relative, so a namespace applies; ``/clock`` is absolute.

Published, every ``1/publish_rate_hz`` of sim time (a whole number of steps; in lockstep once per control period):

- ``pose`` (geometry_msgs/PoseStamped): G in the world frame (``world_frame_id``, ENU), attitude ZYX;
- ``twist`` (geometry_msgs/TwistStamped): body-frame velocities at G (``body_frame_id``, FLU);
- ``odom`` (nav_msgs/Odometry): the two above, twist in the child (body) frame;
- ``heading`` (std_msgs/Float64): ENU yaw ψ [rad], in [−π, π);
- ``wave/elevation`` (std_msgs/Float64): the incident wave elevation at G's horizontal position [m];
- ``wave/relative_direction`` (std_msgs/Float64): μ = β − ψ in [0, 2π) of the (mean) wave direction β
  (docs/conventions.md: 0 following, π head seas) [rad]; not in calm water;
- ``wave/encounter_period`` (std_msgs/Float64): 2π/|ω_e|, ω_e = ω − k (V·e_β) with the ship's velocity over
  ground V and the wave (peak) frequency ω [s]; not in calm water, nor while |ω_e| ≈ 0;
- ``rudder/angle`` (std_msgs/Float64): the actual rudder angle [rad] (positive = starboard turn), 5dof/6dof;
- ``wrench/<force model>`` (geometry_msgs/WrenchStamped, frame ``body_frame_id``): each force model's load about
  G at the start of the last step, stamped with that time (as the columns of ``ship-sim run``'s CSV);
- ``sim/real_time_factor`` and ``sim/step_cost_s`` (std_msgs/Float64): sim seconds per wall second over the last
  second, and the mean wall time of one RK4 step since the last publication [s];
- ``/clock`` (rosgraph_msgs/Clock) after every step, when ``publish_clock`` is true.

Subscribed: ``rudder/command`` (std_msgs/Float64, rad) and ``rudder/command_stamped`` (geometry_msgs/
Vector3Stamped, ``vector.x`` in rad, stamp = the state it answers). NaN and inf are rejected with a throttled
warning; the steering gear saturates and rate-limits the rest. Without a command for ``command_timeout_s`` of sim
time the rudder holds the last command (``hold``) or goes to midships (``centre``).

Services (std_srvs/srv/Trigger, relative names): ``reset`` puts the simulation back to the scenario's initial state
at t = 0 (the radiation memory restarts, the rudder and its command are back at their initial values) and publishes
that state at once; ``pause`` holds the simulation at the current step (the state of that step is the last one
published, sim time and ``/clock`` stop) until ``resume``. Each answers ``success`` and a message with the sim time;
pausing a paused simulation or resuming a running one answers ``success: false``.

Runtime parameters (``ros2 param set``): ``mode`` and ``real_time_factor`` change the pace from the next step on
(:mod:`.pacing`); a bad value is refused with the one-line reason; every other parameter is read-only.

Lockstep (``lockstep: true``): see :class:`Lockstep` and the README section "ROS 2 nodes". A diverging simulation
stops the node with a one-line error and exit status 1; nothing non-finite is ever published.
"""

from __future__ import annotations

import copy
import fnmatch
import math
import os
import sys
import time
from collections import deque
from dataclasses import replace
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from ..io.config import ConfigError, resolve_config_path
from ..physics.common.kinematics import rotation_matrix
from ..physics.dynamics.rigid_body import SimulationDiverged
from ..physics.sea.waves import wavenumber
from ..runtime.pacing import MODES, Schedule, pace_factor, paced_wait
from .live_view import LIVE_VIEW_PARAMETERS, LiveView
from .node_support import (
    Param,
    ParameterError,
    ServiceSlot,
    ShutdownSignals,
    SubscriptionWaiter,
    declare_parameters,
    freeze_startup_garbage,
    run_main,
    warn_unknown_parameters,
    watch_parameters,
)
from .process_exit import exit_now

if TYPE_CHECKING:
    from ..io.scenario import ScenarioSimulation

__all__ = ["MODES", "PARAMETERS", "Lockstep", "SimulatorNode", "main", "quaternion_from_euler", "stamp_nanoseconds",
           "time_message", "wrap_heading"]

PROGRAM = "simulator"
STATE_QOS_DEPTH = 1000
"""History depth of the reliable state publishers. In ``fast`` mode a run publishes thousands of states a second;
a reliable reader that falls behind (a recorder, a test probe on a loaded machine) still gets every one of the
last ``STATE_QOS_DEPTH`` unacknowledged states, where a depth of 10 let the writer overwrite them."""
TIMEOUT_POLICIES = ("hold", "centre")
MAX_LAG_S = 0.5
"""In paced modes, a simulation more than this far (wall seconds) behind its schedule restarts the schedule."""
SPIN_SLICE_S = 0.05
"""Longest single wait, so that a SIGINT or SIGTERM is seen promptly."""
SERVICE_INTERVAL_S = 0.01
"""While stepping, the executor (services, parameters) gets a turn every this much wall time; rudder commands are
taken directly from their subscriptions (:class:`SubscriptionWaiter`) every step."""
MATCH_GRACE_S = 2.0
"""Lockstep start: how long to wait, once a controller is there, for every subscriber in the graph to match."""
MAX_DT_S = 1.0
"""Largest RK4 step accepted [s]: the models' periods (roll, encounter) are seconds long."""
MAX_REAL_TIME_FACTOR = 1000.0
"""Largest ``real_time_factor`` accepted; beyond that, ``mode: fast`` says what is meant."""

PARAMETERS: tuple[Param, ...] = (
    Param("scenario", "str", "scenarios/default.yaml", "scenario YAML file (absolute, relative to the working "
          "folder, or under config/)"),
    Param("dt", "float", 0.02, "RK4 time step; replaces the scenario's time_step_s [s]", exclusive_minimum=0.0,
          maximum=MAX_DT_S),
    Param("publish_rate_hz", "float", 50.0, "state publication rate in sim time [Hz]", exclusive_minimum=0.0),
    Param("mode", "str", "realtime", "pacing: realtime, fast (as fast as possible) or rtf (real_time_factor)",
          choices=MODES, dynamic=True),
    Param("real_time_factor", "float", 1.0, "sim seconds per wall second in mode rtf", exclusive_minimum=0.0,
          maximum=MAX_REAL_TIME_FACTOR, dynamic=True),
    Param("lockstep", "bool", False, "advance only when the command for the published state has arrived"),
    Param("lockstep_timeout_s", "float", 1.0, "lockstep: wall time to wait for a command; 0 = forever [s]",
          minimum=0.0),
    Param("control_period_s", "float", 0.0, "lockstep: sim time between published states, a multiple of dt; "
          "0 = dt [s]", minimum=0.0),
    Param("command_timeout_s", "float", 1.0, "sim time without a command before command_timeout_policy applies; "
          "0 = never [s]", minimum=0.0),
    Param("command_timeout_policy", "str", "hold", "after a command timeout: hold the last command or centre the "
          "rudder", choices=TIMEOUT_POLICIES),
    Param("publish_clock", "bool", False, "publish /clock (rosgraph_msgs/Clock) after every step"),
    Param("world_frame_id", "str", "odom", "frame of pose and odom (ENU)"),
    Param("body_frame_id", "str", "base_link", "frame of twist and wrenches (body FLU, origin at G)"),
    Param("wait_for_subscribers", "str_list", [], "topics that need a subscriber before the first step (e.g. "
          "pose; '*' = every topic published in the namespace); TOPIC@NODE needs that node's subscription (e.g. "
          "'*@recorder', which no other subscriber stands in for); lockstep also waits for a controller"),
    Param("duration_s", "float", 0.0, "stop advancing at this sim time and keep the node up; 0 = never [s]",
          minimum=0.0),
)
PARAMETERS += LIVE_VIEW_PARAMETERS  # visual_rate_hz, visual_wave_size_m, visual_wave_resolution


def stamp_nanoseconds(t: float) -> int:
    """Sim time [s] as integer nanoseconds (the stamps of every message)."""
    return int(round(t * 1e9))


def time_message(nanoseconds: int) -> Any:
    """A builtin_interfaces/Time for ``nanoseconds`` since the sim's start."""
    from builtin_interfaces.msg import Time

    return Time(sec=nanoseconds // 1_000_000_000, nanosec=nanoseconds % 1_000_000_000)


def wrap_heading(psi: float) -> float:
    """ψ in [−π, π), returned bit for bit when it is already there (the autopilot sees the state's value)."""
    if -math.pi <= psi < math.pi:
        return psi
    return (psi + math.pi) % (2.0 * math.pi) - math.pi


def quaternion_from_euler(roll: float, pitch: float, yaw: float) -> tuple[float, float, float, float]:
    """(x, y, z, w) of R = Rz(yaw)·Ry(pitch)·Rx(roll) (REP 103, docs/conventions.md)."""
    cr, sr = math.cos(0.5 * roll), math.sin(0.5 * roll)
    cp, sp = math.cos(0.5 * pitch), math.sin(0.5 * pitch)
    cy, sy = math.cos(0.5 * yaw), math.sin(0.5 * yaw)
    return (sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy, cr * cp * sy - sr * sp * cy,
            cr * cp * cy + sr * sp * sy)


def _whole_steps(period: float, dt: float) -> int | None:
    """``period/dt`` when it is a whole number (within round-off), else None."""
    count = round(period / dt)
    if count >= 1 and abs(count * dt - period) <= 1e-9 * max(period, dt):
        return int(count)
    return None


class Lockstep:
    """The lockstep hand-shake: which received command is the command for the published state k.

    Each control period the simulator publishes the state stamped t_k, then waits (``lockstep_timeout_s`` of wall
    time) for the command for that period, which is either

    - a ``rudder/command_stamped`` whose ``header.stamp`` equals t_k (exact; late answers to earlier states are
      dropped), or
    - the first ``rudder/command`` (Float64, no stamp) whose reception time is after the publication of state k
      (commands that were received earlier answer an earlier state and are dropped).

    It then sets the rudder command, advances ``control_period_s`` and publishes state k+1. After a timeout the
    command timeout policy applies to that period.
    """

    def __init__(self) -> None:
        self.period_stamp_ns: int | None = None
        self.published_wall_ns = 0
        self.command: float | None = None
        self.dropped = 0
        self.round_trips = 0
        self.round_trip_sum_ns = 0
        self.round_trip_max_ns = 0

    def open(self, stamp_ns: int, published_wall_ns: int) -> None:
        """State ``stamp_ns`` is being published now (wall clock ``published_wall_ns``): wait for its command."""
        self.period_stamp_ns = stamp_ns
        self.published_wall_ns = published_wall_ns
        self.command = None

    def close(self) -> None:
        """The period's command has been used (or timed out)."""
        self.period_stamp_ns = None

    def offer_plain(self, value: float, received_wall_ns: int) -> bool:
        """A Float64 command received at ``received_wall_ns`` (0: unknown); True if it is the period's command."""
        if self.period_stamp_ns is None or self.command is not None:
            self.dropped += 1
            return False
        if received_wall_ns and received_wall_ns < self.published_wall_ns:
            self.dropped += 1
            return False
        self.command = value
        self._count_round_trip()
        return True

    def _count_round_trip(self) -> None:
        """Wall time from the state's publication to its command's arrival here (the lockstep round trip)."""
        if self.published_wall_ns:
            elapsed = time.time_ns() - self.published_wall_ns
            self.round_trips += 1
            self.round_trip_sum_ns += elapsed
            self.round_trip_max_ns = max(self.round_trip_max_ns, elapsed)

    def offer_stamped(self, value: float, stamp_ns: int) -> bool:
        """A stamped command; True if it answers the state now waiting for its command."""
        if self.period_stamp_ns is None or self.command is not None or stamp_ns != self.period_stamp_ns:
            self.dropped += 1
            return False
        self.command = value
        self._count_round_trip()
        return True


class SimulatorNode:
    """The simulator's topics, commands and stepping around a :class:`ScenarioSimulation` (``_Loop`` drives it)."""

    def __init__(self, node: Any, values: dict[str, Any], run: ScenarioSimulation) -> None:
        from geometry_msgs.msg import PoseStamped, TwistStamped, Vector3Stamped, WrenchStamped
        from nav_msgs.msg import Odometry
        from rclpy.qos import QoSProfile, ReliabilityPolicy
        from rosgraph_msgs.msg import Clock
        from std_msgs.msg import Float64
        from std_srvs.srv import Trigger

        self.node = node
        self.values = values
        self.run = run
        self.sim = run.simulation
        self.rudder = run.model.rudder
        self.log = node.get_logger()
        dt = self.sim.dt
        self.schedule = Schedule(pace_factor(values["mode"], values["real_time_factor"]), time.monotonic(), 0.0)
        self.lockstep_enabled = values["lockstep"]
        self.lockstep = Lockstep()
        self.steps_per_period = 1
        if self.lockstep_enabled:
            period = values["control_period_s"] or dt
            steps = _whole_steps(period, dt)
            if steps is None:
                raise ParameterError(f"parameter 'control_period_s': expected a whole multiple of dt ({dt:g} s), "
                                     f"got {period!r}")
            self.steps_per_period = steps
        publish_period = 1.0 / values["publish_rate_hz"]
        self.publish_every = max(1, round(publish_period / dt))
        if not self.lockstep_enabled and abs(self.publish_every * dt - publish_period) > 1e-9 * publish_period:
            self.log.warning(f"publish_rate_hz {values['publish_rate_hz']:g} is not a whole number of steps of "
                             f"{dt:g} s: publishing every {self.publish_every} steps "
                             f"({1.0 / (self.publish_every * dt):g} Hz)")
        self.duration = values["duration_s"]
        self.world_frame = values["world_frame_id"]
        self.body_frame = values["body_frame_id"]
        self.command_timeout = values["command_timeout_s"]
        self.centre_on_timeout = values["command_timeout_policy"] == "centre"

        qos = QoSProfile(depth=STATE_QOS_DEPTH, reliability=ReliabilityPolicy.RELIABLE)
        self.msg_float = Float64
        self.msg_pose, self.msg_twist, self.msg_odom = PoseStamped, TwistStamped, Odometry
        self.msg_wrench, self.msg_clock = WrenchStamped, Clock
        # One message object per topic, filled and sent at each publication (publish serializes at once): no
        # allocation of messages per step. odom shares pose's pose and twist's twist.
        self._float_msg = Float64()
        self._pose_msg = PoseStamped()
        self._pose_msg.header.frame_id = values["world_frame_id"]
        self._twist_msg = TwistStamped()
        self._twist_msg.header.frame_id = values["body_frame_id"]
        self._odom_msg = Odometry()
        self._odom_msg.header.frame_id = values["world_frame_id"]
        self._odom_msg.child_frame_id = values["body_frame_id"]
        self._odom_msg.pose.pose = self._pose_msg.pose
        self._odom_msg.twist.twist = self._twist_msg.twist
        self._wrench_msg = WrenchStamped()
        self._wrench_msg.header.frame_id = values["body_frame_id"]
        self._clock_msg = Clock()
        self.pub_pose = node.create_publisher(PoseStamped, "pose", qos)
        self.pub_twist = node.create_publisher(TwistStamped, "twist", qos)
        self.pub_odom = node.create_publisher(Odometry, "odom", qos)
        self.pub_heading = node.create_publisher(Float64, "heading", qos)
        self.pub_elevation = node.create_publisher(Float64, "wave/elevation", qos)
        sea = run.scenario.sea
        self.wave_direction: float | None = None
        self.wave_omega = 0.0
        self.wave_number = 0.0
        self.pub_relative_direction = self.pub_encounter = None
        if sea.kind != "calm":
            self.wave_direction = run.scenario.heading + sea.relative_heading
            self.wave_omega = sea.frequency if sea.kind == "regular" else 2.0 * math.pi / sea.peak_period
            self.wave_number = float(wavenumber(self.wave_omega, run.scenario.water_depth))
            self.pub_relative_direction = node.create_publisher(Float64, "wave/relative_direction", qos)
            self.pub_encounter = node.create_publisher(Float64, "wave/encounter_period", qos)
        self.pub_rudder = node.create_publisher(Float64, "rudder/angle", qos) if self.rudder is not None else None
        self.pub_wrench = {model.name: node.create_publisher(WrenchStamped, f"wrench/{model.name}", qos)
                           for model in self.sim.dynamics.force_models}
        self.pub_rtf = node.create_publisher(Float64, "sim/real_time_factor", qos)
        self.pub_step_cost = node.create_publisher(Float64, "sim/step_cost_s", qos)
        self.pub_clock = node.create_publisher(Clock, "/clock", qos) if values["publish_clock"] else None
        self.sub_command = node.create_subscription(Float64, "rudder/command", self._on_command, qos)
        self.sub_command_stamped = node.create_subscription(Vector3Stamped, "rudder/command_stamped",
                                                            self._on_command_stamped, qos)
        if self.rudder is None:
            self.log.warning(f"the {run.scenario.model} model has no rudder: rudder commands are ignored")

        self.command = self.rudder.command if self.rudder is not None else 0.0
        self.last_command_time: float | None = None
        self.timed_out = False
        self.rejected_commands = 0
        self.accepted_commands = 0
        self.lockstep_timeouts = 0
        self.steps = 0
        self.step_cost_sum = 0.0
        self.step_cost_count = 0
        self.missed_deadlines = 0
        self.schedule_restarts = 0
        self.published_states = 0
        self.forces_time: float | None = None
        self.rtf_window: deque[tuple[float, float]] = deque()
        self.real_time_factor_measured = 0.0

        # reset, pause, resume: the initial simulation is kept (with its rudder, which the copy shares) and copied
        # again at each reset, so that every force model's state (the radiation memory) starts over exactly.
        self._initial = copy.deepcopy((self.sim, self.rudder))
        self.started = False
        self.paused = False
        self.generation = 0
        """Incremented by each reset: a loop iteration of an older generation drops what it had computed."""
        self.resets = 0
        self.pauses = 0
        self.hold_time: float | None = None
        """Lockstep: the end of the control period being stepped (a pause takes effect there), else None."""
        self.srv_reset = node.create_service(Trigger, "reset", self._on_reset)
        self.srv_pause = node.create_service(Trigger, "pause", self._on_pause)
        self.srv_resume = node.create_service(Trigger, "resume", self._on_resume)
        watch_parameters(node, PARAMETERS, self.apply_parameters)
        self.live_view = LiveView(node, values, run)  # visual/hull, visual/waves (live_view.py)

    @property
    def real_time_factor(self) -> float:
        """Sim seconds per wall second of the current mode (``inf``: fast)."""
        return self.schedule.factor

    # -- runtime parameters and services --------------------------------------------------------------------

    def apply_parameters(self, changed: dict[str, Any]) -> None:
        """Accepted runtime changes (``mode``, ``real_time_factor``): the new pace applies from now on."""
        self.values.update(changed)
        factor = pace_factor(self.values["mode"], self.values["real_time_factor"])
        if factor != self.schedule.factor:
            self.schedule.change(factor, time.monotonic(), self.sim.t)
            self.rtf_window.clear()
        pace = "as fast as possible" if math.isinf(factor) else f"{factor:g} sim s per wall s"
        self.log.info(f"{', '.join(f'{k} = {v}' for k, v in changed.items())}: mode {self.values['mode']}, {pace} "
                      f"from t = {self.sim.t:.3f} s")

    def reset(self) -> float:
        """Back to the scenario's initial state at t = 0; publishes it when running. Returns the time left."""
        left = self.sim.t
        self.sim, self.rudder = copy.deepcopy(self._initial)
        self.command = self.rudder.command if self.rudder is not None else 0.0
        self.last_command_time = None
        self.timed_out = False
        self.forces_time = None
        self.step_cost_sum, self.step_cost_count = 0.0, 0
        self.rtf_window.clear()
        self.lockstep.close()
        self.hold_time = None
        self.generation += 1
        self.resets += 1
        self.schedule.restart(time.monotonic(), self.sim.t)
        if self.started:
            self.publish_clock()
            if self.lockstep_enabled:
                self.lockstep.open(stamp_nanoseconds(self.sim.t), time.time_ns())
            self.publish_state()
        return left

    def _on_reset(self, request: Any, response: Any) -> Any:
        left = self.reset()
        response.success = True
        response.message = f"reset to the initial state at t = 0 s (from t = {left:.6f} s)" + (
            "; still paused" if self.paused else "")
        self.log.info(response.message)
        return response

    def _on_pause(self, request: Any, response: Any) -> Any:
        hold = self.sim.t if self.hold_time is None else self.hold_time
        if self.paused:
            response.success, response.message = False, f"already paused at t = {hold:.6f} s"
            return response
        self.paused = True
        self.pauses += 1
        response.success, response.message = True, f"paused at t = {hold:.6f} s"
        self.log.info(response.message)
        return response

    def _on_resume(self, request: Any, response: Any) -> Any:
        if not self.paused:
            response.success, response.message = False, f"not paused (running at t = {self.sim.t:.6f} s)"
            return response
        self.paused = False
        self.schedule.restart(time.monotonic(), self.sim.t)
        self.rtf_window.clear()
        response.success, response.message = True, f"resumed at t = {self.sim.t:.6f} s"
        self.log.info(response.message)
        return response

    # -- commands -------------------------------------------------------------------------------------------

    def _reject(self, value: float, topic: str) -> bool:
        if math.isfinite(value):
            return False
        self.rejected_commands += 1
        self.log.warning(f"rejected a non-finite {topic} ({value}); the rudder keeps its last command "
                         f"({self.rejected_commands} rejected so far)", throttle_duration_sec=2.0)
        return True

    def _accept(self, value: float) -> None:
        self.command = value
        self.accepted_commands += 1
        self.last_command_time = self.sim.t
        if self.timed_out:
            self.timed_out = False
            self.log.info(f"rudder commands resumed at t = {self.sim.t:.2f} s")

    def _on_command(self, msg: Any, info: Any) -> None:
        value = float(msg.data)
        if self._reject(value, "rudder/command"):
            return
        if self.lockstep_enabled:
            received = int(info.get("received_timestamp", 0) or 0) if isinstance(info, dict) else 0
            if not self.lockstep.offer_plain(value, received):
                return
        self._accept(value)

    def _on_command_stamped(self, msg: Any) -> None:
        value = float(msg.vector.x)
        if self._reject(value, "rudder/command_stamped"):
            return
        if self.lockstep_enabled:
            stamp = msg.header.stamp
            if not self.lockstep.offer_stamped(value, stamp.sec * 1_000_000_000 + stamp.nanosec):
                return
        self._accept(value)

    def _timeout_command(self) -> None:
        """Apply the command timeout policy (hold: nothing changes; centre: midships)."""
        if self.centre_on_timeout:
            self.command = 0.0

    def _check_command_age(self) -> None:
        if self.command_timeout <= 0.0 or self.last_command_time is None or self.timed_out:
            return
        if self.sim.t - self.last_command_time > self.command_timeout + 1e-9:
            self.timed_out = True
            self._timeout_command()
            action = "centring the rudder" if self.centre_on_timeout else f"holding {math.degrees(self.command):.2f}°"
            self.log.warning(f"no rudder command for {self.command_timeout:g} s of sim time at t = {self.sim.t:.2f} s: "
                             f"{action}")

    # -- publishing -----------------------------------------------------------------------------------------

    def _float(self, publisher: Any, value: float) -> None:
        if publisher.get_subscription_count():
            msg = self._float_msg
            msg.data = float(value)
            publisher.publish(msg)

    def publish_clock(self) -> None:
        """/clock at the current sim time (when enabled and someone listens)."""
        if self.pub_clock is not None and self.pub_clock.get_subscription_count():
            msg = self._clock_msg
            msg.clock.sec, msg.clock.nanosec = divmod(stamp_nanoseconds(self.sim.t), 1_000_000_000)
            self.pub_clock.publish(msg)

    def publish_state(self) -> None:
        """Every state topic at the current sim time; the node stops (SimulationDiverged) rather than send NaN.

        A topic without a subscriber (matched now) is not built nor sent: nobody would get it (the state topics
        are volatile), and a run in lockstep or ``fast`` mode spends much of its time publishing."""
        sim = self.sim
        s = sim.state
        if not np.all(np.isfinite(s)):
            raise SimulationDiverged(f"simulation diverged at t = {sim.t:.3f} s: non-finite state {s}")
        sec, nanosec = divmod(stamp_nanoseconds(sim.t), 1_000_000_000)
        x, y, z, roll, pitch, yaw = (float(v) for v in s[:6])
        pose, twist, odom = self._pose_msg, self._twist_msg, self._odom_msg
        for msg in (pose, twist, odom):
            msg.header.stamp.sec, msg.header.stamp.nanosec = sec, nanosec
        p, o = pose.pose.position, pose.pose.orientation
        p.x, p.y, p.z = x, y, z
        o.x, o.y, o.z, o.w = quaternion_from_euler(roll, pitch, yaw)
        lin, ang = twist.twist.linear, twist.twist.angular
        lin.x, lin.y, lin.z, ang.x, ang.y, ang.z = (float(v) for v in s[6:])
        # Lockstep: the controller's inputs (twist, heading) first, it can answer while the rest goes out; paced or
        # fast: pose first, the topic a viewer follows.
        if self.lockstep_enabled:
            if self.pub_twist.get_subscription_count():
                self.pub_twist.publish(twist)
            self._float(self.pub_heading, wrap_heading(yaw))
        if self.pub_pose.get_subscription_count():
            self.pub_pose.publish(pose)
        if not self.lockstep_enabled:
            if self.pub_twist.get_subscription_count():
                self.pub_twist.publish(twist)
            self._float(self.pub_heading, wrap_heading(yaw))
        if self.pub_odom.get_subscription_count():
            self.pub_odom.publish(odom)
        self._publish_waves(s, x, y, yaw)
        if self.pub_rudder is not None:
            self._float(self.pub_rudder, self.rudder.angle)
        self._publish_wrenches()
        self._publish_performance()
        self.live_view.publish(sim)
        self.published_states += 1

    def _publish_waves(self, s: np.ndarray, x: float, y: float, yaw: float) -> None:
        if not any(p is not None and p.get_subscription_count()
                   for p in (self.pub_elevation, self.pub_relative_direction, self.pub_encounter)):
            return
        elevation = float(self.run.waves.elevation(np.array([x]), np.array([y]), self.sim.t)[0])
        if math.isfinite(elevation):
            self._float(self.pub_elevation, elevation)
        if self.wave_direction is None:
            return
        self._float(self.pub_relative_direction, (self.wave_direction - yaw) % (2.0 * math.pi))
        velocity = rotation_matrix(s[3], s[4], s[5]) @ s[6:9]
        along = velocity[0] * math.cos(self.wave_direction) + velocity[1] * math.sin(self.wave_direction)
        omega_e = self.wave_omega - self.wave_number * along
        if abs(omega_e) > 1e-6:
            self._float(self.pub_encounter, 2.0 * math.pi / abs(omega_e))

    def _publish_wrenches(self) -> None:
        if self.forces_time is None:
            return
        sec, nanosec = divmod(stamp_nanoseconds(self.forces_time), 1_000_000_000)
        msg = self._wrench_msg
        msg.header.stamp.sec, msg.header.stamp.nanosec = sec, nanosec
        for name, load in self.sim.last_forces.items():
            publisher = self.pub_wrench.get(name)
            if publisher is None or not publisher.get_subscription_count() or not np.all(np.isfinite(load)):
                continue
            f, m = msg.wrench.force, msg.wrench.torque
            f.x, f.y, f.z, m.x, m.y, m.z = (float(v) for v in load)
            publisher.publish(msg)

    def _publish_performance(self) -> None:
        now = time.monotonic()
        window = self.rtf_window
        window.append((now, self.sim.t))
        while len(window) > 2 and now - window[1][0] >= 1.0:
            window.popleft()
        if len(window) >= 2 and now > window[0][0]:
            self.real_time_factor_measured = (window[-1][1] - window[0][1]) / (now - window[0][0])
            self._float(self.pub_rtf, self.real_time_factor_measured)
        if self.step_cost_count:
            self._float(self.pub_step_cost, self.step_cost_sum / self.step_cost_count)
            self.step_cost_sum, self.step_cost_count = 0.0, 0

    # -- stepping -------------------------------------------------------------------------------------------

    def step(self) -> None:
        """One RK4 step with the current rudder command."""
        if self.rudder is not None:
            self.rudder.command = self.command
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
        self.step_cost_sum += time.perf_counter() - began
        self.step_cost_count += 1
        self.forces_time = start_time
        self.steps += 1

    def finished(self) -> bool:
        """Whether ``duration_s`` of sim time has been simulated."""
        return self.duration > 0.0 and self.sim.t >= self.duration - 0.5 * self.sim.dt

    def summary(self) -> str:
        """One line of statistics for the log at exit."""
        text = (f"stopped at t = {self.sim.t:.3f} s after {self.steps} steps ({self.published_states} states "
                f"published); commands accepted {self.accepted_commands}, rejected {self.rejected_commands}")
        if self.lockstep_enabled:
            text += f"; lockstep timeouts {self.lockstep_timeouts}, commands dropped {self.lockstep.dropped}"
            lock = self.lockstep
            if lock.round_trips:
                text += (f"; round trip mean {lock.round_trip_sum_ns / lock.round_trips / 1e6:.3f} ms, max "
                         f"{lock.round_trip_max_ns / 1e6:.3f} ms")
        if self.schedule.paced or self.missed_deadlines or self.schedule_restarts:
            text += f"; missed deadlines {self.missed_deadlines}, schedule restarts {self.schedule_restarts}"
        if self.resets or self.pauses:
            text += f"; resets {self.resets}, pauses {self.pauses}"
        return text


class _Loop:
    """The node's main loop: pacing, lockstep waits and shutdown on SIGINT/SIGTERM."""

    def __init__(self, sim_node: SimulatorNode, executor: Any, signals: ShutdownSignals) -> None:
        self.s = sim_node
        self.executor = executor
        self.signals = signals
        self.commands = SubscriptionWaiter(sim_node.node.context, (sim_node.sub_command,
                                                                   sim_node.sub_command_stamped))
        self.service = ServiceSlot(SERVICE_INTERVAL_S)

    def poll(self, timeout: float) -> None:
        """The rudder commands waiting now, the executor when its turn is due (:data:`SERVICE_INTERVAL_S`); if no
        command was waiting, a wait of at most ``timeout`` for one (cut short by the executor's next turn).

        A command taken ends the poll: the lockstep command for a state often arrives while the simulator still
        publishes that state (to a recorder), and a wait after it lasted until the executor's next turn, up to
        :data:`SERVICE_INTERVAL_S` a step (the demo's closed loop ran 6.9x real time instead of 14x).
        """
        if self.service.due():
            self.executor.spin_once(timeout_sec=0.0)
        if self.commands.take() == 0 and timeout > 0.0 and self.commands.wait(min(timeout, self.service.left())):
            self.commands.take()

    def spin_for(self, seconds: float) -> None:
        """Take callbacks for ``seconds`` of wall time (0: only those ready now)."""
        end = time.monotonic() + seconds
        while not self.signals.requested:
            remaining = end - time.monotonic()
            if remaining <= 0.0:
                if seconds == 0.0:
                    self.executor.spin_once(timeout_sec=0.0)
                return
            self.executor.spin_once(timeout_sec=min(remaining, SPIN_SLICE_S))

    def paced_slice(self, deadline: float) -> None:
        """One slice of the wait for ``deadline`` (monotonic wall time), as :func:`.pacing.paced_wait` says."""
        action, seconds = paced_wait(deadline - time.monotonic(), self.service.overdue())
        if action == "turn":
            self.service.take()
            self.executor.spin_once(timeout_sec=0.0)
        elif action == "block":
            self.commands.take()
            if self.commands.wait(min(seconds, SPIN_SLICE_S)):
                self.commands.take()
        elif action == "spin":
            self.commands.take()
            while time.monotonic() < deadline:
                pass

    def subscribed(self, node_name: str | None, topic: str) -> bool:
        """Whether the ROS graph shows a subscription on ``topic`` (by ``node_name``, fully qualified, if given)."""
        node = self.s.node
        if node_name is None:
            return node.count_subscribers(topic) > 0
        return any(f"{info.node_namespace.rstrip('/')}/{info.node_name}" == node_name
                   for info in node.get_subscriptions_info_by_topic(topic))

    def wait_for_start(self) -> bool:
        """Before the first state: wait for the lockstep controller and the ``wait_for_subscribers`` topics.

        Lockstep needs a publisher on ``rudder/command`` or ``rudder/command_stamped``; each topic of
        ``wait_for_subscribers`` needs a subscriber, or, as ``TOPIC@NODE``, that node's subscription (where
        another node, such as a live viewer, subscribes to a topic too, only the named one is waited for: the
        recorder of a log that must start at the first state). Then every subscription the ROS graph shows on the
        simulator's topics must be matched by its publisher (for at most :data:`MATCH_GRACE_S`, in case of
        incompatible QoS), so that the controller, a recorder or a test probe that is already up sees the first
        state.
        """
        s = self.s
        node = s.node
        publishers = [p for p in (s.pub_pose, s.pub_twist, s.pub_odom, s.pub_heading, s.pub_elevation,
                                  s.pub_relative_direction, s.pub_encounter, s.pub_rudder, s.pub_clock, s.pub_rtf,
                                  s.pub_step_cost, *s.pub_wrench.values()) if p is not None]
        wanted = expand_subscriptions(node, s.values["wait_for_subscribers"], [p.topic_name for p in publishers])
        if not s.lockstep_enabled and not wanted:
            return True
        started = time.monotonic()
        last_note = started
        ready_since: float | None = None
        while not self.signals.requested:
            missing = [topic if who is None else f"{who} on {topic}" for who, topic in wanted
                       if not self.subscribed(who, topic)]
            if s.lockstep_enabled and not (node.count_publishers(s.sub_command.topic_name)
                                           + node.count_publishers(s.sub_command_stamped.topic_name)):
                missing.append(f"a controller on {s.sub_command.topic_name} or {s.sub_command_stamped.topic_name}")
            unmatched = [p.topic_name for p in publishers
                         if p.get_subscription_count() < node.count_subscribers(p.topic_name)]
            if missing:
                ready_since = None
            elif ready_since is None:
                ready_since = time.monotonic()
            if not missing and (not unmatched or time.monotonic() - ready_since > MATCH_GRACE_S):
                if unmatched:
                    s.log.warning(f"starting with subscribers not matched on {', '.join(unmatched)} "
                                  "(incompatible QoS?)")
                s.log.info(f"starting after {time.monotonic() - started:.2f} s of waiting for subscribers"
                           + (" and the controller" if s.lockstep_enabled else ""))
                return True
            if time.monotonic() - last_note > 5.0:
                last_note = time.monotonic()
                s.log.info(f"waiting for {', '.join(missing or unmatched)}")
            self.executor.spin_once(timeout_sec=0.01)
        return False

    def wait_for_command(self, generation: int) -> bool:
        """Lockstep: wait for the command for the state just published, or time out; True when the period may
        be stepped. False when a pause, a reset or a signal came first: the period stays open (a reset opened
        a new one), and the wait starts over (with a full timeout) when the loop comes back to it."""
        s = self.s
        timeout = s.values["lockstep_timeout_s"]
        end = time.monotonic() + timeout if timeout > 0 else math.inf
        while True:
            # Checked before the command: a pause taken in the same poll as the command comes first.
            if self.signals.requested or s.paused or s.generation != generation:
                return False
            if s.lockstep.command is not None:
                break
            remaining = end - time.monotonic()
            if remaining <= 0.0:
                s.lockstep_timeouts += 1
                s._timeout_command()
                s.log.warning(f"lockstep: no command for t = {s.sim.t:.3f} s within {timeout:g} s; "
                              f"{s.values['command_timeout_policy']} ({s.lockstep_timeouts} timeouts so far)",
                              throttle_duration_sec=2.0)
                break
            self.poll(min(remaining, SPIN_SLICE_S))
        s.lockstep.close()
        return True

    def wait_until_due(self, generation: int) -> None:
        """After a step: count a missed deadline (or restart a schedule too far behind), then take callbacks
        until the step's state is due on the (current) schedule. A pause or a reset ends the wait at once."""
        s = self.s
        schedule = s.schedule
        if schedule.paced:
            now = time.monotonic()
            lag = now - schedule.deadline(s.sim.t)
            if lag > MAX_LAG_S:
                s.schedule_restarts += 1
                s.log.warning(f"{lag:.2f} s behind the real-time schedule at t = {s.sim.t:.2f} s: "
                              "restarting the schedule", throttle_duration_sec=5.0)
                schedule.restart(now, s.sim.t)
            elif lag > schedule.step_wall(s.sim.dt):
                s.missed_deadlines += 1
        while True:
            # The deadline is read again after every slice: a new pace (a parameter) applies within one slice.
            if schedule.paced:
                self.paced_slice(schedule.deadline(s.sim.t))
            else:
                self.poll(0.0)
            if self.signals.requested or s.paused or s.generation != generation:
                return
            if not schedule.paced or schedule.deadline(s.sim.t) <= time.monotonic():
                return

    def run(self) -> int:
        s = self.s
        if not self.wait_for_start():
            return 0
        s.started = True
        s.schedule.restart(time.monotonic(), s.sim.t)
        s.publish_clock()
        self._publish(s.lockstep_enabled)
        announced_finish = False
        while not self.signals.requested:
            if s.paused or s.finished():
                if s.finished() and not announced_finish:
                    announced_finish = True
                    s.log.info(f"reached duration_s = {s.duration:g} s; holding the final state")
                self.spin_for(SPIN_SLICE_S)  # services, parameters and commands go on
                continue
            announced_finish = False
            generation = s.generation
            if s.lockstep_enabled:
                if not self.wait_for_command(generation):
                    continue
            else:
                s._check_command_age()
            steps = s.steps_per_period if s.lockstep_enabled else 1
            if s.lockstep_enabled:
                s.hold_time = s.sim.t + steps * s.sim.dt
            for _ in range(steps):
                s.step()
                self.wait_until_due(generation)
                if s.generation != generation:
                    break  # reset while waiting: this step belonged to the run before it
                s.publish_clock()
                if not s.lockstep_enabled and s.steps % s.publish_every == 0:
                    self._publish(False)
                if s.finished():
                    break
            if s.generation != generation:
                continue
            s.hold_time = None
            if s.lockstep_enabled:
                self._publish(not s.finished())
        return 0

    def _publish(self, open_period: bool) -> None:
        s = self.s
        if open_period:
            s.lockstep.open(stamp_nanoseconds(s.sim.t), time.time_ns())
        s.publish_state()
        if s.schedule.paced:
            # The process woken to take the state often runs on this core, and the scheduler lets it wait until
            # the simulator blocks again, after the next step (at 100 Hz, p99 delivery 2.1 ms); handing the core
            # over now lets it take the state at once (p99 1.5 ms).
            os.sched_yield()


def expand_subscriptions(node: Any, entries: list[str], published: list[str]) -> list[tuple[str | None, str]]:
    """``wait_for_subscribers`` as (node, topic) pairs, fully qualified; ParameterError for an entry not a ROS name.

    ``PATTERN`` gives (None, topic): any subscriber; ``PATTERN@NODE`` gives (node, topic): a subscription by that
    node (a node name resolves in the simulator's namespace, as a topic name does; ``@``, which no ROS name holds,
    needs no quotes in YAML). A plain name resolves in the node's namespace; a glob (``*``, ``wrench/*``) stands for
    every topic of ``published`` in the namespace whose relative name matches.
    """
    from rclpy.validate_full_topic_name import validate_full_topic_name

    namespace = node.get_namespace().rstrip("/")
    pairs: list[tuple[str | None, str]] = []
    for entry in entries:
        pattern, _, who = entry.partition("@")
        node_name = None if not who else who if who.startswith("/") else f"{namespace}/{who}"
        try:
            if node_name is not None:
                validate_full_topic_name(node_name)  # a node's full name follows a topic's rules
            if any(c in pattern for c in "*?["):
                topics = [t for t in published if t.startswith(namespace + "/")
                          and fnmatch.fnmatchcase(t[len(namespace) + 1:], pattern)]
            else:
                topics = [node.resolve_topic_name(pattern)]
        except Exception as error:  # rclpy's name checks raise their own exception types
            raise ParameterError(f"parameter 'wait_for_subscribers': expected TOPIC or TOPIC@NODE entries with valid "
                                 f"ROS names, got {entry!r} ({str(error).split(',')[0]})") from None
        pairs += [(node_name, topic) for topic in topics]
    return list(dict.fromkeys(pairs))


def build_simulator(node: Any) -> SimulatorNode:
    """Read the parameters of ``node``, build the scenario's simulation and the node's topics."""
    values = declare_parameters(node, PARAMETERS, runtime_changes=True)
    warn_unknown_parameters(node, PARAMETERS)
    expand_subscriptions(node, values["wait_for_subscribers"], [])  # the names checked before the model is built
    from ..io.scenario import build_simulation, load_scenario  # scipy: imported once the parameters are known good

    scenario_path = resolve_config_path(values["scenario"])
    if not Path(scenario_path).is_file():
        raise ParameterError(f"parameter 'scenario': expected an existing scenario file, got {values['scenario']!r}")
    try:
        scenario = load_scenario(scenario_path)
        scenario = replace(scenario, time_step=values["dt"], control=replace(scenario.control, mode="external"))
        started = time.perf_counter()
        run = build_simulation(scenario)
        run.simulation.warm_up()  # before the real-time schedule starts: no late first steps
    except ConfigError as error:
        raise ParameterError(f"parameter 'scenario': {error}") from None
    except ValueError as error:
        raise ParameterError(f"scenario {scenario_path}: {error}") from None
    sim_node = SimulatorNode(node, values, run)
    node.get_logger().info(
        f"{scenario.ship.name}, {scenario.model}, sea {scenario.sea.kind}: dt {run.simulation.dt:g} s, mode "
        f"{values['mode']}{' lockstep' if values['lockstep'] else ''}; model built in "
        f"{time.perf_counter() - started:.2f} s")
    return sim_node


def _body(args: list[str]) -> int:
    import rclpy
    from rclpy.executors import SingleThreadedExecutor

    signals = ShutdownSignals()
    node = rclpy.create_node(PROGRAM)
    try:
        try:
            sim_node = build_simulator(node)
        except ParameterError as error:
            exit_now(PROGRAM, error)
        executor = SingleThreadedExecutor()
        executor.add_node(node)
        freeze_startup_garbage()  # no full collection walks the imports and the model while stepping
        try:
            status = _Loop(sim_node, executor, signals).run()
        except SimulationDiverged as error:
            print(f"{PROGRAM}: error: {str(error).splitlines()[0]}", flush=True, file=sys.stderr)
            return 1
        node.get_logger().info(sim_node.summary())
        return status
    finally:
        signals.restore()
        node.destroy_node()


def main(argv: list[str] | None = None) -> int:
    """Console script ``simulator``; returns the exit status (0, 1 diverged, 2 bad parameters)."""
    return run_main(PROGRAM, _body, argv)


if __name__ == "__main__":
    raise SystemExit(main())
