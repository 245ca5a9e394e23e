"""Fuzzing the io layer: a mutated ship or scenario file either loads or gives the one-line ConfigError.

The shipped files are mutated deterministically (a seeded random choice of key and mutation: wrong types,
missing and unknown keys, NaN and infinities, negative, zero, 1e30, integers of 400 digits, strings, lists,
nested nonsense, absurd geometry) and only loaded and validated, never simulated. Whatever the file, the
loader must raise nothing but :class:`ConfigError`, with one line naming the file and a key.
"""

from __future__ import annotations

import copy
import math
import random
import re
from pathlib import Path

import pytest
import yaml

from ship_sim_ros.io.config import ConfigError
from ship_sim_ros.io.scenario import load_scenario
from ship_sim_ros.io.ship_file import load_ship

CONFIG = Path(__file__).resolve().parent.parent / "config"
SHIPS = sorted((CONFIG / "ships").glob("*.yaml"))
SCENARIOS = sorted((CONFIG / "scenarios").glob("*.yaml"))
SEED = 20240607
MUTATIONS_PER_SHIP = 12
MUTATIONS_PER_SCENARIO = 14

NONSENSE = {
    "text": "nonsense",
    "empty text": "",
    "list": [1, 2, 3],
    "nested": {"deeper": [None, {"deepest": ["x", 1.5]}]},
    "nan": math.nan,
    "inf": math.inf,
    "-inf": -math.inf,
    "negative": -1.0,
    "zero": 0,
    "1e30": 1e30,
    "-1e30": -1e30,
    "10**400": 10**400,
    "-10**400": -(10**400),
    "true": True,
    "null": None,
}


def _paths(value, prefix=()):
    """The path of every value in a document: mapping keys and list indices."""
    if isinstance(value, dict):
        for key, item in value.items():
            yield (*prefix, key)
            yield from _paths(item, (*prefix, key))
    elif isinstance(value, list):
        for index, item in enumerate(value):
            yield (*prefix, index)
            yield from _paths(item, (*prefix, index))


def _parent(document, path):
    for step in path[:-1]:
        document = document[step]
    return document


def _mutate(document: dict, rng: random.Random) -> tuple[dict, str]:
    """A copy of ``document`` with one random key mutated, and what was done."""
    mutated = copy.deepcopy(document)
    path = rng.choice(list(_paths(mutated)))
    parent, last = _parent(mutated, path), path[-1]
    operation = rng.choice([*NONSENSE, "delete", "unknown key", "scale up", "scale down", "flip sign"])
    where = ".".join(map(str, path))
    if operation == "delete":
        del parent[last]
    elif operation == "unknown key":
        if isinstance(parent, dict):
            parent["bogus_key_m"] = 1.0
        else:
            parent.append({"bogus_key_m": 1.0})
    elif operation in ("scale up", "scale down", "flip sign"):
        value = parent[last]
        if isinstance(value, (int, float)) and not isinstance(value, bool):
            parent[last] = {"scale up": value * 1000.0, "scale down": value / 1000.0, "flip sign": -value}[operation]
        else:
            parent[last] = NONSENSE["nested"]
    else:
        parent[last] = copy.deepcopy(NONSENSE[operation])
    return mutated, f"{where}: {operation}"


def _check_outcome(load, path: Path, keys: set[str] | None, what: str, failures: list[str]) -> None:
    """Load ``path``: success, or a ConfigError of one line naming the file and a key (one of ``keys`` on top)."""
    try:
        load(path)
    except ConfigError as error:
        message = str(error)
        match = re.fullmatch(rf"{re.escape(str(path))}: (\S[^\n]*?): expected [^\n]+, found [^\n]+", message)
        if match is None or len(message) > 600:
            failures.append(f"{what}: not a one-line message naming the file: {message!r}")
            return
        key = match.group(1)
        top = re.split(r"[.\[]", key, maxsplit=1)[0]
        if keys is not None and key != "<top level>" and top not in keys:
            failures.append(f"{what}: the message names no key of the file: {message!r}")
    except Exception as error:  # noqa: BLE001 - the point of the fuzz: nothing but ConfigError
        failures.append(f"{what}: {type(error).__name__}: {error}")


def _scenario_document(path: Path) -> dict:
    """A scenario with its ship path made absolute, so that the mutated copy can live anywhere."""
    document = yaml.safe_load(path.read_text())
    document["ship"] = str((path.parent / document["ship"]).resolve())
    return document


def _fuzz(load, documents: list[tuple[str, dict]], per_document: int, tmp_path: Path) -> list[str]:
    rng = random.Random(SEED)
    failures: list[str] = []
    for name, document in documents:
        for i in range(per_document):
            mutated, what = _mutate(document, rng)
            path = tmp_path / f"{Path(name).stem}_{i}.yaml"
            path.write_text(yaml.safe_dump(mutated))
            keys = set(map(str, document)) | set(map(str, mutated))
            _check_outcome(load, path, keys, f"{name} {what}", failures)
    return failures


def test_mutated_ship_files_load_or_give_one_line_errors(tmp_path):
    documents = [(path.name, yaml.safe_load(path.read_text())) for path in SHIPS]
    failures = _fuzz(load_ship, documents, MUTATIONS_PER_SHIP, tmp_path)
    assert not failures, "\n".join(failures)


def test_mutated_scenario_files_load_or_give_one_line_errors(tmp_path):
    documents = [(path.name, _scenario_document(path)) for path in SCENARIOS]
    failures = _fuzz(load_scenario, documents, MUTATIONS_PER_SCENARIO, tmp_path)
    assert not failures, "\n".join(failures)


@pytest.mark.parametrize("text, what", [
    ("", "an empty file"),
    ("- a\n- list\n", "a list, not a mapping"),
    ("name: [unclosed\n", "a YAML syntax error"),
    ("name: x\nlength: " + "9" * 5000 + "\n", "an integer too long for Python to read"),
    ("a: " + "[" * 600 + "]" * 600 + "\n", "nesting deeper than the parser's recursion"),
    ("principal_particulars: 12\n", "a number for a mapping"),
])
def test_malformed_text_gives_one_line_errors(tmp_path, text, what):
    path = tmp_path / "malformed.yaml"
    path.write_text(text)
    for load in (load_ship, load_scenario):
        failures: list[str] = []
        _check_outcome(load, path, None, what, failures)
        assert not failures, failures


def test_undecodable_bytes_give_one_line_error(tmp_path):
    path = tmp_path / "binary.yaml"
    path.write_bytes(b"name: \xff\xfe\x00garbage\n")
    with pytest.raises(ConfigError, match=r"binary\.yaml: <top level>: expected a text file"):
        load_ship(path)


def test_huge_integer_frequency_names_the_key_and_abbreviates_the_value(tmp_path):
    """The fuzz's one traceback (OverflowError converting 10**400 to float) is now a one-line ConfigError."""
    document = _scenario_document(CONFIG / "scenarios" / "default.yaml")
    document["sea"]["frequency_rad_s"] = 10**400
    path = tmp_path / "huge.yaml"
    path.write_text(yaml.safe_dump(document))
    with pytest.raises(ConfigError) as raised:
        load_scenario(path)
    message = str(raised.value)
    assert message.startswith(f"{path}: sea.frequency_rad_s: expected a finite number")
    assert "(an integer of 401 digits)" in message and len(message) < 300 and "\n" not in message
