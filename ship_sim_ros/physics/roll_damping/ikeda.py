"""Viscous roll damping by Ikeda's component method, its simplified regression, and a time-domain force model.

The roll damping of a ship is written as the sum of components with different physics (Ikeda, Himeno & Tanaka
1978, Report 405; Himeno 1981, Report 239):

    B44 = B_F + B_E + B_L + B_W + B_BKN + B_BKH,

friction (F), eddy making of the naked hull (E), hull lift at forward speed (L), wave making (W) and the bilge
keels' normal force (BKN) and the pressure they create on the hull (BKH). Every function here returns the
**equivalent linear** coefficient at the roll frequency ω, amplitude φ_a and ship speed U [N m s/rad]: the
coefficient B for which ``−B φ̇`` dissipates over one cycle of ``φ = φ_a sin ωt`` the energy that the real,
partly quadratic, moment does. A quadratic moment ``−B2 φ̇|φ̇|`` gives ``B = (8/3π) ω φ_a B2``.

Non-dimensional damping (Himeno 1981; references.md): ``B̂44 = B44/(ρ ∇ B²)·sqrt(B/2g)``, ``ω̂ = ω sqrt(B/2g)``.

Sign convention of OG
---------------------
``og`` is the vertical distance from the calm waterline O down to the roll axis G, **positive downwards**, as in
Ikeda's papers, Kawahara's Fortran and the ITTC procedure 7.5-02-07-04.5: ``og = T − KG``. A centre of gravity
above the waterline (the usual case for cargo ships) has ``og < 0``. In the body frame of docs/conventions.md
(z up, origin at G) the waterline is at ``z = og``. Every formula below is written for this convention:
e.g. the distance from G down to the keel is ``d − og`` and Kato's mean friction radius grows as ``−2 og``.

Components (zero speed first, then Ikeda's forward-speed factor)
---------------------------------------------------------------
- Friction (Kato 1958, as given by Himeno 1981; Tamiya's speed factor, Ikeda et al. 1978):
  ``B_F0 = 0.787 ρ S_f r_f² sqrt(ων) [1 + 0.00814 (r_f² φ_a² ω/ν)^0.386]``,
  ``S_f = L(1.7 d + C_b B)``, ``r_f = [(0.887 + 0.145 C_b) S_f/L − 2 og]/π``,
  ``B_F = B_F0 (1 + 4.1 U/(ωL))``. The laminar part alone is ``(4/3π) ρ S_f r_f³ φ_a ω C_f`` with Kato's
  ``C_f = 1.328 (3.22 r_f² φ_a²/(T_w ν))^(−1/2)``, ``T_w = 2π/ω``, identical to the 0.787 form.
- Eddy (Ikeda 1978, Report 403; Himeno 1981), per unit length of a section of draught d, breadth B,
  area coefficient σ, Lewis coefficients M, a1, a3 and bilge radius R:
  ``B'_E0 = (4/3π) ρ d⁴ ω φ_a C_R``,
  ``C_R = (r_max/d)² [(1 − f1 R/d)(1 − og/d − f1 R/d) + f2 (H0 − f1 R/d)²] C_P``,
  ``f1 = ½[1 + tanh 20(σ − 0.7)]``, ``f2 = ½[1 − cos πσ] − 1.5[1 − e^(−5(1−σ))] sin² πσ``,
  ``C_P = ½[0.87 e^(−γ) − 4 e^(−0.187γ) + 3]``,
  ``γ = √π f3 [r_max + (2M/H) sqrt(A² + B²)] / (2d (1 − og/d) sqrt(H0' σ'))``, ``f3 = 1 + 4 e^(−1.65·10⁵ (1−σ)²)``,
  ``H0' = H0/(1 − og/d)``, ``σ' = (σ − og/d)/(1 − og/d)``, and on the Lewis contour at the angle ψ of the
  largest radius (ψ1 = 0, the keel, or ψ2 = ½ arccos[a1(1 + a3)/(4a3)], the bilge):
  ``r_max = M sqrt{[(1 + a1) sin ψ − a3 sin 3ψ]² + [(1 − a1) cos ψ + a3 cos 3ψ]²}``,
  ``H = 1 + a1² + 9a3² + 2a1(1 − 3a3) cos 2ψ − 6a3 cos 4ψ``,
  ``A = −2a3 cos 5ψ + a1(1 − a3) cos 3ψ + [(6 − 3a1)a3² + (a1² − 3a1)a3 + a1²] cos ψ``,
  ``B = −2a3 sin 5ψ + a1(1 − a3) sin 3ψ + [(6 + 3a1)a3² + (3a1 + a1²)a3 + a1²] sin ψ``.
  Negative ``C_R`` (fine, flaring sections where the regression leaves its data) is set to zero.
  Speed factor (Ikeda, Himeno & Tanaka 1978, J. SNAJ 143): ``B_E/B_E0 = (0.04K)²/(1 + (0.04K)²)``, ``K = ωL/U``.
- Hull lift (Ikeda, Himeno & Tanaka 1978, J. SNAJ 143; ITTC 7.5-02-07-04.5 §2.2.2):
  ``B_L = (ρ/2) S U k_N l_0 l_R [1 − 1.4 og/l_R + 0.7 og²/(l_0 l_R)]``, ``S = L d``, ``l_0 = 0.3 d``,
  ``l_R = 0.5 d``, ``k_N = 2πd/L + κ(4.1 B/L − 0.045)`` with ``κ = 0`` (C_m ≤ 0.92), 0.1 (≤ 0.97), 0.3 (above).
  ``2πd/L`` is the slender-wing (Jones) lift slope of the hull and its mirror image.
- Wave (zero-speed ``B_W0`` from strip theory, summed over sections about G; Ikeda's speed factor, Himeno
  1981): ``B_W/B_W0 = ½{A2 + 1 + (A2 − 1) tanh[20(Ω − 0.3)] + (2A1 − A2 − 1) e^(−150(Ω − 0.25)²)}``,
  ``Ω = Uω/g``, ``ξ_d = ω² d/g``, ``A1 = 1 + ξ_d^(−1.2) e^(−2ξ_d)``, ``A2 = 0.5 + ξ_d^(−1) e^(−2ξ_d)``.
- Bilge keels, a pair of breadth b_BK, per unit length (Ikeda, Komatsu, Himeno & Tanaka 1976; Himeno 1981),
  with the distance from G to the bilge keel ``r_b = d sqrt{(H0 − 0.293 R/d)² + (1 − og/d − 0.293 R/d)²}``
  and the flow velocity factor at the bilge ``f = 1 + 0.3 e^(−160(1 − σ))``:
  normal force ``B'_N = (8/3π) ρ r_b³ b_BK ω φ_a f² C_D``, ``C_D = 22.5 b_BK/(π r_b φ_a f) + 2.4``;
  hull pressure ``B'_S = (4/3π) ρ r_b² d² ω φ_a f² (−A0 C_p⁻ + B0 C_p⁺)``, ``C_p⁺ = 1.2``,
  ``C_p⁻ = −22.5 b_BK/(π r_b φ_a f) − 1.2``, with the length of the negative-pressure region
  ``S0 = 0.3π f r_b φ_a + 1.95 b_BK`` and the integrals of the lever over it and over the positive region
  (m1 = R/d, m2 = og/d, m3 = 1 − m1 − m2, m4 = H0 − m1):
  ``m5 = [0.414 H0 + 0.0651 m1² − (0.382 H0 + 0.0106) m1]/[(H0 − 0.215 m1)(1 − 0.215 m1)]``,
  ``m6 = [0.414 H0 + 0.0651 m1² − (0.382 + 0.0106 H0) m1]/[(H0 − 0.215 m1)(1 − 0.215 m1)]``,
  ``m7 = S0/d − 0.25π m1`` and ``m8 = m7 + 0.414 m1`` if ``S0 > 0.25πR``, else ``m7 = 0``,
  ``m8 = 1.414 m1 (1 − cos(S0/R))``; ``A0 = (m3 + m4) m8 − m7²``,
  ``B0 = m4³/(3(H0 − 0.215 m1)) + (1 − m1)²(2m3 − m2)/(6(1 − 0.215 m1)) + m1(m3 m5 + m4 m6)``.
  Both are taken as independent of speed (Ikeda et al. 1978); the keels' own lift at speed is not included.

Some printed versions of these formulas carry typographic errors (Falzarano, Somayajula & Seah 2015, Ocean
Systems Engineering 5(2), 55-76, say so). Where versions differ the choice above is the dimensionally consistent
one (e.g. ``m7²`` and ``m4³``, all terms of A0 and B0 being squares of lengths over d²) and the one for which
the zero-speed limit holds (``B_W/B_W0 = 1`` at U = 0 needs ``tanh[20(Ω − 0.3)]``).

Simplified method
-----------------
:func:`simplified_ikeda` is the regression of Kawahara, Maekawa & Ikeda (2009), "A simple prediction formula of
roll damping of conventional cargo ships on the basis of Ikeda's method and its limitation" (STAB 2009; the
coefficients as in the authors' Fortran Roll_Damping.for of 2009-07-08). It is valid only inside the ranges
of references.md (Cb 0.5-0.85, B/d 2.5-4.5, OG/d −1.5-0.2, Cm 0.9-0.99, bBK/B 0.01-0.06, lBK/L 0.05-0.4,
ω̂ ≤ 1); outside them it raises :class:`OutOfRangeError` (a ``ValueError``) naming the parameter, unless
``strict=False``, which returns the extrapolated numbers with the offending parameters listed in
``SimplifiedIkedaResult.out_of_range``.

Full against simplified method: the wave component. For a hull inside every range (the parametric cargo hull
of the tests: L/B 6, B/d 4, C_b 0.706, C_m 0.977, OG/d −0.2, φ_a 10°, ω̂ 0.6) the viscous components of the two
methods agree (B̂ 0.00602 against 0.00601), but the strip-theory wave damping is 0.46 times the regression's
(B̂_W 0.00132 against 0.00290), so the totals differ by 18 %. This is a difference of method, not of scaling,
frequency or roll axis. Diagnosis (test_roll_damping_ikeda.py, "wave gap"):

- Both wave parts are, in OG, the quadratic ``B_W0(og) = B44_O − 2 og B24 + og² B22`` (or close to it). Its
  curvature, the sway term ``d² B22``, is what a wrong non-dimensionalisation, a wrong ω̂ or a wrong transfer
  to G would spoil, and it agrees: the least-squares curvature of the regression over OG/d ∈ [−1.5, 0.2] is
  1.05-1.13 times ``d² B̂22`` of the strip theory at ω̂ 0.5-1.0 on this hull, 0.80-1.25 on the KVLCC2 model
  (B/d 2.78, C_b 0.795) at ω̂ 0.4-1.0. A flipped sign of OG or of B24 would mirror the wave-free axis about the
  waterline; both methods put it above the waterline for this wide hull and at the waterline for the KVLCC2.
- What differs is the height of the wave-free roll axis ``og* = B24/B22`` (:func:`wave_free_roll_axis`): on
  this hull og*/d = −0.47 by strip theory and −0.67 for the regression (the OG/d of its minimum) at ω̂ 0.6
  (−0.53/−0.73 at ω̂ 0.4, −0.28/−0.55 at ω̂ 1.0). Measured from each method's own wave-free axis, the two wave
  dampings at OG/d = −0.2 agree within 15 % at ω̂ 0.4-1.0; at the same OG they differ by a factor 0.38-0.58.
- That height is a property of the section shapes, which the regression cannot see: for a Lewis section of
  H0 = B/2d = 2 at ω̂ 0.6, og*/d = −0.58 at σ = 0.98, −0.85 at σ = 0.9 and −1.18 at σ = 0.8, and the roll
  damping about O of a prismatic hull of such sections is B̂ = 0.0037, 0.0062 and 0.0092. The regression has no
  C_m in its wave part for G in the waterline (``AA1 = 1`` at OG = 0) and sees the ends only through C_b. The
  parametric hull's sections stay full (σ ≥ 0.84) to the ends; the hull series of Kawahara et al.
  (conventional cargo ships, generated by varying L, B, d, C_m and C_p of a parent) is not given in the sources
  found, but the same L, B, d and C_m with finer ends (end sections σ ≈ 0.6, C_b 0.744) bring the strip
  theory to 0.63-0.69 of the regression at OG = 0 and ω̂ 0.4-0.8, instead of 0.47-0.50. Alexandersson, Mao &
  Ringsberg (2021, Ships and Offshore Structures, doi:10.1080/17445302.2021.1907070) likewise found that the
  disagreement of the simplified and the original method comes from the regression's wave damping.

No number for the accuracy of the regression was found (Kawahara et al. deduce it from Ikeda's method on their
hull series and say in their abstract that it "can not be used for ships that have high position of the center
of gravity"). The tests therefore assert the agreement of the parts that do not depend on the section shapes
(the viscous components, the sway curvature, the side of the wave-free axis, the wave damping measured from
each method's own wave-free axis) and print the wave gap at equal OG.

Time domain
-----------
:class:`RollDampingForce` (``name = "roll_damping"``) is a force model of :mod:`.dynamics`: the roll moment
``K = −B(φ_a) p`` (amplitude-dependent equivalent linear damping, amplitude tracked from the recent roll history)
or ``K = −(B1 p + B2 p|p|)`` (fitted to the Ikeda curve, or given by the user). By default the wave component is
left out of the force model, because the radiation (memory) force of the simulation carries it (Koskinen 2012,
§4.1: the damping is divided into memory and viscous roll damping).
"""

from __future__ import annotations

import math
from collections import deque
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.optimize import nnls

from ..common.constants import GRAVITY, RHO_SEAWATER
from ..geometry.hull import Hull
from ..hydrodynamics.sections import lewis_coefficients, section_coefficients, transfer_roll_reference
from ..vessel.ship import BilgeKeel, Ship

__all__ = [
    "NU_SEAWATER",
    "SectionGeometry",
    "section_geometry_from_hull",
    "bilge_radius_estimate",
    "friction_damping",
    "eddy_damping_sections",
    "eddy_speed_factor",
    "eddy_damping",
    "lift_damping",
    "wave_speed_factor",
    "wave_damping",
    "strip_theory_sway_roll_damping",
    "wave_free_roll_axis",
    "strip_theory_wave_damping",
    "bilge_keel_damping_sections",
    "bilge_keel_damping",
    "RollDampingComponents",
    "IkedaRollDamping",
    "KAWAHARA_RANGES",
    "OutOfRangeError",
    "SimplifiedIkedaResult",
    "simplified_ikeda",
    "fit_quadratic_damping",
    "RollDampingForce",
]

_Array = NDArray[np.float64]

NU_SEAWATER = 1.19e-6
"""Kinematic viscosity of sea water at 15 °C [m²/s] (ITTC 7.5-02-01-03)."""

_KATO_LAMINAR = 4.0 / (3.0 * math.pi) * 1.328 * math.sqrt(2.0 * math.pi / 3.22)
"""Kato's laminar coefficient, 0.787 in Himeno (1981): ``(4/3π)·1.328·sqrt(2π/3.22)`` = 0.78732."""


def _nondimensional_factor(rho: float, volume: float, breadth: float, gravity: float) -> float:
    """``ρ ∇ B² sqrt(2g/B)``: B̂44 = B44 / this."""
    return rho * volume * breadth**2 * math.sqrt(2.0 * gravity / breadth)


def _check_motion(omega: float, phi_a: float, speed: float = 0.0) -> None:
    if not (math.isfinite(omega) and omega > 0.0):
        raise ValueError(f"roll frequency omega must be positive, found {omega!r}")
    if not (math.isfinite(phi_a) and phi_a >= 0.0):
        raise ValueError(f"roll amplitude phi_a must be >= 0 (radians), found {phi_a!r}")
    if not (math.isfinite(speed) and speed >= 0.0):
        raise ValueError(f"ship speed must be >= 0, found {speed!r}")


# ---------------------------------------------------------------------------------------------------------------
# Section geometry
# ---------------------------------------------------------------------------------------------------------------


def bilge_radius_estimate(breadth: ArrayLike, draught: ArrayLike, area_coefficient: ArrayLike) -> _Array:
    """Bilge radius of a rounded rectangular section with the given area coefficient.

    A rectangle ``B × d`` whose two bilge corners are rounded with radius R has the area
    ``B d − (2 − π/2) R²``, so (Ikeda's estimate, Himeno 1981; ITTC 7.5-02-07-04.5)

        R = 2d sqrt(H0 (σ − 1)/(π − 4)),   H0 = B/(2d),

    limited to ``R ≤ min(d, B/2)`` (a semicircle-like bilge). Sections with σ ≥ 1 have R = 0 (sharp or
    bulbous); degenerate sections (B or d zero) have R = 0.

    Args:
        breadth: waterline breadths B [m].
        draught: section draughts d [m].
        area_coefficient: σ = S/(B d) [-].

    Returns:
        Bilge radii [m], same shape as the broadcast inputs.
    """
    b, d, s = np.broadcast_arrays(*(np.asarray(v, dtype=float) for v in (breadth, draught, area_coefficient)))
    ok = (b > 0.0) & (d > 0.0)
    h0 = np.where(ok, b / np.where(ok, 2.0 * d, 1.0), 0.0)
    arg = np.clip(h0 * (s - 1.0) / (math.pi - 4.0), 0.0, None)
    radius = 2.0 * d * np.sqrt(arg)
    return np.where(ok, np.minimum(radius, np.minimum(d, 0.5 * b)), 0.0)


@dataclass(frozen=True)
class SectionGeometry:
    """Per-station geometry of the underwater hull, the input of the strip-wise Ikeda components.

    Attributes:
        x: (n,) increasing longitudinal positions [m] (hull frame: from the AP).
        breadth: (n,) waterline breadths B_s [m].
        draught: (n,) section draughts T_s from the local keel to the waterline [m].
        area_coefficient: (n,) σ_s = S_s/(B_s T_s) [-] (0 for dry or degenerate sections).
        bilge_radius: (n,) bilge radii R_s [m].
    """

    x: _Array
    breadth: _Array
    draught: _Array
    area_coefficient: _Array
    bilge_radius: _Array

    def __post_init__(self) -> None:
        arrays = [np.asarray(getattr(self, name), dtype=float).ravel() for name in
                  ("x", "breadth", "draught", "area_coefficient", "bilge_radius")]
        if len({a.size for a in arrays}) != 1 or arrays[0].size < 2:
            raise ValueError("section arrays must have the same length, at least 2")
        if np.any(np.diff(arrays[0]) <= 0.0):
            raise ValueError("section positions x must be strictly increasing")
        if any(np.any(~np.isfinite(a)) for a in arrays) or any(np.any(a < 0.0) for a in arrays[1:]):
            raise ValueError("section geometry must be finite, breadths, draughts, sigma and radii >= 0")
        for name, value in zip(("x", "breadth", "draught", "area_coefficient", "bilge_radius"), arrays):
            object.__setattr__(self, name, value)

    @classmethod
    def from_arrays(cls, x: ArrayLike, breadth: ArrayLike, draught: ArrayLike, area_coefficient: ArrayLike,
                    bilge_radius: ArrayLike | None = None) -> SectionGeometry:
        """Sections from arrays; the bilge radius defaults to :func:`bilge_radius_estimate`."""
        radius = bilge_radius_estimate(breadth, draught, area_coefficient) if bilge_radius is None else bilge_radius
        return cls(np.asarray(x, float), np.asarray(breadth, float), np.asarray(draught, float),
                   np.asarray(area_coefficient, float), np.asarray(radius, float))

    @property
    def area(self) -> _Array:
        """Sectional areas S_s = σ B T [m²]."""
        return self.area_coefficient * self.breadth * self.draught

    @property
    def volume(self) -> float:
        """Displaced volume ∇ = ∫ S dx (trapezoidal rule) [m³]."""
        return float(np.trapezoid(self.area, self.x))


def section_geometry_from_hull(hull: Hull, draught: float) -> SectionGeometry:
    """Section geometry of a hull floating upright at even keel with the waterline ``draught`` above the baseline.

    For every station: the waterline breadth ``B_s = 2 y(T)``, the local draught ``T_s = T − z_keel`` (z_keel the
    lowest point of the section, above the baseline where the keel rises aft), the area below the waterline by
    Green's theorem on the offsets polyline (:meth:`Hull.immersed_sections`), ``σ_s = S_s/(B_s T_s)`` and the
    bilge radius of a rounded section with that σ (:func:`bilge_radius_estimate`). Dry stations and those of
    zero breadth get zeros.

    Args:
        hull: the hull (hull frame: x from the AP, z up from the keel).
        draught: height of the waterline above the baseline [m].

    Returns:
        :class:`SectionGeometry` at the hull's stations.
    """
    if not (math.isfinite(draught) and draught > 0.0):
        raise ValueError(f"draught must be positive, found {draught!r}")
    immersed = hull.immersed_sections(draught)
    breadth, t_s = immersed.breadth, immersed.draught
    ok = (breadth > 0.0) & (t_s > 0.0)
    sigma = np.where(ok, immersed.area / np.where(ok, breadth * t_s, 1.0), 0.0)
    return SectionGeometry.from_arrays(hull.stations, breadth, t_s, sigma)


# ---------------------------------------------------------------------------------------------------------------
# Friction
# ---------------------------------------------------------------------------------------------------------------


def friction_damping(omega: float, phi_a: float, speed: float, *, length: float, breadth: float, draught: float,
                     block_coefficient: float, og: float, rho: float = RHO_SEAWATER, nu: float = NU_SEAWATER,
                     turbulent: bool = True, wetted_surface: float | None = None,
                     radius: float | None = None) -> float:
    """Frictional roll damping by Kato's formula with Tamiya's speed factor [N m s/rad].

    ``B_F = 0.787 ρ S_f r_f² sqrt(ων) [1 + 0.00814 (r_f² φ_a² ω/ν)^0.386] (1 + 4.1 U/(ωL))`` (Kato 1958; Himeno
    1981; Ikeda, Himeno & Tanaka 1978; 0.787 is ``(4/3π)·1.328·sqrt(2π/3.22)``, used unrounded),
    ``S_f = L(1.7d + C_b B)``,
    ``r_f = [(0.887 + 0.145 C_b) S_f/L − 2 og]/π`` (og positive downwards, module docstring). Without the
    turbulent bracket (``turbulent=False``) this is Kato's laminar ``(4/3π) ρ S_f r_f³ φ_a ω C_f``,
    ``C_f = 1.328 (3.22 r_f² φ_a²/(T_w ν))^(−1/2)``, the form Kawahara et al. (2009) use.

    Args:
        omega: roll frequency [rad/s].
        phi_a: roll amplitude [rad].
        speed: ship speed U [m/s].
        length, breadth, draught: L, B, d [m].
        block_coefficient: C_b [-].
        og: waterline to roll axis, positive downwards [m].
        rho, nu: water density [kg/m³] and kinematic viscosity [m²/s].
        turbulent: include Kato's turbulent correction.
        wetted_surface: replaces Kato's estimate of S_f [m²].
        radius: replaces Kato's estimate of r_f [m].

    Returns:
        Equivalent linear friction damping [N m s/rad].
    """
    _check_motion(omega, phi_a, speed)
    s_f = length * (1.7 * draught + block_coefficient * breadth) if wetted_surface is None else wetted_surface
    r_f = ((0.887 + 0.145 * block_coefficient) * s_f / length - 2.0 * og) / math.pi if radius is None else radius
    if r_f <= 0.0:
        raise ValueError(f"friction radius r_f = {r_f:.4g} m is not positive; check the sign of og (positive down)")
    base = _KATO_LAMINAR * rho * s_f * r_f**2 * math.sqrt(omega * nu)
    if turbulent:
        base *= 1.0 + 0.00814 * (r_f**2 * phi_a**2 * omega / nu) ** 0.386
    return base * (1.0 + 4.1 * speed / (omega * length))


# ---------------------------------------------------------------------------------------------------------------
# Eddy
# ---------------------------------------------------------------------------------------------------------------


def _lewis_radius(m: _Array, a1: _Array, a3: _Array, psi: _Array) -> _Array:
    return m * np.sqrt(((1.0 + a1) * np.sin(psi) - a3 * np.sin(3.0 * psi)) ** 2
                       + ((1.0 - a1) * np.cos(psi) + a3 * np.cos(3.0 * psi)) ** 2)


def eddy_damping_sections(omega: float, phi_a: float, *, breadth: ArrayLike, draught: ArrayLike,
                          area_coefficient: ArrayLike, og: float, bilge_radius: ArrayLike | None = None,
                          rho: float = RHO_SEAWATER) -> _Array:
    """Zero-speed eddy-making roll damping per unit length of sections [N m s/rad per m] (Ikeda 1978).

    ``B'_E0 = (4/3π) ρ d⁴ ω φ_a C_R`` with Ikeda's ``C_R`` on the Lewis form of each section (module docstring;
    Himeno 1981). Degenerate sections (B or d zero) give zero.

    Checked against Ikeda (1978, Report 00403, J. SNAJ 142): the particulars of his two-dimensional models
    (Table 1) and his figures of B* against φ_a, as digitised by Alexandersson (2021, Mendeley Data
    doi:10.17632/p3r9nmtvyj.1; test/data/ikeda/ikeda1978_eddy_sections.csv). For the models whose bilge radius
    is given (A-D: B/d 2.5, σ 1-0.988, R 0-3 cm) or does not enter (J-L, σ < 0.7) the eddy damping is within
    25 % of the published one at every point (0.78-1.19 of it), 1 % low on average (test_roll_damping_ikeda.py).

    Args:
        omega: roll frequency [rad/s].
        phi_a: roll amplitude [rad].
        breadth, draught, area_coefficient: per-section B_s [m], T_s [m], σ_s [-].
        og: waterline to roll axis, positive downwards [m] (the same for all sections).
        bilge_radius: per-section R_s [m]; default :func:`bilge_radius_estimate`.
        rho: water density [kg/m³].

    Returns:
        (n,) damping per unit length.

    Raises:
        ValueError: if the roll axis lies at or below the keel of a wetted section (``og ≥ T_s``).
    """
    _check_motion(omega, phi_a)
    lewis = lewis_coefficients(breadth, draught, area_coefficient)
    b, d = lewis.breadth, lewis.draught
    sigma = np.broadcast_to(np.asarray(area_coefficient, dtype=float), b.shape).astype(float)
    radius = bilge_radius_estimate(b, d, sigma) if bilge_radius is None else \
        np.broadcast_to(np.asarray(bilge_radius, dtype=float), b.shape).astype(float)
    out = np.zeros_like(b)
    ok = ~lewis.degenerate
    if not np.any(ok):
        return out
    b, d, sigma, radius = b[ok], d[ok], sigma[ok], radius[ok]
    m, a1, a3 = lewis.scale[ok], lewis.a1[ok], lewis.a3[ok]
    ogd = og / d
    one = 1.0 - ogd
    if np.any(one <= 0.0):
        raise ValueError(f"roll axis og = {og:.4g} m (positive down) lies below the keel of a section "
                         f"(draught {float(d[one <= 0.0].min()):.4g} m): Ikeda's eddy formula does not apply")
    h0 = b / (2.0 * d)
    f1 = 0.5 * (1.0 + np.tanh(20.0 * (sigma - 0.7)))
    f2 = (0.5 * (1.0 - np.cos(math.pi * sigma))
          - 1.5 * (1.0 - np.exp(-5.0 * (1.0 - sigma))) * np.sin(math.pi * sigma) ** 2)
    f3 = 1.0 + 4.0 * np.exp(-1.65e5 * (1.0 - sigma) ** 2)
    # Angle of the largest radius on the Lewis contour: the keel (ψ1 = 0) or the bilge (ψ2), Ikeda's choice.
    with np.errstate(divide="ignore", invalid="ignore"):
        c2 = np.where(a3 != 0.0, a1 * (1.0 + a3) / (4.0 * np.where(a3 != 0.0, a3, 1.0)), 2.0)
    has_psi2 = np.abs(c2) <= 1.0
    psi2 = np.where(has_psi2, 0.5 * np.arccos(np.clip(c2, -1.0, 1.0)), 0.0)
    r1 = _lewis_radius(m, a1, a3, np.zeros_like(m))
    r2 = _lewis_radius(m, a1, a3, psi2)
    psi = np.where(has_psi2 & (r2 > r1), psi2, 0.0)
    r_max = _lewis_radius(m, a1, a3, psi)
    h = 1.0 + a1**2 + 9.0 * a3**2 + 2.0 * a1 * (1.0 - 3.0 * a3) * np.cos(2.0 * psi) - 6.0 * a3 * np.cos(4.0 * psi)
    big_a = (-2.0 * a3 * np.cos(5.0 * psi) + a1 * (1.0 - a3) * np.cos(3.0 * psi)
             + ((6.0 - 3.0 * a1) * a3**2 + (a1**2 - 3.0 * a1) * a3 + a1**2) * np.cos(psi))
    big_b = (-2.0 * a3 * np.sin(5.0 * psi) + a1 * (1.0 - a3) * np.sin(3.0 * psi)
             + ((6.0 + 3.0 * a1) * a3**2 + (3.0 * a1 + a1**2) * a3 + a1**2) * np.sin(psi))
    h0p = h0 / one
    sigp = np.clip((sigma - ogd) / one, 1e-9, None)
    # H = |dz/dζ|²/M² vanishes where the Lewis contour has a cusp (a section at the bound of the Lewis range, to
    # which lewis_coefficients clamps σ, e.g. a V section with its cusp at the keel, ψ = 0). The velocity there,
    # and so γ, is unbounded: C_P takes its sharp-corner limit 1.5 instead of the 0/0 of the formula.
    cusp = h <= 1e-9
    with np.errstate(divide="ignore", invalid="ignore"):
        gamma = (math.sqrt(math.pi) * f3 * (r_max + 2.0 * m / np.where(cusp, 1.0, h) * np.sqrt(big_a**2 + big_b**2))
                 / (2.0 * d * one * np.sqrt(h0p * sigp)))
    gamma = np.where(cusp, np.inf, gamma)
    c_p = 0.5 * (0.87 * np.exp(-gamma) - 4.0 * np.exp(-0.187 * gamma) + 3.0)
    rd = f1 * radius / d
    c_r = (r_max / d) ** 2 * ((1.0 - rd) * (1.0 - ogd - rd) + f2 * (h0 - rd) ** 2) * c_p
    out[ok] = 4.0 / (3.0 * math.pi) * rho * d**4 * omega * phi_a * np.clip(c_r, 0.0, None)
    return out


def eddy_speed_factor(omega: float, speed: float, length: float) -> float:
    """Ikeda's forward-speed factor of the eddy damping, ``(0.04K)²/(1 + (0.04K)²)``, ``K = ωL/U`` (1 at U = 0)."""
    if speed <= 0.0:
        return 1.0
    k = 0.04 * omega * length / speed
    return k * k / (1.0 + k * k)


def eddy_damping(omega: float, phi_a: float, speed: float, sections: SectionGeometry, *, og: float, length: float,
                 rho: float = RHO_SEAWATER) -> float:
    """Eddy damping of the naked hull [N m s/rad]: ``∫ B'_E0 dx`` times :func:`eddy_speed_factor`."""
    _check_motion(omega, phi_a, speed)
    per_length = eddy_damping_sections(omega, phi_a, breadth=sections.breadth, draught=sections.draught,
                                       area_coefficient=sections.area_coefficient, og=og,
                                       bilge_radius=sections.bilge_radius, rho=rho)
    return float(np.trapezoid(per_length, sections.x)) * eddy_speed_factor(omega, speed, length)


# ---------------------------------------------------------------------------------------------------------------
# Lift
# ---------------------------------------------------------------------------------------------------------------


def lift_damping(speed: float, *, length: float, breadth: float, draught: float, midship_coefficient: float,
                 og: float, rho: float = RHO_SEAWATER) -> float:
    """Hull-lift roll damping at forward speed [N m s/rad] (Ikeda, Himeno & Tanaka 1978, J. SNAJ 143).

    ``B_L = (ρ/2) L d U k_N l_0 l_R [1 − 1.4 og/l_R + 0.7 og²/(l_0 l_R)]``, ``l_0 = 0.3 d``, ``l_R = 0.5 d``,
    ``k_N = 2πd/L + κ(4.1 B/L − 0.045)``, κ = 0, 0.1, 0.3 for C_m ≤ 0.92, ≤ 0.97, above (ITTC 7.5-02-07-04.5
    §2.2.2). Independent of ω and φ_a; zero at U = 0.
    """
    if not (math.isfinite(speed) and speed >= 0.0):
        raise ValueError(f"ship speed must be >= 0, found {speed!r}")
    kappa = 0.0 if midship_coefficient <= 0.92 else (0.1 if midship_coefficient <= 0.97 else 0.3)
    k_n = 2.0 * math.pi * draught / length + kappa * (4.1 * breadth / length - 0.045)
    l0, lr = 0.3 * draught, 0.5 * draught
    bracket = 1.0 - 1.4 * og / lr + 0.7 * og**2 / (l0 * lr)
    return 0.5 * rho * length * draught * speed * k_n * l0 * lr * bracket


# ---------------------------------------------------------------------------------------------------------------
# Wave
# ---------------------------------------------------------------------------------------------------------------


def wave_speed_factor(omega: float, speed: float, draught: float, gravity: float = GRAVITY) -> float:
    """Ikeda's forward-speed factor ``B_W/B_W0`` of the wave damping (Himeno 1981; module docstring).

    Exactly 1 at U = 0: the fitted expression itself gives ``1 + O(e^(−6) (A1 + A2))`` there, because
    ``tanh(−6) ≠ −1`` and ``e^(−150·0.25²) ≠ 0`` (a 0.03 % excess at ω̂ = 0.6, d/B = 1/4), which the zero-speed
    methods (Kawahara et al. 2009) do not apply either.
    """
    if not (math.isfinite(omega) and omega > 0.0):
        raise ValueError(f"roll frequency omega must be positive, found {omega!r}")
    if speed <= 0.0:
        return 1.0
    big_omega = speed * omega / gravity
    xi = omega**2 * draught / gravity
    a1 = 1.0 + xi**-1.2 * math.exp(-2.0 * xi)
    a2 = 0.5 + xi**-1.0 * math.exp(-2.0 * xi)
    return 0.5 * (a2 + 1.0 + (a2 - 1.0) * math.tanh(20.0 * (big_omega - 0.3))
                  + (2.0 * a1 - a2 - 1.0) * math.exp(-150.0 * (big_omega - 0.25) ** 2))


def wave_damping(omega: float, speed: float, zero_speed_damping: float, *, draught: float,
                 gravity: float = GRAVITY) -> float:
    """Wave roll damping at speed [N m s/rad]: the strip-theory ``B_W0`` times :func:`wave_speed_factor`."""
    return zero_speed_damping * wave_speed_factor(omega, speed, draught, gravity)


def strip_theory_sway_roll_damping(omega: float, sections: SectionGeometry, *, rho: float = RHO_SEAWATER,
                                   gravity: float = GRAVITY) -> tuple[float, float, float]:
    """Zero-speed sway, sway-roll and roll radiation damping of the hull by strip theory, about the waterline O.

    The Ursell-Tasai coefficients of the Lewis sections (:func:`.sections.section_coefficients`, body convention
    of docs/conventions.md: y port, z up) integrated along the hull by the trapezoidal rule; dry sections give
    zero.

    Returns:
        ``(B22 [N s/m], B24 [N s/rad], B44 [N m s/rad])``, roll and coupling about O.
    """
    ok = (sections.breadth > 0.0) & (sections.draught > 0.0)
    coeff = section_coefficients(sections.breadth, sections.draught, np.where(ok, sections.area_coefficient, 1.0),
                                 np.array([omega]), rho=rho, gravity=gravity)
    b22, b24, b44 = (float(np.trapezoid(np.where(ok, c[:, 0], 0.0), sections.x))
                     for c in (coeff.b22, coeff.b24, coeff.b44))
    return b22, b24, b44


def wave_free_roll_axis(omega: float, sections: SectionGeometry, *, rho: float = RHO_SEAWATER,
                        gravity: float = GRAVITY) -> float:
    """The ``og`` (positive down) of the roll axis about which the strip-theory wave damping is smallest [m].

    About an axis at ``og`` the wave damping is the quadratic
    ``B_W0(og) = B44_O − 2 og B24 + og² B22`` (:func:`.sections.transfer_roll_reference` with ``z = −og``),
    smallest at ``og* = B24/B22``. Its minimum, ``B44_O − B24²/B22 ≥ 0``, is zero only if every section has the
    same wave-free axis. Wide sections have it above the waterline (``og* < 0``): Lewis sections of σ = 0.98
    from H0 = B/2d ≈ 1.4 up, of σ = 0.8 from H0 ≈ 1.0 (ω̂ 0.4-1.0), so raising G towards it reduces the wave
    damping.
    """
    b22, b24, _ = strip_theory_sway_roll_damping(omega, sections, rho=rho, gravity=gravity)
    if not b22 > 0.0:
        raise ValueError("the hull radiates no sway waves at this frequency: no wave-free roll axis")
    return b24 / b22


def strip_theory_wave_damping(omega: float, sections: SectionGeometry, *, og: float, rho: float = RHO_SEAWATER,
                              gravity: float = GRAVITY) -> float:
    """Zero-speed wave (radiation) roll damping about G by strip theory [N m s/rad].

    Ursell-Tasai coefficients of the Lewis sections (:func:`.sections.section_coefficients`) moved from the
    waterline to G, which is at ``z = −og`` above the waterline (:func:`.sections.transfer_roll_reference`:
    ``b44_G = b44_O + 2 z b24_O + z² b22``), and summed along the hull (trapezoidal rule):
    ``B_W0 = B44_O − 2 og B24 + og² B22`` (:func:`strip_theory_sway_roll_damping`).

    Against the simplified method (Kawahara et al. 2009), a regression of Ikeda's method whose wave part comes
    from the same sectional theory, the sway term ``og² B22`` agrees (the curvature of the regression in OG/d
    is within 30 % of ``d² B22`` for the test hulls inside its range, at ω̂ 0.4-1.0), but the height of the
    wave-free roll axis (:func:`wave_free_roll_axis`) depends on the section shapes, which the regression does
    not see: its wave part has no C_m at all for G in the waterline. See the module docstring, "Simplified
    method", for the numbers.
    """
    b22, b24, b44 = strip_theory_sway_roll_damping(omega, sections, rho=rho, gravity=gravity)
    _, b44_g = transfer_roll_reference(b22, b24, b44, -og)
    return float(b44_g)


# ---------------------------------------------------------------------------------------------------------------
# Bilge keels
# ---------------------------------------------------------------------------------------------------------------


def bilge_keel_damping_sections(omega: float, phi_a: float, *, breadth: ArrayLike, draught: ArrayLike,
                                area_coefficient: ArrayLike, og: float, keel_breadth: float,
                                bilge_radius: ArrayLike | None = None,
                                rho: float = RHO_SEAWATER) -> tuple[_Array, _Array]:
    """Bilge-keel roll damping per unit length of a keel pair [N m s/rad per m] (Ikeda et al. 1976).

    Normal force ``B'_N = (8/3π) ρ r_b³ b_BK ω φ_a f² C_D`` and hull pressure
    ``B'_S = (4/3π) ρ r_b² d² ω φ_a f² (−A0 C_p⁻ + B0 C_p⁺)`` with the quantities of the module docstring
    (Himeno 1981). ``B'_N`` is the equivalent linearisation ``(8/3π) ω φ_a`` of the quadratic
    moment ``2 × ½ ρ C_D b_BK (f r_b φ̇)|f r_b φ̇| r_b`` of two keels. Degenerate sections give zero.

    Checked (test_roll_damping_ikeda.py) against the bilge-keel regression of Kawahara, Maekawa & Ikeda (2009),
    fitted to Ikeda's normal-force plus hull-pressure components: the sum, integrated over the keels of a cargo
    hull inside the regression's range, is within 5 % at φ_a 10°, b_BK/B 0.025, within 20 % over φ_a 5°-20° and
    b_BK/B 0.015-0.04, and within 10 % (measured 2-7 %) over OG/d −1.5 to 0. No published figure or worked
    example of the two parts separately (Ikeda, Komatsu, Himeno & Tanaka) was found in a digitised form.

    Returns:
        ``(normal, pressure)``, each (n,).
    """
    _check_motion(omega, phi_a)
    b, d, s = np.broadcast_arrays(*(np.atleast_1d(np.asarray(v, dtype=float)) for v in
                                    (breadth, draught, area_coefficient)))
    radius = bilge_radius_estimate(b, d, s) if bilge_radius is None else \
        np.broadcast_to(np.asarray(bilge_radius, dtype=float), b.shape).astype(float)
    normal = np.zeros(b.shape)
    pressure = np.zeros(b.shape)
    ok = (b > 0.0) & (d > 0.0)
    if keel_breadth <= 0.0 or phi_a <= 0.0 or not np.any(ok):
        return normal, pressure
    b, d, s, radius = b[ok], d[ok], s[ok], radius[ok]
    h0 = b / (2.0 * d)
    m1 = radius / d
    m2 = og / d
    r_b = d * np.sqrt((h0 - 0.293 * m1) ** 2 + (1.0 - m2 - 0.293 * m1) ** 2)
    f = 1.0 + 0.3 * np.exp(-160.0 * (1.0 - np.minimum(s, 1.0)))
    kc_term = 22.5 * keel_breadth / (math.pi * r_b * phi_a * f)
    c_d = kc_term + 2.4
    normal[ok] = 8.0 / (3.0 * math.pi) * rho * r_b**3 * keel_breadth * omega * phi_a * f**2 * c_d
    s0 = 0.3 * math.pi * f * r_b * phi_a + 1.95 * keel_breadth
    m3 = 1.0 - m1 - m2
    m4 = h0 - m1
    den = (h0 - 0.215 * m1) * (1.0 - 0.215 * m1)
    m5 = (0.414 * h0 + 0.0651 * m1**2 - (0.382 * h0 + 0.0106) * m1) / den
    m6 = (0.414 * h0 + 0.0651 * m1**2 - (0.382 + 0.0106 * h0) * m1) / den
    beyond = s0 > 0.25 * math.pi * radius
    m7 = np.where(beyond, s0 / d - 0.25 * math.pi * m1, 0.0)
    with np.errstate(divide="ignore", invalid="ignore"):
        arc = np.where(beyond, 0.0, 1.414 * m1 * (1.0 - np.cos(s0 / np.where(radius > 0.0, radius, 1.0))))
    m8 = np.where(beyond, m7 + 0.414 * m1, arc)
    a0 = (m3 + m4) * m8 - m7**2
    b0 = (m4**3 / (3.0 * (h0 - 0.215 * m1)) + (1.0 - m1) ** 2 * (2.0 * m3 - m2) / (6.0 * (1.0 - 0.215 * m1))
          + m1 * (m3 * m5 + m4 * m6))
    c_p_minus = -kc_term - 1.2
    c_p_plus = 1.2
    pressure[ok] = (4.0 / (3.0 * math.pi) * rho * r_b**2 * d**2 * omega * phi_a * f**2
                    * (-a0 * c_p_minus + b0 * c_p_plus))
    return normal, pressure


def bilge_keel_damping(omega: float, phi_a: float, sections: SectionGeometry, keels: Sequence[BilgeKeel], *,
                       og: float, rho: float = RHO_SEAWATER, n_points: int = 64) -> tuple[float, float]:
    """Bilge-keel damping of the ship [N m s/rad], ``(normal, pressure)``.

    For each keel pair the per-length values of :func:`bilge_keel_damping_sections` are interpolated from the
    stations onto ``n_points`` points over the keel's extent ``[x_start, x_start + length]`` (hull frame) and
    integrated by the trapezoidal rule. Taken as independent of speed (Ikeda et al. 1978).
    """
    normal = 0.0
    pressure = 0.0
    for keel in keels:
        n_s, p_s = bilge_keel_damping_sections(omega, phi_a, breadth=sections.breadth, draught=sections.draught,
                                               area_coefficient=sections.area_coefficient, og=og,
                                               keel_breadth=keel.breadth, bilge_radius=sections.bilge_radius,
                                               rho=rho)
        xs = np.linspace(keel.x_start, keel.x_start + keel.length, n_points)
        normal += float(np.trapezoid(np.interp(xs, sections.x, n_s, left=0.0, right=0.0), xs))
        pressure += float(np.trapezoid(np.interp(xs, sections.x, p_s, left=0.0, right=0.0), xs))
    return normal, pressure


# ---------------------------------------------------------------------------------------------------------------
# The ship
# ---------------------------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class RollDampingComponents:
    """Equivalent linear roll damping components at (ω, φ_a, U) [N m s/rad].

    Attributes:
        omega, amplitude, speed: the motion [rad/s], [rad], [m/s].
        friction, eddy, lift, wave, bilge_keel_normal, bilge_keel_pressure: the components.
        scale: ``ρ ∇ B² sqrt(2g/B)``; ``B̂ = B/scale``.
    """

    omega: float
    amplitude: float
    speed: float
    friction: float
    eddy: float
    lift: float
    wave: float
    bilge_keel_normal: float
    bilge_keel_pressure: float
    scale: float

    @property
    def bilge_keel(self) -> float:
        return self.bilge_keel_normal + self.bilge_keel_pressure

    @property
    def viscous(self) -> float:
        """All components but the wave damping (the part a radiation model does not carry)."""
        return self.friction + self.eddy + self.lift + self.bilge_keel

    @property
    def total(self) -> float:
        return self.viscous + self.wave

    def nondimensional(self) -> dict[str, float]:
        """``B̂ = B/(ρ∇B²)·sqrt(B/2g)`` of every component and of the total."""
        names = ("friction", "eddy", "lift", "wave", "bilge_keel_normal", "bilge_keel_pressure", "bilge_keel",
                 "viscous", "total")
        return {name: getattr(self, name) / self.scale for name in names}


class IkedaRollDamping:
    """Ikeda's roll damping of one ship: the geometry, and every component at (ω, φ_a, U).

    Args:
        sections: per-station underwater geometry (:func:`section_geometry_from_hull`).
        og: waterline to roll axis G, positive downwards (``T − KG``) [m].
        length: L_pp [m] (default: the length of the wetted stations).
        breadth: B [m] (default: the largest section breadth).
        draught: d [m] (default: the largest section draught).
        bilge_keels: keel pairs (hull frame x).
        rho, nu, gravity: water density, kinematic viscosity, gravity.
        zero_speed_wave_damping: ``B_W0(ω)`` [N m s/rad] about G; default strip theory on the sections
            (:func:`strip_theory_wave_damping`, cached per ω).
        turbulent_friction: include Kato's turbulent correction.
    """

    def __init__(self, sections: SectionGeometry, *, og: float, length: float | None = None,
                 breadth: float | None = None, draught: float | None = None,
                 bilge_keels: Sequence[BilgeKeel] = (), rho: float = RHO_SEAWATER, nu: float = NU_SEAWATER,
                 gravity: float = GRAVITY, zero_speed_wave_damping: Callable[[float], float] | None = None,
                 turbulent_friction: bool = True) -> None:
        self.sections = sections
        self.og = float(og)
        wet = (sections.breadth > 0.0) & (sections.draught > 0.0)
        if not np.any(wet):
            raise ValueError("no wetted sections")
        xs = sections.x[wet]
        self.length = float(xs[-1] - xs[0]) if length is None else float(length)
        self.breadth = float(sections.breadth.max()) if breadth is None else float(breadth)
        self.draught = float(sections.draught.max()) if draught is None else float(draught)
        self.bilge_keels = tuple(bilge_keels)
        self.rho, self.nu, self.gravity = float(rho), float(nu), float(gravity)
        self.turbulent_friction = turbulent_friction
        self._wave = zero_speed_wave_damping
        self._wave_cache: dict[float, float] = {}
        self.volume = sections.volume
        self.block_coefficient = self.volume / (self.length * self.breadth * self.draught)
        self.midship_coefficient = float(sections.area.max() / (self.breadth * self.draught))

    @classmethod
    def from_ship(cls, ship: Ship, draught: float | None = None, **kwargs: Any) -> IkedaRollDamping:
        """The Ikeda model of a :class:`Ship` upright at even keel (default: its design draught).

        ``og = T − KG`` (positive downwards), L = ``ship.length``, the bilge keels of the ship, its water density
        and gravity. Other keyword arguments go to the constructor.
        """
        t = ship.draught if draught is None else float(draught)
        sections = section_geometry_from_hull(ship.hull, t)
        kwargs.setdefault("bilge_keels", ship.bilge_keels)
        kwargs.setdefault("rho", ship.rho)
        kwargs.setdefault("gravity", ship.gravity)
        kwargs.setdefault("length", ship.length)
        return cls(sections, og=t - ship.mass.kg, **kwargs)

    @property
    def nondimensional_scale(self) -> float:
        """``ρ ∇ B² sqrt(2g/B)`` [N m s/rad]: B̂44 = B44 / this."""
        return _nondimensional_factor(self.rho, self.volume, self.breadth, self.gravity)

    def zero_speed_wave(self, omega: float) -> float:
        """``B_W0(ω)`` about G [N m s/rad]."""
        if self._wave is not None:
            return float(self._wave(omega))
        key = float(omega)
        if key not in self._wave_cache:
            self._wave_cache[key] = strip_theory_wave_damping(key, self.sections, og=self.og, rho=self.rho,
                                                              gravity=self.gravity)
        return self._wave_cache[key]

    def components(self, omega: float, phi_a: float, speed: float = 0.0, *,
                   include_wave: bool = True) -> RollDampingComponents:
        """All components at roll frequency ω [rad/s], amplitude φ_a [rad] and speed U [m/s]."""
        _check_motion(omega, phi_a, speed)
        friction = friction_damping(omega, phi_a, speed, length=self.length, breadth=self.breadth,
                                    draught=self.draught, block_coefficient=self.block_coefficient, og=self.og,
                                    rho=self.rho, nu=self.nu, turbulent=self.turbulent_friction)
        eddy = eddy_damping(omega, phi_a, speed, self.sections, og=self.og, length=self.length, rho=self.rho)
        lift = lift_damping(speed, length=self.length, breadth=self.breadth, draught=self.draught,
                            midship_coefficient=self.midship_coefficient, og=self.og, rho=self.rho)
        wave = wave_damping(omega, speed, self.zero_speed_wave(omega), draught=self.draught,
                            gravity=self.gravity) if include_wave else 0.0
        normal, pressure = bilge_keel_damping(omega, phi_a, self.sections, self.bilge_keels, og=self.og, rho=self.rho)
        return RollDampingComponents(omega=omega, amplitude=phi_a, speed=speed, friction=friction, eddy=eddy,
                                     lift=lift, wave=wave, bilge_keel_normal=normal, bilge_keel_pressure=pressure,
                                     scale=self.nondimensional_scale)

    def total(self, omega: float, phi_a: float, speed: float = 0.0, *, include_wave: bool = True) -> float:
        """Total equivalent linear damping [N m s/rad]."""
        return self.components(omega, phi_a, speed, include_wave=include_wave).total

    def equivalent_linear_curve(self, omega: float, amplitudes: ArrayLike, speed: float = 0.0, *,
                                include_wave: bool = True) -> _Array:
        """``B_eq(φ_a)`` at the given amplitudes [rad] [N m s/rad]."""
        return np.array([self.total(omega, float(a), speed, include_wave=include_wave)
                         for a in np.atleast_1d(np.asarray(amplitudes, dtype=float))])

    def simplified(self, omega: float, phi_a: float, speed: float = 0.0, *, strict: bool = True,
                   turbulent_friction: bool | None = None) -> SimplifiedIkedaResult:
        """Kawahara et al. (2009) with this ship's principal particulars (first bilge keel pair, total length)."""
        keel_length = sum(k.length for k in self.bilge_keels)
        keel_breadth = self.bilge_keels[0].breadth if self.bilge_keels else 0.0
        return simplified_ikeda(length=self.length, breadth=self.breadth, draught=self.draught,
                                block_coefficient=self.block_coefficient,
                                midship_coefficient=self.midship_coefficient, og=self.og, phi_a=phi_a,
                                omega=omega, bilge_keel_breadth=keel_breadth, bilge_keel_length=keel_length,
                                speed=speed, rho=self.rho, nu=self.nu, gravity=self.gravity, strict=strict,
                                volume=self.volume,
                                turbulent_friction=self.turbulent_friction if turbulent_friction is None
                                else turbulent_friction)


# ---------------------------------------------------------------------------------------------------------------
# Simplified method (Kawahara, Maekawa & Ikeda 2009)
# ---------------------------------------------------------------------------------------------------------------

KAWAHARA_RANGES: dict[str, tuple[float, float]] = {
    "Cb": (0.5, 0.85),
    "B/d": (2.5, 4.5),
    "OG/d": (-1.5, 0.2),
    "Cm": (0.9, 0.99),
    "bBK/B": (0.01, 0.06),
    "lBK/L": (0.05, 0.4),
    "omega_hat": (0.0, 1.0),
}
"""Validity ranges of the simplified method (Kawahara et al. 2009; references.md). OG/d positive downwards."""


class OutOfRangeError(ValueError):
    """A parameter of the simplified method is outside its published range."""


@dataclass(frozen=True)
class SimplifiedIkedaResult:
    """Non-dimensional components B̂ of the simplified method, their sum, and the dimensional total.

    ``out_of_range`` lists ``"name = value outside (lo, hi)"`` for every parameter outside
    :data:`KAWAHARA_RANGES` (empty inside them; only possible with ``strict=False``).
    """

    friction: float
    wave: float
    eddy: float
    bilge_keel: float
    lift: float
    scale: float
    out_of_range: tuple[str, ...] = field(default_factory=tuple)

    @property
    def total(self) -> float:
        """B̂44."""
        return self.friction + self.wave + self.eddy + self.bilge_keel + self.lift

    @property
    def dimensional_total(self) -> float:
        """B44 [N m s/rad]."""
        return self.total * self.scale


# Wave component of the paper: coefficients of A1's polynomials (x1 = B/d highest power first).
_A11_X1 = ((-0.002222, 0.040871, -0.286866, 0.599424),      # times x2²
           (0.010185, -0.161176, 0.904989, -1.641389),      # times x2
           (-0.015422, 0.220371, -1.084987, 1.834167))      # times 1
_A12_X1 = ((-0.0628667, 0.4989259, 0.52735, -10.7918672, 16.616327),
           (0.1140667, -0.8108963, -2.2186833, 25.1269741, -37.7729778),
           (-0.0589333, 0.2639704, 3.1949667, -21.8126569, 31.4113508),
           (0.0107667, 0.0018704, -1.2494083, 6.9427931, -10.2018992))  # times x2³, x2², x2, 1
_A13_X1 = ((0.192207, -2.787462, 12.507855, -14.764856),
           (-0.350563, 5.222348, -23.974852, 29.007851),
           (0.237096, -3.535062, 16.368376, -20.539908),
           (-0.067119, 0.966362, -4.407535, 5.894703))      # times x2³, x2², x2, 1
_AA11_X1 = ((17.945, -166.294, 489.799, -493.142),
            (-25.507, 236.275, -698.683, 701.494),
            (9.077, -84.332, 249.983, -250.787))            # times x2², x2, 1
_AA12_X1 = ((-16.872, 156.399, -460.689, 463.848),
            (24.015, -222.507, 658.027, -660.665),
            (-8.56, 79.549, -235.827, 236.579))             # times x2², x2, 1
_A2_X4 = (-1.402, 7.189, -10.993, 9.45)
# A3 = Σ_k A3k(x2) x4^(6−k) + AA3, each A3k a sixth-degree polynomial in x2 (x2^6 first).
_A3_X2 = ((-7686.0287, 30131.5678, -49048.9664, 42480.7709, -20665.147, 5355.2035, -577.8827),
          (61639.9103, -241201.0598, 392579.5937, -340629.4699, 166348.6917, -43358.7938, 4714.7918),
          (-130677.4903, 507996.2604, -826728.7127, 722677.104, -358360.7392, 95501.4948, -10682.8619),
          (-110034.6584, 446051.22, -724186.4643, 599411.9264, -264294.7189, 58039.7328, -4774.6414),
          (709672.0656, -2803850.2395, 4553780.5017, -3888378.9905, 1839829.259, -457313.6939, 46600.823),
          (-822735.9289, 3238899.7308, -5256636.5472, 4500543.147, -2143487.3508, 538548.1194, -55751.1528),
          (299122.8727, -1175773.1606, 1907356.1357, -1634256.8172, 780020.9393, -196679.7143, 20467.0904))
_AA311_X2 = ((-17.102, 41.495, -33.234, 8.8007), (36.566, -89.203, 71.8, -18.108))  # times x4, times 1
_AA31_X1 = (-0.3767, 3.39, -10.356, 11.588)
_AA32_X1 = (-0.0727, 0.7, -1.2818)
_AA3_XX4 = (-1.05584, 12.688, -63.70534, 172.84571, -274.05701, 257.68705, -141.40915, 44.13177, -7.1654, 0.0)
_AA3_X1 = (-0.0495, 0.4518, -0.61655)


def _poly(coefficients: Sequence[float], x: float) -> float:
    return float(np.polyval(coefficients, x))


def _poly_of_poly(rows: Sequence[Sequence[float]], inner: float, outer: float) -> float:
    """``Σ_k P_k(inner) outer^(n−1−k)``: a polynomial in ``outer`` whose coefficients are polynomials in ``inner``."""
    return _poly([_poly(row, inner) for row in rows], outer)


def _kawahara_wave(bd: float, cb: float, cm: float, ogd: float, omega_hat: float) -> float:
    """``B̂_W0 = (A1/ω̂) exp[−A2 (ln ω̂ − A3)²/1.44]`` (Kawahara et al. 2009, wave component)."""
    x1, x2, x3, x4 = bd, cb, cm, 1.0 - ogd
    a11 = _poly_of_poly(_A11_X1, x1, x2)
    a12 = _poly_of_poly(_A12_X1, x1, x2)
    a13 = _poly_of_poly(_A13_X1, x1, x2)
    aa1 = (_poly_of_poly(_AA11_X1, x1, x2) * x3 + _poly_of_poly(_AA12_X1, x1, x2)) * (1.0 - x4) + 1.0
    a1 = (a11 * x4**2 + a12 * x4 + a13) * aa1
    a2 = _poly(_A2_X4, x4)
    aa311 = _poly(_AA311_X2[0], x2) * x4 + _poly(_AA311_X2[1], x2)
    aa31 = _poly(_AA31_X1, x1) * aa311
    xx4 = x4 - _poly(_AA32_X1, x1)
    aa3 = aa31 * (_poly(_AA3_XX4, xx4) + _poly(_AA3_X1, x1))
    a3 = _poly_of_poly(_A3_X2, x2, x4) + aa3
    return a1 / omega_hat * math.exp(-a2 * (math.log(omega_hat) - a3) ** 2 / 1.44)


def _kawahara_eddy(bd: float, cb: float, cm: float, ogd: float, omega_hat: float, phi_a: float) -> float:
    """``B̂_E0 = 4 ω̂ φ_a C_R/(3π C_b (B/d)³)`` with the regression C_R (Kawahara et al. 2009, eddy component)."""
    a_e = (-0.0182 * cb + 0.0155) * (bd - 1.8) ** 3 + _poly((-79.414, 215.695, -215.883, 93.894, -14.848), cb)
    b_e1 = ((3.98 * cb - 5.1525) * (-0.2 * bd + 1.6) * ogd
            * (_poly((0.9717, -1.55, 0.723), cb) * ogd + 0.04567 * cb + 0.9408))
    b_e2 = (0.25 * ogd + 0.95) * ogd + _poly((-219.2, 443.7, -283.3, 59.6), cb)
    b_e3 = -15.0 * cb * bd + 46.5 * cb + 11.2 * bd - 28.6
    c_r = a_e * math.exp(b_e1 + b_e2 * cm**b_e3)
    return 4.0 * omega_hat * phi_a / (3.0 * math.pi * cb * bd**3) * c_r


def _kawahara_bilge_keel(bd: float, cb: float, cm: float, ogd: float, omega_hat: float, phi_a: float,
                         bbk_b: float, lbk_l: float) -> float:
    """``B̂_BK = A_BK exp(B1 + B2 C_m^B3) ω̂`` (Kawahara et al. 2009; φ in degrees inside)."""
    phi = math.degrees(phi_a)
    f1 = (-0.3651 * cb + 0.3907) * (bd - 2.83) ** 2 - 2.21 * cb + 2.632
    f2 = _poly((0.00255, 0.122, 0.4794), phi)
    f3 = (-0.8913 * bbk_b**2 - 0.0733 * bbk_b) * lbk_l**2 + (5.2857 * bbk_b**2 - 0.01185 * bbk_b + 0.00189) * lbk_l
    b1 = (5.0 * bbk_b + 0.3 * bd - 0.2 * lbk_l + 0.00125 * phi**2 - 0.0425 * phi - 1.86) * ogd
    b2 = -15.0 * bbk_b + 1.2 * cb - 0.1 * bd - 0.0657 * ogd**2 + 0.0586 * ogd + 1.6164
    b3 = 2.5 * ogd + 15.75
    return f1 * f2 * f3 * math.exp(b1 + b2 * cm**b3) * omega_hat


def simplified_ikeda(*, length: float, breadth: float, draught: float, block_coefficient: float,
                     midship_coefficient: float, og: float, phi_a: float, omega: float,
                     bilge_keel_breadth: float = 0.0, bilge_keel_length: float = 0.0, speed: float = 0.0,
                     rho: float = RHO_SEAWATER, nu: float = NU_SEAWATER, gravity: float = GRAVITY,
                     strict: bool = True, volume: float | None = None,
                     turbulent_friction: bool = False) -> SimplifiedIkedaResult:
    """Simplified Ikeda roll damping of Kawahara, Maekawa & Ikeda (2009), non-dimensional.

    Zero-speed wave, eddy and bilge-keel components from the paper's regressions in
    ``x1 = B/d``, ``C_b``, ``C_m``, ``OG/d`` (positive downwards), ``ω̂``, ``φ_a``, ``b_BK/B``, ``l_BK/L``; the
    friction from Kato's laminar formula with the paper's ``S_f = L(1.75d + C_b B)`` and
    ``r_f = d[(0.887 + 0.145C_b)(1.7 + C_b B/d) − 2 OG/d]/π``. At forward speed Ikeda's factors are applied
    (:func:`wave_speed_factor`, :func:`eddy_speed_factor`, the friction factor ``1 + 4.1U/(ωL)``) and the hull
    lift :func:`lift_damping` is added; the regressions themselves are for zero speed.

    Args:
        length, breadth, draught: L_pp, B, d [m].
        block_coefficient, midship_coefficient: C_b, C_m [-].
        og: waterline to roll axis, positive downwards [m].
        phi_a: roll amplitude [rad].
        omega: roll frequency [rad/s].
        bilge_keel_breadth, bilge_keel_length: b_BK, l_BK [m] (0: no bilge keels; their ranges are then not
            checked).
        speed: U [m/s].
        rho, nu, gravity: as usual.
        strict: raise :class:`OutOfRangeError` outside :data:`KAWAHARA_RANGES` (else report in ``out_of_range``).
        volume: ∇ for the non-dimensional scale (default ``C_b L B d``).
        turbulent_friction: add Kato's turbulent correction (the paper does not).

    Returns:
        :class:`SimplifiedIkedaResult`.

    Raises:
        OutOfRangeError: with ``strict``, naming the first parameter outside its range.
    """
    _check_motion(omega, phi_a, speed)
    if phi_a <= 0.0:
        raise ValueError("the simplified method needs a roll amplitude phi_a > 0")
    bd, ogd = breadth / draught, og / draught
    omega_hat = omega * math.sqrt(breadth / (2.0 * gravity))
    values = {"Cb": block_coefficient, "B/d": bd, "OG/d": ogd, "Cm": midship_coefficient, "omega_hat": omega_hat}
    has_keels = bilge_keel_breadth > 0.0 and bilge_keel_length > 0.0
    if has_keels:
        values["bBK/B"] = bilge_keel_breadth / breadth
        values["lBK/L"] = bilge_keel_length / length
    problems = []
    for name, value in values.items():
        lo, hi = KAWAHARA_RANGES[name]
        if not (lo - 1e-9 <= value <= hi + 1e-9) or (name == "omega_hat" and value <= 0.0):
            problems.append(f"{name} = {value:.4g} outside ({lo}, {hi})")
    if strict and problems:
        raise OutOfRangeError(f"simplified Ikeda method (Kawahara et al. 2009) out of range: {problems[0]}"
                              + (f" (also {'; '.join(problems[1:])})" if len(problems) > 1 else ""))
    vol = block_coefficient * length * breadth * draught if volume is None else volume
    scale = _nondimensional_factor(rho, vol, breadth, gravity)
    r_f = draught * ((0.887 + 0.145 * block_coefficient) * (1.7 + block_coefficient * bd) - 2.0 * ogd) / math.pi
    s_f = length * (1.75 * draught + block_coefficient * breadth)
    friction = friction_damping(omega, phi_a, speed, length=length, breadth=breadth, draught=draught,
                                block_coefficient=block_coefficient, og=og, rho=rho, nu=nu,
                                turbulent=turbulent_friction, wetted_surface=s_f, radius=r_f) / scale
    wave = _kawahara_wave(bd, block_coefficient, midship_coefficient, ogd, omega_hat)
    wave *= wave_speed_factor(omega, speed, draught, gravity)
    eddy = _kawahara_eddy(bd, block_coefficient, midship_coefficient, ogd, omega_hat, phi_a)
    eddy *= eddy_speed_factor(omega, speed, length)
    keel = _kawahara_bilge_keel(bd, block_coefficient, midship_coefficient, ogd, omega_hat, phi_a,
                                bilge_keel_breadth / breadth, bilge_keel_length / length) if has_keels else 0.0
    lift = lift_damping(speed, length=length, breadth=breadth, draught=draught,
                        midship_coefficient=midship_coefficient, og=og, rho=rho) / scale
    return SimplifiedIkedaResult(friction=friction, wave=wave, eddy=eddy, bilge_keel=keel, lift=lift, scale=scale,
                                 out_of_range=tuple(problems))


# ---------------------------------------------------------------------------------------------------------------
# Time domain
# ---------------------------------------------------------------------------------------------------------------


def fit_quadratic_damping(omega: float, amplitudes: ArrayLike, equivalent: ArrayLike) -> tuple[float, float]:
    """Least-squares ``(B1, B2)`` of ``B_eq(φ_a) = B1 + (8/3π) ω φ_a B2`` over a curve of equivalent dampings.

    This is the equivalent linearisation of ``K = −(B1 φ̇ + B2 φ̇|φ̇|)`` for ``φ = φ_a sin ωt`` (the quadratic
    term dissipates ``(8/3π) ω φ_a B2`` times what a unit linear coefficient does). Both
    coefficients are kept non-negative (non-negative least squares): a curve that grows faster than linearly in
    φ_a, as the bilge-keel components do, would otherwise get a negative B1.

    Returns:
        ``(B1 [N m s/rad], B2 [N m s²/rad²])``.
    """
    phi = np.atleast_1d(np.asarray(amplitudes, dtype=float))
    b_eq = np.atleast_1d(np.asarray(equivalent, dtype=float))
    if phi.shape != b_eq.shape or phi.size < 2:
        raise ValueError("need at least two (amplitude, damping) pairs of equal length")
    design = np.stack([np.ones_like(phi), 8.0 / (3.0 * math.pi) * omega * phi], axis=1)
    (b1, b2), _ = nnls(design, b_eq)
    return float(b1), float(b2)


class RollDampingForce:
    """Viscous roll damping as a force model: ``[0, 0, 0, K, 0, 0]`` in the body frame, about G.

    Modes:
        ``"equivalent"``: ``K = −B_eq(φ_a) p`` with ``B_eq`` interpolated from a table over amplitude (e.g. the
            Ikeda curve) and φ_a tracked from the recent roll history (below).
        ``"quadratic"``: ``K = −(B1 p + B2 p|p|)``, the coefficients fitted to the Ikeda curve
            (:meth:`quadratic_fit`) or given by the user (:meth:`from_coefficients`).

    Amplitude tracking (mode ``"equivalent"``): each call with a time later than the last one stores the
    harmonic envelope ``e = sqrt(φ² + (p/ω)²)`` (exactly φ_a for ``φ = φ_a sin(ωt + ε)`` at the table's ω) in a
    deque of at most ``max_samples`` entries; entries older than ``window`` (default a quarter of the roll period,
    π/(2ω)) are dropped, and ``φ_a = max(e)`` over the window and the current call. The maximum over the window
    smooths the envelope of motion that is not at ω (a longer window, e.g. a full period, for irregular seas); in
    a decay it lags by up to the window, overestimating the amplitude by at most the decrement over that time
    (``e^(δ/4)`` for the default). Calls at a time earlier than the last stored one (a new run) clear the
    history. The intermediate Runge-Kutta stages are stored like the steps; they are O(h²) approximations of the
    trajectory, which is enough for an amplitude.

    Args:
        mode: ``"equivalent"`` or ``"quadratic"``.
        omega: roll frequency of the table / fit [rad/s] (needed by ``"equivalent"``).
        amplitudes, equivalent: table of ``B_eq`` [N m s/rad] against φ_a [rad] (``"equivalent"``); clamped at
            its ends.
        b1, b2: linear [N m s/rad] and quadratic [N m s²/rad²] coefficients (``"quadratic"``).
        window: amplitude window [s].
        max_samples: bound of the stored history.
    """

    name = "roll_damping"

    def __init__(self, mode: str, *, omega: float | None = None, amplitudes: ArrayLike | None = None,
                 equivalent: ArrayLike | None = None, b1: float = 0.0, b2: float = 0.0,
                 window: float | None = None, max_samples: int = 4096) -> None:
        if mode not in ("equivalent", "quadratic"):
            raise ValueError(f"roll damping mode must be 'equivalent' or 'quadratic', found {mode!r}")
        self.mode = mode
        self.b1, self.b2 = float(b1), float(b2)
        self.omega = None if omega is None else float(omega)
        if mode == "equivalent":
            if self.omega is None or not self.omega > 0.0:
                raise ValueError("mode 'equivalent' needs the roll frequency omega > 0 of its table")
            if amplitudes is None or equivalent is None:
                raise ValueError("mode 'equivalent' needs a table of amplitudes and equivalent dampings")
            amp = np.atleast_1d(np.asarray(amplitudes, dtype=float))
            eq = np.atleast_1d(np.asarray(equivalent, dtype=float))
            if amp.shape != eq.shape or amp.size < 1 or np.any(np.diff(amp) <= 0.0):
                raise ValueError("the damping table needs increasing amplitudes and one damping per amplitude")
            self.amplitudes, self.equivalent = amp, eq
            self.window = 0.5 * math.pi / self.omega if window is None else float(window)
        else:
            self.amplitudes = self.equivalent = np.zeros(0)
            self.window = 0.0 if window is None else float(window)
        if not (self.b1 >= 0.0 and self.b2 >= 0.0) or np.any(self.equivalent < 0.0):
            raise ValueError("damping coefficients must be non-negative")
        self._history: deque[tuple[float, float]] = deque(maxlen=max(int(max_samples), 2))

    # -- constructors ---------------------------------------------------------------------------------------

    @classmethod
    def equivalent_linear(cls, ikeda: IkedaRollDamping, omega: float, speed: float = 0.0, *,
                          amplitudes: ArrayLike | None = None, include_wave: bool = False,
                          window: float | None = None) -> RollDampingForce:
        """Mode (a): the Ikeda curve ``B_eq(φ_a)`` at ω and U, tabulated (default 0.5° to 40°, 80 points)."""
        amp = np.radians(np.linspace(0.5, 40.0, 80)) if amplitudes is None else np.asarray(amplitudes, float)
        curve = ikeda.equivalent_linear_curve(omega, amp, speed, include_wave=include_wave)
        return cls("equivalent", omega=omega, amplitudes=amp, equivalent=curve, window=window)

    @classmethod
    def quadratic_fit(cls, ikeda: IkedaRollDamping, omega: float, speed: float = 0.0, *,
                      amplitude_range: tuple[float, float] = (math.radians(2.0), math.radians(25.0)),
                      n_points: int = 24, include_wave: bool = False) -> RollDampingForce:
        """Mode (b): ``B1 + B2 p|p|`` fitted (:func:`fit_quadratic_damping`) to the Ikeda curve over a range [rad]."""
        amp = np.linspace(amplitude_range[0], amplitude_range[1], n_points)
        curve = ikeda.equivalent_linear_curve(omega, amp, speed, include_wave=include_wave)
        b1, b2 = fit_quadratic_damping(omega, amp, curve)
        return cls("quadratic", omega=omega, b1=b1, b2=b2)

    @classmethod
    def from_coefficients(cls, b1: float, b2: float = 0.0) -> RollDampingForce:
        """Mode (c): user-given linear B1 [N m s/rad] and quadratic B2 [N m s²/rad²] coefficients."""
        return cls("quadratic", b1=b1, b2=b2)

    @classmethod
    def from_decay_coefficients(cls, alpha: float, beta: float, roll_inertia: float) -> RollDampingForce:
        """Mode (c) from decay coefficients of ``φ̈ + 2α φ̇ + β φ̇|φ̇| + ω0² φ = 0``.

        ``B1 = 2α (I44 + A44)``, ``B2 = β (I44 + A44)``, with ``roll_inertia = I44 + A44`` [kg m²].
        """
        return cls("quadratic", b1=2.0 * alpha * roll_inertia, b2=beta * roll_inertia)

    @classmethod
    def from_config(cls, config: Mapping[str, Any], ship: Ship | None = None) -> RollDampingForce:
        """A per-ship configuration (e.g. a ``roll_damping`` mapping of a ship file).

        Keys: ``mode`` = ``ikeda_equivalent`` | ``ikeda_quadratic`` | ``coefficients``; for the Ikeda modes
        ``omega_rad_s`` (the roll frequency, required), ``speed_m_s`` (0), ``include_wave`` (false),
        ``draught_m`` (the ship's), and ``amplitude_range_deg`` ([2, 25], quadratic fit) or
        ``max_amplitude_deg`` (40, table); for ``coefficients``: ``b1_Nms_per_rad`` and ``b2_Nms2_per_rad2``.
        """
        mode = str(config.get("mode", ""))
        if mode == "coefficients":
            return cls.from_coefficients(float(config.get("b1_Nms_per_rad", 0.0)),
                                         float(config.get("b2_Nms2_per_rad2", 0.0)))
        if mode not in ("ikeda_equivalent", "ikeda_quadratic"):
            raise ValueError(f"roll_damping.mode: expected 'ikeda_equivalent', 'ikeda_quadratic' or "
                             f"'coefficients', found {mode!r}")
        if ship is None:
            raise ValueError(f"roll_damping.mode {mode!r} needs the ship")
        if "omega_rad_s" not in config:
            raise ValueError("roll_damping.omega_rad_s: the roll frequency is required for the Ikeda modes")
        omega = float(config["omega_rad_s"])
        speed = float(config.get("speed_m_s", 0.0))
        include_wave = bool(config.get("include_wave", False))
        draught = config.get("draught_m")
        ikeda = IkedaRollDamping.from_ship(ship, None if draught is None else float(draught))
        if mode == "ikeda_quadratic":
            lo, hi = (math.radians(float(v)) for v in config.get("amplitude_range_deg", (2.0, 25.0)))
            return cls.quadratic_fit(ikeda, omega, speed, amplitude_range=(lo, hi), include_wave=include_wave)
        top = float(config.get("max_amplitude_deg", 40.0))
        return cls.equivalent_linear(ikeda, omega, speed, amplitudes=np.radians(np.linspace(0.5, top, 80)),
                                     include_wave=include_wave)

    # -- evaluation -----------------------------------------------------------------------------------------

    def damping_coefficient(self, amplitude: float) -> float:
        """Equivalent linear coefficient at a roll amplitude [rad] (mode ``"equivalent"``: the table; mode
        ``"quadratic"``: ``B1 + (8/3π) ω φ_a B2``, which needs ``omega``)."""
        if self.mode == "equivalent":
            return float(np.interp(amplitude, self.amplitudes, self.equivalent))
        if self.omega is None:
            raise ValueError("the equivalent coefficient of a quadratic model needs its roll frequency omega")
        return self.b1 + 8.0 / (3.0 * math.pi) * self.omega * amplitude * self.b2

    @property
    def amplitude(self) -> float:
        """The roll amplitude tracked so far [rad] (0 before the first call)."""
        return self._history[0][1] if self._history else 0.0

    def reset(self) -> None:
        """Forget the roll history."""
        self._history.clear()

    def _track(self, phi: float, p: float, t: float) -> float:
        assert self.omega is not None
        envelope = math.hypot(phi, p / self.omega)
        history = self._history
        if history and t < history[-1][0] - 1e-12:
            history.clear()
        if not history or t > history[-1][0]:
            # A monotonic queue: entries that a newer, larger envelope outlives can never be the window's maximum.
            while history and history[-1][1] <= envelope:
                history.pop()
            history.append((t, envelope))
        while history and t - history[0][0] > self.window:
            history.popleft()
        return max(envelope, history[0][1]) if history else envelope

    def force(self, state: np.ndarray, t: float) -> np.ndarray:
        """``[0, 0, 0, K, 0, 0]`` with ``K = −B(φ_a) p`` or ``−(B1 p + B2 p|p|)`` (p = state[9])."""
        p = float(state[9])
        out = np.zeros(6)
        if self.mode == "equivalent":
            amplitude = self._track(float(state[3]), p, float(t))
            out[3] = -self.damping_coefficient(amplitude) * p
        else:
            out[3] = -(self.b1 * p + self.b2 * p * abs(p))
        return out
