"""The player node as a separate process over real DDS (each test its own domain id): timing of a recorder's file,
rosbag2 bags with a topic filter, /clock and loop, bad parameters.

How close to its due time each message leaves is a benchmark (benchmarks/bench_player.py: p50, p99, max); here the
replay must keep the log's timing at the given rate, measured in a way that a loaded machine does not upset.
"""

from __future__ import annotations

import random
import signal
import threading

import pytest
from ros_test_support import (
    assert_one_line_error,
    finish,
    probe_node,
    reserve_domain_id,
    start_node,
    stop_started_processes,
    wait_for,
)
from rosbags.interfaces import Qos, QosDurability, QosHistory, QosLiveliness, QosReliability, QosTime
from rosbags.rosbag2 import StoragePlugin, Writer
from rosbags.typesys import Stores, get_types_from_msg, get_typestore
from scipy.stats import theilslopes

from ship_sim_ros.recording.reader import iter_messages

JAZZY = get_typestore(Stores.ROS2_JAZZY)
INFINITE = QosTime(9223372036, 854775807)


@pytest.fixture(autouse=True)
def _no_node_left_running():
    yield
    stop_started_processes()


def reliable(depth: int = 1000):
    from rclpy.qos import QoSProfile, ReliabilityPolicy

    return QoSProfile(depth=depth, reliability=ReliabilityPolicy.RELIABLE)


class Received:
    """Messages of some topics as a probe node receives them, with the DDS source timestamps."""

    def __init__(self) -> None:
        self.lock = threading.Lock()
        self.items: list[tuple[str, object, int]] = []

    def callback(self, topic: str):
        def on_message(message, info) -> None:
            with self.lock:
                self.items.append((topic, message, info["source_timestamp"]))
        return on_message

    def count(self, topic: str | None = None) -> int:
        with self.lock:
            return sum(1 for t, _, _ in self.items if topic is None or t == topic)

    def of(self, topic: str) -> list[tuple[object, int]]:
        with self.lock:
            return [(m, stamp) for t, m, stamp in self.items if t == topic]


def record_irregular_log(tmp_path):
    """A bag written by the recorder node: Float64 and PoseStamped at irregular intervals, bursts included."""
    from geometry_msgs.msg import PoseStamped
    from std_msgs.msg import Float64

    bag = tmp_path / "recorded"
    rng = random.Random(6)
    domain = reserve_domain_id()
    with probe_node(domain) as node:
        recorder = start_node("recorder", ["-r", "__ns:=/ship1", "-p", f"output:={bag}"], domain)
        value = node.create_publisher(Float64, "/ship1/value", reliable())
        pose = node.create_publisher(PoseStamped, "/ship1/pose", reliable())
        wait_for(lambda: value.get_subscription_count() and pose.get_subscription_count(), 20,
                 "the recorder to subscribe", recorder)
        event = threading.Event()
        for i in range(150):
            value.publish(Float64(data=float(i)))
            if i % 3 == 0:
                message = PoseStamped()
                message.pose.position.x = float(i)
                pose.publish(message)
            event.wait(rng.choice([0.0, 0.002, 0.005, 0.01, 0.02, 0.03]))  # pacing, not a wait for a result
        from rclpy.duration import Duration

        assert value.wait_for_all_acked(Duration(seconds=10)) and pose.wait_for_all_acked(Duration(seconds=10))
        recorder.send_signal(signal.SIGINT)
        status, _, err = finish(recorder)
    assert status == 0, err
    return bag


def test_replays_a_recorder_file_at_its_timing_times_the_rate(tmp_path):
    from geometry_msgs.msg import PoseStamped
    from std_msgs.msg import Float64
    from visualization_msgs.msg import Marker

    bag = record_irregular_log(tmp_path)
    logged = [m for m in iter_messages(bag) if m.topic in ("/ship1/value", "/ship1/pose")]
    assert len(logged) == 200
    markers = sum(1 for m in iter_messages(bag) if m.topic == "/ship1/hull_marker")
    assert markers >= 1
    rate = 2.0
    received = Received()
    domain = reserve_domain_id()
    with probe_node(domain) as node:
        node.create_subscription(Float64, "/ship1/value", received.callback("/ship1/value"), reliable())
        node.create_subscription(PoseStamped, "/ship1/pose", received.callback("/ship1/pose"), reliable())
        node.create_subscription(Marker, "/ship1/hull_marker", received.callback("/ship1/hull_marker"), reliable())
        player = start_node("player", ["-p", f"input:={bag}", "-p", f"rate:={rate}",
                                       "-p", "wait_for_subscribers_s:=20.0", "-p", "realtime_priority:=10"], domain)
        wait_for(lambda: received.count() == len(logged) + markers, 30, "every replayed message", player)
        status, out, err = finish(player)
    assert status == 0, err
    # /tf needs tf2_msgs, which has no wheel: skipped, said so. The hull marker is visualization_msgs': played.
    assert "skipping /tf" in err and "skipping /ship1/hull_marker" not in err
    assert [m.header.frame_id for m, _ in received.of("/ship1/hull_marker")] == ["base_link"] * markers
    assert [m.data for m, _ in received.of("/ship1/value")] == [float(i) for i in range(150)]
    assert [m.pose.position.x for m, _ in received.of("/ship1/pose")] == [float(i) for i in range(0, 150, 3)]

    # Send time of each message (DDS source timestamp) against its log time: the replay runs at `rate` times the
    # recorded pace. The slope is the median of the pairwise slopes (Theil-Sen), which a few late messages on a
    # busy machine do not move; sending everything at once gives 0, the recorded pace (rate ignored) 2.
    due_s, sent_s = [], []
    t0 = logged[0].log_time_ns
    for topic in ("/ship1/value", "/ship1/pose"):
        times = [m.log_time_ns for m in logged if m.topic == topic]
        due_s += [(t - t0) / rate / 1e9 for t in times]
        sent_s += [stamp / 1e9 for _, stamp in received.of(topic)]
    span = max(due_s) - min(due_s)
    assert span > 0.5
    slope = theilslopes(sent_s, due_s).slope
    assert slope == pytest.approx(1.0, abs=0.02), f"replayed at {slope:.3f} of the due pace"
    assert "timing error" in out and f"published {200 + markers} messages" in out


def write_rosbag2_bag(path, version: int):
    """A bag written the way rosbag2 does (rosbags' writer, mcap storage): chatter, pose and an unknown type."""
    typestore = get_typestore(Stores.ROS2_JAZZY)
    typestore.register(get_types_from_msg("int32 x\n", "foo_msgs/msg/Bar"))
    offer = Qos(QosHistory.KEEP_LAST, 10, QosReliability.RELIABLE, QosDurability.VOLATILE, INFINITE, INFINITE,
                QosLiveliness.AUTOMATIC, INFINITE, False)
    string, pose_type, bar = (typestore.types[n] for n in ("std_msgs/msg/String", "geometry_msgs/msg/PoseStamped",
                                                           "foo_msgs/msg/Bar"))
    with Writer(path, version=version, storage_plugin=StoragePlugin.MCAP) as writer:
        chatter = writer.add_connection("/chatter", "std_msgs/msg/String", typestore=typestore,
                                        offered_qos_profiles=[offer])
        poses = writer.add_connection("/pose", "geometry_msgs/msg/PoseStamped", typestore=typestore,
                                      offered_qos_profiles=[offer])
        unknown = writer.add_connection("/bar", "foo_msgs/msg/Bar", typestore=typestore, offered_qos_profiles=[offer])
        start = 50_000_000_000
        for i in range(20):
            t = start + i * 50_000_000  # 20 messages over 0.95 s of log time
            writer.write(chatter, t, typestore.serialize_cdr(string(data=f"hello {i}"), "std_msgs/msg/String"))
            header = typestore.types["std_msgs/msg/Header"](
                stamp=typestore.types["builtin_interfaces/msg/Time"](sec=0, nanosec=0), frame_id="map")
            point = typestore.types["geometry_msgs/msg/Point"](x=float(i), y=0.0, z=0.0)
            orientation = typestore.types["geometry_msgs/msg/Quaternion"](x=0.0, y=0.0, z=0.0, w=1.0)
            pose = pose_type(header=header, pose=typestore.types["geometry_msgs/msg/Pose"](position=point,
                                                                                          orientation=orientation))
            writer.write(poses, t, typestore.serialize_cdr(pose, "geometry_msgs/msg/PoseStamped"))
            writer.write(unknown, t, typestore.serialize_cdr(bar(x=i), "foo_msgs/msg/Bar"))
    return start, start + 19 * 50_000_000


@pytest.mark.parametrize("version", [8, 9])  # Jazzy's and Kilted's metadata
def test_plays_rosbag2_bags_with_filter_clock_and_loop(tmp_path, version):
    from rosgraph_msgs.msg import Clock
    from std_msgs.msg import String

    bag = tmp_path / f"rosbag2_v{version}"
    first, last = write_rosbag2_bag(bag, version)
    received = Received()
    domain = reserve_domain_id()
    with probe_node(domain) as node:
        node.create_subscription(String, "/chatter", received.callback("/chatter"), reliable())
        node.create_subscription(Clock, "/clock", received.callback("/clock"), reliable())
        player = start_node(
            "player", ["-p", "topics:=[/chatter, /bar]", "-p", "publish_clock:=true", "-p", "loop:=true",
                       "-p", "rate:=4.0", "-p", "wait_for_subscribers_s:=20.0", "-p", "clock_frequency_hz:=50.0"],
            domain, args=[str(bag)])
        wait_for(lambda: received.count("/chatter") >= 45, 30, "two loops of /chatter", player)
        advertised = {name for name, _ in node.get_topic_names_and_types()}
        player.send_signal(signal.SIGINT)
        status, out, err = finish(player)
    assert status == 0, err
    assert "skipping /bar" in err  # foo_msgs cannot be imported: skipped with a warning
    texts = [m.data for m, _ in received.of("/chatter")]
    assert texts[:40] == [f"hello {i}" for i in range(20)] * 2  # looped, in order
    clock_ns = [m.clock.sec * 1_000_000_000 + m.clock.nanosec for m, _ in received.of("/clock")]
    assert len(clock_ns) > 40 and all(first <= t <= last for t in clock_ns)
    restarts = sum(1 for a, b in zip(clock_ns, clock_ns[1:]) if b < a)
    assert restarts >= 1  # the clock starts over with each loop, and only goes forward within one
    assert "/chatter" in advertised and "/pose" not in advertised  # filtered out: not even advertised
    assert "loops" in out


def write_sim_time_log(path, ticks: int = 51):
    """A log as the recorder writes it with log_time header: /clock, a Float64 and a PoseStamped every 10 ms of
    sim time from 0, each at log time = its sim time (the clock, or the header stamp)."""
    from geometry_msgs.msg import PoseStamped
    from rclpy.serialization import serialize_message
    from rosgraph_msgs.msg import Clock
    from std_msgs.msg import Float64

    from ship_sim_ros.recording.qos import OfferedQos, format_offered_qos
    from ship_sim_ros.recording.writer import McapBagWriter, TopicInfo

    writer = McapBagWriter(path)
    qos = format_offered_qos([OfferedQos(history=1, depth=1000)])
    for topic, type_name in (("/clock", "rosgraph_msgs/msg/Clock"), ("/sim/value", "std_msgs/msg/Float64"),
                             ("/sim/pose", "geometry_msgs/msg/PoseStamped")):
        writer.add_topic(TopicInfo(topic, type_name, qos))
    times = [10_000_000 * i for i in range(ticks)]
    for i, t in enumerate(times):
        clock = Clock()
        clock.clock.sec, clock.clock.nanosec = divmod(t, 1_000_000_000)
        writer.write("/clock", serialize_message(clock), t)
        writer.write("/sim/value", serialize_message(Float64(data=float(i))), t)
        pose = PoseStamped()
        pose.header.stamp = clock.clock
        writer.write("/sim/pose", serialize_message(pose), t)
    writer.close()
    return times


@pytest.mark.parametrize("publish_clock", [False, True])
def test_plays_a_sim_time_log_with_its_clock(tmp_path, publish_clock):
    """A log in sim time (log time = header stamps and /clock): the player replays it at its pace and publishes
    /clock from the log: the recorded clock as recorded, or with publish_clock the log time (then the recorded one
    is not replayed), which for this kind of log is the same sim time."""
    from rosgraph_msgs.msg import Clock
    from std_msgs.msg import Float64

    bag = tmp_path / "sim_time"
    times = write_sim_time_log(bag)
    received = Received()
    domain = reserve_domain_id()
    with probe_node(domain) as node:
        node.create_subscription(Clock, "/clock", received.callback("/clock"), reliable())
        node.create_subscription(Float64, "/sim/value", received.callback("/sim/value"), reliable())
        player = start_node("player", ["-p", f"input:={bag}", "-p", f"publish_clock:={str(publish_clock).lower()}",
                                       "-p", "clock_frequency_hz:=200.0", "-p", "wait_for_subscribers_s:=20.0"],
                            domain)
        wait_for(lambda: received.count("/sim/value") == len(times), 30, "every replayed value", player)
        status, out, err = finish(player)
    assert status == 0, err
    clock_ns = [m.clock.sec * 1_000_000_000 + m.clock.nanosec for m, _ in received.of("/clock")]
    sent_s = [stamp / 1e9 for _, stamp in received.of("/sim/value")]
    assert sent_s[-1] - sent_s[0] == pytest.approx((times[-1] - times[0]) / 1e9, abs=0.15)  # at the log's pace
    if publish_clock:
        assert "not replaying the recorded /clock" in err
        assert clock_ns == sorted(clock_ns) and clock_ns[0] == times[0] and clock_ns[-1] == times[-1]
        assert set(times) <= set(clock_ns)  # a tick before each message, at its log time; more between them
    else:
        assert clock_ns == times  # the recorded clock, every tick
        assert "/clock" in out


def test_bad_parameters_exit_with_one_line(tmp_path):
    not_mcap = tmp_path / "notes.mcap"
    not_mcap.write_text("not an MCAP file")
    bag = tmp_path / "bag"
    write_rosbag2_bag(bag, 8)
    cases = {
        "rate": (["-p", f"input:={bag}", "-p", "rate:=0.0"], []),
        "input": (["-p", f"input:={not_mcap}"], []),
        "topics": (["-p", f"input:={bag}", "-p", "topics:=[/nothing_here]"], []),
        "loop": (["-p", f"input:={bag}", "-p", "loop:=maybe"], []),
    }
    domain = reserve_domain_id()
    processes = {name: start_node("player", ros_args, domain, args=args) for name, (ros_args, args) in cases.items()}
    processes["missing"] = start_node("player", [], domain, args=[str(tmp_path / "missing.mcap")])
    for name, process in processes.items():
        status, _, err = finish(process)
        line = assert_one_line_error(status, err, "player")
        assert f"'{'input' if name == 'missing' else name}'" in line, line
