"""Two-dimensional hydrodynamic coefficients of ship sections: Lewis forms and the Ursell-Tasai multipole method.

Deep water, zero forward speed, per unit length of hull. This is the sectional input of a strip theory.

References
----------
- Lewis, F.M. (1929), "The inertia of the water surrounding a vibrating ship", Trans. SNAME 37 (the mapping).
- Ursell, F. (1949), "On the heaving motion of a circular cylinder on the surface of a fluid", Q. J. Mech. Appl.
  Math. 2, 218-231 (wave source plus free-surface multipoles).
- Tasai, F. (1959), "On the damping force and added mass of ships heaving and pitching", Rep. Res. Inst. Appl.
  Mech. Kyushu Univ. 7(26); Tasai, F. (1961), "Hydrodynamic force and moment produced by swaying and rolling
  oscillation of cylinders on the free surface", ibid. 9(35) (the same method on Lewis forms, sway and roll).
- de Jong, B. (1973), "Computation of the hydrodynamic coefficients of oscillating cylinders", Netherlands Ship
  Research Centre TNO, report 145 S.
- Journée, J.M.J. & Adegeest, L.J.M. (2003), "Theoretical manual of strip theory program SEAWAY for Windows",
  TU Delft Ship Hydromechanics Laboratory, report 1370 (Lewis conformal mapping and its validity range, and the
  Ursell-Tasai solution in program form). Quoted below as "SEAWAY".
- Journée, J.M.J. & Massie, W.W. (2001), "Offshore Hydromechanics", TU Delft (the same two topics, textbook form).
- von Kerczek, C. & Tuck, E.O. (1969), "The representation of ship hulls by conformal mapping functions",
  J. Ship Research 13 (the closed-form Lewis coefficients).

Coordinates
-----------
Inside this module a section is described in Ursell's plane: ``X`` horizontal (to port, say), ``Y`` vertically
*downwards*, origin in the waterline on the centreplane, and the complex coordinate ``X + iY``. The Lewis
mapping (Lewis 1929; SEAWAY; Journée & Massie 2001)

    X + iY = M (ζ + a1/ζ + a3/ζ³),   ζ = i e^(α − iθ),

maps the exterior ``α > 0`` of the unit circle onto the fluid, with the contour at ``α = 0``:
``X0 = M[(1 + a1) sin θ − a3 sin 3θ]``, ``Y0 = M[(1 − a1) cos θ + a3 cos 3θ]``, ``θ = 0`` at the keel and
``θ = ±π/2`` at the waterline. Results are returned in the body convention of docs/conventions.md (y port,
z up, roll positive with the port side up, forces and moments about the origin in the waterline unless moved by
:func:`transfer_roll_reference`); only the sway-roll couplings change sign between the two planes.

Method (Ursell 1949; Tasai 1959, 1961; de Jong 1973; SEAWAY)
------------------------------------------------------------
The radiation potential of a section oscillating with ``e^(−iωt)`` at unit velocity (heave, sway) or unit
angular velocity (roll) is written as

    Φ̃ = s (Φ_s + i Φ_r) + Σ_{m=1..N} P_m φ_m,

- ``Φ_s``: the pulsating wave source (heave) or wave dipole (sway, roll) at the origin. With
  ``w = iK(X + iY)`` and ``K = ω²/g`` the complex source potential is
  ``W_s = PV∫_0^∞ e^(ik(X+iY))/(k − K) dk = e^w [E1(w) + iπ]`` and the dipole is ``dW_s/dz / K``,
  ``W_d = −1/(K(X+iY)) + i W_s`` (E1 the exponential integral, principal branch);
- ``Φ_r``: the regular standing wave that, combined with ``Φ_s`` in quadrature, makes the far field an
  outgoing wave ``c e^(−KY) e^(i(KX − ωt))`` (``c = iπ`` for the source, ``−π`` for the dipole ``W_d``);
- ``φ_m``: Ursell's multipoles mapped onto the Lewis form by Tasai, each satisfying the free-surface
  condition ``KΦ + ∂Φ/∂Y = 0`` exactly and decaying at infinity. With ``K̄ = KM``:

  heave ``φ_2m = Re[(−1)^m ζ^(−2m) + iK̄ h_2m]``,
  ``h_2m = (−1)^(m+1) [ζ^(−(2m−1))/(2m−1) − a1 ζ^(−(2m+1))/(2m+1) − 3 a3 ζ^(−(2m+3))/(2m+3)]``,
  i.e. ``φ_2m = cos 2mθ e^(−2mα) + K̄[cos(2m−1)θ e^(−(2m−1)α)/(2m−1) + a1 cos(2m+1)θ e^(−(2m+1)α)/(2m+1)
  − 3 a3 cos(2m+3)θ e^(−(2m+3)α)/(2m+3)]``;

  sway/roll ``φ_2m+1 = Re[(−1)^m ζ^(−(2m+1)) + iK̄ h_2m+1]``,
  ``h_2m+1 = (−1)^(m+1) [ζ^(−2m)/(2m) − a1 ζ^(−(2m+2))/(2m+2) − 3 a3 ζ^(−(2m+4))/(2m+4)]``.

The complex strengths ``s`` and ``P_m`` follow from the body boundary condition written for the stream
function, relative to its value at the waterline ``θ = π/2`` (as in SEAWAY):

    Ψ̃(θ) − Ψ̃(π/2) = ψ_b(θ) − ψ_b(π/2),   0 < θ < π/2,

with ``ψ_b = −X`` (heave, ``Y`` velocity), ``ψ_b = Y`` (sway, ``X`` velocity) and ``ψ_b = −(X² + Y²)/2``
(roll about the origin, rotation from ``X`` to ``Y``). It is solved in the least-squares sense on Gauss-Legendre
points of ``θ``, batched over all sections and frequencies. (Ursell and Tasai normalise by the singularity
instead, ``s = 1``; the two are equivalent, but the form above stays regular at frequencies where a motion
radiates no waves.) The force follows from the pressure ``p = −ρ ∂Φ/∂t`` integrated over the contour; written
as ``F = −a ẍ − b ẋ``, the added mass is

    a = −ρ Re L[Φ̃],

with ``L[Φ] = 2∫ Φ dX`` (heave), ``−2∫ Φ dY`` (sway) and ``2∫ Φ (X dX + Y dY)`` (roll moment) over the
half contour. The damping is taken from the radiated waves: the far-field amplitude per unit velocity is
``A = s c``, the wave amplitude ratio ``Ā = K̄ |A|`` (per unit displacement; per radian for roll) and
``b = ρ g² Ā² / ω³`` (energy flux; SEAWAY; Journée & Massie 2001), and ``b_ij = ρ ω Re(A_i A_j*)`` for the
sway-roll coupling. The pressure integral gives the damping too, ``b = −ωρ Im L[Φ̃]``; both agree to the
truncation error of the series, and their relative difference is returned as a convergence diagnostic.

Limits
------
- ``ω → ∞``: ``Φ = 0`` on the free surface, and the coefficients tend to :func:`infinite_frequency_added_mass`
  (closed forms of the Lewis coefficients); all damping tends to zero.
- ``ω → 0``: all damping tends to zero (heave ``b33 → ρ ω B²``, from ``Ā33 → KB``; sway and roll like ω⁵). The
  sway added mass tends to the rigid-lid value ``(ρπM²/2)[(1 − a1)² + 3 a3²]`` (half the double body
  translating), roll and coupling to finite values, but the 2D heave added mass grows without bound,
  ``a33 ≈ −(4ρb²/π) ln(Kb)`` to leading order (b = B/2): a two-dimensional deep-water property that finite
  depth (Vugts' 2 m tank) and three-dimensional flow remove in reality. Non-positive frequencies are rejected.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy import special

from ..common.constants import GRAVITY, RHO_SEAWATER
from .lewis_forms import (
    InfiniteFrequencyAddedMass,
    LewisCoefficients,
    infinite_frequency_added_mass,
    lewis_coefficients,
)

if TYPE_CHECKING:
    from .close_fit import ConformalMapping

__all__ = [
    "SectionCoefficients",
    "section_coefficients",
    "lewis_section_coefficients",
    "mapped_section_coefficients",
    "transfer_roll_reference",
    "SectionPotentials",
    "mapped_section_potentials",
    "lewis_section_potentials",
]

_Array = NDArray[np.float64]
_CArray = NDArray[np.complex128]


# ---------------------------------------------------------------------------------------------------------------
# Frequency-dependent coefficients
# ---------------------------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class SectionCoefficients:
    """Frequency-dependent 2D coefficients per unit length; arrays of shape (n_sections, n_omega).

    Body convention (docs/conventions.md): sway along y (port), heave along z (up), roll about x (port side up);
    roll and sway-roll coupling about the origin in the waterline on the centreplane. Move them with
    :func:`transfer_roll_reference`. The radiation force is ``F = −a ẍ − b ẋ``.

    The added masses come from the pressure integral of the potential. The dampings come from the radiated
    waves, ``b_ij = ρ ω Re(A_i A_j*)`` with ``A_i`` the complex far-field potential amplitude per unit velocity
    of mode i (so ``b_ii = ρ g² Ā_i² / ω³``, Journée & Massie 2001): non-negative, and the antisymmetric damping
    matrix is positive semi-definite (``b24² = b22 b44``) by construction, as a passive radiation model needs.
    The same dampings from the pressure integral agree to the truncation error of the multipole series; their
    difference is returned as ``damping_residual_*``, a convergence diagnostic, with the least-squares residual
    of the body boundary condition (``residual_*``).

    Attributes:
        omega: circular frequencies [rad/s], (n_omega,).
        a22, b22: sway added mass [kg/m] and damping [kg/(m s)].
        a33, b33: heave added mass [kg/m] and damping [kg/(m s)].
        a44, b44: roll added moment of inertia [kg m] and damping [kg m/s] about the waterline origin.
        a24, b24: sway-roll coupling (= a42, b42) about the waterline origin [kg], [kg/s].
        wave_amplitude_heave: radiated wave amplitude per heave amplitude Ā33 [-].
        wave_amplitude_sway: radiated wave amplitude per sway amplitude Ā22 [-].
        wave_amplitude_roll: radiated wave amplitude per roll amplitude Ā44 [m/rad] (about the origin).
        damping_residual_heave: ``(b33(pressure integral) − b33)/(ω a33(∞))`` [-]: the two routes to the damping
            differ by the truncation error of the series; normalised by ``ω a(∞)`` (closed form,
            :func:`infinite_frequency_added_mass`) it stays meaningful where the damping itself vanishes.
        damping_residual_sway: the same for b22, over ``ω a22(∞)`` [-].
        damping_residual_roll: the same for b44, over ``ω a44(∞)`` [-] (0 for a circle, which has a44(∞) = 0).
        damping_residual_coupling: the same for b24, over ``ω sqrt(a22(∞) a44(∞))`` [-].
        residual_heave: relative least-squares residual of the heave body boundary condition [-].
        residual_sway_roll: the larger of the sway and roll residuals [-].
        multipoles_heave, multipoles_sway_roll: multipoles used per pair (0 for degenerate sections).
        lewis: the Lewis coefficients used (``None`` for close-fit sections).
        mapping: the close-fit mapping used (``physics.hydrodynamics.close_fit.ConformalMapping``; ``None`` for
            Lewis forms).
    """

    omega: _Array
    a22: _Array
    b22: _Array
    a33: _Array
    b33: _Array
    a44: _Array
    b44: _Array
    a24: _Array
    b24: _Array
    wave_amplitude_heave: _Array
    wave_amplitude_sway: _Array
    wave_amplitude_roll: _Array
    damping_residual_heave: _Array
    damping_residual_sway: _Array
    damping_residual_roll: _Array
    damping_residual_coupling: _Array
    residual_heave: _Array
    residual_sway_roll: _Array
    multipoles_heave: NDArray[np.int_]
    multipoles_sway_roll: NDArray[np.int_]
    lewis: LewisCoefficients | None
    mapping: ConformalMapping | None = None


def _gauss_legendre_half_pi(n: int) -> tuple[_Array, _Array]:
    """Gauss-Legendre nodes and weights on (0, π/2) (open rule: the keel θ = 0 is never evaluated)."""
    x, w = np.polynomial.legendre.leggauss(n)
    return 0.25 * math.pi * (x + 1.0), 0.25 * math.pi * w


def _scaled_exp1(w: _CArray) -> _CArray:
    """``e^w E1(w)`` on the principal branch (used for ``Re w ≤ 0``, ``Im w ≥ 0``).

    scipy's complex E1 for ``|w| ≤ 40``; beyond, the asymptotic series ``(1/w) Σ_k (−1)^k k!/w^k`` with 24 terms
    (relative error below 1e-13 there, and no overflow of E1 when ``Re w`` is very negative).
    """
    out = np.empty_like(w)
    big = np.abs(w) > 40.0
    small = ~big
    if np.any(small):
        ws = w[small]
        out[small] = np.exp(ws) * special.exp1(ws)
    if np.any(big):
        inv = 1.0 / w[big]
        term = np.ones_like(inv)
        acc = np.ones_like(inv)
        for k in range(1, 25):
            term = -term * k * inv
            acc = acc + term
        out[big] = acc * inv
    return out


def _contour(a1: _Array, a3: _Array, theta: _Array,
             higher: _Array | None = None) -> tuple[_Array, _Array, _Array, _Array]:
    """``X, Y, dX/dθ, dY/dθ`` of mapped contours in M = 1 units (Y downwards), shape (n_sections, n_theta).

    ``X + iY = ζ + Σ_n a_(2n−1) ζ^(−(2n−1))`` on ``ζ = i e^(−iθ)``, where ``ζ^(−(2n−1)) = (−1)^n (−sin(2n−1)θ
    + i cos(2n−1)θ)``: ``X = Σ_n (−1)^(n+1) a_(2n−1) sin(2n−1)θ``, ``Y = Σ_n (−1)^n a_(2n−1) cos(2n−1)θ`` with
    ``a_(−1) = 1`` (de Jong 1973; SEAWAY). ``higher`` holds ``a5, a7, …`` (n_sections, N − 2) of a close-fit
    mapping; without it the contour is the Lewis form.
    """
    t = theta[None, :]
    c1, s1, c3, s3 = np.cos(t), np.sin(t), np.cos(3.0 * t), np.sin(3.0 * t)
    p, q, r = (1.0 + a1)[:, None], (1.0 - a1)[:, None], a3[:, None]
    x, y = p * s1 - r * s3, q * c1 + r * c3
    dx, dy = p * c1 - 3.0 * r * c3, -q * s1 - 3.0 * r * s3
    if higher is not None:
        for j in range(higher.shape[1]):
            n = j + 3  # a_(2n−1) = a5, a7, ...
            k = 2 * n - 1
            sign = 1.0 if n % 2 else -1.0  # (−1)^(n+1)
            a = higher[:, j, None]
            ck, sk = np.cos(k * t), np.sin(k * t)
            x = x + sign * a * sk
            y = y - sign * a * ck
            dx = dx + sign * k * a * ck
            dy = dy + sign * k * a * sk
    return x, y, dx, dy


def _waterline_half_breadth(a1: _Array, a3: _Array, higher: _Array | None) -> _Array:
    """``X(π/2) = 1 + Σ_n a_(2n−1)`` in M = 1 units (``sin((2n−1)π/2) = (−1)^(n+1)``)."""
    bw = 1.0 + a1 + a3
    return bw if higher is None else bw + np.sum(higher, axis=1)


def _multipole_terms(a1: _Array, a3: _Array, theta: _Array, m: int, antisymmetric: bool,
                     higher: _Array | None = None) -> tuple[_CArray, _CArray]:
    """``(g, h)`` of the multipole ``W_m = g + iK̄ h`` on the contour ``ζ = i e^(−iθ)``, shape (ns, n_theta).

    ``g`` is real on the real ζ-axis (the free surface) and ``dh/dζ = g dz/dζ`` (M = 1), which makes
    ``Re[K̄ W + i dW/dz] = 0`` there, i.e. the free-surface condition ``KΦ + ∂Φ/∂Y = 0`` (Tasai 1959, 1961).
    With ``g = (−1)^m ζ^(−L)`` (L = 2m heave, 2m + 1 sway/roll) and ``dz/dζ = 1 − Σ_(n≥1) (2n−1) a_(2n−1) ζ^(−2n)``
    this integrates to the sum over all mapping coefficients (de Jong 1973; SEAWAY, close-fit sections)

        h = (−1)^(m+1) [ζ^(−(L−1))/(L−1) − Σ_(n≥1) (2n−1) a_(2n−1) ζ^(−(L+2n−1))/(L+2n−1)],

    whose first two terms (a1, a3) are Tasai's Lewis-form multipoles; ``higher`` adds a5, a7, ….
    """
    zi = (1.0 / (1j * np.exp(-1j * theta)))[None, :]
    a1c = a1[:, None]
    a3c = a3[:, None]
    sign = -1.0 if m % 2 else 1.0
    n = 2 * m + 1 if antisymmetric else 2 * m  # order of the leading term ζ^(−n)
    g = sign * zi**n
    bracket = zi ** (n - 1) / (n - 1) - a1c * zi ** (n + 1) / (n + 1) - 3.0 * a3c * zi ** (n + 3) / (n + 3)
    if higher is not None:
        for j in range(higher.shape[1]):
            k = 2 * j + 5
            bracket = bracket - k * higher[:, j, None] * zi ** (n + k) / (n + k)
    h = -sign * bracket
    return np.broadcast_to(g, h.shape), h


@dataclass(frozen=True)
class _ModeResult:
    """Solution of one symmetry class for a batch of (section, frequency) pairs, per unit body velocity."""

    strength: list[_CArray]  # per body shape: wave-singularity strength s per unit velocity, (P,)
    force: list[list[_CArray]]  # [shape][functional]: L[Φ̃] per unit velocity, (P,)
    residual: _Array  # (P,): largest relative least-squares residual of the shapes
    multipoles: list[_CArray] | None = None  # per body shape: multipole strengths P_m, (P, N)


class _SourceCache:
    """``e^w E1(w)`` of the wave source on the Gauss points of every pair, shared by the heave and the
    sway/roll problems (it is the dominant cost), computed on demand per number of points."""

    def __init__(self, a1_s: _Array, a3_s: _Array, sec: NDArray[np.intp], kbar: _Array,
                 higher: _Array | None = None) -> None:
        self._a1, self._a3, self._sec, self._kbar, self._higher = a1_s, a3_s, sec, kbar, higher
        self._store: dict[int, tuple[_CArray, _CArray, NDArray[np.bool_]]] = {}

    def get(self, n_points: int, pairs: NDArray[np.intp]) -> tuple[_CArray, _CArray]:
        """``(e^w E1(w) on the points (len(pairs), n_points), at the waterline (len(pairs),))``."""
        if n_points not in self._store:
            n_pairs = self._kbar.shape[0]
            self._store[n_points] = (np.zeros((n_pairs, n_points), dtype=complex), np.zeros(n_pairs, dtype=complex),
                                     np.zeros(n_pairs, dtype=bool))
        pts, wl, done = self._store[n_points]
        todo = pairs[~done[pairs]]
        if todo.size:
            theta, _ = _gauss_legendre_half_pi(n_points)
            x, y, _, _ = _contour(self._a1, self._a3, theta, self._higher)
            sec = self._sec[todo]
            kb = self._kbar[todo]
            pts[todo] = _scaled_exp1(1j * kb[:, None] * (x + 1j * y)[sec])
            wl[todo] = _scaled_exp1(1j * kb * _waterline_half_breadth(self._a1, self._a3, self._higher)[sec])
            done[todo] = True
        return pts[pairs], wl[pairs]


def _solve_pairs(a1_s: _Array, a3_s: _Array, sec: NDArray[np.intp], kbar: _Array, n: int, n_points: int,
                 antisymmetric: bool, e1: tuple[_CArray, _CArray] | None = None,
                 higher: _Array | None = None) -> _ModeResult:
    """Ursell-Tasai radiation problems of one symmetry class on (section, frequency) pairs, M = 1 units.

    Per unit body velocity, the body condition ``Σ_m P_m ΔΨ_m + s (ΔΨ_s + iΔΨ_r) = Δψ_b`` is solved in the
    weighted least-squares sense over the complex multipole strengths ``P`` and wave-singularity strength ``s``,
    for each body shape ``g = Δψ_b``. With ``C = ΔΨ_s + iΔΨ_r`` and ``Π`` the weighted projection on the
    multipoles: ``s = ⟨(1−Π)C, (1−Π)g⟩ / ⟨(1−Π)C, (1−Π)C⟩`` and ``P = G⁻¹ Aᵀ W (g − s C)``. All shapes share one
    Gram matrix ``G = AᵀWA`` per pair, assembled as ``G0 + K̄ G1 + K̄² G2`` from per-section matrices and solved
    as one batch. (Normalising by the body velocity rather than by the singularity keeps the solution regular
    at frequencies where a motion radiates no waves, ``s = 0``.)

    Args:
        a1_s, a3_s: Lewis coefficients of the sections involved, (ns,).
        sec: section index of each pair, (P,).
        kbar: K̄ = ω²M/g of each pair, (P,).
        n: number of multipoles.
        n_points: Gauss points on the half contour.
        antisymmetric: sway/roll (True) or heave (False).
        e1: ``e^w E1(w)`` on the points and at the waterline of these pairs, if already known.
        higher: mapping coefficients a5, a7, … of close-fit sections, (ns, N − 2); ``None`` for Lewis forms.
    """
    theta, weights = _gauss_legendre_half_pi(n_points)
    # The pressure integrals resolve the highest power of ζ: 4 more points per mapping term beyond a3.
    extra = 0 if higher is None else 4 * higher.shape[1]
    theta_f, weights_f = _gauss_legendre_half_pi(max(4 * n + 16 + extra, 64))
    x, y, dx, dy = _contour(a1_s, a3_s, theta, higher)
    xf, yf, dxf, dyf = _contour(a1_s, a3_s, theta_f, higher)
    bw = _waterline_half_breadth(a1_s, a3_s, higher)  # waterline half-breadth (θ = π/2, Y = 0)
    if antisymmetric:
        # Sway force F_X: ℓ = −2 dY/dθ; roll moment (X→Y): ℓ = 2 (X dX/dθ + Y dY/dθ).
        ells = [-2.0 * dy, 2.0 * (x * dx + y * dy)]
        ells_f = [-2.0 * dyf, 2.0 * (xf * dxf + yf * dyf)]
        shapes = [y, -0.5 * (x**2 + y**2 - (bw**2)[:, None])]
    else:
        ells = [2.0 * dx]  # heave force F_Y
        ells_f = [2.0 * dxf]
        shapes = [-(x - bw[:, None])]

    # Multipoles per section: Ψ_m − Ψ_m(π/2) = psi0 + K̄ psi1 on the points, L_k[φ_m] = f0 + K̄ f1.
    ns, nj = a1_s.shape[0], theta.shape[0]
    th_all = np.concatenate([theta, [0.5 * math.pi]])
    psi0 = np.empty((ns, nj, n))
    psi1 = np.empty((ns, nj, n))
    f0 = np.empty((len(ells), ns, n))
    f1 = np.empty((len(ells), ns, n))
    for k in range(n):
        g, h = _multipole_terms(a1_s, a3_s, th_all, k + 1, antisymmetric, higher)
        # W = g + iK̄h:  Ψ = Im g + K̄ Re h,  Φ = Re g − K̄ Im h.
        psi0[:, :, k] = g.imag[:, :nj] - g.imag[:, nj:]
        psi1[:, :, k] = h.real[:, :nj] - h.real[:, nj:]
        gf, hf = _multipole_terms(a1_s, a3_s, theta_f, k + 1, antisymmetric, higher)
        for i, ell in enumerate(ells_f):
            f0[i, :, k] = np.sum(gf.real * ell * weights_f, axis=1)
            f1[i, :, k] = -np.sum(hf.imag * ell * weights_f, axis=1)
    p0w = psi0 * weights[None, :, None]
    p1w = psi1 * weights[None, :, None]
    g00 = np.einsum("sjm,sjn->smn", p0w, psi0)
    g01 = np.einsum("sjm,sjn->smn", p0w, psi1)
    g11 = np.einsum("sjm,sjn->smn", p1w, psi1)

    shape_p0 = [np.einsum("sjm,sj->sm", p0w, g) for g in shapes]
    shape_p1 = [np.einsum("sjm,sj->sm", p1w, g) for g in shapes]
    gram_sym = g01 + np.swapaxes(g01, 1, 2)
    shape_gg = [np.einsum("sj,sj->s", g * weights, g) for g in shapes]

    def solve_chunk(sec: NDArray[np.intp], kbar: _Array,
                    e1: tuple[_CArray, _CArray] | None) -> tuple[list[_CArray], list[list[_CArray]], _Array,
                                                                  list[_CArray]]:
        # Wave singularity and its regular partner on the points (z = X + iY) and at the waterline.
        kv = kbar[:, None]
        zc = (x + 1j * y)[sec]
        w_pts = 1j * kv * zc
        w_wl = 1j * kbar * bw[sec]
        exp_pts, exp_wl = np.exp(w_pts), np.exp(w_wl)
        e1_pts, e1_wl = (_scaled_exp1(w_pts), _scaled_exp1(w_wl)) if e1 is None else e1
        src_pts = e1_pts + 1j * math.pi * exp_pts  # W_s = e^w [E1(w) + iπ]
        src_wl = e1_wl + 1j * math.pi * exp_wl
        if antisymmetric:
            # Dipole K̄·W_d = −1/z + iK̄ W_s, far field c = −K̄π e^(iKz); partner W_r = −ic e^(iKz) = iK̄π e^w.
            sing, sing_wl = -1.0 / zc + 1j * kv * src_pts, -1.0 / bw[sec] + 1j * kbar * src_wl
            reg, reg_wl = 1j * kv * math.pi * exp_pts, 1j * kbar * math.pi * exp_wl
        else:
            # Source, far field c = iπ e^(iKz); partner W_r = π e^w.
            sing, sing_wl = src_pts, src_wl
            reg, reg_wl = math.pi * exp_pts, math.pi * exp_wl
        wave_psi = (sing.imag - sing_wl.imag[:, None]) + 1j * (reg.imag - reg_wl.imag[:, None])  # C, (P, J)
        wave_phi = sing.real + 1j * reg.real  # Φ_s + iΦ_r on the points

        kb = kbar[:, None, None]
        gram = g00[sec] + kb * gram_sym[sec] + (kb * kb) * g11[sec]
        proj_c = np.einsum("pjm,pj->pm", p0w[sec], wave_psi) + kv * np.einsum("pjm,pj->pm", p1w[sec], wave_psi)
        cols = [proj_c.real, proj_c.imag]
        for ib in range(len(shapes)):
            cols.append(shape_p0[ib][sec] + kv * shape_p1[ib][sec])
        proj = np.stack(cols, axis=-1)  # (P, N, 2 + n_shapes)
        # Jacobi scaling keeps the normal equations well conditioned from K̄ → 0 to large K̄.
        d = np.sqrt(np.einsum("pnn->pn", gram))
        d = np.where(d > 0.0, d, 1.0)
        coef = np.linalg.solve(gram / (d[:, :, None] * d[:, None, :]), proj / d[:, :, None]) / d[:, :, None]
        coef_c = coef[..., 0] + 1j * coef[..., 1]
        cc = np.sum(np.abs(wave_psi) ** 2 * weights, axis=1) - np.einsum("pm,pm->p", np.conj(proj_c), coef_c).real
        wave_load = [np.einsum("pj,pj->p", wave_phi, (ell * weights)[sec]) for ell in ells]
        strength, force, multipoles = [], [], []
        residual = np.zeros(kbar.shape)
        for ib, g in enumerate(shapes):
            coef_g = coef[..., 2 + ib]
            proj_g = proj[..., 2 + ib]
            gg = shape_gg[ib][sec]
            cg = np.einsum("pj,pj->p", np.conj(wave_psi) * weights, g[sec]) - np.einsum("pm,pm->p", np.conj(proj_c),
                                                                                         coef_g)
            eg = gg - np.einsum("pm,pm->p", proj_g, coef_g)  # ⟨(1−Π)g, (1−Π)g⟩
            # A shape that vanishes identically (roll of a circle about its centre: g is rounding noise) moves no
            # water at all.
            moving = gg > 1e-20
            s = np.where(moving, cg / cc, 0.0)
            strengths = np.where(moving[:, None], coef_g - s[:, None] * coef_c, 0.0)
            res2 = np.where(moving, eg - np.abs(cg) ** 2 / cc, 0.0)
            residual = np.maximum(residual, np.sqrt(np.maximum(res2, 0.0) / np.where(moving, gg, 1.0)))
            loads = []
            for i in range(len(ells)):
                lm = f0[i][sec] + kv * f1[i][sec]
                loads.append(s * wave_load[i] + np.einsum("pm,pm->p", strengths, lm))
            strength.append(s)
            force.append(loads)
            multipoles.append(strengths)
        return strength, force, residual, multipoles

    # Pairs are solved in chunks that keep the (pairs, points, multipoles) arrays to a few tens of MB.
    n_pairs = kbar.shape[0]
    chunk = max(1, 2_000_000 // (nj * n + n * n + 8 * nj))
    parts = []
    for lo in range(0, n_pairs, chunk):
        sl = slice(lo, lo + chunk)
        parts.append(solve_chunk(sec[sl], kbar[sl], None if e1 is None else (e1[0][sl], e1[1][sl])))
    n_shapes = len(shapes)
    strength = [np.concatenate([p[0][i] for p in parts]) for i in range(n_shapes)]
    force = [[np.concatenate([p[1][i][k] for p in parts]) for k in range(len(ells))] for i in range(n_shapes)]
    residual = np.concatenate([p[2] for p in parts])
    multipoles = [np.concatenate([p[3][i] for p in parts]) for i in range(n_shapes)]
    return _ModeResult(strength, force, residual, multipoles)


def _multipole_ladder(n_multipoles: int, max_multipoles: int) -> list[int]:
    """Multipole counts tried in turn: n, 2n, 4n, … up to max_multipoles."""
    ladder = [n_multipoles]
    while ladder[-1] < max_multipoles:
        ladder.append(min(2 * ladder[-1], max_multipoles))
    return ladder


def _solve_adaptive(a1_s: _Array, a3_s: _Array, sec: NDArray[np.intp], kbar: _Array, ladder: list[int],
                    start: NDArray[np.intp], n_points: int | None, tolerance: float, antisymmetric: bool,
                    cache: _SourceCache, higher: _Array | None = None,
                    keep_multipoles: bool = False) -> tuple[_ModeResult, NDArray[np.int_]]:
    """Solve each pair from its starting level of the ladder on, re-solving it with the next level while its
    boundary-condition residual exceeds ``tolerance``. Returns the merged result and the count used per pair.
    The default number of points, ``max(24, 2N)``, grows by 4 per close-fit term beyond a3 (``higher``). With
    ``keep_multipoles`` the multipole strengths are kept too, zero-padded to the last level of the ladder."""
    extra = 0 if higher is None else 4 * higher.shape[1]
    n_pairs = kbar.shape[0]
    n_shapes = 2 if antisymmetric else 1
    multipoles = [np.zeros((n_pairs, ladder[-1]), dtype=complex) for _ in range(n_shapes)] if keep_multipoles \
        else None
    strength = [np.zeros(n_pairs, dtype=complex) for _ in range(n_shapes)]
    force = [[np.zeros(n_pairs, dtype=complex) for _ in range(n_shapes)] for _ in range(n_shapes)]
    residual = np.zeros(n_pairs)
    used = np.zeros(n_pairs, dtype=int)
    failing = np.zeros(n_pairs, dtype=bool)
    for level, n in enumerate(ladder):
        active = np.flatnonzero(failing | (start == level))
        if active.size == 0:
            continue
        pts = max(24, 2 * n + extra) if n_points is None else int(n_points)
        sub = _solve_pairs(a1_s, a3_s, sec[active], kbar[active], n, pts, antisymmetric, cache.get(pts, active),
                           higher)
        for i in range(n_shapes):
            strength[i][active] = sub.strength[i]
            for k in range(n_shapes):
                force[i][k][active] = sub.force[i][k]
            if multipoles is not None:
                multipoles[i][active] = 0.0
                multipoles[i][active, :n] = sub.multipoles[i]
        residual[active] = sub.residual
        used[active] = n
        failing[:] = False
        failing[active] = sub.residual > tolerance
    return _ModeResult(strength, force, residual, multipoles), used


def lewis_section_coefficients(lewis: LewisCoefficients, omega: ArrayLike, *, rho: float = RHO_SEAWATER,
                               gravity: float = GRAVITY, n_multipoles: int = 12, max_multipoles: int = 96,
                               residual_tolerance: float = 2e-3, n_points: int | None = None) -> SectionCoefficients:
    """Frequency-dependent added mass and damping of Lewis sections by the Ursell-Tasai method.

    See the module docstring for the formulation (Ursell 1949; Tasai 1959, 1961; de Jong 1973; Journée &
    Adegeest 2003). All (section, frequency) pairs are solved as one batch: the multipole Gram matrices are
    assembled as ``G0 + K̄ G1 + K̄² G2`` from per-section matrices and solved by one batched ``numpy.linalg.solve``;
    there is no Python loop over sections or frequencies (only over the multipole order and the refinement
    levels below).

    Convergence: the multipole series converges algebraically, slowly where the Lewis mapping comes close to a
    cusp (flat sections H0 = B/2T ≫ 1 at the waterline, narrow ones H0 ≪ 1 at the keel, bulbous ones near the
    upper σ bound at the bilge) and at high frequency. Every pair is first solved with ``n_multipoles`` (or, for
    flat and narrow sections, with the first of ``n_multipoles·2^k`` that reaches ``2.4·max(H0, 1/H0)``: H0 = 10
    starts at 24, H0 = 20 at 48); pairs whose relative least-squares residual of the body boundary condition
    exceeds ``residual_tolerance`` are solved again with twice as many, and so on up to ``max_multipoles``.
    With the defaults the coefficients are within about 0.5 % of their peak values (against N = 300) for
    0.05 ≤ H0 ≤ 20 and ``ω' = ω sqrt(B/2g) ≤ 4``; the residual that remains is returned (``residual_heave``,
    ``residual_sway_roll``) so that unconverged pairs can be recognised.

    The same solver runs on close-fit sections
    (``physics.hydrodynamics.close_fit.close_fit_section_coefficients``), of which the Lewis form is the
    two-term case.

    Args:
        lewis: Lewis coefficients of n sections (see :func:`lewis_coefficients`).
        omega: circular frequencies ω > 0 [rad/s], shape (n_omega,) or scalar.
        rho: water density [kg/m³].
        gravity: acceleration of gravity [m/s²].
        n_multipoles: number N of multipoles per symmetry class on the first pass.
        max_multipoles: the most multipoles used by the refinement (``= n_multipoles`` disables it).
        residual_tolerance: relative boundary-condition residual above which a pair is refined.
        n_points: Gauss-Legendre points on the half contour, for the least-squares boundary condition and for the
            pressure integral of the wave terms (default ``max(24, 2N)`` for each N used).

    Returns:
        :class:`SectionCoefficients` with arrays of shape (n_sections, n_omega).

    Raises:
        ValueError: if a frequency is not positive and finite, or the numbers of terms are inconsistent.
    """
    result = mapped_section_coefficients(lewis.scale, lewis.a1, lewis.a3, None, lewis.degenerate, lewis.breadth,
                                         lewis.draught, infinite_frequency_added_mass(lewis, rho), omega, rho=rho,
                                         gravity=gravity, n_multipoles=n_multipoles, max_multipoles=max_multipoles,
                                         residual_tolerance=residual_tolerance, n_points=n_points)
    return replace(result, lewis=lewis)


def mapped_section_coefficients(scale: ArrayLike, a1: ArrayLike, a3: ArrayLike, higher: ArrayLike | None,
                                degenerate: ArrayLike, breadth: ArrayLike, draught: ArrayLike,
                                infinite: InfiniteFrequencyAddedMass, omega: ArrayLike, *, rho: float = RHO_SEAWATER,
                                gravity: float = GRAVITY, n_multipoles: int = 12, max_multipoles: int = 96,
                                residual_tolerance: float = 2e-3, n_points: int | None = None) -> SectionCoefficients:
    """The Ursell-Tasai solution on sections mapped by ``z = M(ζ + a1/ζ + a3/ζ³ + Σ a_(2n−1)/ζ^(2n−1))``.

    The shared solver of :func:`lewis_section_coefficients` (``higher = None``) and of close-fit sections
    (``higher`` = a5, a7, …, shape (n_sections, N − 2)); see the former for the method and the convergence
    control. ``infinite`` holds the ω → ∞ added masses of the same sections, which scale the damping residuals.
    The returned ``lewis`` field is ``None`` (the callers set it).

    Args:
        scale, a1, a3: mapping scale M [m] and the first two coefficients, (n_sections,).
        higher: further coefficients (n_sections, N − 2), or ``None``.
        degenerate: True for sections of zero breadth or draught (all coefficients zero there).
        breadth, draught: waterline breadth and draught [m] (they choose the starting number of multipoles).
        infinite: :class:`InfiniteFrequencyAddedMass` of the sections.
        omega, rho, gravity, n_multipoles, max_multipoles, residual_tolerance, n_points: see
            :func:`lewis_section_coefficients`.
    """
    om, n_sec, n_om, solution = _solve_sections(scale, a1, a3, higher, degenerate, breadth, draught, omega,
                                                gravity, n_multipoles, max_multipoles, residual_tolerance, n_points)
    names = ("a22", "b22", "a33", "b33", "a44", "b44", "a24", "b24", "ah", "as", "ar", "dh", "ds", "dr", "dc",
             "resh", "resa")
    out = {name: np.zeros((n_sec, n_om)) for name in names}
    used_h = np.zeros((n_sec, n_om), dtype=int)
    used_a = np.zeros((n_sec, n_om), dtype=int)
    if solution is not None:
        valid, m_s, sec, om_p, kbar = solution.valid, solution.scale, solution.sec, solution.omega, solution.kbar
        heave, anti, nh, na = solution.heave, solution.anti, solution.used_heave, solution.used_anti
        res = _coefficients(heave, anti, m_s[sec], om_p, kbar, rho)
        # Difference of the pressure-integral and far-field dampings in units of ω·a(∞) of the mode.
        inf = InfiniteFrequencyAddedMass(*(np.asarray(v, dtype=float)[valid] for v in infinite))
        scales = {"dh": ("b33", inf.a33), "ds": ("b22", inf.a22), "dr": ("b44", inf.a44),
                  "dc": ("b24", np.sqrt(inf.a22 * inf.a44))}
        for key, (name, a_inf) in scales.items():
            a_p = a_inf[sec]
            res[key] = np.where(a_p > 0.0, (res[name + "p"] - res[name]) / (om_p * np.where(a_p > 0.0, a_p, 1.0)),
                                0.0)
        for name in names:
            out[name][valid] = res[name].reshape(valid.size, n_om)
        used_h[valid] = nh.reshape(valid.size, n_om)
        used_a[valid] = na.reshape(valid.size, n_om)
    return SectionCoefficients(omega=om, a22=out["a22"], b22=out["b22"], a33=out["a33"], b33=out["b33"],
                               a44=out["a44"], b44=out["b44"], a24=out["a24"], b24=out["b24"],
                               wave_amplitude_heave=out["ah"], wave_amplitude_sway=out["as"],
                               wave_amplitude_roll=out["ar"], damping_residual_heave=out["dh"],
                               damping_residual_sway=out["ds"], damping_residual_roll=out["dr"],
                               damping_residual_coupling=out["dc"],
                               residual_heave=out["resh"], residual_sway_roll=out["resa"],
                               multipoles_heave=used_h, multipoles_sway_roll=used_a, lewis=None)


@dataclass(frozen=True)
class _SectionSolution:
    """The multipole solutions of the non-degenerate sections ``valid``, per (section, frequency) pair."""

    valid: NDArray[np.intp]  # indices of the solved sections, (ns,)
    scale: _Array  # M of the solved sections, (ns,)
    a1: _Array
    a3: _Array
    higher: _Array | None
    sec: NDArray[np.intp]  # section (among the solved ones) of each pair, (P,)
    omega: _Array  # frequency of each pair, (P,)
    kbar: _Array  # K̄ = ω²M/g of each pair, (P,)
    heave: _ModeResult
    anti: _ModeResult
    used_heave: NDArray[np.int_]
    used_anti: NDArray[np.int_]


def _solve_sections(scale: ArrayLike, a1: ArrayLike, a3: ArrayLike, higher: ArrayLike | None, degenerate: ArrayLike,
                    breadth: ArrayLike, draught: ArrayLike, omega: ArrayLike, gravity: float, n_multipoles: int,
                    max_multipoles: int, residual_tolerance: float, n_points: int | None,
                    keep_multipoles: bool = False) -> tuple[_Array, int, int, _SectionSolution | None]:
    """Validate the input and solve the heave and sway/roll problems of all non-degenerate sections (the solver of
    :func:`mapped_section_coefficients`). Returns the frequencies, the numbers of sections and frequencies, and
    the solution (``None`` when every section is degenerate)."""
    om = np.atleast_1d(np.asarray(omega, dtype=float)).ravel()
    if not np.all(np.isfinite(om)) or np.any(om <= 0.0):
        raise ValueError("frequencies must be positive and finite (the 2D heave added mass diverges as ω → 0)")
    if n_multipoles < 1 or max_multipoles < n_multipoles:
        raise ValueError("need 1 <= n_multipoles <= max_multipoles")
    if n_points is not None and n_points <= max_multipoles:
        raise ValueError("n_points must exceed max_multipoles")
    scale_all = np.asarray(scale, dtype=float)
    n_sec, n_om = scale_all.shape[0], om.shape[0]
    valid = np.flatnonzero(~np.asarray(degenerate))
    if not valid.size:
        return om, n_sec, n_om, None
    m_s = scale_all[valid]
    a1_s = np.asarray(a1, dtype=float)[valid]
    a3_s = np.asarray(a3, dtype=float)[valid]
    higher_s = None
    if higher is not None and np.shape(higher)[1] > 0:
        higher_s = np.asarray(higher, dtype=float).reshape(n_sec, -1)[valid]
    sec = np.repeat(np.arange(valid.size), n_om)
    om_p = np.tile(om, valid.size)
    kbar = om_p**2 / gravity * m_s[sec]
    ladder = _multipole_ladder(n_multipoles, max_multipoles)
    # Near-cusp forms start higher: N ≥ 2.4·max(H0, 1/H0) keeps flat and narrow forms within ~0.3 %.
    h0 = np.asarray(breadth, dtype=float)[valid] / (2.0 * np.asarray(draught, dtype=float)[valid])
    need = 2.4 * np.maximum(h0, 1.0 / h0)
    start_s = np.minimum(np.searchsorted(np.asarray(ladder, dtype=float), need - 1e-9), len(ladder) - 1)
    start = start_s[sec]
    cache = _SourceCache(a1_s, a3_s, sec, kbar, higher_s)
    heave, nh = _solve_adaptive(a1_s, a3_s, sec, kbar, ladder, start, n_points, residual_tolerance, False, cache,
                                higher_s, keep_multipoles)
    anti, na = _solve_adaptive(a1_s, a3_s, sec, kbar, ladder, start, n_points, residual_tolerance, True, cache,
                               higher_s, keep_multipoles)
    return om, n_sec, n_om, _SectionSolution(valid, m_s, a1_s, a3_s, higher_s, sec, om_p, kbar, heave, anti, nh, na)


def _coefficients(heave: _ModeResult, anti: _ModeResult, m: _Array, om: _Array, kbar: _Array,
                  rho: float) -> dict[str, _Array]:
    """Dimensional coefficients (body convention) from the solutions per unit body velocity, per pair."""
    res: dict[str, _Array] = {}
    # Heave: a = −ρM² Re Q, Q = L[Φ̃] per unit velocity; far field A = c s with |c| = π; b = ρωM²|A|².
    q33 = heave.force[0][0]
    res["a33"] = -rho * m**2 * q33.real
    amp_h = math.pi * np.abs(heave.strength[0])
    res["b33"] = rho * om * m**2 * amp_h**2
    res["b33p"] = -rho * om * m**2 * q33.imag
    res["ah"] = kbar * amp_h
    res["resh"] = heave.residual
    # Sway (shape 0) and roll (shape 1); loads: 0 = sway force, 1 = roll moment (plane X, Y down, X→Y).
    q22 = anti.force[0][0]
    q42 = anti.force[0][1]  # roll moment of the sway motion (the better determined of q42 = q24)
    q44 = anti.force[1][1]
    res["a22"] = -rho * m**2 * q22.real
    res["a44"] = -rho * m**4 * q44.real
    # The plane (X, Y down, rotation X→Y) is left-handed against the body (y, z up, roll y→z): the sway-roll
    # coupling changes sign; a22 and a44 do not.
    res["a24"] = rho * m**3 * q42.real
    # Far-field amplitudes per unit sway velocity and per unit roll rate (c = −K̄π for both):
    # b_ij = ρ ω Re(A_i conj(A_j)), positive semi-definite.
    c_dipole = -kbar * math.pi
    amp_s = c_dipole * anti.strength[0]
    amp_r = c_dipole * anti.strength[1]
    res["b22"] = rho * om * m**2 * np.abs(amp_s) ** 2
    res["b44"] = rho * om * m**4 * np.abs(amp_r) ** 2
    res["b24"] = -rho * om * m**3 * (amp_s * np.conj(amp_r)).real
    res["b24p"] = rho * om * m**3 * q42.imag
    res["b22p"] = -rho * om * m**2 * q22.imag
    res["b44p"] = -rho * om * m**4 * q44.imag
    res["as"] = kbar * np.abs(amp_s)
    res["ar"] = kbar * m * np.abs(amp_r)
    res["resa"] = anti.residual
    return res


@dataclass(frozen=True)
class SectionPotentials:
    """Radiation potentials of sections on their contours, per unit velocity; body convention, port half.

    The contour runs from the keel (θ → 0) to the port waterline (θ → π/2) on Gauss-Legendre points of θ; the
    starboard half is the mirror image ``y → −y``, on which the heave potential is the same and the sway and roll
    potentials change sign. With the normal ``n`` out of the hull into the water, ``n dl = (dz, −dy) dθ`` in
    (y, z) on the port half, and the potentials satisfy ``∂φ_j/∂n = n_j`` with ``n_2 = n_y``, ``n_3 = n_z`` and
    ``n_4 = y n_z − z n_y`` (roll about the origin in the waterline). Their pressure integral is the
    radiation force: ``ρ ∮ φ_j n_i dl = −(a_ij + i b_ij/ω)`` (time factor ``e^(−iωt)``).

    Attributes:
        omega: frequencies [rad/s], (n_omega,).
        theta: contour parameter of the points [rad], (n_theta,).
        weights: Gauss-Legendre weights of the points [rad], (n_theta,).
        y, z: points of the port half contour [m], (n_sections, n_theta) (z up from the waterline, ≤ 0).
        dy, dz: their derivatives with respect to θ [m/rad], (n_sections, n_theta).
        sway, heave, roll: potentials per unit velocity [m] (per unit roll rate [m²]), complex, (n_sections,
            n_omega, n_theta); zero on degenerate sections.
    """

    omega: _Array
    theta: _Array
    weights: _Array
    y: _Array
    z: _Array
    dy: _Array
    dz: _Array
    sway: _CArray
    heave: _CArray
    roll: _CArray


def _wave_potential(zc: _CArray, kbar: _Array, antisymmetric: bool) -> _CArray:
    """``Φ_s + iΦ_r`` of the wave source (heave) or dipole (sway, roll) at the points ``zc = X + iY`` (M = 1)."""
    kv = kbar[:, None]
    w = 1j * kv * zc
    exp_w = np.exp(w)
    src = _scaled_exp1(w) + 1j * math.pi * exp_w
    if antisymmetric:
        return (-1.0 / zc + 1j * kv * src).real + 1j * (1j * kv * math.pi * exp_w).real
    return src.real + 1j * (math.pi * exp_w).real


def mapped_section_potentials(scale: ArrayLike, a1: ArrayLike, a3: ArrayLike, higher: ArrayLike | None,
                              degenerate: ArrayLike, breadth: ArrayLike, draught: ArrayLike, omega: ArrayLike, *,
                              n_theta: int = 64, gravity: float = GRAVITY, n_multipoles: int = 12,
                              max_multipoles: int = 96, residual_tolerance: float = 2e-3,
                              n_points: int | None = None) -> SectionPotentials:
    """The radiation potentials of the Ursell-Tasai solution (:func:`mapped_section_coefficients`) on the contour.

    The same solution, ``Φ̃ = s (Φ_s + iΦ_r) + Σ_m P_m φ_m`` with ``φ_m = Re g_m − K̄ Im h_m`` (module docstring),
    evaluated on ``n_theta`` Gauss-Legendre points of the half contour and made dimensional (M Φ̃ per unit
    velocity, M² Φ̃ per unit roll rate) in the body convention: the Ursell plane's heave is downwards and its
    rotation from X to Y is roll starboard side up, so heave and roll change sign, sway does not. These are the
    sectional potentials of the Haskind relation in strip theory (Salvesen, Tuck & Faltinsen 1970, eq. 36;
    :mod:`~ship_sim_ros.physics.hydrodynamics.diffraction`).

    Args:
        scale, a1, a3, higher, degenerate, breadth, draught: the mappings, as for
            :func:`mapped_section_coefficients`.
        omega: frequencies ω > 0 [rad/s], (n_omega,).
        n_theta: points on the half contour.
        gravity, n_multipoles, max_multipoles, residual_tolerance, n_points: see
            :func:`lewis_section_coefficients`.
    """
    om, n_sec, n_om, solution = _solve_sections(scale, a1, a3, higher, degenerate, breadth, draught, omega,
                                                gravity, n_multipoles, max_multipoles, residual_tolerance, n_points,
                                                keep_multipoles=True)
    theta, weights = _gauss_legendre_half_pi(n_theta)
    shape = (n_sec, n_theta)
    y, z, dy, dz = np.zeros(shape), np.zeros(shape), np.zeros(shape), np.zeros(shape)
    potentials = {name: np.zeros((n_sec, n_om, n_theta), dtype=complex) for name in ("sway", "heave", "roll")}
    if solution is not None:
        sol = solution
        m_s = sol.scale
        x_u, y_u, dx_u, dy_u = _contour(sol.a1, sol.a3, theta, sol.higher)
        y[sol.valid], z[sol.valid] = m_s[:, None] * x_u, -m_s[:, None] * y_u
        dy[sol.valid], dz[sol.valid] = m_s[:, None] * dx_u, -m_s[:, None] * dy_u
        zc = (x_u + 1j * y_u)[sol.sec]
        for antisymmetric, result in ((False, sol.heave), (True, sol.anti)):
            n_max = result.multipoles[0].shape[1]
            real_g = np.empty((m_s.size, n_theta, n_max))
            imag_h = np.empty((m_s.size, n_theta, n_max))
            for k in range(n_max):
                g, h = _multipole_terms(sol.a1, sol.a3, theta, k + 1, antisymmetric, sol.higher)
                real_g[:, :, k], imag_h[:, :, k] = g.real, h.imag
            wave = _wave_potential(zc, sol.kbar, antisymmetric)
            names = ("sway", "roll") if antisymmetric else ("heave",)
            for shape_index, name in enumerate(names):
                p = result.multipoles[shape_index].reshape(m_s.size, n_om, n_max)
                kbar = sol.kbar.reshape(m_s.size, n_om, 1)
                phi = (result.strength[shape_index][:, None] * wave).reshape(m_s.size, n_om, n_theta)
                phi += np.einsum("som,sjm->soj", p, real_g) - kbar * np.einsum("som,sjm->soj", p, imag_h)
                factor = {"sway": m_s, "heave": -m_s, "roll": -m_s**2}[name]
                phi *= factor[:, None, None]
                potentials[name][sol.valid] = phi
    return SectionPotentials(om, theta, weights, y, z, dy, dz, potentials["sway"], potentials["heave"],
                             potentials["roll"])


def lewis_section_potentials(lewis: LewisCoefficients, omega: ArrayLike, *, n_theta: int = 64,
                             gravity: float = GRAVITY, **solver) -> SectionPotentials:
    """:func:`mapped_section_potentials` of Lewis sections (``solver``: the multipole settings of
    :func:`lewis_section_coefficients`)."""
    return mapped_section_potentials(lewis.scale, lewis.a1, lewis.a3, None, lewis.degenerate, lewis.breadth,
                                     lewis.draught, omega, n_theta=n_theta, gravity=gravity, **solver)


def section_coefficients(breadth: ArrayLike, draught: ArrayLike, area_coefficient: ArrayLike, omega: ArrayLike, *,
                         rho: float = RHO_SEAWATER, gravity: float = GRAVITY, n_multipoles: int = 12,
                         max_multipoles: int = 96, residual_tolerance: float = 2e-3,
                         n_points: int | None = None) -> SectionCoefficients:
    """Lewis mapping (:func:`lewis_coefficients`) followed by :func:`lewis_section_coefficients`.

    Args:
        breadth: waterline breadths B [m], (n_sections,).
        draught: draughts T [m], (n_sections,).
        area_coefficient: area coefficients σ = S/(BT) [-], (n_sections,).
        omega: circular frequencies [rad/s], (n_omega,).
        rho, gravity, n_multipoles, max_multipoles, residual_tolerance, n_points: see
            :func:`lewis_section_coefficients`.

    Returns:
        :class:`SectionCoefficients`, arrays (n_sections, n_omega).
    """
    return lewis_section_coefficients(lewis_coefficients(breadth, draught, area_coefficient), omega, rho=rho,
                                      gravity=gravity, n_multipoles=n_multipoles, max_multipoles=max_multipoles,
                                      residual_tolerance=residual_tolerance, n_points=n_points)


def transfer_roll_reference(c22: ArrayLike, c24: ArrayLike, c44: ArrayLike,
                            z_ref: ArrayLike) -> tuple[_Array, _Array]:
    """Move sway-roll and roll coefficients from the waterline origin O to a point R on the centreline.

    R is at height ``z_ref`` above the waterline (body z up; a centre of gravity below the waterline has
    ``z_ref = KG − T < 0``. Public codes differ on the sign of the distance OG from the waterline to the roll
    axis (Kawahara's Ikeda code takes it positive downwards, i.e. ``OG = −z_ref``); this function takes only
    ``z_ref``, positive up as the body z axis). With
    ``v_O = v_R + z_ref·p`` and ``K_R = K_O + z_ref·F_y``:

        c24_R = c24_O + z_ref c22,
        c44_R = c44_O + 2 z_ref c24_O + z_ref² c22,

    valid for added masses (a) and dampings (b) alike; sway (c22) and heave are unchanged.

    Args:
        c22: sway coefficient(s) a22 or b22.
        c24: sway-roll coupling(s) about O.
        c44: roll coefficient(s) about O.
        z_ref: height(s) of the new reference point above the waterline [m] (broadcasts, e.g. (n_sections, 1)).

    Returns:
        ``(c24_R, c44_R)``.
    """
    c22a, c24a, c44a, z = (np.asarray(v, dtype=float) for v in (c22, c24, c44, z_ref))
    return c24a + z * c22a, c44a + 2.0 * z * c24a + z * z * c22a
