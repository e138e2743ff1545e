# Gate pair set B (45 pairs): held-out pairs, none from the dev file, written after set A had
# been used for development. Moved from test/test_gate_heldout.py.
# First run, before any change made after seeing the set: 0.911 (41/45: every error a missed
# rephrasing, no false "rephrase").
# Sets A-E together, first runs: 177/189 = 0.937, every first-run error a missed rephrasing.
# Status: used for development since, so a regression set now, not an unseen set.
# Style: plain written requests (style: written).
# Format: planner_pkg.core.data.load_pairs (same: true means b only rephrases a); each pair
# has a kind (what differs) and a style (how it is worded; see README.md). Floors: floors.yml.
- a: Put the cushions on the settee.
  b: Put the cushions on the couch.
  same: true
  kind: synonym
  style: written
- a: Put the empty bottles in the recycling bin.
  b: Put the empty bottles in the recycling.
  same: true
  kind: synonym
  style: written
- a: Put the hoodies in the wardrobe.
  b: Put the sweatshirts in the closet.
  same: true
  kind: synonym
  style: written
- a: Put the tools in the cupboard.
  b: Put the tools in the cabinet.
  same: true
  kind: synonym
  style: written
  receptacles:
  - cabinet
  - workbench
- a: Put the teddy bears on the bed.
  b: Put the stuffed animals on the bed.
  same: true
  kind: synonym
  style: written
- a: Put the wastepaper in the wastebasket.
  b: Put the wastepaper in the trash can.
  same: true
  kind: synonym
  style: written
  receptacles:
  - trash can
  - desk
  - shelf
- a: Put the spices in the rack and the flour in the pantry.
  b: Put the flour in the pantry and the spices in the rack.
  same: true
  kind: word_order
  style: written
- a: Put the hammers on the pegboard, the nails in the jar, and the tape in the drawer.
  b: The tape goes in the drawer, the nails in the jar, and the hammers on the pegboard.
  same: true
  kind: word_order
  style: written
- a: Put the soap on the sink and the towels on the hook.
  b: Towels on the hook, soap on the sink.
  same: true
  kind: word_order
  style: written
- a: Put the mail on the counter and the keys in the tray.
  b: The keys go in the tray while the mail goes on the counter.
  same: true
  kind: word_order
  style: written
- a: Put the used cups in the dishwasher.
  b: Cups that are dirty should be loaded into the dishwasher.
  same: true
  kind: paraphrase
  style: written
- a: Put the big pots in the bottom cabinet and the small pots in the top cabinet.
  b: The large pots belong in the bottom cabinet, and the little ones go in the top one.
  same: true
  kind: paraphrase
  style: written
- a: Put the folders in the filing cabinet.
  b: The filing cabinet is where the folders should be kept.
  same: true
  kind: paraphrase
  style: written
- a: Put the clean mugs in the cupboard.
  b: Mugs that have been washed go back in the cupboard.
  same: true
  kind: paraphrase
  style: written
- a: Put the laptops on the desk and the chargers in the drawer.
  b: The desk is for the laptops; the chargers belong in the drawer.
  same: true
  kind: paraphrase
  style: written
- a: Put the groceries in the fridge.
  b: Hey there, would you kindly put the groceries in the fridge? Much appreciated.
  same: true
  kind: filler
  style: written
- a: Put the vase on the table.
  b: So, uh, basically just put the vase on the table, okay?
  same: true
  kind: filler
  style: written
- a: Put the boots by the door.
  b: Please put the boots by the door, thanks.
  same: true
  kind: filler
  style: written
- a: Put the newspapers in the recycling bin and the cans in the trash.
  b: If you could, please put the newspapers in the recycling bin and the cans in the trash. Thank you!
  same: true
  kind: filler
  style: written
- a: Put the spices in the rack and the flour in the pantry.
  b: Put the flour in the rack and the spices in the pantry.
  same: false
  kind: swapped_roles
  style: written
- a: Put the glass jars on the top shelf and the plastic jars on the bottom shelf.
  b: Put the plastic jars on the top shelf and the glass jars on the bottom shelf.
  same: false
  kind: swapped_roles
  style: written
- a: Put the hats on the hook and the scarves in the basket.
  b: The scarves go on the hook and the hats go in the basket.
  same: false
  kind: swapped_roles
  style: written
- a: Put the adult books on the high shelf and the kids books on the low shelf.
  b: Put the kids books on the high shelf and the adult books on the low shelf.
  same: false
  kind: swapped_roles
  style: written
- a: Put the wine in the fridge and the water on the counter.
  b: Put the water in the fridge and the wine on the counter.
  same: false
  kind: swapped_roles
  style: written
- a: Put the shoes on the mat.
  b: Please don't leave the shoes on the mat.
  same: false
  kind: negation
  style: written
- a: Put the batteries in the drawer.
  b: Batteries should never go in the drawer.
  same: false
  kind: negation
  style: written
- a: Put the coats on the chair.
  b: Hang the coats in the closet rather than on the chair.
  same: false
  kind: negation
  style: written
- a: Put the magazines on the coffee table.
  b: Keep the magazines away from the coffee table.
  same: false
  kind: negation
  style: written
- a: Put the dog toys in the basket.
  b: The dog toys can go anywhere other than the basket.
  same: false
  kind: negation
  style: written
- a: Put the forks in the drawer.
  b: Put the knives in the drawer.
  same: false
  kind: different_object
  style: written
- a: Put the sheets in the closet.
  b: Put the towels in the closet.
  same: false
  kind: different_object
  style: written
- a: Put the jeans on the shelf.
  b: Put the shorts on the shelf.
  same: false
  kind: different_object
  style: written
- a: Put the paperbacks on the shelf.
  b: Put the hardcovers on the shelf.
  same: false
  kind: different_object
  style: written
- a: Put the winter coats in the closet.
  b: Put the summer coats in the closet.
  same: false
  kind: different_object
  style: written
- a: Put the mail on the counter.
  b: Put the mail on the desk.
  same: false
  kind: different_receptacle
  style: written
- a: Put the blankets in the chest.
  b: Put the blankets in the closet.
  same: false
  kind: different_receptacle
  style: written
- a: Put the laundry in the hamper.
  b: Put the laundry in the washing machine.
  same: false
  kind: different_receptacle
  style: written
- a: Put the plates on the left shelf.
  b: Put the plates on the right shelf.
  same: false
  kind: different_receptacle
  style: written
- a: Put the shoes in the closet.
  b: Put the shoes in the closet and the boots by the door.
  same: false
  kind: added_detail
  style: written
- a: Put the toys in the bin.
  b: Put the toys in the bin, except the puzzles, which go on the shelf.
  same: false
  kind: added_detail
  style: written
- a: Put the cups in the cabinet.
  b: Put the cups in the cabinet with the handles facing out.
  same: false
  kind: added_detail
  style: written
- a: Put the pens in the drawer.
  b: Put the blue pens in the drawer.
  same: false
  kind: added_detail
  style: written
- a: Put the cups in the cabinet.
  b: Vacuum the living room carpet.
  same: false
  kind: unrelated
  style: written
- a: Put the towels on the rack.
  b: Put the groceries in the fridge.
  same: false
  kind: unrelated
  style: written
- a: Put the toys in the bin.
  b: Open the window please.
  same: false
  kind: unrelated
  style: written
