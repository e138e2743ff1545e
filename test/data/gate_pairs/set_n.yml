# Gate pair set N (80 pairs: 30 spoken, 30 chat, 20 written-register: 9 written, 6 polite,
# 5 terse), written 2026-12-15 by an evaluation-data helper session (branch setn), written
# blind to the code by an evaluation-data helper: no Python under planner_pkg/ or test/ and no
# lexicon or word list (planner_pkg/core/language/lexicon.yaml or any other) was read while
# writing it (only README.md, test/data/gate_pairs/README.md, the YAML sets, the dev pairs and
# the dynamic YAML files, to learn the format and to avoid reusing their sentences).
# Written as heldout_n.yml; renamed set_n.yml by the lead once its floors were added.
# Style spoken (30 pairs): a speech recogniser's output: lower case, no punctuation, fillers
# ("um", "uh", "like", "so", "you know", "okay"), repeated words ("the the", "and and"),
# self-corrections where the later one counts ("on the magnet strip no wait in the knife
# block", "in the wet locker i mean on the hook by the hatch", "the second shelf sorry the
# third shelf", "in the trash can or rather the scrap bin", "in the ukulele case actually on
# the wall hanger", "the thimbles uh no wait the bobbins"), number words ("bin two", "drawer
# two", "the third shelf"), references back ("same place as the string lights", "where the
# towels go").
# Style chat (30 pairs): typed messages: typos ("drawr", "showr", "cud"), abbreviations ("n",
# "thx", "u", "pls", "r", "btw", "rly", "sry", "lol", "omg"), emoji, tag questions ("...,
# right?"), a "*correction" after a typed mistake, an arrow ("old yearbooks → cedar trunk"),
# telegraphic lists ("croissants top rack baguettes bottom rack muffins tray 2"), and long
# friendly messages where one sentence asks and the rest is chit-chat.
# Styles written / polite / terse (20 pairs): plain full sentences, formal politeness ("If it
# is not too much trouble, I would be grateful if ..."), clipped commands ("Shears in sewing
# basket.").
# Rooms: boat cabin (lockers, v-berth, chart table, grab bag), dorm room (bunks, desk, bin under
# the bed), camper van (back hatch, roof box, cupboard over the sink, door pocket), bakery
# kitchen (cooling rack, proofing cabinet, knife block, trays, prep table), music room (piano,
# amp, stick bag, violin case), sewing room (pincushion, spool rack, scrap bin, cutting
# table), attic (big tote, cedar trunk, attic shelf), balcony (storage bench, deck box,
# railing, planter box).
# Kind restatement (same: true): a is the written request (capitals, punctuation), b the
# spoken or chat form. Hard not-same twins: each spoken self-correction restatement (4 of 5)
# and the chat "*correction" one have a different_receptacle twin whose a means the
# corrected-from receptacle; word-order pairs have swapped_roles twins (spoken 2, chat 2,
# terse 1, written 1); one spoken self-correction changes the object instead.
# Counts (same / not same):
#   spoken: synonym 2, word_order 3, paraphrase 3, filler 2, restatement 5 /
#           different_receptacle 5, negation 3, swapped_roles 2, different_object 2,
#           added_detail 2, unrelated 1
#   chat:   synonym 3, word_order 3, paraphrase 3, filler 3, restatement 3 /
#           different_receptacle 4, negation 3, swapped_roles 3, different_object 2,
#           added_detail 2, unrelated 1
#   written 9, polite 6, terse 5: synonym 3, word_order 2, paraphrase 3, filler 2 /
#           different_receptacle 2, negation 2, swapped_roles 2, different_object 2,
#           added_detail 1, unrelated 1
#   all: 40 same / 40 not same; synonym 8, word_order 8, paraphrase 9, filler 7, restatement 8,
#   different_receptacle 11, negation 8, swapped_roles 7, different_object 6, added_detail 5,
#   unrelated 3. All 80 pairs give the scene's receptacles.
# No pair is copied or lightly edited from the dev file (planner_pkg/data/semantic_pairs_dev.yml)
# or sets A-M; nothing here is derived from TidyBot.
#
# First run, 2026-12-15, before any code change for this set (main at 4596a0f; run from the
# branch setn worktree, same code), run once:
#   python -m planner_pkg.evaluation.gate_eval --pairs test/data/gate_pairs/heldout_n.yml \
#     --out /tmp/n_gate
#   It loaded (80 pairs) and then crashed: IndexError "tuple index out of range" in
#   planner_pkg/gate/compare.py (the receptacle matcher, match(), line 133), so it gave no
#   figure. Pair-by-pair runs (exit codes only, no figures read) found the 3 pairs that crash,
#   all with an "X by the Y" receptacle: the restatement and different_receptacle pairs on
#   "the hook by the hatch" and the different_object pair on "the rack by the the stern".
#   No pair, label or receptacle was changed. The figures come from one run of the other 77
#   pairs (this file minus those 3, written to /tmp):
#   gate 0.831 (64/77), cosine >= 0.95 baseline 0.390; same->new 13, new->same 0.
#   Counting the 3 crashes as errors: 0.800 (64/80).
#   By style: spoken 0.74 (20/27; 20/30 = 0.67 with the crashes), chat 0.87 (26/30), written
#   0.89 (8/9), polite 1.00 (6/6), terse 0.80 (4/5); written+polite+terse 0.90 (18/20).
#   By kind: synonym 0.38 (3/8), filler 0.71 (5/7), restatement 0.71 (5/7), word_order 0.75
#   (6/8), paraphrase 0.78 (7/9); different_receptacle (10/10), negation (8/8),
#   swapped_roles (7/7), different_object (5/5), added_detail (5/5), unrelated (3/3) 1.00.
#   All 13 misses are same pairs called new: object synonyms (life vests, sheet pans, joggers,
#   dinghy inflator, shears), word order with a dropped verb, "same place as" / "where the
#   towels go" references, "X actually Y", the chat "*roof box" correction, and two long chat
#   messages. This is the honest estimate. The set is frozen.
# The crash was a scene name with a hyphen ("v-berth"): split on white space it kept no word,
# and an anchor with no word broke the receptacle matcher. Fixed in the gate (scene names are
# tokenised as requests are; test_gate_scene_check.py covers it with other names), not in the
# set. Rerun of all 80 pairs after that fix, no other change (main at d812478 + the fix):
#   gate 0.838 (67/80), baseline 0.400; spoken 0.77, chat 0.87, written 0.89, polite 1.00,
#   terse 0.80; the 3 pairs that crashed: 2 right, 1 wrong (restatement "X actually Y").
# Format: planner_pkg.core.data.load_pairs (same: true means b only rephrases a); each pair
# has a kind (what differs) and a style (how it is worded; see README.md).
- a: um the life jackets go in the the bench locker
  b: um the life vests go in the the bench locker
  same: true
  kind: synonym
  style: spoken
  receptacles:
  - bench locker
  - cabin hook
  - chart table
- a: okay the baking sheets uh go on the cooling rack
  b: okay the sheet pans uh go on the cooling rack
  same: true
  kind: synonym
  style: spoken
  receptacles:
  - cooling rack
  - flour bin
  - proofing cabinet
- a: put the metronome on the piano and the tuning fork in the case pocket
  b: the tuning fork in the the case pocket and um the metronome on the piano
  same: true
  kind: word_order
  style: spoken
  receptacles:
  - piano
  - case pocket
  - music stand
- a: pins in the pincushion uh thread on the spool rack and the scissors in drawer two
  b: scissors in drawer two thread on the spool rack and and pins in the pincushion
  same: true
  kind: word_order
  style: spoken
  receptacles:
  - pincushion
  - spool rack
  - drawer one
  - drawer two
- a: the camp chairs go in the back hatch and then the kettle goes in the cupboard over the sink
  b: um the kettle goes in the cupboard over the sink and then the camp chairs the back hatch
  same: true
  kind: word_order
  style: spoken
  receptacles:
  - back hatch
  - cupboard over the sink
  - roof box
- a: put the christmas lights in the big tote in the attic
  b: uh the christmas lights they get stored in the big tote up in the attic
  same: true
  kind: paraphrase
  style: spoken
  receptacles:
  - big tote
  - cedar trunk
  - attic shelf
- a: put the extension cord in the storage bench
  b: um the extension cord goes same place as the string lights the storage bench
  same: true
  kind: paraphrase
  style: spoken
  receptacles:
  - storage bench
  - balcony table
  - plant shelf
- a: put the shower caddy on the closet floor
  b: um so the shower caddy uh goes where the towels go like the closet floor
  same: true
  kind: paraphrase
  style: spoken
  receptacles:
  - closet floor
  - desk
  - bin under the bed
- a: put the duvet on the top bunk
  b: so uh put the the duvet um on the top bunk okay
  same: true
  kind: filler
  style: spoken
  receptacles:
  - top bunk
  - bottom bunk
  - wardrobe
- a: put the guitar picks in the tin on the amp
  b: uh so like the guitar picks um in the tin on the amp you know
  same: true
  kind: filler
  style: spoken
  receptacles:
  - tin on the amp
  - guitar case
  - music stand
- a: Put the bread knives in the knife block.
  b: put the bread knives on the magnet strip no wait in the knife block
  same: true
  kind: restatement
  style: spoken
  receptacles:
  - magnet strip
  - knife block
  - drawer
- a: Put the rain jackets on the hook by the hatch.
  b: put the rain jackets in the wet locker i mean on the hook by the hatch
  same: true
  kind: restatement
  style: spoken
  receptacles:
  - hook by the hatch
  - wet locker
  - v-berth
- a: Put the sheet music on the third shelf.
  b: uh the sheet music goes on the second shelf sorry the third shelf
  same: true
  kind: restatement
  style: spoken
  receptacles:
  - first shelf
  - second shelf
  - third shelf
- a: Put the fabric scraps in the scrap bin.
  b: put the fabric scraps in the trash can or rather the scrap bin
  same: true
  kind: restatement
  style: spoken
  receptacles:
  - scrap bin
  - trash can
  - cutting table
- a: Put the ukulele on the wall hanger.
  b: put the ukulele in the ukulele case actually on the wall hanger
  same: true
  kind: restatement
  style: spoken
  receptacles:
  - wall hanger
  - ukulele case
  - piano bench
- a: put the bread knives on the magnet strip
  b: put the bread knives on the magnet strip no wait in the knife block
  same: false
  kind: different_receptacle
  style: spoken
  receptacles:
  - magnet strip
  - knife block
  - drawer
- a: put the rain jackets in the wet locker
  b: put the rain jackets in the wet locker i mean on the hook by the hatch
  same: false
  kind: different_receptacle
  style: spoken
  receptacles:
  - hook by the hatch
  - wet locker
  - v-berth
- a: um put the ukulele in the ukulele case
  b: put the ukulele in the ukulele case actually on the wall hanger
  same: false
  kind: different_receptacle
  style: spoken
  receptacles:
  - wall hanger
  - ukulele case
  - piano bench
- a: uh the sheet music goes on the second shelf
  b: uh the sheet music goes on the second shelf sorry the third shelf
  same: false
  kind: different_receptacle
  style: spoken
  receptacles:
  - first shelf
  - second shelf
  - third shelf
- a: so the flour sacks go in bin two
  b: so the flour sacks go in bin three
  same: false
  kind: different_receptacle
  style: spoken
  receptacles:
  - bin one
  - bin two
  - bin three
- a: um leave the violin on the piano
  b: um don't leave the violin on the piano
  same: false
  kind: negation
  style: spoken
  receptacles:
  - piano
  - violin case
  - music stand
- a: the cooler goes in the back hatch
  b: the cooler uh never goes in the back hatch it leaks
  same: false
  kind: negation
  style: spoken
  receptacles:
  - back hatch
  - cupboard over the sink
  - roof box
- a: put the mixing bowls on the the prep table
  b: put the mixing bowls anywhere but the the prep table
  same: false
  kind: negation
  style: spoken
  receptacles:
  - prep table
  - dish rack
  - shelf over the oven
- a: put the metronome on the piano and the tuning fork in the case pocket
  b: put the tuning fork on the piano and the metronome in the the case pocket
  same: false
  kind: swapped_roles
  style: spoken
  receptacles:
  - piano
  - case pocket
  - music stand
- a: the camp chairs go in the back hatch and then the kettle goes in the cupboard over the sink
  b: the kettle goes in the back hatch and then the camp chairs go in the cupboard over the sink
  same: false
  kind: swapped_roles
  style: spoken
  receptacles:
  - back hatch
  - cupboard over the sink
  - roof box
- a: put the oars on the rack by the the stern
  b: put the fenders on the rack by the the stern
  same: false
  kind: different_object
  style: spoken
  receptacles:
  - stern rack
  - cockpit locker
  - v-berth
- a: put the thimbles uh no wait the bobbins in the sewing box
  b: put the thimbles in the sewing box
  same: false
  kind: different_object
  style: spoken
  receptacles:
  - sewing box
  - spool rack
  - cutting table
- a: put the fairy lights in the big tote
  b: put the fairy lights in the big tote and and the wreath goes on the attic hook
  same: false
  kind: added_detail
  style: spoken
  receptacles:
  - big tote
  - attic hook
  - cedar trunk
- a: the hamper goes in the closet
  b: the hamper goes in the closet um but the clean towels go on the towel bar
  same: false
  kind: added_detail
  style: spoken
  receptacles:
  - closet
  - towel bar
  - desk
- a: put the guitar picks in the tin on the amp
  b: uh what time does the the library close tonight
  same: false
  kind: unrelated
  style: spoken
  receptacles:
  - tin on the amp
  - guitar case
  - music stand
- a: pls put my sweatpants in the bottom drawer
  b: pls put my joggers in the bottom drawer
  same: true
  kind: synonym
  style: chat
  receptacles:
  - bottom drawer
  - top drawer
  - closet
- a: the tea towels go on the oven handle pls
  b: the dish towels go on the oven handle pls
  same: true
  kind: synonym
  style: chat
  receptacles:
  - oven handle
  - linen drawer
  - apron hook
- a: throw blanket on the couch pls 🛋️
  b: throw blanket on the sofa pls 🛋️
  same: true
  kind: synonym
  style: chat
  receptacles:
  - sofa
  - storage ottoman
  - bookshelf
- a: croissants top rack baguettes bottom rack muffins tray 2
  b: muffins tray 2 baguettes bottom rack croissants top rack
  same: true
  kind: word_order
  style: chat
  receptacles:
  - top rack
  - bottom rack
  - tray 1
  - tray 2
- a: ropes in the cockpit locker n the flares in the grab bag pls
  b: pls flares in the grab bag, ropes in the cockpit locker
  same: true
  kind: word_order
  style: chat
  receptacles:
  - cockpit locker
  - grab bag
  - chart table
- a: laptop on the desk, shower stuff in the caddy, dirty clothes in the hamper thx
  b: dirty clothes in the hamper, laptop on the desk n shower stuff in the caddy thx
  same: true
  kind: word_order
  style: chat
  receptacles:
  - desk
  - shower caddy
  - hamper
- a: can u put the fabric bolts on the tall shelf
  b: fabric bolts belong on the tall shelf btw
  same: true
  kind: paraphrase
  style: chat
  receptacles:
  - tall shelf
  - cutting table
  - sewing box
- a: pls stash the old yearbooks in the cedar trunk
  b: old yearbooks → cedar trunk, thats where they live
  same: true
  kind: paraphrase
  style: chat
  receptacles:
  - big tote
  - cedar trunk
  - attic shelf
- a: the bird seed goes in the metal can pls
  b: bird seed lives in the metal can, right?
  same: true
  kind: paraphrase
  style: chat
  receptacles:
  - metal can
  - balcony table
  - planter box
- a: Put the cake boxes on the top shelf.
  b: omg the wedding order is DONE 🎂🎉 i could cry lol. can u put the cake boxes on the top shelf? gonna go lie down
    for like a week
  same: true
  kind: filler
  style: chat
  receptacles:
  - top shelf
  - flour bin
  - prep table
- a: Put the capo in the guitar case.
  b: hey!! band practice went rly well btw, we finally nailed the bridge 🎸 anyway capo in the guitar case pls, thx
    u r the best
  same: true
  kind: filler
  style: chat
  receptacles:
  - tin on the amp
  - guitar case
  - music stand
- a: Put the dish soap in the sink cupboard.
  b: ugh we hit a pothole n everything fell out of the cupboards 😭 dish soap in the sink cupboard pls lol
  same: true
  kind: filler
  style: chat
  receptacles:
  - sink cupboard
  - overhead cabinet
  - drawer
- a: Put the sewing patterns in drawer 2.
  b: sewing patterns in drawr 2 pls thx
  same: true
  kind: restatement
  style: chat
  receptacles:
  - drawer 1
  - drawer 2
  - drawer 3
- a: Put the bike lock in the roof box.
  b: bike lock in the back hatch pls *roof box sry
  same: true
  kind: restatement
  style: chat
  receptacles:
  - roof box
  - back hatch
  - bike rack
- a: Could you please hang the wetsuits in the shower?
  b: cud u hang the wetsuits in the showr pls
  same: true
  kind: restatement
  style: chat
  receptacles:
  - shower
  - cockpit locker
  - v-berth
- a: bike lock in the back hatch pls
  b: bike lock in the back hatch pls *roof box sry
  same: false
  kind: different_receptacle
  style: chat
  receptacles:
  - roof box
  - back hatch
  - bike rack
- a: sewing patterns in drawr 2 pls thx
  b: sewing patterns in drawr 3 pls thx
  same: false
  kind: different_receptacle
  style: chat
  receptacles:
  - drawer 1
  - drawer 2
  - drawer 3
- a: lol my roommate ate my leftovers AGAIN 😤 anyway pls put the cereal on the shelf above the desk
  b: lol my roommate ate my leftovers AGAIN 😤 anyway pls put the cereal in the bin under the bed
  same: false
  kind: different_receptacle
  style: chat
  receptacles:
  - shelf above the desk
  - bin under the bed
  - mini fridge
- a: the piping bags go in the top drawer, right?
  b: the piping bags go in the bottom drawer, right?
  same: false
  kind: different_receptacle
  style: chat
  receptacles:
  - top drawer
  - bottom drawer
  - prep table
- a: u can put the plant pots on the railing
  b: u cant put the plant pots on the railing, theyll fall 😬
  same: false
  kind: negation
  style: chat
  receptacles:
  - railing
  - balcony floor
  - plant shelf
- a: pls put the amp on the window seat
  b: pls dont put the amp on the window seat, the sun wrecks it
  same: false
  kind: negation
  style: chat
  receptacles:
  - window seat
  - corner stand
  - closet
- a: the charts go on the chart table thx
  b: the charts go anywhere but the chart table thx, it gets wet
  same: false
  kind: negation
  style: chat
  receptacles:
  - chart table
  - cockpit locker
  - v-berth
- a: croissants top rack baguettes bottom rack
  b: baguettes top rack croissants bottom rack
  same: false
  kind: swapped_roles
  style: chat
  receptacles:
  - top rack
  - bottom rack
  - tray 1
  - tray 2
- a: ropes in the cockpit locker n the flares in the grab bag pls
  b: flares in the cockpit locker n the ropes in the grab bag pls
  same: false
  kind: swapped_roles
  style: chat
  receptacles:
  - cockpit locker
  - grab bag
  - chart table
- a: quilt batting in the cedar trunk, ornaments in the big tote
  b: ornaments in the cedar trunk, quilt batting in the big tote
  same: false
  kind: swapped_roles
  style: chat
  receptacles:
  - big tote
  - cedar trunk
  - attic shelf
- a: pls put the rosin in the violin case
  b: pls put the bow in the violin case
  same: false
  kind: different_object
  style: chat
  receptacles:
  - violin case
  - music stand
  - piano
- a: mugs on the hooks over the sink thx
  b: pans on the hooks over the sink thx
  same: false
  kind: different_object
  style: chat
  receptacles:
  - hooks over the sink
  - overhead cabinet
  - drawer
- a: cake boxes top shelf pls
  b: cake boxes top shelf pls, n the ribbon spools go in the bin by the door
  same: false
  kind: added_detail
  style: chat
  receptacles:
  - top shelf
  - bin by the door
  - prep table
- a: hoodies in the closet thx
  b: hoodies in the closet thx, but the gym stuff goes in the bag under the bed
  same: false
  kind: added_detail
  style: chat
  receptacles:
  - closet
  - bag under the bed
  - desk
- a: mugs on the hooks over the sink thx
  b: how far r we from the campsite lol
  same: false
  kind: unrelated
  style: chat
  receptacles:
  - hooks over the sink
  - overhead cabinet
  - drawer
- a: Put the dinghy pump in the cockpit locker.
  b: Put the dinghy inflator in the cockpit locker.
  same: true
  kind: synonym
  style: written
  receptacles:
  - cockpit locker
  - v-berth
  - chart table
- a: Would you mind putting the suitcases in the loft, please?
  b: Would you mind putting the suitcases in the attic, please?
  same: true
  kind: synonym
  style: polite
  receptacles:
  - attic
  - garage
  - hall closet
- a: Scissors in sewing basket.
  b: Shears in sewing basket.
  same: true
  kind: synonym
  style: terse
  receptacles:
  - sewing basket
  - cutting table
  - spool rack
- a: Put the proofing baskets on the shelf and the dough scraper in the drawer.
  b: Put the dough scraper in the drawer and the proofing baskets on the shelf.
  same: true
  kind: word_order
  style: written
  receptacles:
  - shelf
  - drawer
  - prep table
- a: Maps in door pocket, snacks in overhead locker.
  b: Snacks in overhead locker, maps in door pocket.
  same: true
  kind: word_order
  style: terse
  receptacles:
  - door pocket
  - overhead locker
  - glovebox
- a: Put the balcony cushions in the deck box.
  b: The balcony cushions should be kept in the deck box.
  same: true
  kind: paraphrase
  style: written
  receptacles:
  - deck box
  - balcony chair
  - storage bench
- a: Could you please put the drumsticks in the stick bag?
  b: I would appreciate it if the drumsticks went into the stick bag.
  same: true
  kind: paraphrase
  style: polite
  receptacles:
  - stick bag
  - drum throne
  - music stand
- a: Put the desk lamp on the windowsill.
  b: The desk lamp belongs on the windowsill.
  same: true
  kind: paraphrase
  style: written
  receptacles:
  - windowsill
  - desk
  - closet
- a: Put the rolling pin in the drawer.
  b: If it is not too much trouble, I would be grateful if you could put the rolling pin in the drawer. Thank you
    very much.
  same: true
  kind: filler
  style: polite
  receptacles:
  - drawer
  - flour bin
  - prep table
- a: Put the old lamps on the attic shelf.
  b: Please, whenever you get a moment, put the old lamps on the attic shelf.
  same: true
  kind: filler
  style: written
  receptacles:
  - big tote
  - cedar trunk
  - attic shelf
- a: Put the life jackets in the cockpit locker.
  b: Put the life jackets in the forward berth.
  same: false
  kind: different_receptacle
  style: written
  receptacles:
  - cockpit locker
  - forward berth
  - chart table
- a: Pincushion on cutting table.
  b: Pincushion in sewing basket.
  same: false
  kind: different_receptacle
  style: terse
  receptacles:
  - sewing basket
  - cutting table
  - spool rack
- a: Please put the metronome on the piano.
  b: Please do not put the metronome on the piano.
  same: false
  kind: negation
  style: polite
  receptacles:
  - piano
  - case pocket
  - music stand
- a: Keep the herb pots on the balcony table.
  b: The herb pots should not be kept on the balcony table.
  same: false
  kind: negation
  style: written
  receptacles:
  - balcony table
  - plant shelf
  - railing
- a: Put the proofing baskets on the shelf and the dough scraper in the drawer.
  b: Put the dough scraper on the shelf and the proofing baskets in the drawer.
  same: false
  kind: swapped_roles
  style: written
  receptacles:
  - shelf
  - drawer
  - prep table
- a: Maps in door pocket, snacks in overhead locker.
  b: Snacks in door pocket, maps in overhead locker.
  same: false
  kind: swapped_roles
  style: terse
  receptacles:
  - door pocket
  - overhead locker
  - glovebox
- a: Would you please put the extension cord in the deck box?
  b: Would you please put the watering can in the deck box?
  same: false
  kind: different_object
  style: polite
  receptacles:
  - deck box
  - balcony chair
  - storage bench
- a: Textbooks on shelf above desk.
  b: Notebooks on shelf above desk.
  same: false
  kind: different_object
  style: terse
  receptacles:
  - shelf above the desk
  - desk
  - bin under the bed
- a: Put the picture albums in the cedar trunk.
  b: Put the picture albums in the cedar trunk and the old letters in the shoebox on the attic shelf.
  same: false
  kind: added_detail
  style: written
  receptacles:
  - big tote
  - cedar trunk
  - attic shelf
- a: Could you please put the drumsticks in the stick bag?
  b: Could you please tell me tomorrow's weather forecast?
  same: false
  kind: unrelated
  style: polite
  receptacles:
  - stick bag
  - drum throne
  - music stand
