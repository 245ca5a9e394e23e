"""Stability of periodic linear roll equations by Floquet theory.

The damped Mathieu equation of parametric roll (e.g. Kerwin 1955; France et al. 2003; docs/references.md,
"Parametric roll"):

    φ̈ + 2ζω0 φ̇ + ω0² [1 + h cos(ωe t)] φ = 0.

Its solutions over one excitation period ``T = 2π/ωe`` map the state ``(φ, φ̇)`` by the monodromy matrix
``Φ(T)`` (the fundamental matrix with ``Φ(0) = I``). The motion grows without bound if and only if the largest
Floquet multiplier ``max |eig Φ(T)|`` exceeds 1. At ``ωe = 2ω0`` and small ζ, h the threshold is ``h = 4ζ``
(the parametric growth rate ``hω0/4`` balances the decay rate ``ζω0``), and the first instability tongue is
``|ωe/ω0 − 2| < sqrt(h²/4 − 4ζ²)``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.integrate import solve_ivp

__all__ = ["mathieu_monodromy", "mathieu_floquet_multiplier", "mathieu_threshold", "ParametricRollAssessment",
           "detect_parametric_roll"]


def mathieu_monodromy(zeta: float, h: float, omega0: float = 1.0, omega_e: float = 2.0, *,
                      rtol: float = 1e-10, atol: float = 1e-12) -> np.ndarray:
    """Monodromy matrix ``Φ(2π/ωe)`` of the damped Mathieu equation (module docstring).

    The two columns are the states at ``t = T`` of the solutions starting from ``(1, 0)`` and ``(0, 1)``,
    integrated together (8th-order Dormand-Prince, ``rtol``/``atol``).

    Args:
        zeta: damping ratio ζ [-].
        h: relative amplitude of the stiffness modulation [-].
        omega0: natural frequency ω0 [rad/s].
        omega_e: modulation (encounter) frequency ωe [rad/s].

    Returns:
        (2, 2) array.
    """
    if not (omega0 > 0.0 and omega_e > 0.0):
        raise ValueError("frequencies must be positive")
    period = 2.0 * math.pi / omega_e

    def rhs(t: float, y: np.ndarray) -> np.ndarray:
        phi, rate = y[:2], y[2:]
        stiffness = omega0**2 * (1.0 + h * math.cos(omega_e * t))
        return np.concatenate([rate, -2.0 * zeta * omega0 * rate - stiffness * phi])

    y0 = np.array([1.0, 0.0, 0.0, 1.0])  # (φ of both solutions, φ̇ of both solutions)
    sol = solve_ivp(rhs, (0.0, period), y0, method="DOP853", rtol=rtol, atol=atol)
    if not sol.success:
        raise RuntimeError(f"monodromy integration failed: {sol.message}")
    end = sol.y[:, -1]
    return np.array([[end[0], end[1]], [end[2], end[3]]])


def mathieu_floquet_multiplier(zeta: float, h: float, omega0: float = 1.0, omega_e: float = 2.0) -> float:
    """Largest Floquet multiplier ``max |eig Φ(T)|``: > 1 unstable (parametric roll grows), < 1 stable."""
    return float(np.max(np.abs(np.linalg.eigvals(mathieu_monodromy(zeta, h, omega0, omega_e)))))


def mathieu_threshold(zeta: float, omega0: float = 1.0, omega_e: float = 2.0, *, h_max: float = 2.0,
                      tol: float = 1e-7) -> float:
    """Smallest modulation ``h`` in ``(0, h_max]`` with Floquet multiplier 1, by bisection.

    Raises:
        ValueError: if the motion is already unstable at h → 0 or still stable at ``h_max``.
    """
    lo, hi = 0.0, float(h_max)
    if mathieu_floquet_multiplier(zeta, lo, omega0, omega_e) >= 1.0:
        raise ValueError("unstable without modulation (zeta <= 0?)")
    if mathieu_floquet_multiplier(zeta, hi, omega0, omega_e) <= 1.0:
        raise ValueError(f"still stable at h = {h_max}")
    while hi - lo > tol:
        mid = 0.5 * (lo + hi)
        if mathieu_floquet_multiplier(zeta, mid, omega0, omega_e) > 1.0:
            hi = mid
        else:
            lo = mid
    return 0.5 * (lo + hi)


@dataclass(frozen=True)
class ParametricRollAssessment:
    """The outcome of :func:`detect_parametric_roll`; angles in rad, times and periods in s."""

    flagged: bool
    max_roll: float
    roll_period: float | None
    encounter_period: float
    period_ratio: float | None
    growth: float
    onset_time: float | None
    reason: str


def _roll_peaks(times: np.ndarray, roll: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Times and magnitudes of the extrema of ``roll`` (the samples where its slope changes sign)."""
    slope = np.diff(roll)
    turning = np.flatnonzero(np.sign(slope[1:]) != np.sign(slope[:-1])) + 1
    return times[turning], np.abs(roll[turning])


def detect_parametric_roll(times: np.ndarray, roll: np.ndarray, encounter_period: float, *,
                           threshold: float = math.radians(5.0), period_tolerance: float = 0.2,
                           min_growth: float = 3.0) -> ParametricRollAssessment:
    """Flag parametric roll in a roll record: growth at about twice the encounter period.

    Principal parametric resonance (the first Mathieu tongue, :func:`mathieu_threshold`) makes the roll respond at
    half the encounter frequency, so the signature in a time series is (IMO MSC.1/Circ.1627, second-generation
    intact stability criteria, parametric roll; France et al. 2003):

    * the roll period is about twice the encounter period (``|T_φ/(2T_e) − 1| < period_tolerance``, with T_φ from
      the spacing of the roll extrema over the last half of the record);
    * the roll amplitude grows from its start by at least ``min_growth`` times, and
    * exceeds ``threshold`` (5° by default).

    The **onset time** is the first roll extremum above ``max(2 |φ_start|, 1°)`` after which the amplitude keeps
    above it, the start being the first extremum of the record.
    """
    times = np.asarray(times, float)
    roll = np.asarray(roll, float) - float(np.mean(roll))
    peak_t, peak_a = _roll_peaks(times, roll)
    max_roll = float(np.abs(roll).max())
    if peak_t.size < 6:
        return ParametricRollAssessment(False, max_roll, None, encounter_period, None, 1.0, None,
                                        "fewer than six roll extrema: run longer")
    late = peak_t >= times[0] + 0.5 * (times[-1] - times[0])
    late_t = peak_t[late] if np.count_nonzero(late) >= 4 else peak_t[-4:]
    roll_period = 2.0 * float(np.mean(np.diff(late_t)))
    ratio = roll_period / (2.0 * encounter_period)
    start = max(float(peak_a[0]), 1e-12)
    growth = float(peak_a.max()) / start
    onset = None
    level = max(2.0 * start, math.radians(1.0))
    above = peak_a > level
    if above.any():
        last_below = np.flatnonzero(~above)
        first = int(last_below[-1]) + 1 if last_below.size else 0
        if first < peak_a.size:
            onset = float(peak_t[first])
    reasons = []
    if abs(ratio - 1.0) >= period_tolerance:
        reasons.append(f"roll period {roll_period:.1f} s is not about twice the encounter period "
                       f"{encounter_period:.1f} s (ratio {ratio:.2f})")
    if growth < min_growth:
        reasons.append(f"roll grew only {growth:.1f} times")
    if max_roll <= threshold:
        reasons.append(f"maximum roll {math.degrees(max_roll):.1f}° is below {math.degrees(threshold):.0f}°")
    flagged = not reasons
    reason = ("roll grows at twice the encounter period: parametric roll" if flagged else "; ".join(reasons))
    return ParametricRollAssessment(flagged, max_roll, roll_period, encounter_period, ratio, growth,
                                    onset if flagged else None, reason)
