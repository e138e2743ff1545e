"""The graph bench's probe: a node that sends requests and times what comes back.

`GraphProbe.plan_latency` sends one request on /user_feedback and returns where the time
to its plan went, split by the stamps the nodes put on their messages (one machine, one
clock). `planner_pkg.tools.bench_graph` runs it against each layout of the graph.
"""

from __future__ import annotations

import time
from typing import Dict, List, Optional


class GraphProbe:
    """A node of the benchmark's own: sends requests, records plans, decisions and steps."""

    def __init__(self, domain: int) -> None:
        from planner_msgs.msg import ActionDone, GateDecision, Plan, PlannerStatus
        import rclpy
        from rclpy.executors import SingleThreadedExecutor
        from std_msgs.msg import String

        from planner_pkg.nodes import common

        self.context = rclpy.Context()
        rclpy.init(context=self.context, domain_id=domain)
        self.node = rclpy.create_node('bench_probe', context=self.context)
        self.executor = SingleThreadedExecutor(context=self.context)
        self.executor.add_node(self.node)
        self.plans: List = []
        self.decisions: List = []
        self.done: List = []
        self.node.create_subscription(Plan, common.TOPIC_PLAN,
                                      lambda m: self.plans.append((time.monotonic(), m)),
                                      common.STATE_QOS)
        self.decision_times: List[float] = []
        self.node.create_subscription(GateDecision, common.TOPIC_GATE, self._on_decision,
                                      common.GATE_QOS)
        self.node.create_subscription(ActionDone, common.TOPIC_ACTION_DONE, self.done.append,
                                      common.ACTION_DONE_QOS)
        self.gate_state = ''
        self.node.create_subscription(PlannerStatus, common.TOPIC_GATE_STATUS,
                                      lambda m: setattr(self, 'gate_state', m.state),
                                      common.STATE_QOS)
        self.pub = self.node.create_publisher(String, common.TOPIC_FEEDBACK,
                                              common.FEEDBACK_QOS)
        self.message = String

    def _on_decision(self, msg) -> None:
        self.decision_times.append(time.monotonic())
        self.decisions.append(msg)

    def spin_until(self, pred, timeout: float) -> bool:
        """Spin until `pred()` holds or `timeout` seconds pass; return `pred()`."""
        deadline = time.monotonic() + timeout
        while not pred() and time.monotonic() < deadline:
            self.executor.spin_once(timeout_sec=0.005)
        return pred()

    def plan_latency(self, text: str) -> Optional[Dict[str, float]]:
        """Send `text`; return where the time to its plan went (ms), None unless `new`.

        `decision` and `plan` are publish -> arrival at the probe; `gate`, `replan` and
        `delivery` split `plan` by the stamps the nodes put on their messages (one
        machine, one clock): publish -> the gate's decision stamp, that stamp -> the
        plan's stamp, the plan's stamp -> its arrival here.
        """
        seen = len(self.decisions)
        sent, sent_wall = time.monotonic(), time.time()
        self.pub.publish(self.message(data=text))
        if not self.spin_until(lambda: len(self.decisions) > seen, 10):
            raise RuntimeError('no gate decision within 10 s')
        decision = self.decisions[seen]
        decided = self.decision_times[seen]
        if decision.decision != 'new':
            return None
        wanted = decision.preference_revision
        if not self.spin_until(lambda: self.plans[-1][1].preference_revision >= wanted, 10):
            raise RuntimeError('no plan within 10 s')
        arrived, plan = next((t, m) for t, m in self.plans if m.preference_revision >= wanted)
        decision_stamp, plan_stamp = _seconds(decision.header.stamp), _seconds(plan.header.stamp)
        arrived_wall = sent_wall + (arrived - sent)
        return {'decision': (decided - sent) * 1000.0, 'plan': (arrived - sent) * 1000.0,
                'gate': (decision_stamp - sent_wall) * 1000.0,
                'replan': (plan_stamp - decision_stamp) * 1000.0,
                'delivery': (arrived_wall - plan_stamp) * 1000.0}

    def close(self) -> None:
        """Destroy the probe and its context."""
        import rclpy

        self.executor.shutdown()
        self.node.destroy_node()
        rclpy.try_shutdown(context=self.context)


def _seconds(stamp) -> float:
    return stamp.sec + stamp.nanosec * 1e-9
