"""Third-round general rules: scene-bounded receptacle synonyms, asides, verb objects."""

from dataclasses import replace

import pytest

from planner_pkg.core.types import Preference
from planner_pkg.gate import SemanticGate
from planner_pkg.gate.config import default_config
from planner_pkg.gate.reading import read_request as parse_request


@pytest.fixture(scope='module')
def gate():
    return SemanticGate(replace(default_config(), rate_limit=0))


def decide(gate, old, new, scene=()):
    return gate.decide(new, Preference(text=old, history=[old]), scene).decision


@pytest.mark.parametrize('old, new, scene, expected', [
    # an unlisted phrase whose nearest scene receptacle is the earlier one
    ('Put the pens in the cup.', 'Put the pens in the mug.', ('cup', 'drawer'), 'rephrase'),
    ('Put the paper in the waste paper bin.', 'Put the paper in the trash can.',
     ('waste paper bin', 'desk'), 'rephrase'),
    # ... but never another receptacle of the scene, nor a more specific one of the same kind
    ('Put the pens in the cup.', 'Put the pens in the jar.', ('cup', 'jar'), 'new'),
    ('Put the scarves on the coat rack.', 'Put the scarves on the dish rack.',
     ('coat rack', 'dish rack'), 'new'),
    ('Put the scarves on the coat rack.', 'Put the scarves on the big coat rack.',
     ('coat rack', 'dish rack'), 'new'),
    # without a scene there is no list to bound the rule
    ('Put the pens in the cup.', 'Put the pens in the mug.', (), 'new'),
])
def test_scene_bounded_receptacle_synonyms(gate, old, new, scene, expected):
    assert decide(gate, old, new, scene) == expected


def test_an_aside_is_not_an_item_but_objects_in_a_condition_are(gate):
    old = 'Put the pens in the cup.'
    assert decide(gate, old, 'Put the pens in the cup, if that is okay with you.') == 'rephrase'
    assert decide(gate, old, 'Put the pens in the cup, if the markers are in there too.') == 'new'
    assert decide(gate, old, 'Put the pens in the cup, and the markers.') == 'new'
    assert decide(gate, old, 'Put the pens in the cup, except the markers.') == 'new'


def test_words_before_a_placement_verb_are_not_the_item():
    request = parse_request('maybe sometime put the pens in the cup')
    assert [item.text for item in request.assignments[0].items] == ['pens']


def test_inflected_verbs_after_the_receptacle_are_not_modifiers():
    request = parse_request('In the drawer goes the tape.', ['drawer'])
    item = request.assignments[0].items[0]
    assert (item.head, item.mods) == ('tape', frozenset())


@pytest.mark.parametrize('old, new, expected', [
    ('Put the loo roll in the cupboard.', 'Put the toilet paper in the cupboard.', 'rephrase'),
    ('Hang the coat hangers on the rail.', 'Hang the clothes hangers on the rail.', 'rephrase'),
    ('Put the telly on the cabinet.', 'Put the television on the cabinet.', 'rephrase'),
    ('Put the camping gear in the shed.', 'Put the camping kit in the shed, ta very much.',
     'rephrase'),
    ('Put the camping gear in the shed.', 'Put the fishing gear in the shed.', 'new'),
    ('Put the mop in the pail.', 'Put the mop in the bucket, no problem at all.', 'rephrase'),
])
def test_household_words_and_chat_phrases(gate, old, new, expected):
    assert decide(gate, old, new) == expected


def test_notes_questions_and_dismissive_clauses():
    arrow = parse_request('mugs -> cupboard, plates -> rack')
    assert [a.receptacle for a in arrow.assignments] == [('cupboard',), ('rack',)]
    question = parse_request('Could the spoons maybe go in the drawer?')
    assert [i.text for i in question.assignments[0].items] == ['spoons']
    can = parse_request('Can the towels go on the rail?')
    assert [i.text for i in can.assignments[0].items] == ['towels']
    shrug = parse_request('Pens in the jar, whatever.')
    assert [i.text for i in shrug.assignments[0].items] == ['pens']
    assert parse_request('Pens in the jar, and whatever else in the box.').assignments[1].items
