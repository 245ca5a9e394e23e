"""The radiation memory as a state-space model: frequency-domain identification of the retardation functions.

Cummins' memory ``μ(t) = ∫₀^∞ K(τ) ẋ(t − τ) dτ`` (:mod:`.radiation`, eq. 1) is a linear filter of the velocity
with the transfer function, per coupled DOF pair,

    K(jω) = ∫₀^∞ K(t) e^{−jωt} dt = B(ω) − B∞ + jω [A(ω) − A∞],                                  (1)

(Ogilvie 1964; the two transforms (2), (3) of :mod:`.radiation`). Perez & Fossen (2008, "Time- vs. frequency-
domain identification of parametric radiation force models for marine structures at zero speed", Modeling,
Identification and Control 29(1), 1-19) approximate it by a rational function with the properties K(jω) must
have: a zero at s = 0 (no damping at zero frequency), strictly proper (K(jω) → 0 as ω → ∞), relative degree one
(K(0⁺) finite and non-zero), stable and passive. The identification here is theirs (Perez & Fossen 2009, "A
Matlab toolbox for parametric identification of radiation-force models of ships and offshore structures",
Modeling, Identification and Control 30(1), 1-15, the MSS FDI toolbox):

    K̂(s) = s P(s)/Q(s),  deg P = n − 2,  Q monic of degree n,                                   (2)

fitted to ``K(jω)/(jω)`` (the zero at s = 0 taken out of the data) by iterated linear least squares
(Sanathanan & Koerner 1963: ``min Σ |Q(jω_k) H_k − P(jω_k)|² / |Q_prev(jω_k)|²``, Levy's linearisation
re-weighted by the previous denominator), in frequencies scaled by that of the peak ``|K|`` and values by that
peak. Unstable poles are reflected into the left half-plane and the numerator is refitted with those poles
fixed (linear least squares again).

**Order by a stated error.** The order n rises from 2 to :data:`MAX_ORDER` (with no more coefficients than given
frequencies) until, for the pair (i, j),

    e_ij = max( ‖B̂ − B‖ / √(‖B̃_ii‖ ‖B̃_jj‖),  ‖Â − A‖ / √(‖A_ii − A∞_ii‖ ‖A_jj − A∞_jj‖) ) ≤ ε,     (3)

2-norms over the given frequencies, with ``B̂ = Re K̂(jω) + B∞`` and ``Â = A∞ + Im K̂(jω)/ω``: for a diagonal
pair the relative RMS error of the damping and of the frequency-dependent added mass, for a coupling the same
error on the scale of the two diagonal terms (a coupling small against them needs no more precision in absolute
terms). ``ε`` is :data:`DEFAULT_FIT_ERROR` (1 %) unless stated; the FDI toolbox's criterion, R² ≥ 0.99 on A and
on B, is about ε = 10 % in these terms. Pairs whose damping peaks below :data:`COUPLING_THRESHOLD` of the
diagonal ones (a symmetric hull's heave-roll) are left out.

**Realisation and discretisation.** Each K̂ is realised (controllable canonical form in the scaled frequency,
diagonally balanced) as ``ż = A z + B x``, ``μ = C z``, so ``K̂(t) = C e^{At} B``. On the fixed step the input
is taken piecewise linear between the step points, which is how the convolution's trapezoidal history sum takes
it; the exact solution over a stage of length h is then (first-order hold; Franklin, Powell & Workman 1998,
Digital Control of Dynamic Systems, §6.3.2)

    z(t_k + h) = Φ_h z_k + Γ0_h x_k + Γ1_h x(t_k + h),
    [[Φ_h, Γ_h, Λ_h], [0, I, I], [0, 0, I]] = exp([[A h, B h, 0], [0, 0, I], [0, 0, 0]]),
    Γ0_h = Γ_h − Λ_h,  Γ1_h = Λ_h,                                                                (4)

so that an RK4 stage at ``t_k + h`` (h = 0, dt/2, dt) loads ``C (Φ_h z_k + Γ0_h x_k)``, fixed once per step (the
stage offset), plus ``C Γ1_h`` times its own velocity (the stage matrix), as the convolution's offsets and its
``h/2 K(0)`` term do (:class:`.radiation.MemoryForce`). The memory is the fixed state z: its size is the sum of
the orders, whatever the kernels' length.

Taghipour, Perez & Moan (2008, "Hybrid frequency-time domain models for dynamic response analysis of marine
structures", Ocean Engineering 35, 685-705) compare the approximations: the state-space model is cheaper per
step than the convolution and as accurate once the fit is; the convolution needs no fit and takes whatever
kernel the coefficients give (docs/radiation.md, §6, for when to choose which).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numba
import numpy as np
import scipy.linalg

from ..vessel.ship import DEFAULT_MEMORY_FIT_ERROR, RADIATION_MEMORY_MODELS

if TYPE_CHECKING:
    from .radiation import RetardationFunctions

__all__ = ["MEMORY_MODELS", "DEFAULT_FIT_ERROR", "MAX_ORDER", "RadiationTransferFunction", "identify_pair",
           "identify_radiation", "first_order_hold", "StateSpaceMemory"]

MEMORY_MODELS = RADIATION_MEMORY_MODELS
"""The radiation memory models of :class:`.radiation.MemoryForce` (the ship file's ``radiation: memory``)."""

DEFAULT_FIT_ERROR = DEFAULT_MEMORY_FIT_ERROR
"""The stated fit error ε of (3) when none is given (the ship file's ``radiation: memory_fit_error``)."""

MAX_ORDER = 16
"""The highest order n tried for one DOF pair."""

COUPLING_THRESHOLD = 1e-6
"""A coupling whose peak ``|K(jω)|`` is below this fraction of its diagonal pairs' (√ of the product) is zero."""

_ITERATIONS = 30
"""Sanathanan-Koerner iterations per order (the re-weighted fits settle within a few)."""


@dataclass(frozen=True)
class RadiationTransferFunction:
    """The fitted ``K̂(s) = κ σ P(σ)/Q(σ)`` of one DOF pair, ``σ = s/ω_r`` (eq. 2).

    Attributes:
        row, column: the DOF pair (0..5): the load in ``row`` from the velocity in ``column``.
        numerator: P's coefficients, lowest power first (degree n − 2).
        denominator: Q's coefficients, lowest power first, monic (degree n).
        frequency_scale: ω_r [rad/s], the frequency of the peak ``|K(jω)|``.
        gain_scale: κ, the peak ``|K(jω)|``.
        error: e of (3) on the data it was fitted to.
    """

    row: int
    column: int
    numerator: np.ndarray
    denominator: np.ndarray
    frequency_scale: float
    gain_scale: float
    error: float

    @property
    def order(self) -> int:
        return self.denominator.size - 1

    @property
    def poles(self) -> np.ndarray:
        """The poles of K̂ [rad/s]; all with a negative real part."""
        return self.frequency_scale * np.roots(self.denominator[::-1])

    def response(self, omega: np.ndarray) -> np.ndarray:
        """``K̂(jω)``, complex, at the frequencies ``omega`` [rad/s]."""
        sigma = 1j * np.asarray(omega, float) / self.frequency_scale
        return (self.gain_scale * sigma * np.polyval(self.numerator[::-1], sigma)
                / np.polyval(self.denominator[::-1], sigma))

    def realisation(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """``(A, B, C)`` with ``K̂(s) = C (sI − A)⁻¹ B``: (n, n), (n, 1), (1, n).

        The controllable canonical form of ``σ P(σ)/Q(σ)`` is scaled to ``A = ω_r A_σ``, ``B = B_σ``,
        ``C = κ ω_r C_σ`` (since ``(s/ω_r − A_σ)⁻¹ = ω_r (s − ω_r A_σ)⁻¹``), then balanced by a diagonal
        similarity (``scipy.linalg.matrix_balance``), which leaves the transfer function unchanged.
        """
        n = self.order
        a = np.zeros((n, n))
        a[:-1, 1:] = np.eye(n - 1)
        a[-1, :] = -self.denominator[:-1]
        b = np.zeros((n, 1))
        b[-1, 0] = 1.0
        c = np.zeros((1, n))
        c[0, 1:n] = self.numerator  # σ P(σ): the coefficients of σ¹ … σ^{n−1}
        balanced, (scaling, _) = scipy.linalg.matrix_balance(a, permute=False, separate=True)
        a, b, c = balanced, b / scaling[:, None], c * scaling[None, :]
        return self.frequency_scale * a, b, self.gain_scale * self.frequency_scale * c

    def kernel(self, times: np.ndarray) -> np.ndarray:
        """The retardation function of the fit, ``K̂(t) = C e^{At} B``, at equally spaced ``times`` from 0."""
        times = np.asarray(times, float)
        a, b, c = self.realisation()
        step = scipy.linalg.expm(a * (times[1] - times[0])) if times.size > 1 else np.eye(self.order)
        out = np.empty(times.size)
        state = scipy.linalg.expm(a * times[0]) @ b
        for k in range(times.size):
            out[k] = (c @ state)[0, 0]
            state = step @ state
        return out


def _levy_fit(sigma: np.ndarray, values: np.ndarray, order: int) -> tuple[np.ndarray, np.ndarray]:
    """``P`` (degree n − 2) and monic ``Q`` (degree n) minimising ``Σ |Q H − P|² / |Q_prev|²`` iteratively
    (Sanathanan & Koerner 1963), ``H = values`` at the scaled ``sigma = jω/ω_r``; then the unstable poles
    reflected and ``P`` refitted with them."""
    numerator_degree = order - 2
    weight = np.ones(sigma.size)
    powers = np.stack([sigma**k for k in range(order + 1)], axis=1)  # (W, n + 1)
    for _ in range(_ITERATIONS):
        design = np.hstack([powers[:, : numerator_degree + 1], -values[:, None] * powers[:, :order]])
        rhs = values * powers[:, order]
        design, rhs = design * weight[:, None], rhs * weight
        solution = np.linalg.lstsq(np.vstack([design.real, design.imag]), np.concatenate([rhs.real, rhs.imag]),
                                   rcond=None)[0]
        denominator = np.concatenate([solution[numerator_degree + 1:], [1.0]])
        weight = 1.0 / np.maximum(np.abs(powers @ denominator), 1e-12)
    poles = np.roots(denominator[::-1])
    # Reflect unstable poles (Perez & Fossen 2009); a pole on the imaginary axis is moved just left of it.
    poles = -np.maximum(np.abs(poles.real), 1e-6 * np.abs(poles)) + 1j * poles.imag
    denominator = np.real(np.poly(poles))[::-1]
    q = powers @ denominator
    design = powers[:, : numerator_degree + 1] / q[:, None]
    numerator = np.linalg.lstsq(np.vstack([design.real, design.imag]),
                                np.concatenate([values.real, values.imag]), rcond=None)[0]
    return numerator, denominator


def _norm(values: np.ndarray) -> float:
    return float(np.linalg.norm(values))


def identify_pair(omega: np.ndarray, added_mass: np.ndarray, damping: np.ndarray, added_mass_infinity: float,
                  damping_infinity: float = 0.0, *, row: int = 0, column: int = 0,
                  damping_scale: float | None = None, added_mass_scale: float | None = None,
                  fit_error: float = DEFAULT_FIT_ERROR, max_order: int = MAX_ORDER) -> RadiationTransferFunction:
    """The lowest-order fit (2) of one pair's ``K(jω)`` (1) whose error (3) is at most ``fit_error``.

    Args:
        omega: (W,) positive frequencies [rad/s].
        added_mass, damping: (W,) A_ij(ω), B_ij(ω).
        added_mass_infinity, damping_infinity: A∞_ij, B∞_ij.
        row, column: the pair's DOFs (carried into the result).
        damping_scale, added_mass_scale: the denominators of (3), ``√(‖B̃_ii‖ ‖B̃_jj‖)`` and
            ``√(‖A_ii − A∞_ii‖ ‖A_jj − A∞_jj‖)``; default this pair's own norms (a diagonal pair).
        fit_error: ε of (3).
        max_order: the highest order tried; at most ``(W + 1)/2``, so that the 2n − 1 coefficients are no more
            than half the 2W real equations (a higher order would interpolate the data, not fit them).

    Raises:
        ValueError: no order up to ``max_order`` meets ``fit_error`` (the message gives the best reached).
    """
    omega = np.asarray(omega, float)
    damping_tilde = np.asarray(damping, float) - damping_infinity
    added_tilde = np.asarray(added_mass, float) - added_mass_infinity
    transfer = damping_tilde + 1j * omega * added_tilde
    peak = int(np.argmax(np.abs(transfer)))
    gain_scale = float(np.abs(transfer[peak]))
    frequency_scale = float(omega[peak])
    sigma = 1j * omega / frequency_scale
    values = transfer / gain_scale / sigma  # the zero at s = 0 taken out (FDI toolbox)
    max_order = min(max_order, (omega.size + 1) // 2)
    if max_order < 2:
        raise ValueError(f"the state-space radiation memory needs at least 3 frequencies, found {omega.size}")
    damping_scale = damping_scale or _norm(damping_tilde)
    added_mass_scale = added_mass_scale or _norm(added_tilde)
    best: RadiationTransferFunction | None = None
    for order in range(2, max_order + 1):
        numerator, denominator = _levy_fit(sigma, values, order)
        fit = RadiationTransferFunction(row, column, numerator, denominator, frequency_scale, gain_scale, math.inf)
        fitted = fit.response(omega)
        error = max(_norm(fitted.real - damping_tilde) / damping_scale,
                    _norm(fitted.imag / omega - added_tilde) / added_mass_scale)
        fit = RadiationTransferFunction(row, column, numerator, denominator, frequency_scale, gain_scale, error)
        if error <= fit_error:
            return fit
        if best is None or error < best.error:
            best = fit
    raise ValueError(f"the state-space radiation memory of DOF pair ({row}, {column}) fits K(jω) to {best.error:.3g} "
                     f"at best (order {best.order}, at most {max_order}), above the stated error {fit_error}")


def identify_radiation(retardation: RetardationFunctions, dofs: np.ndarray, fit_error: float = DEFAULT_FIT_ERROR,
                       max_order: int = MAX_ORDER) -> dict[tuple[int, int], RadiationTransferFunction]:
    """The fits (2) of every coupled pair among ``dofs`` of the frequency-domain data of ``retardation``, keyed
    by (row, column) DOF; pairs below :data:`COUPLING_THRESHOLD` of their diagonal ones are left out."""
    positive = retardation.omega > 0.0
    omega = retardation.omega[positive]
    added = retardation.added_mass[positive]
    damping = retardation.damping[positive]
    a_inf, b_inf = retardation.added_mass_infinity, retardation.damping_infinity
    transfer = damping - b_inf[None] + 1j * omega[:, None, None] * (added - a_inf[None])
    peak = np.abs(transfer).max(axis=0)
    damping_norm = np.linalg.norm(damping - b_inf[None], axis=0)
    added_norm = np.linalg.norm(added - a_inf[None], axis=0)
    fits = {}
    for i in dofs:
        for j in dofs:
            diagonal = math.sqrt(peak[i, i] * peak[j, j])
            if peak[i, j] <= COUPLING_THRESHOLD * diagonal or diagonal == 0.0:
                continue
            fits[(int(i), int(j))] = identify_pair(
                omega, added[:, i, j], damping[:, i, j], a_inf[i, j], b_inf[i, j], row=int(i), column=int(j),
                damping_scale=math.sqrt(damping_norm[i, i] * damping_norm[j, j]),
                added_mass_scale=math.sqrt(added_norm[i, i] * added_norm[j, j]), fit_error=fit_error,
                max_order=max_order)
    return fits


def first_order_hold(a: np.ndarray, b: np.ndarray, h: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``(Φ_h, Γ0_h, Γ1_h)`` of (4): the exact step of ``ż = A z + B x`` over ``h`` for x linear in time."""
    n, m = b.shape
    block = np.zeros((n + 2 * m, n + 2 * m))
    block[:n, :n] = a * h
    block[:n, n:n + m] = b * h
    block[n:n + m, n + m:] = np.eye(m)
    exponential = scipy.linalg.expm(block)
    transition = exponential[:n, :n]
    ramp = exponential[:n, n + m:]
    return transition, exponential[:n, n:n + m] - ramp, ramp


@numba.njit(cache=True)
def _state_space_record(transition: np.ndarray, block_start: np.ndarray, block_end: np.ndarray,
                        input_column: np.ndarray, previous_gain: np.ndarray, new_gain: np.ndarray, state: np.ndarray,
                        inputs: np.ndarray, new_inputs: np.ndarray, scratch: np.ndarray) -> None:
    """``z ← Φ z + Γ0 x_k + Γ1 x_{k+1}``, then ``x_k ← x_{k+1}`` (compiled, numba): Φ is block diagonal (state r
    couples to the columns ``[block_start[r], block_end[r])`` only) and each state is driven by one input,
    ``input_column[r]``, with the gains ``previous_gain[r]``, ``new_gain[r]``."""
    for r in range(state.size):
        column = input_column[r]
        acc = previous_gain[r] * inputs[column] + new_gain[r] * new_inputs[column]
        for c in range(block_start[r], block_end[r]):
            acc += transition[r, c] * state[c]
        scratch[r] = acc
    state[:] = scratch
    inputs[:] = new_inputs


@numba.njit(cache=True)
def _state_space_offsets(offset_state: np.ndarray, offset_input: np.ndarray, state: np.ndarray, inputs: np.ndarray,
                         out: np.ndarray) -> None:
    """``out (3, 5) = C (Φ_h z + Γ0_h x)`` from the stacked (15, n) and (15, 10) matrices (compiled, numba)."""
    rows = out.shape[1]
    for k in range(offset_state.shape[0]):
        acc = 0.0
        for c in range(state.size):
            acc += offset_state[k, c] * state[c]
        for j in range(inputs.size):
            acc += offset_input[k, j] * inputs[j]
        out[k // rows, k % rows] = acc


class StateSpaceMemory:
    """The state-space part of :class:`.radiation.MemoryForce` (``memory="state_space"``): what its convolution
    history and kernels give there, from the fits (2) discretised by (4).

    The inputs are the memory's history row ``x = [s, d]`` (the five seakeeping velocities and their
    wave-frequency displacements), the outputs its five loads (sway, heave, roll, pitch, yaw), as in the
    convolution: each fitted pair (row i, column j) is one block driven by ``s_j`` with output ``C`` to row i; at
    forward speed ``U`` the heave row's pairs drive a second block from ``d_j`` with output ``−U C`` to pitch
    (the pitch Munk moment ``+U K_3· * d``), and the sway row's blocks add ``U C A⁻¹`` to yaw: the kernel
    ``−U G_2·`` with ``G(τ) = ∫_τ^∞ K̂ = −C A⁻¹ e^{Aτ} B``, whose integral is ``∫G = C A⁻² B`` and whose residue
    is ``ε = G(0) = −C A⁻¹ B = K̂(0) = 0`` (the zero at s = 0).

    Attributes:
        fits: the pairs' fits, keyed by (row, column) DOF.
        order: the size of the state z.
        own_stage_matrices: (3, 5, 10) ``C Γ1_h``: the stage's own row's part, h = 0, dt/2, dt.
        tail_integral: (5,) ``∫G`` of the sway row per column (the yaw moment's ``A∞ − A(0)``).
        residue: (5,) ``ε`` of the sway row per column.
        zero_frequency_added_mass: (5, 5) ``A(0) = A∞ − ∫ τ K̂ dτ = A∞ − C A⁻² B`` among ``dofs``.
    """

    def __init__(self, retardation: RetardationFunctions, dofs: np.ndarray, dt: float, forward_speed: float = 0.0,
                 fit_error: float = DEFAULT_FIT_ERROR) -> None:
        dofs = np.asarray(dofs)
        channels = dofs.size
        columns = 2 * channels
        u = float(forward_speed)
        self.fits = identify_radiation(retardation, dofs, fit_error)
        index = {int(d): k for k, d in enumerate(dofs)}
        sway, heave, pitch, yaw = index[1], index[2], index[4], index[5]
        blocks = []  # (A, B, input column, {output row: C})
        self.tail_integral = np.zeros(channels)
        self.residue = np.zeros(channels)
        self.zero_frequency_added_mass = retardation.added_mass_infinity[np.ix_(dofs, dofs)].copy()
        for (i, j), fit in self.fits.items():
            a, b, c = fit.realisation()
            row, column = index[i], index[j]
            a_inv_b = np.linalg.solve(a, b)
            a_inv2_b = np.linalg.solve(a, a_inv_b)
            self.zero_frequency_added_mass[row, column] -= (c @ a_inv2_b).item()
            outputs = {row: c}
            if row == sway:
                self.tail_integral[column] = (c @ a_inv2_b).item()
                self.residue[column] = -(c @ a_inv_b).item()
                if u:
                    outputs[yaw] = u * np.linalg.solve(a.T, c.T).T  # U C A⁻¹
            blocks.append((a, b, column, outputs))
            if u and row == heave:
                blocks.append((a, b, channels + column, {pitch: -u * c}))
        self.order = sum(a.shape[0] for a, *_ in blocks)
        n = self.order
        inputs = np.zeros((n, columns))
        output = np.zeros((channels, n))
        system = np.zeros((n, n))
        self._block_start = np.zeros(n, dtype=np.int64)
        self._block_end = np.zeros(n, dtype=np.int64)
        self._input_column = np.zeros(n, dtype=np.int64)
        start = 0
        for a, b, column, outputs in blocks:
            block = slice(start, start + a.shape[0])
            system[block, block] = a
            inputs[block, column] = b[:, 0]
            for row, c in outputs.items():
                output[row, block] += c[0]
            self._block_start[block], self._block_end[block] = start, start + a.shape[0]
            self._input_column[block] = column
            start += a.shape[0]
        # (4) for the three stages; the block-diagonal system is discretised whole (its blocks do not mix).
        holds = [first_order_hold(system, inputs, 0.5 * stage * dt) for stage in range(3)]
        transition, previous_gain, new_gain = holds[2]
        states = np.arange(n)
        self._transition = np.ascontiguousarray(transition)
        self._previous_gain = np.ascontiguousarray(previous_gain[states, self._input_column])
        self._new_gain = np.ascontiguousarray(new_gain[states, self._input_column])
        self._offset_state = np.ascontiguousarray(np.vstack([output @ hold[0] for hold in holds]))  # (15, n)
        self._offset_input = np.ascontiguousarray(np.vstack([output @ hold[1] for hold in holds]))  # (15, 10)
        self.own_stage_matrices = np.stack([output @ hold[2] for hold in holds])
        # The state of a constant input held forever: z = −A⁻¹ B x.
        self._steady = -np.linalg.solve(system, inputs) if n else np.zeros((0, columns))
        self._state = np.zeros(n)
        self._scratch = np.zeros(n)
        self._inputs = np.zeros(columns)

    def reset(self, inputs: np.ndarray) -> None:
        """Start from ``inputs`` (the history row [s, d]) held forever."""
        self._inputs[:] = inputs
        self._state[:] = self._steady @ self._inputs

    def record(self, inputs: np.ndarray) -> None:
        """Step the state over an accepted step that ends at ``inputs`` (eq. 4 with h = dt)."""
        _state_space_record(self._transition, self._block_start, self._block_end, self._input_column,
                            self._previous_gain, self._new_gain, self._state, self._inputs,
                            np.ascontiguousarray(inputs, dtype=float), self._scratch)

    def stage_offsets(self, out: np.ndarray) -> None:
        """Fill ``out`` (3, 5): ``C (Φ_h z_k + Γ0_h x_k)`` for h = 0, dt/2, dt."""
        _state_space_offsets(self._offset_state, self._offset_input, self._state, self._inputs, out)
