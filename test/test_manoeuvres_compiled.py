"""The compiled 3-DOF MMG integrator (``simulate_mmg_3dof``) against its per-step Python path.

For :func:`constant_rudder` and :class:`ZigzagSchedule` the whole RK4 loop, the schedule and the steering gear run
in numba; any other schedule callable is called from Python once per step around the same compiled RK4 step. The
two paths share every kernel, so they must agree to round-off. Wrapping a standard schedule in a lambda forces the
Python path. No timing here (``ship-sim bench`` case (c) times it).
"""

from __future__ import annotations

import math
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from ship_sim_ros.analysis.manoeuvres import MMGManoeuvringModel, simulate_mmg_3dof, zigzag_measures
from ship_sim_ros.io.ship_file import load_ship
from ship_sim_ros.physics.control.schedules import ZigzagSchedule, constant_rudder
from ship_sim_ros.physics.manoeuvring.rudder import RudderActuator

FIELDS = ("times", "x", "y", "heading", "u", "v", "r", "rudder", "command")


@pytest.fixture(scope="module")
def kvlcc2() -> MMGManoeuvringModel:
    ship_file = Path(__file__).resolve().parent.parent / "config" / "ships" / "kvlcc2.yaml"
    return MMGManoeuvringModel.from_ship(load_ship(ship_file), approach_speed=1.179)


def _assert_same_run(compiled, python) -> None:
    for name in FIELDS:
        np.testing.assert_allclose(getattr(compiled, name), getattr(python, name), rtol=1e-12, atol=1e-12,
                                   err_msg=name)


def _variants(ship: MMGManoeuvringModel) -> dict[str, MMGManoeuvringModel]:
    return {
        "kvlcc2": ship,  # x_G = 0.25 m, MMG wake, rate-limited steering gear
        "exponential_wake_xg0_instant_rudder": replace(ship, x_g=0.0, rudder_max_rate=None,
                                                       propeller=replace(ship.propeller, wake_model="exponential")),
        "twin_screws_twin_rudders": replace(ship, propeller_offsets=(0.3, -0.3),
                                            rudder=replace(ship.rudder, lateral_offsets=(0.3, -0.3))),
    }


@pytest.mark.parametrize("variant", ["kvlcc2", "exponential_wake_xg0_instant_rudder", "twin_screws_twin_rudders"])
def test_compiled_turning_circle_equals_the_per_step_path(kvlcc2, variant):
    ship = _variants(kvlcc2)[variant]
    schedule = constant_rudder(math.radians(35.0), t_execute=2.0)
    compiled = simulate_mmg_3dof(ship, schedule, 60.0, 0.05)
    python = simulate_mmg_3dof(ship, lambda t, state: schedule(t, state), 60.0, 0.05)
    _assert_same_run(compiled, python)
    assert compiled.command[0] == 0.0 and compiled.command[-1] == pytest.approx(math.radians(35.0))
    assert compiled.heading[-1] < -math.pi / 2  # a starboard turn under REP 103


def test_compiled_zigzag_equals_the_per_step_path_and_leaves_the_same_side(kvlcc2):
    angle = math.radians(20.0)
    compiled_schedule = ZigzagSchedule(angle, angle, initial_heading=0.1, t_execute=3.0)
    python_schedule = ZigzagSchedule(angle, angle, initial_heading=0.1, t_execute=3.0)
    initial = [1.0, -2.0, 0.1, 1.1, 0.01, 0.0]
    compiled = simulate_mmg_3dof(kvlcc2, compiled_schedule, 110.0, 0.05, initial_state=initial)
    python = simulate_mmg_3dof(kvlcc2, lambda t, state: python_schedule(t, state), 110.0, 0.05,
                               initial_state=initial)
    _assert_same_run(compiled, python)
    assert compiled_schedule.side == python_schedule.side
    measures = zigzag_measures(compiled.times, compiled.heading - 0.1, angle, 3.0)
    assert len(measures.executes) >= 5  # the compiled schedule did switch, several times


def test_custom_actuator_state_and_limits_are_honoured(kvlcc2):
    """The actuator passed in starts at its angle, keeps its limits and is left at the final angle."""
    schedule = constant_rudder(math.radians(10.0))
    runs = []
    for wrap in (False, True):
        actuator = RudderActuator(math.radians(30.0), math.radians(5.0), angle=0.2)
        run = simulate_mmg_3dof(kvlcc2, (lambda t, s: schedule(t, s)) if wrap else schedule, 20.0, 0.05,
                                actuator=actuator)
        assert actuator.angle == run.rudder[-1]
        runs.append(run)
    _assert_same_run(*runs)
    steps = np.diff(runs[0].rudder[:-1])
    assert np.max(np.abs(steps)) <= math.radians(5.0) * 0.05 * (1 + 1e-12)
    assert runs[0].rudder[0] == pytest.approx(0.2 - math.radians(5.0) * 0.05)


def test_an_arbitrary_schedule_callable_still_works(kvlcc2):
    """A state-feedback schedule (a proportional heading controller to −30°) runs on the per-step path."""
    target = math.radians(-30.0)
    seen = []

    def schedule(t: float, state: np.ndarray) -> float:
        seen.append((t, state.copy()))
        return 2.0 * (state[2] - target) if t >= 1.0 else 0.0

    run = simulate_mmg_3dof(kvlcc2, schedule, 120.0, 0.05)
    assert len(seen) == run.times.size  # once per step, and once at the end
    for i in (0, 20, 500, run.times.size - 1):
        t, state = seen[i]
        assert t == pytest.approx(run.times[i])
        assert state == pytest.approx([run.x[i], run.y[i], run.heading[i], run.u[i], run.v[i], run.r[i]])
    expected = np.array([2.0 * (h - target) if t >= 1.0 else 0.0 for t, h in zip(run.times, run.heading)])
    assert run.command == pytest.approx(expected)
    assert np.max(np.abs(run.rudder)) <= kvlcc2.rudder_max_angle
    assert run.heading[-1] == pytest.approx(target, abs=math.radians(2.0))


@pytest.mark.parametrize("wrap", [False, True])
def test_divergence_raises_the_same_error_on_both_paths(kvlcc2, wrap):
    schedule = constant_rudder(math.radians(35.0))
    with pytest.raises(FloatingPointError, match=r"3-DOF MMG simulation diverged at t = 40\.000 s"):
        simulate_mmg_3dof(kvlcc2, (lambda t, s: schedule(t, s)) if wrap else schedule, 400.0, 10.0)
