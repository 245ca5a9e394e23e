"""``player``: replays an MCAP log (a recorder bag, a rosbag2 bag or a single .mcap) at its original timing.

Usage (defaults in config/player.yaml)::

    ros2 run ship_sim_ros player --ros-args --params-file config/player.yaml -p input:=out/run1 -p rate:=2.0
    ros2 run ship_sim_ros player out/run1/run1_0.mcap      # the input may also be given as the only argument

What it does:

- Publishes each message's serialized bytes, unchanged, on its recorded topic at
  ``start + (log_time - first_log_time) / rate``: it sleeps until about 2 ms before, then busy-waits, so each
  message leaves within a fraction of a millisecond of its due time. Reading and decompressing run in a
  background thread ahead of playback (:mod:`ship_sim_ros.recording.reader`).
- ``topics`` keeps only the listed topics (relative names resolve in the node's namespace; a log's topics
  are absolute, remap them with ``-r /old:=/new``); ``loop`` starts over at the end.
- Plays either kind of log the recorder writes (``log_time``): in ``receive`` time (wall clock) or in ``header``
  time (sim time: header stamps and /clock), or a rosbag2 bag; the pace is always the log time's.
- /clock from the log: a recorded /clock (rosgraph_msgs/msg/Clock) is replayed like any topic, as recorded. With
  ``publish_clock`` (default off) the player publishes its own /clock from the log time instead, at
  ``clock_frequency_hz`` and before each message, and the recorded /clock is not replayed: for a log in sim time
  that is the same sim time, finer grained; for a log in receive time it is the wall time of the recording.
  Nodes with ``use_sim_time`` then follow the replay either way.
- Each topic is offered the QoS its recorded publishers offered (``offered_qos_profiles``, rosbag2's rule: their
  common profile, otherwise reliable and volatile) with a history of ``qos_depth``. Topics whose message type
  cannot be imported, or that are not CDR, are skipped with a warning.
- ``wait_for_subscribers_s`` > 0 waits, up to that long, until every topic has a subscriber before starting.
- At the end waits up to ``ack_timeout_s`` for reliable subscribers to acknowledge every message, then (as on
  SIGINT/SIGTERM) prints the messages published per topic and the timing error, the
  lateness of each publication against its due time: p50, p99 and maximum. Exit status 0; a bad parameter
  or an unreadable log prints one line and exits with status 2.
"""

from __future__ import annotations

import gc
import os
import queue
import sys
import threading
import time
from collections import Counter
from collections.abc import Iterator, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from ..recording.cdr import CdrWriter
from ..recording.qos import adapt_offer_to_recorded_offers, parse_offered_qos
from ..recording.reader import ChannelInfo, LogError, LoggedMessage, iter_messages, read_channels
from .node_support import (
    NodeRun,
    Param,
    ParameterError,
    ShutdownSignals,
    declare_parameters,
    run_node,
    warn_unknown_parameters,
)
from .recorder import import_message_type

__all__ = ["PARAMETERS", "PlaybackStatistics", "main", "wait_until_ns"]

PROGRAM = "player"
CLOCK_TOPIC = "/clock"
BUSY_WAIT_NS = 2_000_000  # the last 2 ms before a due time are spent spinning, not sleeping
QUEUE_SIZE = 4096

PARAMETERS = (
    Param("input", "str", "", "log to play: a .mcap file or a bag folder"),
    Param("rate", "float", 1.0, "playback speed, as a multiple of the recorded timing", exclusive_minimum=0.0),
    Param("topics", "str_list", [], "topics to play; empty = all"),
    Param("loop", "bool", False, "start over at the end of the log"),
    Param("publish_clock", "bool", False, "publish /clock (rosgraph_msgs/msg/Clock) from the log time instead of "
          "replaying a recorded /clock"),
    Param("clock_frequency_hz", "float", 100.0, "how often /clock is published [Hz]", exclusive_minimum=0.0),
    Param("start_delay_s", "float", 0.0, "wait this long after creating the publishers [s]", minimum=0.0),
    Param("wait_for_subscribers_s", "float", 0.0,
          "wait up to this long for every topic to have a subscriber; 0 = do not wait [s]", minimum=0.0),
    Param("qos_depth", "int", 100, "history depth of the publishers [messages]", minimum=1),
    Param("ack_timeout_s", "float", 5.0,
          "at the end, wait up to this long for reliable subscribers to acknowledge everything [s]", minimum=0.0),
    Param("realtime_priority", "int", 0,
          "SCHED_FIFO priority (1-99) of the playing thread, for timing on a loaded machine; 0 = normal", minimum=0),
)


def wait_until_ns(target_ns: int, should_stop: Any = None) -> int:
    """Wait until ``time.monotonic_ns()`` reaches ``target_ns``: sleep, then spin the last 2 ms; returns now.

    ``should_stop`` (a callable) is polled during long sleeps; when it returns True the wait ends early.
    """
    while True:
        remaining = target_ns - time.monotonic_ns()
        if remaining <= 0:
            return time.monotonic_ns()
        if remaining > BUSY_WAIT_NS:
            time.sleep(min(remaining - BUSY_WAIT_NS, 100_000_000) / 1e9)
            if should_stop is not None and should_stop():
                return time.monotonic_ns()


@dataclass
class PlaybackStatistics:
    """Messages published per topic and the lateness of each publication [ns]."""

    published: Counter = field(default_factory=Counter)
    lateness_ns: list[int] = field(default_factory=list)
    loops: int = 0

    def percentile_ms(self, q: float) -> float:
        """The ``q`` quantile (0..1) of the lateness [ms] (nearest rank); 0 with no message."""
        if not self.lateness_ns:
            return 0.0
        ordered = sorted(self.lateness_ns)
        return ordered[min(len(ordered) - 1, max(0, round(q * (len(ordered) - 1))))] / 1e6

    def report(self) -> str:
        """The lines printed at exit."""
        lines = [f"{PROGRAM}: published {sum(self.published.values())} messages"
                 f"{f' in {self.loops} loops' if self.loops > 1 else ''}; timing error p50 "
                 f"{self.percentile_ms(0.5):.3f} ms, p99 {self.percentile_ms(0.99):.3f} ms, max "
                 f"{self.percentile_ms(1.0):.3f} ms"]
        lines += [f"  {topic}  {count} msgs" for topic, count in sorted(self.published.items())]
        return "\n".join(lines)


def qos_for(channel: ChannelInfo, depth: int, log: Any) -> Any:
    """The QoS to offer on a replayed topic (rosbag2's adaptation of the recorded offers)."""
    from rclpy.duration import Duration
    from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy

    try:
        offer = adapt_offer_to_recorded_offers(parse_offered_qos(channel.offered_qos_profiles))
    except ValueError as error:
        log.warning(f"{channel.topic}: unreadable offered_qos_profiles ({error}); offering reliable, volatile")
        offer = adapt_offer_to_recorded_offers([])
    profile = QoSProfile(
        history=HistoryPolicy.KEEP_LAST, depth=depth,
        reliability=ReliabilityPolicy.BEST_EFFORT if offer.reliability == 2 else ReliabilityPolicy.RELIABLE,
        durability=DurabilityPolicy.TRANSIENT_LOCAL if offer.durability == 1 else DurabilityPolicy.VOLATILE)
    infinite = 9_223_372_036_854_775_807
    if 0 < offer.deadline_ns < infinite:
        profile.deadline = Duration(nanoseconds=offer.deadline_ns)
    if 0 < offer.lifespan_ns < infinite:
        profile.lifespan = Duration(nanoseconds=offer.lifespan_ns)
    return profile


class Prefetcher:
    """Reads the log in a background thread into a bounded queue, so playback never waits on decompression."""

    _END = object()

    def __init__(self, path: Path, topics: list[str]) -> None:
        self._queue: queue.Queue = queue.Queue(maxsize=QUEUE_SIZE)
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, args=(path, topics), daemon=True, name="log-reader")
        self._thread.start()

    def _run(self, path: Path, topics: list[str]) -> None:
        try:
            for message in iter_messages(path, topics):
                while not self._stop.is_set():
                    try:
                        self._queue.put(message, timeout=0.1)
                        break
                    except queue.Full:
                        continue
                if self._stop.is_set():
                    return
            self._queue.put(self._END)
        except Exception as error:  # noqa: BLE001 - handed to the playing thread, reported there
            self._queue.put(error)

    def __iter__(self) -> Iterator[LoggedMessage]:
        while True:
            item = self._queue.get()
            if item is self._END:
                return
            if isinstance(item, Exception):
                raise LogError(f"reading the log failed: {item}")
            yield item

    def close(self) -> None:
        """Stop the reading thread."""
        self._stop.set()
        self._thread.join(timeout=1.0)


class Player:
    """Publishers for the playable channels of a log, and the timed playback loop."""

    def __init__(self, node: Any, settings: dict[str, Any], input_path: Path, signals: ShutdownSignals) -> None:
        self.node = node
        self.settings = settings
        self.input_path = input_path
        self.signals = signals
        self.log = node.get_logger()
        self.statistics = PlaybackStatistics()
        try:
            channels = read_channels(input_path)
        except LogError as error:
            raise ParameterError(f"parameter 'input': {error}") from None
        except Exception as error:  # noqa: BLE001 - any reading failure is the input's fault
            raise ParameterError(f"parameter 'input': {input_path} is not a readable MCAP log ({error})") from None
        try:
            wanted = {node.resolve_topic_name(t) for t in settings["topics"]}
        except Exception:  # noqa: BLE001 - rclpy raises its own validation errors
            raise ParameterError(f"parameter 'topics': {settings['topics']} holds an invalid topic name") from None
        if wanted and not wanted & set(channels):
            raise ParameterError(f"parameter 'topics': none of {sorted(wanted)} is in the log "
                                 f"(it has {', '.join(sorted(channels)) or 'no topics'})")
        self.publishers: dict[str, Any] = {}
        for topic, channel in sorted(channels.items()):
            if wanted and topic not in wanted:
                continue
            if topic == CLOCK_TOPIC and settings["publish_clock"]:
                self.log.warning(f"not replaying the recorded {CLOCK_TOPIC}: publish_clock is on")
                continue
            if channel.message_encoding != "cdr":
                self.log.warning(f"skipping {topic}: message encoding {channel.message_encoding!r} is not cdr")
                continue
            try:
                message_type = import_message_type(channel.type_name)
            except (ImportError, ValueError) as error:
                self.log.warning(f"skipping {topic}: cannot import {channel.type_name!r} ({error})")
                continue
            self.publishers[topic] = node.create_publisher(message_type, topic,
                                                           qos_for(channel, settings["qos_depth"], self.log))
        if not self.publishers:
            raise ParameterError(f"parameter 'input': no topic of {input_path} can be played")
        self.clock_publisher = None
        if settings["publish_clock"]:
            from rclpy.qos import QoSProfile
            from rosgraph_msgs.msg import Clock

            self.clock_publisher = node.create_publisher(Clock, CLOCK_TOPIC, QoSProfile(depth=10))
        self.clock_period_ns = int(1e9 / settings["clock_frequency_hz"])

    def wait_for_subscribers(self) -> None:
        """Wait up to ``wait_for_subscribers_s`` for every publisher to have a subscriber."""
        timeout = self.settings["wait_for_subscribers_s"]
        if timeout <= 0:
            return
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline and not self.signals.requested:
            missing = [t for t, p in self.publishers.items() if p.get_subscription_count() == 0]
            if not missing:
                return
            time.sleep(0.01)
        if not self.signals.requested:
            self.log.warning(f"starting without subscribers on: {', '.join(missing)}")

    def _publish_clock(self, log_time_ns: int) -> None:
        self.clock_publisher.publish(CdrWriter().time(log_time_ns).to_bytes())

    def play_once(self) -> bool:
        """Play the log once; False if stopped by a signal."""
        rate = self.settings["rate"]
        prefetcher = Prefetcher(self.input_path, sorted(self.publishers))
        stopped = lambda: self.signals.requested  # noqa: E731
        first_log = start = None
        next_clock = None
        try:
            for message in prefetcher:
                if first_log is None:
                    first_log, start = message.log_time_ns, time.monotonic_ns() + 1_000_000
                    next_clock = start
                due = start + int((message.log_time_ns - first_log) / rate)
                if self.clock_publisher is not None:
                    while next_clock < due and not self.signals.requested:
                        wait_until_ns(next_clock, stopped)
                        self._publish_clock(first_log + int((next_clock - start) * rate))
                        next_clock += self.clock_period_ns
                    if self.signals.requested:
                        return False
                now = wait_until_ns(due, stopped)
                if self.signals.requested:
                    return False
                if self.clock_publisher is not None:
                    self._publish_clock(message.log_time_ns)
                    now = time.monotonic_ns()
                self.publishers[message.topic].publish(message.data)
                self.statistics.lateness_ns.append(now - due)
                self.statistics.published[message.topic] += 1
        finally:
            prefetcher.close()
        self.statistics.loops += 1
        return True

    def _raise_priority(self) -> None:
        priority = self.settings["realtime_priority"]
        if priority <= 0:
            return
        if priority > 99:
            raise ParameterError(f"parameter 'realtime_priority': expected 0 to 99, got {priority}")
        try:
            os.sched_setscheduler(0, os.SCHED_FIFO, os.sched_param(priority))  # this thread only
        except (AttributeError, OSError) as error:
            self.log.warning(f"cannot use real-time priority {priority} ({error}); playing at normal priority")

    def play(self) -> None:
        """Play the log (over and over with ``loop``) until the end or a signal."""
        self._raise_priority()
        delay = self.settings["start_delay_s"]
        if delay > 0:
            wait_until_ns(time.monotonic_ns() + int(delay * 1e9), lambda: self.signals.requested)
        self.wait_for_subscribers()
        gc.collect()
        gc.freeze()  # what exists now is never collected: fewer and shorter collections while playing
        while not self.signals.requested and self.play_once() and self.settings["loop"]:
            pass
        if not self.signals.requested:
            self.wait_for_acknowledgements()

    def wait_for_acknowledgements(self) -> None:
        """Give reliable subscribers up to ``ack_timeout_s`` to receive everything before the publishers go."""
        from rclpy.duration import Duration

        deadline = time.monotonic() + self.settings["ack_timeout_s"]
        for topic, publisher in self.publishers.items():
            remaining = max(0.0, deadline - time.monotonic())
            if not publisher.wait_for_all_acked(Duration(nanoseconds=int(remaining * 1e9))):
                self.log.warning(f"{topic}: not every subscriber acknowledged every message")


def _setup(run: NodeRun) -> Player:
    args = run.args
    if len(args) > 1:
        raise ParameterError(f"unexpected arguments {' '.join(args[1:])!r} (parameters go after --ros-args)")
    settings = declare_parameters(run.node, PARAMETERS)
    warn_unknown_parameters(run.node, PARAMETERS)
    input_text = args[0] if args else settings["input"]
    if not input_text:
        raise ParameterError("parameter 'input': no log given (-p input:=FILE_OR_BAG, or the only argument)")
    input_path = Path(input_text).expanduser()
    if not input_path.exists():
        raise ParameterError(f"parameter 'input': no such file or folder {input_text!r}")
    sys.setswitchinterval(0.0002)  # hand the GIL back from the reading thread within 0.2 ms
    return Player(run.node, settings, input_path, run.signals)


def _spin(run: NodeRun, player: Player) -> int:
    try:
        player.play()
    except LogError as error:
        print(f"{PROGRAM}: error: {error}", file=sys.stderr)
        print(player.statistics.report(), flush=True)
        return 1
    print(player.statistics.report(), flush=True)
    return 0


def main(argv: Sequence[str] | None = None) -> int:
    """Console-script entry point: ``player [LOG] [--ros-args ...]``; returns the exit status."""
    return run_node(PROGRAM, argv, _setup, _spin)


if __name__ == "__main__":
    raise SystemExit(main())
