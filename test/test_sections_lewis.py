"""Lewis forms: coefficients, validity range and its fallback, degenerate sections, closed-form limits.

Reference values: docs/references.md, "Lewis sections" (von Kerczek & Tuck; SEAWAY theory manual,
Journée & Adegeest 2003, TU Delft report 1370).
"""

import math

import numpy as np
import pytest

from ship_sim_ros.physics.hydrodynamics.lewis_forms import (
    infinite_frequency_added_mass,
    lewis_area_coefficient_bounds,
    lewis_coefficients,
    lewis_contour,
)
from ship_sim_ros.physics.hydrodynamics.sections import section_coefficients

# (H0 = B/2T, sigma, a1, a3): the table of references.md.
LEWIS_TABLE = [
    (1.0, math.pi / 4.0, 0.0, 0.0),  # semicircle
    (1.0, 1.0, 0.0, -0.14036),
    (1.25, 1.0, 0.09572, -0.13851),
    (2.0, 0.9, 0.31161, -0.06517),
]


def _shoelace_area(y: np.ndarray, z: np.ndarray) -> np.ndarray:
    """Area enclosed by each (y, z) polygon row (closed implicitly)."""
    return 0.5 * np.abs(np.sum(y * np.roll(z, -1, axis=-1) - np.roll(y, -1, axis=-1) * z, axis=-1))


@pytest.mark.parametrize("h0, sigma, a1, a3", LEWIS_TABLE)
def test_lewis_coefficients_match_the_reference_table(h0, sigma, a1, a3):
    draught = 3.0
    lewis = lewis_coefficients(2.0 * h0 * draught, draught, sigma)
    assert lewis.a1[0] == pytest.approx(a1, abs=5e-6)
    assert lewis.a3[0] == pytest.approx(a3, abs=5e-6)
    assert not lewis.adjusted[0] and not lewis.degenerate[0]


def test_lewis_coefficients_are_vectorised_and_reproduce_breadth_draught_and_area():
    h0 = np.array([r[0] for r in LEWIS_TABLE] + [0.4, 3.0])
    sigma = np.array([r[1] for r in LEWIS_TABLE] + [0.7, 0.8])
    draught = np.array([1.0, 2.0, 3.0, 4.0, 5.0, 6.0])
    breadth = 2.0 * h0 * draught
    lewis = lewis_coefficients(breadth, draught, sigma)
    assert lewis.scale.shape == (6,)
    m, a1, a3 = lewis.scale, lewis.a1, lewis.a3
    # The mapping's half-breadth and draught (SEAWAY): M(1 + a1 + a3) = B/2, M(1 − a1 + a3) = T.
    assert np.allclose(m * (1.0 + a1 + a3), breadth / 2.0, rtol=1e-12)
    assert np.allclose(m * (1.0 - a1 + a3), draught, rtol=1e-12)
    # The contour itself, traced and integrated independently of the formulas: breadth, draught and area σBT.
    theta = np.linspace(-math.pi / 2.0, math.pi / 2.0, 20001)
    y, z = lewis_contour(lewis, theta)
    assert np.allclose(y[:, -1] - y[:, 0], breadth, rtol=1e-12)
    assert np.allclose(-z[:, theta.size // 2], draught, rtol=1e-12)
    assert np.allclose(_shoelace_area(y, z), sigma * breadth * draught, rtol=1e-6)


def test_validity_bounds_are_the_conformality_limits_of_the_mapping():
    # Upper bound: a3 = −1/3 (dz/dζ vanishes on the unit circle); lower bound: a cusp at the waterline
    # (1 − a1 − 3a3 = 0, H0 ≥ 1) or at the keel (1 + a1 − 3a3 = 0, H0 < 1).
    h0 = np.array([0.3, 0.7, 1.0, 1.6, 4.0])
    lower, upper = lewis_area_coefficient_bounds(h0)
    at_upper = lewis_coefficients(2.0 * h0, 1.0, upper)
    at_lower = lewis_coefficients(2.0 * h0, 1.0, lower)
    assert np.allclose(at_upper.a3, -1.0 / 3.0, atol=1e-7)
    wide = h0 >= 1.0
    assert np.allclose((1.0 - at_lower.a1 - 3.0 * at_lower.a3)[wide], 0.0, atol=1e-12)
    assert np.allclose((1.0 + at_lower.a1 - 3.0 * at_lower.a3)[~wide], 0.0, atol=1e-12)
    assert not np.any(at_upper.adjusted) and not np.any(at_lower.adjusted)
    # The SEAWAY formulas at H0 = 1: σ in (3π/32, 3π/8).
    lo1, hi1 = lewis_area_coefficient_bounds(1.0)
    assert lo1 == pytest.approx(3.0 * math.pi / 32.0) and hi1 == pytest.approx(3.0 * math.pi / 8.0)


def test_outside_the_range_sigma_is_clamped_flagged_and_finite():
    # A flat triangle (H0 = 5, σ = 0.5), a deep narrow triangle (H0 = 0.2), a big bulb (σ = 1.4), a valid section.
    breadth = np.array([10.0, 0.8, 4.0, 4.0])
    draught = np.array([1.0, 2.0, 2.0, 2.0])
    sigma = np.array([0.5, 0.5, 1.4, 0.9])
    lewis = lewis_coefficients(breadth, draught, sigma)
    assert lewis.adjusted.tolist() == [True, True, True, False]
    lower, upper = lewis_area_coefficient_bounds(breadth / (2.0 * draught))
    assert lewis.area_coefficient[0] == pytest.approx(lower[0])
    assert lewis.area_coefficient[0] == pytest.approx(3.0 * math.pi / 32.0 * (2.0 - 1.0 / 5.0))
    assert lewis.area_coefficient[1] == pytest.approx(lower[1])
    assert lewis.area_coefficient[2] == pytest.approx(upper[2])
    assert lewis.area_coefficient[3] == 0.9
    for arr in (lewis.scale, lewis.a1, lewis.a3):
        assert np.all(np.isfinite(arr))
    # The clamped forms keep B and T exactly.
    assert np.allclose(lewis.scale * (1.0 + lewis.a1 + lewis.a3), breadth / 2.0)
    assert np.allclose(lewis.scale * (1.0 - lewis.a1 + lewis.a3), draught)
    # And give finite hydrodynamic coefficients with non-negative damping.
    res = section_coefficients(breadth, draught, sigma, np.array([0.3, 1.0, 2.0]))
    for name in ("a22", "b22", "a33", "b33", "a44", "b44", "a24", "b24"):
        assert np.all(np.isfinite(getattr(res, name))), name
    assert np.all(res.b22 >= 0.0) and np.all(res.b33 >= 0.0) and np.all(res.b44 >= 0.0)


def test_degenerate_sections_give_zeros_not_nan():
    breadth = np.array([0.0, 5.0, 0.0, 6.0])
    draught = np.array([2.0, 0.0, 0.0, 2.0])
    sigma = np.array([0.0, 0.0, np.nan, 0.8])  # σ of a degenerate section is irrelevant
    lewis = lewis_coefficients(breadth, draught, sigma)
    assert lewis.degenerate.tolist() == [True, True, True, False]
    assert not np.any(lewis.adjusted)
    assert np.all(lewis.scale[:3] == 0.0) and np.all(lewis.a1[:3] == 0.0) and np.all(lewis.a3[:3] == 0.0)
    res = section_coefficients(breadth, draught, sigma, np.linspace(0.2, 2.0, 7))
    for name in ("a22", "b22", "a33", "b33", "a44", "b44", "a24", "b24", "wave_amplitude_heave"):
        values = getattr(res, name)
        assert values.shape == (4, 7)
        assert np.all(np.isfinite(values)), name
        assert np.all(values[:3] == 0.0), name
        assert np.any(values[3] != 0.0), name
    inf = infinite_frequency_added_mass(lewis)
    assert np.all(np.asarray(inf)[:, :3] == 0.0) and np.all(np.isfinite(np.asarray(inf)))


def test_invalid_input_is_rejected():
    with pytest.raises(ValueError):
        lewis_coefficients(-1.0, 1.0, 0.8)
    with pytest.raises(ValueError):
        lewis_coefficients(2.0, 1.0, np.nan)
    with pytest.raises(ValueError):
        section_coefficients(2.0, 1.0, 0.8, np.array([0.0, 1.0]))


def test_infinite_frequency_formulas_for_the_semicircle_and_the_lewis_square():
    rho = 1025.0
    radius = 1.7
    semi = infinite_frequency_added_mass(lewis_coefficients(2.0 * radius, radius, math.pi / 4.0), rho)
    assert semi.a33[0] == pytest.approx(rho * math.pi * radius**2 / 2.0, rel=1e-12)
    # Sway of the double body with |Y| as stream function: 2ρR²/π for the circle; roll of a circle about its
    # centre moves no water.
    assert semi.a22[0] == pytest.approx(2.0 * rho * radius**2 / math.pi, rel=1e-12)
    assert semi.a44[0] == 0.0 and semi.a24[0] == 0.0
    # H0 = 1, σ = 1 (B/T = 2 rectangle): the double body is a Lewis "square". Its heave added mass lies a few
    # per cent under that of the exact square (C_A = 1.51 on πa², a the half side; e.g. DNV-RP-C205), as the
    # Lewis form rounds the corners.
    square = infinite_frequency_added_mass(lewis_coefficients(2.0, 1.0, 1.0), rho)
    exact_square = 0.5 * 1.51 * rho * math.pi * 1.0**2
    assert 0.9 * exact_square < square.a33[0] < exact_square
    # About the waterline the sway pressure acts below the origin, so a24 = a42 > 0 (body convention).
    assert square.a24[0] > 0.0 and square.a44[0] > 0.0
