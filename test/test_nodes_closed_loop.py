"""Simulator and controllers in closed loop, each node its own process over real DDS.

Each test its own domain id (``reserve_domain_id``).

- The autopilot node holds the ro-ro's heading in the default scenario's quartering waves (free-running on sim
  time, the simulator paced well within what the machine can do), where the ship without a controller drifts out
  of the band.
- Lockstep: two runs with the autopilot node give identical trajectories, equal to the offline run of the same
  scenario with the library autopilot (``build_simulation`` in control mode ``autopilot``, same dt, same control
  rate); and so does a lockstep at the autopilot's default 10 Hz, five steps per exchange, the command held.
- The example rudder roll-damping controller takes over, with the same simulator parameters, and its lockstep
  trajectory equals an offline run with its control law.
"""

from __future__ import annotations

import importlib.util
import math
import re
import time
from dataclasses import replace

import numpy as np
import pytest
from ros_harness import DATA, ROOT, NodeProcess, Probe, stamp_ns
from ros_test_support import reserve_domain_id

from ship_sim_ros.io.scenario import load_scenario
from ship_sim_ros.physics.common.kinematics import wrap_heading
from ship_sim_ros.simulation import build_simulation

pytest.importorskip("rclpy")

SIMULATOR = "ship_sim_ros.nodes.simulator"
AUTOPILOT = "ship_sim_ros.nodes.autopilot"
EXAMPLE = ROOT / "examples" / "rudder_roll_damping_controller.py"
BARGE = DATA / "nodes_barge_5dof.yaml"
RORO = DATA / "nodes_roro_5dof.yaml"
HEADING_BAND_DEG = 10.0
"""Closed loop in the ro-ro's default sea: |ψ − ψ_ref| stays below this for 100 s (the offline autopilot peaks at
6.9°, reached by 60 s; without a controller the heading drifts off by 13.4° in 100 s)."""
CLOSED_LOOP_DURATION_S = 100.0
PACE_MARGIN = 8.0
"""The free-running loop runs at this fraction of the speed of the offline run on this machine (at most
MAX_REAL_TIME_FACTOR, at least real time): the node run also publishes every state and carries the autopilot and
the probe, and the autopilot must see the clock pass each of its periods to answer it."""
MAX_REAL_TIME_FACTOR = 5.0


def lockstep_parameters(scenario, duration: float, control_period_s: float = 0.02) -> dict:
    """Every topic at every exchange (once per ``control_period_s``), for the probe's trajectory."""
    return {"scenario": str(scenario), "mode": "fast", "lockstep": True, "dt": 0.02, "duration_s": duration,
            "lockstep_timeout_s": 10.0, "wait_for_subscribers": ["pose"], "control_period_s": control_period_s,
            "viewer_rate_hz": 1.0 / control_period_s}


class Trajectory:
    """Collects pose, twist and heading of every published state in the probe."""

    def __init__(self, probe: Probe) -> None:
        from geometry_msgs.msg import PoseStamped, TwistStamped
        from std_msgs.msg import Float64

        self.poses = probe.subscribe("pose", PoseStamped, depth=5000)
        self.twists = probe.subscribe("twist", TwistStamped, depth=5000)
        self.headings = probe.subscribe("heading", Float64, depth=5000)
        self.rudder = probe.subscribe("rudder/angle", Float64, depth=5000)

    def complete(self, count: int) -> bool:
        return len(self.poses) == len(self.twists) == len(self.headings) == len(self.rudder) == count

    def states(self) -> np.ndarray:
        """(N, 13): stamp [s], x, y, z, roll, pitch, ψ, u, v, w, p, q, r, as published (roll/pitch from q)."""
        rows = []
        for pose, twist, heading in zip(self.poses, self.twists, self.headings):
            p, q = pose.pose.position, pose.pose.orientation
            roll = math.atan2(2 * (q.w * q.x + q.y * q.z), 1 - 2 * (q.x * q.x + q.y * q.y))
            pitch = math.asin(max(-1.0, min(1.0, 2 * (q.w * q.y - q.z * q.x))))
            lin, ang = twist.twist.linear, twist.twist.angular
            rows.append([stamp_ns(pose.header.stamp) * 1e-9, p.x, p.y, p.z, roll, pitch, heading.data,
                         lin.x, lin.y, lin.z, ang.x, ang.y, ang.z])
        return np.array(rows)


def offline_states(scenario_path, duration: float, control=None, rate_hz: float = 50.0) -> np.ndarray:
    """The same scenario in-process, dt 0.02: the library autopilot at ``rate_hz`` (control None) or
    ``control(state)`` [rad] at every step."""
    scenario = load_scenario(scenario_path)
    mode = "autopilot" if control is None else "external"
    run = build_simulation(replace(scenario, time_step=0.02, control=replace(scenario.control, mode=mode,
                                                                             rate=rate_hz)))
    sim = run.simulation
    rows = []
    for k in range(int(round(duration / 0.02)) + 1):
        s = sim.state
        rows.append([sim.t, *s[:5], wrap_heading(float(s[5])), *s[6:]])
        if k == int(round(duration / 0.02)):
            break
        if control is not None:
            run.model.rudder.command = control(s)
        sim.step()
    return np.array(rows)


def test_autopilot_holds_the_heading_in_waves(tmp_path):
    """Free-running on sim time, the autopilot at 10 Hz of /clock time: |heading error| < 10° for 100 s.

    In ``fast`` mode, how often the autopilot gets to answer would depend on how the two processes share the CPU;
    so the simulator runs in ``rtf`` mode at a pace derived from this machine's speed (the timed offline run).
    """
    from std_msgs.msg import Float64

    # Without a controller the ship leaves the band: the band says something about the loop.
    started = time.perf_counter()
    free = offline_states(RORO, CLOSED_LOOP_DURATION_S, control=lambda state: 0.0)
    offline_rtf = CLOSED_LOOP_DURATION_S / (time.perf_counter() - started)
    assert np.degrees(np.abs(free[:, 6])).max() > HEADING_BAND_DEG
    real_time_factor = min(MAX_REAL_TIME_FACTOR, max(1.0, offline_rtf / PACE_MARGIN))

    domain = reserve_domain_id()
    probe = Probe(domain)
    try:
        trajectory = Trajectory(probe)
        commands = probe.subscribe("rudder/command", Float64, depth=5000)
        probe.start(NodeProcess(AUTOPILOT, tmp_path, domain, None, {"use_sim_time": True, "rate_hz": 10.0,
                                                                  "heading_setpoint_deg": 0.0}))
        probe.wait_for(lambda: probe.node.count_publishers("/rudder/command"), 30.0, "the autopilot")
        simulator = probe.start(NodeProcess(SIMULATOR, tmp_path, domain, None, {
            "scenario": str(RORO), "mode": "rtf", "real_time_factor": real_time_factor, "publish_clock": True,
            "viewer_rate_hz": 50.0,
            "duration_s": CLOSED_LOOP_DURATION_S, "wait_for_subscribers": ["pose", "/clock"]}))
        end_ns = int(CLOSED_LOOP_DURATION_S * 1e9)
        probe.wait_for(lambda: trajectory.poses and stamp_ns(trajectory.poses[-1].header.stamp) == end_ns,
                       60.0 + 2.0 * CLOSED_LOOP_DURATION_S / real_time_factor, "the closed loop's sim time")
        probe.wait_for(lambda: len(trajectory.headings) == len(trajectory.poses), 10.0, "every heading")
        assert probe.stop_all() == {"autopilot": 0, "simulator": 0}
    finally:
        probe.close()
    accepted = int(re.search(r"commands accepted (\d+)", simulator.output()).group(1))
    error_deg = np.degrees(np.abs([h.data for h in trajectory.headings]))
    rudder_deg = np.degrees(np.abs([r.data for r in trajectory.rudder]))
    print(f"closed loop at {real_time_factor:.1f}x real time (offline {offline_rtf:.0f}x): max |heading error| "
          f"{error_deg.max():.2f} deg, mean {error_deg.mean():.2f} deg, max |rudder| {rudder_deg.max():.2f} deg, "
          f"{accepted} commands accepted, {len(commands)} received by the probe")
    assert len(trajectory.poses) == int(CLOSED_LOOP_DURATION_S * 50) + 1
    assert error_deg.max() < HEADING_BAND_DEG
    # It steered, on sim time: at most one command per 0.1 s of /clock time, and most periods answered.
    periods = int(round(CLOSED_LOOP_DURATION_S * 10))
    assert rudder_deg.max() > 1.0 and periods // 2 <= accepted <= periods + 1


def run_lockstep(domain_id: int, scenario, duration: float, controller: tuple[str, dict], tmp_path,
                 control_period_s: float = 0.02) -> tuple:
    """Start probe, controller and simulator (lockstep) in one domain; return (probe, trajectory)."""
    probe = Probe(domain_id)
    trajectory = Trajectory(probe)
    target, params = controller
    log_dir = tmp_path / f"domain{domain_id}"
    log_dir.mkdir()
    probe.start(NodeProcess(target, log_dir, domain_id, None, params))
    probe.start(NodeProcess(SIMULATOR, log_dir, domain_id, None,
                            lockstep_parameters(scenario, duration, control_period_s)))
    return probe, trajectory


def finish(probe: Probe, trajectory: Trajectory, count: int) -> np.ndarray:
    probe.wait_for(lambda: trajectory.complete(count), 120.0, f"{count} published states")
    statuses = probe.stop_all()
    assert set(statuses.values()) == {0}, statuses
    simulator_log = next(p for p in probe.processes if p.name == "simulator").output()
    assert "lockstep timeouts 0" in simulator_log
    return trajectory.states()


AUTOPILOT_LOCKSTEP = (AUTOPILOT, {"respond_to_state": True, "rate_hz": 50.0})


def test_lockstep_runs_are_identical_and_equal_the_offline_run(tmp_path):
    """Two lockstep runs at once (a loaded machine) with the autopilot node; and the offline library run."""
    duration = 10.0
    count = int(round(duration / 0.02)) + 1
    runs = []
    try:
        for domain in (reserve_domain_id(), reserve_domain_id()):
            runs.append(run_lockstep(domain, BARGE, duration, AUTOPILOT_LOCKSTEP, tmp_path))
        # Both probes spin in turn while their runs proceed.
        first_probe, first = runs[0]
        second_probe, second = runs[1]
        first_probe.wait_for(lambda: first.complete(count) and second.complete(count), 120.0, "both lockstep runs",
                             others=[second_probe])
        a = finish(first_probe, first, count)
        b = finish(second_probe, second, count)
    finally:
        for probe, _ in runs:
            probe.close()
    assert np.array_equal(a, b), "two lockstep runs differ"
    assert np.all(np.diff(np.round(a[:, 0] * 1e9).astype(np.int64)) == 20_000_000)
    offline = offline_states(BARGE, duration)
    assert np.abs(a[:, 0] - offline[:, 0]).max() < 1e-9  # stamps: integer nanoseconds
    difference = np.abs(a - offline)[:, 1:]
    exact = [0, 1, 2, 5, 6, 7, 8, 9, 10, 11]  # x, y, z, ψ, u, v, w, p, q, r: sent as the state's own doubles
    print(f"lockstep vs offline: max |difference| {difference.max():.3e} (roll, pitch via the quaternion), "
          f"{difference[:, exact].max():.3e} in the other states")
    assert difference[:, exact].max() <= 1e-12
    assert difference[:, 3:5].max() <= 1e-12  # roll and pitch
    assert np.degrees(np.abs(a[:, 6])).max() > 0.5  # the autopilot had something to do


def test_lockstep_at_the_controllers_rate_equals_the_offline_run_with_the_command_held(tmp_path):
    """One exchange per 0.1 s (the autopilot's default 10 Hz), five RK4 steps of 0.02 s in between: the states
    at the exchanges equal the offline run whose library autopilot acts every fifth step and holds its command."""
    duration = 10.0
    count = int(round(duration / 0.1)) + 1
    autopilot = (AUTOPILOT, {"respond_to_state": True, "rate_hz": 10.0, "ci_per_s": 0.05})
    probe, trajectory = run_lockstep(reserve_domain_id(), BARGE, duration, autopilot, tmp_path, control_period_s=0.1)
    try:
        states = finish(probe, trajectory, count)
    finally:
        probe.close()
    assert np.all(np.diff(np.round(states[:, 0] * 1e9).astype(np.int64)) == 100_000_000)
    scenario = load_scenario(BARGE)
    run = build_simulation(replace(scenario, time_step=0.02, control=replace(scenario.control, mode="autopilot",
                                                                             rate=10.0, ci=0.05)))
    rows = []
    for k in range(int(round(duration / 0.02)) + 1):
        s = run.simulation.state
        if k % 5 == 0:
            rows.append([run.simulation.t, *s[:5], wrap_heading(float(s[5])), *s[6:]])
        if k < int(round(duration / 0.02)):
            run.simulation.step()
    offline = np.array(rows)
    assert np.abs(states - offline)[:, [1, 2, 3, 6, 7, 8, 9, 10, 11, 12]].max() <= 1e-12
    assert np.abs(states - offline)[:, 4:6].max() <= 1e-12  # roll and pitch, via the quaternion
    every_step = offline_states(BARGE, duration)[::5]  # the autopilot at every step steers differently
    assert np.abs(every_step - offline)[:, 6].max() > 1e-6


def load_example():
    spec = importlib.util.spec_from_file_location("rudder_roll_damping_controller", EXAMPLE)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_replacement_controller_takes_over(tmp_path):
    """The example controller instead of the autopilot, simulator unchanged: its law steers, exactly."""
    duration = 12.0
    count = int(round(duration / 0.02)) + 1
    roll_rate_gain = 4.0
    controller = (str(EXAMPLE), {"roll_rate_gain_s": roll_rate_gain})
    probe, trajectory = run_lockstep(reserve_domain_id(), RORO, duration, controller, tmp_path)
    try:
        states = finish(probe, trajectory, count)
        controller_log = next(p for p in probe.processes if p.name != "simulator").output()
    finally:
        probe.close()
    assert "rudder roll damping" in controller_log
    law = load_example().RudderRollDampingLaw(roll_rate_gain=roll_rate_gain, heading_reference=0.0)
    offline = offline_states(RORO, duration, control=lambda s: law.command(wrap_heading(float(s[5])), s[11], s[9]))
    assert np.abs(states - offline)[:, [1, 2, 3, 6, 7, 8, 9, 10, 11, 12]].max() <= 1e-12
    # The roll term acted, with the sign the example derives: less roll than with the heading autopilot alone
    # (6.1 against 6.5 degrees; with k_p reversed it would be 6.9).
    autopilot_only = offline_states(RORO, duration)
    max_roll_deg, autopilot_roll_deg = np.degrees(np.abs(states[:, 4]).max()), np.degrees(
        np.abs(autopilot_only[:, 4]).max())
    print(f"example controller: max roll {max_roll_deg:.2f} deg, heading autopilot alone {autopilot_roll_deg:.2f} deg")
    assert max_roll_deg < autopilot_roll_deg - 0.2
