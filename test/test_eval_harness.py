"""The evaluation protocols: TidyBot scoring, single, dynamic and replay, every strategy."""

import json

import pytest

from planner_pkg.core.backends import make_llm, make_planner
from planner_pkg.core.data import dataset_path, load_scenarios
from planner_pkg.core.prompts import strategies
from planner_pkg.core.types import Placement
from planner_pkg.evaluation.runner import (
    interrupt_after,
    run_dynamic,
    run_replay,
    run_single,
    score_placements,
)

STRATEGIES = strategies()


def P(o, r):
    return Placement(o, r)


def test_score_placements_the_tidybot_way():
    truth = [P('o1', 'r1'), P('o2', 'r2')]
    assert score_placements([P('o1', 'r1'), P('o2', 'r2')], truth) == ([True, True], 1.0)
    assert score_placements([P('o1', 'r2'), P('o2', 'r2')], truth) == ([False, True], 0.5)
    assert score_placements([P('o3', 'r1'), P('o2', 'r2')], truth) == ([False, True], 0.5)
    assert score_placements([P('o1', 'r1'), P('o1', 'r1')], truth) == ([True, False], 0.5)
    assert score_placements([], truth) == ([], 0.0)


def query(prompt):
    tail = prompt.rsplit('\nobjects = ', 1)[1]
    objects = json.loads(tail.split('\n', 1)[0])
    receptacles = json.loads(tail.split('receptacles = ', 1)[1].split('\n', 1)[0])
    return objects, receptacles


def reply_with(prompt, choose):
    """Answer in the prompt's format, placing each object with choose(object, receptacles)."""
    objects, receptacles = query(prompt)
    lines = [f'pick_and_place("{o}", "{choose(o, receptacles)}")' for o in objects]
    if prompt.endswith('",'):
        return ' "' + choose(objects[0], receptacles) + '")\n' + '\n'.join(lines[1:])
    return 'Plan:\n' + '\n'.join(lines)


def first_receptacle(prompt):
    return reply_with(prompt, lambda o, rs: rs[0])


class Recorder:
    """Wrap a backend and keep every prompt/completion pair (the replay file format)."""

    def __init__(self, inner):
        self.inner, self.name, self.model, self.records = inner, inner.name, 'recorded', []

    def generate(self, prompt, stop=None, max_tokens=256, temperature=0.0):
        reply = self.inner.generate(prompt, stop, max_tokens, temperature)
        self.records.append({'prompt': prompt, 'completion': reply, 'model': 'recorded'})
        return reply


class NoFill:
    def assign(self, objects, receptacles, preference):
        raise AssertionError(f'nothing should need filling: {objects}')


@pytest.fixture(scope='module')
def scenarios():
    return load_scenarios(dataset_path('tidybot'))[:4]


def expected_first_receptacle(scenarios):
    scores = [sum(p.receptacle == s.receptacles[0] for p in s.unseen_placements)
              / len(s.unseen_placements) for s in scenarios]
    return sum(scores) / len(scores)


@pytest.mark.parametrize('strategy', STRATEGIES)
def test_single_runs_every_strategy_on_scripted_then_replay(strategy, scenarios, tmp_path):
    recorder = Recorder(make_llm('scripted', reply_fn=first_receptacle))
    planner = make_planner('scripted', strategy=strategy, llm=recorder, samples=2,
                           fallback=NoFill())
    scripted = run_single(scenarios, planner, preference='human', progress=False)
    expected = expected_first_receptacle(scenarios)
    assert scripted['aggregated']['accuracy'] == pytest.approx(expected)
    assert len(scripted['per_scenario']) == len(scenarios)
    assert set(scripted['aggregated']['by_tag']) == {t for s in scenarios for t in s.tags}
    # the same prompts through the replay backend give the same numbers
    recording = tmp_path / 'recorded.json'
    recording.write_text(json.dumps(recorder.records))
    replayed = make_planner('replay', strategy=strategy, path=str(recording), samples=2,
                            fallback=NoFill())
    again = run_single(scenarios, replayed, preference='human', progress=False)
    assert again['aggregated']['accuracy'] == scripted['aggregated']['accuracy']
    assert [r['wrong'] for r in again['per_scenario']] == \
        [r['wrong'] for r in scripted['per_scenario']]


def test_single_summary_and_examples_preferences(scenarios):
    summaries = []

    def summarizer(examples, receptacles):
        summaries.append(len(examples))
        return 'Put things away.'

    planner = make_planner('scripted', llm=make_llm('scripted', reply_fn=first_receptacle),
                           fallback=NoFill())
    result = run_single(scenarios, planner, preference='summary', summarizer=summarizer,
                        progress=False)
    assert summaries == [len(s.seen_placements) for s in scenarios]
    assert {r['preference'] for r in result['per_scenario']} == {'Put things away.'}
    llm = make_llm('scripted', reply_fn=first_receptacle)
    planner = make_planner('scripted', llm=llm, fallback=NoFill())
    examples = run_single(scenarios, planner, preference='examples', progress=False)
    assert {r['preference'] for r in examples['per_scenario']} == {''}
    seen = scenarios[0].seen_placements[0]
    assert f'{seen.object_name} -> {seen.receptacle}' in llm.calls[0][0]


def test_interrupt_point_is_seeded_and_in_range():
    dynamic = load_scenarios(dataset_path('dynamic_dev'))
    for s in dynamic:
        k = interrupt_after(s, 3)
        assert 1 <= k < len(s.unseen_objects) and k == interrupt_after(s, 3)
    assert [interrupt_after(s, 1) for s in dynamic] != [interrupt_after(s, 2) for s in dynamic]


def oracle(scenario_list, moves=True):
    """Place by the original truth, or by the updated truth once a new request is in the prompt.

    With moves=False, objects already put away are left where they are.
    """
    original, updated = {}, {}
    for s in scenario_list:  # keyed by scene too: one object name recurs across scenarios
        key = tuple(s.receptacles)
        original.update({(key, p.object_name): p.receptacle for p in s.unseen_placements})
        updated.update({(key, p.object_name): p.receptacle for p in s.updated_placements})

    def reply(prompt):
        block = prompt.rsplit('\nobjects = ', 1)[0].rsplit('\n\n', 1)[-1]
        replanning = '# New request:' in block
        placed = block.split('# Already put away: ', 1)[1] if 'Already put' in block else ''

        def choose(o, rs):
            truth = updated if replanning else original
            if not moves and f'"{o}" in the' in placed:
                truth = original
            return truth[(tuple(rs), o)]
        return reply_with(prompt, choose)
    return reply


def test_dynamic_closed_loop_open_loop_and_unmoved_objects():
    dynamic = load_scenarios(dataset_path('dynamic_dev'))[:6] + \
        load_scenarios(dataset_path('dynamic_dev'))[-6:]
    planner = make_planner('scripted', strategy='cot',
                           llm=make_llm('scripted', reply_fn=oracle(dynamic)), fallback=NoFill())
    result = run_dynamic(dynamic, planner, seed=0, progress=False)
    agg = result['aggregated']
    assert agg['accuracy'] == 1.0
    open_loop = [sum(u.receptacle == o.receptacle for u, o in
                     zip(s.updated_placements, s.unseen_placements)) / len(s.unseen_objects)
                 for s in dynamic]
    assert agg['open_loop_accuracy'] == pytest.approx(sum(open_loop) / len(open_loop))
    assert set(agg['by_kind']) == {s.kind for s in dynamic}
    assert any(r['moved'] for r in result['per_scenario'])
    # a planner that never moves what is already placed loses exactly those objects
    lazy = make_planner('scripted', strategy='cot',
                        llm=make_llm('scripted', reply_fn=oracle(dynamic, moves=False)),
                        fallback=NoFill())
    stuck = run_dynamic(dynamic, lazy, seed=0, progress=False)
    for s, row in zip(dynamic, stuck['per_scenario']):
        k = interrupt_after(s, 0)
        lost = sum(o.receptacle != u.receptacle
                   for o, u in zip(s.unseen_placements[:k], s.updated_placements[:k]))
        assert row['accuracy'] == pytest.approx(1 - lost / len(s.unseen_objects))
        assert row['moved'] == []


def test_replay_reproduces_tidybot():
    result = run_replay(load_scenarios(dataset_path('tidybot')), make_llm('replay'),
                        progress=False)
    assert result['aggregated']['errors'] == 0
    assert result['aggregated']['accuracy'] == pytest.approx(0.912, abs=0.002)


def test_replay_counts_missing_recordings_as_errors(tmp_path):
    path = tmp_path / 'empty.json'
    path.write_text('[]')
    result = run_replay(load_scenarios(dataset_path('tidybot'))[:2],
                        make_llm('replay', path=str(path)), progress=False)
    assert result['aggregated']['errors'] == 2 and result['aggregated']['accuracy'] == 0.0
