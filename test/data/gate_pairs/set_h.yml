# Gate pair set H (16 pairs): a third, smaller probe (laundry, hall, living room), written
# after the fixes for sets F and G and run once after they were fixed. Moved from
# test/test_gate_unseen2.py.
# First run: 0.875 (14/16): 'washing' for laundry unknown (paraphrase) and '..., No, not
# there.' read as a rephrasing (negation); after adding the word and the 'not there' rule:
# 1.000.
# Status: used for development since (its two misses were fixed), so a regression set now.
# Style: written, except the British words (chuck, hoover, post, washing: regional) and the
# filler pairs with spoken asides ('Oh, and ... Cheers!', 'Ideally, ...', chatty).
# Format: planner_pkg.core.data.load_pairs (same: true means b only rephrases a); each pair
# has a kind (what differs) and a style (how it is worded; see README.md). Floors: floors.yml.
- a: Chuck the empty bottles in the recycling.
  b: Throw the empty bottles into the recycling bin.
  same: true
  kind: synonym
  style: regional
- a: Put the hoover in the cupboard under the stairs.
  b: Put the vacuum cleaner in the cupboard under the stairs.
  same: true
  kind: synonym
  style: regional
- a: Stick the post on the hall table.
  b: Put the mail on the hall table.
  same: true
  kind: synonym
  style: regional
- a: Put the jigsaws in the cabinet and the cards in the tin.
  b: The cards go in the tin; the jigsaws go in the cabinet.
  same: true
  kind: word_order
  style: written
- a: Keep the dog leads on the hook by the door.
  b: The dog leads are kept on the hook by the door.
  same: true
  kind: paraphrase
  style: written
- a: Put the clean laundry on the bed.
  b: Any washing that is clean should end up on the bed.
  same: true
  kind: paraphrase
  style: regional
- a: Where should the umbrellas go? In the stand.
  b: Put the umbrellas in the stand.
  same: true
  kind: paraphrase
  style: written
- a: Put the remote on the coffee table.
  b: Oh, and could you put the remote on the coffee table when you are done? Cheers!
  same: true
  kind: filler
  style: chatty
- a: Keep the trainers on the shoe rack.
  b: Ideally, the trainers should be kept on the shoe rack, thanks.
  same: true
  kind: filler
  style: chatty
- a: Put the mugs on the shelf and the bowls in the cupboard.
  b: Put the bowls on the shelf and the mugs in the cupboard.
  same: false
  kind: swapped_roles
  style: written
- a: Put the keys in the bowl.
  b: The keys should no longer be put in the bowl.
  same: false
  kind: negation
  style: written
- a: Store the blankets in the ottoman.
  b: Store the blankets in the ottoman? No, not there.
  same: false
  kind: negation
  style: written
- a: Put the candles on the mantelpiece.
  b: Put the matches on the mantelpiece.
  same: false
  kind: different_object
  style: written
- a: Put the laundry in the hamper.
  b: Put the laundry in the washing machine instead.
  same: false
  kind: different_receptacle
  style: written
- a: Put the magazines in the rack.
  b: Put the old magazines in the rack.
  same: false
  kind: added_detail
  style: written
- a: Put the magazines in the rack.
  b: Can you water the plants?
  same: false
  kind: unrelated
  style: written
