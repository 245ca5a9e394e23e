"""The simulator's start gate: before the first state, wait for the subscribers and the controller that must see it.

``wait_for_subscribers`` lists topics that need a subscriber first (``pose``; a glob such as ``*`` or ``wrench/*``
for every topic the simulator publishes in its namespace), or, as ``TOPIC@NODE``, that node's subscription (where
another node, such as a live viewer, subscribes to a topic too, only the named one is waited for: the recorder of
a log that must start at the first state). In lockstep a controller (a publisher of the rudder commands) must be
there too. Then every subscription the ROS graph shows on the simulator's topics must be matched by its publisher
(for at most :data:`MATCH_GRACE_S`, in case of incompatible QoS), so that the controller, a recorder or a test
probe that is already up sees the first state.
"""

from __future__ import annotations

import fnmatch
import time
from collections.abc import Sequence
from typing import Any

from .node_support import ParameterError, ShutdownSignals

__all__ = ["MATCH_GRACE_S", "expand_subscriptions", "wait_for_start"]

MATCH_GRACE_S = 2.0
"""Once the wanted subscribers and the controller are there, how long to wait for every subscriber to match."""
NOTE_INTERVAL_S = 5.0
"""While waiting, what is missing is logged every this many seconds."""


def _subscribed(node: Any, node_name: str | None, topic: str) -> bool:
    """Whether the ROS graph shows a subscription on ``topic`` (by ``node_name``, fully qualified, if given)."""
    if node_name is None:
        return node.count_subscribers(topic) > 0
    return any(f"{info.node_namespace.rstrip('/')}/{info.node_name}" == node_name
               for info in node.get_subscriptions_info_by_topic(topic))


def wait_for_start(node: Any, publishers: Sequence[Any], entries: list[str], command_topics: Sequence[str],
                   signals: ShutdownSignals, executor: Any) -> bool:
    """Wait until the ``entries`` of ``wait_for_subscribers`` are subscribed, a controller publishes on one of
    ``command_topics`` (none: no controller needed) and ``publishers`` are matched; False when a signal came first.
    """
    log = node.get_logger()
    wanted = expand_subscriptions(node, entries, [p.topic_name for p in publishers])
    if not command_topics and not wanted:
        return True
    started = last_note = time.monotonic()
    ready_since: float | None = None
    while not signals.requested:
        missing = [topic if who is None else f"{who} on {topic}" for who, topic in wanted
                   if not _subscribed(node, who, topic)]
        if command_topics and not sum(node.count_publishers(topic) for topic in command_topics):
            missing.append(f"a controller on {' or '.join(command_topics)}")
        unmatched = [p.topic_name for p in publishers
                     if p.get_subscription_count() < node.count_subscribers(p.topic_name)]
        if missing:
            ready_since = None
        elif ready_since is None:
            ready_since = time.monotonic()
        if not missing and (not unmatched or time.monotonic() - ready_since > MATCH_GRACE_S):
            if unmatched:
                log.warning(f"starting with subscribers not matched on {', '.join(unmatched)} (incompatible QoS?)")
            log.info(f"starting after {time.monotonic() - started:.2f} s of waiting for subscribers"
                     + (" and the controller" if command_topics else ""))
            return True
        if time.monotonic() - last_note > NOTE_INTERVAL_S:
            last_note = time.monotonic()
            log.info(f"waiting for {', '.join(missing or unmatched)}")
        executor.spin_once(timeout_sec=0.01)
    return False


def expand_subscriptions(node: Any, entries: list[str], published: list[str]) -> list[tuple[str | None, str]]:
    """``wait_for_subscribers`` as (node, topic) pairs, fully qualified; ParameterError for an entry not a ROS name.

    ``PATTERN`` gives (None, topic): any subscriber; ``PATTERN@NODE`` gives (node, topic): a subscription by that
    node (a node name resolves in the simulator's namespace, as a topic name does; ``@``, which no ROS name holds,
    needs no quotes in YAML). A plain name resolves in the node's namespace; a glob (``*``, ``wrench/*``) stands for
    every topic of ``published`` in the namespace whose relative name matches.
    """
    from rclpy.validate_full_topic_name import validate_full_topic_name

    namespace = node.get_namespace().rstrip("/")
    pairs: list[tuple[str | None, str]] = []
    for entry in entries:
        pattern, _, who = entry.partition("@")
        node_name = None if not who else who if who.startswith("/") else f"{namespace}/{who}"
        try:
            if node_name is not None:
                validate_full_topic_name(node_name)  # a node's full name follows a topic's rules
            if any(c in pattern for c in "*?["):
                topics = [t for t in published if t.startswith(namespace + "/")
                          and fnmatch.fnmatchcase(t[len(namespace) + 1:], pattern)]
            else:
                topics = [node.resolve_topic_name(pattern)]
        except Exception as error:  # rclpy's name checks raise their own exception types
            raise ParameterError(f"parameter 'wait_for_subscribers': expected TOPIC or TOPIC@NODE entries with valid "
                                 f"ROS names, got {entry!r} ({str(error).split(',')[0]})") from None
        pairs += [(node_name, topic) for topic in topics]
    return list(dict.fromkeys(pairs))
