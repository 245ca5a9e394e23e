"""The MMG manoeuvring data of a ship (Yasukawa & Yoshimura 2015, "Y&Y"): hull coefficients, propeller and rudder.

Typed, frozen specifications that ``ship_sim_ros.io.ship_file`` builds and the force models of
:mod:`ship_sim_ros.physics.manoeuvring` take: :class:`MMGHullCoefficients` (the non-dimensional hull forces),
:class:`PropellerParameters` (open-water curve, wake and thrust deduction) and :class:`RudderParameters` (rudder
and hull-rudder interaction), with the steering-gear defaults. Each carries its values as a tuple of floats
(``kernel_data``), the form the compiled kernels take.

The effective wake fraction in manoeuvring, which :meth:`PropellerParameters.wake` evaluates, depends on the
geometric inflow angle at the propeller ``β_P = β − x'_P r'`` (MMG frame). Two wake models:

* ``"mmg"`` (Y&Y 2015): ``(1 − w_P)/(1 − w_P0) = 1 + [1 − exp(−C_1 |β_P|)] (C_2 − 1)``, with C_2 taking
  the value ``C2_plus`` for β_P > 0 and ``C2_minus`` for β_P < 0 (:func:`wake_fraction_mmg`);
* ``"exponential"`` (the earlier MMG form, e.g. Kijima et al. 1990; Hirano 1980): ``w_P = w_P0 exp(−4 β_P²)``
  (the coefficient 4 is ``exponential_coefficient``; :func:`wake_fraction_exponential`).

These are numba kernels (``njit(cache=True)``, no fastmath) that the propeller and rudder kernels call too.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, fields

import numba

__all__ = [
    "MMGHullCoefficients",
    "WAKE_MODELS",
    "PropellerParameters",
    "wake_fraction_mmg",
    "wake_fraction_exponential",
    "wake_of_inflow_angle",
    "DEFAULT_MAX_RUDDER_ANGLE",
    "DEFAULT_MAX_RUDDER_RATE",
    "RudderParameters",
]


@dataclass(frozen=True)
class MMGHullCoefficients:
    """Non-dimensional MMG hull coefficients, in the MMG frame (Y&Y 2015, hull force model; its notation).

    Forces are made non-dimensional with ``½ρ L d U²`` and the yaw moment with ``½ρ L² d U²``; ``v' = v_m/U`` and
    ``r' = r L/U`` with ``v_m`` the lateral velocity at midships and ``U = sqrt(u² + v_m²)``:

        X'_H = −R'_0 + X'_vv v'² + X'_vr v'r' + X'_rr r'² + X'_vvvv v'⁴
        Y'_H = Y'_v v' + Y'_r r' + Y'_vvv v'³ + Y'_vvr v'²r' + Y'_vrr v'r'² + Y'_rrr r'³
               + Y'_v|v| v'|v'| + Y'_r|r| r'|r'|
        N'_H = N'_v v' + N'_r r' + N'_vvv v'³ + N'_vvr v'²r' + N'_vrr v'r'² + N'_rrr r'³
               + N'_v|v| v'|v'| + N'_r|r| r'|r'|

    The modulus terms (``Y_vav`` = Y'_v|v| etc.) are not in Y&Y; they carry the Kijima et al. (1990) regression
    (``physics.manoeuvring.hull_forces.kijima_hull_coefficients``) and are zero for captive-test data in the Y&Y
    form.

    Added masses ``m_x, m_y`` are non-dimensional with ``½ρ L² d`` and ``J_z`` with ``½ρ L⁴ d``; they act at
    midships (Y&Y 2015, equations of motion).
    """

    R0: float = 0.0
    X_vv: float = 0.0
    X_vr: float = 0.0
    X_rr: float = 0.0
    X_vvvv: float = 0.0
    Y_v: float = 0.0
    Y_r: float = 0.0
    Y_vvv: float = 0.0
    Y_vvr: float = 0.0
    Y_vrr: float = 0.0
    Y_rrr: float = 0.0
    Y_vav: float = 0.0
    Y_rar: float = 0.0
    N_v: float = 0.0
    N_r: float = 0.0
    N_vvv: float = 0.0
    N_vvr: float = 0.0
    N_vrr: float = 0.0
    N_rrr: float = 0.0
    N_vav: float = 0.0
    N_rar: float = 0.0
    m_x: float = 0.0
    m_y: float = 0.0
    J_z: float = 0.0

    def __post_init__(self) -> None:
        object.__setattr__(self, "_kernel_data", tuple(float(getattr(self, f.name)) for f in fields(self)))

    @property
    def kernel_data(self) -> tuple[float, ...]:
        """The coefficients as a tuple of floats in field order (R0, X_vv, …, N_rar, m_x, m_y, J_z), the form
        ``hull_forces_kernel`` takes (a tuple rather than an array: compiled code passes it by value, with
        none of the reference counting an array costs on every call)."""
        return self._kernel_data

    @classmethod
    def from_mapping(cls, mapping: Mapping[str, float]) -> MMGHullCoefficients:
        """Build from a mapping keyed by the field names (for example a YAML ``hull:`` block); unknown keys fail."""
        names = {f.name for f in fields(cls)}
        unknown = sorted(set(mapping) - names)
        if unknown:
            raise ValueError(f"unknown MMG hull coefficient(s) {unknown}; expected some of {sorted(names)}")
        return cls(**{k: float(v) for k, v in mapping.items()})


WAKE_MODELS = ("mmg", "exponential")
"""Wake models by their code in :attr:`PropellerParameters.kernel_data` (index 7): 0 ``"mmg"``, 1 ``"exponential"``."""


@dataclass(frozen=True)
class PropellerParameters:
    """MMG propeller data (Y&Y 2015 notation).

    Attributes:
        diameter: D_P [m].
        k0, k1, k2: open-water thrust polynomial ``K_T = k0 + k1 J + k2 J²``.
        thrust_deduction: t_P.
        wake_fraction: w_P0, the effective wake fraction in straight ahead motion.
        x_P: effective longitudinal coordinate of the propeller over L_pp, for β_P (non-dimensional, aft < 0).
        wake_model: ``"mmg"`` (C_1, C_2 of Y&Y 2015) or ``"exponential"`` (``w_P0 exp(−a β_P²)``).
        C1, C2_plus, C2_minus: coefficients of the ``"mmg"`` wake model (C2_plus for β_P > 0).
        exponential_coefficient: ``a`` of the ``"exponential"`` wake model (4 in Kijima et al. 1990).
    """

    diameter: float
    k0: float
    k1: float
    k2: float
    thrust_deduction: float
    wake_fraction: float
    x_P: float = -0.5
    wake_model: str = "mmg"
    C1: float = 2.0
    C2_plus: float = 1.6
    C2_minus: float = 1.1
    exponential_coefficient: float = 4.0

    def __post_init__(self) -> None:
        if self.diameter <= 0:
            raise ValueError(f"propeller diameter must be positive, found {self.diameter}")
        if self.wake_model not in WAKE_MODELS:
            raise ValueError(f"wake_model must be 'mmg' or 'exponential', found '{self.wake_model}'")
        values = (self.diameter, self.k0, self.k1, self.k2, self.thrust_deduction, self.wake_fraction, self.x_P,
                  WAKE_MODELS.index(self.wake_model), self.C1, self.C2_plus, self.C2_minus,
                  self.exponential_coefficient)
        object.__setattr__(self, "_kernel_data", tuple(float(value) for value in values))

    @property
    def kernel_data(self) -> tuple[float, ...]:
        """The parameters as the kernels take them, a tuple of floats ``(D_P, k0, k1, k2, t_P, w_P0, x_P, wake model
        code`` (index in :data:`WAKE_MODELS`) ``, C1, C2_plus, C2_minus, exponential_coefficient)``."""
        return self._kernel_data

    def wake(self, beta_p: float) -> float:
        """Effective wake fraction w_P at the inflow angle ``beta_p`` with this parameter set's model."""
        return wake_of_inflow_angle(float(beta_p), self.kernel_data)


@numba.njit(cache=True)
def wake_fraction_mmg(beta_p: float, w_p0: float, c1: float, c2_plus: float, c2_minus: float) -> float:
    """Wake fraction in manoeuvring, Y&Y 2015: ``1 − w_P = (1 − w_P0)(1 + [1 − e^{−C1|β_P|}](C2 − 1))``.

    ``C2 = c2_plus`` for ``β_P > 0`` and ``c2_minus`` otherwise (β_P in the MMG frame, radians).
    """
    c2 = c2_plus if beta_p > 0.0 else c2_minus
    return 1.0 - (1.0 - w_p0) * (1.0 + (1.0 - math.exp(-c1 * abs(beta_p))) * (c2 - 1.0))


@numba.njit(cache=True)
def wake_fraction_exponential(beta_p: float, w_p0: float, coefficient: float = 4.0) -> float:
    """Wake fraction ``w_P = w_P0 exp(−a β_P²)``, a = 4 (Kijima et al. 1990; Hirano 1980)."""
    return w_p0 * math.exp(-coefficient * beta_p * beta_p)


@numba.njit(cache=True)
def wake_of_inflow_angle(beta_p: float, p: tuple) -> float:
    """w_P at the inflow angle β_P by the wake model coded in ``p`` (:attr:`PropellerParameters.kernel_data`)."""
    if p[7] == 0.0:
        return wake_fraction_mmg(beta_p, p[5], p[8], p[9], p[10])
    return wake_fraction_exponential(beta_p, p[5], p[11])


DEFAULT_MAX_RUDDER_ANGLE = math.radians(35.0)
"""Rudder angle limit [rad] (IMO MSC.137(76) turning test: maximum rudder angle 35°)."""

DEFAULT_MAX_RUDDER_RATE = math.radians(2.32)
"""Steering-gear rate [rad/s]: 2.32°/s full scale (SOLAS II-1/29: 35° to 30° the other side in 28 s; SIMMAN 2008)."""


@dataclass(frozen=True)
class RudderParameters:
    """MMG rudder and hull-rudder interaction data (Y&Y 2015 notation).

    Attributes:
        area: movable rudder area A_R per rudder [m²].
        span: rudder span H_R [m] (η = D_P/H_R).
        x_R: longitudinal position of the rudder over L_pp, from midships (≈ −0.5).
        lift_gradient: f_α [1/rad].
        epsilon: ε = (1 − w_R)/(1 − w_P).
        kappa: κ, the slipstream correction in u_R.
        gamma_plus: γ_R for β_R > 0.
        gamma_minus: γ_R for β_R < 0.
        l_R: effective longitudinal coordinate ℓ'_R of the rudder for β_R (over L_pp).
        t_R: steering resistance deduction.
        a_H: rudder force increase factor (force induced on the hull).
        x_H: longitudinal coordinate of that induced force over L_pp.
        height: z of the rudder's centre of effort above G, body frame [m] (negative below G).
        lateral_offsets: y of each rudder, body frame (port positive) [m]; two entries make twin rudders.
    """

    area: float
    span: float
    x_R: float
    lift_gradient: float
    epsilon: float
    kappa: float
    gamma_plus: float
    gamma_minus: float
    l_R: float
    t_R: float
    a_H: float
    x_H: float
    height: float = 0.0
    lateral_offsets: tuple[float, ...] = (0.0,)

    def __post_init__(self) -> None:
        if self.area <= 0 or self.span <= 0:
            raise ValueError(f"rudder area and span must be positive, found {self.area}, {self.span}")
        if not self.lateral_offsets:
            raise ValueError("at least one rudder is needed")
        values = (self.area, self.span, self.x_R, self.lift_gradient, self.epsilon, self.kappa, self.gamma_plus,
                  self.gamma_minus, self.l_R, self.t_R, self.a_H, self.x_H, self.height)
        object.__setattr__(self, "_kernel_data", tuple(float(value) for value in values))
        object.__setattr__(self, "_offsets_data", tuple(float(value) for value in self.lateral_offsets))

    @property
    def kernel_data(self) -> tuple[float, ...]:
        """The parameters as the kernels take them, a tuple of floats ``(A_R, H_R, x_R, f_α, ε, κ, γ_R⁺, γ_R⁻, ℓ'_R,
        t_R, a_H, x_H, height)`` (the field order)."""
        return self._kernel_data

    @property
    def offsets_data(self) -> tuple[float, ...]:
        """:attr:`lateral_offsets` as a tuple of floats."""
        return self._offsets_data
