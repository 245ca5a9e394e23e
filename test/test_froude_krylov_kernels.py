"""The compiled Froude-Krylov kernels give the loads of the reference path, the incident-wave pressure of
``WaveField.elevation_and_pressure`` at the world vertices integrated by ``WettedSurfaceIntegrator.loads``, to
round-off: in regular and irregular seas, deep and finite water, with the ship heeled, pitched and heaved so that
the waterline cuts triangles; and the integrator's loads do not depend on the order of its evaluations."""

import math

import numpy as np
import pytest

from ship_sim_ros.physics.common.kinematics import rotation_matrix
from ship_sim_ros.physics.geometry.wetted_surface import (
    WettedSurfaceIntegrator,
    triangle_pressure_loads,
    wetted_loads,
)
from ship_sim_ros.physics.hydrodynamics.froude_krylov import FroudeKrylovRestoring
from ship_sim_ros.physics.sea.spectra import irregular_sea
from ship_sim_ros.physics.sea.waves import WaveField
from ship_sim_ros.physics.vessel.hydrostatics import HydrostaticModel

SEAS = {
    "regular deep": lambda: WaveField.regular(1.5, 0.55, math.radians(90.0), 0.3),
    "regular shallow": lambda: WaveField.regular(1.5, 0.45, math.radians(40.0), 1.1, depth=18.0),
    "irregular deep": lambda: irregular_sea("jonswap", 3.0, 10.0, math.radians(90.0), spreading_s=10.0,
                                            n_components=100, seed=1),
    "irregular shallow": lambda: irregular_sea("jonswap", 3.0, 9.0, math.radians(150.0), spreading_s=5.0,
                                               n_components=40, seed=3, depth=20.0),
    "irregular double": lambda: irregular_sea("jonswap", 3.0, 10.0, math.radians(60.0), spreading_s=10.0,
                                              n_components=60, seed=2, precision="double"),
}
# Relative to rho g times the displaced volume: mixed precision evaluates the sums in float32 (waves.py).
TOLERANCE = {"regular deep": 1e-12, "regular shallow": 1e-12, "irregular deep": 2e-6, "irregular shallow": 2e-6,
             "irregular double": 1e-12}


def _poses(equilibrium_z: float, n: int = 12) -> list[tuple[np.ndarray, float]]:
    """States heeled (to 25°), pitched, heaved and yawed anywhere in the sea, with times."""
    rng = np.random.default_rng(7)
    poses = []
    for _ in range(n):
        state = np.zeros(12)
        state[:2] = rng.uniform(-300.0, 300.0, 2)
        state[2] = equilibrium_z + rng.uniform(-2.0, 2.0)
        state[3] = rng.uniform(-0.45, 0.45)
        state[4] = rng.uniform(-0.06, 0.06)
        state[5] = rng.uniform(-math.pi, math.pi)
        poses.append((state, float(rng.uniform(0.0, 600.0))))
    return poses


def _reference_loads(integrator, waves, state, t, rho):
    """The kernel-free branch of FroudeKrylovRestoring.force: pressure at the world vertices, then the integral."""
    x, y, z = integrator.world_coordinates(rotation_matrix(state[3], state[4], state[5]), state[:3])
    elevation, pressure = waves.elevation_and_pressure(x, y, z, t, rho)
    return integrator.loads(elevation - z, pressure), elevation - z


@pytest.mark.parametrize("sea", list(SEAS))
def test_kernel_loads_equal_the_reference_pressure_integral(roro, sea):
    waves = SEAS[sea]()
    model = FroudeKrylovRestoring(roro.body_mesh(), waves, roro.rho)
    reference = WettedSurfaceIntegrator(roro.body_mesh())
    equilibrium = HydrostaticModel(roro).equilibrium()
    scale = roro.rho * waves.g * roro.mass.mass / roro.rho  # rho g V
    n_cut = 0
    for state, t in _poses(equilibrium.z):
        loads = model.force(state, t)
        expected, submergence = _reference_loads(reference, waves, state, t, roro.rho)
        wet = submergence[reference.mesh.triangles] > 0.0
        n_cut += int(np.count_nonzero(wet.any(axis=1) & ~wet.all(axis=1)))
        np.testing.assert_allclose(loads[:3], expected[:3], rtol=0.0, atol=TOLERANCE[sea] * scale)
        np.testing.assert_allclose(loads[3:], expected[3:], rtol=0.0, atol=TOLERANCE[sea] * scale * roro.length)
    assert n_cut > 100  # the poses exercise the clipping of cut triangles


def test_calm_water_loads_equal_the_integral_over_the_clipped_wet_triangles(roro):
    """Calm water, ship heeled, pitched and heaved: the hydrostatic pressure is linear, so the compiled integral equals
    the explicit clipped wet surface's (WetSurface, triangle_pressure_loads, numpy), an independent clipping."""
    model = FroudeKrylovRestoring(roro.body_mesh(), WaveField.calm(), roro.rho)
    integrator = model.integrator
    rho_g = roro.rho * model.wave.g
    equilibrium = HydrostaticModel(roro).equilibrium()
    for state, t in _poses(equilibrium.z):
        rotation = rotation_matrix(state[3], state[4], state[5])
        height = integrator.world_coordinates(rotation, state[:3])[2]
        surface = integrator.wet_surface(integrator.vertices, -height)
        corner_height = surface.corners @ rotation[2] + state[2]
        expected = triangle_pressure_loads(surface.corners, -rho_g * corner_height, surface.areas,
                                           surface.normals).sum(axis=0)
        loads = model.force(state, t)
        scale = rho_g * surface.areas.sum() * roro.draught
        np.testing.assert_allclose(loads[:3], expected[:3], rtol=0.0, atol=1e-11 * scale)
        np.testing.assert_allclose(loads[3:], expected[3:], rtol=0.0, atol=1e-11 * scale * roro.length)


def test_integrator_loads_do_not_depend_on_the_order_of_evaluations(roro):
    """The triangle table keeps the wetness between evaluations; the loads are bit for bit those of a fresh
    integrator and of the plain corner array, in any order of poses."""
    waves = SEAS["irregular deep"]()
    integrator = WettedSurfaceIntegrator(roro.body_mesh())
    vertex_loads, normals, areas, _ = integrator.kernel_data
    plain_triangles = np.ascontiguousarray(integrator.mesh.triangles, dtype=np.int32)
    cases = []
    for state, t in _poses(HydrostaticModel(roro).equilibrium().z, n=8):
        x, y, z = integrator.world_coordinates(rotation_matrix(state[3], state[4], state[5]), state[:3])
        elevation, pressure = waves.elevation_and_pressure(x, y, z, t, roro.rho)
        cases.append((elevation - z, pressure))
    forward = [integrator.loads(*case) for case in cases]
    backward = [integrator.loads(*case) for case in reversed(cases)][::-1]
    for case, first, second in zip(cases, forward, backward, strict=True):
        fresh = WettedSurfaceIntegrator(roro.body_mesh()).loads(*case)
        plain = wetted_loads(vertex_loads, integrator.vertices, normals, areas, plain_triangles, *case)
        assert np.array_equal(first, second)
        assert np.array_equal(first, fresh)
        assert np.array_equal(first, plain)


def test_loads_along_a_slow_motion_equal_a_fresh_integrators(roro):
    """Small motions between evaluations (RK4 stages) change the wetness of a few vertices, whose triangles alone are
    re-coded: the loads stay bit for bit those of a fresh integrator."""
    waves = SEAS["regular deep"]()
    model = FroudeKrylovRestoring(roro.body_mesh(), waves, roro.rho)
    state = np.zeros(12)
    state[2] = HydrostaticModel(roro).equilibrium().z
    n_changes = []
    previous = None
    for step in range(40):
        t = 0.0125 * step
        state[2] += 0.01 * math.sin(0.3 * step)
        state[3] = 0.2 * math.sin(0.05 * step)
        state[4] = 0.01 * math.cos(0.07 * step)
        loads = model.force(state, t)
        fresh = FroudeKrylovRestoring(roro.body_mesh(), waves, roro.rho).force(state, t)
        assert np.array_equal(loads, fresh)
        _, submergence = _reference_loads(model.integrator, waves, state, t, roro.rho)
        if previous is not None:
            n_changes.append(int(np.count_nonzero((submergence > 0.0) != (previous > 0.0))))
        previous = submergence
    changes = np.array(n_changes)
    assert changes.max() > 0 and 8 * changes.max() <= submergence.size  # the few-vertices path is the one tested
