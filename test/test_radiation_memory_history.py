"""The memory force's history sums: equal to the Cummins convolution written out, at every RK4 stage time."""

import math

import numpy as np
import pytest

from ship_sim_ros.physics.hydrodynamics.radiation import MemoryForce, retardation_functions
from ship_sim_ros.physics.hydrodynamics.strip_theory import StripTheory

DT = 0.05


@pytest.fixture(scope="module")
def roro_memory(roro):
    strip = StripTheory(roro)
    added, damping = strip.coefficients(strip.omega, 0.0)
    return retardation_functions(strip.omega, added, damping, damping_infinity=strip.damping_infinity(0.0))


def _velocities(t):
    """Smooth sway, heave, roll, pitch and yaw velocities (upright, heading 0: the seakeeping velocities)."""
    return np.array([0.3 * math.sin(0.4 * t), 0.2 * math.cos(0.7 * t + 0.3), 0.05 * math.sin(0.5 * t + 1.0),
                     0.02 * math.sin(0.9 * t + 2.0), 0.01 * math.cos(0.3 * t)])


def _state(t):
    state = np.zeros(12)
    state[[7, 8, 9, 10, 11]] = _velocities(t)
    return state


def test_memory_load_equals_the_written_out_convolution_at_every_stage(roro_memory):
    """−[dt Σ_j c_j K(h + j dt) ẋ(t_k − j dt) + h/2 (K(0) ẋ(t_k + h) + K(h) ẋ(t_k))] − B∞ ẋ(t_k + h), h ∈ {0, dt/2, dt},
    after enough steps that the step-start sums have been carried from step to step many times."""
    memory = MemoryForce(roro_memory, dt=DT)
    steps = memory.length + 400
    memory.reset(_state(0.0), 0.0)
    for k in range(1, steps + 1):
        memory.advance(_state(k * DT), k * DT)
    t_k = steps * DT
    n = memory.length
    history = np.array([_velocities(t_k - j * DT) for j in range(n)])
    dofs = [1, 2, 3, 4, 5]
    weights = np.ones(n)
    weights[0] = weights[-1] = 0.5
    for h in (0.0, 0.5 * DT, DT):
        kernel = roro_memory.sample(h + np.arange(n) * DT)[:, dofs][:, :, dofs]
        if h == DT:
            kernel[-1] = 0.0  # the window ends at the truncation time
        convolution = DT * np.einsum("j,jab,jb->a", weights, kernel, history)
        if h > 0.0:
            k0 = roro_memory.sample(np.array([0.0, h]))[:, dofs][:, :, dofs]
            convolution += 0.5 * h * (k0[0] @ _velocities(t_k + h) + k0[1] @ history[0])
        expected = -(convolution + roro_memory.damping_infinity[np.ix_(dofs, dofs)] @ _velocities(t_k + h))
        load = memory.force(_state(t_k + h), t_k + h)
        np.testing.assert_allclose(load[1:], expected, rtol=1e-9, atol=1e-9 * np.abs(expected).max())


def test_carried_step_start_sum_equals_a_fresh_one(roro_memory):
    memory = MemoryForce(roro_memory, dt=DT)
    memory.reset(_state(0.0), 0.0)
    for k in range(1, 3 * memory.length):
        memory.advance(_state(k * DT), k * DT)
    carried = memory._stage_offsets.copy()
    memory._update_stage_offsets(restart=True)
    np.testing.assert_allclose(carried, memory._stage_offsets, rtol=0, atol=1e-12 * np.abs(carried).max())
