"""Linear (Airy) wave fields, regular and irregular, in deep water or water of finite depth.

Conventions (``docs/conventions.md``): world frame ENU with z up and z = 0 the calm free surface. A component
travels towards the world direction β (radians from +x, anticlockwise) and its elevation is

    ζ_n = a_n cos θ_n,    θ_n = k_n (x cos β_n + y sin β_n) − ω_n t + ε_n.

A field is the superposition of N such components (N = 0 is a calm sea, N = 1 a regular wave). First-order
potential-flow theory gives, per component (Journée & Massie, *Offshore Hydromechanics*, TU Delft 2001, ch. 5),
with C(z) = cosh k(z + h) and the deep-water limit h → ∞ in brackets:

    dispersion          ω² = g k tanh(k h)                              [ω² = g k]
    dynamic pressure    p_d = ρ g a cos θ · C(z)/cosh(k h)              [ρ g a e^{kz} cos θ]
    horizontal velocity u_h = a ω cos θ · C(z)/sinh(k h)                [a ω e^{kz} cos θ]   along β
    vertical velocity   w   = a ω sin θ · sinh k(z + h)/sinh(k h)       [a ω e^{kz} sin θ]
    local acceleration  ∂u_h/∂t = a ω² sin θ · C(z)/sinh(k h),  ∂w/∂t = −a ω² cos θ · sinh k(z + h)/sinh(k h).

Above the mean surface linear theory is undefined. Every depth-dependent factor is therefore evaluated with
Wheeler stretching (Wheeler 1970, "Method for calculating forces produced by irregular waves", *J. Petroleum
Technology* 22(3):359-367) at the stretched coordinate

    z_s = (z − ζ) h / (h + ζ)                                           [z_s = z − ζ],

which maps the instantaneous surface z = ζ to z_s = 0 and the sea bed z = −h to itself. Hence the total pressure
p = −ρ g z + p_d vanishes exactly on z = ζ (it is written internally as p = ρ g (ζ − z) + ρ g Σ a cos θ (F − 1),
F the depth factor, and F − 1 is exactly 0 at z_s = 0). Points above the surface get z_s > 0 and p < 0: they are
dry and the caller clips them; velocities there are the analytic continuation and are not physical.

Evaluation cost and precision: a field with N ≥ 2 components sums, per point, one cosine per component for ζ and
reuses it, with one expm1 per component, for p (:func:`component_sums`, compiled with numba; the cosine and
expm1 of :mod:`.vector_math` let the component loops vectorise). The default ``precision="mixed"`` takes the
phases relative to a nearby point (the queried points' centroid, or G in the Froude-Krylov kernel; phase constants
reduced modulo 2π in float64) and evaluates cos/exp and the component sums in float32, 8 lanes at a time, returning
float64: 160,000 point-components in ≈ 0.17 ms on the development machine. Its error is ≲ 1e-6 of the summed
amplitude, set by the float32 phases, far below the error of linear theory, and the surface identity p(ζ) = 0 stays
exact. ``precision="double"`` keeps everything in float64 (reference mode). One-component fields (regular waves)
always use an exact float64 closed form; velocities and accelerations are always float64.
"""

from __future__ import annotations

import math
from typing import Literal

import numba
import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..common.constants import GRAVITY
from ..common.vector_math import EXPM1_IN_RANGE_LIMIT, cos_array, cos_of, expm1_in_range_of, expm1_of, vector_expm1

__all__ = ["WaveField", "component_phase", "encounter_frequency", "encounter_frequency_from_velocity", "wavenumber"]

FloatArray = NDArray[np.float64]
Precision = Literal["mixed", "double"]

_TWO_PI = 2.0 * math.pi
_DISPERSION_DEEP_Y = 20.0
"""Above this value of ω²h/g, tanh(kh) rounds to 1 in float64 (tanh 20 = 1 − 8.5e-18) and k = ω²/g exactly."""
_DEEP_KH = 40.0
"""Above this value of k h the sea-bed image term exp(−k(z + 2h)) of the depth factors is below e^{−40} = 4e-18
of the surface value and is dropped from the pressure."""


@numba.njit(inline="always")
def component_phase(phase: float, omega: float, kx: float, ky: float, t: float, x: float, y: float) -> float:
    """``θ = (k cos β x + k sin β y − ω t + ε) mod 2π`` of one component at (x, y) (module docstring)."""
    return (phase - omega * t + kx * x + ky * y) % _TWO_PI


@numba.njit(cache=True)
def regular_wave_phase_constant(t: float, x0: float, y0: float, parameters: np.ndarray) -> float:
    """``(ε − ω t + k cos β x₀ + k sin β y₀) mod 2π``: the phase at (x₀, y₀).

    The phase at a nearby point, ``k cos β (x − x₀) + k sin β (y − y₀) + constant``, then stays small
    (``parameters``: :meth:`WaveField.regular_parameters`).
    """
    return component_phase(parameters[5], parameters[4], parameters[1], parameters[2], t, x0, y0)


@numba.njit(inline="always")
def regular_wave_depth_factor(z: float, zeta: float, k: float, depth: float, e2: float) -> float:
    """``F(z_s) − 1`` of one component at height z under elevation ζ (module docstring; scalar, inlined).

    ``F − 1 = [expm1(k z_s) + e2 expm1(−k z_s)]/(1 + e2)`` at the Wheeler-stretched height z_s (depth 0: deep
    water, z_s = z − ζ), e2 = 0 where the sea-bed image term is dropped. Arithmetic only (:mod:`.vector_math`), so
    that a loop over points that calls it vectorises; the branches are loop-invariant.
    """
    arg = k * (z - zeta) if depth == 0.0 else k * ((z - zeta) * (depth / (depth + zeta)))
    factor = vector_expm1(arg)
    if e2 != 0.0:
        factor = (factor + e2 * vector_expm1(-arg)) / (1.0 + e2)
    return factor


@numba.njit(cache=True)
def regular_wave_depth_factors(z: np.ndarray, zeta: np.ndarray, parameters: np.ndarray) -> np.ndarray:
    """:func:`regular_wave_depth_factor` at flat arrays of heights z under elevations ζ.

    ``parameters`` is :meth:`WaveField.regular_parameters`: ``[a, k cos β, k sin β, k, ω, ε, h (0: deep), e2]``
    with ``e2 = exp(−2kh)`` where the sea-bed image term is kept (0 otherwise).
    """
    k, depth, e2 = parameters[3], parameters[6], parameters[7]
    factor = np.empty(z.size)
    if depth == 0.0:  # the loop-invariant cases spelled out, so that each loop vectorises
        for i in range(z.size):
            factor[i] = regular_wave_depth_factor(z[i], zeta[i], k, 0.0, 0.0)
    elif e2 == 0.0:
        for i in range(z.size):
            factor[i] = regular_wave_depth_factor(z[i], zeta[i], k, depth, 0.0)
    else:
        for i in range(z.size):
            factor[i] = regular_wave_depth_factor(z[i], zeta[i], k, depth, e2)
    return factor


@numba.njit(cache=True)
def _regular_wave_terms(x: np.ndarray, y: np.ndarray, z: np.ndarray, t: float,
                        parameters: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """ζ and the pressure correction ``ζ (F − 1)`` of one component at flat arrays of points (compiled, numba).

    Phases are taken relative to the points' centroid, so that :func:`vector_math.cos_array` sees small arguments.
    """
    n = x.size
    x0 = x.sum() / n if n else 0.0
    y0 = y.sum() / n if n else 0.0
    constant = regular_wave_phase_constant(t, x0, y0, parameters)
    theta = np.empty(n)
    for i in range(n):
        theta[i] = parameters[1] * (x[i] - x0) + parameters[2] * (y[i] - y0) + constant
    zeta = parameters[0] * cos_array(theta)
    return zeta, zeta * regular_wave_depth_factors(z, zeta, parameters)


@numba.njit(cache=True, fastmath={"reassoc", "contract"})
def component_sums(kx: np.ndarray, ky: np.ndarray, phase: np.ndarray, amplitude: np.ndarray, k: np.ndarray,
                    weight_near: np.ndarray, weight_far: np.ndarray, k_far: np.ndarray, has_far: bool, depth: float,
                    x: np.ndarray, y: np.ndarray, z: np.ndarray, with_pressure: bool) -> tuple[np.ndarray, np.ndarray]:
    """ζ = Σ a_n cos θ_n and Σ a_n cos θ_n (F_n(z_s) − 1) at points, compiled (numba), in the arrays' precision.

    ``kx, ky, phase, amplitude, k, ...`` are per component in the working precision (float32 for ``mixed``, float64
    for ``double``), ``x, y`` the points relative to the centroid in that precision, ``z`` float64 heights. The
    sums over components use :func:`vector_math.cos_of` and :func:`vector_math.expm1_of`, so that the loops
    vectorise; ``reassoc`` lets the compiler split those sums into lanes (the order of a float sum is otherwise
    fixed), which changes them only by rounding. Finite depth (``depth`` > 0): Wheeler stretching
    ``z_s = (z − ζ) h/(h + ζ)`` and, where the sea-bed image is kept (``has_far``),
    ``a (F − 1) = w_near expm1(k z_s) + w_far expm1(−k z_s)`` (module docstring).
    """
    n_points = x.size
    n = kx.size
    zeta_out = np.empty(n_points)
    correction_out = np.empty(n_points)
    cosines = np.empty(n, dtype=kx.dtype)
    working = np.zeros(1, dtype=kx.dtype)  # a zero of, and casts to, the working precision
    zero = working[0]
    # For |z_s| ≤ EXPM1_IN_RANGE_LIMIT / k_bound (136 m for k up to 0.64 rad/m) no argument of expm1 reaches its
    # clamps, and the unclamped form gives the same values with fewer operations (the loops may vectorise their
    # sums in another order: rounding only, as with reassoc).
    k_bound = 0.0
    for i in range(n):
        k_bound = max(k_bound, abs(float(k[i])), abs(float(k_far[i])))
    k_bound *= 1.0 + 1e-6  # the float32 product k z_s rounds up by less than this
    for p in range(n_points):
        xp, yp = x[p], y[p]
        zeta = zero
        for i in range(n):
            c = cos_of(kx[i] * xp + ky[i] * yp + phase[i])
            cosines[i] = c
            zeta += amplitude[i] * c
        zeta_out[p] = zeta
        if not with_pressure:
            continue
        zeta64 = zeta_out[p]
        stretched = z[p] - zeta64 if depth == 0.0 else (z[p] - zeta64) * (depth / (depth + zeta64))
        working[0] = stretched
        zs = working[0]
        correction = zero
        if not k_bound * abs(stretched) <= EXPM1_IN_RANGE_LIMIT:  # the clamped expm1, rarely needed
            if has_far:
                for i in range(n):
                    correction += cosines[i] * (weight_near[i] * expm1_of(k[i] * zs)
                                                + weight_far[i] * expm1_of(k_far[i] * zs))
            else:
                for i in range(n):
                    correction += amplitude[i] * cosines[i] * expm1_of(k[i] * zs)
        elif has_far:
            for i in range(n):
                correction += cosines[i] * (weight_near[i] * expm1_in_range_of(k[i] * zs)
                                            + weight_far[i] * expm1_in_range_of(k_far[i] * zs))
        else:
            for i in range(n):
                correction += amplitude[i] * cosines[i] * expm1_in_range_of(k[i] * zs)
        correction_out[p] = correction
    return zeta_out, correction_out


@numba.njit(cache=True)
def component_phase_constants(t: float, x0: float, y0: float, phase: np.ndarray, omega: np.ndarray, kx: np.ndarray,
                              ky: np.ndarray, working: np.ndarray) -> np.ndarray:
    """``(ε_n − ω_n t + k_n·(x₀, y₀)) mod 2π`` in float64, returned in the precision of ``working``."""
    out = np.empty(phase.size, dtype=working.dtype)
    for n in range(phase.size):
        out[n] = component_phase(phase[n], omega[n], kx[n], ky[n], t, x0, y0)
    return out


def wavenumber(omega: ArrayLike, depth: float = math.inf, g: float = GRAVITY) -> FloatArray:
    """Wave number k [rad/m] of linear waves of angular frequency ω [rad/s] in water of depth h [m].

    Solves the linear dispersion relation (Journée & Massie 2001, ch. 5)

        ω² = g k tanh(k h),

    deep water (h = inf): k = ω²/g. For finite depth the dimensionless root x = k h of x tanh x = y, y = ω²h/g,
    is started from Guo's explicit approximation (Guo 2002, *Coastal Engineering* 45:71-74, error < 0.75 %)

        x₀ = y (1 − exp(−y^{5/4}))^{−2/5}

    and refined by Newton's method on f(x) = x tanh x − y, f'(x) = tanh x + x (1 − tanh² x), which converges to
    machine precision in at most four iterations. Above ω²h/g = 20, tanh(kh) rounds to 1 and k = ω²/g exactly.
    ω = 0 gives k = 0. Vectorised over ``omega``.

    Raises:
        ValueError: if an ω is negative or not finite, or the depth is not positive.
    """
    w = np.asarray(omega, dtype=np.float64)
    if not np.all(np.isfinite(w)) or np.any(w < 0.0):
        raise ValueError("omega must be finite and non-negative")
    if not depth > 0.0:
        raise ValueError(f"depth must be positive (math.inf for deep water), got {depth}")
    k_deep = w * w / g
    if math.isinf(depth):
        return k_deep
    y = k_deep * depth
    finite = (y > 0.0) & (y < _DISPERSION_DEEP_Y)
    x = np.where(y >= _DISPERSION_DEEP_Y, y, 0.0)
    if np.any(finite):
        yf = y[finite]
        xf = yf / (-np.expm1(-(yf**1.25))) ** 0.4
        for _ in range(50):
            th = np.tanh(xf)
            step = (xf * th - yf) / (th + xf * (1.0 - th * th))
            xf = xf - step
            if np.max(np.abs(step) / xf) < 1e-15:
                break
        x = np.array(x, dtype=np.float64)
        x[finite] = xf
    return np.asarray(np.where(y >= _DISPERSION_DEEP_Y, k_deep, x / depth), dtype=np.float64)


def encounter_frequency(omega: ArrayLike, k: ArrayLike, speed: ArrayLike, relative_heading: ArrayLike) -> FloatArray:
    """Frequency of encounter ω_e = ω − k U cos μ [rad/s] (Journée & Massie 2001).

    ``relative_heading`` is μ = β − ψ (docs/conventions.md): μ = 0 following seas (ω_e < ω), μ = π head seas
    (ω_e > ω), μ = ±π/2 beam seas (ω_e = ω). ``speed`` U is the ship's forward speed [m/s]. Broadcasts.
    """
    w = np.asarray(omega, dtype=np.float64)
    return np.asarray(
        w - np.asarray(k, dtype=np.float64) * np.asarray(speed, dtype=np.float64) * np.cos(relative_heading),
        dtype=np.float64,
    )


def encounter_frequency_from_velocity(omega: float, k: float, velocity: ArrayLike, direction: float) -> float:
    """Frequency of encounter ω_e = ω − k (V·e_β) [rad/s] of a ship moving at any horizontal velocity V.

    ``velocity`` is V in the world frame (ENU) [m/s]: its first two components (x, y) are used, so a 3-vector
    does too; ``direction`` is β, the wave's direction of travel in the world [rad], ``e_β = (cos β, sin β)``. For a
    ship sailing at speed U along its heading ψ this is :func:`encounter_frequency` with μ = β − ψ (Journée &
    Massie 2001); this form counts sway and drift as well. Scalars (one wave, one velocity).
    """
    along = velocity[0] * math.cos(direction) + velocity[1] * math.sin(direction)
    return omega - k * along


def _readonly(values: ArrayLike) -> FloatArray:
    out = np.array(values, dtype=np.float64, copy=True)
    out.flags.writeable = False
    return out


class WaveField:
    """Superposition of linear wave components, evaluated in the world frame (ENU, z up).

    Component n has amplitude a_n [m], angular frequency ω_n [rad/s], direction of travel β_n [rad] and phase
    ε_n [rad]; all share the water depth h [m] (``math.inf`` for deep water). The wave numbers follow from the
    dispersion relation (:func:`wavenumber`). See the module docstring for the equations, the Wheeler
    stretching and the ``precision`` modes. The arrays exposed by the properties are read-only.

    Args:
        amplitude, omega, direction, phase: per-component values (scalars broadcast), one-dimensional.
        depth: water depth h > 0, ``math.inf`` for deep water.
        g: acceleration of gravity [m/s²].
        precision: ``"mixed"`` (default, fast float32 trigonometry for N ≥ 2) or ``"double"`` (all float64).

    Raises:
        ValueError: for a negative or non-finite amplitude, a non-positive or non-finite frequency, a
            non-finite direction or phase, mismatched lengths, a non-positive depth or an unknown precision.
    """

    def __init__(
        self,
        amplitude: ArrayLike,
        omega: ArrayLike,
        direction: ArrayLike,
        phase: ArrayLike = 0.0,
        depth: float = math.inf,
        *,
        g: float = GRAVITY,
        precision: Precision = "mixed",
    ) -> None:
        arrays = np.broadcast_arrays(
            *(np.atleast_1d(np.asarray(v, dtype=np.float64)) for v in (amplitude, omega, direction, phase))
        )
        if arrays[0].ndim != 1:
            raise ValueError("wave components must be given as one-dimensional arrays")
        a, w, beta, eps = (np.array(v, dtype=np.float64) for v in arrays)
        if not np.all(np.isfinite(a)) or np.any(a < 0.0):
            raise ValueError("amplitudes must be finite and non-negative")
        if not np.all(np.isfinite(w)) or np.any(w <= 0.0):
            raise ValueError("wave frequencies must be finite and positive")
        if not (np.all(np.isfinite(beta)) and np.all(np.isfinite(eps))):
            raise ValueError("directions and phases must be finite")
        depth = float(depth)
        if not depth > 0.0:
            raise ValueError(f"depth must be positive (math.inf for deep water), got {depth}")
        if not (math.isfinite(g) and g > 0.0):
            raise ValueError(f"g must be positive, got {g}")
        if precision not in ("mixed", "double"):
            raise ValueError(f"precision must be 'mixed' or 'double', got {precision!r}")

        k = wavenumber(w, depth, g)
        self._g = float(g)
        self._depth = depth
        self._deep = math.isinf(depth)
        self._precision: Precision = precision
        self._n = int(a.size)
        self._amplitude = _readonly(a)
        self._omega = _readonly(w)
        self._direction = _readonly(beta)
        self._phase = _readonly(eps)
        self._k = _readonly(k)
        self._kx = _readonly(k * np.cos(beta))
        self._ky = _readonly(k * np.sin(beta))

        # Finite-depth factors, written with e2 = exp(−2kh) so that nothing overflows for large kh:
        #   cosh k(z+h)/cosh kh = (E + F)/(1 + e2),  cosh k(z+h)/sinh kh = (E + F)/(1 − e2),
        #   sinh k(z+h)/sinh kh = (E − F)/(1 − e2),  with E = exp(kz), F = exp(−kz − 2kh) = exp(−k(z + 2h)).
        self._two_kh = 2.0 * k * depth if not self._deep else np.zeros_like(k)
        self._one_minus_e2 = -np.expm1(-self._two_kh) if not self._deep else np.ones_like(k)

        # float64 per-component products used by velocity() and acceleration().
        aw = a * w
        self._aw = aw
        self._aw2 = aw * w
        self._aw_dir = np.stack((aw * np.cos(beta), aw * np.sin(beta)), axis=-1)
        self._aw2_dir = self._aw_dir * w[:, None]

        # Per-component arrays of the pressure/elevation sums (component_sums), in the working precision.
        dtype = np.float32 if precision == "mixed" else np.float64
        self._dtype = dtype
        # Pressure depth factor minus one, exact zero at z_s = 0 (module docstring):
        #   F − 1 = [expm1(k z_s) + e2 expm1(−k z_s)] / (1 + e2),
        # the second term dropped (e2 := 0) where k h > _DEEP_KH, so that expm1(−k z_s) never overflows.
        far_on = (k * depth <= _DEEP_KH) if not self._deep else np.zeros(k.shape, dtype=bool)
        e2 = np.where(far_on, np.exp(-np.where(far_on, self._two_kh, 0.0)), 0.0)
        self._has_far = bool(np.any(far_on))
        self._a_w = a.astype(dtype)
        self._k_w = k.astype(dtype)
        self._kx_w = self._kx.astype(dtype)
        self._ky_w = self._ky.astype(dtype)
        self._weight_near_w = (a / (1.0 + e2)).astype(dtype)
        self._weight_far_w = (a * e2 / (1.0 + e2)).astype(dtype)
        self._k_far_w = np.where(far_on, -k, 0.0).astype(dtype)

        self._regular_parameters = None
        if self._n <= 1:  # the compiled one-component closed form (a calm sea is a wave of zero amplitude)
            first = (lambda v: float(v[0])) if self._n else (lambda v: 0.0)
            self._regular_parameters = np.array([first(a), first(self._kx), first(self._ky), first(k), first(w),
                                                 first(eps), 0.0 if self._deep else depth, first(e2)])

    # ------------------------------------------------------------------ constructors
    @classmethod
    def calm(cls, depth: float = math.inf, *, g: float = GRAVITY) -> WaveField:
        """Calm sea: no components, ζ = 0, p = −ρ g z, zero velocity."""
        return cls(np.empty(0), np.empty(0), np.empty(0), np.empty(0), depth, g=g)

    @classmethod
    def regular(
        cls,
        amplitude: float,
        omega: float,
        direction: float,
        phase: float = 0.0,
        depth: float = math.inf,
        *,
        g: float = GRAVITY,
    ) -> WaveField:
        """Regular (monochromatic) wave ζ = a cos(k(x cos β + y sin β) − ω t + ε), wave height H = 2a."""
        return cls([amplitude], [omega], [direction], [phase], depth, g=g)

    # ------------------------------------------------------------------ properties
    @property
    def amplitude(self) -> FloatArray:
        """Component amplitudes a_n [m] (read-only)."""
        return self._amplitude

    @property
    def omega(self) -> FloatArray:
        """Component angular frequencies ω_n [rad/s] (read-only)."""
        return self._omega

    @property
    def direction(self) -> FloatArray:
        """Component directions of travel β_n [rad] from world +x, anticlockwise (read-only)."""
        return self._direction

    @property
    def phase(self) -> FloatArray:
        """Component phases ε_n [rad] (read-only)."""
        return self._phase

    @property
    def k(self) -> FloatArray:
        """Component wave numbers k_n [rad/m] from the dispersion relation (read-only)."""
        return self._k

    @property
    def kx(self) -> FloatArray:
        """k_n cos β_n [rad/m] (read-only)."""
        return self._kx

    @property
    def ky(self) -> FloatArray:
        """k_n sin β_n [rad/m] (read-only)."""
        return self._ky

    @property
    def depth(self) -> float:
        """Water depth h [m]; ``math.inf`` for deep water."""
        return self._depth

    @property
    def is_deep(self) -> bool:
        """True when the depth is infinite."""
        return self._deep

    @property
    def g(self) -> float:
        """Acceleration of gravity [m/s²] used by the dispersion relation and the pressure."""
        return self._g

    @property
    def precision(self) -> Precision:
        """Working precision of :meth:`elevation` and the pressure for N ≥ 2 (see module docstring)."""
        return self._precision

    def component_parameters(self) -> tuple:
        """The arrays of :func:`component_phase_constants` and :func:`component_sums` (N ≥ 2).

        float64 ε, ω, k cos β, k sin β; then, in the working precision, k cos β, k sin β, a, k, the near and far
        weights and the far wave numbers; then has_far and the depth (0 for deep water).
        """
        return (self._phase, self._omega, self._kx, self._ky, self._kx_w, self._ky_w, self._a_w, self._k_w,
                self._weight_near_w, self._weight_far_w, self._k_far_w, self._has_far,
                0.0 if self._deep else self._depth)

    def regular_parameters(self) -> np.ndarray | None:
        """The parameters of :func:`regular_wave_depth_factors` for N ≤ 1 (``a = 0`` for a calm sea); None for N ≥ 2."""
        return None if self._regular_parameters is None else self._regular_parameters.copy()

    @property
    def n_components(self) -> int:
        """Number of components N."""
        return self._n

    def spectral_moment(self, order: int = 0) -> float:
        """Spectral moment of the discrete field m_n = Σ ½ a_i² ω_i^n (m_0 is the variance of ζ)."""
        return float(np.sum(0.5 * self._amplitude**2 * self._omega**order))

    def __repr__(self) -> str:
        depth = "inf" if self._deep else f"{self._depth:g}"
        return f"WaveField(n_components={self._n}, depth={depth}, precision={self._precision!r})"

    # ------------------------------------------------------------------ internals
    def _phase_constant(self, t: float, x0: float, y0: float) -> FloatArray:
        """(ε_n − ω_n t + k_n·(x₀, y₀)) mod 2π, in float64."""
        return component_phase_constants(t, x0, y0, self._phase, self._omega, self._kx, self._ky, self._phase)

    def _phase_matrix(self, x: FloatArray, y: FloatArray, t: float) -> FloatArray:
        """float64 θ_pn, shape (broadcast shape of x, y) + (N,), relative to the points' centroid."""
        shape = np.broadcast_shapes(x.shape, y.shape)
        x0 = float(x.mean()) if x.size else 0.0
        y0 = float(y.mean()) if y.size else 0.0
        coords = np.empty((*shape, 3))
        coords[..., 0] = x - x0
        coords[..., 1] = y - y0
        coords[..., 2] = 1.0
        return coords @ np.stack((self._kx, self._ky, self._phase_constant(t, x0, y0)))

    def _stretched(self, z: NDArray, zeta: NDArray) -> NDArray:
        """Wheeler-stretched vertical coordinate z_s."""
        if self._deep:
            return z - zeta
        h = self._depth
        return (z - zeta) * (h / (h + zeta))

    def _regular_terms(
        self, x: FloatArray, y: FloatArray, z: FloatArray | None, t: float
    ) -> tuple[FloatArray, FloatArray | None]:
        """One-component closed form of :meth:`_pressure_terms` (:func:`_regular_wave_terms`), float64."""
        shape = x.shape
        flat_z = np.zeros(x.size) if z is None else np.ascontiguousarray(z, dtype=np.float64).reshape(-1)
        zeta, correction = _regular_wave_terms(np.ascontiguousarray(x).reshape(-1),
                                               np.ascontiguousarray(y).reshape(-1), flat_z, t,
                                               self._regular_parameters)
        return zeta.reshape(shape), (None if z is None else correction.reshape(shape))

    def _pressure_terms(
        self, x: FloatArray, y: FloatArray, z: FloatArray | None, t: float
    ) -> tuple[FloatArray, FloatArray | None]:
        """ζ and Σ a_n cos θ_n (F_n(z_s) − 1), F the pressure depth factor, at flat float64 points (N ≥ 2).

        The second is None when z is None. Phases are taken relative to the points' centroid (constants modulo 2π in
        float64), then everything runs in the working precision in :func:`component_sums`.
        """
        n_points = x.size
        x0 = float(np.add.reduce(x)) / n_points if n_points else 0.0
        y0 = float(np.add.reduce(y)) / n_points if n_points else 0.0
        dtype = self._dtype
        phase = component_phase_constants(t, x0, y0, self._phase, self._omega, self._kx, self._ky, self._a_w)
        with_pressure = z is not None
        zeta, correction = component_sums(
            self._kx_w, self._ky_w, phase, self._a_w, self._k_w, self._weight_near_w, self._weight_far_w,
            self._k_far_w, self._has_far, 0.0 if self._deep else self._depth, (x - x0).astype(dtype),
            (y - y0).astype(dtype), z if with_pressure else np.zeros(0), with_pressure)
        return zeta, (correction if with_pressure else None)

    def _evaluate(
        self, x: ArrayLike, y: ArrayLike, z: ArrayLike | None, t: float
    ) -> tuple[FloatArray, FloatArray | None]:
        """ζ and the pressure correction (see :meth:`_pressure_terms`) at points broadcast to one shape."""
        arrays = [np.asarray(v, dtype=np.float64) for v in ((x, y) if z is None else (x, y, z))]
        shape = arrays[0].shape
        if any(a.shape != shape for a in arrays[1:]):
            arrays = np.broadcast_arrays(*arrays)
            shape = arrays[0].shape
        xa, ya = arrays[0], arrays[1]
        za = arrays[2] if z is not None else None
        if self._n == 1:
            return self._regular_terms(xa, ya, za, float(t))
        flat = [np.ascontiguousarray(a).reshape(-1) for a in arrays]
        zeta, correction = self._pressure_terms(flat[0], flat[1], flat[2] if z is not None else None, float(t))
        return zeta.reshape(shape), (None if correction is None else correction.reshape(shape))

    def _kinematic_terms(
        self, x: ArrayLike, y: ArrayLike, z: ArrayLike, t: float
    ) -> tuple[NDArray, NDArray, NDArray, NDArray, tuple[int, ...]]:
        """cos θ, sin θ and the Wheeler-stretched factors C_h = cosh k(z_s+h)/sinh kh, C_v = sinh k(z_s+h)/sinh kh.

        All float64, shape (points..., N).
        """
        xa = np.asarray(x, dtype=np.float64)
        ya = np.asarray(y, dtype=np.float64)
        za = np.asarray(z, dtype=np.float64)
        shape = np.broadcast_shapes(xa.shape, ya.shape, za.shape)
        theta = self._phase_matrix(xa, ya, float(t))
        cos_theta = np.cos(theta)
        sin_theta = np.sin(theta)
        zeta = cos_theta @ self._amplitude
        zs = np.asarray(self._stretched(za, zeta))
        arg = zs[..., None] * self._k
        near = np.exp(arg)
        if self._deep:
            return cos_theta, sin_theta, near, near, shape
        far = np.exp(-arg - self._two_kh)
        return cos_theta, sin_theta, (near + far) / self._one_minus_e2, (near - far) / self._one_minus_e2, shape

    # ------------------------------------------------------------------ public evaluation
    def elevation(self, x: ArrayLike, y: ArrayLike, t: float) -> FloatArray:
        """Free-surface elevation ζ(x, y, t) = Σ a_n cos θ_n [m], with the broadcast shape of x and y.

        It is bit-for-bit the ζ that :meth:`elevation_and_pressure` returns for the same x and y arrays.
        """
        if self._n == 0:
            return np.zeros(np.broadcast_shapes(np.shape(x), np.shape(y)))
        zeta, _ = self._evaluate(x, y, None, t)
        return np.asarray(zeta, dtype=np.float64)

    def elevation_and_pressure(
        self, x: ArrayLike, y: ArrayLike, z: ArrayLike, t: float, rho: float
    ) -> tuple[FloatArray, FloatArray]:
        """Elevation ζ(x, y, t) [m] and total incident-wave pressure p(x, y, z, t) [Pa, gauge].

            p = −ρ g z + ρ g Σ a_n cos θ_n F_n(z_s),   F_n = cosh k_n(z_s + h)/cosh k_n h   [e^{k_n z_s}],

        with the Wheeler-stretched z_s = (z − ζ) h/(h + ζ) [z − ζ] (Wheeler 1970; Journée & Massie 2001,
        ch. 5), evaluated as p = ρ g (ζ − z) + ρ g Σ a_n cos θ_n (F_n − 1) so that p = 0 exactly on z = ζ;
        p < 0 above it (dry points). Calm sea: ζ = 0, p = −ρ g z. One cosine and one expm1 per point and
        component (:func:`component_sums`; the Froude-Krylov kernels evaluate the same sums at the hull vertices).

        Returns:
            (ζ, p), both with the broadcast shape of x, y and z (ζ is the elevation above each point).
        """
        rho_g = rho * self._g
        if self._n == 0:
            shape = np.broadcast_shapes(np.shape(x), np.shape(y), np.shape(z))
            p = np.multiply(np.asarray(z, dtype=np.float64), -rho_g)
            return np.zeros(shape), (p if p.shape == shape else np.broadcast_to(p, shape).copy())
        zeta, correction = self._evaluate(x, y, z, t)
        p = zeta - np.asarray(z, dtype=np.float64)
        p += correction
        p *= rho_g
        return np.asarray(zeta, dtype=np.float64), np.asarray(p, dtype=np.float64)

    def dynamic_pressure(self, x: ArrayLike, y: ArrayLike, z: ArrayLike, t: float, rho: float) -> FloatArray:
        """Dynamic (wave) part of the pressure p_d = p + ρ g z = ρ g Σ a_n cos θ_n F_n(z_s) [Pa].

        Same stretching and shape as :meth:`elevation_and_pressure`; p_d = ρ g ζ on the surface.
        """
        if self._n == 0:
            return np.zeros(np.broadcast_shapes(np.shape(x), np.shape(y), np.shape(z)))
        zeta, correction = self._evaluate(x, y, z, t)
        return np.asarray((zeta + correction) * (rho * self._g), dtype=np.float64)

    def velocity(self, x: ArrayLike, y: ArrayLike, z: ArrayLike, t: float) -> FloatArray:
        """Orbital velocity (u, v, w) [m/s] in the world frame, shape (..., 3), Wheeler-stretched.

            (u, v) = Σ a ω cos θ cosh k(z_s + h)/sinh kh (cos β, sin β),   w = Σ a ω sin θ sinh k(z_s + h)/sinh kh

        (deep water: both depth factors e^{k z_s}); Journée & Massie 2001, ch. 5. At z = −h, w = 0.
        """
        if self._n == 0:
            shape = np.broadcast_shapes(np.shape(x), np.shape(y), np.shape(z))
            return np.zeros((*shape, 3))
        cos_theta, sin_theta, horizontal, vertical, shape = self._kinematic_terms(x, y, z, t)
        out = np.empty((*shape, 3))
        out[..., :2] = (horizontal * cos_theta) @ self._aw_dir
        out[..., 2] = (vertical * sin_theta) @ self._aw
        return out

    def acceleration(self, x: ArrayLike, y: ArrayLike, z: ArrayLike, t: float) -> FloatArray:
        """Local (Eulerian, first-order) fluid acceleration ∂(u, v, w)/∂t [m/s²], shape (..., 3).

            ∂(u, v)/∂t = Σ a ω² sin θ cosh k(z_s + h)/sinh kh (cos β, sin β),
            ∂w/∂t      = −Σ a ω² cos θ sinh k(z_s + h)/sinh kh,

        Wheeler-stretched like :meth:`velocity`; convective terms are second order and omitted (linear theory,
        consistent with the linearised Euler equation ρ ∂u/∂t = −∇p_d).
        """
        if self._n == 0:
            shape = np.broadcast_shapes(np.shape(x), np.shape(y), np.shape(z))
            return np.zeros((*shape, 3))
        cos_theta, sin_theta, horizontal, vertical, shape = self._kinematic_terms(x, y, z, t)
        out = np.empty((*shape, 3))
        out[..., :2] = (horizontal * sin_theta) @ self._aw2_dir
        out[..., 2] = -((vertical * cos_theta) @ self._aw2)
        return out
