"""Retardation functions and A∞ from strip-theory damping: Kramers-Kronig consistency, and an analytic kernel."""

import math

import numpy as np
import pytest

from ship_sim_ros.physics.hydrodynamics.radiation import MemoryForce, rebuild_coefficients, retardation_functions
from ship_sim_ros.physics.hydrodynamics.strip_theory import StripTheory


def test_exponential_kernel_is_recovered():
    # K(t) = c e^{-a t}  <=>  B(w) = c a / (a^2 + w^2),  A(w) = A_inf - c / (a^2 + w^2).
    a, c, a_inf = 0.8, 2.0, 5.0
    omega = np.linspace(0.0, 30.0, 600)
    added, damping = np.zeros((omega.size, 6, 6)), np.zeros((omega.size, 6, 6))
    damping[:, 2, 2] = c * a / (a**2 + omega**2)
    added[:, 2, 2] = a_inf - c / (a**2 + omega**2)
    retardation = retardation_functions(omega, added, damping, horizon=40.0)
    t = np.array([0.5, 1.0, 2.0, 4.0])
    np.testing.assert_allclose(retardation.sample(t)[:, 2, 2], c * np.exp(-a * t), rtol=5e-3)
    assert retardation.added_mass_infinity[2, 2] == pytest.approx(a_inf, rel=1e-3)


def _check_entries(ship, speed=0.0):
    strip = StripTheory(ship)
    added, damping = strip.coefficients(strip.omega, speed)
    retardation = retardation_functions(strip.omega, added, damping, damping_infinity=strip.damping_infinity(speed))
    # Frequencies of ship motion: omega' = omega sqrt(B/2g) from 0.25 to 3. Below that the 2D deep-water heave
    # added mass grows logarithmically (sections.py), a limit no truncated kernel reproduces.
    scale = math.sqrt(ship.breadth / (2 * ship.gravity))
    omega = strip.omega[(strip.omega * scale >= 0.25) & (strip.omega * scale <= 3.0)]
    rebuilt_a, rebuilt_b = rebuild_coefficients(retardation, omega)
    strip_a, strip_b = strip.coefficients(omega, speed)
    worst = {}
    for i, j in [(1, 1), (2, 2), (3, 3), (4, 4), (5, 5), (1, 3), (1, 5), (2, 4)]:
        # Relative to the entry's size: sqrt(A_ii A_jj) over the range (couplings can cross zero).
        size_a = np.sqrt(np.abs(strip_a[:, i, i]).max() * np.abs(strip_a[:, j, j]).max())
        size_b = np.sqrt(np.abs(strip_b[:, i, i]).max() * np.abs(strip_b[:, j, j]).max())
        worst[(i, j)] = (np.abs(rebuilt_a[:, i, j] - strip_a[:, i, j]).max() / size_a,
                         np.abs(rebuilt_b[:, i, j] - strip_b[:, i, j]).max() / size_b)
    return worst, retardation


@pytest.mark.parametrize("ship_name", ["box_barge", "roro"])
def test_kramers_kronig_rebuilds_strip_theory_coefficients(request, ship_name):
    worst, retardation = _check_entries(request.getfixturevalue(ship_name))
    print(f"{ship_name}: truncation {retardation.truncation_time:.1f} s, tail {retardation.tail_fraction:.3f}")
    for (i, j), (err_a, err_b) in worst.items():
        print(f"  ({i},{j}): A {100 * err_a:.2f} %, B {100 * err_b:.2f} %")
        assert err_a < 0.02, (i, j)
        assert err_b < 0.02, (i, j)


def test_ogilvie_a_inf_matches_closed_form_section_limits(box_barge):
    strip = StripTheory(box_barge)
    added, damping = strip.coefficients(strip.omega, 0.0)
    retardation = retardation_functions(strip.omega, added, damping)
    closed = strip.added_mass_infinity_sections()
    for i in (1, 2, 3, 4, 5):
        print(f"A_inf[{i},{i}]: Ogilvie {retardation.added_mass_infinity[i, i]:.4e}, sections {closed[i, i]:.4e}")
        assert retardation.added_mass_infinity[i, i] == pytest.approx(closed[i, i], rel=0.02)


def test_memory_force_keeps_fixed_length_history(box_barge):
    import tracemalloc

    strip = StripTheory(box_barge)
    added, damping = strip.coefficients(strip.omega, 0.0)
    memory = MemoryForce(retardation_functions(strip.omega, added, damping), dt=0.05)
    state = np.zeros(12)
    memory.reset(state, 0.0)
    tracemalloc.start()
    samples = []
    for step in range(100_000):
        t = step * 0.05
        state[8] = 0.1 * math.sin(0.7 * t)
        memory.force(state, t)
        memory.advance(state, t + 0.05)
        if step in (10_000, 99_999):
            samples.append(tracemalloc.get_traced_memory()[0])
    tracemalloc.stop()
    print(f"traced memory after 1e4 and 1e5 steps: {samples[0]} and {samples[1]} bytes, history {memory.length}")
    assert samples[1] - samples[0] < 50_000
    # one ring per coupled (row, column) pair of the five seakeeping rows and eight history columns
    assert memory._history.shape[0] <= 5 * 8 and memory._history.shape[1] == 2 * memory.length
