"""``ship-sim demo``'s closed loop: real-time factor, round trip, and the CPU of each process while it runs.

Runs :func:`ship_sim_ros.launch.demo.run_demo` (simulator, autopilot and recorder, the recorder on every topic) on
the default scenario in this process, ``--repeats`` times after one warm-up run (imports, numba and strip-theory
caches), and for each run reports, from the simulator's log (:func:`bench_lockstep.read_simulator_log`):

- the closed loop's wall time from the first step to ``reached duration_s`` and its real-time factor;
- the lockstep round trip (mean, max);
- the CPU time [s] of each node process and of the demo's own process (its clock monitor) from the first /clock to
  the end of the run (``/proc/<pid>/stat``), and the CPU per sim second;
- where the simulator logs it, the wall time of its RK4 steps, and their share of the simulator's CPU.

It uses only what ``run_demo`` had before the lockstep ran at the controller's rate, so the same script measures
an older tree: ``PYTHONPATH=/path/to/tree python benchmarks/bench_demo.py``.

    python benchmarks/bench_demo.py [--duration 120] [--repeats 3] [--json]
"""

from __future__ import annotations

import argparse
import json
import os
import re
import sys
import tempfile
import time
from pathlib import Path

from bench_lockstep import read_simulator_log

TICKS = os.sysconf("SC_CLK_TCK")


def cpu_seconds(pid: int) -> float:
    """User + system CPU time of process ``pid`` [s]."""
    fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / TICKS


def run_once(duration: float, scenario: str) -> dict:
    from ship_sim_ros.launch import demo
    from ship_sim_ros.nodes.node_support import SubscriptionWaiter

    measured: dict = {}
    original = demo._ClockMonitor.wait_for_sim_time

    def measuring(monitor, duration_s, nodes, timeout) -> None:
        clocks = SubscriptionWaiter(monitor.context, [monitor.clock])
        end = time.monotonic() + timeout
        while monitor.sim_time < 0.0 and time.monotonic() < end and not nodes.failed():
            if clocks.wait(0.01):
                clocks.take()
        if nodes.failed():
            original(monitor, duration_s, nodes, timeout)  # raises DemoError with the node's exit
        before = {name: cpu_seconds(p.pid) for name, p in nodes.processes.items()}
        own = time.process_time()
        original(monitor, duration_s, nodes, timeout)
        after = {name: cpu_seconds(p.pid) for name, p in nodes.processes.items()}
        measured["cpu_s"] = {name: after[name] - before[name] for name in before}
        measured["cpu_s"]["demo_monitor"] = time.process_time() - own

    demo._ClockMonitor.wait_for_sim_time = measuring
    try:
        out = Path(tempfile.mkdtemp(prefix="bench_demo_"))
        summary = demo.run_demo(scenario, duration, out)
    finally:
        demo._ClockMonitor.wait_for_sim_time = original
    log = (out / "simulator.log").read_text(errors="replace")
    result = read_simulator_log(log, duration)
    result["cpu_s"] = measured["cpu_s"]
    result["cpu_per_sim_s_ms"] = {name: 1e3 * value / duration for name, value in measured["cpu_s"].items()}
    result["states_in_log"] = summary.states
    stepping = re.search(r"after \d+ steps \(([\d.]+) s of wall time in them", log)
    if stepping:
        result["physics_wall_s"] = float(stepping.group(1))
        result["physics_share_of_simulator_cpu"] = float(stepping.group(1)) / measured["cpu_s"]["simulator"]
    counts = re.search(r"published per topic: (.*)", log)
    if counts:
        result["published_messages"] = sum(int(item.rsplit(" ", 1)[1]) for item in counts.group(1).split(", "))
    return result


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--duration", type=float, default=120.0, help="sim time of each run [s]")
    parser.add_argument("--repeats", type=int, default=3, help="measured runs after the warm-up")
    parser.add_argument("--scenario", default="scenarios/default.yaml")
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    if not (args.duration > 0 and 1 <= args.repeats <= 20):
        parser.error("--duration: expected > 0 s; --repeats: expected 1 to 20")
    run_once(min(args.duration, 5.0), args.scenario)  # warm-up: caches, page cache
    runs = [run_once(args.duration, args.scenario) for _ in range(args.repeats)]
    if args.json:
        print(json.dumps(runs, indent=2))
        return 0
    import ship_sim_ros

    print(f"ship-sim demo, {args.scenario}, {args.duration:g} s of sim time ({Path(ship_sim_ros.__file__).parent}):")
    for run in runs:
        cpu = ", ".join(f"{name} {value:.2f}" for name, value in run["cpu_s"].items())
        share = run.get("physics_share_of_simulator_cpu")
        print(f"  {run['real_time_factor']:.1f}x real time ({run['closed_loop_wall_s']:.2f} s); round trip mean "
              f"{run['round_trip_mean_ms']:.3f} ms, max {run['round_trip_max_ms']:.3f} ms; CPU [s] {cpu}"
              + ("" if share is None else f"; physics {run['physics_wall_s']:.2f} s = {100 * share:.0f} % of the "
                 "simulator's CPU"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
