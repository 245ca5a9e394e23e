"""Response amplitude tables in regular waves, by the linear method or in the time domain (``ship-sim rao``).

One row per wave frequency ω, with the encounter frequency ω_e = ω − kU cos μ (k = ω²/g, deep water;
:func:`~ship_sim_ros.physics.sea.waves.encounter_frequency`) and, for heave [m], roll and pitch [deg] in a wave of
amplitude ζa, the mean, min, max and amplitude ``(max − min)/2`` and the non-dimensional amplitude of Koskinen
(2012, eq. 15): heave/ζa, and roll and pitch over the wave slope kζa (angles in radians).

* Linear method (:func:`.linear.linear_response`): the motions are harmonic about equilibrium, so the mean is 0 and
  min, max = ∓|X| ζa, with X the complex amplitude per unit wave amplitude; roll and pitch over kζa are |X|/k.
* Time method (:func:`.response.regular_wave_response`): the statistics of the last block of encounter periods of
  a run continued until it is periodic, one process per frequency.
"""

from __future__ import annotations

import dataclasses
import math
import os
from concurrent.futures import ProcessPoolExecutor

import numpy as np

from ..physics.sea.waves import encounter_frequency
from ..physics.vessel.ship import RadiationSpecification, Ship
from .linear import linear_response
from .response import RegularWaveResponse, regular_wave_response

__all__ = ["RAO_MOTIONS", "linear_rao_rows", "time_rao_row", "time_rao_rows", "rao_table"]

RAO_MOTIONS = (("heave", "m"), ("roll", "deg"), ("pitch", "deg"))
"""The motions of a row and their units: columns ``<motion>_{mean,min,max,amp}_<unit>`` and ``<motion>_nondim``."""


def linear_rao_rows(ship: Ship, omega: np.ndarray, relative_heading: float, amplitude: float, speed: float, *,
                    model: str = "3dof") -> list[dict[str, float]]:
    """The rows of the linear method (module docstring) for wave frequencies ``omega`` [rad/s]."""
    response = linear_response(ship, omega, relative_heading, speed, model=model)
    rows = []
    for n in range(np.size(omega)):
        k = response.wavenumber[n]
        amp = {"heave": abs(response.motion[n, 2]) * amplitude,
               "roll": math.degrees(abs(response.motion[n, 3])) * amplitude,
               "pitch": math.degrees(abs(response.motion[n, 4])) * amplitude}
        row = {}
        for name, unit in RAO_MOTIONS:
            row.update({f"{name}_mean_{unit}": 0.0, f"{name}_min_{unit}": -amp[name],
                        f"{name}_max_{unit}": amp[name], f"{name}_amp_{unit}": amp[name]})
        row["heave_nondim"] = amp["heave"] / amplitude
        row["roll_nondim"] = abs(response.motion[n, 3]) / k
        row["pitch_nondim"] = abs(response.motion[n, 4]) / k
        rows.append(row)
    return rows


def time_rao_row(response: RegularWaveResponse) -> dict[str, float | bool]:
    """The row of one time-domain run: whether it became periodic, its duration [s] and the motion statistics."""
    row: dict[str, float | bool] = {"converged": response.converged, "duration_s": response.duration}
    nondim = response.nondimensional()
    for name, unit in RAO_MOTIONS:
        stats = getattr(response, name)
        row.update({f"{name}_mean_{unit}": stats.mean, f"{name}_min_{unit}": stats.min,
                    f"{name}_max_{unit}": stats.max, f"{name}_amp_{unit}": stats.amp,
                    f"{name}_nondim": nondim[name]})
    return row


def _time_rao_job(job: tuple) -> dict[str, float | bool]:
    """One run of :func:`time_rao_rows` (a top-level function, for worker processes)."""
    ship, omega, relative_heading, amplitude, speed, model, dt = job
    return time_rao_row(regular_wave_response(ship, omega, relative_heading, amplitude, speed, model=model, dt=dt))


def time_rao_rows(ship: Ship, omega: np.ndarray, relative_heading: float, amplitude: float, speed: float, *,
                  model: str = "3dof", dt: float = 0.05, workers: int | None = None) -> list[dict[str, float | bool]]:
    """The rows of the time method (module docstring), the frequencies run in ``workers`` processes (default: one
    per core; 1 runs them in this process)."""
    jobs = [(ship, float(w), relative_heading, amplitude, speed, model, dt) for w in omega]
    workers = max(1, min(len(jobs), workers or (os.cpu_count() or 1)))
    if workers == 1:
        return [_time_rao_job(job) for job in jobs]
    with ProcessPoolExecutor(max_workers=workers) as pool:
        return list(pool.map(_time_rao_job, jobs))


def rao_table(ship: Ship, omega: np.ndarray, relative_heading: float, amplitude: float, speed: float, *,
              method: str = "linear", model: str = "3dof", dt: float = 0.05,
              workers: int | None = None, source: str | None = None) -> list[dict[str, float | bool]]:
    """The response table of ``ship-sim rao``: one row per ω with ``omega`` and ``encounter_omega`` [rad/s].

    ``method`` is ``linear`` or ``time``; ``model`` one of ``dynamics.assembly.MODELS`` (the linear method has no
    free-surge model); ``dt`` and ``workers`` are those of the time method; ``source`` replaces the ship's radiation
    source (``strip_theory`` or ``capytaine``; ``None``: the ship file's).
    """
    if source is not None and source != ship.radiation.source:
        ship = dataclasses.replace(ship, radiation=RadiationSpecification(source))
    if method == "linear":
        rows = linear_rao_rows(ship, omega, relative_heading, amplitude, speed, model=model)
    elif method == "time":
        rows = time_rao_rows(ship, omega, relative_heading, amplitude, speed, model=model, dt=dt, workers=workers)
    else:
        raise ValueError(f"method must be 'linear' or 'time', found '{method}'")
    for w, row in zip(omega, rows):
        k = w**2 / ship.gravity
        row.update({"omega": float(w), "encounter_omega": float(encounter_frequency(w, k, speed, relative_heading))})
    return rows
