"""Viscous roll damping by Ikeda's component method.

The roll damping of a ship is written as the sum of components with different physics (Ikeda, Himeno & Tanaka
1978, Report 405; Himeno 1981, Report 239):

    B44 = B_F + B_E + B_L + B_W + B_BKN + B_BKH,

friction (F), eddy making of the naked hull (E), hull lift at forward speed (L), wave making (W) and the bilge
keels' normal force (BKN) and the pressure they create on the hull (BKH). Every function here returns the
**equivalent linear** coefficient at the roll frequency ω, amplitude φ_a and ship speed U [N m s/rad]: the
coefficient B for which ``−B φ̇`` dissipates over one cycle of ``φ = φ_a sin ωt`` the energy that the real,
partly quadratic, moment does. A quadratic moment ``−B2 φ̇|φ̇|`` gives ``B = (8/3π) ω φ_a B2``.

Non-dimensional damping (Himeno 1981; docs/references.md): ``B̂44 = B44/(ρ ∇ B²)·sqrt(B/2g)``, ``ω̂ = ω sqrt(B/2g)``.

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

The simplified regression of Kawahara, Maekawa & Ikeda (2009) is :mod:`.kawahara` (:meth:`IkedaRollDamping.simplified`
applies it to a ship's particulars); the time-domain force model is :mod:`.force`.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..common.constants import GRAVITY, RHO_SEAWATER
from ..geometry.sections import SectionGeometry, bilge_radius_estimate, section_geometry_from_hull
from ..hydrodynamics.lewis_forms import lewis_coefficients
from ..hydrodynamics.sections import section_coefficients, transfer_roll_reference
from ..vessel.ship import BilgeKeel, Ship

if TYPE_CHECKING:
    from .kawahara import SimplifiedIkedaResult

__all__ = [
    "NU_SEAWATER",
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
]

_Array = NDArray[np.float64]

NU_SEAWATER = 1.19e-6
"""Kinematic viscosity of sea water at 15 °C [m²/s] (ITTC 7.5-02-01-03)."""

_KATO_LAMINAR = 4.0 / (3.0 * math.pi) * 1.328 * math.sqrt(2.0 * math.pi / 3.22)
"""Kato's laminar coefficient, 0.787 in Himeno (1981): ``(4/3π)·1.328·sqrt(2π/3.22)`` = 0.78732."""


def nondimensional_factor(rho: float, volume: float, breadth: float, gravity: float) -> float:
    """``ρ ∇ B² sqrt(2g/B)``: B̂44 = B44 / this."""
    return rho * volume * breadth**2 * math.sqrt(2.0 * gravity / breadth)


def check_motion(omega: float, phi_a: float, speed: float = 0.0) -> None:
    if not (math.isfinite(omega) and omega > 0.0):
        raise ValueError(f"roll frequency omega must be positive, found {omega!r}")
    if not (math.isfinite(phi_a) and phi_a >= 0.0):
        raise ValueError(f"roll amplitude phi_a must be >= 0 (radians), found {phi_a!r}")
    if not (math.isfinite(speed) and speed >= 0.0):
        raise ValueError(f"ship speed must be >= 0, found {speed!r}")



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
    check_motion(omega, phi_a, speed)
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
    check_motion(omega, phi_a)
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
    check_motion(omega, phi_a, speed)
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
    not see: its wave part has no C_m at all for G in the waterline. The numbers are in the docstring of
    :mod:`.kawahara`.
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
    check_motion(omega, phi_a)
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
        return nondimensional_factor(self.rho, self.volume, self.breadth, self.gravity)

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
        check_motion(omega, phi_a, speed)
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
        from .kawahara import simplified_ikeda  # the regression is built on this module's components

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
