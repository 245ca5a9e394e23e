"""The nonlinear Froude-Krylov integration tends to linear Froude-Krylov theory for a fixed box in a long, low
wave; and on the ro-ro in head waves the restoring moment depends on where the crest is (parametric roll)."""

import math

import numpy as np
import pytest
from scipy import integrate

from ship_sim_ros.io.config import package_config_dir
from ship_sim_ros.io.ship_file import load_ship
from ship_sim_ros.physics.common.constants import GRAVITY
from ship_sim_ros.physics.hydrodynamics.froude_krylov import FroudeKrylovRestoring
from ship_sim_ros.physics.sea.waves import WaveField
from ship_sim_ros.physics.vessel.hydrostatics import HydrostaticModel

L, B, T, RHO = 100.0, 10.0, 3.0, 1025.0


def _first_harmonic_amplitudes(ship, waves, omega, n=64):
    model = FroudeKrylovRestoring(ship.body_mesh(), waves, ship.rho)
    state = np.zeros(12)
    state[2] = HydrostaticModel(ship).equilibrium().z
    period = 2 * math.pi / omega
    loads = np.array([model.force(state, t) for t in np.arange(n) * period / n])
    return 2 * np.abs(np.fft.rfft(loads, axis=0)[1]) / n


@pytest.mark.parametrize("wavelength_over_length", [2.0, 4.0])
def test_fixed_box_in_head_waves_matches_linear_froude_krylov(box_barge, wavelength_over_length):
    a = 0.02
    k = 2 * math.pi / (wavelength_over_length * L)
    omega = math.sqrt(GRAVITY * k)
    amp = _first_harmonic_amplitudes(box_barge, WaveField.regular(a, omega, math.pi), omega)
    rho_g_a = RHO * GRAVITY * a
    # Linear FK: dynamic pressure rho g a e^{kz} cos(...) over the mean wetted box (bottom and ends).
    heave = rho_g_a * math.exp(-k * T) * B * (2 / k) * math.sin(k * L / 2)
    surge = rho_g_a * B * (1 - math.exp(-k * T)) / k * 2 * math.sin(k * L / 2)
    # Pitch about G (on the waterline, KG = T): bottom −∫x p dA, plus ends z F_x.
    bottom = rho_g_a * math.exp(-k * T) * B * 2 * (math.sin(k * L / 2) / k**2 - L / 2 * math.cos(k * L / 2) / k)
    ends = rho_g_a * B * 2 * math.sin(k * L / 2) * integrate.quad(lambda z: -z * math.exp(k * z), -T, 0)[0]
    pitch = bottom - ends
    print(f"lambda/L {wavelength_over_length}: heave {amp[2]:.4e} vs {heave:.4e}, surge {amp[0]:.4e} vs {surge:.4e},"
          f" pitch {amp[4]:.4e} vs {abs(pitch):.4e}")
    assert amp[2] == pytest.approx(heave, rel=0.02)
    assert amp[0] == pytest.approx(surge, rel=0.02)
    assert amp[4] == pytest.approx(abs(pitch), rel=0.02)
    assert amp[1] < 1e-6 * heave and amp[3] < 1e-6 * heave * L


def test_fixed_box_in_beam_waves_matches_linear_froude_krylov(box_barge):
    a = 0.02
    k = 2 * math.pi / (4 * B)
    omega = math.sqrt(GRAVITY * k)
    amp = _first_harmonic_amplitudes(box_barge, WaveField.regular(a, omega, math.pi / 2), omega)
    rho_g_a = RHO * GRAVITY * a
    sway = rho_g_a * L * (1 - math.exp(-k * T)) / k * 2 * math.sin(k * B / 2)
    heave = rho_g_a * math.exp(-k * T) * L * (2 / k) * math.sin(k * B / 2)
    print(f"beam: sway {amp[1]:.4e} vs {sway:.4e}, heave {amp[2]:.4e} vs {heave:.4e}")
    assert amp[1] == pytest.approx(sway, rel=0.02)
    assert amp[2] == pytest.approx(heave, rel=0.02)


def test_roro_gm_differs_between_crest_and_trough_amidships(roro):
    # Head waves of the ship's length and steepness H/lambda = 1/40, crest or trough at G, quasi-static
    # balance of heave and pitch on the frozen wave.
    wavelength = roro.length
    omega = math.sqrt(GRAVITY * 2 * math.pi / wavelength)
    waves = WaveField.regular(wavelength / 80, omega, math.pi)
    calm = HydrostaticModel(roro)
    gm_calm = calm.metacentric_height(calm.equilibrium())
    values = {}
    for name, t in {"crest": 0.0, "trough": math.pi / omega}.items():
        model = HydrostaticModel(roro, waves, t)
        values[name] = model.metacentric_height(model.equilibrium(roll=0.0))
    print(f"ro-ro GM: calm {gm_calm:.3f} m, crest amidships {values['crest']:.3f} m,"
          f" trough amidships {values['trough']:.3f} m")
    assert gm_calm == pytest.approx(1.54, rel=0.01)
    # The waterplane narrows at the fine ends in the trough-at-ends (crest amidships) case: GM drops.
    assert values["crest"] < gm_calm < values["trough"]
    assert values["trough"] - values["crest"] > 0.2 * gm_calm


@pytest.mark.parametrize("depth", [math.inf, 40.0])
def test_fused_regular_wave_kernel_equals_pressure_integration_of_the_wave_field(depth):
    """The compiled regular-wave path (vertex phases relative to G) integrates WaveField's own pressure."""
    from ship_sim_ros.physics.common.kinematics import rotation_matrix

    ship = load_ship(package_config_dir() / "ships" / "sspa2733_roro.yaml")
    waves = WaveField.regular(2.0, 0.6, math.radians(40.0), depth=depth)
    model = FroudeKrylovRestoring(ship.body_mesh(), waves, ship.rho)
    integrator = model.integrator
    rng = np.random.default_rng(11)
    for _ in range(10):
        state = np.zeros(12)
        state[:6] = [rng.uniform(-3e3, 3e3), rng.uniform(-3e3, 3e3), rng.normal(6.7, 1.0), rng.normal(0, 0.2),
                     rng.normal(0, 0.05), rng.uniform(-3, 3)]
        t = rng.uniform(0, 5e3)
        rotation = rotation_matrix(*state[3:6])
        x, y, z = integrator.world_coordinates(rotation, state[:3])
        zeta, pressure = waves.elevation_and_pressure(x, y, z, t, ship.rho)
        reference = integrator.loads(zeta - z, pressure)
        scale = np.abs(reference).max()
        np.testing.assert_allclose(model.force(state, t), reference, rtol=0, atol=1e-11 * scale)


@pytest.mark.parametrize("precision, depth, tolerance", [("double", math.inf, 1e-11), ("double", 40.0, 1e-11),
                                                         ("mixed", math.inf, 2e-6), ("mixed", 40.0, 2e-6)])
def test_fused_irregular_kernel_equals_pressure_integration_of_the_wave_field(precision, depth, tolerance):
    """The compiled N ≥ 2 path (phases relative to G) integrates WaveField's own pressure (centroid phases)."""
    from ship_sim_ros.physics.common.kinematics import rotation_matrix

    ship = load_ship(package_config_dir() / "ships" / "sspa2733_roro.yaml")
    rng = np.random.default_rng(4)
    n = 40
    waves = WaveField(rng.uniform(0.05, 0.3, n), rng.uniform(0.3, 1.6, n), rng.uniform(-math.pi, math.pi, n),
                      rng.uniform(0, 2 * math.pi, n), depth, precision=precision)
    model = FroudeKrylovRestoring(ship.body_mesh(), waves, ship.rho)
    integrator = model.integrator
    for _ in range(6):
        state = np.zeros(12)
        state[:6] = [rng.uniform(-2e3, 2e3), rng.uniform(-2e3, 2e3), rng.normal(6.7, 1.0), rng.normal(0, 0.2),
                     rng.normal(0, 0.05), rng.uniform(-3, 3)]
        t = rng.uniform(0, 3e3)
        x, y, z = integrator.world_coordinates(rotation_matrix(*state[3:6]), state[:3])
        zeta, pressure = waves.elevation_and_pressure(x, y, z, t, ship.rho)
        reference = integrator.loads(zeta - z, pressure)
        np.testing.assert_allclose(model.force(state, t), reference, rtol=0, atol=tolerance * np.abs(reference).max())
