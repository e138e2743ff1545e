"""Tests of the offline `embedding` planner and the offline summariser (real MiniLM)."""

import threading

import pytest

from planner_pkg.core.errors import PlanCancelled
from planner_pkg.core.offline import (
    OfflinePlanner,
    choose_receptacles,
    offline_summary,
)
from planner_pkg.core.types import Placement, Preference, Scene

LIVING = ['storage box', 'coffee table']
EXAMPLES = [Placement('banana', 'coffee table'), Placement('Lego brick', 'storage box'),
            Placement('toy car', 'storage box'), Placement('apple', 'coffee table')]


@pytest.fixture(scope='module')
def planner():
    return OfflinePlanner()


def text_preference(*history, examples=()):
    return Preference(text=' '.join(history), history=list(history), examples=list(examples))


def test_plan_is_complete_valid_and_follows_the_text(planner):
    scene = Scene.of(['orange', 'stuffed animal', 'peach', 'Barbie doll'], LIVING)
    plan = planner.plan(scene, text_preference(
        'Put toys in the storage box and fruits on the coffee table.'))
    assert [s.object_name for s in plan.steps] == list(scene.objects)
    assert plan.as_dict() == {'orange': 'coffee table', 'stuffed animal': 'storage box',
                              'peach': 'coffee table', 'Barbie doll': 'storage box'}
    assert (plan.backend, plan.strategy) == ('embedding', 'offline')


def test_examples_alone_place_by_nearest_neighbours(planner):
    scene = Scene.of(['orange', 'teddy bear'], LIVING)
    plan = planner.plan(scene, Preference(text='', examples=EXAMPLES))
    assert plan.as_dict() == {'orange': 'coffee table', 'teddy bear': 'storage box'}


def test_non_food_is_not_food_and_other_clothes_yield_to_outerwear(planner):
    scene = Scene.of(['apple', 'scissors', 'winter coat', 't-shirt'],
                     ['fruit bowl', 'drawer', 'closet', 'bed'])
    plan = planner.plan(scene, text_preference(
        'Put fruits in the fruit bowl and non-food items in the drawer. Put outerwear in the '
        'closet and other clothes on the bed.'))
    assert plan.as_dict() == {'apple': 'fruit bowl', 'scissors': 'drawer',
                              'winter coat': 'closet', 't-shirt': 'bed'}


def test_attributes_decide_between_rules_of_one_noun(planner):
    scene = Scene.of(['clean shirt', 'muddy shirt', 'white socks', 'black socks'],
                     ['bed', 'hamper', 'top drawer', 'bottom drawer'])
    plan = planner.plan(scene, text_preference(
        'Put clean clothes on the bed and dirty clothes in the hamper.'))
    assert plan.as_dict()['clean shirt'] == 'bed'
    assert plan.as_dict()['muddy shirt'] == 'hamper'
    plan = planner.plan(Scene.of(['white socks', 'black socks'], ['top drawer', 'bottom drawer']),
                        text_preference('Put light-colored clothes in the top drawer and '
                                        'dark-colored clothes in the bottom drawer.'))
    assert plan.as_dict() == {'white socks': 'top drawer', 'black socks': 'bottom drawer'}


def test_update_wins_where_it_speaks_and_the_original_holds_elsewhere(planner):
    receptacles = ['sofa', 'chair', 'rack']
    original = text_preference('Put pillows on the sofa, clothes on the chair, and shoes on the '
                               'rack.')
    updated = original.with_update('Actually, put the clothes on the couch and the pillows on '
                                   'the chair instead.')
    plan = planner.plan(Scene.of(['hoodie', 'body pillow', 'sandals'], receptacles), updated)
    assert plan.as_dict() == {'hoodie': 'sofa', 'body pillow': 'chair', 'sandals': 'rack'}


def test_swap_without_names_exchanges_the_two_groups(planner):
    original = text_preference('Put toys in the storage box and fruits on the coffee table.')
    plan = planner.plan(Scene.of(['orange', 'teddy bear'], LIVING),
                        original.with_update('Sorry, other way around.'))
    assert plan.as_dict() == {'orange': 'storage box', 'teddy bear': 'coffee table'}


def test_placed_objects_get_a_move_only_when_misplaced(planner):
    preference = text_preference('Put toys in the storage box and fruits on the coffee table.')
    plan = planner.plan(Scene.of(['peach'], LIVING), preference,
                        placed={'orange': 'storage box', 'toy car': 'storage box'})
    assert [(s.object_name, s.receptacle) for s in plan.steps] == [
        ('orange', 'coffee table'), ('peach', 'coffee table')]


def test_refinement_moves_only_the_named_objects_to_the_new_receptacle(planner):
    receptacles = ['top drawer', 'plastic box', 'small plastic box']
    original = text_preference('Put medication in the top drawer and toys in the plastic box.')
    updated = original.with_update('Oh, and toys with lots of little pieces, like the marbles, '
                                   'go in the small plastic box.')
    plan = planner.plan(Scene.of(['marbles', 'toy truck', 'aspirin'], receptacles), updated)
    assert plan.as_dict() == {'marbles': 'small plastic box', 'toy truck': 'plastic box',
                              'aspirin': 'top drawer'}


def test_a_category_with_examples_still_takes_the_objects_it_names(planner):
    # "like the hot drinks" names examples; the herbal tea is still tea, the coffee coffee
    receptacles = ['floor', 'shelf', 'cabinet']
    original = text_preference('Put heavy items on the floor and other food on the shelf.')
    updated = original.with_update('the tea and coffee like the hot drinks go in the cabinet')
    plan = planner.plan(Scene.of(['herbal tea', 'instant coffee', 'rice'], receptacles), updated)
    assert plan.as_dict() == {'herbal tea': 'cabinet', 'instant coffee': 'cabinet',
                              'rice': 'shelf'}


def test_kinds_side_by_side_do_not_share_a_noun():
    from planner_pkg.core.language.categories import category_parts
    assert category_parts('tea and coffee'.split()) == ['tea', 'coffee']
    assert category_parts('large and heavy items'.split()) == ['large items', 'heavy items']


def test_cancel_raises_plan_cancelled(planner):
    cancel = threading.Event()
    cancel.set()
    with pytest.raises(PlanCancelled):
        planner.plan(Scene.of(['orange'], LIVING), text_preference('Put fruit on the table.'),
                     cancel=cancel)


def test_choose_receptacles_only_returns_scene_names(planner):
    got = choose_receptacles(['orange', 'kite'], LIVING, Preference(text='', examples=EXAMPLES),
                             embedder=planner.embedder)
    assert set(got) == {'orange', 'kite'} and set(got.values()) <= set(LIVING)


def test_unknown_option_is_an_error():
    with pytest.raises(TypeError, match='unknown offline planner option'):
        OfflinePlanner(embedder=object(), no_such_weight=1.0)


def test_offline_summary_names_each_group_with_a_category_word(planner):
    summary = offline_summary(EXAMPLES, LIVING, planner.embedder)
    assert summary.startswith('Put ') and summary.endswith('.')
    assert 'in the storage box' in summary and 'toy' in summary
    assert 'on the coffee table' in summary and 'fruit' in summary
    replan = planner.plan(Scene.of(['orange', 'stuffed animal'], LIVING),
                          text_preference(summary))
    assert replan.as_dict() == {'orange': 'coffee table', 'stuffed animal': 'storage box'}


def test_offline_summary_names_a_separating_attribute(planner):
    examples = [Placement('clean t-shirt', 'bed'), Placement('clean pants', 'bed'),
                Placement('muddy jeans', 'hamper'), Placement('dirty socks', 'hamper')]
    summary = offline_summary(examples, ['bed', 'hamper'], planner.embedder)
    assert 'clean' in summary and 'dirty' in summary
