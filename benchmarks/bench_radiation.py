"""Pre-computation time of the ro-ro's radiation model, and the cost per step of the memory force.

Prints: the 2D section tables for 41 sections at 200 frequencies (cold and from the disk cache), the 3D
strip integration and the retardation functions; then the memory force per evaluation and per RK4 step
(four evaluations and the step's advance) at dt = 0.05 s, for each memory model: the convolution (its history
length) and the state-space model (its identification time and state size, radiation_state_space). The two are
timed A/B in alternating rounds in one run (the machine drifts), the median round of each reported.
Target: the whole pre-computation under 2 s.

    python benchmarks/bench_radiation.py [--json]
"""

from __future__ import annotations

import argparse
import json
import statistics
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
    from ship_sim_ros.physics.hydrodynamics.radiation_state_space import MEMORY_MODELS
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
    memories, setup = {}, {}
    for kind in MEMORY_MODELS:
        start = time.perf_counter()
        memories[kind] = MemoryForce(retardation, 0.05, forward_speed=speed, corner=wave_frequency_corner(strip),
                                     memory=kind)
        setup[kind] = time.perf_counter() - start
    state = np.zeros(12)
    state[2], state[8], state[9] = -1.0, 0.1, 0.01
    for memory in memories.values():
        memory.reset(state, 0.0)
    n, rounds = 1000, 7
    per_step: dict[str, list[float]] = {kind: [] for kind in memories}
    t = 0.0
    for _ in range(rounds):  # A/B alternating: each round times both models back to back
        for kind, memory in memories.items():
            start = time.perf_counter()
            for step in range(n):
                now = t + step * 0.05
                for h in (0.0, 0.025, 0.025, 0.05):
                    memory.force(state, now + h)
                memory.advance(state, now + 0.05)
            per_step[kind].append((time.perf_counter() - start) / n)
        t += n * 0.05
    step_us = {kind: 1e6 * statistics.median(times) for kind, times in per_step.items()}
    convolution, state_space = memories["convolution"], memories["state_space"]
    return {
        "ship": ship.name, "sections": ship.hull.n_sections, "frequencies": int(strip.omega.size),
        "section_tables_s": tables, "section_tables_cached_s": cached, "retardation_s": kernels,
        "precomputation_s": tables + kernels, "truncation_time_s": retardation.truncation_time,
        "history_length": convolution.length, "memory_force_per_rk4_step_us": step_us["convolution"],
        "memory_force_per_evaluation_us": step_us["convolution"] / 4,
        "history_values": int(convolution._history.size),
        "state_space_identification_s": setup["state_space"], "state_space_order": state_space._state_space.order,
        "state_space_pairs": len(state_space._state_space.fits),
        "state_space_per_rk4_step_us": step_us["state_space"],
        "state_space_per_evaluation_us": step_us["state_space"] / 4,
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
    print(f"  memory force, convolution: history {r['history_length']} steps ({r['truncation_time_s']:.1f} s,"
          f" {r['history_values']} values), {r['memory_force_per_evaluation_us']:.1f} us per evaluation,"
          f" {r['memory_force_per_rk4_step_us']:.1f} us per RK4 step")
    print(f"  memory force, state space: {r['state_space_pairs']} pairs, state of {r['state_space_order']}"
          f" (identified in {r['state_space_identification_s']:.2f} s), {r['state_space_per_evaluation_us']:.1f} us"
          f" per evaluation, {r['state_space_per_rk4_step_us']:.1f} us per RK4 step")


if __name__ == "__main__":
    main()
