"""The recorder node as a separate process over real DDS (each test its own domain id): discovery, the file it
writes, SIGINT/SIGTERM finalization, recovery after SIGKILL, rotation, bad parameters."""

from __future__ import annotations

import signal
import textwrap

import pytest
from mcap.reader import SeekingReader
from ros_test_support import (
    assert_one_line_error,
    finish,
    probe_node,
    reserve_domain_id,
    start_node,
    stop_started_processes,
    wait_for,
)
from rosbags.highlevel import AnyReader
from rosbags.typesys import Stores, get_typestore

from ship_sim_ros.recording.qos import OfferedQos, format_offered_qos, parse_offered_qos
from ship_sim_ros.recording.reader import bag_files, count_messages, is_finalized, read_channels, recover_messages
from ship_sim_ros.recording.schemas import message_definition

JAZZY = get_typestore(Stores.ROS2_JAZZY)


@pytest.fixture(autouse=True)
def _no_node_left_running():
    yield
    stop_started_processes()


def reliable(depth: int = 1000):
    from rclpy.qos import QoSProfile, ReliabilityPolicy

    return QoSProfile(depth=depth, reliability=ReliabilityPolicy.RELIABLE)


def all_acked(*publishers) -> None:
    from rclpy.duration import Duration

    for publisher in publishers:
        assert publisher.wait_for_all_acked(Duration(seconds=10)), publisher.topic_name


def test_discovers_its_namespace_and_writes_what_rosbag2_and_foxglove_read(tmp_path):
    from geometry_msgs.msg import PoseStamped
    from nav_msgs.msg import Odometry
    from std_msgs.msg import Float64

    domain, bag = reserve_domain_id(), tmp_path / "run"
    with probe_node(domain) as node:
        recorder = start_node("recorder", ["-r", "__ns:=/ship1", "-p", f"output:={bag}",
                                           "-p", "discovery_period_s:=0.1",
                                           "-p", "hull.ship_file:=ships/box_barge.yaml"], domain)
        heading = node.create_publisher(Float64, "/ship1/heading", reliable())
        odom = node.create_publisher(Odometry, "/ship1/odom", reliable())
        outsider = node.create_publisher(Float64, "/other/heading", reliable())
        wait_for(lambda: heading.get_subscription_count() and odom.get_subscription_count(), 20,
                 "the recorder to subscribe", recorder)
        for i in range(50):
            heading.publish(Float64(data=float(i)))
            message = Odometry()
            message.header.stamp.sec, message.header.frame_id, message.child_frame_id = i, "odom", "base_link"
            message.pose.pose.position.x, message.pose.pose.orientation.w = 10.0 * i, 1.0
            odom.publish(message)
            outsider.publish(Float64(data=-1.0))
        # A topic that appears later is found by the periodic discovery.
        late = node.create_publisher(PoseStamped, "/ship1/pose", reliable())
        wait_for(late.get_subscription_count, 10, "the recorder to discover /ship1/pose", recorder)
        for _ in range(5):
            late.publish(PoseStamped())
        all_acked(heading, odom, late)
        assert outsider.get_subscription_count() == 0  # not in the recorder's namespace
        recorder.send_signal(signal.SIGINT)
        status, out, err = finish(recorder)
    assert status == 0, err
    assert "/ship1/heading" in out and " 50 msgs" in out

    (file,) = bag_files(bag)
    assert is_finalized(file)
    counts = count_messages(bag)
    assert counts == {"/ship1/heading": 50, "/ship1/odom": 50, "/ship1/pose": 5, "/tf": 50,
                      "/ship1/hull_marker": 1}
    channels = read_channels(bag)
    for topic, type_name in (("/ship1/heading", "std_msgs/msg/Float64"), ("/ship1/odom", "nav_msgs/msg/Odometry")):
        channel = channels[topic]
        assert channel.type_name == type_name and channel.message_encoding == "cdr"
        assert channel.schema_encoding == "ros2msg" and channel.schema_text == message_definition(type_name)
        # One publisher, reliable and volatile, as the graph reports it (history unknown, depth 0), in
        # rosbag2's text format; the type hash is the publisher's RIHS01 hash.
        assert channel.offered_qos_profiles == format_offered_qos([OfferedQos(history=3, depth=0)])
        assert parse_offered_qos(channel.offered_qos_profiles)[0].reliability == 1
        assert channel.metadata["topic_type_hash"] == JAZZY.hash_rihs01(type_name)
    with open(file, "rb") as stream:
        reader = SeekingReader(stream)
        assert reader.get_header().profile == "ros2"
        assert {c.compression for c in reader.get_summary().chunk_indexes} == {"zstd"}
    with AnyReader([bag]) as reader:
        tf_x, odom_x, marker_frames = [], [], []
        for connection, _, raw in reader.messages():
            message = reader.deserialize(raw, connection.msgtype)
            if connection.topic == "/tf":
                (transform,) = message.transforms
                assert (transform.header.frame_id, transform.child_frame_id) == ("odom", "base_link")
                tf_x.append(transform.transform.translation.x)
            elif connection.topic == "/ship1/odom":
                odom_x.append(message.pose.pose.position.x)
            elif connection.topic == "/ship1/hull_marker":
                marker_frames.append(message.header.frame_id)
                assert max(p.x for p in message.points) > 0 > min(p.x for p in message.points)
    assert tf_x == odom_x == [10.0 * i for i in range(50)]
    assert marker_frames == ["base_link"]


@pytest.mark.parametrize("sig", [signal.SIGTERM, signal.SIGINT])
def test_signal_finalizes_the_file_with_nothing_lost(tmp_path, sig):
    from std_msgs.msg import Float64

    params = tmp_path / "recorder.yaml"
    params.write_text(textwrap.dedent(f"""\
        /**:
          ros__parameters:
            output: {tmp_path / "bag"}
            topics: ["/probe/value"]
            flush_period_s: 600.0
            chunk_size_bytes: 4096
            max_file_size_bytes: 65536
            tf:
              enabled: false
        """))
    count = 3000
    domain = reserve_domain_id()
    with probe_node(domain) as node:
        recorder = start_node("recorder", ["--params-file", str(params)], domain)
        publisher = node.create_publisher(Float64, "/probe/value", reliable(depth=count))
        ignored = node.create_publisher(Float64, "/probe/other", reliable())
        wait_for(publisher.get_subscription_count, 20, "the recorder to subscribe", recorder)
        for i in range(count):
            publisher.publish(Float64(data=float(i)))
            ignored.publish(Float64(data=-1.0))
        all_acked(publisher)
        recorder.send_signal(sig)
        status, out, err = finish(recorder)
    assert status == 0, err
    files = bag_files(tmp_path / "bag")
    assert len(files) >= 2, "max_file_size_bytes should have rotated the files"
    assert all(is_finalized(f) and f.stat().st_size <= 65536 for f in files)
    with AnyReader([tmp_path / "bag"]) as reader:
        assert [c.topic for c in reader.connections] == ["/probe/value"]
        values = [reader.deserialize(raw, c.msgtype).data for c, _, raw in reader.messages()]
    assert values == [float(i) for i in range(count)]
    assert f"{count} msgs" in out


def test_sigkill_loses_nothing_flushed(tmp_path):
    from std_msgs.msg import Float64

    domain, bag, count = reserve_domain_id(), tmp_path / "killed", 400
    with probe_node(domain) as node:
        recorder = start_node("recorder", ["-p", f"output:={bag}", "-p", "topics:=[/probe/value]",
                                           "-p", "flush_period_s:=0.2"], domain)
        publisher = node.create_publisher(Float64, "/probe/value", reliable())
        wait_for(publisher.get_subscription_count, 20, "the recorder to subscribe", recorder)
        for i in range(count):
            publisher.publish(Float64(data=float(i)))
        all_acked(publisher)
        file = wait_for(lambda: bag_files(bag)[0] if bag.exists() and list(bag.glob("*.mcap")) else None, 10,
                        "the MCAP file")
        wait_for(lambda: sum(1 for _ in recover_messages(file)) == count, 10, "a periodic flush", recorder)
        recorder.kill()
        finish(recorder)
    assert recorder.returncode == -signal.SIGKILL
    assert not is_finalized(file)
    values = [JAZZY.deserialize_cdr(m.data, "std_msgs/msg/Float64").data for m in recover_messages(file)]
    assert values == [float(i) for i in range(count)]


def test_bad_parameters_exit_with_one_line(tmp_path):
    (tmp_path / "taken").mkdir()
    (tmp_path / "taken" / "file").write_text("")
    cases = {
        "flush_period_s": ["-p", "flush_period_s:=-1.0"],
        "compression": ["-p", "compression:=gzip"],
        "qos_depth": ["-p", "qos_depth:=many"],
        "output": ["-p", f"output:={tmp_path / 'taken'}"],
        "hull.ship_file": ["-p", "hull.ship_file:=no_such_ship.yaml"],
        "max_file_size_bytes": ["-p", "max_file_size_bytes:=100"],
        "log_time": ["-p", "log_time:=publish"],
    }
    output = {name: [] if name == "output" else ["-p", f"output:={tmp_path / name}"] for name in cases}
    domain = reserve_domain_id()
    processes = {name: start_node("recorder", args + output[name], domain) for name, args in cases.items()}
    for name, process in processes.items():
        status, _, err = finish(process)
        line = assert_one_line_error(status, err, "recorder")
        assert f"'{name}'" in line, line


def test_use_sim_time_stamps_messages_with_the_ros_clock(tmp_path):
    from rosgraph_msgs.msg import Clock
    from std_msgs.msg import Float64

    domain, bag = reserve_domain_id(), tmp_path / "sim"
    ticks = []
    with probe_node(domain) as node:
        recorder = start_node("recorder", ["-p", f"output:={bag}", "-p", "topics:=[/probe/value]",
                                           "-p", "use_sim_time:=true"], domain)
        clock = node.create_publisher(Clock, "/clock", 10)
        value = node.create_publisher(Float64, "/probe/value", reliable())

        def tick() -> None:  # sim time runs from 1000 s, 10 ms per tick
            message = Clock()
            message.clock.sec, message.clock.nanosec = divmod(1_000_000_000_000 + 10_000_000 * len(ticks),
                                                              1_000_000_000)
            clock.publish(message)
            ticks.append(message.clock.sec * 1_000_000_000 + message.clock.nanosec)

        wait_for(lambda: clock.get_subscription_count() and value.get_subscription_count(), 20,
                 "the recorder to subscribe to /clock and /probe/value", recorder)
        node.create_timer(0.01, tick)
        wait_for(lambda: len(ticks) >= 10, 10, "ten clock ticks")
        all_acked(clock)  # the recorder holds a clock before the values come (a loaded machine delays it)
        for i in range(20):
            value.publish(Float64(data=float(i)))
        all_acked(value)
        recorder.send_signal(signal.SIGINT)
        status, out, err = finish(recorder)
        last_tick = ticks[-1]
    assert status == 0, err
    times = [m.log_time_ns for m in recover_messages(bag_files(bag)[0])]
    assert len(times) == 20 and times == sorted(times), (out, err)
    assert all(1_000_000_000_000 <= t <= last_tick for t in times), (times[0], last_tick)


def test_log_time_header_logs_header_stamps_and_the_latest_clock(tmp_path):
    """log_time header: a stamped message at its header stamp, the others at the latest /clock published before
    them, /clock at its own time, /tf at the pose's stamp; /clock subscribed at start-up and recorded though
    ``topics`` does not list it. Before the first clock, a message without a header gets its receive time."""
    import time

    from geometry_msgs.msg import PoseStamped
    from rosgraph_msgs.msg import Clock
    from std_msgs.msg import Float64

    domain, bag, count = reserve_domain_id(), tmp_path / "sim", 300
    with probe_node(domain) as node:
        recorder = start_node("recorder", ["-p", f"output:={bag}", "-p", "topics:=[/probe/value, /probe/pose]",
                                           "-p", "tf.source_topics:=[/probe/pose]", "-p", "log_time:=header",
                                           "-p", "marker.enabled:=false"], domain)
        # The clock is subscribed at start-up, before any publisher of it exists (so that a publisher waiting for
        # its subscribers cannot start before the recorder takes its clock).
        wait_for(lambda: node.count_subscribers("/clock") >= 1, 20, "the recorder's early /clock subscription",
                 recorder)
        clock = node.create_publisher(Clock, "/clock", reliable())
        value = node.create_publisher(Float64, "/probe/value", reliable())
        pose = node.create_publisher(PoseStamped, "/probe/pose", reliable())
        wait_for(lambda: clock.get_subscription_count() and value.get_subscription_count()
                 and pose.get_subscription_count(), 20, "the recorder to subscribe", recorder)
        before_ns = time.time_ns()
        value.publish(Float64(data=-1.0))  # before any clock
        after_ns = time.time_ns()
        # Published as fast as possible: the recorder takes its queues in batches, topic by topic, so a message is
        # often taken after several later clock ticks. Sim time runs from 1000 s, 10 ms a tick; the poses carry
        # stamps of their own, 5 s ahead of the clock.
        for i in range(count):
            tick = Clock()
            tick.clock.sec, tick.clock.nanosec = divmod(1_000_000_000_000 + 10_000_000 * i, 1_000_000_000)
            clock.publish(tick)
            value.publish(Float64(data=float(i)))
            stamped = PoseStamped()
            stamped.header.stamp.sec, stamped.header.stamp.nanosec = divmod(1_005_000_000_000 + 10_000_000 * i,
                                                                            1_000_000_000)
            stamped.header.frame_id = "odom"
            pose.publish(stamped)
        all_acked(clock, value, pose)
        recorder.send_signal(signal.SIGINT)
        status, out, err = finish(recorder)
    assert status == 0, err
    logged: dict[str, list[tuple[int, object]]] = {}
    for message in recover_messages(bag_files(bag)[0]):
        decoded = JAZZY.deserialize_cdr(message.data, message.channel.type_name)
        logged.setdefault(message.topic, []).append((message.log_time_ns, decoded))
    assert {topic: len(items) for topic, items in logged.items()} == {
        "/clock": count, "/probe/value": count + 1, "/probe/pose": count, "/tf": count}, out
    clock_ns = [1_000_000_000_000 + 10_000_000 * i for i in range(count)]
    assert [t for t, _ in logged["/clock"]] == [m.clock.sec * 1_000_000_000 + m.clock.nanosec
                                                for _, m in logged["/clock"]] == clock_ns
    (first_time, first), *values = logged["/probe/value"]
    assert first.data == -1.0 and before_ns <= first_time <= after_ns + 5_000_000_000
    assert [m.data for _, m in values] == [float(i) for i in range(count)]
    assert [t for t, _ in values] == clock_ns  # message i: published after tick i, before tick i + 1
    stamps = [m.header.stamp.sec * 1_000_000_000 + m.header.stamp.nanosec for _, m in logged["/probe/pose"]]
    assert [t for t, _ in logged["/probe/pose"]] == stamps == [c + 5_000_000_000 for c in clock_ns]
    assert [t for t, _ in logged["/tf"]] == stamps


def test_ros2_param_set_is_refused_while_it_records(tmp_path):
    """The recorder reads its parameters at start-up: a change while it runs is refused, and the value stays."""
    from ros_calls import get_parameters, set_parameter
    from ros_harness import NodeProcess, Probe

    domain = reserve_domain_id()
    probe = Probe(domain)
    try:
        probe.start(NodeProcess("ship_sim_ros.nodes.recorder", tmp_path, domain, None,
                                {"output": str(tmp_path / "bag")}))
        for name, value in (("output", str(tmp_path / "other")), ("flush_period_s", 0.5), ("compression", "none")):
            result = set_parameter(probe, "/recorder", name, value, timeout=60.0)
            assert not result.successful and f"read-only parameter: {name}" in result.reason, (name, result.reason)
        assert get_parameters(probe, "/recorder", ["flush_period_s", "compression"]) == {
            "flush_period_s": 1.0, "compression": "zstd"}
        assert probe.stop_all()["recorder"] == 0
    finally:
        probe.close()
