"""Speed of the simulator-autopilot closed loop in lockstep over DDS: round trip and real-time factor.

Starts the ``autopilot`` (``respond_to_state``) and the ``simulator`` (``lockstep``, ``mode: fast``) as separate
processes in a private domain, on the default scenario (its dt, autopilot gains and control rate: one exchange per
control period, as ``ship-sim demo`` does, but without the recorder), for ``--duration`` s of sim time,
``--repeats`` times: the first run may pay for a cold start (imports, the strip-theory cache), the later ones are
warm. For each run it reads from the simulator's log:

- *closed loop*: wall time from the first step (``starting after ...``) to ``reached duration_s`` (the log lines'
  wall stamps), and the real-time factor sim time / that wall time;
- *round trip*: the simulator's own count, from publishing a state to receiving the command that answers it
  (mean and max over the run);
- the offline rate of the same simulation (``build_simulation``, library autopilot, same dt) for comparison.

With ``--demo`` it also runs ``ship-sim demo`` (simulator, autopilot and recorder) and reports its closed loop the
same way, from the demo's simulator log.

    python benchmarks/bench_lockstep.py [--duration 120] [--repeats 2] [--demo] [--json]
"""

from __future__ import annotations

import argparse
import json
import math
import re
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from node_processes import ROOT, check_run_arguments, node_environment, start_node, stop_node

DEFAULT_SCENARIO = ROOT / "config" / "scenarios" / "default.yaml"
_STAMP = r"\[INFO\] \[(\d+\.\d+)\]"


def read_simulator_log(text: str, duration: float) -> dict:
    """Closed-loop wall time, real-time factor and round trip from a lockstep simulator's log."""
    start = re.search(_STAMP + r" .*starting after", text)
    end = re.search(_STAMP + r" .*reached duration_s", text)
    trip = re.search(r"round trip mean ([\d.]+) ms, max ([\d.]+) ms", text)
    result: dict = {"closed_loop_wall_s": None, "real_time_factor": None, "round_trip_mean_ms": None,
                    "round_trip_max_ms": None}
    if start and end:
        wall = float(end.group(1)) - float(start.group(1))
        result["closed_loop_wall_s"] = wall
        result["real_time_factor"] = duration / wall if wall > 0 else math.inf
    if trip:
        result["round_trip_mean_ms"] = float(trip.group(1))
        result["round_trip_max_ms"] = float(trip.group(2))
    return result


def control_period(scenario) -> float:
    """The scenario's control period [s], a whole number of its time steps."""
    return scenario.control.steps_per_command(scenario.time_step) * scenario.time_step


def _autopilot_parameters(scenario) -> dict[str, str]:
    control = scenario.control
    params = {"respond_to_state": "true", "rate_hz": repr(1.0 / control_period(scenario)), "c1": repr(control.c1),
              "c2_s": repr(control.c2), "ci_per_s": repr(control.ci)}
    if scenario.ship.manoeuvring is not None:
        params["max_rudder_deg"] = repr(math.degrees(scenario.ship.manoeuvring.max_rudder_angle))
    if control.heading_setpoint is not None:
        params["heading_setpoint_deg"] = repr(math.degrees(control.heading_setpoint))
    return params


def run_lockstep(scenario_path: Path, duration: float, domain_id: int, profile: Path | None = None) -> dict:
    """One closed-loop run (autopilot + simulator processes); returns :func:`read_simulator_log`'s numbers."""
    from ship_sim_ros.io.scenario import load_scenario

    scenario = load_scenario(scenario_path)
    env = node_environment(domain_id)
    logs = Path(tempfile.mkdtemp(prefix="bench_lockstep_"))
    started = time.monotonic()
    autopilot = start_node("ship_sim_ros.nodes.autopilot", _autopilot_parameters(scenario), env, logs / "autopilot.log")
    simulator = start_node("ship_sim_ros.nodes.simulator", {
        "scenario": str(scenario_path), "dt": repr(scenario.time_step), "mode": "fast", "lockstep": "true",
        "control_period_s": repr(control_period(scenario)), "lockstep_timeout_s": "10.0",
        "duration_s": repr(duration)}, env, logs / "simulator.log", profile)
    try:
        deadline = time.monotonic() + 120.0 + 2.0 * duration
        while "reached duration_s" not in (logs / "simulator.log").read_text(errors="replace"):
            if simulator.poll() is not None:
                raise RuntimeError(f"the simulator exited: {(logs / 'simulator.log').read_text()[-2000:]}")
            if time.monotonic() > deadline:
                raise RuntimeError("the closed loop did not finish in time")
            time.sleep(0.05)
        total = time.monotonic() - started
    finally:
        stop_node(simulator)
        stop_node(autopilot)
    result = read_simulator_log((logs / "simulator.log").read_text(errors="replace"), duration)
    result["start_to_finish_wall_s"] = total
    return result


def run_demo(duration: float) -> dict:
    """``ship-sim demo`` (with the recorder): the closed loop from its simulator log, and its own wall time."""
    out = Path(tempfile.mkdtemp(prefix="bench_lockstep_demo_"))
    started = time.monotonic()
    completed = subprocess.run([sys.executable, "-m", "ship_sim_ros.cli", "demo", "--duration", repr(duration),
                                "--out", str(out / "run")], cwd=ROOT, env=node_environment(0),
                               stdin=subprocess.DEVNULL, capture_output=True, text=True)
    if completed.returncode != 0:
        raise RuntimeError(f"ship-sim demo failed: {completed.stderr[-2000:]}")
    result = read_simulator_log((out / "run" / "simulator.log").read_text(errors="replace"), duration)
    result["start_to_finish_wall_s"] = time.monotonic() - started
    return result


def offline_rate(scenario_path: Path, duration: float) -> float:
    """Sim seconds per wall second of the offline run (library autopilot, no ROS)."""
    from ship_sim_ros.io.scenario import load_scenario
    from ship_sim_ros.simulation import build_simulation

    run = build_simulation(load_scenario(scenario_path))
    sim = run.simulation
    sim.warm_up()
    steps = int(round(duration / sim.dt))
    began = time.perf_counter()
    for _ in range(steps):
        sim.step()
    return steps * sim.dt / (time.perf_counter() - began)


def _line(label: str, result: dict) -> str:
    rtf = result["real_time_factor"]
    trip = result["round_trip_mean_ms"]
    return (f"  {label:14s} closed loop {result['closed_loop_wall_s']:.2f} s wall, {rtf:.1f}x real time; round trip "
            + (f"mean {trip:.3f} ms, max {result['round_trip_max_ms']:.3f} ms" if trip is not None else "n/a")
            + f"; start to finish {result['start_to_finish_wall_s']:.2f} s")


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--duration", type=float, default=120.0, help="sim time of each run [s]")
    parser.add_argument("--repeats", type=int, default=2, help="closed-loop runs (the first may be a cold start)")
    parser.add_argument("--scenario", default=str(DEFAULT_SCENARIO))
    parser.add_argument("--domain-id", type=int, default=61)
    parser.add_argument("--demo", action="store_true", help="also run ship-sim demo (with the recorder)")
    parser.add_argument("--no-offline", action="store_true", help="skip the offline comparison")
    parser.add_argument("--profile", type=Path, help="write the simulator's cProfile stats of the last run here")
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    check_run_arguments(parser, args)
    if not 1 <= args.repeats <= 100:
        parser.error(f"--repeats: expected 1 to 100, found {args.repeats}")
    scenario = Path(args.scenario).resolve()
    result: dict = {"scenario": str(scenario), "duration_s": args.duration,
                    "lockstep": [run_lockstep(scenario, args.duration, args.domain_id,
                                              args.profile if index == args.repeats - 1 else None)
                                 for index in range(args.repeats)]}
    if args.demo:
        result["demo"] = run_demo(args.duration)
    if not args.no_offline:
        result["offline_real_time_factor"] = offline_rate(scenario, args.duration)
    if args.json:
        print(json.dumps(result, indent=2))
        return 0
    print(f"lockstep closed loop, simulator + autopilot over DDS, {scenario.name}, {args.duration:g} s of sim time:")
    for index, run in enumerate(result["lockstep"]):
        print(_line(f"run {index + 1}", run))
    if "demo" in result:
        print(_line("ship-sim demo", result["demo"]))
    if "offline_real_time_factor" in result:
        print(f"  offline        {result['offline_real_time_factor']:.1f}x real time")
    return 0


if __name__ == "__main__":
    sys.exit(main())
