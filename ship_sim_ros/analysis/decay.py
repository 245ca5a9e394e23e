"""Free-decay tests: simulation in calm water and Froude's energy method for linear and quadratic damping.

For ``I ẍ + B1 ẋ + B2 ẋ|ẋ| + R(x) = 0``, the restoring energy lost over a half cycle from extremum ``x_n`` to
``x_{n+1}`` equals the work of the damping (Froude's method; Himeno 1981, §2; Journée & Massie 2001, §6.4):

    E(x_n) − E(x_{n+1}) = B1 ∫ẋ² dt + B2 ∫|ẋ|³ dt,      E(x) = ∫₀ˣ R(s) ds,

a linear least-squares problem for B1 and B2 over the half cycles. Harmonically the right-hand side is
``(π/2) B1 ω x_m² + (4/3) B2 ω² x_m³`` at the mean amplitude ``x_m``, and with ``E = C x²/2`` the method is the
classical decrement curve ``Δx = a x_m + b x_m²``; integrating the record's own velocity instead removes the
bias of that approximation in strongly damped decays. The restoring energy can come from the pressure
integration itself (:func:`single_dof_restoring_energy`) or from the GZ curve (:func:`roll_restoring_energy`),
which removes the bias of a linear restoring at large angles. The equivalent damping ratio is
``ζ_eq(x_m) = B_eq(x_m) ω / (2C)`` with ``B_eq = B1 + (8/3π) ω x_m B2``.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import asdict, dataclass

import numpy as np

from ..io.cache import default_cache_directory
from ..physics.common.kinematics import initial_state
from ..physics.dynamics.assembly import ModelOptions, build_wave_induced_model
from ..physics.dynamics.rigid_body import Gravity, Simulation, dof_indices
from ..physics.hydrodynamics.froude_krylov import FroudeKrylovRestoring
from ..physics.sea.waves import WaveField
from ..physics.vessel.hydrostatics import HydrostaticModel, gz_curve
from ..physics.vessel.ship import Ship
from .linear import hydrostatic_stiffness

__all__ = ["DecayResult", "decay_analysis", "simulate_decay", "roll_restoring_energy",
           "single_dof_restoring_energy", "DECAY_DOFS"]

DECAY_DOFS = {"heave": 2, "roll": 3, "pitch": 4}


@dataclass(frozen=True)
class DecayResult:
    natural_period_s: float
    linear_damping: float
    quadratic_damping: float
    damping_ratio_linear: float
    damping_ratio_at_first_amplitude: float
    first_amplitude: float
    stiffness: float
    half_cycles: int

    def as_dict(self) -> dict[str, float]:
        return {k: float(v) for k, v in asdict(self).items()}


def simulate_decay(ship: Ship, dof: str, initial: float, speed: float, duration: float, dt: float = 0.05,
                   model_options=None, single_dof: bool = False) -> tuple[np.ndarray, np.ndarray, float]:
    """Calm-water decay of ``dof`` from ``initial`` (m or rad) with the 3-DOF wave-induced model.

    ``single_dof`` blocks the other two of heave, roll and pitch (a one-degree-of-freedom decay, as on a
    roll-decay rig). Returns times, the displacement from equilibrium, and the restoring stiffness of that DOF.
    """
    if dof not in DECAY_DOFS:
        raise ValueError(f"dof must be one of {', '.join(DECAY_DOFS)}, found '{dof}'")
    blocked = ["surge", "sway", "yaw"] + ([d for d in DECAY_DOFS if d != dof] if single_dof else [])
    model = build_wave_induced_model(ship, WaveField.calm(), speed, dt, dof_indices(blocked),
                                     model_options or ModelOptions(), cache_dir=default_cache_directory())
    eq = model.equilibrium
    index = DECAY_DOFS[dof]
    reference = {"heave": eq.z, "roll": eq.roll, "pitch": eq.pitch}[dof]
    state = initial_state(eq, speed=speed, **{dof: initial})
    result = Simulation(model.dynamics, state, dt=dt).run(duration)
    stiffness = hydrostatic_stiffness(ship, eq)[index, index]
    return result.times, result.states[:, index] - reference, float(stiffness)


def _extrema(times: np.ndarray, x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Times and values of the successive extrema (parabolic refinement of the sampled peaks)."""
    idx = np.flatnonzero((np.abs(x[1:-1]) >= np.abs(x[:-2])) & (np.abs(x[1:-1]) > np.abs(x[2:]))
                         & (np.sign(x[1:-1]) != 0)) + 1
    peaks_t, peaks_x = [], []
    for i in idx:
        y0, y1, y2 = x[i - 1], x[i], x[i + 1]
        denom = y0 - 2 * y1 + y2
        shift = 0.5 * (y0 - y2) / denom if denom != 0 else 0.0
        peaks_t.append(times[i] + shift * (times[1] - times[0]))
        peaks_x.append(y1 - 0.25 * (y0 - y2) * shift)
    return np.array(peaks_t), np.array(peaks_x)


def single_dof_restoring_energy(ship: Ship, dof: str, max_value: float, n: int = 40
                                ) -> Callable[[np.ndarray], np.ndarray]:
    """``E(x) = −∫₀ˣ F_dof dx`` of pressure plus gravity with the other DOFs held at equilibrium (symmetric in x)."""
    eq = HydrostaticModel(ship).equilibrium()
    models = [FroudeKrylovRestoring(ship.body_mesh(), WaveField.calm(), ship.rho), Gravity(ship.mass.mass,
                                                                                        ship.gravity)]
    index = DECAY_DOFS[dof]
    values = np.linspace(0.0, max_value, n)
    force = np.empty(n)
    for i, value in enumerate(values):
        state = initial_state(eq, **{dof: value})
        force[i] = sum(model.force(state, 0.0) for model in models)[index]
    energy = np.concatenate([[0.0], np.cumsum(-0.5 * (force[1:] + force[:-1]) * np.diff(values))])
    return lambda x: np.interp(np.abs(x), values, energy)


def roll_restoring_energy(ship: Ship, max_angle: float, n: int = 24) -> Callable[[np.ndarray], np.ndarray]:
    """``E(φ) = m g ∫₀^φ GZ dφ`` from the GZ curve with free trim and sinkage, up to ``max_angle`` [rad]."""
    heels = np.linspace(0.0, max_angle, n)
    moment = ship.mass.mass * ship.gravity * gz_curve(ship, heels)
    energy = np.concatenate([[0.0], np.cumsum(0.5 * (moment[1:] + moment[:-1]) * np.diff(heels))])
    return lambda angle: np.interp(np.abs(angle), heels, energy)


def decay_analysis(times: np.ndarray, x: np.ndarray, stiffness: float, angular: bool = True,
                   energy: Callable[[np.ndarray], np.ndarray] | None = None,
                   min_amplitude_fraction: float = 0.02) -> DecayResult:
    """Natural period and damping of a decay record by Froude's energy method (see the module docstring).

    The work of each damping term over a half cycle is integrated from the record itself,
    ``W = B1 ∫ẋ² dt + B2 ∫|ẋ|³ dt``, rather than from a harmonic approximation at the mean amplitude, so that
    strongly damped decays are analysed without bias; the velocity is the record's central difference.
    ``energy`` is the restoring energy E(x); default the linear ``C x²/2`` with ``C = stiffness``.
    """
    peak_t, peak_x = _extrema(times, x)
    keep = np.abs(peak_x) > min_amplitude_fraction * np.abs(x).max()
    peak_t, peak_x = peak_t[keep], peak_x[keep]
    if peak_x.size < 4:
        raise ValueError("the decay record holds fewer than four half cycles: run longer, or damping is too high")
    period = 2.0 * float(np.mean(np.diff(peak_t)))
    omega = 2.0 * math.pi / period
    amplitude = np.abs(peak_x)
    restoring_energy = energy or (lambda value: 0.5 * stiffness * np.asarray(value) ** 2)
    lost = restoring_energy(amplitude[:-1]) - restoring_energy(amplitude[1:])
    velocity = np.gradient(x, times)
    work = np.empty((peak_t.size - 1, 2))
    for n in range(peak_t.size - 1):
        inside = (times > peak_t[n]) & (times < peak_t[n + 1])
        t = np.concatenate([[peak_t[n]], times[inside], [peak_t[n + 1]]])
        v = np.concatenate([[0.0], velocity[inside], [0.0]])
        work[n] = np.trapezoid(v**2, t), np.trapezoid(np.abs(v) ** 3, t)
    b1, b2 = np.linalg.lstsq(work, lost, rcond=None)[0]
    equivalent_first = b1 + 8.0 / (3.0 * math.pi) * omega * amplitude[0] * b2
    return DecayResult(period, float(b1), float(b2), float(b1 * omega / (2 * stiffness)),
                       float(equivalent_first * omega / (2 * stiffness)), float(amplitude[0]), stiffness,
                       int(peak_x.size))
