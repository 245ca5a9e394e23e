"""A pickle on disk in place of a computation (the idea of capytaine's ``tools/cache_on_disk.py``).

The caller names the file (a key made of everything the result depends on) and passes the directory in: the
physics never decides where caches live (``ship_sim_ros.io.cache`` does, where the application starts).
"""

from __future__ import annotations

import os
import pickle
from collections.abc import Callable
from pathlib import Path
from typing import TypeVar

__all__ = ["cached_pickle"]

T = TypeVar("T")


def cached_pickle(path: Path | None, compute: Callable[[], T]) -> T:
    """The object pickled at ``path``, or ``compute()`` written there (atomically: a temporary file, then a rename).

    ``path`` None: no cache. A file that cannot be read back (truncated, written by an older version whose classes
    or modules have moved) is recomputed and replaced; a cache that cannot be written (read-only, full disk) is
    skipped, never an error.
    """
    if path is None:
        return compute()
    if path.is_file():
        try:
            with path.open("rb") as handle:
                return pickle.load(handle)
        except (OSError, pickle.UnpicklingError, EOFError, AttributeError, ImportError):
            pass
    result = compute()
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        temporary = path.with_suffix(f".{os.getpid()}.tmp")
        with temporary.open("wb") as handle:
            pickle.dump(result, handle)
        temporary.replace(path)
    except OSError:
        pass
    return result
