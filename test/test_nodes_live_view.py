"""The simulator's live view (visual/hull, visual/waves markers) and the Foxglove WebSocket bridge.

The bridge test is a Foxglove WebSocket client (websockets, subprotocol foxglove.websocket.v1 or its current name
foxglove.sdk.v1): it reads serverInfo
and advertise, subscribes, and decodes the binary message-data frames (opcode 0x01, subscription id uint32 LE,
timestamp uint64 LE, CDR payload) with rclpy. Waits are bounded and on conditions; ports are free ones on localhost.
"""

from __future__ import annotations

import asyncio
import json
import math
import socket
import struct
import time
from pathlib import Path

import numpy as np
import pytest
from ros_test_support import assert_one_line_error, finish, reserve_domain_id, start_node, stop_started_processes

from ship_sim_ros.nodes.live_view import elevation_colors, grid_triangles, wave_grid

ROOT = Path(__file__).resolve().parents[1]
BARGE = ROOT / "test" / "data" / "nodes_barge_5dof.yaml"
SUBPROTOCOLS = ("foxglove.websocket.v1", "foxglove.sdk.v1")
"""The protocol's original name and its current one: foxglove-sdk 0.30 accepts only foxglove.sdk.v1 (same
messages and binary frames); a client offers both, as the Foxglove app does."""


@pytest.fixture(autouse=True)
def _cleanup():
    yield
    stop_started_processes()


def test_wave_grid_is_snapped_square_around_centre():
    gx, gy = wave_grid(101.3, -47.9, 200.0, 41)
    assert gx.shape == gy.shape == (41, 41)
    spacing = 200.0 / 40
    assert np.allclose(np.diff(gx[:, 0]), spacing) and np.allclose(np.diff(gy[0]), spacing)
    assert abs(gx.mean() - 101.3) <= spacing and abs(gy.mean() + 47.9) <= spacing
    assert np.allclose(gx / spacing, np.round(gx / spacing))  # whole cells: the grid does not swim
    tri = grid_triangles(41).reshape(-1, 3)
    assert tri.shape == (2 * 40 * 40, 3) and tri.max() == 41 * 41 - 1
    points = np.stack([gx.ravel(), gy.ravel()], axis=1)[tri]
    a, b, c = points[:, 0], points[:, 1], points[:, 2]
    cross = (b - a)[:, 0] * (c - a)[:, 1] - (b - a)[:, 1] * (c - a)[:, 0]
    assert np.all(cross > 0)  # counter-clockwise from above: normals up
    colors = elevation_colors(np.array([-5.0, 0.0, 5.0]), 1.0)
    assert colors.shape == (3, 4) and np.all((colors >= 0) & (colors <= 1))
    assert colors[0, 2] < colors[1, 2] < colors[2, 2]


def test_wave_marker_vertices_lie_on_the_incident_wave_surface():
    """The wave marker as sent (its serialized bytes, decoded by rclpy): every vertex on the scenario's incident
    wave at the marker's time, coloured by its elevation, two triangles a cell; the stamp is the state's."""
    pytest.importorskip("visualization_msgs")
    from ship_sim_ros.io.scenario import load_scenario
    from ship_sim_ros.nodes.live_view import LiveView
    from ship_sim_ros.simulation import build_simulation

    class Publisher:
        def __init__(self) -> None:
            self.sent: list = []

        def get_subscription_count(self) -> int:
            return 1

        def publish(self, message) -> None:
            self.sent.append(message)

    class Node:
        def create_publisher(self, *_args) -> Publisher:
            return Publisher()

    run = build_simulation(load_scenario(BARGE))
    view = LiveView(Node(), {"visual_rate_hz": 2.0, "visual_wave_size_m": 60.0, "visual_wave_resolution": 9,
                             "body_frame_id": "base_link", "world_frame_id": "odom"}, run)
    sim = run.simulation
    for _ in range(3):
        sim.step()
    view.publish(sim)
    marker = view.waves_message()
    assert view.pub_waves.sent and bytes(view.pub_waves.sent[-1]) == bytes(view.waves_cdr)
    t = float(sim.t)
    assert marker.header.stamp.sec * 1e9 + marker.header.stamp.nanosec == round(t * 1e9)
    assert marker.header.frame_id == "odom" and len(marker.points) == len(marker.colors) == 6 * 8 * 8
    gx, gy = wave_grid(float(sim.state[0]), float(sim.state[1]), 60.0, 9)
    zeta = np.asarray(run.waves.elevation(gx, gy, t))
    xyz = np.array([[q.x, q.y, q.z] for q in marker.points])
    expected = np.stack([gx.ravel(), gy.ravel(), zeta.ravel()], axis=1)[grid_triangles(9)]
    assert np.array_equal(xyz, expected)
    assert np.ptp(xyz[:, 2]) > 0.01  # a regular sea: the surface is not flat
    rgba = np.array([[c.r, c.g, c.b, c.a] for c in marker.colors])
    colours = elevation_colors(zeta, max(0.1, float(np.abs(zeta).max()))).reshape(-1, 4)[grid_triangles(9)]
    assert np.allclose(rgba, colours, atol=1e-6)


@pytest.mark.parametrize("name, value", [("visual_rate_hz", "-1.0"), ("visual_wave_resolution", "1"),
                                         ("visual_wave_size_m", "nan")])
def test_bad_visual_parameter_is_one_line_status_2(name, value):
    process = start_node("simulator", ["-p", f"scenario:={BARGE}", "-p", f"{name}:={value}"], reserve_domain_id())
    status, _, err = finish(process, 60.0)
    line = assert_one_line_error(status, err, "simulator")
    assert f"parameter '{name}'" in line


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


async def _foxglove_client(port: int, wanted: tuple[str, ...], timeout: float, bridge) -> dict[str, list]:
    """Connect, subscribe to ``wanted`` topics, return {topic: [(timestamp_ns, payload, wall time), ...]} once
    each has two messages (or fail after ``timeout``)."""
    import websockets

    deadline = time.monotonic() + timeout
    while True:  # the bridge process listens once started: retry the connection until then
        try:
            ws = await websockets.connect(f"ws://127.0.0.1:{port}", subprotocols=list(SUBPROTOCOLS),
                                          max_size=None, open_timeout=5)
            break
        except OSError:
            assert bridge.poll() is None, bridge.communicate()
            assert time.monotonic() < deadline, "bridge never listened"
            await asyncio.sleep(0.1)
    async with ws:
        assert ws.subprotocol in SUBPROTOCOLS
        channels: dict[str, dict] = {}
        by_sub: dict[int, str] = {}
        got: dict[str, list] = {topic: [] for topic in wanted}
        server_info = False
        while time.monotonic() < deadline:
            try:
                frame = await asyncio.wait_for(ws.recv(), timeout=max(0.1, deadline - time.monotonic()))
            except asyncio.TimeoutError:
                break
            if isinstance(frame, str):
                message = json.loads(frame)
                if message["op"] == "serverInfo":
                    server_info = True
                elif message["op"] == "advertise":
                    subscriptions = []
                    for channel in message["channels"]:
                        channels[channel["topic"]] = channel
                        if channel["topic"] in wanted and channel["topic"] not in by_sub.values():
                            sub_id = len(by_sub) + 1
                            by_sub[sub_id] = channel["topic"]
                            subscriptions.append({"id": sub_id, "channelId": channel["id"]})
                    if subscriptions:
                        await ws.send(json.dumps({"op": "subscribe", "subscriptions": subscriptions}))
                continue
            assert frame[0] == 0x01, frame[:1]
            sub_id, timestamp = struct.unpack_from("<IQ", frame, 1)
            got[by_sub[sub_id]].append((timestamp, bytes(frame[13:]), time.monotonic()))
            if all(len(v) >= 2 for v in got.values()):
                break
        assert server_info, "no serverInfo"
        for topic in wanted:
            assert topic in channels, f"{topic} not advertised: {sorted(channels)}"
            assert channels[topic]["encoding"] == "cdr" and channels[topic]["schemaEncoding"] == "ros2msg"
        return {"channels": channels, **got}


def test_bridge_forwards_markers_pose_and_tf_over_foxglove_websocket(tmp_path):
    from geometry_msgs.msg import PoseStamped
    from nav_msgs.msg import Odometry
    from rclpy.serialization import deserialize_message
    from std_msgs.msg import Float64
    from visualization_msgs.msg import Marker

    domain = reserve_domain_id()
    port = _free_port()
    ns = ["-r", "__ns:=/live"]
    bridge = start_node("foxglove_bridge", [*ns, "-p", f"port:={port}"], domain)
    simulator = start_node("simulator", [*ns, "-p", f"scenario:={BARGE}", "-p", "mode:=rtf",
                                         "-p", "real_time_factor:=2.0", "-p", "publish_rate_hz:=10.0",
                                         "-p", "visual_rate_hz:=2.0", "-p", "visual_wave_resolution:=20",
                                         "-p", "duration_s:=600.0", "-p", "wait_for_subscribers:=[odom]"], domain)
    wanted = ("/odom", "/pose", "/rudder/angle", "/visual/hull", "/visual/waves", "/tf")
    got = asyncio.run(_foxglove_client(port, wanted, 120.0, bridge))
    assert simulator.poll() is None and bridge.poll() is None
    for topic in wanted:
        assert len(got[topic]) >= 2, f"{topic}: {len(got[topic])} messages; {({t: len(got[t]) for t in wanted})}"

    # A pose and its roll; the data frame's timestamp is the sim-time stamp.
    stamp, data, _ = got["/odom"][-1]
    odom = deserialize_message(data, Odometry)
    assert stamp == odom.header.stamp.sec * 1_000_000_000 + odom.header.stamp.nanosec
    assert odom.header.frame_id == "odom" and odom.child_frame_id == "base_link"
    q = odom.pose.pose.orientation
    roll = math.atan2(2 * (q.w * q.x + q.y * q.z), 1 - 2 * (q.x * q.x + q.y * q.y))
    assert math.isfinite(roll) and abs(roll) < 0.5
    assert deserialize_message(got["/pose"][-1][1], PoseStamped).header.frame_id == "odom"
    assert math.isfinite(deserialize_message(got["/rudder/angle"][-1][1], Float64).data)

    hull = deserialize_message(got["/visual/hull"][-1][1], Marker)
    assert hull.type == Marker.TRIANGLE_LIST and hull.header.frame_id == "base_link" and hull.frame_locked
    assert len(hull.points) > 300 and len(hull.points) % 3 == 0
    waves = deserialize_message(got["/visual/waves"][-1][1], Marker)
    assert waves.type == Marker.TRIANGLE_LIST and waves.header.frame_id == "odom"
    assert len(waves.points) == 6 * 19 * 19 == len(waves.colors)
    z = np.array([p.z for p in waves.points])
    assert np.all(np.isfinite(z)) and np.ptp(z) > 0.01  # a regular sea: the surface is not flat
    xs = np.array([p.x for p in waves.points])
    assert abs(0.5 * (xs.min() + xs.max()) - odom.pose.pose.position.x) < 2 * np.ptp(xs) / 19 + 1.0
    # Markers every 0.5 s of sim time: consecutive stamps 0.5 s apart.
    stamps = [deserialize_message(d, Marker).header.stamp for _, d, _ in got["/visual/waves"]]
    times = [s.sec + s.nanosec * 1e-9 for s in stamps]
    assert all(abs((b - a) - 0.5) < 1e-6 for a, b in zip(times, times[1:])), times
    hull_stamps = [deserialize_message(d, Marker).header.stamp for _, d, _ in got["/visual/hull"]]
    hull_times = [s.sec + s.nanosec * 1e-9 for s in hull_stamps]
    assert all(abs((b - a) - 0.5) < 1e-6 for a, b in zip(hull_times, hull_times[1:])), hull_times
    assert [ts for ts, _, _ in got["/visual/hull"]] == [round(t * 1e9) for t in hull_times]
    assert len(got["/tf"][-1][1]) > 40  # the TFMessage composed from odom

    simulator.send_signal(2)
    bridge.send_signal(2)
    assert finish(simulator, 30.0)[0] == 0
    status, out, err = finish(bridge, 30.0)
    assert status == 0, err
    assert "serving" in out and "forwarded" in err, (out, err)


def test_demo_with_foxglove_serves_the_run_and_keeps_its_result(tmp_path):
    """``ship-sim demo --foxglove PORT``: a client sees odom and the wave marker while the run goes on (real time),
    and the lockstep run's summary is the same as the fast demo's without the bridge."""
    import subprocess
    import sys

    from nav_msgs.msg import Odometry
    from rclpy.serialization import deserialize_message
    from visualization_msgs.msg import Marker

    def demo(out: Path, *extra: str) -> subprocess.Popen:
        return subprocess.Popen([sys.executable, "-m", "ship_sim_ros.cli", "demo", "--duration", "4", "--out", str(out),
                                 "--scenario", str(BARGE), "--json", "--domain-id", str(reserve_domain_id()), *extra],
                                stdin=subprocess.DEVNULL, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                                cwd=ROOT)

    port = _free_port()
    live = demo(tmp_path / "live", "--foxglove", str(port))
    got = asyncio.run(_foxglove_client(port, ("/odom", "/visual/waves", "/visual/hull"), 120.0, live))
    odom = deserialize_message(got["/odom"][-1][1], Odometry)
    assert odom.header.frame_id == "odom"
    waves = deserialize_message(got["/visual/waves"][-1][1], Marker)
    assert waves.type == Marker.TRIANGLE_LIST and len(waves.points) == 6 * 39 * 39
    out, err = live.communicate(timeout=180)
    assert live.returncode == 0, err
    assert f"ws://localhost:{port}" in err
    fast = demo(tmp_path / "fast")
    fast_out, fast_err = fast.communicate(timeout=180)
    assert fast.returncode == 0, fast_err
    live_summary, fast_summary = json.loads(out), json.loads(fast_out)
    for key in ("states", "sim_duration_s", "max_roll_deg", "mean_heading_error_deg", "max_heading_error_deg",
                "max_rudder_deg"):
        assert live_summary[key] == fast_summary[key], key
    assert not (tmp_path / "live" / "foxglove_bridge.log").read_text().count("Traceback")


def test_foxglove_layout_shows_what_the_bridge_serves():
    from ship_sim_ros.nodes.foxglove_bridge import TF_TOPIC, TOPIC_TYPES
    from ship_sim_ros.nodes.live_view import HULL_TOPIC, WAVES_TOPIC

    layout = json.loads((ROOT / "config" / "foxglove" / "ship_sim_layout.json").read_text())
    panels = layout["configById"]
    (scene,) = [config for name, config in panels.items() if name.startswith("3D!")]
    for topic in (f"/{HULL_TOPIC}", f"/{WAVES_TOPIC}", TF_TOPIC):
        assert topic in scene["topics"], topic
    served = {f"/{name}" for name in TOPIC_TYPES}
    for name, config in panels.items():
        if name.startswith("Plot!"):
            for path in config["paths"]:
                assert path["value"].split(".")[0] in served, path["value"]
