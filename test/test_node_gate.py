"""The semantic_gate node in process: held while loading, shed with a reason, never silent."""

from __future__ import annotations

from node_fakes import FakeGate, HeldGate
from planner_msgs.msg import GateDecision, PlannerStatus
from planner_msgs.msg import Preference as PreferenceMsg
import rclpy
from rclpy.executors import SingleThreadedExecutor
from rclpy.parameter import Parameter
import rosenv
from std_msgs.msg import String

from planner_pkg.core.types import Preference
from planner_pkg.nodes.common import (
    FEEDBACK_QOS,
    GATE_QOS,
    STATE_QOS,
    TOPIC_FEEDBACK,
    TOPIC_GATE,
    TOPIC_GATE_STATUS,
    TOPIC_PREFERENCE,
)
from planner_pkg.nodes.conversions import preference_to_msg
from planner_pkg.nodes.semantic_gate import SemanticGateNode


class Harness:
    """The gate node plus a probe on one executor."""

    def __init__(self, context, gate, **params) -> None:
        overrides = [Parameter(k, value=v) for k, v in params.items()]
        self.node = SemanticGateNode(gate=gate, context=context, parameter_overrides=overrides)
        self.probe = rclpy.create_node('gate_probe', context=context)
        self.decisions, self.status, self.prefs = [], [], []
        self.probe.create_subscription(GateDecision, TOPIC_GATE, self.decisions.append, GATE_QOS)
        self.probe.create_subscription(PlannerStatus, TOPIC_GATE_STATUS, self.status.append,
                                       STATE_QOS)
        self.probe.create_subscription(PreferenceMsg, TOPIC_PREFERENCE, self.prefs.append,
                                       STATE_QOS)
        self.feedback = self.probe.create_publisher(String, TOPIC_FEEDBACK, FEEDBACK_QOS)
        self.executor = SingleThreadedExecutor(context=context)
        self.executor.add_node(self.node)
        self.executor.add_node(self.probe)

    def spin_until(self, predicate, timeout: float = 20.0) -> bool:
        return rosenv.spin_until(self.executor, predicate, timeout)

    def close(self) -> None:
        self.executor.shutdown()
        self.probe.destroy_node()
        self.node.destroy_node()


def test_requests_while_loading_are_held_and_overflow_is_answered_overloaded(context):
    gate = HeldGate()
    h = Harness(context, gate, queue_size=2)
    try:
        assert h.spin_until(lambda: h.status and h.feedback.get_subscription_count() > 0)
        assert h.status[-1].state == 'starting'
        for text in ('toy -> shelf', 'book -> box', 'fruit -> bowl', 'cup -> sink'):
            h.feedback.publish(String(data=text))
        assert h.spin_until(lambda: len(h.decisions) >= 2)
        assert [(d.text, d.reason) for d in h.decisions] == \
            [('fruit -> bowl', 'overloaded'), ('cup -> sink', 'overloaded')]
        assert all(d.decision == 'rejected' for d in h.decisions)
        gate.loaded.set()
        assert h.spin_until(lambda: len(h.decisions) >= 4)
        assert [(d.text, d.decision, d.preference_revision) for d in h.decisions[2:]] == \
            [('toy -> shelf', 'new', 1), ('book -> box', 'new', 2)]
        assert h.spin_until(lambda: h.status[-1].state == 'ready' and h.status[-1].revision == 2)
    finally:
        h.close()


def test_a_gate_that_fails_on_a_request_still_answers_it(context):
    class BrokenGate(FakeGate):
        def decide(self, text, preference, receptacles=()):
            raise RuntimeError('model crashed')

    h = Harness(context, BrokenGate())
    try:
        assert h.spin_until(lambda: h.feedback.get_subscription_count() > 0)
        h.feedback.publish(String(data='toy -> shelf'))
        assert h.spin_until(lambda: h.decisions)
        assert (h.decisions[0].decision, h.decisions[0].reason) == ('rejected', 'internal_error')
    finally:
        h.close()


def test_a_newer_revision_on_the_topic_wins_and_an_older_one_is_ignored(context):
    h = Harness(context, FakeGate())
    other = h.probe.create_publisher(PreferenceMsg, TOPIC_PREFERENCE, STATE_QOS)
    try:
        other.publish(preference_to_msg(Preference('a. Then the user said: b', revision=5,
                                                   source='feedback', history=['a', 'b'])))
        assert h.spin_until(lambda: h.node.preference is not None
                            and h.node.preference.revision == 5)
        other.publish(preference_to_msg(Preference('s', revision=0, history=['s'])))
        assert h.spin_until(lambda: h.feedback.get_subscription_count() > 0)
        h.feedback.publish(String(data='toy -> shelf'))
        assert h.spin_until(lambda: h.decisions)
        assert h.decisions[0].preference_revision == 6
        assert h.node.preference.history == ['a', 'b', 'toy -> shelf']
        assert [e.kind for e in h.node.store.entries()] == ['adopted', 'request']
    finally:
        h.close()
