"""The disk cache (physics/common/disk_cache.py) shared by processes, as the test suite's workers share
$SHIP_SIM_CACHE: two processes asking for one missing entry at once compute it once, and both get the whole result
(the second waits on the first's lock, then reads its file); no temporary or partial file is left."""

from __future__ import annotations

import multiprocessing
import os
import pickle
import time
from pathlib import Path

from ship_sim_ros.physics.common.disk_cache import cached_pickle

PAYLOAD = list(range(200_000))
"""Big enough that a reader of a half-written file would fail to unpickle it."""


def _slow_payload(log: Path) -> list[int]:
    with log.open("a") as handle:
        handle.write(f"{os.getpid()}\n")
    time.sleep(1.0)
    return PAYLOAD


def _ask(entry: str, log: str, start: float, results: multiprocessing.Queue) -> None:
    time.sleep(max(0.0, start - time.time()))
    value = cached_pickle(Path(entry), lambda: _slow_payload(Path(log)))
    results.put(value == PAYLOAD)


def test_two_processes_asking_for_one_entry_compute_it_once(tmp_path):
    entry, log = tmp_path / "cache" / "entry.pkl", tmp_path / "computed.log"
    context = multiprocessing.get_context("spawn")
    results = context.Queue()
    start = time.time() + 2.0  # both ask at once, after both have started
    workers = [context.Process(target=_ask, args=(str(entry), str(log), start, results)) for _ in range(2)]
    for worker in workers:
        worker.start()
    got = [results.get(timeout=60) for _ in workers]
    for worker in workers:
        worker.join(timeout=60)
        assert worker.exitcode == 0
    assert got == [True, True]
    assert len(log.read_text().split()) == 1  # one computed, the other read its file
    with entry.open("rb") as handle:
        assert pickle.load(handle) == PAYLOAD
    assert sorted(p.name for p in entry.parent.iterdir()) == ["entry.pkl", "entry.pkl.lock"]
