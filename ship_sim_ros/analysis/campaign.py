"""Campaigns: many independent simulations, run in parallel, with a progress bar and a result cache.

:func:`run_campaign` maps a *task* over a list of *jobs* and returns the results in job order:

* the task is a top-level (picklable) function that takes one JSON-serialisable job mapping and returns a
  JSON-serialisable result mapping (its module must be importable where it runs: in the worker processes, or on
  every Dask worker);
* **backends**: a local process pool by default (``workers`` processes, default ``os.cpu_count()``;
  ``workers=1`` runs in this process, with no pool); a Dask distributed cluster when ``scheduler`` is given
  (``"tcp://host:port"``, or the path of a scheduler file), or a ``distributed.LocalCluster`` with
  ``local_cluster=True``. The same campaign code thus runs on one core, on one machine or on a cluster;
* a **progress bar** (tqdm, on stderr) advances as results arrive, whatever the backend;
* results are **cached by input hash**: the key is the SHA-256 of a canonical JSON of the task's qualified name,
  the job (which may carry a ``cache_salt``, e.g. :func:`file_digest` of the ship and scenario files it reads)
  and the campaign's ``cache_salt``. Each result is one JSON file under ``cache_dir`` (default
  ``$SHIP_SIM_CACHE/campaigns``, else ``~/.cache/ship_sim_ros/campaigns``), written atomically by this process
  as soon as it arrives, so a campaign that stops half-way (a failure, Ctrl-C, a lost machine) resumes where it
  stopped: cached jobs are not run again. A corrupt or foreign cache file is ignored and its job recomputed;
* a job that fails does not stop the others: when every job has finished (and the good results are cached),
  :class:`CampaignError` is raised, naming the failed jobs and chaining the first failure.

Example::

    salt = file_digest("config/ships/sspa2733_roro.yaml")
    jobs = [{"ship": "config/ships/sspa2733_roro.yaml", "omega": w, "cache_salt": salt} for w in (0.35, 0.55)]
    rows = run_campaign(sspa_time_job, jobs, description="SSPA 2733")
    print(rows.stats)        # CampaignStats(total=2, cached=0, computed=2, ...)

The cache key does not see the task's code: change ``cache_salt`` (or clear the cache) when the physics changes.
Results are cached by this (the client) process, so Dask workers need not share its file system. The process pool
starts its workers with ``spawn`` (safe beside threads, the same on every OS): a script that calls
:func:`run_campaign` must do so under ``if __name__ == "__main__":``.
"""

from __future__ import annotations

import argparse
import contextlib
import hashlib
import json
import logging
import os
import pickle
import tempfile
import time
import traceback
from collections.abc import Callable, Iterator, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from tqdm import tqdm

from ..io.cache import default_cache_directory

__all__ = ["CampaignError", "CampaignResults", "CampaignStats", "JobFailure", "add_campaign_arguments",
           "cache_key", "campaign_options", "default_cache_dir", "file_digest", "run_campaign"]

log = logging.getLogger(__name__)

Task = Callable[[Mapping], Mapping]

#: Version of the cache-file layout (part of every key: a new layout never reads old files).
CACHE_FORMAT = 1
#: How many characters of a job's JSON an error message quotes.
_JOB_TEXT_LIMIT = 300


# ----------------------------------------------------------------------------------------------------- results


@dataclass(frozen=True)
class CampaignStats:
    """What a campaign did: how many jobs came from the cache, were computed or failed, on which backend."""

    total: int
    cached: int
    computed: int
    failed: int
    #: ``in-process``, ``process-pool``, ``dask-local``, ``dask-scheduler``, or ``cache`` (nothing left to run).
    backend: str
    #: processes used (``None``: a cluster's own, with ``scheduler``).
    workers: int | None
    elapsed_s: float
    cache_dir: Path | None


class CampaignResults(list):
    """The results in job order (a plain ``list`` of dicts), with the campaign's :class:`CampaignStats`."""

    stats: CampaignStats

    def __init__(self, results: Sequence[dict[str, Any]], stats: CampaignStats) -> None:
        super().__init__(results)
        self.stats = stats


@dataclass(frozen=True)
class JobFailure:
    """One failed job: its position in the job list, the job, and the exception (with its traceback text)."""

    index: int
    job: Mapping
    error: BaseException
    traceback: str = ""


class CampaignError(RuntimeError):
    """Some jobs of a campaign failed; the others' results are cached (and kept in :attr:`results`).

    Attributes:
        failures: every failed job, in job order.
        results: the results in job order, ``None`` where the job failed.
        stats: the campaign's statistics.
    """

    def __init__(self, task_name: str, failures: list[JobFailure], results: list[dict[str, Any] | None],
                 stats: CampaignStats) -> None:
        self.failures = failures
        self.results = results
        self.stats = stats
        first = failures[0]
        lines = [f"campaign {task_name}: {len(failures)} of {stats.total} jobs failed "
                 f"({stats.total - stats.failed} results cached or computed)"]
        for failure in failures[:5]:
            lines.append(f"  job {failure.index} {_job_text(failure.job)}: {type(failure.error).__name__}: "
                         f"{failure.error}")
        if len(failures) > 5:
            lines.append(f"  ... and {len(failures) - 5} more")
        if first.traceback:
            lines.append(f"first failure (job {first.index}):\n{first.traceback.rstrip()}")
        super().__init__("\n".join(lines))


# ------------------------------------------------------------------------------------------------ hashing


def _json_default(value: Any) -> Any:
    """JSON fallback for paths and numpy values (arrays and scalars have ``tolist``)."""
    if isinstance(value, os.PathLike):
        return os.fspath(value)
    if hasattr(value, "tolist"):
        return value.tolist()
    raise TypeError(f"{type(value).__name__} is not JSON-serialisable")


def _canonical_json(value: Any) -> str:
    """A deterministic JSON text: sorted keys, no spaces, tuples as lists, numpy values as Python numbers."""
    return json.dumps(value, sort_keys=True, separators=(",", ":"), ensure_ascii=True, default=_json_default)


def _task_name(task: Callable[..., Any]) -> str:
    """``module.qualname`` of the task (the part of the cache key that says which computation it is)."""
    module = getattr(task, "__module__", None)
    qualname = getattr(task, "__qualname__", None)
    if not module or not qualname:
        raise TypeError(f"task {task!r}: expected a top-level function with __module__ and __qualname__")
    return f"{module}.{qualname}"


def cache_key(task: Callable[..., Any], job: Mapping, cache_salt: str = "") -> str:
    """The cache key of one job: SHA-256 (hex) of the canonical JSON of task name, job and salts.

    ``job`` may carry its own ``cache_salt`` (it is part of the job, so of the key); ``cache_salt`` here is the
    campaign-wide one.
    """
    payload = {"format": CACHE_FORMAT, "task": _task_name(task), "job": job,
               "job_salt": job.get("cache_salt", ""), "salt": cache_salt}
    return hashlib.sha256(_canonical_json(payload).encode("utf-8")).hexdigest()


_RUNTIME_CACHE_DIRS = frozenset({"__pycache__"})
"""Folders that Python and numba write while running, left out of a directory's :func:`file_digest`."""
_RUNTIME_CACHE_SUFFIXES = frozenset({".pyc", ".pyo", ".nbi", ".nbc"})
"""Byte-code and numba cache files (index, compiled code), left out of a directory's :func:`file_digest`."""


def _is_runtime_cache(relative: Path) -> bool:
    return relative.suffix in _RUNTIME_CACHE_SUFFIXES or any(part in _RUNTIME_CACHE_DIRS for part in relative.parts)


def file_digest(*paths: str | os.PathLike[str]) -> str:
    """SHA-256 (hex) of the contents of files, in the order given, for a job's ``cache_salt``.

    A directory counts as its source and data files below it, sorted by relative path (which is hashed too): the
    files that Python and numba write there while running (``__pycache__`` folders, ``*.pyc``, ``*.nbi``,
    ``*.nbc``) are left out, so that running the code does not change the digest of its folder. File names of the
    arguments themselves are not hashed: moving a file does not invalidate the cache, editing it does.

    Raises:
        FileNotFoundError: a path does not exist.
    """
    digest = hashlib.sha256()
    for path in map(Path, paths):
        if path.is_dir():
            files = sorted(p for p in path.rglob("*") if p.is_file() and not _is_runtime_cache(p.relative_to(path)))
            digest.update(f"dir:{len(files)}\0".encode())
            for file in files:
                digest.update(f"{file.relative_to(path).as_posix()}\0".encode())
                _update_with_file(digest, file)
        else:
            _update_with_file(digest, path)
    return digest.hexdigest()


def _update_with_file(digest: Any, path: Path) -> None:
    data = path.read_bytes()
    digest.update(f"file:{len(data)}\0".encode())
    digest.update(data)


# -------------------------------------------------------------------------------------------------- cache


def default_cache_dir() -> Path:
    """``$SHIP_SIM_CACHE/campaigns``, else ``~/.cache/ship_sim_ros/campaigns`` (beside the section tables)."""
    return default_cache_directory() / "campaigns"


def _cache_path(cache_dir: Path, key: str) -> Path:
    return cache_dir / key[:2] / f"{key}.json"


def _read_cache(cache_dir: Path, key: str) -> dict[str, Any] | None:
    """The cached result of ``key``, or ``None`` when absent, unreadable, corrupt or written for another key."""
    path = _cache_path(cache_dir, key)
    try:
        data = path.read_bytes()
    except FileNotFoundError:
        return None
    except OSError as error:
        log.warning("campaign cache %s: unreadable (%s); recomputing", path, error)
        return None
    try:
        entry = json.loads(data.decode("utf-8"))
    except ValueError:  # UnicodeDecodeError and JSONDecodeError both
        log.warning("campaign cache %s: corrupt JSON; recomputing", path)
        return None
    if (not isinstance(entry, dict) or entry.get("key") != key or entry.get("format") != CACHE_FORMAT
            or not isinstance(entry.get("result"), dict)):
        log.warning("campaign cache %s: not a result for this key; recomputing", path)
        return None
    return entry["result"]


def _write_atomic(path: Path, text: str) -> None:
    """Write ``text`` to ``path`` through a temporary file in the same folder and a rename (never half a file)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, temp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.stem}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as handle:
            handle.write(text)
            handle.flush()
            os.fsync(handle.fileno())
        os.replace(temp, path)
    except BaseException:
        with contextlib.suppress(OSError):
            os.unlink(temp)
        raise


def _write_cache(cache_dir: Path, key: str, task_name: str, job: Mapping, result: dict[str, Any],
                 elapsed_s: float | None) -> None:
    entry = {"format": CACHE_FORMAT, "key": key, "task": task_name, "job": job, "result": result,
             "elapsed_s": elapsed_s, "written": time.strftime("%Y-%m-%dT%H:%M:%S%z")}
    try:
        _write_atomic(_cache_path(cache_dir, key), _canonical_json(entry))
    except OSError as error:  # a full disk must not lose the result in hand
        log.warning("campaign cache %s: cannot write (%s); result kept in memory only", cache_dir, error)


# ------------------------------------------------------------------------------------------------ helpers


def _job_text(job: Mapping) -> str:
    try:
        text = _canonical_json(job)
    except (TypeError, ValueError):
        text = repr(job)
    return text if len(text) <= _JOB_TEXT_LIMIT else text[: _JOB_TEXT_LIMIT - 3] + "..."


def _normalise_result(result: Any) -> dict[str, Any]:
    """The result as it reads back from the cache (a JSON round trip), so fresh and cached results are equal."""
    if not isinstance(result, Mapping):
        raise TypeError(f"the task returned {type(result).__name__}, expected a mapping")
    return json.loads(_canonical_json(dict(result)))


def _format_traceback(error: BaseException) -> str:
    return "".join(traceback.format_exception(type(error), error, error.__traceback__))


def _progress(total: int, initial: int, description: str, enabled: bool) -> tqdm:
    """The progress bar: on stderr, shown when enabled and stderr is a terminal."""
    return tqdm(total=total, initial=initial, desc=description or None, unit="job", dynamic_ncols=True,
                disable=None if enabled else True, leave=True)


# --------------------------------------------------------------------------------------------------- backends
#
# Each backend yields (pending index, result or None, exception or None, traceback text) as jobs finish.

Outcome = tuple[int, Any, BaseException | None, str]


def _run_in_process(task: Task, jobs: Sequence[Mapping]) -> Iterator[Outcome]:
    for index, job in enumerate(jobs):
        try:
            result = task(job)
        except Exception as error:  # every job failure is reported at the end, not raised at once
            yield index, None, error, _format_traceback(error)
        else:
            yield index, result, None, ""


def _run_process_pool(task: Task, jobs: Sequence[Mapping], workers: int) -> Iterator[Outcome]:
    import multiprocessing
    from concurrent.futures import ProcessPoolExecutor, as_completed

    # "spawn": fresh interpreters, safe beside threads (a Dask client, tqdm's monitor) and the same on every OS.
    pool = ProcessPoolExecutor(max_workers=workers, mp_context=multiprocessing.get_context("spawn"))
    try:
        futures = {pool.submit(task, job): index for index, job in enumerate(jobs)}
        for future in as_completed(futures):
            error = future.exception()
            if error is not None:
                yield futures[future], None, error, _format_traceback(error)
            else:
                yield futures[future], future.result(), None, ""
    except BaseException:
        pool.shutdown(wait=False, cancel_futures=True)
        raise
    pool.shutdown(wait=True)


def _run_dask(task: Task, jobs: Sequence[Mapping], scheduler: str | None, workers: int | None,
              name: str) -> Iterator[Outcome]:
    try:
        from distributed import Client, LocalCluster, as_completed
    except ImportError as error:  # pragma: no cover - distributed is an install requirement
        raise RuntimeError("the Dask backend needs the 'distributed' package (pip install distributed)") from error

    with contextlib.ExitStack() as stack:
        if scheduler is None:
            cluster = stack.enter_context(LocalCluster(n_workers=workers or os.cpu_count() or 1, threads_per_worker=1,
                                                       processes=True, dashboard_address=None))
            client = stack.enter_context(Client(cluster, set_as_default=False))
        elif Path(scheduler).is_file():
            client = stack.enter_context(Client(scheduler_file=scheduler, set_as_default=False))
        else:
            client = stack.enter_context(Client(scheduler, set_as_default=False))
        futures = client.map(task, list(jobs), pure=False, key=[f"{name}-{index}-{os.urandom(6).hex()}"
                                                                for index in range(len(jobs))])
        index_of = {future.key: index for index, future in enumerate(futures)}
        try:
            for future in as_completed(futures, loop=client.loop):
                index = index_of[future.key]
                try:  # an error in the task, a lost worker (KilledWorker), a cancellation by the scheduler
                    result = future.result()
                except Exception as error:
                    remote = future.traceback() if future.status == "error" else error.__traceback__
                    yield index, None, error, "".join(traceback.format_exception(type(error), error, remote))
                else:
                    yield index, result, None, ""
                future.release()
        except BaseException:
            client.cancel(futures)
            raise


# ------------------------------------------------------------------------------------------------------- API


def run_campaign(task: Task, jobs: Sequence[Mapping], *, workers: int | None = None, scheduler: str | None = None,
                 local_cluster: bool = False, cache_dir: Path | None = None, cache: bool = True,
                 cache_salt: str = "", progress: bool = True, description: str = "") -> CampaignResults:
    """Run ``task(job)`` for every job, in parallel, and return the results in job order.

    Args:
        task: a top-level function (picklable by reference) from one JSON-serialisable job mapping to a
            JSON-serialisable result mapping. Its module must be importable by the workers.
        jobs: the job mappings. A job may carry a ``cache_salt`` (e.g. :func:`file_digest` of the files it reads).
        workers: process-pool size (default ``os.cpu_count()``; 1 runs in this process, without a pool; never
            more than the jobs left to run), or the LocalCluster's worker count. Ignored with ``scheduler``.
        scheduler: a Dask scheduler address (``"tcp://host:port"``) or scheduler-file path: run on that cluster.
        local_cluster: run on a Dask ``LocalCluster`` started (and stopped) for this campaign.
        cache_dir: where results are cached (default :func:`default_cache_dir`).
        cache: read and write the cache (``False``: compute every job, keep nothing).
        cache_salt: a campaign-wide salt of the cache key (e.g. a code or data version).
        progress: show a progress bar on stderr (only when stderr is a terminal).
        description: the progress bar's label.

    Returns:
        The results in job order, as JSON round-trips (so a cached result equals a fresh one), with ``.stats``.

    Raises:
        ValueError: bad options (``scheduler`` with ``local_cluster``, ``workers`` < 1).
        TypeError: a job is not a JSON-serialisable mapping, or the process pool cannot pickle the task.
        CampaignError: one or more jobs failed (after every other job finished and its result was cached).
    """
    start = time.perf_counter()
    if scheduler is not None and local_cluster:
        raise ValueError("run_campaign: give either scheduler or local_cluster, not both")
    if workers is not None and workers < 1:
        raise ValueError(f"run_campaign: workers must be at least 1, found {workers}")
    task_name = _task_name(task)
    jobs = list(jobs)
    keys: list[str] = []
    for index, job in enumerate(jobs):
        if not isinstance(job, Mapping):
            raise TypeError(f"campaign {task_name}: job {index} is a {type(job).__name__}, expected a mapping")
        try:
            keys.append(cache_key(task, job, cache_salt))
        except (TypeError, ValueError) as error:
            raise TypeError(f"campaign {task_name}: job {index} {_job_text(job)} is not JSON-serialisable: "
                            f"{error}") from error
    directory = Path(cache_dir) if cache_dir is not None else default_cache_dir()

    results: list[dict[str, Any] | None] = [None] * len(jobs)
    # Jobs to run: one per distinct key (identical jobs are computed once), or every job without a cache.
    pending: dict[str, list[int]] = {}
    for index, key in enumerate(keys):
        hit = _read_cache(directory, key) if cache else None
        if hit is not None:
            results[index] = hit
        else:
            pending.setdefault(key if cache else str(index), []).append(index)
    n_cached = len(jobs) - sum(len(indices) for indices in pending.values())
    run_keys = list(pending)
    run_jobs = [jobs[pending[key][0]] for key in run_keys]

    outcomes: Iterator[Outcome]
    n_workers: int | None
    if not run_jobs:  # everything cached: start no pool and connect to no cluster
        backend, n_workers, outcomes = "cache", 0, iter(())
    elif scheduler is not None or local_cluster:
        backend = "dask-scheduler" if scheduler is not None else "dask-local"
        n_workers = None if scheduler is not None else (workers or os.cpu_count() or 1)
        outcomes = _run_dask(task, run_jobs, scheduler, n_workers, task_name)
    else:
        n_workers = max(1, min(workers or os.cpu_count() or 1, len(run_jobs)))
        if n_workers == 1:
            backend, outcomes = "in-process", _run_in_process(task, run_jobs)
        else:
            try:
                pickle.dumps(task)
            except Exception as error:
                raise TypeError(f"campaign {task_name}: the process pool needs a top-level, picklable task "
                                f"({error}); use workers=1 for a local function") from error
            backend, outcomes = "process-pool", _run_process_pool(task, run_jobs, n_workers)
    log.info("campaign %s: %d jobs, %d cached, %d to run (%s, %s workers)", task_name, len(jobs), n_cached,
             len(run_jobs), backend, n_workers)

    failures: list[JobFailure] = []
    last = time.perf_counter()
    with _progress(len(jobs), n_cached, description, progress) as bar:
        for run_index, result, error, text in outcomes:
            now = time.perf_counter()
            key = run_keys[run_index]
            indices = pending[key]
            job = jobs[indices[0]]
            if error is None:
                try:
                    result = _normalise_result(result)
                except (TypeError, ValueError) as bad:
                    error = TypeError(f"non-JSON-serialisable result: {bad}")
                    text = ""
            if error is not None:
                failures.extend(JobFailure(index, jobs[index], error, text) for index in indices)
                bar.set_postfix(failed=len(failures), refresh=False)
            else:
                if cache:
                    _write_cache(directory, key, task_name, job, result, now - last)
                for index in indices:
                    results[index] = result
            last = now
            bar.update(len(indices))

    computed = len(jobs) - n_cached - len(failures)
    stats = CampaignStats(total=len(jobs), cached=n_cached, computed=computed, failed=len(failures),
                          backend=backend, workers=n_workers, elapsed_s=time.perf_counter() - start,
                          cache_dir=directory if cache else None)
    log.info("campaign %s: %d computed, %d failed in %.1f s", task_name, computed, len(failures), stats.elapsed_s)
    if failures:
        failures.sort(key=lambda failure: failure.index)
        raise CampaignError(task_name, failures, results, stats) from failures[0].error
    return CampaignResults(results, stats)  # type: ignore[arg-type]  # no None left without failures


# ----------------------------------------------------------------------------------------------- command line


def add_campaign_arguments(parser: argparse.ArgumentParser) -> None:
    """Add the campaign options to a command: ``--workers N | --scheduler ADDRESS | --local-cluster``,
    ``--cache-dir``, ``--no-cache``, ``--no-progress``. Read them back with :func:`campaign_options`."""
    group = parser.add_argument_group("campaign")
    backend = group.add_mutually_exclusive_group()
    backend.add_argument("--workers", type=int, default=None, metavar="N",
                         help="local worker processes (default: all cores; 1: in this process)")
    backend.add_argument("--scheduler", default=None, metavar="ADDRESS",
                         help="run on a Dask cluster: scheduler address tcp://host:port or scheduler file")
    backend.add_argument("--local-cluster", action="store_true", help="run on a Dask LocalCluster")
    group.add_argument("--cache-dir", type=Path, default=None,
                       help="result cache (default $SHIP_SIM_CACHE/campaigns or ~/.cache/ship_sim_ros/campaigns)")
    group.add_argument("--no-cache", action="store_true", help="recompute every run and cache nothing")
    group.add_argument("--no-progress", action="store_true", help="no progress bar")


def campaign_options(args: argparse.Namespace) -> dict[str, Any]:
    """The keyword arguments of :func:`run_campaign` from options added by :func:`add_campaign_arguments`."""
    if args.workers is not None and args.workers < 1:
        raise ValueError(f"--workers: expected at least 1, found {args.workers}")
    return {"workers": args.workers, "scheduler": args.scheduler, "local_cluster": bool(args.local_cluster),
            "cache_dir": args.cache_dir, "cache": not args.no_cache, "progress": not args.no_progress}
