#!/usr/bin/env python3
"""An external controller for the ship_sim_ros simulator: heading keeping with rudder roll damping (RRD).

It replaces the ``autopilot`` node over topics, with no change to the simulator::

    simulator --ros-args -r __ns:=/ship1 -p lockstep:=true -p mode:=fast
    python examples/rudder_roll_damping_controller.py --ros-args -r __ns:=/ship1 -p roll_rate_gain_s:=4.0

Control law (angles in rad, positive rudder = trailing edge to starboard = starboard turn)::

    δ = sat( c1 e + c2 r − k_p p ),      e = wrap(ψ − ψ_ref)

- ``c1 e + c2 r`` is the library heading autopilot (Koskinen 2012, eq. 12, in REP 103 axes:
  :class:`ship_sim_ros.physics.control.autopilot.HeadingAutopilot`): bow to port of the reference (e > 0) or swinging
  to port (r > 0) gives starboard rudder, which turns the ship back.
- ``− k_p p`` damps roll. Sign check (docs/conventions.md): positive roll φ lifts the port side, so p > 0 rolls
  the ship towards starboard-down. Starboard rudder (δ > 0) pushes the stern to port: the rudder's side force
  ``Y > 0`` (body y to port) acts at the rudder's centre of effort, below G (z_R < 0), so its roll moment is
  ``K = −z_R Y > 0``, the same direction as p > 0. To oppose p > 0 the rudder must go to port (δ < 0): hence
  ``−k_p p`` with k_p > 0. (In the ro-ro's default quartering sea, 120 s of the unified model give roll RMS
  7.9° with k_p = 0, 5.0° with k_p = 5 s, and 9.7° with the sign reversed, k_p = −2 s.) The yaw that the roll
  rudder causes is slow against the wave-frequency roll and is corrected by the heading terms.

The steering gear limits what RRD can do: the ship files' rate limit (2.32°/s full scale, the SOLAS minimum)
lets the rudder follow only a few degrees at the roll frequency; RRD ships are fitted with 15-20°/s gears.

Topics (relative, so ``-r __ns:=`` applies): subscribes ``heading`` (std_msgs/Float64), ``odom``
(nav_msgs/Odometry: ``twist.twist.angular.x`` = p, ``.angular.z`` = r; the simulator sends both at every lockstep
exchange); publishes ``rudder/command_stamped``
(geometry_msgs/Vector3Stamped, ``vector.x`` = δ, stamped with the state it answers), once per published state.
The stamp lets the simulator's lockstep match each answer to its state exactly, even after a late answer. With
``-p stamped:=false`` it publishes std_msgs/Float64 on ``rudder/command`` instead.

Parameters: ``c1`` (0.88), ``c2_s`` (0.85), ``roll_rate_gain_s`` (k_p, 4.0), ``max_rudder_deg`` (35),
``heading_setpoint_deg`` (unset: the first heading received), ``stamped`` (true).
"""

from __future__ import annotations

import math
import signal
import sys
from typing import Any

from ship_sim_ros.physics.control.autopilot import HeadingAutopilot


class RudderRollDampingLaw:
    """δ = sat(c1 e + c2 r − k_p p) [rad]; the heading part is the library autopilot (module docstring)."""

    def __init__(self, c1: float = 0.88, c2: float = 0.85, roll_rate_gain: float = 4.0, heading_reference: float = 0.0,
                 max_rudder: float = math.radians(35.0)) -> None:
        self.heading = HeadingAutopilot(c1, c2, 0.0, heading_reference, max_rudder=max_rudder)
        self.roll_rate_gain = float(roll_rate_gain)
        self.max_rudder = float(max_rudder)

    def command(self, heading: float, yaw_rate: float, roll_rate: float) -> float:
        """Rudder command [rad] for the REP 103 heading ψ, yaw rate r and roll rate p."""
        error = self.heading.error(heading)
        delta = self.heading.c1 * error + self.heading.c2 * yaw_rate - self.roll_rate_gain * roll_rate
        return min(max(delta, -self.max_rudder), self.max_rudder)


class RudderRollDampingController:
    """The node: pairs each ``odom`` with a ``heading`` received after the previous answer, and answers once."""

    def __init__(self, node: Any) -> None:
        from geometry_msgs.msg import Vector3Stamped
        from nav_msgs.msg import Odometry
        from rcl_interfaces.msg import ParameterDescriptor
        from std_msgs.msg import Float64

        def number(name: str, default: float | None) -> float | None:
            value = node.declare_parameter(name, default, ParameterDescriptor(dynamic_typing=True)).value
            if value is not None and (isinstance(value, bool) or not isinstance(value, (int, float))):
                raise ValueError(f"parameter '{name}': expected a number, got {value!r}")
            return None if value is None else float(value)

        self.node = node
        setpoint = number("heading_setpoint_deg", None)
        self.law = RudderRollDampingLaw(number("c1", 0.88), number("c2_s", 0.85), number("roll_rate_gain_s", 4.0),
                                        0.0 if setpoint is None else math.radians(setpoint),
                                        math.radians(number("max_rudder_deg", 35.0)))
        self.setpoint_known = setpoint is not None
        self.stamped = bool(node.declare_parameter("stamped", True).value)
        self.heading: float | None = None
        self.odom: Any = None
        self.answered_stamp: tuple[int, int] | None = None
        self.answers = 0
        self.Float64, self.Vector3Stamped = Float64, Vector3Stamped
        node.create_subscription(Float64, "heading", self.on_heading, 10)
        node.create_subscription(Odometry, "odom", self.on_odom, 10)
        if self.stamped:
            self.publisher = node.create_publisher(Vector3Stamped, "rudder/command_stamped", 10)
        else:
            self.publisher = node.create_publisher(Float64, "rudder/command", 10)

    def on_heading(self, msg: Any) -> None:
        if not math.isfinite(msg.data):
            return
        if not self.setpoint_known:
            self.law.heading.heading_reference = msg.data
            self.setpoint_known = True
        self.heading = msg.data
        self.answer_if_ready()

    def on_odom(self, msg: Any) -> None:
        self.odom = msg
        self.answer_if_ready()

    def answer_if_ready(self) -> None:
        if self.heading is None or self.odom is None:
            return
        stamp = (self.odom.header.stamp.sec, self.odom.header.stamp.nanosec)
        if stamp == self.answered_stamp:
            return
        angular = self.odom.twist.twist.angular
        delta = self.law.command(self.heading, angular.z, angular.x)
        if not math.isfinite(delta):
            return
        self.answered_stamp = stamp
        self.heading = None
        if self.stamped:
            out = self.Vector3Stamped()
            out.header.stamp = self.odom.header.stamp
            out.header.frame_id = self.odom.child_frame_id
            out.vector.x = delta
        else:
            out = self.Float64(data=delta)
        self.publisher.publish(out)
        self.answers += 1


def main(argv: list[str] | None = None) -> int:
    """Run the controller until SIGINT or SIGTERM."""
    import rclpy
    from rclpy.executors import SingleThreadedExecutor
    from rclpy.signals import SignalHandlerOptions

    rclpy.init(args=sys.argv if argv is None else argv, signal_handler_options=SignalHandlerOptions.NO)
    stop = []
    for sig in (signal.SIGINT, signal.SIGTERM):
        signal.signal(sig, lambda *_: stop.append(True))
    node = rclpy.create_node("rudder_roll_damping_controller")
    try:
        controller = RudderRollDampingController(node)
    except ValueError as error:
        print(f"rudder_roll_damping_controller: error: {error}", file=sys.stderr)
        return 2
    law = controller.law
    node.get_logger().info(f"heading + rudder roll damping: c1 {law.heading.c1:g}, c2 {law.heading.c2:g} s, "
                           f"k_p {law.roll_rate_gain:g} s")
    executor = SingleThreadedExecutor()
    executor.add_node(node)
    while not stop:
        executor.spin_once(timeout_sec=0.05)
    node.get_logger().info(f"stopped after {controller.answers} commands")
    node.destroy_node()
    rclpy.shutdown()
    return 0


if __name__ == "__main__":
    sys.exit(main())
