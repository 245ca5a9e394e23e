"""``recorder``: records topics to a rosbag2-style bag of MCAP files, with /tf and a hull marker for Foxglove.

Usage (defaults in config/recorder.yaml)::

    ros2 run ship_sim_ros recorder --ros-args -r __ns:=/ship1 --params-file config/recorder.yaml -p output:=out/run1

What it does:

- Records the topics listed in ``topics`` (relative names resolve in the node's namespace) or, when the list
  is empty, every topic in its namespace and ``/clock`` (rosgraph_msgs/msg/Clock, absolute), found by
  discovery, repeated every ``discovery_period_s`` so topics that appear later are recorded too (``/rosout``,
  ``/parameter_events`` and ``exclude_topics`` are skipped). A topic is subscribed once it has a publisher; the
  request QoS adapts to the publishers' offers as rosbag2 does (reliable if all are reliable, transient local if
  all are), keeping all messages (``qos_depth`` 0: a reliable publisher then waits for the recorder rather than
  losing messages) or the last ``qos_depth``.
- Writes the bag folder ``output`` (:mod:`ship_sim_ros.recording.writer`): MCAP with the ``ros2`` profile,
  ``ros2msg`` schemas with their full dependency text, ``cdr`` messages as received (raw subscriptions),
  rosbag2's ``offered_qos_profiles`` channel metadata, zstd chunks with message indexes and statistics.
  Publish time is the sender's DDS source timestamp; the log time is what ``log_time`` says:

  - ``receive`` (default): when the message is taken (system time; the ROS clock with ``use_sim_time``).
  - ``header``: the message's header stamp, for a type whose first field is a std_msgs/Header; for the others
    the latest ``/clock`` published before the message (by their DDS source timestamps, so that neither a
    backlog nor the order in which the recorder takes its queues changes it); a /clock message's own log time
    is its clock. A simulation's log then runs on sim time, and Foxglove's timeline, its 3D panel (/tf) and its
    plots agree. A message without a header published before the first clock gets its receive time. In this
    mode /clock is recorded even when ``topics`` does not list it (unless ``exclude_topics`` does), and it is
    subscribed at start-up, reliable and volatile, before any other topic: a publisher that waits for its
    subscribers (the simulator's ``wait_for_subscribers``) then cannot start before the recorder takes its
    clock (discovery reports a participant's subscriptions in the order they were made). A best-effort /clock
    publisher, once discovered, gets a best-effort subscription.
- Closes the open chunk every ``flush_period_s``: after a SIGKILL, everything up to the last flush can be
  read back (:func:`ship_sim_ros.recording.reader.recover_messages`).
- Starts a new file past ``max_file_size_bytes`` or ``max_file_duration_s`` (0: never).
- Composes ``/tf`` (tf2_msgs/msg/TFMessage, ``tf.parent_frame``→``tf.child_frame``) from each message of the
  first recorded topic of ``tf.source_topics`` (nav_msgs/msg/Odometry or geometry_msgs/msg/PoseStamped), and,
  with it, a hull outline marker (visualization_msgs/msg/Marker on ``marker.topic``, frame ``tf.child_frame``)
  every ``marker.period_s`` of log time, from ``hull.ship_file`` or the ``hull.*`` dimensions. Both carry the
  pose message's header stamp and its log time; a live /tf or marker topic is then not recorded. The marker is
  the installed visualization_msgs package's message, serialized by rclpy (without the package: no marker, and
  a warning); /tf is encoded by hand (tf2_msgs has no Python wheel).
- On SIGINT or SIGTERM, takes the messages still queued, finishes the file (summary, footer, metadata.yaml)
  and prints the statistics: messages and bytes per topic, files, duration. Exit status 0; a bad parameter
  prints one line and exits with status 2.
"""

from __future__ import annotations

import bisect
import importlib
import struct
import time
from collections.abc import Sequence
from dataclasses import dataclass
from datetime import datetime
from functools import partial
from pathlib import Path
from typing import Any

from ..io.config import resolve_config_path
from ..recording.cdr import CdrReader
from ..recording.qos import OfferedQos, format_offered_qos
from ..recording.schemas import MessageDefinitionNotFound, has_header, message_definition
from ..recording.visuals import (
    MARKER_TYPE,
    TF_TYPE,
    HullOutline,
    StampedPose,
    hull_marker,
    pose_from_odometry,
    pose_from_pose_stamped,
    tf_message,
)
from ..recording.writer import BagStatistics, McapBagWriter, TopicInfo
from ..runtime.pacing import ServiceSlot
from .node_support import (
    NodeRun,
    Param,
    ParameterError,
    SubscriptionWaiter,
    declare_parameters,
    run_node,
    warn_unknown_parameters,
)

__all__ = ["PARAMETERS", "Recorder", "main"]

PROGRAM = "recorder"
EXECUTOR_TURN_S = 0.05
"""How often the recorder's loop hands rclpy's executor a turn (timers, parameter services) [s]."""
BURST_WAIT_S = 0.002
"""With ``log_time: header``, how long the recorder lets a burst of messages arrive before it takes them [s]."""
ALWAYS_EXCLUDED = ("/rosout", "/parameter_events")
CLOCK_TOPIC = "/clock"
CLOCK_TYPE = "rosgraph_msgs/msg/Clock"
LOG_TIMES = ("receive", "header")
CLOCK_HISTORY = 1 << 16
"""log_time header: at least this many of the latest clock messages are kept to time the messages without a header."""
POSE_READERS = {"nav_msgs/msg/Odometry": pose_from_odometry, "geometry_msgs/msg/PoseStamped": pose_from_pose_stamped}

PARAMETERS = (
    Param("output", "str", "", "bag folder to create; '' = ship_sim_<date>-<time> in the working folder"),
    Param("topics", "str_list", [], "topics to record; empty = every topic in the node's namespace"),
    Param("exclude_topics", "str_list", [], "topics never recorded"),
    Param("discovery_period_s", "float", 0.2, "how often to look for new topics [s]", exclusive_minimum=0.0),
    Param("flush_period_s", "float", 1.0, "how often to close the open chunk and flush the file [s]",
          exclusive_minimum=0.0),
    Param("chunk_size_bytes", "int", 1 << 20, "uncompressed size at which a chunk is closed [bytes]", minimum=1024),
    Param("compression", "str", "zstd", "chunk compression", choices=("zstd", "lz4", "none")),
    Param("max_file_size_bytes", "int", 0, "start a new file before one exceeds this size (at least 64 KiB); 0 = never",
          minimum=0),
    Param("max_file_duration_s", "float", 0.0, "start a new file after this much log time; 0 = never", minimum=0.0),
    Param("fsync", "bool", False, "also fsync the file at every flush (power-loss safety)"),
    Param("qos_depth", "int", 0, "history depth of the subscriptions; 0 = keep all (no loss under bursts)",
          minimum=0),
    Param("drain_timeout_s", "float", 5.0, "at shutdown, how long at most to keep taking queued messages [s]",
          minimum=0.0),
    Param("log_time", "str", "receive", "MCAP log time: receive (when taken) or header (the header stamp; the "
          "latest /clock for messages without a header)", choices=LOG_TIMES),
    Param("tf.enabled", "bool", True, "write /tf composed from the recorded pose"),
    Param("tf.source_topics", "str_list", ["odom", "pose"], "pose topics for /tf, first recorded one wins"),
    Param("tf.parent_frame", "str", "odom", "parent frame of the composed transform"),
    Param("tf.child_frame", "str", "base_link", "child frame of the composed transform (the hull marker's frame)"),
    Param("marker.enabled", "bool", True, "write a hull outline marker"),
    Param("marker.topic", "str", "hull_marker", "topic of the hull marker in the log"),
    Param("marker.period_s", "float", 1.0, "how often the marker is written [s]", exclusive_minimum=0.0),
    Param("marker.line_width_m", "float", 0.3, "line width of the hull outline [m]", exclusive_minimum=0.0),
    Param("hull.ship_file", "str", "", "ship file giving the hull dimensions; '' = use hull.*_m below"),
    Param("hull.length_m", "float", 135.0, "length between perpendiculars [m]", exclusive_minimum=0.0),
    Param("hull.breadth_m", "float", 25.09, "breadth [m]", exclusive_minimum=0.0),
    Param("hull.depth_m", "float", 15.0, "depth to the weather deck [m]", exclusive_minimum=0.0),
    Param("hull.draught_m", "float", 5.495, "draught [m]", exclusive_minimum=0.0),
    Param("hull.kg_m", "float", 12.22, "KG, height of G above the keel [m]", minimum=0.0),
    Param("hull.lcg_m", "float", 63.82, "LCG, G forward of the aft perpendicular [m]"),
)


@dataclass
class Subscribed:
    """A recorded topic: its type, the subscription, whether its messages start with a std_msgs/Header, and
    whether the subscription is reliable."""

    type_name: str
    subscription: Any = None
    stamped: bool = False
    reliable: bool = True


def _resolve_ship_file(value: str) -> Path:
    """The ship file of ``hull.ship_file`` (:func:`ship_sim_ros.io.config.resolve_config_path`)."""
    path = resolve_config_path(value)
    if not path.is_file():
        raise ParameterError(f"parameter 'hull.ship_file': no such file {value!r}")
    return path


def hull_outline_from(settings: dict[str, Any]) -> HullOutline:
    """The marker's hull outline from the ``hull.*`` parameters (a ship file wins over the dimensions)."""
    if settings["hull.ship_file"]:
        path = _resolve_ship_file(settings["hull.ship_file"])
        try:
            return HullOutline.from_ship_file(path)
        except (KeyError, TypeError, ValueError, OSError) as error:
            raise ParameterError(f"parameter 'hull.ship_file': {path} has no usable principal_particulars "
                                 f"and mass ({error})") from None
    return HullOutline.from_particulars(settings["hull.length_m"], settings["hull.breadth_m"],
                                        settings["hull.depth_m"], settings["hull.draught_m"],
                                        settings["hull.kg_m"], settings["hull.lcg_m"])


def _sent_ns(info: dict, default: int) -> int:
    """When a message was published: its DDS source timestamp, else its reception time, else ``default``."""
    return info.get("source_timestamp") or info.get("received_timestamp") or default


def import_message_type(type_name: str) -> Any:
    """The Python class of ``pkg/msg/Type``; ImportError if its package is not installed."""
    package, kind, name = type_name.split("/")
    module = importlib.import_module(f"{package}.{kind}")
    try:
        return getattr(module, name)
    except AttributeError:
        raise ImportError(f"{package}.{kind} has no {name}") from None


class Recorder:
    """The recorder's logic on an rclpy node: discovery, subscriptions, composition of /tf and the marker."""

    def __init__(self, node: Any, settings: dict[str, Any]) -> None:
        from rclpy.clock import Clock, ClockType

        self.node = node
        self.settings = settings
        self.log = node.get_logger()
        self.namespace = node.get_namespace()
        self.explicit_topics = [self._resolve(t, "topics") for t in settings["topics"]]
        self.excluded = set(ALWAYS_EXCLUDED) | {self._resolve(t, "exclude_topics") for t in settings["exclude_topics"]}
        self.tf_sources = [self._resolve(t, "tf.source_topics") for t in settings["tf.source_topics"]]
        self.marker_topic = self._resolve(settings["marker.topic"], "marker.topic")
        self.clock_topic = node.resolve_topic_name(CLOCK_TOPIC)  # /clock, or where -r /clock:=... puts it
        self.header_times = settings["log_time"] == "header"
        self.outline = hull_outline_from(settings) if settings["marker.enabled"] else None
        if self.outline is not None:
            try:
                import_message_type(MARKER_TYPE)
                message_definition(MARKER_TYPE)
            except (ImportError, MessageDefinitionNotFound) as error:
                self.log.warning(f"no hull marker: {MARKER_TYPE} is not installed ({error})")
                self.outline = None
        if 0 < settings["max_file_size_bytes"] < 65536:
            raise ParameterError(f"parameter 'max_file_size_bytes': expected 0 or at least 65536, got "
                                 f"{settings['max_file_size_bytes']}")
        output = settings["output"] or datetime.now().strftime("ship_sim_%Y_%m_%d-%H_%M_%S")
        try:
            self.writer = McapBagWriter(
                output, chunk_size_bytes=settings["chunk_size_bytes"], compression=settings["compression"],
                max_file_size_bytes=settings["max_file_size_bytes"],
                max_file_duration_ns=int(settings["max_file_duration_s"] * 1e9), fsync=settings["fsync"])
        except (FileExistsError, OSError) as error:
            raise ParameterError(f"parameter 'output': cannot create the bag folder: {error}") from None
        self.recorded: dict[str, Subscribed] = {}
        self.unrecordable: set[str] = set()
        self.tf_source: str | None = None
        self.tf_reader = None
        self.last_pose: StampedPose | None = None
        self.last_marker_ns: int | None = None
        # log_time header: the clock messages taken, as (publication time, clock) in publication order
        self.clock_sent_ns: list[int] = []
        self.clock_ns: list[int] = []
        self.clock_trimmed = False
        self.received = 0
        self.started = time.monotonic()
        self.sim_time = bool(node.get_parameter("use_sim_time").value)
        # Discovery and flushing run on the steady clock: with use_sim_time the ROS clock may stand still.
        steady = Clock(clock_type=ClockType.STEADY_TIME)
        if self.header_times and self.clock_topic not in self.excluded:
            self._subscribe_clock(reliable=True)  # before any other subscription (see the module docstring)
        self.discover()
        node.create_timer(settings["discovery_period_s"], self.discover, clock=steady)
        node.create_timer(settings["flush_period_s"], self.writer.flush, clock=steady)
        what = ", ".join(self.explicit_topics) if self.explicit_topics else f"all topics in {self.namespace}"
        self.log.info(f"recording {what} to {self.writer.bag_dir}")

    def _resolve(self, name: str, parameter: str) -> str:
        try:
            return self.node.resolve_topic_name(name)
        except Exception:  # noqa: BLE001 - rclpy raises its own validation errors
            raise ParameterError(f"parameter '{parameter}': {name!r} is not a valid topic name") from None

    # -- discovery ---------------------------------------------------------------------------------------------
    def wanted(self, topic: str) -> bool:
        """Whether a topic found by discovery is to be recorded."""
        if topic in self.excluded or topic in self.recorded:
            return False
        if topic == self.clock_topic and (self.header_times or not self.explicit_topics):
            return True
        if self.explicit_topics:
            return topic in self.explicit_topics
        prefix = self.namespace.rstrip("/") + "/"
        return topic.startswith(prefix)

    def discover(self) -> None:
        """Subscribe to every wanted topic that has a publisher and a known type."""
        for topic, types in self.node.get_topic_names_and_types():
            if topic == self.clock_topic and topic in self.recorded:
                self._adapt_clock()
                continue
            if not self.wanted(topic) or topic in self.unrecordable:
                continue
            publishers = self.node.get_publishers_info_by_topic(topic)
            if not publishers:
                continue
            self.subscribe(topic, types[0], publishers)

    def _register(self, topic: str, type_name: str, publishers: Sequence[Any]) -> list[OfferedQos]:
        """Register the topic in the bag with its publishers' offered QoS and type hash; returns the offers."""
        offers = [OfferedQos.from_rclpy(p.qos_profile) for p in publishers]
        type_hash = str(publishers[0].topic_type_hash) if publishers else ""
        self.writer.add_topic(TopicInfo(topic, type_name, format_offered_qos(offers),
                                        type_hash if type_hash != "INVALID" else ""))
        return offers

    def _subscribe_clock(self, reliable: bool) -> None:
        """log_time header: subscribe to the clock before its publisher is known (reliable, volatile), or again."""
        from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy
        from rosgraph_msgs.msg import Clock

        depth = self.settings["qos_depth"]
        qos = QoSProfile(history=HistoryPolicy.KEEP_LAST if depth else HistoryPolicy.KEEP_ALL, depth=depth or 1000,
                         reliability=ReliabilityPolicy.RELIABLE if reliable else ReliabilityPolicy.BEST_EFFORT,
                         durability=DurabilityPolicy.VOLATILE)
        subscription = self.node.create_subscription(Clock, self.clock_topic,
                                                     partial(self.on_message, self.clock_topic), qos, raw=True)
        self.recorded[self.clock_topic] = Subscribed(CLOCK_TYPE, subscription, stamped=False, reliable=reliable)

    def _adapt_clock(self) -> None:
        """Register the early clock subscription's topic once it has publishers; best effort for a best-effort one."""
        from rclpy.qos import ReliabilityPolicy

        entry = self.recorded[self.clock_topic]
        publishers = self.node.get_publishers_info_by_topic(self.clock_topic)
        if not publishers:
            return
        if not self.writer.has_topic(self.clock_topic):
            self._register(self.clock_topic, CLOCK_TYPE, publishers)
            self.log.info(f"recording {self.clock_topic} ({CLOCK_TYPE})")
        best_effort = any(p.qos_profile.reliability == ReliabilityPolicy.BEST_EFFORT for p in publishers)
        if best_effort and entry.reliable:
            self.log.info(f"{self.clock_topic} has a best-effort publisher: subscribing best effort")
            self.node.destroy_subscription(entry.subscription)
            self._subscribe_clock(reliable=False)

    def subscribe(self, topic: str, type_name: str, publishers: Sequence[Any]) -> None:
        """Register the topic in the bag and subscribe to its serialized messages."""
        from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy

        composed = (topic == "/tf" and self.settings["tf.enabled"]) or (
            topic == self.marker_topic and self.outline is not None)
        if composed:
            self.log.warning(f"not recording {topic}: the recorder composes it")
            self.unrecordable.add(topic)
            return
        try:
            message_type = import_message_type(type_name)
            message_definition(type_name)
            stamped = has_header(type_name)
        except (ImportError, ValueError, MessageDefinitionNotFound) as error:
            self.log.warning(f"cannot record {topic} ({type_name}): {error}")
            self.unrecordable.add(topic)
            return
        offers = self._register(topic, type_name, publishers)
        reliable = all(o.reliability == ReliabilityPolicy.RELIABLE for o in offers)
        latched = all(o.durability == DurabilityPolicy.TRANSIENT_LOCAL for o in offers)
        depth = self.settings["qos_depth"]
        qos = QoSProfile(history=HistoryPolicy.KEEP_LAST if depth else HistoryPolicy.KEEP_ALL, depth=depth or 1000,
                         reliability=ReliabilityPolicy.RELIABLE if reliable else ReliabilityPolicy.BEST_EFFORT,
                         durability=DurabilityPolicy.TRANSIENT_LOCAL if latched else DurabilityPolicy.VOLATILE)
        subscription = self.node.create_subscription(message_type, topic, partial(self.on_message, topic), qos,
                                                     raw=True)
        self.recorded[topic] = Subscribed(type_name, subscription, stamped=stamped, reliable=reliable)
        self.log.info(f"recording {topic} ({type_name})")
        self._choose_tf_source()

    def _choose_tf_source(self) -> None:
        if not self.settings["tf.enabled"]:
            return
        for topic in self.tf_sources:
            entry = self.recorded.get(topic)
            if entry is not None and entry.type_name in POSE_READERS:
                if topic != self.tf_source:
                    self.tf_source, self.tf_reader = topic, POSE_READERS[entry.type_name]
                    self.log.info(f"composing /tf {self.settings['tf.parent_frame']}->"
                                  f"{self.settings['tf.child_frame']} from {topic}")
                    if not self.writer.has_topic("/tf"):
                        tf_qos = OfferedQos(history=1, depth=100)
                        self.writer.add_topic(TopicInfo("/tf", TF_TYPE, format_offered_qos([tf_qos])))
                return

    # -- messages ----------------------------------------------------------------------------------------------
    def _receive_times(self, info: dict) -> tuple[int, int]:
        if self.sim_time:
            now = self.node.get_clock().now().nanoseconds
            return now, now
        # The time the message is taken, as rosbag2 does: unlike the DDS reception time, it never goes back
        # in the order of writing (a retransmitted sample is received late but delivered in order).
        now = time.time_ns()
        return now, info.get("source_timestamp") or now

    def _times(self, topic: str, data: bytes, info: dict) -> tuple[int, int]:
        """(log time, publish time) of a message, as ``log_time`` says (see the module docstring)."""
        receive, publish = self._receive_times(info)
        if not self.header_times:
            return receive, publish
        entry = self.recorded.get(topic)
        if topic == self.clock_topic or (entry is not None and entry.stamped):
            try:
                stamp = CdrReader(data).time_ns()  # Clock: its time; a header first: the header's stamp
            except (ValueError, struct.error) as error:
                self.log.warning(f"{topic}: no readable stamp ({error}); using the receive time",
                                 throttle_duration_sec=10.0)
                return receive, publish
            if topic == self.clock_topic:
                self._remember_clock(_sent_ns(info, receive), stamp)
            return stamp, publish
        clock = self.clock_at(_sent_ns(info, receive))
        return (receive if clock is None else clock), publish

    def _remember_clock(self, sent_ns: int, clock_ns: int) -> None:
        sent, clocks = self.clock_sent_ns, self.clock_ns
        sent.append(max(sent_ns, sent[-1]) if sent else sent_ns)
        clocks.append(clock_ns)
        if len(sent) > 2 * CLOCK_HISTORY:
            del sent[:CLOCK_HISTORY], clocks[:CLOCK_HISTORY]
            self.clock_trimmed = True

    def clock_at(self, sent_ns: int) -> int | None:
        """The latest clock published at or before ``sent_ns`` (a DDS source timestamp); None before the first.

        The clock messages waiting in their subscription are taken first. The publication times decide, not the
        order in which the recorder takes its subscriptions' queues: with a backlog, a message published at
        clock t may be taken after the clock ticks that followed it.
        """
        self.take_clock()
        index = bisect.bisect_right(self.clock_sent_ns, sent_ns) - 1
        if index < 0:  # published before the first clock taken, or before the oldest one kept
            return self.clock_ns[0] if self.clock_trimmed else None
        return self.clock_ns[index]

    def take_clock(self) -> int:
        """Take (and write) the clock messages waiting in the clock subscription; returns how many."""
        entry = self.recorded.get(self.clock_topic)
        return 0 if entry is None else self._take(self.clock_topic, entry, 10_000)

    def on_message(self, topic: str, data: bytes, info: dict) -> None:
        """Write one received message, and the /tf and marker composed from it."""
        log_time, publish_time = self._times(topic, data, info)
        if not self.writer.has_topic(topic):  # the early clock subscription, before discovery registered it
            self._register(topic, self.recorded[topic].type_name, self.node.get_publishers_info_by_topic(topic))
        self.writer.write(topic, data, log_time, publish_time)
        self.received += 1
        if topic == self.tf_source:
            self._write_tf(data, log_time)

    def _write_tf(self, data: bytes, log_time: int) -> None:
        try:
            pose = self.tf_reader(data)
        except (ValueError, IndexError, UnicodeDecodeError) as error:
            self.log.warning(f"cannot read the pose of {self.tf_source}: {error}", throttle_duration_sec=10.0)
            return
        self.last_pose = pose
        self.writer.write("/tf", tf_message(pose.stamp_ns, self.settings["tf.parent_frame"],
                                            self.settings["tf.child_frame"], pose.position, pose.orientation),
                          log_time, log_time)
        period_ns = int(self.settings["marker.period_s"] * 1e9)
        due = self.last_marker_ns is None or not 0 <= log_time - self.last_marker_ns < period_ns  # time went back
        if self.outline is not None and due:
            if not self.writer.has_topic(self.marker_topic):
                marker_qos = OfferedQos(history=1, depth=1)
                self.writer.add_topic(TopicInfo(self.marker_topic, MARKER_TYPE, format_offered_qos([marker_qos])))
            self.writer.write(self.marker_topic, hull_marker(
                pose.stamp_ns, self.settings["tf.child_frame"], self.outline, self.settings["marker.line_width_m"]),
                log_time, log_time)
            self.last_marker_ns = log_time

    def take_pending(self, limit: int = 1000) -> int:
        """Take up to ``limit`` queued messages per topic straight from the subscriptions; returns how many."""
        return self.take_ready([entry.subscription for entry in self.recorded.values()], limit)

    def take_ready(self, subscriptions: Sequence[Any], limit: int = 1000) -> int:
        """Take up to ``limit`` queued messages from each of ``subscriptions`` (of :attr:`recorded`), the clock
        first (the times of what follows may depend on it); returns how many."""
        ready = {id(subscription) for subscription in subscriptions}
        taken = self.take_clock()
        for topic, entry in list(self.recorded.items()):
            if topic != self.clock_topic and id(entry.subscription) in ready:
                taken += self._take(topic, entry, limit)
        return taken

    def subscriptions(self) -> tuple[Any, ...]:
        """The subscriptions of the topics recorded, for a wait set (they change as topics are discovered)."""
        return tuple(entry.subscription for entry in self.recorded.values())

    def _take(self, topic: str, entry: Subscribed, limit: int) -> int:
        subscription = entry.subscription
        taken = 0
        for _ in range(limit):
            with subscription.handle:
                result = subscription.handle.take_message(subscription.msg_type, True)
            if result is None:
                break
            self.on_message(topic, *result)
            taken += 1
        return taken

    # -- shutdown ----------------------------------------------------------------------------------------------
    def finish(self) -> BagStatistics:
        """Close the bag (summary, footer, metadata.yaml) and return its statistics."""
        return self.writer.close()


def format_statistics(statistics: BagStatistics, types: dict[str, str], elapsed_s: float) -> str:
    """The report printed at exit: files, totals, and messages and payload bytes per topic."""
    lines = [
        f"{PROGRAM}: wrote {statistics.message_count} messages, {statistics.file_bytes()} bytes in "
        f"{len(statistics.files)} file(s), log duration {statistics.duration_ns / 1e9:.3f} s, "
        f"recorded for {elapsed_s:.3f} s",
    ]
    lines += [f"  file {f.path}: {f.message_count} messages" for f in statistics.files]
    width = max((len(t) for t in types), default=10)
    for topic in sorted(types):
        lines.append(f"  {topic:<{width}}  {types[topic]:<32} {statistics.messages[topic]:>9} msgs "
                     f"{statistics.payload_bytes[topic]:>12} bytes")
    return "\n".join(lines)


def _setup(run: NodeRun) -> Recorder:
    if run.args:
        raise ParameterError(f"unexpected arguments {' '.join(run.args)!r} (parameters go after --ros-args)")
    settings = declare_parameters(run.node, PARAMETERS)
    warn_unknown_parameters(run.node, PARAMETERS)
    return Recorder(run.node, settings)


def _spin(run: NodeRun, recorder: Recorder) -> int:
    import rclpy

    executor, settings = run.executor, recorder.settings
    # The messages are waited for on a wait set of the recorded subscriptions and taken in bursts, not one per
    # executor turn: rclpy's spin_once costs more than writing the message (the demo's recorder spent 57 % of
    # its time in it, at 20 messages a step). The executor gets a turn every EXECUTOR_TURN_S for the timers
    # (discovery, flush) and the parameter services.
    waiter, watched, turn = None, None, ServiceSlot(EXECUTOR_TURN_S)
    while not run.signals.requested and rclpy.ok():
        subscriptions = recorder.subscriptions()
        if subscriptions != watched:
            watched, waiter = subscriptions, SubscriptionWaiter(run.node.context, subscriptions)
        ready = waiter.wait_ready(EXECUTOR_TURN_S)
        if ready and recorder.header_times:
            # A state's topics come as a burst: wait for the rest of it and take it in one pass, instead of a
            # wake-up for each message (the demo's closed loop: 9.2x -> 12.5x real time, mean of four runs).
            # Only where the log time does not depend on when a message is taken.
            time.sleep(BURST_WAIT_S)
            recorder.take_pending()
        else:
            recorder.take_ready(ready)
        if turn.due():
            executor.spin_once(timeout_sec=0.0)
    # Take what is still queued in the subscriptions before closing the file: spin until a few rounds in a
    # row bring no message (or the drain timeout passes).
    deadline, idle_rounds = time.monotonic() + settings["drain_timeout_s"], 0
    while idle_rounds < 3 and time.monotonic() < deadline:
        before = recorder.received
        executor.spin_once(timeout_sec=0.02)
        recorder.take_pending()
        idle_rounds = idle_rounds + 1 if recorder.received == before else 0
    statistics = recorder.finish()
    types = {topic: entry.type_name for topic, entry in recorder.recorded.items()}
    types.update({t: recorder.writer.topics[t].type_name for t in recorder.writer.topics if t not in types})
    print(format_statistics(statistics, types, time.monotonic() - recorder.started), flush=True)
    return 0


def main(argv: Sequence[str] | None = None) -> int:
    """Console-script entry point: ``recorder [--ros-args ...]``; returns the exit status."""
    return run_node(PROGRAM, argv, _setup, _spin)


if __name__ == "__main__":
    raise SystemExit(main())
