"""Every sign convention of docs/conventions.md, checked."""

import math

import numpy as np
import pytest

from ship_sim_ros.io.scenario import SeaSpec
from ship_sim_ros.physics.common.kinematics import rotation_matrix
from ship_sim_ros.physics.sea.waves import WaveField, encounter_frequency, wavenumber
from ship_sim_ros.simulation import wave_field


def test_positive_roll_lifts_the_port_side():
    port_deck = rotation_matrix(math.radians(10), 0.0, 0.0) @ np.array([0.0, 5.0, 0.0])
    assert port_deck[2] > 0


def test_positive_pitch_puts_the_bow_down():
    bow = rotation_matrix(0.0, math.radians(5), 0.0) @ np.array([50.0, 0.0, 0.0])
    assert bow[2] < 0


def test_positive_yaw_turns_the_bow_to_port_and_zero_points_east():
    assert rotation_matrix(0, 0, 0) @ np.array([1.0, 0, 0]) == pytest.approx([1.0, 0.0, 0.0])
    bow = rotation_matrix(0.0, 0.0, math.radians(90)) @ np.array([1.0, 0.0, 0.0])
    assert bow == pytest.approx([0.0, 1.0, 0.0], abs=1e-12)  # north: anticlockwise seen from above


def test_wave_travels_towards_its_direction():
    omega = 0.6
    waves = WaveField.regular(1.0, omega, 0.0)
    k = float(wavenumber(omega))
    dt = 1.0
    # The crest at x = 0, t = 0 is at x = c dt a second later (c = omega/k), east of the origin.
    assert waves.elevation(np.array([omega / k * dt]), np.array([0.0]), dt)[0] == pytest.approx(1.0)


@pytest.mark.parametrize("heading_deg", [0.0, 37.0])
def test_relative_heading_180_is_head_seas(heading_deg):
    heading = math.radians(heading_deg)
    waves = wave_field(SeaSpec("regular", amplitude=1.0, frequency=0.5, relative_heading=math.pi), heading)
    bow = np.array([math.cos(heading), math.sin(heading)])
    travel = np.array([math.cos(waves.direction[0]), math.sin(waves.direction[0])])
    assert bow @ travel == pytest.approx(-1.0)
    k = wavenumber(0.5)
    assert encounter_frequency(0.5, k, 5.0, math.pi) > 0.5 > encounter_frequency(0.5, k, 5.0, 0.0)


def test_relative_heading_90_comes_from_starboard():
    waves = wave_field(SeaSpec("regular", amplitude=1.0, frequency=0.5, relative_heading=math.pi / 2), 0.0)
    travel = np.array([math.cos(waves.direction[0]), math.sin(waves.direction[0])])
    assert travel @ np.array([0.0, 1.0]) == pytest.approx(1.0)  # travels towards port (+y at heading 0)


def test_positive_rudder_pushes_the_stern_to_port_and_turns_the_bow_to_starboard(config_dir):
    """docs/conventions.md, rudder: δ > 0 gives Y > 0 and N < 0 at forward speed; the autopilot answers a bow to
    port of its set-point with starboard (positive) rudder."""
    from ship_sim_ros.io.ship_file import load_ship
    from ship_sim_ros.physics.control.autopilot import HeadingAutopilot
    from ship_sim_ros.physics.dynamics.assembly import manoeuvring_forces

    ship = load_ship(config_dir / "ships" / "kvlcc2.yaml")
    forces = manoeuvring_forces(ship, 1.179, free_surge=True)
    state = np.zeros(12)
    state[6] = 1.179
    forces.rudder.command = math.radians(10.0)
    forces.rudder.before_step(state, 0.0, 10.0)
    load = forces.rudder.force(state, 0.0)
    assert forces.rudder.angle == pytest.approx(math.radians(10.0))
    assert load[1] > 0.0 and load[5] < 0.0
    assert load[3] == pytest.approx(-ship.manoeuvring.rudder.height * load[1] / (1 + ship.manoeuvring.rudder.a_H)
                                    - ship.manoeuvring.lateral_force_height * load[1] * (1 - 1 / (
                                        1 + ship.manoeuvring.rudder.a_H)))
    autopilot = HeadingAutopilot(0.88, 0.85, heading_reference=0.0)
    assert autopilot.command(math.radians(5.0), 0.0, 0.1) > 0.0
    assert autopilot.command(0.0, 0.01, 0.1) > 0.0
