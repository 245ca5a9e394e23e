"""Soak: 10⁶ steps of the 5dof unified model in an irregular sea, with memory use and the state sampled throughout.

Runs ``config/scenarios/roro_irregular_beam.yaml`` (the ro-ro at Fn 0.21, Hs 3 m JONSWAP on the beam, 100
components) with the ``5dof`` model and the autopilot, at the scenario's step (0.05 s: 10⁶ steps are 13.9 hours of
sea), and samples the resident memory of the process (``VmRSS``) and the largest roll, pitch and heading error in
every tenth of the run.

Target: the resident memory at the end within 5 % of that after the first tenth (the convolution
history has a fixed length: nothing grows with the run), and the state bounded (the run completes, roll and pitch
stay what a three-hour record shows).

    python benchmarks/bench_soak.py [--steps 1000000] [--model 5dof] [--json]
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import time
from dataclasses import replace
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
SCENARIO = ROOT / "config" / "scenarios" / "roro_irregular_beam.yaml"


def resident_memory_bytes() -> int:
    """The process's resident set size (Linux ``/proc/self/status`` VmRSS)."""
    with open("/proc/self/status", encoding="ascii") as handle:
        for line in handle:
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) * 1024
    raise RuntimeError("no VmRSS in /proc/self/status")


def soak(steps: int, model: str) -> dict:
    from ship_sim_ros.io.scenario import load_scenario
    from ship_sim_ros.physics.dynamics.rigid_body import SimulationDiverged
    from ship_sim_ros.simulation import build_simulation

    scenario = replace(load_scenario(SCENARIO), model=model)
    simulation = build_simulation(scenario).simulation
    heading = simulation.state[5]
    blocks = []
    per_block = max(1, steps // 10)
    error = ""
    start = time.perf_counter()
    done = 0
    try:
        while done < steps:
            largest = np.zeros(3)
            block_start = time.perf_counter()
            for _ in range(min(per_block, steps - done)):
                state = simulation.step()
                largest = np.maximum(largest, np.abs([state[3], state[4], state[5] - heading]))
                done += 1
            blocks.append({"steps": done, "t_s": simulation.t, "rss_mib": resident_memory_bytes() / 2**20,
                           "max_roll_deg": math.degrees(largest[0]), "max_pitch_deg": math.degrees(largest[1]),
                           "max_heading_change_deg": math.degrees(largest[2]),
                           "us_per_step": 1e6 * (time.perf_counter() - block_start) / per_block})
    except SimulationDiverged as exc:
        error = str(exc)
    rss = [b["rss_mib"] for b in blocks]
    growth = (rss[-1] - rss[0]) / rss[0] if len(rss) > 1 else 0.0
    return {"model": model, "steps": done, "sim_time_s": simulation.t, "completed": not error, "error": error,
            "rss_first_tenth_mib": rss[0] if rss else None, "rss_end_mib": rss[-1] if rss else None,
            "rss_growth": growth, "wall_s": time.perf_counter() - start, "blocks": blocks}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=1_000_000, help="RK4 steps (default 10⁶)")
    parser.add_argument("--model", default="5dof", help="3dof, 5dof or 6dof")
    parser.add_argument("--json", action="store_true", help="print one JSON object")
    args = parser.parse_args(argv)
    if not 10 <= args.steps <= 10**8:
        parser.error(f"--steps: expected 10 to 1e8, found {args.steps}")
    if args.model not in ("3dof", "5dof", "6dof"):
        parser.error(f"--model: expected 3dof, 5dof or 6dof, found '{args.model}'")
    result = soak(args.steps, args.model)
    if args.json:
        print(json.dumps(result))
    else:
        for b in result["blocks"]:
            print(f"{b['steps']:>9d} steps, t {b['t_s']:9.0f} s: RSS {b['rss_mib']:7.1f} MiB, max roll "
                  f"{b['max_roll_deg']:5.2f}°, pitch {b['max_pitch_deg']:5.2f}°, heading change "
                  f"{b['max_heading_change_deg']:5.2f}°, {b['us_per_step']:.0f} µs/step")
        status = "completed" if result["completed"] else f"FAILED: {result['error']}"
        print(f"{result['model']}: {result['steps']} steps ({result['sim_time_s']:.0f} s of sea) {status}; resident "
              f"memory {result['rss_first_tenth_mib']:.1f} → {result['rss_end_mib']:.1f} MiB "
              f"({100 * result['rss_growth']:+.2f} %, target within 5 %)")
    ok = result["completed"] and abs(result["rss_growth"]) <= 0.05
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
