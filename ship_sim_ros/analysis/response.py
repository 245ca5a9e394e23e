"""Response amplitudes from time-domain runs in regular waves (the thesis's Table 5 layout).

A run lasts until the motions are periodic: it proceeds in blocks of whole encounter periods and stops when the
heave, roll and pitch amplitudes of the last block differ from those of the block before by less than a
tolerance (or at a maximum duration). The statistics are taken over that last block, as in Koskinen (2012,
Appendix A): mean, min, max and amplitude ``(max − min)/2``, and the non-dimensional values of eq. 15:
``heave/ζa`` and ``roll, pitch / (kζa)`` with ``k = ω²/g`` the wave number (not the encounter one).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..io.cache import default_cache_directory
from ..physics.common.kinematics import initial_state
from ..physics.control.autopilot import AutopilotController, HeadingAutopilot
from ..physics.dynamics.assembly import MODELS, ModelOptions, build_wave_induced_model
from ..physics.dynamics.rigid_body import ForceModel, Simulation, SimulationResult
from ..physics.sea.waves import WaveField, encounter_frequency, wavenumber
from ..physics.vessel.hydrostatics import Equilibrium
from ..physics.vessel.ship import Ship

__all__ = ["MotionStatistics", "RegularWaveResponse", "IrregularResponse", "motion_statistics",
           "regular_wave_response", "irregular_response", "response_summary", "irregular_summary"]

MOTIONS = ("heave", "roll", "pitch")


@dataclass(frozen=True)
class MotionStatistics:
    mean: float
    min: float
    max: float

    @property
    def amp(self) -> float:
        return 0.5 * (self.max - self.min)


@dataclass(frozen=True)
class RegularWaveResponse:
    """Heave [m], roll and pitch [deg] statistics of a steady regular-wave run, and its settings."""

    omega: float
    encounter_omega: float
    relative_heading: float
    amplitude: float
    speed: float
    duration: float
    converged: bool
    heave: MotionStatistics
    roll: MotionStatistics
    pitch: MotionStatistics
    block_changes: tuple[dict[str, float], ...] = ()
    """Signed relative change of each motion's amplitude from block to block, for the last (up to) three blocks,
    oldest first; motions below the negligible floor are left out."""

    def nondimensional(self) -> dict[str, float]:
        """Thesis eq. 15: heave/ζa, roll/(kζa), pitch/(kζa) with k = ω²/g and angles in radians."""
        k_amp = self.omega**2 / 9.81 * self.amplitude
        return {"heave": self.heave.amp / self.amplitude, "roll": math.radians(self.roll.amp) / k_amp,
                "pitch": math.radians(self.pitch.amp) / k_amp}


def motion_statistics(states: np.ndarray, z_equilibrium: float) -> dict[str, MotionStatistics]:
    """Heave (m from equilibrium), roll and pitch (deg) statistics of a block of states."""
    series = {"heave": states[:, 2] - z_equilibrium, "roll": np.degrees(states[:, 3]),
              "pitch": np.degrees(states[:, 4])}
    return {name: MotionStatistics(float(v.mean()), float(v.min()), float(v.max())) for name, v in series.items()}


def regular_wave_simulation(ship: Ship, omega: float, relative_heading: float, amplitude: float, speed: float, *,
                            model: str = "3dof", blocked_dofs: list[int] | None = None, dt: float = 0.05,
                            options: ModelOptions | None = None, extra_models: list[ForceModel] = (),
                            initial_roll: float = 0.0, autopilot_gains: tuple[float, float] = (0.88, 0.85)
                            ) -> tuple[Simulation, Equilibrium]:
    """The simulation of a regular-wave run (see :func:`regular_wave_response`) at its start, and the equilibrium."""
    waves = WaveField.regular(amplitude, omega, relative_heading)
    definition = MODELS[model]
    built = build_wave_induced_model(ship, waves, speed, dt,
                                     definition.blocked_dofs if blocked_dofs is None else blocked_dofs,
                                     options or ModelOptions(), list(extra_models),
                                     manoeuvring=definition.manoeuvring, free_surge=definition.free_surge,
                                     cache_dir=default_cache_directory())
    eq = built.equilibrium
    state = initial_state(eq, speed=speed, roll=initial_roll)
    controllers = []
    if built.rudder is not None:
        autopilot = HeadingAutopilot(*autopilot_gains, max_rudder=built.rudder.actuator.max_angle)
        controllers.append(AutopilotController(autopilot, built.rudder))
    return Simulation(built.dynamics, state, dt=dt, controllers=controllers), eq


def regular_wave_response(ship: Ship, omega: float, relative_heading: float, amplitude: float, speed: float, *,
                          model: str = "3dof", blocked_dofs: list[int] | None = None, dt: float = 0.05,
                          options: ModelOptions | None = None,
                          extra_models: list[ForceModel] = (), initial_roll: float = 0.0,
                          autopilot_gains: tuple[float, float] = (0.88, 0.85),
                          block_periods: int = 5, min_periods: int = 20, max_duration: float = 3600.0,
                          tolerance: float = 0.01, negligible: float = 0.01) -> RegularWaveResponse:
    """Run a regular-wave simulation to a periodic state and return its motion statistics.

    ``model`` is one of ``dynamics.assembly.MODELS``; in 5dof and 6dof the autopilot holds the initial heading, with
    ``autopilot_gains`` (c1, c2 [s]), by default the thesis's 0.88 and 0.85 s (Koskinen 2012, §5).
    ``blocked_dofs`` overrides the model's held DOFs.

    The run is periodic when the amplitudes of two successive blocks of ``block_periods`` encounter periods agree
    within ``tolerance``, for every motion above ``negligible`` of its wave scale (ζa for heave, the wave slope
    kζa for roll and pitch): a free roll decaying from its initial disturbance at a hundredth of the wave slope
    does not hold the run up.
    """
    k = float(wavenumber(omega, math.inf, ship.gravity))
    omega_e = float(encounter_frequency(omega, k, speed, relative_heading))
    if abs(omega_e) < 1e-3:
        raise ValueError(f"encounter frequency {omega_e:.2e} rad/s is too close to zero for a periodic response")
    simulation, eq = regular_wave_simulation(ship, omega, relative_heading, amplitude, speed, model=model,
                                             blocked_dofs=blocked_dofs, dt=dt, options=options,
                                             extra_models=extra_models, initial_roll=initial_roll,
                                             autopilot_gains=autopilot_gains)
    period = 2.0 * math.pi / abs(omega_e)
    steps_per_block = max(1, int(round(block_periods * period / dt)))
    slope_deg = math.degrees(k * amplitude)
    floor = {"heave": negligible * amplitude, "roll": negligible * slope_deg, "pitch": negligible * slope_deg}
    previous: dict[str, MotionStatistics] | None = None
    changes: list[dict[str, float]] = []
    converged = False
    while True:
        block = np.empty((steps_per_block, 12))
        for i in range(steps_per_block):
            block[i] = simulation.step()
        stats = motion_statistics(block, eq.z)
        if previous is not None:
            changes.append({m: (stats[m].amp - previous[m].amp) / previous[m].amp for m in MOTIONS
                            if max(previous[m].amp, stats[m].amp) > floor[m] and previous[m].amp > 0})
            if simulation.t >= min_periods * period and max(map(abs, changes[-1].values()), default=0.0) < tolerance:
                converged = True
                break
        if simulation.t >= max_duration:
            break
        previous = stats
    return RegularWaveResponse(omega, omega_e, relative_heading, amplitude, speed, simulation.t, converged,
                               stats["heave"], stats["roll"], stats["pitch"], tuple(changes[-3:]))


@dataclass(frozen=True)
class IrregularResponse:
    """Statistics of one motion in an irregular sea (Ochi 1998, Ocean Waves, ch. 3; DNV-RP-C205 §3.5).

    ``significant_amplitude`` is ``2σ``, the mean of the highest third of the amplitudes of a narrow-band
    Gaussian process (``H1/3 = 4σ`` double amplitude); ``spectrum`` is the one-sided Welch estimate
    ``S(ω)`` [unit²·s/rad] on ``frequencies`` [rad/s], with ``∫S dω = σ²``.
    """

    significant_amplitude: float
    rms: float
    maximum: float
    mean: float
    peak_frequency: float
    frequencies: np.ndarray
    spectrum: np.ndarray


def irregular_response(times: np.ndarray, values: np.ndarray, segment_duration: float = 200.0) -> IrregularResponse:
    """Significant amplitude, RMS, maximum and Welch spectrum of a response record (uniform sampling)."""
    from scipy.signal import welch

    dt = float(np.mean(np.diff(times)))
    x = np.asarray(values, float)
    mean = float(x.mean())
    std = float(x.std())
    per_segment = int(min(x.size, max(16, round(segment_duration / dt))))
    f, s = welch(x - mean, fs=1.0 / dt, nperseg=per_segment, detrend="constant")
    omega = 2.0 * math.pi * f
    spectrum = s / (2.0 * math.pi)
    return IrregularResponse(2.0 * std, std, float(np.abs(x - mean).max()), mean,
                             float(omega[int(np.argmax(spectrum))]), omega, spectrum)


def _motion_series(result: SimulationResult, z_equilibrium: float, start_time: float) -> tuple[np.ndarray, dict]:
    window = result.times >= start_time
    return window, {"heave_m": result.states[window, 2] - z_equilibrium,
                    "roll_deg": np.degrees(result.states[window, 3]),
                    "pitch_deg": np.degrees(result.states[window, 4])}


def response_summary(result: SimulationResult, z_equilibrium: float, start_time: float = 0.0
                     ) -> dict[str, dict[str, float]]:
    """Mean, min, max, amplitude ``(max − min)/2`` and RMS about the mean of heave [m from equilibrium], roll and
    pitch [deg] of a run from ``start_time`` on (``ship-sim run``)."""
    _, series = _motion_series(result, z_equilibrium, start_time)
    return {
        name: {"mean": float(v.mean()), "min": float(v.min()), "max": float(v.max()),
               "amp": float(0.5 * (v.max() - v.min())), "rms": float(np.sqrt(np.mean((v - v.mean()) ** 2)))}
        for name, v in series.items()
    }


def irregular_summary(result: SimulationResult, z_equilibrium: float, start_time: float = 0.0
                      ) -> tuple[dict[str, dict[str, float]], dict[str, np.ndarray]]:
    """:func:`irregular_response` of heave [m], roll and pitch [deg] of a run from ``start_time`` on.

    Returns the statistics of each motion (significant amplitude, RMS, maximum, mean, spectral peak [rad/s]) and
    the spectra as columns: ``omega_rad_s`` and ``S_<motion>`` [unit²·s/rad].

    Raises:
        ValueError: fewer than 32 samples from ``start_time`` on.
    """
    window, series = _motion_series(result, z_equilibrium, start_time)
    if np.count_nonzero(window) < 32:
        raise ValueError(f"start time {start_time} s: leaves too short a record for irregular-sea statistics")
    out, spectra = {}, {}
    for name, values in series.items():
        stats = irregular_response(result.times[window], values)
        out[name] = {"significant_amplitude": stats.significant_amplitude, "rms": stats.rms, "max": stats.maximum,
                     "mean": stats.mean, "spectrum_peak_rad_s": stats.peak_frequency}
        spectra["omega_rad_s"] = stats.frequencies
        spectra[f"S_{name}"] = stats.spectrum
    return out, spectra
