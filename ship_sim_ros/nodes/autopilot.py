"""``autopilot``: the heading autopilot of Koskinen (2012, eq. 12) as a ROS 2 node.

Usage (defaults in config/autopilot.yaml)::

    ros2 run ship_sim_ros autopilot --ros-args -r __ns:=/ship1 --params-file config/autopilot.yaml \
        -p heading_setpoint_deg:=30.0

The control law is :class:`ship_sim_ros.physics.control.autopilot.HeadingAutopilot` (δ = c1 e + c2 r + c_i ∫e, e the
wrapped heading error, positive δ = starboard turn), fed with ``heading`` (std_msgs/Float64, ENU yaw) and the
yaw rate ``twist.twist.angular.z`` of ``odom`` (nav_msgs/Odometry, body frame): the simulator's controller topics,
which it sends at every lockstep exchange. It publishes ``rudder/command`` (std_msgs/Float64, rad):

- every ``1/rate_hz`` on the node's clock (sim time with ``use_sim_time``: the timer follows ``/clock``), from
  the latest heading and yaw rate, with ``dt = 1/rate_hz``; or
- with ``respond_to_state: true``, once for each published state: when a new ``odom`` and a ``heading``
  received after the previous answer have both arrived. ``dt`` is then the difference of the odom stamps (the
  first answer uses ``1/rate_hz``). This is what the simulator's lockstep expects: one answer per state, the
  command held until the next (set ``rate_hz`` to the rate of the exchanges, ``1/control_period_s``).

The set-point is ``heading_setpoint_deg`` when given, else the first heading received (hold the course), and any
``heading/setpoint`` message (std_msgs/Float64, rad) replaces it. Non-finite inputs are ignored with a warning.

Runtime parameters (``ros2 param set``): the gains ``c1``, ``c2_s``, ``ci_per_s``, the limits ``max_rudder_deg``,
``integral_limit_deg`` and the set-point ``heading_setpoint_deg`` take effect at the next command; a bad value
(NaN, inf, negative, out of range, wrong type) is refused with the one-line reason, and ``rate_hz`` and
``respond_to_state`` are read-only. ``heading_setpoint_deg`` always shows the set-point in use: a
``heading/setpoint`` message or the held first heading sets it too (in [−180, 180)). A new ``ci_per_s`` keeps
the accumulated ∫e.
"""

from __future__ import annotations

import math
from typing import Any

from ..physics.control.autopilot import HeadingAutopilot
from ..runtime.pacing import ServiceSlot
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

__all__ = ["PARAMETERS", "SETPOINT_PARAMETER", "AutopilotNode", "main"]

PROGRAM = "autopilot"
SERVICE_INTERVAL_S = 0.01
"""With ``respond_to_state``, the executor (parameters, services) gets a turn every this much wall time; the
state topics are taken directly from their subscriptions (:class:`SubscriptionWaiter`) as soon as they arrive."""

PARAMETERS: tuple[Param, ...] = (
    Param("rate_hz", "float", 10.0, "command rate on the node's clock; 1/rate_hz is the controller's dt [Hz]",
          exclusive_minimum=0.0, maximum=1000.0),
    Param("respond_to_state", "bool", False, "answer each published state (heading + odom) once, no timer"),
    Param("c1", "float", 0.88, "heading gain [rad rudder / rad error] (thesis Appendix B, test 2)", minimum=0.0,
          maximum=100.0, dynamic=True),
    Param("c2_s", "float", 0.85, "yaw-rate gain [s]", minimum=0.0, maximum=1000.0, dynamic=True),
    Param("ci_per_s", "float", 0.0, "integral gain [1/s]; 0 = off", minimum=0.0, maximum=100.0, dynamic=True),
    Param("max_rudder_deg", "float", 35.0, "command saturation [deg]", exclusive_minimum=0.0, maximum=90.0,
          dynamic=True),
    Param("integral_limit_deg", "float", 0.0, "bound on the integral term [deg]; 0 = max_rudder_deg", minimum=0.0,
          maximum=90.0, dynamic=True),
)
SETPOINT_PARAMETER = Param("heading_setpoint_deg", "float", 0.0,
                           "ENU heading to hold [deg]; not set = the first heading received", minimum=-360.0,
                           maximum=360.0, dynamic=True)


def _stamp_ns(stamp: Any) -> int:
    return int(stamp.sec) * 1_000_000_000 + int(stamp.nanosec)


def _wrapped_degrees(angle: float) -> float:
    """An angle [rad] in degrees in [−180, 180)."""
    return (math.degrees(angle) + 180.0) % 360.0 - 180.0


class AutopilotNode:
    """Subscriptions, the timer or the state answers, and the library autopilot behind them."""

    def __init__(self, node: Any, values: dict[str, Any], setpoint: float | None) -> None:
        from nav_msgs.msg import Odometry
        from rclpy.qos import QoSProfile, ReliabilityPolicy
        from std_msgs.msg import Float64

        self.node = node
        self.log = node.get_logger()
        self.values = values
        max_rudder = math.radians(values["max_rudder_deg"])
        limit = math.radians(values["integral_limit_deg"]) or None
        self.autopilot = HeadingAutopilot(values["c1"], values["c2_s"], values["ci_per_s"],
                                          0.0 if setpoint is None else setpoint, max_rudder=max_rudder,
                                          integral_limit=limit)
        self.setpoint_known = setpoint is not None
        self.period = 1.0 / values["rate_hz"]
        self.respond_to_state = values["respond_to_state"]
        self.heading: float | None = None
        self.heading_fresh = False
        self.yaw_rate: float | None = None
        self.state_stamp_ns: int | None = None
        self.answered_stamp_ns: int | None = None
        self.commands_sent = 0
        self.msg_float = Float64
        qos = QoSProfile(depth=10, reliability=ReliabilityPolicy.RELIABLE)
        # Subscriptions before the publisher: a lockstep simulator that sees our command publisher can rely on
        # them being announced already.
        self.subscriptions = (node.create_subscription(Float64, "heading", self._on_heading, qos),
                              node.create_subscription(Odometry, "odom", self._on_odom, qos),
                              node.create_subscription(Float64, "heading/setpoint", self._on_setpoint, qos))
        self.pub_command = node.create_publisher(Float64, "rudder/command", qos)
        self.timer = None if self.respond_to_state else node.create_timer(self.period, self._on_timer)
        self._showing_setpoint = False
        watch_parameters(node, (*PARAMETERS, SETPOINT_PARAMETER), self.apply_parameters)

    def apply_parameters(self, changed: dict[str, Any]) -> None:
        """Accepted runtime changes: the next command uses them."""
        self.values.update(changed)
        pilot = self.autopilot
        if "c1" in changed:
            pilot.c1 = changed["c1"]
        if "c2_s" in changed:
            pilot.c2 = changed["c2_s"]
        if "ci_per_s" in changed:
            pilot.ci = changed["ci_per_s"]
        if "max_rudder_deg" in changed or "integral_limit_deg" in changed:
            pilot.max_rudder = math.radians(self.values["max_rudder_deg"])
            pilot.integral_limit = math.radians(self.values["integral_limit_deg"]) or pilot.max_rudder
        if SETPOINT_PARAMETER.name in changed:
            if self._showing_setpoint:
                return  # the parameter only shows a set-point already in use (_show_setpoint)
            pilot.heading_reference = math.radians(changed[SETPOINT_PARAMETER.name])
            self.setpoint_known = True
        self.log.info("parameters: " + ", ".join(f"{name} {value:g}" for name, value in changed.items()))

    def _show_setpoint(self, value: float) -> None:
        """Keep ``heading_setpoint_deg`` equal to a set-point that came from elsewhere (topic, first heading)."""
        from rclpy.parameter import Parameter

        self._showing_setpoint = True
        try:
            self.node.set_parameters([Parameter(SETPOINT_PARAMETER.name, value=_wrapped_degrees(value))])
        finally:
            self._showing_setpoint = False

    def _on_setpoint(self, msg: Any) -> None:
        value = float(msg.data)
        if not math.isfinite(value):
            self.log.warning(f"ignoring a non-finite heading/setpoint ({value})", throttle_duration_sec=2.0)
            return
        self.autopilot.heading_reference = value
        self.setpoint_known = True
        self._show_setpoint(value)
        self.log.info(f"heading set-point {math.degrees(value):.2f}°")

    def _on_heading(self, msg: Any) -> None:
        value = float(msg.data)
        if not math.isfinite(value):
            self.log.warning(f"ignoring a non-finite heading ({value})", throttle_duration_sec=2.0)
            return
        if not self.setpoint_known:
            self.autopilot.heading_reference = value
            self.setpoint_known = True
            self._show_setpoint(value)
            self.log.info(f"holding the initial heading {math.degrees(value):.2f}°")
        self.heading = value
        self.heading_fresh = True
        self._answer_if_ready()

    def _on_odom(self, msg: Any) -> None:
        value = float(msg.twist.twist.angular.z)
        if not math.isfinite(value):
            self.log.warning(f"ignoring a non-finite yaw rate ({value})", throttle_duration_sec=2.0)
            return
        self.yaw_rate = value
        self.state_stamp_ns = _stamp_ns(msg.header.stamp)
        self._answer_if_ready()

    def _answer_if_ready(self) -> None:
        if not self.respond_to_state or not self.heading_fresh or self.state_stamp_ns is None:
            return
        if self.state_stamp_ns == self.answered_stamp_ns:
            return
        if self.answered_stamp_ns is None or self.state_stamp_ns <= self.answered_stamp_ns:
            dt = self.period
        else:
            dt = (self.state_stamp_ns - self.answered_stamp_ns) / 1e9
        self.answered_stamp_ns = self.state_stamp_ns
        self.heading_fresh = False
        self._send(dt)

    def _on_timer(self) -> None:
        if self.heading is None or self.yaw_rate is None:
            self.log.info("waiting for heading and odom", throttle_duration_sec=5.0)
            return
        self._send(self.period)

    def _send(self, dt: float) -> None:
        command = self.autopilot.command(self.heading, self.yaw_rate, dt)
        self.pub_command.publish(self.msg_float(data=command))
        self.commands_sent += 1


def _read_setpoint(node: Any) -> float | None:
    from rcl_interfaces.msg import ParameterDescriptor

    descriptor = ParameterDescriptor(description=f"{SETPOINT_PARAMETER.description} "
                                     f"({SETPOINT_PARAMETER.expectation()}); changes at runtime",
                                     dynamic_typing=True)
    value = node.declare_parameter(SETPOINT_PARAMETER.name, None, descriptor).value
    if value is None:
        return None
    try:
        return math.radians(SETPOINT_PARAMETER.coerce(value))
    except ParameterError:
        raise ParameterError(f"parameter '{SETPOINT_PARAMETER.name}': expected {SETPOINT_PARAMETER.expectation()} "
                             f"(or leave it unset to hold the first heading), got {value!r}") from None


def _setup(run: NodeRun) -> tuple[AutopilotNode, dict[str, Any]]:
    values = declare_parameters(run.node, PARAMETERS, runtime_changes=True)
    setpoint = _read_setpoint(run.node)
    warn_unknown_parameters(run.node, (*PARAMETERS, SETPOINT_PARAMETER))
    return AutopilotNode(run.node, values, setpoint), values


def _spin(run: NodeRun, prepared: tuple[AutopilotNode, dict[str, Any]]) -> int:
    pilot, values = prepared
    how = "answering each state" if pilot.respond_to_state else f"at {values['rate_hz']:g} Hz"
    run.node.get_logger().info(f"c1 {values['c1']:g}, c2 {values['c2_s']:g} s, ci {values['ci_per_s']:g} /s, {how}")
    executor = run.executor
    freeze_startup_garbage()
    if pilot.respond_to_state:  # answer each state as soon as it is here: no executor turn per message
        waiter = SubscriptionWaiter(run.node.context, pilot.subscriptions)
        slot = ServiceSlot(SERVICE_INTERVAL_S)
        while not run.signals.requested:
            if slot.due():
                executor.spin_once(timeout_sec=0.0)
            waiter.take()
            if waiter.wait(min(0.05, slot.left())):
                waiter.take()
    run.spin_until_stopped()
    run.node.get_logger().info(f"stopped after {pilot.commands_sent} commands")
    return 0


def main(argv: list[str] | None = None) -> int:
    """Console script ``autopilot``; returns the exit status (0, or 2 for bad parameters)."""
    return run_node(PROGRAM, argv, _setup, _spin)


if __name__ == "__main__":
    raise SystemExit(main())
