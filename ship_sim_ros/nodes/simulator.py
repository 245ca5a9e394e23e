"""``simulator``: the unified seakeeping-manoeuvring model as a ROS 2 node.

Usage (defaults in config/simulator.yaml)::

    ros2 run ship_sim_ros simulator --ros-args -r __ns:=/ship1 --params-file config/simulator.yaml \
        -p scenario:=config/scenarios/default.yaml -p mode:=fast

It builds the scenario's simulation (:func:`ship_sim_ros.simulation.build_simulation`, control mode forced to
``external``: the rudder follows ``rudder/command``) with the time step ``dt`` and integrates it with fixed RK4
steps, paced in ``realtime``, at ``real_time_factor`` (``rtf``) or as fast as possible (``fast``). Every message
is stamped with sim time (0 at the start). Topics are relative, so a namespace applies; ``/clock`` is absolute.

Published in three groups, each at its own rate in sim time (a whole number of steps of ``dt``, else the node
stops with a one-line error; :mod:`ship_sim_ros.runtime.publication`):

- what a controller reads, every ``1/publish_rate_hz`` (0, the default: every step; in lockstep at every
  exchange, once per ``control_period_s``):

  - ``odom`` (nav_msgs/Odometry): G in the world frame (``world_frame_id``, ENU), attitude ZYX, and the
    body-frame velocities at G in the child frame (``body_frame_id``, FLU);
  - ``heading`` (std_msgs/Float64): ENU yaw ψ [rad], in [−π, π);

- for a viewer, every ``1/viewer_rate_hz`` (the recorder composes ``/tf`` from ``pose``):

  - ``pose`` (geometry_msgs/PoseStamped) and ``twist`` (geometry_msgs/TwistStamped): odom's two halves;
- ``wave/elevation`` (std_msgs/Float64): the incident wave elevation at G's horizontal position [m];
- ``wave/relative_direction`` (std_msgs/Float64): μ = β − ψ in [0, 2π) of the (mean) wave direction β
  (docs/conventions.md: 0 following, π head seas) [rad]; not in calm water;
- ``wave/encounter_period`` (std_msgs/Float64): 2π/|ω_e|, ω_e = ω − k (V·e_β) with the ship's velocity over
  ground V and the wave (peak) frequency ω [s]; not in calm water, nor while |ω_e| ≈ 0;
  - ``rudder/angle`` (std_msgs/Float64): the actual rudder angle [rad] (positive = starboard turn), 5dof/6dof;

- diagnostics, every ``1/diagnostics_rate_hz``:

  - ``wrench/<force model>`` (geometry_msgs/WrenchStamped, frame ``body_frame_id``): each force model's load
    about G at the start of the last step, stamped with that time (as the columns of ``ship-sim run``'s CSV);
  - ``sim/real_time_factor`` and ``sim/step_cost_s`` (std_msgs/Float64): sim seconds per wall second over the
    last second, and the mean wall time of one RK4 step since the last publication [s];

- ``/clock`` (rosgraph_msgs/Clock), when ``publish_clock`` is true: after every step; in lockstep with each
  publication (every exchange, and the groups due within a control period), so that a log's messages without a
  header are timed by the clock of their state.

At exit the node logs how many messages it sent on each topic (``published per topic: ...``).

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
(:mod:`ship_sim_ros.runtime.pacing`); a bad value is refused with the one-line reason; every other parameter is
read-only.

Lockstep (``lockstep: true``): see :mod:`ship_sim_ros.runtime.lockstep` and the README section "ROS 2 nodes". A
diverging simulation stops the node with a one-line error and exit status 1; nothing non-finite is ever published.

This module is the ROS side only: parameters, publishers, subscriptions and services around
:class:`ship_sim_ros.runtime.simulation_loop.SimulationLoop`, which steps, paces and waits (the node is its
:class:`~ship_sim_ros.runtime.simulation_loop.LoopPort`).
"""

from __future__ import annotations

import math
import sys
import time
from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np

from ..io.config import ConfigError, resolve_config_path
from ..physics.common.kinematics import quaternion_from_euler, rotation_matrix, wrap_heading
from ..physics.dynamics.rigid_body import SimulationDiverged
from ..physics.sea.waves import encounter_frequency_from_velocity, wavenumber
from ..runtime.command_timeout import TIMEOUT_POLICIES, RudderCommand
from ..runtime.lockstep import control_steps
from ..runtime.pacing import MODES, Schedule, pace_factor
from ..runtime.publication import CONTROL, DIAGNOSTICS, VIEWER, PublicationSchedule, steps_of_rate
from ..runtime.simulation_loop import SimulationLoop, stamp_nanoseconds
from .live_view import LIVE_VIEW_PARAMETERS, LiveView
from .node_support import (
    NodeRun,
    Param,
    ParameterError,
    SubscriptionWaiter,
    declare_parameters,
    freeze_startup_garbage,
    run_node,
    warn_unknown_parameters,
    watch_parameters,
)
from .start_gate import expand_subscriptions, wait_for_start

__all__ = ["PARAMETERS", "SimulatorNode", "main"]

PROGRAM = "simulator"
STATE_QOS_DEPTH = 1000
"""History depth of the reliable state publishers. In ``fast`` mode a run publishes thousands of states a second;
a reliable reader that falls behind (a recorder, a test probe on a loaded machine) still gets every one of the
last ``STATE_QOS_DEPTH`` unacknowledged states, where a depth of 10 let the writer overwrite them."""
MAX_DT_S = 1.0
"""Largest RK4 step accepted [s]: the models' periods (roll, encounter) are seconds long."""
MAX_REAL_TIME_FACTOR = 1000.0
"""Largest ``real_time_factor`` accepted; beyond that, ``mode: fast`` says what is meant."""
FLUSH_TIMEOUT_S = 2.0
"""At exit, how long at most to wait for the reliable subscribers (a recorder) to acknowledge every message sent:
a writer that exits first takes the messages still to be (re)sent with it (a loaded recorder lost the last 0.6 s
of a live demo's poses)."""

PARAMETERS: tuple[Param, ...] = (
    Param("scenario", "str", "scenarios/default.yaml", "scenario YAML file (absolute, relative to the working "
          "folder, or under config/)"),
    Param("dt", "float", 0.02, "RK4 time step; replaces the scenario's time_step_s [s]", exclusive_minimum=0.0,
          maximum=MAX_DT_S),
    Param("publish_rate_hz", "float", 0.0, "rate of what a controller reads (odom, heading) in sim time; 0 = every "
          "step; lockstep: every control period instead [Hz]", minimum=0.0),
    Param("viewer_rate_hz", "float", 10.0, "rate of pose, twist, rudder/angle and the wave topics in sim time [Hz]",
          exclusive_minimum=0.0),
    Param("diagnostics_rate_hz", "float", 5.0, "rate of the wrenches, sim/real_time_factor and sim/step_cost_s in "
          "sim time [Hz]", exclusive_minimum=0.0),
    Param("mode", "str", "realtime", "pacing: realtime, fast (as fast as possible) or rtf (real_time_factor)",
          choices=MODES, dynamic=True),
    Param("real_time_factor", "float", 1.0, "sim seconds per wall second in mode rtf", exclusive_minimum=0.0,
          maximum=MAX_REAL_TIME_FACTOR, dynamic=True),
    Param("lockstep", "bool", False, "advance only when the command for the published state has arrived"),
    Param("lockstep_timeout_s", "float", 1.0, "lockstep: wall time to wait for a command; 0 = forever [s]",
          minimum=0.0),
    Param("control_period_s", "float", 0.0, "lockstep: sim time between state-command exchanges, a multiple of dt; "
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


class SimulatorNode:
    """The simulator's topics, services and parameters around a :class:`SimulationLoop`, and its port."""

    def __init__(self, node: Any, values: dict[str, Any], run: Any) -> None:
        from geometry_msgs.msg import PoseStamped, TwistStamped, Vector3Stamped, WrenchStamped
        from nav_msgs.msg import Odometry
        from rclpy.qos import QoSProfile, ReliabilityPolicy
        from rosgraph_msgs.msg import Clock
        from std_msgs.msg import Float64
        from std_srvs.srv import Trigger

        self.node, self.values, self.run, self.log = node, values, run, node.get_logger()
        self.signals: Any = None
        self.sent: dict[Any, int] = {}
        self._warned: dict[tuple[Any, int], float] = {}
        """When each throttled warning's call site last logged (monotonic wall time)."""
        """Messages sent per publisher."""
        self.executor: Any = None
        sim, rudder = run.simulation, run.model.rudder
        dt = sim.dt
        self.lockstep_enabled = values["lockstep"]
        steps_per_period = 1
        if self.lockstep_enabled:
            period = values["control_period_s"] or dt
            steps = control_steps(period, dt)
            if steps is None:
                raise ParameterError(f"parameter 'control_period_s': expected a whole multiple of dt ({dt:g} s), "
                                     f"got {period!r}")
            steps_per_period = steps
        every = {CONTROL: 1}
        for group, name in ((CONTROL, "publish_rate_hz"), (VIEWER, "viewer_rate_hz"),
                            (DIAGNOSTICS, "diagnostics_rate_hz")):
            if group == CONTROL and (self.lockstep_enabled or not values[name]):
                continue  # every exchange (SimulationLoop) or every step
            steps = steps_of_rate(values[name], dt)
            if steps is None:
                raise ParameterError(f"parameter '{name}': expected a rate whose period is a whole number of steps "
                                     f"of dt ({dt:g} s), got {values[name]!r}")
            every[group] = steps
        schedule = Schedule(pace_factor(values["mode"], values["real_time_factor"]), time.monotonic(), 0.0)
        command = RudderCommand(rudder.command if rudder is not None else 0.0, values["command_timeout_s"],
                                values["command_timeout_policy"])
        self.loop = SimulationLoop(sim, rudder, self, schedule=schedule, command=command,
                                   lockstep_timeout_s=values["lockstep_timeout_s"] if self.lockstep_enabled else None,
                                   steps_per_period=steps_per_period, publication=PublicationSchedule(every),
                                   duration=values["duration_s"])

        qos = QoSProfile(depth=STATE_QOS_DEPTH, reliability=ReliabilityPolicy.RELIABLE)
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
        self.wave_omega = self.wave_number = 0.0
        self.pub_relative_direction = self.pub_encounter = None
        if sea.kind != "calm":
            self.wave_direction = sea.direction(run.scenario.heading)
            self.wave_omega = sea.representative_frequency
            self.wave_number = float(wavenumber(self.wave_omega, run.scenario.water_depth))
            self.pub_relative_direction = node.create_publisher(Float64, "wave/relative_direction", qos)
            self.pub_encounter = node.create_publisher(Float64, "wave/encounter_period", qos)
        self.pub_rudder = node.create_publisher(Float64, "rudder/angle", qos) if rudder is not None else None
        self.pub_wrench = {model.name: node.create_publisher(WrenchStamped, f"wrench/{model.name}", qos)
                           for model in sim.dynamics.force_models}
        self.pub_rtf = node.create_publisher(Float64, "sim/real_time_factor", qos)
        self.pub_step_cost = node.create_publisher(Float64, "sim/step_cost_s", qos)
        self.pub_clock = node.create_publisher(Clock, "/clock", qos) if values["publish_clock"] else None
        self.sub_command = node.create_subscription(Float64, "rudder/command", self._on_command, qos)
        self.sub_command_stamped = node.create_subscription(Vector3Stamped, "rudder/command_stamped",
                                                            self._on_command_stamped, qos)
        if rudder is None:
            self.log.warning(f"the {run.scenario.model} model has no rudder: rudder commands are ignored")
        self.commands = SubscriptionWaiter(node.context, (self.sub_command, self.sub_command_stamped))
        self.srv_reset = node.create_service(Trigger, "reset", self._on_reset)
        self.srv_pause = node.create_service(Trigger, "pause", self._on_pause)
        self.srv_resume = node.create_service(Trigger, "resume", self._on_resume)
        watch_parameters(node, PARAMETERS, self.apply_parameters)
        self.live_view = LiveView(node, values, run)  # visual/hull, visual/waves (live_view.py)

    def publishers(self) -> list[Any]:
        """Every publisher of the node."""
        return [p for p in (self.pub_pose, self.pub_twist, self.pub_odom, self.pub_heading, self.pub_elevation,
                            self.pub_relative_direction, self.pub_encounter, self.pub_rudder, self.pub_clock,
                            self.pub_rtf, self.pub_step_cost, *self.pub_wrench.values()) if p is not None]

    # -- runtime parameters, services, commands -----------------------------------------------------------------

    def apply_parameters(self, changed: dict[str, Any]) -> None:
        """Accepted runtime changes (``mode``, ``real_time_factor``): the new pace applies from now on."""
        self.values.update(changed)
        factor = pace_factor(self.values["mode"], self.values["real_time_factor"])
        self.loop.change_pace(factor)
        pace = "as fast as possible" if math.isinf(factor) else f"{factor:g} sim s per wall s"
        self.log.info(f"{', '.join(f'{k} = {v}' for k, v in changed.items())}: mode {self.values['mode']}, {pace} "
                      f"from t = {self.loop.sim.t:.3f} s")

    def _on_reset(self, request: Any, response: Any) -> Any:
        left = self.loop.reset()
        response.success = True
        response.message = f"reset to the initial state at t = 0 s (from t = {left:.6f} s)" + (
            "; still paused" if self.loop.paused else "")
        self.log.info(response.message)
        return response

    def _answer(self, response: Any, outcome: tuple[bool, str]) -> Any:
        response.success, response.message = outcome
        if response.success:
            self.log.info(response.message)
        return response

    def _on_pause(self, request: Any, response: Any) -> Any:
        return self._answer(response, self.loop.pause())

    def _on_resume(self, request: Any, response: Any) -> Any:
        return self._answer(response, self.loop.resume())

    def _on_command(self, msg: Any, info: Any) -> None:
        received = int(info.get("received_timestamp", 0) or 0) if isinstance(info, dict) else 0
        self.loop.offer_command(float(msg.data), "rudder/command", received_wall_ns=received)

    def _on_command_stamped(self, msg: Any) -> None:
        stamp = msg.header.stamp
        self.loop.offer_command(float(msg.vector.x), "rudder/command_stamped",
                                stamp_ns=stamp.sec * 1_000_000_000 + stamp.nanosec)

    # -- the loop's port ----------------------------------------------------------------------------------------

    def take_commands(self) -> int:
        return self.commands.take()

    def wait_for_commands(self, timeout_s: float) -> bool:
        return self.commands.wait(timeout_s)

    def executor_turn(self, timeout_s: float) -> None:
        self.executor.spin_once(timeout_sec=timeout_s)

    def stop_requested(self) -> bool:
        return self.signals.requested

    def info(self, text: str) -> None:
        self.log.info(text)

    def warning(self, text: str, throttle_s: float = 0.0) -> None:
        """A warning, at most once per ``throttle_s`` from each line that calls this. (rclpy's own throttle takes
        this method's one call site for all of them, and raises when two of them ask for different periods: a
        lockstep timeout, 2 s, then a schedule restart, 5 s, stopped the node.)"""
        if throttle_s:
            caller = sys._getframe(1)
            site, now = (caller.f_code, caller.f_lineno), time.monotonic()
            if now - self._warned.get(site, -math.inf) < throttle_s:
                return
            self._warned[site] = now
        self.log.warning(text)

    def _send(self, publisher: Any, msg: Any) -> None:
        """``msg`` on ``publisher`` when someone listens (matched now), counted per topic."""
        if publisher.get_subscription_count():
            publisher.publish(msg)
            self.sent[publisher] = self.sent.get(publisher, 0) + 1

    def _float(self, publisher: Any, value: float) -> None:
        msg = self._float_msg
        msg.data = float(value)
        self._send(publisher, msg)

    def publish_clock(self) -> None:
        """/clock at the current sim time (when enabled and someone listens)."""
        if self.pub_clock is not None:
            msg = self._clock_msg
            msg.clock.sec, msg.clock.nanosec = divmod(stamp_nanoseconds(self.loop.sim.t), 1_000_000_000)
            self._send(self.pub_clock, msg)

    def published_per_topic(self) -> str:
        """How many messages went out on each topic, for the log at exit."""
        counts = sorted((p.topic_name, n) for p, n in self.sent.items())
        return "published per topic: " + (", ".join(f"{topic} {n}" for topic, n in counts) or "none")

    def publish_state(self, groups: frozenset[str]) -> None:
        """The topics of ``groups`` at the current sim time; the node stops (SimulationDiverged) rather than send
        NaN.

        A topic without a subscriber (matched now) is not built nor sent: nobody would get it (the state topics
        are volatile), and a run in lockstep or ``fast`` mode spends much of its time publishing. The controller's
        topics go first: in lockstep it can answer while the rest goes out."""
        sim = self.loop.sim
        s = self.loop.check_state()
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
        if CONTROL in groups:
            self._float(self.pub_heading, wrap_heading(yaw))
            self._send(self.pub_odom, odom)
        if VIEWER in groups:
            self._send(self.pub_pose, pose)
            self._send(self.pub_twist, twist)
            self._publish_waves(s, x, y, yaw)
            if self.pub_rudder is not None:
                self._float(self.pub_rudder, self.loop.rudder.angle)
        if DIAGNOSTICS in groups:
            self._publish_wrenches()
            real_time_factor, step_cost = self.loop.performance()
            if real_time_factor is not None:
                self._float(self.pub_rtf, real_time_factor)
            if step_cost is not None:
                self._float(self.pub_step_cost, step_cost)
        self.live_view.publish(sim)

    def _publish_waves(self, s: np.ndarray, x: float, y: float, yaw: float) -> None:
        """The incident wave at G, μ = β − ψ, and the encounter period 2π/|ω_e| with ω_e = ω − k (V·e_β), V the
        velocity over ground (:func:`encounter_frequency_from_velocity`)."""
        if not any(p is not None and p.get_subscription_count()
                   for p in (self.pub_elevation, self.pub_relative_direction, self.pub_encounter)):
            return
        elevation = float(self.run.waves.elevation(np.array([x]), np.array([y]), self.loop.sim.t)[0])
        if math.isfinite(elevation):
            self._float(self.pub_elevation, elevation)
        if self.wave_direction is None:
            return
        self._float(self.pub_relative_direction, (self.wave_direction - yaw) % (2.0 * math.pi))
        velocity = rotation_matrix(s[3], s[4], s[5]) @ s[6:9]
        omega_e = encounter_frequency_from_velocity(self.wave_omega, self.wave_number, velocity, self.wave_direction)
        if abs(omega_e) > 1e-6:
            self._float(self.pub_encounter, 2.0 * math.pi / abs(omega_e))

    def _publish_wrenches(self) -> None:
        forces_time = self.loop.forces_time
        if forces_time is None:
            return
        sec, nanosec = divmod(stamp_nanoseconds(forces_time), 1_000_000_000)
        msg = self._wrench_msg
        msg.header.stamp.sec, msg.header.stamp.nanosec = sec, nanosec
        for name, load in self.loop.sim.last_forces.items():
            publisher = self.pub_wrench.get(name)
            if publisher is None or not publisher.get_subscription_count() or not np.all(np.isfinite(load)):
                continue
            f, m = msg.wrench.force, msg.wrench.torque
            f.x, f.y, f.z, m.x, m.y, m.z = (float(v) for v in load)
            self._send(publisher, msg)

    def flush(self, timeout_s: float = FLUSH_TIMEOUT_S) -> list[str]:
        """Wait until every subscriber has acknowledged every message sent, at most ``timeout_s`` in all; the
        topics still waiting then."""
        from rclpy.duration import Duration

        end = time.monotonic() + timeout_s
        return [p.topic_name for p in self.publishers()
                if not p.wait_for_all_acked(Duration(seconds=max(0.0, end - time.monotonic())))]

    def wait_for_start(self) -> bool:
        """Before the first state: wait for the lockstep controller and the ``wait_for_subscribers`` topics
        (:func:`.start_gate.wait_for_start`); False when a signal came first."""
        commands = (self.sub_command.topic_name, self.sub_command_stamped.topic_name) if self.lockstep_enabled else ()
        return wait_for_start(self.node, self.publishers(), self.values["wait_for_subscribers"], commands,
                              self.signals, self.executor)


def build_simulator(run: NodeRun) -> SimulatorNode:
    """Read the parameters of the node, build the scenario's simulation and the node's topics."""
    node = run.node
    values = declare_parameters(node, PARAMETERS, runtime_changes=True)
    warn_unknown_parameters(node, PARAMETERS)
    expand_subscriptions(node, values["wait_for_subscribers"], [])  # the names checked before the model is built
    from ..io.scenario import load_scenario  # scipy: imported once the parameters are known good
    from ..simulation import build_simulation

    scenario_path = resolve_config_path(values["scenario"])
    if not Path(scenario_path).is_file():
        raise ParameterError(f"parameter 'scenario': expected an existing scenario file, got {values['scenario']!r}")
    try:
        scenario = load_scenario(scenario_path)
        scenario = replace(scenario, time_step=values["dt"], control=replace(scenario.control, mode="external"))
        started = time.perf_counter()
        built = build_simulation(scenario)
        built.simulation.warm_up()  # before the real-time schedule starts: no late first steps
    except ConfigError as error:
        raise ParameterError(f"parameter 'scenario': {error}") from None
    except ValueError as error:
        raise ParameterError(f"scenario {scenario_path}: {error}") from None
    sim_node = SimulatorNode(node, values, built)
    sim_node.signals, sim_node.executor = run.signals, run.executor
    node.get_logger().info(
        f"{scenario.ship.name}, {scenario.model}, sea {scenario.sea.kind}: dt {built.simulation.dt:g} s, mode "
        f"{values['mode']}{' lockstep' if values['lockstep'] else ''}; model built in "
        f"{time.perf_counter() - started:.2f} s")
    return sim_node


def _spin(run: NodeRun, sim_node: SimulatorNode) -> int:
    freeze_startup_garbage()  # no full collection walks the imports and the model while stepping
    try:
        if sim_node.wait_for_start():
            sim_node.loop.run()
    except SimulationDiverged as error:
        print(f"{PROGRAM}: error: {str(error).splitlines()[0]}", flush=True, file=sys.stderr)
        return 1
    unacknowledged = sim_node.flush()
    if unacknowledged:
        run.node.get_logger().warning(f"exiting with messages not acknowledged on {', '.join(unacknowledged)}")
    run.node.get_logger().info(sim_node.loop.summary())
    run.node.get_logger().info(sim_node.published_per_topic())
    return 0


def main(argv: list[str] | None = None) -> int:
    """Console script ``simulator``; returns the exit status (0, 1 diverged, 2 bad parameters)."""
    return run_node(PROGRAM, argv, build_simulator, _spin)


if __name__ == "__main__":
    raise SystemExit(main())
