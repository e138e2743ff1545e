"""Every node's `diagnostics`, in-process: names, levels and values that mean something.

The whole graph (fakes, no models) runs with `use_sim_time` true and no /clock: it still
tidies and every part reports OK. Then the parts that must not say OK: a replanner whose
backend cannot be reached (ERROR), a summary that failed (ERROR), a gate that is loading
(WARN) or overloaded (WARN, counted), an executor whose last step failed (WARN).
"""

from __future__ import annotations

import threading
from typing import Dict

from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from node_fakes import FakeGate, KeywordPlanner, fake_summarize
import pytest
from rclpy.executors import SingleThreadedExecutor
from rclpy.node import Node
from rclpy.parameter import Parameter
import rosenv
from std_msgs.msg import String

from planner_pkg.core.types import Placement
from planner_pkg.nodes.common import FEEDBACK_QOS, TOPIC_DIAGNOSTICS, TOPIC_FEEDBACK, event_qos
from planner_pkg.nodes.diagnostics import level_of
from planner_pkg.nodes.executor import ExecutorNode
from planner_pkg.nodes.replanner import ReplannerNode
from planner_pkg.nodes.semantic_gate import SemanticGateNode
from planner_pkg.nodes.summarizer import SummarizerNode
from sim_bridge.fake_world import FakeWorld

OBJECTS = ['red toy car', 'banana', 'apple']
RECEPTACLES = ['storage box', 'coffee table']
EXAMPLES = [Placement('toy', 'storage box'), Placement('banana', 'coffee table'),
            Placement('apple', 'coffee table')]
FAST = Parameter('diagnostics_period', value=0.2)
SIM_TIME = Parameter('use_sim_time', value=True)


class Listener(Node):
    """Keep the newest status of every diagnostics name, and the arrays' stamps."""

    def __init__(self, context) -> None:
        super().__init__('diagnostics_listener', context=context)
        self.latest: Dict[str, DiagnosticStatus] = {}
        self.stamps = []
        self.create_subscription(DiagnosticArray, TOPIC_DIAGNOSTICS, self._on_array,
                                 event_qos())
        self.feedback = self.create_publisher(String, TOPIC_FEEDBACK, FEEDBACK_QOS)

    def _on_array(self, msg: DiagnosticArray) -> None:
        self.stamps.append(msg.header.stamp.sec + msg.header.stamp.nanosec)
        for status in msg.status:
            self.latest[status.name] = status

    def level(self, name: str) -> str:
        status = self.latest.get(name)
        return level_of(status) if status is not None else 'none'

    def values(self, name: str) -> Dict[str, str]:
        return {kv.key: kv.value for kv in self.latest[name].values}


@pytest.fixture
def ros(context):
    executor = SingleThreadedExecutor(context=context)
    listener = Listener(context)
    executor.add_node(listener)
    nodes = []

    def add(node):
        executor.add_node(node)
        nodes.append(node)
        return node

    def spin_until(predicate, timeout=30.0):
        return rosenv.spin_until(executor, predicate, timeout)

    yield listener, add, spin_until, context
    for node in reversed(nodes):
        node.destroy_node()
    executor.shutdown()
    listener.destroy_node()


def test_the_graph_tidies_with_sim_time_and_no_clock_and_every_part_says_ok(ros):
    listener, add, spin_until, context = ros
    world = FakeWorld(OBJECTS, RECEPTACLES, step_time=0.05)
    params = [FAST, SIM_TIME]
    executor = add(ExecutorNode(world=world, context=context, parameter_overrides=params))
    add(ReplannerNode(planner=KeywordPlanner(), context=context, parameter_overrides=params))
    add(SemanticGateNode(gate=FakeGate(), context=context, parameter_overrides=params))
    add(SummarizerNode(summarize=fake_summarize, examples=EXAMPLES, context=context,
                       parameter_overrides=params))
    assert executor.get_parameter('use_sim_time').value is True
    parts = ['executor: world', 'replanner: planner', 'semantic_gate: models',
             'semantic_gate: queue', 'summarizer: backend']
    assert spin_until(lambda: all(world.where(o) for o in OBJECTS)), world.placements()
    assert spin_until(lambda: listener.latest.get('executor: world') is not None and
                      listener.values('executor: world')['steps_done'] == str(len(OBJECTS))
                      and all(listener.level(p) == 'OK' for p in parts)), {
        p: (listener.level(p), listener.latest.get(p)) for p in parts}
    assert sorted(listener.latest) == parts
    for part in parts:
        assert listener.latest[part].hardware_id == '/'
    world_values = listener.values('executor: world')
    assert (world_values['world'], world_values['steps_failed']) == ('fake', '0')
    assert 'real_time_factor' not in world_values  # the fake world has no simulated time
    planner = listener.values('replanner: planner')
    assert (planner['backend'], planner['strategy']) == ('fake', 'keyword')
    assert planner['state'] in ('ready', 'idle')
    assert listener.values('summarizer: backend')['examples'] == str(len(EXAMPLES))
    assert min(listener.stamps) == 0  # stamped with the node clock: sim time, no /clock yet


@pytest.fixture
def no_gemini_key(monkeypatch):
    for key in ('GEMINI_API_KEY', 'GOOGLE_API_KEY'):
        monkeypatch.delenv(key, raising=False)


def test_a_replanner_whose_backend_cannot_be_reached_reports_error(ros, no_gemini_key):
    listener, add, spin_until, context = ros
    add(ReplannerNode(context=context, parameter_overrides=[
        FAST, Parameter('backend', value='gemini')]))
    assert spin_until(lambda: listener.level('replanner: planner') != 'none')
    status = listener.latest['replanner: planner']
    assert listener.level('replanner: planner') == 'ERROR'
    assert 'backend unreachable' in status.message and 'GEMINI_API_KEY' in status.message
    assert listener.values('replanner: planner')['backend'] == 'gemini'


def test_the_offline_fallback_turns_that_error_into_a_warning(ros, no_gemini_key):
    listener, add, spin_until, context = ros
    add(ReplannerNode(context=context, parameter_overrides=[
        FAST, Parameter('backend', value='gemini'), Parameter('fallback', value='offline')]))
    assert spin_until(lambda: listener.level('replanner: planner') != 'none', 60)
    assert listener.level('replanner: planner') == 'WARN'
    assert 'offline fallback' in listener.latest['replanner: planner'].message


def test_a_failed_summary_reports_error_with_the_reason(ros):
    listener, add, spin_until, context = ros

    def broken(examples, receptacles):
        raise ConnectionError('the summary server refused the connection')

    add(SummarizerNode(summarize=broken, examples=EXAMPLES, context=context,
                       parameter_overrides=[FAST, Parameter('use_scene_receptacles',
                                                            value=False)]))
    assert spin_until(lambda: listener.level('summarizer: backend') == 'ERROR')
    assert 'refused the connection' in listener.latest['summarizer: backend'].message


class SlowGate(FakeGate):
    """A FakeGate whose models load only when the test says so."""

    def __init__(self) -> None:
        self.loaded = threading.Event()

    def warm_up(self) -> None:
        self.loaded.wait(30)


def test_the_gate_warns_while_loading_and_when_its_queue_overflows(ros):
    listener, add, spin_until, context = ros
    gate = SlowGate()
    add(SemanticGateNode(gate=gate, context=context, parameter_overrides=[
        FAST, Parameter('queue_size', value=2), Parameter('preference_wait', value=0.0)]))
    assert spin_until(lambda: listener.level('semantic_gate: models') == 'WARN')
    assert spin_until(lambda: listener.feedback.get_subscription_count() > 0)
    for k in range(5):
        listener.feedback.publish(String(data=f'toy -> box {k}'))
    assert spin_until(lambda: listener.level('semantic_gate: queue') == 'WARN'
                      and listener.values('semantic_gate: queue')['overloaded'] == '3'), \
        listener.latest.get('semantic_gate: queue')
    assert listener.values('semantic_gate: queue')['depth'] == '2'
    gate.loaded.set()
    # OK comes below the warning share (1 of 2 is OK): the held requests are then still
    # being decided, so the report with none waiting may come one period later.
    assert spin_until(lambda: listener.level('semantic_gate: models') == 'OK'
                      and listener.level('semantic_gate: queue') == 'OK'
                      and listener.values('semantic_gate: queue')['depth'] == '0'), \
        listener.latest.get('semantic_gate: queue')


def test_an_executor_whose_last_step_failed_warns_and_counts_it(ros):
    listener, add, spin_until, context = ros
    world = FakeWorld(['red toy car', 'banana'], RECEPTACLES, fail_once=['banana'])
    add(ExecutorNode(world=world, context=context, parameter_overrides=[
        FAST, Parameter('max_retries', value=0)]))
    add(ReplannerNode(planner=KeywordPlanner(), context=context, parameter_overrides=[FAST]))
    add(SummarizerNode(summarize=fake_summarize, examples=EXAMPLES, context=context,
                       parameter_overrides=[FAST]))
    assert spin_until(lambda: listener.level('executor: world') == 'WARN'), \
        listener.latest.get('executor: world')
    assert 'grasp_failed' in listener.latest['executor: world'].message
    values = listener.values('executor: world')
    assert (values['steps_done'], values['steps_failed']) == ('1', '1')


def test_diagnostics_period_zero_publishes_nothing(ros):
    listener, add, spin_until, context = ros
    add(ReplannerNode(planner=KeywordPlanner(), context=context, parameter_overrides=[
        Parameter('diagnostics_period', value=0.0)]))
    spin_until(lambda: bool(listener.latest), 2.0)
    assert listener.latest == {}


def test_the_pybullet_executor_reports_the_simulators_real_time_factor(ros):
    listener, add, spin_until, context = ros
    add(ExecutorNode(context=context, parameter_overrides=[
        FAST, Parameter('objects', value=['banana']),
        Parameter('receptacles', value=['coffee table'])]))
    add(ReplannerNode(planner=KeywordPlanner(), context=context, parameter_overrides=[FAST]))
    add(SummarizerNode(summarize=fake_summarize, examples=EXAMPLES, context=context,
                       parameter_overrides=[FAST]))
    assert spin_until(lambda: listener.latest.get('executor: world') is not None
                      and listener.values('executor: world')['steps_done'] == '1', 120), \
        listener.latest.get('executor: world')
    values = listener.values('executor: world')
    assert values['world'] == 'pybullet' and listener.level('executor: world') == 'OK'
    assert float(values['real_time_factor']) > 0


def test_sim_arm_counts_its_goals_and_warns_after_a_failed_one(ros):
    from planner_msgs.action import PickPlace
    from rclpy.action import ActionClient

    from planner_pkg.nodes.sim_arm import SimArmNode

    listener, add, spin_until, context = ros
    add(SimArmNode(world=FakeWorld(['banana'], RECEPTACLES), context=context,
                   parameter_overrides=[FAST]))
    client = ActionClient(add(Node('goal_sender', context=context)), PickPlace, 'pick_place')
    assert spin_until(client.server_is_ready)
    for obj in ('banana', 'no such thing'):
        sent = client.send_goal_async(PickPlace.Goal(object_name=obj, receptacle='storage box'))
        assert spin_until(sent.done)
        result = sent.result().get_result_async()
        assert spin_until(result.done)

    def counted() -> bool:
        status = listener.latest.get('sim_arm: arm')
        return status is not None and listener.values('sim_arm: arm')['goals_failed'] == '1'

    assert spin_until(counted), listener.latest.get('sim_arm: arm')
    values = listener.values('sim_arm: arm')
    assert (values['world'], values['goals_done'], values['goals_rejected']) == ('fake', '1', '0')
    assert listener.level('sim_arm: arm') == 'WARN'
    assert 'unknown_object' in listener.latest['sim_arm: arm'].message
