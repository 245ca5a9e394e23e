"""The strip-theory section tables' disk cache: only where the caller asks for one, and a file that cannot be
unpickled (an older cache naming a module that no longer exists) is recomputed and replaced, never raised."""

import pickle

import numpy as np

from ship_sim_ros.physics.hydrodynamics.strip_theory import SectionTables, StripTheory

OMEGA = np.linspace(0.3, 2.0, 12)


def test_no_cache_directory_writes_nothing(box_barge, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    monkeypatch.setenv("HOME", str(tmp_path))
    StripTheory(box_barge, omega=OMEGA)
    assert not any(tmp_path.rglob("sections-*.pkl"))


def test_a_cache_file_that_cannot_be_unpickled_is_recomputed(box_barge, tmp_path):
    fresh = StripTheory(box_barge, omega=OMEGA, cache_dir=tmp_path)
    (path,) = tmp_path.glob("sections-*.pkl")
    # A pickle of a class in a module that does not exist, as an older cache holds after a module moved.
    path.write_bytes(b"cship_sim_ros_module_that_does_not_exist\nSectionTables\n.")
    again = StripTheory(box_barge, omega=OMEGA, cache_dir=tmp_path)
    for a, b in zip(fresh.coefficients(OMEGA), again.coefficients(OMEGA)):
        assert np.array_equal(a, b)
    with path.open("rb") as handle:
        assert isinstance(pickle.load(handle), SectionTables)  # replaced by a readable one
    cached = StripTheory(box_barge, omega=OMEGA, cache_dir=tmp_path)
    assert np.array_equal(cached.coefficients(OMEGA)[0], fresh.coefficients(OMEGA)[0])
