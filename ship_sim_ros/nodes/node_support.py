"""What every ship_sim_ros node shares: validated parameters, one-line errors, and signal-driven shutdown.

- :func:`declare_parameters` declares each parameter of a :class:`Param` table (types are checked here, not by
  rclpy, so that ``1`` is accepted for a float) and returns the values; a wrong type or range raises
  :class:`ParameterError` with a one-line message naming the parameter, the expectation and the value.
- :func:`run_node` is every node's ``main``: it creates the node, runs its set-up and then its loop (a
  :class:`NodeRun` holds the node, the arguments, the signals and an executor). ROS argument errors (a missing
  params file, a bad ``-p``) and a ``ValueError`` (:class:`ParameterError`) of the set-up print
  ``<program>: error: ...`` on stderr and exit with status 2, without a traceback (:func:`run_main`; the set-up's
  through :func:`.process_exit.exit_now`, without the middleware's teardown).
- :class:`ShutdownSignals` turns SIGINT and SIGTERM into a flag the node's spin loop polls, so the node can
  finish its work (the recorder closes its MCAP file) before exiting with status 0.
- Runtime changes (``ros2 param set``): a :class:`Param` with ``dynamic=True`` may change while the node runs;
  :func:`watch_parameters` validates each change with :func:`check_changes` (the same checks as at start-up) in an
  ``add_on_set_parameters_callback`` and applies the accepted ones in a post-set callback. A refused change
  answers ``SetParametersResult(successful=False, reason=...)`` with the one-line message. Every other parameter
  (every one, without ``declare_parameters(..., runtime_changes=True)``) is declared read-only, so rclpy refuses
  it ("Trying to set a read-only parameter: <name>.") and ``ros2 param describe`` shows it as such.
- Hot loops (the simulator's lockstep and pacing, the autopilot's answers): :class:`SubscriptionWaiter` waits on
  a few subscriptions directly (one rcl wait set, built once) and hands their messages to their callbacks, where
  the executor's ``spin_once`` rebuilds a wait set of every entity of the node (services, parameter services,
  each publisher's QoS events) at each call, about half a millisecond of Python.
  :class:`ship_sim_ros.runtime.pacing.ServiceSlot` tells when the executor is due again for the rest (services,
  parameters), and :func:`freeze_startup_garbage` moves the objects of the imports and the model build out of the
  garbage collector's sight, so that no full collection walks them in the loop (pauses of tens of milliseconds).
"""

from __future__ import annotations

import gc
import math
import re
import signal
import sys
import time
from collections.abc import Callable, Sequence
from contextlib import ExitStack
from dataclasses import dataclass
from types import FrameType
from typing import Any, TypeVar

from .process_exit import exit_now

__all__ = ["Param", "ParameterError", "ShutdownSignals", "SubscriptionWaiter", "check_changes",
           "declare_parameters", "freeze_startup_garbage", "NodeRun", "run_main", "run_node", "warn_unknown_parameters",
           "watch_parameters"]

Prepared = TypeVar("Prepared")

# Parameters rclpy declares on every node.
BUILTIN_PARAMETERS = frozenset({"use_sim_time", "start_type_description_service"})


class ParameterError(ValueError):
    """A parameter value the node cannot use; the message is one line."""


@dataclass(frozen=True)
class Param:
    """A node parameter: name, kind (``float``, ``int``, ``bool``, ``str``, ``str_list``), default, meaning.

    ``minimum`` (inclusive), ``exclusive_minimum`` and ``maximum`` (inclusive) bound numbers; ``choices``
    restricts strings. ``dynamic``: the node takes a new value while it runs (:func:`watch_parameters`).
    """

    name: str
    kind: str
    default: Any
    description: str
    minimum: float | None = None
    exclusive_minimum: float | None = None
    choices: tuple[str, ...] | None = None
    maximum: float | None = None
    dynamic: bool = False

    def expectation(self) -> str:
        """What a valid value is, in words."""
        words = {"float": "a number", "int": "an integer", "bool": "true or false", "str": "a string",
                 "str_list": "a list of strings"}[self.kind]
        if self.exclusive_minimum is not None:
            words += f" > {self.exclusive_minimum:g}"
        elif self.minimum is not None:
            words += f" >= {self.minimum:g}"
        if self.maximum is not None:
            words += (" and" if self.exclusive_minimum is not None or self.minimum is not None else "")
            words += f" <= {self.maximum:g}"
        if self.choices:
            words = "one of " + ", ".join(self.choices)
        return words

    def coerce(self, value: Any) -> Any:
        """The value in this parameter's kind; ParameterError if it does not fit."""
        if value is None:
            value = self.default
        fail = ParameterError(f"parameter '{self.name}': expected {self.expectation()}, got {value!r}")
        if self.kind == "float":
            if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
                raise fail
            value = float(value)
        elif self.kind == "int":
            if isinstance(value, bool) or not isinstance(value, int):
                raise fail
        elif self.kind == "bool":
            if not isinstance(value, bool):
                raise fail
        elif self.kind == "str":
            if not isinstance(value, str):
                raise fail
            if self.choices and value not in self.choices:
                raise fail
        elif self.kind == "str_list":
            if isinstance(value, str) or not isinstance(value, Sequence) or not all(isinstance(v, str) for v in value):
                raise fail
            value = [v for v in value if v != ""]
        if self.exclusive_minimum is not None and not value > self.exclusive_minimum:
            raise fail
        if self.minimum is not None and not value >= self.minimum:
            raise fail
        if self.maximum is not None and not value <= self.maximum:
            raise fail
        return value


def declare_parameters(node: Any, params: Sequence[Param], runtime_changes: bool = False) -> dict[str, Any]:
    """Declare ``params`` on an rclpy node (dynamically typed) and return their checked values by name.

    ``runtime_changes``: the node watches its ``dynamic`` parameters (:func:`watch_parameters`). Every other
    parameter (all of them without ``runtime_changes``: the recorder, the player, the bridge) is declared
    read-only, so that a change while the node runs is refused instead of silently doing nothing.
    """
    from rcl_interfaces.msg import ParameterDescriptor

    values: dict[str, Any] = {}
    for param in params:
        description = f"{param.description} ({param.expectation()})"
        read_only = not (runtime_changes and param.dynamic)
        description += "; read-only: set at start-up" if read_only else "; changes at runtime"
        descriptor = ParameterDescriptor(description=description, dynamic_typing=True, read_only=read_only)
        default = None if param.kind == "str_list" and not param.default else param.default
        declared = node.declare_parameter(param.name, default, descriptor)
        values[param.name] = param.coerce(declared.value)
    return values


def check_changes(params: Sequence[Param], changes: Sequence[tuple[str, Any]]) -> dict[str, Any]:
    """The checked new values of ``changes`` (name, value; ``None`` = unset) to parameters of ``params``.

    Names that are not in ``params`` are left to others (``use_sim_time`` is rclpy's) and not returned. Raises
    :class:`ParameterError` (one line: the parameter, what is expected, what was given) for a value that does not
    fit, an unset, or a parameter that is not ``dynamic``.
    """
    table = {param.name: param for param in params}
    values: dict[str, Any] = {}
    for name, value in changes:
        param = table.get(name)
        if param is None:
            continue
        if not param.dynamic:
            raise ParameterError(f"parameter '{name}' cannot change while the node runs (it is read at start-up); "
                                 "restart the node to change it")
        if value is None:
            raise ParameterError(f"parameter '{name}': expected {param.expectation()}, got no value (it cannot be "
                                 "unset)")
        values[name] = param.coerce(value)
    return values


def watch_parameters(node: Any, params: Sequence[Param], apply: Callable[[dict[str, Any]], None]) -> None:
    """Take runtime changes of the ``dynamic`` parameters of ``params`` on an rclpy node.

    Each ``set_parameters`` request (``ros2 param set``, rqt, another node) is validated by :func:`check_changes`
    in an on-set callback; a refusal answers ``successful=False`` with the one-line reason (and is logged). Once
    rclpy has stored the accepted values, ``apply`` gets them, checked and converted (``1`` -> ``1.0``), by name.
    """
    from rcl_interfaces.msg import SetParametersResult

    log = node.get_logger()

    def changes(parameters: Sequence[Any]) -> list[tuple[str, Any]]:
        return [(p.name, p.value) for p in parameters]

    def validate(parameters: Sequence[Any]) -> Any:
        try:
            check_changes(params, changes(parameters))
        except ParameterError as error:
            reason = _one_line(error)
            log.warning(f"refused a parameter change: {reason}")
            return SetParametersResult(successful=False, reason=reason)
        return SetParametersResult(successful=True)

    def applied(parameters: Sequence[Any]) -> None:
        values = check_changes(params, changes(parameters))
        if values:
            apply(values)

    node.add_on_set_parameters_callback(validate)
    node.add_post_set_parameters_callback(applied)


def warn_unknown_parameters(node: Any, params: Sequence[Param]) -> list[str]:
    """Warn about overrides (from a params file or ``-p``) that name no parameter of this node; returns them."""
    overrides = getattr(node, "_parameter_overrides", {}) or {}
    known = {p.name for p in params} | BUILTIN_PARAMETERS
    unknown = sorted(name for name in overrides if name not in known and not name.startswith("qos_overrides."))
    if unknown:
        node.get_logger().warning(
            f"ignoring unknown parameters: {', '.join(unknown)} (known: {', '.join(sorted(p.name for p in params))})")
    return unknown


class ShutdownSignals:
    """Installs SIGINT and SIGTERM handlers that only set :attr:`requested`; :meth:`restore` puts back the old."""

    def __init__(self) -> None:
        self.requested = False
        self.signal_name = ""
        self._previous = {sig: signal.signal(sig, self._handle) for sig in (signal.SIGINT, signal.SIGTERM)}

    def _handle(self, signum: int, frame: FrameType | None) -> None:
        self.requested = True
        self.signal_name = signal.Signals(signum).name

    def restore(self) -> None:
        """Reinstall the handlers that were there before."""
        for sig, handler in self._previous.items():
            signal.signal(sig, handler)


class SubscriptionWaiter:
    """Wait on ``subscriptions`` of a node directly and call their callbacks, without the executor.

    The callbacks get what the executor would pass them (the message, and the message info when they take it),
    so messages may be taken here or by the executor, whichever comes first.
    """

    def __init__(self, context: Any, subscriptions: Sequence[Any]) -> None:
        from rclpy.impl.implementation_singleton import rclpy_implementation
        from rclpy.subscription import Subscription

        self.context = context
        self.subscriptions = list(subscriptions)
        self._with_info = [s._callback_type is Subscription.CallbackType.WithMessageInfo for s in self.subscriptions]
        with context.handle:
            self.wait_set = rclpy_implementation.WaitSet(len(self.subscriptions), 0, 0, 0, 0, 0, context.handle)

    def take(self) -> int:
        """Every message waiting now, each handed to its subscription's callback; returns how many."""
        count = 0
        for sub, with_info in zip(self.subscriptions, self._with_info):
            while True:
                with sub.handle:
                    taken = sub.handle.take_message(sub.msg_type, sub.raw)
                if taken is None:
                    break
                if with_info:
                    sub.callback(taken[0], taken[1])
                else:
                    sub.callback(taken[0])
                count += 1
        return count

    def wait(self, timeout_s: float) -> bool:
        """Block until a message is waiting on one of the subscriptions, or ``timeout_s``; True if one is."""
        return bool(self.wait_ready(timeout_s))

    def wait_ready(self, timeout_s: float) -> list[Any]:
        """Block until a message is waiting on one of the subscriptions, or ``timeout_s``; the ones with messages
        waiting (none after a timeout)."""
        if not self.subscriptions:  # rcl refuses to wait on an empty wait set
            time.sleep(max(0.0, timeout_s))
            return []
        with ExitStack() as stack:
            stack.enter_context(self.context.handle)
            for sub in self.subscriptions:
                stack.enter_context(sub.handle)
            self.wait_set.clear_entities()
            for sub in self.subscriptions:
                self.wait_set.add_subscription(sub.handle)
            self.wait_set.wait(max(0, int(timeout_s * 1e9)))
            ready = set(self.wait_set.get_ready_entities("subscription"))
            return [sub for sub in self.subscriptions if sub.handle.pointer in ready]


def freeze_startup_garbage() -> None:
    """Collect once, then keep every object alive now (imports, the model) out of later collections."""
    gc.collect()
    gc.freeze()


def _one_line(text: str) -> str:
    text = re.sub(r", at [^,]*\.(c|cpp):\d+", "", str(text))
    return " ".join(text.split())


def run_main(program: str, body: Callable[[list[str]], int], argv: Sequence[str] | None = None) -> int:
    """Run a node's ``body(args)`` (``args``: the command line without ROS arguments) inside ``rclpy.init``.

    Errors in the ROS arguments and :class:`ParameterError` print one line on stderr and return 2. ``rclpy``'s
    own SIGINT handling is turned off: the body installs :class:`ShutdownSignals`.
    """
    import rclpy
    from rclpy.signals import SignalHandlerOptions
    from rclpy.utilities import remove_ros_args

    argv = list(sys.argv if argv is None else argv)
    try:
        rclpy.init(args=argv, signal_handler_options=SignalHandlerOptions.NO)
    except Exception as error:  # noqa: BLE001 - RCLError and friends: report in one line
        print(f"{program}: error: bad ROS arguments: {_one_line(error)}", file=sys.stderr)
        return 2
    try:
        return body(remove_ros_args(args=argv)[1:])
    except ParameterError as error:
        print(f"{program}: error: {_one_line(error)}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        return 130
    except BrokenPipeError:  # stdout closed by the reader (e.g. piped into head)
        return 1
    finally:
        if rclpy.ok():
            rclpy.shutdown()


class NodeRun:
    """One node process: the rclpy node, its command-line arguments (without the ROS arguments), the shutdown
    signals, and (created on first use) a single-threaded executor with the node."""

    def __init__(self, node: Any, args: list[str], signals: ShutdownSignals) -> None:
        self.node = node
        self.args = args
        self.signals = signals
        self._executor: Any = None

    @property
    def executor(self) -> Any:
        """A SingleThreadedExecutor that spins the node."""
        if self._executor is None:
            from rclpy.executors import SingleThreadedExecutor

            self._executor = SingleThreadedExecutor()
            self._executor.add_node(self.node)
        return self._executor

    def spin_until_stopped(self, slice_s: float = 0.05) -> None:
        """Take callbacks until SIGINT or SIGTERM (looked at every ``slice_s``)."""
        while not self.signals.requested:
            self.executor.spin_once(timeout_sec=slice_s)


def run_node(program: str, argv: Sequence[str] | None, setup: Callable[[NodeRun], Prepared],
             spin: Callable[[NodeRun, Prepared], int]) -> int:
    """A node's console script: ``setup(run)`` reads the parameters and builds the node's parts, ``spin(run,
    prepared)`` runs it until a signal; returns ``spin``'s exit status.

    A ``ValueError`` (:class:`ParameterError`, a model's own check) from ``setup`` prints one line and exits at once
    with status 2 (:func:`.process_exit.exit_now`: nothing has been published, and the middleware's teardown right
    after the node's creation can crash); a :class:`ParameterError` from ``spin`` returns 2 (:func:`run_main`). The
    signal handlers are restored and the node destroyed on the way out.
    """

    def body(args: list[str]) -> int:
        import rclpy

        signals = ShutdownSignals()
        node = rclpy.create_node(program)
        try:
            run = NodeRun(node, args, signals)
            try:
                prepared = setup(run)
            except ValueError as error:
                exit_now(program, error)
            return spin(run, prepared)
        finally:
            signals.restore()
            node.destroy_node()

    return run_main(program, body, argv)
