"""Campaign runner: results in job order on every backend, the result cache, resuming, and a real Dask cluster.

The task below is a top-level function of this module: the process pool's workers (spawned interpreters) and the
LocalCluster's workers inherit ``sys.path``, where pytest put this folder; the separate ``dask-worker`` process of
the scheduler test gets it through ``PYTHONPATH``.
"""

from __future__ import annotations

import argparse
import io
import json
import os
import subprocess
import sys
import time
import uuid
from pathlib import Path

import numpy as np
import pytest
from tqdm import tqdm

from ship_sim_ros.analysis import campaign
from ship_sim_ros.analysis.campaign import (
    CampaignError,
    add_campaign_arguments,
    cache_key,
    campaign_options,
    file_digest,
    run_campaign,
)

TEST_DIR = Path(__file__).resolve().parent
ROOT = TEST_DIR.parent


def oscillator_task(job):
    """A damped, forced oscillator integrated with numpy (deterministic); leaves one marker file per call.

    Raises when ``<marker_dir>/fail-<seed>`` exists, so a test can make chosen jobs fail, then succeed.
    """
    marker_dir = Path(job["marker_dir"])
    seed = int(job["seed"])
    (marker_dir / f"call-{seed}-{os.getpid()}-{uuid.uuid4().hex}").touch()
    if (marker_dir / f"fail-{seed}").exists():
        raise RuntimeError(f"injected failure for seed {seed}")
    rng = np.random.default_rng(seed)
    omega, zeta, force = rng.uniform(0.5, 2.0), rng.uniform(0.02, 0.2), rng.uniform(0.5, 1.5)
    dt, x, v = 0.01, 0.0, 0.0
    t = np.arange(2000) * dt
    drive = force * np.sin(job["omega_drive"] * t)
    xs = np.empty_like(t)
    for n in range(t.size):  # semi-implicit Euler
        v += dt * (drive[n] - 2 * zeta * omega * v - omega**2 * x)
        x += dt * v
        xs[n] = x
    return {"seed": seed, "peak": float(np.max(np.abs(xs))), "rms": float(np.sqrt(np.mean(xs**2))),
            "final": (float(xs[-1]), float(v)), "omega": np.float64(omega)}


def _jobs(marker_dir: Path, n: int = 6) -> list[dict]:
    marker_dir.mkdir(parents=True, exist_ok=True)
    return [{"seed": seed, "omega_drive": 0.8 + 0.1 * seed, "marker_dir": str(marker_dir)} for seed in range(n)]


def _calls(marker_dir: Path) -> dict[int, list[int]]:
    """seed -> pids of the processes that ran it."""
    calls: dict[int, list[int]] = {}
    for path in marker_dir.glob("call-*"):
        _, seed, pid, _ = path.name.split("-")
        calls.setdefault(int(seed), []).append(int(pid))
    return calls


def _expected(jobs: list[dict]) -> list[dict]:
    return [json.loads(json.dumps(oscillator_task(job))) for job in jobs]


@pytest.fixture
def progress_updates(monkeypatch):
    """Force the progress bar on (into a buffer) and record its updates."""
    updates: list[int] = []

    class RecordingBar(tqdm):
        def update(self, n=1):
            updates.append(n)
            return super().update(n)

    def bar(total, initial, description, enabled):
        return RecordingBar(total=total, initial=initial, desc=description, file=io.StringIO(), disable=False)

    monkeypatch.setattr(campaign, "_progress", bar)
    return updates


def test_results_in_job_order_and_equal_on_every_backend(tmp_path, progress_updates):
    jobs = _jobs(tmp_path / "expected")
    expected = _expected(jobs)
    backends = {"in-process": {"workers": 1}, "process-pool": {"workers": 2},
                "dask-local": {"local_cluster": True, "workers": 2}}
    for name, options in backends.items():
        markers = tmp_path / name
        jobs = _jobs(markers)
        progress_updates.clear()
        results = run_campaign(oscillator_task, jobs, cache_dir=tmp_path / f"cache-{name}", description=name,
                               **options)
        assert results.stats.backend == name
        assert results.stats.computed == len(jobs) and results.stats.cached == 0
        assert [r["seed"] for r in results] == list(range(len(jobs)))
        assert results == expected, name
        assert sum(progress_updates) == len(jobs), name  # the bar advances as each result arrives
        pids = {pid for pids in _calls(markers).values() for pid in pids}
        if name == "in-process":
            assert pids == {os.getpid()}
        else:
            assert os.getpid() not in pids
    # tuples and numpy scalars came back as JSON would give them, so a cached result equals a fresh one
    assert isinstance(expected[0]["final"], list) and type(expected[0]["omega"]) is float


def test_second_run_reuses_the_cache(tmp_path):
    markers, cache = tmp_path / "markers", tmp_path / "cache"
    jobs = _jobs(markers)
    first = run_campaign(oscillator_task, jobs, workers=2, cache_dir=cache, progress=False)
    assert {seed: len(pids) for seed, pids in _calls(markers).items()} == {seed: 1 for seed in range(len(jobs))}
    assert len(list(cache.rglob("*.json"))) == len(jobs)
    assert not list(cache.rglob("*.tmp"))  # atomic writes leave no temporary files

    second = run_campaign(oscillator_task, jobs, workers=2, cache_dir=cache, progress=False)
    assert second == first
    assert (second.stats.cached, second.stats.computed, second.stats.backend) == (len(jobs), 0, "cache")
    assert sum(len(pids) for pids in _calls(markers).values()) == len(jobs)  # the task was not called again

    # a job's cache_salt (e.g. a ship file's digest) is part of the key: changing it reruns that job only
    jobs[2] = {**jobs[2], "cache_salt": "ship-file-v2"}
    third = run_campaign(oscillator_task, jobs, workers=1, cache_dir=cache, progress=False)
    assert (third.stats.cached, third.stats.computed) == (len(jobs) - 1, 1)
    assert len(_calls(markers)[2]) == 2
    # so is the campaign-wide salt
    fourth = run_campaign(oscillator_task, jobs[:2], workers=1, cache_dir=cache, cache_salt="v2", progress=False)
    assert fourth.stats.computed == 2


def test_half_finished_campaign_resumes(tmp_path):
    markers, cache = tmp_path / "markers", tmp_path / "cache"
    jobs = _jobs(markers)
    for seed in (1, 4):
        (markers / f"fail-{seed}").touch()
    with pytest.raises(CampaignError) as raised:
        run_campaign(oscillator_task, jobs, workers=2, cache_dir=cache, progress=False)
    error = raised.value
    message = str(error)
    assert "2 of 6 jobs failed" in message
    assert '"seed":1' in message and '"seed":4' in message and "injected failure for seed 1" in message
    assert [f.index for f in error.failures] == [1, 4]
    assert isinstance(error.__cause__, RuntimeError)
    assert [r is None for r in error.results] == [False, True, False, False, True, False]
    assert (error.stats.computed, error.stats.failed) == (4, 2)
    assert len(list(cache.rglob("*.json"))) == 4  # the good results were cached before the error

    for seed in (1, 4):
        (markers / f"fail-{seed}").unlink()
    resumed = run_campaign(oscillator_task, jobs, workers=2, cache_dir=cache, progress=False)
    assert (resumed.stats.cached, resumed.stats.computed) == (4, 2)
    calls = {seed: len(pids) for seed, pids in _calls(markers).items()}
    assert calls == {0: 1, 1: 2, 2: 1, 3: 1, 4: 2, 5: 1}  # only the missing jobs ran again
    assert resumed == _expected(jobs)


def test_failure_in_process_names_the_job(tmp_path):
    markers = tmp_path / "markers"
    jobs = _jobs(markers, 3)
    (markers / "fail-2").touch()
    with pytest.raises(CampaignError, match=r"job 2 .*\"seed\":2.*injected failure"):
        run_campaign(oscillator_task, jobs, workers=1, cache_dir=tmp_path / "cache", progress=False)
    assert len(list((tmp_path / "cache").rglob("*.json"))) == 2


def test_corrupt_cache_files_are_recomputed(tmp_path):
    markers, cache = tmp_path / "markers", tmp_path / "cache"
    jobs = _jobs(markers, 4)
    first = run_campaign(oscillator_task, jobs, workers=1, cache_dir=cache, progress=False)
    paths = [campaign._cache_path(cache, cache_key(oscillator_task, job)) for job in jobs]
    paths[0].write_text('{"format": 1, "key": "')  # truncated
    paths[1].write_text(json.dumps({"format": 1, "key": "someone else's", "result": {}}))
    paths[2].write_bytes(b"\xff\xfe\x00garbage")
    again = run_campaign(oscillator_task, jobs, workers=1, cache_dir=cache, progress=False)
    assert again == first
    assert (again.stats.cached, again.stats.computed) == (1, 3)
    assert run_campaign(oscillator_task, jobs, workers=1, cache_dir=cache, progress=False).stats.cached == 4


def test_identical_jobs_run_once_and_no_cache_runs_all(tmp_path):
    markers = tmp_path / "markers"
    job = _jobs(markers, 1)[0]
    results = run_campaign(oscillator_task, [job, dict(job), job], workers=2, cache_dir=tmp_path / "c",
                           progress=False)
    assert results[0] == results[1] == results[2]
    assert len(_calls(markers)[0]) == 1
    uncached = run_campaign(oscillator_task, [job, job], workers=1, cache=False, progress=False)
    assert uncached.stats.cache_dir is None and uncached.stats.computed == 2
    assert len(_calls(markers)[0]) == 3


def test_default_cache_dir_follows_ship_sim_cache(tmp_path, monkeypatch):
    monkeypatch.setenv("SHIP_SIM_CACHE", str(tmp_path / "env-cache"))
    assert campaign.default_cache_dir() == tmp_path / "env-cache" / "campaigns"
    monkeypatch.delenv("SHIP_SIM_CACHE")
    assert campaign.default_cache_dir() == Path.home() / ".cache" / "ship_sim_ros" / "campaigns"


def test_cache_key_is_canonical():
    a = {"seed": 1, "omega": 0.5, "pair": (1, 2)}
    b = {"pair": [1, 2], "omega": np.float64(0.5), "seed": np.int64(1)}
    assert cache_key(oscillator_task, a) == cache_key(oscillator_task, b)
    assert cache_key(oscillator_task, a) != cache_key(oscillator_task, {**a, "cache_salt": "x"})
    assert cache_key(oscillator_task, a) != cache_key(oscillator_task, a, cache_salt="x")
    assert cache_key(oscillator_task, a) != cache_key(_expected, a)  # the task's name is part of the key


def test_file_digest(tmp_path):
    one, two = tmp_path / "one.yaml", tmp_path / "two.yaml"
    one.write_text("a: 1\n")
    two.write_text("b: 2\n")
    digest = file_digest(one, two)
    assert len(digest) == 64 and digest == file_digest(str(one), str(two))
    assert digest != file_digest(two, one) and digest != file_digest(one)
    moved = tmp_path / "moved.yaml"
    moved.write_text("a: 1\n")
    assert file_digest(moved, two) == digest  # content, not name
    one.write_text("a: 2\n")
    assert file_digest(one, two) != digest
    folder = tmp_path / "folder"
    folder.mkdir()
    (folder / "x.txt").write_text("x")
    before = file_digest(folder)
    (folder / "x.txt").write_text("y")
    assert file_digest(folder) != before
    with pytest.raises(FileNotFoundError):
        file_digest(tmp_path / "missing.yaml")


def test_file_digest_of_a_source_folder_ignores_runtime_caches_but_not_edits(tmp_path):
    """The validation salt hashes physics/: byte-code and numba cache files written by running the code must not
    change it, while an edit of a module must."""
    package = tmp_path / "physics"
    (package / "sea").mkdir(parents=True)
    module = package / "sea" / "waves.py"
    module.write_text("OMEGA = 1.0\n")
    (package / "data.csv").write_text("omega,amplitude\n1.0,2.0\n")
    before = file_digest(package)
    cache = package / "sea" / "__pycache__"
    cache.mkdir()
    (cache / "waves.cpython-311.pyc").write_bytes(b"\x00compiled")
    (cache / "waves.encounter-42.py311.nbi").write_bytes(b"index")
    (cache / "waves.encounter-42.py311.1.nbc").write_bytes(b"machine code")
    (package / "stray.pyc").write_bytes(b"\x00")
    assert file_digest(package) == before
    module.write_text("OMEGA = 2.0\n")
    assert file_digest(package) != before
    module.write_text("OMEGA = 1.0\n")
    (package / "data.csv").write_text("omega,amplitude\n1.0,2.5\n")
    assert file_digest(package) != before  # the data files the code reads count too


def test_bad_arguments(tmp_path):
    jobs = _jobs(tmp_path / "m", 2)
    with pytest.raises(ValueError, match="either scheduler or local_cluster"):
        run_campaign(oscillator_task, jobs, scheduler="tcp://127.0.0.1:1", local_cluster=True)
    with pytest.raises(ValueError, match="workers must be at least 1"):
        run_campaign(oscillator_task, jobs, workers=0)
    with pytest.raises(TypeError, match="job 1 is a list"):
        run_campaign(oscillator_task, [jobs[0], [1, 2]], cache_dir=tmp_path / "c")
    with pytest.raises(TypeError, match="job 0 .* is not JSON-serialisable"):
        run_campaign(oscillator_task, [{"x": object()}], cache_dir=tmp_path / "c")
    with pytest.raises(TypeError, match="top-level, picklable task"):
        run_campaign(lambda job: {"x": job["seed"]}, jobs, workers=2, cache_dir=tmp_path / "c")
    # in-process, a local function is fine
    assert run_campaign(lambda job: {"x": job["seed"]}, jobs, workers=1, cache_dir=tmp_path / "c",
                        progress=False) == [{"x": 0}, {"x": 1}]
    with pytest.raises(CampaignError, match="expected a mapping"):
        run_campaign(lambda job: [1], jobs[:1], workers=1, cache=False, progress=False)


def test_command_line_options():
    parser = argparse.ArgumentParser()
    add_campaign_arguments(parser)
    assert campaign_options(parser.parse_args([])) == {"workers": None, "scheduler": None, "local_cluster": False,
                                                       "cache_dir": None, "cache": True, "progress": True}
    options = campaign_options(parser.parse_args(["--scheduler", "tcp://10.0.0.1:8786", "--no-cache"]))
    assert options["scheduler"] == "tcp://10.0.0.1:8786" and options["cache"] is False
    assert campaign_options(parser.parse_args(["--workers", "3", "--cache-dir", "/tmp/x"]))["cache_dir"] == Path(
        "/tmp/x")
    with pytest.raises(SystemExit):
        parser.parse_args(["--workers", "2", "--scheduler", "tcp://h:1"])


# ---------------------------------------------------------------------------------- a real dask-scheduler


def _wait_for(predicate, timeout: float, what: str, processes, logs):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        value = predicate()
        if value:
            return value
        for process, log in zip(processes, logs):
            if process.poll() is not None:
                pytest.fail(f"{what}: a process exited with {process.returncode}:\n{log.read_text()}")
        time.sleep(0.1)
    pytest.fail(f"{what}: not ready after {timeout} s:\n" + "\n".join(log.read_text() for log in logs))


def _stop(process: subprocess.Popen) -> None:
    if process.poll() is None:
        process.terminate()
        try:
            process.wait(timeout=20)
        except subprocess.TimeoutExpired:
            process.kill()
            process.wait(timeout=10)


def test_scheduler_option_against_a_real_dask_scheduler(tmp_path):
    from distributed import Client

    env = {**os.environ, "PYTHONPATH": os.pathsep.join(filter(None, [str(TEST_DIR), str(ROOT),
                                                                     os.environ.get("PYTHONPATH")]))}
    scheduler_file = tmp_path / "scheduler.json"
    logs = [tmp_path / "scheduler.log", tmp_path / "worker.log"]
    processes: list[subprocess.Popen] = []
    try:
        with open(logs[0], "w") as log:
            processes.append(subprocess.Popen(
                [sys.executable, "-m", "distributed.cli.dask_scheduler", "--host", "127.0.0.1", "--port", "0",
                 "--no-dashboard", "--scheduler-file", str(scheduler_file)],
                stdout=log, stderr=subprocess.STDOUT, env=env, cwd=tmp_path))

        def scheduler_address():
            try:
                return json.loads(scheduler_file.read_text())["address"]
            except (OSError, ValueError, KeyError):
                return None

        address = _wait_for(scheduler_address, 60, "dask-scheduler", processes, logs[:1])
        port = int(address.rsplit(":", 1)[1])
        with open(logs[1], "w") as log:
            processes.append(subprocess.Popen(
                [sys.executable, "-m", "distributed.cli.dask_worker", address, "--nworkers", "1", "--nthreads", "1",
                 "--no-dashboard", "--local-directory", str(tmp_path / "worker-space")],
                stdout=log, stderr=subprocess.STDOUT, env=env, cwd=tmp_path))
        with Client(address, timeout=30, set_as_default=False) as client:
            _wait_for(lambda: len(client.scheduler_info()["workers"]) >= 1, 60, "dask-worker", processes, logs)

        markers, cache = tmp_path / "markers", tmp_path / "cache"
        jobs = _jobs(markers)
        results = run_campaign(oscillator_task, jobs, scheduler=f"tcp://127.0.0.1:{port}", cache_dir=cache,
                               progress=False)
        assert results.stats.backend == "dask-scheduler"
        worker_pids = {pid for pids in _calls(markers).values() for pid in pids}
        assert os.getpid() not in worker_pids and len(worker_pids) == 1  # one worker process ran them all
        assert results == _expected(_jobs(tmp_path / "expected"))

        # the scheduler file works too, and the second run is served from the cache
        again = run_campaign(oscillator_task, jobs, scheduler=str(scheduler_file), cache_dir=cache, progress=False)
        assert again == results and again.stats.cached == len(jobs)

        # a failing job on the cluster is reported by name, the others cached
        (markers / "fail-7").touch()
        more = _jobs(markers, 8)
        with pytest.raises(CampaignError, match=r"job 7 .*injected failure for seed 7"):
            run_campaign(oscillator_task, more, scheduler=address, cache_dir=cache, progress=False)
        assert len(list(cache.rglob("*.json"))) == 7
    finally:
        for process in reversed(processes):
            _stop(process)
