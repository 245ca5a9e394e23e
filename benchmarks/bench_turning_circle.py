"""``ship-sim bench`` case (c): the KVLCC2 35° turning circle, our compiled 3-DOF MMG RK4 against ``shipmmg``.

Prints, for each time step asked for (default: the bench's 0.1 s and the earlier 0.05 s), our warm run time (best
of the repetitions), our first call in this process (numba compilation on a cold cache, or loading numba's on-disk
cache), shipmmg's time (scipy RK45 at its default tolerances), the speed ratio shipmmg / ours and the largest
distance between the two midship tracks over L. Target: ratio ≥ 5 with the tracks within
1 % of L. Needs ``pip install shipmmg``.

    python benchmarks/bench_turning_circle.py [--json] [--dt 0.1 0.05] [--repeats 5]
"""

from __future__ import annotations

import argparse
import json

from ship_sim_ros.bench import turning_circle_against_shipmmg


def measure(steps: list[float], repeats: int) -> dict[str, dict[str, float]]:
    """Case (c) at each time step, keyed by the step."""
    return {f"dt={dt:g}s": turning_circle_against_shipmmg(dt=dt, repeats=repeats) for dt in steps}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--json", action="store_true", help="print the results as JSON")
    parser.add_argument("--dt", type=float, nargs="+", default=[0.1, 0.05], help="time steps [s] (default 0.1 0.05)")
    parser.add_argument("--repeats", type=int, default=5, help="repetitions, best kept (default 5)")
    args = parser.parse_args()
    bad_steps = [dt for dt in args.dt if not 0.0 < dt <= 10.0]
    if bad_steps:
        parser.error(f"--dt: expected time steps in (0, 10] s, found {bad_steps}")
    if args.repeats < 1:
        parser.error(f"--repeats: expected at least 1, found {args.repeats}")
    results = measure(args.dt, args.repeats)
    if args.json:
        print(json.dumps(results, indent=2))
        return
    print("KVLCC2 35° turning circle, 80 s, 3-DOF MMG: ours (compiled RK4) against shipmmg (RK45)")
    for label, values in results.items():
        if "error" in values:
            print(f"  {label}: {values['error']}")
            continue
        ours, first, theirs = (values[k] * 1e3 for k in ("ours_s", "ours_first_call_s", "shipmmg_s"))
        print(f"  {label}: ours {ours:7.3f} ms (first call {first:8.1f} ms), shipmmg {theirs:7.3f} ms, "
              f"ratio {values['speed_ratio']:5.2f}, track difference {values['max_track_difference_per_L']:.2e} L")


if __name__ == "__main__":
    main()
