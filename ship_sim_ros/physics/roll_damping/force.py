"""Viscous roll damping in the time domain: the force model, and its construction from a ship's specification.

:class:`RollDampingForce` (``name = "roll_damping"``) is a force model of :mod:`.dynamics`: the roll moment
``K = −B(φ_a) p`` (amplitude-dependent equivalent linear damping, amplitude tracked from the recent roll history)
or ``K = −(B1 p + B2 p|p|)`` (fitted to the Ikeda curve, or given by the user). By default the wave component is
left out of the force model, because the radiation (memory) force of the simulation carries it (Koskinen 2012,
§4.1: the damping is divided into memory and viscous roll damping).

:func:`roll_damping_from_specification` builds the force model of a ship's
:class:`~ship_sim_ros.physics.vessel.ship.RollDampingSpecification`, the one place where its mode is dispatched:
Ikeda's curve at the run's speed and roll frequency (:class:`.ikeda.IkedaRollDamping`, tabulated or fitted as
``B1 + B2 p|p|`` by :func:`fit_quadratic_damping`), given coefficients, or a fraction of critical damping,
``B44 = 2ζ sqrt(C44 (I44 + A44)) = 2ζ (I44 + A44) ω_φ``.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numba
import numpy as np
from numpy.typing import ArrayLike
from scipy.optimize import nnls

from ..common.kinematics import ROLL, ROLL_RATE
from ..vessel.ship import RollDampingSpecification, Ship
from .ikeda import IkedaRollDamping

__all__ = ["fit_quadratic_damping", "RollDampingForce", "roll_damping_from_specification"]


def fit_quadratic_damping(omega: float, amplitudes: ArrayLike, equivalent: ArrayLike) -> tuple[float, float]:
    """Least-squares ``(B1, B2)`` of ``B_eq(φ_a) = B1 + (8/3π) ω φ_a B2`` over a curve of equivalent dampings.

    This is the equivalent linearisation of ``K = −(B1 φ̇ + B2 φ̇|φ̇|)`` for ``φ = φ_a sin ωt`` (the quadratic
    term dissipates ``(8/3π) ω φ_a B2`` times what a unit linear coefficient does). Both
    coefficients are kept non-negative (non-negative least squares): a curve that grows faster than linearly in
    φ_a, as the bilge-keel components do, would otherwise get a negative B1.

    Returns:
        ``(B1 [N m s/rad], B2 [N m s²/rad²])``.
    """
    phi = np.atleast_1d(np.asarray(amplitudes, dtype=float))
    b_eq = np.atleast_1d(np.asarray(equivalent, dtype=float))
    if phi.shape != b_eq.shape or phi.size < 2:
        raise ValueError("need at least two (amplitude, damping) pairs of equal length")
    design = np.stack([np.ones_like(phi), 8.0 / (3.0 * math.pi) * omega * phi], axis=1)
    (b1, b2), _ = nnls(design, b_eq)
    return float(b1), float(b2)


_RESTART_TOLERANCE = 1e-12
"""A call earlier than the newest stored time by more than this [s] starts a new run (the history is cleared)."""


@numba.njit(cache=True)
def tracked_roll_amplitude(phi: float, p: float, t: float, omega: float, window: float, times: np.ndarray,
                           envelopes: np.ndarray, ring: np.ndarray) -> float:
    """The roll amplitude ``φ_a = max(e)`` over the window, of :class:`RollDampingForce` (compiled, numba).

    ``e = sqrt(φ² + (p/ω)²)``; the history is a monotonic queue (envelopes decreasing from the oldest) kept in the
    ring buffer ``times``/``envelopes`` of capacity ``times.size``, ``ring = [first, count]``; appending to a full
    buffer drops its oldest entry.
    """
    capacity = times.size
    envelope = math.hypot(phi, p / omega)
    first, count = ring[0], ring[1]
    if count and t < times[(first + count - 1) % capacity] - _RESTART_TOLERANCE:
        count = 0
    if count == 0 or t > times[(first + count - 1) % capacity]:
        # Entries that a newer, larger envelope outlives can never be the window's maximum.
        while count and envelopes[(first + count - 1) % capacity] <= envelope:
            count -= 1
        if count == capacity:
            first = (first + 1) % capacity
            count -= 1
        last = (first + count) % capacity
        times[last] = t
        envelopes[last] = envelope
        count += 1
    while count and t - times[first] > window:
        first = (first + 1) % capacity
        count -= 1
    ring[0], ring[1] = first, count
    if count == 0:
        return envelope
    return max(envelope, envelopes[first])


@numba.njit(cache=True)
def roll_damping_moment(state: np.ndarray, t: float, equivalent_mode: bool, b1: float, b2: float, omega: float,
                        window: float, amplitudes: np.ndarray, equivalent: np.ndarray, times: np.ndarray,
                        envelopes: np.ndarray, ring: np.ndarray) -> float:
    """``K = −B_eq(φ_a) p`` (``equivalent_mode``, φ_a by :func:`tracked_roll_amplitude`) or ``−(B1 p + B2 p|p|)``:
    the compiled body of :meth:`RollDampingForce.force`, with :meth:`RollDampingForce.kernel_arguments`."""
    p = state[ROLL_RATE]
    if equivalent_mode:
        amplitude = tracked_roll_amplitude(state[ROLL], p, t, omega, window, times, envelopes, ring)
        return -np.interp(amplitude, amplitudes, equivalent) * p
    return -(b1 * p + b2 * p * abs(p))


class _EnvelopeHistory:
    """The amplitude tracker's ring buffer (:func:`tracked_roll_amplitude`): ``len()`` is the stored count."""

    def __init__(self, capacity: int) -> None:
        self.times = np.zeros(capacity)
        self.envelopes = np.zeros(capacity)
        self.ring = np.zeros(2, dtype=np.int64)

    def __len__(self) -> int:
        return int(self.ring[1])

    def oldest_envelope(self) -> float:
        return float(self.envelopes[self.ring[0]])

    def clear(self) -> None:
        self.ring[:] = 0


class RollDampingForce:
    """Viscous roll damping as a force model: ``[0, 0, 0, K, 0, 0]`` in the body frame, about G.

    Modes:
        ``"equivalent"``: ``K = −B_eq(φ_a) p`` with ``B_eq`` interpolated from a table over amplitude (e.g. the
            Ikeda curve) and φ_a tracked from the recent roll history (below).
        ``"quadratic"``: ``K = −(B1 p + B2 p|p|)``, the coefficients fitted to the Ikeda curve
            (:meth:`quadratic_fit`) or given by the user (:meth:`from_coefficients`).

    Amplitude tracking (mode ``"equivalent"``): each call with a time later than the last one stores the
    harmonic envelope ``e = sqrt(φ² + (p/ω)²)`` (exactly φ_a for ``φ = φ_a sin(ωt + ε)`` at the table's ω) in a
    deque of at most ``max_samples`` entries; entries older than ``window`` (default a quarter of the roll period,
    π/(2ω)) are dropped, and ``φ_a = max(e)`` over the window and the current call. The maximum over the window
    smooths the envelope of motion that is not at ω (a longer window, e.g. a full period, for irregular seas); in
    a decay it lags by up to the window, overestimating the amplitude by at most the decrement over that time
    (``e^(δ/4)`` for the default). Calls at a time earlier than the last stored one (a new run) clear the
    history. The intermediate Runge-Kutta stages are stored like the steps; they are O(h²) approximations of the
    trajectory, which is enough for an amplitude.

    Args:
        mode: ``"equivalent"`` or ``"quadratic"``.
        omega: roll frequency of the table / fit [rad/s] (needed by ``"equivalent"``).
        amplitudes, equivalent: table of ``B_eq`` [N m s/rad] against φ_a [rad] (``"equivalent"``); clamped at
            its ends.
        b1, b2: linear [N m s/rad] and quadratic [N m s²/rad²] coefficients (``"quadratic"``).
        window: amplitude window [s].
        max_samples: bound of the stored history.
    """

    name = "roll_damping"

    def __init__(self, mode: str, *, omega: float | None = None, amplitudes: ArrayLike | None = None,
                 equivalent: ArrayLike | None = None, b1: float = 0.0, b2: float = 0.0,
                 window: float | None = None, max_samples: int = 4096) -> None:
        if mode not in ("equivalent", "quadratic"):
            raise ValueError(f"roll damping mode must be 'equivalent' or 'quadratic', found {mode!r}")
        self.mode = mode
        self.b1, self.b2 = float(b1), float(b2)
        self.omega = None if omega is None else float(omega)
        if mode == "equivalent":
            if self.omega is None or not self.omega > 0.0:
                raise ValueError("mode 'equivalent' needs the roll frequency omega > 0 of its table")
            if amplitudes is None or equivalent is None:
                raise ValueError("mode 'equivalent' needs a table of amplitudes and equivalent dampings")
            amp = np.atleast_1d(np.asarray(amplitudes, dtype=float))
            eq = np.atleast_1d(np.asarray(equivalent, dtype=float))
            if amp.shape != eq.shape or amp.size < 1 or np.any(np.diff(amp) <= 0.0):
                raise ValueError("the damping table needs increasing amplitudes and one damping per amplitude")
            self.amplitudes, self.equivalent = amp, eq
            self.window = 0.5 * math.pi / self.omega if window is None else float(window)
        else:
            self.amplitudes = self.equivalent = np.zeros(0)
            self.window = 0.0 if window is None else float(window)
        if not (self.b1 >= 0.0 and self.b2 >= 0.0) or np.any(self.equivalent < 0.0):
            raise ValueError("damping coefficients must be non-negative")
        self._history = _EnvelopeHistory(max(int(max_samples), 2))

    # -- constructors ---------------------------------------------------------------------------------------

    @classmethod
    def equivalent_linear(cls, ikeda: IkedaRollDamping, omega: float, speed: float = 0.0, *,
                          amplitudes: ArrayLike | None = None, include_wave: bool = False,
                          window: float | None = None) -> RollDampingForce:
        """Mode (a): the Ikeda curve ``B_eq(φ_a)`` at ω and U, tabulated (default 0.5° to 40°, 80 points)."""
        amp = np.radians(np.linspace(0.5, 40.0, 80)) if amplitudes is None else np.asarray(amplitudes, float)
        curve = ikeda.equivalent_linear_curve(omega, amp, speed, include_wave=include_wave)
        return cls("equivalent", omega=omega, amplitudes=amp, equivalent=curve, window=window)

    @classmethod
    def quadratic_fit(cls, ikeda: IkedaRollDamping, omega: float, speed: float = 0.0, *,
                      amplitude_range: tuple[float, float] = (math.radians(2.0), math.radians(25.0)),
                      n_points: int = 24, include_wave: bool = False) -> RollDampingForce:
        """Mode (b): ``B1 + B2 p|p|`` fitted (:func:`fit_quadratic_damping`) to the Ikeda curve over a range [rad]."""
        amp = np.linspace(amplitude_range[0], amplitude_range[1], n_points)
        curve = ikeda.equivalent_linear_curve(omega, amp, speed, include_wave=include_wave)
        b1, b2 = fit_quadratic_damping(omega, amp, curve)
        return cls("quadratic", omega=omega, b1=b1, b2=b2)

    @classmethod
    def from_coefficients(cls, b1: float, b2: float = 0.0) -> RollDampingForce:
        """Mode (c): user-given linear B1 [N m s/rad] and quadratic B2 [N m s²/rad²] coefficients."""
        return cls("quadratic", b1=b1, b2=b2)

    @classmethod
    def from_decay_coefficients(cls, alpha: float, beta: float, roll_inertia: float) -> RollDampingForce:
        """Mode (c) from decay coefficients of ``φ̈ + 2α φ̇ + β φ̇|φ̇| + ω0² φ = 0``.

        ``B1 = 2α (I44 + A44)``, ``B2 = β (I44 + A44)``, with ``roll_inertia = I44 + A44`` [kg m²].
        """
        return cls("quadratic", b1=2.0 * alpha * roll_inertia, b2=beta * roll_inertia)

    # -- evaluation -----------------------------------------------------------------------------------------

    def damping_coefficient(self, amplitude: float) -> float:
        """Equivalent linear coefficient at a roll amplitude [rad] (mode ``"equivalent"``: the table; mode
        ``"quadratic"``: ``B1 + (8/3π) ω φ_a B2``, which needs ``omega``)."""
        if self.mode == "equivalent":
            return float(np.interp(amplitude, self.amplitudes, self.equivalent))
        if self.omega is None:
            raise ValueError("the equivalent coefficient of a quadratic model needs its roll frequency omega")
        return self.b1 + 8.0 / (3.0 * math.pi) * self.omega * amplitude * self.b2

    @property
    def amplitude(self) -> float:
        """The roll amplitude tracked so far [rad] (0 before the first call)."""
        return self._history.oldest_envelope() if len(self._history) else 0.0

    def reset(self) -> None:
        """Forget the roll history."""
        self._history.clear()

    def kernel_arguments(self) -> tuple:
        """The arguments of :func:`roll_damping_moment` after ``state, t`` (the compiled step passes them)."""
        history = self._history
        return (self.mode == "equivalent", self.b1, self.b2, 0.0 if self.omega is None else self.omega, self.window,
                self.amplitudes, self.equivalent, history.times, history.envelopes, history.ring)

    def force(self, state: np.ndarray, t: float) -> np.ndarray:
        """``[0, 0, 0, K, 0, 0]`` with ``K = −B(φ_a) p`` or ``−(B1 p + B2 p|p|)`` (:func:`roll_damping_moment`)."""
        out = np.zeros(6)
        out[3] = roll_damping_moment(state, float(t), *self.kernel_arguments())
        return out


def roll_damping_from_specification(specification: RollDampingSpecification, ship: Ship, *, speed: float,
                                    roll_inertia: float, roll_frequency: Callable[[], float]) -> RollDampingForce:
    """The viscous roll damping force model of a ship's roll-damping specification.

    Args:
        specification: the ship's choice (:class:`~ship_sim_ros.physics.vessel.ship.RollDampingSpecification`).
        ship: the ship (its hull, bilge keels and particulars, for the Ikeda modes).
        speed: the run's speed U [m/s] (Ikeda's speed factors).
        roll_inertia: ``I44 + A44`` [kg m²] (``critical_fraction``).
        roll_frequency: the roll natural frequency ``ω_φ`` [rad/s], called only by the modes that need it (the
            Ikeda curve is evaluated at it; ``B44 = 2ζ (I44 + A44) ω_φ``).

    Modes:
        ``ikeda_equivalent``: :meth:`RollDampingForce.equivalent_linear` of the Ikeda curve at ``ω_φ`` and U
            (the wave component left to the radiation force), tabulated over 0.5°-40°;
        ``ikeda_quadratic``: :meth:`RollDampingForce.quadratic_fit` of that curve over ``amplitude_range``;
        ``coefficients``: :meth:`RollDampingForce.from_coefficients` with ``b1``, ``b2``;
        ``critical_fraction``: ``B1 = 2 ζ (I44 + A44) ω_φ``, linear.
    """
    mode = specification.mode
    if mode == "coefficients":
        return RollDampingForce.from_coefficients(float(specification.b1), float(specification.b2))
    if mode == "critical_fraction":
        omega = roll_frequency()
        return RollDampingForce.from_coefficients(2.0 * specification.fraction * roll_inertia * omega)
    if mode == "ikeda_quadratic":
        ikeda = IkedaRollDamping.from_ship(ship)
        return RollDampingForce.quadratic_fit(ikeda, float(roll_frequency()), float(speed),
                                              amplitude_range=specification.amplitude_range)
    if mode == "ikeda_equivalent":
        ikeda = IkedaRollDamping.from_ship(ship)
        return RollDampingForce.equivalent_linear(ikeda, float(roll_frequency()), float(speed))
    raise ValueError(f"unknown roll damping mode {mode!r}")
