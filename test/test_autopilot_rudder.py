"""Steering gear (saturation, rate limit) and the heading autopilot of Koskinen (2012, eq. 12) in REP 103 axes."""

from __future__ import annotations

import math

import numpy as np
import pytest

from ship_sim_ros.analysis.manoeuvres import MMGManoeuvringModel, simulate_mmg_3dof
from ship_sim_ros.io.ship_file import load_ship
from ship_sim_ros.physics.control.autopilot import HeadingAutopilot
from ship_sim_ros.physics.manoeuvring.hull_forces import body_to_mmg
from ship_sim_ros.physics.manoeuvring.rudder import RudderActuator
from ship_sim_ros.physics.vessel.manoeuvring_data import DEFAULT_MAX_RUDDER_ANGLE, DEFAULT_MAX_RUDDER_RATE

DEG = math.pi / 180.0


# --- steering gear ----------------------------------------------------------------------------------------------

def test_actuator_defaults_are_35_deg_and_2_32_deg_per_s():
    gear = RudderActuator()
    assert gear.max_angle == pytest.approx(35.0 * DEG) == DEFAULT_MAX_RUDDER_ANGLE
    assert gear.max_rate == pytest.approx(2.32 * DEG) == DEFAULT_MAX_RUDDER_RATE


def test_actuator_saturates():
    gear = RudderActuator(max_rate=None)
    assert gear.update(50.0 * DEG, 0.1) == pytest.approx(35.0 * DEG)
    assert gear.update(-80.0 * DEG, 0.1) == pytest.approx(-35.0 * DEG)
    assert gear.update(12.0 * DEG, 0.1) == pytest.approx(12.0 * DEG)
    assert RudderActuator(angle=1.0).angle == pytest.approx(35.0 * DEG)


def test_actuator_rate_limit_and_solas_hard_over_time():
    gear = RudderActuator()
    assert gear.update(35.0 * DEG, 1.0) == pytest.approx(2.32 * DEG)
    dt, t = 0.05, 1.0
    while gear.angle < 35.0 * DEG - 1e-12:
        gear.update(35.0 * DEG, dt)
        t += dt
    assert t == pytest.approx(35.0 / 2.32, abs=dt)
    # SOLAS II-1/29.3.2: 35° on one side to 30° on the other in 28 s, which is where 2.32°/s comes from.
    t = 0.0
    while gear.angle > -30.0 * DEG + 1e-12:
        gear.update(-35.0 * DEG, dt)
        t += dt
    assert t == pytest.approx(65.0 / 2.32, abs=dt) and 65.0 / 2.32 == pytest.approx(28.0, abs=0.02)
    # Steps never exceed the rate, and a command reached is held exactly.
    gear = RudderActuator(max_angle=20.0 * DEG, max_rate=5.0 * DEG)
    angles = [gear.update(c, 0.2) for c in np.concatenate([np.full(30, 20.0 * DEG), np.full(30, -3.0 * DEG)])]
    assert np.max(np.abs(np.diff(np.concatenate([[0.0], angles])))) <= 1.0 * DEG + 1e-15
    assert angles[29] == pytest.approx(20.0 * DEG) and angles[-1] == pytest.approx(-3.0 * DEG)


def test_actuator_rejects_bad_settings():
    with pytest.raises(ValueError):
        RudderActuator(max_angle=0.0)
    with pytest.raises(ValueError):
        RudderActuator(max_rate=-1.0)
    with pytest.raises(ValueError):
        RudderActuator().update(0.1, -0.1)


# --- autopilot sign and law -------------------------------------------------------------------------------------

def test_autopilot_is_the_thesis_law_in_mmg_axes():
    """Koskinen eq. 12, δ = −c1 ψ_mmg − c2 r_mmg (rudder positive to starboard), expressed in REP 103."""
    pilot = HeadingAutopilot(heading_reference=0.0, max_rudder=math.pi)
    for heading, rate in ((0.1, 0.0), (-0.2, 0.03), (0.05, -0.1)):
        _, psi_mmg, r_mmg = body_to_mmg([0.0, heading, rate])
        assert pilot.command(heading, rate, 0.1) == pytest.approx(-0.88 * psi_mmg - 0.85 * r_mmg)


def test_autopilot_sign_corrects_the_heading():
    pilot = HeadingAutopilot(heading_reference=0.0)
    assert pilot.command(5.0 * DEG, 0.0, 0.1) > 0  # bow to port of the reference: starboard rudder
    assert pilot.command(-5.0 * DEG, 0.0, 0.1) < 0
    assert pilot.command(0.0, 0.01, 0.1) > 0  # swinging to port: starboard rudder checks the swing
    assert pilot.command(2.0, 0.0, 0.1) == pytest.approx(35.0 * DEG)  # 115° off: saturated
    assert pilot.command(-2.0, 0.0, 0.1) == pytest.approx(-35.0 * DEG)


def test_autopilot_wraps_the_heading_error():
    pilot = HeadingAutopilot(heading_reference=10.0 * DEG, max_rudder=math.pi)
    # 350° is 20° to starboard of 10°: port rudder (negative), not a 340° turn the long way round.
    assert pilot.error(350.0 * DEG) == pytest.approx(-20.0 * DEG)
    assert pilot.command(350.0 * DEG, 0.0, 0.1) == pytest.approx(-0.88 * 20.0 * DEG)
    assert pilot.error(10.0 * DEG + 4.0 * math.pi) == pytest.approx(0.0, abs=1e-12)


def _nomoto(pilot: HeadingAutopilot, gain: float, time_constant: float, heading0: float, duration: float,
            dt: float = 0.1, bias: float = 0.0, gear: RudderActuator | None = None) -> tuple[np.ndarray, np.ndarray]:
    """First-order Nomoto ship in REP 103: T ṙ + r = −K δ + b (positive rudder turns to starboard, r < 0)."""
    gear = gear or RudderActuator()
    psi, r = heading0, 0.0
    headings, rates = [], []
    for _ in range(int(round(duration / dt))):
        delta = gear.update(pilot.command(psi, r, dt), dt)
        r += dt * (-gain * delta + bias - r) / time_constant
        psi += dt * r
        headings.append(psi)
        rates.append(r)
    return np.array(headings), np.array(rates)


@pytest.mark.parametrize("start_deg", [30.0, -30.0, 170.0])
def test_thesis_gains_bring_a_nomoto_ship_to_the_reference(start_deg):
    pilot = HeadingAutopilot(heading_reference=0.0)
    headings, rates = _nomoto(pilot, gain=0.08, time_constant=20.0, heading0=start_deg * DEG, duration=900.0)
    error = np.array([pilot.error(h) for h in headings])
    assert abs(error[-1]) < 0.05 * DEG and abs(rates[-1]) < 1e-4
    assert np.max(np.abs(error[len(error) // 2:])) < 0.5 * DEG


def test_wrong_sign_gains_diverge_so_the_sign_matters():
    pilot = HeadingAutopilot(c1=-0.88, c2=-0.85, heading_reference=0.0)
    headings, _ = _nomoto(pilot, gain=0.08, time_constant=20.0, heading0=5.0 * DEG, duration=300.0)
    assert abs(pilot.error(headings[-1])) > 20.0 * DEG


def test_integral_action_removes_the_offset_of_a_steady_yaw_disturbance():
    bias = 0.002  # rad/s of yaw rate a constant yaw moment would give (current, wind)
    pd = HeadingAutopilot(heading_reference=0.0)
    headings, _ = _nomoto(pd, 0.08, 20.0, 0.0, 900.0, bias=bias)
    # PD alone: T ṙ + r = −K(c1 ψ + c2 r) + b settles at ψ = b/(K c1).
    assert headings[-1] == pytest.approx(bias / (0.08 * 0.88), rel=1e-3)
    pid = HeadingAutopilot(heading_reference=0.0, ci=0.02)
    headings, _ = _nomoto(pid, 0.08, 20.0, 0.0, 1500.0, bias=bias)
    assert abs(headings[-1]) < 0.02 * abs(bias / (0.08 * 0.88))
    assert pid.integral_term == pytest.approx(bias / 0.08, rel=1e-2)


def test_anti_windup_bounds_and_freezes_the_integral():
    pilot = HeadingAutopilot(ci=0.05, integral_limit=10.0 * DEG, heading_reference=0.0)
    for _ in range(2000):
        pilot.command(-2.0 * DEG, 0.0, 0.1)  # small error: not saturated, integral grows to its bound
    assert pilot.integral_term == pytest.approx(-10.0 * DEG)
    assert pilot.command(-2.0 * DEG, 0.0, 0.1) == pytest.approx(-0.88 * 2.0 * DEG - 10.0 * DEG)
    saturated = HeadingAutopilot(ci=0.05, heading_reference=0.0)
    for _ in range(1000):
        saturated.command(90.0 * DEG, 0.0, 0.1)  # output saturated in the direction of the error
    assert saturated.integral == pytest.approx(0.0)
    # The first step after the reversal: only this step's e dt in the integral, no wound-up lag.
    assert saturated.command(-1.0 * DEG, 0.0, 0.1) == pytest.approx(-(0.88 + 0.05 * 0.1) * DEG)


def test_autopilot_steers_the_mmg_kvlcc2_to_a_new_heading(config_dir):
    """Closed loop with the 3-DOF MMG KVLCC2 (config/ships/kvlcc2.yaml): a 20° course change to port."""
    ship = MMGManoeuvringModel.from_ship(load_ship(config_dir / "ships" / "kvlcc2.yaml"), approach_speed=1.179)
    dt = 0.1
    # Gains for the 7 m model: the thesis's c1 with c2 scaled by the model's time scale (L/U ≈ 6 s).
    pilot = HeadingAutopilot(c1=0.88, c2=0.85 * 6.0, heading_reference=20.0 * DEG)
    result = simulate_mmg_3dof(ship, lambda t, s: pilot.command(s[2], s[5], dt), 150.0, dt)
    assert result.rudder[0] < 0  # port rudder first: the reference is to port
    assert result.heading[-1] == pytest.approx(20.0 * DEG, abs=0.3 * DEG)
    assert np.max(result.heading) < 30.0 * DEG
