"""Shared fixtures: the package's ship files, loaded once per session."""

from pathlib import Path

import pytest

from ship_sim_ros.io.ship_file import load_ship

CONFIG = Path(__file__).resolve().parent.parent / "config"


@pytest.fixture(scope="session")
def config_dir() -> Path:
    return CONFIG


@pytest.fixture(scope="session")
def box_barge():
    return load_ship(CONFIG / "ships" / "box_barge.yaml")


@pytest.fixture(scope="session")
def roro():
    return load_ship(CONFIG / "ships" / "sspa2733_roro.yaml")
