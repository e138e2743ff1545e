# Gate pair set D (33 pairs): held-out pairs, none from the dev file, written after set C.
# Moved from test/test_gate_heldout.py.
# First run, before any change made after seeing the set: 0.909 (30/33, all missed
# rephrasings).
# Sets A-E together, first runs: 177/189 = 0.937, every first-run error a missed rephrasing.
# Status: used for development since, so a regression set now, not an unseen set.
# Style: plain written requests (style: written).
# Format: planner_pkg.core.data.load_pairs (same: true means b only rephrases a); each pair
# has a kind (what differs) and a style (how it is worded; see README.md). Floors: floors.yml.
- a: Put the scarves in the wardrobe.
  b: Put the scarves in the armoire.
  same: true
  kind: synonym
  style: written
- a: Put the garbage in the bin.
  b: Put the rubbish in the bin.
  same: true
  kind: synonym
  style: written
- a: Put the smartphone on the desk.
  b: Put the phone on the desk.
  same: true
  kind: synonym
  style: written
- a: Put the pillows on the armchair.
  b: Put the cushions on the armchair.
  same: true
  kind: synonym
  style: written
- a: Put the coats on the coat rack.
  b: Put the coats on the coat stand.
  same: true
  kind: synonym
  style: written
- a: Put the plates in the dishwasher and the pans in the sink.
  b: The pans go in the sink; the plates go in the dishwasher.
  same: true
  kind: word_order
  style: written
- a: Put the pencils in the cup, the crayons in the box, and the markers in the drawer.
  b: Put the markers in the drawer, the pencils in the cup, and the crayons in the box.
  same: true
  kind: word_order
  style: written
- a: Put the towels on the rack and the robe on the hook.
  b: On the hook, the robe; on the rack, the towels.
  same: true
  kind: word_order
  style: written
# Still missed: "anything that needs washing" is read as dirty *items*, broader than
# dirty laundry, so the gate calls it new (kept: the set measures, it is not a target).
- a: Put the dirty laundry in the hamper and the clean laundry in the dresser.
  b: Clean laundry belongs in the dresser and anything that needs washing goes in the hamper.
  same: true
  kind: paraphrase
  style: written
- a: Put the heavy books on the bottom shelf.
  b: The heavier books should sit on the lowest shelf.
  same: true
  kind: paraphrase
  style: written
- a: Put the toys in the toy chest and the books on the shelf.
  b: The toy chest is for toys and the shelf is for books.
  same: true
  kind: paraphrase
  style: written
- a: Put the small rugs in the closet.
  b: Little rugs get stored in the closet.
  same: true
  kind: paraphrase
  style: written
- a: Put the bottles in the fridge.
  b: Would you be so kind as to put the bottles in the fridge?
  same: true
  kind: filler
  style: written
- a: Put the game controllers in the drawer.
  b: Um, so yeah, put the game controllers in the drawer I guess.
  same: true
  kind: filler
  style: written
- a: Put the sunglasses on the dresser.
  b: Whenever you can, kindly put the sunglasses on the dresser.
  same: true
  kind: filler
  style: written
- a: Put the plates in the dishwasher and the pans in the sink.
  b: Put the pans in the dishwasher and the plates in the sink.
  same: false
  kind: swapped_roles
  style: written
- a: Put the clean laundry in the dresser and the dirty laundry in the hamper.
  b: Put the dirty laundry in the dresser and the clean laundry in the hamper.
  same: false
  kind: swapped_roles
  style: written
- a: Put the tea on the top shelf and the coffee on the bottom shelf.
  b: The coffee goes on the top shelf and the tea on the bottom shelf.
  same: false
  kind: swapped_roles
  style: written
- a: Put the bottles in the fridge.
  b: Do not store the bottles in the fridge.
  same: false
  kind: negation
  style: written
- a: Put the toys in the toy chest.
  b: The toys should no longer go in the toy chest.
  same: false
  kind: negation
  style: written
- a: Put the cushions on the bed.
  b: Put the cushions on the sofa instead of on the bed.
  same: false
  kind: negation
  style: written
- a: Put the shoes in the closet.
  b: Avoid putting the shoes in the closet.
  same: false
  kind: negation
  style: written
- a: Put the pillows on the sofa.
  b: Put the quilts on the sofa.
  same: false
  kind: different_object
  style: written
- a: Put the oranges in the bowl.
  b: Put the lemons in the bowl.
  same: false
  kind: different_object
  style: written
- a: Put the new batteries in the drawer.
  b: Put the old batteries in the drawer.
  same: false
  kind: different_object
  style: written
- a: Put the notebooks on the desk.
  b: Put the notebooks on the nightstand.
  same: false
  kind: different_receptacle
  style: written
- a: Put the cereal in the pantry.
  b: Put the cereal on the counter.
  same: false
  kind: different_receptacle
  style: written
- a: Put the cups on the upper shelf.
  b: Put the cups on the lower shelf.
  same: false
  kind: different_receptacle
  style: written
- a: Put the socks in the drawer.
  b: Put the wool socks in the drawer.
  same: false
  kind: added_detail
  style: written
- a: Put the dishes in the cupboard.
  b: Put the dishes in the cupboard, bowls on the left and plates on the right.
  same: false
  kind: added_detail
  style: written
- a: Put the toys in the basket.
  b: Put the toys and the books in the basket.
  same: false
  kind: added_detail
  style: written
- a: Put the shoes on the rack.
  b: Take out the trash tonight.
  same: false
  kind: unrelated
  style: written
- a: Put the mugs in the cupboard.
  b: Put the pillows on the bed.
  same: false
  kind: unrelated
  style: written
