"""Graph tests of crashes: kill -9 the replanner or the executor, restart it, lose nothing.

The real node processes on the fake world (`sim:=fake`, one step = `fake_step_time`) and the
scripted LLM, as in test_graph_loop. Every node keeps its state under the test's own
PLANNER_STATE_DIR (conftest), so a restarted process restores from the same folder. Each test
says what was lost (nothing: the final world is what the final plan wants) and what was
repeated (no action beyond the one the crash interrupted), from /action_done and from the
executor's action journal.
"""

from __future__ import annotations

import collections
import os
import signal
import sqlite3
import time
from typing import Dict, List, Optional

from test_graph_loop import (  # noqa: F401 (graph is a fixture)
    OBJECTS,
    RECEPTACLES,
    REQUEST_SHELF,
    REQUEST_TABLE,
    TOYS,
    graph,
    latest_scene,
    name_list,
    scripted_file,
)

REPLANNER = dict(backend='scripted', plan_timeout='20.0')


def restart(g, name: str, **params: str) -> float:
    """Kill -9 a node process (no clean-up of any kind), start it again; return the kill time."""
    proc = g.procs.pop(name)
    proc.send_signal(signal.SIGKILL)
    assert proc.wait(timeout=20) == -signal.SIGKILL
    killed = time.time()
    log = os.path.join(g.folder, f'{name}.log')
    os.replace(log, os.path.join(g.folder, f'{name}.before-kill.log'))
    g.start(name, **params)
    return killed


def stamp(msg) -> float:
    return msg.header.stamp.sec + msg.header.stamp.nanosec * 1e-9


def restored_scene(g, killed: float):
    """Wait for the restarted executor's first /scene received; return it and its stamp.

    It is the oldest stamped after the kill (samples the killed process sent may still arrive,
    or never). A probe that matches the new publisher late gets only its newest sample (depth
    1), which may already show steps done after the restart.
    """
    def after():
        return [m for m in g.probe.log['scene'] if stamp(m) > killed]

    g.spin_until(after, 60, 'the restored scene')
    first = min(after(), key=stamp)
    return dict(zip(first.objects, first.object_locations)), stamp(first)


def executor_params(step_time: float) -> Dict[str, str]:
    return dict(sim='fake', objects=name_list(OBJECTS), receptacles=name_list(RECEPTACLES),
                fake_step_time=str(step_time))


def journal(state_dir) -> List[dict]:
    """Return the executor's journal rows (reads only, beside the running writer)."""
    path = os.path.join(str(state_dir), 'executor.sqlite3')
    if not os.path.exists(path):
        return []
    with sqlite3.connect(path, timeout=10.0) as conn:
        conn.row_factory = sqlite3.Row
        return [dict(r) for r in conn.execute('SELECT * FROM actions ORDER BY seq')]


def open_intents(rows: List[dict]) -> List[dict]:
    closed = {r['intent'] for r in rows if r['kind'] == 'outcome'}
    return [r for r in rows if r['kind'] == 'intent' and r['seq'] not in closed]


def wanted(plans) -> Dict[str, str]:
    """Return where the plans, applied in order, want every object."""
    want: Dict[str, str] = {}
    for plan in plans:
        want.update({s.object_name: s.receptacle for s in plan.steps})
    return want


def finished(probe, plan) -> bool:
    """Return True when /action_done covers every step of `plan` and /scene shows it."""
    steps = {d.step_index for d in probe.log['done'] if d.plan_revision == plan.revision}
    return (steps == set(range(len(plan.steps))) and probe.log['scene']
            and all(latest_scene(probe).get(s.object_name) == s.receptacle
                    for s in plan.steps))


def assert_nothing_repeated(probe, rows: List[dict], interrupted: Optional[dict] = None):
    """No step done twice on /action_done; one intent per step, but for the interrupted one."""
    done = collections.Counter((d.plan_revision, d.step_index) for d in probe.log['done'])
    assert all(n == 1 for n in done.values()), done
    intents = collections.Counter((r['plan_revision'], r['step_index'])
                                  for r in rows if r['kind'] == 'intent')
    allowed = {} if interrupted is None else {
        (interrupted['plan_revision'], interrupted['step_index']): 2}
    extra = {k: n for k, n in intents.items() if n > allowed.get(k, 1)}
    assert not extra, f'actions repeated: {extra}'
    assert all(d.success for d in probe.log['done'])
    assert not open_intents(rows)


def assert_nothing_lost(probe, plans) -> None:
    want = wanted(plans)
    assert set(want) == set(OBJECTS)
    assert latest_scene(probe) == want


def tidy_first_plan(g, step_time: float, gate: bool = True):
    """Start the graph (without the gate when no request is made) and wait for plan 1."""
    probe = g.probe
    if gate:
        g.start_graph(scripted_file(g.folder), step_time=step_time)
    else:
        scripted = scripted_file(g.folder)
        g.start('executor', **executor_params(step_time))
        g.start('replanner', scripted_file=scripted, **REPLANNER)
        g.start('summarizer', backend='scripted', scripted_file=scripted,
                examples=name_list(['toy train -> storage box', 'pear -> coffee table']))
    g.spin_until(lambda: probe.log['plan'], 60, 'the first plan')
    first = probe.log['plan'][-1]
    assert first.revision == 1
    return first


def test_replanner_killed_idle_numbers_on(graph, state_dir):  # noqa: F811 (fixture)
    probe = graph.probe
    first = tidy_first_plan(graph, 0.1)
    graph.spin_until(lambda: finished(probe, first), 60, 'the first plan carried out')
    graph.say(REQUEST_SHELF)
    graph.spin_until(lambda: probe.log['plan'][-1].preference_revision == 1, 30, 'a replan')
    second = probe.log['plan'][-1]
    graph.spin_until(lambda: finished(probe, second), 60, 'the first request carried out')
    restart(graph, 'replanner', scripted_file=scripted_file(graph.folder), **REPLANNER)
    # The restarted replanner republishes its stored plan (revision 2) and plans nothing new.
    graph.spin_until(lambda: len(probe.log['plan']) >= 3, 60, 'the restored plan')
    assert [(p.revision, p.preference_revision) for p in probe.log['plan']] == \
        [(1, 0), (2, 1), (2, 1)]
    graph.say(REQUEST_TABLE)
    graph.spin_until(lambda: probe.log['plan'][-1].preference_revision == 2, 30,
                     'the replan after the restart')
    third = probe.log['plan'][-1]
    assert third.revision == 3, [p.revision for p in probe.log['plan']]
    graph.spin_until(lambda: finished(probe, third), 60, 'the request carried out')
    assert all(latest_scene(probe)[toy] == 'coffee table' for toy in TOYS)
    assert_nothing_lost(probe, [first, second, third])
    assert_nothing_repeated(probe, journal(state_dir))


def test_replanner_killed_mid_plan_plans_the_request(graph, state_dir):  # noqa: F811 (fixture)
    probe = graph.probe
    graph.start_graph(scripted_file(graph.folder), step_time=0.1, llm_delay=2.0)
    graph.spin_until(lambda: probe.log['plan'], 60, 'the first plan')
    first = probe.log['plan'][-1]
    # Idle first, so that no /action_done tells the restarted replanner the revision.
    graph.spin_until(lambda: finished(probe, first), 60, 'the first plan carried out')
    graph.say(REQUEST_SHELF)
    graph.spin_until(lambda: probe.log['status'] and probe.log['status'][-1].state == 'planning'
                     and probe.log['status'][-1].preference_revision == 1, 30,
                     'the replanner planning the request')
    restart(graph, 'replanner', scripted_file=scripted_file(graph.folder), **REPLANNER)
    graph.spin_until(lambda: probe.log['plan'][-1].preference_revision == 1, 60,
                     'the request planned by the restarted replanner')
    second = probe.log['plan'][-1]
    assert second.revision == 2, [p.revision for p in probe.log['plan']]
    assert sorted({p.revision for p in probe.log['plan']}) == [1, 2]
    graph.spin_until(lambda: finished(probe, second), 60, 'the request carried out')
    assert all(latest_scene(probe)[toy] == 'shelf' for toy in TOYS)
    assert_nothing_lost(probe, [first, second])
    assert_nothing_repeated(probe, journal(state_dir))


def test_executor_killed_mid_action_resumes(graph, state_dir):  # noqa: F811 (fixture)
    probe = graph.probe
    first = tidy_first_plan(graph, 1.5, gate=False)
    graph.spin_until(lambda: len(probe.log['done']) >= 2, 60, 'two steps')

    def just_started() -> bool:  # an action began less than a second ago: kill it midway
        cut = open_intents(journal(state_dir))
        return bool(cut) and time.time() - cut[-1]['time'] < 1.0

    graph.spin_until(just_started, 30, 'an action in progress')
    killed = restart(graph, 'executor', **executor_params(1.5))
    rows = journal(state_dir)
    [cut] = open_intents(rows)
    placed = {r['object_name']: r['receptacle'] for r in rows
              if r['kind'] == 'outcome' and r['success']}
    assert cut['object_name'] not in placed
    restored, when = restored_scene(graph, killed)
    graph.spin_until(lambda: all(latest_scene(probe).get(s.object_name) == s.receptacle
                                 for s in first.steps), 60, 'the plan carried out')
    rows = journal(state_dir)
    # The restarted executor's /scene is the world as the journal left it (plus any step the
    # new process finished before that sample).
    since = {r['object_name']: r['receptacle'] for r in rows if r['kind'] == 'outcome'
             and r['success'] and killed < r['time'] <= when}
    assert {o: w for o, w in restored.items() if w} == {**placed, **since}, rows
    assert_nothing_lost(probe, [first])
    assert_nothing_repeated(probe, rows, interrupted=cut)
    # The interrupted step was re-checked (not in place: the crash lost it) and done again.
    closing = [r for r in rows if r['intent'] == cut['seq']]
    assert [r['reason'] for r in closing] == ['interrupted']
    assert [p.revision for p in probe.log['plan']] == [1], 'the restart caused a replan'


def test_executor_killed_idle_moves_nothing_more(graph, state_dir):  # noqa: F811 (fixture)
    probe = graph.probe
    first = tidy_first_plan(graph, 0.1)
    graph.spin_until(lambda: finished(probe, first), 60, 'the first plan carried out')
    before = latest_scene(probe)
    killed = restart(graph, 'executor', **executor_params(0.1))
    assert restored_scene(graph, killed)[0] == before
    graph.say(REQUEST_SHELF)
    graph.spin_until(lambda: probe.log['plan'][-1].preference_revision == 1, 30, 'the replan')
    second = probe.log['plan'][-1]
    graph.spin_until(lambda: finished(probe, second), 60, 'the request carried out')
    rows = journal(state_dir)
    assert_nothing_lost(probe, [first, second])
    assert_nothing_repeated(probe, rows)
    # After the restart only the request's moves were made: every toy, nothing else.
    moved = [r['object_name'] for r in rows if r['kind'] == 'intent' and r['plan_revision'] == 2]
    assert sorted(moved) == sorted(TOYS)
