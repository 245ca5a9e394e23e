"""Physical checks of the linear (Airy) wave field in ship_sim_ros.physics.sea.waves."""

from __future__ import annotations

import math
import pickle

import numpy as np
import pytest

from ship_sim_ros.physics.common.constants import GRAVITY, RHO_SEAWATER
from ship_sim_ros.physics.sea.spectra import irregular_sea
from ship_sim_ros.physics.sea.waves import WaveField, encounter_frequency, wavenumber

G = GRAVITY
RHO = RHO_SEAWATER
DEPTHS = [math.inf, 25.0]


def _depth_factors(k: float, z: np.ndarray, depth: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Unstretched textbook factors cosh k(z+h)/cosh kh, cosh k(z+h)/sinh kh, sinh k(z+h)/sinh kh."""
    if math.isinf(depth):
        e = np.exp(k * z)
        return e, e, e
    return (
        np.cosh(k * (z + depth)) / np.cosh(k * depth),
        np.cosh(k * (z + depth)) / np.sinh(k * depth),
        np.sinh(k * (z + depth)) / np.sinh(k * depth),
    )


# ----------------------------------------------------------------------------- dispersion
def test_deep_water_dispersion_is_omega_squared_over_g() -> None:
    omega = np.linspace(0.05, 4.0, 50)
    np.testing.assert_allclose(wavenumber(omega), omega**2 / G, rtol=1e-15)
    # Finite depth is deep water once k h is large (here k h > 80, tanh = 1 to machine precision) ...
    short = omega[omega > 0.4]
    np.testing.assert_allclose(wavenumber(short, depth=5000.0), short**2 / G, rtol=1e-14)
    # ... but not for waves tens of kilometres long (ω = 0.05 rad/s: k h ≈ 1.3 in 5 km of water).
    assert float(wavenumber(0.05, depth=5000.0)) > 1.1 * 0.05**2 / G


@pytest.mark.parametrize("depth", [0.3, 2.0, 10.0, 50.0, 400.0])
def test_finite_depth_dispersion_relation_holds(depth: float) -> None:
    omega = np.geomspace(1e-3, 6.0, 400)
    k = wavenumber(omega, depth)
    np.testing.assert_allclose(G * k * np.tanh(k * depth), omega**2, rtol=1e-12)
    assert np.all(np.diff(k) > 0.0)  # shorter waves at higher frequency
    assert np.all(k >= omega**2 / G * (1.0 - 1e-15))  # finite depth shortens the waves


def test_shallow_water_celerity_is_sqrt_gh() -> None:
    depth = 2.0
    omega = 0.005  # k h ≈ 2e-3
    k = float(wavenumber(omega, depth))
    assert omega / k == pytest.approx(math.sqrt(G * depth), rel=1e-5)


def test_wavelength_matches_linear_wave_tables() -> None:
    # h = 10 m, T = 10 s: h/L0 = 0.0641 gives h/L = 0.1083 in the linear-wave tables, L = 92.3 m.
    length = 2.0 * math.pi / float(wavenumber(2.0 * math.pi / 10.0, 10.0))
    assert length == pytest.approx(92.3, abs=0.2)


def test_wavenumber_is_vectorised_and_rejects_bad_input() -> None:
    omega = np.full((3, 4), 0.8)
    assert wavenumber(omega, 30.0).shape == (3, 4)
    assert float(wavenumber(0.0, 30.0)) == 0.0
    with pytest.raises(ValueError):
        wavenumber(-1.0)
    with pytest.raises(ValueError):
        wavenumber(1.0, depth=0.0)


# ----------------------------------------------------------------------------- elevation
@pytest.mark.parametrize("depth", DEPTHS)
def test_regular_wave_elevation_equals_closed_form(depth: float) -> None:
    a, omega, beta, eps = 1.7, 0.55, 0.7, 0.4
    wave = WaveField.regular(a, omega, beta, eps, depth)
    k = float(wavenumber(omega, depth))
    rng = np.random.default_rng(3)
    x, y = rng.uniform(-300, 300, (2, 200))
    for t in (0.0, 13.7, 1000.0):
        expected = a * np.cos(k * (x * math.cos(beta) + y * math.sin(beta)) - omega * t + eps)
        np.testing.assert_allclose(wave.elevation(x, y, t), expected, rtol=0, atol=1e-12)


@pytest.mark.parametrize("precision", ["double", "mixed"])
def test_irregular_elevation_is_superposition_of_components(precision: str) -> None:
    a = np.array([0.5, 0.2, 1.0, 0.05, 0.3])
    w = np.array([0.4, 0.7, 0.55, 1.6, 0.9])
    beta = np.array([0.0, 1.0, -2.0, 3.0, 0.3])
    eps = np.array([0.1, 2.0, 4.0, 5.5, 1.0])
    field = WaveField(a, w, beta, eps, precision=precision)
    rng = np.random.default_rng(5)
    x, y = rng.uniform(-150, 150, (2, 300)) + np.array([[2.0e4], [-3.0e3]])  # far from the origin
    t = 4321.0
    k = w**2 / G
    phase = np.multiply.outer(x, k * np.cos(beta)) + np.multiply.outer(y, k * np.sin(beta)) - w * t + eps
    expected = np.cos(phase) @ a
    tolerance = 1e-11 if precision == "double" else 2e-6 * a.sum()
    np.testing.assert_allclose(field.elevation(x, y, t), expected, rtol=0, atol=tolerance)


def test_direction_convention_beta_north_varies_with_y_only() -> None:
    wave = WaveField.regular(1.0, 0.8, math.pi / 2)
    x = np.linspace(-100, 100, 41)
    assert np.ptp(wave.elevation(x, 7.0, 3.0)) < 1e-12  # constant along x
    assert np.ptp(wave.elevation(3.0, x, 3.0)) > 1.9  # full crest-to-trough along y


@pytest.mark.parametrize("beta", [0.0, math.pi / 2, 2.5])
def test_crest_travels_towards_beta_at_phase_speed(beta: float) -> None:
    omega = 0.7
    wave = WaveField.regular(1.0, omega, beta)
    c = omega / float(wave.k[0])
    t = np.linspace(0.0, 60.0, 13)
    crest = [wave.elevation(c * s * math.cos(beta), c * s * math.sin(beta), s) for s in t]
    np.testing.assert_allclose(crest, 1.0, atol=1e-12)


# ----------------------------------------------------------------------------- pressure
@pytest.mark.parametrize("depth", DEPTHS)
def test_total_pressure_is_zero_on_crest_and_trough(depth: float) -> None:
    a, omega = 2.5, 0.6  # steep on purpose: the identity is exact, not a small-amplitude result
    wave = WaveField.regular(a, omega, 0.0, 0.0, depth)
    k = float(wave.k[0])
    t = 0.0
    x = np.array([0.0, math.pi / k, 2 * math.pi / k, 3 * math.pi / k])  # crest, trough, crest, trough
    zeta = wave.elevation(x, 0.0, t)
    np.testing.assert_allclose(zeta, [a, -a, a, -a], atol=1e-12)
    _, p = wave.elevation_and_pressure(x, 0.0, zeta, t, RHO)
    np.testing.assert_array_equal(p, 0.0)
    _, p_below = wave.elevation_and_pressure(x, 0.0, zeta - 0.01, t, RHO)
    _, p_above = wave.elevation_and_pressure(x, 0.0, zeta + 0.01, t, RHO)
    assert np.all(p_below > 0.0) and np.all(p_above < 0.0)


@pytest.mark.parametrize("depth", DEPTHS)
@pytest.mark.parametrize("precision", ["mixed", "double"])
def test_total_pressure_is_zero_on_irregular_free_surface(depth: float, precision: str) -> None:
    sea = irregular_sea("jonswap", 5.0, 10.0, 0.3, spreading_s=3.0, seed=11, depth=depth, precision=precision)
    rng = np.random.default_rng(2)
    x, y = rng.uniform(-80, 80, (2, 1500)) + 500.0
    for t in (0.0, 777.7):
        zeta = sea.elevation(x, y, t)
        zeta_again, p = sea.elevation_and_pressure(x, y, zeta, t, RHO)
        np.testing.assert_array_equal(zeta_again, zeta)
        np.testing.assert_array_equal(p, 0.0)


def test_calm_sea_is_hydrostatic() -> None:
    calm = WaveField.calm()
    z = np.linspace(-20.0, 3.0, 24)
    zeta, p = calm.elevation_and_pressure(5.0, -2.0, z, 10.0, RHO)
    np.testing.assert_array_equal(zeta, np.zeros_like(z))
    np.testing.assert_allclose(p, -RHO * G * z, rtol=1e-15)
    assert np.all(calm.velocity(0.0, 0.0, z, 1.0) == 0.0)
    # A wave of zero amplitude is calm too, through the general code path.
    still = WaveField([0.0, 0.0], [0.5, 0.9], [0.0, 1.0], [0.0, 0.0])
    np.testing.assert_allclose(still.elevation_and_pressure(0.0, 0.0, z, 3.0, RHO)[1], -RHO * G * z)


@pytest.mark.parametrize("depth", DEPTHS)
def test_dynamic_pressure_is_first_order_airy_below_the_surface(depth: float) -> None:
    a, omega, beta = 0.01, 0.8, 0.4
    wave = WaveField.regular(a, omega, beta, 0.3, depth)
    k = float(wave.k[0])
    rng = np.random.default_rng(8)
    x, y = rng.uniform(-50, 50, (2, 100))
    z = rng.uniform(-20.0, -0.5, 100)
    t = 12.0
    theta = k * (x * math.cos(beta) + y * math.sin(beta)) - omega * t + 0.3
    pressure_factor, _, _ = _depth_factors(k, z, depth)
    expected = RHO * G * a * np.cos(theta) * pressure_factor
    # Wheeler stretching changes it at second order only: relative O(k a).
    np.testing.assert_allclose(wave.dynamic_pressure(x, y, z, t, RHO), expected, rtol=0, atol=3 * k * a * RHO * G * a)
    _, p = wave.elevation_and_pressure(x, y, z, t, RHO)
    np.testing.assert_allclose(p, -RHO * G * z + expected, rtol=0, atol=3 * k * a * RHO * G * a)


def test_dynamic_pressure_vanishes_deep_below_a_deep_water_wave() -> None:
    wave = WaveField.regular(1.0, 1.0, 0.0)
    wavelength = 2 * math.pi / float(wave.k[0])
    p_d = wave.dynamic_pressure(0.0, 0.0, -wavelength, 0.0, RHO)
    assert abs(float(p_d)) < RHO * G * math.exp(-2 * math.pi) * 1.1  # e^{-kλ} = e^{-2π} = 0.2 %


@pytest.mark.parametrize("depth", DEPTHS)
def test_mixed_precision_tracks_double_precision_far_from_origin(depth: float) -> None:
    kwargs = dict(spreading_s=2.0, seed=4, depth=depth)
    fast = irregular_sea("jonswap", 6.0, 11.0, 1.0, **kwargs)
    exact = irregular_sea("jonswap", 6.0, 11.0, 1.0, precision="double", **kwargs)
    rng = np.random.default_rng(9)
    x, y = rng.uniform(-100, 100, (2, 1500)) + np.array([[8.0e4], [3.0e4]])  # 85 km out, hours into a run
    z = rng.uniform(-12.0, 3.0, 1500)
    t = 9000.0
    zeta_f, p_f = fast.elevation_and_pressure(x, y, z, t, RHO)
    zeta_d, p_d = exact.elevation_and_pressure(x, y, z, t, RHO)
    assert np.max(np.abs(zeta_f - zeta_d)) < 1e-6 * 6.0
    assert np.max(np.abs(p_f - p_d)) < 1e-6 * 6.0 * RHO * G


def test_many_points_are_chunked_consistently() -> None:
    sea = irregular_sea("bretschneider", 3.0, 8.0, 0.0, n_components=400, seed=1, precision="double")
    rng = np.random.default_rng(10)
    x, y = rng.uniform(-200, 200, (2, 5000))
    z = rng.uniform(-10, 2, 5000)
    zeta, p = sea.elevation_and_pressure(x, y, z, 50.0, RHO)
    for part in (slice(0, 7), slice(4321, 5000)):
        zeta_part, p_part = sea.elevation_and_pressure(x[part], y[part], z[part], 50.0, RHO)
        np.testing.assert_allclose(zeta[part], zeta_part, rtol=0, atol=1e-12)
        np.testing.assert_allclose(p[part], p_part, rtol=0, atol=1e-8)


def test_shapes_broadcast() -> None:
    sea = irregular_sea("ittc", 2.0, 7.0, 0.0, n_components=20)
    wave = WaveField.regular(1.0, 0.5, 0.0)
    for field in (sea, wave, WaveField.calm()):
        zeta, p = field.elevation_and_pressure(1.0, 2.0, -3.0, 0.5, RHO)
        assert zeta.shape == () and p.shape == ()
        grid_x, grid_y = np.meshgrid(np.linspace(0, 10, 4), np.linspace(0, 5, 3))
        assert field.elevation(grid_x, grid_y, 0.0).shape == (3, 4)
        zeta, p = field.elevation_and_pressure(grid_x, grid_y, np.zeros((5, 1, 1)), 0.0, RHO)
        assert zeta.shape == (5, 3, 4) and p.shape == (5, 3, 4)
        assert field.velocity(grid_x, grid_y, -1.0, 0.0).shape == (3, 4, 3)
        assert field.acceleration(0.0, 0.0, -1.0, 0.0).shape == (3,)


# ----------------------------------------------------------------------------- kinematics
def _small_fields(depth: float) -> list[WaveField]:
    return [
        WaveField.regular(0.002, 0.9, 0.6, 0.2, depth),
        WaveField([0.001, 0.0015, 0.0005], [0.5, 0.8, 1.3], [0.0, 2.0, -1.0], [0.3, 1.0, 2.0], depth),
    ]


@pytest.mark.parametrize("depth", DEPTHS)
def test_velocity_satisfies_continuity(depth: float) -> None:
    for field in _small_fields(depth):
        rng = np.random.default_rng(12)
        points = rng.uniform([-40, -40, -20], [40, 40, -1], (50, 3))
        step = 1e-3
        divergence = np.zeros(len(points))
        for axis in range(3):
            offset = np.zeros(3)
            offset[axis] = step
            plus = field.velocity(*(points + offset).T, 7.0)[:, axis]
            minus = field.velocity(*(points - offset).T, 7.0)[:, axis]
            divergence += (plus - minus) / (2 * step)
        scale = float(np.sum(field.k * field.amplitude * field.omega))  # |∂u/∂x| scale
        assert np.max(np.abs(divergence)) < 5e-3 * scale


@pytest.mark.parametrize("depth", DEPTHS)
def test_surface_kinematic_condition(depth: float) -> None:
    for field in _small_fields(depth):
        x, y = np.random.default_rng(13).uniform(-60, 60, (2, 40))
        t, dt = 20.0, 1e-4
        dzeta_dt = (field.elevation(x, y, t + dt) - field.elevation(x, y, t - dt)) / (2 * dt)
        w = field.velocity(x, y, 0.0, t)[:, 2]
        scale = float(np.sum(field.amplitude * field.omega))
        np.testing.assert_allclose(w, dzeta_dt, rtol=0, atol=1e-2 * scale)


def test_vertical_velocity_vanishes_at_sea_bed() -> None:
    depth = 15.0
    field = WaveField([1.0, 0.6], [0.4, 0.9], [0.0, 1.2], [0.0, 1.0], depth)
    x, y = np.random.default_rng(14).uniform(-60, 60, (2, 30))
    for t in (0.0, 3.3, 8.1):
        w = field.velocity(x, y, -depth, t)[:, 2]
        assert np.max(np.abs(w)) < 1e-12
        assert np.max(np.abs(field.velocity(x, y, -depth, t)[:, :2])) > 0.1  # horizontal flow persists


@pytest.mark.parametrize("depth", DEPTHS)
def test_orbital_velocity_matches_airy_and_points_along_beta(depth: float) -> None:
    a, omega, beta = 0.01, 0.7, 2.2
    wave = WaveField.regular(a, omega, beta, 0.0, depth)
    k = float(wave.k[0])
    z = np.linspace(-20.0, -1.0, 20)
    t = 1.3
    theta = -omega * t
    _, horizontal, vertical = _depth_factors(k, z, depth)
    u = wave.velocity(0.0, 0.0, z, t)
    tol = 3 * k * a * a * omega
    np.testing.assert_allclose(u[:, 0], a * omega * horizontal * math.cos(theta) * math.cos(beta), atol=tol)
    np.testing.assert_allclose(u[:, 1], a * omega * horizontal * math.cos(theta) * math.sin(beta), atol=tol)
    np.testing.assert_allclose(u[:, 2], a * omega * vertical * math.sin(theta), atol=tol)


@pytest.mark.parametrize("depth", DEPTHS)
def test_acceleration_is_time_derivative_of_velocity(depth: float) -> None:
    # Wheeler stretching adds O(k a) terms to the exact time derivative: compare at small amplitude.
    small = WaveField([1e-3, 4e-4], [0.5, 1.1], [0.3, -2.0], [0.0, 2.0], depth)
    rng = np.random.default_rng(15)
    x, y = rng.uniform(-50, 50, (2, 30))
    z = rng.uniform(-15, -1, 30)
    t, dt = 40.0, 1e-4
    derivative = (small.velocity(x, y, z, t + dt) - small.velocity(x, y, z, t - dt)) / (2 * dt)
    scale = float(np.sum(small.amplitude * small.omega**2))
    np.testing.assert_allclose(small.acceleration(x, y, z, t), derivative, rtol=0, atol=5e-3 * scale)


@pytest.mark.parametrize("depth", DEPTHS)
def test_linearised_euler_equation(depth: float) -> None:
    """ρ ∂u/∂t = −∇p_d: the pressure and the kinematics belong to the same potential flow."""
    field = WaveField([0.002, 0.001], [0.6, 1.0], [0.5, 2.5], [0.0, 1.0], depth, precision="double")
    rng = np.random.default_rng(16)
    points = rng.uniform([-30, -30, -15], [30, 30, -1], (25, 3))
    t, step = 9.0, 1e-3
    gradient = np.empty((len(points), 3))
    for axis in range(3):
        offset = np.zeros(3)
        offset[axis] = step
        plus = field.dynamic_pressure(*(points + offset).T, t, RHO)
        minus = field.dynamic_pressure(*(points - offset).T, t, RHO)
        gradient[:, axis] = (plus - minus) / (2 * step)
    acceleration = field.acceleration(*points.T, t)
    scale = float(np.sum(field.amplitude * field.omega**2))
    np.testing.assert_allclose(RHO * acceleration, -gradient, rtol=0, atol=1e-2 * RHO * scale)


# ----------------------------------------------------------------------------- encounter
def test_encounter_frequency_head_following_beam() -> None:
    omega, speed = 0.6, 8.0
    k = omega**2 / G
    assert float(encounter_frequency(omega, k, speed, math.pi)) == pytest.approx(omega + k * speed)
    assert float(encounter_frequency(omega, k, speed, 0.0)) == pytest.approx(omega - k * speed)
    assert float(encounter_frequency(omega, k, speed, math.pi / 2)) == pytest.approx(omega, abs=1e-15)


@pytest.mark.parametrize("relative_heading", [0.0, math.pi / 3, math.pi, 4.0])
def test_moving_ship_sees_the_encounter_frequency(relative_heading: float) -> None:
    """A point moving at U along heading ψ sees ζ = a cos(−ω_e t + ε), ω_e = ω − k U cos(β − ψ)."""
    a, omega, eps, speed, psi = 1.0, 0.5, 0.3, 7.0, 0.8
    beta = psi + relative_heading
    wave = WaveField.regular(a, omega, beta, eps)
    omega_e = float(encounter_frequency(omega, wave.k[0], speed, relative_heading))
    t = np.linspace(0.0, 200.0, 101)
    seen = [wave.elevation(speed * s * math.cos(psi), speed * s * math.sin(psi), s) for s in t]
    np.testing.assert_allclose(seen, a * np.cos(-omega_e * t + eps), atol=1e-9)


# ----------------------------------------------------------------------------- object behaviour
def test_attributes_are_read_only_and_inputs_validated() -> None:
    wave = WaveField.regular(1.0, 0.5, 0.0)
    for values in (wave.amplitude, wave.omega, wave.direction, wave.phase, wave.k, wave.kx, wave.ky):
        with pytest.raises(ValueError):
            values[0] = 2.0
    with pytest.raises(ValueError):
        WaveField.regular(-1.0, 0.5, 0.0)
    with pytest.raises(ValueError):
        WaveField.regular(1.0, 0.0, 0.0)
    with pytest.raises(ValueError):
        WaveField([1.0, 1.0], [0.5, 0.6, 0.7], 0.0)
    with pytest.raises(ValueError):
        WaveField.regular(1.0, 0.5, 0.0, depth=-3.0)


def test_pickled_field_evaluates_identically() -> None:
    sea = irregular_sea("jonswap", 3.0, 9.0, 0.5, seed=21)
    x, y = np.linspace(0, 100, 50), np.zeros(50)
    before = sea.elevation_and_pressure(x, y, -2.0, 5.0, RHO)
    copy = pickle.loads(pickle.dumps(sea))
    after = copy.elevation_and_pressure(x, y, -2.0, 5.0, RHO)
    np.testing.assert_array_equal(before[0], after[0])
    np.testing.assert_array_equal(before[1], after[1])
