"""The ship-sim command line: machine-readable outputs and one-line errors for bad files and arguments."""

import json
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from ship_sim_ros.cli import main

ROOT = Path(__file__).resolve().parent.parent


def _run(*args):
    """``ship-sim`` in a fresh Python: the exit status of the real entry point (``sys.exit(main())``)."""
    return subprocess.run([sys.executable, "-m", "ship_sim_ros.cli", *args], capture_output=True, text=True,
                          cwd=ROOT, timeout=300)


def test_hydrostatics_json_has_the_documented_keys(capsys, config_dir):
    assert main(["hydrostatics", str(config_dir / "ships" / "box_barge.yaml"), "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    for key in ("displacement_t", "volume_m3", "KB_m", "BMt_m", "GMt_m", "BMl_m", "GMl_m", "LCB_m",
                "waterplane_area_m2"):
        assert key in out
    assert out["volume_m3"] == pytest.approx(3000.0, rel=1e-6)


def test_gz_range_and_list(capsys, config_dir):
    ship = str(config_dir / "ships" / "box_barge.yaml")
    assert main(["gz", ship, "--heel-deg", "0:30:10", "--json"]) == 0
    rows = json.loads(capsys.readouterr().out)["gz"]
    assert [r["heel_deg"] for r in rows] == [0.0, 10.0, 20.0, 30.0]
    assert rows[0]["gz_m"] == pytest.approx(0.0, abs=1e-9)
    assert main(["gz", ship, "--heel-deg", "5,15"]) == 0
    lines = capsys.readouterr().out.strip().splitlines()
    assert lines[0] == "heel_deg,gz_m" and len(lines) == 3


def test_run_writes_csv_and_summary(tmp_path, capsys, config_dir):
    out = tmp_path / "run.csv"
    assert main(["run", str(config_dir / "scenarios" / "box_barge_calm.yaml"), "--duration", "10", "--out",
                 str(out), "--json"]) == 0
    summary = json.loads(capsys.readouterr().out)
    # Undamped roll decay from 2 degrees: the roll amplitude stays 2 degrees.
    assert summary["responses"]["roll_deg"]["amp"] == pytest.approx(2.0, rel=0.01)
    header = out.read_text().splitlines()[0].split(",")
    assert header[:3] == ["time_s", "x_m", "y_m"]
    assert "froude_krylov_Z_N" in header and "gravity_Z_N" in header


def test_run_reports_the_added_thrust_with_surge_held_and_the_speed_loss_with_it_free(tmp_path, capsys, config_dir):
    # The ro-ro in head waves (the default scenario's sea from ahead): 5 DOF holds the speed, and the wave loads'
    # mean surge force is the thrust a carriage adds; 6 DOF is free in surge and slows down against the same loads.
    data = yaml.safe_load((config_dir / "scenarios" / "default.yaml").read_text())
    data["ship"] = str(config_dir / "ships" / "sspa2733_roro.yaml")
    data["sea"]["relative_heading_deg"] = 180.0
    surge = {}
    for model in ("5dof", "6dof"):
        data["model"] = model
        path = _write(tmp_path / f"{model}.yaml", data)
        assert main(["run", str(path), "--duration", "120", "--transient-s", "60", "--json"]) == 0
        surge[model] = json.loads(capsys.readouterr().out)["surge"]
    held, free = surge["5dof"], surge["6dof"]
    assert held["mean_wave_surge_force_N"] < -1e4  # the waves resist
    assert held["added_thrust_N"] == pytest.approx(-held["mean_wave_surge_force_N"])
    assert "speed_loss" not in held and "added_thrust_N" not in free
    assert 0.02 < free["speed_loss"] < 0.9 and free["mean_speed_mps"] < 7.7


def _write(path: Path, data: dict) -> Path:
    path.write_text(yaml.safe_dump(data))
    return path


def _box(config_dir):
    return yaml.safe_load((config_dir / "ships" / "box_barge.yaml").read_text())


@pytest.mark.parametrize(
    "case, edit, key",
    [
        ("missing key", lambda d: d["mass"].pop("kg_m"), "mass.kg_m"),
        ("negative mass", lambda d: d["mass"].update(displacement_t=-5.0), "mass.displacement_t"),
        ("wrong unit", lambda d: d["principal_particulars"].update(length_ft=328.0), "principal_particulars.length_ft"),
        ("text for a number", lambda d: d["principal_particulars"].update(breadth_m="10 m"),
         "principal_particulars.breadth_m"),
        ("unknown generator", lambda d: d["hull"].update(generator="sphere"), "hull.generator"),
    ],
)
def test_bad_ship_file_gives_one_line_error(tmp_path, cli_in_process, config_dir, case, edit, key):
    data = _box(config_dir)
    edit(data)
    bad = _write(tmp_path / "bad_ship.yaml", data)
    result = cli_in_process("hydrostatics", str(bad))
    assert result.returncode == 2, case
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1, result.stderr
    assert "bad_ship.yaml" in lines[0] and key in lines[0]
    assert "Traceback" not in result.stderr


def _scenario(config_dir, **sea):
    data = yaml.safe_load((config_dir / "scenarios" / "roro_irregular_beam.yaml").read_text())
    data["ship"] = str(config_dir / "ships" / "sspa2733_roro.yaml")
    data["sea"].update(sea)
    return data


def test_unknown_spectrum_gives_one_line_error(tmp_path, cli_in_process, config_dir):
    bad = _write(tmp_path / "bad_scenario.yaml", _scenario(config_dir, spectrum="tma_typo"))
    result = cli_in_process("run", str(bad), "--duration", "1")
    assert result.returncode == 2
    line = result.stderr.strip()
    assert "\n" not in line and "bad_scenario.yaml" in line and "sea.spectrum" in line and "jonswap" in line


def test_speed_needs_exactly_one_unit(tmp_path, cli_in_process, config_dir):
    data = _scenario(config_dir)
    data["speed"] = {"froude": 0.2, "speed_mps": 5.0}
    result = cli_in_process("run", str(_write(tmp_path / "two_speeds.yaml", data)))
    assert result.returncode == 2 and "speed" in result.stderr and "exactly one of" in result.stderr


def test_missing_file_and_bad_range_are_clear(tmp_path, cli_in_process, config_dir, monkeypatch):
    # The real entry point once (its exit status and stderr in a fresh Python), the rest in this process.
    result = _run("hydrostatics", str(tmp_path / "nope.yaml"))
    assert result.returncode == 2 and "nope.yaml" in result.stderr and "Traceback" not in result.stderr
    monkeypatch.chdir(ROOT)
    result = cli_in_process("run", "config/scenarios/nope.yaml")
    assert result.returncode == 2 and "error: config/scenarios/nope.yaml:" in result.stderr  # the path as typed
    result = cli_in_process("gz", str(config_dir / "ships" / "box_barge.yaml"), "--heel-deg", "60:0:5")
    assert result.returncode == 2 and "--heel-deg" in result.stderr


def test_coefficients_csv_rows(capsys, config_dir):
    assert main(["coefficients", str(config_dir / "ships" / "box_barge.yaml"), "--omega", "0.5,1.0", "--csv"]) == 0
    lines = capsys.readouterr().out.strip().splitlines()
    assert lines[0] == "omega,i,j,dof_i,dof_j,added_mass,damping"
    rows = [line.split(",") for line in lines[1:]]
    entries = {(float(r[0]), int(r[1]), int(r[2])): (float(r[5]), float(r[6])) for r in rows}
    # A box symmetric port-starboard and fore-aft, G amidships: every coupling but sway-roll vanishes by symmetry
    # and is left out (Journée & Massie 2001, §6.3); at zero speed the matrices are symmetric (Timman & Newman 1962).
    expected = {(2, 2), (2, 4), (4, 2), (3, 3), (4, 4), (5, 5), (6, 6)}
    for omega in (0.5, 1.0):
        assert {(i, j) for w, i, j in entries if w == omega} == expected
        assert entries[(omega, 2, 4)] == pytest.approx(entries[(omega, 4, 2)], rel=1e-9)
        assert entries[(omega, 3, 3)][1] > 0.0  # a heaving body radiates energy: B33 > 0


def test_rao_linear_and_time_agree_for_a_small_head_wave(capsys, config_dir):
    ship = str(config_dir / "ships" / "box_barge.yaml")
    common = ["rao", ship, "--heading-deg", "180", "--omega", "0.5", "--amplitude-m", "0.01", "--json"]
    assert main(common + ["--method", "linear"]) == 0
    linear = json.loads(capsys.readouterr().out)["rows"][0]
    assert main(common + ["--method", "time", "--workers", "1"]) == 0
    time = json.loads(capsys.readouterr().out)["rows"][0]
    for key in ("heave_nondim", "pitch_nondim"):
        assert time[key] == pytest.approx(linear[key], rel=0.03)
    assert linear["heave_amp_m"] == pytest.approx(0.01 * linear["heave_nondim"])


def test_rao_5dof_needs_a_manoeuvring_block_and_6dof_needs_the_time_method(cli_in_process, config_dir):
    result = cli_in_process("rao", str(config_dir / "ships" / "wigley_1.yaml"), "--heading-deg", "90",
                   "--omega", "0.5", "--method", "time", "--model", "5dof")
    assert result.returncode == 2 and "no manoeuvring block" in result.stderr and "Traceback" not in result.stderr
    result = cli_in_process("rao", str(config_dir / "ships" / "box_barge.yaml"), "--heading-deg", "90",
                   "--omega", "0.5", "--method", "linear", "--model", "6dof")
    assert result.returncode == 2 and "free-surge" in result.stderr and "Traceback" not in result.stderr


@pytest.mark.parametrize("argv, message", [
    (["coefficients", "box_barge.yaml", "--omega", "0:1e30:1"], "--omega: expected at most 10000 values"),
    (["coefficients", "box_barge.yaml", "--source", "capytaine", "--heading-deg", "1e30"],
     "--heading-deg: expected angles within ±360°"),
    (["rao", "box_barge.yaml", "--heading-deg", "1e30", "--omega", "1.0"],
     "--heading-deg: expected an angle within ±360°"),
])
def test_absurd_grids_and_headings_are_one_line_errors(config_dir, capsys, argv, message):
    """A grid of 1e30 points would exhaust memory and a heading of 1e30° has no meaning: refused before any work."""
    argv = [argv[0], str(config_dir / "ships" / argv[1]), *argv[2:]]
    assert main(argv) == 2
    error = capsys.readouterr().err.strip()
    assert message in error and "\n" not in error
