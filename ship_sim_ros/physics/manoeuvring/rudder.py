"""Rudder normal force of the MMG model (Yasukawa & Yoshimura 2015, §2.5; Kijima et al. 1990) and the steering gear.

Rudder angle convention: positive δ deflects the trailing edge to starboard and turns the ship to starboard (under
REP 103 the yaw rate becomes negative); see :data:`.hull_forces.RUDDER_ANGLE_CONVENTION`.

In the MMG frame at midships (Y&Y 2015, rudder force model):

    F_N = ½ ρ A_R U_R² f_α sin α_R,          α_R = δ − atan(v_R / u_R),     U_R² = u_R² + v_R²
    X_R = −(1 − t_R) F_N sin δ,              Y_R = −(1 + a_H) F_N cos δ,    N_R = −(x_R + a_H x_H) F_N cos δ

with the effective inflow to the rudder, in the propeller slipstream (ε, κ, η = D_P/H_R):

    u_R = ε u_P sqrt( η [1 + κ (sqrt(1 + 8 K_T/(π J_P²)) − 1)]² + (1 − η) ),     u_P = (1 − w_P) u
    v_R = U γ_R β_R,    β_R = β − ℓ'_R r',    γ_R = γ_R⁻ (β_R < 0) or γ_R⁺ (β_R > 0).

Written as ``u_P sqrt(1 + 8K_T/(πJ²)) = sqrt(u_P² + 8 K_T n² D_P²/π)`` the inflow stays finite at J = 0 (bollard).
``f_α`` is the lift gradient of the rudder; :func:`fujii_lift_gradient` gives Fujii's ``6.13 Λ/(Λ + 2.25)``.

Twin rudders are superposed: each rudder has the same data and angle, sits in the slipstream of the propeller of
the same index (or of the only propeller), and adds the yaw moment of its drag at its lateral offset,
``N = −y_i X_R,i`` (body frame). Port/starboard inflow asymmetry of twin-rudder ships (e.g. Khanfir et al. 2011)
is not modelled. The roll moment is ``K = −z_R Y_rudder − z_H Y_induced`` (Koskinen 2012, §4.2): the rudder's own
lateral force ``−F_N cos δ`` acts at the rudder's centre of effort z_R, the force it induces on the hull
``−a_H F_N cos δ`` at ``hull_force_height`` (z_R when not given, which is the thesis's single-lever form).

The formulas and the steering gear are numba kernels (``njit(cache=True)``, no fastmath) on plain floats and the
tuples of floats :attr:`RudderParameters.kernel_data` and :attr:`PropellerParameters.kernel_data`:
:func:`rudder_inflow_kernel`, :func:`rudder_forces_kernel`, :func:`rudder_load_kernel` and
:func:`steering_gear_step`. Per-call Python overhead dominated the profile of the 3-DOF manoeuvring integrator
(about 33 µs per derivative evaluation), so :class:`RudderForce`, :class:`RudderActuator` and the compiled 3-DOF
RK4 loop of :func:`ship_sim_ros.analysis.manoeuvres.simulate_mmg_3dof` call these same kernels.
"""

from __future__ import annotations

import math

import numba
import numpy as np

from ..common.constants import RHO_SEAWATER
from ..vessel.manoeuvring_data import DEFAULT_MAX_RUDDER_ANGLE, DEFAULT_MAX_RUDDER_RATE, RudderParameters
from .hull_forces import (
    KINEMATICS_MIN_SPEED,
    MMGKinematics,
    lateral_force_heel,
    midship_to_g,
    mmg_kinematics_kernel,
    planar_load,
    planar_mmg_to_body,
    planar_velocities,
)
from .propeller import PropellerForce, propeller_wake, screw_thrust

__all__ = [
    "RudderActuator",
    "fujii_lift_gradient",
    "rudder_inflow",
    "rudder_inflow_kernel",
    "rudder_forces_mmg",
    "rudder_forces_kernel",
    "rudder_load_kernel",
    "rudder_force_kernel",
    "steering_gear_step",
    "RudderForce",
]


def fujii_lift_gradient(aspect_ratio: float) -> float:
    """Rudder normal-force gradient ``f_α = 6.13 Λ/(Λ + 2.25)`` [1/rad] for aspect ratio Λ.

    Fujii, H. & Tsuda, T. (1961), "Experimental researches on rudder performance (2)", J. Zosen Kiokai 110; the
    usual MMG estimate where f_α was not measured (KVLCC2's measured 2.747 corresponds to Λ ≈ 1.8).
    """
    return 6.13 * aspect_ratio / (aspect_ratio + 2.25)


@numba.njit(cache=True)
def rudder_inflow_kernel(u: float, speed: float, beta: float, r_dash: float, rudder: tuple, wake: float,
                         thrust_coefficient: float, revolutions: float,
                         propeller_diameter: float) -> tuple[float, float]:
    """Compiled :func:`rudder_inflow` from the MMG kinematics ``u, U, β, r'``; ``rudder`` is
    :attr:`RudderParameters.kernel_data`."""
    span, epsilon, kappa = rudder[1], rudder[4], rudder[5]
    gamma_plus, gamma_minus, l_r = rudder[6], rudder[7], rudder[8]
    u_p = (1.0 - wake) * u
    eta = propeller_diameter / span
    if revolutions > 0.0 and thrust_coefficient > 0.0:
        jet = math.sqrt(u_p * u_p + 8.0 * thrust_coefficient * (revolutions * propeller_diameter) ** 2 / math.pi)
        slip = u_p + kappa * (jet - u_p)
    else:
        slip = u_p
    u_r = epsilon * math.sqrt(eta * slip * slip + (1.0 - eta) * u_p * u_p)
    beta_r = beta - l_r * r_dash
    gamma = gamma_minus if beta_r < 0.0 else gamma_plus
    return u_r, speed * gamma * beta_r


def rudder_inflow(kin: MMGKinematics, parameters: RudderParameters, wake: float, thrust_coefficient: float,
                  revolutions: float, propeller_diameter: float) -> tuple[float, float]:
    """Effective rudder inflow ``(u_R, v_R)`` in the MMG frame [m/s] (Y&Y 2015; :func:`rudder_inflow_kernel`).

    With n ≤ 0 (or a negative K_T) there is no slipstream and ``u_R = ε u_P``.
    """
    return rudder_inflow_kernel(float(kin.u), float(kin.U), float(kin.beta), float(kin.r_dash),
                                parameters.kernel_data, float(wake), float(thrust_coefficient), float(revolutions),
                                float(propeller_diameter))


@numba.njit(cache=True)
def rudder_forces_kernel(angle: float, u_r: float, v_r: float, rudder: tuple, length: float,
                         rho: float) -> tuple[float, float, float, float]:
    """Compiled :func:`rudder_forces_mmg`; ``rudder`` is :attr:`RudderParameters.kernel_data`."""
    area, x_rudder, lift_gradient = rudder[0], rudder[2], rudder[3]
    t_r, a_h, x_h = rudder[9], rudder[10], rudder[11]
    alpha = angle - math.atan2(v_r, u_r)
    normal = 0.5 * rho * area * (u_r * u_r + v_r * v_r) * lift_gradient * math.sin(alpha)
    cos_d, sin_d = math.cos(angle), math.sin(angle)
    x_r = -(1.0 - t_r) * normal * sin_d
    y_r = -(1.0 + a_h) * normal * cos_d
    n_r = -(x_rudder + a_h * x_h) * length * normal * cos_d
    return normal, x_r, y_r, n_r


def rudder_forces_mmg(angle: float, u_r: float, v_r: float, parameters: RudderParameters, length: float,
                      rho: float) -> tuple[float, float, float, float]:
    """``(F_N, X_R, Y_R, N_R)`` of one rudder in the MMG frame at midships (Y&Y 2015; :func:`rudder_forces_kernel`)."""
    return rudder_forces_kernel(float(angle), float(u_r), float(v_r), parameters.kernel_data, float(length),
                                float(rho))


@numba.njit(cache=True)
def rudder_load_kernel(kin: tuple, angle: float, wake: float, rudder: tuple, offsets: tuple, hull_force_height: float,
                       x_g: float, length: float, rho: float, has_propeller: bool, propeller: tuple,
                       revolutions: tuple) -> tuple[float, float, float, float]:
    """Body-frame load ``(X, Y, K, N)`` about G of all rudders at angle δ, the compiled body of
    :meth:`RudderForce.force` (see there).

    ``kin`` is :func:`~.hull_forces.mmg_kinematics_kernel`'s tuple, ``wake`` the propeller's
    w_P (:func:`~.propeller.propeller_wake`; ignored without a propeller), and the arguments
    from ``rudder`` on are :meth:`RudderForce.kernel_arguments`: rudder i sits in the slipstream of screw i when
    there are as many screws as rudders, else of screw 0.
    """
    u, _, _, speed, beta, _, r_dash = kin
    if speed <= 0.0 and not has_propeller:
        return 0.0, 0.0, 0.0, 0.0
    a_h, height = rudder[10], rudder[12]
    n_rudders = len(offsets)
    if has_propeller:
        diameter = propeller[0]
    else:
        wake, diameter = 0.0, 1.0
    x_sum = 0.0
    y_sum = 0.0
    k_sum = 0.0
    n_sum = 0.0
    for i in range(n_rudders):
        k_t, n = 0.0, 0.0
        if has_propeller:
            j = i if len(revolutions) == n_rudders else 0
            n = revolutions[j]
            k_t = screw_thrust(u, wake, n, propeller, rho)[1]
        u_r, v_r = rudder_inflow_kernel(u, speed, beta, r_dash, rudder, wake, k_t, n, diameter)
        _, x_r, y_r, n_r = rudder_forces_kernel(angle, u_r, v_r, rudder, length, rho)
        x, y, n_mid = planar_mmg_to_body(x_r, y_r, n_r)
        y_rudder = y / (1.0 + a_h)
        x_sum += x
        y_sum += y
        k_sum += lateral_force_heel(height, y_rudder) + lateral_force_heel(hull_force_height, y - y_rudder)
        n_sum += midship_to_g(n_mid, y, x_g) - offsets[i] * x
    return x_sum, y_sum, k_sum, n_sum


@numba.njit(cache=True)
def rudder_force_kernel(u: float, v: float, r: float, angle: float, rudder: tuple, offsets: tuple,
                        hull_force_height: float, x_g: float, length: float, rho: float, has_propeller: bool,
                        propeller: tuple, revolutions: tuple) -> tuple[float, float, float, float]:
    """:func:`rudder_load_kernel` from REP 103 body velocities ``u, v, r`` at G (the wake from the kinematics)."""
    kin = mmg_kinematics_kernel(u, v, r, x_g, length, KINEMATICS_MIN_SPEED)
    wake = propeller_wake(kin[4], kin[6], propeller) if has_propeller else 0.0
    return rudder_load_kernel(kin, angle, wake, rudder, offsets, hull_force_height, x_g, length, rho, has_propeller,
                              propeller, revolutions)


@numba.njit(cache=True)
def steering_gear_step(angle: float, command: float, dt: float, max_angle: float, max_rate: float,
                       rate_limited: bool) -> float:
    """The steering gear over one step: move ``angle`` towards ``command`` clipped to ±max_angle by at most
    ``max_rate·dt`` (``rate_limited`` False: all the way); the new angle. ``min``/``max`` written out as
    Python's builtins evaluate them."""
    low = -max_angle
    target = low if low > command else command
    target = max_angle if max_angle < target else target
    step = target - angle
    if rate_limited:
        limit = max_rate * dt
        low = -limit
        step = low if low > step else step
        step = limit if limit < step else step
    return angle + step


class RudderActuator:
    """Steering gear: saturation and rate limit, stepped with the simulation time step.

    Args:
        max_angle: saturation |δ| ≤ max_angle [rad] (default 35°).
        max_rate: |δ̇| ≤ max_rate [rad/s] (default 2.32°/s full scale; scale by sqrt(λ) for a model); ``None`` moves
            to the command in one step.
        angle: initial rudder angle [rad].
    """

    def __init__(self, max_angle: float = DEFAULT_MAX_RUDDER_ANGLE, max_rate: float | None = DEFAULT_MAX_RUDDER_RATE,
                 angle: float = 0.0) -> None:
        if not max_angle > 0:
            raise ValueError(f"max_angle must be positive, found {max_angle}")
        if max_rate is not None and not max_rate > 0:
            raise ValueError(f"max_rate must be positive or None, found {max_rate}")
        self.max_angle = float(max_angle)
        self.max_rate = None if max_rate is None else float(max_rate)
        self.angle = float(np.clip(angle, -self.max_angle, self.max_angle))

    def update(self, command: float, dt: float) -> float:
        """Move towards ``command`` (clipped to ±max_angle) by at most ``max_rate·dt``; return the new angle
        (:func:`steering_gear_step`)."""
        if dt < 0:
            raise ValueError(f"time step must be non-negative, found {dt}")
        rate_limited = self.max_rate is not None
        self.angle = steering_gear_step(self.angle, float(command), float(dt), self.max_angle,
                                        self.max_rate if rate_limited else 0.0, rate_limited)
        return self.angle


class RudderForce:
    """MMG rudder forces as a ship_sim_ros force model, reading the actuator's current angle.

    The rudder is moved by :meth:`before_step`, which ``Simulation`` calls once per time step before the RK4
    stages: the actuator moves towards :attr:`command` (set by a controller, an autopilot or a ROS topic) by at
    most its rate limit, and the angle is then held over the step. ``force`` is the compiled
    :func:`rudder_force_kernel` (numba; see the module docstring), with :meth:`kernel_arguments`.

    Args:
        parameters: rudder data (one set for every rudder).
        actuator: the steering gear whose ``angle`` is used.
        propeller: the propellers whose slipstream the rudders sit in (``None``: no slipstream, w_P = 0).
        length: L_pp [m].
        x_g: G forward of midships [m].
        rho: water density [kg/m³].
        hull_force_height: z above G of the hull force the rudder induces (a_H part) [m]; default the rudder height.
    """

    name = "rudder"

    def __init__(self, parameters: RudderParameters, actuator: RudderActuator, propeller: PropellerForce | None,
                 length: float, x_g: float = 0.0, rho: float = RHO_SEAWATER,
                 hull_force_height: float | None = None) -> None:
        self.parameters = parameters
        self.actuator = actuator
        self.propeller = propeller
        self.length = float(length)
        self.x_g = float(x_g)
        self.rho = float(rho)
        self.hull_force_height = parameters.height if hull_force_height is None else float(hull_force_height)
        self.command = self.actuator.angle

    @property
    def angle(self) -> float:
        """The actuator's current rudder angle [rad]."""
        return self.actuator.angle

    def before_step(self, state: np.ndarray, t: float, dt: float) -> None:
        """Move the rudder towards :attr:`command` over the coming step (saturation and rate limit)."""
        if not math.isfinite(self.command):
            raise ValueError(f"rudder command must be finite, found {self.command}")
        self.actuator.update(self.command, dt)

    def signals(self) -> dict[str, float]:
        """The rudder angle and command [rad], for logs."""
        return {"rudder_angle": self.actuator.angle, "rudder_command": float(self.command)}

    def kernel_arguments(self) -> tuple:
        """The arguments of :func:`rudder_load_kernel` after ``kin, angle, wake`` (the compiled integrators pass
        them): rudder data, lateral offsets, ``hull_force_height``, x_G, L, ρ, and the propeller's data."""
        p = self.parameters
        if self.propeller is None:
            has_propeller, propeller, revolutions = False, _NO_PROPELLER, _NO_REVOLUTIONS
        else:
            has_propeller = True
            propeller, revolutions = self.propeller.parameters.kernel_data, self.propeller._revolutions_data
        return (p.kernel_data, p.offsets_data, self.hull_force_height, self.x_g, self.length, self.rho,
                has_propeller, propeller, revolutions)

    def force(self, state: np.ndarray, t: float) -> np.ndarray:
        x, y, k, n = rudder_force_kernel(*planar_velocities(state), float(self.actuator.angle),
                                         *self.kernel_arguments())
        return planar_load(x, y, k, n)


_NO_PROPELLER = (1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0)
_NO_REVOLUTIONS = (0.0,)
