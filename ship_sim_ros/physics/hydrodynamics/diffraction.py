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
import hashlib
import math
from typing import Protocol

import numba
import numpy as np

from ..common.disk_cache import cached_pickle
from ..common.kinematics import SURGE_VELOCITY, YAW, X, Y
from ..common.vector_math import vector_cos
from ..sea.waves import component_phase
from .sections import SectionPotentials, mapped_section_potentials
from .strip_theory import StripTheory

__all__ = ["diffraction_transfer", "strip_theory_transfer", "haskind_transfer", "ship_diffraction_transfer",
           "HaskindTransfer",
           "DiffractionTransfer", "DiffractionForce"]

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
    f2, f3, f4 = _relative_motion_sectional_loads(strip, omega, wavenumber, relative_heading, speed)
    return _integrated_along_the_hull(strip.geometry.x, f2, f3, f4)


def _section_kinematics(strip: StripTheory, omega: np.ndarray, wavenumber: np.ndarray,
                        relative_heading: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The incident wave's vertical and transverse particle velocities ``w, v`` (components, sections) per unit
    amplitude at each section's centroid on the centreplane (:func:`diffraction_transfer`)."""
    geo = strip.geometry
    phase = np.exp(1j * wavenumber[:, None] * geo.x[None, :] * np.cos(relative_heading)[:, None]) \
        * np.exp(-wavenumber[:, None] * geo.centroid_depth)
    return -1j * omega[:, None] * phase, omega[:, None] * np.sin(relative_heading)[:, None] * phase


def _relative_motion_sectional_loads(strip: StripTheory, omega: np.ndarray, wavenumber: np.ndarray,
                                     relative_heading: np.ndarray,
                                     speed: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The relative-motion loads per unit length ``f_2, f_3, f_4`` (components, sections) of
    :func:`diffraction_transfer`."""
    omega = np.atleast_1d(np.asarray(omega, float))
    k = np.atleast_1d(np.asarray(wavenumber, float))
    mu = np.atleast_1d(np.asarray(relative_heading, float))
    x = strip.geometry.x
    omega_e = omega - k * speed * np.cos(mu)
    c = _section_coefficients(strip, omega_e)
    w, v = _section_kinematics(strip, omega, k, mu)
    # The rate following the section is −iω_e times the amplitude. For ω_e < 0 the real signal is one of
    # frequency |ω_e|, and the real relation f = a ẇ + b w holds with the coefficients at |ω_e|.
    rate = -1j * omega_e[:, None]
    gradients = {kind: np.gradient(c[kind], x, axis=1) for kind in ("a22", "a33", "a24")}
    f3 = (c["a33"] * rate + c["b33"] - speed * gradients["a33"]) * w
    f2 = (c["a22"] * rate + c["b22"] - speed * gradients["a22"]) * v
    f4 = (c["a24"] * rate + c["b24"] - speed * gradients["a24"]) * v
    return f2, f3, f4


def _integrated_along_the_hull(x: np.ndarray, f2: np.ndarray, f3: np.ndarray, f4: np.ndarray) -> np.ndarray:
    """(N, 6) loads of the sectional ones: ``F_2,3,4 = ∫ f dx``, ``M_5 = −∫ x f_3 dx``, ``M_6 = ∫ x f_2 dx``."""
    out = np.zeros((f2.shape[0], 6), dtype=complex)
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


@numba.njit(cache=True)
def transfer_is_current(heading: float, speed: float, cached_heading: float, cached_speed: float,
                        heading_tolerance: float, speed_tolerance: float) -> bool:
    """Whether transfer functions computed at ``cached_heading``, ``cached_speed`` (NaN: none yet) still serve a
    ship at ``heading``, ``speed``: turned by less than ``heading_tolerance`` and a relative speed change of at most
    ``speed_tolerance`` (of at least 0.1 m/s). The rule of :class:`DiffractionForce` and of the wave drift force."""
    return (abs(heading - cached_heading) < heading_tolerance
            and abs(speed - cached_speed) <= speed_tolerance * max(abs(cached_speed), 0.1))


class DiffractionTransfer(Protocol):
    """The complex diffraction transfer ``H(ω, μ)`` per unit wave amplitude, body frame at G, shape (n, 6), of
    wave components with frequencies ``omega``, wavenumbers ``wavenumber`` and relative headings
    ``relative_heading`` at the ship's forward ``speed`` (as :func:`diffraction_transfer` with its strip theory)."""

    def __call__(self, omega: np.ndarray, wavenumber: np.ndarray, relative_heading: np.ndarray,
                 speed: float) -> np.ndarray: ...


def strip_theory_transfer(strip: StripTheory) -> DiffractionTransfer:
    """The relative-motion strip-theory transfer of ``strip`` (:func:`diffraction_transfer`)."""
    return functools.partial(diffraction_transfer, strip)


def _strip_section_potentials(strip: StripTheory, n_theta: int) -> SectionPotentials:
    """Radiation potentials of the strip theory's sections on its frequency grid, by the same section mapping
    (Lewis forms, or close-fit sections of ``ship.section_mapping = "close_fit"``) as its coefficient tables."""
    live, mapping = strip.section_mapping()
    path = None
    if strip.cache_dir is not None:
        digest = hashlib.sha256()
        for array in (mapping.scale, mapping.coefficients, mapping.degenerate, strip.omega):
            digest.update(np.ascontiguousarray(array, float).tobytes())
        digest.update(repr((n_theta, strip.ship.gravity, "section-potentials-v1")).encode())
        path = strip.cache_dir / f"potentials-{digest.hexdigest()[:32]}.pkl"
    live_potentials = cached_pickle(path, lambda: mapped_section_potentials(mapping, strip.omega, n_theta=n_theta,
                                                                            gravity=strip.ship.gravity))
    fields = {}
    for name in ("y", "z", "dy", "dz", "sway", "heave", "roll"):
        value = getattr(live_potentials, name)
        full = np.zeros((strip.geometry.x.size, *value.shape[1:]), dtype=value.dtype)
        full[live] = value
        fields[name] = full
    return SectionPotentials(live_potentials.omega, live_potentials.theta, live_potentials.weights, **fields)


class HaskindTransfer:
    """The Salvesen-Tuck-Faltinsen strip-theory diffraction through the Haskind relation (a
    :class:`DiffractionTransfer`).

    Salvesen, Tuck & Faltinsen (1970, "Ship motions and sea loads", Trans. SNAME 78, eqs. 36-37; also Faltinsen
    1990, "Sea loads on ships and offshore structures", §5.3, and Journée & Adegeest 2003, SEAWAY theory manual,
    "STF method"): per unit length, the diffraction load of a section equals the incident wave's normal velocity
    integrated against the section's 2D radiation potential ``φ_j`` (Haskind 1957; the Green identity with the
    body condition ``∂(φ_0 + φ_D)/∂n = 0``),

        h_j(x) = iω_e ρ ∮_C φ_j ∂φ_0/∂n dl
               = ρ ω_e ω e^(i k x cos μ) ∮_C φ_j (n_z + i sin μ n_y) e^(k z) e^(i k y sin μ) dl,

    with the incident potential ``φ_0 = −(i g/ω) e^(kz) e^(ik(x cos μ + y sin μ))`` of the elevation
    ``ζ = Re[e^(i(k x cos μ + k y sin μ − ω_e t))]`` (deep water, ``gk = ω²``; the x-component of the normal
    neglected, as in slender-body theory), ``n`` out of the hull into the water, ``φ_j`` per unit velocity at the
    encounter frequency (:func:`~.sections.mapped_section_potentials`), ``j = 2, 3, 4`` (sway, heave, roll about
    G: ``φ_4 = φ_4^O + z_G φ_2``). Along the hull (STF eq. 37, their U/(iω) terms with our time factor
    ``e^(−iω_e t)``, which makes them ``+iU/ω_e``):

        F_2 = ∫ h_2 dx,   F_3 = ∫ h_3 dx,   F_4 = ∫ h_4 dx,
        F_5 = −∫ (x + iU/ω_e) h_3 dx,   F_6 = ∫ (x + iU/ω_e) h_2 dx.

    The speed terms come from Tuck's theorem on the ``−U ∂/∂x`` part of the pressure (the m_j terms of the
    uniform flow, ``m_5 = U n_3``, ``m_6 = −U n_2``); they are the diffraction counterparts of STF's ``U A33``
    and ``U B33/ω²`` in ``B53``, ``A53``. In long waves ``∮ φ_3 n_z dl → −(a33 + i b33/ω_e)/ρ`` and the heave
    load becomes the relative-motion form ``(−iω_e a33 + b33) w`` of :func:`diffraction_transfer`. For
    ``ω_e < 0`` the potential of the time factor ``e^(+i|ω_e| t)`` is the conjugate of that at ``|ω_e|``.

    A fully submerged section (a bulb forward of the FP: :mod:`.submerged_sections`) has no mapped potential; its
    load is the relative-motion one of its circle's coefficients with the kinematics at its centroid, which is
    the same integral's limit for a body small beside the wave length (the KCS bulb: k r < 0.3 down to λ = 0.5 L).

    The potentials are tabulated on the strip theory's frequency grid when first needed (linear interpolation
    between grid points, clipped at its ends as the coefficients are).

    Args:
        strip: the ship's strip theory (its sections, mapping, frequency grid and roll reference).
        n_theta: Gauss-Legendre points on each half contour.
    """

    def __init__(self, strip: StripTheory, n_theta: int = 48) -> None:
        self.strip = strip
        self.n_theta = int(n_theta)
        self._potentials: SectionPotentials | None = None

    @property
    def potentials(self) -> SectionPotentials:
        """The sections' radiation potentials on the frequency grid (sway, heave, and roll about G)."""
        if self._potentials is None:
            table = _strip_section_potentials(self.strip, self.n_theta)
            z_g = self.strip.tables.waterline_height_of_g
            roll_about_g = table.roll + z_g * table.sway  # n_4 = y n_z − (z − z_G) n_y
            self._potentials = SectionPotentials(table.omega, table.theta, table.weights, table.y, table.z, table.dy,
                                                 table.dz, table.sway, table.heave, roll_about_g)
        return self._potentials

    def _interpolated(self, name: str, omega_e: np.ndarray) -> np.ndarray:
        """Potentials (components, sections, points) at ``|ω_e|``, conjugated where ω_e < 0."""
        table = self.potentials
        grid = table.omega
        w = np.clip(np.abs(omega_e), grid[0], grid[-1])
        position = np.interp(w, grid, np.arange(grid.size))
        low = np.minimum(position.astype(int), grid.size - 2)
        frac = (position - low)[:, None, None]
        values = getattr(table, name)
        out = values[:, low].transpose(1, 0, 2) * (1.0 - frac) + values[:, low + 1].transpose(1, 0, 2) * frac
        return np.where((omega_e < 0.0)[:, None, None], np.conj(out), out)

    def __call__(self, omega: np.ndarray, wavenumber: np.ndarray, relative_heading: np.ndarray,
                 speed: float) -> np.ndarray:
        """Complex diffraction load per unit wave amplitude, (N, 6), body frame about G (class docstring)."""
        omega = np.atleast_1d(np.asarray(omega, float))
        k = np.atleast_1d(np.asarray(wavenumber, float))
        mu = np.atleast_1d(np.asarray(relative_heading, float))
        u = float(speed)
        table = self.potentials
        x = self.strip.geometry.x
        omega_e = omega - k * u * np.cos(mu)
        sin_mu = np.sin(mu)[:, None, None]
        kk = k[:, None, None]
        # Port half (y, z) with n dl = (dz, −dy) dθ; the starboard half is its mirror (−y, z), n_y → −n_y.
        ny_dl = (table.dz * table.weights)[None]
        nz_dl = (-table.dy * table.weights)[None]
        depth = np.exp(kk * table.z[None])
        across = np.exp(1j * kk * table.y[None] * sin_mu)
        port = depth * (nz_dl + 1j * sin_mu * ny_dl) * across
        starboard = depth * (nz_dl - 1j * sin_mu * ny_dl) * np.conj(across)
        prefactor = self.strip.ship.rho * omega[:, None] * np.exp(1j * k[:, None] * x[None, :] * np.cos(mu)[:, None])
        sectional = {}
        for name, mirror in (("sway", -1.0), ("heave", 1.0), ("roll", -1.0)):
            phi = self._interpolated(name, omega_e)
            sectional[name] = prefactor * np.sum(phi * (port + mirror * starboard), axis=-1)  # h_j / ω_e
        self._add_submerged_sections(sectional, omega, k, mu, omega_e)
        h2, h3, h4 = (omega_e[:, None] * sectional[name] for name in ("sway", "heave", "roll"))
        out = np.zeros((omega.size, 6), dtype=complex)
        out[:, 1] = np.trapezoid(h2, x, axis=1)
        out[:, 2] = np.trapezoid(h3, x, axis=1)
        out[:, 3] = np.trapezoid(h4, x, axis=1)
        # (x + iU/ω_e) h_j = (x ω_e + iU) h_j/ω_e: finite as ω_e → 0.
        lever = x[None, :] * omega_e[:, None] + 1j * u
        out[:, 4] = -np.trapezoid(lever * sectional["heave"], x, axis=1)
        out[:, 5] = np.trapezoid(lever * sectional["sway"], x, axis=1)
        return out

    def _add_submerged_sections(self, sectional: dict[str, np.ndarray], omega: np.ndarray, k: np.ndarray,
                                mu: np.ndarray, omega_e: np.ndarray) -> None:
        """Add ``h_j/ω_e`` of the fully submerged sections, which have no mapped potential: the zero-speed
        relative-motion load of their circles, ``h_j/ω_e = (−i a_j + b_j/ω_e) u_j`` with ``u_j`` the particle
        velocity (w or v) at the centroid. Their speed terms then come from the same lever as the other
        sections'."""
        submerged = self.strip.tables.submerged_area
        if not np.any(submerged > 0.0):
            return
        c = _section_coefficients(self.strip, omega_e)
        w, v = _section_kinematics(self.strip, omega, k, mu)
        inverse = np.divide(1.0, omega_e, out=np.zeros_like(omega_e), where=omega_e != 0.0)[:, None]
        where = submerged > 0.0
        for name, a, b, velocity in (("heave", "a33", "b33", w), ("sway", "a22", "b22", v),
                                     ("roll", "a24", "b24", v)):
            sectional[name] += np.where(where, (-1j * c[a] + c[b] * inverse) * velocity, 0.0)


def haskind_transfer(strip: StripTheory) -> DiffractionTransfer:
    """The Salvesen-Tuck-Faltinsen (Haskind) strip-theory transfer of ``strip`` (:class:`HaskindTransfer`)."""
    return HaskindTransfer(strip)


def ship_diffraction_transfer(strip: StripTheory) -> DiffractionTransfer:
    """The strip-theory diffraction the ship file chose (``diffraction: relative_motion | haskind``), the one
    transfer the time domain, the linear method and the strip-theory database all use."""
    if strip.ship.diffraction_method == "haskind":
        return haskind_transfer(strip)
    return strip_theory_transfer(strip)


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

    speed_tolerance = 0.01
    """The relative surge-speed change after which the transfer functions are recomputed."""

    def _update(self, heading: float, speed: float) -> None:
        if self._cached_heading is not None and transfer_is_current(
                heading, speed, self._cached_heading, self._cached_speed, self.heading_tolerance,
                self.speed_tolerance):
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
        self._update(float(state[YAW]), float(state[SURGE_VELOCITY]))
        return _component_sum(*self._components, self._transfer_re, self._transfer_im, float(state[X]),
                              float(state[Y]), float(t))
