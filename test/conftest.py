"""Shared fixtures: the package's ship files, loaded once per session."""

import math
import os
from pathlib import Path

import pytest

from ship_sim_ros.io.ship_file import load_ship

CONFIG = Path(__file__).resolve().parent.parent / "config"


def pytest_xdist_auto_num_workers(config) -> int:
    """``-n auto`` (setup.cfg): one worker per CPU this process may use (its affinity, which a container or
    ``taskset`` narrows), where pytest-xdist's own count is the machine's physical cores."""
    return len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count() or 1


BLAS_THREAD_VARIABLES = ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS")


def pytest_configure(config) -> None:
    """A parallel run (pytest-xdist) already puts one worker on each CPU: each worker's BLAS and OpenMP then use one
    thread (set here, in the controller, before the workers start and load numpy), where by default each would
    start a thread per CPU and the workers' threads would contend for the same CPUs (a KCS close-fit strip theory
    took 7.1-7.4 s in each of two concurrent processes, 4.8-4.9 s with one thread each). A variable already set
    is left as it is; a serial run (``-n 0``) keeps every thread."""
    if getattr(config.option, "numprocesses", None) and "PYTEST_XDIST_WORKER" not in os.environ:
        for name in BLAS_THREAD_VARIABLES:
            os.environ.setdefault(name, "1")


@pytest.fixture(scope="session")
def config_dir() -> Path:
    return CONFIG


@pytest.fixture(scope="session")
def box_barge():
    """The thesis's box barge (Koskinen 2012, Table 3) with the thesis's strip theory: Lewis sections,
    relative-motion diffraction, no drift model (the ship file's own defaults are close-fit, Haskind and the near
    field; tests of those name them)."""
    import dataclasses

    return dataclasses.replace(load_ship(CONFIG / "ships" / "box_barge.yaml"), section_mapping="lewis",
                               diffraction_method="relative_motion", wave_drift="none")


@pytest.fixture(scope="session")
def roro():
    return load_ship(CONFIG / "ships" / "sspa2733_roro.yaml")


BOX_BARGE_PANEL_OMEGA = (0.5, 0.75, 0.8, 1.0, 1.1, 1.2, 1.25, 1.3, 1.4, 1.5)
"""The frequencies [rad/s] of the session's Capytaine run of the box barge (zero speed, deep water)."""
BOX_BARGE_PANEL_HEADINGS = {"head": math.pi, "bow_quartering": 0.75 * math.pi, "beam": 0.5 * math.pi}


@pytest.fixture(scope="session")
def box_barge_panel(box_barge):
    """One Capytaine run of the box barge's hull (1,224 panels) at BOX_BARGE_PANEL_OMEGA and the three headings,
    shared by the tests that compare strip theory with it (skipped without the bem extra). Cached in
    $SHIP_SIM_CACHE, like the strip-theory tables: the other worker of a parallel run (pytest-xdist) reads it."""
    pytest.importorskip("capytaine")
    from ship_sim_ros.io.cache import default_cache_directory
    from ship_sim_ros.physics.hydrodynamics.panel_method import PanelMethodSettings, panel_method_coefficients
    from ship_sim_ros.physics.vessel.hydrostatics import HydrostaticModel

    eq = HydrostaticModel(box_barge).equilibrium()
    return panel_method_coefficients(box_barge, BOX_BARGE_PANEL_OMEGA, list(BOX_BARGE_PANEL_HEADINGS.values()),
                                     equilibrium=eq, settings=PanelMethodSettings(infinite_frequency=False),
                                     cache_dir=default_cache_directory())


@pytest.fixture
def cli_in_process(capsys):
    """``ship-sim ARGS`` as ``main(ARGS)`` in this process (no 1.3 s+ interpreter start and import per call):
    ``cli_in_process(*args)`` returns a CompletedProcess like ``subprocess.run``'s, with the status main returns
    (or argparse's SystemExit code), what it wrote, and in stderr the warnings a fresh Python would print there
    (not the deprecation ones it hides). An exception main lets through, which a fresh Python would print as a
    traceback, fails the test. The real entry point's exit status is test_cli_commands.py's subprocess test."""
    import subprocess
    import warnings

    from ship_sim_ros.cli import main

    def run(*args: str) -> subprocess.CompletedProcess:
        capsys.readouterr()
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("default")
            try:
                code = main(list(args))
            except SystemExit as exc:
                code = exc.code
        out, err = capsys.readouterr()
        shown = [w for w in caught if not issubclass(w.category, (DeprecationWarning, PendingDeprecationWarning))]
        err += "".join(warnings.formatwarning(w.message, w.category, w.filename, w.lineno) for w in shown)
        return subprocess.CompletedProcess(list(args), code, out, err)

    return run
