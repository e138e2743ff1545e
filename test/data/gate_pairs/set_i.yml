# Gate pair set I (57 pairs), in yet another style, written before the code it tests. Moved
# from test/test_gate_unseen3.py.
# Style: terse commands with articles dropped ('Cups in sink'), chatty speech with hedges and
# regional filler ('mate', 'no worries if not', 'thanks heaps'), British words (jumpers,
# settee, the shopping), plural/singular changes, generic nouns (stuff, things, gear),
# receptacles with modifiers ('the big blue bin') in scenes that also hold a similar
# receptacle. Weighted towards synonym, paraphrase and filler. No pair comes from the dev file
# or the earlier sets. Each pair's style tag: terse, chatty, regional (British words) or
# written (full sentences without those traits).
#
# First run, before any code change (gate at d2005d9, run_gate_eval(SET_I)): 0.667 (38/57),
# every error a missed rephrasing (new->same 0). By kind: synonym 0.33 (4/12: spectacles,
# pail, toilet rolls, shopping, hamper/laundry basket, sports gear, kleenex, drying rack
# unknown), filler 0.11 (1/9: a trailing aside such as 'if that makes sense', 'no worries if
# not', 'that would be ace', 'thanks heaps' read as an added item), paraphrase 0.78,
# word_order 0.80 ('goes' stemmed to 'goe' and kept as a modifier), every not-same kind 1.00.
# This is the honest generalisation estimate of the gate as it was.
#
# After general fixes (no word added for this set): 0.807 (46/57), new->same still 0. By kind:
# synonym 0.42, filler 0.78, paraphrase 0.78, word_order 1.00, every not-same kind 1.00.
# Fixes: inflected filler verbs are dropped after stemming; words before a placement verb are
# not the item ('just wondering, put the mail'); an item-only clause shaped like an aside
# ('if'/copula) that MiniLM puts nearer chit-chat than objects is not an item; with a scene, a
# receptacle phrase naming no scene receptacle is the earlier one when that is its nearest
# scene receptacle (drying rack -> dish rack, not shoe rack). Still missed, and why: object
# synonyms (MiniLM puts cups/mugs 0.71 and books/textbooks 0.81 as close as spectacles/glasses
# 0.74, so no threshold is safe), pail/bucket and laundry basket/hamper (MiniLM puts sink and
# closet nearer), 'thanks heaps'/'much obliged' (no aside shape), 'any towels you find',
# 'the bowl by the door is where keys go'. That 0.807 is what the general rules alone reach.
#
# Then word lists, since MiniLM cannot tell object synonyms apart: common household synonym
# groups (glasses/spectacles, toilet paper/loo roll, tissue/kleenex, groceries/shopping,
# gear/kit/equipment, bucket/pail, hamper = laundry basket, dish rack/drying rack and ~20 more
# not in this set) and chat phrases (much obliged, thanks heaps, no worries, no bother, to be
# fair ...): 0.965 (55/57), new->same 0; misses 'any towels you find' and 'the bowl by the door
# is where keys go'. Some list entries come from this set's misses, so 0.965 is a regression
# figure, not a generalisation estimate (the first run, 0.667, is).
# Status: used for development since, so a regression set now, not an unseen set.
# Format: planner_pkg.core.data.load_pairs (same: true means b only rephrases a); each pair
# has a kind (what differs) and a style (how it is worded; see README.md). Floors: floors.yml.
- a: Toys in the big blue bin.
  b: Toys in the large blue bin.
  same: true
  kind: synonym
  style: terse
  receptacles:
  - big blue bin
  - small red bin
  - shelf
- a: Jumpers in the wardrobe, please.
  b: Sweaters in the closet, please.
  same: true
  kind: synonym
  style: regional
  receptacles:
  - wardrobe
  - dresser
- a: Put my spectacles on the nightstand.
  b: Put my glasses on the nightstand.
  same: true
  kind: synonym
  style: regional
  receptacles:
  - nightstand
  - desk
- a: Sponges go in the pail.
  b: Sponges go in the bucket.
  same: true
  kind: synonym
  style: regional
  receptacles:
  - bucket
  - sink
- a: Put the toilet rolls in the bathroom cabinet.
  b: Put the toilet paper in the bathroom cabinet.
  same: true
  kind: synonym
  style: regional
  receptacles:
  - bathroom cabinet
  - shelf
- a: Put the shopping in the pantry.
  b: Put the groceries in the pantry.
  same: true
  kind: synonym
  style: regional
  receptacles:
  - pantry
  - fridge
- a: Dirty clothes in the hamper.
  b: Dirty clothes in the laundry basket.
  same: true
  kind: synonym
  style: regional
  receptacles:
  - hamper
  - closet
- a: Pop the cushions on the settee.
  b: Put the pillows on the couch.
  same: true
  kind: synonym
  style: regional
  receptacles:
  - sofa
  - armchair
- a: Put the sports gear in the garage locker.
  b: Put the sports equipment in the garage locker.
  same: true
  kind: synonym
  style: written
  receptacles:
  - garage locker
  - shelf
- a: Put the tissues on the bedside table.
  b: Put the kleenex on the nightstand.
  same: true
  kind: synonym
  style: regional
  receptacles:
  - nightstand
  - dresser
- a: Stack the plates in the dish rack.
  b: Stack the plates in the drying rack.
  same: true
  kind: synonym
  style: written
  receptacles:
  - dish rack
  - shoe rack
- a: Put the kids' stuff in the toy chest.
  b: Put the children's things in the toy box.
  same: true
  kind: synonym
  style: written
  receptacles:
  - toy chest
  - bookcase
- a: Books on the shelf.
  b: The shelf is for the books.
  same: true
  kind: paraphrase
  style: terse
- a: Put the remote on the coffee table.
  b: The remote lives on the coffee table.
  same: true
  kind: paraphrase
  style: written
- a: Keep the pens in the desk drawer.
  b: Pens belong in the drawer of the desk.
  same: true
  kind: paraphrase
  style: written
- a: Put the mugs in the cupboard.
  b: Mugs should end up in the cupboard.
  same: true
  kind: paraphrase
  style: written
- a: Hang the coats on the hooks.
  b: Coats get hung on the hooks.
  same: true
  kind: paraphrase
  style: written
- a: Put the towels in the linen closet.
  b: Any towels you find go in the linen closet.
  same: true
  kind: paraphrase
  style: written
- a: Throw the wrappers in the bin.
  b: Wrappers go straight in the bin.
  same: true
  kind: paraphrase
  style: written
- a: Put the laptop on the desk.
  b: The laptop should sit on the desk.
  same: true
  kind: paraphrase
  style: written
- a: Put the keys in the bowl by the door.
  b: The bowl by the door is where keys go.
  same: true
  kind: paraphrase
  style: written
- a: Shoes on the rack.
  b: Um, so, shoes on the rack I reckon, if that makes sense.
  same: true
  kind: filler
  style: chatty
- a: Put the toys in the toy box.
  b: Could you maybe, like, put the toys in the toy box? No worries if not.
  same: true
  kind: filler
  style: chatty
- a: Put the books on the shelf.
  b: Oh and, er, books on the shelf, if it's no bother.
  same: true
  kind: filler
  style: chatty
- a: Put the cups in the sink.
  b: Cups in the sink please mate.
  same: true
  kind: filler
  style: chatty
- a: Put the mail on the table.
  b: Just wondering if you could put the mail on the table, that would be ace.
  same: true
  kind: filler
  style: chatty
- a: Put the blankets in the chest.
  b: Sorry to be a pain, but the blankets go in the chest, okay?
  same: true
  kind: filler
  style: chatty
- a: Put the dishes in the dishwasher.
  b: Dishes in the dishwasher, yeah? Thanks heaps.
  same: true
  kind: filler
  style: chatty
- a: Put the magazines in the basket.
  b: Honestly I'd just put the magazines in the basket, to be fair.
  same: true
  kind: filler
  style: chatty
- a: Put the coats on the hooks.
  b: Kindly put the coats on the hooks, much obliged.
  same: true
  kind: filler
  style: chatty
- a: Cups in sink, plates in rack.
  b: Plates in rack, cups in sink.
  same: true
  kind: word_order
  style: terse
- a: Put the toys in the box and the books on the shelf and the shoes on the rack.
  b: Shoes on the rack, books on the shelf, toys in the box.
  same: true
  kind: word_order
  style: terse
- a: Blankets on the bed, pillows on the couch.
  b: On the couch the pillows, on the bed the blankets.
  same: true
  kind: word_order
  style: terse
- a: Put the apples in the bowl and the milk in the fridge.
  b: In the fridge goes the milk, and in the bowl go the apples.
  same: true
  kind: word_order
  style: written
- a: Towels in the cupboard and soap by the sink.
  b: Soap by the sink and towels in the cupboard.
  same: true
  kind: word_order
  style: terse
- a: Put the shoes on the rack.
  b: Do not put the shoes on the rack.
  same: false
  kind: negation
  style: written
- a: Toys in the big blue bin.
  b: Toys anywhere but the big blue bin.
  same: false
  kind: negation
  style: terse
  receptacles:
  - big blue bin
  - small red bin
  - shelf
- a: Put the glasses in the cupboard.
  b: Never put the glasses in the cupboard.
  same: false
  kind: negation
  style: written
- a: Keep the stuff on the desk.
  b: Keep the stuff off the desk.
  same: false
  kind: negation
  style: written
- a: Books on the shelf, toys in the box.
  b: Toys on the shelf, books in the box.
  same: false
  kind: swapped_roles
  style: terse
- a: Cups in the sink and plates in the rack.
  b: Plates in the sink and cups in the rack.
  same: false
  kind: swapped_roles
  style: terse
- a: Put the blankets in the chest and the pillows on the bed.
  b: Put the pillows in the chest and the blankets on the bed.
  same: false
  kind: swapped_roles
  style: written
- a: Socks in the top drawer, shirts in the bottom drawer.
  b: Shirts in the top drawer, socks in the bottom drawer.
  same: false
  kind: swapped_roles
  style: terse
- a: Put the mugs in the cupboard.
  b: Put the bowls in the cupboard.
  same: false
  kind: different_object
  style: written
- a: Toys in the big blue bin.
  b: Books in the big blue bin.
  same: false
  kind: different_object
  style: terse
  receptacles:
  - big blue bin
  - small red bin
  - shelf
- a: Put the pens in the drawer.
  b: Put the pencils in the drawer.
  same: false
  kind: different_object
  style: written
- a: Put the forks in the drawer.
  b: Put the spoons in the drawer.
  same: false
  kind: different_object
  style: written
- a: Toys in the big blue bin.
  b: Toys in the small red bin.
  same: false
  kind: different_receptacle
  style: terse
  receptacles:
  - big blue bin
  - small red bin
  - shelf
- a: Put the towels in the cupboard.
  b: Put the towels in the drawer.
  same: false
  kind: different_receptacle
  style: written
- a: Shoes on the rack.
  b: Shoes in the closet.
  same: false
  kind: different_receptacle
  style: terse
- a: Put the plates in the dish rack.
  b: Put the plates in the shoe rack.
  same: false
  kind: different_receptacle
  style: written
  receptacles:
  - dish rack
  - shoe rack
- a: Put the jumpers in the wardrobe.
  b: Put the jumpers in the dresser.
  same: false
  kind: different_receptacle
  style: written
  receptacles:
  - wardrobe
  - dresser
- a: Put the shirts in the closet.
  b: Put the clean shirts in the closet.
  same: false
  kind: added_detail
  style: written
- a: Books on the shelf.
  b: Books on the shelf and magazines in the rack.
  same: false
  kind: added_detail
  style: terse
- a: Put the toys in the bin.
  b: Put the toys in the bin, but the puzzles on the shelf.
  same: false
  kind: added_detail
  style: written
- a: Put the toys in the box.
  b: What is the weather like?
  same: false
  kind: unrelated
  style: written
- a: Books on the shelf.
  b: Turn the lights off.
  same: false
  kind: unrelated
  style: terse
