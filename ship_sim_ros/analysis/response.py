"""Response amplitudes from time-domain runs in regular waves (the thesis's Table 5 layout).

A run lasts until the motions are periodic: it proceeds in blocks of whole encounter periods and stops when two
successive blocks show the same steady response (:func:`block_convergence`), or at a maximum duration. The
statistics are taken over that last block, as in Koskinen (2012, Appendix A): mean, min, max and amplitude
``(max − min)/2``, and the non-dimensional values of eq. 15: ``heave/ζa`` and ``roll, pitch / (kζa)`` with
``k = ω²/g`` the wave number (not the encounter one). Each motion also carries its first-harmonic amplitude at the
encounter frequency, the steady forced response that a linear RAO predicts (:func:`harmonic_analysis`).

**Why harmonics, not peaks.** The onset of the waves starts free oscillations at the natural frequencies. Where
they are lightly damped (roll without viscous damping: only the small radiation damping of the hull) they decay
over hours, and the run beats between the forced response at ω_e and the free one at ω_n. A block of a few
encounter periods is shorter than the beat period 2π/|ω_e − ω_n|, so its peak is near the beat maximum, forced
plus free amplitude, in block after block: two successive blocks then agree on ``(max − min)/2`` while it is about
twice the forced response (a 40 × 8 × 2 m box in beam seas at 0.91 rad/s, ω_φ ≈ 0.80 rad/s: 2.0 times the linear
roll RAO, reported as converged). The criterion therefore looks at what a periodic response is made of: a least-
squares Fourier fit over each block of the mean and the harmonics of the encounter frequency; a free oscillation
at ω_n is not one of them and is left in the residual of the fit, however the peaks fall.

Model tests in regular waves are analysed the same way: the ITTC guidelines for regular-wave tests find the
amplitudes and phases of the responses by Fourier analysis of the records at the encounter frequency (ITTC
Recommended Procedure 7.5-02-07-02.1, Seakeeping Experiments; Mansuy, Tello Ruiz, Delefortrie and Vantorre, "Post
processing techniques study for seakeeping tests in shallow water", on those methods and their limits where
transients remain). Over a whole number of periods the least-squares coefficients of ``cos kω_e t, sin kω_e t``
are the Fourier coefficients, and the harmonics are orthogonal to each other and to the mean.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..io.cache import default_cache_directory
from ..physics.common.kinematics import PITCH, ROLL, Z, initial_state
from ..physics.control.autopilot import AutopilotController, HeadingAutopilot
from ..physics.dynamics.assembly import MODELS, ModelOptions, build_wave_induced_model
from ..physics.dynamics.rigid_body import ForceModel, Simulation, SimulationResult
from ..physics.dynamics.wave_drift import MANOEUVRING_FORCE_NAMES, calm_water_load, horizontal_load, wave_load_models
from ..physics.sea.waves import WaveField, encounter_frequency, wavenumber
from ..physics.vessel.hydrostatics import Equilibrium
from ..physics.vessel.ship import Ship

__all__ = ["MotionStatistics", "RegularWaveResponse", "IrregularResponse", "HarmonicAnalysis", "motion_statistics",
           "harmonic_analysis", "block_convergence", "wave_block", "regular_wave_response", "irregular_response",
           "response_summary", "irregular_summary"]

MOTIONS = ("heave", "roll", "pitch")


@dataclass(frozen=True)
class MotionStatistics:
    """Mean, min and max of a motion over a block; with the block's times and encounter frequency (see
    :func:`motion_statistics`) also its :class:`HarmonicAnalysis`, else ``harmonics`` is ``None``."""

    mean: float
    min: float
    max: float
    harmonics: HarmonicAnalysis | None = None

    @property
    def amp(self) -> float:
        """Half the range, ``(max − min)/2`` (thesis Table 5)."""
        return 0.5 * (self.max - self.min)

    @property
    def first_harmonic(self) -> float:
        """Amplitude at the encounter frequency (NaN without harmonics): the steady forced response."""
        return self.harmonics.first_harmonic if self.harmonics is not None else math.nan


@dataclass(frozen=True)
class HarmonicAnalysis:
    """The least-squares Fourier fit of a block (:func:`harmonic_analysis`), in the unit of the motion.

    ``first_harmonic`` and ``phase`` [rad]: ``x ≈ first_harmonic · cos(ω_e t + phase)`` at the encounter frequency,
    ``t`` from the block's first sample, or ``cos(ψ + phase)`` of the wave phase met; ``periodic_amplitude``:
    ``√(Σ A_k²)`` over the fitted harmonics, √2 times the RMS of the periodic part over its period whatever the
    phases and the block length (the amplitude of a pure harmonic); ``residual_rms``: the RMS of the signal minus
    the fit; ``residual``: the ratio ``√2·residual_rms / periodic_amplitude`` (∞ where the fit is zero and the
    signal is not), the relative size of what is not periodic with the encounter period (or twice it).
    """

    mean: float
    first_harmonic: float
    phase: float
    periodic_amplitude: float
    residual_rms: float

    @property
    def residual(self) -> float:
        if self.periodic_amplitude > 0.0:
            return math.sqrt(2.0) * self.residual_rms / self.periodic_amplitude
        return 0.0 if self.residual_rms == 0.0 else math.inf


def harmonic_analysis(times: np.ndarray, values: np.ndarray, encounter_omega: float, *,
                      harmonics: int = 3, wave_phase: np.ndarray | None = None,
                      half_harmonics: bool = True) -> HarmonicAnalysis:
    """Fit ``c0 + Σ a_k cos(kψ/2) + b_k sin(kψ/2)``, ``k = 1 … 2·harmonics``, to a record by least squares, with
    ``ψ = ω_e t`` (t from the record's first sample) or, given, the ``wave_phase`` ψ(t) the ship meets
    (:func:`wave_block`; then the phase is that of ``cos(ψ + phase)``, relative to a wave crest at G). Without
    ``half_harmonics`` only the even k, the whole harmonics of ω_e, are fitted.

    The basis holds the harmonics of ω_e up to ``harmonics`` (3: the second and third harmonics that the Froude-
    Krylov and restoring forces on the instantaneous hull give) and the half-harmonics between them: a response of
    twice the encounter period is periodic too, and principal parametric roll (:mod:`.stability`) is one.
    Frequencies at or above the Nyquist frequency ``π/dt`` of the record are left out. The record should span whole
    encounter periods (then the harmonics are orthogonal); the fit is least squares, so it holds in any case.

    The wave phase at the ship, ``ψ = ωt − k·r_G``, is the argument to use where the ship's path is not exactly
    the nominal one: with its surge held in the body frame a pitching ship advances a little slower than U, and in
    oblique seas the autopilot's yawing and the sway change the speed towards the waves. An encounter frequency
    0.5 % off puts a phase drift of 0.16 rad into a block of five periods, which the fit would leave as a 5 %
    residual although the response is periodic with the waves.
    """
    t = np.asarray(times, float)
    x = np.asarray(values, float)
    if t.size < 2 or t.size != x.size:
        raise ValueError(f"harmonic analysis needs matching times and values of 2 samples or more, found {t.size} "
                         f"and {x.size}")
    t = t - t[0]
    w = abs(float(encounter_omega))
    nyquist = math.pi / float(np.mean(np.diff(t)))
    orders = [k for k in range(1 if half_harmonics else 2, 2 * harmonics + 1, 1 if half_harmonics else 2)
              if 0.5 * k * w < nyquist]
    if wave_phase is None:
        psi = w * t
    else:
        psi = np.asarray(wave_phase, float)
        if psi.shape != t.shape:
            raise ValueError(f"wave_phase: expected {t.size} values, one per sample, found {psi.size}")
    columns = [np.ones_like(t)]
    for k in orders:
        columns += [np.cos(0.5 * k * psi), np.sin(0.5 * k * psi)]
    basis = np.column_stack(columns)
    coefficients, *_ = np.linalg.lstsq(basis, x, rcond=None)
    residual = x - basis @ coefficients
    a, b = (coefficients[1 + 2 * orders.index(2)], coefficients[2 + 2 * orders.index(2)]) if 2 in orders else (0, 0)
    return HarmonicAnalysis(mean=float(coefficients[0]), first_harmonic=float(math.hypot(a, b)),
                            phase=float(math.atan2(-b, a)),
                            periodic_amplitude=float(math.sqrt(np.sum(coefficients[1:] ** 2))),
                            residual_rms=float(math.sqrt(np.mean(residual**2))))


@dataclass(frozen=True)
class RegularWaveResponse:
    """Heave [m], roll and pitch [deg] statistics of a steady regular-wave run, and its settings.

    ``converged``: the run reached the periodic state of :func:`block_convergence`, else it stopped at its maximum
    duration and the statistics of its last block may hold a beat or a transient. Each motion's ``first_harmonic``
    (its :class:`MotionStatistics`) is its amplitude at the encounter frequency over the last block, the forced
    response that a linear RAO predicts; ``amp`` is half its range, which includes the higher harmonics (the
    thesis's amplitude).
    """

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
    """Signed relative change of each motion's harmonic amplitude from block to block (see
    :func:`block_convergence`), for the last (up to) three blocks, oldest first; motions below the negligible floor
    are left out."""
    block_residuals: tuple[dict[str, float], ...] = ()
    """Each motion's relative non-harmonic residual (:attr:`HarmonicAnalysis.residual`) in the same blocks as
    ``block_changes``; motions below the negligible floor are left out."""
    mean_load: np.ndarray | None = None
    """With ``mean_loads`` asked for: (6,) the mean wave load in the horizontal axes of the initial heading over the
    last block, ``mean[R_h (Σ F_k − A_add ν̇)]`` over the wave-load force models (all but the manoeuvring hull,
    rudder and propeller forces; :mod:`~ship_sim_ros.physics.dynamics.wave_drift`), the mean of a least-squares
    fit of the mean and the harmonics of the wave met [N, N m]; the calm-water loads (buoyancy and weight) are not
    in it. With surge held, ``−X̄`` is the added thrust the ship would need."""

    def nondimensional(self, first_harmonic: bool = False) -> dict[str, float]:
        """Thesis eq. 15: heave/ζa, roll/(kζa), pitch/(kζa) with k = ω²/g and angles in radians, of the amplitude
        ``(max − min)/2`` or, with ``first_harmonic``, of the first-harmonic amplitude."""
        k_amp = self.omega**2 / 9.81 * self.amplitude
        amp = {m: (getattr(self, m).first_harmonic if first_harmonic else getattr(self, m).amp) for m in MOTIONS}
        return {"heave": amp["heave"] / self.amplitude, "roll": math.radians(amp["roll"]) / k_amp,
                "pitch": math.radians(amp["pitch"]) / k_amp}


def motion_statistics(states: np.ndarray, z_equilibrium: float, times: np.ndarray | None = None,
                      encounter_omega: float | None = None,
                      wave_phase: np.ndarray | None = None) -> dict[str, MotionStatistics]:
    """Heave (m from equilibrium), roll and pitch (deg) statistics of a block of states; with the block's ``times``
    and ``encounter_omega`` (and the ``wave_phase`` met) also their :func:`harmonic_analysis`."""
    series = {"heave": states[:, Z] - z_equilibrium, "roll": np.degrees(states[:, ROLL]),
              "pitch": np.degrees(states[:, PITCH])}
    analyse = times is not None and encounter_omega is not None
    return {name: MotionStatistics(float(v.mean()), float(v.min()), float(v.max()),
                                   harmonic_analysis(times, v, encounter_omega, wave_phase=wave_phase)
                                   if analyse else None)
            for name, v in series.items()}


def block_convergence(previous: dict[str, MotionStatistics], current: dict[str, MotionStatistics],
                      floor: dict[str, float], tolerance: float = 0.01, residual_tolerance: float = 0.03
                      ) -> tuple[bool, dict[str, float], dict[str, float]]:
    """Whether two successive blocks (:func:`motion_statistics` with harmonics) show one periodic response.

    A motion whose half range ``(max − min)/2`` stays below its ``floor`` in both blocks is left out. Each other
    motion must pass two tests:

    * its harmonic amplitudes agree: the change of the first-harmonic amplitude and that of the periodic amplitude
      from the previous block, each over the previous periodic amplitude, are below ``tolerance`` (the larger is
      the motion's signed change; for a pure first harmonic it is the relative change of that harmonic, while a
      response dominated by the half-harmonic, parametric roll, is not held up by a negligible first harmonic);
    * in both blocks its residual (:attr:`HarmonicAnalysis.residual`) is below ``residual_tolerance``: what is left
      after the mean and the harmonics of ω_e (and ω_e/2) is small beside the periodic part.

    The second test is what a beat cannot pass: the free oscillation is in the residual whatever the peaks of the
    two blocks are. A free oscillation at a frequency within about ``1/(block length)`` of a harmonic is not
    separable from it in one block, but it makes the harmonic amplitude drift from block to block, and the first
    test sees that unless the drift per block is itself below ``tolerance``.

    Returns whether the blocks are periodic, and each considered motion's change and (current) residual.
    """
    changes: dict[str, float] = {}
    residuals: dict[str, float] = {}
    for m in MOTIONS:
        old, new = previous[m], current[m]
        if max(old.amp, new.amp) <= floor[m]:
            continue
        if old.harmonics is None or new.harmonics is None:
            raise ValueError("block_convergence needs the harmonic analysis of both blocks (motion_statistics with "
                             "times and encounter_omega)")
        scale = old.harmonics.periodic_amplitude
        if scale > 0.0:
            first = (new.harmonics.first_harmonic - old.harmonics.first_harmonic) / scale
            whole = (new.harmonics.periodic_amplitude - scale) / scale
            changes[m] = first if abs(first) >= abs(whole) else whole
        else:
            changes[m] = math.inf
        residuals[m] = max(old.harmonics.residual, new.harmonics.residual)
    periodic = all(abs(c) < tolerance for c in changes.values()) and \
        all(r < residual_tolerance for r in residuals.values())
    return periodic, changes, {m: current[m].harmonics.residual for m in residuals}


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


def wave_block(simulation: Simulation, steps: int, omega: float, wave_number: float, relative_heading: float,
               loads: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Run ``steps`` steps of a regular-wave simulation (:func:`regular_wave_simulation`): the states (steps, 12),
    their times and the wave phase ``ψ = ωt − k·r_G`` met at G, for a wave travelling at ``relative_heading`` from
    the initial heading (0), where the ship actually is. With ``loads`` (steps, 6), it is filled with the total
    load less the added mass's ``A_add ν̇`` in the horizontal axes of the initial heading at the start of each step
    (:func:`~ship_sim_ros.physics.dynamics.wave_drift.horizontal_load`), the load whose mean is the mean wave load;
    the manoeuvring forces (hull, rudder, propeller) are no wave loads and are left out of it."""
    block = np.empty((steps, 12))
    times = np.empty(steps)
    dynamics = simulation.dynamics
    added_mass = dynamics.mass_matrix - dynamics.rigid_body_mass_matrix if loads is not None else None
    for i in range(steps):
        if loads is not None:
            state, t = simulation.state.copy(), simulation.t
        block[i] = simulation.step()
        times[i] = simulation.t
        if loads is not None:
            total = sum(simulation.last_forces.values())
            acceleration = dynamics.derivative(state, t, total)[6:]
            wave = sum(v for name, v in simulation.last_forces.items() if name not in MANOEUVRING_FORCE_NAMES)
            loads[i] = horizontal_load(state, wave - added_mass @ acceleration)
    wave_phase = omega * times - wave_number * (block[:, 0] * math.cos(relative_heading)
                                                + block[:, 1] * math.sin(relative_heading))
    return block, times, wave_phase


def regular_wave_response(ship: Ship, omega: float, relative_heading: float, amplitude: float, speed: float, *,
                          model: str = "3dof", blocked_dofs: list[int] | None = None, dt: float = 0.05,
                          options: ModelOptions | None = None,
                          extra_models: list[ForceModel] = (), initial_roll: float = 0.0,
                          autopilot_gains: tuple[float, float] = (0.88, 0.85),
                          block_periods: int = 5, min_periods: int = 20, max_duration: float = 3600.0,
                          tolerance: float = 0.01, negligible: float = 0.01,
                          residual_tolerance: float | None = None, mean_loads: bool = False) -> RegularWaveResponse:
    """Run a regular-wave simulation to a periodic state and return its motion statistics.

    ``model`` is one of ``dynamics.assembly.MODELS``; in 5dof and 6dof the autopilot holds the initial heading, with
    ``autopilot_gains`` (c1, c2 [s]), by default the thesis's 0.88 and 0.85 s (Koskinen 2012, §5).
    ``blocked_dofs`` overrides the model's held DOFs.

    The run proceeds in blocks of ``block_periods`` (2 or more) encounter periods and is periodic, after
    ``min_periods``, when two successive blocks pass :func:`block_convergence`: their harmonic amplitudes agree
    within ``tolerance`` and the non-harmonic residual of each is below ``residual_tolerance`` (default
    ``3 · tolerance``), for every motion above ``negligible`` of its wave scale (ζa for heave, the wave slope kζa
    for roll and pitch): a free roll decaying from its initial disturbance at a hundredth of the wave slope does
    not hold the run up. A run that beats between a lightly damped free oscillation and the forced one (the
    module docstring) is not periodic: it goes on to ``max_duration`` and is reported with ``converged=False``.

    With ``mean_loads`` the last block's mean wave load is returned too (:attr:`RegularWaveResponse.mean_load`): the
    load's record is fitted like the motions', against the wave met, and the calm-water load of the straight
    course is taken out.
    """
    if block_periods < 2:
        raise ValueError(f"block_periods must be 2 or more (the half-harmonic fit spans two periods), found "
                         f"{block_periods}")
    residual_tolerance = 3.0 * tolerance if residual_tolerance is None else residual_tolerance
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
    residuals: list[dict[str, float]] = []
    converged = False
    loads = np.empty((steps_per_block, 6)) if mean_loads else None
    calm = _calm_load(ship, simulation, eq, speed) if mean_loads else None
    while True:
        block, times, wave_phase = wave_block(simulation, steps_per_block, omega, k, relative_heading, loads)
        stats = motion_statistics(block, eq.z, times, omega_e, wave_phase)
        if previous is not None:
            periodic, change, residual = block_convergence(previous, stats, floor, tolerance, residual_tolerance)
            changes.append(change)
            residuals.append(residual)
            if simulation.t >= min_periods * period and periodic:
                converged = True
                break
        if simulation.t >= max_duration:
            break
        previous = stats
    mean_load = None
    if loads is not None:
        step_phase = wave_phase - omega * simulation.dt  # the loads are at each step's start
        mean_load = np.array([harmonic_analysis(times - simulation.dt, loads[:, j], omega_e, wave_phase=step_phase,
                                                half_harmonics=False).mean for j in range(6)]) - calm
    return RegularWaveResponse(omega, omega_e, relative_heading, amplitude, speed, simulation.t, converged,
                               stats["heave"], stats["roll"], stats["pitch"], tuple(changes[-3:]),
                               tuple(residuals[-3:]), mean_load)


def _calm_load(ship: Ship, simulation: Simulation, equilibrium: Equilibrium, speed: float) -> np.ndarray:
    """The horizontal-axes load of a run's force models on its straight course in calm water, which the mean wave
    load leaves out (:func:`~ship_sim_ros.physics.dynamics.wave_drift.calm_water_load`)."""
    state = initial_state(equilibrium, speed=speed)
    return horizontal_load(state, calm_water_load(wave_load_models(simulation.dynamics.force_models), state,
                                                  ship.gravity))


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


def surge_summary(result: SimulationResult, speed: float, free_surge: bool, start_time: float = 0.0
                  ) -> dict[str, float]:
    """The mean surge of a run from ``start_time`` on (``ship-sim run``): the mean surge force of the wave-load force
    models in body axes (all but the manoeuvring hull, rudder and propeller forces) [N]; with the surge held, the
    added thrust ``−X̄`` the ship would need to keep its speed; with free surge, the mean surge speed and the speed
    loss ``1 − ū/U``."""
    window = result.times >= start_time
    if not np.any(window):
        raise ValueError(f"start time {start_time} s: leaves no record for the surge summary")
    wave = sum((load[window, 0] for name, load in result.forces.items() if name not in MANOEUVRING_FORCE_NAMES),
               np.zeros(int(np.count_nonzero(window))))
    out = {"mean_wave_surge_force_N": float(np.mean(wave))}
    if free_surge:
        mean_speed = float(np.mean(result.states[window, 6]))
        out.update({"mean_speed_mps": mean_speed, "speed_loss": 1.0 - mean_speed / speed if speed > 0 else 0.0})
    else:
        out["added_thrust_N"] = -out["mean_wave_surge_force_N"]
    return out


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
