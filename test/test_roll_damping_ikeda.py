"""Ikeda roll damping: each component, the simplified method, the OG sign convention and the time-domain model.

References (docs/references.md, "Ikeda roll damping"):
- Ikeda, Himeno & Tanaka (1978), "A prediction method for ship roll damping", Report 405, Univ. Osaka Prefecture;
  Himeno (1981), "Prediction of ship roll damping - state of the art", Univ. Michigan report 239.
- Kawahara, Maekawa & Ikeda (2009), "A simple prediction formula of roll damping of conventional cargo ships on
  the basis of Ikeda's method and its limitation": a regression fitted to the output of Ikeda's original method
  over a systematic series of cargo-ship hulls. Its wave, eddy and bilge-keel formulas are therefore published
  values of Ikeda's components for hulls inside its range, and they are what the full components are checked
  against here.
- The regression value B̂44 = 0.010156 of the simplified method is from the public test suite of
  martinlarsalbert/rolldecay-estimators (tests/test_simplified_ikeda.py, 0.010156148773301035 with the Fortran's
  kinematic viscosity 1.14e-6 m²/s).

- Ikeda (1978), "On eddy making component of roll damping force on naked hull", Report 00403, Univ. Osaka
  Prefecture (J. SNAJ 142): Table 1 and the figures of B* against φ_a of his two-dimensional models, digitised by
  Alexandersson (2021, Mendeley Data doi:10.17632/p3r9nmtvyj.1), in test/data/ikeda/ikeda1978_eddy_sections.csv
  with their source.

Where no published number was found for a component, it is tested against an analytic limit, said so in the
test's docstring. Searched without result for published component values: the ITTC procedure 7.5-02-07-04.5
(2011; its contents list formulas, coefficients and references to benchmark data, no worked example), Himeno
(1981) and Ikeda, Himeno & Tanaka (1978) (the texts were not reachable), public Ikeda codes (their test values are
the outputs of other codes, e.g. a Matlab implementation, not published numbers). A second search for digitised
figures of friction (Kato; Tamiya's speed factor), hull lift against Froude number and B_W/B_W0 against Ω
(Ikeda, Himeno & Tanaka 1978, J. SNAJ 143) and of the bilge keels' normal-force and hull-pressure parts (Ikeda,
Komatsu, Himeno & Tanaka) found none in the public repositories of Alexandersson (rolldecay-estimators, rolldecay,
Prediction-of-roll-motion-using-fully-nonlinear-potential-flow-and-Ikedas-method, PHD, phd-thesis; their only
digitised Ikeda figures are the two-dimensional eddy data used here and the eddy speed factor of Series 60 hulls,
whose axis is not labelled in the stored digitisation) nor in other public codes; of Himeno (1981) only a figure
image of B_W/B_W0 (rolldecay, notebooks/rolldecay/06_ikeda/himeno_B_W_div_BW0.png), no numbers, is stored.
"""

import csv
import dataclasses
import math
from pathlib import Path

import numpy as np
import pytest

from ship_sim_ros.io.ship_file import load_ship
from ship_sim_ros.physics.common.constants import GRAVITY, RHO_SEAWATER
from ship_sim_ros.physics.geometry.hull import ParametricHullParameters, parametric_hull
from ship_sim_ros.physics.geometry.sections import SectionGeometry, bilge_radius_estimate, section_geometry_from_hull
from ship_sim_ros.physics.hydrodynamics.sections import section_coefficients
from ship_sim_ros.physics.roll_damping.force import (
    RollDampingForce,
    fit_quadratic_damping,
    roll_damping_from_specification,
)
from ship_sim_ros.physics.roll_damping.ikeda import (
    IkedaRollDamping,
    bilge_keel_damping_sections,
    eddy_damping_sections,
    eddy_speed_factor,
    friction_damping,
    lift_damping,
    strip_theory_sway_roll_damping,
    strip_theory_wave_damping,
    wave_free_roll_axis,
    wave_speed_factor,
)
from ship_sim_ros.physics.roll_damping.kawahara import KAWAHARA_RANGES, OutOfRangeError, simplified_ikeda
from ship_sim_ros.physics.vessel.ship import BilgeKeel, RollDampingSpecification

NU_FORTRAN = 1.14e-6  # kinematic viscosity of Kawahara's Fortran and of the regression suite

# The regression case of references.md.
LPP, L_B, B_D, CB, CM = 300.0, 6.0, 4.0, 0.65, 0.98
PHI_A, BBK_B, LBK_L, OG_D, OMEGA_HAT = math.radians(10.0), 0.025, 0.2, -0.2, 0.6


def _regression_case(og_d: float = OG_D, **overrides):
    breadth = LPP / L_B
    draught = breadth / B_D
    args = dict(length=LPP, breadth=breadth, draught=draught, block_coefficient=CB, midship_coefficient=CM,
                og=og_d * draught, phi_a=PHI_A, omega=OMEGA_HAT / math.sqrt(breadth / (2.0 * GRAVITY)),
                bilge_keel_breadth=BBK_B * breadth, bilge_keel_length=LBK_L * LPP, nu=NU_FORTRAN)
    args.update(overrides)
    return simplified_ikeda(**args)


# A cargo-ship hull inside every range of the simplified method: L/B 6, B/d 4, Cb 0.71, Cm 0.98.
L_HULL, B_HULL, T_HULL = 150.0, 25.0, 6.25


@pytest.fixture(scope="module")
def cargo_sections() -> SectionGeometry:
    params = ParametricHullParameters(length=L_HULL, breadth=B_HULL, draught=T_HULL, depth=14.0, run_end=0.3,
                                      entrance_start=0.55, entrance_exponent=2.0, run_exponent=2.0,
                                      transom_fraction=0.3, transom_immersion=0.2, midship_exponent=8.0,
                                      end_exponent=2.5)
    return section_geometry_from_hull(parametric_hull(params, n_sections=41, n_points=24), T_HULL)


def _cargo_ship(sections: SectionGeometry, og_d: float = OG_D, keels: bool = True, **kwargs) -> IkedaRollDamping:
    keel = BilgeKeel(length=LBK_L * L_HULL, breadth=BBK_B * B_HULL, x_start=0.4 * L_HULL)
    kwargs.setdefault("nu", NU_FORTRAN)
    kwargs.setdefault("turbulent_friction", False)
    return IkedaRollDamping(sections, og=og_d * T_HULL, length=L_HULL, breadth=B_HULL, draught=T_HULL,
                            bilge_keels=[keel] if keels else [], **kwargs)


OMEGA_CARGO = OMEGA_HAT / math.sqrt(B_HULL / (2.0 * GRAVITY))


# ---------------------------------------------------------------------------------------------------------------
# Simplified method
# ---------------------------------------------------------------------------------------------------------------


def test_simplified_method_reproduces_the_regression_value():
    """Lpp 300, L/B 6, B/d 4, Cb 0.65, Cm 0.98, φa 10°, bBK/B 0.025, lBK/L 0.2, OG/d −0.2, ω̂ 0.6, V 0:
    B̂44 = 0.010156 (references.md; rolldecay-estimators' suite gives 0.010156148773301035)."""
    result = _regression_case()
    print(f"B̂44 = {result.total:.9f} (published 0.010156148773); F {result.friction:.3e}, W {result.wave:.3e}, "
          f"E {result.eddy:.3e}, BK {result.bilge_keel:.3e}")
    assert result.total == pytest.approx(0.010156148773301035, rel=1e-6)
    assert result.out_of_range == ()
    # The bilge keels carry most of it, then the waves, then the eddies; friction is negligible at full scale.
    assert result.bilge_keel > result.wave > result.eddy > result.friction > 0.0


def test_og_sign_convention_of_the_simplified_method_is_positive_downwards():
    """The regression value holds with OG/d = −0.2 taken positive downwards (G 0.2 d above the waterline).

    Read the other way (OG positive upwards: G 0.2 d below the waterline, i.e. og = +0.2 d in this module's
    convention) the same ship gives a different number, so the published value fixes the sign. Independently,
    the published range OG/d ∈ [−1.5, 0.2] only makes sense positive downwards: positive upwards, −1.5 d would put
    G half a draught below the keel, and the typical cargo ship (KG > d) would be outside the range.
    """
    down = _regression_case(OG_D)
    up = _regression_case(-OG_D)
    print(f"OG/d = -0.2 positive down: {down.total:.6f}; the same G read positive up: {up.total:.6f}")
    assert down.total == pytest.approx(0.010156, abs=5e-7)
    assert abs(up.total - 0.010156) > 100 * 5e-7
    # A typical loaded cargo ship, KG = 1.3 d: G 0.3 d above the waterline, OG/d = (d − KG)/d = −0.3 positive
    # downwards, and a high G, KG = 2.5 d (OG/d = −1.5): the method accepts both, as the published range must.
    for kg_over_d in (1.3, 2.5):
        cargo = _regression_case(1.0 - kg_over_d)
        assert cargo.out_of_range == () and cargo.total > 0.0


def test_simplified_method_raises_outside_its_range_and_names_the_parameter(roro):
    """Outside the published ranges the regression is not valid: a ValueError names the parameter."""
    with pytest.raises(OutOfRangeError, match="Cb"):
        _regression_case(block_coefficient=0.45)
    with pytest.raises(ValueError, match="lBK/L"):
        _regression_case(bilge_keel_length=0.44 * LPP)
    with pytest.raises(ValueError, match="OG/d"):
        _regression_case(og_d=0.25)
    with pytest.raises(ValueError, match="omega_hat"):
        _regression_case(omega=1.2 / math.sqrt(LPP / L_B / (2.0 * GRAVITY)))
    # The SSPA 2733 ro-ro (B/d 4.57, Cm 0.88) is outside: strict raises, strict=False returns a flagged result.
    ikeda = IkedaRollDamping.from_ship(roro)
    with pytest.raises(OutOfRangeError, match="B/d"):
        ikeda.simplified(0.45, PHI_A)
    flagged = ikeda.simplified(0.45, PHI_A, strict=False)
    print("ro-ro outside the range:", flagged.out_of_range)
    assert any(item.startswith("B/d") for item in flagged.out_of_range)
    assert any(item.startswith("Cm") for item in flagged.out_of_range)
    assert np.isfinite(flagged.total) and _regression_case().out_of_range == ()


# ---------------------------------------------------------------------------------------------------------------
# Full method against the simplified one (a published regression of the full method)
# ---------------------------------------------------------------------------------------------------------------


def test_full_and_simplified_methods_agree_for_a_hull_inside_the_range(cargo_sections):
    """For a hull inside every range, the full strip-wise viscous components agree with Kawahara's regressions.

    Kawahara et al. (2009) fitted their formulas to Ikeda's method on a series of cargo-ship hulls; no number for
    their accuracy was found. The viscous part (friction + eddy + bilge keels, computed here from the same
    formulas on this hull's sections) agrees within 10 % at 5°, 10° and 15°. The wave parts differ (the strip
    theory is 0.46 of the regression at 10°, ω̂ 0.6, OG/d −0.2); the tests of the "wave gap" below show that this
    is the height of the wave-free roll axis, a property of the section shapes that the regression cannot see,
    and not a scaling, frequency or roll-axis error. Here: the whole difference of the totals is that wave
    difference, within 10 % of the viscous part.
    """
    ikeda = _cargo_ship(cargo_sections)
    assert KAWAHARA_RANGES["Cb"][0] < ikeda.block_coefficient < KAWAHARA_RANGES["Cb"][1]
    assert KAWAHARA_RANGES["Cm"][0] < ikeda.midship_coefficient < KAWAHARA_RANGES["Cm"][1]
    for phi_deg in (5.0, 10.0, 15.0):
        phi = math.radians(phi_deg)
        full = ikeda.components(OMEGA_CARGO, phi).nondimensional()
        simple = ikeda.simplified(OMEGA_CARGO, phi)
        viscous_simple = simple.friction + simple.eddy + simple.bilge_keel
        print(f"φa {phi_deg:4.1f}°  full F {full['friction']:.2e} E {full['eddy']:.5f} BK {full['bilge_keel']:.5f} "
              f"W {full['wave']:.5f} total {full['total']:.5f} | simplified F {simple.friction:.2e} "
              f"E {simple.eddy:.5f} BK {simple.bilge_keel:.5f} W {simple.wave:.5f} total {simple.total:.5f}")
        assert full["viscous"] == pytest.approx(viscous_simple, rel=0.10)
        assert full["friction"] == pytest.approx(simple.friction, rel=0.05)
        assert full["eddy"] == pytest.approx(simple.eddy, rel=0.25)
        assert full["bilge_keel"] == pytest.approx(simple.bilge_keel, rel=0.10)
        wave_gap = abs(full["wave"] - simple.wave)
        assert abs(full["total"] - simple.total) <= wave_gap + 0.10 * viscous_simple


# --- The wave gap between the full and the simplified method --------------------------------------------------

OG_D_GRID = np.linspace(-1.5, 0.2, 171)  # the OG/d range of the simplified method
OMEGA_HATS = (0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0)


def _kvlcc2_ikeda(config_dir) -> IkedaRollDamping:
    """The KVLCC2 model of the ship file (L 7 m, B/d 2.78, C_b 0.795, C_m 0.981: inside every range)."""
    return IkedaRollDamping.from_ship(load_ship(config_dir / "ships" / "kvlcc2.yaml"), nu=NU_FORTRAN)


def _wave_curves(ikeda: IkedaRollDamping, omega_hat: float):
    """Non-dimensional wave damping against OG/d: the strip theory's quadratic coefficients and the regression.

    Returns ``(c0, c1, c2, og_star_d, kawahara)``: ``B̂_W0(x) = c0 − 2 c1 x + c2 x²`` with x = OG/d (c2 = d² B̂22),
    the strip theory's wave-free axis og*/d and Kawahara's B̂_W0 on OG_D_GRID.
    """
    omega = omega_hat / math.sqrt(ikeda.breadth / (2.0 * GRAVITY))
    b22, b24, b44 = strip_theory_sway_roll_damping(omega, ikeda.sections, rho=ikeda.rho, gravity=ikeda.gravity)
    scale, d = ikeda.nondimensional_scale, ikeda.draught
    og_star = wave_free_roll_axis(omega, ikeda.sections, rho=ikeda.rho, gravity=ikeda.gravity)
    kawahara = np.array([simplified_ikeda(length=ikeda.length, breadth=ikeda.breadth, draught=d,
                                          block_coefficient=ikeda.block_coefficient,
                                          midship_coefficient=ikeda.midship_coefficient, og=x * d, phi_a=PHI_A,
                                          omega=omega, volume=ikeda.volume, gravity=ikeda.gravity).wave
                         for x in OG_D_GRID])
    return b44 / scale, b24 * d / scale, b22 * d * d / scale, og_star / d, kawahara


def test_wave_gap_not_in_scaling_frequency_or_roll_axis(cargo_sections, config_dir):
    """Both wave parts come from Ursell-Tasai strip theory: Kawahara's regression is fitted to Ikeda's method,
    whose wave damping is the strip-theory B44 about G. Checked on two hulls inside the regression's ranges, the
    parametric cargo hull and the KVLCC2 model:

    - the curvature in OG of B̂_W0(og) = B̂44_O − 2 og B̂24 + og² B̂22 is the sway damping, the part that does not
      depend on where the sections' wave-free axis lies. A wrong non-dimensional scale, a wrong ω̂ (the sway
      damping rises nearly 7-fold from ω̂ 0.4 to 0.6) or a wrong transfer to G would show here. The regression is not
      exactly quadratic in OG/d (a least-squares quadratic over its range [−1.5, 0.2] leaves 5-23 %), so the
      band is 30 %: the curvatures agree within it at every ω̂ 0.4-1.0 on both hulls.
    - a flipped sign of OG or of B24 would mirror the wave-free roll axis about the waterline. Both methods put it
      more than 0.25 d above the waterline for the wide cargo hull (B/d 4) and within 0.1 d of it for the KVLCC2
      (B/d 2.78), at every ω̂.
    """
    hulls = {"cargo": _cargo_ship(cargo_sections), "KVLCC2": _kvlcc2_ikeda(config_dir)}
    for name, ikeda in hulls.items():
        for omega_hat in OMEGA_HATS:
            c0, c1, c2, og_star, kawahara = _wave_curves(ikeda, omega_hat)
            fit = np.polyfit(OG_D_GRID, kawahara, 2)
            kawahara_min = float(OG_D_GRID[np.argmin(kawahara)])
            print(f"{name:6s} ω̂ {omega_hat:.1f}: curvature Kawahara {fit[0]:.5f}, strip d²B̂22 {c2:.5f} "
                  f"(ratio {fit[0] / c2:.3f}); wave-free OG/d strip {og_star:+.3f}, Kawahara {kawahara_min:+.3f}")
            assert fit[0] == pytest.approx(c2, rel=0.30)
            if name == "cargo":
                assert og_star < -0.25 and kawahara_min < -0.25
            else:
                assert abs(og_star) < 0.1 and abs(kawahara_min) < 0.1


def test_wave_gap_is_the_height_of_the_wave_free_roll_axis(cargo_sections):
    """The wave gap of the cargo hull (strip theory 0.38-0.58 of the regression at OG/d = −0.2, ω̂ 0.4-1.0) is the
    height of the wave-free roll axis: 0.2-0.27 d higher for the regression than for this hull's sections.
    Measured from each method's own wave-free axis, i.e. comparing B̂_W0 at the same distance of G below it, the
    two agree within 20 % at every ω̂ 0.4-1.0."""
    ikeda = _cargo_ship(cargo_sections)
    for omega_hat in OMEGA_HATS:
        c0, c1, c2, og_star, kawahara = _wave_curves(ikeda, omega_hat)
        kawahara_star = float(OG_D_GRID[np.argmin(kawahara)])
        kawahara_at = float(np.interp(OG_D, OG_D_GRID, kawahara))
        same_og = c0 - 2.0 * c1 * OG_D + c2 * OG_D**2
        x = OG_D + og_star - kawahara_star  # the same distance below the strip theory's wave-free axis
        same_distance = c0 - 2.0 * c1 * x + c2 * x**2
        print(f"ω̂ {omega_hat:.1f}: wave-free OG/d strip {og_star:+.3f} Kawahara {kawahara_star:+.3f}; at OG/d −0.2 "
              f"B̂_W0 strip {same_og:.5f} Kawahara {kawahara_at:.5f} (ratio {same_og / kawahara_at:.2f}); at the "
              f"same distance from the axis strip {same_distance:.5f} (ratio {same_distance / kawahara_at:.2f})")
        assert 0.15 < og_star - kawahara_star < 0.35
        assert same_distance == pytest.approx(kawahara_at, rel=0.20)
        # The wave component of the full method is this quadratic at the ship's G, and smallest at og*.
        omega = omega_hat / math.sqrt(B_HULL / (2.0 * GRAVITY))
        assert ikeda.components(omega, PHI_A).nondimensional()["wave"] == pytest.approx(same_og, rel=1e-9)
        at_axis = strip_theory_wave_damping(omega, cargo_sections, og=og_star * T_HULL) / ikeda.nondimensional_scale
        assert at_axis == pytest.approx(c0 - c1**2 / c2, rel=1e-9)
        assert at_axis < strip_theory_wave_damping(omega, cargo_sections, og=(og_star + 0.05) * T_HULL) \
            / ikeda.nondimensional_scale


def test_kawahara_wave_regression_does_not_see_the_section_shapes():
    """Why the wave-free axis can differ: it is a property of the section shapes, which the regression does not
    see. Analytic property of the regression (Kawahara et al. 2009, wave component): with G in the waterline
    (OG = 0, x4 = 1) its wave damping does not depend on C_m at all (the C_m term AA1 is multiplied by 1 − x4),
    while with G 0.5 d above the waterline it does. Physical fact of the sectional theory: for Lewis sections of
    H0 = B/2d = 2 at ω̂ 0.6 the wave-free roll axis rises from 0.58 d to 1.18 d above the waterline as σ falls
    from 0.98 to 0.8, and the roll damping about O of a prismatic hull of such sections grows 2.5-fold."""
    base = dict(length=150.0, breadth=25.0, draught=6.25, block_coefficient=0.7, phi_a=PHI_A,
                omega=OMEGA_CARGO)
    at_waterline = [simplified_ikeda(midship_coefficient=cm, og=0.0, **base).wave for cm in (0.90, 0.95, 0.99)]
    above = [simplified_ikeda(midship_coefficient=cm, og=-0.5 * 6.25, **base).wave for cm in (0.90, 0.95, 0.99)]
    print("Kawahara B̂_W0 for C_m 0.90, 0.95, 0.99 at OG = 0:", np.round(at_waterline, 6), "at OG/d −0.5:",
          np.round(above, 6))
    assert at_waterline == pytest.approx([at_waterline[0]] * 3, rel=1e-12)
    assert abs(above[2] / above[0] - 1.0) > 0.05
    breadth, draught = 25.0, 6.25
    omega = 0.6 / math.sqrt(breadth / (2.0 * GRAVITY))
    og_star, b44_o = [], []
    for sigma in (0.98, 0.9, 0.8):
        c = section_coefficients(breadth, draught, sigma, [omega])
        og_star.append(c.b24[0, 0] / c.b22[0, 0] / draught)
        b44_o.append(c.b44[0, 0] / (RHO_SEAWATER * sigma * breadth**3 * draught) * math.sqrt(breadth / (2 * GRAVITY)))
    print("H0 = 2, ω̂ 0.6, σ 0.98, 0.9, 0.8: wave-free og*/d", np.round(og_star, 3), "prismatic B̂44 about O",
          np.round(b44_o, 5))
    assert og_star[0] < -0.4 and og_star[1] < og_star[0] - 0.2 and og_star[2] < og_star[1] - 0.2
    assert b44_o[2] > 2.0 * b44_o[0]


# ---------------------------------------------------------------------------------------------------------------
# OG sign convention of the full method
# ---------------------------------------------------------------------------------------------------------------


def test_og_sign_convention_of_the_full_method(roro):
    """og = T − KG, positive downwards, and raising G increases every viscous component.

    Physical fact: the hull velocities that cause friction, eddies and bilge-keel drag are the roll rate times
    the distance from the roll axis; for a ship whose G is above the waterline, raising G moves it away from the
    whole wetted hull (Kato's r_f, Ikeda's r_b and 1 − og/d all grow). With the sign reversed they would fall.
    """
    ikeda = IkedaRollDamping.from_ship(roro)
    assert ikeda.og == pytest.approx(roro.draught - roro.mass.kg)
    assert ikeda.og < 0.0  # KG 12.22 m above a draught of 5.495 m: G is above the waterline
    previous = None
    for kg in (9.0, 12.22, 15.0):
        ship = dataclasses.replace(roro, mass=dataclasses.replace(roro.mass, kg=kg))
        c = IkedaRollDamping.from_ship(ship).components(0.45, PHI_A, include_wave=False)
        print(f"KG {kg:5.2f} m  og {ship.draught - kg:6.2f} m  F {c.friction:.4g}  E {c.eddy:.4g}  "
              f"BK {c.bilge_keel:.4g} N m s/rad")
        if previous is not None:
            assert c.friction > previous.friction
            assert c.eddy > previous.eddy
            assert c.bilge_keel_normal > previous.bilge_keel_normal
            assert c.bilge_keel_pressure > previous.bilge_keel_pressure
        previous = c


def test_wave_damping_falls_towards_the_wave_free_roll_axis_above_the_waterline(cargo_sections):
    """Both the strip theory and Kawahara's regression put the wave-free roll axis of a wide ship above the
    waterline (OG/d < 0): raising G from the waterline to 0.4 d above it reduces the wave damping, in both."""
    full, simple = [], []
    for og_d in (0.0, -0.2, -0.4):
        ikeda = _cargo_ship(cargo_sections, og_d=og_d)
        full.append(ikeda.components(OMEGA_CARGO, PHI_A).nondimensional()["wave"])
        simple.append(ikeda.simplified(OMEGA_CARGO, PHI_A).wave)
    print("B̂_W at OG/d 0, -0.2, -0.4: strip theory", np.round(full, 5), "Kawahara", np.round(simple, 5))
    assert full[0] > full[1] > full[2] > 0.0
    assert simple[0] > simple[1] > simple[2] > 0.0


# ---------------------------------------------------------------------------------------------------------------
# Friction
# ---------------------------------------------------------------------------------------------------------------


def test_friction_laminar_limit_is_stokes_boundary_layer_on_a_rolling_circle():
    """Analytic limit (no published worked example found): a semicircular cylinder of radius a rolling about its
    centre in laminar flow. Stokes' oscillating boundary layer gives the in-phase wall shear ρ sqrt(νω/2) per unit
    velocity, so B = π a³ L ρ sqrt(νω/2). Kato's laminar formula with the exact girth and radius gives
    0.787/0.707 = 1.11 times that (Kato's C_f is Blasius' steady-flow coefficient at a roll Reynolds number).
    Kato's own estimates of S_f and r_f for this section (C_b = π/4, B = 2a, d = a, og = 0) are within 5 % of
    the exact girth πaL and radius a."""
    a, length, omega, phi, nu = 2.0, 50.0, 0.8, math.radians(10.0), 1.0e-6
    kato = friction_damping(omega, phi, 0.0, length=length, breadth=2 * a, draught=a,
                            block_coefficient=math.pi / 4, og=0.0, rho=RHO_SEAWATER, nu=nu, turbulent=False,
                            wetted_surface=math.pi * a * length, radius=a)
    stokes = math.pi * a**3 * length * RHO_SEAWATER * math.sqrt(nu * omega / 2.0)
    estimated = friction_damping(omega, phi, 0.0, length=length, breadth=2 * a, draught=a,
                                 block_coefficient=math.pi / 4, og=0.0, rho=RHO_SEAWATER, nu=nu, turbulent=False)
    s_f = length * (1.7 * a + math.pi / 4 * 2 * a)
    r_f = (0.887 + 0.145 * math.pi / 4) * s_f / length / math.pi
    print(f"Kato/Stokes = {kato / stokes:.4f} (0.787·√2 = {0.787 * math.sqrt(2):.4f}); "
          f"S_f/(πaL) = {s_f / (math.pi * a * length):.4f}, r_f/a = {r_f / a:.4f}")
    assert kato / stokes == pytest.approx(0.787 * math.sqrt(2.0), rel=1e-3)
    assert kato / stokes == pytest.approx(1.0, rel=0.15)
    assert s_f / (math.pi * a * length) == pytest.approx(1.0, rel=0.05)
    assert r_f / a == pytest.approx(1.0, rel=0.05)
    # Kato's turbulent correction only adds damping, and it matters at full-scale Reynolds numbers only.
    turbulent = friction_damping(omega, phi, 0.0, length=length, breadth=2 * a, draught=a,
                                 block_coefficient=math.pi / 4, og=0.0, nu=nu)
    assert turbulent > estimated


# ---------------------------------------------------------------------------------------------------------------
# Eddy
# ---------------------------------------------------------------------------------------------------------------


def test_eddy_damping_vanishes_for_a_circle_rolling_about_its_centre_and_is_quadratic():
    """Analytic limit: a circular section rolling about its centre moves no water normal to itself and sheds no
    eddies; Ikeda's C_R for the semicircle (σ = π/4, H0 = 1, estimated bilge radius R = d, og = 0) is under 1 %
    of that of a sharp-cornered rectangle of the same breadth and draught. The eddy moment is quadratic in the roll
    velocity, so its equivalent linear coefficient is proportional to φ_a."""
    assert bilge_radius_estimate(2.0, 1.0, math.pi / 4)[()] == pytest.approx(1.0, rel=1e-12)
    omega, rho = 1.0, 1000.0
    semi, rect = eddy_damping_sections(omega, 0.1, breadth=[2.0, 2.0], draught=[1.0, 1.0],
                                       area_coefficient=[math.pi / 4, 1.0], og=0.0, rho=rho)
    print(f"B'_E0 semicircle {semi:.4g}, rectangle {rect:.4g} N m s/rad per m (ratio {semi / rect:.2e})")
    assert 0.0 <= semi < 0.01 * rect
    double = eddy_damping_sections(omega, 0.2, breadth=[2.0], draught=[1.0], area_coefficient=[1.0], og=0.0, rho=rho)
    assert double[0] == pytest.approx(2.0 * rect, rel=1e-12)
    with pytest.raises(ValueError, match="below the keel"):
        eddy_damping_sections(omega, 0.1, breadth=[2.0], draught=[1.0], area_coefficient=[1.0], og=1.5)


IKEDA_1978_EDDY = Path(__file__).resolve().parent / "data" / "ikeda" / "ikeda1978_eddy_sections.csv"


def _ikeda_1978_eddy_points() -> list[dict]:
    """The rows of the digitised Ikeda (1978) data; R is None where Table 1 does not give it."""
    with IKEDA_1978_EDDY.open() as f:
        rows = list(csv.DictReader(line for line in f if not line.startswith("#")))
    out = []
    for row in rows:
        point = {key: (float(value) if value != "" else None) for key, value in row.items() if key != "model"}
        point["model"] = row["model"]
        out.append(point)
    return out


def test_eddy_component_against_ikeda_1978_two_dimensional_cylinders():
    """Published values: Ikeda (1978), "On eddy making component of roll damping force on naked hull", Report
    00403, Univ. Osaka Prefecture (J. SNAJ 142): Table 1 (particulars of the two-dimensional models) and the
    figures of the non-dimensional roll damping B* against φ_a at fixed ω̂, rolled about the waterline centre;
    digitised by Alexandersson (2021), Mendeley Data "Ikeda two-dimensional cylinders", doi:10.17632/p3r9nmtvyj.1
    (values and source in test/data/ikeda/ikeda1978_eddy_sections.csv).

    The eddy part is B*_E = B*(φ_a) − B*(0) (the intercept of each curve is the wave plus friction damping) and
    the equivalent linear eddy damping B̂_E0 = (8/3π) B*_E (Ikeda's eq. 6), B̂ = B/(ρ∇B²)·sqrt(B/2g). It is
    compared with :func:`eddy_damping_sections` for the published B, T, σ, R, ω̂ and φ_a.

    Selection, by whether Ikeda's C_R can be evaluated without guessing the bilge radius: the models whose R is
    in Table 1 (A-D, B/T 2.5, R 0-3 cm, on which the f1·R/d term of C_R rests) and those with σ < 0.7, where
    f1 < 0.02 and R does not enter (J, K, L). G, H and I (σ 0.80-0.98, R not given) would test the
    rounded-rectangle estimate of R, not Ikeda's C_R; they are printed only. Model L (σ 0.43) lies just below
    the Lewis range and is mapped at its bound, a contour with a cusp at the keel, where C_P takes its
    sharp-corner limit 1.5. Tolerance: 25 % on each point (each reading of the figures is good to about 1 % of
    their full scale, up to 10 % of the smaller differences B*(φ_a) − B*(0); and Ikeda's C_R is a fit to these
    measurements, which scatter about it: the two frequencies of model A give C_R 7 % apart, where the formula
    has no frequency dependence) and 10 % on the mean ratio (no systematic error)."""
    ratios = []
    print("\nmodel  ω̂     φa    B̂_E0 Ikeda 1978   here      ratio")
    for p in _ikeda_1978_eddy_points():
        omega = p["omega_hat"] / math.sqrt(p["B"] / (2.0 * GRAVITY))
        radius = None if p["R"] is None else [p["R"]]
        per_length = eddy_damping_sections(omega, p["phi_a"], breadth=[p["B"]], draught=[p["T"]],
                                           area_coefficient=[p["sigma"]], og=p["og_d"] * p["T"],
                                           bilge_radius=radius, rho=1000.0)[0]
        computed = per_length * p["L"] / (1000.0 * p["volume"] * p["B"] ** 2) * math.sqrt(p["B"] / (2.0 * GRAVITY))
        published = 8.0 / (3.0 * math.pi) * (p["b_star"] - p["b_star_zero"])
        f1 = 0.5 * (1.0 + math.tanh(20.0 * (p["sigma"] - 0.7)))
        tested = p["R"] is not None or f1 < 0.02
        print(f"{p['model']:4s} {p['omega_hat']:5.3f} {p['phi_a']:5.2f}   {published:.5f}        {computed:.5f}   "
              f"{computed / published:5.3f}{'' if tested else '  (not tested: R not given)'}")
        if tested:
            ratios.append(computed / published)
            assert computed == pytest.approx(published, rel=0.25), p["model"]
    assert len(ratios) == 11
    print(f"mean ratio over the tested points {np.mean(ratios):.3f}")
    assert np.mean(ratios) == pytest.approx(1.0, abs=0.10)


def test_speed_corrections_raise_lift_and_lower_eddy_damping(cargo_sections):
    """Ikeda, Himeno & Tanaka (1978, forward speed): the hull-lift damping is zero at rest and grows in proportion
    to the speed; the eddy damping falls with speed as (0.04K)²/(1 + (0.04K)²), K = ωL/U, half its zero-speed
    value at 0.04 ωL/U = 1; friction grows by 1 + 4.1U/(ωL)."""
    ikeda = _cargo_ship(cargo_sections)
    speeds = [0.0, 2.0, 4.0, 8.0]
    comps = [ikeda.components(OMEGA_CARGO, PHI_A, u) for u in speeds]
    for u, c in zip(speeds, comps):
        print(f"U {u:4.1f} m/s  lift {c.lift:.4g}  eddy {c.eddy:.4g}  friction {c.friction:.4g}  "
              f"wave {c.wave:.4g}  total {c.total:.4g} N m s/rad")
    assert comps[0].lift == 0.0
    assert all(b.lift > a.lift for a, b in zip(comps, comps[1:]))
    assert comps[3].lift == pytest.approx(2.0 * comps[2].lift, rel=1e-12)
    assert all(b.eddy < a.eddy for a, b in zip(comps, comps[1:]))
    assert all(b.friction > a.friction for a, b in zip(comps, comps[1:]))
    half_speed = 0.04 * OMEGA_CARGO * L_HULL
    assert eddy_speed_factor(OMEGA_CARGO, half_speed, L_HULL) == pytest.approx(0.5, rel=1e-12)


# ---------------------------------------------------------------------------------------------------------------
# Lift
# ---------------------------------------------------------------------------------------------------------------


def test_hull_lift_is_slender_wing_lift_and_smallest_with_g_at_the_lift_centre():
    """Analytic facts: for C_m ≤ 0.92 (κ = 0) the lift slope k_N = 2πd/L is Jones' slender-wing slope of the hull
    and its mirror image (aspect ratio 2d/L on the area 2Ld); the lever factor is smallest when G is at the
    depth l_0 = 0.3 d of the lift centre, below the waterline (og = +0.3 d in the positive-down convention)."""
    length, breadth, draught, speed, rho = 120.0, 20.0, 6.0, 5.0, 1025.0
    b_l = lift_damping(speed, length=length, breadth=breadth, draught=draught, midship_coefficient=0.9, og=0.0,
                       rho=rho)
    jones = 0.5 * rho * length * draught * speed * (math.pi / 2 * (2 * draught / length) * 2) * 0.3 * draught * 0.5 \
        * draught
    assert b_l == pytest.approx(jones, rel=1e-12)
    ogs = np.linspace(-draught, draught, 241)
    values = [lift_damping(speed, length=length, breadth=breadth, draught=draught, midship_coefficient=0.9, og=og)
              for og in ogs]
    print(f"B_L minimum at og = {ogs[int(np.argmin(values))]:.3f} m (0.3 d = {0.3 * draught:.3f} m)")
    assert ogs[int(np.argmin(values))] == pytest.approx(0.3 * draught, abs=0.03)
    assert min(values) > 0.0
    fuller = lift_damping(speed, length=length, breadth=breadth, draught=draught, midship_coefficient=0.98, og=0.0)
    assert fuller > b_l


# ---------------------------------------------------------------------------------------------------------------
# Wave
# ---------------------------------------------------------------------------------------------------------------


def test_wave_speed_factor_limits():
    """Ikeda's speed factor (Himeno 1981) is 1 at rest and tends to A2 = 0.5 + e^(−2ξ_d)/ξ_d far above
    Ω = Uω/g = 0.3, the high-speed asymptote of its construction."""
    omega, draught = 0.6, 8.0
    xi = omega**2 * draught / GRAVITY
    a2 = 0.5 + math.exp(-2.0 * xi) / xi
    assert wave_speed_factor(omega, 0.0, draught) == 1.0
    fast = wave_speed_factor(omega, 1.0 * GRAVITY / omega, draught)  # Ω = 1
    print(f"B_W/B_W0 at Ω = 1: {fast:.5f}, A2 = {a2:.5f}")
    assert fast == pytest.approx(a2, rel=1e-6)


def test_strip_theory_wave_damping_of_a_circular_hull_is_pure_sway_about_g():
    """Analytic limit: semicircular sections rolling about their centre radiate no waves, so about G, at height
    z above the waterline centre, the roll wave damping is z² ∫ b22 dx (sway of the centre)."""
    x = np.linspace(0.0, 60.0, 7)
    radius = np.full(x.size, 3.0)
    sections = SectionGeometry.from_arrays(x, 2 * radius, radius, np.full(x.size, math.pi / 4))
    omega, z_g = 0.9, 2.0
    b_w0 = strip_theory_wave_damping(omega, sections, og=-z_g)
    coeff = section_coefficients(2 * radius, radius, np.full(x.size, math.pi / 4), [omega])
    expected = z_g**2 * float(np.trapezoid(coeff.b22[:, 0], x))
    print(f"B_W0 = {b_w0:.6g}, z² ∫b22 dx = {expected:.6g} N m s/rad")
    assert b_w0 == pytest.approx(expected, rel=1e-6)
    assert strip_theory_wave_damping(omega, sections, og=0.0) == pytest.approx(0.0, abs=1e-6 * expected)


# ---------------------------------------------------------------------------------------------------------------
# Bilge keels
# ---------------------------------------------------------------------------------------------------------------


def test_bilge_keel_normal_force_is_the_equivalent_linearisation_of_its_drag():
    """Analytic check of the normal-force component: over one cycle of φ = φ_a sin ωt, the quadratic drag of two
    keels, moment −2·½ρ C_D b (f r_b φ̇)|f r_b φ̇| r_b with Ikeda's C_D = 22.5 b/(π r_b φ_a f) + 2.4 (Keulegan-
    Carpenter dependence, 45/KC + 2.4), dissipates what B'_N φ̇ does. And without keels there is nothing."""
    omega, phi, b_bk, rho = 0.7, math.radians(12.0), 0.4, 1025.0
    breadth, draught, sigma, og = 20.0, 7.0, 0.98, -1.0
    normal, pressure = bilge_keel_damping_sections(omega, phi, breadth=[breadth], draught=[draught],
                                                   area_coefficient=[sigma], og=og, keel_breadth=b_bk, rho=rho)
    radius = bilge_radius_estimate(breadth, draught, sigma)[()]
    h0, m1 = breadth / (2 * draught), radius / draught
    r_b = draught * math.hypot(h0 - 0.293 * m1, 1.0 - og / draught - 0.293 * m1)
    f = 1.0 + 0.3 * math.exp(-160.0 * (1.0 - sigma))
    c_d = 22.5 * b_bk / (math.pi * r_b * phi * f) + 2.4
    t = np.linspace(0.0, 2 * math.pi / omega, 20001)
    rate = phi * omega * np.cos(omega * t)
    moment = -2.0 * 0.5 * rho * c_d * b_bk * (f * r_b * rate) * np.abs(f * r_b * rate) * r_b
    energy = -np.trapezoid(moment * rate, t)
    equivalent = energy / (math.pi * omega * phi**2)
    print(f"B'_N = {normal[0]:.6g}, energy-equivalent {equivalent:.6g}, B'_S = {pressure[0]:.6g} N m s/rad per m")
    assert normal[0] == pytest.approx(equivalent, rel=1e-6)
    assert pressure[0] > 0.0
    none = bilge_keel_damping_sections(omega, phi, breadth=[breadth], draught=[draught], area_coefficient=[sigma],
                                       og=og, keel_breadth=0.0)
    assert none[0][0] == 0.0 and none[1][0] == 0.0


def test_bilge_keel_component_against_kawahara_for_amplitudes_and_keel_sizes(cargo_sections):
    """Kawahara's bilge-keel regression (fitted to Ikeda's normal-force plus hull-pressure components)
    against the strip-wise components over φ_a 5°-20° and b_BK/B 0.015-0.04: within 20 % everywhere (the
    regression's scatter over its hull series; the largest gaps are at the corners of this grid) and within 5 % at
    the centre (b_BK/B 0.025, 10°)."""
    for bbk_b in (0.015, 0.025, 0.04):
        keel = BilgeKeel(length=LBK_L * L_HULL, breadth=bbk_b * B_HULL, x_start=0.4 * L_HULL)
        ikeda = IkedaRollDamping(cargo_sections, og=OG_D * T_HULL, length=L_HULL, breadth=B_HULL, draught=T_HULL,
                                 bilge_keels=[keel], nu=NU_FORTRAN)
        for phi_deg in (5.0, 10.0, 20.0):
            phi = math.radians(phi_deg)
            full = ikeda.components(OMEGA_CARGO, phi, include_wave=False).nondimensional()["bilge_keel"]
            simple = ikeda.simplified(OMEGA_CARGO, phi).bilge_keel
            print(f"bBK/B {bbk_b:.3f} φa {phi_deg:4.1f}°: B̂_BK full {full:.5f}, Kawahara {simple:.5f}")
            assert full == pytest.approx(simple, rel=0.20)
            if bbk_b == BBK_B and phi_deg == 10.0:
                assert full == pytest.approx(simple, rel=0.05)


def test_bilge_keel_component_against_kawahara_over_the_og_range(cargo_sections):
    """The height of G enters the bilge-keel component through the lever r_b (normal force) and through m2 = og/d,
    m3 = 1 − m1 − m2 of the hull-pressure integrals A0, B0. Against Kawahara's bilge-keel regression (a published
    regression of Ikeda's normal-force plus hull-pressure components, Kawahara et al. 2009) over its whole range of
    G that lies above the keel of every section, OG/d −1.5 to 0 (φ_a 10°, ω̂ 0.6, b_BK/B 0.025): within 10 %
    (measured 2-7 %). No published figure of the two parts separately was found (see the module docstring of this
    file); this checks their sum and its dependence on G, not the split between them. Nor does it decide the first
    term of B0: with the printed m2²/(3(H0 − 0.215 m1)) in place of m4³/(3(H0 − 0.215 m1)) the sum would still be
    0.91-1.02 of the regression here, because the hull-pressure part is ~2/3 of the sum and the regression's scatter
    is of that order."""
    for og_d in (-1.5, -1.0, -0.6, -0.2, 0.0):
        ikeda = _cargo_ship(cargo_sections, og_d=og_d)
        components = ikeda.components(OMEGA_CARGO, PHI_A, include_wave=False)
        full = components.nondimensional()["bilge_keel"]
        simple = ikeda.simplified(OMEGA_CARGO, PHI_A).bilge_keel
        print(f"OG/d {og_d:+.1f}: B̂_BK full {full:.5f} (normal/pressure "
              f"{components.bilge_keel_normal / components.bilge_keel_pressure:.2f}), Kawahara {simple:.5f}, "
              f"ratio {full / simple:.3f}")
        assert full == pytest.approx(simple, rel=0.10)


# ---------------------------------------------------------------------------------------------------------------
# Geometry helper
# ---------------------------------------------------------------------------------------------------------------


def test_section_geometry_of_a_ship(roro):
    """The sections of a ship reproduce its displacement, breadth and draught."""
    sections = section_geometry_from_hull(roro.hull, roro.draught)
    volume = sections.volume
    print(f"∇ from sections {volume * roro.rho / 1000:.1f} t, ship {roro.mass.mass / 1000:.1f} t")
    assert volume * roro.rho == pytest.approx(roro.mass.mass, rel=0.01)
    assert sections.breadth.max() == pytest.approx(roro.breadth, rel=1e-6)
    assert sections.draught.max() == pytest.approx(roro.draught, rel=1e-9)
    assert np.all(sections.area_coefficient <= 1.0 + 1e-9)
    assert np.all(sections.bilge_radius <= np.minimum(sections.draught, sections.breadth / 2) + 1e-12)


# ---------------------------------------------------------------------------------------------------------------
# Time domain
# ---------------------------------------------------------------------------------------------------------------


def test_quadratic_fit_is_the_equivalent_linearisation():
    """B_eq(φ_a) = B1 + (8/3π) ω φ_a B2 is recovered exactly from an exactly linear curve."""
    omega, b1, b2 = 0.5, 3.0e7, 8.0e8
    amplitudes = np.radians(np.linspace(2.0, 25.0, 10))
    curve = b1 + 8.0 / (3.0 * math.pi) * omega * amplitudes * b2
    fit = fit_quadratic_damping(omega, amplitudes, curve)
    assert fit == pytest.approx((b1, b2), rel=1e-9)


def _roll_decay(force: RollDampingForce, inertia: float, stiffness: float, phi0: float, periods: float,
                steps_per_period: int = 200) -> tuple[np.ndarray, np.ndarray]:
    """One-DOF roll decay I φ̈ = −C φ + K(state), RK4; returns times and roll angles."""
    omega0 = math.sqrt(stiffness / inertia)
    dt = 2 * math.pi / omega0 / steps_per_period
    n = int(periods * steps_per_period)
    state = np.zeros(12)
    state[3] = phi0
    times, phis = [0.0], [phi0]

    def deriv(s: np.ndarray, t: float) -> np.ndarray:
        d = np.zeros(12)
        d[3] = s[9]
        d[9] = (-stiffness * s[3] + force.force(s, t)[3]) / inertia
        return d

    t = 0.0
    for _ in range(n):
        k1 = deriv(state, t)
        k2 = deriv(state + 0.5 * dt * k1, t + 0.5 * dt)
        k3 = deriv(state + 0.5 * dt * k2, t + 0.5 * dt)
        k4 = deriv(state + dt * k3, t + dt)
        state = state + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        t += dt
        times.append(t)
        phis.append(state[3])
    return np.array(times), np.array(phis)


def test_roll_damping_force_modes_reproduce_the_ikeda_decay(roro):
    """A free roll decay loses per cycle the energy of the equivalent damping of the force model:
    ln(φ_n/φ_n+1) = π B_eq(φ_a)/(I ω0) for light damping (energy loss π ω B_eq φ_a² against ½ C φ_a²), with
    φ_a the geometric mean of the two peaks. Mode (a) follows the Ikeda curve within 10 % (its amplitude tracker
    lags by up to a quarter period, which overestimates φ_a by up to e^(δ/4)); mode (b) follows its own
    B1 + (8/3π) ω φ_a B2 within 3 %, and that fit is within 15 % of the Ikeda curve over the fitted 4°-16°
    (the curve is convex: the bilge keels' hull-pressure part grows faster than φ_a). The force acts on roll only
    and opposes the roll rate."""
    ikeda = IkedaRollDamping.from_ship(roro)
    inertia = roro.mass.mass * roro.mass.radii_of_gyration[0] ** 2 * 1.2  # 20 % added inertia, assumed
    stiffness = roro.mass.mass * GRAVITY * roro.reference["gm_m"]
    omega0 = math.sqrt(stiffness / inertia)
    fit_range = (math.radians(4.0), math.radians(16.0))
    equivalent = RollDampingForce.equivalent_linear(ikeda, omega0)
    quadratic = RollDampingForce.quadratic_fit(ikeda, omega0, amplitude_range=fit_range)
    given = RollDampingForce.from_coefficients(quadratic.b1, quadratic.b2)
    assert equivalent.name == quadratic.name == given.name == "roll_damping"
    configured = roll_damping_from_specification(
        RollDampingSpecification("ikeda_quadratic", amplitude_range=(math.radians(4.0), math.radians(16.0))), roro,
        speed=0.0, roll_inertia=inertia, roll_frequency=lambda: omega0)
    assert (configured.b1, configured.b2) == pytest.approx((quadratic.b1, quadratic.b2), rel=1e-12)
    with pytest.raises(ValueError, match="mode"):
        RollDampingSpecification("ikeda")
    sample = np.zeros(12)
    sample[3], sample[9] = 0.1, 0.05
    load = quadratic.force(sample, 0.0)
    assert load[3] < 0.0 and np.count_nonzero(load) == 1
    assert np.array_equal(given.force(sample, 0.0), load)
    amplitudes = np.linspace(*fit_range, 13)
    curve = ikeda.equivalent_linear_curve(omega0, amplitudes, include_wave=False)
    fitted = np.array([quadratic.damping_coefficient(a) for a in amplitudes])
    print(f"B1 {quadratic.b1:.4g} N m s/rad, B2 {quadratic.b2:.4g} N m s²/rad²; fit/Ikeda over 4°-16°:",
          np.round(fitted / curve, 3))
    assert np.all(np.abs(fitted / curve - 1.0) < 0.15)
    phi0 = math.radians(15.0)
    for force, reference, tolerance in ((equivalent, ikeda, 0.10), (quadratic, quadratic, 0.03)):
        _, phis = _roll_decay(force, inertia, stiffness, phi0, periods=6.0)
        peaks = [i for i in range(1, phis.size - 1) if phis[i] > phis[i - 1] and phis[i] >= phis[i + 1]]
        assert len(peaks) >= 4
        for i, j in zip(peaks[:-1], peaks[1:]):
            mean_amp = math.sqrt(phis[i] * phis[j])
            b_eq = (ikeda.total(omega0, mean_amp, include_wave=False) if reference is ikeda
                    else quadratic.damping_coefficient(mean_amp))
            predicted = math.pi * b_eq / (inertia * omega0)
            measured = math.log(phis[i] / phis[j])
            print(f"{force.mode:10s} φ {math.degrees(mean_amp):5.2f}°  decrement {measured:.4f}, "
                  f"predicted {predicted:.4f}")
            assert measured == pytest.approx(predicted, rel=tolerance)
        assert phis[peaks[-1]] < 0.5 * phi0


def test_amplitude_tracking_has_bounded_memory_and_follows_a_harmonic_roll(roro):
    """The tracked amplitude of φ = φ_a sin ωt is φ_a (harmonic envelope), whatever the phase; it forgets a
    larger roll after the window (a quarter period, π/2ω = 3.1 s here); the history is bounded; a restart (time
    going back) clears it."""
    omega = 0.5
    force = RollDampingForce("equivalent", omega=omega, amplitudes=[0.0, 1.0], equivalent=[1.0e6, 2.0e6],
                             max_samples=64)
    state = np.zeros(12)
    for t in np.linspace(0.0, 30.0, 500):
        amp = 0.2 if t < 25.0 else 0.05
        state[3], state[9] = amp * math.sin(omega * t), amp * omega * math.cos(omega * t)
        k = force.force(state, float(t))[3]
    assert len(force._history) <= 64
    assert force.amplitude == pytest.approx(0.05, rel=1e-9)
    assert k == pytest.approx(-(1.0e6 + 0.05 * 1.0e6) * state[9], rel=1e-9)
    force.force(state, 0.0)
    assert len(force._history) == 1
    with pytest.raises(ValueError, match="mode"):
        RollDampingForce("cubic")
    config = roll_damping_from_specification(RollDampingSpecification("coefficients", b1=2.0, b2=3.0), roro,
                                             speed=0.0, roll_inertia=1.0, roll_frequency=lambda: 1.0)
    assert (config.b1, config.b2) == (2.0, 3.0)
