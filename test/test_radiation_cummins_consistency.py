"""The time-domain model (Cummins memory, diffraction, nonlinear Froude-Krylov at a tiny amplitude) against the
linear frequency-domain method: both use the same strip-theory coefficients, so they must agree at zero speed."""

import math

import numpy as np
import pytest

from ship_sim_ros.analysis.linear import linear_response
from ship_sim_ros.analysis.response import regular_wave_response
from ship_sim_ros.physics.dynamics.assembly import zero_speed_retardation
from ship_sim_ros.physics.dynamics.rigid_body import Gravity, ShipDynamics, Simulation, dof_indices
from ship_sim_ros.physics.hydrodynamics.froude_krylov import FroudeKrylovRestoring
from ship_sim_ros.physics.hydrodynamics.radiation import MemoryForce
from ship_sim_ros.physics.hydrodynamics.strip_theory import StripTheory
from ship_sim_ros.physics.sea.waves import WaveField
from ship_sim_ros.physics.vessel.hydrostatics import HydrostaticModel, hydrostatics

CASES = [(0.5, 180.0), (0.8, 180.0), (0.6, 120.0), (1.0, 150.0)]


@pytest.mark.parametrize("omega, heading_deg", CASES)
def test_time_domain_equals_linear_method_at_zero_speed(box_barge, omega, heading_deg):
    amplitude = 0.01
    mu = math.radians(heading_deg)
    time = regular_wave_response(box_barge, omega, mu, amplitude, 0.0,
                                 blocked_dofs=dof_indices(("surge", "sway", "yaw")), dt=0.05, block_periods=4,
                                 min_periods=16)
    linear = linear_response(box_barge, np.array([omega]), mu, 0.0)
    k = omega**2 / box_barge.gravity
    heave_lin = abs(linear.motion[0, 2])
    pitch_lin = abs(linear.motion[0, 4]) / k
    nd = time.nondimensional()
    print(f"omega {omega}, mu {heading_deg}: heave time {nd['heave']:.4f} linear {heave_lin:.4f}; "
          f"pitch time {nd['pitch']:.4f} linear {pitch_lin:.4f} ({time.duration:.0f} s, converged {time.converged})")
    assert time.converged
    assert nd["heave"] == pytest.approx(heave_lin, rel=0.03)
    assert nd["pitch"] == pytest.approx(pitch_lin, rel=0.03)


@pytest.mark.parametrize("ship_name, speed, omega, heading_deg", [
    ("box_barge", 10.0 * 1852.0 / 3600.0, 0.6, 180.0), ("box_barge", 10.0 * 1852.0 / 3600.0, 0.8, 180.0),
    ("box_barge", 10.0 * 1852.0 / 3600.0, 0.6, 0.0), ("sspa2733_roro", 7.642, 0.6, 180.0),
    ("sspa2733_roro", 7.642, 0.45, 0.0)])
def test_time_domain_equals_linear_method_at_forward_speed(config_dir, ship_name, speed, omega, heading_deg):
    """At speed, STF's A35 = −U B33/ω², A55 = U² A33/ω², ... reach the time domain through the displacement
    convolutions of MemoryForce, and the body-frame added-mass terms are accounted for: heave and pitch agree with
    the linear method within 2 % (box barge at 10 kn, fore-aft symmetric; the ro-ro at Fn 0.21, asymmetric).

    (Kernels of velocities alone gave 1.3-1.8 times the strip-theory A35 and heave off by up to a factor of two near
    its cancellation at λ ≈ L, box barge ω 0.8 rad/s.)"""
    from ship_sim_ros.io.ship_file import load_ship

    ship = load_ship(config_dir / "ships" / f"{ship_name}.yaml")
    amplitude = 0.01
    mu = math.radians(heading_deg)
    time = regular_wave_response(ship, omega, mu, amplitude, speed,
                                 blocked_dofs=dof_indices(("surge", "sway", "yaw")), dt=0.1, block_periods=4,
                                 min_periods=16, max_duration=900.0)
    linear = linear_response(ship, np.array([omega]), mu, speed)
    heave_lin = abs(linear.motion[0, 2])
    pitch_lin = abs(linear.motion[0, 4]) / (omega**2 / ship.gravity)
    nd = time.nondimensional()
    print(f"{ship_name} omega {omega}, mu {heading_deg}: heave {nd['heave']:.4f}/{heave_lin:.4f}, "
          f"pitch {nd['pitch']:.4f}/{pitch_lin:.4f}")
    assert nd["heave"] == pytest.approx(heave_lin, rel=0.02)
    assert nd["pitch"] == pytest.approx(pitch_lin, rel=0.02)


def test_box_barge_heave_decay_includes_added_mass_and_radiation_damping(box_barge):
    """The decay oscillates near the frequency-domain natural frequency and decays at its damping ratio.

    A heave decay of the box is strongly damped (ζ ≈ 0.15), so its transient mixes frequencies around ω_n at
    which A33 and B33 differ: the comparison holds to 5 % in period and 15 % in damping ratio, while the
    rigid-body period (no added mass) is 30 % shorter and the undamped run would not decay at all.
    """
    ship = box_barge
    eq = HydrostaticModel(ship).equilibrium()
    strip = StripTheory(ship, equilibrium=eq)
    retardation = zero_speed_retardation(strip)
    dt = 0.02
    models = [FroudeKrylovRestoring(ship.body_mesh(), WaveField.calm(), ship.rho), Gravity(ship.mass.mass),
              MemoryForce(retardation, dt)]
    mass = ship.mass.mass_matrix() + retardation.added_mass_infinity
    dynamics = ShipDynamics(mass, ship.mass.mass, ship.mass.mass_matrix()[3:, 3:], models,
                            blocked_dofs=dof_indices(("surge", "sway", "roll", "pitch", "yaw")))
    state = np.zeros(12)
    state[2] = eq.z + 0.05
    result = Simulation(dynamics, state, dt=dt).run(40.0)
    heave = result.states[:, 2] - eq.z
    # Frequency-domain natural frequency: C33 = w^2 (m + A33(w)); damping ratio B33 / (2 w (m + A33)).
    c33 = ship.rho * ship.gravity * hydrostatics(ship).waterplane_area_m2
    omega = np.linspace(strip.omega[0], 3.0, 3000)
    added, damping = strip.coefficients(omega, 0.0)
    residual = c33 - omega**2 * (ship.mass.mass + added[:, 2, 2])
    w_n = float(omega[np.argmin(np.abs(residual))])
    a33, b33 = added[np.argmin(np.abs(residual)), 2, 2], damping[np.argmin(np.abs(residual)), 2, 2]
    zeta = b33 / (2 * w_n * (ship.mass.mass + a33))
    # Time domain: period from the first zero crossings, decay rate from successive peaks.
    up = np.flatnonzero((heave[:-1] < 0) & (heave[1:] >= 0))
    period = float(np.mean(np.diff(result.times[up[:3]])))
    peaks = [i for i in range(1, heave.size - 1)
             if heave[i] > heave[i - 1] and heave[i] >= heave[i + 1] and heave[i] > 0]
    decrement = math.log(heave[peaks[0]] / heave[peaks[1]])
    zeta_time = decrement / math.sqrt(4 * math.pi**2 + decrement**2)
    print(f"heave decay: period {period:.3f} s vs 2pi/w_n {2 * math.pi / w_n:.3f} s; damping ratio {zeta_time:.3f}"
          f" vs {zeta:.3f}; rigid-body period {2 * math.pi * math.sqrt(ship.mass.mass / c33):.3f} s")
    assert period == pytest.approx(2 * math.pi / w_n, rel=0.05)
    assert zeta_time == pytest.approx(zeta, rel=0.15)
    assert period > 1.3 * 2 * math.pi * math.sqrt(ship.mass.mass / c33)  # added mass lengthens it
