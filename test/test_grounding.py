"""Grounding written names to the scene: exact, normalised, spelling, embedding; drops."""

import pytest

from planner_pkg.core.grounding import Grounder, normalise
from planner_pkg.core.types import Placement

OBJECTS = ['stuffed animal', 'Barbie doll', 'peach', 'red apple', 'green apple']
RECEPTACLES = ['storage box', 'coffee table', 'top shelf', 'bottom shelf']


@pytest.fixture(scope='module')
def grounder():
    return Grounder()


def test_normalise():
    assert normalise('The  Stuffed-Animals!') == 'stuffed animal'
    assert normalise('boxes') == 'box' and normalise('glass') == 'glass'


@pytest.mark.parametrize('name, expected, how', [
    ('peach', 'peach', 'exact'),
    ('the Peaches', 'peach', 'normalised'),
    ('stuffed animl', 'stuffed animal', 'spelling'),
    ('barbie', 'Barbie doll', 'embedding'),
    ('apple', None, 'unknown'),          # two apples: not guessed
    ('sofa cushion', None, 'unknown'),
])
def test_object_matching(grounder, name, expected, how):
    match, kind, _ = grounder.match(name, OBJECTS, grounder.object_threshold)
    assert (match, kind) == (expected, how)


@pytest.mark.parametrize('name, expected', [
    ('the storage box', 'storage box'), ('coffe table', 'coffee table'),
    ('shelf', None), ('sofa', None), ('bottom shelve', 'bottom shelf'),
])
def test_receptacle_matching(grounder, name, expected):
    assert grounder.match(name, RECEPTACLES)[0] == expected


def test_ground_drops_unknowns_and_duplicates_and_reports_missing(grounder):
    written = [Placement('Peach', 'coffee table'), Placement('peach', 'storage box'),
               Placement('teapot', 'top shelf'), Placement('red apple', 'sofa'),
               Placement('stuffed animl', 'Storage Box')]
    result = grounder.ground(written, OBJECTS, RECEPTACLES)
    assert result.assignments == {'peach': 'coffee table', 'stuffed animal': 'storage box'}
    assert result.missing == ['Barbie doll', 'red apple', 'green apple']
    kinds = [r.kind for r in result.repairs]
    assert kinds.count('dropped_duplicate') == 1
    assert kinds.count('dropped_unknown') == 2
    assert kinds.count('grounded') >= 3
    assert all(r.detail for r in result.repairs)


def test_ground_without_embeddings_still_normalises():
    plain = Grounder(use_embeddings=False)
    result = plain.ground([Placement('Barbie Doll', 'top-shelf'), Placement('barbie', 'x')],
                          OBJECTS, RECEPTACLES)
    assert result.assignments == {'Barbie doll': 'top shelf'}
