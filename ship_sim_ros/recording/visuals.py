"""The /tf and hull-marker messages the recorder adds to a log so that Foxglove's 3D panel shows the ship.

- :func:`tf_message` serializes a tf2_msgs/msg/TFMessage holding one geometry_msgs/TransformStamped
  (odom→base_link by default), the frame tree Foxglove and RViz follow (REP 105).
- :func:`hull_marker` serializes a visualization_msgs/msg/Marker of type LINE_LIST: the hull's outline in
  base_link (deck edge, keel, stations joining them, and the waterline in another colour). Frames are those of
  docs/conventions.md: base_link at G, x forward, y to port, z up. The Marker is the installed
  visualization_msgs package's (the ros-visualization-msgs wheel), serialized by rclpy.
- :func:`pose_from_odometry` and :func:`pose_from_pose_stamped` read the pose out of the serialized
  nav_msgs/msg/Odometry and geometry_msgs/msg/PoseStamped messages the simulator publishes.

tf2_msgs has no wheel, so the TFMessage is encoded by hand, in the field order of its definition
(:data:`ship_sim_ros.recording.schemas.BUILTIN_DEFINITIONS`), with the CDR of :mod:`ship_sim_ros.recording.cdr`;
the pose readers use that CDR reader too, to avoid deserializing whole messages.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

from .cdr import CdrReader, CdrWriter

__all__ = [
    "MARKER_TYPE",
    "TF_TYPE",
    "HullOutline",
    "StampedPose",
    "hull_marker",
    "pose_from_odometry",
    "pose_from_pose_stamped",
    "tf_message",
]

TF_TYPE = "tf2_msgs/msg/TFMessage"
MARKER_TYPE = "visualization_msgs/msg/Marker"

Color = tuple[float, float, float, float]
HULL_COLOR: Color = (0.85, 0.85, 0.80, 1.0)
WATERLINE_COLOR: Color = (0.10, 0.55, 0.95, 1.0)


@dataclass(frozen=True)
class StampedPose:
    """A pose read from a message: header stamp [ns], frames, position [m] and orientation (x, y, z, w)."""

    stamp_ns: int
    frame_id: str
    child_frame_id: str
    position: tuple[float, float, float]
    orientation: tuple[float, float, float, float]


def _read_pose(reader: CdrReader) -> tuple[tuple[float, float, float], tuple[float, float, float, float]]:
    x, y, z = reader.float64(3)
    qx, qy, qz, qw = reader.float64(4)
    return (x, y, z), (qx, qy, qz, qw)


def pose_from_odometry(data: bytes) -> StampedPose:
    """The pose of a serialized nav_msgs/msg/Odometry (header, child_frame_id, pose.pose)."""
    reader = CdrReader(data)
    stamp, frame_id = reader.header()
    child = reader.string()
    position, orientation = _read_pose(reader)
    return StampedPose(stamp, frame_id, child, position, orientation)


def pose_from_pose_stamped(data: bytes) -> StampedPose:
    """The pose of a serialized geometry_msgs/msg/PoseStamped (no child frame: '')."""
    reader = CdrReader(data)
    stamp, frame_id = reader.header()
    position, orientation = _read_pose(reader)
    return StampedPose(stamp, frame_id, "", position, orientation)


def tf_message(stamp_ns: int, parent_frame: str, child_frame: str, translation: Sequence[float],
               rotation: Sequence[float]) -> bytes:
    """A serialized tf2_msgs/msg/TFMessage with the one transform parent→child (rotation as x, y, z, w)."""
    writer = CdrWriter().sequence_length(1)
    writer.header(stamp_ns, parent_frame).string(child_frame)
    writer.vector3(translation).quaternion(rotation)
    return writer.to_bytes()


@dataclass(frozen=True)
class HullOutline:
    """Hull extents in base_link [m]: x of the stern and stem, half breadth, z of keel, waterline and deck."""

    x_aft: float
    x_fwd: float
    half_breadth: float
    z_keel: float
    z_waterline: float
    z_deck: float
    bow_fraction: float = 0.2

    @classmethod
    def from_particulars(cls, length_m: float, breadth_m: float, depth_m: float, draught_m: float,
                         kg_m: float, lcg_m: float) -> HullOutline:
        """From the principal particulars and G (LCG from the aft perpendicular, KG above the keel)."""
        return cls(x_aft=-lcg_m, x_fwd=length_m - lcg_m, half_breadth=breadth_m / 2, z_keel=-kg_m,
                   z_waterline=draught_m - kg_m, z_deck=depth_m - kg_m)

    @classmethod
    def from_ship_file(cls, path: str | Path) -> HullOutline:
        """From a ship file (config/ships/*.yaml), read and validated by :func:`ship_sim_ros.io.ship_file.load_ship`.

        A missing or invalid file raises its one-line :class:`ship_sim_ros.io.config.ConfigError` (a ValueError).
        """
        from ..io.ship_file import load_ship  # the physics behind it only when a ship file is named

        ship = load_ship(path)
        return cls.from_particulars(ship.length, ship.breadth, ship.depth, ship.draught, ship.mass.kg, ship.mass.lcg)

    def _plan(self, z: float, breadth_scale: float) -> list[tuple[float, float, float]]:
        shoulder = self.x_fwd - self.bow_fraction * (self.x_fwd - self.x_aft)
        b = self.half_breadth * breadth_scale
        return [(self.x_aft, -b, z), (shoulder, -b, z), (self.x_fwd, 0.0, z), (shoulder, b, z), (self.x_aft, b, z)]

    def line_list(self) -> tuple[list[tuple[float, float, float]], list[Color]]:
        """Pairs of points (LINE_LIST) and one colour per point: deck, keel, stations, waterline."""
        points: list[tuple[float, float, float]] = []
        colors: list[Color] = []

        def ring(plan: list[tuple[float, float, float]], color: Color) -> None:
            for a, b in zip(plan, plan[1:] + plan[:1]):
                points.extend((a, b))
                colors.extend((color, color))

        deck = self._plan(self.z_deck, 1.0)
        keel = self._plan(self.z_keel, 0.7)
        ring(deck, HULL_COLOR)
        ring(keel, HULL_COLOR)
        for top, bottom in zip(deck, keel):
            points.extend((top, bottom))
            colors.extend((HULL_COLOR, HULL_COLOR))
        ring(self._plan(self.z_waterline, 1.0), WATERLINE_COLOR)
        return points, colors


def hull_marker(stamp_ns: int, frame_id: str, outline: HullOutline, line_width_m: float = 0.3,
                namespace: str = "hull", marker_id: int = 0) -> bytes:
    """A serialized visualization_msgs/msg/Marker (LINE_LIST, frame-locked, no lifetime) of the hull.

    The message is the installed visualization_msgs package's, serialized by rclpy (ImportError if the package
    is not installed).
    """
    from builtin_interfaces.msg import Time
    from geometry_msgs.msg import Point
    from rclpy.serialization import serialize_message
    from std_msgs.msg import ColorRGBA
    from visualization_msgs.msg import Marker

    points, colors = outline.line_list()
    seconds, nanoseconds = divmod(int(stamp_ns), 1_000_000_000)
    marker = Marker(ns=namespace, id=marker_id, type=Marker.LINE_LIST, action=Marker.ADD, frame_locked=True)
    marker.header.stamp, marker.header.frame_id = Time(sec=seconds, nanosec=nanoseconds), frame_id
    marker.pose.orientation.w = 1.0
    marker.scale.x = float(line_width_m)  # LINE_LIST: x is the line width
    marker.color = ColorRGBA(r=HULL_COLOR[0], g=HULL_COLOR[1], b=HULL_COLOR[2], a=HULL_COLOR[3])
    marker.points = [Point(x=float(x), y=float(y), z=float(z)) for x, y, z in points]
    marker.colors = [ColorRGBA(r=r, g=g, b=b, a=a) for r, g, b, a in colors]
    return serialize_message(marker)
