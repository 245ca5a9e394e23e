"""Hydrostatics of the shipped ship files: Wigley forms against their analytic volume, fitted hulls against the
published particulars they were fitted to."""

import math

import pytest
from scipy import integrate

from ship_sim_ros.io.ship_file import load_ship
from ship_sim_ros.physics.geometry.hull import WIGLEY_FORMS, wigley_half_breadth
from ship_sim_ros.physics.vessel.hydrostatics import hydrostatics, upright_hydrostatics


@pytest.mark.parametrize("form", [1, 2, 3, 4])
def test_wigley_displacement_equals_analytic_integral(config_dir, form):
    ship = load_ship(config_dir / "ships" / f"wigley_{form}.yaml")
    f = WIGLEY_FORMS[form]
    # V = 2 ∫∫ y dx dz with y = B/2 eta(xi, zeta), x = L xi / 2, z = T zeta.
    integral, _ = integrate.dblquad(lambda zeta, xi: wigley_half_breadth(xi, zeta, f["c1"], f["c2"], f["c3"]),
                                    -1.0, 1.0, -1.0, 0.0)
    analytic = integral * f["breadth"] * f["length"] / 2 * f["draught"]
    hs = upright_hydrostatics(ship.hull, f["draught"], ship.rho)
    print(f"Wigley {form}: mesh {hs.volume_m3:.6f} m3, analytic {analytic:.6f} m3")
    assert hs.volume_m3 == pytest.approx(analytic, rel=5e-3)
    assert ship.reference["volume_m3"] == pytest.approx(analytic, rel=1e-4)


def test_parabolic_wigley_has_block_coefficient_four_ninths(config_dir):
    ship = load_ship(config_dir / "ships" / "wigley_3.yaml")
    hs = upright_hydrostatics(ship.hull, ship.draught, ship.rho)
    assert hs.volume_m3 / (ship.length * ship.breadth * ship.draught) == pytest.approx(4 / 9, rel=5e-3)


def test_roro_fitted_hull_matches_thesis_table1(roro):
    hs = hydrostatics(roro)
    ref = roro.reference
    print(f"ro-ro: displacement {hs.displacement_t:.1f} t, draught {hs.draught_m:.4f} m, LCB {hs.LCB_m:.3f} m,"
          f" GM {hs.GMt_m:.4f} m, trim {hs.trim_deg:.4f} deg")
    assert hs.displacement_t == pytest.approx(ref["displacement_t"], rel=0.01)
    assert hs.draught_m == pytest.approx(ref["draught_m"], rel=0.01)
    assert hs.LCB_m == pytest.approx(ref["lcb_m"], rel=0.01)
    assert hs.GMt_m == pytest.approx(ref["gm_m"], rel=0.01)
    assert abs(hs.trim_deg) < 0.05
    assert 4.5 < roro.length / roro.breadth < 7.0  # ro-ro-like proportions


def test_kvlcc2_fitted_hull_matches_model_particulars(config_dir):
    ship = load_ship(config_dir / "ships" / "kvlcc2.yaml")
    hs = hydrostatics(ship)
    ref = ship.reference
    assert hs.volume_m3 == pytest.approx(ref["volume_m3"], rel=0.01)
    assert hs.LCB_m == pytest.approx(ref["lcb_m"], rel=0.01)
    assert hs.GMt_m == pytest.approx(ref["gm_m"], rel=0.01)
    assert ship.breadth == pytest.approx(ref["breadth_m"], rel=0.01)
    assert math.isclose(hs.draught_m, ship.draught, rel_tol=0.01)
