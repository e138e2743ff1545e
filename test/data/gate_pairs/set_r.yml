# Gate pair set R, held out (66 pairs: 22 written, 22 spoken, 22 chat), written 2026-12-15 by an
# evaluation-data helper session (worktree /work/setr at commit 178d202), written blind to the
# code: no Python under planner_pkg/ or test/ and no lexicon or word list
# (planner_pkg/core/language/lexicon.yaml or any other YAML under planner_pkg/ but the data files
# below) was read while writing it, nor any git diff, log or show. Read, and only these:
# docs/LANGUAGE.md, test/data/gate_pairs/README.md, the YAML sets test/data/gate_pairs/set_*.yml
# (set_q.yml and set_p.yml in full for the format; the others' room lines, receptacle lists and a
# search of their sentences for words to avoid), planner_pkg/data/semantic_pairs_dev.yml (same
# search), the dynamic YAML files test/data/dynamic_*.yml and planner_pkg/data/dynamic_dev.yml,
# and planner_pkg/data/tidybot/ (scenarios.yml, SOURCE.txt). No sentence here matches one of
# theirs. Written as heldout_r.yml (not set_r.yml, so the set test does not pick it up before
# floors are chosen).
# Renamed set_r.yml by the lead once its floors were added. While checking the layout of the
# evaluation's output the helper saw the first 40 characters of each line of its error list;
# nothing was changed after the run. A second run at d696861 (after three front-end changes
# read off the dev sets K-O, none off this set) gave 0.818 again.
# Style written (22 pairs, counted together in the figures below): plain written sentences
# (style: written, 9), formal politeness (style: polite, 6: "Could you please ...", "Would you
# mind ...", "I'd appreciate it if ...", "When you have a minute, and no rush at all, ...",
# "Would it be possible for you to ...", "May I ask you to ..."), clipped commands (style:
# terse, 7: "Lens caps in the lens cabinet.", "Travel mugs: mug tree. Oat syrup: syrup rack.",
# "Bedrolls out of the bedroll bin.").
# Style spoken (22 pairs): a speech recogniser's output: lower case, no punctuation, fillers
# ("um", "uh", "so", "like", "you know", "okay", "basically", "alright", "yeah"), repeated words
# ("in the the", "the the"), self-corrections where the later one counts ("in cubby two no wait
# cubby three", "on the kettle tray or rather on the grinder shelf", "... sorry no dont put it
# on ...", "except the broken one that goes in ..."), number words ("cubby one", "cubby two",
# "cubby three" for cubby 1-3), a reference back ("goes where the water conditioner goes").
# Style chat (22 pairs): typed messages: typos ("teh", "chargr", "beens"), abbreviations ("n",
# "u", "r", "pls", "plz", "thx", "ty", "k?", "sry", "btw", "lol", "ttyl", "4" for for),
# emoji, arrows ("->"), "+" lists, a tag question ("..., right?"), a "*puzzle shelf sry"
# correction, telegraphic lists without prepositions ("root tabs filter shelf, spare net gravel
# bucket"), greetings ("hey!", "heyyy", "ugh long day"), a long friendly message with one
# request among chit-chat (traffic, the neighbours' puppy).
# Rooms (new, no receptacle name used in sets A-Q, the dev pairs or the dynamic files):
# aquarium corner (tank stand, fish food tin, net hook, filter shelf, test kit box, gravel
# bucket), camping gear closet (tent shelf, stove crate, lantern hook, bedroll bin, cooler
# chest, rope drawer), photo studio (lens cabinet, tripod corner, backdrop rail, charger tray,
# film fridge, print rack), coffee nook (mug tree, bean canister, filter drawer, syrup rack,
# kettle tray, grinder shelf), fishing tackle room (tackle box, rod rack, bait cooler, reel
# drawer, wader peg, hook tin), board-game den (game cupboard, dice tray, puzzle shelf, cubby 1,
# cubby 2, cubby 3).
# Object synonyms (everyday alternatives): tent pegs / tent stakes, fishing rods / fishing
# poles, lens caps / lens covers, headlamp / head torch, penknife / pocket knife, coffee filters
# / filter papers, sd cards / memory cards, sweetener / sugar substitute, playing cards / deck
# of cards. Two of each style's three synonym pairs have a different_object twin with the same
# a; in spoken and chat one word_order pair has a swapped_roles twin (same a), in written none
# does.
# Restatement (same: true): a is a written request, b the spoken or chat form (written style: a
# plain, b polite or terse); the spoken "no wait" and the chat "*correction" restatements each
# have a different_receptacle twin whose a names the corrected-from receptacle.
# Counts per style (written, spoken and chat alike), same / not same:
#   synonym 3, word_order 2, paraphrase 2, filler 2, restatement 2 /
#   different_object 2, swapped_roles 2, negation 2, different_receptacle 2, added_detail 2,
#   unrelated 1  (11 same, 11 not same per style).
#   all: 33 same / 33 not same; synonym 9, word_order 6, paraphrase 6, filler 6, restatement 6,
#   different_object 6, swapped_roles 6, negation 6, different_receptacle 6, added_detail 6,
#   unrelated 3. All 66 pairs give the scene's receptacles.
# No pair is copied or lightly edited from the dev file (planner_pkg/data/semantic_pairs_dev.yml)
# or sets A-Q; nothing here is derived from TidyBot.
#
# First run at commit 178d202 (before any change made after it): 0.818 (by style: written 0.864
# (19/22: written 0.89, polite 0.83, terse 0.86), spoken 0.82 (18/22), chat 0.77 (17/22); by
# kind: synonym 0.22, restatement 0.67, paraphrase 0.67, filler 0.83, word_order 1.00,
# added_detail 1.00, different_object 1.00, different_receptacle 1.00, negation 1.00,
# swapped_roles 1.00, unrelated 1.00).
#   Run once, 2026-12-15, from the worktree /work/setr at 178d202, PYTHONPATH set to it:
#   PYTHONPATH=/work/setr /work/main/.venv/bin/python -m planner_pkg.evaluation.gate_eval \
#     --pairs test/data/gate_pairs/heldout_r.yml
#   It ran all 66 pairs, no crash (exit 0). gate 0.818 (54/66), cosine >= 0.95 baseline 0.485;
#   same->same 21, same->new 12, new->same 0, new->new 33. This is the honest estimate. The set
#   is frozen.
# Format: planner_pkg.core.data.load_pairs (same: true means b only rephrases a); each pair
# has a kind (what differs) and a style (how it is worded; see README.md).
- a: Put the tent pegs on the tent shelf.
  b: Put the tent stakes on the tent shelf.
  same: true
  kind: synonym
  style: written
  receptacles: &id001
  - tent shelf
  - stove crate
  - lantern hook
  - bedroll bin
  - cooler chest
  - rope drawer
- a: Put the tent pegs on the tent shelf.
  b: Put the guy ropes on the tent shelf.
  same: false
  kind: different_object
  style: written
  receptacles: *id001
- a: Could you please stand the fishing rods in the rod rack?
  b: Could you please stand the fishing poles in the rod rack?
  same: true
  kind: synonym
  style: polite
  receptacles: &id002
  - tackle box
  - rod rack
  - bait cooler
  - reel drawer
  - wader peg
  - hook tin
- a: Could you please stand the fishing rods in the rod rack?
  b: Could you please stand the landing nets in the rod rack?
  same: false
  kind: different_object
  style: polite
  receptacles: *id002
- a: Lens caps in the lens cabinet.
  b: Lens covers in the lens cabinet.
  same: true
  kind: synonym
  style: terse
  receptacles: &id003
  - lens cabinet
  - tripod corner
  - backdrop rail
  - charger tray
  - film fridge
  - print rack
- a: Put the air pump and the spare filter sponges on the filter shelf.
  b: Put the spare filter sponges and the air pump on the filter shelf.
  same: true
  kind: word_order
  style: written
  receptacles: &id004
  - tank stand
  - fish food tin
  - net hook
  - filter shelf
  - test kit box
  - gravel bucket
- a: Put the tripod in the tripod corner and the reflector on the backdrop rail.
  b: Put the reflector in the tripod corner and the tripod on the backdrop rail.
  same: false
  kind: swapped_roles
  style: written
  receptacles: *id003
- a: Dice in the dice tray, then sand timers in cubby 2.
  b: Sand timers in cubby 2, then dice in the dice tray.
  same: true
  kind: word_order
  style: terse
  receptacles: &id005
  - game cupboard
  - dice tray
  - puzzle shelf
  - cubby 1
  - cubby 2
  - cubby 3
- a: Milk frother on the kettle tray, cocoa tin on the grinder shelf.
  b: Cocoa tin on the kettle tray, milk frother on the grinder shelf.
  same: false
  kind: swapped_roles
  style: terse
  receptacles: &id006
  - mug tree
  - bean canister
  - filter drawer
  - syrup rack
  - kettle tray
  - grinder shelf
- a: The lanterns hang on the lantern hook.
  b: Hang the lanterns up on the lantern hook; that's where they're kept.
  same: true
  kind: paraphrase
  style: written
  receptacles: *id001
- a: Would you mind putting the fishing flies in the tackle box?
  b: I'd appreciate it if the fishing flies ended up in the tackle box.
  same: true
  kind: paraphrase
  style: polite
  receptacles: *id002
- a: Put the water test strips in the test kit box.
  b: Right, well, just put the water test strips in the test kit box, basically.
  same: true
  kind: filler
  style: written
  receptacles: *id004
- a: Please put the scorecards in cubby 3.
  b: When you have a minute, and no rush at all, please put the scorecards in cubby 3. Thank you ever
    so much.
  same: true
  kind: filler
  style: polite
  receptacles: *id005
- a: Please put the travel mugs on the mug tree and the oat syrup on the syrup rack.
  b: 'Travel mugs: mug tree. Oat syrup: syrup rack.'
  same: true
  kind: restatement
  style: terse
  receptacles: *id006
- a: Hang the backdrop clamps on the backdrop rail.
  b: Would it be possible for you to hang the backdrop clamps on the backdrop rail?
  same: true
  kind: restatement
  style: polite
  receptacles: *id003
- a: Put the aquarium heater on the tank stand.
  b: Never put the aquarium heater on the tank stand.
  same: false
  kind: negation
  style: written
  receptacles: *id004
- a: Bedrolls in the bedroll bin.
  b: Bedrolls out of the bedroll bin.
  same: false
  kind: negation
  style: terse
  receptacles: *id001
- a: Put the rolls of film in the film fridge.
  b: Put the rolls of film on the print rack.
  same: false
  kind: different_receptacle
  style: written
  receptacles: *id003
- a: Bean scoop in the bean canister.
  b: Bean scoop on the grinder shelf.
  same: false
  kind: different_receptacle
  style: terse
  receptacles: *id006
- a: May I ask you to put the fishing reels in the reel drawer?
  b: May I ask you to put the fishing reels in the reel drawer, and the spools of spare line with them?
  same: false
  kind: added_detail
  style: polite
  receptacles: *id002
- a: Board games in the game cupboard.
  b: Board games in the game cupboard; card games in cubby 1.
  same: false
  kind: added_detail
  style: terse
  receptacles: *id005
- a: Put the hand net on the net hook.
  b: Could you book the car in for a service next week?
  same: false
  kind: unrelated
  style: written
  receptacles: *id004
- a: um the headlamp goes on the lantern hook
  b: um the head torch goes on the lantern hook
  same: true
  kind: synonym
  style: spoken
  receptacles: *id001
- a: um the headlamp goes on the lantern hook
  b: um the bear spray goes on the lantern hook
  same: false
  kind: different_object
  style: spoken
  receptacles: *id001
- a: so put the penknife in the the tackle box
  b: so put the pocket knife in the the tackle box
  same: true
  kind: synonym
  style: spoken
  receptacles: *id002
- a: so put the penknife in the the tackle box
  b: so put the split shot weights in the the tackle box
  same: false
  kind: different_object
  style: spoken
  receptacles: *id002
- a: uh the coffee filters go in the filter drawer
  b: uh the filter papers go in the filter drawer
  same: true
  kind: synonym
  style: spoken
  receptacles: *id006
- a: the fish net and the algae scraper go on the net hook
  b: the algae scraper and the fish net go on the net hook
  same: true
  kind: word_order
  style: spoken
  receptacles: *id004
- a: put the light meter in the charger tray and the lens hood in the lens cabinet
  b: the lens hood goes in the lens cabinet and uh the light meter goes in the charger tray
  same: true
  kind: word_order
  style: spoken
  receptacles: *id003
- a: put the light meter in the charger tray and the lens hood in the lens cabinet
  b: put the light meter in the lens cabinet and the lens hood in the charger tray
  same: false
  kind: swapped_roles
  style: spoken
  receptacles: *id003
- a: uh the poker chips go in cubby one and the chess set goes in cubby two
  b: uh the chess set goes in cubby one and the poker chips go in cubby two
  same: false
  kind: swapped_roles
  style: spoken
  receptacles: *id005
- a: the moka pot lives on the kettle tray
  b: um keep the moka pot on the kettle tray thats its spot
  same: true
  kind: paraphrase
  style: spoken
  receptacles: *id006
- a: hang the waders on the wader peg
  b: so the waders uh you hang them up on the wader peg okay
  same: true
  kind: paraphrase
  style: spoken
  receptacles: *id002
- a: put the fish food in the fish food tin
  b: so um like you know put the fish food in the the fish food tin yeah
  same: true
  kind: filler
  style: spoken
  receptacles: *id004
- a: the tent poles go on the tent shelf
  b: okay so uh basically the tent poles go on the tent shelf alright
  same: true
  kind: filler
  style: spoken
  receptacles: *id001
- a: Put the card sleeves in cubby 3.
  b: put the card sleeves in cubby two no wait cubby three
  same: true
  kind: restatement
  style: spoken
  receptacles: *id005
- a: Put the card sleeves in cubby 2.
  b: put the card sleeves in cubby two no wait cubby three
  same: false
  kind: different_receptacle
  style: spoken
  receptacles: *id005
- a: Put the tank thermometer on the filter shelf, with the water conditioner.
  b: the tank thermometer goes where the water conditioner goes on the filter shelf
  same: true
  kind: restatement
  style: spoken
  receptacles: *id004
- a: the gas canisters go in the stove crate
  b: the gas canisters dont go in the stove crate
  same: false
  kind: negation
  style: spoken
  receptacles: *id001
- a: put the photo paper on the print rack
  b: put the photo paper on the print rack sorry no dont put it on the print rack
  same: false
  kind: negation
  style: spoken
  receptacles: *id003
- a: Put the tamper on the kettle tray.
  b: put the tamper on the kettle tray or rather on the grinder shelf
  same: false
  kind: different_receptacle
  style: spoken
  receptacles: *id006
- a: the fly boxes go in the tackle box
  b: the fly boxes go in the tackle box and uh the spare hooks go in there too
  same: false
  kind: added_detail
  style: spoken
  receptacles: *id002
- a: put the flash units in the lens cabinet
  b: put the flash units in the lens cabinet except the broken one that goes in the charger tray
  same: false
  kind: added_detail
  style: spoken
  receptacles: *id003
- a: put the meeples in the dice tray
  b: um can you like turn the the heating up a bit
  same: false
  kind: unrelated
  style: spoken
  receptacles: *id005
- a: sd cards in the chargr tray pls
  b: memory cards in the chargr tray pls
  same: true
  kind: synonym
  style: chat
  receptacles: *id003
- a: sd cards in the chargr tray pls
  b: usb cables in the chargr tray pls
  same: false
  kind: different_object
  style: chat
  receptacles: *id003
- a: can u put the sweetener on teh syrup rack? thx
  b: can u put the sugar substitute on teh syrup rack? thx
  same: true
  kind: synonym
  style: chat
  receptacles: *id006
- a: can u put the sweetener on teh syrup rack? thx
  b: can u put the cinnamon shaker on teh syrup rack? thx
  same: false
  kind: different_object
  style: chat
  receptacles: *id006
- a: playing cards -> cubby 1 ty 🃏
  b: deck of cards -> cubby 1 ty 🃏
  same: true
  kind: synonym
  style: chat
  receptacles: *id005
- a: marshmallows + firestarters in teh stove crate k?
  b: firestarters + marshmallows in teh stove crate k?
  same: true
  kind: word_order
  style: chat
  receptacles: *id001
- a: hey! floats in the reel drawer, sinkers in the tackle box 🎣
  b: hey! sinkers in the tackle box, floats in the reel drawer 🎣
  same: true
  kind: word_order
  style: chat
  receptacles: *id002
- a: hey! floats in the reel drawer, sinkers in the tackle box 🎣
  b: hey! sinkers in the reel drawer, floats in the tackle box 🎣
  same: false
  kind: swapped_roles
  style: chat
  receptacles: *id002
- a: root tabs filter shelf, spare net gravel bucket thx
  b: spare net filter shelf, root tabs gravel bucket thx
  same: false
  kind: swapped_roles
  style: chat
  receptacles: *id004
- a: the grinder brush belongs on the grinder shelf btw
  b: pls keep the grinder brush on the grinder shelf, thats its home
  same: true
  kind: paraphrase
  style: chat
  receptacles: *id006
- a: can u roll up the paper backdrops n hang them on the backdrop rail
  b: paper backdrops r stored rolled up on the backdrop rail, can u put them there
  same: true
  kind: paraphrase
  style: chat
  receptacles: *id003
- a: bungee cords in the rope drawer pls
  b: ugh long day 😩 lol anyway bungee cords in the rope drawer pls, ty ttyl
  same: true
  kind: filler
  style: chat
  receptacles: *id001
- a: tank light timer on the tank stand
  b: heyyy 👋 tank light timer on the tank stand whenever u can, thx a million!!
  same: true
  kind: filler
  style: chat
  receptacles: *id004
- a: Put the dice bags on the puzzle shelf.
  b: pls put the dice bags in the dice tray *puzzle shelf sry
  same: true
  kind: restatement
  style: chat
  receptacles: *id005
- a: Put the dice bags in the dice tray.
  b: pls put the dice bags in the dice tray *puzzle shelf sry
  same: false
  kind: different_receptacle
  style: chat
  receptacles: *id005
- a: Put the cool packs in the cooler chest.
  b: ahh finally home, traffic was a nightmare 🚗😤 anyway can u put the cool packs in the cooler chest?
    oh n i think the neighbours got a puppy, so cute 🐶
  same: true
  kind: restatement
  style: chat
  receptacles: *id001
- a: pls put the worms in the bait cooler
  b: pls dont put the worms in the bait cooler, theyll die 😬
  same: false
  kind: negation
  style: chat
  receptacles: *id002
- a: tripod bag -> tripod corner
  b: tripod bag shouldnt go in the tripod corner btw
  same: false
  kind: negation
  style: chat
  receptacles: *id003
- a: decaf beens in the bean canister ty
  b: decaf beens on the grinder shelf ty
  same: false
  kind: different_receptacle
  style: chat
  receptacles: *id006
- a: lens pens in the lens cabinet, right?
  b: lens pens in the lens cabinet, right? n the blower brush too 👍
  same: false
  kind: added_detail
  style: chat
  receptacles: *id003
- a: rod tubes on the rod rack plz
  b: rod tubes on the rod rack plz, but the cracked one on the wader peg
  same: false
  kind: added_detail
  style: chat
  receptacles: *id002
- a: puzzle mats on the puzzle shelf pls
  b: btw whats 4 dinner?? 🍕
  same: false
  kind: unrelated
  style: chat
  receptacles: *id005
