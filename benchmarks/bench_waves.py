"""Cost of ``WaveField.elevation_and_pressure`` on 1500 hull-like points, the simulator's hot path.

Prints microseconds per call for a calm sea, a regular wave (1 component) and a 100-component short-crested
JONSWAP sea, in deep water and 30 m of water, in the default mixed precision and in the float64 reference mode.
Targets (waves task): < 40 µs for 1 component, a few hundred µs for 100 components.

    python benchmarks/bench_waves.py [--json] [--points N]
"""

from __future__ import annotations

import argparse
import json
import math

import numpy as np
from timing import best_of

from ship_sim_ros.physics.common.constants import RHO_SEAWATER
from ship_sim_ros.physics.sea.spectra import irregular_sea
from ship_sim_ros.physics.sea.waves import WaveField


def _hull_points(n: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """n points in a 150 m × 25 m × 14 m box around a ship 12 km from the origin, keel 10 m deep."""
    rng = np.random.default_rng(0)
    x = rng.uniform(-75.0, 75.0, n) + 12_000.0
    y = rng.uniform(-12.5, 12.5, n) - 3_000.0
    z = rng.uniform(-10.0, 4.0, n)
    return x, y, z


def measure(n_points: int = 1500) -> dict[str, float]:
    """Microseconds per ``elevation_and_pressure`` call, by case."""
    x, y, z = _hull_points(n_points)
    t = 1234.5
    cases: dict[str, WaveField] = {"calm": WaveField.calm()}
    for depth, label in ((math.inf, "deep"), (30.0, "h=30m")):
        cases[f"regular, {label}"] = WaveField.regular(1.5, 0.6, 2.8, 0.3, depth)
        for precision in ("mixed", "double"):
            cases[f"100 components, {label}, {precision}"] = irregular_sea(
                "jonswap",
                4.0,
                10.0,
                2.8,
                spreading_s=4.0,
                n_components=100,
                seed=1,
                depth=depth,
                precision=precision,
            )
    results = {}
    for name, field in cases.items():
        number = 20 if field.precision == "double" and field.n_components > 1 else 200
        seconds = best_of(lambda f=field: f.elevation_and_pressure(x, y, z, t, RHO_SEAWATER), repeats=7, number=number)
        results[name] = seconds * 1e6
    return results


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--json", action="store_true", help="print the results as JSON")
    parser.add_argument("--points", type=int, default=1500, help="number of query points (default 1500)")
    args = parser.parse_args()
    results = measure(args.points)
    if args.json:
        print(json.dumps({"points": args.points, "microseconds": results}, indent=2))
        return
    print(f"elevation_and_pressure on {args.points} points (best mean of 7 batches):")
    for name, micros in results.items():
        print(f"  {name:<36s} {micros:9.1f} µs")


if __name__ == "__main__":
    main()
