# Gate pair set G (42 pairs): office and kids' room; filing, questions, longer multi-clause
# preferences. Written in another style than the dev and held-out sets (A-E); no pair comes
# from the dev file or the earlier sets. Moved from test/test_gate_unseen2.py.
# First run, before any code change made after seeing sets F and G (shipped gate at f29ab4d):
# set F 0.829 (34/41), set G 0.810 (34/42): 68/83 = 0.819 overall, every error a missed
# rephrasing (new->same 0). By kind, F / G: synonym 0.43 / 0.29 (British/American object words
# unknown: spanner, crisps, tin, nappy, rubber, felt tip, dressing gown, sellotape, torch),
# filler 0.25 / 0.75 (unknown filler clauses: 'if you get a sec', 'for me? Ta', 'I would really
# appreciate it if', 'I guess', 'if that works'), paraphrase 1.00 / 0.67 ('get filed',
# 'whenever ... left out, they should be tidied away'), every not-same kind 1.00.
# This is the honest generalisation estimate; after the fixes these sets are regression tests.
# After the fixes (British/American word groups, filler clauses, 'left out' / 'get filed' as
# verbs, noun 'can'): F 1.000, G 1.000; the dev set and sets A-E stay at their figures.
# Status: used for development since, so a regression set now, not an unseen set.
# Style: written, except the British/American synonym pairs (regional) and the filler pairs
# with spoken hedges ('Hey there', 'Basically', 'So, um, I guess', chatty).
# Format: planner_pkg.core.data.load_pairs (same: true means b only rephrases a); each pair
# has a kind (what differs) and a style (how it is worded; see README.md). Floors: floors.yml.
- a: Put the rubber on the desk.
  b: Put the eraser on the desk.
  same: true
  kind: synonym
  style: regional
- a: Keep the Lego in the toy chest.
  b: Keep the Lego in the toy box.
  same: true
  kind: synonym
  style: written
- a: Put the felt tips in the pencil cup.
  b: Put the markers in the pencil cup.
  same: true
  kind: synonym
  style: regional
- a: Store the printer paper in the cupboard.
  b: Store the printer paper in the cabinet.
  same: true
  kind: synonym
  style: written
- a: Hang the dressing gown on the door hook.
  b: Hang the bathrobe on the door hook.
  same: true
  kind: synonym
  style: regional
- a: Put the sellotape in the desk drawer.
  b: Put the scotch tape in the desk drawer.
  same: true
  kind: synonym
  style: regional
- a: Stash the torch in the nightstand.
  b: Stash the flashlight in the bedside table.
  same: true
  kind: synonym
  style: regional
- a: Put the crayons in the tin and the colouring books on the shelf.
  b: Put the colouring books on the shelf and the crayons in the tin.
  same: true
  kind: word_order
  style: written
- a: File the receipts in the folder, the letters in the tray, and the contracts in the cabinet.
  b: File the contracts in the cabinet, the receipts in the folder, and the letters in the tray.
  same: true
  kind: word_order
  style: written
- a: The puzzles belong on the shelf and the dolls belong in the basket.
  b: The dolls belong in the basket, and the puzzles belong on the shelf.
  same: true
  kind: word_order
  style: written
- a: Keep the stapler on the desk and the spare staples in the drawer.
  b: Keep the spare staples in the drawer and the stapler on the desk.
  same: true
  kind: word_order
  style: written
- a: Put the stuffed animals on the bed.
  b: The stuffed animals belong on the bed.
  same: true
  kind: paraphrase
  style: written
- a: Store the board games under the bed.
  b: Under the bed is where the board games should be stored.
  same: true
  kind: paraphrase
  style: written
- a: Put the headphones in the desk drawer.
  b: The headphones are to be kept in the desk drawer.
  same: true
  kind: paraphrase
  style: written
- a: Put the notebooks on the shelf and the pens in the cup.
  b: Notebooks should be placed on the shelf, while pens go in the cup.
  same: true
  kind: paraphrase
  style: written
- a: Put the toy cars in the bin.
  b: Whenever the toy cars are left out, they should be tidied away into the bin.
  same: true
  kind: paraphrase
  style: written
- a: File the old reports in the archive box.
  b: The old reports get filed in the archive box.
  same: true
  kind: paraphrase
  style: written
- a: Put the laptop charger on the desk.
  b: Hey there, would you be so kind as to put the laptop charger on the desk? Much appreciated.
  same: true
  kind: filler
  style: chatty
- a: Keep the blocks in the crate.
  b: Basically, just keep the blocks in the crate, okay?
  same: true
  kind: filler
  style: chatty
- a: Store the folders on the shelf.
  b: So, um, I guess the folders should be stored on the shelf, if that works.
  same: true
  kind: filler
  style: chatty
- a: Put the teddy on the pillow.
  b: Please, please put the teddy on the pillow, thanks so much!
  same: true
  kind: filler
  style: chatty
- a: Put the pens in the drawer and the paper clips in the tray.
  b: Put the paper clips in the drawer and the pens in the tray.
  same: false
  kind: swapped_roles
  style: written
- a: The dolls belong in the basket and the books belong on the shelf.
  b: The books belong in the basket and the dolls belong on the shelf.
  same: false
  kind: swapped_roles
  style: written
- a: Keep the crayons in the box and the markers in the cup.
  b: Keep the markers in the box and the crayons in the cup.
  same: false
  kind: swapped_roles
  style: written
- a: File the letters in the tray and the receipts in the folder.
  b: File the receipts in the tray and the letters in the folder.
  same: false
  kind: swapped_roles
  style: written
- a: Put the toys on the bed.
  b: Please do not put the toys on the bed.
  same: false
  kind: negation
  style: written
- a: Keep the scissors on the desk.
  b: Scissors should never be kept on the desk.
  same: false
  kind: negation
  style: written
- a: Store the puzzles under the bed.
  b: Don't store the puzzles under the bed anymore.
  same: false
  kind: negation
  style: written
- a: File the reports in the cabinet.
  b: The reports are not to be filed in the cabinet.
  same: false
  kind: negation
  style: written
- a: Put the staplers in the drawer.
  b: Put the staples in the drawer.
  same: false
  kind: different_object
  style: written
- a: Keep the dolls in the basket.
  b: Keep the doll clothes in the basket.
  same: false
  kind: different_object
  style: written
- a: Put the pencils in the cup.
  b: Put the paintbrushes in the cup.
  same: false
  kind: different_object
  style: written
- a: Hang the school bag on the hook.
  b: Hang the school uniform on the hook.
  same: false
  kind: different_object
  style: written
- a: Put the puzzles on the shelf.
  b: Put the puzzles in the wardrobe.
  same: false
  kind: different_receptacle
  style: written
- a: Keep the monitor cables in the desk drawer.
  b: Actually, keep the monitor cables in the box under the desk instead.
  same: false
  kind: different_receptacle
  style: written
- a: Could you put the notebooks on the desk?
  b: Could you put the notebooks on the windowsill?
  same: false
  kind: different_receptacle
  style: written
- a: Toss the scrap paper in the recycling bin.
  b: Toss the scrap paper in the shredder.
  same: false
  kind: different_receptacle
  style: written
- a: Put the books on the shelf.
  b: Put the library books on the shelf.
  same: false
  kind: added_detail
  style: written
- a: Keep the toys in the toy chest.
  b: Keep the toys in the toy chest, except the broken ones, which go in the bin.
  same: false
  kind: added_detail
  style: written
- a: Store the files in the cabinet.
  b: Store the files in the top drawer of the cabinet.
  same: false
  kind: added_detail
  style: written
- a: Put the crayons in the box.
  b: What time is the meeting tomorrow?
  same: false
  kind: unrelated
  style: written
- a: Put the toys in the toy chest.
  b: Turn off the lights in the kids' room.
  same: false
  kind: unrelated
  style: written
