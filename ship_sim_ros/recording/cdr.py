"""A small little-endian CDR encoder and decoder, enough for the messages the recorder composes itself.

ROS 2 serializes messages as XCDR version 1 ("plain CDR", OMG DDS-XTypes 1.3 §7.4.3.5), little endian: a
4-byte encapsulation header ``00 01 00 00`` (CDR_LE, options 0), then the fields in declaration order. Every
primitive is aligned to its own size (8 for float64/int64) counted from the end of the encapsulation header;
a string is a uint32 length that counts the terminating NUL, its bytes, then the NUL; a sequence is a uint32
element count followed by the elements. No padding is added after the last field.

The recorder uses this to write tf2_msgs/msg/TFMessage, whose package has no Python wheel (every other message it
composes is serialized by rclpy), and to read the header stamps, the clock and the pose out of the messages it
records, without deserializing them through rclpy.
"""

from __future__ import annotations

import struct
from collections.abc import Sequence

__all__ = ["CDR_LE_HEADER", "CdrReader", "CdrWriter"]

CDR_LE_HEADER = b"\x00\x01\x00\x00"

_FORMATS = {
    "bool": ("<?", 1),
    "int8": ("<b", 1),
    "uint8": ("<B", 1),
    "int16": ("<h", 2),
    "uint16": ("<H", 2),
    "int32": ("<i", 4),
    "uint32": ("<I", 4),
    "int64": ("<q", 8),
    "uint64": ("<Q", 8),
    "float32": ("<f", 4),
    "float64": ("<d", 8),
}


class CdrWriter:
    """Builds one CDR_LE serialized message field by field (see the module docstring for the rules)."""

    def __init__(self) -> None:
        self._buffer = bytearray(CDR_LE_HEADER)

    def _align(self, size: int) -> None:
        offset = len(self._buffer) - len(CDR_LE_HEADER)
        self._buffer.extend(b"\x00" * (-offset % size))

    def primitive(self, type_name: str, value: float | int | bool) -> CdrWriter:
        """Append one primitive (``float64``, ``int32``, ``bool``, ...), aligned to its size."""
        fmt, size = _FORMATS[type_name]
        self._align(size)
        self._buffer.extend(struct.pack(fmt, value))
        return self

    def float64(self, *values: float) -> CdrWriter:
        """Append float64 values."""
        for value in values:
            self.primitive("float64", float(value))
        return self

    def float32(self, *values: float) -> CdrWriter:
        """Append float32 values."""
        for value in values:
            self.primitive("float32", float(value))
        return self

    def int32(self, value: int) -> CdrWriter:
        """Append an int32."""
        return self.primitive("int32", int(value))

    def uint32(self, value: int) -> CdrWriter:
        """Append a uint32."""
        return self.primitive("uint32", int(value))

    def boolean(self, value: bool) -> CdrWriter:
        """Append a bool (one byte)."""
        return self.primitive("bool", bool(value))

    def string(self, text: str) -> CdrWriter:
        """Append a string: uint32 length including the NUL, the UTF-8 bytes, the NUL."""
        encoded = text.encode("utf-8")
        self.uint32(len(encoded) + 1)
        self._buffer.extend(encoded)
        self._buffer.append(0)
        return self

    def sequence_length(self, count: int) -> CdrWriter:
        """Append the uint32 element count that starts a sequence; the caller appends the elements."""
        return self.uint32(count)

    def byte_sequence(self, data: bytes) -> CdrWriter:
        """Append a ``uint8[]``: its count, then the raw bytes."""
        self.uint32(len(data))
        self._buffer.extend(data)
        return self

    def time(self, stamp_ns: int) -> CdrWriter:
        """Append a builtin_interfaces/msg/Time (int32 sec, uint32 nanosec) from nanoseconds."""
        seconds, nanoseconds = divmod(int(stamp_ns), 1_000_000_000)
        return self.int32(seconds).uint32(nanoseconds)

    def header(self, stamp_ns: int, frame_id: str) -> CdrWriter:
        """Append a std_msgs/msg/Header (stamp, frame_id)."""
        return self.time(stamp_ns).string(frame_id)

    def vector3(self, xyz: Sequence[float]) -> CdrWriter:
        """Append a geometry_msgs Vector3 or Point (three float64)."""
        return self.float64(*xyz[:3])

    def quaternion(self, xyzw: Sequence[float]) -> CdrWriter:
        """Append a geometry_msgs/msg/Quaternion (x, y, z, w as float64)."""
        return self.float64(*xyzw[:4])

    def to_bytes(self) -> bytes:
        """The serialized message, encapsulation header included."""
        return bytes(self._buffer)


class CdrReader:
    """Reads a CDR_LE serialized message field by field, in declaration order."""

    def __init__(self, data: bytes | memoryview) -> None:
        if bytes(data[:2]) not in (b"\x00\x01", b"\x00\x03"):  # CDR_LE or PL_CDR_LE
            raise ValueError(f"not little-endian CDR: encapsulation {bytes(data[:4]).hex()}")
        self._data = memoryview(data)
        self._offset = len(CDR_LE_HEADER)

    def _align(self, size: int) -> None:
        self._offset += -(self._offset - len(CDR_LE_HEADER)) % size

    def primitive(self, type_name: str) -> float | int | bool:
        """Read one primitive of the named type."""
        fmt, size = _FORMATS[type_name]
        self._align(size)
        (value,) = struct.unpack_from(fmt, self._data, self._offset)
        self._offset += size
        return value

    def float64(self, count: int = 1) -> list[float]:
        """Read ``count`` float64 values."""
        return [float(self.primitive("float64")) for _ in range(count)]

    def uint32(self) -> int:
        """Read a uint32."""
        return int(self.primitive("uint32"))

    def string(self) -> str:
        """Read a string (uint32 length with NUL, bytes, NUL)."""
        length = self.uint32()
        raw = bytes(self._data[self._offset : self._offset + length])
        if len(raw) != length:
            raise ValueError("CDR string runs past the end of the message")
        self._offset += length
        return raw[:-1].decode("utf-8") if length else ""

    def time_ns(self) -> int:
        """Read a builtin_interfaces/msg/Time as nanoseconds."""
        seconds = int(self.primitive("int32"))
        nanoseconds = int(self.primitive("uint32"))
        return seconds * 1_000_000_000 + nanoseconds

    def header(self) -> tuple[int, str]:
        """Read a std_msgs/msg/Header: (stamp in ns, frame_id)."""
        stamp = self.time_ns()
        return stamp, self.string()
