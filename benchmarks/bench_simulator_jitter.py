"""Timing of the simulator node in real time: publication jitter, missed deadlines, and start-up to the first pose.

Starts the ``simulator`` (and, unless ``--no-autopilot``, the ``autopilot`` at 10 Hz) as separate processes in a
private domain, with ``dt = 1/rate`` and one published state per step, in ``realtime`` mode for ``--duration`` s,
and receives ``pose`` here. Each pose's DDS reception time (``received_timestamp``, taken by the middleware, not
by Python) is compared with its sim-time stamp:

- *interval jitter*: |Δ reception − period| between consecutive poses;
- *lateness*: reception time minus the ideal schedule ``t_origin + stamp``, the origin being the earliest
  reception within ±1 s (so that a schedule restart moves it); the same *at publication*, from the DDS source
  timestamps (the simulator's pacing alone), and the *delivery* time from source timestamp to reception;
- *missed deadlines*: poses later than one period behind the schedule, and the simulator's own count (a step that
  finished more than one step's wall time late), with its schedule restarts (more than 0.5 s behind);
- *start-up*: from starting the simulator process to the first pose received (imports, model build from the
  strip-theory cache, DDS discovery).

    python benchmarks/bench_simulator_jitter.py [--duration 60] [--rate-hz 100] [--scenario FILE] [--json]
"""

from __future__ import annotations

import argparse
import json
import math
import os
import re
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
from node_processes import ROOT, check_run_arguments, node_environment, start_node, stop_node


def _rolling_minimum(values: np.ndarray, half_width: int) -> np.ndarray:
    """Minimum over a window of ±``half_width`` samples: the schedule's origin near each sample, so that a
    schedule restart (the simulator more than 0.5 s behind) shifts the baseline instead of making every later
    pose late."""
    padded = np.pad(values, half_width, mode="edge")
    return np.lib.stride_tricks.sliding_window_view(padded, 2 * half_width + 1).min(axis=1)


def percentiles(values: np.ndarray) -> dict[str, float]:
    """p50, p99 and max of ``values`` [s] in milliseconds."""
    if values.size == 0:
        return {"p50_ms": float("nan"), "p99_ms": float("nan"), "max_ms": float("nan")}
    return {"p50_ms": float(np.percentile(values, 50) * 1e3), "p99_ms": float(np.percentile(values, 99) * 1e3),
            "max_ms": float(values.max() * 1e3)}


def measure(duration: float, rate_hz: float, scenario: str, domain_id: int, autopilot: bool) -> dict:
    """Run the simulator in real time and return the timing statistics."""
    import rclpy
    from geometry_msgs.msg import PoseStamped
    from rclpy.context import Context
    from rclpy.executors import SingleThreadedExecutor
    from rclpy.qos import QoSProfile, ReliabilityPolicy

    env = node_environment(domain_id)
    os.environ["ROS_AUTOMATIC_DISCOVERY_RANGE"] = "LOCALHOST"
    context = Context()
    rclpy.init(context=context, domain_id=domain_id, args=[])
    node = rclpy.create_node("bench_jitter", context=context)
    executor = SingleThreadedExecutor(context=context)
    executor.add_node(node)
    received: list[tuple[int, int, int]] = []

    def on_pose(msg: PoseStamped, info: dict) -> None:
        stamp = msg.header.stamp.sec * 1_000_000_000 + msg.header.stamp.nanosec
        arrival = int(info.get("received_timestamp") or time.time_ns())
        received.append((stamp, arrival, int(info.get("source_timestamp") or arrival)))

    node.create_subscription(PoseStamped, "pose", on_pose, QoSProfile(depth=1000,
                                                                      reliability=ReliabilityPolicy.RELIABLE))
    logs = Path(tempfile.mkdtemp(prefix="bench_jitter_"))
    processes = []
    if autopilot:
        processes.append(start_node("ship_sim_ros.nodes.autopilot", {"rate_hz": "10.0"}, env, logs / "autopilot.log"))
    period = 1.0 / rate_hz
    started = time.monotonic()
    simulator = start_node("ship_sim_ros.nodes.simulator", {
        "scenario": scenario, "dt": repr(period), "publish_rate_hz": repr(rate_hz), "viewer_rate_hz": repr(rate_hz),
        "mode": "realtime",
        "duration_s": repr(duration), "wait_for_subscribers": "[pose]"}, env, logs / "simulator.log")
    processes.append(simulator)
    first_pose_s = None
    try:
        end_stamp = int(round(duration * 1e9))
        deadline = time.monotonic() + 120.0 + 2.0 * duration
        while not received or received[-1][0] < end_stamp:
            if simulator.poll() is not None:
                raise RuntimeError(f"the simulator exited: {(logs / 'simulator.log').read_text()[-2000:]}")
            if time.monotonic() > deadline:
                raise RuntimeError("the simulator did not finish in time")
            executor.spin_once(timeout_sec=0.05)
            if received and first_pose_s is None:
                first_pose_s = time.monotonic() - started
    finally:
        for process in processes:
            stop_node(process)
        node.destroy_node()
        executor.shutdown()
        context.try_shutdown()
    log = (logs / "simulator.log").read_text()
    stamps = np.array([s for s, _, _ in received], dtype=np.int64)
    arrivals = np.array([r for _, r, _ in received], dtype=np.int64)
    sent = np.array([t for _, _, t in received], dtype=np.int64)
    intervals = np.diff(arrivals) * 1e-9

    def late(times: np.ndarray) -> np.ndarray:
        offsets = ((times - times[0]) - (stamps - stamps[0])) * 1e-9
        return offsets - _rolling_minimum(offsets, int(round(rate_hz)))

    lateness = late(arrivals)
    built = re.search(r"model built in ([\d.]+) s", log)
    internal = re.search(r"missed deadlines (\d+), schedule restarts (\d+)", log)
    return {
        "rate_hz": rate_hz, "duration_s": duration, "scenario": scenario, "autopilot": autopilot,
        "poses": int(stamps.size), "gaps": int(np.count_nonzero(np.diff(stamps) != round(period * 1e9))),
        "interval_jitter": percentiles(np.abs(intervals - period)),
        "lateness": percentiles(lateness),
        "lateness_at_publication": percentiles(late(sent)),
        "delivery": percentiles((arrivals - sent) * 1e-9),
        "late_by_more_than_a_period": int(np.count_nonzero(lateness > period)),
        "simulator_missed_deadlines": int(internal.group(1)) if internal else None,
        "simulator_schedule_restarts": int(internal.group(2)) if internal else None,
        "startup_to_first_pose_s": first_pose_s,
        "model_build_s": float(built.group(1)) if built else None,
    }


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--duration", type=float, default=60.0, help="real-time run length [s]")
    parser.add_argument("--rate-hz", type=float, default=100.0, help="step and publication rate [Hz]")
    parser.add_argument("--scenario", default=str(ROOT / "config" / "scenarios" / "default.yaml"))
    parser.add_argument("--domain-id", type=int, default=59)
    parser.add_argument("--no-autopilot", action="store_true", help="run the simulator alone")
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    check_run_arguments(parser, args)
    if not (math.isfinite(args.rate_hz) and 0.0 < args.rate_hz <= 1000.0):
        parser.error(f"--rate-hz: expected 0 to 1000 Hz, found {args.rate_hz}")
    result = measure(args.duration, args.rate_hz, args.scenario, args.domain_id, not args.no_autopilot)
    if args.json:
        print(json.dumps(result, indent=2))
        return 0
    print(f"simulator at {result['rate_hz']:g} Hz in real time for {result['duration_s']:g} s "
          f"({Path(result['scenario']).name}{', with the autopilot' if result['autopilot'] else ''}):")
    print(f"  poses received {result['poses']}, gaps {result['gaps']}")
    for key in ("interval_jitter", "lateness", "lateness_at_publication", "delivery"):
        stats = result[key]
        print(f"  {key.replace('_', ' '):23s} p50 {stats['p50_ms']:.3f} ms, p99 {stats['p99_ms']:.3f} ms, "
              f"max {stats['max_ms']:.3f} ms")
    print(f"  missed deadlines: {result['late_by_more_than_a_period']} poses more than a period late; simulator's "
          f"count {result['simulator_missed_deadlines']}, schedule restarts {result['simulator_schedule_restarts']}")
    print(f"  start-up to first pose {result['startup_to_first_pose_s']:.2f} s (model build "
          f"{result['model_build_s']} s)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
