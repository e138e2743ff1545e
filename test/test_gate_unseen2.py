"""Check the gate on two more pair sets, written in another style than the dev and held-out sets.

Set F: kitchen, garage and bathroom; verbs stash/stow/drop/hang/keep/store/toss; British and
American words; passive voice, 'belongs', 'instead'. Set G: office and kids' room; filing,
questions, longer multi-clause preferences. No pair comes from the dev file or the earlier sets.

First run, before any code change made after seeing these sets (shipped gate at f29ab4d):
set F 0.829 (34/41), set G 0.810 (34/42): 68/83 = 0.819 overall, every error a missed
rephrasing (new->same 0). By kind, F / G: synonym 0.43 / 0.29 (British/American object words
unknown: spanner, crisps, tin, nappy, rubber, felt tip, dressing gown, sellotape, torch),
filler 0.25 / 0.75 (unknown filler clauses: 'if you get a sec', 'for me? Ta', 'I would really
appreciate it if', 'I guess', 'if that works'), paraphrase 1.00 / 0.67 ('get filed',
'whenever ... left out, they should be tidied away'), every not-same kind 1.00.
This is the honest generalisation estimate; after the fixes these sets are regression tests.
After the fixes (British/American word groups, filler clauses, 'left out' / 'get filed' as
verbs, noun 'can'): F 1.000, G 1.000; the dev set and sets A-E stay at their figures.
Set H (16 pairs, written after those fixes) first run: 0.875 (14/16): 'washing' for laundry
unknown (paraphrase) and '..., No, not there.' read as a rephrasing (negation); after adding
the word and the 'not there' rule: 1.000.
"""

from gate_pair_sets import assert_every_kind_mostly_right, pair
import pytest

from planner_pkg.evaluation.gate_eval import run_gate_eval

_p = pair


SET_F = [
    # synonym
    _p('Stash the rubbish bags in the dustbin.', 'Stash the garbage bags in the trash can.',
       True, 'synonym'),
    _p('Keep the milk cartons in the fridge.', 'Keep the milk cartons in the refrigerator.',
       True, 'synonym'),
    _p('Stow the spanners in the tool cabinet.', 'Stow the wrenches in the tool cabinet.', True,
       'synonym'),
    _p('Put the crisps on the worktop.', 'Put the chips on the counter.', True, 'synonym'),
    _p('Hang the bath towels on the peg.', 'Hang the bath towels on the hook.', True,
       'synonym'),
    _p('Toss the empty tins in the recycling bin.', 'Toss the empty cans in the recycling bin.',
       True, 'synonym'),
    _p('Keep the nappies in the bathroom cabinet.', 'Keep the diapers in the bathroom cabinet.',
       True, 'synonym'),
    # word order
    _p('Stow the drill in the toolbox and the paint cans on the garage shelf.',
       'Stow the paint cans on the garage shelf and the drill in the toolbox.', True,
       'word_order'),
    _p('Keep the spices in the rack, the pasta in the pantry and the eggs in the fridge.',
       'Keep the eggs in the fridge, the spices in the rack and the pasta in the pantry.', True,
       'word_order'),
    _p('Hang the bathrobe on the door hook and put the toothbrushes in the cup.',
       'Put the toothbrushes in the cup and hang the bathrobe on the door hook.', True,
       'word_order'),
    _p('The soap belongs by the sink and the shampoo belongs in the shower caddy.',
       'The shampoo belongs in the shower caddy and the soap belongs by the sink.', True,
       'word_order'),
    # paraphrase
    _p('Put the dirty dishes in the dishwasher.',
       'Dishes that still need washing should be loaded into the dishwasher.', True,
       'paraphrase'),
    _p('Store the screws in the small drawer.',
       'The small drawer is where the screws should be stored.', True, 'paraphrase'),
    _p('Put the garden tools on the hooks on the garage wall.',
       'The garden tools should be hung up on the hooks on the garage wall.', True,
       'paraphrase'),
    _p('Keep the cleaning sprays under the sink.',
       'Under the sink is the place for the cleaning sprays.', True, 'paraphrase'),
    _p('Put the towels in the linen cupboard.', 'Towels are to be kept in the linen cupboard.',
       True, 'paraphrase'),
    _p('Store the bike helmets on the shelf.', 'The bike helmets should be stored on the shelf.',
       True, 'paraphrase'),
    # filler
    _p('Put the toolbox on the workbench.',
       'Right, so, if you get a sec, pop the toolbox on the workbench, cheers.', True,
       'filler'),
    _p('Put the kettle on the counter.',
       'Could you maybe just put the kettle on the counter for me? Ta.', True, 'filler'),
    _p('Keep the toothpaste in the cabinet.',
       'Honestly, I would really appreciate it if the toothpaste was kept in the cabinet.',
       True, 'filler'),
    _p('Store the batteries in the drawer.', 'Er, store the batteries in the drawer, would you?',
       True, 'filler'),
    # swapped roles
    _p('Put the cups in the cupboard and the plates in the drawer.',
       'Put the plates in the cupboard and the cups in the drawer.', False, 'swapped_roles'),
    _p('Stow the hammer in the toolbox and the tape measure on the shelf.',
       'Stow the tape measure in the toolbox and the hammer on the shelf.', False,
       'swapped_roles'),
    _p('The shampoo belongs in the caddy and the conditioner belongs on the shelf.',
       'The conditioner belongs in the caddy and the shampoo belongs on the shelf.', False,
       'swapped_roles'),
    _p('Keep the flour in the pantry and the butter in the fridge.',
       'Keep the butter in the pantry and the flour in the fridge.', False, 'swapped_roles'),
    # negation
    _p('Keep the knives in the drawer.', "Don't keep the knives in the drawer.", False,
       'negation'),
    _p('Store the paint cans on the garage shelf.',
       'Never store the paint cans on the garage shelf.', False, 'negation'),
    _p('Hang the wet towels on the rail.', 'Wet towels should not be hung on the rail.', False,
       'negation'),
    _p('Put the bread in the bread bin.', 'Stop putting the bread in the bread bin.', False,
       'negation'),
    # different object
    _p('Stow the screwdrivers in the toolbox.', 'Stow the screws in the toolbox.', False,
       'different_object'),
    _p('Put the forks in the drawer.', 'Put the spoons in the drawer.', False,
       'different_object'),
    _p('Keep the hand towels on the rail.', 'Keep the tea towels on the rail.', False,
       'different_object'),
    _p('Put the shampoo in the shower caddy.', 'Put the razor in the shower caddy.', False,
       'different_object'),
    # different receptacle
    _p('Put the eggs in the fridge.', 'Put the eggs in the freezer.', False,
       'different_receptacle'),
    _p('Stow the bike pump in the garage cupboard.', 'Stow the bike pump on the garage shelf.',
       False, 'different_receptacle'),
    _p('Keep the toothbrushes in the cup.', 'Keep the toothbrushes in the drawer instead.',
       False, 'different_receptacle'),
    _p('Toss the peelings in the compost bin.', 'Toss the peelings in the rubbish bin.', False,
       'different_receptacle'),
    # added detail
    _p('Put the glasses in the cupboard.', 'Put the wine glasses in the cupboard.', False,
       'added_detail'),
    _p('Store the tins in the pantry.',
       'Store the tins in the pantry, and the jars in the fridge.', False, 'added_detail'),
    _p('Hang the coats on the hooks.', 'Hang the wet coats on the hooks.', False,
       'added_detail'),
    # unrelated
    _p('Put the plates in the cupboard.', 'Is the oven still on?', False, 'unrelated'),
]

SET_G = [
    # synonym
    _p('Put the rubber on the desk.', 'Put the eraser on the desk.', True, 'synonym'),
    _p('Keep the Lego in the toy chest.', 'Keep the Lego in the toy box.', True, 'synonym'),
    _p('Put the felt tips in the pencil cup.', 'Put the markers in the pencil cup.', True,
       'synonym'),
    _p('Store the printer paper in the cupboard.', 'Store the printer paper in the cabinet.',
       True, 'synonym'),
    _p('Hang the dressing gown on the door hook.', 'Hang the bathrobe on the door hook.', True,
       'synonym'),
    _p('Put the sellotape in the desk drawer.', 'Put the scotch tape in the desk drawer.', True,
       'synonym'),
    _p('Stash the torch in the nightstand.', 'Stash the flashlight in the bedside table.', True,
       'synonym'),
    # word order
    _p('Put the crayons in the tin and the colouring books on the shelf.',
       'Put the colouring books on the shelf and the crayons in the tin.', True, 'word_order'),
    _p('File the receipts in the folder, the letters in the tray, and the contracts in the '
       'cabinet.',
       'File the contracts in the cabinet, the receipts in the folder, and the letters in the '
       'tray.', True, 'word_order'),
    _p('The puzzles belong on the shelf and the dolls belong in the basket.',
       'The dolls belong in the basket, and the puzzles belong on the shelf.', True,
       'word_order'),
    _p('Keep the stapler on the desk and the spare staples in the drawer.',
       'Keep the spare staples in the drawer and the stapler on the desk.', True, 'word_order'),
    # paraphrase
    _p('Put the stuffed animals on the bed.', 'The stuffed animals belong on the bed.', True,
       'paraphrase'),
    _p('Store the board games under the bed.',
       'Under the bed is where the board games should be stored.', True, 'paraphrase'),
    _p('Put the headphones in the desk drawer.',
       'The headphones are to be kept in the desk drawer.', True, 'paraphrase'),
    _p('Put the notebooks on the shelf and the pens in the cup.',
       'Notebooks should be placed on the shelf, while pens go in the cup.', True,
       'paraphrase'),
    _p('Put the toy cars in the bin.',
       'Whenever the toy cars are left out, they should be tidied away into the bin.', True,
       'paraphrase'),
    _p('File the old reports in the archive box.', 'The old reports get filed in the archive box.',
       True, 'paraphrase'),
    # filler
    _p('Put the laptop charger on the desk.',
       'Hey there, would you be so kind as to put the laptop charger on the desk? Much '
       'appreciated.', True, 'filler'),
    _p('Keep the blocks in the crate.', 'Basically, just keep the blocks in the crate, okay?',
       True, 'filler'),
    _p('Store the folders on the shelf.',
       'So, um, I guess the folders should be stored on the shelf, if that works.', True,
       'filler'),
    _p('Put the teddy on the pillow.', 'Please, please put the teddy on the pillow, thanks so '
       'much!', True, 'filler'),
    # swapped roles
    _p('Put the pens in the drawer and the paper clips in the tray.',
       'Put the paper clips in the drawer and the pens in the tray.', False, 'swapped_roles'),
    _p('The dolls belong in the basket and the books belong on the shelf.',
       'The books belong in the basket and the dolls belong on the shelf.', False,
       'swapped_roles'),
    _p('Keep the crayons in the box and the markers in the cup.',
       'Keep the markers in the box and the crayons in the cup.', False, 'swapped_roles'),
    _p('File the letters in the tray and the receipts in the folder.',
       'File the receipts in the tray and the letters in the folder.', False, 'swapped_roles'),
    # negation
    _p('Put the toys on the bed.', 'Please do not put the toys on the bed.', False, 'negation'),
    _p('Keep the scissors on the desk.', 'Scissors should never be kept on the desk.', False,
       'negation'),
    _p('Store the puzzles under the bed.', "Don't store the puzzles under the bed anymore.",
       False, 'negation'),
    _p('File the reports in the cabinet.', 'The reports are not to be filed in the cabinet.',
       False, 'negation'),
    # different object
    _p('Put the staplers in the drawer.', 'Put the staples in the drawer.', False,
       'different_object'),
    _p('Keep the dolls in the basket.', 'Keep the doll clothes in the basket.', False,
       'different_object'),
    _p('Put the pencils in the cup.', 'Put the paintbrushes in the cup.', False,
       'different_object'),
    _p('Hang the school bag on the hook.', 'Hang the school uniform on the hook.', False,
       'different_object'),
    # different receptacle
    _p('Put the puzzles on the shelf.', 'Put the puzzles in the wardrobe.', False,
       'different_receptacle'),
    _p('Keep the monitor cables in the desk drawer.',
       'Actually, keep the monitor cables in the box under the desk instead.', False,
       'different_receptacle'),
    _p('Could you put the notebooks on the desk?', 'Could you put the notebooks on the '
       'windowsill?', False, 'different_receptacle'),
    _p('Toss the scrap paper in the recycling bin.', 'Toss the scrap paper in the shredder.',
       False, 'different_receptacle'),
    # added detail
    _p('Put the books on the shelf.', 'Put the library books on the shelf.', False,
       'added_detail'),
    _p('Keep the toys in the toy chest.',
       'Keep the toys in the toy chest, except the broken ones, which go in the bin.', False,
       'added_detail'),
    _p('Store the files in the cabinet.', 'Store the files in the top drawer of the cabinet.',
       False, 'added_detail'),
    # unrelated
    _p('Put the crayons in the box.', 'What time is the meeting tomorrow?', False, 'unrelated'),
    _p('Put the toys in the toy chest.', "Turn off the lights in the kids' room.", False,
       'unrelated'),
]

# A third, smaller probe (laundry, hall, living room), run once after F and G were fixed.
SET_H = [
    _p('Chuck the empty bottles in the recycling.',
       'Throw the empty bottles into the recycling bin.',
       True, 'synonym'),
    _p('Put the hoover in the cupboard under the stairs.',
       'Put the vacuum cleaner in the cupboard under the stairs.',
       True, 'synonym'),
    _p('Stick the post on the hall table.',
       'Put the mail on the hall table.',
       True, 'synonym'),
    _p('Put the jigsaws in the cabinet and the cards in the tin.',
       'The cards go in the tin; the jigsaws go in the cabinet.',
       True, 'word_order'),
    _p('Keep the dog leads on the hook by the door.',
       'The dog leads are kept on the hook by the door.',
       True, 'paraphrase'),
    _p('Put the clean laundry on the bed.',
       'Any washing that is clean should end up on the bed.',
       True, 'paraphrase'),
    _p('Where should the umbrellas go? In the stand.',
       'Put the umbrellas in the stand.',
       True, 'paraphrase'),
    _p('Put the remote on the coffee table.',
       'Oh, and could you put the remote on the coffee table when you are done? Cheers!',
       True, 'filler'),
    _p('Keep the trainers on the shoe rack.',
       'Ideally, the trainers should be kept on the shoe rack, thanks.',
       True, 'filler'),
    _p('Put the mugs on the shelf and the bowls in the cupboard.',
       'Put the bowls on the shelf and the mugs in the cupboard.',
       False, 'swapped_roles'),
    _p('Put the keys in the bowl.',
       'The keys should no longer be put in the bowl.',
       False, 'negation'),
    _p('Store the blankets in the ottoman.',
       'Store the blankets in the ottoman? No, not there.',
       False, 'negation'),
    _p('Put the candles on the mantelpiece.',
       'Put the matches on the mantelpiece.',
       False, 'different_object'),
    _p('Put the laundry in the hamper.',
       'Put the laundry in the washing machine instead.',
       False, 'different_receptacle'),
    _p('Put the magazines in the rack.',
       'Put the old magazines in the rack.',
       False, 'added_detail'),
    _p('Put the magazines in the rack.',
       'Can you water the plants?',
       False, 'unrelated'),
]

SETS = {'F': SET_F, 'G': SET_G, 'H': SET_H}


@pytest.fixture(scope='module', params=sorted(SETS))
def unseen_results(request):
    results, markdown = run_gate_eval(SETS[request.param])
    return results, markdown


def test_unseen_accuracy_meets_goal(unseen_results):
    results, markdown = unseen_results
    assert results['aggregated']['accuracy'] >= 0.95, markdown


def test_unseen_every_kind_mostly_right(unseen_results):
    results, markdown = unseen_results
    assert_every_kind_mostly_right(results, markdown)


def test_gate_beats_the_baseline(unseen_results):
    results, _ = unseen_results
    aggregated = results['aggregated']
    assert aggregated['accuracy'] > aggregated['baseline']['accuracy'] + 0.2
