"""Strip-theory diffraction forces, in the time domain and as the frequency-domain transfer of the linear method.

Koskinen (2012, §4.1.2) models the diffraction forces "as a function of the hull geometry dependent added mass
and damping coefficients and a moving entity ... the wave water particles as supposed to the oscillating hull".
That is the relative-motion form of strip theory (Salvesen, Tuck & Faltinsen 1970, the diffraction part of
their eq. 31; Journée & Adegeest 2003, SEAWAY theory manual, "relative motion" concept): per unit length, a
restrained section in waves feels

    f_3 = a33 ẇ + (b33 − U ∂a33/∂x) w,        f_2 = a22 v̇ + (b22 − U ∂a22/∂x) v,
    f_4 = a42 v̇ + (b42 − U ∂a42/∂x) v,

with ``w`` and ``v`` the incident-wave vertical and transverse particle velocities seen by the section (so
``ẇ`` is their rate following the section, at the encounter frequency), and the 2D coefficients at the
encounter frequency of each wave component. Moments: ``M_5 = −∫ x f_3 dx`` (pitch, bow down) and
``M_6 = ∫ x f_2 dx``. The particle kinematics are taken on the centreplane at the depth of the immersed
section's centroid (a documented choice: a single depth per section, where the orbital motion represents the
section's immersed area).

Each wave component n contributes ``Re[H(ω_n, μ_n) a_n e^{iθ_n(t)}]``, where ``θ_n`` is its phase at G and
``H`` the complex transfer per unit amplitude computed by :func:`diffraction_transfer`. The time-domain model
sums that over the components at the ship's instantaneous position and heading, so it holds in regular and in
irregular seas, and the linear method uses the very same ``H``.
"""

from __future__ import annotations

import functools
import math
from typing import Protocol

import numba
import numpy as np

from ..common.vector_math import vector_cos
from ..sea.waves import component_phase
from .strip_theory import StripTheory

__all__ = ["diffraction_transfer", "strip_theory_transfer", "DiffractionTransfer", "DiffractionForce"]

_HALF_PI = 0.5 * math.pi


def _section_coefficients(strip: StripTheory, omega_e: np.ndarray) -> dict[str, np.ndarray]:
    """2D coefficients (components, sections) at each encounter frequency, clipped into the table."""
    table = strip.tables
    w = np.clip(np.abs(omega_e), table.omega[0], table.omega[-1])
    grid = table.omega
    position = np.interp(w, grid, np.arange(grid.size))
    low = np.minimum(position.astype(int), grid.size - 2)
    frac = (position - low)[:, None]
    out = {}
    for kind in ("a22", "b22", "a33", "b33", "a24", "b24"):
        values = table.values[kind]
        out[kind] = values[:, low].T * (1.0 - frac) + values[:, low + 1].T * frac
    return out


def diffraction_transfer(strip: StripTheory, omega: np.ndarray, wavenumber: np.ndarray, relative_heading: np.ndarray,
                         speed: float) -> np.ndarray:
    """Complex diffraction load per unit wave amplitude, (N, 6), body frame about G.

    With ``ζ = Re[a e^{iθ}]`` at G and the time factor ``e^{−iω_e t}`` of the phase seen by the moving ship,
    a section at x (from G) sees ``e^{i k x cos μ}`` more phase; its particle velocities are
    ``w = Re[−iω e^{−k d} ζ]`` and ``v = Re[ω e^{−k d} sin μ ζ]`` (d the centroid depth), and the rate following
    the section multiplies them by ``−iω_e``.

    Args:
        strip: the ship's strip theory.
        omega, wavenumber, relative_heading: (N,) per component: ω [rad/s], k [rad/m], μ [rad].
        speed: forward speed U [m/s].
    """
    omega = np.atleast_1d(np.asarray(omega, float))
    k = np.atleast_1d(np.asarray(wavenumber, float))
    mu = np.atleast_1d(np.asarray(relative_heading, float))
    geo = strip.geometry
    x = geo.x
    omega_e = omega - k * speed * np.cos(mu)
    c = _section_coefficients(strip, omega_e)
    phase = np.exp(1j * k[:, None] * x[None, :] * np.cos(mu)[:, None]) * np.exp(-k[:, None] * geo.centroid_depth)
    w = -1j * omega[:, None] * phase
    v = omega[:, None] * np.sin(mu)[:, None] * phase
    # The rate following the section is −iω_e times the amplitude. For ω_e < 0 the real signal is one of
    # frequency |ω_e|, and the real relation f = a ẇ + b w holds with the coefficients at |ω_e|.
    rate = -1j * omega_e[:, None]
    gradients = {kind: np.gradient(c[kind], x, axis=1) for kind in ("a22", "a33", "a24")}
    f3 = (c["a33"] * rate + c["b33"] - speed * gradients["a33"]) * w
    f2 = (c["a22"] * rate + c["b22"] - speed * gradients["a22"]) * v
    f4 = (c["a24"] * rate + c["b24"] - speed * gradients["a24"]) * v
    out = np.zeros((omega.size, 6), dtype=complex)
    out[:, 1] = np.trapezoid(f2, x, axis=1)
    out[:, 2] = np.trapezoid(f3, x, axis=1)
    out[:, 3] = np.trapezoid(f4, x, axis=1)
    out[:, 4] = -np.trapezoid(x * f3, x, axis=1)
    out[:, 5] = np.trapezoid(x * f2, x, axis=1)
    return out


@numba.njit(cache=True, fastmath={"reassoc", "contract"})
def _component_sum(kx: np.ndarray, ky: np.ndarray, omega: np.ndarray, phase: np.ndarray, transfer_re: np.ndarray,
                   transfer_im: np.ndarray, x: float, y: float, t: float) -> np.ndarray:
    """``Re Σ_n e^{iθ_n} F_n`` with ``θ_n = k_n·(x, y) − ω_n t + ε_n`` (compiled, numba: called every RK4 stage).

    The phases are reduced modulo 2π and their cosines and sines (``sin θ = cos(θ − π/2)``) taken with
    :func:`vector_math.vector_cos`, in loops that vectorise; ``transfer_re``/``transfer_im`` are (6, N).
    """
    n = kx.size
    cosines = np.empty(n)
    sines = np.empty(n)
    for i in range(n):
        theta = component_phase(phase[i], omega[i], kx[i], ky[i], t, x, y)
        cosines[i] = vector_cos(theta)
        sines[i] = vector_cos(theta - _HALF_PI)
    out = np.zeros(6)
    for j in range(6):
        total = 0.0
        for i in range(n):
            total += cosines[i] * transfer_re[j, i] - sines[i] * transfer_im[j, i]
        out[j] = total
    return out


class DiffractionTransfer(Protocol):
    """The complex diffraction transfer ``H(ω, μ)`` per unit wave amplitude, body frame at G, shape (n, 6), of
    wave components with frequencies ``omega``, wavenumbers ``wavenumber`` and relative headings
    ``relative_heading`` at the ship's forward ``speed`` (as :func:`diffraction_transfer` with its strip theory)."""

    def __call__(self, omega: np.ndarray, wavenumber: np.ndarray, relative_heading: np.ndarray,
                 speed: float) -> np.ndarray: ...


def strip_theory_transfer(strip: StripTheory) -> DiffractionTransfer:
    """The relative-motion strip-theory transfer of ``strip`` (:func:`diffraction_transfer`)."""
    return functools.partial(diffraction_transfer, strip)


class DiffractionForce:
    """Force model: diffraction loads of every wave component at the ship's position, from a transfer function
    (:class:`DiffractionTransfer`: the relative-motion strip theory of :func:`strip_theory_transfer`, or another).

    The transfer functions depend on the relative heading and the speed; they are recomputed when the heading
    has turned by more than ``heading_tolerance`` since the last computation (manoeuvring) or the surge speed
    has changed by more than 1 %, and reused otherwise.
    """

    name = "diffraction"

    def __init__(self, transfer: DiffractionTransfer, waves, heading_tolerance: float = math.radians(0.5)) -> None:
        self.transfer = transfer
        self.waves = waves
        self.heading_tolerance = float(heading_tolerance)
        self._cached_heading: float | None = None
        self._cached_speed: float | None = None
        self._transfer = np.zeros((0, 6), dtype=complex)
        self._transfer_re = np.zeros((6, 0))
        self._transfer_im = np.zeros((6, 0))
        self._components = tuple(np.ascontiguousarray(v, dtype=np.float64)
                                 for v in (waves.kx, waves.ky, waves.omega, waves.phase))

    def _update(self, heading: float, speed: float) -> None:
        if (self._cached_heading is not None and abs(heading - self._cached_heading) < self.heading_tolerance
                and abs(speed - self._cached_speed) <= 0.01 * max(abs(self._cached_speed), 0.1)):
            return
        waves = self.waves
        mu = np.asarray(waves.direction) - heading
        self._transfer = self.transfer(waves.omega, waves.k, mu, speed) * \
            np.asarray(waves.amplitude)[:, None]
        self._transfer_re = np.ascontiguousarray(self._transfer.real.T)
        self._transfer_im = np.ascontiguousarray(self._transfer.imag.T)
        self._cached_heading, self._cached_speed = heading, speed

    def force(self, state: np.ndarray, t: float) -> np.ndarray:
        waves = self.waves
        if waves.n_components == 0:
            return np.zeros(6)
        self._update(float(state[5]), float(state[6]))
        return _component_sum(*self._components, self._transfer_re, self._transfer_im, float(state[0]),
                              float(state[1]), float(t))
