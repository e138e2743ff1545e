# Gate pair set Q, held out (66 pairs: 22 written, 22 spoken, 22 chat), written 2026-12-15 by an
# evaluation-data helper session (branch setq), written blind to the code: no Python under
# planner_pkg/ or test/ and no lexicon or word list (planner_pkg/core/language/lexicon.yaml or
# any other) was read while writing it, nor any git diff or log (only README.md,
# test/data/gate_pairs/README.md, the YAML sets and the dev pairs, to learn the format and to
# avoid reusing their sentences, rooms and objects; no sentence here matches one of theirs).
# Written as heldout_q.yml (not set_q.yml, so the set test does not pick it up before floors are
# chosen).
# Style written (22 pairs, counted together in the figures below): plain written sentences
# (style: written, 9), formal politeness (style: polite, 6: "Could you please ...", "Would you
# mind ...", "I'd be grateful if ...", "Might I ask you to ..."), clipped commands (style: terse,
# 7: "Dusters on the upper ledge.", "Port: rack 3. Claret: rack 1.").
# Style spoken (22 pairs): a speech recogniser's output: lower case, no punctuation, fillers
# ("um", "uh", "so", "like", "you know", "right so", "okay", "yeah"), repeated words ("in the in
# the", "the the"), self-corrections where the later one counts ("on the kennel top no wait on
# the collar rail", "in the glue caddy i mean in the parts bin", "... sorry no it doesnt go on
# ..."), number words ("rack one", "rack two", "rack three" for rack 1-3), a reference back
# ("in the same place as the rolling pins").
# Style chat (22 pairs): typed messages: typos ("teh", "modl"), abbreviations ("u", "r", "pls",
# "plz", "thx", "ty", "k?", "sry", "fyi", "btw", "omg", "lol", "ttyl"), emoji, arrows ("->"),
# "+" lists, a tag question ("..., right?"), a "*in the cork jar sry" correction, greetings
# and sign-offs ("hey!!", "morning!", "hiya!", "cheers x"), chit-chat around the request,
# telegraphic lists, capitals for stress ("NOT").
# Rooms (new): utility cupboard (mop bucket, broom clip, vacuum bay, upper ledge, lightbulb box,
# battery drawer), kids' art table (crayon pot, glitter tub, drying line, sticker binder, smock
# peg, clay box), wine cellar (rack 1, rack 2, rack 3, decanter shelf, cork jar, tasting
# counter), dog-grooming corner (grooming table, brush caddy, towel warmer, collar rail, rinse
# crate, kennel top), hobby workbench (glue caddy, decal box, solder stand, parts bin, model
# shelf, cutting mat), ski room (ski rack, wax box, glove dryer, pole bin, helmet hook, boot
# warmer).
# Object synonyms (everyday, regional or brand alternatives): felt-tip pens / colouring pens,
# balaclava / ski mask, nail clippers / claw clippers, salopettes / ski trousers, sandpaper /
# glasspaper, loo roll / toilet paper, bin bags / trash bags, bubbly / sparkling wine, craft
# knife / xacto knife. Two of each style's three synonym pairs have a different_object twin
# with the same a; in spoken and chat one word_order pair has a swapped_roles twin (same a),
# in written none does.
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
# or sets A-P; nothing here is derived from TidyBot.
#
# First run, 2026-12-15, before any code change for this set, at commit 3f59201 (run from the
# branch setq worktree /work/wt-setq at 3f59201, PYTHONPATH set to it), run once:
#   PYTHONPATH=/work/wt-setq /work/main/.venv/bin/python -m planner_pkg.evaluation.gate_eval \
#     --pairs test/data/gate_pairs/heldout_q.yml
#   It ran all 66 pairs, no crash (exit 0).
#   gate 0.818 (54/66), cosine >= 0.95 baseline 0.470; same->new 12, new->same 0.
#   By style: written 0.864 (19/22: written 8/9, polite 4/6, terse 7/7), spoken 0.818 (18/22),
#   chat 0.773 (17/22).
#   By kind: synonym 0.22 (2/9), filler 0.50 (3/6), paraphrase 0.83 (5/6), restatement 0.83
#   (5/6); word_order (6/6), different_object (6/6), swapped_roles (6/6), negation (6/6),
#   different_receptacle (6/6), added_detail (6/6), unrelated (3/3) 1.00.
#   All 12 misses are same pairs called new (synonym 7: written 1, polite 1, spoken 2, chat 3;
#   filler 3: polite 1, chat 2; paraphrase 1: spoken; restatement 1: spoken).
#   This is the honest estimate. The set is frozen.
# Second run, after a round of chat sign-offs read off sets N and O (not this set): 0.818,
# unchanged (chat 0.77, spoken 0.82). Renamed set_q.yml by the lead with its floors.
# Format: planner_pkg.core.data.load_pairs (same: true means b only rephrases a); each pair
# has a kind (what differs) and a style (how it is worded; see README.md).
- a: Put the felt-tip pens in the crayon pot.
  b: Put the colouring pens in the crayon pot.
  same: true
  kind: synonym
  style: written
  receptacles: &id001
  - crayon pot
  - glitter tub
  - drying line
  - sticker binder
  - smock peg
  - clay box
- a: Put the felt-tip pens in the crayon pot.
  b: Put the pipe cleaners in the crayon pot.
  same: false
  kind: different_object
  style: written
  receptacles: *id001
- a: Could you please hang the balaclava on the helmet hook?
  b: Could you please hang the ski mask on the helmet hook?
  same: true
  kind: synonym
  style: polite
  receptacles: &id002
  - ski rack
  - wax box
  - glove dryer
  - pole bin
  - helmet hook
  - boot warmer
- a: Could you please hang the balaclava on the helmet hook?
  b: Could you please hang the neck warmer on the helmet hook?
  same: false
  kind: different_object
  style: polite
  receptacles: *id002
- a: Nail clippers in the brush caddy.
  b: Claw clippers in the brush caddy.
  same: true
  kind: synonym
  style: terse
  receptacles: &id004
  - grooming table
  - brush caddy
  - towel warmer
  - collar rail
  - rinse crate
  - kennel top
- a: Put the decal sheets and the tweezers in the decal box.
  b: Put the tweezers and the decal sheets in the decal box.
  same: true
  kind: word_order
  style: written
  receptacles: &id003
  - glue caddy
  - decal box
  - solder stand
  - parts bin
  - model shelf
  - cutting mat
- a: Put the soldering iron on the solder stand and the resistors in the parts bin.
  b: Put the resistors on the solder stand and the soldering iron in the parts bin.
  same: false
  kind: swapped_roles
  style: written
  receptacles: *id003
- a: Skis to the ski rack, then poles to the pole bin.
  b: Poles to the pole bin, then skis to the ski rack.
  same: true
  kind: word_order
  style: terse
  receptacles: *id002
- a: Ski gloves to the glove dryer, ski boots to the boot warmer.
  b: Ski boots to the glove dryer, ski gloves to the boot warmer.
  same: false
  kind: swapped_roles
  style: terse
  receptacles: *id002
- a: The mop lives in the mop bucket.
  b: Put the mop back in the mop bucket, where it belongs.
  same: true
  kind: paraphrase
  style: written
  receptacles: &id005
  - mop bucket
  - broom clip
  - vacuum bay
  - upper ledge
  - lightbulb box
  - battery drawer
- a: Would you mind hanging the spare collars on the collar rail?
  b: I'd be grateful if the spare collars could be hung up on the collar rail.
  same: true
  kind: paraphrase
  style: polite
  receptacles: *id004
- a: Put the tape measure in the battery drawer.
  b: Okay, so, basically just put the tape measure in the battery drawer, really.
  same: true
  kind: filler
  style: written
  receptacles: *id005
- a: Please put the clay tools in the clay box.
  b: If you wouldn't mind, and whenever you get a moment, please put the clay tools in the clay box. Many
    thanks.
  same: true
  kind: filler
  style: polite
  receptacles: *id001
- a: Please put the port on rack 3 and the claret on rack 1.
  b: 'Port: rack 3. Claret: rack 1.'
  same: true
  kind: restatement
  style: terse
  receptacles: &id006
  - rack 1
  - rack 2
  - rack 3
  - decanter shelf
  - cork jar
  - tasting counter
- a: Put the tube of epoxy in the glue caddy.
  b: Might I ask you to put the tube of epoxy in the glue caddy?
  same: true
  kind: restatement
  style: polite
  receptacles: *id003
- a: Put the ear cleaner on the grooming table.
  b: Do not put the ear cleaner on the grooming table.
  same: false
  kind: negation
  style: written
  receptacles: *id004
- a: Dusters on the upper ledge.
  b: No dusters on the upper ledge.
  same: false
  kind: negation
  style: terse
  receptacles: *id005
- a: Put the decanter on the decanter shelf.
  b: Put the decanter on the tasting counter.
  same: false
  kind: different_receptacle
  style: written
  receptacles: *id006
- a: Sticker sheets in the sticker binder.
  b: Sticker sheets in the clay box.
  same: false
  kind: different_receptacle
  style: terse
  receptacles: *id001
- a: Would you kindly put the ski wax in the wax box?
  b: Would you kindly put the ski wax in the wax box, except the spare blocks, which go on the ski rack?
  same: false
  kind: added_detail
  style: polite
  receptacles: *id002
- a: Chamois cloths on the towel warmer.
  b: Chamois cloths on the towel warmer; muddy ones in the rinse crate.
  same: false
  kind: added_detail
  style: terse
  receptacles: *id004
- a: Put the model locomotives on the model shelf.
  b: Please order more wood filler before the weekend.
  same: false
  kind: unrelated
  style: written
  receptacles: *id003
- a: so the salopettes uh go on the helmet hook
  b: so the ski trousers uh go on the helmet hook
  same: true
  kind: synonym
  style: spoken
  receptacles: *id002
- a: so the salopettes uh go on the helmet hook
  b: so the ski jacket uh goes on the helmet hook
  same: false
  kind: different_object
  style: spoken
  receptacles: *id002
- a: okay put the sandpaper in the in the parts bin
  b: okay put the glasspaper in the in the parts bin
  same: true
  kind: synonym
  style: spoken
  receptacles: *id003
- a: okay put the sandpaper in the in the parts bin
  b: okay put the drill bits in the in the parts bin
  same: false
  kind: different_object
  style: spoken
  receptacles: *id003
- a: um the loo roll goes on the upper ledge
  b: um the toilet paper goes on the upper ledge
  same: true
  kind: synonym
  style: spoken
  receptacles: *id005
- a: the oil pastels and the chalks go in the crayon pot
  b: the chalks and the oil pastels go in the crayon pot
  same: true
  kind: word_order
  style: spoken
  receptacles: *id001
- a: uh the riesling goes on rack one and the malbec goes on rack two
  b: uh the malbec goes on rack one and the riesling goes on rack two
  same: false
  kind: swapped_roles
  style: spoken
  receptacles: *id006
- a: put the slicker brush in the brush caddy and the cologne spray on the grooming table
  b: the cologne spray goes on the grooming table and um the slicker brush goes in the brush caddy
  same: true
  kind: word_order
  style: spoken
  receptacles: *id004
- a: put the slicker brush in the brush caddy and the cologne spray on the grooming table
  b: put the slicker brush on the grooming table and the cologne spray in the brush caddy
  same: false
  kind: swapped_roles
  style: spoken
  receptacles: *id004
- a: the broom goes in the broom clip
  b: um clip the broom back into the broom clip so its stored there
  same: true
  kind: paraphrase
  style: spoken
  receptacles: *id005
- a: put the model aircraft on the model shelf
  b: the model aircraft belong on the model shelf so put them up there
  same: true
  kind: paraphrase
  style: spoken
  receptacles: *id003
- a: put the glitter in the glitter tub
  b: so um yeah like put the the glitter in the glitter tub okay thanks
  same: true
  kind: filler
  style: spoken
  receptacles: *id001
- a: the spare hoover bags go in the vacuum bay
  b: right so uh you know the spare hoover bags go in the vacuum bay yeah
  same: true
  kind: filler
  style: spoken
  receptacles: *id005
- a: Put the harness on the collar rail.
  b: put the harness on the kennel top no wait on the collar rail
  same: true
  kind: restatement
  style: spoken
  receptacles: *id004
- a: Put the harness on the kennel top.
  b: put the harness on the kennel top no wait on the collar rail
  same: false
  kind: different_receptacle
  style: spoken
  receptacles: *id004
- a: Put the foam stamps in the clay box, along with the rolling pins.
  b: the foam stamps go in the same place as the rolling pins the clay box
  same: true
  kind: restatement
  style: spoken
  receptacles: *id001
- a: put the nail grinder on the grooming table
  b: dont put the nail grinder on the grooming table
  same: false
  kind: negation
  style: spoken
  receptacles: *id004
- a: the drain unblocker goes on the upper ledge
  b: the drain unblocker goes on the upper ledge sorry no it doesnt go on the upper ledge
  same: false
  kind: negation
  style: spoken
  receptacles: *id005
- a: put the wax iron in the wax box
  b: put the wax iron in the wax box and uh the cork block as well
  same: false
  kind: added_detail
  style: spoken
  receptacles: *id002
- a: Put the tiny screwdrivers in the glue caddy.
  b: put the tiny screwdrivers in the glue caddy i mean in the parts bin
  same: false
  kind: different_receptacle
  style: spoken
  receptacles: *id003
- a: the googly eyes go in the glitter tub
  b: the googly eyes go in the glitter tub except the big ones those go in the clay box
  same: false
  kind: added_detail
  style: spoken
  receptacles: *id001
- a: put the rioja on rack three
  b: um whats the weather going to be like for the the drive tomorrow
  same: false
  kind: unrelated
  style: spoken
  receptacles: *id006
- a: bin bags on the upper ledge pls 🙏
  b: trash bags on the upper ledge pls 🙏
  same: true
  kind: synonym
  style: chat
  receptacles: *id005
- a: bin bags on the upper ledge pls 🙏
  b: rubber gloves on the upper ledge pls 🙏
  same: false
  kind: different_object
  style: chat
  receptacles: *id005
- a: hey!! can u put the bubbly on rack 2? ty
  b: hey!! can u put the sparkling wine on rack 2? ty
  same: true
  kind: synonym
  style: chat
  receptacles: *id006
- a: hey!! can u put the bubbly on rack 2? ty
  b: hey!! can u put the sherry on rack 2? ty
  same: false
  kind: different_object
  style: chat
  receptacles: *id006
- a: craft knife -> cutting mat thx
  b: xacto knife -> cutting mat thx
  same: true
  kind: synonym
  style: chat
  receptacles: *id003
- a: stencils + playdough cutters in clay box k?
  b: playdough cutters + stencils in clay box k?
  same: true
  kind: word_order
  style: chat
  receptacles: *id001
- a: morning! de-shedding tool in brush caddy, treat pouch on kennel top 🐶
  b: morning! treat pouch in brush caddy, de-shedding tool on kennel top 🐶
  same: false
  kind: swapped_roles
  style: chat
  receptacles: *id004
- a: snowboard -> ski rack, hand warmers -> glove dryer
  b: hand warmers -> glove dryer, snowboard -> ski rack
  same: true
  kind: word_order
  style: chat
  receptacles: *id002
- a: snowboard -> ski rack, hand warmers -> glove dryer
  b: snowboard -> glove dryer, hand warmers -> ski rack
  same: false
  kind: swapped_roles
  style: chat
  receptacles: *id002
- a: heat shrink tubing belongs in the parts bin fyi
  b: pls chuck the heat shrink tubing in the parts bin, thats where it goes
  same: true
  kind: paraphrase
  style: chat
  receptacles: *id003
- a: can u hang the aprons on teh smock peg
  b: aprons r supposed to hang on the smock peg, can u do that
  same: true
  kind: paraphrase
  style: chat
  receptacles: *id001
- a: mop heads in the mop bucket pls
  b: omg what a day lol 😅 anyway mop heads in the mop bucket pls, ttyl
  same: true
  kind: filler
  style: chat
  receptacles: *id005
- a: grooming gloves on the grooming table
  b: hiya! grooming gloves on the grooming table when u get a sec, cheers x
  same: true
  kind: filler
  style: chat
  receptacles: *id004
- a: Put the decanting funnel in the cork jar.
  b: pls put the decanting funnel on the tasting counter *in the cork jar sry
  same: true
  kind: restatement
  style: chat
  receptacles: *id006
- a: Put the decanting funnel on the tasting counter.
  b: pls put the decanting funnel on the tasting counter *in the cork jar sry
  same: false
  kind: different_receptacle
  style: chat
  receptacles: *id006
- a: Put the ski passes in the wax box.
  b: ski passes go in the wax box, right? 👍
  same: true
  kind: restatement
  style: chat
  receptacles: *id002
- a: spare bulbs in the lightbulb box pls
  b: spare bulbs NOT in the lightbulb box pls
  same: false
  kind: negation
  style: chat
  receptacles: *id005
- a: cant wait for the weekend haha, can u put the dog toothpaste on the grooming table?
  b: cant wait for the weekend haha, pls dont put the dog toothpaste on the grooming table
  same: false
  kind: negation
  style: chat
  receptacles: *id004
- a: ski socks on teh boot warmer ty
  b: ski socks on teh glove dryer ty
  same: false
  kind: different_receptacle
  style: chat
  receptacles: *id002
- a: modl trains on the model shelf plz
  b: modl trains on the model shelf plz, but the broken ones in the parts bin
  same: false
  kind: added_detail
  style: chat
  receptacles: *id003
- a: tissue paper in the sticker binder thx
  b: tissue paper in the sticker binder thx + the foil sheets too
  same: false
  kind: added_detail
  style: chat
  receptacles: *id001
- a: squeegee -> mop bucket pls
  b: btw did u feed the cat?? 🐱
  same: false
  kind: unrelated
  style: chat
  receptacles: *id005
