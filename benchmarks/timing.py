"""Timing helper shared by the benchmark scripts."""

from __future__ import annotations

import math
import time
from collections.abc import Callable


def best_of(function: Callable[[], object], repeats: int = 5, number: int = 400,
            clock: Callable[[], float] = time.perf_counter) -> float:
    """Best mean time per call over ``repeats`` batches of ``number`` calls [s], after one warm-up call; ``clock``
    may be ``time.thread_time`` (CPU time, which a loaded machine distorts less than wall time)."""
    function()
    best = math.inf
    for _ in range(repeats):
        start = clock()
        for _ in range(number):
            function()
        best = min(best, (clock() - start) / number)
    return best
