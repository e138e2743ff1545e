"""submit_request and get_plan in process: the caller's own verdict by id, its plan or failure.

The gate (a fake decision) and the replanner (a keyword planner, or one that fails) spin on a
SingleThreadedExecutor in a background thread, as `semantic_gate` and `bringup` do (the
service itself runs on the gate's own requests node and executor); the test calls the
services from a probe node on the same executor and waits on the futures.
"""

from __future__ import annotations

import threading
import time
from typing import List

from node_fakes import FakeGate, HeldGate, KeywordPlanner
from planner_msgs.msg import GateDecision
from planner_msgs.msg import Scene as SceneMsg
from planner_msgs.srv import GetPlan, SubmitRequest
import pytest
import rclpy
from rclpy.executors import SingleThreadedExecutor
from rclpy.parameter import Parameter

from planner_pkg.nodes.common import (
    GATE_QOS,
    SERVICE_GET_PLAN,
    SERVICE_SUBMIT,
    STATE_QOS,
    TOPIC_GATE,
    TOPIC_SCENE,
)
from planner_pkg.nodes.conversions import scene_to_msg
from planner_pkg.nodes.replanner import ReplannerNode
from planner_pkg.nodes.semantic_gate import SemanticGateNode

OBJECTS = ['red toy car', 'banana']
RECEPTACLES = ['storage box', 'shelf']


class FailingPlanner(KeywordPlanner):
    """A planner whose every call fails the way a dead backend does."""

    def plan(self, scene, preference, placed=None, cancel=None):
        raise ConnectionError('cannot reach http://127.0.0.1:9/v1 (connection refused)')


class Services:
    """Gate + replanner + probe on one SingleThreadedExecutor spun in a thread."""

    def __init__(self, context, gate, planner=None, probe_apart=False, **gate_params) -> None:
        params = {'preference_wait': 0.0, **gate_params}
        self.gate = SemanticGateNode(gate=gate, context=context, parameter_overrides=[
            Parameter(k, value=v) for k, v in params.items()])
        self.nodes = [self.gate]
        if planner is not None:
            self.nodes.append(ReplannerNode(planner=planner, context=context))
        self.probe = rclpy.create_node('services_probe', context=context)
        self.decisions: List[GateDecision] = []
        self.probe.create_subscription(GateDecision, TOPIC_GATE, self.decisions.append,
                                       GATE_QOS)
        self.scene = self.probe.create_publisher(SceneMsg, TOPIC_SCENE, STATE_QOS)
        self.submit = self.probe.create_client(SubmitRequest, SERVICE_SUBMIT)
        self.get_plan = self.probe.create_client(GetPlan, SERVICE_GET_PLAN)
        self.executor = SingleThreadedExecutor(context=context)
        # apart: the probe spins on its own thread, so it hears the gate's last answers while
        # the gate's executor is being shut down
        self.probe_executor = SingleThreadedExecutor(context=context) if probe_apart else None
        for node in self.nodes + ([] if probe_apart else [self.probe]):
            self.executor.add_node(node)
        self.threads = [threading.Thread(target=self.executor.spin, daemon=True)]
        if self.probe_executor is not None:
            self.probe_executor.add_node(self.probe)
            self.threads.append(threading.Thread(target=self.probe_executor.spin, daemon=True))
        for thread in self.threads:
            thread.start()

    def call_async(self, client, request):
        assert client.wait_for_service(timeout_sec=20.0), f'{client.srv_name} not available'
        done = threading.Event()
        future = client.call_async(request)
        future.add_done_callback(lambda _f: done.set())
        return future, done

    def call(self, client, request, timeout: float = 30.0):
        future, done = self.call_async(client, request)
        assert done.wait(timeout), f'{client.srv_name} did not answer within {timeout} s'
        return future.result()

    def stop_gate(self) -> None:
        """Stop the gate the way `spin_node` does: executor first, then the node."""
        self.executor.shutdown(timeout_sec=1.0)
        for node in reversed(self.nodes):
            node.destroy_node()
        self.nodes = []

    def close(self) -> None:
        self.executor.shutdown(timeout_sec=2.0)
        if self.probe_executor is not None:
            self.probe_executor.shutdown(timeout_sec=2.0)
        for thread in self.threads:
            thread.join(5.0)
        self.probe.destroy_node()
        for node in reversed(self.nodes):
            node.destroy_node()


@pytest.fixture
def services_factory(context):
    made: List[Services] = []

    def make(gate, planner=None, probe_apart=False, **params) -> Services:
        made.append(Services(context, gate, planner, probe_apart, **params))
        return made[-1]

    yield make
    for services in made:
        services.close()


def test_two_identical_requests_get_their_own_verdicts_ids_and_the_plan(services_factory):
    s = services_factory(FakeGate(), KeywordPlanner())
    s.scene.publish(scene_to_msg(OBJECTS, RECEPTACLES))
    empty = s.call(s.get_plan, GetPlan.Request())
    assert not empty.has_plan and empty.plan.revision == 0 and empty.status.state
    first = s.call(s.submit, SubmitRequest.Request(text='toy -> shelf'))
    second = s.call(s.submit, SubmitRequest.Request(text='toy -> shelf'))
    assert (first.decision, first.reason, first.preference_revision) == \
        ('new', 'new_assignment', 1)
    assert (first.plan_state, first.plan_revision) == ('planned', 1), first.plan_detail
    assert (second.decision, second.matched, second.plan_state, second.plan_revision) == \
        ('rephrase', 'toy -> shelf', 'none', 0)
    assert first.request_id and second.request_id and first.request_id != second.request_id
    current = s.call(s.get_plan, GetPlan.Request())
    assert current.has_plan and current.plan.revision == 1
    assert current.plan.preference_revision == 1 and current.status.state in ('ready', 'idle')
    assert ('red toy car', 'shelf') in [(p.object_name, p.receptacle) for p in current.plan.steps]
    # the topic carries the same verdicts under the same ids
    assert _until(lambda: len(s.decisions) >= 2, 20)
    by_id = {d.request_id: d.decision for d in s.decisions}
    assert by_id.get(first.request_id) == 'new' and by_id.get(second.request_id) == 'rephrase'


def test_a_failed_planner_is_the_answer_of_a_new_request(services_factory):
    s = services_factory(FakeGate(), FailingPlanner(), plan_wait=60.0)
    s.scene.publish(scene_to_msg(OBJECTS, RECEPTACLES))
    answer = s.call(s.submit, SubmitRequest.Request(text='toy -> shelf'))
    assert (answer.decision, answer.plan_state, answer.plan_revision) == ('new', 'failed', 0)
    assert 'cannot reach' in answer.plan_detail, answer.plan_detail
    status = s.call(s.get_plan, GetPlan.Request())
    assert not status.has_plan and status.status.state == 'failed'


def test_no_replanner_means_a_bounded_wait_that_says_timeout(services_factory):
    s = services_factory(FakeGate())
    answer = s.call(s.submit, SubmitRequest.Request(text='toy -> shelf', plan_timeout=0.5))
    assert (answer.decision, answer.plan_state) == ('new', 'timeout')
    assert 'no plan for preference revision 1 within 0.5 s' in answer.plan_detail
    skipped = s.call(s.submit, SubmitRequest.Request(text='book -> box', skip_plan=True))
    assert (skipped.decision, skipped.plan_state) == ('new', 'none')


@pytest.mark.parametrize('limit', [{'queue_size': 1}, {'service_concurrency': 1}],
                         ids=['queue_full', 'calls_in_progress'])
def test_calls_beyond_a_limit_are_answered_overloaded_at_once_and_the_first_held(
        services_factory, limit):
    gate = HeldGate()
    s = services_factory(gate, **limit)
    held, held_done = s.call_async(s.submit, SubmitRequest.Request(text='toy -> shelf',
                                                                   skip_plan=True))
    # the first is inside the gate, waiting in the queue while the models load
    assert _until(lambda: s.gate.queue.pending() == 1, 20)
    shed = [s.call(s.submit, SubmitRequest.Request(text=f'cup -> sink {i}')) for i in range(3)]
    assert [(a.decision, a.reason) for a in shed] == [('rejected', 'overloaded')] * 3
    assert len({a.request_id for a in shed}) == 3 and all(a.request_id for a in shed)
    assert not held_done.is_set()
    gate.loaded.set()
    assert held_done.wait(30)
    assert (held.result().decision, held.result().reason) == ('new', 'new_assignment')


def test_a_call_held_while_the_gate_stops_is_answered_shutting_down(services_factory):
    s = services_factory(HeldGate(), probe_apart=True)
    held, held_done = s.call_async(s.submit, SubmitRequest.Request(text='toy -> shelf'))
    assert _until(lambda: s.gate.queue.pending() == 1, 20)
    s.stop_gate()
    assert held_done.wait(20), 'the held call was never answered'
    assert (held.result().decision, held.result().reason) == ('rejected', 'shutting_down')
    assert held.result().plan_state == 'none'


def _until(predicate, timeout: float) -> bool:
    """Poll `predicate` (the executor runs in its own thread) for at most `timeout` s."""
    deadline = time.monotonic() + timeout
    while not predicate() and time.monotonic() < deadline:
        threading.Event().wait(0.05)
    return bool(predicate())
