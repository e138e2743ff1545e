"""Backend faults against the real replanner executable: it stays up and says what happened.

A missing Gemini key and a hanging OpenAI-compatible server (the fake server of
`fake_llm_server`, in this process): `/planner_status` reports `failed` with the sentence,
within plan_timeout + 5 s; the process stays alive, plans on the next preference and exits 0
on SIGINT.
"""

from __future__ import annotations

import re
import time

from fake_llm_server import FakeServer, chat_reply
from planner_msgs.msg import Preference, Scene
import pytest
from test_graph_loop import Graph

from planner_pkg.core.types import Preference as CorePreference
from planner_pkg.nodes.common import STATE_QOS, TOPIC_PREFERENCE, TOPIC_SCENE
from planner_pkg.nodes.conversions import preference_to_msg, scene_to_msg

OBJECTS = ['ball', 'cup']
RECEPTACLES = ['shelf', 'sink']
REPLY = ' "shelf")\nPlan:\npick_and_place("ball", "shelf")\npick_and_place("cup", "sink")'
SUMMARY = 'Balls on the shelf, cups in the sink.'
PLAN_TIMEOUT = 10.0


@pytest.fixture
def graph(tmp_path, monkeypatch):
    for key in ('GEMINI_API_KEY', 'GOOGLE_API_KEY'):
        monkeypatch.delenv(key, raising=False)
    g = Graph(str(tmp_path))
    g.scene = g.probe.create_publisher(Scene, TOPIC_SCENE, STATE_QOS)
    g.pref = g.probe.create_publisher(Preference, TOPIC_PREFERENCE, STATE_QOS)
    yield g
    codes = g.stop()
    assert codes == {'replanner': 0}, f'exit codes {codes}\n{g.logs()}'


def publish_state(g: Graph, revision: int) -> None:
    g.scene.publish(scene_to_msg(OBJECTS, RECEPTACLES))
    history = [SUMMARY] + [f'request {k}' for k in range(1, revision + 1)]
    g.pref.publish(preference_to_msg(CorePreference(
        SUMMARY, revision=revision, source='feedback' if revision else 'summary',
        history=history)))


def states(g: Graph):
    return [s.state for s in g.probe.log['status']]


def test_a_missing_key_is_one_sentence_on_the_status_and_the_node_stays_up(graph):
    spawned = time.monotonic()
    graph.start('replanner', backend='gemini')
    graph.spin_until(lambda: 'failed' in states(graph), 65, 'failed on /planner_status')
    print(f'missing key: failed {time.monotonic() - spawned:.1f} s after the spawn')
    failed = graph.probe.log['status'][-1]
    assert 'GEMINI_API_KEY' in failed.detail, failed.detail
    assert failed.detail.count('. ') == 0  # one sentence
    publish_state(graph, 0)  # a request is answered the same way, and the node lives on
    graph.spin_until(lambda: states(graph).count('failed') >= 2, 30, 'a second failed')
    assert graph.probe.log['plan'] == []
    log = open(f'{graph.folder}/replanner.log', encoding='utf-8').read()
    assert 'Traceback' not in log
    assert len(re.findall(r'cannot plan with the gemini backend', log)) == 1, log


def test_a_hanging_server_is_failed_within_plan_timeout_and_the_next_preference_plans(graph):
    server = FakeServer()
    try:
        server.hang()
        server.default = (200, chat_reply(REPLY), 'application/json', 0.0)
        # 10 s, not 3: the next preference's call to this in-process server must also fit in
        # it, and under load (fresh-clone CI, load 7-15) it took over 3 s and failed.
        graph.start('replanner', backend='openai', base_url=server.url + '/v1', model='m',
                    plan_timeout=str(PLAN_TIMEOUT))
        graph.wait_up('replanner', timeout=60)
        publish_state(graph, 0)
        graph.spin_until(lambda: 'planning' in states(graph), 60, 'planning')
        planning_at = time.monotonic()
        graph.spin_until(lambda: states(graph)[-1] == 'failed', 30, 'failed')
        took = time.monotonic() - planning_at
        print(f'hanging server: failed {took:.2f} s after planning was seen '
              f'(plan_timeout {PLAN_TIMEOUT})')
        assert took < PLAN_TIMEOUT + 5.0
        assert 'plan_timeout' in graph.probe.log['status'][-1].detail
        publish_state(graph, 1)
        graph.spin_until(lambda: graph.probe.log['plan']
                         and graph.probe.log['plan'][-1].preference_revision == 1, 30,
                         'the plan for the next preference')
        assert len(server.requests) == 2, 'the timed-out call went on calling the server'
    finally:
        server.close()
