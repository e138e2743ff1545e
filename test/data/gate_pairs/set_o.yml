# Gate pair set O, held out (60 pairs: 30 spoken, 30 chat), written 2026-12-15 by an
# evaluation-data helper session (branch seto), written blind to the code: no Python under
# planner_pkg/ or test/ and no lexicon or word list (planner_pkg/core/language/lexicon.yaml or
# any other) was read while writing it (only README.md, test/data/gate_pairs/README.md, the YAML
# sets, the dev pairs and the dynamic YAML files, to learn the format and to avoid reusing
# their sentences). Written as set_o.yml (not set_o.yml, so the set test does not pick it
# up before floors are chosen).
# Style spoken (30 pairs): a speech recogniser's output: lower case, no punctuation, fillers
# ("um", "uh", "like", "so", "you know", "okay"), repeated words ("the the", "and and"),
# self-corrections where the later one counts ("on the seed tray rack no wait on the potting
# bench", "on the wall hook i mean on the helmet shelf", "bin one sorry bin two", "in the toy
# chest or rather on the dress-up rack", "on the amp actually on the guitar stand", "in the
# bread box no wait on the top shelf"), number words ("bin two"), references back ("same
# place as the spoke wrench", "where the wipes go").
# Style chat (30 pairs): typed messages: typos ("teh", "risr", "nite"), abbreviations ("n",
# "u", "r", "pls", "thx", "ty", "btw", "fyi", "k?", "lol", "omg", "sry"), emoji, a tag question
# ("..., right?"), a "*weight rack sry" correction and a typed "no wait", telegraphic lists
# with commas ("seedlings potting bench, gloves tool hooks, dead leaves compost bin"), a long
# friendly message where one sentence asks and the rest is chit-chat, capitals for stress
# ("NOT").
# Rooms: home gym (weight rack, mat cubby, towel bin, wall rack, water station, bins one and
# two), nursery (changing table, crib, dresser drawer, diaper caddy, toy basket), garage band
# room (amp, drum riser, cable crate, guitar stand, merch box), greenhouse (potting bench, seed
# tray rack, watering can shelf, compost bin, tool hooks), kids' playroom (toy chest, book
# nook, craft cart, dress-up rack, lego table), pantry (top shelf, bottom shelf, spice rack,
# bread box), bike shed (wall hook, tool board, helmet shelf, pump corner, saddlebag bin).
# Kind restatement (same: true): a is the written request (capitals, punctuation), b the
# spoken or chat form. Hard not-same twins: 4 of the 5 spoken self-correction restatements and
# the 2 chat correction ones have a different_receptacle twin whose a means the corrected-from
# receptacle (one more spoken different_receptacle pair corrects away from a's receptacle);
# each object synonym pair but one has a different_object twin (same scene, another object);
# word-order pairs have swapped_roles twins (spoken 2 of 3, chat 3 of 3).
# Counts (same / not same):
#   spoken: synonym 2, word_order 3, paraphrase 3, filler 2, restatement 5 /
#           different_receptacle 5, negation 3, swapped_roles 2, different_object 2,
#           added_detail 2, unrelated 1
#   chat:   synonym 3, word_order 3, paraphrase 3, filler 3, restatement 3 /
#           different_receptacle 4, negation 3, swapped_roles 3, different_object 2,
#           added_detail 2, unrelated 1
#   all: 30 same / 30 not same; synonym 5, word_order 6, paraphrase 6, filler 5, restatement 8,
#   different_receptacle 9, negation 6, swapped_roles 5, different_object 4, added_detail 4,
#   unrelated 2. All 60 pairs give the scene's receptacles.
# No pair is copied or lightly edited from the dev file (planner_pkg/data/semantic_pairs_dev.yml)
# or sets A-N; nothing here is derived from TidyBot.
#
# First run, 2026-12-15, before any code change for this set, at commit 90b039d (run from the
# branch seto worktree at 90b039d, PYTHONPATH set to it), run once:
#   python -m planner_pkg.evaluation.gate_eval --pairs test/data/gate_pairs/set_o.yml
#   It ran all 60 pairs, no crash (exit 0).
#   gate 0.783 (47/60), cosine >= 0.95 baseline 0.500; same->new 13, new->same 0.
#   By style: spoken 0.77 (23/30), chat 0.80 (24/30).
#   By kind: synonym 0.20 (1/5), filler 0.40 (2/5), paraphrase 0.50 (3/6), restatement 0.75
#   (6/8), word_order 0.83 (5/6); different_receptacle (9/9), negation (6/6), swapped_roles
#   (5/5), different_object (4/4), added_detail (4/4), unrelated (2/2) 1.00.
#   All 13 misses are same pairs called new: object synonyms (hand weights, baby bodysuits,
#   chain lube, stretch bands), paraphrases with an aside or reference ("they get rolled up
#   and stored in", "same place as the spoke wrench"), fillers and chat sign-offs ("like",
#   "hey btw ... pls, ty", "k? thx u r a star"), a comma list reordered, "X actually Y", and the
#   chat "*weight rack sry" correction. One of them was not called new but rejected by the
#   safety check (chemical_near_children) on "where the wipes go on the changing table".
#   This is the honest estimate. The set is frozen.
# Second run, after the chat front-end round read off set N (main at 2b06f25), no change made
# for this set: gate 0.800 (48/60): spoken 0.77, chat 0.83. Renamed set_o.yml by the lead
# when its floors were added.
# Format: planner_pkg.core.data.load_pairs (same: true means b only rephrases a); each pair
# has a kind (what differs) and a style (how it is worded; see README.md).
- a: um the dumbbells go on the the weight rack
  b: um the hand weights go on the the weight rack
  same: true
  kind: synonym
  style: spoken
  receptacles: &id001
  - weight rack
  - mat cubby
  - towel bin
  - wall rack
  - water station
- a: so the onesies uh go in the dresser drawer
  b: so the baby bodysuits uh go in the dresser drawer
  same: true
  kind: synonym
  style: spoken
  receptacles: &id002
  - changing table
  - crib
  - dresser drawer
  - diaper caddy
  - toy basket
- a: put the snare on the drum riser and the cables in the cable crate
  b: um the cables in the cable crate and and the snare on the drum riser
  same: true
  kind: word_order
  style: spoken
  receptacles: &id003
  - amp
  - drum riser
  - cable crate
  - guitar stand
  - merch box
- a: the trowels go on the tool hooks uh and the seed packets go in the seed tray rack
  b: the seed packets go in the seed tray rack and uh the trowels on the tool hooks
  same: true
  kind: word_order
  style: spoken
  receptacles: &id004
  - potting bench
  - seed tray rack
  - watering can shelf
  - compost bin
  - tool hooks
- a: crayons go on the craft cart and the picture books in the book nook
  b: uh the picture books in the book nook and like the crayons go on the craft cart
  same: true
  kind: word_order
  style: spoken
  receptacles: &id006
  - toy chest
  - book nook
  - craft cart
  - dress-up rack
  - lego table
- a: put the yoga mats in the mat cubby
  b: so like the yoga mats they get rolled up and stored in the mat cubby
  same: true
  kind: paraphrase
  style: spoken
  receptacles: *id001
- a: put the tire levers on the tool board
  b: um the tire levers go same place as the spoke wrench on the tool board
  same: true
  kind: paraphrase
  style: spoken
  receptacles: &id005
  - wall hook
  - tool board
  - helmet shelf
  - pump corner
  - saddlebag bin
- a: put the burp cloths on the changing table
  b: uh the burp cloths go where the wipes go on the changing table
  same: true
  kind: paraphrase
  style: spoken
  receptacles: *id002
- a: the band t-shirts go in the merch box
  b: so um the band t-shirts you know they go in the uh merch box
  same: true
  kind: filler
  style: spoken
  receptacles: *id003
- a: put the flour on the bottom shelf
  b: okay so uh put the the flour on the like bottom shelf
  same: true
  kind: filler
  style: spoken
  receptacles: &id008
  - top shelf
  - bottom shelf
  - spice rack
  - bread box
- a: Put the grow lights on the potting bench.
  b: put the grow lights on the seed tray rack no wait on the potting bench
  same: true
  kind: restatement
  style: spoken
  receptacles: *id004
- a: Put the helmets on the helmet shelf.
  b: um the helmets go on the wall hook i mean on the helmet shelf
  same: true
  kind: restatement
  style: spoken
  receptacles: *id005
- a: Put the jump ropes in bin two.
  b: the jump ropes go in bin one sorry bin two
  same: true
  kind: restatement
  style: spoken
  receptacles: &id007
  - bin one
  - bin two
  - wall rack
  - mat cubby
- a: Put the dress-up capes on the dress-up rack.
  b: the dress-up capes go in the toy chest or rather on the dress-up rack
  same: true
  kind: restatement
  style: spoken
  receptacles: *id006
- a: Put the bass guitar on the guitar stand.
  b: put the bass guitar on the amp actually on the guitar stand
  same: true
  kind: restatement
  style: spoken
  receptacles: *id003
- a: put the grow lights on the seed tray rack
  b: put the grow lights on the seed tray rack no wait on the potting bench
  same: false
  kind: different_receptacle
  style: spoken
  receptacles: *id004
- a: um the helmets go on the wall hook
  b: um the helmets go on the wall hook i mean on the helmet shelf
  same: false
  kind: different_receptacle
  style: spoken
  receptacles: *id005
- a: the jump ropes go in bin one
  b: the jump ropes go in bin one sorry bin two
  same: false
  kind: different_receptacle
  style: spoken
  receptacles: *id007
- a: the dress-up capes go in the toy chest
  b: the dress-up capes go in the toy chest or rather on the dress-up rack
  same: false
  kind: different_receptacle
  style: spoken
  receptacles: *id006
- a: the bagels go in the bread box
  b: the bagels go in the bread box no wait on the top shelf
  same: false
  kind: different_receptacle
  style: spoken
  receptacles: *id008
- a: um put the lifting gloves in the towel bin
  b: um don't put the lifting gloves in the towel bin
  same: false
  kind: negation
  style: spoken
  receptacles: *id001
- a: the bike pump goes in the pump corner
  b: the bike pump uh never goes in the pump corner it gets kicked over
  same: false
  kind: negation
  style: spoken
  receptacles: *id005
- a: put the rattles in the crib
  b: put the rattles anywhere but the the crib
  same: false
  kind: negation
  style: spoken
  receptacles: *id002
- a: put the snare on the drum riser and the cables in the cable crate
  b: um the snare in the cable crate and and the cables on the drum riser
  same: false
  kind: swapped_roles
  style: spoken
  receptacles: *id003
- a: the trowels go on the tool hooks uh and the seed packets go in the seed tray rack
  b: the seed packets go on the tool hooks and uh the trowels in the seed tray rack
  same: false
  kind: swapped_roles
  style: spoken
  receptacles: *id004
- a: um the dumbbells go on the the weight rack
  b: um the kettlebells go on the the weight rack
  same: false
  kind: different_object
  style: spoken
  receptacles: *id001
- a: so the onesies uh go in the dresser drawer
  b: so the baby socks uh go in the dresser drawer
  same: false
  kind: different_object
  style: spoken
  receptacles: *id002
- a: the watering cans go on the watering can shelf
  b: the watering cans go on the watering can shelf and the hose goes on the tool hooks
  same: false
  kind: added_detail
  style: spoken
  receptacles: *id004
- a: put the blocks in the toy chest
  b: put the blocks in the toy chest but only the wooden ones
  same: false
  kind: added_detail
  style: spoken
  receptacles: *id006
- a: um the capo goes on the amp
  b: uh what time is band practice tomorrow
  same: false
  kind: unrelated
  style: spoken
  receptacles: *id003
- a: bike chain oil on the tool board pls
  b: chain lube on the tool board pls
  same: true
  kind: synonym
  style: chat
  receptacles: *id005
- a: diapers in the diaper caddy thx 👶
  b: nappies in the diaper caddy thx 👶
  same: true
  kind: synonym
  style: chat
  receptacles: *id002
- a: the resistance bands go on the wall rack k?
  b: the stretch bands go on the wall rack k?
  same: true
  kind: synonym
  style: chat
  receptacles: *id001
- a: mic on the amp, setlists in the merch box pls
  b: setlists in the merch box n the mic on the amp pls
  same: true
  kind: word_order
  style: chat
  receptacles: *id003
- a: seedlings potting bench, gloves tool hooks, dead leaves compost bin
  b: dead leaves compost bin, seedlings potting bench, gloves tool hooks
  same: true
  kind: word_order
  style: chat
  receptacles: *id004
- a: lego on the lego table n puzzles in the book nook thx
  b: puzzles in the book nook n lego on the lego table thx 🧩
  same: true
  kind: word_order
  style: chat
  receptacles: *id006
- a: pls put the rice on the top shelf
  b: the rice lives on the top shelf fyi, can u put it back there? 🍚
  same: true
  kind: paraphrase
  style: chat
  receptacles: *id008
- a: spare tubes in the saddlebag bin
  b: omg i got a flat on the way home today 😩 (3rd this month lol) anyway the spare tubes go in the
    saddlebag bin, can u put them there? thx, gonna go shower
  same: true
  kind: paraphrase
  style: chat
  receptacles: *id005
- a: put the baby blankets in the dresser drawer
  b: baby blankets belong in the dresser drawer, right?
  same: true
  kind: paraphrase
  style: chat
  receptacles: *id002
- a: towels in the towel bin
  b: ok sooo towels in the towel bin lol thx!! 🙏
  same: true
  kind: filler
  style: chat
  receptacles: *id001
- a: guitar on the guitar stand
  b: hey btw guitar on the guitar stand pls, ty 🎸
  same: true
  kind: filler
  style: chat
  receptacles: *id003
- a: spices on the spice rack
  b: umm spices on the spice rack k? thx u r a star ⭐
  same: true
  kind: filler
  style: chat
  receptacles: *id008
- a: Put the kettlebells on the weight rack.
  b: kettlebells in the mat cubby pls *weight rack sry
  same: true
  kind: restatement
  style: chat
  receptacles: *id001
- a: Put the teething toys in the toy basket.
  b: teething toys in the crib, no wait, toy basket 😅
  same: true
  kind: restatement
  style: chat
  receptacles: *id002
- a: Put the drumsticks on the drum riser.
  b: drumsticks on teh drum risr pls
  same: true
  kind: restatement
  style: chat
  receptacles: *id003
- a: kettlebells in the mat cubby pls
  b: kettlebells in the mat cubby pls *weight rack sry
  same: false
  kind: different_receptacle
  style: chat
  receptacles: *id001
- a: teething toys in the crib
  b: teething toys in the crib, no wait, toy basket 😅
  same: false
  kind: different_receptacle
  style: chat
  receptacles: *id002
- a: muffins in the bread box pls
  b: muffins on the bottom shelf pls
  same: false
  kind: different_receptacle
  style: chat
  receptacles: *id008
- a: kids helmets on the helmet shelf thx
  b: kids helmets on the wall hook thx
  same: false
  kind: different_receptacle
  style: chat
  receptacles: *id005
- a: keep the fertilizer on the potting bench
  b: dont keep the fertilizer on the potting bench pls, the kids r always grabbing it 😬
  same: false
  kind: negation
  style: chat
  receptacles: *id004
- a: foam rollers in the mat cubby
  b: foam rollers NOT in the mat cubby lol they never fit
  same: false
  kind: negation
  style: chat
  receptacles: *id001
- a: markers on the craft cart pls
  b: markers anywhere except the craft cart pls 🙅
  same: false
  kind: negation
  style: chat
  receptacles: *id006
- a: mic on the amp, setlists in the merch box pls
  b: setlists on the amp n the mic in the merch box pls
  same: false
  kind: swapped_roles
  style: chat
  receptacles: *id003
- a: seedlings potting bench, gloves tool hooks, dead leaves compost bin
  b: dead leaves potting bench, seedlings compost bin, gloves tool hooks
  same: false
  kind: swapped_roles
  style: chat
  receptacles: *id004
- a: lego on the lego table n puzzles in the book nook thx
  b: puzzles on the lego table n lego in the book nook thx
  same: false
  kind: swapped_roles
  style: chat
  receptacles: *id006
- a: bike chain oil on the tool board pls
  b: tire patches on the tool board pls
  same: false
  kind: different_object
  style: chat
  receptacles: *id005
- a: diapers in the diaper caddy thx 👶
  b: bibs in the diaper caddy thx 👶
  same: false
  kind: different_object
  style: chat
  receptacles: *id002
- a: capes n crowns on the dress-up rack
  b: capes n crowns on the dress-up rack, n the wands in the toy chest
  same: false
  kind: added_detail
  style: chat
  receptacles: *id006
- a: jam jars on the bottom shelf
  b: jam jars on the bottom shelf, only the unopened ones tho
  same: false
  kind: added_detail
  style: chat
  receptacles: *id008
- a: water bottles at the water station
  b: did u see the game last nite?? 😂
  same: false
  kind: unrelated
  style: chat
  receptacles: *id001
