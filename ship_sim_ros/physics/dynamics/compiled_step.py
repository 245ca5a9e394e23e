"""One compiled call per RK4 step: the loads of the known force models and the equation of motion, in numba.

:class:`~.rigid_body.Simulation` steps ``M ν̇ + C_RB(ν) ν = Σ_k F_k(x, t)`` with the classical RK4. Evaluating the
force models one by one from Python cost more than their compiled kernels (about 200 µs of a 356 µs step of the
5-DOF ro-ro), so :func:`rk4_step` takes every known kind of force model's data at once and runs the four stages:
each stage's state, every model's load (the same numba kernels that the classes' ``force`` methods call), their
sum in the models' order, the state derivative and the RK4 update. It keeps each model's load at the step's
start, which ``Simulation.last_forces`` reports by name.

The kinds it knows (:data:`KINDS`): the Froude-Krylov and restoring force (regular or irregular sea), gravity, the
radiation memory, the diffraction force, the viscous roll damping, the MMG hull, rudder and propeller forces and
the wave drift force. The kernel has one signature per sea (regular, irregular in either working precision) and
per number of rudders and screws: a kind that is absent is passed as placeholder data of the same types with its
row set to −1, so that no set of force models compiles a kernel of its own.

What stays in Python, once per step: the step hooks (the autopilot, the steering gear), the histories (the memory
force's ``advance``), and the checks that the memory force's fixed step holds. Two things hand a stage back to
Python, which then resumes the step where it stopped:

* a force model of no known kind (an extra model, a test double, a model of another module): its ``force`` is
  evaluated at the stage's state and the kernel adds it in its place in the sum (the fallback, so that the
  compiled step never restricts what a simulation may hold);
* the diffraction or wave drift transfer functions no longer serve the stage's heading or speed
  (:func:`~..hydrodynamics.diffraction.transfer_is_current`): the model recomputes them in Python, as its ``force``
  would.

A model set that the kernel cannot take at all (no compiled Froude-Krylov force, a sea without compiled
parameters) is stepped by the Python loop of :class:`~.rigid_body.Simulation`.
"""

from __future__ import annotations

import math

import numba
import numpy as np
from numba import types
from numba.extending import overload

from ..common.kinematics import (
    PITCH,
    ROLL,
    STATE_SIZE,
    SURGE_VELOCITY,
    SWAY_VELOCITY,
    YAW,
    YAW_RATE,
    X,
    Y,
    Z,
    rotation_matrix,
)
from ..hydrodynamics.diffraction import DiffractionForce, _component_sum, transfer_is_current
from ..hydrodynamics.froude_krylov import FroudeKrylovRestoring, _irregular_wave_loads, _regular_wave_loads
from ..hydrodynamics.radiation import MemoryForce, _memory_body_load
from ..manoeuvring.hull_forces import HullManoeuvringForce, hull_force_kernel
from ..manoeuvring.propeller import PropellerForce, propeller_force_kernel
from ..manoeuvring.rudder import _NO_PROPELLER, _NO_REVOLUTIONS, RudderForce, rudder_force_kernel
from ..roll_damping.force import RollDampingForce, roll_damping_moment
from ..vessel.manoeuvring_data import MMGHullCoefficients
from .rigid_body import Gravity, SimulationDiverged, _axpy, _state_derivative, gravity_load, rk4_combine
from .wave_drift import WaveDriftForce, drift_body_load

__all__ = ["KINDS", "STEP_DONE", "CompiledStep", "rk4_step"]

KINDS = ("froude_krylov", "gravity", "memory", "diffraction", "roll_damping", "hull", "rudder", "propeller",
         "wave_drift")
"""The force-model kinds :func:`rk4_step` evaluates itself, in the order of its ``rows`` argument."""

_FK, _GRAVITY, _MEMORY, _DIFFRACTION, _ROLL, _HULL, _RUDDER, _PROPELLER, _DRIFT = range(len(KINDS))

STEP_DONE = 4
""":func:`rk4_step`'s status when the step is complete (0-3: Python is needed at that stage; 5-7: diverged)."""

_DIVERGED = 5

_STAGE_FRACTIONS = (0.0, 0.5, 0.5, 1.0)
"""The RK4 stages' times, as fractions of the step."""


def _froude_krylov_load(wave, vertices, radius, rotation, position, t, rho_g, kernel_data):
    """The Froude-Krylov kernel of the sea's parameters: regular (an array) or irregular (a tuple)."""


@overload(_froude_krylov_load)
def _froude_krylov_load_of_sea(wave, vertices, radius, rotation, position, t, rho_g, kernel_data):
    if isinstance(wave, types.Array):
        def regular(wave, vertices, radius, rotation, position, t, rho_g, kernel_data):
            return _regular_wave_loads(vertices, radius, rotation, position, t, wave, rho_g, *kernel_data)
        return regular

    def irregular(wave, vertices, radius, rotation, position, t, rho_g, kernel_data):
        return _irregular_wave_loads(vertices, rotation, position, t, wave, rho_g, *kernel_data)
    return irregular


@numba.njit(cache=True)
def _transfers_current(data: tuple, state: np.ndarray) -> bool:
    """Whether a diffraction or drift model's transfer functions (``data[-4:]``: cached heading and speed, their
    tolerances) serve ``state``; a sea of no components has none to update."""
    if data[0].size == 0:
        return True
    return transfer_is_current(state[YAW], state[SURGE_VELOCITY], data[-4], data[-3], data[-2], data[-1])


# The row stores below are loops, not slice assignments or array expressions: each of those instantiates numba's
# broadcasting and shape-error code, which made this kernel's first compilation tens of seconds longer.
@numba.njit(cache=True)
def _store(loads: np.ndarray, row: int, load: np.ndarray) -> None:
    """``loads[row] = load`` for a 6-vector."""
    for j in range(6):
        loads[row, j] = load[j]


@numba.njit(cache=True)
def _clear(loads: np.ndarray, row: int) -> None:
    """``loads[row] = 0``."""
    for j in range(6):
        loads[row, j] = 0.0


@numba.njit(cache=True)
def _planar(loads: np.ndarray, row: int, load: tuple) -> None:
    """``[X, Y, 0, K, 0, N]`` of a manoeuvring force's ``(X, Y, K, N)`` into ``loads[row]`` (as ``planar_load``)."""
    _clear(loads, row)
    loads[row, 0], loads[row, 1], loads[row, 3], loads[row, 5] = load


@numba.njit(cache=True)
def rk4_step(state: np.ndarray, t: float, h: float, first_stage: int, python_ready: bool, slopes: np.ndarray,
             start_loads: np.ndarray, loads: np.ndarray, python_rows: np.ndarray, stage_state: np.ndarray,
             new_state: np.ndarray, equation: tuple, rows: np.ndarray, froude_krylov: tuple, weight: float,
             memory: tuple, diffraction: tuple, roll: tuple, hull: tuple, rudder: tuple, propeller: tuple,
             drift: tuple) -> int:
    """The RK4 step of :meth:`.rigid_body.Simulation.step` from ``first_stage`` on; returns a status.

    ``slopes`` (4, 12) keeps the stages' derivatives and ``start_loads`` (n, 6) the models' loads at the step's
    start, across calls; ``loads`` (n, 6) holds the loads of the current stage, whose ``python_rows`` the caller
    fills. A stage ``s`` that needs Python (``python_rows`` to fill at ``stage_state``, or transfer functions to
    recompute) returns ``s``; called again with ``first_stage = s`` and ``python_ready``, it goes on from there.
    Returns :data:`STEP_DONE` with the new state in ``new_state``, or ``5 + s`` when stage s's derivative is not
    finite. ``equation`` is ``(mass, inertia, free, free_inverse)`` of ``_state_derivative``; ``rows`` the row of
    each of :data:`KINDS` (−1: absent).
    """
    mass, inertia, free, free_inverse = equation
    has_python = python_rows.any()
    for stage in range(first_stage, 4):
        fraction = _STAGE_FRACTIONS[stage] * h
        for i in range(STATE_SIZE):
            stage_state[i] = state[i] if stage == 0 else _axpy(fraction, slopes[stage - 1, i], state[i])
        resumed = python_ready and stage == first_stage
        if not resumed and (has_python or not _transfers_current(diffraction, stage_state)
                            or not _transfers_current(drift, stage_state)):
            return stage
        t_stage = t + _STAGE_FRACTIONS[stage] * h
        memory_stage = (stage + 1) // 2
        # Every known model's body-frame load into its row of ``loads`` (the Python rows are the caller's).
        row = rows[_FK]
        if row >= 0:
            rotation = rotation_matrix(stage_state[ROLL], stage_state[PITCH], stage_state[YAW])
            wave, vertices, radius, rho_g, kernel_data = froude_krylov
            position = stage_state[X:Z + 1]
            _store(loads, row, _froude_krylov_load(wave, vertices, radius, rotation, position, t_stage, rho_g,
                                                   kernel_data))
        row = rows[_GRAVITY]
        if row >= 0:
            _store(loads, row, gravity_load(stage_state, weight))
        row = rows[_MEMORY]
        if row >= 0:
            offsets, matrices, forward_speed, pitch, filter_state, velocities, filters, corner = memory
            transition, gain = filters[memory_stage]
            _store(loads, row, _memory_body_load(stage_state, offsets[memory_stage], matrices[memory_stage],
                                                 forward_speed, pitch, filter_state, velocities, transition, gain,
                                                 corner))
        row = rows[_DIFFRACTION]
        if row >= 0:
            if diffraction[0].size:
                _store(loads, row, _component_sum(*diffraction[:6], stage_state[X], stage_state[Y], t_stage))
            else:
                _clear(loads, row)
        row = rows[_ROLL]
        if row >= 0:
            _clear(loads, row)
            loads[row, ROLL] = roll_damping_moment(stage_state, t_stage, *roll)
        u, v, r = stage_state[SURGE_VELOCITY], stage_state[SWAY_VELOCITY], stage_state[YAW_RATE]
        row = rows[_HULL]
        if row >= 0:
            _planar(loads, row, hull_force_kernel(u, v, r, *hull))
        row = rows[_RUDDER]
        if row >= 0:
            angle, arguments = rudder
            _planar(loads, row, rudder_force_kernel(u, v, r, angle, *arguments))
        row = rows[_PROPELLER]
        if row >= 0:
            x_g, length, arguments = propeller
            surge, pitch_moment, yaw_moment = propeller_force_kernel(u, v, r, x_g, length, *arguments)
            _clear(loads, row)
            loads[row, 0], loads[row, 4], loads[row, 5] = surge, pitch_moment, yaw_moment
        row = rows[_DRIFT]
        if row >= 0:
            if drift[0].size:
                _store(loads, row, drift_body_load(*drift[:6], stage_state, t_stage))
            else:
                _clear(loads, row)
        total = np.zeros(6)
        for row in range(loads.shape[0]):
            for j in range(6):
                total[j] += loads[row, j]
                if stage == 0:
                    start_loads[row, j] = loads[row, j]
        slope = _state_derivative(stage_state, total, mass, inertia, free, free_inverse)
        # A sum is non-finite when any term is (or when it overflows, which is divergence too).
        if stage < 3 and not math.isfinite(slope.sum()):
            return _DIVERGED + stage
        for i in range(STATE_SIZE):
            slopes[stage, i] = slope[i]
    for i in range(STATE_SIZE):
        new_state[i] = rk4_combine(state[i], h, slopes[0, i], slopes[1, i], slopes[2, i], slopes[3, i])
    return STEP_DONE


_RUDDER_DATA_SIZE = 13
"""The length of ``RudderParameters.kernel_data`` (A_R, H_R, x_R, f_α, ε, κ, γ_R⁺, γ_R⁻, ℓ'_R, t_R, a_H, x_H, z)."""

_NO_ROWS = np.zeros((0,))
_NO_COMPONENTS = np.zeros((0,))
_NO_COMPONENTS.setflags(write=False)  # as a wave field's read-only component arrays, so that the types agree
_NO_MATRIX = np.zeros((6, 0))


def _placeholders() -> dict[int, tuple]:
    """Data of the absent kinds, of the types of the present ones (so that absence compiles nothing new)."""
    no_hull = (tuple(0.0 for _ in MMGHullCoefficients().kernel_data), 1.0, 1.0, 0.0, 0.0, 0.0, False, False, 0.0,
               0.0, 0.0)
    no_rudder = (0.0, (tuple(0.0 for _ in range(_RUDDER_DATA_SIZE)), (0.0,), 0.0, 0.0, 1.0, 0.0, False, _NO_PROPELLER,
                       _NO_REVOLUTIONS))
    no_propeller = (0.0, 1.0, (_NO_PROPELLER, _NO_REVOLUTIONS, ((0.0, 0.0, 0.0),), 0.0))
    no_filters = tuple((np.zeros((2, 2)), np.zeros(2)) for _ in range(3))
    no_memory = (np.zeros((3, 5)), np.zeros((3, 5, 15)), 0.0, 0.0, np.zeros((5, 2)), np.zeros(5), no_filters, 0.0)
    no_transfers = (_NO_COMPONENTS,) * 4 + (_NO_MATRIX, _NO_MATRIX, math.nan, math.nan, 0.0, 0.0)
    no_drift = (_NO_COMPONENTS,) * 5 + (_NO_MATRIX, math.nan, math.nan, 0.0, 0.0)
    no_roll = (False, 0.0, 0.0, 0.0, 0.0, _NO_ROWS, _NO_ROWS, _NO_ROWS, _NO_ROWS, np.zeros(2, dtype=np.int64))
    return {_GRAVITY: (0.0,), _MEMORY: no_memory, _DIFFRACTION: no_transfers, _ROLL: no_roll, _HULL: no_hull,
            _RUDDER: no_rudder, _PROPELLER: no_propeller, _DRIFT: no_drift}


_KIND_CLASSES = ((FroudeKrylovRestoring, _FK), (Gravity, _GRAVITY), (MemoryForce, _MEMORY),
                 (DiffractionForce, _DIFFRACTION), (RollDampingForce, _ROLL), (HullManoeuvringForce, _HULL),
                 (RudderForce, _RUDDER), (PropellerForce, _PROPELLER), (WaveDriftForce, _DRIFT))
"""The classes of :data:`KINDS` (exactly these: a subclass may load differently)."""

def _own_force(model) -> bool:
    """Whether ``model``'s ``force`` was replaced (a test's patch, on the instance or on its class): then its
    kernel is not its load, and its ``force`` is called from Python (a fallback row; the Python loop where patched
    after the step was built). The class's own method is recognised by where it was defined, so a patch made
    before this module was imported is seen too."""
    if "force" in getattr(model, "__dict__", ()):
        return True
    cls = type(model)
    method = cls.force
    return not (getattr(method, "__qualname__", None) == f"{cls.__qualname__}.force"
                and getattr(method, "__module__", None) == cls.__module__)


def _cached(value: float | None) -> float:
    return math.nan if value is None else float(value)


class CompiledStep:
    """The compiled RK4 step of one set of force models (module docstring); ``None`` from :meth:`of` when the set
    has no compiled Froude-Krylov force."""

    def __init__(self, dynamics, froude_krylov: FroudeKrylovRestoring) -> None:
        self.dynamics = dynamics
        self.models = list(dynamics.force_models)
        n = len(self.models)
        self.rows = np.full(len(KINDS), -1, dtype=np.int64)
        self.python_rows = np.zeros(n, dtype=bool)
        self._by_kind: dict[int, object] = {}
        for row, model in enumerate(self.models):
            kind = next((k for cls, k in _KIND_CLASSES if type(model) is cls), None)
            if (kind is None or kind in self._by_kind or (kind == _FK and model is not froude_krylov)
                    or _own_force(model)):
                self.python_rows[row] = True
                continue
            self.rows[kind] = row
            self._by_kind[kind] = model
        self._python_models = [(row, model) for row, model in enumerate(self.models) if self.python_rows[row]]
        self._transfer_models = [self._by_kind[k] for k in (_DIFFRACTION, _DRIFT) if k in self._by_kind]
        self._memory: MemoryForce | None = self._by_kind.get(_MEMORY)
        self._compiled_models = list(self._by_kind.values())
        self._placeholders = _placeholders()
        fk = froude_krylov
        wave = fk._regular if fk._regular is not None else fk._components
        self._froude_krylov = (wave, fk._vertices, float(fk._radius), float(fk._rho_g), tuple(fk._kernel_data))
        self.slopes = np.zeros((4, STATE_SIZE))
        self.start_loads = np.zeros((n, 6))
        self.loads = np.zeros((n, 6))
        self.stage_state = np.zeros(STATE_SIZE)

    @classmethod
    def of(cls, dynamics) -> CompiledStep | None:
        """The compiled step of ``dynamics``' force models, or None where it cannot take them."""
        candidates = [m for m in dynamics.force_models if type(m) is FroudeKrylovRestoring
                      and (m._regular is not None or m._components is not None)]
        return cls(dynamics, candidates[0]) if candidates else None

    def serves(self, dynamics, t: float, h: float) -> bool:
        """Whether this step may take a step of ``h`` from ``t``: the same models, and the memory force's history
        at ``t`` with its own step (else the Python loop, whose memory force raises the error that applies)."""
        if (dynamics is not self.dynamics or dynamics.force_models != self.models
                or any(map(_own_force, self._compiled_models))):
            return False
        memory = self._memory
        if memory is None:
            return True
        if memory._t_last is None:
            return False
        if t == memory._t_last and h == memory.dt and abs(t) < 1e8 * h:
            # The stages at t + h/2 and t + h are then on the grid to within 1e-7 h, inside the memory's 1e-6 h.
            return True
        try:
            return (memory._stage(t) == 0 and memory._stage(t + 0.5 * h) == 1 and memory._stage(t + h) == 2)
        except ValueError:
            return False

    def _data(self) -> tuple:
        """The kinds' data as :func:`rk4_step` takes them, read anew (rudder angles, revolutions and transfer
        functions change between steps)."""
        kinds = self._by_kind
        data = dict(self._placeholders)
        model = kinds.get(_GRAVITY)
        if model is not None:
            data[_GRAVITY] = (model.weight,)
        model = kinds.get(_MEMORY)
        if model is not None:
            data[_MEMORY] = (model._stage_offsets, model._stage_matrices, model.forward_speed, model.equilibrium_pitch,
                             model._filter_state, model._velocities, tuple(model._filters), model.corner)
        model = kinds.get(_DIFFRACTION)
        if model is not None:
            data[_DIFFRACTION] = (*model._components, model._transfer_re, model._transfer_im,
                                  _cached(model._cached_heading), _cached(model._cached_speed),
                                  model.heading_tolerance, model.speed_tolerance)
        model = kinds.get(_ROLL)
        if model is not None:
            data[_ROLL] = model.kernel_arguments()
        model = kinds.get(_HULL)
        if model is not None:
            data[_HULL] = model.kernel_arguments()
        model = kinds.get(_RUDDER)
        if model is not None:
            data[_RUDDER] = (float(model.actuator.angle), model.kernel_arguments())
        model = kinds.get(_PROPELLER)
        if model is not None:
            data[_PROPELLER] = (model.x_g, model.length, model.kernel_arguments())
        model = kinds.get(_DRIFT)
        if model is not None:
            data[_DRIFT] = (*model._components, model._coefficients, _cached(model._heading), _cached(model._speed),
                            model.heading_tolerance, model.speed_tolerance)
        return (data[_GRAVITY][0], data[_MEMORY], data[_DIFFRACTION], data[_ROLL], data[_HULL], data[_RUDDER],
                data[_PROPELLER], data[_DRIFT])

    def step(self, state: np.ndarray, t: float, h: float) -> np.ndarray:
        """One RK4 step from ``state`` at ``t``: the new state; the loads at the start in ``start_loads``.

        Raises :class:`~.rigid_body.SimulationDiverged` where a stage's derivative is not finite (as the Python
        loop does, before any force model sees a non-finite state)."""
        new = np.empty(STATE_SIZE)
        first, ready = 0, False
        while True:
            dynamics = self.dynamics
            equation = (dynamics._mass, dynamics._inertia, dynamics._free, dynamics._free_inverse)
            status = rk4_step(state, t, h, first, ready, self.slopes, self.start_loads, self.loads, self.python_rows,
                              self.stage_state, new, equation, self.rows, self._froude_krylov, *self._data())
            if status == STEP_DONE:
                return new
            if status > STEP_DONE:
                raise SimulationDiverged(f"simulation diverged at t = {t:.3f} s: non-finite derivative in the RK4 "
                                         f"step")
            first, ready = status, True
            stage_state = self.stage_state.copy()
            t_stage = t + _STAGE_FRACTIONS[status] * h
            for model in self._transfer_models:
                model._update(float(stage_state[YAW]), float(stage_state[SURGE_VELOCITY]))
            for row, model in self._python_models:
                self.loads[row] = model.force(stage_state, t_stage)

    def start_forces(self) -> dict[str, np.ndarray]:
        """Each model's load at the last step's start, by name (rows of one copy, so a later step leaves them)."""
        loads = self.start_loads.copy()
        return {model.name: loads[row] for row, model in enumerate(self.models)}

