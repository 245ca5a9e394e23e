"""The mean wave loads in the time domain: what the unified model already carries, what is added, and how.

**The bookkeeping** (docs/wave_drift.md). With ``R`` the body-to-world rotation and the added mass ``A_add`` of the
mass matrix (A∞, and the manoeuvring model's added masses in sway and yaw), Newton's law for the rigid body reads
``m a_G = R (Σ_k F_k − A_add ν̇)`` in world axes, and over a period of a steady motion ``m a_G`` has no mean. The
mean wave load the ship feels, the one that slows it down (free surge), that a carriage must supply (surge held)
and that drifts it sideways and turns it, is therefore

    F̄ = mean[ R_h (Σ_k F_k − A_add ν̇) ],    R_h = R about the ship's mean heading,

gravity having no horizontal part. The time domain's own force models give part of it at second order in the wave
amplitude: the body-nonlinear Froude-Krylov force (the incident wave's part of the waterline term and of the
pressure met by the moving hull, and the rotation of the Froude-Krylov and restoring forces), the rotation of the
body-frame diffraction force and of ``A_add ν̇``, and the quadratic terms of the manoeuvring forces; the memory force,
linear in the velocities and computed in the heading frame, has a mean only through the rotation of its heave force
into the body axes by the pitch. What the 2D diffraction and radiation flows add at
second order (their waterline and velocity terms: the reflection of the waves) is not there.

This module measures that part and adds the rest, so that the time domain's mean equals the chosen frequency-domain
method (:mod:`..hydrodynamics.mean_wave_loads`) for the same first-order motion:

- :func:`time_domain_mean_loads`: the model's own force models driven along the linear motion of the frequency
  domain (:mod:`.frequency_response`, with the model's own linearised roll damping, and its manoeuvring forces and
  added masses in 5 and 6 DOF), in a regular wave of small steepness, averaged over an encounter period and divided
  by ζ_a²;
- :class:`DriftTable`: per wave frequency, relative heading and speed, the frequency-domain mean loads, the time
  domain's own ones, and their difference, the **correction** the drift force model applies;
- :class:`WaveDriftForce` (``name = "wave_drift"``): the correction in any sea, through Newman's (1974)
  approximation of the difference-frequency quadratic transfer function by its diagonal,
  ``T_jl ≈ ½ (T_jj + T_ll)`` (Faltinsen 1990, "Sea loads on ships and offshore structures", §5.4): with the
  components' phases θ_j at G,

      F_h(t) = Re[ (Σ_j T_j a_j e^(iθ_j)) (Σ_l a_l e^(−iθ_l)) ],

  whose mean is Σ_j T_j a_j² and whose slow part follows the wave groups; in a regular wave it is the constant
  ``T a²``. The load is rotated from the horizontal axes into the body frame.

The correction is evaluated at each component's encounter: its relative heading to the ship's current heading and
the ship's current surge speed (interpolated in the table), recomputed when the heading or the speed has changed.
Waves met at an encounter frequency outside the strip-theory grid (following seas near ω_e = 0, short head waves
at speed) get no correction.
"""

from __future__ import annotations

import copy
import hashlib
import math
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numba
import numpy as np

from ..common.disk_cache import cached_pickle
from ..common.kinematics import PITCH, ROLL, SURGE_VELOCITY, YAW, X, Y, rotation_matrix
from ..hydrodynamics.diffraction import DiffractionForce, transfer_is_current
from ..hydrodynamics.froude_krylov import FroudeKrylovRestoring
from ..hydrodynamics.mean_wave_loads import strip_theory_mean_loads
from ..hydrodynamics.radiation import MemoryForce
from ..hydrodynamics.strip_theory import StripTheory
from ..sea.waves import WaveField, component_phase, encounter_frequency, wavenumber
from ..vessel.hydrostatics import Equilibrium
from ..vessel.ship import Ship
from .frequency_response import FrequencyResponse, frequency_response
from .rigid_body import ForceModel

__all__ = ["DriftTable", "WaveDriftForce", "time_domain_mean_loads", "horizontal_load", "calm_water_load",
           "DriftModel", "drift_table", "wave_load_models", "MANOEUVRING_FORCE_NAMES", "WAVE_DRIFT_VERSION"]

WAVE_DRIFT_VERSION = "wave-drift-v7b"
"""Part of the drift table's cache key: bump it when the table's computation changes."""

_STEEPNESS = 0.01
"""k ζ_a of the regular wave in which the time domain's own mean is measured (the mean is divided by ζ_a²; its
fourth-order part is then 1e-4 of it)."""

_MIN_SAMPLES_PER_PERIOD = 32
"""The fewest samples per encounter period of the mean; more where the run's own step is shorter."""

_MAX_SAMPLES_PER_PERIOD = 64
"""The most: the mean of a harmonic product is exact with 3 samples per period, and the memory force's realised
radiation coefficients change by about 0.1 % between 64 samples and a run's finer step."""


MANOEUVRING_FORCE_NAMES = ("hull", "rudder", "propeller")
"""The force models whose loads are no wave loads: the calm-water manoeuvring forces. What mean they have along a
wave-frequency motion (a quasi-steady viscous drift) stays theirs: it is neither measured nor corrected here."""


def wave_load_models(force_models: Sequence[ForceModel]) -> list[ForceModel]:
    """The force models whose sum is the wave load (all but :data:`MANOEUVRING_FORCE_NAMES`)."""
    return [m for m in force_models if m.name not in MANOEUVRING_FORCE_NAMES]


def horizontal_load(state: np.ndarray, load: np.ndarray, heading: float = 0.0) -> np.ndarray:
    """A body-frame load about G in the horizontal axes of the heading ``heading``: ``R_h = Rz(ψ − heading) Ry(θ)
    Rx(φ)`` applied to the force and to the moment."""
    rotation = rotation_matrix(float(state[ROLL]), float(state[PITCH]), float(state[YAW]) - heading)
    out = np.empty(6)
    out[:3] = rotation @ load[:3]
    out[3:] = rotation @ load[3:]
    return out


@dataclass(frozen=True)
class DriftTable:
    """Mean wave loads per unit amplitude squared [N/m², N m/m²] on a grid, horizontal axes at G.

    Attributes:
        omega: (W,) wave frequencies [rad/s], increasing.
        headings: (H,) relative headings μ [rad], uniform on [0, 2π) (periodic).
        speeds: (S,) forward speeds [m/s], increasing.
        method: the frequency-domain method (:data:`..hydrodynamics.mean_wave_loads.DRIFT_METHODS`).
        frequency_domain: (W, H, S, 6) the method's mean loads (NaN where it gives none, or out of range).
        time_domain: (W, H, S, 6) the mean the time domain's own force models carry (:func:`time_domain_mean_loads`).
    """

    omega: np.ndarray
    headings: np.ndarray
    speeds: np.ndarray
    method: str
    frequency_domain: np.ndarray
    time_domain: np.ndarray

    @property
    def correction(self) -> np.ndarray:
        """(W, H, S, 6) what the drift force model adds: frequency domain less time domain, zero where either is
        missing (a component the method does not give, a cell outside the frequency range)."""
        out = self.frequency_domain - self.time_domain
        return np.where(np.isfinite(out), out, 0.0)

    def interpolate(self, omega, relative_heading, speed: float, values: str = "correction") -> np.ndarray:
        """(N, 6) ``values`` (``correction``, ``frequency_domain`` or ``time_domain``) at the waves ``(omega[n],
        relative_heading[n])`` and ``speed``: linear in each, periodic in heading, held at the ends of the frequency
        and speed ranges (zero outside the frequency range for the correction)."""
        table = self.correction if values == "correction" else getattr(self, values)
        w = np.atleast_1d(np.asarray(omega, float))
        mu = np.mod(np.broadcast_to(np.asarray(relative_heading, float), w.shape), 2.0 * math.pi)
        # Speed: linear, clamped.
        s = np.clip(float(speed), self.speeds[0], self.speeds[-1])
        js = int(np.clip(np.searchsorted(self.speeds, s) - 1, 0, max(self.speeds.size - 2, 0)))
        fs = 0.0 if self.speeds.size == 1 else (s - self.speeds[js]) / (self.speeds[js + 1] - self.speeds[js])
        by_speed = table[:, :, js] * (1.0 - fs) + (table[:, :, js + 1] * fs if self.speeds.size > 1 else 0.0)
        # Heading: periodic on the uniform grid.
        n_h = self.headings.size
        step = 2.0 * math.pi / n_h
        position = mu / step
        h0 = np.floor(position).astype(int) % n_h
        fh = (position - np.floor(position))[:, None]
        # Frequency: linear, held at the ends (a single frequency is used for every wave).
        if self.omega.size == 1:
            w0 = np.zeros(w.size, int)
            fw = np.zeros((w.size, 1))
            w1 = w0
        else:
            pos_w = np.interp(w, self.omega, np.arange(self.omega.size))
            w0 = np.minimum(pos_w.astype(int), self.omega.size - 2)
            fw = (pos_w - w0)[:, None]
            w1 = w0 + 1
        h1 = (h0 + 1) % n_h
        out = ((by_speed[w0, h0] * (1 - fh) + by_speed[w0, h1] * fh) * (1 - fw)
               + (by_speed[w1, h0] * (1 - fh) + by_speed[w1, h1] * fh) * fw)
        if values == "correction" and self.omega.size > 1:
            outside = (w < self.omega[0] * (1 - 1e-9)) | (w > self.omega[-1] * (1 + 1e-9))
            out[outside] = 0.0
        return out


@numba.njit(cache=True)
def _newman_load(kx: np.ndarray, ky: np.ndarray, omega: np.ndarray, phase: np.ndarray, amplitude: np.ndarray,
                 coefficients: np.ndarray, x: float, y: float, t: float) -> np.ndarray:
    """``Re[(Σ_j T_j a_j e^(iθ_j)) (Σ_l a_l e^(−iθ_l))]`` (compiled, numba): ``coefficients`` (6, N) the T_j."""
    n = kx.size
    a_re = 0.0
    a_im = 0.0
    b_re = np.zeros(6)
    b_im = np.zeros(6)
    for j in range(n):
        theta = component_phase(phase[j], omega[j], kx[j], ky[j], t, x, y)
        c = amplitude[j] * math.cos(theta)
        s = amplitude[j] * math.sin(theta)
        a_re += c
        a_im += s
        for i in range(6):
            b_re[i] += coefficients[i, j] * c
            b_im[i] += coefficients[i, j] * s
    out = np.empty(6)
    for i in range(6):
        out[i] = b_re[i] * a_re + b_im[i] * a_im
    return out


@numba.njit(cache=True)
def drift_body_load(kx: np.ndarray, ky: np.ndarray, omega: np.ndarray, phase: np.ndarray, amplitude: np.ndarray,
                    coefficients: np.ndarray, state: np.ndarray, t: float) -> np.ndarray:
    """:func:`_newman_load` in the horizontal axes of the heading, rotated into the body frame by
    ``(Ry(θ) Rx(φ))ᵀ`` (compiled, numba): :meth:`WaveDriftForce.force`."""
    load = _newman_load(kx, ky, omega, phase, amplitude, coefficients, state[X], state[Y], t)
    rotation = rotation_matrix(state[ROLL], state[PITCH], 0.0)  # body → horizontal
    out = np.empty(6)
    for i in range(3):
        out[i] = rotation[0, i] * load[0] + rotation[1, i] * load[1] + rotation[2, i] * load[2]
        out[3 + i] = rotation[0, i] * load[3] + rotation[1, i] * load[4] + rotation[2, i] * load[5]
    return out


class WaveDriftForce:
    """Force model: the correction of the mean wave loads (module docstring), body frame about G.

    Args:
        table: the drift table of the run's ship, model and method.
        waves: the incident wave field.
        heading_tolerance: the heading change [rad] after which the components' coefficients are interpolated anew.
        speed_tolerance: the same for the relative change of the surge speed.
    """

    name = "wave_drift"

    def __init__(self, table: DriftTable, waves, heading_tolerance: float = math.radians(1.0),
                 speed_tolerance: float = 0.01) -> None:
        self.table = table
        self.waves = waves
        self.heading_tolerance = float(heading_tolerance)
        self.speed_tolerance = float(speed_tolerance)
        self._components = tuple(np.ascontiguousarray(v, dtype=np.float64)
                                 for v in (waves.kx, waves.ky, waves.omega, waves.phase, waves.amplitude))
        self._coefficients = np.zeros((6, waves.n_components))
        self._heading: float | None = None
        self._speed: float | None = None

    def coefficients(self, heading: float, speed: float) -> np.ndarray:
        """(N, 6) the correction per unit amplitude squared of every component for a ship heading and speed."""
        mu = np.asarray(self.waves.direction, float) - heading
        return self.table.interpolate(self.waves.omega, mu, speed)

    def _update(self, heading: float, speed: float) -> None:
        if self._heading is not None and transfer_is_current(heading, speed, self._heading, self._speed,
                                                             self.heading_tolerance, self.speed_tolerance):
            return
        self._coefficients = np.ascontiguousarray(self.coefficients(heading, speed).T)
        self._heading, self._speed = heading, speed

    def horizontal(self, state: np.ndarray, t: float) -> np.ndarray:
        """The load in the horizontal axes of the current heading (before the rotation into the body frame)."""
        if self.waves.n_components == 0:
            return np.zeros(6)
        self._update(float(state[YAW]), float(state[SURGE_VELOCITY]))
        return _newman_load(*self._components, self._coefficients, float(state[X]), float(state[Y]), float(t))

    def force(self, state: np.ndarray, t: float) -> np.ndarray:
        if self.waves.n_components == 0:
            return np.zeros(6)
        self._update(float(state[YAW]), float(state[SURGE_VELOCITY]))
        return drift_body_load(*self._components, self._coefficients, state, float(t))


@dataclass
class DriftModel:
    """What the drift table needs of an assembled model (``dynamics.assembly``): the ship at its equilibrium, the
    held DOFs, the radiation source, the force models and the added mass of the mass matrix, and the linearised
    roll damping and manoeuvring forces that make the frequency domain's motion the time domain's."""

    ship: Ship
    equilibrium: Equilibrium
    speed: float
    dt: float
    free_dofs: tuple[int, ...]
    strip: StripTheory
    database: object | None
    force_models: Sequence[ForceModel]
    added_mass: np.ndarray
    extra_mass: np.ndarray
    extra_damping: np.ndarray
    method: str
    diffraction: object | None = None
    """The diffraction transfer of the run (its tables computed once), or ``None`` for the source's."""

    def response(self, omega: np.ndarray, relative_heading: float, speed: float) -> FrequencyResponse:
        """The frequency domain's first-order solution of this model at ``speed``."""
        return frequency_response(self.ship, omega, relative_heading, speed, self.equilibrium,
                                  free_dofs=self.free_dofs, roll_damping_ratio=None,
                                  strip=None if self.database is not None else self.strip, database=self.database,
                                  extra_damping=self.extra_damping, extra_mass=self.extra_mass,
                                  diffraction=self.diffraction)


@numba.njit(cache=True)
def _prescribed_states(z0: float, pitch0: float, speed: float, motion_re: np.ndarray, motion_im: np.ndarray,
                       omega_e: float, times: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The states ``[η, ν]`` (N, 12) of the linear motion ``Re(ξ e^(−iω_e t))`` about the straight course at
    ``speed`` (heading 0, G at x = U t, calm-water height ``z0`` and trim ``pitch0``) at ``times``, and the body
    accelerations ν̇ (N, 6) to first order (compiled, numba: the drift table drives the memory force through its
    whole history with them)."""
    n = times.size
    states = np.zeros((n, 12))
    accelerations = np.zeros((n, 6))
    eta = np.empty(6)
    eta_dot = np.empty(6)
    for i in range(n):
        c, s = math.cos(omega_e * times[i]), math.sin(omega_e * times[i])
        for j in range(6):
            # Re((a + ib)(cos − i sin)) = a cos + b sin; d/dt: ω_e (b cos − a sin); d²/dt²: −ω_e² (a cos + b sin).
            eta[j] = motion_re[j] * c + motion_im[j] * s
            eta_dot[j] = omega_e * (motion_im[j] * c - motion_re[j] * s)
            accelerations[i, j] = -omega_e * omega_e * eta[j]
        phi, theta, psi = eta[3], pitch0 + eta[4], eta[5]
        states[i, 0] = speed * times[i] + eta[0]
        states[i, 1] = eta[1]
        states[i, 2] = z0 + eta[2]
        states[i, 3], states[i, 4], states[i, 5] = phi, theta, psi
        rotation = rotation_matrix(phi, theta, psi)
        world = np.array([speed + eta_dot[0], eta_dot[1], eta_dot[2]])
        for k in range(3):
            states[i, 6 + k] = rotation[0, k] * world[0] + rotation[1, k] * world[1] + rotation[2, k] * world[2]
        # Euler rates to body rates: p = φ̇ − ψ̇ sin θ, q = θ̇ cos φ + ψ̇ cos θ sin φ, r = −θ̇ sin φ + ψ̇ cos θ cos φ.
        sp, cp, st, ct = math.sin(phi), math.cos(phi), math.sin(theta), math.cos(theta)
        states[i, 9] = eta_dot[3] - eta_dot[5] * st
        states[i, 10] = eta_dot[4] * cp + eta_dot[5] * ct * sp
        states[i, 11] = -eta_dot[4] * sp + eta_dot[5] * ct * cp
        # First order: the body accelerations are those of η less the forward speed's turning of the velocity.
        accelerations[i, 1] -= speed * eta_dot[5]  # v = ẏ − U ψ
        accelerations[i, 2] += speed * eta_dot[4]  # w = ż + U θ
    return states, accelerations


def _prescribed_state(equilibrium: Equilibrium, speed: float, motion: np.ndarray, omega_e: float,
                      times: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """:func:`_prescribed_states` of a complex motion ``motion`` (6,) at the ``times`` (N,)."""
    motion = np.asarray(motion, complex)
    return _prescribed_states(float(equilibrium.z), float(equilibrium.pitch), float(speed),
                              np.ascontiguousarray(motion.real), np.ascontiguousarray(motion.imag), float(omega_e),
                              np.ascontiguousarray(np.atleast_1d(np.asarray(times, float))))


def time_domain_mean_loads(model: DriftModel, omega: float, relative_heading: float, speed: float,
                           response: FrequencyResponse, index: int = 0) -> np.ndarray:
    """(6,) the mean the time domain's own force models carry per unit amplitude squared, in the horizontal axes,
    along the linear motion ``response.motion[index]`` in the regular wave (ω, μ) at ``speed`` (module docstring).

    The model's Froude-Krylov and diffraction force models are rebuilt for a regular wave of steepness
    :data:`_STEEPNESS`, its memory force for a step that divides the encounter period and is no longer than the
    run's (driven through its truncation time first, so that its history is the periodic one); the other force
    models are copies, evaluated as they are (a rudder at its current command).
    """
    k = float(wavenumber(omega, math.inf, model.ship.gravity))
    omega_e = float(encounter_frequency(omega, k, speed, relative_heading))
    amplitude = _STEEPNESS / k
    motion = amplitude * response.motion[index]
    waves = WaveField.regular(amplitude, omega, relative_heading, g=model.ship.gravity)
    period = 2.0 * math.pi / abs(omega_e)
    samples = min(max(_MIN_SAMPLES_PER_PERIOD, int(math.ceil(period / model.dt))), _MAX_SAMPLES_PER_PERIOD)
    dt = period / samples
    models: list = []
    memory: MemoryForce | None = None
    for force_model in model.force_models:
        if isinstance(force_model, FroudeKrylovRestoring):
            models.append(FroudeKrylovRestoring(force_model.integrator, waves, force_model.rho))
        elif isinstance(force_model, DiffractionForce):
            models.append(DiffractionForce(force_model.transfer, waves, force_model.heading_tolerance))
        elif isinstance(force_model, MemoryForce):
            memory = _memory_copy(force_model, dt)
            models.append(memory)
        elif isinstance(force_model, WaveDriftForce):
            continue
        else:
            models.append(copy.deepcopy(force_model))
    history = 0 if memory is None else int(math.ceil(memory.length * memory.dt / period)) + 1
    steps = (history + 1) * samples
    times = dt * np.arange(steps + 1)
    states, accelerations = _prescribed_state(model.equilibrium, speed, motion, omega_e, times)
    total = np.zeros(6)
    for i in range(steps + 1):
        if memory is not None:
            if i == 0:
                memory.reset(states[i], times[i])
            else:
                memory.advance(states[i], times[i])
        if i < steps + 1 - samples:
            continue
        loads = sum(m.force(states[i], times[i]) for m in models) - model.added_mass @ accelerations[i]
        total += horizontal_load(states[i], loads)
    calm_states, _ = _prescribed_state(model.equilibrium, speed, np.zeros(6, complex), omega_e, [0.0])
    calm = horizontal_load(calm_states[0], calm_water_load(model.force_models, calm_states[0], model.ship.gravity))
    return (total / samples - calm) / amplitude**2


def calm_water_load(force_models: Sequence[ForceModel], state: np.ndarray, gravity: float) -> np.ndarray:
    """(6,) the body-frame load of ``force_models`` on a steady straight course in calm water at ``state`` (the
    zeroth order that a mean wave load leaves out: buoyancy and weight, a rudder's drag, resistance less thrust).
    The wave-driven and the history models have none there; the others are evaluated on copies."""
    calm = WaveField.calm(g=gravity)
    total = np.zeros(6)
    for force_model in force_models:
        if isinstance(force_model, FroudeKrylovRestoring):
            total += FroudeKrylovRestoring(force_model.integrator, calm, force_model.rho).force(state, 0.0)
        elif isinstance(force_model, (DiffractionForce, MemoryForce, WaveDriftForce)):
            continue
        else:
            total += copy.deepcopy(force_model).force(state, 0.0)
    return total


def _memory_copy(memory: MemoryForce, dt: float) -> MemoryForce:
    """The memory force of the same kernels, memory model and speed moments for another step."""
    return MemoryForce(memory.retardation, dt, forward_speed=memory.forward_speed,
                       equilibrium_pitch=memory.equilibrium_pitch, corner=memory.corner or None,
                       memory=memory.memory, fit_error=memory.fit_error)


def _table_key(model: DriftModel, omega: np.ndarray, headings: np.ndarray, speeds: np.ndarray) -> str:
    digest = hashlib.sha256()
    for array in (omega, headings, speeds, model.added_mass, model.extra_mass, model.extra_damping,
                  model.strip.tables.values["b33"], model.strip.tables.values["a22"],
                  np.asarray(model.ship.hull.half_breadths, float), np.asarray(model.ship.hull.heights, float),
                  np.asarray(model.ship.mass.mass_matrix(), float)):
        digest.update(np.ascontiguousarray(array, float).tobytes())
    names = tuple(type(m).__name__ for m in model.force_models)
    digest.update(repr((WAVE_DRIFT_VERSION, model.method, model.free_dofs, float(model.speed),
                        float(model.equilibrium.z), float(model.equilibrium.pitch), model.ship.diffraction_method,
                        model.ship.section_mapping, names, model.database is not None)).encode())
    return digest.hexdigest()[:32]


def drift_table(model: DriftModel, omega: Sequence[float], speeds: Sequence[float], n_headings: int = 24,
                cache_dir: str | Path | None = None) -> DriftTable:
    """The :class:`DriftTable` of a model on the frequencies ``omega``, ``n_headings`` (even) uniform relative
    headings and the ``speeds``; the hull's port-starboard symmetry gives the headings beyond π
    (``X(−μ) = X(μ)``, ``Y(−μ) = −Y(μ)``, ``N(−μ) = −N(μ)``). Cells whose encounter frequency falls outside the
    strip-theory grid are NaN. Cached in ``cache_dir`` (``None``: no cache)."""
    if n_headings < 2 or n_headings % 2:
        raise ValueError(f"n_headings must be even and at least 2, found {n_headings}")
    w = np.sort(np.atleast_1d(np.asarray(omega, float)))
    u = np.sort(np.atleast_1d(np.asarray(speeds, float)))
    headings = np.arange(n_headings) * (2.0 * math.pi / n_headings)
    path = None if cache_dir is None else Path(cache_dir) / f"drift-{_table_key(model, w, headings, u)}.pkl"
    return cached_pickle(path, lambda: _compute_table(model, w, headings, u))


def _compute_table(model: DriftModel, omega: np.ndarray, headings: np.ndarray, speeds: np.ndarray) -> DriftTable:
    shape = (omega.size, headings.size, speeds.size, 6)
    frequency_domain = np.full(shape, np.nan)
    time_domain = np.full(shape, np.nan)
    half = headings.size // 2
    grid = model.strip.omega
    k = wavenumber(omega, math.inf, model.ship.gravity)
    for js, u in enumerate(speeds):
        # One call of the frequency-domain method for every (ω, μ) of the speed: the 2D flows are solved together.
        cells, responses, motion, load = [], [], [], []
        for ih in range(half + 1):
            mu = float(headings[ih])
            omega_e = np.abs(encounter_frequency(omega, k, u, mu))
            inside = np.flatnonzero((omega_e >= grid[0]) & (omega_e <= grid[-1]))
            if inside.size == 0:
                continue
            response = model.response(omega[inside], mu, float(u))
            responses.append((ih, inside, response))
            cells += [(iw, ih) for iw in inside]
            motion.append(response.motion)
            load.append(response.load)
        if not cells:
            continue
        iw_all = np.array([c[0] for c in cells])
        ih_all = np.array([c[1] for c in cells])
        loads = strip_theory_mean_loads(model.strip, omega[iw_all], k[iw_all], headings[ih_all], float(u),
                                        np.concatenate(motion), np.concatenate(load), model.method).loads
        frequency_domain[iw_all, ih_all, js] = loads
        for ih, inside, response in responses:
            for n, iw in enumerate(inside):
                time_domain[iw, ih, js] = time_domain_mean_loads(model, float(omega[iw]), float(headings[ih]),
                                                                 float(u), response, n)
    mirror = np.array([1.0, -1.0, 1.0, -1.0, 1.0, -1.0])
    for ih in range(half + 1, headings.size):
        source = headings.size - ih
        frequency_domain[:, ih] = frequency_domain[:, source] * mirror
        time_domain[:, ih] = time_domain[:, source] * mirror
    return DriftTable(omega, headings, speeds, model.method, frequency_domain, time_domain)
