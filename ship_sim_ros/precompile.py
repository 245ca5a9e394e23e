"""``ship-sim compile``: numba's kernels compiled once, at installation, instead of at the first start.

numba compiles a kernel (``njit(cache=True)``) at its first call in a process and caches the machine code on disk,
beside the source in ``__pycache__`` (or under ``$NUMBA_CACHE_DIR``), keyed by the source file's path and
modification time; a later process loads it in milliseconds. The first start after an install would otherwise
compile every kernel its step reaches (13.5 s for the default scenario on one core of the 2-core machine, most of
it in the wetted-surface, Froude-Krylov and radiation-memory kernels and in the error-message code numba builds
for their array checks).

This module reaches the kernels by running the code paths, never by listing them: a few steps of every scenario
file under ``config/scenarios`` as written; each of their ships with every model of
:data:`~ship_sim_ros.physics.dynamics.assembly.MODELS` it supports, in calm water, a regular and an irregular sea;
and the compiled 3-DOF manoeuvring loop (:func:`~ship_sim_ros.analysis.manoeuvres.simulate_mmg_3dof`) with both
standard rudder schedules for every ship with a ``manoeuvring`` block. A kernel added or rewritten is compiled
when one of those paths reaches it; a kernel whose file changes after this command runs is recompiled by numba at
its next first call (its cache entry no longer matches), so a stale cache costs time, never correctness. The
section tables and drift tables those runs build land in ``$SHIP_SIM_CACHE`` as usual.

The cases run in separate processes (``spawn``: numba is never imported in this one), ``workers`` at a time;
numba writes each cache file under a temporary name and renames it, so two processes compiling the same kernel
leave one whole entry.
"""

from __future__ import annotations

import math
import multiprocessing
import os
import time
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass
from pathlib import Path

__all__ = ["CompileCase", "compile_cases", "run_case", "compile_kernels", "STEPS_PER_CASE"]

STEPS_PER_CASE = 3
"""Time steps each scenario case runs: the first reaches every kernel of a step; more check the memory history."""

MANOEUVRE_STEPS = 20
"""Steps of the compiled 3-DOF manoeuvring loop per schedule."""

SEA_KINDS = ("calm", "regular", "irregular")
"""The seas each ship runs in (``calm`` has no wave kernels, ``irregular`` sums many components)."""

IRREGULAR_COMPONENTS = 2
"""Components of the irregular (long-crested) sea of a case: the kernels do not depend on the count, and a drift
table over two frequencies and one heading costs a second where a short-crested sea's costs a minute."""


@dataclass(frozen=True)
class CompileCase:
    """One code path: a scenario file, optionally with another model or sea (``None``: as written) or another
    radiation memory model (``memory``), or the compiled 3-DOF manoeuvring loop of that file's ship (``manoeuvre``
    True)."""

    scenario: Path
    model: str | None = None
    sea: str | None = None
    manoeuvre: bool = False
    memory: str | None = None

    @property
    def label(self) -> str:
        if self.manoeuvre:
            return f"{self.scenario.stem}: 3-DOF MMG turning circle and zig-zag"
        if self.memory is not None:
            return f"{self.scenario.stem}: as written, {self.memory} memory"
        if self.model is None:
            return f"{self.scenario.stem}: as written"
        return f"{self.scenario.stem}: {self.model}, {self.sea} sea"


def compile_cases(scenario_dir: Path | None = None) -> list[CompileCase]:
    """The cases for every scenario file in ``scenario_dir`` (default: the package's ``config/scenarios``).

    The default scenario comes first and the manoeuvring loops next, so that two processes start on paths that
    share few kernels; the variants, which mostly load what those compiled, follow. A ship (by ship file) gets
    its model and sea variants and its manoeuvres once, from the first scenario file that names it.
    """
    from .io.config import package_config_dir
    from .io.scenario import load_scenario
    from .physics.dynamics.assembly import MODELS
    from .physics.vessel.ship import RADIATION_MEMORY_MODELS

    directory = scenario_dir or package_config_dir() / "scenarios"
    files = sorted(directory.glob("*.yaml"), key=lambda path: (path.stem != "default", path.name))
    as_written, manoeuvres, variants = [], [], []
    ships: set[str] = set()
    for path in files:
        as_written.append(CompileCase(path))
        scenario = load_scenario(path)
        if scenario.ship.name in ships:
            continue
        ships.add(scenario.ship.name)
        manoeuvring = scenario.ship.manoeuvring is not None
        if manoeuvring:
            manoeuvres.append(CompileCase(path, manoeuvre=True))
        variants += [CompileCase(path, model, sea) for model, definition in MODELS.items()
                     if manoeuvring or not definition.manoeuvring for sea in SEA_KINDS]
        radiation = scenario.ship.radiation
        if radiation.source == "strip_theory":  # the other memory model's kernels, from the sections' own fit
            variants += [CompileCase(path, memory=memory) for memory in RADIATION_MEMORY_MODELS
                         if memory != radiation.memory]
    return as_written[:1] + manoeuvres + as_written[1:] + variants


def _sea(kind: str, time_step: float, relative_heading: float):
    """A sea of ``kind`` the scenario's time step resolves (20 steps per period or more)."""
    from .io.scenario import STEPS_PER_WAVE_PERIOD, SeaSpec

    shortest_period = STEPS_PER_WAVE_PERIOD * time_step
    if kind == "calm":
        return SeaSpec("calm")
    if kind == "regular":
        return SeaSpec("regular", amplitude=1.0, frequency=min(0.6, 2.0 * math.pi / shortest_period),
                       relative_heading=relative_heading)
    return SeaSpec("irregular", significant_height=2.0, peak_period=max(10.0, shortest_period),
                   relative_heading=relative_heading, components=IRREGULAR_COMPONENTS, seed=1)


def run_case(case: CompileCase) -> float:
    """Run one case (in a worker process); its wall time [s]."""
    from dataclasses import replace

    from .io.scenario import load_scenario
    from .simulation import build_simulation

    start = time.perf_counter()
    scenario = load_scenario(case.scenario)
    if case.manoeuvre:
        from .analysis.manoeuvres import MMGManoeuvringModel, simulate_mmg_3dof
        from .physics.control.schedules import ZigzagSchedule, constant_rudder

        speed = scenario.speed if scenario.speed > 0 else scenario.ship.speed_from_froude(0.15)
        ship = MMGManoeuvringModel.from_ship(scenario.ship, approach_speed=speed)
        dt = scenario.time_step
        angle = math.radians(20.0)
        for schedule in (constant_rudder(angle, t_execute=dt), ZigzagSchedule(angle, angle)):
            simulate_mmg_3dof(ship, schedule, MANOEUVRE_STEPS * dt, dt)
        return time.perf_counter() - start
    if case.memory is not None:
        ship = replace(scenario.ship, radiation=replace(scenario.ship.radiation, memory=case.memory))
        scenario = replace(scenario, ship=ship)
    if case.model is not None:
        relative_heading = scenario.sea.relative_heading if scenario.sea.kind != "calm" else math.radians(30.0)
        scenario = replace(scenario, model=case.model, sea=_sea(case.sea, scenario.time_step, relative_heading))
    run = build_simulation(scenario)
    for _ in range(STEPS_PER_CASE):
        run.simulation.step()
    return time.perf_counter() - start


def compile_kernels(workers: int | None = None, scenario_dir: Path | None = None,
                    progress: bool = False) -> dict[str, float]:
    """Run every case of :func:`compile_cases` in ``workers`` processes (default: the CPUs this process may use);
    the wall time of each case [s] by its label, and ``total_s``."""
    cases = compile_cases(scenario_dir)
    if workers is None:
        workers = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count() or 1
    if workers < 1:
        raise ValueError(f"workers: expected an integer >= 1, found {workers}")
    start = time.perf_counter()
    times = {}
    context = multiprocessing.get_context("spawn")
    with ProcessPoolExecutor(max_workers=min(workers, len(cases)), mp_context=context) as pool:
        for case, elapsed in zip(cases, pool.map(run_case, cases)):
            times[case.label] = elapsed
            if progress:
                print(f"  {elapsed:6.1f} s  {case.label}", flush=True)
    times["total_s"] = time.perf_counter() - start
    return times
