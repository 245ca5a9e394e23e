"""A pickle on disk in place of a computation (the idea of capytaine's ``tools/cache_on_disk.py``).

The caller names the file (a key made of everything the result depends on) and passes the directory in: the
physics never decides where caches live (``ship_sim_ros.io.cache`` does, where the application starts).

Several processes may share a cache directory (the test suite's workers, a campaign's, two nodes started
together): an entry is written under a temporary name and renamed into place, so no reader ever sees part of
one, and whoever builds an entry holds a lock beside it (``<file>.lock``, ``flock``) that a second process wanting
the same entry waits on, then reads the first's result instead of computing it again.
"""

from __future__ import annotations

import contextlib
import os
import pickle
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import TypeVar

try:
    import fcntl
except ImportError:  # not POSIX: no lock, two processes may build the same entry (each writes it whole)
    fcntl = None

__all__ = ["cached_pickle"]

T = TypeVar("T")

_MISSING = object()


def cached_pickle(path: Path | None, compute: Callable[[], T]) -> T:
    """The object pickled at ``path``, or ``compute()`` written there (atomically: a temporary file, then a rename).

    ``path`` None: no cache. A file that cannot be read back (truncated, written by an older version whose classes
    or modules have moved) is recomputed and replaced; a cache that cannot be written (read-only, full disk) is
    skipped, never an error. While one process computes an entry, another asking for it waits and reads it.
    """
    if path is None:
        return compute()
    cached = _load(path)
    if cached is not _MISSING:
        return cached
    with _building(path):
        cached = _load(path)  # built by another process while this one waited for the lock
        if cached is not _MISSING:
            return cached
        result = compute()
        _store(path, result)
    return result


def _load(path: Path):
    """The object at ``path``, or ``_MISSING`` if there is none or it cannot be unpickled."""
    if path.is_file():
        try:
            with path.open("rb") as handle:
                return pickle.load(handle)
        except (OSError, pickle.UnpicklingError, EOFError, AttributeError, ImportError):
            pass
    return _MISSING


def _store(path: Path, result: object) -> None:
    temporary = path.with_suffix(f".{os.getpid()}.tmp")
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        with temporary.open("wb") as handle:
            pickle.dump(result, handle)
        temporary.replace(path)
    except OSError:
        with contextlib.suppress(OSError):
            temporary.unlink()


@contextlib.contextmanager
def _building(path: Path) -> Iterator[None]:
    """Hold the entry's lock file for the block (nothing where it cannot be created: a read-only cache)."""
    if fcntl is None:
        yield
        return
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        handle = open(path.with_name(path.name + ".lock"), "ab")  # held across the yield
    except OSError:
        yield
        return
    with handle:
        fcntl.flock(handle, fcntl.LOCK_EX)
        try:
            yield
        finally:
            fcntl.flock(handle, fcntl.LOCK_UN)
