"""Check the gate on sets I and J, in yet other styles, each written before the code it tests.

Style: terse commands with articles dropped ('Cups in sink'), chatty speech with hedges and
regional filler ('mate', 'no worries if not', 'thanks heaps'), British words (jumpers, settee,
the shopping), plural/singular changes, generic nouns (stuff, things, gear), receptacles with
modifiers ('the big blue bin') in scenes that also hold a similar receptacle. Weighted towards
synonym, paraphrase and filler. No pair comes from the dev file or the earlier sets.

First run, before any code change (gate at d2005d9, run_gate_eval(SET_I)): 0.667 (38/57),
every error a missed rephrasing (new->same 0). By kind: synonym 0.33 (4/12: spectacles,
pail, toilet rolls, shopping, hamper/laundry basket, sports gear, kleenex, drying rack
unknown), filler 0.11 (1/9: a trailing aside such as 'if that makes sense', 'no worries if
not', 'that would be ace', 'thanks heaps' read as an added item), paraphrase 0.78,
word_order 0.80 ('goes' stemmed to 'goe' and kept as a modifier), every not-same kind 1.00.
This is the honest generalisation estimate of the gate as it was.

After general fixes (no word added for this set): 0.807 (46/57), new->same still 0. By kind:
synonym 0.42, filler 0.78, paraphrase 0.78, word_order 1.00, every not-same kind 1.00.
Fixes: inflected filler verbs are dropped after stemming; words before a placement verb are
not the item ('just wondering, put the mail'); an item-only clause shaped like an aside
('if'/copula) that MiniLM puts nearer chit-chat than objects is not an item; with a scene, a
receptacle phrase naming no scene receptacle is the earlier one when that is its nearest
scene receptacle (drying rack -> dish rack, not shoe rack). Still missed, and why: object
synonyms (MiniLM puts cups/mugs 0.71 and books/textbooks 0.81 as close as spectacles/glasses
0.74, so no threshold is safe), pail/bucket and laundry basket/hamper (MiniLM puts sink and
closet nearer), 'thanks heaps'/'much obliged' (no aside shape), 'any towels you find',
'the bowl by the door is where keys go'. That 0.807 is what the general rules alone reach.

Then word lists, since MiniLM cannot tell object synonyms apart: common household synonym
groups (glasses/spectacles, toilet paper/loo roll, tissue/kleenex, groceries/shopping,
gear/kit/equipment, bucket/pail, hamper = laundry basket, dish rack/drying rack and ~20 more
not in this set) and chat phrases (much obliged, thanks heaps, no worries, no bother, to be
fair ...): 0.965 (55/57), new->same 0; misses 'any towels you find' and 'the bowl by the door
is where keys go'. Some list entries come from this set's misses, so 0.965 is a regression
figure, not a generalisation estimate (the first run, 0.667, is).

Set J (22 pairs: text-message notes 'dishes -> sink, thx!!', questions 'Can the toys go ...?',
dismissive 'honestly whatever', American words), written after those changes and run once
before any further change: 0.864 (19/22), new->same 0 (filler 0.60, paraphrase 0.67, synonym
1.00, every not-same kind 1.00). The honest estimate of the gate after this round. Misses:
the arrow read as nothing, a question's leading 'can' read as the noun, 'whatever' read as
'anything'; after the general fixes (arrows mean 'in', a clause-initial 'can' before a
determiner is the modal, a clause of dismissive words and filler is dropped): J 1.000.
"""

from gate_pair_sets import assert_every_kind_mostly_right, hits_by_kind, pair
import pytest

from planner_pkg.evaluation.gate_eval import run_gate_eval

_p = pair


BINS = ('big blue bin', 'small red bin', 'shelf')

SET_I = [
    # synonym
    _p('Toys in the big blue bin.', 'Toys in the large blue bin.', True, 'synonym', BINS),
    _p('Jumpers in the wardrobe, please.', 'Sweaters in the closet, please.', True, 'synonym',
       ('wardrobe', 'dresser')),
    _p('Put my spectacles on the nightstand.', 'Put my glasses on the nightstand.', True,
       'synonym', ('nightstand', 'desk')),
    _p('Sponges go in the pail.', 'Sponges go in the bucket.', True, 'synonym',
       ('bucket', 'sink')),
    _p('Put the toilet rolls in the bathroom cabinet.',
       'Put the toilet paper in the bathroom cabinet.', True, 'synonym',
       ('bathroom cabinet', 'shelf')),
    _p('Put the shopping in the pantry.', 'Put the groceries in the pantry.', True, 'synonym',
       ('pantry', 'fridge')),
    _p('Dirty clothes in the hamper.', 'Dirty clothes in the laundry basket.', True, 'synonym',
       ('hamper', 'closet')),
    _p('Pop the cushions on the settee.', 'Put the pillows on the couch.', True, 'synonym',
       ('sofa', 'armchair')),
    _p('Put the sports gear in the garage locker.',
       'Put the sports equipment in the garage locker.', True, 'synonym',
       ('garage locker', 'shelf')),
    _p('Put the tissues on the bedside table.', 'Put the kleenex on the nightstand.', True,
       'synonym', ('nightstand', 'dresser')),
    _p('Stack the plates in the dish rack.', 'Stack the plates in the drying rack.', True,
       'synonym', ('dish rack', 'shoe rack')),
    _p("Put the kids' stuff in the toy chest.", "Put the children's things in the toy box.",
       True, 'synonym', ('toy chest', 'bookcase')),
    # paraphrase
    _p('Books on the shelf.', 'The shelf is for the books.', True, 'paraphrase'),
    _p('Put the remote on the coffee table.', 'The remote lives on the coffee table.', True,
       'paraphrase'),
    _p('Keep the pens in the desk drawer.', 'Pens belong in the drawer of the desk.', True,
       'paraphrase'),
    _p('Put the mugs in the cupboard.', 'Mugs should end up in the cupboard.', True,
       'paraphrase'),
    _p('Hang the coats on the hooks.', 'Coats get hung on the hooks.', True, 'paraphrase'),
    _p('Put the towels in the linen closet.', 'Any towels you find go in the linen closet.',
       True, 'paraphrase'),
    _p('Throw the wrappers in the bin.', 'Wrappers go straight in the bin.', True,
       'paraphrase'),
    _p('Put the laptop on the desk.', 'The laptop should sit on the desk.', True, 'paraphrase'),
    _p('Put the keys in the bowl by the door.', 'The bowl by the door is where keys go.', True,
       'paraphrase'),
    # filler
    _p('Shoes on the rack.', 'Um, so, shoes on the rack I reckon, if that makes sense.', True,
       'filler'),
    _p('Put the toys in the toy box.',
       'Could you maybe, like, put the toys in the toy box? No worries if not.', True,
       'filler'),
    _p('Put the books on the shelf.', "Oh and, er, books on the shelf, if it's no bother.",
       True, 'filler'),
    _p('Put the cups in the sink.', 'Cups in the sink please mate.', True, 'filler'),
    _p('Put the mail on the table.',
       'Just wondering if you could put the mail on the table, that would be ace.', True,
       'filler'),
    _p('Put the blankets in the chest.',
       'Sorry to be a pain, but the blankets go in the chest, okay?', True, 'filler'),
    _p('Put the dishes in the dishwasher.', 'Dishes in the dishwasher, yeah? Thanks heaps.',
       True, 'filler'),
    _p('Put the magazines in the basket.',
       "Honestly I'd just put the magazines in the basket, to be fair.", True, 'filler'),
    _p('Put the coats on the hooks.', 'Kindly put the coats on the hooks, much obliged.', True,
       'filler'),
    # word order
    _p('Cups in sink, plates in rack.', 'Plates in rack, cups in sink.', True, 'word_order'),
    _p('Put the toys in the box and the books on the shelf and the shoes on the rack.',
       'Shoes on the rack, books on the shelf, toys in the box.', True, 'word_order'),
    _p('Blankets on the bed, pillows on the couch.',
       'On the couch the pillows, on the bed the blankets.', True, 'word_order'),
    _p('Put the apples in the bowl and the milk in the fridge.',
       'In the fridge goes the milk, and in the bowl go the apples.', True, 'word_order'),
    _p('Towels in the cupboard and soap by the sink.',
       'Soap by the sink and towels in the cupboard.', True, 'word_order'),
    # negation
    _p('Put the shoes on the rack.', 'Do not put the shoes on the rack.', False, 'negation'),
    _p('Toys in the big blue bin.', 'Toys anywhere but the big blue bin.', False, 'negation',
       BINS),
    _p('Put the glasses in the cupboard.', 'Never put the glasses in the cupboard.', False,
       'negation'),
    _p('Keep the stuff on the desk.', 'Keep the stuff off the desk.', False, 'negation'),
    # swapped roles
    _p('Books on the shelf, toys in the box.', 'Toys on the shelf, books in the box.', False,
       'swapped_roles'),
    _p('Cups in the sink and plates in the rack.', 'Plates in the sink and cups in the rack.',
       False, 'swapped_roles'),
    _p('Put the blankets in the chest and the pillows on the bed.',
       'Put the pillows in the chest and the blankets on the bed.', False, 'swapped_roles'),
    _p('Socks in the top drawer, shirts in the bottom drawer.',
       'Shirts in the top drawer, socks in the bottom drawer.', False, 'swapped_roles'),
    # different object
    _p('Put the mugs in the cupboard.', 'Put the bowls in the cupboard.', False,
       'different_object'),
    _p('Toys in the big blue bin.', 'Books in the big blue bin.', False, 'different_object',
       BINS),
    _p('Put the pens in the drawer.', 'Put the pencils in the drawer.', False,
       'different_object'),
    _p('Put the forks in the drawer.', 'Put the spoons in the drawer.', False,
       'different_object'),
    # different receptacle
    _p('Toys in the big blue bin.', 'Toys in the small red bin.', False, 'different_receptacle',
       BINS),
    _p('Put the towels in the cupboard.', 'Put the towels in the drawer.', False,
       'different_receptacle'),
    _p('Shoes on the rack.', 'Shoes in the closet.', False, 'different_receptacle'),
    _p('Put the plates in the dish rack.', 'Put the plates in the shoe rack.', False,
       'different_receptacle', ('dish rack', 'shoe rack')),
    _p('Put the jumpers in the wardrobe.', 'Put the jumpers in the dresser.', False,
       'different_receptacle', ('wardrobe', 'dresser')),
    # added detail
    _p('Put the shirts in the closet.', 'Put the clean shirts in the closet.', False,
       'added_detail'),
    _p('Books on the shelf.', 'Books on the shelf and magazines in the rack.', False,
       'added_detail'),
    _p('Put the toys in the bin.', 'Put the toys in the bin, but the puzzles on the shelf.',
       False, 'added_detail'),
    # unrelated
    _p('Put the toys in the box.', 'What is the weather like?', False, 'unrelated'),
    _p('Books on the shelf.', 'Turn the lights off.', False, 'unrelated'),
]


SET_J = [
    _p('Put the sneakers in the closet.', 'sneakers go in closet pls', True, 'filler'),
    _p('Put the dishes in the sink.', 'ok so dishes -> sink, thx!!', True, 'filler'),
    _p('Put the toys in the toy bin.', 'Can the toys go in the toy bin?', True, 'paraphrase'),
    _p('Put the laundry in the washer.', 'Laundry belongs in the washing machine.', True,
       'synonym', ('washing machine', 'dryer')),
    _p('Put the garbage in the trash can.', 'Garbage goes in the trash bin, honestly whatever.',
       True, 'filler'),
    _p('Put the cushions on the armchair.', 'Put the throw pillows on the armchair.', True,
       'synonym', ('armchair', 'sofa')),
    _p('Put the bottles in the recycling.', 'Bottles into the recycling bin, ta.', True,
       'synonym', ('recycling bin', 'trash can')),
    _p('Put the sweaters in the bottom drawer.', 'The bottom drawer is for sweaters.', True,
       'paraphrase'),
    _p('Put the hats on the hook.', 'hats on hook', True, 'paraphrase'),
    _p('Put the jackets in the closet and the boots on the mat.',
       'Boots on the mat, jackets in the closet.', True, 'word_order'),
    _p('Store the pans in the cabinet.', 'Pans should be stored away in the cabinet, I think.',
       True, 'filler'),
    _p('Put the mail on the desk.', 'Letters and mail on the desk.', False, 'added_detail'),
    _p('Put the mail on the desk.', 'Put the mail on the counter.', False,
       'different_receptacle'),
    _p('Put the sweaters in the bottom drawer.', 'Put the sweaters in the top drawer.', False,
       'different_receptacle'),
    _p('Put the mugs on the shelf.', 'Put the mugs anywhere except the shelf.', False,
       'negation'),
    _p('Put the hats on the hook and the scarves in the basket.',
       'Put the scarves on the hook and the hats in the basket.', False, 'swapped_roles'),
    _p('Put the apples in the fridge.', 'Put the oranges in the fridge.', False,
       'different_object'),
    _p('Put the pots in the cupboard.', 'Put the pot lids in the cupboard.', False,
       'different_object'),
    _p('Put the books on the shelf.', 'Can you play some music?', False, 'unrelated'),
    _p('Put the toys in the toy bin.', 'Put the broken toys in the toy bin.', False,
       'added_detail'),
    _p('Put the remote on the coffee table.', 'Put the tv remote on the coffee table.', True,
       'synonym'),
    _p('Put the pens in the pencil case.', 'Pop the pens in the pencil case, if you would.',
       True, 'filler'),
]

SETS = {'I': SET_I, 'J': SET_J}


@pytest.fixture(scope='module', params=sorted(SETS))
def set_results(request):
    return run_gate_eval(SETS[request.param])


def test_set_accuracy_meets_goal(set_results):
    results, markdown = set_results
    assert results['aggregated']['accuracy'] >= 0.95, markdown


def test_set_every_kind_mostly_right(set_results):
    results, markdown = set_results
    assert_every_kind_mostly_right(results, markdown)


def test_set_never_takes_a_change_for_a_rephrasing(set_results):
    results, markdown = set_results
    assert results['aggregated']['confusion']['new->same'] == 0, markdown


def test_set_structure_kinds_all_right(set_results):
    results, markdown = set_results
    by_kind = hits_by_kind(results)
    for kind in ('word_order', 'negation', 'swapped_roles', 'different_object',
                 'different_receptacle', 'added_detail', 'unrelated'):
        assert all(by_kind[kind]), (kind, markdown)


def test_set_gate_beats_the_baseline(set_results):
    aggregated = set_results[0]['aggregated']
    assert aggregated['accuracy'] > aggregated['baseline']['accuracy'] + 0.3
