"""Time the 2D Lewis/Ursell-Tasai section coefficients for a strip-theory sized problem.

41 sections x 200 frequencies, all of a22, b22, a33, b33, a44, b44, a24, b24. Run with

    python benchmarks/bench_sections.py

Two hulls are timed: a full form (every section conventional, 0.8 <= H0 = B/2T <= 1.4) and a merchant-type form
with fine ends whose last sections are narrow and deep (H0 down to 0.17), for which the solver uses more
multipoles. Both have zero-breadth end sections (degenerate, returned as zeros).
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np

try:
    from ship_sim_ros.physics.hydrodynamics.sections import section_coefficients
except ModuleNotFoundError:  # run from a source checkout that is not installed
    sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
    from ship_sim_ros.physics.hydrodynamics.sections import section_coefficients


def _hulls() -> dict[str, tuple[np.ndarray, np.ndarray, np.ndarray]]:
    xi = np.linspace(-1.0, 1.0, 41)  # from the aft to the forward perpendicular
    full_b = 22.0 * np.sqrt(np.clip(1.0 - xi**8, 0.0, None)) + 0.0
    full_b[[0, -1]] = 0.0  # pointed ends: degenerate sections
    full_t = np.full(41, 8.0)
    full_s = 0.75 + 0.23 * (1.0 - xi**2)
    ship_b = 22.0 * (1.0 - np.abs(xi) ** 2.5)
    ship_t = 8.0 * (1.0 - 0.3 * np.clip(-xi - 0.6, 0.0, None))  # a little cut-up aft
    ship_s = 0.55 + 0.43 * (1.0 - np.abs(xi) ** 4)
    return {"full form": (full_b, full_t, full_s), "merchant form": (ship_b, ship_t, ship_s)}


def main(repeats: int = 5) -> None:
    omega = np.linspace(0.05, 2.5, 200)
    for name, (b, t, s) in _hulls().items():
        section_coefficients(b, t, s, omega)  # warm-up (imports, caches)
        times = []
        for _ in range(repeats):
            t0 = time.perf_counter()
            res = section_coefficients(b, t, s, omega)
            times.append(time.perf_counter() - t0)
        refined = np.mean((res.multipoles_heave > 12) | (res.multipoles_sway_roll > 12))
        ok = ~res.lewis.degenerate
        h0 = res.lewis.breadth[ok] / (2.0 * res.lewis.draught[ok])
        print(f"{name} (H0 {h0.min():.2f} to {h0.max():.2f}): 41 sections x 200 frequencies: "
              f"best {min(times) * 1e3:.0f} ms, "
              f"median {np.median(times) * 1e3:.0f} ms over {repeats} runs "
              f"({100.0 * refined:.0f} % of the pairs refined beyond 12 multipoles; "
              f"largest residual {max(res.residual_heave.max(), res.residual_sway_roll.max()):.1e})")


if __name__ == "__main__":
    main()
