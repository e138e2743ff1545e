"""The LLM planner: every strategy, re-ask and fill, voting, self-repair, cancel, replanning."""

import json
import logging
import threading

import pytest

from planner_pkg.core.backends import make_llm, make_planner, summarize
from planner_pkg.core.errors import PlanCancelled
from planner_pkg.core.llm import LLMConfigError, LLMError
from planner_pkg.core.llm_planner import LLMPlanner
from planner_pkg.core.prompts import strategies
from planner_pkg.core.types import Placement, Preference, Scene

STRATEGIES = strategies()

SCENE = Scene.of(['teddy bear', 'banana', 'toy train', 'pear'], ['toy chest', 'fruit bowl'])
PREF = Preference('Put toys in the toy chest and fruit in the fruit bowl.')
TRUTH = {'teddy bear': 'toy chest', 'banana': 'fruit bowl', 'toy train': 'toy chest',
         'pear': 'fruit bowl'}


def query(prompt):
    """Return the objects and receptacles of the prompt's last query."""
    tail = prompt.rsplit('\nobjects = ', 1)[1]
    objects = json.loads(tail.split('\n', 1)[0])
    receptacles = json.loads(tail.split('receptacles = ', 1)[1].split('\n', 1)[0])
    return objects, receptacles


def answer(prompt, choose, leave_out=()):
    """Reply in the format the prompt asks for, placing objects with `choose(obj)`."""
    objects, _ = query(prompt)
    keep = [o for o in objects if o not in leave_out]
    lines = [f'pick_and_place("{o}", "{choose(o)}")' for o in keep]
    if prompt.endswith('",'):  # few-shot: continue the first call
        first = objects[0]
        rest = [line for o, line in zip(keep, lines) if o != first]
        head = f' "{choose(first)}")' if first in keep else ' ")'
        return '\n'.join([head] + rest)
    return 'Let me think.\n' + '\n'.join(lines) + '\nSo the plan is:\nPlan:\n' + '\n'.join(lines)


def by_truth(obj):
    return TRUTH[obj]


class FirstReceptacle:
    """A fallback that records what it was asked to fill."""

    def __init__(self):
        self.asked = []

    def assign(self, objects, receptacles, preference):
        self.asked += list(objects)
        return {o: receptacles[0] for o in objects}


@pytest.mark.parametrize('strategy', STRATEGIES)
def test_every_strategy_gives_the_scripted_plan(strategy):
    llm = make_llm('scripted', reply_fn=lambda p: answer(p, by_truth))
    planner = make_planner('scripted', strategy=strategy, llm=llm, samples=3,
                           fallback=FirstReceptacle())
    plan = planner.plan(SCENE, PREF)
    assert plan.as_dict() == TRUTH
    assert [s.object_name for s in plan.steps] == list(SCENE.objects)
    assert plan.strategy == strategy and plan.backend == 'scripted'
    prompt = llm.calls[0][0]
    assert '# Summary: Put toys in the toy chest and fruit in the fruit bowl.' in prompt
    assert prompt.endswith('pick_and_place("teddy bear",' if strategy == 'few_shot'
                           else 'Answer:')
    expected_calls = 3 if strategy == 'self_consistency' else 1
    assert plan.diagnostics.llm_calls == expected_calls == len(llm.calls)
    assert not [r for r in plan.diagnostics.repairs if r.kind in ('reasked', 'filled')]


def test_prompts_carry_no_benchmark_examples():
    import re

    from planner_pkg.core.data import dataset_path, load_scenarios
    from planner_pkg.core.prompts import load_template
    names, notes = set(), set()
    for scenario in load_scenarios(dataset_path('tidybot')):
        names |= {p.object_name.lower()
                  for p in scenario.seen_placements + scenario.unseen_placements}
        notes.add(scenario.annotator_notes.lower().rstrip('.'))
    for strategy in STRATEGIES + ('summary', 'self_repair'):
        text = load_template(strategy).text
        objects = {o.lower() for o in re.findall(r'pick_and_place\("([^"]+)"', text)
                   if '{' not in o}
        assert objects and not objects & names, (strategy, objects & names)
        summaries = {line.split(':', 1)[1].strip().lower().rstrip('.')
                     for line in text.splitlines() if line.startswith('# Summary: ')
                     and '{' not in line}
        assert not summaries & notes, strategy


def test_missing_object_is_reasked_once_then_filled():
    llm = make_llm('scripted', reply_fn=lambda p: answer(p, by_truth, leave_out={'pear'}))
    fallback = FirstReceptacle()
    plan = make_planner('scripted', strategy='cot', llm=llm, fallback=fallback).plan(SCENE, PREF)
    assert len(llm.calls) == 2
    assert query(llm.calls[1][0])[0] == ['pear']
    assert fallback.asked == ['pear']
    assert plan.as_dict()['pear'] == 'toy chest'  # what the fallback chose
    kinds = [r.kind for r in plan.diagnostics.repairs]
    assert kinds.count('reasked') == 1 and kinds.count('filled') == 1


def test_reask_answer_is_used():
    def reply(prompt):
        objects, _ = query(prompt)
        return answer(prompt, by_truth, leave_out={'banana'} if len(objects) > 1 else ())

    llm = make_llm('scripted', reply_fn=reply)
    fallback = FirstReceptacle()
    plan = make_planner('scripted', llm=llm, fallback=fallback).plan(SCENE, PREF)
    assert plan.as_dict() == TRUTH and fallback.asked == []


def test_junk_output_still_gives_a_complete_valid_plan():
    llm = make_llm('scripted', default='As an AI model I would say: put things away nicely.')
    plan = make_planner('scripted', strategy='iterative_cot', llm=llm,
                        fallback=FirstReceptacle()).plan(SCENE, PREF)
    assert set(plan.as_dict()) == set(SCENE.objects)
    assert set(plan.as_dict().values()) <= set(SCENE.receptacles)


def test_names_are_grounded_and_unknowns_dropped():
    reply = ('Plan:\npick_and_place("Teddy Bears", "the toy chest")\n'
             'pick_and_place("banana", "kitchen counter")\n'
             'pick_and_place("unicorn", "toy chest")\n'
             'pick_and_place("toy train", "toy chest")\npick_and_place("pear", "fruit bowl")\n'
             'pick_and_place("pear", "toy chest")')
    llm = make_llm('scripted', rules=[{'endswith': 'Answer:', 'reply': reply},
                                      {'endswith': '",', 'reply': ' "fruit bowl")'}])
    plan = make_planner('scripted', strategy='least_to_most', llm=llm,
                        fallback=FirstReceptacle()).plan(SCENE, PREF)
    assert plan.as_dict()['teddy bear'] == 'toy chest' and plan.as_dict()['pear'] == 'fruit bowl'
    kinds = [r.kind for r in plan.diagnostics.repairs]
    assert 'grounded' in kinds and 'dropped_duplicate' in kinds
    assert kinds.count('dropped_unknown') >= 2 and 'reasked' in kinds


def test_self_consistency_votes_per_object():
    wrong = dict(TRUTH, banana='toy chest')
    replies = [answer_for(TRUTH), answer_for(wrong), answer_for(TRUTH)]
    llm = make_llm('scripted', rules=[{'endswith': 'Answer:', 'replies': replies}])
    plan = make_planner('scripted', strategy='self_consistency', llm=llm, samples=3,
                        fallback=FirstReceptacle()).plan(SCENE, PREF)
    assert plan.as_dict() == TRUTH
    assert all(call[3] > 0 for call in llm.calls)  # sampled
    voted = [r.detail for r in plan.diagnostics.repairs if r.kind == 'voted']
    assert len(voted) == 1 and 'banana' in voted[0]


def answer_for(mapping):
    lines = [f'pick_and_place("{o}", "{r}")' for o, r in mapping.items()]
    return 'Plan:\n' + '\n'.join(lines)


def test_self_repair_applies_the_fixed_plan():
    wrong = dict(TRUTH, pear='toy chest')
    fixed = ('pick_and_place("pear", "toy chest") is wrong\nFixed Plan:\n'
             + '\n'.join(f'pick_and_place("{o}", "{r}")' for o, r in TRUTH.items()))
    llm = make_llm('scripted', rules=[{'endswith': 'Self Check:', 'reply': fixed},
                                      {'endswith': 'Answer:', 'reply': answer_for(wrong)}])
    planner = make_planner('scripted', strategy='cot', self_repair=True, llm=llm,
                           fallback=FirstReceptacle())
    plan = planner.plan(SCENE, PREF)
    assert plan.as_dict() == TRUTH and plan.strategy == 'cot+self_repair'
    repair_prompt = llm.calls[1][0]
    assert 'pick_and_place("pear", "toy chest")\nidentify and fix' in repair_prompt
    assert any(r.kind == 'self_repair' and 'pear' in r.detail for r in plan.diagnostics.repairs)


def test_self_repair_without_fixed_plan_keeps_the_plan():
    llm = make_llm('scripted', rules=[{'endswith': 'Self Check:', 'reply': 'all correct'},
                                      {'endswith': 'Answer:', 'reply': answer_for(TRUTH)}])
    plan = make_planner('scripted', strategy='cot', self_repair=True, llm=llm,
                        fallback=FirstReceptacle()).plan(SCENE, PREF)
    assert plan.as_dict() == TRUTH


def test_cancel_before_and_during_planning():
    event = threading.Event()
    event.set()
    llm = make_llm('scripted', reply_fn=lambda p: answer(p, by_truth))
    planner = make_planner('scripted', llm=llm, fallback=FirstReceptacle())
    with pytest.raises(PlanCancelled):
        planner.plan(SCENE, PREF, cancel=event)
    assert llm.calls == []
    during = threading.Event()

    def reply(prompt):
        during.set()  # a newer preference arrives while the LLM answers
        return answer(prompt, by_truth)

    with pytest.raises(PlanCancelled):
        make_planner('scripted', llm=make_llm('scripted', reply_fn=reply),
                     fallback=FirstReceptacle()).plan(SCENE, PREF, cancel=during)


def test_replan_carries_the_update_and_moves_placed_objects():
    update = Preference('Put toys in the toy chest and fruit in the fruit bowl.',
                        history=['Put toys in the toy chest and fruit in the fruit bowl.']) \
        .with_update('Actually, put the fruit in the toy chest too.')
    llm = make_llm('scripted', reply_fn=lambda p: answer(p, lambda o: 'toy chest'))
    planner = make_planner('scripted', strategy='cot', llm=llm, fallback=FirstReceptacle())
    placed = {'banana': 'fruit bowl', 'teddy bear': 'toy chest'}
    plan = planner.plan(Scene.of(['toy train', 'pear'], SCENE.receptacles), update,
                        placed=placed)
    prompt = llm.calls[0][0]
    assert '# Summary: Put toys in the toy chest and fruit in the fruit bowl.' in prompt
    assert '# New request: Actually, put the fruit in the toy chest too.' in prompt
    assert 'follow the newer request' in prompt and 'follow the summary' in prompt
    assert '"banana" in the fruit bowl' in prompt
    assert query(prompt)[0] == ['toy train', 'pear', 'banana', 'teddy bear']
    assert plan.steps == [Placement('toy train', 'toy chest'), Placement('pear', 'toy chest'),
                          Placement('banana', 'toy chest')]
    assert plan.preference_revision == 1


def test_two_updates_are_ordered():
    pref = Preference('A rule.').with_update('First change.').with_update('Second change.')
    planner = LLMPlanner(make_llm('scripted', default=''), fallback=FirstReceptacle())
    block = planner.preference_block(pref)
    assert block.index('First change.') < block.index('Second change.')
    assert 'later request wins' in block


def test_examples_only_preference_lists_the_examples():
    pref = Preference('', examples=[Placement('kite', 'toy chest')])
    block = LLMPlanner(make_llm('scripted', default='')).preference_block(pref)
    assert 'kite -> toy chest' in block


def test_backend_errors_propagate():
    planner = make_planner('scripted', llm=make_llm('scripted'), fallback=FirstReceptacle())
    with pytest.raises(LLMError, match='no reply'):
        planner.plan(SCENE, PREF)


def test_make_planner_backends(monkeypatch, caplog, tmp_path):
    from planner_pkg.core.offline import OfflinePlanner
    assert isinstance(make_planner('embedding'), OfflinePlanner)
    monkeypatch.delenv('GEMINI_API_KEY', raising=False)
    monkeypatch.delenv('GOOGLE_API_KEY', raising=False)
    with caplog.at_level(logging.INFO, logger='planner_pkg.core.backends'):
        assert isinstance(make_planner('auto'), OfflinePlanner)
    assert 'auto -> embedding' in caplog.text
    monkeypatch.setenv('GEMINI_API_KEY', 'k')
    planner = make_planner('auto', strategy='cot', timeout=5)
    assert isinstance(planner, LLMPlanner) and planner.name == 'gemini'
    rules = tmp_path / 'r.yml'
    rules.write_text("default: ''\n")
    assert make_planner('scripted', path=str(rules)).llm.name == 'scripted'
    with pytest.raises(LLMConfigError, match='unknown strategy'):
        make_planner('scripted', strategy='telepathy', path=str(rules))
    with pytest.raises(LLMConfigError, match='unknown planner backend'):
        make_planner('crystal_ball')


def test_summarize_with_an_llm_and_offline():
    examples = [Placement('kite', 'toy chest'), Placement('plum', 'fruit bowl')]
    llm = make_llm('scripted', rules=[{'endswith': '# Summary:',
                                       'reply': ' Put toys in the toy chest and fruit in the '
                                                'fruit bowl.\nobjects = ...'}])
    text = summarize(examples, ['toy chest', 'fruit bowl'], backend='scripted', llm=llm)
    assert text == 'Put toys in the toy chest and fruit in the fruit bowl.'
    prompt = llm.calls[0][0]
    assert prompt.endswith('pick_and_place("kite", "toy chest")\n'
                           'pick_and_place("plum", "fruit bowl")\n# Summary:')
    assert llm.calls[0][1] == ['\n']
    offline = summarize(examples, ['toy chest', 'fruit bowl'], backend='embedding')
    assert isinstance(offline, str) and offline


def test_score_choice_picks_the_likeliest_call():
    def scores(prompt, continuations):
        first = prompt.rsplit('pick_and_place("', 1)[1].split('"', 1)[0]
        return [0.0 if f'"{TRUTH[first]}"' in c else -5.0 for c in continuations]

    llm = make_llm('scripted', default='', scores=scores)
    plan = make_planner('scripted', llm=llm, choice='score').plan(SCENE, PREF)
    assert plan.as_dict() == TRUTH and plan.diagnostics.llm_calls == len(SCENE.objects)
    with pytest.raises(LLMConfigError, match='few_shot'):
        make_planner('scripted', strategy='cot', llm=llm, choice='score')
    with pytest.raises(LLMConfigError, match='score'):
        make_planner('replay', choice='score')
