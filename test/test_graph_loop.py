"""Graph tests in the launch_testing style: the real node executables as separate processes.

Each test module gets its own ROS_DOMAIN_ID (conftest), discovery on localhost only; the
scripted LLM backend and the in-memory world (`sim:=fake`) keep it fast and deterministic;
a test node asserts on the topics; every process gets SIGINT at the end (only after it is
up) and must exit 0.
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from typing import Callable, Dict, List

from planner_msgs.msg import ActionDone, GateDecision, Plan, PlannerStatus, Preference, Scene
import pytest
import rclpy
from rclpy.executors import SingleThreadedExecutor
from rclpy.node import Node
import rosenv
from std_msgs.msg import String
import yaml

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
    TOPIC_SCENE,
    TOPIC_STATUS,
)

OBJECTS = ['toy car', 'banana', 'toy robot', 'apple', 'picture book', 'lego brick']
RECEPTACLES = ['storage box', 'coffee table', 'shelf']
SUMMARY = 'Put the toys in the storage box, the fruit on the coffee table, the books on the shelf.'
TOYS = ('toy car', 'toy robot', 'lego brick')
REQUEST_SHELF = 'Actually, the toys go on the shelf.'
REQUEST_TABLE = 'Now put the toys on the coffee table.'
REQUEST_FRUIT = 'Please put the fruit on the shelf.'


def plan_text(toys_to: str, fruit_to: str = 'coffee table') -> str:
    """Return a scripted plan reply (a continuation, then a `Plan:` section that wins)."""
    where = {'banana': fruit_to, 'apple': fruit_to, 'picture book': 'shelf'}
    calls = [f'pick_and_place("{o}", "{where.get(o, toys_to)}")' for o in OBJECTS]
    return ' "shelf")\nPlan:\n' + '\n'.join(calls)


def scripted_file(folder: str) -> str:
    """Write the scripted LLM replies: newest request first, then the summary, then plan 0."""
    rules = [
        {'contains': REQUEST_FRUIT, 'reply': plan_text('coffee table', 'shelf')},
        {'contains': REQUEST_TABLE, 'reply': plan_text('coffee table')},
        {'contains': REQUEST_SHELF, 'reply': plan_text('shelf')},
        {'regex': r'# Summary:\s*$', 'reply': ' ' + SUMMARY},
    ]
    path = os.path.join(folder, 'scripted.yaml')
    with open(path, 'w', encoding='utf-8') as out:
        yaml.safe_dump({'rules': rules, 'default': plan_text('storage box')}, out)
    return path


def name_list(names) -> str:
    return '[' + ', '.join(names) + ']'


class Probe(Node):
    """The test node: records every topic of the graph, publishes /user_feedback."""

    def __init__(self, context, name: str = 'probe', **node_kwargs) -> None:
        super().__init__(name, context=context, **node_kwargs)
        self.log: Dict[str, List] = {k: [] for k in
                                     ('plan', 'done', 'gate', 'pref', 'status', 'scene')}
        subs = [(Plan, TOPIC_PLAN, 'plan', STATE_QOS),
                (ActionDone, TOPIC_ACTION_DONE, 'done', ACTION_DONE_QOS),
                (GateDecision, TOPIC_GATE, 'gate', GATE_QOS),
                (Preference, TOPIC_PREFERENCE, 'pref', STATE_QOS),
                (PlannerStatus, TOPIC_STATUS, 'status', STATE_QOS),
                (Scene, TOPIC_SCENE, 'scene', STATE_QOS)]
        for kind, topic, key, qos in subs:
            self.create_subscription(kind, topic, self.log[key].append, qos)
        self.feedback = self.create_publisher(String, TOPIC_FEEDBACK, FEEDBACK_QOS)


class Graph:
    """Spawn node processes on this test's domain and stop them with SIGINT."""

    def __init__(self, folder: str) -> None:
        self.folder = folder
        self.domain = int(os.environ['ROS_DOMAIN_ID'])
        self.procs: Dict[str, subprocess.Popen] = {}
        self.context = rclpy.Context()
        rclpy.init(context=self.context)
        self.executor = SingleThreadedExecutor(context=self.context)
        self.probe = Probe(self.context)
        self.executor.add_node(self.probe)

    def start(self, name: str, **params: str) -> None:
        cmd = [sys.executable, '-m', f'planner_pkg.nodes.{name}', '--ros-args']
        for key, value in params.items():
            cmd += ['-p', f'{key}:={value}']
        log = open(os.path.join(self.folder, f'{name}.log'), 'w', encoding='utf-8')
        self.procs[name] = subprocess.Popen(cmd, env=rosenv.child_env(self.domain),
                                            stdout=log, stderr=subprocess.STDOUT)

    def spin_until(self, predicate: Callable[[], bool], timeout: float, what: str) -> None:
        deadline = time.monotonic() + timeout
        while not predicate():
            if time.monotonic() > deadline:
                raise AssertionError(f'timed out after {timeout:g} s waiting for {what}\n'
                                     + self.logs())
            for name, proc in self.procs.items():
                assert proc.poll() is None, f'{name} exited early\n' + self.logs()
            self.executor.spin_once(timeout_sec=0.05)

    def wait_up(self, *names: str, timeout: float = 30.0) -> None:
        self.spin_until(lambda: set(names) <= set(self.probe.get_node_names()), timeout,
                        f'nodes {names} to appear')

    def logs(self) -> str:
        out = []
        for name in self.procs:
            with open(os.path.join(self.folder, f'{name}.log'), encoding='utf-8') as stream:
                out.append(f'--- {name} ---\n' + stream.read()[-3000:])
        return '\n'.join(out)

    def say(self, text: str) -> None:
        self.spin_until(lambda: self.probe.feedback.get_subscription_count() > 0, 30,
                        'a /user_feedback subscriber')
        self.probe.feedback.publish(String(data=text))

    def stop(self) -> Dict[str, int]:
        self.wait_up(*self.procs)  # signal a node only after it is up
        for proc in self.procs.values():
            if proc.poll() is None:
                proc.send_signal(signal.SIGINT)
        codes = {}
        for name, proc in self.procs.items():
            try:
                codes[name] = proc.wait(timeout=20)
            except subprocess.TimeoutExpired:
                proc.send_signal(signal.SIGUSR1)  # its threads' stacks go to its log
                try:
                    proc.wait(timeout=3)
                except subprocess.TimeoutExpired:
                    proc.kill()
                codes[name] = 'hung'
        self.executor.shutdown()
        self.probe.destroy_node()
        rclpy.try_shutdown(context=self.context)
        return codes

    def stop_cleanly(self) -> None:
        """Stop every process; each must exit 0."""
        codes = self.stop()
        assert all(code == 0 for code in codes.values()), f'exit codes {codes}\n{self.logs()}'

    def start_graph(self, scripted: str, step_time: float = 0.3, llm_delay: float = 0.0,
                    summarizer_last: bool = True, sim: str = 'fake') -> None:
        self.start('executor', sim=sim, objects=name_list(OBJECTS),
                   receptacles=name_list(RECEPTACLES), fake_step_time=str(step_time))
        self.start('replanner', backend='scripted', scripted_file=scripted,
                   llm_delay=str(llm_delay), plan_timeout='20.0')
        self.start('semantic_gate', rate_limit='0')
        if summarizer_last:
            self.wait_up('executor', 'replanner', 'semantic_gate', timeout=60)
        self.start('summarizer', backend='scripted', scripted_file=scripted,
                   examples=name_list(['toy train -> storage box', 'pear -> coffee table',
                                       'novel -> shelf']))


@pytest.fixture
def graph(tmp_path):
    g = Graph(str(tmp_path))
    yield g
    g.stop_cleanly()


def latest_scene(probe: Probe) -> Dict[str, str]:
    msg = probe.log['scene'][-1]
    return dict(zip(msg.objects, msg.object_locations))


def test_closed_loop_graph(graph):
    """Happy path, rephrase, rejection, feedback mid-task and a late joiner, on one graph."""
    probe = graph.probe
    graph.start_graph(scripted_file(graph.folder), step_time=0.25)
    # Happy path (the summarizer started last: nodes come up in any order).
    graph.spin_until(lambda: probe.log['plan'], 60, 'the first plan')
    first = probe.log['plan'][-1]
    assert first.revision == 1 and first.preference_revision == 0
    assert first.backend == 'scripted'
    assert {s.object_name for s in first.steps} == set(OBJECTS)
    graph.spin_until(lambda: len(probe.log['done']) >= 2, 30, 'two steps')

    # A rephrasing of the summary: a gate decision, no new preference, no new plan.
    graph.say('Toys go in the storage box, fruit on the coffee table and books on the shelf.')
    graph.spin_until(lambda: probe.log['gate'], 30, 'a gate decision')
    assert probe.log['gate'][-1].decision == 'rephrase', probe.log['gate'][-1]
    # A rejected request: reason on /gate_decision.
    graph.say('   ')
    graph.spin_until(lambda: len(probe.log['gate']) >= 2, 30, 'a second gate decision')
    rejected = probe.log['gate'][-1]
    assert rejected.decision == 'rejected' and rejected.reason == 'empty'
    assert rejected.preference_revision == 0

    # Feedback mid-execution: wait for a step to start after the next done, then interrupt.
    graph.spin_until(lambda: len(probe.log['done']) >= 3, 30, 'three steps')
    done_before = len(probe.log['done'])
    graph.say(REQUEST_SHELF)
    graph.spin_until(lambda: len(probe.log['plan']) >= 2, 30, 'the new plan')
    assert [p.revision for p in probe.log['plan']] == [1, 2], 'rephrase/reject replanned'
    new_plan = probe.log['plan'][-1]
    assert new_plan.preference_revision == 1
    # /gate_decision and /plan are separate topics: under load the plan can arrive first
    graph.spin_until(lambda: len(probe.log['gate']) >= 3, 30, 'the third gate decision')
    assert probe.log['gate'][-1].decision == 'new'
    # Once the plan is carried out the replanner has nothing left to plan: `idle`.
    graph.spin_until(lambda: probe.log['status'] and probe.log['status'][-1].state == 'idle'
                     and probe.log['scene']
                     and all(latest_scene(probe).get(o) for o in OBJECTS)
                     and all(latest_scene(probe)[o] == 'shelf' for o in TOYS), 40,
                     'the toys on the shelf')
    done = probe.log['done']
    # The step in progress completed (plan 1, success) and everything after is plan 2.
    first_new = next(i for i, d in enumerate(done) if d.plan_revision == 2)
    assert first_new >= done_before
    assert all(d.plan_revision == 2 for d in done[first_new:])
    assert all(d.success for d in done)
    final = latest_scene(probe)
    assert final['banana'] == 'coffee table' and final['picture book'] == 'shelf'

    # A late-joining node receives the current state from the transient-local topics.
    late = Probe(graph.context, 'late_probe')
    graph.executor.add_node(late)
    # /preference has two transient-local publishers (summarizer: revision 0, gate: 1) whose
    # samples arrive independently: wait for the newest, do not assume an order.
    graph.spin_until(lambda: late.log['plan'] and late.log['scene'] and late.log['status']
                     and any(p.revision == 1 for p in late.log['pref']), 20,
                     'the late joiner to catch up')
    assert late.log['plan'][-1].revision == 2
    assert max(p.revision for p in late.log['pref']) == 1
    assert late.log['status'][-1].state == 'idle'
    assert late.log['status'][-1].revision == 2
    assert dict(zip(late.log['scene'][-1].objects,
                    late.log['scene'][-1].object_locations)) == final
    graph.executor.remove_node(late)
    late.destroy_node()


def test_superseded_llm_call_yields_one_plan_for_the_latest(graph):
    probe = graph.probe
    graph.start_graph(scripted_file(graph.folder), step_time=0.5, llm_delay=1.0,
                      summarizer_last=False)
    graph.spin_until(lambda: probe.log['plan'], 60, 'the first plan')
    graph.say(REQUEST_SHELF)
    graph.spin_until(lambda: probe.log['status'] and probe.log['status'][-1].state
                     == 'planning', 20, 'the replanner to start planning')
    graph.say(REQUEST_TABLE)
    graph.say(REQUEST_FRUIT)
    graph.spin_until(lambda: len(probe.log['gate']) >= 3, 20, 'three gate decisions')
    assert [d.decision for d in probe.log['gate']] == ['new', 'new', 'new']
    graph.spin_until(lambda: len(probe.log['plan']) >= 2
                     and probe.log['status'][-1].state in ('ready', 'idle'), 30, 'the replan')
    # Let any stray plan of a superseded call surface before judging.
    deadline = time.monotonic() + 2.5
    graph.spin_until(lambda: time.monotonic() > deadline, 5, 'a quiet period')
    plans = probe.log['plan']
    assert [p.preference_revision for p in plans] == [0, 3], [p.revision for p in plans]
    final = {s.object_name: s.receptacle for s in plans[-1].steps}
    assert final['banana'] == 'shelf'  # the newest request, with the table request kept
    assert final['toy robot'] == 'coffee table'
