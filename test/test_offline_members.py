"""Tests of the general category -> typical members knowledge of the offline planner."""

import pytest

from planner_pkg.core.language.vocabulary import load_vocabulary
from planner_pkg.core.offline import OfflinePlanner, offline_summary
from planner_pkg.core.offline.concepts import category_members
from planner_pkg.core.types import Placement, Preference, Scene


def test_every_category_has_several_members_and_names_are_lower_case():
    members = load_vocabulary().members
    assert len(members) > 100
    for name, found in members.items():
        assert name == name.lower() and len(found) >= 4, name


def test_members_are_found_for_plurals_and_qualified_phrases():
    assert 'whisk' in category_members('kitchen utensils')
    assert 'whisk' in category_members('utensil')
    # A qualifier carries over to the members, so the attribute still counts.
    assert 'small frying pan' in category_members('small cookware')
    assert 'frying pan' in category_members('small cookware', with_modifier=False)
    assert category_members('gizmos and doodads') == ()


@pytest.fixture(scope='module')
def planner():
    return OfflinePlanner()


def test_typical_members_separate_neighbouring_kitchen_categories(planner):
    text = 'Put tableware in the cabinet and utensils in the drawer.'
    scene = Scene.of(['soup bowl', 'teacup', 'saucer', 'potato masher', 'basting brush'],
                     ['cabinet', 'drawer'])
    got = planner.plan(scene, Preference(text=text, history=[text])).as_dict()
    assert got == {'soup bowl': 'cabinet', 'teacup': 'cabinet', 'saucer': 'cabinet',
                   'potato masher': 'drawer', 'basting brush': 'drawer'}


def test_examples_alone_generalise_through_category_profiles(planner):
    examples = [Placement('dinner plate', 'cabinet'), Placement('coffee mug', 'cabinet'),
                Placement('spatula', 'drawer'), Placement('whisk', 'drawer')]
    scene = Scene.of(['soup bowl', 'teacup', 'potato masher', 'pizza cutter', 'saucer'],
                     ['cabinet', 'drawer'])
    got = planner.plan(scene, Preference(text='', examples=examples)).as_dict()
    assert got == {'soup bowl': 'cabinet', 'teacup': 'cabinet', 'potato masher': 'drawer',
                   'pizza cutter': 'drawer', 'saucer': 'cabinet'}


def test_summary_names_groups_with_general_household_categories(planner):
    examples = [Placement('claw hammer', 'tool chest'), Placement('socket wrench', 'tool chest'),
                Placement('stapler', 'desk'), Placement('sticky notes', 'desk'),
                Placement('ballpoint pen', 'desk')]
    summary = offline_summary(examples, ['tool chest', 'desk'], planner.embedder)
    assert summary == 'Put tools in the tool chest and office supplies on the desk.'
