"""The pick_place action: sim_arm as a server, the executor as a client of any server.

An independent rclpy client sends PickPlace goals to a spawned `sim_arm` (fake world and
PyBullet DIRECT); the executor with `arm:=external` drives a stub server written here that
fails on purpose, and the graph plans around the failures; a plan arriving mid-action is
adopted only after the action's result; the example server of docs/REAL_ARM.md runs as is.
"""

from __future__ import annotations

import os
import re
import subprocess
import sys
import threading
from typing import Dict, List, Optional, Tuple

from action_msgs.msg import GoalStatus
from planner_msgs.action import PickPlace
from planner_msgs.msg import PlacementStep, Plan
from planner_msgs.msg import Preference as PreferenceMsg
from planner_msgs.msg import Scene as SceneMsg
import pytest
from rclpy.action import ActionClient, ActionServer, CancelResponse, GoalResponse
from rclpy.callback_groups import ReentrantCallbackGroup
from rclpy.executors import MultiThreadedExecutor
from rclpy.node import Node
import rosenv
from rosenv import REPO
from test_graph_loop import Graph, latest_scene, name_list
import yaml

from planner_pkg.core.types import Preference
from planner_pkg.nodes.common import STATE_QOS, TOPIC_PLAN, TOPIC_PREFERENCE, TOPIC_SCENE
from planner_pkg.nodes.conversions import preference_to_msg, scene_to_msg

SUCCEEDED, ABORTED, CANCELED = (GoalStatus.STATUS_SUCCEEDED, GoalStatus.STATUS_ABORTED,
                                GoalStatus.STATUS_CANCELED)


class ArmGraph(Graph):
    """A Graph whose test executor is multi-threaded (a stub server blocks in its goal)."""

    def __init__(self, folder: str) -> None:
        super().__init__(folder)
        self.executor.remove_node(self.probe)
        self.executor.shutdown()
        self.executor = MultiThreadedExecutor(num_threads=3, context=self.context)
        self.executor.add_node(self.probe)
        self.nodes: List[Node] = []

    def node(self, node: Node) -> Node:
        self.executor.add_node(node)
        self.nodes.append(node)
        return node

    def stop(self) -> Dict[str, int]:
        """Destroy the test's own servers first: a latched /scene must not outlive the test."""
        for node in self.nodes:
            self.executor.remove_node(node)
            node.destroy_node()
        return super().stop()

    def start_script(self, name: str, path: str) -> None:
        log = open(os.path.join(self.folder, f'{name}.log'), 'w', encoding='utf-8')
        self.procs[name] = subprocess.Popen([sys.executable, path],
                                            env=rosenv.child_env(self.domain),
                                            stdout=log, stderr=subprocess.STDOUT)


@pytest.fixture
def arm_graph(tmp_path):
    g = ArmGraph(str(tmp_path))
    yield g
    g.stop_cleanly()


class Goal:
    """One goal sent by the test client: phases heard, status and result once done."""

    def __init__(self) -> None:
        self.phases: List[str] = []
        self.handle = None
        self.accepted: Optional[bool] = None
        self.status: Optional[int] = None
        self.result = None

    @property
    def done(self) -> bool:
        return self.accepted is False or self.result is not None


def send(client: ActionClient, obj: str, rec: str) -> Goal:
    goal = Goal()

    def on_result(future) -> None:
        response = future.result()
        goal.status, goal.result = response.status, response.result

    def on_handle(future) -> None:
        goal.handle = future.result()
        goal.accepted = goal.handle.accepted
        if goal.accepted:
            goal.handle.get_result_async().add_done_callback(on_result)

    future = client.send_goal_async(PickPlace.Goal(object_name=obj, receptacle=rec),
                                    feedback_callback=lambda fb: goal.phases.append(
                                        fb.feedback.phase))
    future.add_done_callback(on_handle)
    return goal


def scene_file(folder: str, capacity: Dict[str, int]) -> str:
    """Write the living-room scene with some receptacles' capacities set; return its path."""
    with open(os.path.join(REPO, 'config', 'scenes', 'living_room.yaml'), encoding='utf-8') as f:
        data = yaml.safe_load(f)
    for rec in data['receptacles']:
        rec['capacity'] = capacity.get(rec['name'], rec.get('capacity', 0))
    path = os.path.join(folder, 'scene.yaml')
    with open(path, 'w', encoding='utf-8') as out:
        yaml.safe_dump(data, out)
    return path


def run_goal(graph: Graph, client: ActionClient, obj: str, rec: str,
             timeout: float = 60.0) -> Goal:
    goal = send(client, obj, rec)
    graph.spin_until(lambda: goal.done, timeout, f'the result of {obj} -> {rec}')
    return goal


def test_sim_arm_fake_world_serves_goals_with_reasons(arm_graph):
    graph = arm_graph
    path = scene_file(graph.folder, {'shelf': 1})
    graph.start('sim_arm', sim='fake', scene_file=path, fake_step_time='0.8')
    client = ActionClient(graph.probe, PickPlace, 'pick_place')
    graph.spin_until(lambda: client.server_is_ready(), 60, 'the pick_place server')

    first = send(client, 'book', 'shelf')
    graph.spin_until(lambda: first.phases, 30, 'the first phase of book -> shelf')
    busy = send(client, 'apple', 'fruit bowl')  # while book -> shelf runs: rejected
    graph.spin_until(lambda: first.done and busy.done, 30, 'both answers')
    assert busy.accepted is False
    assert first.status == SUCCEEDED and first.result.success
    assert first.result.final_location == 'shelf'
    assert first.phases == ['approach', 'grasp', 'carry', 'place']

    full = run_goal(graph, client, 'magazine', 'shelf')
    assert full.status == ABORTED and not full.result.success
    assert (full.result.reason, full.result.final_location) == ('receptacle_full', '')
    unknown = run_goal(graph, client, 'unicorn', 'shelf')
    assert unknown.result.reason == 'unknown_object' and unknown.status == ABORTED
    bad_rec = run_goal(graph, client, 'apple', 'attic')
    assert bad_rec.result.reason == 'unknown_receptacle'

    # Cancel (shutdown, safety stop) is honoured at the next phase boundary.
    stopped = send(client, 'apple', 'fruit bowl')
    graph.spin_until(lambda: stopped.phases and stopped.handle is not None, 30,
                     'the first phase of apple -> fruit bowl')
    stopped.handle.cancel_goal_async()
    graph.spin_until(lambda: stopped.done, 30, 'the cancelled result')
    assert stopped.status == CANCELED and stopped.result.reason == 'cancelled'
    assert stopped.result.final_location == ''
    assert 0 < len(stopped.phases) < 4

    graph.spin_until(lambda: graph.probe.log['scene'] and latest_scene(graph.probe)['book']
                     == 'shelf', 30, '/scene with the book on the shelf')
    assert latest_scene(graph.probe)['apple'] == ''


def test_sim_arm_pybullet_direct_places_and_explains(arm_graph):
    graph = arm_graph
    graph.start('sim_arm', sim='pybullet', objects=name_list(['apple']),
                receptacles=name_list(['fruit bowl', 'storage box']))
    client = ActionClient(graph.probe, PickPlace, 'pick_place')
    graph.spin_until(lambda: client.server_is_ready(), 90, 'the pick_place server')
    placed = run_goal(graph, client, 'apple', 'fruit bowl', timeout=240)
    assert placed.result.success, placed.result
    assert placed.result.reason == 'placed' and placed.result.final_location == 'fruit bowl'
    assert placed.result.sim_time > 0
    assert placed.phases == ['approach', 'grasp', 'lift', 'carry', 'place', 'retreat']
    again = run_goal(graph, client, 'apple', 'fruit bowl')
    assert again.result.success and again.result.reason == 'already_there'
    unknown = run_goal(graph, client, 'pear', 'fruit bowl')
    assert unknown.result.reason == 'unknown_object' and unknown.status == ABORTED


class StubArm(Node):
    """Someone else's arm: fails on purpose per (object, receptacle), can hold a goal."""

    def __init__(self, context, objects, receptacles, fail: Dict[Tuple[str, str], str],
                 hold: str = '') -> None:
        super().__init__('stub_arm', context=context)
        self.where: Dict[str, str] = {o: '' for o in objects}
        self.objects, self.receptacles, self.fail, self.hold = objects, receptacles, fail, hold
        self.goals: List[Tuple[str, str, int, int]] = []
        self.results: List[Tuple[str, str, str]] = []
        self.cancels = 0
        self.held = threading.Event()
        self.release = threading.Event()
        self.scene_pub = self.create_publisher(SceneMsg, TOPIC_SCENE, STATE_QOS)
        self.server = ActionServer(self, PickPlace, 'pick_place', self.execute,
                                   cancel_callback=self.on_cancel,
                                   goal_callback=lambda g: GoalResponse.ACCEPT,
                                   callback_group=ReentrantCallbackGroup())
        self.publish_scene()

    def publish_scene(self) -> None:
        self.scene_pub.publish(scene_to_msg(self.objects, self.receptacles, self.where))

    def on_cancel(self, handle) -> CancelResponse:
        self.cancels += 1
        return CancelResponse.ACCEPT

    def execute(self, handle) -> PickPlace.Result:
        req = handle.request
        self.goals.append((req.object_name, req.receptacle, req.plan_revision, req.step_index))
        handle.publish_feedback(PickPlace.Feedback(phase='approach'))
        if req.object_name == self.hold and not self.release.is_set():
            self.held.set()
            self.release.wait(60)
        reason = self.fail.get((req.object_name, req.receptacle), '')
        if not reason:
            self.where[req.object_name] = req.receptacle
        self.results.append((req.object_name, req.receptacle, reason))
        self.publish_scene()
        if reason:
            handle.abort()
        else:
            handle.succeed()
        return PickPlace.Result(success=not reason, reason=reason or 'placed',
                                final_location=self.where[req.object_name])


OBJECTS = ['banana', 'toy car', 'magazine', 'apple']
RECEPTACLES = ['coffee table', 'storage box', 'shelf']


def plan_reply(where: Dict[str, str]) -> str:
    return 'Plan:\n' + '\n'.join(f'pick_and_place("{o}", "{where[o]}")' for o in OBJECTS)


def test_executor_external_replans_around_a_failing_arm(arm_graph):
    """Banana -> coffee table: receptacle_full; magazine: grasp_failed; both planned around."""
    graph = arm_graph
    stub = graph.node(StubArm(graph.context, OBJECTS, RECEPTACLES,
                              {('banana', 'coffee table'): 'receptacle_full',
                               ('magazine', 'shelf'): 'grasp_failed'}))
    rules = {'rules': [], 'default': plan_reply({'banana': 'coffee table', 'apple':
                                                 'coffee table', 'toy car': 'storage box',
                                                 'magazine': 'shelf'})}
    scripted = os.path.join(graph.folder, 'scripted.yaml')
    with open(scripted, 'w', encoding='utf-8') as out:
        yaml.safe_dump(rules, out)
    graph.start('executor', arm='external', max_retries='1')
    graph.start('replanner', backend='scripted', scripted_file=scripted, plan_timeout='60.0')
    pref_pub = graph.probe.create_publisher(PreferenceMsg, TOPIC_PREFERENCE, STATE_QOS)
    pref_pub.publish(preference_to_msg(Preference(
        'Put fruit on the coffee table, toys in the storage box, magazines on the shelf.')))
    probe = graph.probe

    def status_help():
        return [s.needs_help for s in probe.log['status'] if s.needs_help]

    def plan_says_so() -> bool:
        return any('needs_help' in line for p in probe.log['plan'] for line in p.diagnostics)

    graph.spin_until(lambda: stub.where['banana'] not in ('', 'coffee table')
                     and status_help() and plan_says_so() and stub.where['apple']
                     and stub.where['toy car'],
                     240, 'banana placed elsewhere, magazine reported, the rest placed')
    tries = [g for g in stub.goals if g[:2] == ('banana', 'coffee table')]
    assert len(tries) == 2, stub.goals  # first try + max_retries
    assert len([g for g in stub.goals if g[0] == 'magazine']) == 2, stub.goals
    assert status_help()[-1] == ['magazine: grasp_failed']
    finals = [d for d in probe.log['done'] if d.final and not d.success]
    assert {(d.object_name, d.reason) for d in finals} == {('banana', 'receptacle_full'),
                                                           ('magazine', 'grasp_failed')}
    last = probe.log['plan'][-1]
    assert 'magazine' not in {s.object_name for s in last.steps}
    notes = '\n'.join(last.diagnostics)
    assert 'magazine left out: grasp_failed' in notes and 'banana not to coffee table' in notes
    assert stub.cancels == 0


def test_new_plan_mid_action_is_adopted_after_the_result(arm_graph):
    graph = arm_graph
    stub = graph.node(StubArm(graph.context, OBJECTS, RECEPTACLES, {}, hold='banana'))
    graph.start('executor', arm='external')
    plans = graph.probe.create_publisher(Plan, TOPIC_PLAN, STATE_QOS)

    def plan(revision: int, steps) -> Plan:
        return Plan(revision=revision, steps=[PlacementStep(object_name=o, receptacle=r)
                                              for o, r in steps])

    plans.publish(plan(1, [('banana', 'coffee table'), ('toy car', 'storage box')]))
    graph.spin_until(stub.held.is_set, 60, 'the executor to start banana -> coffee table')
    plans.publish(plan(2, [('apple', 'shelf'), ('toy car', 'shelf')]))
    graph.spin_until(lambda: graph.probe.get_subscriptions_info_by_topic(TOPIC_PLAN)
                     and len(graph.probe.log['plan']) >= 2, 30, 'plan 2 on the wire')
    assert stub.goals == [('banana', 'coffee table', 1, 0)]  # nothing new while it runs
    stub.release.set()
    graph.spin_until(lambda: len(stub.results) >= 3, 60, 'the steps of plan 2')
    assert stub.results[0] == ('banana', 'coffee table', '')  # finished, not cut
    assert [g[2:] for g in stub.goals] == [(1, 0), (2, 0), (2, 1)]
    assert stub.where == {'banana': 'coffee table', 'toy car': 'shelf', 'apple': 'shelf',
                          'magazine': ''}
    assert stub.cancels == 0


def test_an_arm_that_never_finishes_is_cancelled_at_goal_timeout_and_the_plan_goes_on(
        arm_graph):
    graph = arm_graph
    stub = graph.node(StubArm(graph.context, OBJECTS, RECEPTACLES, {}, hold='banana'))
    graph.start('executor', arm='external', goal_timeout='3.0', max_retries='0')
    plans = graph.probe.create_publisher(Plan, TOPIC_PLAN, STATE_QOS)
    plans.publish(Plan(revision=1, steps=[
        PlacementStep(object_name='banana', receptacle='coffee table'),
        PlacementStep(object_name='toy car', receptacle='storage box')]))
    try:
        graph.spin_until(lambda: stub.where['toy car'] == 'storage box', 90,
                         'the step after the stuck one')
    finally:
        stub.release.set()  # let the stub's goal thread end
    stuck = [d for d in graph.probe.log['done'] if d.object_name == 'banana']
    assert [(d.success, d.reason, d.final) for d in stuck] == [(False, 'goal_timeout', True)]
    assert stub.cancels == 1
    assert [g[:2] for g in stub.goals] == [('banana', 'coffee table'), ('toy car', 'storage box')]


def docs_example(folder: str) -> str:
    """Write the example server of docs/REAL_ARM.md to a file; return its path."""
    with open(os.path.join(REPO, 'docs', 'REAL_ARM.md'), encoding='utf-8') as f:
        blocks = re.findall(r'```python\n(.*?)```', f.read(), flags=re.S)
    assert len(blocks) == 1, 'docs/REAL_ARM.md has one example server'
    path = os.path.join(folder, 'my_arm.py')
    with open(path, 'w', encoding='utf-8') as out:
        out.write(blocks[0])
    return path


def test_docs_example_server_drives_with_the_executor(arm_graph):
    graph = arm_graph
    script = docs_example(graph.folder)
    graph.start_script('my_arm', script)
    graph.start('executor', arm='external')
    plans = graph.probe.create_publisher(Plan, TOPIC_PLAN, STATE_QOS)
    plans.publish(Plan(revision=1, steps=[
        PlacementStep(object_name='apple', receptacle='fruit bowl'),
        PlacementStep(object_name='toy car', receptacle='storage box')]))
    probe = graph.probe
    graph.spin_until(lambda: len(probe.log['done']) >= 2, 60, 'two steps done')
    assert [(d.object_name, d.success, d.final_location) for d in probe.log['done']] == [
        ('apple', True, 'fruit bowl'), ('toy car', True, 'storage box')]
    graph.spin_until(lambda: probe.log['scene'] and latest_scene(probe)['toy car']
                     == 'storage box', 30, "the example server's /scene")


def test_external_executor_killed_mid_action_rechecks_it_against_the_scene(arm_graph):
    """The journal with arm:=external: the interrupted step is judged by the owner's /scene."""
    graph = arm_graph
    stub = graph.node(StubArm(graph.context, OBJECTS, RECEPTACLES, {}, hold='banana'))
    graph.start('executor', arm='external')
    plans = graph.probe.create_publisher(Plan, TOPIC_PLAN, STATE_QOS)
    plans.publish(Plan(revision=1, steps=[
        PlacementStep(object_name='banana', receptacle='coffee table'),
        PlacementStep(object_name='apple', receptacle='shelf')]))
    graph.spin_until(stub.held.is_set, 60, 'the executor to start banana -> coffee table')
    graph.procs.pop('executor').kill()   # dies mid-action: its intent stays open
    stub.release.set()                   # the arm finishes the goal all the same
    graph.spin_until(lambda: stub.results, 30, 'the arm to finish banana')
    graph.start('executor', arm='external')
    graph.spin_until(lambda: len(stub.goals) >= 2, 60, 'the restarted executor to go on')
    assert stub.goals == [('banana', 'coffee table', 1, 0), ('apple', 'shelf', 1, 1)]
    graph.spin_until(lambda: 'was interrupted by a restart: done' in graph.logs(), 30,
                     'the restart note in the executor log')
