"""The semantic gate as a real process: every request answered once, history kept across kill -9.

Graph tier: the real `semantic_gate` executable (real models), a test node that publishes the
example summary the way the summarizer does and floods or sends /user_feedback, and `say`.
Each test's PLANNER_STATE_DIR is its own (conftest), so restarts find that test's history.
"""

from __future__ import annotations

import collections
import os
import subprocess
import sys
import time
from typing import Dict, List

from planner_msgs.msg import PlannerStatus, Scene
from planner_msgs.msg import Preference as PreferenceMsg
from planner_msgs.srv import SubmitRequest
import rosenv
from std_msgs.msg import String
from test_graph_loop import OBJECTS, RECEPTACLES, SUMMARY, graph  # noqa: F401 (fixture)

from planner_pkg.core.types import Preference
from planner_pkg.nodes.common import (
    SERVICE_SUBMIT,
    STATE_QOS,
    TOPIC_GATE_STATUS,
    TOPIC_PREFERENCE,
    TOPIC_SCENE,
)
from planner_pkg.nodes.conversions import preference_to_msg

U1 = 'Actually, the toys go on the shelf.'
U2 = 'Put the fruit in the storage box.'
U3 = 'The books go on the coffee table.'


def start_gate(graph, **params: str) -> None:  # noqa: F811 (fixture name)
    """Start the gate; give the probe a /gate_status log and the summary publisher."""
    if not hasattr(graph, 'gate_status'):
        graph.gate_status = []
        graph.prefs_at_status = []   # how many /preference messages were in at each status

        def on_status(msg) -> None:
            graph.gate_status.append(msg)
            graph.prefs_at_status.append(len(graph.probe.log['pref']))

        graph.probe.create_subscription(PlannerStatus, TOPIC_GATE_STATUS, on_status, STATE_QOS)
        graph.summary = graph.probe.create_publisher(PreferenceMsg, TOPIC_PREFERENCE,
                                                     STATE_QOS)
        graph.summary.publish(preference_to_msg(Preference(SUMMARY, history=[SUMMARY])))
        # The scene the executor would publish: the gate grounds the rules it reads to it.
        graph.scene = graph.probe.create_publisher(Scene, TOPIC_SCENE, STATE_QOS)
        graph.scene.publish(Scene(objects=OBJECTS, receptacles=RECEPTACLES))
    graph.start('semantic_gate', **params)


# The gate loads torch, MiniLM and spaCy and warms them up: 6 s on an idle 2-core machine, 31 s
# measured with two busy loops beside the test legs, and a 90 s bound was once exceeded there.
# A bound, not a sleep: an idle machine goes on as soon as the gate says ready.
READY_WAIT = 240


def wait_ready(graph, since: int = 0) -> None:  # noqa: F811
    """Wait for `ready` on /gate_status after index `since`.

    After a restart (`since` > 0) the `ready` must follow the new gate's own `starting`: a
    status the killed gate had in flight can still arrive after it died.
    """
    def ready() -> bool:
        states = [s.state for s in graph.gate_status[since:]]
        if since:
            states = states[states.index('starting'):] if 'starting' in states else []
        return 'ready' in states

    graph.spin_until(ready, READY_WAIT, 'the gate to say ready on /gate_status')


def kill_gate(graph) -> None:  # noqa: F811
    """Kill -9 the gate and keep its log beside the next one."""
    proc = graph.procs.pop('semantic_gate')
    proc.kill()
    assert proc.wait(timeout=20) == -9
    log = os.path.join(graph.folder, 'semantic_gate.log')
    os.replace(log, log + '.killed')


def decisions_by_text(graph) -> Dict[str, List]:  # noqa: F811
    out: Dict[str, List] = collections.defaultdict(list)
    for decision in graph.probe.log['gate']:
        out[decision.text].append(decision)
    return out


def say(domain: int, *args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, '-m', 'planner_pkg.nodes.say', *args],
                          env=rosenv.child_env(domain), capture_output=True, text=True,
                          timeout=120)


def test_a_flood_gets_exactly_one_answer_per_request_and_sheds_with_a_reason(graph):  # noqa: F811
    count, rate = 300, 100.0
    start_gate(graph, rate_limit='0', queue_size='40')
    wait_ready(graph)
    graph.spin_until(lambda: graph.probe.feedback.get_subscription_count() > 0, 30,
                     'the gate to subscribe')
    texts = [f'Please put toy number {i} on the shelf.' for i in range(count)]
    started = time.monotonic()
    for i, text in enumerate(texts):
        graph.probe.feedback.publish(String(data=text))
        due = started + (i + 1) / rate
        graph.spin_until(lambda: time.monotonic() >= due, 5, 'the pace')  # noqa: B023
    graph.spin_until(lambda: len(graph.probe.log['gate']) >= count, 120,
                     f'{count} gate decisions')
    # one more request, into an empty queue: the gate answers in order on one writer, so a
    # second answer to any earlier request would have arrived before this one
    graph.probe.feedback.publish(String(data=U3))
    graph.spin_until(lambda: U3 in decisions_by_text(graph), 120, 'the answer to the last one')
    by_text = decisions_by_text(graph)
    assert by_text.pop(U3) and sorted(by_text) == sorted(texts), 'an answer missing or unasked'
    assert all(len(answers) == 1 for answers in by_text.values()), \
        [t for t, a in by_text.items() if len(a) != 1][:5]
    reasons = collections.Counter(d.reason for d in graph.probe.log['gate'])
    decided = count - reasons['overloaded']
    assert reasons['overloaded'] > 0, f'a 40-deep queue shed nothing at {rate:g}/s: {reasons}'
    assert decided >= 40, reasons
    assert all(d.decision == 'rejected' for d in graph.probe.log['gate']
               if d.reason == 'overloaded')


def test_submit_request_in_a_flood_is_answered_overloaded_not_left_hanging(graph):  # noqa: F811
    count, rate = 400, 200.0
    start_gate(graph, rate_limit='0', queue_size='5')
    wait_ready(graph)
    client = graph.probe.create_client(SubmitRequest, SERVICE_SUBMIT)
    graph.spin_until(lambda: graph.probe.feedback.get_subscription_count() > 0
                     and client.service_is_ready(), 30, 'the gate to subscribe and serve')
    calls = []
    started = time.monotonic()
    for i in range(count):
        graph.probe.feedback.publish(String(data=f'Please put toy number {i} on the shelf.'))
        if i % 40 == 20:
            calls.append(client.call_async(SubmitRequest.Request(
                text=f'Put book number {i} in the storage box.', skip_plan=True)))
        due = started + (i + 1) / rate
        graph.spin_until(lambda: time.monotonic() >= due, 5, 'the pace')  # noqa: B023
    graph.spin_until(lambda: all(c.done() for c in calls), 60, 'every submit_request answer')
    answers = [c.result() for c in calls]
    assert len({a.request_id for a in answers}) == len(calls) and all(a.request_id
                                                                      for a in answers)
    reasons = collections.Counter(a.reason for a in answers)
    assert reasons['overloaded'] > 0, f'a 5-deep queue in a {rate:g}/s flood: {reasons}'
    assert all(a.decision == 'rejected' for a in answers if a.reason == 'overloaded')
    ids = {a.request_id for a in answers}
    graph.spin_until(lambda: ids <= {d.request_id for d in graph.probe.log['gate']}, 60,
                     'the service answers on /gate_decision too')
    topic = {d.request_id: (d.decision, d.reason) for d in graph.probe.log['gate']}
    assert all(topic[a.request_id] == (a.decision, a.reason) for a in answers)


def test_requests_sent_as_soon_as_the_gate_subscribes_are_all_answered(graph):  # noqa: F811
    """Usually sent during warm-up (/gate_status `starting`); test_node_gate holds it for sure."""
    start_gate(graph)
    graph.spin_until(lambda: graph.probe.feedback.get_subscription_count() > 0, 90,
                     'the gate to subscribe')
    states = [s.state for s in graph.gate_status]
    texts = [U1, U2, U3, '   ']
    for text in texts:
        graph.probe.feedback.publish(String(data=text))
    graph.spin_until(lambda: len(graph.probe.log['gate']) >= len(texts), 60,
                     'an answer to every early request')
    by_text = decisions_by_text(graph)
    assert [len(by_text[t.strip()]) for t in texts] == [1, 1, 1, 1], (states, by_text)
    assert [by_text[t][0].decision for t in (U1, U2, U3)] == ['new', 'new', 'new']
    assert [by_text[t][0].preference_revision for t in (U1, U2, U3)] == [1, 2, 3]


def test_kill_9_and_restart_restores_the_whole_history(graph):  # noqa: F811
    probe = graph.probe
    start_gate(graph, rate_limit='0')
    wait_ready(graph)
    graph.spin_until(lambda: probe.feedback.get_subscription_count() > 0, 30, 'the gate')
    for text in (U1, U2):
        probe.feedback.publish(String(data=text))
    graph.spin_until(lambda: max([p.revision for p in probe.log['pref']] + [0]) >= 2, 60,
                     'preference revision 2')
    # a burst in flight when the gate dies: what was announced must survive
    burst = [f'Now put the toy number {i} in the storage box.' for i in range(20)]
    for text in burst:
        probe.feedback.publish(String(data=text))
    graph.spin_until(lambda: len(probe.log['gate']) >= 4, 60, 'a few burst decisions')
    kill_gate(graph)
    announced = max(p.revision for p in probe.log['pref'])
    before = probe.log['pref'][-1]
    accepted = [d.text for d in probe.log['gate'] if d.decision == 'new']
    seen_prefs, seen_status = len(probe.log['pref']), len(graph.gate_status)

    start_gate(graph, rate_limit='0')
    wait_ready(graph, seen_status)
    # from the new gate's `starting` on: what the killed gate had in flight came before it
    states = [st.state for st in graph.gate_status]
    seen_prefs = graph.prefs_at_status[states.index('starting', seen_status)]
    graph.spin_until(lambda: any(p.revision >= announced for p in probe.log['pref'][seen_prefs:]),
                     30, 'the restored preference on /preference')
    after = probe.log['pref'][seen_prefs:]
    assert all(p.revision >= announced for p in after), [p.revision for p in after]
    # the killed gate may have recorded one more revision than it managed to publish
    restored = min(after, key=lambda p: p.revision)
    assert list(restored.history)[:len(before.history)] == list(before.history)
    assert list(restored.history)[:3] == [SUMMARY, U1, U2]
    assert set(accepted) <= set(restored.history), 'an accepted request was lost'
    assert restored.rules, 'the rules did not come back'

    # the next requests are compared against the restored history
    seen = len(probe.log['gate'])
    probe.feedback.publish(String(data='The toys go on the shelf, actually.'))
    probe.feedback.publish(String(data=U3))
    graph.spin_until(lambda: len(probe.log['gate']) >= seen + 2, 60, 'two more decisions')
    rephrase, new = probe.log['gate'][seen:seen + 2]
    assert rephrase.decision == 'rephrase' and rephrase.matched == U1, rephrase
    assert new.decision == 'new' and new.preference_revision == restored.revision + 1
    graph.spin_until(lambda: probe.log['pref'][-1].revision == restored.revision + 1, 30,
                     'the next revision')
    assert list(probe.log['pref'][-1].history) == list(restored.history) + [U3]


def test_say_history_and_forget_are_recorded_and_survive_a_restart(graph):  # noqa: F811
    probe = graph.probe
    start_gate(graph)
    wait_ready(graph)
    taken = say(graph.domain, '--no-plan', U1)
    assert taken.returncode == 0 and 'gate: new' in taken.stdout, taken.stdout + taken.stderr
    forgot = say(graph.domain, '--forget')
    assert forgot.returncode == 0, forgot.stdout + forgot.stderr
    assert 'preference revision 2: back to the example summary' in forgot.stdout
    graph.spin_until(lambda: probe.log['pref'] and probe.log['pref'][-1].revision == 2, 30,
                     'the reset preference')
    reset = probe.log['pref'][-1]
    assert list(reset.history) == [SUMMARY] and reset.source == 'summary'
    history = say(graph.domain, '--history')
    assert history.returncode == 0, history.stdout + history.stderr
    lines = history.stdout.splitlines()
    assert 'current revision 2' in lines[0]
    assert [line.split()[0] for line in lines[1:]] == ['0', '1', '2']
    assert 'summary' in lines[1] and U1 in lines[2] and 'back to the example summary' in lines[3]

    stopped = graph.procs.pop('semantic_gate')
    stopped.send_signal(2)
    assert stopped.wait(timeout=20) == 0
    graph.spin_until(lambda: probe.feedback.get_subscription_count() == 0, 30,
                     'the gate to stop')
    seen_status = len(graph.gate_status)
    start_gate(graph)
    wait_ready(graph, seen_status)
    again = say(graph.domain, '--history')
    assert again.stdout.splitlines()[1:] == lines[1:], again.stdout
    taken = say(graph.domain, '--no-plan', U1)   # forgotten, so new again
    assert taken.returncode == 0 and 'gate: new' in taken.stdout, taken.stdout + taken.stderr
    graph.spin_until(lambda: probe.log['pref'][-1].revision == 3, 30, 'revision 3')
    assert list(probe.log['pref'][-1].history) == [SUMMARY, U1]
