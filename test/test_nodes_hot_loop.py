"""The nodes' hot-loop helpers: the frozen start-up garbage (the paced wait and the executor's turn are in
test_runtime_pacing.py)."""

from __future__ import annotations

import gc

from ship_sim_ros.nodes.node_support import freeze_startup_garbage


def test_freezing_moves_what_is_alive_out_of_the_collections():
    kept = [[index] for index in range(1000)]
    try:
        freeze_startup_garbage()
        assert gc.get_freeze_count() >= len(kept)
    finally:
        gc.unfreeze()
