"""Helpers for the node tests: node processes over real DDS and an in-test probe node that waits on conditions.

Every test gets its own ROS domain id (:func:`ros_test_support.reserve_domain_id`, unique on this machine) and
discovery limited to this machine; node processes get stdin from /dev/null. Nothing here sleeps for a fixed time:
:meth:`Probe.wait_for` spins the probe's executor until a condition holds or a timeout expires (then the test fails
with the processes' output).
"""

from __future__ import annotations

import os
import shutil
import signal
import subprocess
import sys
import time
from collections.abc import Callable, Iterable
from pathlib import Path
from typing import Any

import pytest
from ros_test_support import ros_environment

ROOT = Path(__file__).resolve().parent.parent
DATA = Path(__file__).resolve().parent / "data"


def ros_arguments(namespace: str | None = None, params: dict[str, Any] | None = None,
                  params_file: Path | None = None) -> list[str]:
    """``--ros-args`` for a namespace, a params file and ``-p name:=value`` overrides."""
    args = ["--ros-args"]
    if namespace:
        args += ["-r", f"__ns:={namespace}"]
    if params_file is not None:
        args += ["--params-file", str(params_file)]
    for name, value in (params or {}).items():
        if isinstance(value, bool):
            text = "true" if value else "false"
        elif isinstance(value, (list, tuple)):
            text = "[" + ",".join(str(v) for v in value) + "]"
        else:
            text = repr(value) if isinstance(value, float) else str(value)
        args += ["-p", f"{name}:={text}"]
    return args


DIE_WITH_PARENT = ["setpriv", "--pdeathsig", "TERM", "--"] if shutil.which("setpriv") else []
"""Run node processes under this, so that none outlives a test process that crashed or was killed."""


class NodeProcess:
    """A node started as ``python -m module`` or ``python script`` in its own process; output goes to a file."""

    def __init__(self, target: str, log_dir: Path, domain_id: int, namespace: str | None = None,
                 params: dict[str, Any] | None = None, extra: Iterable[str] = (), name: str | None = None) -> None:
        self.name = name or target.rsplit(".", 1)[-1].rsplit("/", 1)[-1]
        self.log_path = Path(log_dir) / f"{self.name}.log"
        command = [*DIE_WITH_PARENT, sys.executable, *([target] if target.endswith(".py") else ["-m", target])]
        command += [*extra, *ros_arguments(namespace, params)]
        self.command = command
        self._log = open(self.log_path, "wb")
        self.process = subprocess.Popen(command, stdin=subprocess.DEVNULL, stdout=self._log, stderr=subprocess.STDOUT,
                                        cwd=ROOT, env=ros_environment(domain_id))

    def output(self) -> str:
        """Everything the process printed so far (it writes the file directly)."""
        return self.log_path.read_text(errors="replace")

    def running(self) -> bool:
        return self.process.poll() is None

    def stop(self, timeout: float = 10.0) -> int:
        """SIGINT, then wait; SIGKILL after ``timeout``. Returns the exit status."""
        if self.process.poll() is None:
            self.process.send_signal(signal.SIGINT)
            try:
                self.process.wait(timeout)
            except subprocess.TimeoutExpired:
                self.process.kill()
                self.process.wait()
        self._log.close()
        return self.process.returncode


def run_to_exit(target: str, domain_id: int, params: dict[str, Any] | None = None, extra: Iterable[str] = (),
                timeout: float = 30.0) -> subprocess.CompletedProcess:
    """Run a node that is expected to exit by itself (bad parameters); its output captured."""
    command = [sys.executable, "-m", target, *extra, *ros_arguments(None, params)]
    return subprocess.run(command, stdin=subprocess.DEVNULL, capture_output=True, text=True, timeout=timeout, cwd=ROOT,
                          env=ros_environment(domain_id))


class Probe:
    """An rclpy node in the test process, on its own context and domain: subscribe, publish, wait for conditions."""

    def __init__(self, domain_id: int, namespace: str = "/", name: str = "test_probe") -> None:
        import rclpy
        from rclpy.context import Context
        from rclpy.executors import SingleThreadedExecutor

        self.domain_id = domain_id
        os.environ["ROS_AUTOMATIC_DISCOVERY_RANGE"] = "LOCALHOST"
        self.context = Context()
        rclpy.init(context=self.context, domain_id=domain_id, args=[])
        self.node = rclpy.create_node(name, namespace=namespace, context=self.context)
        self.executor = SingleThreadedExecutor(context=self.context)
        self.executor.add_node(self.node)
        self.processes: list[NodeProcess] = []
        self.received: dict[str, list] = {}

    def subscribe(self, topic: str, msg_type: Any, depth: int = 1000) -> list:
        """Reliable subscription; returns the list that every message of ``topic`` is appended to."""
        from rclpy.qos import QoSProfile, ReliabilityPolicy

        messages = self.received.setdefault(topic, [])
        self.node.create_subscription(msg_type, topic, messages.append,
                                      QoSProfile(depth=depth, reliability=ReliabilityPolicy.RELIABLE))
        return messages

    def publisher(self, topic: str, msg_type: Any) -> Any:
        from rclpy.qos import QoSProfile, ReliabilityPolicy

        return self.node.create_publisher(msg_type, topic, QoSProfile(depth=100,
                                                                      reliability=ReliabilityPolicy.RELIABLE))

    def start(self, process: NodeProcess) -> NodeProcess:
        self.processes.append(process)
        return process

    def wait_for(self, condition: Callable[[], bool], timeout: float, what: str,
                 others: Iterable[Probe] = ()) -> None:
        """Spin (this probe and ``others``) until ``condition()``; on timeout, or when a node process exits
        early, fail with the node logs."""
        others = list(others)
        end = time.monotonic() + timeout
        while not condition():
            dead = [p for probe in (self, *others) for p in probe.processes if not p.running()]
            if dead:
                self._fail(f"{what}: {dead[0].name} exited with status {dead[0].process.returncode}", others)
            if time.monotonic() > end:
                self._fail(f"timed out after {timeout:g} s waiting for {what}", others)
            self.executor.spin_once(timeout_sec=0.0 if others else 0.02)
            for probe in others:
                probe.executor.spin_once(timeout_sec=0.0)

    def _fail(self, message: str, others: Iterable[Probe] = ()) -> None:
        """Fail with the logs of this probe's node processes and those of ``others``, and what each received."""
        probes = [self, *others]
        logs = "\n".join(f"--- {p.name} (domain {probe.domain_id}) ---\n{p.output()[-3000:]}"
                         for probe in probes for p in probe.processes)
        received = "; ".join(f"domain {probe.domain_id}: " + ", ".join(f"{topic} {len(messages)}"
                                                                       for topic, messages in probe.received.items())
                             for probe in probes)
        pytest.fail(f"{message}\nreceived: {received}\n{logs}")

    def stop_all(self) -> dict[str, int]:
        """Stop every node process (SIGINT, then SIGKILL after a timeout); exit status by name."""
        return {p.name: p.stop() for p in self.processes}

    def close(self) -> None:
        self.stop_all()
        self.node.destroy_node()
        self.executor.shutdown()
        self.context.shutdown()


def stamp_seconds(stamp: Any) -> float:
    return stamp.sec + stamp.nanosec * 1e-9


def stamp_ns(stamp: Any) -> int:
    return stamp.sec * 1_000_000_000 + stamp.nanosec
