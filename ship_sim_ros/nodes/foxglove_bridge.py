"""``foxglove_bridge``: the simulator's topics, live, on the Foxglove WebSocket protocol (foxglove-sdk).

Usage::

    python -m ship_sim_ros.nodes.foxglove_bridge --ros-args -r __ns:=/ship1 -p port:=8765

then open the Foxglove app, "Open connection", ``ws://localhost:8765``, and the layout
config/foxglove/ship_sim_layout.json.

An rclpy node subscribes (best effort: it never holds a reliable publisher back, so a lockstep run is the same with
or without it) to the simulator's topics in its namespace, and forwards each message as received, CDR bytes,
on a foxglove-sdk raw channel with message encoding ``cdr`` and a ``ros2msg`` schema (the installed .msg text
with its dependencies, :func:`ship_sim_ros.recording.schemas.message_definition`), which Foxglove decodes as it
decodes a ROS 2 bag. Channels are named without the namespace (``/odom``, ``/visual/hull``, ...), so the one layout
serves any namespace. From each ``odom`` it also composes ``/tf`` (tf2_msgs/msg/TFMessage odom→base_link,
:func:`ship_sim_ros.recording.visuals.tf_message`), which moves the hull marker in the 3D panel.

Timestamps are sim time, as in the demo's MCAP: a message with a header is logged at its stamp, the others (the
std_msgs/Float64 topics) at the latest stamp received (the state they were published with).

Parameters: ``port`` (8765; 0 = any free port, printed), ``host`` (127.0.0.1), ``topics`` (default
:data:`DEFAULT_TOPICS`, relative names; each is forwarded once it has a publisher of a known type).
"""

from __future__ import annotations

import sys
import time
from typing import Any

from .node_support import NodeRun, Param, declare_parameters, run_node, warn_unknown_parameters

__all__ = ["DEFAULT_TOPICS", "PARAMETERS", "TOPIC_TYPES", "Bridge", "main"]

PROGRAM = "foxglove_bridge"
TF_TOPIC = "/tf"
FORCE_MODELS = ("froude_krylov", "gravity", "memory", "diffraction", "roll_damping", "hull", "rudder", "propeller")
TOPIC_TYPES: dict[str, str] = {
    "pose": "geometry_msgs/msg/PoseStamped",
    "twist": "geometry_msgs/msg/TwistStamped",
    "odom": "nav_msgs/msg/Odometry",
    "heading": "std_msgs/msg/Float64",
    "heading/setpoint": "std_msgs/msg/Float64",
    "rudder/angle": "std_msgs/msg/Float64",
    "rudder/command": "std_msgs/msg/Float64",
    "wave/elevation": "std_msgs/msg/Float64",
    "wave/relative_direction": "std_msgs/msg/Float64",
    "wave/encounter_period": "std_msgs/msg/Float64",
    "sim/real_time_factor": "std_msgs/msg/Float64",
    "visual/hull": "visualization_msgs/msg/Marker",
    "visual/waves": "visualization_msgs/msg/Marker",
    **{f"wrench/{name}": "geometry_msgs/msg/WrenchStamped" for name in FORCE_MODELS},
}
"""The simulator's (and its controller's) topics the bridge knows, by relative name, with their types."""
DEFAULT_TOPICS = list(TOPIC_TYPES)

PARAMETERS: tuple[Param, ...] = (
    Param("port", "int", 8765, "WebSocket port; 0 = any free port", minimum=0, maximum=65535),
    Param("host", "str", "127.0.0.1", "address to listen on"),
    Param("topics", "str_list", DEFAULT_TOPICS, "relative names of the topics to forward (of "
          + ", ".join(TOPIC_TYPES) + ")"),
)


def _message_class(type_name: str) -> Any:
    import importlib

    package, kind, name = type_name.split("/")
    return getattr(importlib.import_module(f"{package}.{kind}"), name)


def _stamp_ns(data: bytes) -> int:
    """The header stamp of a serialized message whose first field is a std_msgs/Header (CDR: 4-byte encapsulation
    header, then int32 sec and uint32 nanosec, little endian)."""
    sec = int.from_bytes(data[4:8], "little", signed=True)
    nanosec = int.from_bytes(data[8:12], "little")
    return sec * 1_000_000_000 + nanosec


class Bridge:
    """Subscriptions on an rclpy node, forwarded to foxglove-sdk channels (see the module docstring)."""

    def __init__(self, node: Any, topics: list[str], context: Any = None) -> None:
        import foxglove
        from rclpy.qos import QoSProfile, ReliabilityPolicy

        from ..recording.schemas import has_header, message_definition

        self.node = node
        self.counts: dict[str, int] = {}
        self.latest_stamp_ns = 0
        self.world_frame = "odom"
        qos = QoSProfile(depth=100, reliability=ReliabilityPolicy.BEST_EFFORT)
        self.channels: dict[str, Any] = {}
        self.subscriptions = []

        def channel(topic: str, type_name: str) -> Any:
            schema = foxglove.Schema(name=type_name, encoding="ros2msg",
                                     data=message_definition(type_name).encode("utf-8"))
            return foxglove.Channel(topic, schema=schema, message_encoding="cdr", context=context)

        for name in topics:
            type_name = TOPIC_TYPES.get(name)
            if type_name is None:
                node.get_logger().warning(f"topic '{name}' has no known type: not forwarded")
                continue
            topic = "/" + name.strip("/")
            self.channels[topic] = channel(topic, type_name)
            header = has_header(type_name)
            self.subscriptions.append(node.create_subscription(
                _message_class(type_name), name, self._forwarder(topic, header), qos, raw=True))
        self.tf_channel = channel(TF_TOPIC, "tf2_msgs/msg/TFMessage") if "/odom" in self.channels else None

    def _forwarder(self, topic: str, header: bool) -> Any:
        channel = self.channels[topic]

        def forward(data: bytes) -> None:
            if header:
                stamp = self.latest_stamp_ns = _stamp_ns(data)
            else:
                stamp = self.latest_stamp_ns
            channel.log(data, log_time=stamp)
            self.counts[topic] = self.counts.get(topic, 0) + 1
            if topic == "/odom" and self.tf_channel is not None:
                self._forward_tf(data, stamp)

        return forward

    def _forward_tf(self, data: bytes, stamp: int) -> None:
        from ..recording.visuals import pose_from_odometry, tf_message

        pose = pose_from_odometry(data)
        self.tf_channel.log(tf_message(pose.stamp_ns, pose.frame_id, pose.child_frame_id, pose.position,
                                       pose.orientation), log_time=stamp)
        self.counts[TF_TOPIC] = self.counts.get(TF_TOPIC, 0) + 1


def _setup(run: NodeRun) -> dict[str, Any]:
    values = declare_parameters(run.node, PARAMETERS)
    warn_unknown_parameters(run.node, PARAMETERS)
    return values


def _spin(run: NodeRun, values: dict[str, Any]) -> int:
    import foxglove

    context = foxglove.Context()
    bridge = Bridge(run.node, values["topics"], context)
    try:
        server = foxglove.start_server(name=f"ship_sim_ros {run.node.get_namespace()}", host=values["host"],
                                       port=values["port"], context=context)
    except Exception as error:  # noqa: BLE001 - a port in use: one line, status 1
        print(f"{PROGRAM}: error: cannot listen on {values['host']}:{values['port']}: {error}", file=sys.stderr,
              flush=True)
        return 1
    print(f"{PROGRAM}: serving {len(bridge.channels) + 1} channels on ws://{values['host']}:{server.port}", flush=True)
    started = time.monotonic()
    try:
        run.spin_until_stopped()
    finally:
        server.stop()
    elapsed = max(time.monotonic() - started, 1e-9)
    rates = ", ".join(f"{topic} {count} ({count / elapsed:.1f}/s)" for topic, count in sorted(bridge.counts.items()))
    run.node.get_logger().info(f"forwarded in {elapsed:.1f} s: {rates or 'nothing'}")
    return 0


def main(argv: list[str] | None = None) -> int:
    """Console script ``foxglove_bridge``; returns the exit status (0; 1 port unavailable; 2 bad parameters)."""
    return run_node(PROGRAM, argv, _setup, _spin)


if __name__ == "__main__":
    raise SystemExit(main())
