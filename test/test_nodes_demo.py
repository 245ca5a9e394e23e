"""``ship-sim demo``: three node processes, an MCAP log, a summary read back from it, and a PNG plot.

Each test its own domain id (``reserve_domain_id``). The demo runs in lockstep at the autopilot's rate (the
scenario's default 10 Hz: one exchange per five steps of 0.02 s), so its summary must equal the statistics of the
offline run of the same scenario with the library autopilot, sampled where the demo publishes its poses. It is
started with stdin from /dev/null, as cron, systemd, nohup, docker and CI start it.
"""

from __future__ import annotations

import json
import math
import os
import re
import subprocess
import sys
from dataclasses import replace

import numpy as np
import pytest
from ros_harness import DATA, ROOT, ros_environment
from ros_test_support import reserve_domain_id, wait_for

from ship_sim_ros.io.scenario import load_scenario
from ship_sim_ros.launch import demo
from ship_sim_ros.simulation import build_simulation

pytest.importorskip("rclpy")

BARGE = DATA / "nodes_barge_5dof.yaml"
CONTROL_PERIOD_S = 0.1
"""The barge scenario's control period: the autopilot's default 10 Hz (no control.rate_hz in the file)."""
VIEWER_PERIOD_S = 0.1
"""config/simulator.yaml's viewer_rate_hz (10 Hz): pose, rudder angle and waves in the log."""
DIAGNOSTICS_PERIOD_S = 0.2
"""config/simulator.yaml's diagnostics_rate_hz (5 Hz)."""


def offline_statistics(duration: float) -> dict[str, float]:
    """The offline run's statistics at the demo's pose instants (every VIEWER_PERIOD_S)."""
    scenario = load_scenario(BARGE)
    run = build_simulation(replace(scenario, control=replace(scenario.control, mode="autopilot")))
    sim = run.simulation
    every = int(round(VIEWER_PERIOD_S / sim.dt))
    rolls, headings, rudder = [sim.state[3]], [sim.state[5]], [run.model.rudder.angle]
    for k in range(1, int(round(duration / sim.dt)) + 1):
        sim.step()
        if k % every:
            continue
        rolls.append(sim.state[3])
        headings.append(sim.state[5])
        rudder.append(run.model.rudder.angle)
    errors = np.abs(np.array(headings) - headings[0])
    return {"max_roll_deg": math.degrees(np.abs(rolls).max()), "max_heading_error_deg": math.degrees(errors.max()),
            "mean_heading_error_deg": math.degrees(errors.mean()), "max_rudder_deg": math.degrees(np.abs(rudder).max())}


def run_demo(*args: str, timeout: float = 120.0) -> subprocess.CompletedProcess:
    """``ship-sim demo ARGS`` in its own domain, with stdin from /dev/null; output captured."""
    domain = reserve_domain_id()
    return subprocess.run([sys.executable, "-m", "ship_sim_ros.cli", "demo", *args, "--domain-id", str(domain)],
                          stdin=subprocess.DEVNULL, capture_output=True, text=True, timeout=timeout, cwd=ROOT,
                          env=ros_environment(domain))


def test_demo_records_summarizes_and_plots(tmp_path):
    duration = 6.0
    out = tmp_path / "demo"
    result = run_demo("--duration", str(duration), "--out", str(out), "--scenario", str(BARGE), "--json")
    assert result.returncode == 0, result.stdout + result.stderr
    summary = json.loads(result.stdout)
    assert summary["states"] == int(round(duration / VIEWER_PERIOD_S)) + 1
    assert summary["sim_duration_s"] == pytest.approx(duration)
    assert all(path.endswith(".mcap") and (out / "demo_bag").as_posix() in path for path in summary["mcap"])
    assert (out / "demo_timeseries.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    for key, value in offline_statistics(duration).items():
        assert summary[key] == pytest.approx(value, abs=1e-9), key
    assert "stopped at t = 6.000 s" in (out / "simulator.log").read_text()
    assert "recorder: wrote" in (out / "recorder.log").read_text()  # finalized on SIGINT, with its statistics
    assert_log_in_sim_time(out / "demo_bag", duration)
    assert_every_published_message_recorded(out)


def assert_every_published_message_recorded(out) -> None:
    """The bag holds, on every topic, as many messages as the simulator published (its log says how many) and as
    the autopilot sent commands: the recorder loses none of them."""
    from ship_sim_ros.recording.reader import iter_messages

    line = re.search(r"published per topic: (.*)", (out / "simulator.log").read_text()).group(1)
    published = {topic: int(n) for topic, n in (item.rsplit(" ", 1) for item in line.split(", "))}
    published[next(t for t in published if t.endswith("/odom")).replace("/odom", "/rudder/command")] = int(
        re.search(r"stopped after (\d+) commands", (out / "autopilot.log").read_text()).group(1))
    recorded: dict[str, int] = {}
    for message in iter_messages(out / "demo_bag"):
        recorded[message.topic] = recorded.get(message.topic, 0) + 1
    assert {topic: recorded.get(topic, 0) for topic in published} == published
    assert any("/wrench/" in topic for topic in published) and published["/clock"] > 0


def assert_log_in_sim_time(bag, duration: float) -> None:
    """The demo's log runs on sim time: /clock at every exchange (and publication) from 0 to the duration, the
    poses logged at their header stamps, the Float64 topics (no header) at the clock of their state, /tf at the
    poses' stamps; each group at its own rate."""
    from rclpy.serialization import deserialize_message

    from ship_sim_ros.recording.reader import iter_messages

    def ns(time) -> int:
        return time.sec * 1_000_000_000 + time.nanosec

    def instants(period: float) -> list[int]:
        return [int(round(k * period * 1e9)) for k in range(int(round(duration / period)) + 1)]

    exchanges, viewer, diagnostics = instants(CONTROL_PERIOD_S), instants(VIEWER_PERIOD_S), instants(
        DIAGNOSTICS_PERIOD_S)
    log_times: dict[str, list[int]] = {}
    stamps: dict[str, list[int]] = {"/clock": [], "pose": []}
    for message in iter_messages(bag):
        name = "/clock" if message.topic == "/clock" else message.topic.split("/", 2)[-1]  # without the namespace
        log_times.setdefault(name, []).append(message.log_time_ns)
        if name in stamps:
            decoded = deserialize_message(message.data, demo._message_class(message.channel.type_name))
            stamps[name].append(ns(decoded.clock) if name == "/clock" else ns(decoded.header.stamp))
    assert "/clock" in log_times, sorted(log_times)
    assert log_times["/clock"] == stamps["/clock"] == sorted(set(exchanges) | set(viewer) | set(diagnostics))
    assert log_times["heading"] == log_times["odom"] == exchanges
    assert log_times["pose"] == stamps["pose"] == viewer
    for name in ("wave/elevation", "rudder/angle", "tf"):
        assert log_times[name] == viewer, name
    assert log_times.get("sim/step_cost_s", []) == diagnostics[1:]  # the steps' cost, with the state they reached


def test_demo_watches_a_run_that_is_over_at_once(tmp_path):
    """A run that ends within milliseconds of its first step, stdin /dev/null: the demo sees it through.

    The demo's monitor must be matched before the simulator's first step: a monitor the simulator did not wait for
    could be found by discovery only after the run (participants announce themselves every 3 s), and then it waited
    in vain for the run's end.
    """
    duration = 0.1
    out = tmp_path / "short"
    result = run_demo("--duration", str(duration), "--out", str(out), "--scenario", str(BARGE), "--json")
    assert result.returncode == 0, result.stdout + result.stderr
    summary = json.loads(result.stdout)
    assert summary["states"] == int(round(duration / VIEWER_PERIOD_S)) + 1
    assert "stopped at t = 0.100 s" in (out / "simulator.log").read_text()
    assert_log_in_sim_time(out / "demo_bag", duration)  # the recorder had the clock from the first step


def test_the_simulator_waits_for_a_late_monitor(tmp_path, monkeypatch):
    """However late the demo's monitor subscribes, the simulator does not step before it is there.

    The monitor here subscribes only once the simulator says it is waiting for the monitor's clock subscription
    (it would have started by then otherwise). A simulator that did not wait for it finishes the run unseen,
    which this test reports at once.
    """
    out = tmp_path / "late"
    simulator_log = out / "simulator.log"

    def ready_or_finished() -> str | None:
        text = simulator_log.read_text() if simulator_log.exists() else ""
        if "reached duration_s" in text:
            return "finished"
        waiting = [line for line in text.splitlines()
                   if "waiting for" in line and f"/{demo.MONITOR_NODE} on {demo.CLOCK_TOPIC}" in line]
        return "waiting" if waiting else None

    class LateMonitor(demo._ClockMonitor):
        def subscribe(self) -> None:
            pass  # not yet

        def wait_for_sim_time(self, duration, nodes, timeout) -> None:
            state = wait_for(ready_or_finished, 120.0, "the simulator to wait for the monitor, or to finish")
            assert state == "waiting", f"the simulator ran without the demo's monitor:\n{simulator_log.read_text()}"
            super().subscribe()
            super().wait_for_sim_time(duration, nodes, timeout)

    monkeypatch.setattr(demo, "_ClockMonitor", LateMonitor)
    summary = demo.run_demo(BARGE, 0.1, out, domain_id=reserve_domain_id())
    assert summary.states == 2  # t = 0 and 0.1 s
    assert "stopped at t = 0.100 s" in simulator_log.read_text()


def test_demo_rejects_a_bad_duration(tmp_path):
    result = run_demo("--duration", "-1", "--out", str(tmp_path), timeout=60)
    assert result.returncode == 2 and result.stderr.strip().startswith("ship-sim demo: error: --duration")


@pytest.mark.parametrize("port", ["0", "-1", "70000"])
def test_demo_rejects_a_bad_foxglove_port_before_starting_any_node(tmp_path, port):
    result = run_demo("--foxglove", port, "--duration", "1", "--out", str(tmp_path / "out"), timeout=60)
    assert result.returncode == 2, result.stderr
    expected = f"ship-sim demo: error: --foxglove: expected a TCP port from 1 to 65535, found {port}"
    assert result.stderr.strip() == expected
    assert not (tmp_path / "out").exists()


def test_the_recorder_runs_as_a_batch_process(tmp_path, monkeypatch):
    """The demo starts the recorder under SCHED_BATCH (it must not preempt the closed loop at each message it is
    woken for); the other nodes keep the normal policy."""
    if not hasattr(os, "SCHED_BATCH"):
        pytest.skip("no SCHED_BATCH on this platform")
    probe = tmp_path / "probe.py"
    probe.write_text("import os, sys\nprint(os.sched_getscheduler(0))\n")
    monkeypatch.setattr(demo, "NODE_MODULES", {"recorder": "probe", "autopilot": "probe"})
    nodes = demo._Nodes(tmp_path, dict(os.environ, PYTHONPATH=str(tmp_path)))
    nodes.start("recorder", [], batch=demo.RECORDER_BATCH)
    nodes.start("autopilot", [])
    policies = {}
    for name in ("recorder", "autopilot"):
        nodes.processes[name].wait(30)
        nodes.logs[name].close()
        policies[name] = int((tmp_path / f"{name}.log").read_text().split()[0])
    assert policies == {"recorder": os.SCHED_BATCH, "autopilot": os.SCHED_OTHER}
