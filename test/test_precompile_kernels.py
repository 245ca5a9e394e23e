"""``ship-sim compile`` (the installation's step, ship_sim_ros.precompile): after it, a fresh process's first step
of a scenario compiles no numba kernel (every kernel it reaches loads from numba's cache), so the first start after
an install costs what a warm start does. Timing is ``ship-sim bench`` case (d), not a test.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from ship_sim_ros.cli import main
from ship_sim_ros.physics.dynamics.assembly import MODELS
from ship_sim_ros.precompile import SEA_KINDS, compile_cases

ROOT = Path(__file__).resolve().parent.parent
SCENARIOS = ROOT / "config" / "scenarios"

FIRST_STEP = """
import sys
from numba.core.registry import CPUDispatcher
from ship_sim_ros.io.scenario import load_scenario
from ship_sim_ros.simulation import build_simulation

run = build_simulation(load_scenario(sys.argv[1]))
run.simulation.step()
dispatchers = {id(value): (name + "." + key, value) for name, module in list(sys.modules.items())
               if name.startswith("ship_sim_ros.") for key, value in vars(module).items()
               if isinstance(value, CPUDispatcher)}
for label, dispatcher in dispatchers.values():
    if dispatcher.signatures:
        print(label, sum(dispatcher.stats.cache_hits.values()), sum(dispatcher.stats.cache_misses.values()))
"""
"""Prints, for every ship_sim_ros kernel the first step called, its cache hits and its compilations."""


def test_every_scenario_model_and_sea_is_a_case():
    cases = compile_cases(SCENARIOS)
    files = sorted(SCENARIOS.glob("*.yaml"))
    assert cases[0].scenario.stem == "default" and cases[0].model is None
    assert {case.scenario for case in cases if case.model is None and not case.manoeuvre} == set(files)
    assert any(case.manoeuvre for case in cases)
    default = {(case.model, case.sea) for case in cases if case.scenario.stem == "default" and case.model}
    assert default == {(model, sea) for model in MODELS for sea in SEA_KINDS}
    # The ship file's other radiation memory model (the state-space fit of issue 23) is a path of its own.
    assert any(case.memory == "state_space" and case.model is None for case in cases if case.scenario.stem == "default")


def test_after_compile_the_first_step_of_a_scenario_compiles_nothing(tmp_path):
    """The default scenario and the irregular one, each in its own fresh process, on a numba cache that only
    ``ship-sim compile`` filled (the scenario folder holds just those two files, to keep the test short)."""
    scenarios = tmp_path / "scenarios"
    scenarios.mkdir()
    for name in ("default.yaml", "roro_irregular_beam.yaml"):
        shutil.copy(SCENARIOS / name, scenarios / name)
    env = dict(os.environ, NUMBA_CACHE_DIR=str(tmp_path / "numba"), SHIP_SIM_CACHE=str(tmp_path / "cache"))
    # The ships the copies name are relative paths: let them resolve against the package's ships.
    shutil.copytree(SCENARIOS.parent / "ships", tmp_path / "ships")
    command = [sys.executable, "-c",
               "import json, sys; from pathlib import Path; from ship_sim_ros.precompile import compile_kernels; "
               "print(json.dumps(compile_kernels(2, Path(sys.argv[1]))))", str(scenarios)]
    done = subprocess.run(command, capture_output=True, text=True, env=env, timeout=600)
    assert done.returncode == 0, done.stderr
    assert json.loads(done.stdout.splitlines()[-1])["total_s"] > 0
    for name in ("default.yaml", "roro_irregular_beam.yaml"):
        first = subprocess.run([sys.executable, "-c", FIRST_STEP, str(scenarios / name)], capture_output=True,
                               text=True, env=env, timeout=300)
        assert first.returncode == 0, first.stderr
        kernels = [line.split() for line in first.stdout.splitlines()]
        assert len(kernels) >= 5, first.stdout  # the step reached the compiled kernels
        compiled = [label for label, _, misses in kernels if int(misses)]
        assert not compiled, f"{name}: compiled at the first step after ship-sim compile: {compiled}"


@pytest.mark.parametrize("workers", ["0", "-2"])
def test_compile_refuses_a_worker_count_below_one(capsys, workers):
    # In this process (the real entry point's exit status is test_cli_commands.py's): refused before any work.
    assert main(["compile", "--workers", workers]) == 2
    assert capsys.readouterr().err.strip() == f"ship-sim: error: --workers: expected an integer >= 1, found {workers}"
