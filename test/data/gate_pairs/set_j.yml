# Gate pair set J (22 pairs): text-message notes 'dishes -> sink, thx!!', questions 'Can the
# toys go ...?', dismissive 'honestly whatever', American words; written after the changes
# for set I, before the code it tests. No pair comes from the dev file or the earlier sets.
# Moved from test/test_gate_unseen3.py.
# First run, before any further change: 0.864 (19/22), new->same 0 (filler 0.60, paraphrase
# 0.67, synonym 1.00, every not-same kind 1.00). The honest estimate of the gate after the
# round of set I. Misses: the arrow read as nothing, a question's leading 'can' read as the
# noun, 'whatever' read as 'anything'; after the general fixes (arrows mean 'in', a
# clause-initial 'can' before a determiner is the modal, a clause of dismissive words and
# filler is dropped): J 1.000.
# Status: used for development since, so a regression set now, not an unseen set.
# Style: text-message notes (chat), clipped commands (terse), American words (regional),
# hedged speech ('..., I think', '..., if you would': chatty), the rest written.
# Format: planner_pkg.core.data.load_pairs (same: true means b only rephrases a); each pair
# has a kind (what differs) and a style (how it is worded; see README.md). Floors: floors.yml.
- a: Put the sneakers in the closet.
  b: sneakers go in closet pls
  same: true
  kind: filler
  style: chat
- a: Put the dishes in the sink.
  b: ok so dishes -> sink, thx!!
  same: true
  kind: filler
  style: chat
- a: Put the toys in the toy bin.
  b: Can the toys go in the toy bin?
  same: true
  kind: paraphrase
  style: written
- a: Put the laundry in the washer.
  b: Laundry belongs in the washing machine.
  same: true
  kind: synonym
  style: regional
  receptacles:
  - washing machine
  - dryer
- a: Put the garbage in the trash can.
  b: Garbage goes in the trash bin, honestly whatever.
  same: true
  kind: filler
  style: chat
- a: Put the cushions on the armchair.
  b: Put the throw pillows on the armchair.
  same: true
  kind: synonym
  style: regional
  receptacles:
  - armchair
  - sofa
- a: Put the bottles in the recycling.
  b: Bottles into the recycling bin, ta.
  same: true
  kind: synonym
  style: chat
  receptacles:
  - recycling bin
  - trash can
- a: Put the sweaters in the bottom drawer.
  b: The bottom drawer is for sweaters.
  same: true
  kind: paraphrase
  style: written
- a: Put the hats on the hook.
  b: hats on hook
  same: true
  kind: paraphrase
  style: chat
- a: Put the jackets in the closet and the boots on the mat.
  b: Boots on the mat, jackets in the closet.
  same: true
  kind: word_order
  style: terse
- a: Store the pans in the cabinet.
  b: Pans should be stored away in the cabinet, I think.
  same: true
  kind: filler
  style: chatty
- a: Put the mail on the desk.
  b: Letters and mail on the desk.
  same: false
  kind: added_detail
  style: terse
- a: Put the mail on the desk.
  b: Put the mail on the counter.
  same: false
  kind: different_receptacle
  style: written
- a: Put the sweaters in the bottom drawer.
  b: Put the sweaters in the top drawer.
  same: false
  kind: different_receptacle
  style: written
- a: Put the mugs on the shelf.
  b: Put the mugs anywhere except the shelf.
  same: false
  kind: negation
  style: written
- a: Put the hats on the hook and the scarves in the basket.
  b: Put the scarves on the hook and the hats in the basket.
  same: false
  kind: swapped_roles
  style: written
- a: Put the apples in the fridge.
  b: Put the oranges in the fridge.
  same: false
  kind: different_object
  style: written
- a: Put the pots in the cupboard.
  b: Put the pot lids in the cupboard.
  same: false
  kind: different_object
  style: written
- a: Put the books on the shelf.
  b: Can you play some music?
  same: false
  kind: unrelated
  style: written
- a: Put the toys in the toy bin.
  b: Put the broken toys in the toy bin.
  same: false
  kind: added_detail
  style: written
- a: Put the remote on the coffee table.
  b: Put the tv remote on the coffee table.
  same: true
  kind: synonym
  style: written
- a: Put the pens in the pencil case.
  b: Pop the pens in the pencil case, if you would.
  same: true
  kind: filler
  style: chatty
