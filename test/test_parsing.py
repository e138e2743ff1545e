"""The tolerant plan parser: odd model output and all 821 recorded davinci replies."""

import json

import pytest

from planner_pkg.core.data import dataset_path
from planner_pkg.core.replies import parse_plan, parse_summary
from planner_pkg.core.types import Placement


def pairs(text, first=None):
    return [(p.object_name, p.receptacle) for p in parse_plan(text, first).placements]


def test_continuation_of_the_first_call():
    text = ' "coffee table")\npick_and_place("stuffed animal", "storage box")'
    assert pairs(text, 'orange') == [('orange', 'coffee table'),
                                     ('stuffed animal', 'storage box')]


def test_plan_section_wins_over_the_reasoning():
    text = ('"mug" is clean\npick_and_place("mug", "sink")\nwait, it is clean\n'
            'Plan:\npick_and_place("mug", "cupboard")\npick_and_place("pan", "sink")')
    result = parse_plan(text)
    assert result.section == 'plan'
    assert pairs(text) == [('mug', 'cupboard'), ('pan', 'sink')]


def test_fixed_plan_section_of_a_self_check():
    text = ('pick_and_place("a", "x") is correct\npick_and_place("b", "x") is wrong\n'
            'Fixed Plan:\npick_and_place("a", "x")\npick_and_place("b", "y")')
    result = parse_plan(text)
    assert result.section == 'fixed plan' and pairs(text)[1] == ('b', 'y')


def test_code_fences_comments_and_quotes():
    text = ('Here is the plan:\n```python\n# put the clothes away\n'
            "pick_and_place('men's shirt', 'closet')  # clothing\n"
            'pick_and_place(\u201capple\u201d, \u201cfruit bowl\u201d)\n'
            '// pick_and_place("ignored", "x")\n'
            'pick_and_place(`pen`, `desk`)\n```\nHope this helps!')
    result = parse_plan(text)
    assert pairs(text) == [("men's shirt", 'closet'), ('apple', 'fruit bowl'), ('pen', 'desk')]
    kinds = {kind for kind, _ in result.notes}
    assert {'fence', 'comment'} <= kinds


def test_unquoted_keyword_unclosed_and_several_calls_per_line():
    text = ('pick_and_place(apple, fruit bowl)\n'
            'pick_and_place(object="cup", receptacle="sink")\n'
            'pick_and_place("a", "b"); pick_and_place("c", "d")\n'
            'pick_and_place("pear", "bowl"\n'
            'Pick and place("lamp", "desk").')
    assert pairs(text) == [('apple', 'fruit bowl'), ('cup', 'sink'), ('a', 'b'), ('c', 'd'),
                           ('pear', 'bowl'), ('lamp', 'desk')]


def test_repeated_objects_are_kept_for_grounding_to_resolve():
    assert pairs('pick_and_place("a", "x")\npick_and_place("a", "y")') == [('a', 'x'), ('a', 'y')]


@pytest.mark.parametrize('text', ['', None, 'I cannot help with that.', 'pick_and_place(',
                                  'pick_and_place("only one")', 'Plan:\n', ')))(((', '\x00\x1b'])
def test_junk_never_raises(text):
    result = parse_plan(text)
    assert isinstance(result.placements, list)
    assert all(isinstance(p, Placement) for p in result.placements)


def test_empty_plan_section_falls_back_to_the_whole_text():
    result = parse_plan('pick_and_place("a", "x")\nPlan:\n(nothing)')
    assert pairs('pick_and_place("a", "x")\nPlan:\n(nothing)') == [('a', 'x')]
    assert ('empty_section' in {k for k, _ in result.notes})


def test_summary_first_line():
    assert parse_summary(' Put food on the coffee table.\nmore') == 'Put food on the coffee table.'
    assert parse_summary('```\n# Summary: "Toys go in the box."\n```') == 'Toys go in the box.'
    assert parse_summary('\n\n') == ''


def test_all_recorded_davinci_replies_parse():
    records = json.load(open(dataset_path('davinci'), encoding='utf-8'))
    assert len(records) == 821
    placements = primitives = 0
    for record in records:
        prompt, completion = record['prompt'], record['completion'] or ''
        if prompt.endswith('# Summary:'):
            assert parse_summary(completion)
            continue
        last_line = prompt.rsplit('\n', 1)[-1]
        if not last_line.startswith('pick_and_place("'):
            # TidyBot's primitive-selection prompts: one-argument calls, not placements
            result = parse_plan(completion)
            assert all(isinstance(p, Placement) for p in result.placements)
            primitives += 1
            continue
        first = last_line[len('pick_and_place("'):].rsplit('",', 1)[0]
        result = parse_plan(completion, first_object=first)
        assert result.placements, prompt[-80:]
        assert result.placements[0].object_name == first
        placements += len(result.placements)
    assert placements > 3000 and primitives == 27
