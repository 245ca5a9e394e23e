"""Lewis forms: the two-parameter conformal mapping of ship sections and its closed-form results.

The mapping ``X + iY = M (ζ + a1/ζ + a3/ζ³)`` (Lewis 1929, "The inertia of the water surrounding a vibrating
ship", Trans. SNAME 37) with its coefficients from a section's breadth, draught and area coefficient in closed form
(von Kerczek, C. & Tuck, E.O. 1969, "The representation of ship hulls by conformal mapping functions", J. Ship
Research 13), the conventional validity range of the area coefficient (Journée & Adegeest 2003, SEAWAY theory
manual, TU Delft report 1370), the contour, and the infinite-frequency added masses of the mapped section. The
frequency-dependent Ursell-Tasai solution on these forms is in :mod:`.sections`; the N-parameter close-fit mapping
in :mod:`.close_fit`. Coordinates are Ursell's plane of :mod:`.sections` (Y downwards).
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..common.constants import RHO_SEAWATER

__all__ = [
    "LewisCoefficients",
    "lewis_area_coefficient_bounds",
    "lewis_coefficients",
    "lewis_contour",
    "InfiniteFrequencyAddedMass",
    "infinite_frequency_added_mass",
]

_Array = NDArray[np.float64]


class LewisCoefficients(NamedTuple):
    """Lewis mapping ``z = M(ζ + a1/ζ + a3/ζ³)`` of an array of sections (all arrays of shape (n_sections,)).

    Attributes:
        scale: Lewis scale factor ``M = B / (2(1 + a1 + a3))`` [m]; zero for degenerate sections.
        a1: first Lewis coefficient [-].
        a3: second Lewis coefficient [-].
        adjusted: True where the area coefficient was outside the conventional Lewis range and was clamped.
        degenerate: True where the breadth or the draught is zero (ship ends); all coefficients are zero there.
        area_coefficient: the area coefficient actually mapped (after clamping) [-].
        breadth: waterline breadth B [m].
        draught: draught T [m].
    """

    scale: _Array
    a1: _Array
    a3: _Array
    adjusted: NDArray[np.bool_]
    degenerate: NDArray[np.bool_]
    area_coefficient: _Array
    breadth: _Array
    draught: _Array


def lewis_area_coefficient_bounds(half_breadth_draught_ratio: ArrayLike) -> tuple[_Array, _Array]:
    """Range of area coefficients ``σ = S/(BT)`` for which the conventional Lewis form exists.

    SEAWAY (Journée & Adegeest 2003) gives, with ``H0 = B/(2T)``:

        σ < (π/32)(10 + H0 + 1/H0),
        σ > (3π/32)(2 − 1/H0)  for H0 ≥ 1,      σ > (3π/32)(2 − H0)  for H0 < 1.

    Both are conformality limits of the mapping: on the upper bound ``a3 = −1/3`` (the discriminant
    ``9 − 2C1`` of the Lewis equations vanishes, and beyond it ``dz/dζ`` has zeros outside the unit circle, i.e.
    in the fluid); on the lower bound ``dz/dζ = 0`` on the contour, a cusp at the waterline
    (``a1 = 1 − 3a3``, H0 ≥ 1) or at the keel (``a1 = −(1 − 3a3)``, H0 < 1). (Derived here from the mapping;
    the bounds agree with the SEAWAY formulas.)

    Args:
        half_breadth_draught_ratio: ``H0 = B/(2T)`` (> 0).

    Returns:
        ``(sigma_min, sigma_max)`` arrays.
    """
    h0 = np.asarray(half_breadth_draught_ratio, dtype=float)
    upper = math.pi / 32.0 * (10.0 + h0 + 1.0 / h0)
    lower = np.where(h0 >= 1.0, 3.0 * math.pi / 32.0 * (2.0 - 1.0 / h0), 3.0 * math.pi / 32.0 * (2.0 - h0))
    return lower, upper


def lewis_coefficients(breadth: ArrayLike, draught: ArrayLike, area_coefficient: ArrayLike) -> LewisCoefficients:
    """Lewis coefficients of sections from their waterline breadth, draught and area coefficient.

    With ``H0 = B/(2T)``, ``σ = S/(BT)`` and ``r = (H0 − 1)/(H0 + 1)`` (SEAWAY; Journée & Massie 2001;
    von Kerczek & Tuck 1969):

        C1 = (3 + 4σ/π) + (1 − 4σ/π) r²,
        a3 = (−C1 + 3 + sqrt(9 − 2 C1)) / C1,
        a1 = (1 + a3) r,
        M  = B / (2(1 + a1 + a3)),

    so that the contour has half-breadth ``M(1 + a1 + a3) = B/2``, draught ``M(1 − a1 + a3) = T`` and area
    ``(π/2) M² (1 − a1² − 3 a3²) = σ B T``.

    Fallback outside the conventional range (see :func:`lewis_area_coefficient_bounds`): σ is clamped to the
    nearest bound and ``adjusted`` is set for that section; B and T are kept, so the mapped area differs from the
    actual one (``area_coefficient`` holds the σ used). For example a triangle (σ = 0.5) is a conventional Lewis
    form only for 0.302 < H0 < 3.31; a flat triangle with H0 = 5 is mapped with σ = (3π/32)(2 − 1/5) = 0.530.
    Bulbous sections with σ above the upper bound (> 1.178 at H0 = 1) are clamped down. Sections whose breadth
    or draught is zero (the ends of a ship) are ``degenerate``: their coefficients are zero, never NaN.

    Args:
        breadth: waterline breadth(s) B [m], ≥ 0.
        draught: draught(s) T [m], ≥ 0.
        area_coefficient: sectional area coefficient(s) σ [-]; ignored for degenerate sections.

    Returns:
        :class:`LewisCoefficients`, arrays broadcast to one dimension.

    Raises:
        ValueError: on negative or non-finite breadth or draught, or a non-finite area coefficient of a
            non-degenerate section.
    """
    b, t, s = np.broadcast_arrays(*(np.atleast_1d(np.asarray(v, dtype=float)) for v in
                                    (breadth, draught, area_coefficient)))
    b, t, s = (np.array(v, dtype=float).ravel() for v in (b, t, s))
    if not (np.all(np.isfinite(b)) and np.all(np.isfinite(t))):
        raise ValueError("breadth and draught must be finite")
    if np.any(b < 0.0) or np.any(t < 0.0):
        raise ValueError("breadth and draught must be non-negative")
    degenerate = (b <= 0.0) | (t <= 0.0)
    ok = ~degenerate
    if not np.all(np.isfinite(s[ok])):
        raise ValueError("area coefficient must be finite for sections of non-zero breadth and draught")

    scale = np.zeros_like(b)
    a1 = np.zeros_like(b)
    a3 = np.zeros_like(b)
    sigma = np.zeros_like(b)
    adjusted = np.zeros(b.shape, dtype=bool)
    if np.any(ok):
        h0 = b[ok] / (2.0 * t[ok])
        lower, upper = lewis_area_coefficient_bounds(h0)
        s_ok = np.clip(s[ok], lower, upper)
        adjusted[ok] = s_ok != s[ok]
        r = (h0 - 1.0) / (h0 + 1.0)
        c1 = (3.0 + 4.0 * s_ok / math.pi) + (1.0 - 4.0 * s_ok / math.pi) * r * r
        # On the upper bound 9 − 2C1 = 0 exactly; guard the rounding.
        a3_ok = (-c1 + 3.0 + np.sqrt(np.maximum(9.0 - 2.0 * c1, 0.0))) / c1
        a1_ok = (1.0 + a3_ok) * r
        scale[ok] = b[ok] / (2.0 * (1.0 + a1_ok + a3_ok))
        a1[ok] = a1_ok
        a3[ok] = a3_ok
        sigma[ok] = s_ok
    return LewisCoefficients(scale, a1, a3, adjusted, degenerate, sigma, b, t)


def lewis_contour(lewis: LewisCoefficients, theta: ArrayLike) -> tuple[_Array, _Array]:
    """Points of the Lewis contours in the body frame (y to port, z up, origin in the waterline).

    ``y = M[(1 + a1) sin θ − a3 sin 3θ]``, ``z = −M[(1 − a1) cos θ + a3 cos 3θ]``; θ = 0 at the keel,
    θ = π/2 at the port waterline (θ < 0 gives the starboard side).

    Args:
        lewis: Lewis coefficients of n sections.
        theta: parameter values, shape (n_theta,).

    Returns:
        ``(y, z)``, each of shape (n_sections, n_theta) [m].
    """
    th = np.atleast_1d(np.asarray(theta, dtype=float))[None, :]
    m, a1, a3 = (np.asarray(v)[:, None] for v in (lewis.scale, lewis.a1, lewis.a3))
    y = m * ((1.0 + a1) * np.sin(th) - a3 * np.sin(3.0 * th))
    z = -m * ((1.0 - a1) * np.cos(th) + a3 * np.cos(3.0 * th))
    return y, z


# ---------------------------------------------------------------------------------------------------------------
# Infinite-frequency limits
# ---------------------------------------------------------------------------------------------------------------


class InfiniteFrequencyAddedMass(NamedTuple):
    """Added masses per unit length for ω → ∞, about the origin in the waterline (body convention).

    Attributes: ``a22`` [kg/m], ``a33`` [kg/m], ``a44`` [kg·m], ``a24`` [kg] (= a42), each (n_sections,).
    """

    a22: _Array
    a33: _Array
    a44: _Array
    a24: _Array


def infinite_frequency_added_mass(lewis: LewisCoefficients, rho: float = RHO_SEAWATER) -> InfiniteFrequencyAddedMass:
    """Closed-form ω → ∞ added masses of Lewis forms.

    For ``ω → ∞`` the free-surface condition becomes ``Φ = 0``; reflecting the section in the waterline gives a
    double body in unbounded fluid whose stream function on the unit circle of the ζ-plane is known. The
    section's added mass is half that of the double body, whose kinetic energy per unit velocity squared is
    ``(ρπ/2) Σ n |c_n|²`` for ``W = Σ c_n ζ^(−n)`` (conformal invariance of the Dirichlet integral; cf. Lewis
    1929, Tasai 1961, Journée & Massie 2001). Derived here:

    - heave (rigid translation of the double body; Lewis 1929):
      ``a33 = (ρπM²/2) [(1 + a1)² + 3 a3²]``;
    - sway (stream function ``|Y|`` on the double body; Fourier series summed in closed form here):
      ``a22 = (2ρM²/π) [(1 − a1)² + 2 a3 (1 − a1) + (19/3) a3²]``  (semicircle: ``2ρR²/π``);
    - roll about the origin (rigid rotation of the double body):
      ``a44 = ρπM⁴ [a1² (1 + a3)² + 2 a3²]``  (zero for a circle);
    - sway-roll coupling about the origin, body convention (port sway, port-side-up roll):
      ``a24 = −ρM³ [2 a1 (1 + a3)(2(1 − a1)/3 + 6 a3/5) + 4 a3 (2(1 − a1)/15 − 6 a3/7)]``.

    Degenerate sections give zeros. The numerical solution of :func:`lewis_section_coefficients` tends to these
    values (see the tests).

    Args:
        lewis: Lewis coefficients.
        rho: water density [kg/m³].

    Returns:
        :class:`InfiniteFrequencyAddedMass`.
    """
    m, a1, a3 = (np.asarray(v, dtype=float) for v in (lewis.scale, lewis.a1, lewis.a3))
    a33 = 0.5 * rho * math.pi * m**2 * ((1.0 + a1) ** 2 + 3.0 * a3**2)
    a22 = 2.0 * rho * m**2 / math.pi * ((1.0 - a1) ** 2 + 2.0 * a3 * (1.0 - a1) + 19.0 / 3.0 * a3**2)
    a44 = rho * math.pi * m**4 * (a1**2 * (1.0 + a3) ** 2 + 2.0 * a3**2)
    a24_plane = rho * m**3 * (2.0 * a1 * (1.0 + a3) * (2.0 * (1.0 - a1) / 3.0 + 6.0 * a3 / 5.0)
                              + 4.0 * a3 * (2.0 * (1.0 - a1) / 15.0 - 6.0 * a3 / 7.0))
    return InfiniteFrequencyAddedMass(a22, a33, a44, -a24_plane)
