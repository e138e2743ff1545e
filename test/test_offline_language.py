"""Tests of the offline planner's preference reader (no model needed)."""

from planner_pkg.core.language.clauses import read_preference
from planner_pkg.core.language.mentions import find_mentions
from planner_pkg.core.language.words import mentions_object, tokenize


def rules_of(text, receptacles):
    return [(r.category, r.kind, r.negative, r.receptacle)
            for r in read_preference(text, receptacles).rules]


def test_clauses_split_on_receptacle_mentions_and_keep_multi_category_phrases():
    reading = read_preference(
        'Put books and magazines on the coffee table, stuffed animals on the sofa, and other '
        'toys in the storage box.', ['coffee table', 'sofa', 'storage box'])
    assert [(r.parts, r.kind, r.receptacle) for r in reading.rules] == [
        (['books', 'magazines'], 'plain', 'coffee table'),
        (['stuffed animals'], 'plain', 'sofa'),
        (['toys'], 'other', 'storage box')]


def test_synonyms_and_relative_receptacle_phrases_ground_to_scene_names():
    scene = ['storage chest', 'closet', 'closet drawer', 'sofa']
    assert rules_of('Fold the summer clothes into the drawer inside the closet.', scene) == [
        ('summer clothes', 'plain', False, 'closet drawer')]
    assert rules_of('Actually, put the clothes on the couch.', scene) == [
        ('clothes', 'plain', False, 'sofa')]
    # The coffee table only says where the bowl is.
    assert rules_of('The fruit should go in the fruit bowl on the coffee table.',
                    ['coffee table', 'fruit bowl']) == [('fruit', 'plain', False, 'fruit bowl')]


def test_numbered_receptacles_do_not_match_each_other():
    mentions = find_mentions(tokenize('put pots in cabinet 1 and mugs in cabinet 2'),
                             ['cabinet 1', 'cabinet 2'])
    assert [m.receptacle for m in mentions] == ['cabinet 1', 'cabinet 2']


def test_pronouns_ones_and_named_examples_are_resolved():
    assert rules_of("Actually, don't recycle the newspapers; put them on the side table.",
                    ['recycling bin', 'side table']) == [('newspapers', 'plain', False,
                                                          'side table')]
    text = 'The dark clothes go in the hamper and the light-colored ones in the basket.'
    assert rules_of(text, ['hamper', 'basket'])[1] == (
        'light-colored clothes', 'plain', False, 'basket')
    rule = read_preference('Small snow gear like gloves goes on the closet shelf.',
                           ['closet', 'closet shelf']).rules[0]
    assert (rule.category, rule.examples) == ('small snow gear', ['gloves'])
    assert mentions_object('duplo', 'Lego Duplo set')
    assert not mentions_object('duplo', 'Lego brick')


def test_a_leading_attribute_covers_bare_conjuncts_and_ones_takes_the_whole_antecedent():
    reading = read_preference('The heavy boots and sandals go on the rack and the light ones '
                              'go in the basket.', ['rack', 'basket'])
    assert [(r.parts, r.receptacle) for r in reading.rules] == [
        (['heavy boots', 'heavy sandals'], 'rack'), (['light boots', 'light sandals'], 'basket')]
    # "ones" right after its noun, in the same clause, is that noun.
    assert read_preference('put the candles in the drawer and the mugs the chipped ones in '
                           'the bin', ['drawer', 'bin']).rules[1].category == 'chipped mugs'
    # A conjunct with its own words keeps them; a bare attribute still shares the noun.
    assert read_preference('Old magazines and paperback novels go on the shelf.',
                           ['shelf']).rules[0].parts == ['old magazines', 'paperback novels']
    assert read_preference('Large and heavy items go on the floor.',
                           ['floor']).rules[0].parts == ['large items', 'heavy items']


def test_negations_else_and_exclusions_are_flags():
    scene = ['bowl', 'drawer', 'shelf', 'bottom shelf']
    assert rules_of("Don't put the toys in the drawer.", scene) == [
        ('toys', 'plain', True, 'drawer')]
    assert rules_of('Put non-food items in the drawer and everything else on the shelf.',
                    scene) == [('food', 'non', False, 'drawer'), ('', 'else', False, 'shelf')]
    assert rules_of('Put non-perishable food items on the bottom shelf.', scene) == [
        ('non-perishable food', 'plain', False, 'bottom shelf')]
    # A trailing remark with no objects makes no rule.
    assert rules_of('Put the food on the tray so nothing spills on the shelf.',
                    ['tray', 'shelf']) == [('food', 'plain', False, 'tray')]


def test_swap_requests_are_recognised():
    reading = read_preference('Sorry, other way around.', ['hamper', 'laundry basket'])
    assert reading.swap and not reading.rules
    assert not read_preference('Put toys in the hamper.', ['hamper']).swap
