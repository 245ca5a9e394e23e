"""ROS 2 message definitions as MCAP ``ros2msg`` schemas, composed the way rosbag2 composes them.

rosbag2_storage_mcap (``message_definition_cache.cpp``) stores, for a type ``pkg/msg/Type``, the text of
``share/pkg/msg/Type.msg`` followed, for each dependency not yet written (depth first, each message's
dependencies in sorted order), by a newline, a line of 80 ``=``, a line ``MSG: dep_pkg/DepType`` and that
dependency's own text. A dependency is the first word of a line that is not a primitive type, with its
array suffix removed, and prefixed by the package of the message that names it when it has no package. The
MCAP ROS 2 profile (mcap.dev/spec/registry, "ros2msg") and Foxglove read exactly this text.

Definitions are the installed packages' .msg files, found through the ament index (``AMENT_PREFIX_PATH``) or in
the share folders of ``AMENT_PREFIX_PATH`` and ``sys.prefix``, where the ROS Python wheels install theirs
(visualization_msgs/msg/Marker comes from the ros-visualization-msgs wheel, for instance). Only tf2_msgs has no
wheel: the official text of tf2_msgs/msg/TFMessage is kept in :data:`BUILTIN_DEFINITIONS`, used when no
TFMessage.msg is installed.

:func:`has_header` tells whether a type starts with a ``std_msgs/Header`` (the recorder's ``log_time: header``).
"""

from __future__ import annotations

import os
import re
import sys
from functools import cache
from pathlib import Path

__all__ = [
    "BUILTIN_DEFINITIONS",
    "MessageDefinitionNotFound",
    "find_definition_text",
    "has_header",
    "message_definition",
    "msg_dependencies",
    "normalize_type_name",
]

DELIMITER = "=" * 80 + "\n"

PRIMITIVE_TYPES = frozenset(
    "bool byte char float32 float64 int8 uint8 int16 uint16 int32 uint32 int64 uint64 string wstring".split()
)

# Field types as rosbag2 finds them: the first word of a line, with an optional array suffix, then blanks.
_FIELD_TYPE = re.compile(r"(?:^|\n)\s*([a-zA-Z0-9_/]+)(?:\[[^\]]*\])?\s+")
_TYPE_NAME = re.compile(r"^([a-zA-Z][a-zA-Z0-9_]*)/(?:(msg|srv)/)?([a-zA-Z][a-zA-Z0-9_]*)$")

# The one type the recorder writes whose package has no Python wheel: tf2_msgs (ros2/geometry2), with the text of
# tf2_msgs/msg/TFMessage.msg. Its dependencies (geometry_msgs, std_msgs, builtin_interfaces) come from the
# installed packages like every other type's.
BUILTIN_DEFINITIONS: dict[str, str] = {
    "tf2_msgs/TFMessage": "geometry_msgs/TransformStamped[] transforms\n",
}


class MessageDefinitionNotFound(LookupError):
    """No .msg file for a type in any share folder, and no built-in text."""


def normalize_type_name(type_name: str) -> tuple[str, str]:
    """``pkg/msg/Type`` or ``pkg/Type`` -> ``("pkg", "Type")``; ValueError for anything else."""
    match = _TYPE_NAME.match(type_name)
    if not match or (match.group(2) not in (None, "msg")):
        raise ValueError(f"not a ROS 2 message type name: {type_name!r} (expected pkg/msg/Type)")
    return match.group(1), match.group(3)


def _share_prefixes() -> list[Path]:
    prefixes = [Path(p) for p in os.environ.get("AMENT_PREFIX_PATH", "").split(os.pathsep) if p]
    prefixes.append(Path(sys.prefix))
    return prefixes


@cache
def find_definition_text(package: str, name: str) -> str:
    """The text of ``package/msg/name.msg``: from the ament index, the share folders, or the built-ins."""
    candidates: list[Path] = []
    if os.environ.get("AMENT_PREFIX_PATH"):
        try:
            from ament_index_python.packages import get_package_share_directory

            candidates.append(Path(get_package_share_directory(package)) / "msg" / f"{name}.msg")
        except (ImportError, LookupError, ValueError, OSError):
            pass
    candidates += [prefix / "share" / package / "msg" / f"{name}.msg" for prefix in _share_prefixes()]
    for path in candidates:
        if path.is_file():
            return path.read_text(encoding="utf-8")
    builtin = BUILTIN_DEFINITIONS.get(f"{package}/{name}")
    if builtin is not None:
        return builtin
    raise MessageDefinitionNotFound(f"no definition of {package}/msg/{name}: no {name}.msg in any share folder")


def msg_dependencies(text: str, package: str) -> list[str]:
    """The non-primitive field types that a .msg text names, as sorted ``pkg/Type`` names (rosbag2's rule)."""
    dependencies = set()
    for match in _FIELD_TYPE.finditer(text):
        field_type = match.group(1)
        if field_type in PRIMITIVE_TYPES:
            continue
        if "/" not in field_type:
            field_type = f"{package}/{field_type}"
        dependencies.add(field_type)
    return sorted(dependencies)


@cache
def message_definition(type_name: str) -> str:
    """The full ``ros2msg`` schema text of ``pkg/msg/Type``, with every dependency, as rosbag2 writes it."""
    package, name = normalize_type_name(type_name)
    seen: set[str] = set()

    def append(package: str, name: str, depth: int) -> str:
        if depth <= 0:
            raise MessageDefinitionNotFound(f"dependency chain of {type_name} is too deep")
        text = find_definition_text(package, name)
        parts = [text]
        for dependency in msg_dependencies(text, package):
            if dependency in seen:
                continue
            seen.add(dependency)
            dep_package, dep_name = normalize_type_name(dependency)
            parts.append("\n" + DELIMITER + f"MSG: {dependency}\n" + append(dep_package, dep_name, depth - 1))
        return "".join(parts)

    return append(package, name, 50)


def _first_field(text: str) -> tuple[str, str] | None:
    """(type, name) of the first field of a .msg text, skipping comments, blank lines and constants."""
    for line in text.splitlines():
        words = line.split("#", 1)[0].split()
        if len(words) < 2:
            continue
        if "=" in "".join(words[1:]):  # a constant: TYPE NAME=VALUE
            continue
        return words[0], words[1]
    return None


@cache
def has_header(type_name: str) -> bool:
    """Whether the first field of ``pkg/msg/Type`` is a std_msgs/Header, so its CDR starts with the header stamp.

    MessageDefinitionNotFound if the type's definition cannot be found.
    """
    package, name = normalize_type_name(type_name)
    first = _first_field(find_definition_text(package, name))
    if first is None:
        return False
    field_type = first[0]
    if package == "std_msgs" and field_type == "Header":
        return True
    return field_type in ("std_msgs/Header", "std_msgs/msg/Header")
