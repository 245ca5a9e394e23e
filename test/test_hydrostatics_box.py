"""Box-barge hydrostatics against the analytic values (thesis Table 3 barge)."""

import math

import numpy as np
import pytest

from ship_sim_ros.physics.vessel.hydrostatics import HydrostaticModel, gz_curve, hydrostatics

L, B, T, KG, RHO = 100.0, 10.0, 3.0, 3.0, 1025.0
BM = B**2 / (12 * T)
GM = T / 2 + BM - KG


def test_box_hydrostatics_equal_analytic_values(box_barge):
    hs = hydrostatics(box_barge)
    expected = {
        "volume_m3": L * B * T, "displacement_t": RHO * L * B * T / 1000, "KB_m": T / 2, "BMt_m": BM, "GMt_m": GM,
        "BMl_m": L**2 / (12 * T), "LCB_m": L / 2, "waterplane_area_m2": L * B, "draught_m": T,
    }
    for key, value in expected.items():
        assert getattr(hs, key) == pytest.approx(value, rel=5e-3), key
    # The thesis's GM (Table 3) to its rounding.
    assert hs.GMt_m == pytest.approx(box_barge.reference["gm_m"], abs=0.01)


def test_buoyancy_from_pressure_equals_gauss_volume(box_barge):
    model = HydrostaticModel(box_barge)
    eq = model.equilibrium()
    force, moment = model.pressure_loads_world(eq.z, eq.roll, eq.pitch)
    assert force[2] / (RHO * box_barge.gravity) == pytest.approx(L * B * T, rel=1e-9)
    assert np.allclose(force[:2], 0.0, atol=1e-6 * force[2])
    assert np.allclose(moment, 0.0, atol=1e-6 * force[2])


def test_pressure_restoring_moment_gives_gm(box_barge):
    model = HydrostaticModel(box_barge)
    assert model.metacentric_height(model.equilibrium()) == pytest.approx(GM, rel=1e-4)


def test_gz_small_heel_is_gm_sin_phi(box_barge):
    heels = np.radians([0.5, 1.0, 2.0])
    gz = gz_curve(box_barge, heels)
    np.testing.assert_allclose(gz, GM * np.sin(heels), rtol=5e-3)


def test_gz_moderate_heel_follows_wall_sided_formula(box_barge):
    # Wall-sided formula GZ = sin(phi) (GM + BM tan^2(phi) / 2), valid until the bilge emerges (tan phi < 2T/B).
    heels = np.radians([5.0, 10.0, 20.0, 28.0])
    assert np.all(np.tan(heels) < 2 * T / B)
    gz = gz_curve(box_barge, heels)
    expected = np.sin(heels) * (GM + 0.5 * BM * np.tan(heels) ** 2)
    np.testing.assert_allclose(gz, expected, rtol=2e-3)
    # Beyond bilge emergence the wall-sided formula overestimates the lever.
    beyond = gz_curve(box_barge, np.radians([45.0]))[0]
    assert beyond < math.sin(math.radians(45)) * (GM + 0.5 * BM)
