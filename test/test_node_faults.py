"""The replanner in-process: backend faults stay inside it, and its status goes back to idle.

A hanging, then healthy, fake OpenAI-compatible server; a missing Gemini key with and without
`fallback: offline`; the ready -> idle transition once /scene shows the plan carried out.
"""

from __future__ import annotations

import time

from fake_llm_server import FakeServer, chat_reply
from node_fakes import KeywordPlanner
from planner_msgs.msg import Plan, PlannerStatus, Preference, Scene
import pytest
from rclpy.executors import SingleThreadedExecutor
from rclpy.node import Node
from rclpy.parameter import Parameter
import rosenv

from planner_pkg.core.types import Preference as CorePreference
from planner_pkg.nodes.common import (
    STATE_QOS,
    TOPIC_PLAN,
    TOPIC_PREFERENCE,
    TOPIC_SCENE,
    TOPIC_STATUS,
)
from planner_pkg.nodes.conversions import preference_to_msg, scene_to_msg
from planner_pkg.nodes.replanner import ReplannerNode

OBJECTS = ['ball', 'cup']
RECEPTACLES = ['shelf', 'sink']
REPLY = ' "shelf")\nPlan:\npick_and_place("ball", "shelf")\npick_and_place("cup", "sink")'
PLAN_TIMEOUT = 2.0


class Driver(Node):
    """Publish /scene and /preference; record /plan and /planner_status."""

    def __init__(self, context) -> None:
        super().__init__('fault_driver', context=context)
        self.plans, self.status = [], []
        self.create_subscription(Plan, TOPIC_PLAN, self.plans.append, STATE_QOS)
        self.create_subscription(PlannerStatus, TOPIC_STATUS, self._on_status, STATE_QOS)
        self.scene = self.create_publisher(Scene, TOPIC_SCENE, STATE_QOS)
        self.preference = self.create_publisher(Preference, TOPIC_PREFERENCE, STATE_QOS)
        self.seen_at = []

    def _on_status(self, msg: PlannerStatus) -> None:
        self.status.append(msg)
        self.seen_at.append(time.monotonic())

    def publish(self, revision: int, locations=None) -> None:
        self.scene.publish(scene_to_msg(OBJECTS, RECEPTACLES, locations))
        text = 'Balls on the shelf, cups in the sink.'
        history = [text] + [f'request {k}' for k in range(1, revision + 1)]
        self.preference.publish(preference_to_msg(CorePreference(
            text, revision=revision, source='feedback' if revision else 'summary',
            history=history)))

    def states(self):
        return [s.state for s in self.status]


@pytest.fixture
def ros(context):
    executor = SingleThreadedExecutor(context=context)
    driver = Driver(context)
    executor.add_node(driver)
    nodes = []

    def start(planner=None, **params):
        overrides = [Parameter(k, value=v) for k, v in params.items()]
        node = ReplannerNode(planner=planner, context=context, parameter_overrides=overrides)
        executor.add_node(node)
        nodes.append(node)
        return node

    def spin_until(predicate, timeout=30.0):
        return rosenv.spin_until(executor, predicate, timeout)

    yield driver, start, spin_until
    for node in nodes:
        node.destroy_node()
    executor.shutdown()
    driver.destroy_node()


@pytest.fixture
def server():
    fake = FakeServer()
    yield fake
    fake.close()


@pytest.fixture
def no_gemini_key(monkeypatch):
    for key in ('GEMINI_API_KEY', 'GOOGLE_API_KEY'):
        monkeypatch.delenv(key, raising=False)


def test_a_hanging_server_is_failed_within_plan_timeout_then_the_next_preference_plans(
        ros, server):
    driver, start, spin_until = ros
    server.hang()
    server.default = (200, chat_reply(REPLY), 'application/json', 0.0)
    start(backend='openai', base_url=server.url + '/v1', model='m',
          plan_timeout=PLAN_TIMEOUT)
    driver.publish(0)
    assert spin_until(lambda: 'planning' in driver.states())
    planning_at = driver.seen_at[driver.states().index('planning')]
    assert spin_until(lambda: driver.states()[-1] == 'failed', PLAN_TIMEOUT + 30)
    failed = driver.status[-1]
    assert driver.seen_at[-1] - planning_at < PLAN_TIMEOUT + 5.0
    assert 'did not answer before the 2 s plan_timeout' in failed.detail, failed.detail
    assert driver.plans == []  # no plan invented
    driver.publish(1)  # the next preference plans again, on the same node
    assert spin_until(lambda: driver.plans and driver.states()[-1] == 'ready')
    assert driver.plans[-1].preference_revision == 1
    assert {(s.object_name, s.receptacle) for s in driver.plans[-1].steps} == {
        ('ball', 'shelf'), ('cup', 'sink')}
    assert len(server.requests) == 2  # the hung try, then the good one: no retries behind


def test_a_missing_key_is_failed_on_the_status_and_the_node_keeps_answering(
        ros, no_gemini_key):
    driver, start, spin_until = ros
    node = start(backend='gemini')
    assert spin_until(lambda: driver.status)
    assert driver.status[-1].state == 'failed'
    assert 'GEMINI_API_KEY' in driver.status[-1].detail
    driver.publish(0)
    # planning, then failed again (depth-1 status: the short `planning` may be coalesced)
    assert spin_until(lambda: driver.states().count('failed') >= 2)
    assert driver.status[-1].preference_revision == 0
    assert 'GEMINI_API_KEY' in driver.status[-1].detail
    assert driver.plans == [] and node.context.ok()


def test_fallback_offline_plans_with_the_offline_planner_and_names_the_failure(
        ros, no_gemini_key):
    driver, start, spin_until = ros
    start(backend='gemini', fallback='offline')
    assert spin_until(lambda: driver.status)
    assert driver.status[0].state == 'failed'
    assert 'offline planner' in driver.status[0].detail
    driver.publish(0)
    assert spin_until(lambda: driver.plans and driver.states()[-1] == 'ready', 60)
    plan = driver.plans[-1]
    assert plan.backend == 'embedding' and plan.strategy == 'fallback'
    assert {s.object_name for s in plan.steps} == set(OBJECTS)
    assert 'GEMINI_API_KEY' in driver.status[-1].detail


def test_the_status_is_idle_before_input_and_again_once_the_plan_is_carried_out(ros):
    driver, start, spin_until = ros
    start(planner=KeywordPlanner())
    assert spin_until(lambda: driver.status)
    assert driver.status[0].state == 'idle'
    driver.publish(0)
    assert spin_until(lambda: driver.plans and driver.states()[-1] == 'ready')
    steps = {s.object_name: s.receptacle for s in driver.plans[-1].steps}
    first = dict(list(steps.items())[:1])
    driver.scene.publish(scene_to_msg(OBJECTS, RECEPTACLES, first))  # half done: still ready
    spin_until(lambda: driver.states()[-1] != 'ready', 1.0)
    assert driver.states()[-1] == 'ready'
    driver.scene.publish(scene_to_msg(OBJECTS, RECEPTACLES, steps))
    assert spin_until(lambda: driver.states()[-1] == 'idle')
    idle = driver.status[-1]
    assert idle.revision == driver.plans[-1].revision and 'carried out' in idle.detail
    driver.publish(1, locations=steps)  # a new preference: a plan for it, ready, idle
    assert spin_until(lambda: driver.plans[-1].preference_revision == 1
                      and driver.states()[-1] == 'idle')
    assert driver.plans[-1].steps == []  # everything is already where it goes
