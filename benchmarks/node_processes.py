"""Node processes for the benchmark scripts: a private-domain environment, start with parameters, stop."""

from __future__ import annotations

import argparse
import math
import os
import signal
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def node_environment(domain_id: int) -> dict[str, str]:
    """This environment with ``ROS_DOMAIN_ID``, discovery on this machine, unbuffered output, the tree on the path."""
    env = dict(os.environ, ROS_DOMAIN_ID=str(domain_id), ROS_AUTOMATIC_DISCOVERY_RANGE="LOCALHOST",
               PYTHONUNBUFFERED="1")
    env["PYTHONPATH"] = os.pathsep.join(p for p in (str(ROOT), env.get("PYTHONPATH", "")) if p)
    return env


def start_node(module: str, params: dict[str, str], env: dict[str, str], log: Path,
               profile: Path | None = None) -> subprocess.Popen:
    """``python -m module --ros-args -p name:=value ...``, under cProfile to ``profile`` if given; output in ``log``."""
    args = [sys.executable, *(["-m", "cProfile", "-o", str(profile)] if profile else []), "-m", module, "--ros-args"]
    for name, value in params.items():
        args += ["-p", f"{name}:={value}"]
    return subprocess.Popen(args, stdout=open(log, "wb"), stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL,
                            env=env, cwd=ROOT)


def stop_node(process: subprocess.Popen) -> None:
    """SIGINT, then SIGKILL after 15 s."""
    if process.poll() is None:
        process.send_signal(signal.SIGINT)
        try:
            process.wait(15)
        except subprocess.TimeoutExpired:
            process.kill()
            process.wait()


def check_run_arguments(parser: argparse.ArgumentParser, args: argparse.Namespace) -> None:
    """One line and status 2 for a bad ``--duration`` (0 to 1e5 s), ``--domain-id`` (0 to 232) or ``--scenario``."""
    if not (math.isfinite(args.duration) and 0.0 < args.duration <= 1e5):
        parser.error(f"--duration: expected 0 to 1e5 s, found {args.duration}")
    if not 0 <= args.domain_id <= 232:
        parser.error(f"--domain-id: expected a ROS domain id from 0 to 232, found {args.domain_id}")
    if not Path(args.scenario).is_file():
        parser.error(f"--scenario: no such file: {args.scenario}")
