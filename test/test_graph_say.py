"""`say` as a real process against the real graph: taken, rephrased, rejected, no gate."""

from __future__ import annotations

import subprocess
import sys

import rosenv
from test_graph_loop import REQUEST_SHELF, graph, scripted_file  # noqa: F401 (fixture)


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

    again = say(graph.domain, 'The toys go on the shelf, actually.')
    assert again.returncode == 0, again.stdout + again.stderr
    assert 'gate: rephrase' in again.stdout and 'no replan' in again.stdout

    rejected = say(graph.domain, '   ')
    assert rejected.returncode == 1, rejected.stdout + rejected.stderr
    assert 'rejected: empty' in rejected.stdout
    graph.spin_until(lambda: len(probe.log['gate']) >= 3, 20, 'three gate decisions')
    assert [p.revision for p in probe.log['plan']][-1] == 2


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
