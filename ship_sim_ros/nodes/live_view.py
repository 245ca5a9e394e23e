"""The simulator's live view: the hull and the wave surface as visualization_msgs/Marker topics, in sim time.

:class:`LiveView` is created by the simulator node and called once per published state; every ``1/visual_rate_hz``
of sim time (0 = off) it publishes, when someone subscribes:

- ``visual/hull`` (visualization_msgs/Marker, TRIANGLE_LIST, frame ``body_frame_id``, frame-locked): the closed
  hull mesh the Froude-Krylov forces integrate over (:meth:`Ship.body_mesh`), so /tf (odom→base_link) moves it;
- ``visual/waves`` (visualization_msgs/Marker, TRIANGLE_LIST, frame ``world_frame_id``): the incident wave
  elevation ζ(x, y, t) (:meth:`WaveField.elevation`) on a square of side ``visual_wave_size_m`` (0 = 2 L) around
  G, ``visual_wave_resolution`` points a side, coloured by elevation (deep blue troughs, pale crests). The grid is
  snapped to its own spacing, so it does not swim with the ship.

Both are stamped with the state's sim time. The rate counts in sim time: a reset (time going back) publishes at
once. Nothing is built when nobody subscribes.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from ..recording.visuals import HULL_COLOR, WATERLINE_COLOR
from .node_support import Param

__all__ = ["LIVE_VIEW_PARAMETERS", "HULL_TOPIC", "WAVES_TOPIC", "LiveView", "elevation_colors", "wave_grid"]

HULL_TOPIC = "visual/hull"
WAVES_TOPIC = "visual/waves"
MAX_RESOLUTION = 200

LIVE_VIEW_PARAMETERS: tuple[Param, ...] = (
    Param("visual_rate_hz", "float", 2.0, "live view: hull and wave markers per second of sim time; 0 = off",
          minimum=0.0, maximum=1000.0),
    Param("visual_wave_size_m", "float", 0.0, "live view: side of the wave square around G; 0 = 2 ship lengths [m]",
          minimum=0.0, maximum=100000.0),
    Param("visual_wave_resolution", "int", 40, "live view: wave grid points along a side", minimum=2,
          maximum=MAX_RESOLUTION),
)


def wave_grid(centre_x: float, centre_y: float, size: float, resolution: int) -> tuple[np.ndarray, np.ndarray]:
    """x and y (``resolution`` × ``resolution``) of a square grid of side ``size`` around the centre, snapped to
    multiples of its spacing (a grid that follows the ship by whole cells)."""
    spacing = size / (resolution - 1)
    x0 = round(centre_x / spacing) * spacing - 0.5 * size
    y0 = round(centre_y / spacing) * spacing - 0.5 * size
    offsets = np.arange(resolution) * spacing
    return np.meshgrid(x0 + offsets, y0 + offsets, indexing="ij")


def grid_triangles(resolution: int) -> np.ndarray:
    """Vertex indices (flattened, row-major ``i * resolution + j``) of two counter-clockwise triangles per cell,
    seen from above (normals up), as one flat array of 6 (resolution − 1)² indices."""
    i, j = np.meshgrid(np.arange(resolution - 1), np.arange(resolution - 1), indexing="ij")
    a = (i * resolution + j).ravel()
    b, c, d = a + resolution, a + resolution + 1, a + 1
    return np.stack([a, b, c, a, c, d], axis=1).ravel()


def elevation_colors(zeta: np.ndarray, scale: float) -> np.ndarray:
    """RGBA (N, 4) for elevations: troughs (−scale) deep blue, crests (+scale) pale blue-white, alpha 0.85."""
    s = np.clip(0.5 + 0.5 * np.asarray(zeta, float) / max(scale, 1e-9), 0.0, 1.0)[..., None]
    trough, crest = np.array([0.02, 0.16, 0.42]), np.array([0.78, 0.90, 1.0])
    rgb = trough + s * (crest - trough)
    return np.concatenate([rgb, np.full(rgb.shape[:-1] + (1,), 0.85)], axis=-1)


class LiveView:
    """Publishes the hull and wave markers of a simulator node (see the module docstring)."""

    def __init__(self, node: Any, values: dict[str, Any], run: Any) -> None:
        self.rate = float(values["visual_rate_hz"])
        self.period = 1.0 / self.rate if self.rate > 0.0 else math.inf
        self.last_index: int | None = None
        self.last_time = -math.inf
        self.published = 0
        if self.rate <= 0.0:
            return
        from geometry_msgs.msg import Point
        from rclpy.qos import QoSProfile, ReliabilityPolicy
        from std_msgs.msg import ColorRGBA

        try:
            from visualization_msgs.msg import Marker
        except ImportError:
            node.get_logger().warning("visualization_msgs is not installed (pip install ros-visualization-msgs): "
                                      "no live view markers")
            self.rate, self.period = 0.0, math.inf
            return

        self.run = run
        ship = run.scenario.ship
        self.size = float(values["visual_wave_size_m"]) or 2.0 * float(ship.length)
        self.resolution = int(values["visual_wave_resolution"])
        qos = QoSProfile(depth=10, reliability=ReliabilityPolicy.RELIABLE)
        self.pub_hull = node.create_publisher(Marker, HULL_TOPIC, qos)
        self.pub_waves = node.create_publisher(Marker, WAVES_TOPIC, qos)

        mesh = ship.body_mesh()
        hull = Marker(ns="hull_mesh", id=0, type=Marker.TRIANGLE_LIST, action=Marker.ADD, frame_locked=True)
        hull.header.frame_id = values["body_frame_id"]
        hull.pose.orientation.w = 1.0
        hull.scale.x = hull.scale.y = hull.scale.z = 1.0
        hull.color = ColorRGBA(r=HULL_COLOR[0], g=HULL_COLOR[1], b=HULL_COLOR[2], a=HULL_COLOR[3])
        hull.points = [Point(x=float(x), y=float(y), z=float(z)) for x, y, z in mesh.vertices[mesh.triangles.ravel()]]
        self.hull = hull
        from rclpy.serialization import serialize_message

        # Serialized once; each publication only writes its stamp (CDR: 4-byte encapsulation, int32 sec, uint32
        # nanosec, little endian) and sends the bytes.
        self.hull_cdr = bytearray(serialize_message(hull))
        if self.hull_cdr[:2] != b"\x00\x01":
            raise RuntimeError("visual/hull: expected little-endian CDR from rclpy")

        waves = Marker(ns="waves", id=0, type=Marker.TRIANGLE_LIST, action=Marker.ADD)
        waves.header.frame_id = values["world_frame_id"]
        waves.pose.orientation.w = 1.0
        waves.scale.x = waves.scale.y = waves.scale.z = 1.0
        waves.color = ColorRGBA(r=WATERLINE_COLOR[0], g=WATERLINE_COLOR[1], b=WATERLINE_COLOR[2], a=0.85)
        self.triangles = grid_triangles(self.resolution)
        # Serialized once with marker values in the vertices; each publication writes its stamp, the vertices
        # (float64 x, y, z) and their colours (float32 r, g, b, a) into the bytes where those values lie. rclpy's
        # conversion of 6 (n - 1)² Point and ColorRGBA objects took 23 ms a marker at n = 40.
        count = self.triangles.size
        marked_points = np.arange(3 * count, dtype=np.float64).reshape(count, 3) + 0.5
        marked_colors = (np.arange(4 * count, dtype=np.float32).reshape(count, 4) + 0.25) / np.float32(4 * count)
        waves.points = [Point(x=float(x), y=float(y), z=float(z)) for x, y, z in marked_points]
        waves.colors = [ColorRGBA(r=float(r), g=float(g), b=float(b_), a=float(a_)) for r, g, b_, a_ in marked_colors]
        self.waves_cdr = bytearray(serialize_message(waves))
        self.points_at = _unique_offset(self.waves_cdr, marked_points.tobytes(), "visual/waves points")
        self.colors_at = _unique_offset(self.waves_cdr, marked_colors.tobytes(), "visual/waves colors")
        self.waves_points = np.frombuffer(self.waves_cdr, np.float64, 3 * count, self.points_at).reshape(count, 3)
        self.waves_colors = np.frombuffer(self.waves_cdr, np.float32, 4 * count, self.colors_at).reshape(count, 4)
        self.color_scale = 0.1  # [m], grows with the largest |ζ| seen, so that the colours do not flicker

    def due(self, t: float) -> bool:
        """Whether the state at sim time ``t`` starts a new visual period (or time went back: a reset)."""
        if self.rate <= 0.0:
            return False
        index = math.floor(t / self.period + 1e-9)
        return index != self.last_index or t < self.last_time

    def publish(self, sim: Any) -> None:
        """Called once per published state: the markers, when a visual period starts and someone listens."""
        t = float(sim.t)
        if not self.due(t):
            return
        self.last_index, self.last_time = math.floor(t / self.period + 1e-9), t
        hull_wanted = self.pub_hull.get_subscription_count() > 0
        waves_wanted = self.pub_waves.get_subscription_count() > 0
        if not (hull_wanted or waves_wanted):
            return
        sec, nanosec = divmod(int(round(t * 1e9)), 1_000_000_000)
        if hull_wanted:
            self.hull_cdr[4:12] = sec.to_bytes(4, "little", signed=True) + nanosec.to_bytes(4, "little")
            self.pub_hull.publish(bytes(self.hull_cdr))
        if waves_wanted:
            self._fill_waves(float(sim.state[0]), float(sim.state[1]), t)
            self.waves_cdr[4:12] = sec.to_bytes(4, "little", signed=True) + nanosec.to_bytes(4, "little")
            self.pub_waves.publish(bytes(self.waves_cdr))
        self.published += 1

    def _fill_waves(self, x: float, y: float, t: float) -> None:
        gx, gy = wave_grid(x, y, self.size, self.resolution)
        zeta = np.asarray(self.run.waves.elevation(gx, gy, t), dtype=float)
        zeta = np.where(np.isfinite(zeta), zeta, 0.0)
        self.color_scale = max(self.color_scale, float(np.abs(zeta).max(initial=0.0)))
        vertices = np.stack([gx.ravel(), gy.ravel(), zeta.ravel()], axis=1)
        self.waves_points[:] = vertices[self.triangles]
        self.waves_colors[:] = elevation_colors(zeta, self.color_scale).reshape(-1, 4)[self.triangles]

    def waves_message(self) -> Any:
        """The last wave marker published, as a visualization_msgs/Marker (for tests and tools)."""
        from rclpy.serialization import deserialize_message
        from visualization_msgs.msg import Marker

        return deserialize_message(bytes(self.waves_cdr), Marker)


def _unique_offset(data: bytes | bytearray, block: bytes, what: str) -> int:
    """Where ``block`` lies in ``data``: it must occur exactly once (the serialized layout is then known)."""
    at = data.find(block)
    if at < 0 or data.find(block, at + 1) >= 0:
        raise RuntimeError(f"{what}: not found once in the serialized marker")
    return at
