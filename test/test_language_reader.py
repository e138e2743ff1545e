"""The shared reader's mechanisms, one case each (test/data/reader_cases.yml)."""

import os
import random

import pytest
import yaml

from planner_pkg.core.language.parse import parse

HERE = os.path.dirname(os.path.abspath(__file__))
with open(os.path.join(HERE, 'data', 'reader_cases.yml'), encoding='utf-8') as handle:
    CASES = yaml.safe_load(handle)


def _triples(rules):
    return [[r.category, r.receptacle, r.negative] for r in rules]


@pytest.mark.parametrize('case', CASES, ids=[c['text'][:40] for c in CASES])
def test_each_mechanism_reads_its_case(case):
    parsed = parse(case['text'], case['scene'], unlisted=case.get('unlisted', False))
    assert _triples(parsed.clauses) == case['rules'], (case['why'], parsed)
    assert _triples(parsed.contrasts) == case.get('contrasts', []), (case['why'], parsed)
    assert [things for things, _, _ in parsed.loose] == case.get('loose', []), case['why']


def test_planning_rules_leave_contrasts_and_loose_things_out():
    parsed = parse('the towels go on the rail, not on the floor, and the mats too',
                   ['rail', 'floor'])
    assert [r.receptacle for r in parsed.reading().rules] == ['rail']


ODD_WORDS = ['the', 'one', 'ones', 'in', 'of', 'front', 'behind', 'off', 'out', 'away', 'from',
             'anywhere', 'but', 'not', "don't", 'no', 'there', 'that', 'where', 'whatever',
             'put', 'goes', 'is', 'the place for', 'box', 'shelf', 'top', 'can', 'trash can',
             'mugs', 'and', ',', '.', '?', ';', ':', '->', '*', "'s", 'thats', 'thanks', 'um',
             'i mean', 'no wait', 'same place as', 'them', 'with', '\U0001F600', '2', 'two',
             'left', 'instead', 'too', '(', ')', '-', '"', 'Ä', '中文']


def test_token_soup_never_breaks_the_reader():
    """Whatever order odd words come in, the reader returns a reading (seeded, 200 texts)."""
    rng = random.Random(0)
    for _ in range(200):
        text = ' '.join(rng.choice(ODD_WORDS) for _ in range(rng.randint(0, 14)))
        scene = rng.sample(['box', 'top shelf', 'bin 2', 'trash can', 'door'], rng.randint(0, 3))
        for unlisted in (False, True):
            parsed = parse(text, scene, unlisted=unlisted)
            assert all(r.receptacle or r.like for r in parsed.clauses), text
            if not unlisted:
                assert {r.receptacle for r in parsed.clauses} <= set(scene) | {''}, text
