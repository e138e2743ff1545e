"""The speech and chat front end (planner_pkg.core.language), one test per mechanism.

Each case is an example of a mechanism, not a sentence the code knows: the words live in
core/language/lexicon.yaml and the rules use spaCy's tags. The accuracy of the whole layer is
measured on the sentence sets (test_gate_pair_sets, test_offline_spoken_chat).
"""

import os

import pytest
from rosenv import REPO
import yaml

from planner_pkg.core.data import load_scenarios
from planner_pkg.core.language import normalize
from planner_pkg.core.offline import OfflinePlanner
from planner_pkg.evaluation.runner import run_dynamic

SHELVES = ['top shelf', 'middle shelf', 'bottom shelf']


@pytest.mark.parametrize('text, receptacles, plain, kind', [
    ('um so put the cups in the sink', [], 'put the cups in the sink', 'filler'),
    ('put the the cups in in the sink', [], 'put the cups in the sink', 'repetition'),
    ('put the cups in the left no wait the right drawer', ['left drawer', 'right drawer'],
     'put the cups in the right drawer', 'self_repair'),
    ('put the cups i mean the mugs in the sink', [], 'put the mugs in the sink', 'self_repair'),
    ('the plates go in bin one no bin two', ['bin 1', 'bin 2'], 'the plates go in bin 2',
     'self_repair'),
    ('put the tins in crate two', ['crate 1', 'crate 2'], 'put the tins in crate 2', 'number'),
    ('pls put ur socks n shirts in the drawer', [],
     'please put your socks and shirts in the drawer', 'abbreviation'),
    ('mugs 2 the sink', ['sink'], 'mugs to the sink', 'abbreviation'),
    ('put the books on the bottm shelf', SHELVES, 'put the books on the bottom shelf', 'typo'),
    ('the toys go on the shelf right', [], 'the toys go on the shelf', 'tag_question'),
    ('drinks middle shelf snacks top shelf', SHELVES,
     'drinks -> middle shelf, snacks -> top shelf', 'telegraphic'),
    ('work was so long today. can you put the fruit in the bowl', ['bowl'],
     'can you put the fruit in the bowl', 'chit_chat'),
    ('pleeease put it away', [], 'please put it away', 'abbreviation'),
])
def test_each_mechanism_rewrites_and_says_so(text, receptacles, plain, kind):
    out = normalize(text, receptacles)
    assert out.text == plain
    assert kind in out.kinds and out.original == text


@pytest.mark.parametrize('text, receptacles', [
    ('Put the books in the toy chest.', ['toy chest']),
    ('Actually, put the fruit on the shelf.', []),
    ('Put things like books on the shelf, please.', []),
    ('put the cups in the drawer on the right', []),       # "right" after a determiner
    ('put no toys on the bed', []),                         # a bare "no" that negates
    ('Toys anywhere but the big blue bin.', ['big blue bin', 'small bin']),  # not a list
    ('Where should the umbrellas go? In the stand.', ['stand']),  # a question answered
])
def test_written_requests_and_look_alikes_are_left_alone(text, receptacles):
    out = normalize(text, receptacles)
    assert out.text == text and out.rewrites == []


def test_a_sensitive_word_in_chit_chat_does_not_stay_in_the_request():
    out = normalize('i just cleaned the counter with the bleach spray. anyway can you put '
                    'the fruit in the bowl', ['bowl', 'counter'])
    assert 'bleach' not in out.text and 'fruit in the bowl' in out.text


def test_the_gate_flags_what_the_front_end_rewrote():
    from planner_pkg.core.types import Preference
    from planner_pkg.gate import SemanticGate

    gate = SemanticGate()
    accepted = Preference('Put the cups in the right drawer.', history=[
        'Put the cups in the right drawer.'])
    result = gate.decide('put the cups in the left no wait the right drawer', accepted,
                         ['left drawer', 'right drawer'])
    assert result.decision == 'rephrase'
    assert 'rewrote_self_repair' in result.flags


def test_a_request_of_fillers_only_is_rejected_with_a_reason():
    from planner_pkg.core.types import Preference
    from planner_pkg.gate import SemanticGate

    result = SemanticGate().decide('um uh hmm', Preference('Put toys in the box.'), ['box'])
    assert result.decision == 'rejected' and result.reason == 'empty'


@pytest.fixture(scope='module')
def planner():
    return OfflinePlanner()


# First runs, before any change for these sets (main at bf66ec4): spoken 0.589 / 0.802,
# chat 0.625 / 0.803 (conflicting / refinement, seed 0). With the front end: spoken
# 0.755 / 0.802, chat 0.912 / 0.853; after the round read off O (which joins them as a dev
# set: 0.686 / 0.802 at its first run) spoken 0.833 / 0.906, chat 0.925 / 0.869, O 0.884 /
# 0.925; the floors sit a little below. Being developed against since, the sets are
# regression sets now, not unseen ones.
@pytest.mark.parametrize('name, conflicting, refinement', [
    ('dynamic_spoken.yml', 0.80, 0.88),
    ('dynamic_chat.yml', 0.90, 0.85),
    ('dynamic_spoken_chat_o.yml', 0.86, 0.90),
])
def test_spoken_and_chat_updates_stay_above_their_floors(planner, name, conflicting,
                                                         refinement):
    scenarios = load_scenarios(os.path.join(REPO, 'test', 'data', name))
    by_kind = run_dynamic(scenarios, planner, seed=0, progress=False)['aggregated']['by_kind']
    assert by_kind['conflicting']['accuracy'] >= conflicting, by_kind
    assert by_kind['refinement']['accuracy'] >= refinement, by_kind


def test_the_plan_says_what_the_front_end_rewrote(planner):
    from planner_pkg.core.types import Preference, Scene

    preference = Preference('Put the fruit on the shelf.', history=[
        'Put the fruit on the shelf.', 'um the the apples go in the bowl'])
    plan = planner.plan(Scene.of(['apple', 'pear'], ['shelf', 'bowl']), preference)
    kinds = {repair.kind for repair in plan.diagnostics.repairs}
    assert {'read_filler', 'read_repetition'} <= kinds


def test_restating_the_latest_accepted_request_is_a_rephrasing():
    """A framing phrase ("change of plan:") says nothing about where things go."""
    from planner_pkg.core.types import Preference
    from planner_pkg.gate import SemanticGate

    summary = ('Put toys in the storage box, balls and books on the shelf, fruits in the fruit '
               'bowl, and recyclables in the recycling bin.')
    latest = 'Actually, change of plan: put everything in the recycling bin instead.'
    accepted = Preference(summary, history=[summary]).with_update(latest)
    result = SemanticGate().decide('Please put everything in the recycling bin.', accepted,
                                   ['storage box', 'shelf', 'fruit bowl', 'recycling bin'])
    assert result.decision == 'rephrase' and result.matched == latest


@pytest.mark.parametrize('text', ['put the u-shaped pillow on the bed',
                                  'put vitamin b and c in the cabinet'])
def test_one_letter_abbreviations_only_stand_between_words(text):
    assert normalize(text).text == text


# ------------------------------------------------------------------ scene names


@pytest.mark.parametrize('text, scene, expected', [
    ('put the coats in the armoire', ('closet', 'shelf'), 'put the coats in the closet'),
    ('books in the toy chest please', ('toy box', 'shelf'), 'books in the toy box please'),
    ('mugs go in the kitchen cupboard', ('kitchen cabinet', 'sink'),
     'mugs go in the kitchen cabinet'),
])
def test_a_receptacle_synonym_becomes_the_scene_s_name(text, scene, expected):
    out = normalize(text, scene)
    assert out.text == expected
    assert out.kinds == ['scene_name']


@pytest.mark.parametrize('text, scene', [
    ('put the trash in the bin', ('bin', 'shelf')),            # the scene's own word
    ('put it in the cupboard', ('cupboard', 'cabinet')),        # both are distinct receptacles
    ('the armoire is lovely', ('closet',)),                     # no receptacle position
    ('toss the trash in bin two', ('bin 2', 'trash can')),      # a word inside a scene name
])
def test_scene_names_leave_other_words_alone(text, scene):
    assert 'scene_name' not in normalize(text, scene).kinds


def test_an_unquoted_yaml_boolean_in_a_lexicon_is_an_error(tmp_path):
    from planner_pkg.core.language.lexicon import lexicon_data

    path = tmp_path / 'lexicon.yaml'
    path.write_text('target_prepositions: [in, on, at]\n', encoding='utf-8')
    with pytest.raises(ValueError, match='target_prepositions/1 is the boolean True'):
        lexicon_data(str(path))


# ------------------------------------------------------------------ one morphology


@pytest.mark.parametrize('word, lemma', [
    ('movies', 'movie'), ('gloves', 'glove'), ('tomatoes', 'tomato'), ('shelves', 'shelf'),
    ('cookies', 'cookie'), ('children', 'child'), ('pants', 'pants'), ('glasses', 'glass'),
    ('books', 'book'), ('news', 'news'), ('dress', 'dress'),
])
def test_both_readers_fold_plurals_the_same_way(word, lemma):
    from planner_pkg.core.language.words import singular
    from planner_pkg.gate.text import stem

    assert singular(word) == lemma
    assert stem(word) == lemma


@pytest.mark.parametrize('word, base', [
    ('bigger', 'big'), ('heavier', 'heavy'), ('lighter', 'light'), ('nearest', 'near'),
    ('dresser', 'dresser'), ('folder', 'folder'), ('counter', 'counter'),
])
def test_comparatives_fold_but_nouns_in_er_stay(word, base):
    from planner_pkg.core.language.morphology import base_form

    assert base_form(word) == base


# ------------------------------------------------------------------ receptacle first


@pytest.mark.parametrize('text, scene, expected', [
    ('so bin one is for the cans and bin two is for the bottles', ('bin 1', 'bin 2'),
     'the cans -> bin 1 and the bottles -> bin 2'),
    ('crate one gets the blocks and crate two gets the toys', ('crate 1', 'crate 2'),
     'the blocks -> crate 1 and the toys -> crate 2'),
    ('the desk is where the laptop lives', ('desk', 'shelf'), 'the laptop -> desk'),
    ('the fridge is for drinks and snacks', (), 'drinks and snacks -> fridge'),
])
def test_a_clause_that_names_the_place_first_is_turned_round(text, scene, expected):
    out = normalize(text, scene)
    assert out.text == expected
    assert 'receptacle_first' in out.kinds


@pytest.mark.parametrize('text, scene', [
    ('the shelf has a crack, put the books in the bin', ('shelf', 'bin')),
    ('put the books on the shelf', ('shelf',)),
    ('the bin is full', ('bin',)),
])
def test_other_sentences_about_a_receptacle_stay(text, scene):
    assert 'receptacle_first' not in normalize(text, scene).kinds


@pytest.mark.parametrize('text, scene, expected', [
    ('the games not the top shelf the bottom one', ('top shelf', 'bottom shelf'),
     'the games -> the bottom shelf'),
    ('put the games not on the top shelf on the bottom one', ('top shelf', 'bottom shelf'),
     'put the games on the bottom shelf'),
])
def test_a_correction_without_a_marker_keeps_the_later_phrase(text, scene, expected):
    out = normalize(text, scene)
    assert out.text == expected
    assert 'self_repair' in out.kinds


@pytest.mark.parametrize('text', [
    'put the cups not the mugs in the cabinet',      # a negated object, then a place
    'put the toys not in the box but in the bin',    # "but" marks the written form
])
def test_a_negation_followed_by_another_phrase_is_not_a_correction(text):
    assert 'self_repair' not in normalize(text, ('cabinet', 'box', 'bin')).kinds


@pytest.mark.parametrize('text, expected', [
    ('the oats go where the snacks go', 'the oats go in the same place as the snacks'),
    ('put the mugs where the cups belong', 'put the mugs in the same place as the cups'),
])
def test_where_the_y_go_is_a_reference_to_their_place(text, expected):
    out = normalize(text, ('shelf', 'cabinet'))
    assert out.text == expected
    assert 'reference' in out.kinds


@pytest.mark.parametrize('text, expected', [
    # a receptacle right after the things of a reference is the place asked for
    ('the hats go same place as the scarves the hall basket',
     'the hats go in the hall basket'),
    ('put the hats where the scarves go on the coat rack', 'put the hats on the coat rack'),
    ('put the hats on the same shelf as the scarves um the hall basket',
     'put the hats on the hall basket'),
    # with no receptacle after its things, another clause or a comma between (a list of
    # placements, perhaps), the reference stays
    ('put the hats in the same place as the scarves, the gloves on the coat rack',
     'put the hats in the same place as the scarves, the gloves on the coat rack'),
    ('put the hats in the same place as the scarves', 'put the hats in the same place as the '
     'scarves'),
    ('put the hats in the same place as the scarves and the gloves on the coat rack',
     'put the hats in the same place as the scarves and the gloves on the coat rack'),
])
def test_a_reference_followed_by_the_receptacle_it_means_is_that_receptacle(text, expected):
    assert normalize(text, ('hall basket', 'coat rack')).text == expected


@pytest.mark.parametrize('text, expected', [
    # after a receptacle, things then a place preposition start the next placement
    ('hats on the coat rack scarves in the hall basket',
     'hats on the coat rack, scarves in the hall basket'),
    ('hats on the coat rack wool scarves go in the hall basket and gloves in the drawer',
     'hats on the coat rack, wool scarves go in the hall basket and gloves in the drawer'),
    # a verb or another word that names nothing between the two keeps one sentence
    ('the hats on the coat rack go in the hall basket',
     'the hats on the coat rack go in the hall basket'),
    ('put the hats on the coat rack tonight please and gloves in the drawer',
     'put the hats on the coat rack tonight please and gloves in the drawer'),
])
def test_a_run_on_list_of_placements_gets_its_commas(text, expected):
    assert normalize(text, ('hall basket', 'coat rack', 'drawer')).text == expected


@pytest.mark.parametrize('text', [
    'put the forks in the drawer where the spoons go',   # describes the drawer named
    'i know where the cups go',                          # no placing verb before it
])
def test_where_after_a_receptacle_or_another_verb_stays(text):
    assert 'reference' not in normalize(text, ('drawer', 'cabinet')).kinds


@pytest.mark.parametrize('text, expected', [
    ('put the mail on the table b4 i get home', 'put the mail on the table'),
    ('once you finish, put the shoes on the rack', 'put the shoes on the rack'),
])
def test_a_clause_of_time_that_places_nothing_is_an_aside(text, expected):
    out = normalize(text, ())
    assert out.text == expected
    assert 'chit_chat' in out.kinds


@pytest.mark.parametrize('text', [
    'if the box is full put them on the shelf',       # a condition on a receptacle: a rule
    'put the cups in the sink before the plates',     # "before" as a preposition
    'when you get home',                               # nothing else is asked
])
def test_clauses_that_matter_stay(text):
    assert 'chit_chat' not in normalize(text, ()).kinds


def test_a_chat_asterisk_correction_keeps_the_corrected_words():
    out = normalize('dumbbells on the top rack pls *bottom rack', ('top rack', 'bottom rack'))
    assert out.text == 'dumbbells on the bottom rack'
    assert normalize('put 2*3 boxes on the shelf', ('shelf',)).text == \
        'put 2*3 boxes on the shelf'


@pytest.mark.parametrize('text, scene, expected', [
    # an emoji between two clauses ends the first: the chit-chat before it goes alone
    ('the dog chewed my slipper again 😤 shoes go in the cubby pls', ['cubby'],
     'shoes go in the cubby please'),
    # a parenthesis with a verb of its own that places nothing is an aside
    ('the towels go in the linen cupboard (we finally fixed its door!)', ['linen cupboard'],
     'the towels go in the linen cupboard'),
    # one that only lists examples stays
    ('the greens (kale, chard) go in the crisper', ['crisper'],
     'the greens (kale, chard) go in the crisper'),
    # each part between commas is a telegraphic list or not on its own
    ('put the rice in the pantry, lentils tin, oats jar', ['pantry', 'tin', 'jar'],
     'put the rice in the pantry, lentils -> tin, oats -> jar'),
    ('mugs in the cupboard, everything else drawer', ['cupboard', 'drawer'],
     'mugs in the cupboard, everything else -> drawer'),
])
def test_chat_punctuation_marks_what_asks_and_what_does_not(text, scene, expected):
    assert normalize(text, scene).text == expected


def test_an_emoji_after_a_word_that_needs_its_noun_ends_no_clause():
    assert '.' not in normalize('put the 🧦 in the drawer', ['drawer']).text


@pytest.mark.parametrize('case', yaml.safe_load(open(
    os.path.join(REPO, 'test', 'data', 'front_end_cases.yml'), encoding='utf-8')),
    ids=lambda case: case['text'][:40])
def test_spoken_and_chat_constructions_read_as_their_plain_request(case):
    assert normalize(case['text'], case['scene']).text == case['expected'], case['why']


def test_a_receptacle_noun_inside_same_as_is_the_reference_not_a_scene_receptacle():
    from planner_pkg.core.language.parse import parse
    clauses = parse('put the cups on the same shelf as the plates',
                    ['top shelf', 'bottom shelf']).clauses
    assert [(c.receptacle, c.like) for c in clauses] == [('', 'plates')]
