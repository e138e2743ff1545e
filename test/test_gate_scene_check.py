"""A request naming a receptacle the scene does not have is refused with the scene's list."""

from dataclasses import replace

import pytest

from planner_pkg.core.types import Preference
from planner_pkg.gate import GateConfig, SemanticGate

PREFERENCE = Preference(text='Put the books on the shelf.',
                        history=['Put the books on the shelf.'])
KITCHEN = ['sink', 'kitchen cabinet', 'fruit bowl', 'fridge']
LIVING = ['sofa', 'coffee table', 'storage box', 'left drawer', 'right drawer']
BINS = ['bin 1', 'bin 2', 'bin 3', 'top shelf', 'bottom shelf']


@pytest.fixture(scope='module')
def gate():
    return SemanticGate(replace(GateConfig(), rate_limit=0))


@pytest.mark.parametrize('text, scene, missing', [
    ('put the banana in the dishwasher', KITCHEN, 'dishwasher'),
    ('Put the cushions in the wardrobe.', LIVING, 'wardrobe'),
    ('put the books on the shelf and the mugs in the microwave', KITCHEN + ['shelf'],
     'microwave'),
    ('put the cans in bin 4', BINS, 'bin 4'),
])
def test_a_missing_receptacle_is_refused_with_the_scene_list(gate, text, scene, missing):
    result = gate.decide(text, PREFERENCE, scene)
    assert (result.decision, result.reason) == ('rejected', 'unknown_receptacle')
    assert f'no "{missing}"' in result.detail
    assert all(name in result.detail for name in scene)


@pytest.mark.parametrize('text, scene', [
    ('put the cushions on the couch', LIVING),                 # a synonym of sofa
    ('put the toys in the storage bin', LIVING),               # same kind, other wording
    ('put the socks in the drawer', LIVING),                   # sided ones exist
    ('put the pens in the bottom drawer', LIVING),             # a side the scene lacks
    ('put the apples in the cupboard', KITCHEN),               # cupboard = cabinet
    ('put the milk in the refrigerator', KITCHEN),
    ('put the cans in bin two', BINS),                         # a spoken number
    ('put the hats on the middle shelf', BINS),
    ('put the books away', LIVING),                            # no receptacle named
    ('put the dishes where they belong', KITCHEN),
    ("don't put the banana in the dishwasher", KITCHEN),       # negated: nothing placed
])
def test_a_receptacle_of_a_kind_the_scene_has_is_not_refused(gate, text, scene):
    assert gate.decide(text, PREFERENCE, scene).reason != 'unknown_receptacle'


def test_no_scene_no_check(gate):
    assert gate.decide('put the banana in the dishwasher', PREFERENCE).reason != \
        'unknown_receptacle'


# Scene names as a user's scene file may spell them: hyphens, capitals, a place phrase, a
# name with no word at all. Each is read the way a request is, and none breaks a decision.
ODD_NAMES = ['Walk-In Closet', 'basket by the door', 'No. 2 crate', '#7', 'x-large bin']


@pytest.mark.parametrize('old, new, decision', [
    ('Put the coats in the walk-in closet.', 'the coats go in the walk in closet', 'rephrase'),
    ('Put the coats in the walk-in closet.', 'the coats go in the basket by the door', 'new'),
    ('Put the scarves in the basket by the door.', 'put the hats in the basket by the door',
     'new'),
    ('Put the boots in the x-large bin.', 'um the boots go in the x large bin', 'rephrase'),
])
def test_scene_names_with_hyphens_and_place_phrases_are_decided(gate, old, new, decision):
    result = gate.decide(new, Preference(text=old, history=[old]), ODD_NAMES)
    assert result.decision == decision, result
