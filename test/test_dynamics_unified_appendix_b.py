"""The verification tests of Koskinen (2012, Appendix B) on the unified model, each with the thesis's claim.

The test ship is the thesis's: the SSPA 2733 ro-ro (config/ships/sspa2733_roro.yaml) at Fn 0.21. Angles follow
docs/conventions.md (REP 103: heading ψ positive bow to port; relative wave heading μ, 180° head seas, 90° beam
seas coming from starboard); the rudder is positive to starboard and turns the ship to starboard (ψ decreasing).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from ship_sim_ros.physics.control.autopilot import AutopilotController, HeadingAutopilot
from ship_sim_ros.physics.dynamics.assembly import ModelOptions, build_model
from ship_sim_ros.physics.dynamics.rigid_body import Simulation, SimulationResult
from ship_sim_ros.physics.sea.waves import WaveField

DT = 0.05


def _run(ship, model: str, duration: float, *, amplitude: float = 0.0, omega: float = 0.55, mu_deg: float = 180.0,
         control: str = "autopilot", rudder_deg: float = 0.0, initial_roll_deg: float = 0.0,
         without_hull_sway: bool = False) -> tuple[SimulationResult, object]:
    """One ro-ro run at Fn 0.21, heading 0 (east), waves from μ, the rudder steered as ``control`` says."""
    speed = ship.speed_from_froude(0.21)
    waves = WaveField.regular(amplitude, omega, math.radians(mu_deg)) if amplitude else WaveField.calm()
    built = build_model(ship, waves, speed, DT, model, ModelOptions())
    if without_hull_sway:
        hull = built.manoeuvring.hull
        original = hull.force

        def no_sway(state, t):
            load = original(state, t)
            load[1] = 0.0
            load[3] = 0.0  # the heel moment −z_H Y_H goes with the sway force
            return load

        hull.force = no_sway
    eq = built.equilibrium
    state = np.zeros(12)
    state[2], state[3], state[4], state[6] = eq.z, eq.roll + math.radians(initial_roll_deg), eq.pitch, speed
    controllers = []
    if built.rudder is not None:
        if control == "autopilot":
            controllers.append(AutopilotController(HeadingAutopilot(0.88, 0.85), built.rudder))
        else:
            built.rudder.command = math.radians(rudder_deg)
    simulation = Simulation(built.dynamics, state, dt=DT, controllers=controllers)
    return simulation.run(duration), built


def _amplitude(series: np.ndarray) -> float:
    return 0.5 * float(series.max() - series.min())


def test_1_heading_decides_whether_pitch_or_roll_dominates(roro):
    """Test 1: pitch > roll in head seas (μ = 180°) and pitch < roll in beam seas (μ = 90°)."""
    head, _ = _run(roro, "5dof", 150.0, amplitude=1.0, mu_deg=180.0)
    beam, _ = _run(roro, "5dof", 150.0, amplitude=1.0, mu_deg=90.0)
    late = head.times > 75.0
    head_roll, head_pitch = _amplitude(head.states[late, 3]), _amplitude(head.states[late, 4])
    beam_roll, beam_pitch = _amplitude(beam.states[late, 3]), _amplitude(beam.states[late, 4])
    assert head_pitch > 10.0 * head_roll
    assert beam_roll > 2.0 * beam_pitch
    assert beam_roll > head_roll and head_pitch > beam_pitch


def test_2_autopilot_holds_the_heading_and_without_it_the_ship_drifts_off_course(roro):
    """Test 2: in bow-quartering waves (μ = 135°) the heading stays closer to its set-point with the autopilot."""
    steered, _ = _run(roro, "5dof", 300.0, amplitude=1.5, mu_deg=135.0)
    free, _ = _run(roro, "5dof", 300.0, amplitude=1.5, mu_deg=135.0, control="fixed", rudder_deg=0.0)
    steered_error = np.degrees(np.abs(steered.states[:, 5])).max()
    free_error = np.degrees(np.abs(free.states[:, 5])).max()
    assert steered_error < 8.0
    assert free_error > 3.0 * steered_error
    assert np.degrees(np.abs(steered.signals["rudder_angle"])).max() <= 35.0 + 1e-9


@pytest.mark.parametrize("rudder_deg", [10.0, -10.0])
def test_3_rudder_sign_gives_the_turn_and_the_sway_direction(roro, rudder_deg):
    """Test 3: positive rudder turns the ship to starboard (ψ < 0, r < 0) and the ship sways to port (v > 0)."""
    result, _ = _run(roro, "5dof", 60.0, amplitude=0.2, mu_deg=180.0, control="fixed", rudder_deg=rudder_deg)
    side = math.copysign(1.0, rudder_deg)
    end = result.states[-1]
    assert side * end[5] < -math.radians(5.0)  # heading turned to starboard for δ > 0
    assert side * end[11] < 0.0  # yaw rate to starboard
    assert side * np.mean(result.states[result.times > 10.0, 7]) > 0.0  # G slides to port, out of the turn
    assert side * end[1] < 0.0  # the track bends to starboard (south of an eastward course)


def test_4_manoeuvring_sway_forces_limit_the_sway_drift(roro):
    """Test 4: without the hull's sway force (a reaction to the wave forces) the ship drifts further sideways."""
    kwargs = dict(amplitude=1.5, omega=0.55, mu_deg=90.0)
    with_hull, _ = _run(roro, "5dof", 200.0, **kwargs)
    without, _ = _run(roro, "5dof", 200.0, without_hull_sway=True, **kwargs)
    # Sway drift: the distance travelled across the ship's own heading, ∫v dt (the track also bends with the
    # small steady heading error that a PD autopilot leaves, which is not sway).
    drift_with = abs(np.trapezoid(with_hull.states[:, 7], with_hull.times))
    drift_without = abs(np.trapezoid(without.states[:, 7], without.times))
    assert drift_without > 1.5 * drift_with
    assert np.std(without.states[:, 7]) > np.std(with_hull.states[:, 7])


def test_5_roll_decays_faster_with_the_manoeuvring_forces(roro):
    """Test 5: a calm-water roll decay loses amplitude faster in the 5-DOF unified model than in the 3-DOF one.

    Sway is free in 5 DOF, and the hull's sway force, acting below G, adds the moment −z_H Y_H against the roll.
    """
    remaining = {}
    for model in ("3dof", "5dof"):
        result, _ = _run(roro, model, 120.0, initial_roll_deg=10.0)
        roll = result.states[:, 3] - result.states[-1, 3]
        crossings = np.flatnonzero(np.diff(np.sign(roll)) != 0)
        period = 2.0 * float(np.mean(np.diff(result.times[crossings])))
        assert 12.0 < period < 17.0  # the ro-ro's roll period: 13 s without added inertia, 15 s with it
        remaining[model] = np.abs(roll[result.times > 80.0]).max() / math.radians(10.0)
    assert remaining["5dof"] < 0.9 * remaining["3dof"]


def test_6_exciting_forces_feed_the_energy_that_the_reaction_forces_dissipate(roro):
    """Test 6: the reaction forces are no larger than the exciting ones and act against the motion.

    In a steady regular-wave response the wave (Froude-Krylov, restoring, gravity, diffraction) loads do positive
    work on the ship and the reaction loads (radiation memory, viscous roll damping, hull, rudder) negative work,
    and the two balance over whole periods.
    """
    result, built = _run(roro, "5dof", 240.0, amplitude=1.0, omega=0.55, mu_deg=120.0)
    speed = roro.speed_from_froude(0.21)
    late = result.times > 120.0
    nu = result.states[late, 6:].copy()
    nu[:, 0] -= speed  # surge is held: work relative to the steady forward motion
    exciting_names = [name for name in result.forces if name.startswith("froude") or name in ("gravity",
                                                                                             "diffraction")]
    reaction_names = [name for name in ("memory", "roll_damping", "hull", "rudder") if name in result.forces]
    exciting = sum(result.forces[name][late] for name in exciting_names)
    reaction = sum(result.forces[name][late] for name in reaction_names)
    dofs = [2, 3, 4]  # heave, roll, pitch: the wave-driven motions
    power_exciting = float(np.mean(np.sum(exciting[:, dofs] * nu[:, dofs], axis=1)))
    power_reaction = float(np.mean(np.sum(reaction[:, dofs] * nu[:, dofs], axis=1)))
    assert power_exciting > 0.0 and power_reaction < 0.0
    for j in dofs:
        exciting_j = exciting[:, j] - exciting[:, j].mean()
        assert _amplitude(reaction[:, j]) <= _amplitude(exciting_j)
