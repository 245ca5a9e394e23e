"""The equation of motion: rigid-body kinetics at G, a sum of named force models, blocked DOFs and RK4.

Newton-Euler equations in the body frame at G (Koskinen 2012, eqs. 1-2 and 13; Fossen 2011, eq. 3.46):

    M ν̇ + C_RB(ν) ν = Σ_k F_k(x, t),      C_RB(ν) ν = [m ω × v,  ω × (I_G ω)],

with ``M`` the rigid-body mass matrix of eq. 2 (plus the infinite-frequency added mass once radiation is
modelled), ``ν = [u, v, w, p, q, r]`` and each ``F_k`` a named force model mapping (state, t) to a body-frame
6-vector about G. The kinematics ``η̇ = J(η) ν`` are those of :mod:`.kinematics`.

Blocked degrees of freedom keep their body velocity constant (ν̇_j = 0): surge held at the ship's speed is the
thesis's approach (§4.3.2); any other DOF can be blocked too. The free accelerations solve the reduced system
``M_ff ν̇_f = (F − C ν)_f``.
"""

from __future__ import annotations

import copy
import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from typing import Protocol, runtime_checkable

import numba
import numpy as np

from ..common.constants import GRAVITY
from ..common.kinematics import DOF_NAMES, PITCH, ROLL, STATE_SIZE, VELOCITY, YAW, euler_rates, rotation_matrix

__all__ = [
    "ForceModel",
    "HistoryForceModel",
    "StepHook",
    "SignalSource",
    "Gravity",
    "ShipDynamics",
    "Simulation",
    "SimulationResult",
    "SimulationDiverged",
    "dof_indices",
]


class ForceModel(Protocol):
    """A force model: a name and a map from (state, time) to a body-frame ``[X, Y, Z, K, M, N]`` about G.

    A force model may also have the optional hooks of :class:`HistoryForceModel`, :class:`StepHook` and
    :class:`SignalSource`, which :class:`Simulation` calls on the models that have them.
    """

    name: str

    def force(self, state: np.ndarray, t: float) -> np.ndarray: ...


@runtime_checkable
class HistoryForceModel(Protocol):
    """A force model with a history (the radiation memory): started from the initial state, told every step."""

    def reset(self, state: np.ndarray, t: float) -> None:
        """Start the history at ``state`` and time ``t`` (the simulation's start)."""

    def advance(self, state: np.ndarray, t: float) -> None:
        """Record the accepted step that ended at ``state``, ``t``."""


@runtime_checkable
class StepHook(Protocol):
    """Called once per step before the RK4 stages (a controller, or an actuator such as the steering gear), so that
    the loads are piecewise constant over the step."""

    def before_step(self, state: np.ndarray, t: float, dt: float) -> None:
        """Act on the state at the step's start ``t``, for a step of ``dt``."""


@runtime_checkable
class SignalSource(Protocol):
    """A force model with named scalar signals to record (the rudder angle and command)."""

    def signals(self) -> dict[str, float]:
        """The signals, held over the last step, by name."""


class SimulationDiverged(RuntimeError):
    """The integration produced a non-finite state or left the range where the model is defined."""


class Gravity:
    """Weight ``m g`` acting at G, in the body frame: ``R^T [0, 0, −m g]``."""

    name = "gravity"

    def __init__(self, mass: float, g: float = GRAVITY) -> None:
        self.weight = mass * g

    def force(self, state: np.ndarray, t: float) -> np.ndarray:
        return gravity_load(state, self.weight)


@numba.njit(cache=True)
def gravity_load(state: np.ndarray, weight: float) -> np.ndarray:
    """``R^T [0, 0, −W]`` of :class:`Gravity` (compiled, numba)."""
    phi, theta = state[ROLL], state[PITCH]
    ct = math.cos(theta)
    # Third row of R = Rz Ry Rx is [−sin θ, cos θ sin φ, cos θ cos φ].
    out = np.zeros(6)
    out[0] = weight * math.sin(theta)
    out[1] = -weight * ct * math.sin(phi)
    out[2] = -weight * ct * math.cos(phi)
    return out


def dof_indices(names: Iterable[str]) -> list[int]:
    """Indices 0..5 of DOF names (surge, sway, heave, roll, pitch, yaw)."""
    out = []
    for name in names:
        if name not in DOF_NAMES:
            raise ValueError(f"unknown degree of freedom '{name}'; expected one of {', '.join(DOF_NAMES)}")
        out.append(DOF_NAMES.index(name))
    return out


@numba.njit(cache=True)
def _coriolis(nu: np.ndarray, mass: float, inertia: np.ndarray) -> np.ndarray:
    """``C_RB(ν) ν = [m ω × v, ω × (I_G ω)]`` (Fossen 2011, eq. 3.57)."""
    u, v, w, p, q, r = nu[0], nu[1], nu[2], nu[3], nu[4], nu[5]
    ix = inertia[0, 0] * p + inertia[0, 1] * q + inertia[0, 2] * r
    iy = inertia[1, 0] * p + inertia[1, 1] * q + inertia[1, 2] * r
    iz = inertia[2, 0] * p + inertia[2, 1] * q + inertia[2, 2] * r
    return np.array([mass * (q * w - r * v), mass * (r * u - p * w), mass * (p * v - q * u),
                     q * iz - r * iy, r * ix - p * iz, p * iy - q * ix])


@numba.njit(cache=True)
def _state_derivative(state: np.ndarray, total_force: np.ndarray, mass: float, inertia: np.ndarray,
                      free: np.ndarray, free_inverse: np.ndarray) -> np.ndarray:
    """``[η̇, ν̇]`` with ``η̇ = J(η) ν`` and ``M_ff ν̇_f = (F − C_RB ν)_f``, blocked ``ν̇`` zero (compiled, numba)."""
    nu = state[VELOCITY:]
    out = np.zeros(STATE_SIZE)
    rotation = rotation_matrix(state[ROLL], state[PITCH], state[YAW])
    for i in range(3):
        out[i] = rotation[i, 0] * nu[0] + rotation[i, 1] * nu[1] + rotation[i, 2] * nu[2]
    out[ROLL], out[PITCH], out[YAW] = euler_rates(state[ROLL], state[PITCH], nu[3], nu[4], nu[5])
    rhs = total_force - _coriolis(nu, mass, inertia)
    for a in range(free.size):
        acc = 0.0
        for b in range(free.size):
            acc += free_inverse[a, b] * rhs[free[b]]
        out[VELOCITY + free[a]] = acc
    return out


@numba.njit(cache=True)
def _axpy(a: float, x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """``a x + y``, one compiled call in place of two numpy temporaries (the RK4 stage states)."""
    return a * x + y


@numba.njit(cache=True)
def rk4_combine(x: np.ndarray | float, h: float, k1: np.ndarray | float, k2: np.ndarray | float,
                k3: np.ndarray | float, k4: np.ndarray | float) -> np.ndarray | float:
    """The classical RK4 update ``x + h/6 (k1 + 2 k2 + 2 k3 + k4)`` (Runge-Kutta, 4th order; Press et al.,
    Numerical Recipes, eq. 17.1.3): of the whole state (arrays) or of one component (floats, as the compiled
    manoeuvring loop calls it), with the same arithmetic either way."""
    return x + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4)


class ShipDynamics:
    """Sum of named force models and the rigid-body equation of motion with blocked DOFs."""

    def __init__(self, mass_matrix: np.ndarray, rigid_body_mass: float, rigid_body_inertia: np.ndarray,
                 force_models: Sequence[ForceModel], blocked_dofs: Iterable[int] = ()) -> None:
        names = [model.name for model in force_models]
        if len(set(names)) != len(names):
            raise ValueError(f"force model names must be unique, found {names}")
        self.force_models = list(force_models)
        self.mass_matrix = np.asarray(mass_matrix, float)
        self.rigid_body_mass_matrix = np.zeros((6, 6))
        self.rigid_body_mass_matrix[:3, :3] = float(rigid_body_mass) * np.eye(3)
        self.rigid_body_mass_matrix[3:, 3:] = np.asarray(rigid_body_inertia, float)
        self._mass = float(rigid_body_mass)
        self._inertia = np.ascontiguousarray(rigid_body_inertia, dtype=np.float64)
        self.blocked_dofs = sorted(set(blocked_dofs))
        self.free_dofs = [i for i in range(6) if i not in self.blocked_dofs]
        free = np.array(self.free_dofs, dtype=np.int64)
        self._free = free
        self._free_inverse = np.ascontiguousarray(
            np.linalg.inv(self.mass_matrix[np.ix_(free, free)]) if free.size else np.zeros((0, 0)))

    def forces(self, state: np.ndarray, t: float) -> dict[str, np.ndarray]:
        """Every force model's body-frame load at (state, t), by name."""
        return {model.name: model.force(state, t) for model in self.force_models}

    def total_force(self, state: np.ndarray, t: float) -> np.ndarray:
        """Sum of all force models' loads at (state, t)."""
        total = np.zeros(6)
        for model in self.force_models:
            total += model.force(state, t)
        return total

    def coriolis(self, nu: np.ndarray) -> np.ndarray:
        """Rigid-body Coriolis and centripetal loads ``C_RB(ν) ν = [m ω × v, ω × (I_G ω)]`` (Fossen 2011, eq. 3.57)."""
        return _coriolis(np.asarray(nu, dtype=np.float64), self._mass, self._inertia)

    def derivative(self, state: np.ndarray, t: float, total_force: np.ndarray | None = None) -> np.ndarray:
        """``ẋ`` for the 12-state ``[η, ν]``; ``total_force`` may be given to reuse an evaluation."""
        if total_force is None:
            total_force = self.total_force(state, t)
        return _state_derivative(state, total_force, self._mass, self._inertia, self._free, self._free_inverse)


@dataclass
class SimulationResult:
    """Time series of a run: states (N, 12) and each force model's load (N, 6), sampled at ``times``."""

    times: np.ndarray
    states: np.ndarray
    forces: dict[str, np.ndarray] = field(default_factory=dict)
    signals: dict[str, np.ndarray] = field(default_factory=dict)
    """Scalar signals held over each step from ``times[i]`` (the rudder angle and command), by name."""

    def column(self, name: str) -> np.ndarray:
        """A state column by name: x, y, z, roll, pitch, yaw, u, v, w, p, q, r."""
        names = ("x", "y", "z", "roll", "pitch", "yaw", "u", "v", "w", "p", "q", "r")
        return self.states[:, names.index(name)]


class Simulation:
    """Fixed-step RK4 integration of :class:`ShipDynamics` (Koskinen 2012, §4.3; Fossen 2011, §B.1)."""

    max_pitch = math.radians(80.0)

    def __init__(self, dynamics: ShipDynamics, state: np.ndarray, t: float = 0.0, dt: float = 0.05,
                 controllers: Sequence[StepHook] = ()) -> None:
        if not dt > 0:
            raise ValueError(f"time step must be positive, found {dt}")
        self.dynamics = dynamics
        self.state = np.array(state, dtype=float)
        if self.state.shape != (STATE_SIZE,):
            raise ValueError(f"state must have {STATE_SIZE} entries, found {self.state.shape}")
        self.t = float(t)
        self.dt = float(dt)
        self.last_forces: dict[str, np.ndarray] = {}
        # Force models with a history (the radiation memory) start it here and record every accepted step.
        self._stateful = [m for m in dynamics.force_models if isinstance(m, HistoryForceModel)]
        for model in self._stateful:
            model.reset(self.state, self.t)
        # Once per step, before the RK4 stages: controllers (an autopilot) first, then the actuators they command
        # (force models that are step hooks, the rudder), so that the loads are piecewise constant in the step.
        self.controllers = list(controllers)
        self._pre_step = self.controllers + [m for m in dynamics.force_models if isinstance(m, StepHook)]
        self._signal_sources = [m for m in dynamics.force_models if isinstance(m, SignalSource)]
        from .compiled_step import CompiledStep  # here: it imports the force models' modules, which import this one

        self._compiled = CompiledStep.of(dynamics)

    def warm_up(self) -> None:
        """Step a copy once, so that every compiled kernel of the step is loaded (or compiled) now.

        numba loads a kernel from its cache at its first call, which takes the first step of a fresh process
        tens of milliseconds; a real-time loop calls this before its schedule starts. This simulation is untouched.
        """
        copy.deepcopy(self).step()

    def signals(self) -> dict[str, float]:
        """Named scalar signals of the force models (the rudder angle and command), held over the last step."""
        out: dict[str, float] = {}
        for model in self._signal_sources:
            out.update(model.signals())
        return out

    def _check(self, state: np.ndarray, t: float) -> None:
        if not math.isfinite(state.sum()):
            raise SimulationDiverged(f"simulation diverged at t = {t:.3f} s: non-finite state {state}")
        if abs(state[PITCH]) > self.max_pitch:
            raise SimulationDiverged(
                f"simulation left the model's range at t = {t:.3f} s: pitch {math.degrees(state[PITCH]):.1f}° "
                f"(Euler angles are singular at ±90°)")

    @staticmethod
    def _stage(slope: np.ndarray, t: float) -> np.ndarray:
        """An RK4 stage slope, checked so that no force model ever sees a non-finite state."""
        # A sum is non-finite when any term is (or when it overflows, which is divergence too); cheaper than isfinite.
        if not math.isfinite(slope.sum()):
            raise SimulationDiverged(f"simulation diverged at t = {t:.3f} s: non-finite derivative in the RK4 step")
        return slope

    def step(self, dt: float | None = None) -> np.ndarray:
        """Advance one RK4 step; ``last_forces`` holds each model's load at the step's start.

        The step is one compiled call (:mod:`.compiled_step`) where the force models allow, with the same loads
        and arithmetic as the Python loop (:meth:`_python_step`) that takes the rest.
        """
        h = self.dt if dt is None else float(dt)
        x, t = self.state, self.t
        for hook in self._pre_step:
            hook.before_step(x, t, h)
        compiled = self._compiled
        if compiled is not None and compiled.serves(self.dynamics, t, h):
            new = compiled.step(x, t, h)
            self.last_forces = compiled.start_forces()
        else:
            new = self._python_step(x, t, h)
        self._check(new, t + h)
        self.state = new
        self.t = t + h
        for model in self._stateful:
            model.advance(new, self.t)
        return new

    def _python_step(self, x: np.ndarray, t: float, h: float) -> np.ndarray:
        """The RK4 step by the force models' ``force`` methods, one Python call each per stage."""
        dyn = self.dynamics
        forces = dyn.forces(x, t)
        self.last_forces = forces
        total = np.zeros(6)
        for load in forces.values():
            total += load
        k1 = self._stage(dyn.derivative(x, t, total), t)
        k2 = self._stage(dyn.derivative(_axpy(0.5 * h, k1, x), t + 0.5 * h), t)
        k3 = self._stage(dyn.derivative(_axpy(0.5 * h, k2, x), t + 0.5 * h), t)
        k4 = dyn.derivative(_axpy(h, k3, x), t + h)
        return rk4_combine(x, h, k1, k2, k3, k4)

    def run(self, duration: float, record_every: int = 1) -> SimulationResult:
        """Integrate for ``duration`` seconds, recording every ``record_every`` steps (both ends included)."""
        n_steps = int(round(duration / self.dt))
        if n_steps < 1:
            raise ValueError(f"duration {duration} s is shorter than one time step ({self.dt} s)")
        n_records = -(-n_steps // record_every) + 1
        times = np.empty(n_records)
        states = np.empty((n_records, STATE_SIZE))
        forces = {model.name: np.empty((n_records, 6)) for model in self.dynamics.force_models}
        signals = {name: np.empty(n_records) for name in self.signals()}
        row = 0
        for i in range(n_steps):
            record = i % record_every == 0
            if record:
                times[row], states[row] = self.t, self.state
            self.step()
            if record:
                for name, value in self.last_forces.items():
                    forces[name][row] = value
                for name, value in self.signals().items():
                    signals[name][row] = value
                row += 1
        times[row], states[row] = self.t, self.state
        for name, value in self.dynamics.forces(self.state, self.t).items():
            forces[name][row] = value
        for name, value in self.signals().items():
            signals[name][row] = value
        row += 1
        return SimulationResult(times[:row], states[:row], {k: v[:row] for k, v in forces.items()},
                                {k: v[:row] for k, v in signals.items()})
