"""Pre-computation time of the ro-ro's radiation model, and the cost per step of the memory force.

Prints: the 2D section tables for 41 sections at 200 frequencies (cold and from the disk cache), the 3D
strip integration and the retardation functions; then the memory force per evaluation and per RK4 step
(four evaluations) at dt = 0.05 s, with its history length.
Target: the whole pre-computation under 2 s.

    python benchmarks/bench_radiation.py [--json]
"""

from __future__ import annotations

import argparse
import json
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent


def measure() -> dict:
    cache_dir = Path(tempfile.mkdtemp(prefix="ship-sim-bench-"))  # cold, then from this disk cache
    from ship_sim_ros.io.ship_file import load_ship
    from ship_sim_ros.physics.dynamics.assembly import wave_frequency_corner, zero_speed_retardation
    from ship_sim_ros.physics.hydrodynamics.radiation import MemoryForce
    from ship_sim_ros.physics.hydrodynamics.strip_theory import StripTheory

    ship = load_ship(ROOT / "config" / "ships" / "sspa2733_roro.yaml")
    speed = ship.speed_from_froude(0.21)
    start = time.perf_counter()
    strip = StripTheory(ship, cache_dir=cache_dir)
    tables = time.perf_counter() - start
    start = time.perf_counter()
    retardation = zero_speed_retardation(strip)
    kernels = time.perf_counter() - start
    start = time.perf_counter()
    StripTheory(ship, cache_dir=cache_dir)
    cached = time.perf_counter() - start
    memory = MemoryForce(retardation, 0.05, forward_speed=speed, corner=wave_frequency_corner(strip))
    state = np.zeros(12)
    state[2], state[8], state[9] = -1.0, 0.1, 0.01
    memory.reset(state, 0.0)
    n = 2000
    start = time.perf_counter()
    for step in range(n):
        t = step * 0.05
        for h in (0.0, 0.025, 0.025, 0.05):
            memory.force(state, t + h)
        memory.advance(state, t + 0.05)
    per_step = (time.perf_counter() - start) / n
    return {
        "ship": ship.name, "sections": ship.hull.n_sections, "frequencies": int(strip.omega.size),
        "section_tables_s": tables, "section_tables_cached_s": cached, "retardation_s": kernels,
        "precomputation_s": tables + kernels, "truncation_time_s": retardation.truncation_time,
        "history_length": memory.length, "memory_force_per_rk4_step_us": 1e6 * per_step,
        "memory_force_per_evaluation_us": 1e6 * per_step / 4,
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    r = measure()
    if args.json:
        print(json.dumps(r, indent=2))
        return
    print(f"{r['ship']}: {r['sections']} sections x {r['frequencies']} frequencies, Fn 0.21")
    print(f"  section tables {r['section_tables_s']:.3f} s (cached {r['section_tables_cached_s']:.3f} s),"
          f" retardation {r['retardation_s']:.3f} s; pre-computation {r['precomputation_s']:.3f} s (target < 2 s)")
    print(f"  memory force: history {r['history_length']} steps ({r['truncation_time_s']:.1f} s),"
          f" {r['memory_force_per_evaluation_us']:.1f} us per evaluation,"
          f" {r['memory_force_per_rk4_step_us']:.1f} us per RK4 step")


if __name__ == "__main__":
    main()
