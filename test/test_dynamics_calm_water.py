"""Rigid-body dynamics with the restoring model only: equilibrium is kept, natural periods are analytic."""

import math

import numpy as np
import pytest

from ship_sim_ros.physics.dynamics.rigid_body import Gravity, ShipDynamics, Simulation, dof_indices
from ship_sim_ros.physics.hydrodynamics.froude_krylov import FroudeKrylovRestoring
from ship_sim_ros.physics.sea.waves import WaveField
from ship_sim_ros.physics.vessel.hydrostatics import HydrostaticModel, hydrostatics


def _simulation(ship, blocked=(), dt=0.05, disturbance=None):
    models = [FroudeKrylovRestoring(ship.body_mesh(), WaveField.calm(), ship.rho),
              Gravity(ship.mass.mass, ship.gravity)]
    mass = ship.mass.mass_matrix()
    dynamics = ShipDynamics(mass, ship.mass.mass, mass[3:, 3:], models, blocked_dofs=dof_indices(blocked))
    eq = HydrostaticModel(ship).equilibrium()
    state = np.zeros(12)
    state[2], state[3], state[4] = eq.z, eq.roll, eq.pitch
    if disturbance:
        for index, value in disturbance.items():
            state[index] += value
    return Simulation(dynamics, state, dt=dt), state.copy()


def _period_from_zero_crossings(t, x):
    x = x - x.mean()
    up = np.flatnonzero((x[:-1] < 0) & (x[1:] >= 0))
    times = t[up] - x[up] * (t[up + 1] - t[up]) / (x[up + 1] - x[up])
    return float(np.mean(np.diff(times)))


def test_hull_at_rest_stays_in_equilibrium_for_1000_s(roro):
    sim, start = _simulation(roro, dt=0.1)
    result = sim.run(1000.0, record_every=100)
    drift = np.abs(result.states - start)
    print(f"max drift over 1000 s: position {drift[:, :3].max():.2e} m, angles {drift[:, 3:6].max():.2e} rad")
    assert drift[:, :3].max() < 1e-6
    assert drift[:, 3:6].max() < 1e-6


@pytest.mark.parametrize("ship_name", ["box_barge", "roro"])
def test_undamped_heave_period_is_analytic(request, ship_name):
    ship = request.getfixturevalue(ship_name)
    hs = hydrostatics(ship)
    stiffness = ship.rho * ship.gravity * hs.waterplane_area_m2
    expected = 2 * math.pi * math.sqrt(ship.mass.mass / stiffness)
    sim, _ = _simulation(ship, blocked=("surge", "sway", "roll", "pitch", "yaw"), dt=expected / 200,
                         disturbance={2: 0.001 * ship.draught})
    result = sim.run(6 * expected)
    period = _period_from_zero_crossings(result.times, result.states[:, 2])
    print(f"{ship.name}: heave period {period:.4f} s, 2 pi sqrt(m/C33) = {expected:.4f} s")
    assert period == pytest.approx(expected, rel=0.01)


@pytest.mark.parametrize("ship_name", ["box_barge", "roro"])
def test_undamped_roll_period_is_analytic(request, ship_name):
    ship = request.getfixturevalue(ship_name)
    hs = hydrostatics(ship)
    inertia = ship.mass.mass * ship.mass.radii_of_gyration[0] ** 2
    stiffness = ship.mass.mass * ship.gravity * hs.GMt_m
    expected = 2 * math.pi * math.sqrt(inertia / stiffness)
    sim, _ = _simulation(ship, blocked=("surge", "sway", "heave", "pitch", "yaw"), dt=expected / 200,
                         disturbance={3: math.radians(0.5)})
    result = sim.run(4 * expected)
    period = _period_from_zero_crossings(result.times, result.states[:, 3])
    print(f"{ship.name}: roll period {period:.4f} s, 2 pi sqrt(I44/(m g GM)) = {expected:.4f} s")
    assert period == pytest.approx(expected, rel=0.01)


def test_blocked_dofs_keep_their_velocity(box_barge):
    sim, start = _simulation(box_barge, blocked=("surge", "sway", "yaw"), disturbance={6: 2.0, 3: 0.05})
    result = sim.run(20.0)
    assert np.allclose(result.states[:, 6], 2.0)
    assert np.allclose(result.states[:, [7, 11]], 0.0)
    # Surge at 2 m/s moves G forward (east at heading 0) by 2 m/s x 20 s.
    assert result.states[-1, 0] == pytest.approx(40.0, rel=1e-3)


def test_run_records_every_force_model(box_barge):
    sim, _ = _simulation(box_barge)
    result = sim.run(1.0)
    assert set(result.forces) == {"froude_krylov", "gravity"}
    # In equilibrium buoyancy balances weight at every sample.
    total = result.forces["froude_krylov"] + result.forces["gravity"]
    assert np.allclose(total, 0.0, atol=1e-6 * box_barge.mass.mass * box_barge.gravity)
    assert result.forces["gravity"].shape == (result.times.size, 6)
