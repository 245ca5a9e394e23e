"""MMG manoeuvring model: frame conversion, force signs, KVLCC2 turning and zig-zag, cross-checks.

Sources of the reference values:

* KVLCC2 (L7 model) MMG coefficients: Yasukawa & Yoshimura (2015), "Introduction of MMG standard method for ship
  maneuvering predictions", J. Mar. Sci. Technol. 20:37-52 ("Y&Y"), as transcribed in shipmmg's test fixture
  (ShipMMG/shipmmg, tests/test_mmg_3dof.py) and in docs/references.md; x'_P = −0.48 (public codes also use
  −0.65 and −0.69), which matches the propeller position of config/ships/kvlcc2.yaml (0.175 m forward of the AP:
  (0.175 − 3.5)/7 = −0.475).
* Turning indices of the KVLCC2 35° turn (Y&Y 2015, simulated, L7 model): advance ≈ 3.1 L and tactical diameter
  ≈ 3.2-3.4 L, as relayed in the task brief; the paper's results section was not readable from this workplace, so
  these are the lead's reading, not checked here.
* Zig-zag: the 10°/10° and 20°/20° overshoots of the KVLCC2 free-running tests (SIMMAN 2008, MARIN) could not be
  retrieved from the reference corpora available here. The zig-zag tests therefore check the published IMO
  MSC.137(76) criteria, which KVLCC2 satisfies, and agreement with shipmmg's independent implementation driven by
  the same rudder history.
* Propeller revolutions: SIMMAN 2008/2020 run KVLCC2 at the revolutions that give longitudinal equilibrium at the
  approach speed (Fn 0.142, 1.18 m/s). With Y&Y's R'_0 = 0.022 that is 11.85 rps; the 17.95 rps of shipmmg's
  fixture would accelerate the model to 1.78 m/s on a straight course.
"""

from __future__ import annotations

import math
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from ship_sim_ros.analysis.manoeuvres import (
    MMGManoeuvringModel,
    simulate_mmg_3dof,
    surge_force,
    turning_circle_measures,
    zigzag_measures,
)
from ship_sim_ros.bench import shipmmg_parameters
from ship_sim_ros.io.ship_file import load_ship
from ship_sim_ros.physics.control.schedules import ZigzagSchedule, constant_rudder
from ship_sim_ros.physics.dynamics.rigid_body import ShipDynamics, Simulation
from ship_sim_ros.physics.manoeuvring.hull_forces import (
    MMG_SIGNS,
    HullManoeuvringForce,
    body_to_mmg,
    clarke_added_mass,
    hull_forces_mmg,
    kijima_hull_coefficients,
    mmg_kinematics,
    mmg_to_body,
)
from ship_sim_ros.physics.manoeuvring.propeller import PropellerForce
from ship_sim_ros.physics.manoeuvring.rudder import RudderActuator, RudderForce, fujii_lift_gradient, rudder_inflow
from ship_sim_ros.physics.vessel.manoeuvring_data import MMGHullCoefficients, PropellerParameters

L, D, VOLUME, X_G, K_ZZ, RHO = 7.0, 0.46, 3.27, 0.25, 1.75, 1000.0  # Y&Y 2015 particulars; kvlcc2.yaml (fresh water)


@pytest.fixture(scope="module")
def kvlcc2() -> MMGManoeuvringModel:
    ship_file = Path(__file__).resolve().parent.parent / "config" / "ships" / "kvlcc2.yaml"
    model = MMGManoeuvringModel.from_ship(load_ship(ship_file), approach_speed=1.179)
    assert (model.length, model.draught, model.volume, model.x_g, model.yaw_radius_of_gyration, model.rho) == (
        pytest.approx(L), pytest.approx(D), pytest.approx(VOLUME), pytest.approx(X_G), pytest.approx(K_ZZ, rel=1e-3),
        RHO)
    return model


@pytest.fixture(scope="module")
def turn_35(kvlcc2):
    out = {}
    for side in (1, -1):
        result = simulate_mmg_3dof(kvlcc2, constant_rudder(math.radians(35.0 * side)), 240.0, 0.1)
        x, y = result.positions_of(-kvlcc2.x_g)
        out[side] = (result, turning_circle_measures(result.times, x, y, result.heading))
    return out


def _state(u=0.0, v=0.0, r=0.0) -> np.ndarray:
    s = np.zeros(12)
    s[6], s[7], s[11] = u, v, r
    return s


# --- frames and signs -------------------------------------------------------------------------------------------

def test_frame_conversion_signs_and_round_trip():
    assert body_to_mmg([1.0, 2.0, 3.0]) == pytest.approx([1.0, -2.0, -3.0])  # u, v_mmg = -v, r_mmg = -r
    assert mmg_to_body([10.0, 20.0, 30.0]) == pytest.approx([10.0, -20.0, -30.0])  # X, Y = -Y_mmg, N = -N_mmg
    six = np.arange(1.0, 7.0)
    assert body_to_mmg(six) == pytest.approx(six * [1, -1, -1, 1, -1, -1])
    rng = np.random.default_rng(3)
    rows = rng.normal(size=(5, 6))
    assert mmg_to_body(body_to_mmg(rows)) == pytest.approx(rows)
    # A half turn about x: the MMG axes seen in body axes form a right-handed frame (det = +1).
    assert np.linalg.det(np.diag(MMG_SIGNS[:3])) == pytest.approx(1.0)
    with pytest.raises(ValueError):
        body_to_mmg([1.0, 2.0])


def test_kinematics_midship_velocity_and_drift_angle():
    # Bow swinging to port (r > 0) with G 0.25 m forward of midships: midships moves to starboard, v_m = v - x_G r.
    kin = mmg_kinematics(1.0, 0.0, 0.1, 0.25, 7.0)
    assert kin.r == pytest.approx(-0.1)
    assert kin.v_m == pytest.approx(0.025)  # to starboard in MMG axes
    assert kin.beta == pytest.approx(math.atan2(-0.025, 1.0))
    assert kin.r_dash == pytest.approx(-0.1 * 7.0 / math.hypot(1.0, 0.025))


def test_hull_force_equals_yy_polynomials_moved_to_g(kvlcc2):
    c = kvlcc2.hull
    hull = HullManoeuvringForce(c, L, D, X_G, RHO, lateral_force_height=-0.2, include_added_mass_coriolis=False)
    u, v, r = 1.1, 0.08, -0.03  # REP 103
    load = hull.force(_state(u, v, r), 0.0)
    vm = -v - X_G * (-r)  # MMG midship sway
    speed = math.hypot(u, vm)
    vd, rd = vm / speed, -r * L / speed
    q = 0.5 * RHO * L * D * speed**2
    y_mmg = q * (c.Y_v * vd + c.Y_r * rd + c.Y_vvv * vd**3 + c.Y_vvr * vd**2 * rd + c.Y_vrr * vd * rd**2
                 + c.Y_rrr * rd**3)
    n_mmg = q * L * (c.N_v * vd + c.N_r * rd + c.N_vvv * vd**3 + c.N_vvr * vd**2 * rd + c.N_vrr * vd * rd**2
                     + c.N_rrr * rd**3)
    x_mmg = q * (-c.R0 + c.X_vv * vd**2 + c.X_vr * vd * rd + c.X_rr * rd**2 + c.X_vvvv * vd**4)
    assert load[0] == pytest.approx(x_mmg)
    assert load[1] == pytest.approx(-y_mmg)
    assert load[5] == pytest.approx(-(n_mmg - X_G * y_mmg))
    assert load[3] == pytest.approx(0.2 * load[1])  # K = -z_H Y_H with z_H = -0.2 m
    assert load[[2, 4]] == pytest.approx([0.0, 0.0])


def test_hull_resists_sway_and_resistance_opposes_motion(kvlcc2):
    hull = HullManoeuvringForce(kvlcc2.hull, L, D, X_G, RHO)
    to_port = hull.force(_state(1.0, 0.1, 0.0), 0.0)
    assert to_port[1] < 0  # sway to port is resisted
    assert to_port[5] < 0  # N'_v < 0 (Munk moment): drifting to port, the bow turns to starboard, broadside on
    assert hull.force(_state(1.0), 0.0)[0] == pytest.approx(-0.022 * 0.5 * RHO * L * D)
    no_surge = HullManoeuvringForce(kvlcc2.hull, L, D, X_G, RHO, include_resistance=False)
    assert no_surge.force(_state(1.0), 0.0)[0] == pytest.approx(0.0)


def test_heel_of_hull_and_rudder_in_a_starboard_turn(kvlcc2):
    actuator = RudderActuator(max_rate=None)
    actuator.update(math.radians(20.0), 1.0)
    propeller = PropellerForce(kvlcc2.propeller, L, X_G, RHO, revolutions=kvlcc2.propeller_revolutions)
    rudder = RudderForce(kvlcc2.rudder, actuator, propeller, L, X_G, RHO)
    load = rudder.force(_state(1.179), 0.0)
    assert load[1] > 0 and load[5] < 0  # starboard rudder: force to port at the stern, bow swings to starboard
    assert load[3] > 0  # rudder force to port below G heels to starboard (inward) at the start of the turn
    # In the steady starboard turn the hull force points to starboard, below G: outward heel (port side down).
    hull = HullManoeuvringForce(kvlcc2.hull, L, D, X_G, RHO, kg=0.4069)
    steady = hull.force(_state(0.6, 0.12, -0.06), 0.0)
    assert steady[1] < 0 and steady[3] < 0


def test_positive_rudder_turns_to_starboard_negative_to_port(kvlcc2):
    for angle, turn in ((10.0, -1.0), (-10.0, 1.0)):
        result = simulate_mmg_3dof(kvlcc2, constant_rudder(math.radians(angle)), 20.0, 0.05)
        assert np.sign(result.r[-1]) == turn  # REP 103: r < 0 is a starboard (clockwise) turn
        assert np.sign(result.heading[-1]) == turn
        assert np.sign(result.y[-1]) == turn  # heading east, a starboard turn goes south (-y)


def test_6dof_dynamics_with_blocked_dofs_reproduces_the_3dof_run(kvlcc2):
    actuator = RudderActuator(max_rate=None)
    actuator.update(math.radians(35.0), 1.0)
    hull, propeller, rudder = kvlcc2.force_models(actuator)
    m = kvlcc2.mass
    inertia = np.diag([m * 0.508**2, m * K_ZZ**2, m * K_ZZ**2])
    mass_matrix = np.diag([m, m, m, inertia[0, 0], inertia[1, 1], inertia[2, 2]]) + hull.added_mass_matrix()
    dynamics = ShipDynamics(mass_matrix, m, inertia, [hull, propeller, rudder], blocked_dofs=[2, 3, 4])
    state = np.zeros(12)
    state[6] = kvlcc2.approach_speed
    run = Simulation(dynamics, state, dt=0.05).run(30.0)
    reference = simulate_mmg_3dof(kvlcc2, constant_rudder(math.radians(35.0)), 30.0, 0.05,
                                  actuator=RudderActuator(max_rate=None))
    assert run.column("x")[-1] == pytest.approx(reference.x[-1], abs=1e-9)
    assert run.column("y")[-1] == pytest.approx(reference.y[-1], abs=1e-9)
    assert run.column("yaw")[-1] == pytest.approx(reference.heading[-1], abs=1e-10)
    assert run.forces["rudder"][0, 3] > 0  # the roll moment is there for the 6-DOF model to use


# --- KVLCC2 against the literature and independent codes ------------------------------------------------------

def test_yaml_revolutions_are_the_self_propulsion_point(kvlcc2):
    n = kvlcc2.self_propulsion_revolutions()
    assert n == pytest.approx(kvlcc2.propeller_revolutions, rel=1e-3)
    assert surge_force(kvlcc2, kvlcc2.approach_speed, 17.95) > 0.5 * RHO * L * D * 1.179**2 * 0.022  # 17.95 rps
    straight = simulate_mmg_3dof(kvlcc2, constant_rudder(0.0), 60.0, 0.1)
    assert straight.u[-1] == pytest.approx(kvlcc2.approach_speed, rel=2e-3)
    assert np.max(np.abs(straight.y)) < 1e-9


def test_kvlcc2_35deg_turning_circle_against_yasukawa_yoshimura(turn_35):
    """Y&Y 2015 (simulated, L7, 35° starboard): advance ≈ 3.1 L, tactical diameter ≈ 3.2-3.4 L (see module doc)."""
    result, starboard = turn_35[1]
    lengths = starboard.in_lengths(L)
    assert lengths["advance"] == pytest.approx(3.1, rel=0.03)
    assert 3.2 * 0.97 <= lengths["tactical_diameter"] <= 3.4 * 1.03
    assert 0.3 * L < starboard.transfer < starboard.tactical_diameter / 2
    assert 0 < starboard.time_to_90 < starboard.time_to_180 < 70.0
    assert result.heading[-1] < -2.5 * math.pi  # a starboard turn under REP 103
    _, port = turn_35[-1]
    assert port.advance == pytest.approx(starboard.advance, rel=0.03)  # near-symmetric single-screw MMG model
    assert port.tactical_diameter == pytest.approx(starboard.tactical_diameter, rel=0.03)


def test_steady_turning_diameter_matches_the_speed_over_yaw_rate(turn_35):
    result, measures = turn_35[1]
    speed = math.hypot(result.u[-1], result.v[-1])
    assert measures.steady_turning_diameter == pytest.approx(2.0 * speed / abs(result.r[-1]), rel=0.02)
    assert measures.steady_turning_diameter < measures.tactical_diameter


def _midship_reference_rhs(ship: MMGManoeuvringModel, delta: float):
    """Y&Y 2015 eqs. 4-27 written directly in the MMG frame at midships: an independent formulation."""
    h, p, rr = ship.hull, ship.propeller, ship.rudder
    rho, n, xg = ship.rho, ship.propeller_revolutions, ship.x_g
    m = ship.mass
    s = 0.5 * rho * L**2 * D
    mx, my, jz, iz = h.m_x * s, h.m_y * s, h.J_z * s * L**2, m * K_ZZ**2
    a = np.array([[m + mx, 0, 0], [0, m + my, xg * m], [0, xg * m, iz + xg**2 * m + jz]])

    def rhs(t, y):
        u, vm, r, _, _, psi = y
        speed = math.hypot(u, vm)
        beta, vd, rd = math.atan2(-vm, u), vm / speed, r * L / speed
        q = 0.5 * rho * L * D * speed**2
        x_h = q * (-h.R0 + h.X_vv * vd**2 + h.X_vr * vd * rd + h.X_rr * rd**2 + h.X_vvvv * vd**4)
        y_h = q * (h.Y_v * vd + h.Y_r * rd + h.Y_vvv * vd**3 + h.Y_vvr * vd**2 * rd + h.Y_vrr * vd * rd**2
                   + h.Y_rrr * rd**3)
        n_h = q * L * (h.N_v * vd + h.N_r * rd + h.N_vvv * vd**3 + h.N_vvr * vd**2 * rd + h.N_vrr * vd * rd**2
                       + h.N_rrr * rd**3)
        bp = beta - p.x_P * rd
        c2 = p.C2_plus if bp > 0 else p.C2_minus
        wp = 1 - (1 - p.wake_fraction) * (1 + (1 - math.exp(-p.C1 * abs(bp))) * (c2 - 1))
        j = (1 - wp) * u / (n * p.diameter)
        kt = p.k0 + p.k1 * j + p.k2 * j * j
        x_p = (1 - p.thrust_deduction) * rho * kt * n * n * p.diameter**4
        eta = p.diameter / rr.span
        ur = u * (1 - wp) * rr.epsilon * math.sqrt(
            eta * (1 + rr.kappa * (math.sqrt(1 + 8 * kt / (math.pi * j * j)) - 1)) ** 2 + 1 - eta)
        br = beta - rr.l_R * rd
        vr = speed * (rr.gamma_minus if br < 0 else rr.gamma_plus) * br
        fn = 0.5 * rho * rr.area * (ur**2 + vr**2) * rr.lift_gradient * math.sin(delta - math.atan2(vr, ur))
        x_r = -(1 - rr.t_R) * fn * math.sin(delta)
        y_r = -(1 + rr.a_H) * fn * math.cos(delta)
        n_r = -(rr.x_R + rr.a_H * rr.x_H) * L * fn * math.cos(delta)
        b = [x_h + x_p + x_r + (m + my) * vm * r + xg * m * r * r, y_h + y_r - (m + mx) * u * r,
             n_h + n_r - xg * m * u * r]
        du, dv, dr = np.linalg.solve(a, b)
        return [du, dv, dr, u * math.cos(psi) - vm * math.sin(psi), u * math.sin(psi) + vm * math.cos(psi), r]

    return rhs


def test_matches_an_independent_midship_mmg_formulation(kvlcc2):
    ship = replace(kvlcc2, rudder_max_rate=None)
    delta = math.radians(35.0)
    ours = simulate_mmg_3dof(ship, constant_rudder(delta), 60.0, 0.02)
    x_mid, y_mid = ours.positions_of(-ship.x_g)
    ref = solve_ivp(_midship_reference_rhs(ship, delta), (0.0, 60.0), [ship.approach_speed, 0, 0, -ship.x_g, 0, 0],
                    rtol=1e-10, atol=1e-12, t_eval=ours.times[::50])
    # MMG axes are y to starboard and yaw to starboard: y_ENU = -y_mmg and psi = -psi_mmg.
    assert x_mid[::50] == pytest.approx(ref.y[3], abs=1e-6 * L)
    assert y_mid[::50] == pytest.approx(-ref.y[4], abs=1e-6 * L)
    assert ours.heading[::50] == pytest.approx(-ref.y[5], abs=1e-7)


@pytest.mark.parametrize("x_g", [X_G, 0.0])
def test_turning_trajectory_agrees_with_shipmmg(kvlcc2, x_g):
    """shipmmg's wake model is w_P0 exp(−4β_P²) and it takes β from v − x_G r with its midship v, so the match is
    exact only at x_G = 0; at the real x_G it stays within 1 % of L."""
    shipmmg_3dof = pytest.importorskip("shipmmg.mmg_3dof")
    ship = replace(kvlcc2, x_g=x_g, rudder_max_rate=None,
                   propeller=replace(kvlcc2.propeller, wake_model="exponential"))
    duration, delta = 80.0, math.radians(35.0)
    ours = simulate_mmg_3dof(ship, constant_rudder(delta), duration, 0.02)
    x_mid, y_mid = ours.positions_of(-x_g)
    basic, manoeuvring = shipmmg_parameters(shipmmg_3dof, ship, x_g, 1.27)
    times = np.linspace(0.0, duration, 401)
    sol = shipmmg_3dof.simulate_mmg_3dof(basic, manoeuvring, times, np.full(times.size, delta),
                                         np.full(times.size, ship.propeller_revolutions), u0=ship.approach_speed,
                                         x0=-x_g, ρ=ship.rho, rtol=1e-10, atol=1e-12)
    theirs = sol.sol(times)
    gap = np.hypot(np.interp(times, ours.times, x_mid) - theirs[3], np.interp(times, ours.times, y_mid) + theirs[4])
    assert np.max(gap) < (0.01 if x_g else 1e-6) * L
    assert abs(ours.heading[-1] + theirs[5][-1]) < math.radians(0.5)


@pytest.mark.parametrize("angle_deg", [10.0, 20.0])
def test_zigzag_overshoots(kvlcc2, angle_deg):
    """IMO MSC.137(76): L/V = 7/1.179 = 5.9 s < 10 s, so the 10°/10° first overshoot must not exceed 10° and the
    second 25°, and the 20°/20° first overshoot 25° (the cross-check against shipmmg is the next test)."""
    angle = math.radians(angle_deg)
    result = simulate_mmg_3dof(kvlcc2, ZigzagSchedule(angle, angle), 110.0, 0.05)
    z = zigzag_measures(result.times, result.heading, angle)
    assert len(z.executes) >= 5
    assert 0.0 < z.first_overshoot < math.radians(10.0 if angle_deg == 10.0 else 25.0)
    assert 0.0 < z.second_overshoot < math.radians(25.0)
    assert 0.0 < z.initial_turning_time < z.time_to_first_check < z.period
    assert result.command[0] > 0 and result.heading[int(round(z.executes[1] / 0.05)) - 1] < 0  # starboard first
    port = simulate_mmg_3dof(kvlcc2, ZigzagSchedule(angle, angle, starboard_first=False), 55.0, 0.05)
    zp = zigzag_measures(port.times, port.heading, angle)
    assert zp.first_overshoot > 0 and port.heading[200] > 0


@pytest.mark.parametrize("angle_deg", [10.0, 20.0])
def test_zigzag_heading_agrees_with_shipmmg(kvlcc2, angle_deg):
    """The zig-zag heading record and overshoots against shipmmg's independent implementation driven by our
    rate-limited rudder history (skipped, and reported so, when shipmmg is not installed)."""
    shipmmg_3dof = pytest.importorskip("shipmmg.mmg_3dof")
    angle = math.radians(angle_deg)
    # shipmmg's model coincides with ours for x_G = 0 and its exponential wake (see the turning test).
    ship = replace(kvlcc2, propeller=replace(kvlcc2.propeller, wake_model="exponential"), x_g=0.0)
    duration, dt = 105.0, 0.05
    ours = simulate_mmg_3dof(ship, ZigzagSchedule(angle, angle), duration, dt)
    basic, manoeuvring = shipmmg_parameters(shipmmg_3dof, ship, 0.0, 1.27)
    # Our rudder is piecewise constant over each step: give shipmmg the same history at step midpoints.
    times = np.concatenate([[0.0], ours.times[:-1] + 0.5 * dt, [duration]])
    rudder = np.concatenate([[ours.rudder[0]], ours.rudder[:-1], [ours.rudder[-2]]])
    sol = shipmmg_3dof.simulate_mmg_3dof(basic, manoeuvring, times, rudder, np.full(times.size,
                                         ship.propeller_revolutions), u0=ship.approach_speed, ρ=ship.rho,
                                         rtol=1e-9, atol=1e-11, max_step=dt)
    theirs = -sol.sol(ours.times)[5]
    mine = zigzag_measures(ours.times, ours.heading, angle)
    ref = zigzag_measures(ours.times, theirs, angle)
    assert mine.second_overshoot is not None and ref.second_overshoot is not None
    assert mine.first_overshoot == pytest.approx(ref.first_overshoot, abs=math.radians(0.01))
    assert mine.second_overshoot == pytest.approx(ref.second_overshoot, abs=math.radians(0.01))
    assert np.max(np.abs(ours.heading - theirs)) < math.radians(0.01)


# --- empirical derivatives --------------------------------------------------------------------------------------

def test_kijima_linear_derivatives_and_added_masses_near_kvlcc2_captive_data(kvlcc2):
    empirical = kijima_hull_coefficients(L, 1.27, D, 0.810, VOLUME, resistance=0.022)
    captive = kvlcc2.hull
    for name, tolerance in (("Y_v", 0.35), ("Y_r", 0.3), ("N_v", 0.1), ("N_r", 0.15), ("Y_vvr", 0.15),
                            ("m_y", 0.15), ("J_z", 0.2)):
        assert getattr(empirical, name) == pytest.approx(getattr(captive, name), rel=tolerance), name
    assert np.sign(empirical.Y_vrr) == np.sign(captive.Y_vrr)
    assert np.sign(empirical.N_vrr) == np.sign(captive.N_vrr)
    assert clarke_added_mass(L, 1.27, D, 0.810)[0] == pytest.approx(empirical.m_y)


def test_kijima_hull_gives_a_plausible_kvlcc2_turn(kvlcc2, turn_35):
    empirical = kijima_hull_coefficients(L, 1.27, D, 0.810, VOLUME, resistance=0.022)
    ship = replace(kvlcc2, hull=empirical)
    ship = replace(ship, propeller_revolutions=ship.self_propulsion_revolutions())
    result = simulate_mmg_3dof(ship, constant_rudder(math.radians(35.0)), 80.0, 0.05)
    x, y = result.positions_of(-ship.x_g)
    measures = turning_circle_measures(result.times, x, y, result.heading)
    captive = turn_35[1][1]
    assert measures.advance == pytest.approx(captive.advance, rel=0.2)
    assert measures.tactical_diameter == pytest.approx(captive.tactical_diameter, rel=0.2)


def test_hull_coefficients_from_mapping_rejects_unknown_keys():
    assert MMGHullCoefficients.from_mapping({"Y_v": -0.3}).Y_v == -0.3
    with pytest.raises(ValueError, match="Yv"):
        MMGHullCoefficients.from_mapping({"Yv": -0.3})


def test_hull_forces_scale_with_speed_squared(kvlcc2):
    slow = hull_forces_mmg(kvlcc2.hull, mmg_kinematics(0.5, 0.05, 0.01, X_G, L), L, D, RHO)
    fast = hull_forces_mmg(kvlcc2.hull, mmg_kinematics(1.0, 0.10, 0.02, X_G, L), L, D, RHO)
    assert np.array(fast) == pytest.approx(4.0 * np.array(slow))


# --- twin screws and twin rudders -------------------------------------------------------------------------------

def test_twin_screws_and_rudders(kvlcc2):
    p = kvlcc2.propeller
    single = PropellerForce(p, L, X_G, RHO, revolutions=10.0)
    twin = PropellerForce(p, L, X_G, RHO, revolutions=10.0, positions=[(-3.3, 0.3, -0.2), (-3.3, -0.3, -0.2)])
    state = _state(1.0)
    assert twin.force(state, 0.0)[0] == pytest.approx(2.0 * single.force(state, 0.0)[0])
    assert twin.force(state, 0.0)[5] == pytest.approx(0.0, abs=1e-12)
    assert twin.force(state, 0.0)[4] < 0  # thrust line below G: bow-up pitch moment (negative M)
    twin.revolutions = [12.0, 8.0]  # port screw faster
    assert twin.force(state, 0.0)[5] < 0  # turns the bow to starboard
    twin_rudder = replace(kvlcc2.rudder, lateral_offsets=(0.3, -0.3))
    actuator = RudderActuator(max_rate=None, angle=math.radians(15.0))
    twin.revolutions = 10.0
    one = RudderForce(kvlcc2.rudder, actuator, single, L, X_G, RHO).force(state, 0.0)
    two = RudderForce(twin_rudder, actuator, twin, L, X_G, RHO).force(state, 0.0)
    assert two[[0, 1, 3, 5]] == pytest.approx(2.0 * one[[0, 1, 3, 5]])
    # Each rudder sits in the slipstream of its own screw and adds the yaw moment of its drag, -y X.
    twin.revolutions = [12.0, 0.0]
    uneven = RudderForce(twin_rudder, actuator, twin, L, X_G, RHO).force(state, 0.0)
    parts = []
    for n in (12.0, 0.0):
        single.revolutions = n
        parts.append(RudderForce(kvlcc2.rudder, actuator, single, L, X_G, RHO).force(state, 0.0))
    assert uneven[[0, 1, 3]] == pytest.approx((parts[0] + parts[1])[[0, 1, 3]])
    assert uneven[5] == pytest.approx(parts[0][5] + parts[1][5] - 0.3 * parts[0][0] + 0.3 * parts[1][0])
    assert abs(parts[0][1]) > 2.0 * abs(parts[1][1])  # the slipstream matters


def test_propeller_wake_models():
    mmg = PropellerParameters(0.2, 0.3, -0.3, -0.1, 0.2, 0.4, wake_model="mmg", C1=2.0, C2_plus=1.6, C2_minus=1.1)
    exponential = replace(mmg, wake_model="exponential")
    assert mmg.wake(0.0) == pytest.approx(0.4) and exponential.wake(0.0) == pytest.approx(0.4)
    assert mmg.wake(0.3) == pytest.approx(1 - 0.6 * (1 + (1 - math.exp(-0.6)) * 0.6))
    assert mmg.wake(-0.3) == pytest.approx(1 - 0.6 * (1 + (1 - math.exp(-0.6)) * 0.1))
    assert exponential.wake(0.3) == pytest.approx(0.4 * math.exp(-0.36))
    force = PropellerForce(mmg, 7.0, revolutions=0.0)
    assert force.force(_state(1.0), 0.0) == pytest.approx(np.zeros(6))
    with pytest.raises(ValueError):
        replace(mmg, wake_model="hirano")


def test_rudder_inflow_limits_and_lift_gradient(kvlcc2):
    assert fujii_lift_gradient(1.827) == pytest.approx(2.747, rel=1e-3)  # KVLCC2's measured f_alpha
    kin = mmg_kinematics(1.0, 0.0, 0.0, X_G, L)
    rudder = kvlcc2.rudder
    u_r, v_r = rudder_inflow(kin, rudder, 0.4, 0.0, 0.0, 0.216)  # no slipstream: u_R = eps (1 - w_P) u
    assert (u_r, v_r) == pytest.approx((1.09 * 0.6, 0.0))
    j, k_t, n = 0.25, 0.2, 12.0
    u_j = 0.6 * 1.0
    eta = 0.216 / 0.345
    expected = 1.09 * u_j * math.sqrt(eta * (1 + 0.5 * (math.sqrt(1 + 8 * k_t / (math.pi * j * j)) - 1)) ** 2
                                      + 1 - eta)
    u_r, _ = rudder_inflow(kin, rudder, 0.4, k_t, u_j / (j * 0.216), 0.216)
    assert u_r == pytest.approx(expected, rel=1e-12)
    bollard = rudder_inflow(mmg_kinematics(0.0, 0.0, 0.0, X_G, L), rudder, 0.4, 0.29, n, 0.216)[0]
    assert bollard == pytest.approx(1.09 * math.sqrt(0.216 / 0.345) * 0.5 * math.sqrt(8 * 0.29 / math.pi) * n * 0.216)
