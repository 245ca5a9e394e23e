"""Cost of one nonlinear Froude-Krylov evaluation and of one RK4 step for the SSPA 2733 ro-ro (41 sections).

Prints microseconds per call, for a regular wave and a 100-component short-crested irregular sea.
Target: one RK4 step in a regular wave under 0.5 ms on the 2-core CI machine.

    python benchmarks/bench_froude_krylov.py [--json]
"""

from __future__ import annotations

import argparse
import json
import math
from pathlib import Path

import numpy as np
from timing import best_of

from ship_sim_ros.io.ship_file import load_ship
from ship_sim_ros.physics.dynamics.rigid_body import Gravity, ShipDynamics, Simulation, dof_indices
from ship_sim_ros.physics.hydrodynamics.froude_krylov import FroudeKrylovRestoring
from ship_sim_ros.physics.sea.spectra import irregular_sea
from ship_sim_ros.physics.sea.waves import WaveField
from ship_sim_ros.physics.vessel.hydrostatics import HydrostaticModel

ROOT = Path(__file__).resolve().parent.parent


def measure() -> dict:
    ship = load_ship(ROOT / "config" / "ships" / "sspa2733_roro.yaml")
    eq = HydrostaticModel(ship).equilibrium()
    seas = {
        "regular": WaveField.regular(2.0, 0.55, math.pi),
        "irregular_100": irregular_sea("jonswap", 4.0, 10.0, math.pi, spreading_s=10.0, n_components=100, seed=1),
    }
    results = {"ship": ship.name, "sections": ship.hull.n_sections}
    for name, waves in seas.items():
        fk = FroudeKrylovRestoring(ship.body_mesh(), waves, ship.rho)
        mass = ship.mass.mass_matrix()
        dynamics = ShipDynamics(mass, ship.mass.mass, mass[3:, 3:], [fk, Gravity(ship.mass.mass)],
                                blocked_dofs=dof_indices(("surge", "sway", "yaw")))
        state = np.zeros(12)
        state[2], state[3], state[4], state[6] = eq.z, math.radians(5.0), eq.pitch, 7.64
        sim = Simulation(dynamics, state, dt=0.05)
        def evaluate(fk=fk, state=state, clock=[0.0]):  # noqa: B006 - a mutable clock on purpose
            clock[0] += 0.05
            fk.force(state, clock[0])

        results[name] = {
            "force_evaluation_us": 1e6 * best_of(evaluate),
            "rk4_step_us": 1e6 * best_of(sim.step, number=200),
        }
    results["vertices"] = int(fk.integrator.vertices.shape[0])
    results["triangles"] = int(fk.integrator.mesh.triangles.shape[0])
    return results


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    results = measure()
    if args.json:
        print(json.dumps(results, indent=2))
        return
    print(f"{results['ship']}: {results['sections']} sections, {results['vertices']} vertices,"
          f" {results['triangles']} triangles")
    for name in ("regular", "irregular_100"):
        r = results[name]
        print(f"  {name:14s} force evaluation {r['force_evaluation_us']:8.1f} us   RK4 step {r['rk4_step_us']:8.1f} us")
    print("  target: RK4 step in a regular wave < 500 us")


if __name__ == "__main__":
    main()
