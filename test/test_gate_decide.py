"""Gate decisions for every pair kind, on cases written for this suite (MiniLM loaded once)."""

from dataclasses import replace

import pytest

from planner_pkg.core.types import Preference
from planner_pkg.gate import GateConfig, SemanticGate


@pytest.fixture(scope='module')
def gate():
    return SemanticGate(replace(GateConfig(), rate_limit=0))


def decide(gate, old, new, receptacles=()):
    return gate.decide(new, Preference(text=old, history=[old]), receptacles)


REPHRASES = {
    'synonym': ('Put the blankets on the couch.', 'Put the blankets on the sofa.'),
    'synonym_object': ('Put the sneakers in the closet.', 'Put the trainers in the closet.'),
    'word_order': ('Put the pens in the cup and the notebooks on the desk.',
                   'The notebooks go on the desk and the pens go in the cup.'),
    'paraphrase': ('Put the heavy pots on the bottom shelf.',
                   'The heavier pots belong on the lowest shelf.'),
    'filler': ('Put the remote on the table.',
               'Okay, um, could you please put the remote on the table? Thank you so much!'),
}
NEW = {
    'swapped_roles': ('Put the pens in the cup and the notebooks on the desk.',
                      'Put the notebooks in the cup and the pens on the desk.'),
    'negation': ('Put the remote on the table.', "Don't put the remote on the table."),
    'different_object': ('Put the forks in the drawer.', 'Put the napkins in the drawer.'),
    'different_receptacle': ('Put the forks in the drawer.', 'Put the forks in the basket.'),
    'added_detail': ('Put the coats in the closet.',
                     'Put the wool coats in the closet and the raincoats on the hook.'),
    'added_modifier': ('Put the coats in the closet.', 'Put the wool coats in the closet.'),
    'opposite_modifier': ('Put the wet towels on the rack.', 'Put the dry towels on the rack.'),
    'unrelated': ('Put the forks in the drawer.', 'Turn off the lights in the hallway.'),
}


@pytest.mark.parametrize('kind', sorted(REPHRASES))
def test_a_rephrasing_of_each_kind_matches_the_same_assignments(gate, kind):
    old, new = REPHRASES[kind]
    result = decide(gate, old, new)
    assert result.decision == 'rephrase', (kind, result)
    assert result.matched == old
    assert result.reason in ('same_assignments', 'same_text')


@pytest.mark.parametrize('kind', sorted(NEW))
def test_a_change_of_each_kind_is_a_new_assignment(gate, kind):
    old, new = NEW[kind]
    result = decide(gate, old, new)
    assert result.decision == 'new', (kind, result)
    assert result.reason == 'new_assignment' and result.matched == ''


def test_scene_receptacles_ground_synonyms(gate):
    result = decide(gate, 'Put the cereal in the cabinet.', 'Put the cereal in the cupboard.',
                    ['cabinet', 'fridge'])
    assert result.decision == 'rephrase'


def test_distinct_scene_receptacles_are_not_merged_as_synonyms(gate):
    scene = ['hamper', 'laundry hamper']
    result = decide(gate, 'Put the socks in the hamper.', 'Put the socks in the laundry hamper.',
                    scene)
    assert result.decision == 'new'


def test_matches_an_older_history_text_and_names_it(gate):
    summary = 'Put the books on the shelf and the toys in the bin.'
    preference = Preference(text=summary, history=[summary]).with_update(
        'Put the mugs in the sink.')
    result = gate.decide('Could you put the mugs in the sink, please?', preference)
    assert result.decision == 'rephrase' and result.matched == 'Put the mugs in the sink.'
    result = gate.decide('The toys go in the bin and the books go on the shelf.', preference)
    assert result.decision == 'rephrase' and result.matched == summary
    assert 0.0 < result.similarity <= 1.0


def test_partial_restatement_of_a_summary_is_new(gate):
    summary = 'Put the books on the shelf and the toys in the bin.'
    result = decide(gate, summary, 'Put the books on the shelf.')
    assert result.decision == 'new'


def test_warm_up_runs_without_a_request(gate):
    gate.warm_up()
    assert gate.limiter.retry_after() == 0.0


def test_no_history_means_new(gate):
    result = gate.decide('Put the books on the shelf.', Preference(text=''))
    assert result.decision == 'new' and result.reason == 'no_history'


def test_similarity_is_the_best_raw_cosine(gate):
    old = 'Put the books on the shelf.'
    result = decide(gate, old, 'Put the books on the shelf please.')
    expected = float(gate.embedder.similarity([result.text], [old])[0, 0])
    assert result.similarity == pytest.approx(expected, abs=1e-5)


def test_baseline_is_raw_cosine_at_095(gate):
    old = 'Put the books on the shelf and the toys in the bin.'
    swapped = 'Put the toys on the shelf and the books in the bin.'
    preference = Preference(text=old, history=[old])
    base = gate.baseline(swapped, preference)
    assert (base.decision == 'rephrase') == (base.similarity >= 0.95)
    assert gate.decide(swapped, preference).decision == 'new'


def test_sided_phrases_are_not_collapsed_onto_one_scene_receptacle(gate):
    scene = ['storage box', 'shelf']
    old = 'Put the plastic cups in the left storage box and the metal cups in the right one.'
    new = 'Put the metal cups in the left storage box and the plastic cups in the right one.'
    assert decide(gate, old, new, scene).decision == 'new'
    assert decide(gate, 'Put the cups in the big storage box.', 'Put the cups in the storage box.',
                  scene).decision == 'new'
    assert decide(gate, 'Put the cups in the storage box.', 'Put the cups in the box.',
                  scene).decision == 'rephrase'


@pytest.mark.parametrize('old, new, expected', [
    ('Put the boots under the bench.', 'Put the boots on the bench.', 'new'),
    ('Put the boots next to the bench.', 'Put the boots beside the bench.', 'rephrase'),
    ('Put the boots in the bin.', 'Put the boots inside the bin.', 'rephrase'),
    ('Put the boots behind the door.', 'Put the boots in front of the door.', 'new'),
])
def test_spatial_relation_is_part_of_the_placement(gate, old, new, expected):
    assert decide(gate, old, new).decision == expected


def test_concurrent_decisions_agree_with_serial_ones(gate):
    from concurrent.futures import ThreadPoolExecutor

    old = 'Put the pens in the cup and the notebooks on the desk.'
    texts = ['The notebooks go on the desk and the pens go in the cup.',
             'Put the notebooks in the cup and the pens on the desk.',
             'Put the red pens in the cup and the notebooks on the desk.',
             'Please put the pens in the cup and the notebooks on the desk.'] * 3
    serial = [decide(gate, old, t).decision for t in texts]
    with ThreadPoolExecutor(4) as pool:
        parallel = list(pool.map(lambda t: decide(gate, old, t).decision, texts))
    assert parallel == serial == ['rephrase', 'new', 'new', 'rephrase'] * 3


def test_history_texts_skip_the_merged_join_but_keep_a_distinct_text():
    from planner_pkg.core.types import Preference
    from planner_pkg.gate.gate import SemanticGate

    pref = Preference(text='Put toys in the box.', history=['Put toys in the box.'])
    pref = pref.with_update('Put books on the shelf.')
    assert SemanticGate.history_texts(pref) == ['Put toys in the box.',
                                                'Put books on the shelf.']
    summary_only = Preference(text='Put fruit in the bowl.', history=[])
    assert SemanticGate.history_texts(summary_only) == ['Put fruit in the bowl.']


# ------------------------------------------------------------------ against the rules in force

BOOKS = 'Put the books on the shelf and the toys in the box.'
CLOSET = 'Actually, put the books in the closet.'
ROOM = ('shelf', 'box', 'closet')


@pytest.fixture(scope='module')
def history_gate():
    from dataclasses import replace

    from planner_pkg.gate import SemanticGate, default_config

    return SemanticGate(replace(default_config(), rate_limit=0))


@pytest.mark.parametrize('text, decision, detail', [
    # restating the latest request: nothing changes
    ('Please put the books in the closet.', 'rephrase', 'same_assignments'),
    # restating the summary a later request overrode: a change back, not a rephrasing
    (BOOKS, 'new', 'overridden'),
    # the rules in force, drawn from both texts: nothing changes
    ('put the toys in the box and the books in the closet', 'rephrase', 'effective_rules'),
    ('put the toys in the closet', 'new', 'different_receptacle'),
])
def test_a_request_is_compared_with_the_rules_in_force(history_gate, text, decision, detail):
    from planner_pkg.core.types import Preference

    preference = Preference(text=BOOKS).with_update(CLOSET)
    result = history_gate.decide(text, preference, ROOM)
    assert (result.decision, result.detail) == (decision, detail)
