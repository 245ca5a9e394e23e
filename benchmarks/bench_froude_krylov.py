"""Cost of the nonlinear Froude-Krylov kernels and of the 5-DOF step for the SSPA 2733 ro-ro (41 sections).

Prints microseconds per call of the compiled kernels (``_regular_wave_loads``, ``_irregular_wave_loads``) and of
one RK4 step (3 DOF blocked), and with ``--steps`` the 5-DOF steps of the bench cases (a) and (b) (the model of
:func:`ship_sim_ros.bench.real_time_factor`, in CPU time). The seas are those of the bench cases: (a) a regular
beam wave ζa 1.5 m, ω 0.55 rad/s; (b) a 100-component short-crested JONSWAP sea, Hs 3 m, Tp 10 s, beam, s = 10.
The kernel is timed on the ship at its equilibrium heeled 3°, the clock advancing by a quarter of a 0.05 s step
per call so that the waterline moves as between RK4 stages. Times are thread CPU times (other processes on the
machine do not count) and the best of several batches.

``--ab OTHER_TREE`` alternates runs of this script between this checkout and another (PYTHONPATH), e.g. the
baseline commit, and prints each tree's best: the machine drifts, so compare only alternated runs.

    python benchmarks/bench_froude_krylov.py [--json] [--steps] [--ab OTHER_TREE [--rounds 3] [--other-cache DIR]]
"""

from __future__ import annotations

import argparse
import json
import math
import os
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
from timing import best_of

ROOT = Path(__file__).resolve().parent.parent
BENCH_SEAS = ("regular", "irregular")


def _best_cpu_time(function, repeats: int, number: int) -> float:
    """Best mean thread CPU time per call [s] over ``repeats`` batches of ``number`` calls, after a warm-up."""
    return best_of(function, repeats, number, clock=time.thread_time)


def _bench_sea(name: str):
    from ship_sim_ros.physics.sea.spectra import irregular_sea
    from ship_sim_ros.physics.sea.waves import WaveField

    if name == "regular":
        return WaveField.regular(1.5, 0.55, math.radians(90.0))
    return irregular_sea("jonswap", 3.0, 10.0, math.radians(90.0), spreading_s=10.0, n_components=100, seed=1)


def _bench_case_step(ship, sea: str, n_steps: int = 400) -> float:
    """CPU time [s] of one 5-DOF step of bench case (a) or (b): the model, state and autopilot of
    :func:`ship_sim_ros.bench.real_time_factor`, timed in thread CPU time (best of 3 batches) after its warm-up."""
    from ship_sim_ros.io.cache import default_cache_directory
    from ship_sim_ros.physics.common.kinematics import initial_state
    from ship_sim_ros.physics.control.autopilot import AutopilotController, HeadingAutopilot
    from ship_sim_ros.physics.dynamics.assembly import build_model
    from ship_sim_ros.physics.dynamics.rigid_body import Simulation

    speed, dt = ship.speed_from_froude(0.21), 0.05
    built = build_model(ship, _bench_sea(sea), speed, dt, "5dof", cache_dir=default_cache_directory())
    simulation = Simulation(built.dynamics, initial_state(built.equilibrium, speed=speed), dt=dt,
                            controllers=[AutopilotController(HeadingAutopilot(), built.rudder)])
    for _ in range(int(10.0 / dt)):
        simulation.step()
    return _best_cpu_time(simulation.step, 3, n_steps)


def measure(steps: bool = False) -> dict:
    from ship_sim_ros.io.ship_file import load_ship
    from ship_sim_ros.physics.common.kinematics import rotation_matrix
    from ship_sim_ros.physics.dynamics.rigid_body import Gravity, ShipDynamics, Simulation, dof_indices
    from ship_sim_ros.physics.hydrodynamics import froude_krylov
    from ship_sim_ros.physics.vessel.hydrostatics import HydrostaticModel

    ship = load_ship(ROOT / "config" / "ships" / "sspa2733_roro.yaml")
    eq = HydrostaticModel(ship).equilibrium()
    results: dict = {"ship": ship.name, "sections": ship.hull.n_sections}
    for name in BENCH_SEAS:
        fk = froude_krylov.FroudeKrylovRestoring(ship.body_mesh(), _bench_sea(name), ship.rho)
        state = np.zeros(12)
        state[2], state[3], state[4], state[6] = eq.z, math.radians(3.0), eq.pitch, 7.64
        rotation, position = rotation_matrix(state[3], state[4], state[5]), state[:3].copy()
        clock = [0.0]
        if name == "regular":
            def kernel(fk=fk, rotation=rotation, position=position, clock=clock):
                clock[0] += 0.0125
                froude_krylov._regular_wave_loads(fk._vertices, fk._radius, rotation, position, clock[0], fk._regular,
                                                  fk._rho_g, *fk._kernel_data)
        else:
            def kernel(fk=fk, rotation=rotation, position=position, clock=clock):
                clock[0] += 0.0125
                froude_krylov._irregular_wave_loads(fk._vertices, rotation, position, clock[0], fk._components,
                                                    fk._rho_g, *fk._kernel_data)
        mass = ship.mass.mass_matrix()
        dynamics = ShipDynamics(mass, ship.mass.mass, mass[3:, 3:], [fk, Gravity(ship.mass.mass)],
                                blocked_dofs=dof_indices(("surge", "sway", "yaw")))
        sim = Simulation(dynamics, state, dt=0.05)
        number = 400 if name == "regular" else 60
        results[name] = {
            "kernel_us": 1e6 * _best_cpu_time(kernel, 7, number),
            "rk4_step_us": 1e6 * _best_cpu_time(sim.step, 5, number // 2),
        }
        if steps:
            results[name]["bench_step_us"] = 1e6 * _bench_case_step(ship, name)
    results["vertices"] = int(fk.integrator.vertices.shape[0])
    results["triangles"] = int(fk.integrator.mesh.triangles.shape[0])
    return results


def _alternate(other: Path, rounds: int, steps: bool, other_cache: Path | None) -> dict:
    """Best of ``rounds`` alternated runs of :func:`measure` in this tree and in ``other`` (with its own
    ``SHIP_SIM_CACHE`` when ``other_cache`` is given)."""
    trees = {"this": ROOT, "other": other.resolve()}
    best: dict = {}
    for _ in range(rounds):
        for label, tree in trees.items():
            environment = dict(os.environ, PYTHONPATH=str(tree))
            if label == "other" and other_cache is not None:
                environment["SHIP_SIM_CACHE"] = str(other_cache)
            command = [sys.executable, str(Path(__file__).resolve()), "--json"] + (["--steps"] if steps else [])
            run = json.loads(subprocess.run(command, env=environment, check=True, capture_output=True,
                                            text=True).stdout)
            for name in BENCH_SEAS:
                for key, value in run[name].items():
                    slot = best.setdefault(label, {}).setdefault(name, {})
                    slot[key] = min(slot.get(key, math.inf), value)
    return {"trees": {label: str(tree) for label, tree in trees.items()}, **best}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--json", action="store_true")
    parser.add_argument("--steps", action="store_true", help="also the 5-DOF steps of bench cases (a) and (b)")
    parser.add_argument("--ab", type=Path, metavar="OTHER_TREE", help="alternate with another checkout")
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--other-cache", type=Path, help="SHIP_SIM_CACHE of the other tree")
    args = parser.parse_args()
    if args.ab is not None:
        results = _alternate(args.ab, args.rounds, args.steps, args.other_cache)
    else:
        results = measure(args.steps)
    if args.json:
        print(json.dumps(results, indent=2))
        return
    if args.ab is not None:
        print(f"best of {args.rounds} alternated runs; this = {results['trees']['this']},"
              f" other = {results['trees']['other']}")
        for name in BENCH_SEAS:
            for key in results["this"][name]:
                this, other = results["this"][name][key], results["other"][name][key]
                print(f"  {name:9s} {key:14s} this {this:8.1f} us   other {other:8.1f} us   x{other / this:5.2f}")
        return
    print(f"{results['ship']}: {results['sections']} sections, {results['vertices']} vertices,"
          f" {results['triangles']} triangles")
    for name in BENCH_SEAS:
        r = results[name]
        line = f"  {name:9s} kernel {r['kernel_us']:8.1f} us   RK4 step (3 DOF) {r['rk4_step_us']:8.1f} us"
        if "bench_step_us" in r:
            line += f"   bench 5-DOF step {r['bench_step_us']:8.1f} us"
        print(line)


if __name__ == "__main__":
    main()
