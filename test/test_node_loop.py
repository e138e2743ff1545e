"""In-process node tests: the four nodes with fakes, their own context, spin_once polling."""

from __future__ import annotations

from node_fakes import FakeGate, KeywordPlanner, fake_summarize
from planner_msgs.msg import ActionDone, GateDecision, Plan, PlannerStatus, Preference
import pytest
import rclpy
from rclpy.executors import SingleThreadedExecutor
from rclpy.node import Node
import rosenv
from std_msgs.msg import String

from planner_pkg.core.types import Placement
from planner_pkg.nodes.common import (
    ACTION_DONE_QOS,
    FEEDBACK_QOS,
    GATE_QOS,
    STATE_QOS,
    TOPIC_ACTION_DONE,
    TOPIC_FEEDBACK,
    TOPIC_GATE,
    TOPIC_PLAN,
    TOPIC_PREFERENCE,
    TOPIC_STATUS,
)
from planner_pkg.nodes.executor import ExecutorNode
from planner_pkg.nodes.replanner import ReplannerNode
from planner_pkg.nodes.semantic_gate import SemanticGateNode
from planner_pkg.nodes.summarizer import SummarizerNode
from sim_bridge.fake_world import FakeWorld

OBJECTS = ['red toy car', 'banana', 'toy robot', 'apple', 'blue toy block']
RECEPTACLES = ['storage box', 'coffee table', 'shelf']
EXAMPLES = [Placement('toy', 'storage box'), Placement('banana', 'coffee table'),
            Placement('apple', 'coffee table')]


class Recorder(Node):
    """Record every message of the graph's topics."""

    def __init__(self, context) -> None:
        super().__init__('recorder', context=context)
        self.plans, self.done, self.decisions, self.prefs, self.status = [], [], [], [], []
        self.create_subscription(Plan, TOPIC_PLAN, self.plans.append, STATE_QOS)
        self.create_subscription(ActionDone, TOPIC_ACTION_DONE, self.done.append,
                                 ACTION_DONE_QOS)
        self.create_subscription(GateDecision, TOPIC_GATE, self.decisions.append, GATE_QOS)
        self.create_subscription(Preference, TOPIC_PREFERENCE, self.prefs.append, STATE_QOS)
        self.create_subscription(PlannerStatus, TOPIC_STATUS, self.status.append, STATE_QOS)
        self.feedback = self.create_publisher(String, TOPIC_FEEDBACK, FEEDBACK_QOS)


@pytest.fixture
def graph():
    context = rclpy.Context()
    rclpy.init(context=context)  # conftest gives this process its own ROS_DOMAIN_ID
    executor = SingleThreadedExecutor(context=context)
    world = FakeWorld(OBJECTS, RECEPTACLES, step_time=0.15)
    planner = KeywordPlanner()
    nodes = {
        'executor': ExecutorNode(world=world, context=context),
        'replanner': ReplannerNode(planner=planner, context=context),
        'gate': SemanticGateNode(gate=FakeGate(), context=context,
                                 parameter_overrides=[]),
        'summarizer': SummarizerNode(summarize=fake_summarize, examples=EXAMPLES,
                                     context=context),
        'recorder': Recorder(context),
    }
    for node in nodes.values():
        executor.add_node(node)
    nodes['world'] = world
    nodes['planner'] = planner

    def spin_until(predicate, timeout=10.0):
        return rosenv.spin_until(executor, predicate, timeout)

    nodes['spin_until'] = spin_until
    yield nodes
    for name in ('executor', 'replanner', 'gate', 'summarizer', 'recorder'):
        nodes[name].destroy_node()
    executor.shutdown()
    rclpy.try_shutdown(context=context)


def test_happy_path_tidies_every_object(graph):
    rec, world = graph['recorder'], graph['world']
    assert graph['spin_until'](lambda: all(world.where(o) for o in OBJECTS), 20)
    assert world.where('red toy car') == 'storage box'
    assert world.where('banana') == 'coffee table'
    assert [p.revision for p in rec.plans] == [1]
    assert all(d.success for d in rec.done)


def test_feedback_mid_task_finishes_step_then_follows_new_plan(graph):
    rec, world, spin_until = graph['recorder'], graph['world'], graph['spin_until']
    assert spin_until(lambda: len(rec.done) >= 1, 10)
    rec.feedback.publish(String(data='toy -> shelf'))
    # The plan and the decision come on two topics: wait for both, not for whichever the
    # executor happens to hand over first.
    assert spin_until(lambda: len(rec.plans) >= 2 and rec.decisions, 10)
    assert rec.decisions[-1].decision == 'new'
    assert rec.plans[-1].preference_revision == 1
    assert spin_until(lambda: all(world.where(o) for o in OBJECTS)
                      and graph['executor'].sequencer.finished(), 20)
    spin_until(lambda: False, 0.5)
    for obj in ('red toy car', 'toy robot', 'blue toy block'):
        assert world.where(obj) == 'shelf', obj
    assert world.where('banana') == 'coffee table'
    # After the new plan arrived, no step of plan 1 started: every later done is from plan 2.
    first_new = next(i for i, d in enumerate(rec.done) if d.plan_revision == 2)
    assert all(d.plan_revision == 2 for d in rec.done[first_new:])
    # The interrupted step was completed, not cut: plan-1 steps all succeeded.
    assert all(d.success for d in rec.done if d.plan_revision == 1)


def test_rephrase_and_rejected_cause_no_new_plan(graph):
    rec, spin_until = graph['recorder'], graph['spin_until']
    assert spin_until(lambda: rec.plans and rec.prefs, 10)
    summary = rec.prefs[-1].text
    rec.feedback.publish(String(data=summary))
    rec.feedback.publish(String(data='   '))
    assert spin_until(lambda: len(rec.decisions) >= 2, 5)
    assert [d.decision for d in rec.decisions] == ['rephrase', 'rejected']
    assert rec.decisions[1].reason == 'empty'
    assert rec.decisions[0].preference_revision == 0
    spin_until(lambda: len(rec.plans) > 1, 1.0)
    assert [p.revision for p in rec.plans] == [1]


def test_parameter_validation_rejects_bad_values(graph):
    node = graph['executor']
    result = node.set_parameters([rclpy.parameter.Parameter('replan_wait', value=-1.0)])
    assert not result[0].successful
    assert 'replan_wait' in result[0].reason
    result = node.set_parameters([rclpy.parameter.Parameter('sim', value='mujoco')])
    assert not result[0].successful
