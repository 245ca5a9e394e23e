"""The autopilot node as a separate process over real DDS: the library law, its sign, sim time, bad parameters.

Each test its own domain id (``reserve_domain_id``). The test process plays the simulator: it publishes heading
and odom and reads rudder/command.
"""

from __future__ import annotations

import math
import re
import subprocess
import sys

import pytest
import yaml
from ros_harness import ROOT, NodeProcess, Probe, ros_arguments, ros_environment
from ros_test_support import reserve_domain_id

from ship_sim_ros.nodes.autopilot import PARAMETERS
from ship_sim_ros.physics.control.autopilot import HeadingAutopilot

pytest.importorskip("rclpy")

AUTOPILOT = "ship_sim_ros.nodes.autopilot"
RCL_ERROR = re.compile(r"^\[ERROR\] \[[\d.]+\] \[rcl\]: ")


@pytest.fixture
def probe():
    made = Probe(reserve_domain_id())
    yield made
    made.close()


def odom_message(stamp_ns: int, yaw_rate: float, roll_rate: float = 0.0):
    from nav_msgs.msg import Odometry

    msg = Odometry()
    msg.header.stamp.sec, msg.header.stamp.nanosec = divmod(stamp_ns, 1_000_000_000)
    msg.header.frame_id, msg.child_frame_id = "odom", "base_link"
    msg.twist.twist.angular.x, msg.twist.twist.angular.z = roll_rate, yaw_rate
    return msg


def test_default_parameter_file_matches_the_code():
    values = yaml.safe_load((ROOT / "config" / "autopilot.yaml").read_text())["/**"]["ros__parameters"]
    assert values == {p.name: p.default for p in PARAMETERS}


def test_answers_each_state_with_the_library_law(probe, tmp_path):
    """respond_to_state: one command per (heading, odom) pair, equal to HeadingAutopilot, with the thesis sign."""
    from nav_msgs.msg import Odometry
    from std_msgs.msg import Float64

    commands = probe.subscribe("rudder/command", Float64)
    heading_pub = probe.publisher("heading", Float64)
    odom_pub = probe.publisher("odom", Odometry)
    setpoint_pub = probe.publisher("heading/setpoint", Float64)
    probe.start(NodeProcess(AUTOPILOT, tmp_path, probe.domain_id, None, {"respond_to_state": True, "rate_hz": 50.0,
                                                          "heading_setpoint_deg": 10, "ci_per_s": 0.1}))
    probe.wait_for(lambda: heading_pub.get_subscription_count() and odom_pub.get_subscription_count()
                   and setpoint_pub.get_subscription_count() and probe.node.count_publishers("/rudder/command"),
                   30.0, "the autopilot's topics")
    reference = HeadingAutopilot(0.88, 0.85, 0.1, math.radians(10.0))
    states = [(math.radians(20.0), 0.0), (math.radians(20.0), 0.01), (math.radians(5.0), -0.02),
              (math.radians(-175.0), 0.0), (math.nan, 0.0), (math.radians(12.0), 0.0)]
    expected = []
    for k, (heading, yaw_rate) in enumerate(states):
        heading_pub.publish(Float64(data=heading))
        odom_pub.publish(odom_message(k * 20_000_000, yaw_rate))
        if math.isnan(heading):
            continue  # ignored: no answer to an odom without a fresh, finite heading
        expected.append(reference.command(heading, yaw_rate, 0.02))
        count = len(expected)
        probe.wait_for(lambda: len(commands) >= count, 10.0, f"the answer to state {k}")  # noqa: B023
    assert [c.data for c in commands] == pytest.approx(expected, abs=1e-15)
    # Bow 10 degrees to port of the set-point: starboard rudder (positive), which turns the ship back.
    assert commands[0].data == pytest.approx(0.88 * math.radians(10.0), rel=5e-3) and commands[0].data > 0
    # The error is wrapped: -175 degrees is 175 degrees to port of +10 the short way round: full starboard rudder.
    assert commands[3].data == pytest.approx(math.radians(35.0))
    setpoint_pub.publish(Float64(data=math.radians(12.0)))
    probe.wait_for(lambda: "heading set-point 12.00" in probe.processes[0].output(), 10.0, "the new set-point")
    heading_pub.publish(Float64(data=math.radians(12.0)))
    odom_pub.publish(odom_message(len(states) * 20_000_000, 0.0))
    probe.wait_for(lambda: len(commands) > len(expected), 10.0, "the answer after the set-point change")
    assert abs(commands[-1].data) < 2e-3  # on the new set-point: only the small integral term is left
    assert "ignoring a non-finite heading" in probe.processes[0].output()


def test_timer_follows_sim_time(probe, tmp_path):
    """use_sim_time: one command each time /clock reaches a multiple of 1/rate_hz, none in between.

    The clock runs about a hundred times faster than the wall clock: a 10 s period, 1 s ticks, 300 s of sim time in
    a few seconds. After each tick that completes a period the test waits for that period's command before the next
    tick, so the count does not depend on how fast the ticks are taken; a timer on the wall clock would not send
    its first command for 10 s.
    """
    from nav_msgs.msg import Odometry
    from rosgraph_msgs.msg import Clock
    from std_msgs.msg import Float64

    commands = probe.subscribe("rudder/command", Float64)
    clock_pub = probe.publisher("/clock", Clock)
    heading_pub = probe.publisher("heading", Float64)
    odom_pub = probe.publisher("odom", Odometry)
    autopilot = probe.start(NodeProcess(AUTOPILOT, tmp_path, probe.domain_id, None,
                                        {"use_sim_time": True, "rate_hz": 0.1}))
    probe.wait_for(lambda: clock_pub.get_subscription_count() and heading_pub.get_subscription_count()
                   and odom_pub.get_subscription_count() and probe.node.count_publishers("/rudder/command"),
                   30.0, "the autopilot's topics")

    def publish_clock(ns: int) -> None:
        msg = Clock()
        msg.clock.sec, msg.clock.nanosec = divmod(ns, 1_000_000_000)
        clock_pub.publish(msg)

    publish_clock(0)
    heading_pub.publish(Float64(data=0.05))
    odom_pub.publish(odom_message(0, 0.0))
    odom_pub.publish(odom_message(0, math.nan))  # ignored with a warning, taken after the good odom before it
    probe.wait_for(lambda: "holding the initial heading" in autopilot.output()
                   and "ignoring a non-finite yaw rate" in autopilot.output(), 10.0, "the first heading and odom")
    periods, ticks_per_period = 30, 10
    for tick in range(1, periods * ticks_per_period + 1):
        publish_clock(tick * 1_000_000_000)
        if tick % ticks_per_period == 0:
            due = tick // ticks_per_period
            probe.wait_for(lambda: len(commands) >= due, 5.0, f"the command at {tick} s of sim time")  # noqa: B023
            assert len(commands) == due, f"{len(commands)} commands by {tick} s of sim time"
    assert probe.stop_all() == {"autopilot": 0}
    assert f"stopped after {periods} commands" in autopilot.output()
    assert len(commands) == periods
    assert all(c.data == 0.0 for c in commands)  # heading = set-point, no yaw rate: no rudder


BAD_AUTOPILOT_PARAMETERS = [
    ({"c1": -1.0}, "c1"),
    ({"rate_hz": 0.0}, "rate_hz"),
    ({"heading_setpoint_deg": "north"}, "heading_setpoint_deg"),
    ({"respond_to_state": "maybe"}, "respond_to_state"),
    ({"max_rudder_deg": -35.0}, "max_rudder_deg"),
]


def test_bad_parameters_exit_with_one_line():
    env = ros_environment(reserve_domain_id())
    runs = [(key, subprocess.Popen([sys.executable, "-m", AUTOPILOT, *ros_arguments(None, params)], cwd=ROOT, text=True,
                                   env=env, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                                   stderr=subprocess.PIPE))
            for params, key in BAD_AUTOPILOT_PARAMETERS]
    for key, process in runs:
        out, err = process.communicate(timeout=60)
        lines = [line for line in err.splitlines() if line.strip() and not RCL_ERROR.match(line)]
        assert process.returncode == 2, (key, out, err)
        assert len(lines) == 1 and lines[0].startswith("autopilot: error:") and key in lines[0], (key, err)
        assert "Traceback" not in err + out


def test_gains_and_setpoint_change_at_runtime(probe, tmp_path):
    """``ros2 param set`` on the gains and the set-point: the next command uses the new values; a bad value or a
    start-up parameter is refused with a reason, and the law goes on with the values it had."""
    from nav_msgs.msg import Odometry
    from ros_calls import get_parameters, set_parameter, set_parameters
    from std_msgs.msg import Float64

    commands = probe.subscribe("rudder/command", Float64)
    heading_pub = probe.publisher("heading", Float64)
    odom_pub = probe.publisher("odom", Odometry)
    setpoint_pub = probe.publisher("heading/setpoint", Float64)
    autopilot = probe.start(NodeProcess(AUTOPILOT, tmp_path, probe.domain_id, None, {
        "respond_to_state": True, "rate_hz": 50.0, "heading_setpoint_deg": 10}))
    probe.wait_for(lambda: heading_pub.get_subscription_count() and odom_pub.get_subscription_count()
                   and setpoint_pub.get_subscription_count() and probe.node.count_publishers("/rudder/command"),
                   30.0, "the autopilot's topics")
    reference = HeadingAutopilot(0.88, 0.85, 0.0, math.radians(10.0))
    state = [0]

    def answer(heading_deg: float, yaw_rate: float) -> float:
        """Publish one state; the autopilot's answer, checked against the reference law."""
        k = state[0]
        state[0] += 1
        heading_pub.publish(Float64(data=math.radians(heading_deg)))
        odom_pub.publish(odom_message(k * 20_000_000, yaw_rate))
        probe.wait_for(lambda: len(commands) > k, 10.0, f"the answer to state {k}")
        assert len(commands) == k + 1
        expected = reference.command(math.radians(heading_deg), yaw_rate, 0.02)
        assert commands[k].data == pytest.approx(expected, abs=1e-15), k
        return commands[k].data

    first = answer(20.0, 0.01)
    assert first == pytest.approx(0.88 * math.radians(10.0) + 0.85 * 0.01)

    result = set_parameter(probe, "/autopilot", "c1", 0.5)
    assert result.successful, result.reason
    reference.c1 = 0.5
    assert answer(20.0, 0.01) == pytest.approx(0.5 * math.radians(10.0) + 0.85 * 0.01)

    results = set_parameters(probe, "/autopilot", {"c2_s": 2, "heading_setpoint_deg": 15.0})  # an integer too
    assert all(r.successful for r in results.values()), results
    reference.c2, reference.heading_reference = 2.0, math.radians(15.0)
    assert answer(20.0, 0.01) == pytest.approx(0.5 * math.radians(5.0) + 2.0 * 0.01)

    results = set_parameters(probe, "/autopilot", {"ci_per_s": 0.2, "max_rudder_deg": 2.0})
    assert all(r.successful for r in results.values()), results
    reference.ci, reference.max_rudder, reference.integral_limit = 0.2, math.radians(2.0), math.radians(2.0)
    assert answer(30.0, 0.0) == pytest.approx(math.radians(2.0))  # 0.5 * 15 deg, saturated at the new 2 deg

    refused = {
        ("c1", math.nan): "parameter 'c1': expected a number >= 0 and <= 100, got nan",
        ("c1", math.inf): "got inf",
        ("c1", -1.0): "got -1.0",
        ("c1", 1e30): "got 1e+30",
        ("c2_s", "high"): "parameter 'c2_s': expected a number >= 0 and <= 1000, got 'high'",
        ("max_rudder_deg", 0.0): "parameter 'max_rudder_deg': expected a number > 0 and <= 90, got 0.0",
        ("heading_setpoint_deg", None): "got no value (it cannot be unset)",
        ("heading_setpoint_deg", 1e30): "expected a number >= -360 and <= 360",
        ("rate_hz", 20.0): "Trying to set a read-only parameter: rate_hz",
        ("respond_to_state", False): "read-only parameter: respond_to_state",
    }
    for (name, value), reason in refused.items():
        result = set_parameter(probe, "/autopilot", name, value)
        assert not result.successful and reason in result.reason, (name, value, result.reason)
    assert get_parameters(probe, "/autopilot", ["c1", "c2_s", "ci_per_s", "max_rudder_deg", "heading_setpoint_deg",
                                               "rate_hz"]) == {
        "c1": 0.5, "c2_s": 2, "ci_per_s": 0.2, "max_rudder_deg": 2.0, "heading_setpoint_deg": 15.0, "rate_hz": 50.0}
    answer(16.0, 0.0)  # still the accepted values
    assert "refused a parameter change: parameter 'c1'" in autopilot.output()

    # A heading/setpoint message changes the set-point, and the parameter shows it (in [-180, 180) degrees).
    setpoint_pub.publish(Float64(data=math.radians(400.0)))
    probe.wait_for(lambda: "heading set-point 400.00" in autopilot.output(), 10.0, "the set-point message")
    shown = get_parameters(probe, "/autopilot", ["heading_setpoint_deg"])["heading_setpoint_deg"]
    assert shown == pytest.approx(40.0, abs=1e-9)
    reference.heading_reference = math.radians(400.0)
    answer(41.0, 0.0)
