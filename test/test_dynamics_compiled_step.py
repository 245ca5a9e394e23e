"""The compiled RK4 step (physics.dynamics.compiled_step): the same loads and motion as the force models' own
``force`` methods stepped from Python, for every kind of force model it knows, and a Python fallback for the
models it does not know."""

import copy
import dataclasses
import math

import numpy as np
import pytest

from ship_sim_ros.physics.common.kinematics import SWAY_VELOCITY, Y, initial_state
from ship_sim_ros.physics.dynamics.assembly import build_model
from ship_sim_ros.physics.dynamics.compiled_step import KINDS
from ship_sim_ros.physics.dynamics.rigid_body import Gravity, ShipDynamics, Simulation
from ship_sim_ros.physics.dynamics.wave_drift import DriftTable, WaveDriftForce
from ship_sim_ros.physics.sea.spectra import irregular_sea


def _drift_table() -> DriftTable:
    """A drift table with a surge and sway mean load and a yaw moment that vary with frequency and heading."""
    omega = np.linspace(0.3, 1.6, 6)
    headings = np.arange(12) * (2.0 * math.pi / 12)
    speeds = np.array([0.0, 10.0])
    fd = np.zeros((omega.size, headings.size, speeds.size, 6))
    for h, mu in enumerate(headings):
        fd[:, h, :, 0] = -2.0e4 * np.cos(mu) * omega[:, None]
        fd[:, h, :, 1] = 3.0e4 * np.sin(mu) * omega[:, None] ** 2
        fd[:, h, :, 5] = 1.0e6 * np.sin(2.0 * mu)
    return DriftTable(omega, headings, speeds, "near_field", fd, np.zeros_like(fd))


@pytest.fixture(scope="module")
def sea():
    return irregular_sea("jonswap", 3.0, 10.0, math.radians(120.0), spreading_s=10.0, n_components=40, seed=3)


@pytest.fixture(scope="module")
def cache(tmp_path_factory):
    return tmp_path_factory.mktemp("strip_theory")


def _simulation(roro, sea, model: str, cache, extra=()) -> Simulation:
    """The ro-ro's model in the irregular sea with a wave drift force, turning on 20° of rudder (so that the
    diffraction and drift transfer functions are recomputed within steps)."""
    speed = roro.speed_from_froude(0.2)
    built = build_model(roro, sea, speed, 0.05, model, cache_dir=cache)
    dynamics = built.dynamics
    models = dynamics.force_models + list(extra) + [WaveDriftForce(_drift_table(), sea)]
    dynamics = ShipDynamics(dynamics.mass_matrix, roro.mass.mass, roro.mass.mass_matrix()[3:, 3:], models,
                            blocked_dofs=dynamics.blocked_dofs)
    built.rudder.command = math.radians(20.0)
    return Simulation(dynamics, initial_state(built.equilibrium, speed=speed), dt=0.05)


def _python_twin(simulation: Simulation) -> Simulation:
    twin = copy.deepcopy(simulation)
    twin._compiled = None  # every step by the force models' own force methods
    return twin


def _assert_same_run(compiled: Simulation, python: Simulation, steps: int) -> None:
    for _ in range(steps):
        compiled.step()
        python.step()
        assert list(compiled.last_forces) == list(python.last_forces)
        for name, load in python.last_forces.items():
            scale = max(float(np.max(np.abs(load))), 1.0)
            np.testing.assert_allclose(compiled.last_forces[name], load, rtol=0.0, atol=1e-12 * scale,
                                       err_msg=name)
        np.testing.assert_allclose(compiled.state, python.state, rtol=1e-12, atol=1e-12)


@pytest.mark.parametrize("model, memory", [("5dof", "convolution"), ("6dof", "convolution"),
                                           ("5dof", "state_space")])
def test_the_compiled_step_gives_every_force_models_own_load_in_an_irregular_sea_with_drift(roro, sea, cache, model,
                                                                                           memory):
    """Each force model's load at every step's start, and the motion, are the Python loop's to round-off, over
    300 steps of a turn (the heading changes by more than the transfer functions' tolerances, 0.5° and 1°), with
    either radiation memory."""
    ship = dataclasses.replace(roro, radiation=dataclasses.replace(roro.radiation, memory=memory))
    compiled = _simulation(ship, sea, model, cache)
    assert compiled.dynamics.force_models[2].memory == memory
    step = compiled._compiled
    assert step is not None and not step.python_rows.any()
    names = {m.name for m in compiled.dynamics.force_models}
    expected = set(KINDS) - ({"propeller"} if model == "5dof" else set())
    assert names == expected
    python = _python_twin(compiled)
    heading = compiled.state[5]
    _assert_same_run(compiled, python, 300)
    assert abs(compiled.state[5] - heading) > math.radians(1.5)


class _MooringSpring:
    """A linear sway spring on the ship's position, a force model of no kind the compiled step knows."""

    name = "mooring"

    def __init__(self, stiffness: float, damping: float) -> None:
        self.stiffness = stiffness
        self.damping = damping

    def force(self, state: np.ndarray, t: float) -> np.ndarray:
        out = np.zeros(6)
        out[1] = -self.stiffness * state[Y] - self.damping * state[SWAY_VELOCITY]
        return out


class _HeavierGravity(Gravity):
    """A subclass of a known kind: its own ``force`` must be used, so it is evaluated in Python too."""

    name = "ballast"

    def force(self, state: np.ndarray, t: float) -> np.ndarray:
        return 0.01 * super().force(state, t)


def test_models_of_no_compiled_kind_are_evaluated_in_python_and_summed_in_place(roro, sea, cache):
    """An extra model and a subclass of a known kind join the compiled step through its Python fallback: their
    loads at the stages' states are summed with the others, so the run is the Python loop's."""
    extra = [_MooringSpring(2.0e5, 1.0e6), _HeavierGravity(roro.mass.mass)]
    compiled = _simulation(roro, sea, "5dof", cache, extra)
    step = compiled._compiled
    fallback = [model.name for row, model in enumerate(step.models) if step.python_rows[row]]
    assert fallback == ["mooring", "ballast"]
    python = _python_twin(compiled)
    _assert_same_run(compiled, python, 100)
    assert compiled.last_forces["mooring"][1] != 0.0
    assert compiled.last_forces["ballast"][2] == pytest.approx(0.01 * compiled.last_forces["gravity"][2], rel=1e-12)
