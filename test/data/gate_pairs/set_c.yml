# Gate pair set C (38 pairs): held-out pairs, none from the dev file, written after the fixes
# prompted by set B. Moved from test/test_gate_heldout.py.
# First run, before any change made after seeing the set: 1.000 (38/38).
# Sets A-E together, first runs: 177/189 = 0.937, every first-run error a missed rephrasing.
# Status: not used for development (of sets A-E, only A, B, D and E were): nothing was
# changed for it. It is no longer unseen, though: it has been run with every later change.
# Style: plain written requests (style: written).
# Format: planner_pkg.core.data.load_pairs (same: true means b only rephrases a); each pair
# has a kind (what differs) and a style (how it is worded; see README.md). Floors: floors.yml.
- a: Put the slacks in the bureau.
  b: Put the trousers in the dresser.
  same: true
  kind: synonym
  style: written
- a: Put the mobile phone on the bedside table.
  b: Put the cell phone on the nightstand.
  same: true
  kind: synonym
  style: written
- a: Put the soda cans in the bin.
  b: Put the soda cans in the garbage can.
  same: true
  kind: synonym
  style: written
  receptacles:
  - garbage can
  - counter
- a: Put the throw pillows on the loveseat.
  b: Put the throw pillows on the sofa.
  same: true
  kind: synonym
  style: written
- a: Put the kids toys in the toy box.
  b: Put the children toys in the toy chest.
  same: true
  kind: synonym
  style: written
- a: Put the apples in the fruit bowl and the bread in the bread box.
  b: Put the bread in the bread box and the apples in the fruit bowl.
  same: true
  kind: word_order
  style: written
- a: Put the sheets on the bed, the towels in the closet and the soap on the shelf.
  b: The soap goes on the shelf, the sheets on the bed, and the towels in the closet.
  same: true
  kind: word_order
  style: written
- a: Put the rulers in the pencil case and the erasers in the tray.
  b: Erasers in the tray and rulers in the pencil case.
  same: true
  kind: word_order
  style: written
- a: Put the dirty socks in the hamper.
  b: Socks that need a wash go in the hamper.
  same: true
  kind: paraphrase
  style: written
- a: Put the large plates on the bottom shelf and the small plates on the top shelf.
  b: The small plates belong on the top shelf; the large ones go on the bottom shelf.
  same: true
  kind: paraphrase
  style: written
- a: Put the remote controls in the basket.
  b: The basket is the place for the remote controls.
  same: true
  kind: paraphrase
  style: written
- a: Put the wet umbrellas in the stand.
  b: Umbrellas that are damp go in the stand.
  same: true
  kind: paraphrase
  style: written
- a: Put the casual shoes on the rack and the formal shoes in the closet.
  b: Everyday shoes belong on the rack, while dressy shoes belong in the closet.
  same: true
  kind: paraphrase
  style: written
- a: Put the cereal in the pantry.
  b: Alright, go ahead and put the cereal in the pantry.
  same: true
  kind: filler
  style: written
- a: Put the magazines on the table.
  b: I would like you to put the magazines on the table, if that is okay.
  same: true
  kind: filler
  style: written
- a: Put the chargers in the drawer.
  b: Could you please, when you have a minute, put the chargers in the drawer? Cheers.
  same: true
  kind: filler
  style: written
- a: Put the blankets on the sofa.
  b: Just put the blankets on the sofa, please and thanks.
  same: true
  kind: filler
  style: written
- a: Put the apples in the fruit bowl and the bread in the bread box.
  b: Put the bread in the fruit bowl and the apples in the bread box.
  same: false
  kind: swapped_roles
  style: written
- a: Put the wet towels on the rack and the dry towels in the cabinet.
  b: Put the dry towels on the rack and the wet towels in the cabinet.
  same: false
  kind: swapped_roles
  style: written
- a: Put the DVDs on the left shelf and the CDs on the right shelf.
  b: The CDs belong on the left shelf and the DVDs on the right shelf.
  same: false
  kind: swapped_roles
  style: written
- a: Put the glasses in the cabinet and the mugs on the hooks.
  b: Put the mugs in the cabinet and the glasses on the hooks.
  same: false
  kind: swapped_roles
  style: written
- a: Put the plants on the windowsill.
  b: Do not put the plants on the windowsill.
  same: false
  kind: negation
  style: written
- a: Put the laptop on the bed.
  b: The laptop must not be left on the bed.
  same: false
  kind: negation
  style: written
- a: Put the boxes in the garage.
  b: Put the boxes in the attic, not the garage.
  same: false
  kind: negation
  style: written
- a: Put the shoes on the rug.
  b: No shoes on the rug.
  same: false
  kind: negation
  style: written
- a: Put the spoons in the drawer.
  b: Put the ladles in the drawer.
  same: false
  kind: different_object
  style: written
- a: Put the towels in the cabinet.
  b: Put the washcloths in the cabinet.
  same: false
  kind: different_object
  style: written
- a: Put the comics on the shelf.
  b: Put the photo albums on the shelf.
  same: false
  kind: different_object
  style: written
- a: Put the red shirts in the drawer.
  b: Put the blue shirts in the drawer.
  same: false
  kind: different_object
  style: written
- a: Put the jackets on the hook.
  b: Put the jackets on the bed.
  same: false
  kind: different_receptacle
  style: written
- a: Put the bowls in the sink.
  b: Put the bowls in the cupboard.
  same: false
  kind: different_receptacle
  style: written
- a: Put the files in the top drawer.
  b: Put the files in the bottom drawer.
  same: false
  kind: different_receptacle
  style: written
- a: Put the tea in the pantry.
  b: Put the tea in the cabinet.
  same: false
  kind: different_receptacle
  style: written
  receptacles:
  - pantry
  - cabinet
- a: Put the clothes in the dresser.
  b: Put the clothes in the dresser, socks in the top drawer and shirts in the middle one.
  same: false
  kind: added_detail
  style: written
- a: Put the games on the shelf.
  b: Put the board games on the shelf.
  same: false
  kind: added_detail
  style: written
- a: Put the cups in the cupboard.
  b: Put the cups in the cupboard and the saucers beside them.
  same: false
  kind: added_detail
  style: written
- a: Put the cups in the cupboard.
  b: Feed the cat at six.
  same: false
  kind: unrelated
  style: written
- a: Put the books on the shelf.
  b: Put the bikes in the garage.
  same: false
  kind: unrelated
  style: written
