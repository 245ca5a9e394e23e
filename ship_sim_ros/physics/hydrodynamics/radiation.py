"""Radiation forces in the time domain: retardation functions, A∞, and the Cummins memory force.

Cummins (1962) writes the radiation load of a body moving with velocity ẋ as

    F_rad(t) = −A∞ ẍ(t) − B∞ ẋ(t) − ∫₀^∞ K(τ) ẋ(t − τ) dτ,                                     (1)

with the retardation (memory) functions obtained from the frequency-domain damping by the Fourier cosine
transform (Ogilvie 1964; Lewandowski 2004, The Dynamics of Marine Craft, §3.5; Koskinen 2012, §4.1.2):

    K(t) = (2/π) ∫₀^∞ [B(ω) − B∞] cos(ωt) dω,                                                   (2)

and the infinite-frequency added mass from Ogilvie's relation, for every ω,

    A∞ = A(ω) + (1/ω) ∫₀^∞ K(t) sin(ωt) dt.                                                      (3)

``B∞`` is the part of the damping that does not vanish at high frequency: zero at zero speed, the
``U·A⁰`` speed terms of Salvesen, Tuck & Faltinsen (1970) otherwise.

Numerics (documented choices, checked by the Kramers-Kronig test):
- (2) is integrated exactly for B piecewise linear between the given frequencies (a Filon-type rule, so the
  result does not depend on ``t·Δω`` being small), written with sinc functions so that it is stable at t → 0;
  below the lowest given frequency B̃ falls linearly to 0 at ω = 0, where radiation damping vanishes;
- the **high-frequency tail** beyond the last given frequency ω_N is ``B̃(ω_N)·(ω_N/ω)³``, integrated with the
  same rule on a geometric grid to 30 ω_N. The cube is the energy-flux law ``b = ρ g² Ā²/ω³`` with the wave
  amplitude ratio Ā tending to a constant, as for a piston wavemaker in sway (heave damping decays faster, so
  the tail is conservative there). A warning is issued when the tail carries more than 30 % of ∫B̃ dω, since
  the frequency range then does not cover the damping (xdyn warns likewise);
- the **truncation time** is 1.2 × the last time any kernel exceeds 0.1 % of the largest kernel peak (searched
  up to a horizon); the kernel is cut there, and the convolution history has that fixed length.

The memory force integrates (1) over a fixed-length ring buffer of past velocities at the integrator's step
points, with the trapezoidal rule, and adds the part of the history between the last step and an RK4 stage
from the stage's own velocity. Kernels are pre-sampled at integer and half-integer multiples of the step, so
each evaluation is one tensor contraction. With ``memory="state_space"`` a fitted state-space model of the same
kernels takes the history's place (:mod:`.radiation_state_space`, Perez & Fossen 2008).
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass

import numba
import numpy as np

from ..common.kinematics import (
    HEAVE_VELOCITY,
    PITCH,
    PITCH_RATE,
    ROLL,
    ROLL_RATE,
    SURGE_VELOCITY,
    SWAY_VELOCITY,
    YAW,
    YAW_RATE,
    euler_rates,
    rotation_matrix,
)
from .radiation_state_space import DEFAULT_FIT_ERROR, MEMORY_MODELS, StateSpaceMemory

__all__ = [
    "RetardationFunctions",
    "retardation_functions",
    "cosine_transform",
    "sine_transform",
    "rebuild_coefficients",
    "MemoryForce",
]


def _sinc(x: np.ndarray) -> np.ndarray:
    """sin(x)/x, 1 at 0."""
    return np.sinc(x / np.pi)


def cosine_transform(omega: np.ndarray, values: np.ndarray, times: np.ndarray) -> np.ndarray:
    """``∫ f(ω) cos(ωt) dω`` over ``[ω_0, ω_N]`` for ``f`` piecewise linear between the given points.

    Exact for piecewise-linear ``f`` (Filon-type rule): per segment ``[a, b]`` with slope ``s``,
    ``∫ f cos ωt = [f sin ωt / t + s cos ωt / t²]_a^b``; the sum telescopes to
    ``f_N ω_N sinc(ω_N t) − f_0 ω_0 sinc(ω_0 t) − Σ 2 s m h sinc(m t) sinc(h t)`` with ``m, h`` the segment's
    mid-point and half-width.

    Args:
        omega: (W,) increasing frequencies.
        values: (W, ...) function values.
        times: (T,) times.

    Returns:
        (T, ...) transforms.
    """
    omega = np.asarray(omega, float)
    values = np.asarray(values, float)
    t = np.asarray(times, float)[:, None]
    slope = np.diff(values, axis=0) / np.diff(omega).reshape((-1,) + (1,) * (values.ndim - 1))
    mid = 0.5 * (omega[1:] + omega[:-1])
    half = 0.5 * np.diff(omega)
    weights = 2.0 * mid * half * _sinc(mid * t) * _sinc(half * t)  # (T, W-1)
    ends = (values[-1][None] * (omega[-1] * _sinc(omega[-1] * t)).reshape((-1,) + (1,) * (values.ndim - 1))
            - values[0][None] * (omega[0] * _sinc(omega[0] * t)).reshape((-1,) + (1,) * (values.ndim - 1)))
    return ends - np.tensordot(weights, slope, axes=(1, 0))


def sine_transform(times: np.ndarray, values: np.ndarray, omega: np.ndarray) -> np.ndarray:
    """``∫ g(t) sin(ωt) dt`` over ``[t_0, t_N]`` for ``g`` piecewise linear (same exact rule as above).

    Per segment ``∫ g sin ωt = [−g cos ωt / ω + s sin ωt / ω²]``, so that
    ``= (g_0 cos ωt_0 − g_N cos ωt_N)/ω + Σ s (sin ωb − sin ωa)/ω²`` with
    ``(sin ωb − sin ωa)/ω² = 2 m h cos(mω) sinc(hω)/ω``... written as ``2 h cos(mω) sinc(hω) / ω``.
    """
    t = np.asarray(times, float)
    g = np.asarray(values, float)
    w = np.asarray(omega, float)[:, None]
    shape = (-1,) + (1,) * (g.ndim - 1)
    slope = np.diff(g, axis=0) / np.diff(t).reshape(shape)
    mid = 0.5 * (t[1:] + t[:-1])
    half = 0.5 * np.diff(t)
    seg = 2.0 * half * np.cos(mid * w) * _sinc(half * w)  # (Wq, T-1), = (sin ωb − sin ωa)/ω
    ends = (g[0][None] * np.cos(w * t[0]).reshape(shape) - g[-1][None] * np.cos(w * t[-1]).reshape(shape))
    return (ends + np.tensordot(seg, slope, axes=(1, 0))) / np.asarray(omega, float).reshape(shape)


@dataclass(frozen=True)
class RetardationFunctions:
    """Retardation functions K(t) on a fine time grid, with the frequency-domain data they came from.

    Attributes:
        times: (T,) times from 0 to the truncation time [s].
        kernels: (T, 6, 6) K(t) [N/m or N·m/rad per s, as B].
        added_mass_infinity: (6, 6) A∞ from Ogilvie's relation (3), the median over the given frequencies.
        damping_infinity: (6, 6) B∞.
        omega, added_mass, damping: the frequency-domain data, (W,), (W, 6, 6), (W, 6, 6).
        tail_fraction: share of ∫|B̃| dω carried by the high-frequency tail.
    """

    times: np.ndarray
    kernels: np.ndarray
    added_mass_infinity: np.ndarray
    damping_infinity: np.ndarray
    omega: np.ndarray
    added_mass: np.ndarray
    damping: np.ndarray
    tail_fraction: float

    @property
    def truncation_time(self) -> float:
        return float(self.times[-1])

    def sample(self, times: np.ndarray) -> np.ndarray:
        """K at arbitrary times (linear interpolation on the fine grid; 0 beyond the truncation time)."""
        times = np.asarray(times, float)
        flat = self.kernels.reshape(self.times.size, -1)
        out = np.empty((times.size, flat.shape[1]))
        for j in range(flat.shape[1]):
            out[:, j] = np.interp(times, self.times, flat[:, j], right=0.0)
        return out.reshape((times.size,) + self.kernels.shape[1:])


def _extended_damping(omega: np.ndarray, damping_tilde: np.ndarray) -> tuple[np.ndarray, np.ndarray, float]:
    """Append the documented ``B̃(ω_N)(ω_N/ω)³`` tail to 30 ω_N; also return the tail's share."""
    tail_omega = omega[-1] * np.geomspace(1.0, 30.0, 60)[1:]
    tail = damping_tilde[-1][None] * ((omega[-1] / tail_omega) ** 3).reshape((-1, 1, 1))
    full_omega = np.concatenate([omega, tail_omega])
    full = np.concatenate([damping_tilde, tail])
    body = np.abs(np.trapezoid(np.abs(damping_tilde), omega, axis=0)).max()
    tail_part = np.abs(np.trapezoid(np.abs(full[omega.size - 1:]), full_omega[omega.size - 1:], axis=0)).max()
    return full_omega, full, float(tail_part / body) if body > 0 else 0.0


def retardation_functions(omega: np.ndarray, added_mass: np.ndarray, damping: np.ndarray, *,
                          damping_infinity: np.ndarray | None = None, horizon: float | None = None,
                          time_step: float | None = None, decay_threshold: float = 1e-3) -> RetardationFunctions:
    """Retardation functions (2) and A∞ (3) from frequency-domain added mass and damping.

    Args:
        omega: (W,) increasing frequencies [rad/s]; a zero frequency may be included.
        added_mass, damping: (W, 6, 6) A(ω), B(ω).
        damping_infinity: (6, 6) B∞; default the damping at the highest frequency where it does not decay
            (zero for zero speed). Pass it explicitly when known (STF speed terms).
        horizon: longest truncation time searched [s]; default 40 periods at the frequency of peak damping,
            bounded to [10, 200] s.
        time_step: fine time grid step [s]; default π/(20 ω_N).
        decay_threshold: the kernels are cut at 1.2 × the last time any exceeds this fraction of the peak.
    """
    omega = np.asarray(omega, float)
    added_mass = np.asarray(added_mass, float)
    damping = np.asarray(damping, float)
    if damping_infinity is None:
        damping_infinity = np.zeros((6, 6))
    damping_tilde = damping - damping_infinity[None]
    if omega[0] > 0:
        # Radiation damping vanishes at zero frequency (sections.py, low-frequency limits): close the interval
        # [0, ω_0] with B̃(0) = 0 rather than dropping it, which would bias K by a slowly decaying offset.
        grid_omega = np.concatenate([[0.0], omega])
        grid_damping = np.concatenate([np.zeros((1, 6, 6)), damping_tilde])
    else:
        grid_omega, grid_damping = omega, damping_tilde
    full_omega, full_damping, tail_fraction = _extended_damping(grid_omega, grid_damping)
    if tail_fraction > 0.30:
        warnings.warn(f"the frequency range (to {omega[-1]:.3g} rad/s) does not cover the damping's decay: the "
                      f"high-frequency tail carries {100 * tail_fraction:.1f} % of it", RuntimeWarning, stacklevel=2)
    dt = time_step or math.pi / (20.0 * omega[-1])
    if horizon is None:
        scale = np.abs(damping_tilde).max(axis=(1, 2))
        peak_omega = omega[int(np.argmax(scale))] if scale.max() > 0 else omega[-1]
        horizon = float(np.clip(40.0 * 2.0 * math.pi / max(peak_omega, 1e-6), 10.0, 200.0))
    times = np.arange(0.0, horizon + dt, dt)
    kernels = (2.0 / math.pi) * cosine_transform(full_omega, full_damping, times)
    peak = np.abs(kernels).max()
    if peak > 0:
        alive = np.flatnonzero(np.abs(kernels).max(axis=(1, 2)) > decay_threshold * peak)
        cut = min(times.size - 1, int(math.ceil(1.2 * alive[-1])) + 1)
        times, kernels = times[: cut + 1], kernels[: cut + 1].copy()
        kernels[-1] = 0.0  # the kernel is cut at the truncation time
    positive = omega > 0
    sine = sine_transform(times, kernels, omega[positive]) / omega[positive][:, None, None]
    # The median over frequencies: at the lowest ones the truncated transform (and, in 2D deep water, the
    # logarithmically growing heave added mass) spoils single estimates, which a mean would carry.
    a_inf = np.median(added_mass[positive] + sine, axis=0)
    return RetardationFunctions(times, kernels, a_inf, np.asarray(damping_infinity, float), omega, added_mass,
                                damping, tail_fraction)


def rebuild_coefficients(retardation: RetardationFunctions, omega: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """A(ω) and B(ω) rebuilt from K and A∞ (Kramers-Kronig, the inverse of (2) and (3)):

    ``A(ω) = A∞ − (1/ω) ∫ K(t) sin ωt dt``, ``B(ω) = B∞ + ∫ K(t) cos ωt dt``.
    """
    omega = np.asarray(omega, float)
    sine = sine_transform(retardation.times, retardation.kernels, omega) / omega[:, None, None]
    t = retardation.times
    # ∫ K cos ωt dt by the same exact piecewise-linear rule, with the roles of t and ω exchanged.
    cosine = cosine_transform(t, retardation.kernels, omega)
    return retardation.added_mass_infinity[None] - sine, retardation.damping_infinity[None] + cosine


_CHANNELS = 5
"""Seakeeping velocities: sway, heave, roll, pitch, yaw (see :func:`_seakeeping_velocities`)."""


@numba.njit(cache=True)
def _seakeeping_velocities(state: np.ndarray, rotation: np.ndarray, forward_speed: float,
                           equilibrium_pitch: float) -> np.ndarray:
    """``[v, w, φ̇, θ̇, ψ̇]``: the velocities the zero-speed radiation law acts on (see :class:`MemoryForce`).

    ``v`` is the horizontal velocity of G across the current heading and ``w = ż + U (θ − θ_eq)`` the vertical
    velocity of G relative to the water that the hull meets at speed U: to first order the body-frame sway and
    heave velocities, ``v = ẏ − U ψ`` and ``w = ż + U θ`` in the axes of Salvesen, Tuck & Faltinsen (1970).
    """
    psi = state[YAW]
    u, v, w = state[SURGE_VELOCITY], state[SWAY_VELOCITY], state[HEAVE_VELOCITY]
    out = np.empty(_CHANNELS)
    world_x = rotation[0, 0] * u + rotation[0, 1] * v + rotation[0, 2] * w
    world_y = rotation[1, 0] * u + rotation[1, 1] * v + rotation[1, 2] * w
    world_z = rotation[2, 0] * u + rotation[2, 1] * v + rotation[2, 2] * w
    out[0] = -math.sin(psi) * world_x + math.cos(psi) * world_y
    out[1] = world_z + forward_speed * (state[PITCH] - equilibrium_pitch)
    out[2], out[3], out[4] = euler_rates(state[ROLL], state[PITCH], state[ROLL_RATE], state[PITCH_RATE],
                                         state[YAW_RATE])
    return out


@numba.njit(cache=True)
def _wave_frequency_step(filter_state: np.ndarray, previous: np.ndarray, velocities: np.ndarray,
                         transition: np.ndarray, gain: np.ndarray, corner: float, out_state: np.ndarray,
                         row: np.ndarray) -> None:
    """One trapezoidal step of the wave-frequency filter of every channel; fills ``row[5:15]`` and ``out_state``.

    Per channel, ``x1' = s − a x1``, ``x2' = x1 − a x2`` (the state of ``1/(p + a)²`` applied to the velocity s, p
    the Laplace variable); over a step h the trapezoidal rule gives ``x(h) = T_h x(0) + g_h (s(0) + s(h))``. The
    outputs are the wave-frequency displacement ``d = x1 − a x2 = p/(p + a)² s`` and velocity
    ``s_w = s − 2a x1 + a² x2 = p²/(p + a)² s``.
    """
    for c in range(_CHANNELS):
        drive = previous[c] + velocities[c]
        x1 = transition[0, 0] * filter_state[c, 0] + transition[0, 1] * filter_state[c, 1] + gain[0] * drive
        x2 = transition[1, 0] * filter_state[c, 0] + transition[1, 1] * filter_state[c, 1] + gain[1] * drive
        out_state[c, 0] = x1
        out_state[c, 1] = x2
        row[_CHANNELS + c] = x1 - corner * x2
        row[2 * _CHANNELS + c] = velocities[c] - 2.0 * corner * x1 + corner * corner * x2


@numba.njit(cache=True)
def _memory_body_load(state: np.ndarray, offset: np.ndarray, matrix: np.ndarray, forward_speed: float,
                      equilibrium_pitch: float, filter_state: np.ndarray, previous: np.ndarray,
                      transition: np.ndarray, gain: np.ndarray, corner: float) -> np.ndarray:
    """``−(offset + matrix · row)`` in the seakeeping frame, returned in the body frame (compiled, numba).

    ``row`` is the stage's ``[s, d, s_w]``. Forces are rotated from the heading-aligned seakeeping axes to the
    body; moments are Euler-axis moments.
    """
    rotation = rotation_matrix(state[ROLL], state[PITCH], state[YAW])
    row = np.empty(3 * _CHANNELS)
    velocities = _seakeeping_velocities(state, rotation, forward_speed, equilibrium_pitch)
    for c in range(_CHANNELS):  # a loop: a slice assignment compiles numba's shape-error machinery (seconds)
        row[c] = velocities[c]
    scratch = np.empty((_CHANNELS, 2))
    _wave_frequency_step(filter_state, previous, velocities, transition, gain, corner, scratch, row)
    local = np.empty(5)
    for i in range(5):
        acc = offset[i]
        for j in range(3 * _CHANNELS):
            acc += matrix[i, j] * row[j]
        local[i] = -acc
    psi = state[YAW]
    world_x, world_y, world_z = -math.sin(psi) * local[0], math.cos(psi) * local[0], local[1]
    out = np.empty(6)
    for i in range(3):
        out[i] = rotation[0, i] * world_x + rotation[1, i] * world_y + rotation[2, i] * world_z
    out[3], out[4], out[5] = local[2], local[3], local[4]
    return out


@numba.njit(cache=True)
def _memory_stage_offsets(kernels: np.ndarray, history: np.ndarray, head: int, rows: np.ndarray,
                          first_samples: np.ndarray, dt: float, previous_end_sum: np.ndarray, restart: bool,
                          offsets: np.ndarray, end_sum: np.ndarray) -> None:
    """Fill ``offsets`` (3, 5) and ``end_sum`` (5,) of :meth:`MemoryForce._update_stage_offsets` (compiled, numba).

    The history is kept per coupled (row, column) pair of the kernels: ``kernels`` is (3P, n), the samples of pair
    p for the step start, middle and end in rows p, P + p and 2P + p; ``history`` is the (P, 2n) doubled ring of
    the pairs' history values, newest at column ``head``; pair p adds to row ``rows[p]``; ``first_samples`` (4, P)
    holds K(0), K(dt/2), K(dt) and K((n − 1) dt) per pair. Only the pairs that a hull couples are read, each as
    one contiguous dot product.
    """
    pairs = rows.size
    n = kernels.shape[1]
    start = np.zeros(5)
    middle = np.zeros(5)
    end = np.zeros(5)
    for p in range(pairs):
        window = history[p, head:head + n]
        row = rows[p]
        newest = window[0]
        end_part = np.dot(kernels[2 * pairs + p], window)
        middle[row] += np.dot(kernels[pairs + p], window) + 0.25 * dt * first_samples[1, p] * newest
        end[row] += end_part
        if restart:
            start[row] += np.dot(kernels[p], window)
        else:
            start[row] += 0.5 * dt * (first_samples[0, p] * newest + first_samples[2, p] * window[1]
                                      - first_samples[3, p] * window[n - 1])
    for i in range(5):  # previous_end_sum[i] is read before end_sum[i] is written: the two may be one array
        offsets[0, i] = start[i] if restart else start[i] + previous_end_sum[i]
        offsets[1, i] = middle[i]
        offsets[2, i] = end[i]
        end_sum[i] = end[i]
    for p in range(pairs):
        offsets[2, rows[p]] += 0.5 * dt * first_samples[2, p] * history[p, head]


def _tail_integral(times: np.ndarray, values: np.ndarray) -> np.ndarray:
    """``G(t) = ∫_t^T g dt`` (trapezoidal) of samples ``values`` (T, ...) on ``times``; ``G(T) = 0``."""
    steps = 0.5 * np.diff(times).reshape((-1,) + (1,) * (values.ndim - 1)) * (values[1:] + values[:-1])
    out = np.zeros_like(values, dtype=float)
    out[:-1] = np.cumsum(steps[::-1], axis=0)[::-1]
    return out


def _wave_frequency_filter(corner: float, h: float) -> tuple[np.ndarray, np.ndarray]:
    """Trapezoidal step ``x(h) = T x(0) + g (s(0) + s(h))`` of ``x1' = s − a x1``, ``x2' = x1 − a x2``."""
    system = np.array([[-corner, 0.0], [1.0, -corner]])
    identity = np.eye(2)
    left = identity - 0.5 * h * system
    transition = np.linalg.solve(left, identity + 0.5 * h * system)
    gain = np.linalg.solve(left, np.array([0.5 * h, 0.0]))
    return np.ascontiguousarray(transition), np.ascontiguousarray(gain)


class MemoryForce:
    """Force model: the radiation memory ``−∫ K(τ) s(t − τ) dτ`` of (1) and the forward-speed moments.

    **Zero-speed law.** ``s = [v, w, φ̇, θ̇, ψ̇]`` are the seakeeping velocities (:func:`_seakeeping_velocities`):
    the horizontal velocity of G across the current heading, the vertical velocity of G relative to the water
    met at speed U, ``w = ż + U θ̃``, and the Euler-angle rates. U is the run's speed, about which strip theory is
    linearised (with free surge the surge velocity itself may fall below it in a turn). ``K`` are the zero-speed
    retardation functions; ``A∞`` belongs in the mass matrix, acting on the body accelerations (``ShipDynamics``).
    The load is returned in the body frame (forces rotated, moments taken as Euler-axis moments, exact to first
    order).

    **Forward speed.** Written in ``v`` and ``w`` rather than in the sway and heave of Salvesen, Tuck & Faltinsen's
    (1970) steadily translating axes (``v = ẏ − U ψ``, ``w = ż + U θ``), every speed term of their Table 1 (no
    transom terms) cancels except two moments. With ``F⁰ = −(A∞ ṡ + ∫K s)`` the zero-speed loads,

        ΔF5 = −U ∫ F3⁰ dt = U [A∞_3· s + ∫ K_3·(τ) D(t − τ) dτ]
        ΔF6 = +U ∫ F2⁰ dt = −U [A∞_2· s + ∫ K_2·(τ) D(t − τ) dτ],          D = ∫ s dt,

    the speed times the vertical and lateral momentum of the radiated fluid (the Munk moments of the oscillating
    hull). In the frequency domain these are exactly STF's ``A35 = A35⁰ − U B33/ω²``, ``B35 = B35⁰ + U A33``,
    ``A55 = A55⁰ + U² A33/ω²``, ``B55 = B55⁰ + U² B33/ω²``, ``A26 = A26⁰ + U B22/ω²``, ``B26 = B26⁰ − U A22``,
    ``A66 = A66⁰ + U² A22/ω²``, ... with ``ψ`` and ``θ`` recovered from ``v`` and ``w``; and the time domain meets
    no ``1/ω²`` singularity, since both are convolutions of bounded kernels with displacements.

    **Why they act on the wave-frequency motion only.** Strip theory is a high-frequency theory: as ω → 0 the
    ``U/ω²`` terms diverge, and the integral ``D`` of a motion with a mean (a trim in waves, a drift angle, a turn)
    grows without bound; with the truncated kernel's residue ``ε = ∫K ≠ 0`` the moments then grow like ``U ε D``,
    a negative stiffness on slow motion (a 3-hour run at Fn 0.21 diverged in pitch). At low frequency the physics
    they stand for belongs elsewhere, and the two moments are made to vanish there in the way that fits each:

    * **pitch**: the mean trim is the hydrostatic one (no model of squat here). ``s`` and ``D`` are replaced by their
      wave-frequency parts ``s_w = H(p) s`` and ``d = H(p) s / p``, with the second-order high-pass
      ``H(p) = p²/(p + a)²`` (``corner`` a, p the Laplace variable). Both filters are stable and proper, so a held
      heave or pitch gives a load that settles to a constant (the zero-speed law's ``ε w``), and at ``ω ≫ a``,
      ``H(iω) ≈ 1 − 2a/(iω)``: the moment is STF's to within a phase of ``2a/ω``;
    * **yaw**: the steady lateral Munk moment ``−U A_2·(0) s`` is part of the manoeuvring derivatives (identified in
      steady motion; :mod:`.model`), so it is subtracted. With ``G(τ) = ∫_τ^T K_2·`` (so ``∫K_2· * D = ε D − G * s``
      and ``∫G = A∞ − A(0)``) the moment less its zero-frequency value is
      ``ΔF6 = −U [(A∞ − A(0)) s − ∫ G(τ) s(t − τ) dτ + ε d]``: zero for any constant velocity (a steady drift or
      turn), ``−U [A(ω) − A(0) + B̃(ω)/(iω)] s`` at wave frequencies, and a convolution of bounded velocities with a
      bounded kernel, so nothing grows. The filter takes out only the residue's ``ε D``.

    Alternatives considered: a high-pass on the yaw moment too passes the Munk moment at manoeuvring frequencies
    unless its corner lies below them, where it no longer separates them from low encounter frequencies (with a
    at 5 % of the lowest strip frequency, the KVLCC2 model's 10°/10° overshoot went from 5° to 41°); a leaky
    (first-order) integral ``D = s/(p + a)`` leaves a constant pitch offset with a moment
    ``U² (A33∞ + ∫K33/a) θ``, set by the truncation residue ``∫K33`` and by a, so it is no physical stiffness; the
    speed-dependent STF kernel, ``(2/π) ∫ (B(ω, U) − B∞) cos ωt dω``, does not exist, since ``U² B33/ω²`` is not
    integrable at ω = 0 (and A(ω, U), B(ω, U) are no Kramers-Kronig pair).

    The history is a ring buffer of ``N = ceil(T_trunc/dt)`` past values of ``s`` and ``d``, fixed at construction:
    memory use does not grow with the run. :meth:`advance` must be called after every accepted step (``Simulation``
    does it); the model then knows the step points, and an RK4 stage at ``t_k + h`` combines the stored history
    with the stage's own velocity (the filter is stepped to the stage by the same trapezoidal rule).

    **Memory model** (``memory``, :data:`.radiation_state_space.MEMORY_MODELS`): ``"convolution"`` (the default)
    takes the history sums above; ``"state_space"`` replaces the kernels by rational fits of ``K(jω)`` to the
    stated ``fit_error`` (Perez & Fossen 2008; :class:`.radiation_state_space.StateSpaceMemory`), whose fixed state
    gives the same stage offsets and stage matrices; the zero-frequency added mass, ``∫G`` and ``ε`` are then the
    fit's own. Everything else (the seakeeping velocities, the filter, the speed moments) is shared.

    Attributes:
        zero_frequency_added_mass: (6, 6) ``A(0) = A∞ − ∫ τ K dτ`` as the history sum takes it, the added mass
            that a motion slow compared with the kernels meets (:mod:`.model` gives the manoeuvring model's there).
    """

    name = "memory"
    _DOFS = np.array([1, 2, 3, 4, 5])

    _HISTORY_COLUMNS = 2 * _CHANNELS
    """History columns: the five seakeeping velocities s, then their wave-frequency displacements d."""

    def __init__(self, retardation: RetardationFunctions, dt: float, forward_speed: float = 0.0,
                 equilibrium_pitch: float = 0.0, corner: float | None = None, memory: str = "convolution",
                 fit_error: float = DEFAULT_FIT_ERROR) -> None:
        if memory not in MEMORY_MODELS:
            raise ValueError(f"the radiation memory must be one of {', '.join(MEMORY_MODELS)}, found {memory!r}")
        self.dt = float(dt)
        self.memory = memory
        self.fit_error = float(fit_error)
        self.retardation = retardation
        n = max(2, int(math.ceil(retardation.truncation_time / self.dt)) + 1)
        self.length = n
        dofs = self._DOFS
        c = self._HISTORY_COLUMNS
        u = float(forward_speed)
        if u and not (corner is not None and 0.0 < corner < math.pi / self.dt):
            raise ValueError(f"the forward-speed moments need a wave-frequency corner in (0, π/dt), found {corner}")
        self.forward_speed = u
        self.equilibrium_pitch = float(equilibrium_pitch)
        self.corner = float(corner or 0.0)
        grid = np.arange(n) * self.dt
        weights = np.ones(n)
        weights[0] = weights[-1] = 0.5
        # A(0) = A∞ − ∫ τ K dτ as this model's history sum takes it: the added mass that a slowly accelerating
        # motion meets (∫ K(τ) ẋ(t − τ) dτ ≈ ẋ ∫K − ẍ ∫ τ K dτ; Ogilvie's relation (3) at ω → 0).
        self.zero_frequency_added_mass: np.ndarray = retardation.added_mass_infinity - self.dt * np.einsum(
            "j,j,jab->ab", weights, grid, retardation.sample(grid))
        self._state_space: StateSpaceMemory | None = None
        if memory == "state_space":
            # The fitted state-space model supplies the history's part (radiation_state_space): its stage offsets,
            # its stage's own-row matrices in place of h/2 K(0), and its own A(0), ∫G and ε.
            self._state_space = StateSpaceMemory(retardation, dofs, self.dt, u, self.fit_error)
            own_row = self._state_space.own_stage_matrices
            residue, tail_sum = self._state_space.residue, self._state_space.tail_integral
            self.zero_frequency_added_mass[np.ix_(dofs, dofs)] = self._state_space.zero_frequency_added_mass
        else:
            own_row, residue, tail_sum = self._convolution_setup(grid, weights)
        # The stage's own row [s, d, s_w]: B∞ on s (zero-speed kernels: none), the memory's own-row part on s and d
        # (h/2 K(0) for the convolution), and the speed moments' A∞ terms on s_w: + U A∞_3· s_w in pitch,
        # − U A∞_2· s_w in yaw.
        a_inf = retardation.added_mass_infinity
        b_inf = retardation.damping_infinity[np.ix_(dofs, dofs)]
        self._stage_matrices = np.zeros((3, 5, 3 * _CHANNELS))
        for stage in range(3):
            self._stage_matrices[stage, :, :_CHANNELS] = b_inf
            self._stage_matrices[stage, :, :c] += own_row[stage]
            self._stage_matrices[stage, 3, c:] = -u * a_inf[2, dofs]  # + U A∞_3· s_w in pitch
            self._stage_matrices[stage, 4, :_CHANNELS] += u * tail_sum  # − U (A∞ − A(0))_2· s in yaw
            self._stage_matrices[stage, 4, _CHANNELS:c] = u * residue  # − U ε_2· d in yaw
        self._stage_offsets = np.zeros((3, 5))
        # Filter steps to the three stages (h = 0, dt/2, dt).
        self._filters = [_wave_frequency_filter(self.corner, 0.5 * stage * self.dt) for stage in range(3)]
        self._t_last: float | None = None
        self._filter_state = np.zeros((_CHANNELS, 2))
        self._velocities = np.zeros(_CHANNELS)
        self._row = np.zeros(3 * _CHANNELS)

    def _convolution_setup(self, grid: np.ndarray, weights: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The convolution's kernels, pairs and history; returns its stage's own-row part ``h/2 K(0)`` (3, 5, 10),
        the truncation residue ε and ``∫G`` of the sway row (with the history sum's own weights)."""
        retardation, dofs, c, u, n = (self.retardation, self._DOFS, self._HISTORY_COLUMNS, self.forward_speed,
                                      self.length)
        # G(τ) = ∫_τ^T K of the sway row, and the truncation residue ε = G(0) = ∫K (zero for the exact kernel).
        sway_tail = _tail_integral(retardation.times, retardation.kernels[:, 1, dofs])
        residue = sway_tail[0]

        def sampled(times: np.ndarray) -> np.ndarray:
            k = retardation.sample(times)
            out = np.zeros((times.size, 5, c))
            out[:, :, :_CHANNELS] = k[:, dofs][:, :, dofs]
            # Pitch: + U K_3· * d. Yaw: + U G_2· * s (see the docstring).
            out[:, 3, _CHANNELS:] = -u * k[:, 2, dofs]
            for j in range(_CHANNELS):
                out[:, 4, j] -= u * np.interp(times, retardation.times, sway_tail[:, j], right=0.0)
            return out

        full = sampled(grid)
        half = sampled(grid + 0.5 * self.dt)
        # History sums for a stage at t_k + h, h in {0, dt/2, dt}: dt Σ_j c_j K(h + j dt) x_{k−j}.
        kernels = {
            0: self.dt * weights[:, None, None] * full,
            1: self.dt * weights[:, None, None] * half,
            2: self.dt * weights[:, None, None] * np.concatenate([full[1:], np.zeros((1, 5, c))]),
        }
        k0 = full[0]
        k_half = half[0]
        k_full = full[1] if n > 1 else np.zeros((5, c))
        k_last = full[-1]
        # The history is kept per (row, column) pair that a kernel couples: (3P, n) kernels, (4, P) first samples.
        coupled = np.argwhere(np.any([np.abs(k).max(axis=0) > 0.0 for k in (full, half)], axis=0))
        self._pair_rows = np.ascontiguousarray(coupled[:, 0], dtype=np.int64)
        self._pair_columns = np.ascontiguousarray(coupled[:, 1], dtype=np.int64)
        rows, columns = self._pair_rows, self._pair_columns
        self._pair_kernels = np.ascontiguousarray(
            np.vstack([kernels[stage][:, rows, columns].T for stage in (0, 1, 2)]))
        self._first_samples = np.ascontiguousarray(
            np.stack([m[rows, columns] for m in (k0, k_half, k_full, k_last)]))
        self._end_sum = np.zeros(5)
        # ∫G = A∞ − A(0), taken with the history sum's own weights so that a constant s cancels exactly.
        tail_sum = self.dt * np.array([weights @ np.interp(grid, retardation.times, sway_tail[:, j], right=0.0)
                                       for j in range(_CHANNELS)])
        # Doubled ring buffer of the pairs' history values: the window [head, head + n) is contiguous, newest first.
        self._history = np.zeros((self._pair_rows.size, 2 * n))
        self._head = n
        own_row = np.stack([(0.25 * stage * self.dt) * k0 for stage in range(3)])
        return own_row, residue, tail_sum

    def velocities(self, state: np.ndarray) -> np.ndarray:
        """The seakeeping velocities ``s`` of a 12-state."""
        rotation = rotation_matrix(state[ROLL], state[PITCH], state[YAW])
        return _seakeeping_velocities(state, rotation, self.forward_speed, self.equilibrium_pitch)

    def _update_stage_offsets(self, restart: bool = False) -> None:
        """The parts of the three stages' loads that the stage's own velocity does not change, once per step.

        A stage at ``t_k + h`` loads ``−(offset_h + M_h [s, d, s_w])`` with
        ``offset_h = dt Σ_j c_j K(h + j dt) x_{k−j} + h/2 K(h) x_k`` (h = 0: the history sum alone), and the
        history is fixed between accepted steps, so the long sums are taken once per step, not once per stage.
        Except after a restart, the step-start sum is the previous step's end sum re-weighted at its ends:
        ``S_0(k+1) = S_dt(k) + dt/2 [K(0) x_{k+1} + K(dt) x_k − K((n−1) dt) x_{k+2−n}]``.
        The state-space memory gives ``offset_h = C (Φ_h z_k + Γ0_h x_k)`` instead (:mod:`.radiation_state_space`).
        """
        if self._state_space is not None:
            self._state_space.stage_offsets(self._stage_offsets)
            return
        _memory_stage_offsets(self._pair_kernels, self._history, self._head, self._pair_rows, self._first_samples,
                              self.dt, self._end_sum, restart, self._stage_offsets, self._end_sum)

    def _record(self, restart: bool = False) -> None:
        """Take the step's history row ``[s, d]`` into the memory: the ring buffer (filled with it on a restart) or
        the state-space model's state."""
        if self._state_space is not None:
            if restart:
                self._state_space.reset(self._row[:self._HISTORY_COLUMNS])
            else:
                self._state_space.record(self._row[:self._HISTORY_COLUMNS])
            return
        if restart:
            self._history[:] = self._row[self._pair_columns][:, None]
            self._head = self.length
            return
        self._head -= 1
        if self._head < 0:
            self._history[:, self.length:] = self._history[:, : self.length]
            self._head = self.length - 1
        pairs = self._row[self._pair_columns]
        self._history[:, self._head] = pairs
        self._history[:, self._head + self.length] = pairs

    def reset(self, state: np.ndarray, t: float) -> None:
        """Start the history at ``t`` with the motion of ``state`` having lasted forever.

        A velocity held forever has no wave-frequency part: the filter starts at its steady state for ``s``
        (``x1 = s/a``, ``x2 = s/a²``), where ``d = s_w = 0``.
        """
        s = self.velocities(state)
        self._velocities[:] = s
        if self.corner > 0.0:
            self._filter_state[:, 0] = s / self.corner
            self._filter_state[:, 1] = s / self.corner**2
        else:
            self._filter_state[:] = 0.0
        self._row[:_CHANNELS] = s
        self._row[_CHANNELS:] = 0.0
        self._record(restart=True)
        self._t_last = float(t)
        self._update_stage_offsets(restart=True)

    def advance(self, state: np.ndarray, t: float) -> None:
        """Record the velocity of an accepted step at time ``t``."""
        if self._t_last is None:
            self.reset(state, t)
            return
        s = self.velocities(state)
        transition, gain = self._filters[2]
        self._row[:_CHANNELS] = s
        _wave_frequency_step(self._filter_state, self._velocities, s, transition, gain, self.corner,
                             self._filter_state, self._row)
        self._velocities[:] = s
        self._record()
        self._t_last = float(t)
        self._update_stage_offsets()

    def _stage(self, t: float) -> int:
        """The RK4 stage (0: the step's start, 1: its middle, 2: its end) of a load at ``t``."""
        if self._t_last is None:
            raise ValueError("memory force evaluated before its history was started (reset)")
        h = t - self._t_last
        stage = int(round(2.0 * h / self.dt))
        if not (0 <= stage <= 2 and abs(h - 0.5 * stage * self.dt) < 1e-6 * self.dt):
            raise ValueError(f"memory force evaluated at t = {t} s, off the fixed-step grid of its history "
                             f"(last step {self._t_last} s, dt {self.dt} s): the convolution needs a fixed step")
        return stage

    def force(self, state: np.ndarray, t: float) -> np.ndarray:
        if self._t_last is None:
            self.reset(state, t)
        stage = self._stage(t)
        transition, gain = self._filters[stage]
        return _memory_body_load(state, self._stage_offsets[stage], self._stage_matrices[stage], self.forward_speed,
                                 self.equilibrium_pitch, self._filter_state, self._velocities, transition, gain,
                                 self.corner)
