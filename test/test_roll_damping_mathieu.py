"""Parametric roll: the damped Mathieu equation φ'' + 2ζω0 φ' + ω0²[1 + h cos(ωe t)]φ = 0.

Reference facts (docs/references.md, "Parametric roll (Mathieu)"): at ωe = 2ω0 the motion is unstable
when h > 4ζ, and the first instability tongue is |ωe/ω0 − 2| < sqrt(h²/4 − 4ζ²). Both come from first-order
averaging: the parametric growth rate hω0/4 against the decay rate ζω0.
"""

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from ship_sim_ros.analysis.stability import mathieu_floquet_multiplier, mathieu_monodromy, mathieu_threshold


@pytest.mark.parametrize("zeta", [0.01, 0.03, 0.05])
def test_threshold_at_twice_the_natural_frequency_is_4_zeta(zeta):
    """Bisection on h for a Floquet multiplier of 1 (one-period monodromy) finds h = 4ζ within 5 %."""
    omega0 = 0.45
    h_c = mathieu_threshold(zeta, omega0, 2.0 * omega0, tol=1e-6)
    print(f"ζ = {zeta}: threshold h = {h_c:.6f}, 4ζ = {4 * zeta:.6f} (ratio {h_c / (4 * zeta):.5f})")
    assert h_c == pytest.approx(4.0 * zeta, rel=0.05)
    assert mathieu_floquet_multiplier(zeta, 1.2 * 4 * zeta, omega0, 2 * omega0) > 1.0  # grows above
    assert mathieu_floquet_multiplier(zeta, 0.8 * 4 * zeta, omega0, 2 * omega0) < 1.0  # decays below


def test_growth_and_decay_in_the_time_domain():
    """Independently of the Floquet map: integrated over 40 excitation periods, the roll grows for h = 1.25·4ζ
    and decays for h = 0.75·4ζ, each at the rate given by the Floquet multiplier."""
    zeta, omega0 = 0.02, 1.0
    period = 2.0 * math.pi / (2.0 * omega0)
    n = 40
    for factor, grows in ((1.25, True), (0.75, False)):
        h = factor * 4.0 * zeta

        def rhs(t: float, y: np.ndarray, h: float = h) -> np.ndarray:
            return np.array([y[1], -2 * zeta * omega0 * y[1] - omega0**2 * (1 + h * math.cos(2 * omega0 * t)) * y[0]])

        sol = solve_ivp(rhs, (0.0, n * period), [0.01, 0.0], method="DOP853", rtol=1e-10, atol=1e-14,
                        t_eval=[(n - 2) * period, n * period])
        ratio = math.hypot(*sol.y[:, 1]) / math.hypot(*sol.y[:, 0])  # state norm over the last two periods
        multiplier = mathieu_floquet_multiplier(zeta, h, omega0, 2 * omega0)
        print(f"h = {factor}·4ζ: two-period growth {ratio:.5f}, Floquet multiplier² {multiplier**2:.5f}")
        assert (ratio > 1.0) is grows
        assert ratio == pytest.approx(multiplier**2, rel=0.02)


def test_first_tongue_width():
    """The tongue edge |ωe/ω0 − 2| = sqrt(h²/4 − 4ζ²): just inside it is unstable, just outside stable."""
    zeta, h = 0.02, 0.2
    half_width = math.sqrt(h * h / 4 - 4 * zeta * zeta)
    for side in (1.0, -1.0):
        inside = mathieu_floquet_multiplier(zeta, h, 1.0, 2.0 + side * 0.9 * half_width)
        outside = mathieu_floquet_multiplier(zeta, h, 1.0, 2.0 + side * 1.1 * half_width)
        print(f"side {side:+.0f}: multiplier inside {inside:.4f}, outside {outside:.4f}")
        assert inside > 1.0 > outside


def test_monodromy_without_modulation_is_the_damped_oscillator():
    """h = 0: the determinant of the monodromy matrix is exp(−2ζω0 T) (Liouville) and the multiplier is
    exp(−ζω0 T), T = 2π/ωe."""
    zeta, omega0, omega_e = 0.05, 0.7, 1.4
    period = 2 * math.pi / omega_e
    m = mathieu_monodromy(zeta, 0.0, omega0, omega_e)
    assert np.linalg.det(m) == pytest.approx(math.exp(-2 * zeta * omega0 * period), rel=1e-8)
    assert mathieu_floquet_multiplier(zeta, 0.0, omega0, omega_e) == pytest.approx(
        math.exp(-zeta * omega0 * period), rel=1e-8)
