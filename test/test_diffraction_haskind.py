"""Strip-theory diffraction against a 3D panel method at zero speed, and its forward-speed terms against the
Salvesen-Tuck-Faltinsen (1970) coefficients in long waves, for the relative-motion and the Haskind forms."""

import csv
import dataclasses
import math
from pathlib import Path

import numpy as np
import pytest
from conftest import BOX_BARGE_PANEL_HEADINGS

from ship_sim_ros.analysis.linear import froude_krylov_transfer
from ship_sim_ros.io.ship_file import load_ship
from ship_sim_ros.physics.hydrodynamics.diffraction import HaskindTransfer, diffraction_transfer, haskind_transfer
from ship_sim_ros.physics.hydrodynamics.strip_theory import StripTheory
from ship_sim_ros.physics.vessel.hydrostatics import HydrostaticModel

OMEGA_3D = np.array([0.5, 0.8, 1.1, 1.4])
HEADINGS = BOX_BARGE_PANEL_HEADINGS
STRIP_GRID = np.linspace(0.1, 2.5, 25)  # 0.1 rad/s apart: the test frequencies are grid points


@pytest.fixture(scope="module")
def close_fit_barge(box_barge):
    """The box barge with close-fit sections (its sharp bilge), its equilibrium and its strip theory on STRIP_GRID:
    one solution for the panel-method and the converged-roll comparisons."""
    ship = dataclasses.replace(box_barge, section_mapping="close_fit")
    eq = HydrostaticModel(ship).equilibrium()
    return ship, eq, StripTheory(ship, omega=STRIP_GRID, equilibrium=eq)


@pytest.fixture(scope="module")
def barge_case(close_fit_barge, box_barge_panel):
    """The close-fit box barge, its strip theory, linear Froude-Krylov loads and the session's Capytaine run of its
    hull (zero speed, deep water) at the test frequencies and headings."""
    ship, eq, strip = close_fit_barge
    rows = [int(np.argmin(np.abs(box_barge_panel.omega - w))) for w in OMEGA_3D]
    np.testing.assert_allclose(box_barge_panel.omega[rows], OMEGA_3D)
    np.testing.assert_allclose(box_barge_panel.headings, list(HEADINGS.values()))
    panel = dataclasses.replace(box_barge_panel, omega=box_barge_panel.omega[rows],
                                added_mass=box_barge_panel.added_mass[rows], damping=box_barge_panel.damping[rows],
                                froude_krylov=box_barge_panel.froude_krylov[rows],
                                diffraction=box_barge_panel.diffraction[rows])
    fk = {name: froude_krylov_transfer(ship, eq, OMEGA_3D, mu) for name, mu in HEADINGS.items()}
    return ship, strip, panel, fk, haskind_transfer(strip)


def _excitation(case, heading: str, form: str) -> tuple[np.ndarray, np.ndarray]:
    """(ours, 3D) total excitation (Froude-Krylov + diffraction), (W, 6), at zero speed."""
    ship, strip, panel, fk, haskind = case
    mu = HEADINGS[heading]
    k = OMEGA_3D**2 / ship.gravity
    transfer = haskind if form == "haskind" else (lambda *args: diffraction_transfer(strip, *args))
    ours = fk[heading] + transfer(OMEGA_3D, k, np.full(OMEGA_3D.size, mu), 0.0)
    return ours, panel.excitation[:, list(HEADINGS).index(heading)]


def _relative_error(ours: np.ndarray, reference: np.ndarray) -> np.ndarray:
    """``|F/F_3D − 1|``: below 0.1 means within 10 % in amplitude and within about 6° in phase."""
    return np.abs(ours / reference - 1.0)


# Points where the Haskind form meets the 3D run (|F/F_3D − 1| < 0.1): all of beam seas; in head and
# bow-quartering seas only the longest waves, λ ≈ 2.5 L (from 0.8 rad/s on, λ ≲ L, the Froude-Krylov and
# diffraction heave nearly cancel and strip theory misses the small remainder by tens of per cent and degrees).
TARGET_POINTS = {
    ("beam", 1): slice(None),  # sway
    ("beam", 2): slice(None),  # heave
    ("bow_quartering", 1): slice(0, 2),
    ("bow_quartering", 2): slice(0, 1),
    ("head", 2): slice(0, 1),
}


@pytest.mark.parametrize(("heading", "dof"), list(TARGET_POINTS))
def test_haskind_excitation_meets_the_3d_panel_method(barge_case, heading, dof):
    ours, reference = _excitation(barge_case, heading, "haskind")
    points = TARGET_POINTS[(heading, dof)]
    error = _relative_error(ours[points, dof], reference[points, dof])
    assert np.all(error < 0.10), (heading, dof, error)


def test_both_forms_meet_the_3d_heave_in_long_waves(barge_case):
    # λ = 2.5 L: the two forms differ little (their diffraction is a small part of the load), both within 10 %.
    for heading in HEADINGS:
        for form in ("haskind", "relative_motion"):
            ours, reference = _excitation(barge_case, heading, form)
            assert _relative_error(ours[0, 2], reference[0, 2]) < 0.10, (heading, form)


@pytest.mark.xfail(strict=True, reason="the relative-motion form takes the particle kinematics at one depth on the "
                   "centreplane: in beam seas its total heave excitation falls short of the 3D one as the waves "
                   "shorten (-23 % at 1.1 rad/s, -37 % and -60° at 1.4 rad/s on this barge)")
def test_relative_motion_heave_excitation_meets_the_3d_panel_method_in_beam_seas(barge_case):
    ours, reference = _excitation(barge_case, "beam", "relative_motion")
    assert np.all(_relative_error(ours[:, 2], reference[:, 2]) < 0.10)


# The roll loads of the sharp-bilged barge converge slowly with the panel size: from the session's 1,224-panel run
# to 10,872 panels the roll diffraction moment changes by 26 % at 0.5 rad/s (the heave and sway loads by 1-3 %).
# The roll is therefore compared with the mesh-converged reference of benchmarks/bench_bem_convergence.py: our
# Capytaine runs at 1,224, 4,848 and 10,872 panels, Richardson-extrapolated (test/data).
CONVERGED_BEAM_SEA = Path(__file__).parent / "data" / "box_barge_capytaine_beam_sea.csv"


@pytest.fixture(scope="module")
def converged_roll(close_fit_barge):
    """(ω, our Froude-Krylov roll moment, the 3D run's Froude-Krylov and diffraction roll moments, and our
    diffraction roll moment by form), per unit wave amplitude, close-fit sections, beam seas."""
    with open(CONVERGED_BEAM_SEA) as handle:
        rows = list(csv.DictReader(line for line in handle if not line.startswith("#")))
    omega = np.array([float(row["omega_rad_s"]) for row in rows])
    reference = {key: np.array([complex(float(row[f"{key}_re"]), float(row[f"{key}_im"])) for row in rows])
                 for key in ("FK4", "D4")}
    ship, eq, strip = close_fit_barge
    mu = np.full(omega.size, 0.5 * math.pi)
    ours = {"haskind": haskind_transfer(strip)(omega, omega**2 / ship.gravity, mu, 0.0)[:, 3],
            "relative_motion": diffraction_transfer(strip, omega, omega**2 / ship.gravity, mu, 0.0)[:, 3]}
    froude_krylov = froude_krylov_transfer(ship, eq, omega, 0.5 * math.pi)[:, 3]
    return omega, froude_krylov, reference, ours


def test_froude_krylov_roll_moment_meets_the_converged_3d_one(converged_roll):
    omega, froude_krylov, reference, _ = converged_roll
    assert np.all(_relative_error(froude_krylov, reference["FK4"]) < 0.025)


def test_haskind_roll_excitation_meets_the_converged_3d_one_in_beam_seas(converged_roll):
    # Within 10 % (about 6° in phase) at 0.5-1.1 rad/s. From 1.2 rad/s on, the Froude-Krylov and diffraction
    # moments nearly cancel (the total falls to a tenth of its parts near 1.25 rad/s, then a quarter): there the
    # miss is measured against the Froude-Krylov moment, within 5 % of it.
    omega, froude_krylov, reference, ours = converged_roll
    total, reference_total = froude_krylov + ours["haskind"], reference["FK4"] + reference["D4"]
    away = omega <= 1.1 + 1e-9
    assert np.all(_relative_error(total[away], reference_total[away]) < 0.10)
    assert np.all(np.abs(total - reference_total) < 0.05 * np.abs(reference["FK4"]))


def test_haskind_roll_diffraction_meets_the_converged_3d_one(converged_roll):
    # From 0.9 rad/s on within 1 % and 1.5°; in the longer waves, where it is a fifth of the total roll moment,
    # the 2D diffraction moment is 3-10 % low (3-4° in phase): the ends' 3D flow.
    omega, _, reference, ours = converged_roll
    short = omega >= 0.9 - 1e-9
    assert np.all(_relative_error(ours["haskind"][short], reference["D4"][short]) < 0.05)


@pytest.mark.xfail(strict=True, reason="the relative-motion form takes the sway kinematics at one depth and the "
                   "a24 of the section: its roll diffraction moment is 41-47 % of the 3D one, and the total roll "
                   "excitation 15-100 % too high at 0.5-1.0 rad/s")
def test_relative_motion_roll_excitation_meets_the_converged_3d_one_in_beam_seas(converged_roll):
    omega, froude_krylov, reference, ours = converged_roll
    away = omega <= 1.1 + 1e-9
    total, reference_total = froude_krylov + ours["relative_motion"], reference["FK4"] + reference["D4"]
    assert np.all(_relative_error(total[away], reference_total[away]) < 0.10)


# ---------------------------------------------------------------------------------------------------------------
# Forward speed: long waves on a Wigley hull (pointed ends, so that no transom terms arise)
# ---------------------------------------------------------------------------------------------------------------


@pytest.fixture(scope="session")
def wigley_strip(config_dir):
    ship = load_ship(config_dir / "ships" / "wigley_1.yaml")
    return StripTheory(ship, omega=np.linspace(0.25, 6.0, 24))


def _long_wave_reference(strip: StripTheory, omega: float, speed: float) -> tuple[np.ndarray, np.ndarray]:
    """In waves long against the hull (k → 0) the incident vertical velocity ``w = −iω`` is the same on every
    section and the diffraction load is the radiation load of the heave velocity −w (STF 1970, Table 1):
    ``F_j = (−iω_e A_j3(U) + B_j3(U)) w``. Returns that at speed U and the same with A_j3, B_j3 at zero speed."""
    a, b = strip.coefficients([omega], speed)
    a0, b0 = strip.coefficients([omega], 0.0)
    w = -1j * omega
    return (-1j * omega * a[0, :, 2] + b[0, :, 2]) * w, (-1j * omega * a0[0, :, 2] + b0[0, :, 2]) * w


@pytest.mark.parametrize("speed", [0.0, 1.5])
def test_haskind_long_wave_limit_is_the_stf_heave_pitch_radiation_load(wigley_strip, speed):
    # Haskind in long waves: h_3 → −ω_e ω (a33 + i b33/ω_e); F_5 = −∫(x + iU/ω_e) h_3 dx gives STF's
    # A53 = −∫x a33 + U B33/ω², B53 = −∫x b33 − U A33.
    omega, k, mu = 2.5, 1e-7, math.pi
    load = HaskindTransfer(wigley_strip)([omega], [k], [mu], speed)[0]
    expected, _ = _long_wave_reference(wigley_strip, omega, speed)
    scale = abs(expected[2])
    np.testing.assert_allclose(load[2], expected[2], rtol=0, atol=5e-3 * scale)
    np.testing.assert_allclose(load[4], expected[4], rtol=0, atol=5e-3 * scale * wigley_strip.ship.length)


KCS_GRID = np.linspace(0.02, 1.2, 40)


@pytest.fixture(scope="module")
def kcs_strip(config_dir, tmp_path_factory):
    """The KCS's strip theory on KCS_GRID, for either diffraction form: ``kcs_strip(form)``. The section tables and
    the close-fit mapping the Haskind form needs are computed once, in a cache directory of this module's own
    (they depend on the hull and the grid, not on the diffraction form), so that no stale entry from another run
    is read."""
    cache = tmp_path_factory.mktemp("kcs_strip_cache")
    kcs = load_ship(config_dir / "ships" / "kcs.yaml")

    def build(form: str) -> StripTheory:
        return StripTheory(dataclasses.replace(kcs, diffraction_method=form), omega=KCS_GRID, cache_dir=cache)

    return build


def test_haskind_long_wave_limit_holds_with_a_submerged_bulb(kcs_strip):
    # The KCS bulb stations forward of the FP are fully submerged: they have no mapped potential, and their load
    # comes from their circles' coefficients. In long waves the total must still be STF's radiation load of the
    # whole hull, bulb included (its a33 moves A35 by 2-3 %, which a Haskind sum over the mapped sections misses).
    # (The pitch tests' grid: 0.8 rad/s lies between its points; the misses are 0.36 and 0.16 of the tolerances,
    # and without the submerged sections' load 2.6 and 10.7 of them, as on a grid through 0.8 rad/s.)
    strip = kcs_strip("haskind")
    assert np.any(strip.tables.submerged_area > 0.0)
    omega, k, mu = 0.8, 1e-9, math.pi
    load = HaskindTransfer(strip)([omega], [k], [mu], 0.0)[0]
    expected, _ = _long_wave_reference(strip, omega, 0.0)
    np.testing.assert_allclose(load[2], expected[2], rtol=0, atol=1e-3 * abs(expected[2]))
    np.testing.assert_allclose(load[4], expected[4], rtol=0, atol=2e-3 * abs(expected[4]))


def test_relative_motion_long_wave_limit_carries_the_u_a33_speed_coupling(wigley_strip):
    # The relative-motion pitch moment −∫x (a33 ẇ + (b33 − U ∂a33/∂x) w) dx: by parts, with a33 = 0 at the
    # pointed ends, its speed part is −U A33 w, STF's −U A33 in B53, without the U B33/ω² of A53.
    omega, k, mu, speed = 2.5, 1e-7, math.pi, 1.5
    load = diffraction_transfer(wigley_strip, np.array([omega]), np.array([k]), np.array([mu]), speed)[0]
    full, zero_speed = _long_wave_reference(wigley_strip, omega, speed)
    a0, b0 = wigley_strip.coefficients([omega], 0.0)
    w = -1j * omega
    expected_pitch = zero_speed[4] - speed * a0[0, 2, 2] * w
    scale = abs(full[2]) * wigley_strip.ship.length
    np.testing.assert_allclose(load[2], full[2], rtol=0, atol=5e-3 * abs(full[2]))
    np.testing.assert_allclose(load[4], expected_pitch, rtol=0, atol=5e-3 * scale)
    # and the U B33/ω² part is what the two forms differ by
    assert abs(load[4] - full[4]) > 0.05 * abs(full[4] - zero_speed[4])


def test_section_potentials_integrate_to_the_section_added_mass_and_damping():
    # ρ ∮ φ_j n_i dl = −(a_ij + i b_ij/ω): the potentials the Haskind relation uses are those of the coefficients.
    from ship_sim_ros.physics.hydrodynamics.lewis_forms import lewis_coefficients
    from ship_sim_ros.physics.hydrodynamics.sections import lewis_section_coefficients, lewis_section_potentials

    lewis = lewis_coefficients(np.array([10.0, 8.0]), np.array([3.0, 4.0]), np.array([0.95, 0.7]))
    omega = np.array([0.4, 1.0, 2.0])
    potentials = lewis_section_potentials(lewis, omega)
    coefficients = lewis_section_coefficients(lewis, omega)
    rho = 1025.0
    n_y, n_z = potentials.dz * potentials.weights, -potentials.dy * potentials.weights
    n_roll = potentials.y * n_z - potentials.z * n_y
    for phi, n, a, b in ((potentials.heave, n_z, coefficients.a33, coefficients.b33),
                         (potentials.sway, n_y, coefficients.a22, coefficients.b22),
                         (potentials.roll, n_roll, coefficients.a44, coefficients.b44),
                         (potentials.sway, n_roll, coefficients.a24, coefficients.b24)):
        integral = 2.0 * rho * np.sum(phi * n[:, None, :], axis=-1)  # the two halves contribute alike
        expected = -(a + 1j * b / omega)
        np.testing.assert_allclose(integral, expected, rtol=0, atol=2e-3 * np.abs(expected).max())


@pytest.mark.parametrize("form", [
    "haskind",
    pytest.param("relative_motion", marks=pytest.mark.xfail(
        strict=True, reason="the thesis's relative-motion diffraction has no counterpart of STF's U B33/ω² in A53: "
        "at speed its pitch moment in long waves carries an O(ω) term the radiation does not cancel, and the pitch "
        "TF grows without bound (KCS, Fn 0.261: 1.20, 1.35, 1.63, 2.11 at λ/L 5, 10, 20, 40)"))])
def test_pitch_follows_the_wave_slope_in_long_waves_at_speed(kcs_strip, form):
    # In waves much longer than the ship, at any speed, the ship contours the wave: pitch/(kζa) → 1.
    from ship_sim_ros.analysis.linear import linear_response

    strip = kcs_strip(form)
    ship = strip.ship
    k = 2.0 * math.pi / (np.array([10.0, 20.0]) * ship.length)
    speed = 0.261 * math.sqrt(ship.gravity * ship.length)
    response = linear_response(ship, np.sqrt(ship.gravity * k), math.pi, speed, strip=strip)
    np.testing.assert_allclose(np.abs(response.motion[:, 4]) / k, 1.0, atol=0.03)
