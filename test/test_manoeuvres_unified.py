"""Calm-water turning circles and zig-zags with the unified model (dynamics.assembly 5dof/6dof), and ship-sim manoeuvre.

The ro-ro and the box barge have no captive-test data: their MMG data are Kijima's regression and assumed
interaction coefficients (their ship files say which), so these tests check what must hold for any ship — signs,
mirror symmetry, the speed loss of a free-surge turn, the consistency of the IMO measures — and the KVLCC2 test
checks the unified model against the project's independent 3-DOF MMG integrator (itself within 0.63 % L of
shipmmg, test_manoeuvring_mmg.py).
"""

from __future__ import annotations

import json
import math

import pytest

from ship_sim_ros.analysis.manoeuvres import (
    MMGManoeuvringModel,
    simulate_manoeuvre,
    simulate_mmg_3dof,
    turning_circle_measures,
)
from ship_sim_ros.io.ship_file import load_ship
from ship_sim_ros.physics.control.schedules import constant_rudder
from ship_sim_ros.physics.dynamics.assembly import ModelOptions

TURN = math.radians(35.0)


@pytest.fixture(scope="module")
def roro_turns(roro):
    speed = roro.speed_from_froude(0.21)
    # 200 s: the 180° heading change takes 164 s (the MMG model's timing, radiation on or off).
    return {side: simulate_manoeuvre(roro, speed, turning_circle=side * TURN, model="6dof", max_duration=200.0)
            for side in (1, -1)}


def test_roro_turns_to_starboard_with_starboard_rudder_and_slows_down(roro, roro_turns):
    run = roro_turns[1]
    states = run.result.states
    assert states[-1, 5] < -math.pi  # heading decreased by more than 180°: a starboard turn under REP 103
    m = run.measures
    assert 0.0 < m.transfer < m.tactical_diameter
    assert m.advance > m.transfer
    assert 0.0 < m.time_to_90 < m.time_to_180
    # Free surge: the drift angle and the rudder's drag take speed off in the turn.
    speed = math.hypot(states[-1, 6], states[-1, 7])
    assert speed < 0.7 * roro.speed_from_froude(0.21)
    assert run.revolutions > 0.0


def test_roro_port_and_starboard_turns_are_mirror_images(roro, roro_turns):
    starboard, port = roro_turns[1].measures, roro_turns[-1].measures
    for name in ("advance", "transfer", "tactical_diameter", "time_to_90", "time_to_180"):
        assert getattr(port, name) == pytest.approx(getattr(starboard, name), rel=1e-6), name


def test_held_speed_turn_is_wider_than_the_free_surge_turn(roro, roro_turns):
    speed = roro.speed_from_froude(0.21)
    held = simulate_manoeuvre(roro, speed, turning_circle=TURN, model="5dof", max_duration=200.0)
    assert held.result.states[-1, 6] == pytest.approx(speed)
    assert held.measures.tactical_diameter > roro_turns[1].measures.tactical_diameter


@pytest.mark.parametrize("ship_name, froude", [("sspa2733_roro", 0.21), ("box_barge", 0.164)])
def test_zigzag_10_10_alternates_and_overshoots(config_dir, ship_name, froude):
    ship = load_ship(config_dir / "ships" / f"{ship_name}.yaml")
    run = simulate_manoeuvre(ship, ship.speed_from_froude(froude), zigzag=math.radians(10.0), model="6dof",
                             max_duration=400.0)
    m = run.measures
    assert len(m.executes) >= 4
    assert m.first_overshoot > 0.0 and m.second_overshoot > 0.0
    assert m.initial_turning_time < m.time_to_first_check < m.period
    rudder = run.result.signals["rudder_angle"]
    assert max(abs(rudder)) <= math.radians(10.0) + 1e-12


def test_box_barge_turning_circle(box_barge):
    run = simulate_manoeuvre(box_barge, box_barge.speed_from_froude(0.164), turning_circle=TURN, model="6dof",
                             max_duration=300.0)
    m = run.measures
    assert run.result.states[-1, 5] < -math.pi
    assert 0.0 < m.transfer < m.tactical_diameter


def test_kvlcc2_unified_turn_matches_the_3dof_mmg_model_without_radiation(config_dir):
    """With the MMG added masses (no strip-theory radiation) the 6-DOF unified model is the MMG model plus small
    heel, heave and pitch: the turning indices agree with the 3-DOF integrator within 1 % of L."""
    ship = load_ship(config_dir / "ships" / "kvlcc2.yaml")
    options = ModelOptions(radiation=False, diffraction=False, roll_damping=True)
    unified = simulate_manoeuvre(ship, 1.179, turning_circle=TURN, model="6dof", options=options,
                                 max_duration=80.0)
    mmg = MMGManoeuvringModel.from_ship(ship, 1.179)
    planar = simulate_mmg_3dof(mmg, constant_rudder(TURN), 80.0, 0.05)
    x, y = planar.positions_of(-mmg.x_g)
    reference = turning_circle_measures(planar.times, x, y, planar.heading)
    for name in ("advance", "transfer", "tactical_diameter"):
        assert getattr(unified.measures, name) == pytest.approx(getattr(reference, name), abs=0.01 * ship.length)
    assert unified.revolutions == pytest.approx(mmg.propeller_revolutions, rel=1e-9)


def test_cli_manoeuvre_prints_imo_measures(cli_in_process, config_dir):
    result = cli_in_process("manoeuvre", str(config_dir / "ships" / "kvlcc2.yaml"), "--zigzag", "10", "--json")
    assert result.returncode == 0, result.stderr
    out = json.loads(result.stdout)
    assert out["manoeuvre"] == "zigzag" and out["approach_speed_mps"] == pytest.approx(1.179)
    assert out["first_overshoot_deg"] > 0.0 and out["period_s"] > out["time_to_first_check_s"]


@pytest.mark.parametrize("args, message", [
    (("wigley_1.yaml", "--turning-circle", "35", "--froude", "0.2"), "no manoeuvring block"),
    (("box_barge.yaml", "--turning-circle", "50", "--froude", "0.2"), "steering gear"),
    (("box_barge.yaml", "--zigzag", "10"), "approach speed"),
])
def test_cli_manoeuvre_rejects_bad_input_without_traceback(cli_in_process, config_dir, args, message):
    result = cli_in_process("manoeuvre", str(config_dir / "ships" / args[0]), *args[1:])
    assert result.returncode == 2 and message in result.stderr and "Traceback" not in result.stderr


RADIATION_CASES = [("kvlcc2", 1.179, "6dof"), ("kvlcc2", 1.179, "5dof"), ("sspa2733_roro", None, "5dof"),
                   ("sspa2733_roro", None, "6dof")]


@pytest.mark.parametrize("ship_name, speed, model", RADIATION_CASES)
def test_calm_water_manoeuvres_are_the_mmg_models_with_radiation_on(config_dir, ship_name, speed, model):
    """Radiation on or off, the calm-water manoeuvres are one model's (dynamics.assembly docstring): turning indices
    within 2 %, zig-zag overshoots within 0.5°. Before the zero-frequency split, radiation on made the KVLCC2's 35°
    advance 2.72 L instead of 3.08 L and its 20°/20° first overshoot 13.5° instead of 10.4°.

    The default step resolves the kernels: 0.02 s for the 7 m KVLCC2 model (they reach 15.7 rad/s), where 0.05 s
    leaves its second 10°/10° overshoot 0.5° off."""
    ship = load_ship(config_dir / "ships" / f"{ship_name}.yaml")
    speed = speed or ship.speed_from_froude(0.21)
    runs = {}
    for radiation in (False, True):
        options = ModelOptions(radiation=radiation)
        turn = simulate_manoeuvre(ship, speed, turning_circle=TURN, model=model, options=options).measures
        zigzag = simulate_manoeuvre(ship, speed, zigzag=math.radians(10.0), model=model, options=options).measures
        runs[radiation] = turn, zigzag
    (turn_off, zigzag_off), (turn_on, zigzag_on) = runs[False], runs[True]
    for name in ("advance", "transfer", "tactical_diameter"):
        print(f"{ship_name} {model} {name}: {getattr(turn_on, name) / ship.length:.4f} L with radiation, "
              f"{getattr(turn_off, name) / ship.length:.4f} L without")
        assert getattr(turn_on, name) == pytest.approx(getattr(turn_off, name), rel=0.02), name
    for name in ("first_overshoot", "second_overshoot"):
        print(f"{ship_name} {model} 10/10 {name}: {math.degrees(getattr(zigzag_on, name)):.3f}° with radiation, "
              f"{math.degrees(getattr(zigzag_off, name)):.3f}° without")
        assert math.degrees(abs(getattr(zigzag_on, name) - getattr(zigzag_off, name))) < 0.5, name
