"""``ship-sim demo``: simulator, autopilot and recorder as three processes, then a summary and a plot of the log.

A small launcher (ROS 2 launch is not installed here): it starts the nodes in a private namespace and
``ROS_DOMAIN_ID`` with discovery limited to this machine, runs the scenario (default: config/scenarios/default.yaml)
in lockstep as fast as the closed loop allows, and stops when ``--duration`` seconds of sim time have been
published. The closed loop runs at the autopilot's rate, the scenario's ``control.rate_hz`` (default 10 Hz): one
exchange of state (``odom``, ``heading``, ``/clock``) and command per control period, the physics sub-stepped at the
scenario's time step in between with the command held, as the offline ``ship-sim run`` does; so the run is
reproducible, equal to the offline one, and faster than real time. The other topics go out at their own rates in sim
time (config/simulator.yaml: ``viewer_rate_hz`` for pose, twist, rudder angle and waves, from which the recorder
composes /tf; ``diagnostics_rate_hz`` for the wrenches). Then it stops the nodes (SIGINT, wait; SIGTERM, then
SIGKILL on timeout), simulator and autopilot first and the recorder last, so that the recorder finalizes its MCAP
file.

The log runs on sim time: the simulator publishes ``/clock`` and the recorder, with ``log_time: header``, logs each
message at its header stamp (the latest /clock for messages without one, the Float64 topics), so Foxglove's
timeline, its 3D panel (/tf, stamped like the poses) and its plots agree, from 0 to ``--duration`` s. The log has
every topic of the simulator from its first state (the simulator waits for the recorder, see :class:`_ClockMonitor`)
but the live view's markers.

The summary is read back from the MCAP file (:func:`ship_sim_ros.recording.reader.iter_messages`, messages
deserialized with rclpy): maximum roll, mean and maximum heading error, maximum rudder angle; and a PNG time series
(roll, heading error, rudder angle, wave elevation at G) is written to ``--out``.
"""

from __future__ import annotations

import argparse
import fcntl
import json
import math
import os
import random
import signal
import subprocess
import sys
import tempfile
import time
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from ..io.scenario import Scenario

__all__ = ["DemoError", "DemoSummary", "build_parser", "main", "run_demo", "summarize_log", "write_plot"]

PROGRAM = "ship-sim demo"
NODE_MODULES = {"recorder": "ship_sim_ros.nodes.recorder", "autopilot": "ship_sim_ros.nodes.autopilot",
                "simulator": "ship_sim_ros.nodes.simulator", "foxglove_bridge": "ship_sim_ros.nodes.foxglove_bridge"}
DEMO_DOMAIN_IDS = range(90, 102)
"""Private domain ids for the demo (the tests use 1-85, the benchmarks 86-89; ROS recommends 0-101). A demo holds a
lock on its id (a file in the temporary folder), so that two demos on one machine never share a domain, and with it
/clock."""
DOMAIN_LOCKS = Path(tempfile.gettempdir()) / "ship_sim_ros_demo_domains"
CLOCK_TOPIC = "/clock"
"""The simulator's clock, recorded (the log's times for messages without a header) and watched by the demo."""
MONITOR_NODE = "demo_monitor"
"""The name of the demo's watch on the run (see _ClockMonitor), a node in the demo's process."""
START_GATE = ["*@recorder", f"{CLOCK_TOPIC}@recorder", f"{CLOCK_TOPIC}@{MONITOR_NODE}"]
"""The simulator's ``wait_for_subscribers`` in the demo: the recorder on every topic the simulator publishes, and
the recorder and the monitor on the clock, each by name, so that a live viewer subscribed first cannot stand in for
them."""
MONITOR_POLL_S = 0.05
"""How often the demo's monitor looks at the clock [s] (it keeps the latest ten)."""
RECORDER_BATCH = True
"""The recorder runs under Linux's SCHED_BATCH policy: woken by each message (each DDS delivery wakes its reader
thread), a normal process preempts the simulator at once, and on two cores the closed loop paid a context switch per
message; a batch process does not preempt on wake-up (sched(7)) and takes its messages when a core is free (it logs
them at their header stamps, so its latency changes nothing in the log)."""
STARTUP_TIMEOUT_S = 60.0
STOP_TIMEOUT_S = 15.0


def _batch_policy() -> None:
    """SCHED_BATCH for this process and the threads it starts (no privilege needed; a no-op where unknown)."""
    if hasattr(os, "SCHED_BATCH"):
        os.sched_setscheduler(0, os.SCHED_BATCH, os.sched_param(0))


class DemoError(RuntimeError):
    """The demo could not complete: a node failed, or the run did not progress."""


@dataclass
class DemoSummary:
    """What the demo reports, from the MCAP log."""

    mcap: list[str]
    states: int
    sim_duration_s: float
    max_roll_deg: float
    mean_heading_error_deg: float
    max_heading_error_deg: float
    max_rudder_deg: float
    wall_time_s: float = 0.0
    plot: str = ""
    series: dict[str, list[float]] = field(default_factory=dict, repr=False)

    def as_dict(self) -> dict[str, Any]:
        out = dict(self.__dict__)
        out.pop("series")
        return out


def _message_class(type_name: str) -> Any:
    import importlib

    package, kind, name = type_name.split("/")
    return getattr(importlib.import_module(f"{package}.{kind}"), name)


def _wrap(angle: float) -> float:
    return (angle + math.pi) % (2.0 * math.pi) - math.pi


def summarize_log(bag: str | Path, heading_setpoint: float | None = None) -> DemoSummary:
    """Roll, heading error and rudder angle from a log of the simulator's topics (any namespace).

    Roll and heading come from ``pose`` (stamped with sim time); the heading error is against ``heading_setpoint``
    [rad] (None: the first recorded heading). The rudder angle (std_msgs/Float64, no stamp) is paired with the
    poses in order when there are as many, else timed by the log time.
    """
    from rclpy.serialization import deserialize_message

    from ..recording.reader import bag_files, iter_messages

    series: dict[str, list[tuple[float, float]]] = {"roll": [], "heading": [], "rudder": [], "elevation": []}
    classes: dict[str, Any] = {}
    for message in iter_messages(bag):
        leaf = message.topic.rsplit("/", 2)
        name = "/".join(leaf[-2:]) if len(leaf) >= 2 and leaf[-2] in ("rudder", "wave") else leaf[-1]
        if name not in ("pose", "rudder/angle", "wave/elevation"):
            continue
        cls = classes.setdefault(message.channel.type_name, _message_class(message.channel.type_name))
        msg = deserialize_message(message.data, cls)
        if name == "pose":
            q = msg.pose.orientation
            t = msg.header.stamp.sec + msg.header.stamp.nanosec * 1e-9
            series["roll"].append((t, math.atan2(2 * (q.w * q.x + q.y * q.z), 1 - 2 * (q.x * q.x + q.y * q.y))))
            series["heading"].append((t, math.atan2(2 * (q.w * q.z + q.x * q.y), 1 - 2 * (q.y * q.y + q.z * q.z))))
        else:
            series["rudder" if name == "rudder/angle" else "elevation"].append((message.log_time_ns * 1e-9, msg.data))
    if not series["roll"]:
        raise DemoError(f"{bag}: no pose messages in the log")
    pose_times = [t for t, _ in series["roll"]]
    for key in ("rudder", "elevation"):
        if len(series[key]) == len(pose_times):
            series[key] = [(t, v) for t, (_, v) in zip(pose_times, series[key])]
    reference = series["heading"][0][1] if heading_setpoint is None else heading_setpoint
    errors = [abs(_wrap(h - reference)) for _, h in series["heading"]]
    rudder = [abs(v) for _, v in series["rudder"]]
    return DemoSummary(
        mcap=[str(f) for f in bag_files(bag)], states=len(pose_times), sim_duration_s=pose_times[-1] - pose_times[0],
        max_roll_deg=math.degrees(max(abs(v) for _, v in series["roll"])),
        mean_heading_error_deg=math.degrees(sum(errors) / len(errors)),
        max_heading_error_deg=math.degrees(max(errors)), max_rudder_deg=math.degrees(max(rudder, default=0.0)),
        series={"time_s": pose_times, "roll_deg": [math.degrees(v) for _, v in series["roll"]],
                "heading_error_deg": [math.degrees(_wrap(h - reference)) for _, h in series["heading"]],
                "rudder_time_s": [t for t, _ in series["rudder"]],
                "rudder_deg": [math.degrees(v) for _, v in series["rudder"]],
                "elevation_time_s": [t for t, _ in series["elevation"]],
                "elevation_m": [v for _, v in series["elevation"]]})


def write_plot(summary: DemoSummary, path: str | Path, title: str) -> Path:
    """A PNG time series of roll, heading error, rudder angle and wave elevation at G (matplotlib, Agg)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    s = summary.series
    panels = [("roll [deg]", s["time_s"], s["roll_deg"]),
              ("heading error [deg]", s["time_s"], s["heading_error_deg"]),
              ("rudder angle [deg]\n(+ = starboard)", s["rudder_time_s"], s["rudder_deg"]),
              ("wave at G [m]", s["elevation_time_s"], s["elevation_m"])]
    figure, axes = plt.subplots(len(panels), 1, sharex=True, figsize=(10, 9))
    for axis, (label, times, values) in zip(axes, panels):
        axis.plot(times, values, linewidth=1.0)
        axis.set_ylabel(label)
        axis.grid(True, alpha=0.4)
    axes[-1].set_xlabel("sim time [s]")
    figure.suptitle(title)
    figure.tight_layout()
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    figure.savefig(path, dpi=110)
    plt.close(figure)
    return path


class _Nodes:
    """The node processes of one demo run, each with a log file in the output folder."""

    def __init__(self, out: Path, env: dict[str, str]) -> None:
        self.out = out
        self.env = env
        self.processes: dict[str, subprocess.Popen] = {}
        self.logs: dict[str, Any] = {}

    def start(self, name: str, ros_args: list[str], batch: bool = False) -> None:
        """Start node ``name``; ``batch``: under the SCHED_BATCH policy (see :data:`BATCH_NODES`)."""
        log = open(self.out / f"{name}.log", "wb")
        self.logs[name] = log
        self.processes[name] = subprocess.Popen([sys.executable, "-m", NODE_MODULES[name], "--ros-args", *ros_args],
                                                stdout=log, stderr=subprocess.STDOUT, env=self.env,
                                                preexec_fn=_batch_policy if batch else None)

    def failed(self) -> str | None:
        for name, process in self.processes.items():
            if process.poll() is not None:
                return f"{name} exited with status {process.returncode} (see {self.out / (name + '.log')})"
        return None

    def stop(self, name: str) -> int | None:
        """SIGINT and wait; then SIGTERM and wait; then SIGKILL."""
        process = self.processes.get(name)
        if process is None:
            return None
        for sig in (signal.SIGINT, signal.SIGTERM, signal.SIGKILL):
            if process.poll() is not None:
                break
            process.send_signal(sig)
            try:
                process.wait(STOP_TIMEOUT_S if sig != signal.SIGKILL else None)
            except subprocess.TimeoutExpired:
                continue
        self.logs[name].close()
        return process.returncode

    def stop_all(self) -> dict[str, int | None]:
        return {name: self.stop(name) for name in ("simulator", "autopilot", "foxglove_bridge", "recorder")
                if name in self.processes}

    def tail(self, name: str, lines: int = 12) -> str:
        path = self.out / f"{name}.log"
        return "\n".join(path.read_text(errors="replace").splitlines()[-lines:]) if path.exists() else ""


class _ClockMonitor:
    """The demo's watch on the run: an rclpy node in this process, on the simulator's ``/clock``.

    It is created before the nodes start, and the simulator holds its first step until the ROS graph shows the
    monitor's clock subscription and the recorder's subscriptions on the clock and on every topic the simulator
    publishes, by node name (:data:`START_GATE`), and they are matched. So the monitor and the recorder see every
    step, however late discovery finds them, and whatever else subscribes first (the Foxglove bridge of a live
    view). (Discovery between processes that start together can take more than 3 s, the participants'
    announcement period; a run in lockstep is over in about a second, so a monitor the simulator did not wait for
    could miss all of it.)
    """

    def __init__(self, domain_id: int, namespace: str, discovery_range: str) -> None:
        import rclpy
        from rclpy.context import Context

        os.environ["ROS_AUTOMATIC_DISCOVERY_RANGE"] = discovery_range
        self.context = Context()
        rclpy.init(context=self.context, domain_id=domain_id, args=[])
        try:
            self.node = rclpy.create_node(MONITOR_NODE, namespace=namespace, context=self.context)
            self.sim_time = -1.0
            self.subscribe()
        except BaseException:
            self.context.try_shutdown()
            raise

    def subscribe(self) -> None:
        """Subscribe to the clock (reliable, as the simulator publishes it)."""
        from rclpy.qos import QoSProfile, ReliabilityPolicy
        from rosgraph_msgs.msg import Clock

        reliable = QoSProfile(depth=10, reliability=ReliabilityPolicy.RELIABLE)
        self.clock = self.node.create_subscription(Clock, CLOCK_TOPIC, self._on_clock, reliable)

    def _on_clock(self, msg: Any) -> None:
        self.sim_time = max(self.sim_time, msg.clock.sec + msg.clock.nanosec * 1e-9)

    def wait_for_sim_time(self, duration: float, nodes: _Nodes, timeout: float) -> None:
        """Wait until the clock reaches ``duration``; DemoError if a node exits or ``timeout`` s pass first."""
        from ..nodes.node_support import SubscriptionWaiter

        clocks = SubscriptionWaiter(self.context, [self.clock])
        end = time.monotonic() + timeout
        while self.sim_time < duration - 1e-6:
            failure = nodes.failed()
            if failure:
                raise DemoError(failure)
            if time.monotonic() > end:
                raise DemoError(f"the simulation reached only t = {max(self.sim_time, 0.0):.2f} s of {duration:g} s "
                                f"in {timeout:g} s of wall time")
            # The clocks that came meanwhile, taken at a few hertz: a turn of the executor for each of them (a
            # step each) took more CPU than the recorder, on the cores that the closed loop runs on.
            time.sleep(MONITOR_POLL_S)
            clocks.take()

    def close(self) -> None:
        self.node.destroy_node()
        self.context.try_shutdown()


def _ship_file_of(scenario: Scenario) -> Path:
    """The ship file a (validated) scenario names, as :func:`ship_sim_ros.io.scenario.load_scenario` resolved it
    (for the recorder's hull marker)."""
    from ..io.config import load_yaml, resolve_config_path

    return resolve_config_path(load_yaml(scenario.source).string("ship"), scenario.source).resolve()


def _reserve_domain_id() -> tuple[int, Any]:
    """A random one of :data:`DEMO_DOMAIN_IDS` that no other demo on this machine holds, and its held lock file.

    When every id is held, a random one without a lock (None)."""
    DOMAIN_LOCKS.mkdir(exist_ok=True)
    for domain_id in random.sample(DEMO_DOMAIN_IDS, len(DEMO_DOMAIN_IDS)):
        handle = open(DOMAIN_LOCKS / f"{domain_id}.lock", "ab")  # noqa: SIM115 - held for the run, closed after it
        try:
            fcntl.flock(handle, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            handle.close()
            continue
        return domain_id, handle
    return random.choice(DEMO_DOMAIN_IDS), None


def run_demo(scenario: str | Path, duration: float, out: str | Path, domain_id: int | None = None,
             foxglove_port: int | None = None) -> DemoSummary:
    """Run the three nodes for ``duration`` s of sim time; return the summary of the recorded log."""
    lock = None
    if domain_id is None:
        domain_id, lock = _reserve_domain_id()
    try:
        return _run_demo(scenario, duration, out, domain_id, foxglove_port)
    finally:
        if lock is not None:
            lock.close()


def _run_demo(scenario: str | Path, duration: float, out: str | Path, domain_id: int,
              foxglove_port: int | None = None) -> DemoSummary:
    from ..io.config import package_config_dir, resolve_config_path
    from ..io.scenario import load_scenario

    scenario_path = resolve_config_path(str(scenario))
    loaded = load_scenario(scenario_path)  # one-line ConfigError before anything starts
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    bag = out / "demo_bag"
    if bag.exists():
        raise DemoError(f"{bag} exists already: remove it or choose another --out")
    namespace = f"/ship_sim_demo_{os.getpid()}"
    env = dict(os.environ, ROS_DOMAIN_ID=str(domain_id), ROS_AUTOMATIC_DISCOVERY_RANGE="LOCALHOST",
               PYTHONUNBUFFERED="1")
    package_root = str(Path(__file__).resolve().parents[2])
    env["PYTHONPATH"] = os.pathsep.join(p for p in (package_root, env.get("PYTHONPATH", "")) if p)
    config = package_config_dir()
    dt = loaded.time_step
    common = ["-r", f"__ns:={namespace}"]
    nodes = _Nodes(out, env)
    started = time.monotonic()
    monitor = _ClockMonitor(domain_id, namespace, env["ROS_AUTOMATIC_DISCOVERY_RANGE"])
    try:
        # The recorder logs in sim time from the messages themselves (log_time header: header stamps, else the
        # latest /clock), not with use_sim_time, whose discovery would wait for a clock that the simulator only
        # publishes once the recorder has subscribed. It leaves out the live view's markers (large and redrawn).
        recorder_args = [*common, "--params-file", str(config / "recorder.yaml"), "-p", f"output:={bag}",
                         "-p", "log_time:=header", "-p", "exclude_topics:=[visual/hull, visual/waves]"]
        recorder_args += ["-p", f"hull.ship_file:={_ship_file_of(loaded)}", "-p", "tf.source_topics:=[pose]"]
        nodes.start("recorder", recorder_args, batch=RECORDER_BATCH)
        control = loaded.control  # the scenario's autopilot gains, rate and set-point (defaults: the thesis's)
        control_period = control.steps_per_command(dt) * dt
        autopilot_args = [*common, "--params-file", str(config / "autopilot.yaml"), "-p", "respond_to_state:=true",
                          "-p", f"rate_hz:={1.0 / control_period!r}", "-p", f"c1:={control.c1!r}",
                          "-p", f"c2_s:={control.c2!r}", "-p", f"ci_per_s:={control.ci!r}"]
        if loaded.ship.manoeuvring is not None:  # saturate where the steering gear does, as the offline autopilot
            autopilot_args += ["-p", f"max_rudder_deg:={math.degrees(loaded.ship.manoeuvring.max_rudder_angle)!r}"]
        if control.heading_setpoint is not None:
            autopilot_args += ["-p", f"heading_setpoint_deg:={math.degrees(control.heading_setpoint)!r}"]
        nodes.start("autopilot", autopilot_args)
        if foxglove_port is not None:  # live view (foxglove_bridge.py): the lockstep run paced in real time
            nodes.start("foxglove_bridge", [*common, "-p", f"port:={foxglove_port}"])
            print(f"{PROGRAM}: Foxglove: connect to ws://localhost:{foxglove_port}", file=sys.stderr, flush=True)
        nodes.start("simulator", [*common, "--params-file", str(config / "simulator.yaml"),
                                  "-p", f"scenario:={scenario_path}", "-p", f"dt:={dt!r}",
                                  "-p", f"mode:={'fast' if foxglove_port is None else 'realtime'}",
                                  "-p", f"visual_rate_hz:={0.0 if foxglove_port is None else 2.0}",
                                  "-p", "lockstep:=true", "-p", f"control_period_s:={control_period!r}",
                                  "-p", "publish_clock:=true",
                                  "-p", f"duration_s:={duration!r}",
                                  "-p", f"wait_for_subscribers:={START_GATE!r}"])
        monitor.wait_for_sim_time(duration, nodes, STARTUP_TIMEOUT_S + 5.0 * duration)
    except BaseException:
        nodes.stop_all()
        raise
    finally:
        monitor.close()
    statuses = nodes.stop_all()
    wall = time.monotonic() - started
    bad = {name: status for name, status in statuses.items() if status != 0}
    if bad:
        raise DemoError(f"nodes exited with {bad}; recorder log:\n{nodes.tail('recorder')}")
    summary = summarize_log(bag, loaded.control.heading_setpoint)
    summary.wall_time_s = wall
    title = (f"{loaded.ship.name}, {loaded.model}, {loaded.sea.kind} sea: {summary.sim_duration_s:.0f} s of sim time "
             f"in {wall:.0f} s")
    summary.plot = str(write_plot(summary, out / "demo_timeseries.png", title))
    return summary


def build_parser() -> argparse.ArgumentParser:
    """The options of ``ship-sim demo`` (also used by the ``demo`` subparser of the ``ship-sim`` CLI)."""
    parser = argparse.ArgumentParser(prog=PROGRAM, description=__doc__.splitlines()[0])
    add_arguments(parser)
    return parser


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Add the demo's options to ``parser``."""
    parser.add_argument("--duration", type=float, default=120.0, help="sim time to run [s] (default 120)")
    parser.add_argument("--out", default="out/demo", help="output folder: the bag, node logs and the plot")
    parser.add_argument("--scenario", default="scenarios/default.yaml", help="scenario file (default: the default "
                        "scenario, config/scenarios/default.yaml)")
    parser.add_argument("--domain-id", type=int, default=None,
                        help="ROS_DOMAIN_ID (default: a random one of 90-101 that no other demo holds; the "
                        "namespace is private too)")
    parser.add_argument("--json", action="store_true", help="print the summary as JSON")
    parser.add_argument("--foxglove", type=int, nargs="?", const=8765, default=None, metavar="PORT",
                        help="serve the run live on the Foxglove WebSocket protocol at ws://localhost:PORT "
                        "(default 8765; foxglove_bridge.py), paced in real time (still lockstep)")


def run_from_args(args: argparse.Namespace) -> int:
    """Run the demo for parsed arguments; prints the summary; returns the exit status."""
    from ..io.config import ConfigError

    if not (args.duration > 0 and math.isfinite(args.duration)):
        print(f"{PROGRAM}: error: --duration: expected a positive number of seconds, found {args.duration}",
              file=sys.stderr)
        return 2
    if args.foxglove is not None and not 1 <= args.foxglove <= 65535:
        print(f"{PROGRAM}: error: --foxglove: expected a TCP port from 1 to 65535, found {args.foxglove}",
              file=sys.stderr)
        return 2
    try:
        summary = run_demo(args.scenario, args.duration, args.out, args.domain_id, args.foxglove)
    except ConfigError as error:
        print(f"{PROGRAM}: error: {error}", file=sys.stderr)
        return 2
    except DemoError as error:
        print(f"{PROGRAM}: error: {error}", file=sys.stderr)
        return 1
    if args.json:
        print(json.dumps(summary.as_dict(), indent=2))
    else:
        print(f"MCAP: {', '.join(summary.mcap)}")
        print(f"  {summary.states} states, {summary.sim_duration_s:.1f} s of sim time in {summary.wall_time_s:.1f} s "
              f"of wall time ({summary.sim_duration_s / max(summary.wall_time_s, 1e-9):.1f}x real time)")
        print(f"  max roll            {summary.max_roll_deg:8.2f} deg")
        print(f"  heading error       mean {summary.mean_heading_error_deg:.2f} deg, max "
              f"{summary.max_heading_error_deg:.2f} deg")
        print(f"  max rudder angle    {summary.max_rudder_deg:8.2f} deg")
        print(f"  plot: {summary.plot}")
    return 0


def main(argv: Sequence[str] | None = None) -> int:
    """``ship-sim demo [--duration S] [--out DIR]``; returns the exit status."""
    return run_from_args(build_parser().parse_args(argv))


if __name__ == "__main__":
    sys.exit(main())
