"""A node's `diagnostics` (diagnostic_msgs/DiagnosticArray), published on a steady timer.

A node hands `Diagnostics` its parts, each a callback that returns a `Report` (level, one
sentence, key values). Every `diagnostics_period` seconds (a parameter, default 1 Hz; 0 turns
it off) all parts are asked and published as one array on the relative topic `diagnostics`
(so `/diagnostics` in the root namespace, `/robot1/diagnostics` under `/robot1`). Each status
follows the ROS conventions of diagnostic_updater: `name` is `<node name>: <part>`,
`hardware_id` the node's namespace (which robot), `level` OK/WARN/ERROR, `message` the
sentence and `values` the key values as strings. A callback that raises is reported as
ERROR naming the exception, so a broken check is seen, not hidden.

The timer runs on the steady clock: with `use_sim_time` true and no /clock yet the node still
reports (the array's stamp is the node clock, i.e. sim time then, as ROS expects).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Callable, Dict, List, Mapping

from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from rclpy.clock import Clock, ClockType
from rclpy.node import Node

from planner_pkg.nodes.common import TOPIC_DIAGNOSTICS, event_qos
from planner_pkg.nodes.parameters import ParamSpec, declare_parameters

OK, WARN, ERROR = 0, 1, 2
LEVEL_NAMES = {OK: 'OK', WARN: 'WARN', ERROR: 'ERROR'}

PARAMS = [ParamSpec('diagnostics_period', 1.0, 'Seconds between two messages on diagnostics '
                    '(diagnostic_msgs/DiagnosticArray); 0 = publish none.', low=0.0,
                    high=3600.0)]


@dataclass
class Report:
    """What one part of a node says about itself."""

    level: int
    message: str
    values: Mapping[str, Any] = field(default_factory=dict)


Part = Callable[[], Report]


class Diagnostics:
    """Ask `parts` every `diagnostics_period` seconds and publish the answers."""

    def __init__(self, node: Node, parts: Dict[str, Part]) -> None:
        self.node = node
        self.parts = dict(parts)
        self.period = float(declare_parameters(node, PARAMS)['diagnostics_period'])
        self.publisher = node.create_publisher(DiagnosticArray, TOPIC_DIAGNOSTICS, event_qos())
        self.timer = None
        if self.period > 0:
            self.timer = node.create_timer(self.period, self.publish,
                                           clock=Clock(clock_type=ClockType.STEADY_TIME))

    def statuses(self) -> List[DiagnosticStatus]:
        """Ask every part; return one DiagnosticStatus each (ERROR for a part that raised)."""
        out = []
        for part, callback in self.parts.items():
            try:
                report = callback()
            except Exception as exc:  # noqa: BLE001 - a broken check is itself reported
                report = Report(ERROR, f'status check failed: {exc!r}')
            out.append(DiagnosticStatus(
                level=bytes([report.level]), name=f'{self.node.get_name()}: {part}',
                message=report.message, hardware_id=self.node.get_namespace(),
                values=[KeyValue(key=str(k), value=_text(v)) for k, v in report.values.items()]))
        return out

    def publish(self) -> None:
        """Publish one DiagnosticArray with every part (nothing once the context is down)."""
        if not self.node.context.ok():
            return
        msg = DiagnosticArray(status=self.statuses())
        msg.header.stamp = self.node.get_clock().now().to_msg()
        try:
            self.publisher.publish(msg)
        except Exception:  # noqa: BLE001 - a publish racing the shutdown is not an error
            if self.node.context.ok():
                raise


def _text(value: Any) -> str:
    if isinstance(value, float):
        return f'{value:.3f}'
    if isinstance(value, bool):
        return str(value).lower()
    return str(value)


def level_of(status: DiagnosticStatus) -> str:
    """Return 'OK', 'WARN', 'ERROR' (or 'STALE') for a received status."""
    level = status.level[0] if isinstance(status.level, bytes) else int(status.level)
    return LEVEL_NAMES.get(level, 'STALE')
