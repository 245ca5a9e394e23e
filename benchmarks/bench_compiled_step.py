"""The step time of ``ship-sim bench``'s cases (a), (b) and (c) in this tree against a baseline checkout,
alternating the two in fresh processes (the machine drifts, so a comparison is only fair within one run).

Per round and tree, one process (pinned to one core, as ``ship-sim bench`` is) times case (a) (the SSPA ro-ro,
5-DOF, regular beam wave, autopilot, dt 0.05 s), case (b) (the same in a 100-component short-crested sea) and case
(c) (the KVLCC2 35° turn of the compiled 3-DOF MMG loop), and one Froude-Krylov call of each sea (the pressure
kernel, whose share of a step is not this benchmark's subject). Prints each round and the medians, with the
speed-up ``baseline / this``.

    python benchmarks/bench_compiled_step.py --baseline /work/wt/base [--rounds 3] [--duration 60] [--json]
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent

_CASES = r"""
import json, math, sys, time
from ship_sim_ros import bench
bench.pin_to_one_core()
duration = float(sys.argv[1])
out = {}
for case, sea in (("a", "regular"), ("b", "irregular")):
    out[case + "_step_us"] = bench.real_time_factor(sea, duration=duration, warmup=5.0)["step_us"]
turn = bench.turning_circle_against_shipmmg()
out["c_ours_ms"] = 1e3 * turn["ours_s"] if "ours_s" in turn else float("nan")
from ship_sim_ros.io.config import package_config_dir
from ship_sim_ros.io.ship_file import load_ship
from ship_sim_ros.physics.common.kinematics import initial_state
from ship_sim_ros.physics.hydrodynamics.froude_krylov import FroudeKrylovRestoring
from ship_sim_ros.physics.sea.spectra import irregular_sea
from ship_sim_ros.physics.sea.waves import WaveField
from ship_sim_ros.physics.vessel.hydrostatics import HydrostaticModel
ship = load_ship(package_config_dir() / "ships" / "sspa2733_roro.yaml")
state = initial_state(HydrostaticModel(ship).equilibrium(), speed=ship.speed_from_froude(0.21))
seas = {"a": WaveField.regular(1.5, 0.55, math.radians(90.0)),
        "b": irregular_sea("jonswap", 3.0, 10.0, math.radians(90.0), spreading_s=10.0, n_components=100, seed=1)}
for case, waves in seas.items():
    fk = FroudeKrylovRestoring(ship.body_mesh(), waves, ship.rho)
    fk.force(state, 0.0)
    best = math.inf
    for _ in range(5):
        start = time.perf_counter()
        for _ in range(200):
            fk.force(state, 0.0)
        best = min(best, (time.perf_counter() - start) / 200)
    out[case + "_froude_krylov_us"] = 1e6 * best
import ship_sim_ros
out["package"] = ship_sim_ros.__file__
print(json.dumps(out))
"""


def measure(tree: Path, duration: float) -> dict[str, float]:
    """One process of ``tree``'s package: the cases' times (keys ``a_step_us``, ``b_step_us``, ``c_ours_ms``, ...)."""
    env = dict(os.environ, PYTHONPATH=str(tree),
               SHIP_SIM_CACHE=os.environ.get("SHIP_SIM_CACHE", "/tmp/ship_sim_bench") + "_" + tree.name)
    # cwd: ``python -c`` puts the working directory first on sys.path, which would shadow PYTHONPATH.
    done = subprocess.run([sys.executable, "-c", _CASES, str(duration)], env=env, cwd=tree, check=True,
                          capture_output=True, text=True)
    result = json.loads(done.stdout.strip().splitlines()[-1])
    package = Path(result.pop("package")).resolve()
    if not package.is_relative_to(tree):
        raise RuntimeError(f"the process for {tree} imported ship_sim_ros from {package}")
    return result


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--baseline", type=Path, required=True, help="a checkout of the baseline commit")
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--duration", type=float, default=60.0, help="simulated seconds per case (a), (b)")
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    trees = {"baseline": args.baseline.resolve(), "this": ROOT}
    rounds: dict[str, list[dict[str, float]]] = {name: [] for name in trees}
    for i in range(args.rounds):
        for name, tree in trees.items():
            result = measure(tree, args.duration)
            rounds[name].append(result)
            if not args.json:
                print(f"round {i + 1} {name:8s} " + "  ".join(f"{k} {v:8.1f}" for k, v in result.items()), flush=True)
    medians = {name: {key: statistics.median(r[key] for r in results) for key in results[0]}
               for name, results in rounds.items()}
    speedup = {key: medians["baseline"][key] / medians["this"][key] for key in medians["this"]}
    summary = {"rounds": rounds, "medians": medians, "speedup_baseline_over_this": speedup}
    if args.json:
        print(json.dumps(summary, indent=2))
        return
    for key in speedup:
        print(f"{key:22s} baseline {medians['baseline'][key]:9.1f}  this {medians['this'][key]:9.1f}  "
              f"speed-up {speedup[key]:5.2f}")


if __name__ == "__main__":
    main()
