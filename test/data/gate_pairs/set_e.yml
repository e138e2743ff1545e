# Gate pair set E (18 pairs): held-out pairs, none from the dev file, mostly politeness and
# verb variety, written after the word lists were broadened. Moved from
# test/test_gate_heldout.py.
# First run, before any change made after seeing the set: 0.889 (16/18: "pop" and "shelve"
# read as nouns).
# Sets A-E together, first runs: 177/189 = 0.937, every first-run error a missed rephrasing.
# Status: used for development since, so a regression set now, not an unseen set.
# Style: polite requests (style: polite), verb variety in plain requests (written), one
# note 'Scarves: basket, please.' (terse).
# Format: planner_pkg.core.data.load_pairs (same: true means b only rephrases a); each pair
# has a kind (what differs) and a style (how it is worded; see README.md). Floors: floors.yml.
- a: Put the gloves in the drawer.
  b: I'd be grateful if you could tuck the gloves into the drawer.
  same: true
  kind: filler
  style: polite
- a: Put the mail on the table.
  b: No rush, but please set the mail on the table.
  same: true
  kind: filler
  style: polite
- a: Put the pots in the cabinet.
  b: Do me a favour and stash the pots in the cabinet.
  same: true
  kind: filler
  style: polite
- a: Put the umbrella in the stand.
  b: When you are done, pop the umbrella in the stand.
  same: true
  kind: filler
  style: polite
- a: Put the chargers in the drawer.
  b: Is it possible to put the chargers in the drawer?
  same: true
  kind: filler
  style: polite
- a: Put the candles on the mantel.
  b: Neatly arrange the candles on the mantel.
  same: true
  kind: filler
  style: written
- a: Put the books on the shelf.
  b: Shelve the books on the shelf right away.
  same: true
  kind: filler
  style: written
- a: Put the scarves in the basket.
  b: 'Scarves: basket, please.'
  same: true
  kind: filler
  style: terse
- a: Put the remotes on the coffee table.
  b: Leave the remotes on the coffee table.
  same: true
  kind: paraphrase
  style: written
- a: Put the shirts in the closet and the socks in the drawer.
  b: Shirts belong in the closet. Socks belong in the drawer.
  same: true
  kind: word_order
  style: written
- a: Put the paint cans in the garage.
  b: Put the paint cans in the shed.
  same: false
  kind: different_receptacle
  style: written
- a: Put the apples in the bowl.
  b: Put the green apples in the bowl.
  same: false
  kind: added_detail
  style: written
- a: Put the shoes on the rack.
  b: Put the shoes on the rack, except the boots.
  same: false
  kind: added_detail
  style: written
- a: Put the hats on the shelf and the bags on the hook.
  b: Put the bags on the shelf and the hats on the hook.
  same: false
  kind: swapped_roles
  style: written
- a: Put the plates in the cupboard.
  b: Please stop putting the plates in the cupboard.
  same: false
  kind: negation
  style: written
- a: Put the toys in the box.
  b: Put the toys beside the box.
  same: false
  kind: different_receptacle
  style: written
- a: Put the mugs on the hooks.
  b: Put the cups on the hooks.
  same: false
  kind: different_object
  style: written
- a: Put the mugs on the hooks.
  b: Wash the mugs.
  same: false
  kind: unrelated
  style: written
