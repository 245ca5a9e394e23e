"""The simulator node as a separate process over real DDS: its topics, commands, timeouts and bad parameters.

Each test its own domain id (``reserve_domain_id``). The box barge in the unified 5dof model
(test/data/nodes_barge_5dof.yaml) keeps the runs short.
"""

from __future__ import annotations

import math
import re
import subprocess
import sys

import numpy as np
import pytest
import yaml
from ros_harness import DATA, ROOT, NodeProcess, Probe, ros_arguments, ros_environment, stamp_ns
from ros_test_support import reserve_domain_id

from ship_sim_ros.io.scenario import load_scenario
from ship_sim_ros.nodes.simulator import PARAMETERS
from ship_sim_ros.physics.common.constants import GRAVITY
from ship_sim_ros.physics.common.kinematics import quaternion_from_euler, wrap_heading
from ship_sim_ros.physics.sea.waves import wavenumber
from ship_sim_ros.simulation import build_simulation, wave_field

pytest.importorskip("rclpy")

SIMULATOR = "ship_sim_ros.nodes.simulator"
BARGE = DATA / "nodes_barge_5dof.yaml"
EVERY_STATE = {"viewer_rate_hz": 50.0, "diagnostics_rate_hz": 50.0}
"""Every topic group at every state of dt 0.02 s (each group's default rate is lower), for the tests that follow
each state on pose, rudder/angle or the wrenches."""


@pytest.fixture
def probe_factory():
    probes: list[Probe] = []

    def make(domain_id: int, namespace: str = "/", name: str = "test_probe") -> Probe:
        probes.append(Probe(domain_id, namespace, name))
        return probes[-1]

    yield make
    for probe in probes:
        probe.close()


def yaw_of(q) -> float:
    return math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))


def test_default_parameter_file_matches_the_code():
    values = yaml.safe_load((ROOT / "config" / "simulator.yaml").read_text())["/**"]["ros__parameters"]
    assert values == {p.name: p.default for p in PARAMETERS}


def test_quaternion_and_heading_helpers():
    # R = Rz Ry Rx: a pure yaw of 90 degrees is the quaternion (0, 0, sin 45, cos 45).
    assert quaternion_from_euler(0.0, 0.0, math.pi / 2) == pytest.approx((0, 0, math.sqrt(0.5), math.sqrt(0.5)))
    assert wrap_heading(0.1234) == 0.1234
    assert wrap_heading(math.pi + 0.1) == pytest.approx(-math.pi + 0.1)


def test_state_topics_in_a_namespace(probe_factory, tmp_path):
    """Every state topic arrives under the namespace, stamped with sim time, consistent with the scenario."""
    from geometry_msgs.msg import PoseStamped, TwistStamped, WrenchStamped
    from nav_msgs.msg import Odometry
    from rosgraph_msgs.msg import Clock
    from std_msgs.msg import Float64

    ns = "/ship_a"
    domain = reserve_domain_id()
    probe = probe_factory(domain)
    float_topics = ["heading", "wave/elevation", "wave/relative_direction", "wave/encounter_period", "rudder/angle",
                    "sim/real_time_factor", "sim/step_cost_s"]
    run = build_simulation(load_scenario(BARGE))
    force_names = [m.name for m in run.simulation.dynamics.force_models]
    got = {t: probe.subscribe(f"{ns}/{t}", Float64) for t in float_topics}
    poses = probe.subscribe(f"{ns}/pose", PoseStamped)
    twists = probe.subscribe(f"{ns}/twist", TwistStamped)
    odoms = probe.subscribe(f"{ns}/odom", Odometry)
    clocks = probe.subscribe("/clock", Clock)
    wrenches = {n: probe.subscribe(f"{ns}/wrench/{n}", WrenchStamped) for n in force_names}
    probe.start(NodeProcess(SIMULATOR, tmp_path, domain, ns, {"scenario": str(BARGE), "mode": "fast",
                                                            "duration_s": 3.0, "publish_rate_hz": 25.0,
                                                            "viewer_rate_hz": 25.0, "diagnostics_rate_hz": 25.0,
                                                            "publish_clock": True,
                                                            "wait_for_subscribers": ["pose", "wrench/rudder"]}))
    last_step_ns = 3_000_000_000 - 20_000_000
    probe.wait_for(lambda: poses and stamp_ns(poses[-1].header.stamp) == 3_000_000_000 and len(got["sim/step_cost_s"])
                   and all(w and stamp_ns(w[-1].header.stamp) == last_step_ns for w in wrenches.values())
                   and clocks and stamp_ns(clocks[-1].clock) == 3_000_000_000, 60.0,
                   "the pose and /clock at t = 3 s, and every wrench topic")
    probe.wait_for(lambda: len(odoms) == len(poses) and len(twists) == len(poses), 10.0, "odom and twist")
    assert probe.stop_all()["simulator"] == 0

    stamps = np.array([stamp_ns(p.header.stamp) for p in poses])
    assert np.all(np.diff(stamps) == 40_000_000)  # 25 Hz in sim time: every second step of 0.02 s
    assert all(p.header.frame_id == "odom" for p in poses)
    assert all(t.header.frame_id == "base_link" for t in twists)
    assert all(o.header.frame_id == "odom" and o.child_frame_id == "base_link" for o in odoms)
    headings = got["heading"][-len(poses):]
    for pose, heading, odom, twist in zip(poses, headings, odoms, twists):
        assert yaw_of(pose.pose.orientation) == pytest.approx(heading.data, abs=1e-12)
        assert odom.pose.pose == pose.pose and odom.twist.twist == twist.twist
    # The incident wave at G, the relative wave direction and the encounter period follow from the scenario.
    waves = wave_field(run.scenario.sea, run.scenario.heading)
    elevations = got["wave/elevation"][-len(poses):]
    for pose, elevation in zip(poses, elevations):
        p = pose.pose.position
        t = stamp_ns(pose.header.stamp) * 1e-9
        assert elevation.data == pytest.approx(float(waves.elevation(np.array([p.x]), np.array([p.y]), t)[0]),
                                               abs=1e-9)
    beta = run.scenario.sea.relative_heading + run.scenario.heading
    mu = got["wave/relative_direction"][-1].data
    assert mu == pytest.approx((beta - headings[-1].data) % (2 * math.pi), abs=1e-12)
    k = float(wavenumber(0.6))
    omega_e = 0.6 - k * twists[-1].twist.linear.x * math.cos(mu)
    assert got["wave/encounter_period"][-1].data == pytest.approx(2 * math.pi / omega_e, rel=0.02)
    assert max(abs(m.data) for m in got["rudder/angle"]) <= math.radians(35.0)
    # Wrenches: one topic per force model, in the body frame, stamped at the start of the step they act over.
    for name in force_names:
        assert wrenches[name][-1].header.frame_id == "base_link"
        assert np.all(np.diff([stamp_ns(w.header.stamp) for w in wrenches[name]]) == 40_000_000)
    gravity = wrenches["gravity"][-1].wrench.force
    assert math.hypot(gravity.x, gravity.y, gravity.z) == pytest.approx(
        run.scenario.ship.mass.mass * GRAVITY, rel=1e-9)
    clock_ns = [stamp_ns(c.clock) for c in clocks]
    assert clock_ns == sorted(clock_ns) and clock_ns[-1] == 3_000_000_000
    assert all(math.isfinite(m.data) and m.data > 0 for m in got["sim/real_time_factor"] + got["sim/step_cost_s"])


def _command_loop(probe: Probe, topic: str):
    """Publish a settable rudder command at 20 Hz from the probe; returns the holder list."""
    from std_msgs.msg import Float64

    publisher = probe.publisher(topic, Float64)
    wanted = [None]

    def tick() -> None:
        if wanted[0] is not None:
            publisher.publish(Float64(data=wanted[0]))

    probe.node.create_timer(0.05, tick)
    return wanted


def test_nan_command_is_rejected_and_the_simulation_goes_on(probe_factory, tmp_path):
    from geometry_msgs.msg import PoseStamped
    from std_msgs.msg import Float64

    domain = reserve_domain_id()
    probe = probe_factory(domain)
    angles = probe.subscribe("rudder/angle", Float64)
    poses = probe.subscribe("pose", PoseStamped)
    wanted = _command_loop(probe, "rudder/command")
    sim = probe.start(NodeProcess(SIMULATOR, tmp_path, domain, None, {"scenario": str(BARGE), "mode": "rtf",
                                                                      "real_time_factor": 4.0,
                                                                      "command_timeout_s": 0.0,
                                                                      "wait_for_subscribers": ["pose"]}))
    wanted[0] = 0.05
    probe.wait_for(lambda: angles and angles[-1].data > 0.04, 30.0, "the rudder to follow a 0.05 rad command")
    for bad in (math.nan, math.inf, -math.inf):
        # Each value is published until the simulator's warning names that value: "(inf)" is not in "(-inf)". The
        # warning is throttled (2 s), so a value's own warning may come a while after its first rejection.
        wanted[0] = bad
        text = f"rejected a non-finite rudder/command ({bad})"
        probe.wait_for(lambda: text in sim.output(), 10.0, f"the warning about {bad}")  # noqa: B023
    count = len(poses)
    probe.wait_for(lambda: len(poses) > count + 25, 10.0, "poses after the NaN commands")
    assert sim.running()
    assert all(abs(a.data - 0.05) < 0.011 for a in angles[-10:])  # held the last good command
    wanted[0] = -0.02
    probe.wait_for(lambda: angles[-1].data < -0.015, 20.0, "the rudder to follow a good command again")
    values = [p.pose.position for p in poses]
    assert all(math.isfinite(v) for p in values for v in (p.x, p.y, p.z))
    assert all(math.isfinite(a.data) for a in angles)
    assert probe.stop_all()["simulator"] == 0
    output = sim.output()
    warning = r"rejected a non-finite rudder/command \(\S+\); .* \((\d+) rejected so far\)"
    warnings = [int(n) for n in re.findall(warning, output)]
    rejected = int(re.search(r"commands accepted \d+, rejected (\d+)", output).group(1))
    assert warnings == sorted(warnings) and warnings[-1] <= rejected
    assert len(warnings) < rejected  # throttled, not one line per message


def test_command_timeout_centres_the_rudder(probe_factory, tmp_path):
    from std_msgs.msg import Float64

    domain = reserve_domain_id()
    probe = probe_factory(domain)
    angles = probe.subscribe("rudder/angle", Float64)
    wanted = _command_loop(probe, "rudder/command")
    sim = probe.start(NodeProcess(SIMULATOR, tmp_path, domain, None, {
        "scenario": str(BARGE), "mode": "rtf", "real_time_factor": 4.0, "command_timeout_s": 0.5,
        "command_timeout_policy": "centre"}))
    wanted[0] = 0.05
    probe.wait_for(lambda: angles and angles[-1].data > 0.04, 30.0, "the rudder to follow a command")
    wanted[0] = None  # the controller goes silent
    probe.wait_for(lambda: abs(angles[-1].data) < 1e-3, 20.0, "the rudder back at midships")
    assert "no rudder command for 0.5 s" in sim.output()
    assert probe.stop_all()["simulator"] == 0


RCL_ERROR = re.compile(r"^\[ERROR\] \[[\d.]+\] \[rcl\]: ")
DIVERGING_SIMULATOR = """
import sys
import numpy as np
from ship_sim_ros.physics.dynamics import rigid_body as dynamics
weight = dynamics.Gravity.force
def diverging(self, state, t):  # a NaN load from t = 0.5 s on: an unstable model (patched: the step calls it)
    out = weight(self, state, t)
    return out * np.nan if t > 0.505 else out
dynamics.Gravity.force = diverging
from ship_sim_ros.nodes.simulator import main
sys.exit(main())
"""


def test_a_diverging_simulation_stops_with_one_line_and_publishes_no_nan(probe_factory, tmp_path):
    from geometry_msgs.msg import PoseStamped, WrenchStamped
    from std_msgs.msg import Float64

    domain = reserve_domain_id()
    probe = probe_factory(domain)
    poses = probe.subscribe("pose", PoseStamped)
    headings = probe.subscribe("heading", Float64)
    wrenches = probe.subscribe("wrench/hull", WrenchStamped)
    script = tmp_path / "diverging_simulator.py"
    script.write_text(DIVERGING_SIMULATOR)
    sim = NodeProcess(str(script), tmp_path, domain, None, {"scenario": str(BARGE), "mode": "fast",
                                                          "wait_for_subscribers": ["pose"], **EVERY_STATE},
                      name="simulator")
    probe.wait_for(lambda: sim.process.poll() is not None, 60.0, "the simulator to stop")
    assert sim.process.returncode == 1
    errors = [line for line in sim.output().splitlines() if line.startswith("simulator: error:")]
    assert len(errors) == 1 and "simulation diverged at t = 0.5" in errors[0] and "Traceback" not in sim.output()
    probe.wait_for(lambda: poses and stamp_ns(poses[-1].header.stamp) == 500_000_000, 10.0, "the states up to 0.5 s")
    assert len(poses) == 26  # t = 0 to 0.5 s: the failed step's state is never sent
    values = [v for p in poses for v in (p.pose.position.x, p.pose.position.z, p.pose.orientation.w)]
    values += [h.data for h in headings] + [w.wrench.force.y for w in wrenches]
    assert np.all(np.isfinite(values))


BAD_SIMULATOR_PARAMETERS = [
    ({"mode": "warp"}, "mode"),
    ({"dt": -0.02}, "dt"),
    ({"scenario": "no/such/scenario.yaml"}, "scenario"),
    ({"command_timeout_policy": "drift"}, "command_timeout_policy"),
    ({"lockstep": True, "control_period_s": 0.03}, "control_period_s"),
    ({"publish_rate_hz": -1.0}, "publish_rate_hz"),
    ({"publish_rate_hz": 30.0}, "publish_rate_hz"),  # 1/30 s is no whole number of steps of 0.02 s
    ({"viewer_rate_hz": 20.0}, "viewer_rate_hz"),
    ({"diagnostics_rate_hz": -5.0}, "diagnostics_rate_hz"),
    ({"real_time_factor": "fast"}, "real_time_factor"),
    ({"scenario": str(DATA / "nodes_bad_scenario.yaml")}, "speed"),
]


def test_bad_parameters_exit_with_one_line(tmp_path):
    """Each bad value: status 2, one line on stderr naming the parameter, no traceback (runs in parallel)."""
    env = ros_environment(reserve_domain_id())

    def start(args: list[str]) -> subprocess.Popen:
        return subprocess.Popen([sys.executable, "-m", SIMULATOR, *args], cwd=ROOT, text=True, env=env,
                                stdin=subprocess.DEVNULL, stdout=subprocess.PIPE, stderr=subprocess.PIPE)

    runs = [(key, start(ros_arguments(None, {"scenario": str(BARGE), **params})))
            for params, key in BAD_SIMULATOR_PARAMETERS]
    runs.append(("params", start(["--ros-args", "--params-file", str(tmp_path / "missing.yaml")])))
    for key, process in runs:
        out, err = process.communicate(timeout=60)
        # rcl logs its own "[ERROR] [rcl]: Failed to parse global arguments" before a bad params file.
        lines = [line for line in err.splitlines() if line.strip() and not RCL_ERROR.match(line)]
        assert process.returncode == 2, (key, out, err)
        assert len(lines) == 1 and lines[0].startswith("simulator: error:") and key in lines[0], (key, err)
        assert "Traceback" not in err + out


def _pose_arrivals(probe: Probe, topic: str = "pose") -> list[tuple[float, float]]:
    """(wall time received, sim time stamped) of every pose; the probe spins while it waits, so the receive times
    are those of the messages' arrival (within one spin slice)."""
    import time

    from geometry_msgs.msg import PoseStamped
    from rclpy.qos import QoSProfile, ReliabilityPolicy

    arrivals: list[tuple[float, float]] = []
    probe.node.create_subscription(PoseStamped, topic,
                                   lambda m: arrivals.append((time.monotonic(), stamp_ns(m.header.stamp) * 1e-9)),
                                   QoSProfile(depth=1000, reliability=ReliabilityPolicy.RELIABLE))
    return arrivals


def _pace(probe: Probe, arrivals: list[tuple[float, float]], what: str, seconds: float = 1.5,
          settle: float = 0.3) -> float:
    """Sim seconds per wall second of the poses that arrive from ``settle`` s after now for ``seconds`` s (the
    slope of a least-squares line of sim time against wall time)."""
    import time

    since = time.monotonic() + settle
    probe.wait_for(lambda: arrivals and arrivals[-1][0] >= since + seconds, seconds + settle + 30.0, what)
    window = np.array([a for a in arrivals if a[0] >= since])
    assert len(window) >= 10, window
    return float(np.polyfit(window[:, 0], window[:, 1], 1)[0])


def test_pace_parameters_change_at_runtime(probe_factory, tmp_path):
    """``ros2 param set`` on real_time_factor and mode changes the pace from then on; a bad value or a start-up
    parameter is refused with a reason, and the values stay as they were."""
    from ros_calls import get_parameters, set_parameter

    domain = reserve_domain_id()
    probe = probe_factory(domain)
    arrivals = _pose_arrivals(probe)
    sim = probe.start(NodeProcess(SIMULATOR, tmp_path, domain, None, {
        "scenario": str(BARGE), "mode": "rtf", "real_time_factor": 3.0, "publish_rate_hz": 25.0,
        "viewer_rate_hz": 25.0,
        "wait_for_subscribers": ["pose"]}))
    probe.wait_for(lambda: arrivals, 60.0, "the first pose")
    assert _pace(probe, arrivals, "poses at 3x") == pytest.approx(3.0, rel=0.2)

    result = set_parameter(probe, "/simulator", "real_time_factor", 1.5)
    assert result.successful, result.reason
    assert _pace(probe, arrivals, "poses at 1.5x") == pytest.approx(1.5, rel=0.2)
    result = set_parameter(probe, "/simulator", "mode", "realtime")
    assert result.successful, result.reason
    assert _pace(probe, arrivals, "poses in real time") == pytest.approx(1.0, rel=0.2)

    refused = {
        ("mode", "warp"): "parameter 'mode': expected one of realtime, fast, rtf, got 'warp'",
        ("mode", None): "parameter 'mode': expected one of realtime, fast, rtf, got no value (it cannot be unset)",
        ("real_time_factor", math.nan): "parameter 'real_time_factor': expected a number > 0 and <= 1000, got nan",
        ("real_time_factor", -math.inf): "got -inf",
        ("real_time_factor", -1.0): "got -1.0",
        ("real_time_factor", 1e30): "got 1e+30",
        ("real_time_factor", "fast"): "got 'fast'",
        ("dt", 0.01): "Trying to set a read-only parameter: dt",
        ("scenario", "scenarios/default.yaml"): "read-only parameter: scenario",
    }
    for (name, value), reason in refused.items():
        result = set_parameter(probe, "/simulator", name, value)
        assert not result.successful and reason in result.reason, (name, value, result.reason)
    assert get_parameters(probe, "/simulator", ["mode", "real_time_factor", "dt"]) == {
        "mode": "realtime", "real_time_factor": 1.5, "dt": 0.02}
    assert "refused a parameter change: parameter 'real_time_factor'" in sim.output()
    assert probe.stop_all()["simulator"] == 0


def test_pause_resume_and_reset_services(probe_factory, tmp_path):
    """std_srvs/Trigger ``pause`` holds the simulation (no state, no /clock, until ``resume``, which goes on from
    the next step); ``reset`` publishes the initial state at t = 0 at once and the run starts over exactly."""
    import time

    from geometry_msgs.msg import PoseStamped
    from ros_calls import trigger
    from rosgraph_msgs.msg import Clock

    domain = reserve_domain_id()
    probe = probe_factory(domain)
    poses = probe.subscribe("pose", PoseStamped)
    clocks = probe.subscribe("/clock", Clock)
    probe.start(NodeProcess(SIMULATOR, tmp_path, domain, None, {
        "scenario": str(BARGE), "mode": "rtf", "real_time_factor": 2.0, "publish_clock": True,
        "wait_for_subscribers": ["pose"], **EVERY_STATE}))

    def stamps() -> list[int]:
        return [stamp_ns(p.header.stamp) for p in poses]

    probe.wait_for(lambda: poses and stamp_ns(poses[-1].header.stamp) >= 500_000_000, 60.0, "0.5 s of poses")
    initial = poses[0]
    assert stamp_ns(initial.header.stamp) == 0

    paused = trigger(probe, "/pause")
    assert paused.success, paused.message
    held = round(float(re.fullmatch(r"paused at t = ([\d.]+) s", paused.message).group(1)) * 1e9)
    probe.wait_for(lambda: held in stamps(), 10.0, "the state of the step the pause came in")
    count = len(poses)
    # The claim is an absence, so this waits on the wall clock: one second, 100 states at this pace if not paused.
    end = time.monotonic() + 1.0
    probe.wait_for(lambda: time.monotonic() > end, 10.0, "one wall second of pause")
    assert len(poses) == count and stamps()[-1] == held
    assert max(stamp_ns(c.clock) for c in clocks) == held
    again = trigger(probe, "/pause")
    assert not again.success and again.message == paused.message.replace("paused", "already paused")

    resumed = trigger(probe, "/resume")
    assert resumed.success and resumed.message == f"resumed at t = {held * 1e-9:.6f} s"
    probe.wait_for(lambda: len(poses) > count + 10, 20.0, "poses after resume")
    assert stamps()[count] == held + 20_000_000  # on from the next step: nothing skipped, nothing repeated
    assert not trigger(probe, "/resume").success

    before = len(poses)
    reset = trigger(probe, "/reset")
    assert reset.success and reset.message.startswith("reset to the initial state at t = 0 s"), reset.message
    probe.wait_for(lambda: 0 in stamps()[before:], 10.0, "the initial state after the reset")
    first = before + stamps()[before:].index(0)
    run = stamps()[:first]
    assert run == sorted(run) and len(set(run)) == len(run)  # the first run, up to the reset, in order
    assert poses[first].pose == initial.pose  # the next pose: the initial state at t = 0
    probe.wait_for(lambda: stamps()[-1] >= 500_000_000 and stamps()[-1] < run[-1], 30.0, "0.5 s after the reset")
    # The same scenario from the same state with its memory started over: the same poses, bit for bit.
    earlier = {stamp_ns(p.header.stamp): p.pose for p in poses[:first]}
    again_run = poses[first:]
    assert [stamp_ns(p.header.stamp) for p in again_run] == list(range(0, stamps()[-1] + 1, 20_000_000))
    for pose in again_run:
        assert pose.pose == earlier[stamp_ns(pose.header.stamp)], stamp_ns(pose.header.stamp)
    clock_ns = [stamp_ns(c.clock) for c in clocks]
    assert any(b == 0 < a for a, b in zip(clock_ns, clock_ns[1:]))  # /clock went back to 0 at the reset
    assert probe.stop_all()["simulator"] == 0


def test_pause_and_reset_in_lockstep(probe_factory, tmp_path):
    """Lockstep: a pause while the simulator waits for a command holds there; the command that arrives during the
    pause is used after resume (no timeout while paused); a reset publishes t = 0 and waits for its answer."""
    import time

    from geometry_msgs.msg import PoseStamped, Vector3Stamped
    from ros_calls import trigger

    domain = reserve_domain_id()
    probe = probe_factory(domain)
    poses = probe.subscribe("pose", PoseStamped)
    answers = probe.publisher("rudder/command_stamped", Vector3Stamped)
    holding: list = [False]  # True: keep the next state's answer back (it goes in holding[1])

    def send(pose) -> None:
        msg = Vector3Stamped()
        msg.header.stamp = pose.header.stamp
        msg.vector.x = 0.01
        answers.publish(msg)

    def answer(pose) -> None:  # the controller: each state answered at once, stamped with its time
        if holding[0]:
            holding[:] = [False, pose]
        else:
            send(pose)

    probe.node.create_subscription(PoseStamped, "pose", answer, 100)
    sim = probe.start(NodeProcess(SIMULATOR, tmp_path, domain, None, {
        "scenario": str(BARGE), "mode": "fast", "lockstep": True, "lockstep_timeout_s": 1.0, **EVERY_STATE}))

    def stamps() -> list[int]:
        return [stamp_ns(p.header.stamp) for p in poses]

    probe.wait_for(lambda: poses and stamps()[-1] >= 400_000_000, 60.0, "0.4 s of lockstep")
    holding[0] = True
    probe.wait_for(lambda: len(holding) == 2, 10.0, "a state whose answer is kept back")
    waiting = stamp_ns(holding[1].header.stamp)
    paused = trigger(probe, "/pause")  # the simulator is waiting for the answer to `waiting`
    assert paused.message == f"paused at t = {waiting * 1e-9:.6f} s"
    send(holding[1])
    count = len(poses)
    end = time.monotonic() + 1.3  # an absence: longer than lockstep_timeout_s
    probe.wait_for(lambda: time.monotonic() > end, 10.0, "1.3 wall seconds of pause")
    assert len(poses) == count and stamps()[-1] == waiting
    assert trigger(probe, "/resume").success
    probe.wait_for(lambda: len(poses) > count + 5, 20.0, "lockstep after resume")
    assert stamps()[count] == waiting + 20_000_000

    before = len(poses)
    assert trigger(probe, "/reset").success
    probe.wait_for(lambda: 0 in stamps()[before:], 10.0, "t = 0 after the reset")
    first = before + stamps()[before:].index(0)
    probe.wait_for(lambda: len(poses) > first + 10, 20.0, "lockstep after the reset")
    assert stamps()[first:first + 11] == list(range(0, 220_000_000, 20_000_000))
    assert probe.stop_all()["simulator"] == 0
    assert re.search(r"lockstep timeouts 0, .*resets 1, pauses 1", sim.output()), sim.output()[-2000:]


def test_a_named_subscriber_is_waited_for_whoever_else_subscribes_first(tmp_path, probe_factory):
    """``wait_for_subscribers: [TOPIC@NODE]``: a subscription by another node (a live viewer's) does not start the
    run; the named node, subscribed late, gets the run from its first state. (The demo's recorder, with a Foxglove
    bridge beside it, lost the first half-second of a run when any subscriber started it.)"""
    from geometry_msgs.msg import PoseStamped

    domain = reserve_domain_id()
    ns = "/named_wait"
    viewer = probe_factory(domain, ns)
    seen_by_viewer = viewer.subscribe(f"{ns}/pose", PoseStamped)
    simulator = viewer.start(NodeProcess(SIMULATOR, tmp_path, domain, ns, {
        "scenario": str(BARGE), "mode": "fast", "duration_s": 0.2, "wait_for_subscribers": ["pose@late_recorder"],
        **EVERY_STATE}))
    waiting = f"waiting for {ns}/late_recorder on {ns}/pose"
    viewer.wait_for(lambda: waiting in simulator.output() or "reached duration_s" in simulator.output(), 60.0,
                    "the simulator to say that it waits for late_recorder (or to finish without it)")
    assert waiting in simulator.output() and seen_by_viewer == [], simulator.output()
    recorder = probe_factory(domain, ns, name="late_recorder")
    recorded = recorder.subscribe(f"{ns}/pose", PoseStamped)
    recorder.wait_for(lambda: recorded and stamp_ns(recorded[-1].header.stamp) == 200_000_000, 60.0,
                      "the pose at t = 0.2 s", others=[viewer])
    assert [stamp_ns(p.header.stamp) for p in recorded] == [k * 20_000_000 for k in range(11)]
    assert viewer.stop_all()["simulator"] == 0


@pytest.mark.parametrize("entry", ["bad name", "pose@bad node", "pose@x@y"])
def test_rejects_a_wait_entry_that_is_no_ros_name(tmp_path, entry):
    result = subprocess.run([sys.executable, "-m", SIMULATOR, *ros_arguments(None, {
        "scenario": str(BARGE), "wait_for_subscribers": [entry]})], stdin=subprocess.DEVNULL, capture_output=True,
        text=True, cwd=ROOT, env=ros_environment(reserve_domain_id()), timeout=120)
    assert result.returncode == 2, result.stderr
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("simulator: error: parameter 'wait_for_subscribers'"), lines
    assert repr(entry) in lines[0]
