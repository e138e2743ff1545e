"""`say` as a real process against the real graph: taken, rephrased, rejected, no gate.

`say` calls the gate's submit_request and the replanner's get_plan; the answers are the ones
to its own request (by request id), and a failed planner is reported as soon as it says so.
"""

from __future__ import annotations

import re
import socket
import subprocess
import sys
import time

from planner_msgs.msg import Preference, Scene
from planner_msgs.srv import GetPlan
import rosenv
from test_graph_loop import (  # noqa: F401 (fixture)
    REQUEST_SHELF,
    SUMMARY,
    Graph,
    graph,
    scripted_file,
)

from planner_pkg.core.types import Preference as CorePreference
from planner_pkg.nodes.common import SERVICE_GET_PLAN, STATE_QOS, TOPIC_PREFERENCE, TOPIC_SCENE
from planner_pkg.nodes.conversions import preference_to_msg, scene_to_msg


def say(domain: int, *args: str, timeout: float = 90.0) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, '-m', 'planner_pkg.nodes.say', *args],
                          env=rosenv.child_env(domain), capture_output=True, text=True,
                          timeout=timeout)


def test_say_prints_decisions_and_the_new_plan(graph):  # noqa: F811 (fixture)
    probe = graph.probe
    graph.start_graph(scripted_file(graph.folder), step_time=0.4)
    graph.spin_until(lambda: probe.log['plan'], 60, 'the first plan')
    graph.wait_up('semantic_gate', 'replanner', 'executor', 'summarizer')

    taken = say(graph.domain, REQUEST_SHELF)
    assert taken.returncode == 0, taken.stdout + taken.stderr
    assert 'gate: new' in taken.stdout
    assert 'plan revision 2 for preference revision 1' in taken.stdout
    assert 'changes against plan revision 1' in taken.stdout
    assert 'shelf' in taken.stdout

    # the same text again: its own answer (a rephrasing), under another request id
    same = say(graph.domain, REQUEST_SHELF)
    assert same.returncode == 0, same.stdout + same.stderr
    assert 'gate: rephrase' in same.stdout, same.stdout
    ids = [request_id(taken.stdout), request_id(same.stdout)]
    assert ids[0] != ids[1], ids
    graph.spin_until(lambda: {d.request_id for d in probe.log['gate']} >= set(ids), 20,
                     'both ids on /gate_decision')
    by_id = {d.request_id: d.decision for d in probe.log['gate']}
    assert [by_id[i] for i in ids] == ['new', 'rephrase']
    assert get_plan(graph).plan.revision == 2

    again = say(graph.domain, 'The toys go on the shelf, actually.')
    assert again.returncode == 0, again.stdout + again.stderr
    assert 'gate: rephrase' in again.stdout and 'no replan' in again.stdout

    rejected = say(graph.domain, '   ')
    assert rejected.returncode == 1, rejected.stdout + rejected.stderr
    assert 'rejected: empty' in rejected.stdout
    graph.spin_until(lambda: len(probe.log['gate']) >= 4, 20, 'four gate decisions')
    assert [p.revision for p in probe.log['plan']][-1] == 2


def request_id(stdout: str) -> str:
    found = re.search(r'\[request ([\w-]+)\]', stdout)
    assert found, stdout
    return found.group(1)


def get_plan(g: Graph) -> GetPlan.Response:
    client = g.probe.create_client(GetPlan, SERVICE_GET_PLAN)
    g.spin_until(client.service_is_ready, 30, f'the {SERVICE_GET_PLAN} service')
    future = client.call_async(GetPlan.Request())
    g.spin_until(future.done, 30, f'the {SERVICE_GET_PLAN} answer')
    return future.result()


def closed_port() -> int:
    """Return a localhost port nothing listens on (bound, then released)."""
    with socket.socket() as sock:
        sock.bind(('127.0.0.1', 0))
        return sock.getsockname()[1]


def test_say_reports_a_failed_planner_at_once_with_its_detail(tmp_path):
    g = Graph(str(tmp_path))
    try:
        g.start('replanner', backend='openai', model='m', plan_timeout='40.0',
                base_url=f'http://127.0.0.1:{closed_port()}/v1')
        g.start('semantic_gate', rate_limit='0')
        scene = g.probe.create_publisher(Scene, TOPIC_SCENE, STATE_QOS)
        summary = g.probe.create_publisher(Preference, TOPIC_PREFERENCE, STATE_QOS)
        scene.publish(scene_to_msg(['toy car', 'banana'], ['shelf', 'storage box']))
        summary.publish(preference_to_msg(CorePreference(SUMMARY, history=[SUMMARY])))
        g.wait_up('replanner', 'semantic_gate', timeout=60)
        started = time.monotonic()
        failed = say(g.domain, '--plan-timeout', '120', REQUEST_SHELF)
        took = time.monotonic() - started
        print(f'say reported the failed planner after {took:.1f} s (plan_timeout 40, '
              '--plan-timeout 120)')
        assert failed.returncode == 4, failed.stdout + failed.stderr
        assert 'gate: new' in failed.stdout
        assert 'planning failed: cannot reach' in failed.stderr, failed.stderr
        # the failure came from the replanner's status, not from running out of time
        assert took < 40.0, took
        assert get_plan(g).status.state == 'failed'
    finally:
        codes = g.stop()
    assert codes == {'replanner': 0, 'semantic_gate': 0}, f'exit codes {codes}\n{g.logs()}'


def test_say_without_a_gate_exits_2_with_a_clear_message():
    with rosenv.isolated_domain() as domain:
        alone = say(domain, '--timeout', '2', 'put the toys on the shelf', timeout=60)
    assert alone.returncode == 2
    assert 'no semantic_gate is listening' in alone.stderr


def test_say_history_and_forget_without_a_gate_exit_2():
    with rosenv.isolated_domain() as domain:
        for flag in ('--history', '--forget'):
            alone = say(domain, '--timeout', '2', flag, timeout=60)
            assert alone.returncode == 2, alone.stdout + alone.stderr
            assert 'no semantic_gate answered' in alone.stderr
    both = say(0, '--history', 'put the toys on the shelf', timeout=60)
    assert both.returncode == 2 and 'give one request text' in both.stderr


def test_say_refuses_a_namespace_that_is_not_one():
    bad = say(0, '--namespace', 'robot 1', 'put the toys on the shelf', timeout=60)
    assert bad.returncode == 2 and 'is not a ROS namespace' in bad.stderr, bad.stderr
