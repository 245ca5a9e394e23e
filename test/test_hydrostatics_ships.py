"""Hydrostatics of the shipped ship files: Wigley forms against their analytic volume, the fresh-water ships'
displacement against that volume times fresh water's density, and regression tests of the fitted hulls against the
published particulars they were fitted to (the same code fitted them, so these guard against change, they do not
validate the hydrostatics)."""

import math

import pytest
from scipy import integrate

from ship_sim_ros.io.ship_file import load_ship
from ship_sim_ros.physics.geometry.hull import WIGLEY_FORMS, wigley_half_breadth
from ship_sim_ros.physics.vessel.hydrostatics import hydrostatics, upright_hydrostatics

FRESH_WATER_KG_M3 = 1000.0
"""Fresh water (ITTC 2011, Fresh Water and Seawater Properties, 7.5-02-01-03: 999.1 kg/m³ at 15 °C), as rounded in
the towing-tank ship files (Journée 1992; Yasukawa & Yoshimura 2015)."""


def _wigley_analytic_volume(form: int) -> float:
    """V = 2 ∫∫ y dx dz with y = B/2 η(ξ, ζ), x = L ξ / 2, z = T ζ (Journée 1992)."""
    f = WIGLEY_FORMS[form]
    integral, _ = integrate.dblquad(lambda zeta, xi: wigley_half_breadth(xi, zeta, f["c1"], f["c2"], f["c3"]),
                                    -1.0, 1.0, -1.0, 0.0)
    return integral * f["breadth"] * f["length"] / 2 * f["draught"]


@pytest.mark.parametrize("form", [1, 2, 3, 4])
def test_wigley_displacement_equals_analytic_integral(config_dir, form):
    ship = load_ship(config_dir / "ships" / f"wigley_{form}.yaml")
    f = WIGLEY_FORMS[form]
    analytic = _wigley_analytic_volume(form)
    hs = upright_hydrostatics(ship.hull, f["draught"], ship.rho)
    print(f"Wigley {form}: mesh {hs.volume_m3:.6f} m3, analytic {analytic:.6f} m3")
    assert hs.volume_m3 == pytest.approx(analytic, rel=5e-3)
    assert ship.reference["volume_m3"] == pytest.approx(analytic, rel=1e-4)


@pytest.mark.parametrize("form", [1, 2, 3, 4])
def test_fresh_water_wigley_floats_at_its_draught_displacing_its_analytic_volume_of_fresh_water(config_dir, form):
    """The Wigley models are tank models in fresh water: free floating, each sinks to its design draught and
    displaces its analytic volume, and the displacement is that volume times 1000 kg/m³ (not seawater's 1025)."""
    ship = load_ship(config_dir / "ships" / f"wigley_{form}.yaml")
    analytic = _wigley_analytic_volume(form)
    hs = hydrostatics(ship)
    print(f"Wigley {form}: displacement {hs.displacement_t:.6f} t, volume {hs.volume_m3:.6f} m3, analytic "
          f"{analytic:.6f} m3, draught {hs.draught_m:.5f} m")
    assert hs.volume_m3 == pytest.approx(analytic, rel=5e-3)
    assert hs.displacement_t == pytest.approx(analytic * FRESH_WATER_KG_M3 / 1000.0, rel=5e-3)
    assert hs.draught_m == pytest.approx(WIGLEY_FORMS[form]["draught"], rel=5e-3)


def test_fresh_water_kvlcc2_displaces_its_published_volume_of_fresh_water(config_dir):
    """KVLCC2's L7 model (Yasukawa & Yoshimura 2015, Table 1: ∇ 3.27 m³) in the tank's fresh water: 3.27 t."""
    hs = hydrostatics(load_ship(config_dir / "ships" / "kvlcc2.yaml"))
    assert hs.displacement_t == pytest.approx(3.27 * FRESH_WATER_KG_M3 / 1000.0, rel=0.01)


def test_parabolic_wigley_has_block_coefficient_four_ninths(config_dir):
    ship = load_ship(config_dir / "ships" / "wigley_3.yaml")
    hs = upright_hydrostatics(ship.hull, ship.draught, ship.rho)
    assert hs.volume_m3 / (ship.length * ship.breadth * ship.draught) == pytest.approx(4 / 9, rel=5e-3)


def test_regression_roro_fitted_hull_keeps_thesis_table1_particulars(roro):
    """Regression test: the ro-ro hull was fitted (``fit_parametric_hull``) to thesis Table 1 by this code, so the
    agreement guards the fitted file and the hydrostatics against change rather than validating them."""
    hs = hydrostatics(roro)
    ref = roro.reference
    print(f"ro-ro: displacement {hs.displacement_t:.1f} t, draught {hs.draught_m:.4f} m, LCB {hs.LCB_m:.3f} m,"
          f" GM {hs.GMt_m:.4f} m, trim {hs.trim_deg:.4f} deg")
    assert hs.displacement_t == pytest.approx(ref["displacement_t"], rel=0.01)
    assert hs.draught_m == pytest.approx(ref["draught_m"], rel=0.01)
    assert hs.LCB_m == pytest.approx(ref["lcb_m"], rel=0.01)
    assert hs.GMt_m == pytest.approx(ref["gm_m"], rel=0.01)
    assert abs(hs.trim_deg) < 0.05


def test_regression_kvlcc2_fitted_hull_keeps_model_particulars(config_dir):
    """Regression test: the KVLCC2 hull was fitted to Yasukawa & Yoshimura's (2015) volume, LCB and GM by this
    code, so the agreement guards the fitted file and the hydrostatics against change rather than validating them."""
    ship = load_ship(config_dir / "ships" / "kvlcc2.yaml")
    hs = hydrostatics(ship)
    ref = ship.reference
    assert hs.volume_m3 == pytest.approx(ref["volume_m3"], rel=0.01)
    assert hs.LCB_m == pytest.approx(ref["lcb_m"], rel=0.01)
    assert hs.GMt_m == pytest.approx(ref["gm_m"], rel=0.01)
    assert ship.breadth == pytest.approx(ref["breadth_m"], rel=0.01)
    assert math.isclose(hs.draught_m, ship.draught, rel_tol=0.01)
