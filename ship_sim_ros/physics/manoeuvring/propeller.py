"""Propeller thrust of the MMG model (Yasukawa & Yoshimura 2015, §2.4), single or twin screws.

The thrust of each screw in open water (Y&Y 2015, propeller force model):

    T = ρ n² D_P⁴ K_T(J_P),    K_T(J) = k_0 + k_1 J + k_2 J²,    J_P = u (1 − w_P) / (n D_P)

and the hull sees ``X_P = (1 − t_P) Σ T`` with t_P the thrust deduction. The effective wake fraction in
manoeuvring depends on the geometric inflow angle at the propeller ``β_P = β − x'_P r'`` (MMG frame, β the drift
angle at midships, x'_P the effective longitudinal position of the propeller over L_pp), by the ``"mmg"``
(Y&Y 2015) or ``"exponential"`` (Kijima et al. 1990; Hirano 1980) wake model of
:mod:`ship_sim_ros.physics.vessel.manoeuvring_data`, where the data (:class:`PropellerParameters`) lives.

Only the first quadrant (u ≥ 0, n > 0) is modelled: a screw with n ≤ 0 gives no thrust.

Loads are returned in the REP 103 body frame about G (docs/conventions.md). Each screw's thrust acts along +x at
its hub position (x, y, z) relative to G, so it also gives a yaw moment ``N = −y T (1 − t_P)`` (twin screws with
different revolutions) and a pitch moment ``M = z T (1 − t_P)``.

The formulas are numba kernels (``njit(cache=True)``, no fastmath) on plain floats and the tuple of floats
:attr:`PropellerParameters.kernel_data` (with the wake kernels of ``vessel.manoeuvring_data``):
:func:`propeller_wake`, :func:`advance_ratio`, :func:`thrust_coefficient`, :func:`screw_thrust` and
:func:`propeller_load_kernel`. Per-call Python overhead dominated the profile of the 3-DOF manoeuvring integrator
(about 33 µs per derivative evaluation), so :class:`PropellerForce`, the rudder's slipstream
(:mod:`ship_sim_ros.physics.manoeuvring.rudder`) and the compiled 3-DOF RK4 loop of
:func:`ship_sim_ros.analysis.manoeuvres.simulate_mmg_3dof` all call these same kernels.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numba
import numpy as np

from ..common.constants import RHO_SEAWATER
from ..vessel.manoeuvring_data import PropellerParameters, wake_of_inflow_angle
from .hull_forces import (
    KINEMATICS_MIN_SPEED,
    MMGKinematics,
    mmg_kinematics,
    mmg_kinematics_kernel,
    planar_velocities,
)

__all__ = [
    "PropellerOperatingPoint",
    "thrust_coefficient",
    "advance_ratio",
    "propeller_wake",
    "screw_thrust",
    "propeller_load_kernel",
    "propeller_force_kernel",
    "PropellerForce",
]

@dataclass(frozen=True)
class PropellerOperatingPoint:
    """One evaluation of the propellers: shared wake, and per-screw advance ratio, K_T and open-water thrust.

    Attributes:
        wake: w_P.
        inflow: ``u_P = (1 − w_P) u`` [m/s].
        revolutions: n per screw [1/s].
        advance_ratio: J_P per screw (``inf`` where n ≤ 0).
        thrust_coefficient: K_T per screw (0 where n ≤ 0).
        thrust: open-water thrust T per screw [N] (before the thrust deduction).
    """

    wake: float
    inflow: float
    revolutions: np.ndarray
    advance_ratio: np.ndarray
    thrust_coefficient: np.ndarray
    thrust: np.ndarray


@numba.njit(cache=True)
def thrust_coefficient(advance: float | np.ndarray, k0: float, k1: float, k2: float) -> float | np.ndarray:
    """Open-water thrust coefficient ``K_T = k0 + k1 J + k2 J²`` (Y&Y 2015)."""
    return k0 + k1 * advance + k2 * advance**2


@numba.njit(cache=True)
def advance_ratio(u: float, wake: float, revolutions: float, diameter: float) -> float:
    """Propeller advance ratio ``J_P = u (1 − w_P) / (n D_P)`` (Y&Y 2015); ``inf`` for n ≤ 0."""
    if revolutions <= 0.0:
        return math.inf
    return u * (1.0 - wake) / (revolutions * diameter)



@numba.njit(cache=True)
def propeller_wake(beta: float, r_dash: float, propeller: tuple) -> float:
    """Effective wake fraction w_P at the MMG drift angle β and r' (``β_P = β − x'_P r'``); ``propeller`` is
    :attr:`PropellerParameters.kernel_data`."""
    return wake_of_inflow_angle(beta - propeller[6] * r_dash, propeller)


@numba.njit(cache=True)
def screw_thrust(u: float, wake: float, revolutions: float, propeller: tuple,
                 rho: float) -> tuple[float, float, float]:
    """``(J_P, K_T, T)`` of one screw at surge velocity ``u`` (MMG) and wake fraction w_P: ``(inf, 0, 0)`` for
    n ≤ 0 (:func:`advance_ratio`, :func:`thrust_coefficient`, ``T = ρ n² D_P⁴ K_T``)."""
    diameter = propeller[0]
    j = advance_ratio(u, wake, revolutions, diameter)
    if revolutions > 0.0:
        k_t = thrust_coefficient(j, propeller[1], propeller[2], propeller[3])
        return j, k_t, rho * revolutions * revolutions * diameter**4 * k_t
    return j, 0.0, 0.0


@numba.njit(cache=True)
def propeller_load_kernel(u: float, wake: float, propeller: tuple, revolutions: tuple, positions: tuple,
                          rho: float) -> tuple[float, float, float]:
    """Body-frame propeller load ``(X, M, N)`` about G: ``(1 − t_P) T`` of each screw at its hub position.

    ``u`` is the MMG surge velocity, ``wake`` w_P (:func:`propeller_wake`), ``revolutions`` n per screw and
    ``positions`` the hub positions ``(x, y, z)`` relative to G, one per screw (tuples, passed by value).
    """
    deduction = 1.0 - propeller[4]
    x = 0.0
    m = 0.0
    n = 0.0
    for i in range(len(revolutions)):
        delivered = deduction * screw_thrust(u, wake, revolutions[i], propeller, rho)[2]
        x += delivered
        m += positions[i][2] * delivered
        n -= positions[i][1] * delivered
    return x, m, n


@numba.njit(cache=True)
def propeller_force_kernel(u: float, v: float, r: float, x_g: float, length: float, propeller: tuple,
                           revolutions: tuple, positions: tuple, rho: float) -> tuple[float, float, float]:
    """:func:`propeller_load_kernel` from REP 103 body velocities ``u, v, r`` at G."""
    kin = mmg_kinematics_kernel(u, v, r, x_g, length, KINEMATICS_MIN_SPEED)
    wake = propeller_wake(kin[4], kin[6], propeller)
    return propeller_load_kernel(kin[0], wake, propeller, revolutions, positions, rho)


class PropellerForce:
    """MMG propeller thrust as a ship_sim_ros force model (body frame, about G).

    ``force`` is the compiled :func:`propeller_force_kernel` (numba; see the module docstring), with
    :meth:`kernel_arguments`.

    Args:
        parameters: propeller data, shared by every screw.
        length: L_pp [m] (for r' = r L/U).
        x_g: G forward of midships [m].
        rho: water density [kg/m³].
        revolutions: n [1/s], one value for all screws or one per screw; settable later (:attr:`revolutions`).
        positions: hub positions (x, y, z) relative to G in the body frame [m], one per screw; default one screw on
            the centreline at G's height. Two entries make a twin-screw ship.
    """

    name = "propeller"

    def __init__(self, parameters: PropellerParameters, length: float, x_g: float = 0.0, rho: float = RHO_SEAWATER,
                 revolutions: float | Sequence[float] = 0.0,
                 positions: Sequence[Sequence[float]] | None = None) -> None:
        self.parameters = parameters
        self.length = float(length)
        self.x_g = float(x_g)
        self.rho = float(rho)
        self.positions = np.atleast_2d(np.asarray(positions if positions is not None else [(0.0, 0.0, 0.0)], float))
        if self.positions.shape[1] != 3:
            raise ValueError(f"propeller positions must be (x, y, z) triples, found shape {self.positions.shape}")
        self._revolutions = np.zeros(self.count)
        self.revolutions = revolutions

    @property
    def count(self) -> int:
        """Number of screws."""
        return self.positions.shape[0]

    @property
    def revolutions(self) -> np.ndarray:
        """Propeller revolutions n per screw [1/s]; set with one number (all screws) or one per screw."""
        return self._revolutions.copy()

    @revolutions.setter
    def revolutions(self, value: float | Sequence[float]) -> None:
        values = np.broadcast_to(np.asarray(value, float), (self.count,)).copy()
        if not np.all(np.isfinite(values)):
            raise ValueError(f"propeller revolutions must be finite, found {value}")
        self._revolutions = values
        self._revolutions_data = tuple(values.tolist())

    def operating_point(self, state: np.ndarray) -> PropellerOperatingPoint:
        """Wake, advance ratio, K_T and open-water thrust of every screw at a 12-state."""
        kin = mmg_kinematics(*planar_velocities(state), self.x_g, self.length)
        return self.operating_point_from_kinematics(kin)

    def operating_point_from_kinematics(self, kin: MMGKinematics) -> PropellerOperatingPoint:
        """As :meth:`operating_point`, from MMG midship kinematics."""
        p = self.parameters.kernel_data
        wake = propeller_wake(float(kin.beta), float(kin.r_dash), p)
        inflow = (1.0 - wake) * kin.u
        points = [screw_thrust(float(kin.u), wake, n, p, self.rho) for n in self._revolutions_data]
        advance, k_t, thrust = (np.array([point[k] for point in points], dtype=float) for k in range(3))
        return PropellerOperatingPoint(wake, inflow, self._revolutions.copy(), advance, k_t, thrust)

    def kernel_arguments(self) -> tuple:
        """``(propeller, revolutions, positions, rho)`` of :func:`propeller_load_kernel` (the compiled integrators
        pass them), as tuples of floats."""
        positions = tuple(tuple(row) for row in np.asarray(self.positions, dtype=float).tolist())
        return self.parameters.kernel_data, self._revolutions_data, positions, self.rho

    def force(self, state: np.ndarray, t: float) -> np.ndarray:
        if not self._revolutions_data:
            return np.zeros(6)
        x, m, n = propeller_force_kernel(*planar_velocities(state), self.x_g, self.length,
                                         *self.kernel_arguments())
        out = np.zeros(6)
        out[0] = x
        out[4] = m
        out[5] = n
        return out
