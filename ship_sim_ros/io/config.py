"""Validated loading of YAML configuration: ships, scenarios, node parameters.

Every value is read through :class:`ConfigNode`, which checks its type and range and rejects unknown keys.
Every error is one line naming the file, the key, what was expected and what was found::

    config/ships/x.yaml: mass.displacement_t: expected a number > 0, found -5

Units are part of the key names (``_m``, ``_t``, ``_deg``, ``_s``, ``_mps``, ``_kn``), so a value given in
the wrong unit is an unknown key, reported with the keys that are accepted there.

:class:`ConfigError` is the only exception a malformed file gives: unreadable text, YAML syntax, integers
too long for Python or for a float (``10**400``), NaN and infinity, wrong types and out-of-range values.
What was found is shown abbreviated (a 400-digit integer as its first and last digits and its length), so
the message stays one line.
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from pathlib import Path
from typing import Any

import yaml

__all__ = ["ConfigError", "ConfigNode", "load_yaml", "package_config_dir", "resolve_config_path", "shown_value"]

_MISSING = object()


class ConfigError(ValueError):
    """A configuration error, with a one-line message naming file, key, expectation and finding."""

    def __init__(self, file: str | Path, key: str, expected: str, found: Any) -> None:
        self.file, self.key, self.expected, self.found = str(file), key, expected, found
        message = f"{file}: {key or '<top level>'}: expected {expected}, found {shown_value(found)}"
        super().__init__(message.replace("\r", "\\r").replace("\n", "\\n"))


SHOWN_CHARACTERS = 80
"""The longest text of a found value that an error message shows whole."""


def shown_value(found: Any) -> str:
    """``found`` as an error message shows it: ``<...>`` notes as they are, values by ``repr``, abbreviated.

    An integer of more than 20 digits shows its first and last digits and its length; any other text longer
    than :data:`SHOWN_CHARACTERS` its beginning and its length.
    """
    if isinstance(found, str) and found.startswith("<"):
        return found if len(found) <= 4 * SHOWN_CHARACTERS else f"{found[:4 * SHOWN_CHARACTERS]}...>"
    if isinstance(found, int) and not isinstance(found, bool) and found.bit_length() > 64:
        try:
            digits = str(found)
        except ValueError:  # more digits than Python converts to text (sys.get_int_max_str_digits)
            return f"<an integer of about {int(found.bit_length() * math.log10(2)) + 1} digits>"
        if len(digits.lstrip("-")) > 20:
            return f"{digits[:8]}...{digits[-4:]} (an integer of {len(digits.lstrip('-'))} digits)"
        return digits
    try:
        text = repr(found)
    except ValueError:  # a list holding an integer too long to convert
        return f"<a {type(found).__name__} too large to show>"
    if len(text) > SHOWN_CHARACTERS:
        return f"{text[:SHOWN_CHARACTERS - 20]}... ({len(text)} characters)"
    return text


def package_config_dir() -> Path:
    """The config/ folder: next to the package in a source tree, or share/ship_sim_ros/config when installed."""
    here = Path(__file__).resolve().parent.parent  # ship_sim_ros/
    source = here.parent / "config"
    if source.is_dir():
        return source
    try:
        from ament_index_python.packages import get_package_share_directory

        return Path(get_package_share_directory("ship_sim_ros")) / "config"
    except Exception:  # noqa: BLE001 - fall back to the interpreter prefix's share folder
        import sys

        return Path(sys.prefix) / "share" / "ship_sim_ros" / "config"


def resolve_config_path(value: str, relative_to: Path | None = None) -> Path:
    """A path as written in a config file: absolute, relative to the file that names it, or under config/."""
    path = Path(value).expanduser()
    if path.is_absolute():
        return path
    if relative_to is not None and (relative_to.parent / path).exists():
        return relative_to.parent / path
    if path.exists():
        return path
    installed = package_config_dir() / path
    # Not found anywhere: keep the path as written, so that the error names what the user typed.
    return installed if installed.exists() else path


def load_yaml(path: str | Path) -> ConfigNode:
    """Read a YAML mapping from ``path`` as a :class:`ConfigNode`."""
    path = Path(path)
    if not path.is_file():
        raise ConfigError(path, "", "an existing YAML file", "<no such file>")
    try:
        text = path.read_text()
    except UnicodeDecodeError as exc:
        raise ConfigError(path, "", "a text file (UTF-8)", f"<undecodable bytes at offset {exc.start}>") from None
    except OSError as exc:
        raise ConfigError(path, "", "a readable file", f"<{exc.strerror or exc}>") from None
    try:
        data = yaml.safe_load(text)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f"line {mark.line + 1}" if mark is not None else "the file"
        raise ConfigError(path, "", "valid YAML", f"<a syntax error at {where}>") from None
    except ValueError:  # PyYAML's int() of an integer longer than Python converts (4300 digits by default)
        raise ConfigError(path, "", "valid YAML", "<an integer too long to read>") from None
    except RecursionError:
        raise ConfigError(path, "", "valid YAML", "<nesting too deep to read>") from None
    if not isinstance(data, dict):
        raise ConfigError(path, "", "a mapping of keys to values", type(data).__name__)
    return ConfigNode(data, path)


class ConfigNode:
    """A validated view of one YAML mapping. Call :meth:`finish` once all keys are read."""

    def __init__(self, data: dict, file: str | Path, prefix: str = "") -> None:
        self.data = data
        self.file = Path(file)
        self.prefix = prefix
        self._read: set[str] = set()

    def _key(self, key: str) -> str:
        return f"{self.prefix}.{key}" if self.prefix else key

    def error(self, key: str, expected: str, found: Any) -> ConfigError:
        return ConfigError(self.file, self._key(key), expected, found)

    def has(self, key: str) -> bool:
        return key in self.data

    def check(self, valid: bool, key: str, expected: str, found: Any) -> None:
        """Raise the error of ``key`` unless ``valid``: a plausibility check across values."""
        if not valid:
            raise self.error(key, expected, found)

    def _get(self, key: str, default: Any) -> Any:
        self._read.add(key)
        if key in self.data and self.data[key] is not None:
            return self.data[key]
        if default is _MISSING:
            raise self.error(key, "a value (the key is required)", "<missing>")
        return default

    def number(self, key: str, default: Any = _MISSING, *, minimum: float | None = None,
               maximum: float | None = None, positive: bool = False, infinite: bool = False) -> float:
        """A number, as a float; ``infinite`` also accepts +inf (``.inf`` in YAML), never NaN.

        ``minimum``, ``maximum`` and ``positive`` bound it; an integer too large for a float is an error too.
        """
        value = self._get(key, default)
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise self.error(key, "a finite number", value)
        try:
            value = float(value)
        except OverflowError:  # an int beyond the float range (about 1.8e308)
            raise self.error(key, "a finite number (|x| < 1.8e308)", value) from None
        if not (math.isfinite(value) or (infinite and value == math.inf)):
            raise self.error(key, "a number or .inf" if infinite else "a finite number", value)
        if positive and not value > 0:
            raise self.error(key, "a number > 0", value)
        if minimum is not None and value < minimum:
            raise self.error(key, f"a number >= {minimum:g}", value)
        if maximum is not None and value > maximum:
            raise self.error(key, f"a number <= {maximum:g}", value)
        return value

    def integer(self, key: str, default: Any = _MISSING, *, minimum: int | None = None,
                maximum: int | None = None) -> int:
        value = self._get(key, default)
        if isinstance(value, bool) or not isinstance(value, int):
            raise self.error(key, "an integer", value)
        if minimum is not None and value < minimum:
            raise self.error(key, f"an integer >= {minimum}", value)
        if maximum is not None and value > maximum:
            raise self.error(key, f"an integer <= {maximum}", value)
        return value

    def string(self, key: str, default: Any = _MISSING, *, choices: Iterable[str] | None = None) -> str:
        value = self._get(key, default)
        if not isinstance(value, str):
            raise self.error(key, "a string", value)
        if choices is not None:
            choices = list(choices)
            if value not in choices:
                raise self.error(key, f"one of {', '.join(choices)}", value)
        return value

    def boolean(self, key: str, default: Any = _MISSING) -> bool:
        value = self._get(key, default)
        if not isinstance(value, bool):
            raise self.error(key, "true or false", value)
        return value

    def mapping(self, key: str, default: Any = _MISSING) -> ConfigNode:
        value = self._get(key, {} if default is not _MISSING else _MISSING)
        if not isinstance(value, dict):
            raise self.error(key, "a mapping", value)
        return ConfigNode(value, self.file, self._key(key))

    def sequence(self, key: str, default: Any = _MISSING) -> list:
        value = self._get(key, default)
        if not isinstance(value, list):
            raise self.error(key, "a list", value)
        return value

    def mappings(self, key: str) -> list[ConfigNode]:
        """A list of mappings (e.g. appendages), each as a node; empty when the key is absent."""
        items = self.sequence(key, [])
        nodes = []
        for i, item in enumerate(items):
            if not isinstance(item, dict):
                raise ConfigError(self.file, f"{self._key(key)}[{i}]", "a mapping", item)
            nodes.append(ConfigNode(item, self.file, f"{self._key(key)}[{i}]"))
        return nodes

    def exactly_one(self, *keys: str) -> str:
        """The one key of ``keys`` that is present (e.g. a speed given as a Froude number or in m/s)."""
        present = [k for k in keys if k in self.data]
        if len(present) != 1:
            raise ConfigError(self.file, self.prefix or "<top level>", f"exactly one of {', '.join(keys)}",
                              f"<{', '.join(present) or 'none of them'}>")
        return present[0]

    def finish(self) -> None:
        """Reject keys that were never read: typos and values in the wrong unit."""
        unknown = [k for k in self.data if k not in self._read]
        if unknown:
            accepted = sorted(self._read) or ["no keys"]
            raise self.error(str(unknown[0]), f"a known key (one of {', '.join(accepted)})", "<unknown key>")
