"""Where the application keeps its disk caches: ``$SHIP_SIM_CACHE``, else ``~/.cache/ship_sim_ros``.

The physics takes the directory as an argument (``StripTheory(..., cache_dir=...)``, ``build_model(...,
cache_dir=...)``; ``None`` there means no disk cache); the environment is read here, where the application starts.
"""

from __future__ import annotations

import os
from pathlib import Path

__all__ = ["CACHE_ENVIRONMENT_VARIABLE", "default_cache_directory"]

CACHE_ENVIRONMENT_VARIABLE = "SHIP_SIM_CACHE"
"""The environment variable that moves the caches."""


def default_cache_directory() -> Path:
    """``$SHIP_SIM_CACHE`` if set and not empty, else ``~/.cache/ship_sim_ros`` (the section tables' home)."""
    return Path(os.environ.get(CACHE_ENVIRONMENT_VARIABLE) or Path.home() / ".cache" / "ship_sim_ros")
