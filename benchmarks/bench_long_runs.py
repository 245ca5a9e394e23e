"""Long runs at forward speed: three hours of the thesis's Table 2 tests and of the shipped irregular sea.

Every run lasts ``--duration`` seconds (default 10 800 s, three hours) with a fixed step, and reports whether it
ended bounded, the mean pitch over the first and the last hour and their difference (the drift that a
growing forward-speed memory load would show), and the largest roll and pitch:

- the 24 SSPA 2733 tests of Koskinen (2012) Table 2 under their conditions (regular waves, speed, heading), as
  ``ship-sim validate`` runs them (0.5° initial roll, autopilot gains scheduled with speed), dt 0.1 s;
- ``config/scenarios/roro_irregular_beam.yaml`` (Hs 3 m, Fn 0.21, beam seas), at its own step.

Target: every run completes, and the mean pitch of the last hour is within 0.1° of the first.

    python benchmarks/bench_long_runs.py [--duration 10800] [--models 5dof,3dof] [--irregular-models 3dof,5dof,6dof]
        [--tests 22,49] [--workers 2] [--json]
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from dataclasses import replace
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
IRREGULAR = ROOT / "config" / "scenarios" / "roro_irregular_beam.yaml"
HOUR = 3600.0


def _pitch_record(simulation, duration: float) -> dict:
    """Step ``simulation`` for ``duration`` s; the pitch means of the first and last hour, and the extremes."""
    from ship_sim_ros.physics.dynamics.rigid_body import SimulationDiverged

    n = int(round(duration / simulation.dt))
    window = min(n, int(round(HOUR / simulation.dt)))
    first = np.empty(window)
    last = np.empty(window)
    largest = np.zeros(12)
    error = ""
    start = time.perf_counter()
    try:
        for k in range(n):
            state = simulation.step()
            if k < window:
                first[k] = state[4]
            last[k % window] = state[4]
            np.maximum(largest, np.abs(state), out=largest)
    except SimulationDiverged as exc:
        error = str(exc)
    return {"completed": not error, "t_end_s": simulation.t, "error": error,
            "mean_pitch_first_hour_deg": math.degrees(first.mean()) if not error else None,
            "mean_pitch_last_hour_deg": math.degrees(last.mean()) if not error else None,
            "max_roll_deg": math.degrees(largest[3]), "max_pitch_deg": math.degrees(largest[4]),
            "wall_s": time.perf_counter() - start}


def table2_run(job: dict) -> dict:
    """One Table 2 test for ``job['duration']`` s (a top-level function, for worker processes)."""
    from ship_sim_ros.analysis.response import regular_wave_simulation
    from ship_sim_ros.analysis.validation import CAMPAIGN_DT, INITIAL_ROLL_DEG, scheduled_autopilot_gains
    from ship_sim_ros.io.ship_file import load_ship

    ship = load_ship(ROOT / "config" / "ships" / "sspa2733_roro.yaml")
    speed = ship.speed_from_froude(job["froude"])
    simulation, _ = regular_wave_simulation(
        ship, job["omega"], math.radians(job["heading_deg"]), job["amplitude_m"], speed, model=job["model"],
        dt=CAMPAIGN_DT, initial_roll=math.radians(INITIAL_ROLL_DEG),
        autopilot_gains=scheduled_autopilot_gains(job["froude"]))
    return {**job, **_pitch_record(simulation, job["duration"])}


def irregular_run(job: dict) -> dict:
    """The shipped irregular scenario with ``job['model']`` for ``job['duration']`` s."""
    from ship_sim_ros.io.scenario import load_scenario
    from ship_sim_ros.simulation import build_simulation

    scenario = replace(load_scenario(IRREGULAR), model=job["model"])
    return {**job, **_pitch_record(build_simulation(scenario).simulation, job["duration"])}


def _run(job: dict) -> dict:
    return table2_run(job) if job["kind"] == "table2" else irregular_run(job)


def _names(text: str) -> list[str]:
    return [item for item in text.split(",") if item]


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--duration", type=float, default=3 * HOUR, help="run length [s] (default 10800)")
    parser.add_argument("--models", default="5dof,3dof", help="models for the Table 2 tests ('' for none)")
    parser.add_argument("--irregular-models", default="3dof,5dof,6dof", help="models for the irregular sea")
    parser.add_argument("--tests", default="", help="Table 2 test numbers (default all 24)")
    parser.add_argument("--workers", type=int, default=2, help="worker processes")
    parser.add_argument("--json", action="store_true", help="print one JSON object")
    args = parser.parse_args(argv)
    if not (math.isfinite(args.duration) and 2 * HOUR <= args.duration <= 1e6):
        parser.error(f"--duration: expected 7200 to 1e6 s (two hours, for two separate hours), found {args.duration}")
    if not 1 <= args.workers <= 64:
        parser.error(f"--workers: expected 1 to 64, found {args.workers}")
    from ship_sim_ros.analysis.validation import thesis_table
    from ship_sim_ros.physics.dynamics.assembly import MODELS

    for model in _names(args.models) + _names(args.irregular_models):
        if model not in MODELS:
            parser.error(f"unknown model '{model}'; expected some of {', '.join(MODELS)}")
    rows = thesis_table("table5")
    try:
        wanted = {int(t) for t in _names(args.tests)} or {int(r["test"]) for r in rows}
    except ValueError:
        parser.error(f"--tests: expected comma-separated test numbers, found '{args.tests}'")
    unknown = wanted - {int(r["test"]) for r in rows}
    if unknown:
        parser.error(f"--tests: no Table 2 test {sorted(unknown)}")
    jobs = [{"kind": "table2", "test": int(r["test"]), "model": model, "froude": r["froude_number"],
             "heading_deg": r["heading_deg"], "omega": r["wave_frequency_rad_s"],
             "amplitude_m": r["mean_wave_amplitude_m"], "duration": args.duration}
            for model in _names(args.models) for r in rows if int(r["test"]) in wanted]
    jobs += [{"kind": "irregular", "model": model, "duration": args.duration}
             for model in _names(args.irregular_models)]
    start = time.perf_counter()
    with ProcessPoolExecutor(max_workers=args.workers) as pool:
        results = list(pool.map(_run, jobs))
    drifts = [abs(r["mean_pitch_last_hour_deg"] - r["mean_pitch_first_hour_deg"]) for r in results if r["completed"]]
    summary = {"duration_s": args.duration, "runs": len(results), "completed": sum(r["completed"] for r in results),
               "largest_pitch_drift_deg": max(drifts, default=None), "wall_s": time.perf_counter() - start,
               "results": results}
    if args.json:
        print(json.dumps(summary))
    else:
        for r in results:
            name = f"test {r['test']}" if r["kind"] == "table2" else "irregular"
            if r["completed"]:
                print(f"{name:10s} {r['model']}: pitch mean {r['mean_pitch_first_hour_deg']:+.4f}° first hour, "
                      f"{r['mean_pitch_last_hour_deg']:+.4f}° last hour; max roll {r['max_roll_deg']:.2f}°, "
                      f"max pitch {r['max_pitch_deg']:.2f}° ({r['wall_s']:.0f} s)")
            else:
                print(f"{name:10s} {r['model']}: FAILED at t = {r['t_end_s']:.1f} s: {r['error']}")
        print(f"{summary['completed']} of {summary['runs']} runs completed {args.duration:.0f} s; largest drift of "
              f"the hourly mean pitch {summary['largest_pitch_drift_deg']:.4f}° (target 0.1°)")
    return 0 if summary["completed"] == summary["runs"] else 1


if __name__ == "__main__":
    sys.exit(main())
