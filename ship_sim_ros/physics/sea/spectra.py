"""Wave spectra, directional spreading and the discretisation of an irregular sea into Airy components.

All spectra are one-sided angular-frequency densities S(ω) [m² s/rad] with ∫₀^∞ S dω = m₀ = H_s²/16
(H_s = H_m0 = 4 √m₀). Directions follow docs/conventions.md: a direction is where the waves travel *towards*,
radians from world +x, anticlockwise.

References:
    Journée, J.M.J. & Massie, W.W. (2001) *Offshore Hydromechanics*, TU Delft, ch. 5.
    Hasselmann, K. et al. (1973) Measurements of wind-wave growth and swell decay during the Joint North Sea Wave
        Project (JONSWAP). *Dtsch. Hydrogr. Z.* A8(12).
    ITTC (2017) Recommended Procedure 7.5-02-07-02.1, Seakeeping Experiments (two-parameter spectrum).
    Longuet-Higgins, M.S., Cartwright, D.E. & Smith, N.D. (1963) Observations of the directional spectrum of sea
        waves using the motions of a floating buoy. *Ocean Wave Spectra*, Prentice-Hall, 111-136.
    DNV (2010) DNV-RP-C205 Environmental conditions and environmental loads, §3.5.
    Jefferys, E.R. (1987) Directional seas should be ergodic. *Applied Ocean Research* 9(4):186-191.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from functools import lru_cache

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy import integrate, special

from .waves import Precision, WaveField

__all__ = [
    "SPECTRA",
    "bretschneider",
    "cos2s_spreading",
    "irregular_sea",
    "ittc",
    "jonswap",
    "peak_period_from_mean_period",
    "pierson_moskowitz",
    "significant_wave_height",
    "spectral_moment",
    "spectrum_by_name",
]

FloatArray = NDArray[np.float64]
SpectrumFunction = Callable[..., FloatArray]

JONSWAP_SIGMA_LOW = 0.07
"""JONSWAP peak width σ_a for ω ≤ ω_p (Hasselmann et al. 1973)."""
JONSWAP_SIGMA_HIGH = 0.09
"""JONSWAP peak width σ_b for ω > ω_p (Hasselmann et al. 1973)."""

DEFAULT_BAND = (0.6, 4.0)
"""Default discretisation band [ω_min, ω_max] in units of ω_p. For the Bretschneider shape the variance below
0.6 ω_p is exp(−1.25/0.6⁴) = 6.5e-5 of m₀ and above 4 ω_p it is 1 − exp(−1.25/4⁴) = 0.49 % of m₀ (H_s 0.25 % low);
for JONSWAP both fractions are smaller. The discretised sea is not rescaled to make up for the truncation."""

_GAUSS_NODES, _GAUSS_WEIGHTS = np.polynomial.legendre.leggauss(16)


def _check_sea_state(hs: float, tp: float) -> None:
    if not (math.isfinite(hs) and hs >= 0.0):
        raise ValueError(f"hs must be finite and non-negative, got {hs}")
    if not (math.isfinite(tp) and tp > 0.0):
        raise ValueError(f"tp must be finite and positive, got {tp}")


def _log_pm_shape(nu: FloatArray) -> FloatArray:
    """log of ν⁻⁵ exp(−5/4 ν⁻⁴), written without overflow for small ν."""
    return -1.25 * nu**-4 - 5.0 * np.log(nu)


def _dimensionless(omega: ArrayLike, tp: float) -> tuple[FloatArray, FloatArray, float]:
    w = np.asarray(omega, dtype=np.float64)
    omega_p = 2.0 * math.pi / tp
    positive = w > 0.0
    nu = np.where(positive, w / omega_p, 1.0)
    return nu, positive, omega_p


def bretschneider(omega: ArrayLike, hs: float, tp: float) -> FloatArray:
    """Bretschneider (two-parameter Pierson-Moskowitz, ITTC) spectrum S(ω) [m² s/rad].

        S(ω) = (5/16) H_s² ω_p⁴ ω⁻⁵ exp(−(5/4)(ω_p/ω)⁴),   ω_p = 2π/T_p

    (Journée & Massie 2001, ch. 5, written with T_p; ITTC 2017). It peaks at ω_p and integrates exactly to H_s²/16
    (∫ A ω⁻⁵ e^{−Bω⁻⁴} dω = A/(4B)). S = 0 for ω ≤ 0.
    """
    _check_sea_state(hs, tp)
    nu, positive, omega_p = _dimensionless(omega, tp)
    density = (5.0 * hs * hs / (16.0 * omega_p)) * np.exp(_log_pm_shape(nu))
    return np.where(positive, density, 0.0)


def pierson_moskowitz(omega: ArrayLike, hs: float, tp: float) -> FloatArray:
    """Pierson-Moskowitz spectrum in its two-parameter (H_s, T_p) form; identical to :func:`bretschneider`.

    The original one-parameter Pierson-Moskowitz spectrum of a fully developed sea is this shape with
    H_s and T_p tied by the wind speed; here both are free (Journée & Massie 2001, ch. 5).
    """
    return bretschneider(omega, hs, tp)


def ittc(omega: ArrayLike, hs: float, tp: float) -> FloatArray:
    """ITTC two-parameter spectrum, identical to :func:`bretschneider`, parametrised by (H_s, T_p).

    ITTC writes it with the mean period T₁ = 2π m₀/m₁ as S = 173 H_s² T₁⁻⁴ ω⁻⁵ exp(−691 T₁⁻⁴ ω⁻⁴); convert
    with :func:`peak_period_from_mean_period` (T_p = 1.2957 T₁).
    """
    return bretschneider(omega, hs, tp)


def peak_period_from_mean_period(t1: float) -> float:
    """Peak period T_p of the Bretschneider/ITTC spectrum whose mean period is T₁ = 2π m₀/m₁.

    For S = A ω⁻⁵ exp(−B ω⁻⁴) the moments are m_n = (A/4) B^{(n−4)/4} Γ(1 − n/4), so m₁/m₀ = B^{1/4} Γ(3/4) with
    B = (5/4) ω_p⁴, hence T_p = T₁ (5/4)^{1/4} Γ(3/4) = 1.2957 T₁.
    """
    if not (math.isfinite(t1) and t1 > 0.0):
        raise ValueError(f"t1 must be finite and positive, got {t1}")
    return t1 * 1.25**0.25 * math.gamma(0.75)


@lru_cache(maxsize=64)
def _jonswap_shape_integral(gamma: float) -> float:
    """I(γ) = ∫₀^∞ ν⁻⁵ exp(−5/4 ν⁻⁴) γ^{r(ν)} dν, ν = ω/ω_p (I(1) = 1/5), by adaptive quadrature."""

    def integrand(nu: float) -> float:
        if nu <= 0.0:
            return 0.0
        sigma = JONSWAP_SIGMA_LOW if nu <= 1.0 else JONSWAP_SIGMA_HIGH
        r = math.exp(-((nu - 1.0) ** 2) / (2.0 * sigma * sigma))
        return math.exp(-1.25 * nu**-4 - 5.0 * math.log(nu) + r * math.log(gamma))

    pieces = [(0.0, 1.0, [0.6, 0.8, 0.9, 0.95]), (1.0, 3.0, [1.05, 1.1, 1.2, 1.5, 2.0])]
    total = sum(
        integrate.quad(integrand, lo, hi, points=pts, epsabs=0.0, epsrel=1e-13, limit=200)[0] for lo, hi, pts in pieces
    )
    total += integrate.quad(integrand, 3.0, math.inf, epsabs=0.0, epsrel=1e-13, limit=200)[0]
    return total


def jonswap(omega: ArrayLike, hs: float, tp: float, gamma: float = 3.3) -> FloatArray:
    """JONSWAP spectrum S(ω) [m² s/rad] (Hasselmann et al. 1973), normalised so that ∫ S dω = H_s²/16.

        S(ω) = (H_s²/16) / (ω_p I(γ)) · ν⁻⁵ exp(−(5/4) ν⁻⁴) γ^{r},   ν = ω/ω_p,
        r = exp(−(ν − 1)²/(2σ²)),   σ = 0.07 for ω ≤ ω_p, 0.09 above,

    where I(γ) = ∫₀^∞ ν⁻⁵ exp(−(5/4) ν⁻⁴) γ^{r} dν is integrated numerically (adaptive quadrature, relative
    accuracy 1e-13) once per γ, so the variance is exact rather than approximated. Relative to the Bretschneider
    spectrum the shape is scaled by A_γ = 1/(5 I(γ)), which the empirical factor A_γ ≈ 1 − 0.287 ln γ of
    DNV-RP-C205 §3.5.5 approximates to within 2 % for 1 ≤ γ ≤ 7 (A_3.3 = 0.6558 exact
    vs 0.6573). γ = 1 gives :func:`bretschneider`; the peak is at ω_p for every γ. S = 0 for ω ≤ 0.

    Raises:
        ValueError: for γ < 1 or a non-finite γ, or a bad (H_s, T_p).
    """
    _check_sea_state(hs, tp)
    if not (math.isfinite(gamma) and gamma >= 1.0):
        raise ValueError(f"JONSWAP gamma must be finite and >= 1, got {gamma}")
    nu, positive, omega_p = _dimensionless(omega, tp)
    sigma = np.where(nu <= 1.0, JONSWAP_SIGMA_LOW, JONSWAP_SIGMA_HIGH)
    r = np.exp(-((nu - 1.0) ** 2) / (2.0 * sigma * sigma))
    scale = hs * hs / (16.0 * omega_p * _jonswap_shape_integral(float(gamma)))
    density = scale * np.exp(_log_pm_shape(nu) + r * math.log(gamma))
    return np.where(positive, density, 0.0)


SPECTRA: dict[str, SpectrumFunction] = {
    "jonswap": jonswap,
    "pierson_moskowitz": pierson_moskowitz,
    "bretschneider": bretschneider,
    "ittc": ittc,
}
"""Registry of spectra by name. All take (omega, hs, tp); ``jonswap`` also takes ``gamma``."""


def spectrum_by_name(name: str) -> SpectrumFunction:
    """Spectrum function registered under ``name`` (case-insensitive; '-' and ' ' read as '_').

    Raises:
        ValueError: naming the valid names, for an unknown name.
    """
    key = str(name).strip().lower().replace("-", "_").replace(" ", "_")
    try:
        return SPECTRA[key]
    except KeyError:
        raise ValueError(f"unknown wave spectrum {name!r}; valid names are: {', '.join(sorted(SPECTRA))}") from None


def cos2s_spreading(theta: ArrayLike, s: float, mean_direction: float = 0.0) -> FloatArray:
    """Longuet-Higgins cos-2s directional spreading function D(θ) [1/rad].

        D(θ) = C(s) cos^{2s}((θ − θ̄)/2),   C(s) = Γ(s + 1) / (2 √π Γ(s + 1/2)),

    with θ − θ̄ wrapped to [−π, π), so that ∫_{−π}^{π} D dθ = 1 for every s > 0 (Longuet-Higgins et al. 1963).
    The first circular moment is ∫ cos(θ − θ̄) D dθ = s/(s + 1); s ≈ 1 for wind sea, 10-25 for swell.
    """
    if not (math.isfinite(s) and s > 0.0):
        raise ValueError(f"spreading exponent s must be finite and positive, got {s}")
    delta = np.remainder(np.asarray(theta, dtype=np.float64) - mean_direction + math.pi, 2.0 * math.pi) - math.pi
    norm = math.exp(special.gammaln(s + 1.0) - special.gammaln(s + 0.5)) / (2.0 * math.sqrt(math.pi))
    return norm * np.maximum(np.cos(0.5 * delta), 0.0) ** (2.0 * s)


def _cos2s_inverse_cdf(u: FloatArray, s: float) -> FloatArray:
    """Direction offset Δ ∈ (−π, π) at cumulative probability u ∈ (0, 1) of the cos-2s spreading.

    With v = sin²(Δ/2) the density of |Δ| becomes that of a Beta(1/2, s + 1/2) variable, so
    P(|Δ| ≤ δ) = I_{sin²(δ/2)}(1/2, s + 1/2) (regularised incomplete beta function) and the inverse is exact.
    """
    centred = 2.0 * np.asarray(u, dtype=np.float64) - 1.0
    v = special.betaincinv(0.5, s + 0.5, np.abs(centred))
    return np.sign(centred) * 2.0 * np.arcsin(np.sqrt(v))


def irregular_sea(
    spectrum_name: str,
    hs: float,
    tp: float,
    mean_direction: float,
    *,
    gamma: float = 3.3,
    spreading_s: float | None = None,
    n_components: int = 100,
    n_directions: int = 1,
    omega_min: float | None = None,
    omega_max: float | None = None,
    seed: int | None = 0,
    depth: float = math.inf,
    precision: Precision = "mixed",
) -> WaveField:
    """Random-phase Airy discretisation of an irregular sea (Journée & Massie 2001, ch. 5).

    Frequencies: the band [ω_min, ω_max] (default :data:`DEFAULT_BAND` × ω_p) is cut into ``n_components`` bins
    of equal width Δω, and each component's frequency is drawn uniformly inside its bin. An equispaced grid
    ω_i = ω₀ + iΔω would make the record repeat (exactly when ω₀/Δω is an integer, its envelope always) after
    T_rep = 2π/Δω, only 29 T_p for the default band and 100 components, i.e. about 5 min for T_p = 10 s, well
    inside a 3-h run. With random frequencies the ω_i are incommensurate and the phase shifts ω_i T_rep are
    spread uniformly over 2π, so the record decorrelates instead of repeating.

    Amplitudes: a = sqrt(2 S(ω) Δω D(θ) Δθ), with S Δω taken as the exact variance of the bin (16-point
    Gauss-Legendre quadrature of S over the bin), so Σ a²/2 is the spectrum's variance within the band.

    Directions: long-crested (``spreading_s=None``) puts every component at ``mean_direction`` (direction of
    travel); ``n_directions`` must then be 1. Short-crested uses the cos-2s spreading about ``mean_direction``:
    each frequency bin holds ``n_directions`` components with D Δθ = 1/n_directions each, their directions drawn
    by stratified sampling of the spreading (one in each of ``n_directions`` equal-probability sectors, exact
    inverse cumulative distribution). The bin is split into ``n_directions`` equal sub-bins, one component at a
    random frequency in each, the sectors assigned to the sub-bins at random: no two components share a
    frequency, so the field is ergodic (Jefferys 1987), and two components of one bin are rarely close enough
    in frequency to beat slowly at a point. ``n_directions=1`` is the single-direction-per-frequency method.
    The field has n_components × n_directions components.

    Phases are uniform on [0, 2π). All randomness comes from ``numpy.random.default_rng(seed)``, drawn in a fixed
    order (frequency offsets, phases, directions, sector order), so the same arguments give the same sea and long- and
    short-crested seas of the same seed share frequencies and phases. For JONSWAP ``gamma`` sets the peak
    enhancement; the other spectra ignore it.

    Raises:
        ValueError: for an unknown spectrum (naming the valid ones) or inconsistent arguments.
    """
    spectrum = spectrum_by_name(spectrum_name)
    _check_sea_state(hs, tp)
    if int(n_components) != n_components or n_components < 1:
        raise ValueError(f"n_components must be a positive integer, got {n_components}")
    if int(n_directions) != n_directions or n_directions < 1:
        raise ValueError(f"n_directions must be a positive integer, got {n_directions}")
    if spreading_s is None and n_directions != 1:
        raise ValueError("a long-crested sea (spreading_s=None) has one direction; pass spreading_s or n_directions=1")
    if spreading_s is not None and not (math.isfinite(spreading_s) and spreading_s > 0.0):
        raise ValueError(f"spreading_s must be finite and positive, got {spreading_s}")
    n_components = int(n_components)
    n_directions = int(n_directions)

    omega_p = 2.0 * math.pi / tp
    lo = DEFAULT_BAND[0] * omega_p if omega_min is None else float(omega_min)
    hi = DEFAULT_BAND[1] * omega_p if omega_max is None else float(omega_max)
    if not (0.0 < lo < hi < math.inf):
        raise ValueError(f"need 0 < omega_min < omega_max < inf, got [{lo}, {hi}]")

    def density(w: FloatArray) -> FloatArray:
        if spectrum is jonswap:
            return jonswap(w, hs, tp, gamma)
        return spectrum(w, hs, tp)

    edges = np.linspace(lo, hi, n_components + 1)
    width = np.diff(edges)
    nodes = edges[:-1, None] + 0.5 * width[:, None] * (_GAUSS_NODES[None, :] + 1.0)
    bin_variance = 0.5 * width * (density(nodes) @ _GAUSS_WEIGHTS)  # ∫_bin S dω, shape (n_components,)

    rng = np.random.default_rng(seed)
    shape = (n_components, n_directions)
    sub_bin = np.arange(n_directions)[None, :]
    omega = edges[:-1, None] + width[:, None] * (sub_bin + rng.random(shape)) / n_directions
    phase = rng.uniform(0.0, 2.0 * math.pi, shape)
    if spreading_s is None:
        direction = np.full(shape, float(mean_direction))
    else:
        strata = (sub_bin + rng.random(shape)) / n_directions
        sector = np.argsort(rng.random(shape), axis=1)  # which direction sector each frequency sub-bin gets
        offsets = _cos2s_inverse_cdf(np.take_along_axis(strata, sector, axis=1), float(spreading_s))
        direction = np.remainder(mean_direction + offsets, 2.0 * math.pi)
    amplitude = np.sqrt(2.0 * np.repeat(bin_variance[:, None], n_directions, axis=1) / n_directions)
    return WaveField(amplitude.ravel(), omega.ravel(), direction.ravel(), phase.ravel(), depth, precision=precision)


def spectral_moment(omega: ArrayLike, density: ArrayLike, order: int = 0) -> float:
    """Spectral moment m_n = ∫ ω^n S(ω) dω of a sampled spectrum, trapezoidal rule over the given ω.

    m₀ is the variance of the elevation (H_s = 4√m₀), T₁ = 2π m₀/m₁, T_z = 2π √(m₀/m₂) (Journée & Massie 2001,
    ch. 5).
    """
    w = np.asarray(omega, dtype=np.float64)
    s = np.asarray(density, dtype=np.float64)
    return float(np.trapezoid(w**order * s, w))


def significant_wave_height(elevation_record: ArrayLike) -> float:
    """Significant wave height H_m0 = 4 σ_ζ = 4 √m₀ [m] of an elevation record (its mean removed)."""
    record = np.asarray(elevation_record, dtype=np.float64).ravel()
    if record.size < 2:
        raise ValueError("an elevation record needs at least two samples")
    return 4.0 * float(np.std(record))
