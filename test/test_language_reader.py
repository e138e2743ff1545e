"""The shared reader's mechanisms, one case each (test/data/reader_cases.yml)."""

import os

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
