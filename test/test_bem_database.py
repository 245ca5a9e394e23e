"""Capytaine NetCDF databases: the round trip, Capytaine's own layout, the cache and the one-line CLI paths."""

import math
import shutil

import numpy as np
import pytest

from ship_sim_ros.cli import main
from ship_sim_ros.io.bem_database import dataset_to_result, read_bem_database, result_to_dataset, write_bem_database
from ship_sim_ros.physics.hydrodynamics.panel_method import (
    CAPYTAINE_DOF_NAMES,
    PanelMethodResult,
    panel_method_coefficients,
)

cpt = pytest.importorskip("capytaine")


def _random_result(with_infinity: bool = True) -> PanelMethodResult:
    rng = np.random.default_rng(7)
    w, h = 4, 3

    def cplx(*shape):
        return rng.normal(size=shape) + 1j * rng.normal(size=shape)

    return PanelMethodResult(
        omega=np.linspace(0.4, 1.6, w), headings=np.radians([0.0, 90.0, 180.0]),
        added_mass=rng.normal(size=(w, 6, 6)), damping=rng.normal(size=(w, 6, 6)),
        froude_krylov=cplx(w, h, 6), diffraction=cplx(w, h, 6),
        added_mass_infinity=rng.normal(size=(6, 6)) if with_infinity else None,
        hydrostatic_stiffness=rng.normal(size=(6, 6)), inertia_matrix=rng.normal(size=(6, 6)), rho=1025.0,
        gravity=9.81, centre_of_gravity=np.array([0.0, 0.0, 1.5]), name="test_body", panels=123)


@pytest.mark.parametrize("with_infinity", [True, False])
def test_netcdf_round_trip_is_identical(tmp_path, with_infinity):
    result = _random_result(with_infinity)
    back = read_bem_database(write_bem_database(result, tmp_path / "sub" / "db.nc"))
    for name in ("omega", "headings", "added_mass", "damping", "froude_krylov", "diffraction", "hydrostatic_stiffness",
                 "inertia_matrix", "centre_of_gravity"):
        np.testing.assert_array_equal(getattr(back, name), getattr(result, name), err_msg=name)
    if with_infinity:
        np.testing.assert_array_equal(back.added_mass_infinity, result.added_mass_infinity)
    else:
        assert back.added_mass_infinity is None
    assert (back.rho, back.gravity, back.name, back.panels) == (1025.0, 9.81, "test_body", 123)


def _capytaine_sphere_dataset():
    mesh = cpt.mesh_sphere(radius=1.0, center=(0.0, 0.0, 0.0), resolution=(6, 12)).immersed_part()
    body = cpt.FloatingBody(mesh=mesh, dofs=cpt.rigid_body_dofs(rotation_center=(0.0, 0.0, 0.0)),
                            center_of_mass=(0.0, 0.0, 0.0))
    problems = [cpt.RadiationProblem(body=body, omega=w, radiating_dof=d, rho=1025.0)
                for w in (1.0, 2.0) for d in CAPYTAINE_DOF_NAMES]
    problems += [cpt.DiffractionProblem(body=body, omega=w, wave_direction=b, rho=1025.0)
                 for w in (1.0, 2.0) for b in (0.0, math.pi / 2)]
    results = cpt.BEMSolver().solve_all(problems, progress_bar=False)
    return cpt.assemble_dataset(results, hydrostatics=False)


def test_layout_is_capytaines_own_and_capytaine_files_read_back():
    theirs = _capytaine_sphere_dataset()
    ours = result_to_dataset(_random_result())
    for name in ("added_mass", "radiation_damping", "Froude_Krylov_force", "diffraction_force", "excitation_force"):
        assert ours[name].dims == theirs[name].dims, name
    for name in ("omega", "wave_direction", "radiating_dof", "influenced_dof", "g", "rho", "water_depth",
                 "forward_speed", "period", "wavenumber", "wavelength", "freq"):
        assert name in ours.coords and name in theirs.coords, name
    # Capytaine's own database, read into our typed result: A_ij is force i per motion j.
    result = dataset_to_result(theirs)
    a = theirs["added_mass"].sel(omega=2.0, influenced_dof="Pitch", radiating_dof="Surge").item()
    assert result.added_mass[1, 4, 0] == a
    np.testing.assert_array_equal(result.excitation, theirs["excitation_force"].values)


@pytest.fixture(scope="module")
def head_sea_solve(tmp_path_factory, box_barge):
    """One Capytaine solve of the box barge at 1 rad/s in head seas (the CLI's default settings), cached in a
    directory of this module's own: (that directory, the result). The cache test and the CLI test share it."""
    cache = tmp_path_factory.mktemp("panel_cache")
    return cache, panel_method_coefficients(box_barge, [1.0], [math.pi], cache_dir=cache)


def test_cache_returns_the_stored_result(tmp_path, box_barge, head_sea_solve):
    stored, first = head_sea_solve
    cache = tmp_path / "cache"
    shutil.copytree(stored, cache)
    assert len(list(cache.glob("panel-*.pkl"))) == 1  # the first solve stored its result
    second = panel_method_coefficients(box_barge, [1.0], [math.pi], cache_dir=cache)
    np.testing.assert_array_equal(first.added_mass, second.added_mass)
    other = panel_method_coefficients(box_barge, [1.1], [math.pi], cache_dir=cache)
    assert len(list(cache.glob("panel-*.pkl"))) == 2 and not np.array_equal(other.damping, first.damping)


def test_cli_capytaine_source_writes_the_database(tmp_path, capsys, config_dir, monkeypatch, head_sea_solve):
    # On a copy of the module's cache: the CLI's solve (the ship file's box barge, 1 rad/s, 180°) is the stored one.
    shutil.copytree(head_sea_solve[0], tmp_path / "cache")
    monkeypatch.setenv("SHIP_SIM_CACHE", str(tmp_path / "cache"))
    out = tmp_path / "box.nc"
    assert main(["coefficients", str(config_dir / "ships" / "box_barge.yaml"), "--source", "capytaine",
                 "--omega", "1.0", "--heading-deg", "180", "--netcdf", str(out), "--csv"]) == 0
    lines = capsys.readouterr().out.strip().splitlines()
    assert lines[0] == "omega,i,j,dof_i,dof_j,added_mass,damping"
    entries = {(int(r[1]), int(r[2])): float(r[5]) for r in (line.split(",") for line in lines[1:])}
    assert entries[(3, 3)] > 0 and (1, 1) in entries  # the panel method has surge too
    assert read_bem_database(out).omega.tolist() == [1.0]
    np.testing.assert_array_equal(read_bem_database(out).added_mass, head_sea_solve[1].added_mass)
    assert len(list((tmp_path / "cache").glob("panel-*.pkl"))) == 1  # served from the stored solve


def test_cli_one_line_errors(capsys, config_dir, monkeypatch, tmp_path):
    ship = str(config_dir / "ships" / "box_barge.yaml")
    assert main(["coefficients", ship, "--omega", "1.0", "--netcdf", str(tmp_path / "x.nc")]) == 2
    assert "--netcdf" in capsys.readouterr().err
    assert main(["coefficients", ship, "--omega", "1.0", "--source", "capytaine", "--froude", "0.1"]) == 2
    assert "zero speed" in capsys.readouterr().err
    monkeypatch.setitem(__import__("sys").modules, "capytaine", None)  # as if the bem extra were not installed
    assert main(["coefficients", ship, "--omega", "1.0", "--source", "capytaine"]) == 2
    err = capsys.readouterr().err.strip()
    assert err.count("\n") == 0 and "pip install .[bem]" in err
