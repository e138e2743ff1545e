# Gate pair set F (41 pairs): kitchen, garage and bathroom; verbs stash/stow/drop/hang/keep/
# store/toss; British and American words; passive voice, 'belongs', 'instead'. Written in
# another style than the dev and held-out sets (A-E); no pair comes from the dev file or the
# earlier sets. Moved from test/test_gate_unseen2.py.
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
# with spoken asides ('if you get a sec', 'Ta', 'Er', chatty).
# Format: planner_pkg.core.data.load_pairs (same: true means b only rephrases a); each pair
# has a kind (what differs) and a style (how it is worded; see README.md). Floors: floors.yml.
- a: Stash the rubbish bags in the dustbin.
  b: Stash the garbage bags in the trash can.
  same: true
  kind: synonym
  style: regional
- a: Keep the milk cartons in the fridge.
  b: Keep the milk cartons in the refrigerator.
  same: true
  kind: synonym
  style: written
- a: Stow the spanners in the tool cabinet.
  b: Stow the wrenches in the tool cabinet.
  same: true
  kind: synonym
  style: regional
- a: Put the crisps on the worktop.
  b: Put the chips on the counter.
  same: true
  kind: synonym
  style: regional
- a: Hang the bath towels on the peg.
  b: Hang the bath towels on the hook.
  same: true
  kind: synonym
  style: regional
- a: Toss the empty tins in the recycling bin.
  b: Toss the empty cans in the recycling bin.
  same: true
  kind: synonym
  style: regional
- a: Keep the nappies in the bathroom cabinet.
  b: Keep the diapers in the bathroom cabinet.
  same: true
  kind: synonym
  style: regional
- a: Stow the drill in the toolbox and the paint cans on the garage shelf.
  b: Stow the paint cans on the garage shelf and the drill in the toolbox.
  same: true
  kind: word_order
  style: written
- a: Keep the spices in the rack, the pasta in the pantry and the eggs in the fridge.
  b: Keep the eggs in the fridge, the spices in the rack and the pasta in the pantry.
  same: true
  kind: word_order
  style: written
- a: Hang the bathrobe on the door hook and put the toothbrushes in the cup.
  b: Put the toothbrushes in the cup and hang the bathrobe on the door hook.
  same: true
  kind: word_order
  style: written
- a: The soap belongs by the sink and the shampoo belongs in the shower caddy.
  b: The shampoo belongs in the shower caddy and the soap belongs by the sink.
  same: true
  kind: word_order
  style: written
- a: Put the dirty dishes in the dishwasher.
  b: Dishes that still need washing should be loaded into the dishwasher.
  same: true
  kind: paraphrase
  style: written
- a: Store the screws in the small drawer.
  b: The small drawer is where the screws should be stored.
  same: true
  kind: paraphrase
  style: written
- a: Put the garden tools on the hooks on the garage wall.
  b: The garden tools should be hung up on the hooks on the garage wall.
  same: true
  kind: paraphrase
  style: written
- a: Keep the cleaning sprays under the sink.
  b: Under the sink is the place for the cleaning sprays.
  same: true
  kind: paraphrase
  style: written
- a: Put the towels in the linen cupboard.
  b: Towels are to be kept in the linen cupboard.
  same: true
  kind: paraphrase
  style: written
- a: Store the bike helmets on the shelf.
  b: The bike helmets should be stored on the shelf.
  same: true
  kind: paraphrase
  style: written
- a: Put the toolbox on the workbench.
  b: Right, so, if you get a sec, pop the toolbox on the workbench, cheers.
  same: true
  kind: filler
  style: chatty
- a: Put the kettle on the counter.
  b: Could you maybe just put the kettle on the counter for me? Ta.
  same: true
  kind: filler
  style: chatty
- a: Keep the toothpaste in the cabinet.
  b: Honestly, I would really appreciate it if the toothpaste was kept in the cabinet.
  same: true
  kind: filler
  style: chatty
- a: Store the batteries in the drawer.
  b: Er, store the batteries in the drawer, would you?
  same: true
  kind: filler
  style: chatty
- a: Put the cups in the cupboard and the plates in the drawer.
  b: Put the plates in the cupboard and the cups in the drawer.
  same: false
  kind: swapped_roles
  style: written
- a: Stow the hammer in the toolbox and the tape measure on the shelf.
  b: Stow the tape measure in the toolbox and the hammer on the shelf.
  same: false
  kind: swapped_roles
  style: written
- a: The shampoo belongs in the caddy and the conditioner belongs on the shelf.
  b: The conditioner belongs in the caddy and the shampoo belongs on the shelf.
  same: false
  kind: swapped_roles
  style: written
- a: Keep the flour in the pantry and the butter in the fridge.
  b: Keep the butter in the pantry and the flour in the fridge.
  same: false
  kind: swapped_roles
  style: written
- a: Keep the knives in the drawer.
  b: Don't keep the knives in the drawer.
  same: false
  kind: negation
  style: written
- a: Store the paint cans on the garage shelf.
  b: Never store the paint cans on the garage shelf.
  same: false
  kind: negation
  style: written
- a: Hang the wet towels on the rail.
  b: Wet towels should not be hung on the rail.
  same: false
  kind: negation
  style: written
- a: Put the bread in the bread bin.
  b: Stop putting the bread in the bread bin.
  same: false
  kind: negation
  style: written
- a: Stow the screwdrivers in the toolbox.
  b: Stow the screws in the toolbox.
  same: false
  kind: different_object
  style: written
- a: Put the forks in the drawer.
  b: Put the spoons in the drawer.
  same: false
  kind: different_object
  style: written
- a: Keep the hand towels on the rail.
  b: Keep the tea towels on the rail.
  same: false
  kind: different_object
  style: written
- a: Put the shampoo in the shower caddy.
  b: Put the razor in the shower caddy.
  same: false
  kind: different_object
  style: written
- a: Put the eggs in the fridge.
  b: Put the eggs in the freezer.
  same: false
  kind: different_receptacle
  style: written
- a: Stow the bike pump in the garage cupboard.
  b: Stow the bike pump on the garage shelf.
  same: false
  kind: different_receptacle
  style: written
- a: Keep the toothbrushes in the cup.
  b: Keep the toothbrushes in the drawer instead.
  same: false
  kind: different_receptacle
  style: written
- a: Toss the peelings in the compost bin.
  b: Toss the peelings in the rubbish bin.
  same: false
  kind: different_receptacle
  style: written
- a: Put the glasses in the cupboard.
  b: Put the wine glasses in the cupboard.
  same: false
  kind: added_detail
  style: written
- a: Store the tins in the pantry.
  b: Store the tins in the pantry, and the jars in the fridge.
  same: false
  kind: added_detail
  style: written
- a: Hang the coats on the hooks.
  b: Hang the wet coats on the hooks.
  same: false
  kind: added_detail
  style: written
- a: Put the plates in the cupboard.
  b: Is the oven still on?
  same: false
  kind: unrelated
  style: written
