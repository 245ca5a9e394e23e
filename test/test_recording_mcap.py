"""The MCAP layer without DDS: schema texts, QoS metadata, CDR of /tf and the marker, bags, rotation, recovery.

What rosbag2 writes is the reference: its ``ros2msg`` composition (message_definition_cache.cpp), its
``offered_qos_profiles`` YAML (qos.cpp, metadata version 8) and its bag layout; ``rosbags`` and ``mcap`` are the
independent readers that must accept our files.
"""

from __future__ import annotations

import shutil
import sys
from pathlib import Path

import pytest
from mcap.reader import SeekingReader
from rosbags.highlevel import AnyReader
from rosbags.rosbag2.metadata import parse_qos
from rosbags.typesys import Stores, get_types_from_msg, get_typestore

from ship_sim_ros.recording.cdr import CdrWriter
from ship_sim_ros.recording.qos import OfferedQos, format_offered_qos, parse_offered_qos
from ship_sim_ros.recording.reader import (
    bag_files,
    count_messages,
    is_finalized,
    iter_messages,
    read_channels,
    recover_messages,
)
from ship_sim_ros.recording.schemas import (
    BUILTIN_DEFINITIONS,
    DELIMITER,
    find_definition_text,
    has_header,
    message_definition,
)
from ship_sim_ros.recording.visuals import (
    MARKER_TYPE,
    TF_TYPE,
    HullOutline,
    hull_marker,
    pose_from_odometry,
    pose_from_pose_stamped,
    tf_message,
)
from ship_sim_ros.recording.writer import McapBagWriter, TopicInfo

JAZZY = get_typestore(Stores.ROS2_JAZZY)
CONFIG = Path(__file__).resolve().parent.parent / "config"
FLOAT64_HASH = JAZZY.hash_rihs01("std_msgs/msg/Float64")

# rosbag2's depth-first, sorted-dependency order for nav_msgs/msg/Odometry.
ODOMETRY_SECTIONS = [
    "geometry_msgs/PoseWithCovariance", "geometry_msgs/Pose", "geometry_msgs/Point", "geometry_msgs/Quaternion",
    "geometry_msgs/TwistWithCovariance", "geometry_msgs/Twist", "geometry_msgs/Vector3", "std_msgs/Header",
    "builtin_interfaces/Time",
]

# tf2_msgs/msg/TFMessage.msg as ros2/geometry2 publishes it (the package has no Python wheel), and a TFMessage
# serialized by ROS 2 (Fast CDR): the example of Foxglove's CDR library (foxglove/cdr, src/CdrReader.test.ts):
# stamp 1490149580 s 117017840 ns, base_link -> radar, translation (3.835, 0, 0), identity rotation.
PUBLISHED_TF_MESSAGE_MSG = "geometry_msgs/TransformStamped[] transforms\n"
FOXGLOVE_TF_MESSAGE_CDR = bytes.fromhex(
    "0001000001000000cce0d158f08cf9060a000000626173655f6c696e6b000000060000007261646172000000ae47e17a14ae0e40"
    "00000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000f03f")
TF_SECTIONS = ["geometry_msgs/TransformStamped", "geometry_msgs/Transform", "geometry_msgs/Quaternion",
               "geometry_msgs/Vector3", "std_msgs/Header", "builtin_interfaces/Time"]

# yaml-cpp's dump of one default publisher offer as rosbag2 (Jazzy) stores it.
ROSBAG2_QOS_TEXT = """\
- history: 3
  depth: 0
  reliability: 1
  durability: 2
  deadline:
    sec: 9223372036
    nsec: 854775807
  lifespan:
    sec: 9223372036
    nsec: 854775807
  liveliness: 1
  liveliness_lease_duration:
    sec: 9223372036
    nsec: 854775807
  avoid_ros_namespace_conventions: false"""


def serialize(message) -> bytes:
    from rclpy.serialization import serialize_message

    return serialize_message(message)


def record_offsets(data: bytes) -> list[tuple[int, int]]:
    """(offset, opcode) of each top-level MCAP record (after the 8-byte magic) that is complete in ``data``."""
    import struct

    offsets, offset = [], 8
    while offset + 9 <= len(data):
        opcode, length = struct.unpack_from("<BQ", data, offset)
        if offset + 9 + length > len(data):
            break
        offsets.append((offset, opcode))
        offset += 9 + length
    return offsets


def split_schema(text: str) -> tuple[str, list[tuple[str, str]]]:
    """The root text and (name, text) of each dependency section of a ros2msg schema."""
    parts = text.split("\n" + DELIMITER)
    sections = []
    for part in parts[1:]:
        header, _, body = part.partition("\n")
        assert header.startswith("MSG: ")
        sections.append((header[5:], body))
    return parts[0], sections


# -- schemas ---------------------------------------------------------------------------------------------------
def test_odometry_schema_is_rosbag2_composition_of_installed_msg_files():
    root, sections = split_schema(message_definition("nav_msgs/msg/Odometry"))
    assert root == find_definition_text("nav_msgs", "Odometry")
    assert [name for name, _ in sections] == ODOMETRY_SECTIONS
    for name, body in sections:
        package, type_name = name.split("/")
        assert body == find_definition_text(package, type_name), name
    # rosbags' parser of ros2msg schemas finds exactly the field definitions of the Jazzy type store.
    types = get_types_from_msg(message_definition("nav_msgs/msg/Odometry"), "nav_msgs/msg/Odometry")
    for type_name, definition in types.items():
        assert definition == JAZZY.fielddefs[type_name], type_name


@pytest.mark.parametrize("type_name", [TF_TYPE, MARKER_TYPE, "std_msgs/msg/Float64", "rosgraph_msgs/msg/Clock"])
def test_composed_schemas_match_official_definitions(type_name):
    types = get_types_from_msg(message_definition(type_name), type_name)
    assert type_name in types
    for name, definition in types.items():
        assert definition == JAZZY.fielddefs[name], name


def installed_msg_text(package: str, name: str) -> str:
    """The .msg file an installed package puts in its ament share folder (found through the ament index)."""
    import os

    from ament_index_python.packages import get_package_share_directory

    previous = os.environ.get("AMENT_PREFIX_PATH")
    os.environ["AMENT_PREFIX_PATH"] = sys.prefix  # the ROS wheels install their share folders under sys.prefix
    try:
        share = Path(get_package_share_directory(package))
    finally:
        if previous is None:
            del os.environ["AMENT_PREFIX_PATH"]
        else:
            os.environ["AMENT_PREFIX_PATH"] = previous
    return (share / "msg" / f"{name}.msg").read_text(encoding="utf-8")


@pytest.mark.parametrize("type_name", [MARKER_TYPE, "visualization_msgs/msg/MarkerArray"])
def test_marker_schemas_are_the_installed_visualization_msgs_definitions(type_name):
    """The Marker schema is composed from the ros-visualization-msgs wheel's .msg files, none from our own text."""
    assert not any(key.split("/")[0] in ("visualization_msgs", "sensor_msgs") for key in BUILTIN_DEFINITIONS)
    name = type_name.rsplit("/", 1)[1]
    root, sections = split_schema(message_definition(type_name))
    assert root == installed_msg_text("visualization_msgs", name)
    assert sections, type_name
    for section, body in sections:
        package, dependency = section.split("/")
        assert body == installed_msg_text(package, dependency), section


def test_marker_schema_names_every_dependency_once():
    root, sections = split_schema(message_definition(MARKER_TYPE))
    names = [name for name, _ in sections]
    assert len(names) == len(set(names))
    assert set(names) == {"builtin_interfaces/Duration", "builtin_interfaces/Time", "geometry_msgs/Point",
                          "geometry_msgs/Pose", "geometry_msgs/Quaternion", "geometry_msgs/Vector3",
                          "sensor_msgs/CompressedImage", "std_msgs/ColorRGBA", "std_msgs/Header",
                          "visualization_msgs/MeshFile", "visualization_msgs/UVCoordinate"}


# -- QoS metadata ----------------------------------------------------------------------------------------------
def test_offered_qos_text_is_rosbag2_v8_and_reads_back():
    text = format_offered_qos([OfferedQos()])
    assert text == ROSBAG2_QOS_TEXT
    (qos,) = parse_qos(text)  # rosbags' reader of rosbag2 metadata
    assert (qos.history.value, qos.depth, qos.reliability.value, qos.durability.value) == (3, 0, 1, 2)
    assert (qos.deadline.sec, qos.deadline.nsec) == (9223372036, 854775807)
    assert parse_offered_qos(text) == [OfferedQos()]
    two = format_offered_qos([OfferedQos(), OfferedQos(reliability=2, durability=1, depth=5, history=1)])
    assert parse_offered_qos(two)[1] == OfferedQos(reliability=2, durability=1, depth=5, history=1)
    assert format_offered_qos([]) == ""


def test_offered_qos_from_rclpy_profile_and_version_9_words():
    from rclpy.duration import Duration
    from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy

    profile = QoSProfile(depth=7, reliability=ReliabilityPolicy.BEST_EFFORT,
                         durability=DurabilityPolicy.TRANSIENT_LOCAL, deadline=Duration(seconds=1, nanoseconds=5))
    offer = OfferedQos.from_rclpy(profile)
    assert (offer.history, offer.depth, offer.reliability, offer.durability) == (1, 7, 2, 1)
    assert "deadline:\n    sec: 1\n    nsec: 5" in format_offered_qos([offer])
    words = ROSBAG2_QOS_TEXT.replace("history: 3", "history: keep_last").replace("reliability: 1", "reliability: "
                                                                                 "best_effort")
    words = words.replace("durability: 2", "durability: transient_local").replace("liveliness: 1",
                                                                                   "liveliness: automatic")
    (parsed,) = parse_offered_qos(words)
    assert (parsed.history, parsed.reliability, parsed.durability, parsed.liveliness) == (1, 2, 1, 1)
    with pytest.raises(ValueError):
        parse_offered_qos("- history: 1")


def test_tf_message_schema_is_the_published_definition():
    """The hand-kept TFMessage text is tf2_msgs' published one, with the installed dependencies in rosbag2's order,
    and lists exactly the fields of the published type (rosbags' Jazzy type store, generated from the .msg files)."""
    assert find_definition_text("tf2_msgs", "TFMessage") == PUBLISHED_TF_MESSAGE_MSG
    root, sections = split_schema(message_definition(TF_TYPE))
    assert root == PUBLISHED_TF_MESSAGE_MSG
    assert [name for name, _ in sections] == TF_SECTIONS
    for name, body in sections:
        package, type_name = name.split("/")
        assert body == installed_msg_text(package, type_name), name
    parsed = get_types_from_msg(message_definition(TF_TYPE), TF_TYPE)
    assert set(parsed) == {TF_TYPE, *(f"{n.split('/')[0]}/msg/{n.split('/')[1]}" for n in TF_SECTIONS)}
    for name, definition in parsed.items():
        assert definition == JAZZY.fielddefs[name], name


def test_tf_message_cdr_is_ros2s_and_decodes_by_its_schema_text():
    """Our CDR of a TFMessage is byte for byte the published ROS 2 example, and a generic CDR reader that knows
    nothing but our schema text (rosbags, empty type store) decodes it."""
    stamp = 1490149580 * 1_000_000_000 + 117017840
    data = tf_message(stamp, "base_link", "radar", (3.835, 0.0, 0.0), (0.0, 0.0, 0.0, 1.0))
    assert data == FOXGLOVE_TF_MESSAGE_CDR
    store = get_typestore(Stores.EMPTY)
    store.register(get_types_from_msg(message_definition(TF_TYPE), TF_TYPE))
    moved = tf_message(7_000_000_250, "odom", "base_link", (1.0, -2.0, 3.5), (0.1, 0.2, 0.3, 0.9))
    message = store.deserialize_cdr(moved, TF_TYPE)
    (transform,) = message.transforms
    assert (transform.header.stamp.sec, transform.header.stamp.nanosec) == (7, 250)
    assert (transform.header.frame_id, transform.child_frame_id) == ("odom", "base_link")
    t, r = transform.transform.translation, transform.transform.rotation
    assert (t.x, t.y, t.z, r.x, r.y, r.z, r.w) == (1.0, -2.0, 3.5, 0.1, 0.2, 0.3, 0.9)
    assert store.serialize_cdr(message, TF_TYPE) == moved


@pytest.mark.parametrize(("type_name", "stamped"), [
    ("nav_msgs/msg/Odometry", True), ("geometry_msgs/msg/PoseStamped", True), ("geometry_msgs/msg/WrenchStamped", True),
    (MARKER_TYPE, True), ("std_msgs/msg/Float64", False), ("rosgraph_msgs/msg/Clock", False), (TF_TYPE, False),
    ("std_msgs/msg/Header", False)])
def test_has_header_reads_the_first_field(type_name, stamped):
    assert has_header(type_name) is stamped


# -- CDR of the composed messages -------------------------------------------------------------------------------
def test_tf_message_deserializes_with_rosbags_and_rclpy():
    from geometry_msgs.msg import TransformStamped
    from rclpy.serialization import deserialize_message

    data = tf_message(1_500_000_001, "odom", "base_link", (1.0, -2.0, 3.5), (0.0, 0.0, 0.6, 0.8))
    message = JAZZY.deserialize_cdr(data, TF_TYPE)
    (transform,) = message.transforms
    assert (transform.header.stamp.sec, transform.header.stamp.nanosec) == (1, 500_000_001)
    assert (transform.header.frame_id, transform.child_frame_id) == ("odom", "base_link")
    assert (transform.transform.translation.x, transform.transform.translation.y) == (1.0, -2.0)
    assert transform.transform.rotation.w == 0.8
    assert JAZZY.serialize_cdr(message, TF_TYPE) == data
    # The encoder agrees with rclpy's (Fast CDR) on a type both know.
    alone = CdrWriter().header(1_500_000_001, "odom").string("base_link").vector3((1.0, -2.0, 3.5))
    inner = deserialize_message(alone.quaternion((0.0, 0.0, 0.6, 0.8)).to_bytes(), TransformStamped)
    assert inner.child_frame_id == "base_link" and inner.transform.translation.z == 3.5
    assert inner.header.stamp.nanosec == 500_000_001 and inner.transform.rotation.z == 0.6


def test_hull_marker_deserializes_and_outlines_the_hull():
    from rclpy.serialization import deserialize_message
    from visualization_msgs.msg import Marker

    outline = HullOutline.from_ship_file(CONFIG / "ships" / "sspa2733_roro.yaml")
    data = hull_marker(42, "base_link", outline, line_width_m=0.5)
    marker = JAZZY.deserialize_cdr(data, MARKER_TYPE)
    # The same layout as rosbags' encoder (Fast CDR, behind rclpy, leaves the alignment padding uninitialised, so
    # the bytes may differ there: compared by length and content).
    assert len(JAZZY.serialize_cdr(marker, MARKER_TYPE)) == len(data)
    installed = deserialize_message(data, Marker)  # the visualization_msgs package's own type
    assert (installed.type, installed.action) == (Marker.LINE_LIST, Marker.ADD)
    assert installed.header.stamp.nanosec == 42 and len(installed.points) == len(marker.points)
    assert (marker.header.frame_id, marker.type, marker.action, marker.frame_locked) == ("base_link", 5, 0, True)
    assert marker.scale.x == 0.5 and len(marker.points) == len(marker.colors) and len(marker.points) % 2 == 0
    xs = [p.x for p in marker.points]
    zs = [p.z for p in marker.points]
    # body frame at G (docs/conventions.md): stern at -LCG, stem at L - LCG, keel at -KG, deck at D - KG
    assert min(xs) == pytest.approx(-63.82) and max(xs) == pytest.approx(135.0 - 63.82)
    assert min(zs) == pytest.approx(-12.22) and max(zs) == pytest.approx(15.0 - 12.22)
    assert max(p.y for p in marker.points) == pytest.approx(25.085763863741946 / 2)


def test_pose_readers_match_rclpy_serialization():
    from geometry_msgs.msg import PoseStamped
    from nav_msgs.msg import Odometry

    odom = Odometry()
    odom.header.stamp.sec, odom.header.stamp.nanosec, odom.header.frame_id = 12, 34, "world"
    odom.child_frame_id = "base_link"
    odom.pose.pose.position.x, odom.pose.pose.position.y, odom.pose.pose.position.z = 1.25, -7.5, 0.125
    odom.pose.pose.orientation.z, odom.pose.pose.orientation.w = 0.6, 0.8
    pose = pose_from_odometry(serialize(odom))
    assert (pose.stamp_ns, pose.frame_id, pose.child_frame_id) == (12_000_000_034, "world", "base_link")
    assert pose.position == (1.25, -7.5, 0.125) and pose.orientation == (0.0, 0.0, 0.6, 0.8)
    stamped = PoseStamped()
    stamped.header.frame_id = "odom"
    stamped.pose.position.x = 3.0
    stamped.pose.orientation.w = 1.0
    assert pose_from_pose_stamped(serialize(stamped)).position == (3.0, 0.0, 0.0)


# -- bags --------------------------------------------------------------------------------------------------------
def write_sample_bag(path: Path, count: int = 200, **options) -> McapBagWriter:
    from nav_msgs.msg import Odometry
    from std_msgs.msg import Float64

    writer = McapBagWriter(path, **options)
    qos = format_offered_qos([OfferedQos()])
    writer.add_topic(TopicInfo("/ship1/heading", "std_msgs/msg/Float64", qos, FLOAT64_HASH))
    writer.add_topic(TopicInfo("/ship1/odom", "nav_msgs/msg/Odometry", qos))
    writer.add_topic(TopicInfo("/tf", TF_TYPE, qos))
    writer.add_topic(TopicInfo("/ship1/hull_marker", MARKER_TYPE, qos))
    outline = HullOutline.from_particulars(100.0, 20.0, 10.0, 5.0, 6.0, 50.0)
    for i in range(count):
        t = 1_700_000_000_000_000_000 + i * 20_000_000
        writer.write("/ship1/heading", serialize(Float64(data=float(i))), t, t - 1000)
        odom = Odometry()
        odom.pose.pose.position.x = float(i)
        writer.write("/ship1/odom", serialize(odom), t)
        writer.write("/tf", tf_message(t, "odom", "base_link", (float(i), 0, 0), (0, 0, 0, 1)), t)
        if i % 50 == 0:
            writer.write("/ship1/hull_marker", hull_marker(t, "base_link", outline), t)
    return writer


def test_bag_reads_with_mcap_and_rosbags(tmp_path):
    bag = tmp_path / "run"
    statistics = write_sample_bag(bag, chunk_size_bytes=16_384).close()
    assert statistics.message_count == 3 * 200 + 4
    (file,) = bag_files(bag)
    assert file.name == "run_0.mcap" and is_finalized(file)
    with open(file, "rb") as stream:
        reader = SeekingReader(stream)
        assert reader.get_header().profile == "ros2"
        summary = reader.get_summary()
        assert summary.statistics.message_count == 604 and summary.statistics.chunk_count >= 2
        assert {c.compression for c in summary.chunk_indexes} == {"zstd"}
        assert all(c.message_index_offsets for c in summary.chunk_indexes)
        schemas = {s.name: s for s in summary.schemas.values()}
        assert {s.encoding for s in schemas.values()} == {"ros2msg"}
        assert schemas["nav_msgs/msg/Odometry"].data.decode() == message_definition("nav_msgs/msg/Odometry")
        channels = {c.topic: c for c in summary.channels.values()}
        assert {c.message_encoding for c in channels.values()} == {"cdr"}
        assert channels["/ship1/heading"].metadata == {"offered_qos_profiles": ROSBAG2_QOS_TEXT,
                                                       "topic_type_hash": FLOAT64_HASH}
        rosbag2_records = [m for m in reader.iter_metadata() if m.name == "rosbag2"]
        assert rosbag2_records and "version: 8" in rosbag2_records[0].metadata["serialized_metadata"]
    with AnyReader([bag]) as reader:  # rosbags reads the bag folder through its metadata.yaml
        assert {c.topic: c.msgcount for c in reader.connections} == {
            "/ship1/heading": 200, "/ship1/odom": 200, "/tf": 200, "/ship1/hull_marker": 4}
        xs = {"/ship1/odom": [], "/tf": []}
        for connection, _, raw in reader.messages():
            message = reader.deserialize(raw, connection.msgtype)
            if connection.topic == "/ship1/odom":
                xs["/ship1/odom"].append(message.pose.pose.position.x)
            elif connection.topic == "/tf":
                xs["/tf"].append(message.transforms[0].transform.translation.x)
        assert xs["/tf"] == xs["/ship1/odom"] == [float(i) for i in range(200)]
    heading = [m for m in iter_messages(bag, ["/ship1/heading"])]
    assert [m.publish_time_ns for m in heading][:2] == [1_700_000_000_000_000_000 - 1000,
                                                        1_700_000_000_020_000_000 - 1000]
    assert read_channels(bag)["/ship1/heading"].offered_qos_profiles == ROSBAG2_QOS_TEXT


def test_rotation_by_size_keeps_every_file_under_the_limit(tmp_path):
    bag = tmp_path / "sized"
    statistics = write_sample_bag(bag, count=1500, chunk_size_bytes=8192, max_file_size_bytes=100_000).close()
    files = bag_files(bag)
    assert len(files) >= 3 and [f.name for f in files] == [f"sized_{i}.mcap" for i in range(len(files))]
    assert all(is_finalized(f) and f.stat().st_size <= 100_000 for f in files)
    assert sum(count_messages(bag).values()) == statistics.message_count == 3 * 1500 + 30
    times = [m.log_time_ns for m in iter_messages(bag)]
    assert times == sorted(times) and len(times) == statistics.message_count
    with AnyReader([bag]) as reader:
        assert sum(c.msgcount for c in reader.connections) == statistics.message_count


def test_rotation_by_duration(tmp_path):
    bag = tmp_path / "timed"
    write_sample_bag(bag, count=500, max_file_duration_ns=2_000_000_000).close()  # 500 x 20 ms = 10 s
    files = bag_files(bag)
    assert len(files) == 5
    for file in files:
        times = [m.log_time_ns for m in iter_messages(file)]
        assert max(times) - min(times) < 2_000_000_000
    assert count_messages(bag)["/ship1/heading"] == 500


def test_output_must_be_a_new_folder(tmp_path):
    (tmp_path / "taken").mkdir()
    (tmp_path / "taken" / "x").write_text("")
    with pytest.raises(FileExistsError):
        McapBagWriter(tmp_path / "taken")


# -- recovery ----------------------------------------------------------------------------------------------------
def test_recovery_of_an_unfinished_and_a_truncated_file(tmp_path):
    from std_msgs.msg import Float64

    bag = tmp_path / "crashed"
    writer = McapBagWriter(bag, chunk_size_bytes=1 << 20)
    writer.add_topic(TopicInfo("/x", "std_msgs/msg/Float64", ""))
    for i in range(300):
        writer.write("/x", serialize(Float64(data=float(i))), 1_000 + i)
        if i in (99, 199):
            writer.flush()  # two complete chunks on disk: 0..99 and 100..199
    file = writer.current_file
    snapshot = tmp_path / "snapshot.mcap"
    shutil.copy(file, snapshot)  # the file as a SIGKILL would leave it: 200..299 never reached the disk
    assert not is_finalized(snapshot)
    with pytest.raises(Exception), open(snapshot, "rb") as stream:  # noqa: B017 - any error: no summary to seek
        list(SeekingReader(stream).iter_messages())
    values = [JAZZY.deserialize_cdr(m.data, "std_msgs/msg/Float64").data for m in recover_messages(snapshot)]
    assert values == [float(i) for i in range(200)]
    # Cut inside the second chunk: only the first survives.
    data = snapshot.read_bytes()
    chunk_starts = [offset for offset, opcode in record_offsets(data) if opcode == 0x06]
    assert len(chunk_starts) == 2
    writer.close()
    truncated = tmp_path / "truncated.mcap"
    truncated.write_bytes(data[: chunk_starts[1] + 40])
    recovered = list(recover_messages(truncated))
    assert [JAZZY.deserialize_cdr(m.data, "std_msgs/msg/Float64").data for m in recovered] == [
        float(i) for i in range(100)]
    # iter_messages falls back to recovery for unfinished files, and the finished original has all 300.
    assert len(list(iter_messages(snapshot))) == 200
    assert count_messages(bag)["/x"] == 300


def test_reader_reads_rosbags_written_bags_of_both_metadata_versions(tmp_path):
    from rosbags.interfaces import Qos, QosDurability, QosHistory, QosLiveliness, QosReliability, QosTime
    from rosbags.rosbag2 import StoragePlugin, Writer

    infinite = QosTime(9223372036, 854775807)
    offer = Qos(QosHistory.KEEP_LAST, 10, QosReliability.BEST_EFFORT, QosDurability.TRANSIENT_LOCAL, infinite,
                infinite, QosLiveliness.AUTOMATIC, infinite, False)
    for version in (8, 9):
        bag = tmp_path / f"v{version}"
        with Writer(bag, version=version, storage_plugin=StoragePlugin.MCAP) as writer:
            connection = writer.add_connection("/chatter", "std_msgs/msg/String", typestore=JAZZY,
                                               offered_qos_profiles=[offer])
            for i in range(20):
                message = JAZZY.types["std_msgs/msg/String"](data=f"hello {i}")
                writer.write(connection, 5_000 + i * 1000, JAZZY.serialize_cdr(message, "std_msgs/msg/String"))
        channel = read_channels(bag)["/chatter"]
        assert channel.type_name == "std_msgs/msg/String" and channel.schema_encoding == "ros2msg"
        (parsed,) = parse_offered_qos(channel.offered_qos_profiles)
        assert (parsed.history, parsed.depth, parsed.reliability, parsed.durability) == (1, 10, 2, 1)
        texts = [JAZZY.deserialize_cdr(m.data, "std_msgs/msg/String").data for m in iter_messages(bag)]
        assert texts == [f"hello {i}" for i in range(20)]


def test_foxglove_layout_shows_what_the_recorder_writes():
    import json

    from ship_sim_ros.nodes.recorder import PARAMETERS

    layout = json.loads((CONFIG / "foxglove" / "ship_sim_layout.json").read_text())
    panels = layout["configById"]

    def leaves(tree):
        return [tree] if isinstance(tree, str) else leaves(tree["first"]) + leaves(tree["second"])

    assert sorted(leaves(layout["layout"])) == sorted(panels)
    defaults = {p.name: p.default for p in PARAMETERS}
    (scene,) = [config for name, config in panels.items() if name.startswith("3D!")]
    assert scene["followTf"] == defaults["tf.child_frame"] == "base_link"
    assert "/" + defaults["marker.topic"] in scene["topics"] and "/tf" in scene["topics"]
    assert f"frame:{defaults['tf.parent_frame']}" in scene["transforms"]
    plotted = [path["value"] for name, config in panels.items() if name.startswith("Plot!") for path in config["paths"]]
    for quantity in ("/odom.pose.pose.orientation.@rpy.roll", "/odom.pose.pose.orientation.@rpy.pitch",
                     "/heading.data", "/rudder/angle.data"):
        assert any(value.startswith(quantity) for value in plotted), quantity
