"""Find the graph's topics to record or bridge: names, types, the QoS to meet their publishers.

`TopicWatcher.poll()` asks the graph for every topic (as `ros2 bag record --all` does) and
returns the ones not seen before that are ready: in the node's namespace (all of them in the
root namespace), not hidden (a name part starting with `_`, such as action internals), chosen
by `topics` when given, not matched by an `exclude` regex, with at least one publisher, one
type, and a definition from the installed .msg files. A topic not ready yet (no publisher) is
asked about again on the next poll; one that can never be recorded (two types, no definition)
is reported once through `warn` and then left alone.

The subscription meets every publisher the way rosbag2 does: reliable only if every publisher
is reliable, transient local only if every publisher is (so latched state is caught). DDS
discovery does not carry a publisher's depth, so a reliable subscription keeps up to 1000
samples (a burst such as the flood test's 100 requests a second is never overwritten while the
recorder writes) and a best-effort one (sensor data, camera images) 10.
"""

from __future__ import annotations

from dataclasses import dataclass
import importlib
import re
from typing import Callable, Dict, List, Optional, Sequence, Set

from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy

from planner_pkg.runtime.bag import BagTopic, qos_text
from planner_pkg.runtime.msg_definitions import DefinitionSource

__all__ = ['FoundTopic', 'TopicWatcher', 'message_class', 'qos_dict', 'subscription_qos']

RELIABLE_DEPTH, BEST_EFFORT_DEPTH = 1000, 10


@dataclass(frozen=True)
class FoundTopic:
    """A topic ready to subscribe to: what to write (`bag`) and the QoS to subscribe with."""

    bag: BagTopic
    qos: QoSProfile
    msg_class: type


def _duration(value) -> Dict[str, int]:
    sec, nsec = divmod(int(getattr(value, 'nanoseconds', 0)), 10 ** 9)
    return {'sec': sec, 'nsec': nsec}


def qos_dict(qos: QoSProfile) -> Dict[str, object]:
    """Return a publisher's QoS as rosbag2's metadata writes it (enums as rmw numbers)."""
    return {'history': int(qos.history), 'depth': int(qos.depth),
            'reliability': int(qos.reliability), 'durability': int(qos.durability),
            'deadline': _duration(qos.deadline), 'lifespan': _duration(qos.lifespan),
            'liveliness': int(qos.liveliness),
            'liveliness_lease_duration': _duration(qos.liveliness_lease_duration),
            'avoid_ros_namespace_conventions': bool(qos.avoid_ros_namespace_conventions)}


def subscription_qos(offered: Sequence[QoSProfile]) -> QoSProfile:
    """Return a QoS that matches every offered profile and keeps what they keep."""
    reliable = all(q.reliability == ReliabilityPolicy.RELIABLE for q in offered)
    latched = all(q.durability == DurabilityPolicy.TRANSIENT_LOCAL for q in offered)
    return QoSProfile(
        history=HistoryPolicy.KEEP_LAST, depth=RELIABLE_DEPTH if reliable else BEST_EFFORT_DEPTH,
        reliability=ReliabilityPolicy.RELIABLE if reliable else ReliabilityPolicy.BEST_EFFORT,
        durability=DurabilityPolicy.TRANSIENT_LOCAL if latched else DurabilityPolicy.VOLATILE)


def message_class(msgtype: str) -> type:
    """Return the Python class of `pkg/msg/Type` (rosidl_runtime_py is not always there)."""
    package, kind, name = msgtype.split('/')
    return getattr(importlib.import_module(f'{package}.{kind}'), name)


def _in_namespace(name: str, namespace: str) -> bool:
    return namespace in ('', '/') or name == namespace or name.startswith(namespace + '/')


class TopicWatcher:
    """Tell which of the graph's topics are new and ready to subscribe to."""

    def __init__(self, node: Node, topics: Sequence[str] = (), exclude: Sequence[str] = (),
                 include_hidden: bool = False,
                 definitions: Optional[DefinitionSource] = None,
                 warn: Optional[Callable[[str], None]] = None) -> None:
        self.node = node
        self.namespace = node.get_namespace()
        self.wanted: Set[str] = {node.resolve_topic_name(t) for t in topics if t}
        try:
            self.exclude = [re.compile(p) for p in exclude if p]
        except re.error as exc:
            raise ValueError(f'exclude: not a regular expression: {exc}') from None
        self.include_hidden = include_hidden
        self.definitions = definitions or DefinitionSource()
        self.warn = warn or node.get_logger().warning
        self.taken: Set[str] = set()
        self.refused: Set[str] = set()

    def _chosen(self, name: str) -> bool:
        if self.wanted:
            return name in self.wanted
        if not _in_namespace(name, self.namespace):
            return False
        if not self.include_hidden and any(p.startswith('_') for p in name.split('/')):
            return False
        return not any(p.search(name) for p in self.exclude)

    def poll(self) -> List[FoundTopic]:
        """Return the topics that became ready since the last poll."""
        found: List[FoundTopic] = []
        for name, types in self.node.get_topic_names_and_types():
            if name in self.taken or name in self.refused or not self._chosen(name):
                continue
            topic = self._ready(name, types)
            if topic is not None:
                self.taken.add(name)
                found.append(topic)
        return found

    def every(self, period: float, take: Callable[[FoundTopic], None]) -> None:
        """Poll now and then every `period` s on the node's timer; hand each new topic on."""
        def look() -> None:
            for topic in self.poll():
                take(topic)

        self.node.create_timer(period, look)
        look()

    def _refuse(self, name: str, why: str) -> None:
        self.refused.add(name)
        self.warn(f'not recording {name}: {why}')

    def _ready(self, name: str, types: Sequence[str]) -> Optional[FoundTopic]:
        if len(types) != 1:
            self._refuse(name, f'it has {len(types)} types ({", ".join(types)})')
            return None
        offered = [info.qos_profile for info in self.node.get_publishers_info_by_topic(name)]
        if not offered:
            return None  # only subscribers so far: ask again on the next poll
        msgtype = types[0]
        definition = self.definitions.find(msgtype)
        if definition is None:
            self._refuse(name, f'no installed .msg file describes {msgtype}')
            return None
        try:
            msg_class = message_class(msgtype)
        except (AttributeError, ImportError, ValueError) as exc:
            self._refuse(name, f'{msgtype} cannot be imported ({exc})')
            return None
        bag = BagTopic(name, msgtype, definition.text, definition.type_hash,
                       qos_text([qos_dict(q) for q in offered]))
        return FoundTopic(bag, subscription_qos(offered), msg_class)
