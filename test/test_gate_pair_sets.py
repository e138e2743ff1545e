"""Gate accuracy on the pair sets in test/data/gate_pairs/, each held to its floors.

Each `set_*.yml` says in its header where it came from, its first-run figure and whether it is
still unseen; `floors.yml` holds every floor in one table. Per set: the overall floor, a floor
per kind and per style, the gate beats raw cosine by the set's margin, and no real change is
ever taken for a rephrasing (a missed change replans nothing, the costlier error).
"""

import glob
import os

import pytest
import yaml

from planner_pkg.core.data import load_pairs
from planner_pkg.evaluation.gate_eval import run_gate_eval

PAIRS_DIR = os.path.join(os.path.dirname(os.path.abspath(__file__)), 'data', 'gate_pairs')
SET_FILES = sorted(os.path.basename(p) for p in glob.glob(os.path.join(PAIRS_DIR, 'set_*.yml')))
GOAL = 0.95  # the goal for every set, overall
KIND_GOAL = 0.75  # no kind may fall under this, whatever a set scored

with open(os.path.join(PAIRS_DIR, 'floors.yml'), encoding='utf-8') as _stream:
    FLOORS = yaml.safe_load(_stream)


def test_every_set_has_floors_and_every_floor_a_set():
    assert SET_FILES and sorted(FLOORS) == SET_FILES


def test_only_the_sets_of_the_open_language_work_are_under_the_goal():
    """A set under the goal must say so (goal_met: false); today spoken K, held-out M to R."""
    under = sorted(name for name, floors in FLOORS.items() if not floors.get('goal_met', True))
    assert under == ['set_k.yml', 'set_m.yml', 'set_n.yml', 'set_o.yml', 'set_p.yml',
                     'set_q.yml', 'set_r.yml'], under


def test_floors_can_fail_and_keep_the_goals():
    for name, floors in FLOORS.items():
        assert 0.0 < floors['overall'] <= 1.0, name
        if floors.get('goal_met', True):
            assert floors['overall'] >= GOAL, name
            assert min(floors['by_kind'].values()) >= KIND_GOAL, name
        assert all(0.0 < f <= 1.0 for f in floors['by_style'].values()), name
        assert floors['beats_baseline_by'] > 0.0, name


@pytest.fixture(scope='module', params=SET_FILES)
def set_results(request):
    results, markdown = run_gate_eval(load_pairs(os.path.join(PAIRS_DIR, request.param)))
    return FLOORS[request.param], results['aggregated'], markdown


def test_set_accuracy_meets_its_floor(set_results):
    floors, aggregated, markdown = set_results
    assert aggregated['accuracy'] >= floors['overall'], markdown


@pytest.mark.parametrize('group', ['kind', 'style'])
def test_every_kind_and_style_meets_its_floor(set_results, group):
    floors, aggregated, markdown = set_results
    scores = aggregated[f'by_{group}']
    assert set(scores) == set(floors[f'by_{group}']), (group, markdown)
    for name, floor in floors[f'by_{group}'].items():
        assert scores[name] >= floor, (group, name, markdown)


def test_set_never_takes_a_change_for_a_rephrasing(set_results):
    _, aggregated, markdown = set_results
    assert aggregated['confusion']['new->same'] == 0, markdown


def test_gate_beats_the_cosine_baseline(set_results):
    floors, aggregated, _ = set_results
    margin = aggregated['accuracy'] - aggregated['baseline']['accuracy']
    assert margin > floors['beats_baseline_by'], aggregated
