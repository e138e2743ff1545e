# Gate pair set K (71 pairs), spoken style, written 2026-12-15 by an evaluation-data helper
# session (issue 10, branch issue10-sets) before the code it tests and blind to it: no Python
# of the project was read while writing it.
# Style: a speech recogniser's output: all lower case, no punctuation, fillers ("um", "uh",
# "like", "so", "you know", "okay so"), repeated words ("the the", "put put", "cans cans"),
# self-corrections where the later one counts ("in the left no wait the right drawer", "the
# cups i mean the mugs", "on the shelf sorry the counter", "the top or rather the bottom
# shelf", "not the top shelf the bottom one", "in the dishwasher no wait don't"), number words
# ("bin two", "crate one", "the second shelf", "shelf number three"), references back ("where
# the plates go", "same place as the spoons"), run-on requests ("and then", "and also").
# The hard not-same pairs mirror same pairs: the same self-correction is a restatement of the
# corrected-to receptacle and a different_receptacle against the corrected-from one; number
# words name different bins and shelves; a self-correction can change the object instead.
# Kind restatement (same: true): a is the written request (capitals, punctuation, digits such
# as 'bin 2'), b the spoken form of the same request. Every pair has style: spoken (a new
# style tag, not yet in README.md). Most pairs give the scene's receptacles, often numbered or
# sided ones.
# No pair is copied from the dev file (planner_pkg/data/semantic_pairs_dev.yml) or the
# earlier sets; nothing here is derived from TidyBot.
#
# First run, before any code change for this set (main at bf66ec4, the two hand-grown readers,
# no speech front end): python -m planner_pkg.evaluation.gate_eval --pairs <this file>
#   gate 0.789 (56/71), cosine >= 0.95 baseline 0.451; same->new 13, new->same 2.
#   By kind: restatement 0.30, synonym 0.67, word_order 0.67, paraphrase 0.75, negation 0.83,
#   different_receptacle 0.89, the rest 1.00. This is the honest estimate; the set is frozen.
# Format: planner_pkg.core.data.load_pairs (same: true means b only rephrases a); each pair
# has a kind (what differs) and a style (how it is worded; see README.md).
- a: so the cushions go on the couch
  b: so the cushions go on the sofa
  same: true
  kind: synonym
  style: spoken
  receptacles:
  - sofa
  - armchair
  - bed
- a: um put the trash in bin two
  b: um put the rubbish in bin two
  same: true
  kind: synonym
  style: spoken
  receptacles:
  - bin one
  - bin two
  - counter
- a: put the the dishes in the cupboard
  b: put the the dishes in the cabinet
  same: true
  kind: synonym
  style: spoken
  receptacles:
  - cabinet
  - dishwasher
  - sink
- a: uh the soda cans go in the recycling
  b: uh the pop cans go in the recycling
  same: true
  kind: synonym
  style: spoken
  receptacles:
  - recycling bin
  - trash can
- a: put my sneakers by the door you know on the mat
  b: put my running shoes by the door you know on the mat
  same: true
  kind: synonym
  style: spoken
  receptacles:
  - door mat
  - closet
- a: okay so the couch blanket goes in the basket
  b: okay so the sofa throw goes in the basket
  same: true
  kind: synonym
  style: spoken
  receptacles:
  - basket
  - closet
- a: put the cups in the sink and the plates in the rack
  b: um the plates in the rack and and the cups in the sink
  same: true
  kind: word_order
  style: spoken
  receptacles:
  - sink
  - dish rack
  - cabinet
- a: so bin one is for the cans and bin two is for the bottles
  b: so the bottles go in bin two and the cans in bin one
  same: true
  kind: word_order
  style: spoken
  receptacles:
  - bin one
  - bin two
  - counter
- a: socks in the left drawer and shirts in the right drawer
  b: shirts uh in the right drawer and socks in the left drawer
  same: true
  kind: word_order
  style: spoken
  receptacles:
  - left drawer
  - right drawer
  - closet
- a: on the top shelf put the books
  b: put the books on the top shelf
  same: true
  kind: word_order
  style: spoken
  receptacles:
  - top shelf
  - bottom shelf
  - cabinet
- a: um the toys go in crate two and the blocks go in crate one
  b: crate one gets the blocks and crate two gets the toys um
  same: true
  kind: word_order
  style: spoken
  receptacles:
  - crate one
  - crate two
  - shelf
- a: put the towels in the cabinet and then the soap by the sink
  b: the soap by the sink and then the towels in the cabinet
  same: true
  kind: word_order
  style: spoken
  receptacles:
  - cabinet
  - sink
  - shelf
- a: put the mail on the table
  b: um the mail can just go on the table
  same: true
  kind: paraphrase
  style: spoken
  receptacles:
  - table
  - desk
- a: the books go on the second shelf
  b: put the books on shelf number two
  same: true
  kind: paraphrase
  style: spoken
  receptacles:
  - first shelf
  - second shelf
  - third shelf
- a: put the bottles in bin two
  b: bin two is where the bottles go
  same: true
  kind: paraphrase
  style: spoken
  receptacles:
  - bin one
  - bin two
  - counter
- a: keep the remote on the coffee table
  b: so the remote stays on the coffee table okay
  same: true
  kind: paraphrase
  style: spoken
  receptacles:
  - coffee table
  - tv stand
- a: put the spoons in the left drawer
  b: the spoons they go in the left drawer
  same: true
  kind: paraphrase
  style: spoken
  receptacles:
  - left drawer
  - right drawer
  - sink
- a: hang the coats up on the hooks
  b: the coats get hung up on the hooks like always
  same: true
  kind: paraphrase
  style: spoken
- a: put the forks in the drawer where the spoons go
  b: put the forks in the same drawer as the spoons
  same: true
  kind: paraphrase
  style: spoken
  receptacles:
  - top drawer
  - bottom drawer
  - counter
- a: put the apples in the fruit bowl
  b: the apples uh they belong in the fruit bowl
  same: true
  kind: paraphrase
  style: spoken
  receptacles:
  - fruit bowl
  - fridge
- a: put the shoes on the rack
  b: um so like put the shoes on the rack
  same: true
  kind: filler
  style: spoken
  receptacles:
  - rack
  - closet
- a: put the toys in the toy box
  b: okay so uh put the toys in the toy box you know
  same: true
  kind: filler
  style: spoken
  receptacles:
  - toy box
  - shelf
- a: put the cups in the sink
  b: uh put put the cups in the sink
  same: true
  kind: filler
  style: spoken
  receptacles:
  - sink
  - cabinet
- a: put the towels in the bathroom cabinet
  b: so um you know the towels the towels go in the bathroom cabinet
  same: true
  kind: filler
  style: spoken
  receptacles:
  - bathroom cabinet
  - hamper
- a: the laundry goes in the hamper
  b: like the laundry goes in the the hamper okay
  same: true
  kind: filler
  style: spoken
  receptacles:
  - hamper
  - closet
- a: put the pens in the desk drawer
  b: um um put the pens in the desk drawer i guess
  same: true
  kind: filler
  style: spoken
  receptacles:
  - desk drawer
  - shelf
- a: put the jars in the pantry
  b: okay so so the jars uh in the pantry
  same: true
  kind: filler
  style: spoken
  receptacles:
  - pantry
  - fridge
- a: put the plates in the dishwasher and the pans in the sink
  b: so like the plates in the dishwasher and and also uh the pans in the sink
  same: true
  kind: filler
  style: spoken
  receptacles:
  - dishwasher
  - sink
  - cabinet
- a: put the magazines in the basket
  b: uh yeah so the magazines um in the basket please
  same: true
  kind: filler
  style: spoken
  receptacles:
  - basket
  - shelf
- a: put the cans in bin one
  b: okay um so cans cans in bin one
  same: true
  kind: filler
  style: spoken
  receptacles:
  - bin one
  - bin two
  - counter
- a: Put the cups in the right drawer.
  b: put the cups in the left no wait the right drawer
  same: true
  kind: restatement
  style: spoken
  receptacles:
  - left drawer
  - right drawer
  - sink
- a: Put the mugs in the cabinet.
  b: put the cups i mean the mugs in the cabinet
  same: true
  kind: restatement
  style: spoken
  receptacles:
  - cabinet
  - sink
- a: Put the plates on the counter.
  b: put the plates on the shelf sorry the counter
  same: true
  kind: restatement
  style: spoken
  receptacles:
  - shelf
  - counter
  - sink
- a: Put the books on the bottom shelf.
  b: put the books on the top or rather the bottom shelf
  same: true
  kind: restatement
  style: spoken
  receptacles:
  - top shelf
  - bottom shelf
  - cabinet
- a: Put the games on the bottom shelf.
  b: uh the games not the top shelf the bottom one
  same: true
  kind: restatement
  style: spoken
  receptacles:
  - top shelf
  - bottom shelf
  - cabinet
- a: Put the bottles in bin 2.
  b: put the bottles in bin two
  same: true
  kind: restatement
  style: spoken
  receptacles:
  - bin 1
  - bin 2
  - counter
- a: Put the cans in crate 1 and the jars in crate 2.
  b: so the cans in crate one and then the jars in crate two
  same: true
  kind: restatement
  style: spoken
  receptacles:
  - crate 1
  - crate 2
  - shelf
- a: Put the forks in the drawer with the spoons.
  b: put the forks in the same place as the spoons you know the drawer
  same: true
  kind: restatement
  style: spoken
  receptacles:
  - drawer
  - cabinet
- a: Put the bowls in the cabinet where the plates go.
  b: uh put the bowls where the plates go in the cabinet
  same: true
  kind: restatement
  style: spoken
  receptacles:
  - cabinet
  - counter
- a: Put the shirts on the third shelf.
  b: put the shirts on shelf number three
  same: true
  kind: restatement
  style: spoken
  receptacles:
  - first shelf
  - second shelf
  - third shelf
- a: put the cups in the left drawer
  b: put the cups in the left no wait the right drawer
  same: false
  kind: different_receptacle
  style: spoken
  receptacles:
  - left drawer
  - right drawer
  - sink
- a: put the books on the top shelf
  b: put the books on the top or rather the bottom shelf
  same: false
  kind: different_receptacle
  style: spoken
  receptacles:
  - top shelf
  - bottom shelf
  - cabinet
- a: put the games on the top shelf
  b: uh the games not the top shelf the bottom one
  same: false
  kind: different_receptacle
  style: spoken
  receptacles:
  - top shelf
  - bottom shelf
  - cabinet
- a: put the bottles in bin one
  b: put the bottles in bin two
  same: false
  kind: different_receptacle
  style: spoken
  receptacles:
  - bin one
  - bin two
  - counter
- a: put the plates on the shelf
  b: put the plates on the shelf sorry the counter
  same: false
  kind: different_receptacle
  style: spoken
  receptacles:
  - shelf
  - counter
  - sink
- a: so the cans go in crate one
  b: so the cans go in crate two
  same: false
  kind: different_receptacle
  style: spoken
  receptacles:
  - crate one
  - crate two
  - shelf
- a: put the shirts on the second shelf
  b: put the shirts on shelf number three
  same: false
  kind: different_receptacle
  style: spoken
  receptacles:
  - first shelf
  - second shelf
  - third shelf
- a: put the spoons in the drawer and the forks in the utensil holder
  b: um the spoons in the drawer and the forks same place as the spoons
  same: false
  kind: different_receptacle
  style: spoken
  receptacles:
  - drawer
  - utensil holder
  - sink
- a: the mugs go in the right cupboard
  b: the mugs go in the right i mean the left cupboard
  same: false
  kind: different_receptacle
  style: spoken
  receptacles:
  - left cupboard
  - right cupboard
- a: put the shoes in the closet
  b: uh don't put the shoes in the closet
  same: false
  kind: negation
  style: spoken
  receptacles:
  - closet
  - shoe rack
- a: put the towels on the top shelf
  b: um not on the top shelf the towels
  same: false
  kind: negation
  style: spoken
  receptacles:
  - top shelf
  - bottom shelf
- a: okay so the toys go in bin one
  b: okay so the toys don't go in bin one
  same: false
  kind: negation
  style: spoken
  receptacles:
  - bin one
  - bin two
- a: put the pans in the sink
  b: never never put the pans in the sink
  same: false
  kind: negation
  style: spoken
  receptacles:
  - sink
  - cabinet
- a: leave the mail on the table
  b: uh leave the mail anywhere but the table
  same: false
  kind: negation
  style: spoken
  receptacles:
  - table
  - desk
- a: put the glasses in the dishwasher
  b: put the glasses in the dishwasher no wait don't
  same: false
  kind: negation
  style: spoken
  receptacles:
  - dishwasher
  - cabinet
- a: cups in bin one and plates in bin two
  b: um plates in bin one and cups in bin two
  same: false
  kind: swapped_roles
  style: spoken
  receptacles:
  - bin one
  - bin two
  - counter
- a: put the socks in the left drawer and the shirts in the right drawer
  b: put the shirts in the left drawer and and the socks in the right drawer
  same: false
  kind: swapped_roles
  style: spoken
  receptacles:
  - left drawer
  - right drawer
- a: the books go on the top shelf and the games on the bottom shelf
  b: the games go on the top shelf and then the books on the bottom shelf
  same: false
  kind: swapped_roles
  style: spoken
  receptacles:
  - top shelf
  - bottom shelf
  - cabinet
- a: put the cans in crate one and the jars in crate two
  b: so the jars crate one and the cans crate two
  same: false
  kind: swapped_roles
  style: spoken
  receptacles:
  - crate one
  - crate two
  - shelf
- a: put the cups in the sink
  b: put the cups i mean the bowls in the sink
  same: false
  kind: different_object
  style: spoken
  receptacles:
  - sink
  - cabinet
- a: put the mugs in the cabinet
  b: put the mugs sorry the plates in the cabinet
  same: false
  kind: different_object
  style: spoken
  receptacles:
  - cabinet
  - sink
- a: um put the forks in the left drawer
  b: um put the knives in the left drawer
  same: false
  kind: different_object
  style: spoken
  receptacles:
  - left drawer
  - right drawer
- a: the socks go in bin two
  b: the shoes go in bin two
  same: false
  kind: different_object
  style: spoken
  receptacles:
  - bin one
  - bin two
  - closet
- a: put the bowls i mean the plates on the counter
  b: put the bowls on the counter
  same: false
  kind: different_object
  style: spoken
  receptacles:
  - counter
  - cabinet
- a: put the cups in the sink
  b: put the cups in the sink and then the plates in the rack
  same: false
  kind: added_detail
  style: spoken
  receptacles:
  - sink
  - dish rack
- a: put the toys in bin one
  b: put the toys in bin one and also the the books in bin two
  same: false
  kind: added_detail
  style: spoken
  receptacles:
  - bin one
  - bin two
  - shelf
- a: put the shirts in the closet
  b: put the clean shirts in the closet um the dirty ones go in the hamper
  same: false
  kind: added_detail
  style: spoken
  receptacles:
  - closet
  - hamper
- a: books on the top shelf
  b: so books on the top shelf but like the big ones on the bottom shelf
  same: false
  kind: added_detail
  style: spoken
  receptacles:
  - top shelf
  - bottom shelf
- a: put the toys in the toy box
  b: um what's the weather like today
  same: false
  kind: unrelated
  style: spoken
  receptacles:
  - toy box
  - shelf
- a: put the plates in the cabinet
  b: okay so uh can you turn the the lights off
  same: false
  kind: unrelated
  style: spoken
  receptacles:
  - cabinet
  - sink
- a: put the cans in bin two
  b: uh how long till dinner
  same: false
  kind: unrelated
  style: spoken
  receptacles:
  - bin one
  - bin two
  - counter
