"""Closed-loop cases of the offline planner: mixed example groups and narrower updates."""

from offline_helpers import final_places
import pytest

from planner_pkg.core.offline import OfflinePlanner, offline_summary
from planner_pkg.core.types import Placement, Preference, Scene

RECEPTACLES = ['storage box', 'shelf', 'fruit bowl', 'recycling bin']
EXAMPLES = [Placement(o, r) for o, r in [
    ('teddy bear', 'storage box'), ('toy truck', 'storage box'), ('soccer ball', 'shelf'),
    ('baseball', 'shelf'), ('pear', 'fruit bowl'), ('grapes', 'fruit bowl'), ('novel', 'shelf'),
    ('newspaper', 'shelf'), ('soda can', 'recycling bin'), ('empty jar', 'recycling bin')]]
OBJECTS = ['toy airplane', 'apple', 'banana', 'orange', 'toy car', 'Lego brick', 'book',
           'magazine', 'water bottle', 'tennis ball']
ONE_NAME_SHELF = ('Put toys in the storage box, balls on the shelf, fruits in the fruit bowl, '
                  'and recyclables in the recycling bin.')


@pytest.fixture(scope='module')
def planner():
    return OfflinePlanner()


def _replan(planner, summary, update, objects=OBJECTS):
    """Return (first plan, final places) after the update arrives once the first plan ran."""
    return final_places(planner, summary, update, objects, RECEPTACLES, EXAMPLES)


def test_a_mixed_group_is_named_with_each_of_its_categories(planner):
    summary = offline_summary(EXAMPLES, RECEPTACLES, planner.embedder)
    shelf = next(c for c in summary.split(', ') if 'shelf' in c)
    assert 'ball' in shelf and 'book' in shelf
    assert 'toys in the storage box' in summary and 'fruits in the fruit bowl' in summary
    first = planner.plan(Scene.of(OBJECTS, RECEPTACLES),
                         Preference(text=summary, history=[summary], examples=EXAMPLES))
    assert first.as_dict()['book'] == 'shelf' and first.as_dict()['tennis ball'] == 'shelf'


def test_other_mixed_groups_are_split_but_uniform_ones_are_not(planner):
    examples = [Placement(o, r) for o, r in [
        ('tennis ball', 'shelf'), ('basketball', 'shelf'), ('paperback', 'shelf'),
        ('textbook', 'shelf'), ('hammer', 'closet'), ('screwdriver', 'closet')]]
    summary = offline_summary(examples, ['shelf', 'closet'], planner.embedder)
    assert 'ball' in summary and 'book' in summary and 'tools in the closet' in summary
    uniform = [Placement(o, 'bowl') for o in ('apple', 'banana', 'pear', 'grapes')] + \
        [Placement('fork', 'drawer'), Placement('spoon', 'drawer')]
    summary = offline_summary(uniform, ['bowl', 'drawer'], planner.embedder)
    assert summary.startswith('Put fruits in the bowl and ')
    assert ' and ' not in summary.split(' in the bowl')[0]


@pytest.mark.parametrize('summary', [None, ONE_NAME_SHELF])
@pytest.mark.parametrize('update', ['Actually, old magazines go in the recycling bin.',
                                    'Magazines should go into the recycling bin from now on.'])
def test_a_narrower_update_moves_only_objects_of_its_kind(planner, summary, update):
    summary = summary or offline_summary(EXAMPLES, RECEPTACLES, planner.embedder)
    first, final = _replan(planner, summary, update)
    assert first['magazine'] == 'shelf' and first['book'] == 'shelf'
    assert final['magazine'] == 'recycling bin'
    assert {o: r for o, r in final.items() if o != 'magazine'} == \
        {o: r for o, r in first.items() if o != 'magazine'}


def test_a_narrower_update_of_another_kind_leaves_its_siblings(planner):
    objects = OBJECTS + ['newspaper', 'comic book']
    first, final = _replan(planner, ONE_NAME_SHELF,
                           'Please put the newspapers in the recycling bin too.', objects)
    assert first['newspaper'] == 'shelf'
    assert {o for o in objects if final[o] != first[o]} == {'newspaper'}
    first, final = _replan(planner, ONE_NAME_SHELF, 'Put the comic books in the storage box.',
                           objects)
    assert {o for o in objects if final[o] != first[o]} == {'comic book'}


def test_examples_alone_carry_an_attribute_that_sets_their_groups_apart():
    examples = [Placement('white t-shirt', 'hamper'), Placement('ivory blouse', 'hamper'),
                Placement('black t-shirt', 'laundry basket'),
                Placement('dark brown leather jacket', 'laundry basket'),
                Placement('clean mug', 'cabinet'), Placement('dry plate', 'cabinet')]
    objects = ['white socks', 'beige pants', 'black jeans', 'navy sweater', 'light gray hoodie']
    scene = Scene.of(objects, ['hamper', 'laundry basket', 'cabinet'])
    plan = OfflinePlanner().plan(scene, Preference(text='', examples=examples))
    assert plan.as_dict() == {'white socks': 'hamper', 'beige pants': 'hamper',
                              'black jeans': 'laundry basket', 'navy sweater': 'laundry basket',
                              'light gray hoodie': 'hamper'}


LINEN = Scene.of(['bath towel', 'hand towel', 'fitted sheet', 'pillowcase', 'shampoo'],
                 ['upper shelf', 'lower shelf', 'basket'])
LINEN_TEXT = ('Towels go on the upper shelf, bedding on the lower shelf, '
              'and toiletries in the basket.')


@pytest.mark.parametrize('update', ['switch the towels and the bedding',
                                    'Could you swap the bedding with the towels?'])
def test_a_swap_of_two_named_groups_exchanges_their_places(planner, update):
    before = planner.plan(LINEN, Preference(LINEN_TEXT, history=[LINEN_TEXT])).as_dict()
    assert before['bath towel'] == 'upper shelf' and before['pillowcase'] == 'lower shelf'
    history = [LINEN_TEXT, update]
    after = planner.plan(LINEN, Preference(' '.join(history), revision=1,
                                           history=history)).as_dict()
    assert {o: after[o] for o in ('bath towel', 'hand towel')} == {
        'bath towel': 'lower shelf', 'hand towel': 'lower shelf'}
    assert {o: after[o] for o in ('fitted sheet', 'pillowcase')} == {
        'fitted sheet': 'upper shelf', 'pillowcase': 'upper shelf'}
    assert after['shampoo'] == before['shampoo']


def test_a_swap_naming_no_group_the_planner_knows_changes_nothing(planner):
    history = [LINEN_TEXT, 'swap the lamps and the rugs']
    after = planner.plan(LINEN, Preference(' '.join(history), revision=1, history=history))
    first = planner.plan(LINEN, Preference(LINEN_TEXT, history=[LINEN_TEXT]))
    assert after.as_dict() == first.as_dict()
