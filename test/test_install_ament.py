"""The package installed the way colcon installs an ament_python package, and its executables found as ``ros2 run``
finds them.

colcon's ament_python build runs ``setup.py egg_info build install --prefix <install>
--single-version-externally-managed`` (offline, no build isolation); here the prefix is a temporary folder. The
install must hold the ament index marker (share/ament_index/resource_index/packages/ship_sim_ros), package.xml and
config/ under share/ship_sim_ros/, and every console script under lib/ship_sim_ros/ (setup.cfg's script dirs).
``ros2 run ship_sim_ros <exe>`` is ``get_package_prefix('ship_sim_ros') + /lib/ship_sim_ros/<exe>`` with the prefix
on AMENT_PREFIX_PATH; colcon's setup puts <prefix>/lib/pythonX.Y/site-packages on PYTHONPATH.
"""

from __future__ import annotations

import configparser
import os
import subprocess
import sys
from pathlib import Path

import pytest
from ros_test_support import assert_one_line_error, reserve_domain_id, ros_environment

ROOT = Path(__file__).resolve().parent.parent
PACKAGE = "ship_sim_ros"
EXECUTABLES = {"ship-sim", "simulator", "autopilot", "recorder", "player", "foxglove_bridge"}
"""The console scripts the README documents."""


@pytest.fixture(scope="module")
def installed(tmp_path_factory) -> Path:
    """A colcon-style install of this source tree into a temporary prefix; returns the prefix."""
    base = tmp_path_factory.mktemp("colcon")
    build, prefix = base / "build", base / "install"
    build.mkdir()
    command = [sys.executable, "setup.py", "-q", "egg_info", "--egg-base", str(build), "build", "--build-base",
               str(build / "build"), "install", "--prefix", str(prefix), "--record", str(build / "install.log"),
               "--single-version-externally-managed"]
    result = subprocess.run(command, cwd=ROOT, stdin=subprocess.DEVNULL, capture_output=True, text=True, timeout=120)
    assert result.returncode == 0, result.stdout + result.stderr
    return prefix


def _site_packages(prefix: Path) -> Path:
    return prefix / "lib" / f"python{sys.version_info.major}.{sys.version_info.minor}" / "site-packages"


def _environment(prefix: Path, domain_id: int) -> dict[str, str]:
    """What sourcing the install's setup script gives: the prefix before the underlay (this venv) on
    AMENT_PREFIX_PATH, its site-packages on PYTHONPATH (instead of this source tree)."""
    env = ros_environment(domain_id)
    env["AMENT_PREFIX_PATH"] = os.pathsep.join([str(prefix), sys.prefix])
    env["PYTHONPATH"] = str(_site_packages(prefix))
    return env


def _error_and_printed(folder: Path, env: dict[str, str], executable: Path, bad_args: list[str],
                       code: str) -> tuple[str, str]:
    """The one-line error of the installed ``executable`` run with ``bad_args`` in ``folder``, and what ``code``
    prints in the interpreter of its #! line."""
    def run(*command: str) -> subprocess.CompletedProcess:
        return subprocess.run(list(command), cwd=folder, env=env, stdin=subprocess.DEVNULL, capture_output=True,
                              text=True, timeout=60)

    result = run(str(executable), *bad_args)
    line = assert_one_line_error(result.returncode, result.stderr, executable.name)
    printed = run(executable.read_text().splitlines()[0].removeprefix("#!"), "-c", code)
    assert printed.returncode == 0, printed.stderr
    return line, printed.stdout


def test_the_install_has_the_ament_layout(installed):
    assert (installed / "share" / "ament_index" / "resource_index" / "packages" / PACKAGE).is_file()
    assert (installed / "share" / PACKAGE / "package.xml").read_text() == (ROOT / "package.xml").read_text()
    for name in ("simulator.yaml", "autopilot.yaml", "scenarios/default.yaml", "ships/sspa2733_roro.yaml"):
        assert (installed / "share" / PACKAGE / "config" / name).is_file(), name
    assert (_site_packages(installed) / PACKAGE / "nodes" / "simulator.py").is_file()
    assert not (installed / "bin").exists()  # the scripts go to lib/<package>, where ros2 run looks


def test_ros2_run_finds_every_console_script(installed, monkeypatch):
    from ament_index_python.packages import get_package_prefix

    monkeypatch.setenv("AMENT_PREFIX_PATH", os.pathsep.join([str(installed), sys.prefix]))
    prefix = Path(get_package_prefix(PACKAGE))
    assert prefix == installed
    # Every console_scripts entry point of this setup.py (the egg-info the install wrote) is an executable there.
    entry_points = configparser.ConfigParser()
    entry_points.read(next(_site_packages(installed).glob(f"{PACKAGE}-*.egg-info")) / "entry_points.txt")
    scripts = set(entry_points["console_scripts"])
    assert scripts == EXECUTABLES
    for name in scripts:
        executable = prefix / "lib" / PACKAGE / name
        assert executable.is_file() and os.access(executable, os.X_OK), executable


def test_the_installed_simulator_runs_from_its_prefix(installed, tmp_path):
    """Started as ``ros2 run ship_sim_ros simulator`` would start it, from a folder outside the source tree: a bad
    parameter gives the one-line error and status 2; the code and the config it uses are the installed ones."""
    env = _environment(installed, reserve_domain_id())
    # The executable's interpreter imports the installed package and finds config/ through the ament index.
    line, where = _error_and_printed(tmp_path, env, installed / "lib" / PACKAGE / "simulator",
                                     ["--ros-args", "-p", "mode:=warp"], "import ship_sim_ros, ship_sim_ros.io.config "
                                     "as c; print(ship_sim_ros.__file__); print(c.package_config_dir())")
    assert line == "simulator: error: parameter 'mode': expected one of realtime, fast, rtf, got 'warp'"
    module, config = where.split()
    assert Path(module) == _site_packages(installed) / PACKAGE / "__init__.py"
    assert Path(config) == installed / "share" / PACKAGE / "config"


def test_the_installed_compile_step_runs_the_installed_scenarios(installed, tmp_path):
    """``ros2 run ship_sim_ros ship-sim compile`` (the step after a colcon build that compiles numba's kernels,
    beside the installed sources) is there, and its code paths are the installed scenario files."""
    env = _environment(installed, reserve_domain_id())
    line, cases = _error_and_printed(tmp_path, env, installed / "lib" / PACKAGE / "ship-sim",
                                     ["compile", "--workers", "0"], "from ship_sim_ros.precompile import compile_"
                                     "cases as c; print('\\n'.join(sorted({str(case.scenario) for case in c()})))")
    assert line == "ship-sim: error: --workers: expected an integer >= 1, found 0"
    scenarios = installed / "share" / PACKAGE / "config" / "scenarios"
    assert cases.split() == sorted(str(path) for path in scenarios.glob("*.yaml"))
