"""Helpers for the node tests: an isolated ROS environment, node processes, an in-test rclpy probe node.

Each test gets its own ``ROS_DOMAIN_ID`` (:func:`reserve_domain_id`: one that no other test run on this machine
holds) and ``ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST``, so tests, test files and test runs never see each other's
topics. Node processes start with stdin from /dev/null, as under cron, systemd, CI or ``pytest`` itself. Waiting
is always on a condition with a timeout, never a fixed sleep.
"""

from __future__ import annotations

import fcntl
import os
import subprocess
import sys
import tempfile
import threading
import time
from collections import deque
from collections.abc import Callable, Iterator, Sequence
from contextlib import contextmanager
from pathlib import Path
from typing import IO, Any

REPO = Path(__file__).resolve().parent.parent
_STARTED: list[subprocess.Popen] = []

DOMAIN_IDS = range(1, 86)
"""The ROS domain ids the node tests draw from: not 0 (everyone's default), nor the benchmarks' (86-89) and the
demo's own choice (90-101); ROS 2 recommends 0-101 on Linux."""
DOMAIN_LOCKS = Path(tempfile.gettempdir()) / "ship_sim_ros_test_domains"
"""One lock file per domain id: a test process holds ``flock`` on the ids it uses; the kernel drops the locks when
the process ends, however it ends."""
HELD_DOMAINS_MAX = 12
"""A test process holds at most this many ids; after that it reuses its own, oldest first (tests long finished,
their node processes stopped), so about seven test runs can share one machine."""
_held: deque[tuple[int, IO[bytes]]] = deque()


def _try_lock(domain_id: int) -> IO[bytes] | None:
    DOMAIN_LOCKS.mkdir(exist_ok=True)
    handle = open(DOMAIN_LOCKS / f"{domain_id}.lock", "ab")  # close-on-exec: node processes do not inherit it
    try:
        fcntl.flock(handle, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except BlockingIOError:
        handle.close()
        return None
    return handle


def reserve_domain_id() -> int:
    """A ROS domain id for one test, held by this process so that no other test run on this machine uses it.

    Each call gives an id no test has used before in this process while fewer than :data:`HELD_DOMAINS_MAX` are
    held, else the one this process has held longest. The search for a free id starts at an offset derived from
    the process id, so concurrent runs rarely contend for the same lock.
    """
    if len(_held) < HELD_DOMAINS_MAX:
        held = {domain_id for domain_id, _ in _held}
        count = len(DOMAIN_IDS)
        start = os.getpid() % count
        for k in range(count):
            domain_id = DOMAIN_IDS[(start + k) % count]
            if domain_id in held:
                continue
            handle = _try_lock(domain_id)
            if handle is not None:
                _held.append((domain_id, handle))
                return domain_id
    if not _held:
        raise RuntimeError(f"no free ROS domain id in {DOMAIN_IDS.start}-{DOMAIN_IDS.stop - 1}: other test runs hold "
                           f"them all (lock files in {DOMAIN_LOCKS})")
    _held.rotate(-1)  # the oldest goes to the back: it is the newest use now
    return _held[-1][0]


def ros_environment(domain_id: int) -> dict[str, str]:
    """The environment of a test's node processes: its own domain, localhost discovery, the repo importable."""
    env = dict(os.environ)
    env.update(ROS_DOMAIN_ID=str(domain_id), ROS_AUTOMATIC_DISCOVERY_RANGE="LOCALHOST", PYTHONUNBUFFERED="1",
               RCUTILS_COLORIZED_OUTPUT="0",
               PYTHONPATH=os.pathsep.join([str(REPO), env.get("PYTHONPATH", "")]).rstrip(os.pathsep))
    env.pop("ROS_LOCALHOST_ONLY", None)
    env.pop("ROS_STATIC_PEERS", None)
    return env


def start_node(module: str, ros_args: Sequence[str], domain_id: int, args: Sequence[str] = (),
               cwd: Path | None = None) -> subprocess.Popen:
    """Start ``python -m ship_sim_ros.nodes.<module> [args] --ros-args ...`` in its own process."""
    command = [sys.executable, "-m", f"ship_sim_ros.nodes.{module}", *args]
    if ros_args:
        command += ["--ros-args", *ros_args]
    process = subprocess.Popen(command, env=ros_environment(domain_id), cwd=cwd or REPO, stdin=subprocess.DEVNULL,
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    _STARTED.append(process)
    return process


def stop_started_processes() -> None:
    """Kill every node process a test started and left running (a failed test must not leave one behind)."""
    while _STARTED:
        process = _STARTED.pop()
        if process.poll() is None:
            process.kill()
            process.communicate()


def wait_for(condition: Callable[[], Any], timeout: float, what: str, process: subprocess.Popen | None = None) -> Any:
    """Poll ``condition`` until it returns something truthy; fail after ``timeout`` s or if ``process`` fails.

    A process that exits with status 0 is not a failure by itself: what it sent may still be on its way.
    """
    deadline = time.monotonic() + timeout
    while True:
        value = condition()
        if value:
            return value
        if process is not None and process.poll() not in (None, 0):
            out, err = process.communicate()
            raise AssertionError(f"process exited ({process.returncode}) while waiting for {what}:\n{out}\n{err}")
        if time.monotonic() > deadline:
            raise AssertionError(f"timed out after {timeout} s waiting for {what}")
        time.sleep(0.01)


def finish(process: subprocess.Popen, timeout: float = 15.0) -> tuple[int, str, str]:
    """Wait for a process to exit (kill it after ``timeout``); returns (status, stdout, stderr)."""
    try:
        out, err = process.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        process.kill()
        out, err = process.communicate()
        raise AssertionError(f"process did not exit within {timeout} s:\n{out}\n{err}") from None
    return process.returncode, out, err


@contextmanager
def probe_node(domain_id: int, name: str = "test_probe") -> Iterator[Any]:
    """An rclpy node in this test process, on its own context and domain, spun by a background thread."""
    os.environ["ROS_AUTOMATIC_DISCOVERY_RANGE"] = "LOCALHOST"
    import rclpy
    from rclpy.executors import SingleThreadedExecutor

    context = rclpy.Context()
    rclpy.init(context=context, domain_id=domain_id)
    node = rclpy.create_node(name, context=context)
    executor = SingleThreadedExecutor(context=context)
    executor.add_node(node)
    thread = threading.Thread(target=executor.spin, daemon=True)
    thread.start()
    try:
        yield node
    finally:
        executor.shutdown(timeout_sec=1.0)
        node.destroy_node()
        rclpy.shutdown(context=context)
        thread.join(timeout=2.0)


def assert_one_line_error(status: int, stderr: str, program: str) -> str:
    """A bad-parameter exit: status 2, one ``<program>: error:`` line, no traceback; returns that line."""
    assert status == 2, stderr
    assert "Traceback" not in stderr, stderr
    lines = [line for line in stderr.splitlines() if line.startswith(f"{program}: error:")]
    assert len(lines) == 1, stderr
    return lines[0]
