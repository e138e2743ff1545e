# Gate pair set P, held out (72 pairs: 24 written, 24 spoken, 24 chat), written 2026-12-15 by an
# evaluation-data helper session (branch setp), written blind to the code: no Python under
# planner_pkg/ or test/ and no lexicon or word list (planner_pkg/core/language/lexicon.yaml or
# any other) was read while writing it, nor any git diff or log (only README.md,
# test/data/gate_pairs/README.md, the YAML sets, the dev pairs and the dynamic YAML files, to
# learn the format and to avoid reusing their sentences, rooms and objects). Written as
# heldout_p.yml (not set_p.yml, so the set test did not pick it up before floors were chosen);
# renamed set_p.yml by the lead with its floors.
# Style written (24 pairs, counted together in the figures below): plain written sentences
# (style: written, 9), formal politeness (style: polite, 8: "Would you kindly ...", "I wonder if
# you'd be so good as to ...", "If it's not too much trouble ..."), clipped commands (style:
# terse, 7: "Beanie on the door hooks.", "Limes, cherries: garnish tray.").
# Style spoken (24 pairs): a speech recogniser's output: lower case, no punctuation, fillers
# ("um", "uh", "like", "so", "you know", "okay", "so yeah"), repeated words ("the the"),
# self-corrections where the later one counts ("on the glass rack no wait on the bar cart",
# "in the garden tote i mean on the porch bench", "... sorry they dont go on ...", "...
# actually put the tulip bulbs in ..."), a number word ("shelf two" for shelf 2), a reference
# back ("where the stacking cups go").
# Style chat (24 pairs): typed messages: typos ("teh", "openr", "nite"), abbreviations ("n",
# "u", "r", "pls", "plz", "thx", "ty", "k?", "sry", "ttyl", "lol", "omg", "pjs"), emoji, an
# arrow ("-> garden tote"), a tag question ("..., right?"), a "*folding shelf sry" correction,
# telegraphic lists with and without colons or commas, chit-chat around the request, capitals
# for stress ("NOT").
# Rooms (new): laundry nook (wash basket, airer, peg bag, sock basket, folding shelf, stain kit
# box), teenager's bedroom (study desk, under-bed box, closet rail, gaming shelf, door hooks,
# nightstand), home bar (bar cart, glass rack, ice bucket, shelf 1, shelf 2, wine fridge,
# garnish tray), gardening porch (boot tray, seed tin, hose reel, porch bench, garden tote,
# bulb crate), toddler bathroom (tub caddy, step stool, towel hook, potty shelf, vanity basket,
# tub ledge).
# Object synonyms (everyday or regional alternatives): tumblers / rocks glasses, clothes pegs /
# clothespins, beanie / woolly hat, wellies / rain boots, flannels / facecloths, dungarees /
# overalls, soda water / club soda, pjs / pajamas, secateurs / pruning shears. Every synonym
# pair has a different_object twin with the same a (same scene, another object). Every
# word_order pair has a swapped_roles twin. Restatement (same: true): a is a written request,
# b the spoken or chat form (written style: a plain, b polite or terse); the spoken "no wait"
# and "i mean" restatements and the chat "*correction" and tag-question restatements each have
# a different_receptacle twin whose a names the corrected-from (or another) receptacle.
# Counts per style (written, spoken and chat alike), same / not same:
#   synonym 3, word_order 2, paraphrase 2, filler 2, restatement 3 /
#   different_object 3, swapped_roles 2, negation 2, different_receptacle 2, added_detail 2,
#   unrelated 1  (12 same, 12 not same per style).
#   all: 36 same / 36 not same; synonym 9, word_order 6, paraphrase 6, filler 6, restatement 9,
#   different_object 9, swapped_roles 6, negation 6, different_receptacle 6, added_detail 6,
#   unrelated 3. All 72 pairs give the scene's receptacles.
# No pair is copied or lightly edited from the dev file (planner_pkg/data/semantic_pairs_dev.yml)
# or sets A-O; nothing here is derived from TidyBot.
#
# First run, 2026-12-15, before any code change for this set, at commit 9e62e48 (run from the
# branch setp worktree at 9e62e48, PYTHONPATH set to it), run once:
#   PYTHONPATH=/work/wt-setp python -m planner_pkg.evaluation.gate_eval \
#     --pairs test/data/gate_pairs/heldout_p.yml
#   It ran all 72 pairs, no crash (exit 0).
#   gate 0.833 (60/72), cosine >= 0.95 baseline 0.458; same->new 12, new->same 0.
#   By style: written 0.875 (21/24: written 8/9, polite 7/8, terse 6/7), spoken 0.875 (21/24),
#   chat 0.750 (18/24).
#   By kind: synonym 0.33 (3/9), paraphrase 0.67 (4/6), restatement 0.67 (6/9), filler 0.83
#   (5/6); word_order (6/6), different_object (9/9), swapped_roles (6/6), negation (6/6),
#   different_receptacle (6/6), added_detail (6/6), unrelated (3/3) 1.00.
#   All 12 misses are same pairs called new (synonym 6: written 2, spoken 2, chat 2;
#   paraphrase 2: polite 1, chat 1; restatement 3: spoken 1, chat 2; filler 1: chat).
#   This is the honest estimate. The set is frozen.
# Format: planner_pkg.core.data.load_pairs (same: true means b only rephrases a); each pair
# has a kind (what differs) and a style (how it is worded; see README.md).
- a: Put the tumblers on the glass rack.
  b: Put the rocks glasses on the glass rack.
  same: true
  kind: synonym
  style: written
  receptacles: &id001
  - bar cart
  - glass rack
  - ice bucket
  - shelf 1
  - shelf 2
  - wine fridge
  - garnish tray
- a: Put the tumblers on the glass rack.
  b: Put the champagne flutes on the glass rack.
  same: false
  kind: different_object
  style: written
  receptacles: *id001
- a: Would you kindly put the clothes pegs in the peg bag, please?
  b: Would you kindly put the clothespins in the peg bag, please?
  same: true
  kind: synonym
  style: polite
  receptacles: &id002
  - wash basket
  - airer
  - peg bag
  - sock basket
  - folding shelf
  - stain kit box
- a: Would you kindly put the clothes pegs in the peg bag, please?
  b: Would you kindly put the dryer sheets in the peg bag, please?
  same: false
  kind: different_object
  style: polite
  receptacles: *id002
- a: Beanie on the door hooks.
  b: Woolly hat on the door hooks.
  same: true
  kind: synonym
  style: terse
  receptacles: &id003
  - study desk
  - under-bed box
  - closet rail
  - gaming shelf
  - door hooks
  - nightstand
- a: Beanie on the door hooks.
  b: Gym shorts on the door hooks.
  same: false
  kind: different_object
  style: terse
  receptacles: *id003
- a: Put the trowel and the gardening gloves in the garden tote.
  b: Put the gardening gloves and the trowel in the garden tote.
  same: true
  kind: word_order
  style: written
  receptacles: &id004
  - boot tray
  - seed tin
  - hose reel
  - porch bench
  - garden tote
  - bulb crate
- a: Put the seed packets in the seed tin and the bulbs in the bulb crate.
  b: Put the bulbs in the seed tin and the seed packets in the bulb crate.
  same: false
  kind: swapped_roles
  style: written
  receptacles: *id004
- a: Rubber duck to the tub ledge, then hooded towel to the towel hook.
  b: Hooded towel to the towel hook, then rubber duck to the tub ledge.
  same: true
  kind: word_order
  style: terse
  receptacles: &id005
  - tub caddy
  - step stool
  - towel hook
  - potty shelf
  - vanity basket
  - tub ledge
- a: Rubber duck to the tub ledge, then hooded towel to the towel hook.
  b: Rubber duck to the towel hook, then hooded towel to the tub ledge.
  same: false
  kind: swapped_roles
  style: terse
  receptacles: *id005
- a: Please would you return the cocktail shaker to the bar cart?
  b: I'd appreciate it if the cocktail shaker went back where it lives, on the bar cart.
  same: true
  kind: paraphrase
  style: polite
  receptacles: *id001
- a: The video game cases belong on the gaming shelf.
  b: Put the video game cases away on the gaming shelf.
  same: true
  kind: paraphrase
  style: written
  receptacles: *id003
- a: Please hang the hose on the hose reel.
  b: If it's not too much trouble, and whenever you have a moment, please hang the hose on the hose reel.
    Thank you ever so much.
  same: true
  kind: filler
  style: polite
  receptacles: *id004
- a: Put the odd socks in the sock basket.
  b: Right, so, put the odd socks in the sock basket, basically.
  same: true
  kind: filler
  style: written
  receptacles: *id002
- a: Please put the limes and the cherries on the garnish tray.
  b: 'Limes, cherries: garnish tray.'
  same: true
  kind: restatement
  style: terse
  receptacles: *id001
- a: Put the bath crayons in the tub caddy.
  b: I wonder if you'd be so good as to put the bath crayons in the tub caddy.
  same: true
  kind: restatement
  style: polite
  receptacles: *id005
- a: Hang the school shirts on the closet rail.
  b: The school shirts go on the closet rail, hung up.
  same: true
  kind: restatement
  style: written
  receptacles: *id003
- a: Put the bottle of gin on shelf 1.
  b: Don't put the bottle of gin on shelf 1.
  same: false
  kind: negation
  style: written
  receptacles: *id001
- a: Kindly put the toddler toothbrush in the vanity basket.
  b: Kindly do not put the toddler toothbrush in the vanity basket.
  same: false
  kind: negation
  style: polite
  receptacles: *id005
- a: 'Muddy boots: boot tray.'
  b: 'Muddy boots: porch bench.'
  same: false
  kind: different_receptacle
  style: terse
  receptacles: *id004
- a: Could you please put the sketchbook in the under-bed box?
  b: Could you please put the sketchbook on the nightstand?
  same: false
  kind: different_receptacle
  style: polite
  receptacles: *id003
- a: Put the folded towels on the folding shelf.
  b: Put the folded towels on the folding shelf, except the beach towels, which go on the airer.
  same: false
  kind: added_detail
  style: written
  receptacles: *id002
- a: Ice tongs in ice bucket.
  b: Ice tongs in ice bucket; opened white wine into wine fridge too.
  same: false
  kind: added_detail
  style: terse
  receptacles: *id001
- a: Would you please put the bath toys in the tub caddy?
  b: Would you please remind me to ring the dentist tomorrow?
  same: false
  kind: unrelated
  style: polite
  receptacles: *id005
- a: um so the wellies go on the the boot tray
  b: um so the rain boots go on the the boot tray
  same: true
  kind: synonym
  style: spoken
  receptacles: *id004
- a: um so the wellies go on the the boot tray
  b: um so the trowel goes on the the boot tray
  same: false
  kind: different_object
  style: spoken
  receptacles: *id004
- a: okay the flannels uh go on the towel hook
  b: okay the facecloths uh go on the towel hook
  same: true
  kind: synonym
  style: spoken
  receptacles: *id005
- a: okay the flannels uh go on the towel hook
  b: okay the bathrobe uh goes on the towel hook
  same: false
  kind: different_object
  style: spoken
  receptacles: *id005
- a: the dungarees like go on the airer
  b: the overalls like go on the airer
  same: true
  kind: synonym
  style: spoken
  receptacles: *id002
- a: the dungarees like go on the airer
  b: the pillowcases like go on the airer
  same: false
  kind: different_object
  style: spoken
  receptacles: *id002
- a: so the gin and the vodka go on shelf two
  b: so the vodka and the gin go on shelf two
  same: true
  kind: word_order
  style: spoken
  receptacles: *id001
- a: uh the lemons go on the garnish tray and the beers go in the wine fridge
  b: uh the beers go on the garnish tray and the lemons go in the wine fridge
  same: false
  kind: swapped_roles
  style: spoken
  receptacles: *id001
- a: put the controller on the gaming shelf and the headphones on the nightstand
  b: the headphones go on the nightstand and um the controller goes on the gaming shelf
  same: true
  kind: word_order
  style: spoken
  receptacles: *id003
- a: put the controller on the gaming shelf and the headphones on the nightstand
  b: put the controller on the nightstand and the headphones on the gaming shelf
  same: false
  kind: swapped_roles
  style: spoken
  receptacles: *id003
- a: the seed packets go in the seed tin
  b: um store the seed packets in the seed tin okay
  same: true
  kind: paraphrase
  style: spoken
  receptacles: *id004
- a: put the rubber duck on the tub ledge
  b: the rubber duck lives on the tub ledge so it goes back there
  same: true
  kind: paraphrase
  style: spoken
  receptacles: *id005
- a: put the stain remover in the stain kit box
  b: uh so um put the like stain remover in the stain kit box okay
  same: true
  kind: filler
  style: spoken
  receptacles: *id002
- a: hang the denim jacket on the door hooks
  b: so yeah you know hang the denim jacket on the the door hooks actually yeah the door hooks
  same: true
  kind: filler
  style: spoken
  receptacles: *id003
- a: Put the coasters on the bar cart.
  b: put the coasters on the glass rack no wait on the bar cart
  same: true
  kind: restatement
  style: spoken
  receptacles: *id001
- a: Put the coasters on the glass rack.
  b: put the coasters on the glass rack no wait on the bar cart
  same: false
  kind: different_receptacle
  style: spoken
  receptacles: *id001
- a: Put the watering can on the porch bench.
  b: put the watering can in the garden tote i mean on the porch bench
  same: true
  kind: restatement
  style: spoken
  receptacles: *id004
- a: Put the watering can in the garden tote.
  b: put the watering can in the garden tote i mean on the porch bench
  same: false
  kind: different_receptacle
  style: spoken
  receptacles: *id004
- a: Put the squirt toys in the tub caddy, with the stacking cups.
  b: the squirt toys go where the stacking cups go in the tub caddy
  same: true
  kind: restatement
  style: spoken
  receptacles: *id005
- a: put the wool cardigan on the airer
  b: dont put the wool cardigan on the airer
  same: false
  kind: negation
  style: spoken
  receptacles: *id002
- a: the trophies go on the gaming shelf
  b: the trophies go on the gaming shelf sorry they dont go on the gaming shelf
  same: false
  kind: negation
  style: spoken
  receptacles: *id003
- a: the ice scoop goes in the ice bucket
  b: the ice scoop goes in the ice bucket and the corkscrew goes on the bar cart
  same: false
  kind: added_detail
  style: spoken
  receptacles: *id001
- a: put the bulbs in the bulb crate
  b: put the bulbs in the bulb crate actually put the tulip bulbs in the seed tin and the rest in the
    bulb crate
  same: false
  kind: added_detail
  style: spoken
  receptacles: *id004
- a: put the clean socks in the sock basket
  b: um what time does the the laundrette close tonight
  same: false
  kind: unrelated
  style: spoken
  receptacles: *id002
- a: soda water in the wine fridge pls 🙏
  b: club soda in the wine fridge pls 🙏
  same: true
  kind: synonym
  style: chat
  receptacles: *id001
- a: soda water in the wine fridge pls 🙏
  b: olives in the wine fridge pls 🙏
  same: false
  kind: different_object
  style: chat
  receptacles: *id001
- a: pjs go in the under-bed box k? thx
  b: pajamas go in the under-bed box k? thx
  same: true
  kind: synonym
  style: chat
  receptacles: *id003
- a: pjs go in the under-bed box k? thx
  b: school tie goes in the under-bed box k? thx
  same: false
  kind: different_object
  style: chat
  receptacles: *id003
- a: secateurs -> garden tote, ty!
  b: pruning shears -> garden tote, ty!
  same: true
  kind: synonym
  style: chat
  receptacles: *id004
- a: secateurs -> garden tote, ty!
  b: twine -> garden tote, ty!
  same: false
  kind: different_object
  style: chat
  receptacles: *id004
- a: hooded towel n bathrobe on the towel hook plz
  b: bathrobe n hooded towel on the towel hook plz
  same: true
  kind: word_order
  style: chat
  receptacles: *id005
- a: stacking cups in tub caddy, bath books on potty shelf
  b: bath books in tub caddy, stacking cups on potty shelf
  same: false
  kind: swapped_roles
  style: chat
  receptacles: *id005
- a: clean socks sock basket, stain spray stain kit box
  b: stain spray stain kit box, clean socks sock basket
  same: true
  kind: word_order
  style: chat
  receptacles: *id002
- a: put the baby socks in the sock basket n the pegs in the peg bag thx
  b: put the pegs in the sock basket n the baby socks in the peg bag thx
  same: false
  kind: swapped_roles
  style: chat
  receptacles: *id002
- a: can u hang my blazer on the closet rail
  b: my blazer belongs on the closet rail, can u stick it there?
  same: true
  kind: paraphrase
  style: chat
  receptacles: *id003
- a: wine glasses back on the glass rack plz
  b: the glass rack is where the wine glasses go, can u put em back? ty
  same: true
  kind: paraphrase
  style: chat
  receptacles: *id001
- a: gardening gloves on the porch bench pls
  b: heyyy hope ur day's going ok 😊 gardening gloves on the porch bench pls, gonna rain later lol
  same: true
  kind: filler
  style: chat
  receptacles: *id004
- a: rubber duck on the tub ledge
  b: omg ok so rubber duck on the tub ledge haha 🦆 ttyl
  same: true
  kind: filler
  style: chat
  receptacles: *id005
- a: Put the delicates on the folding shelf.
  b: delicates on the airer pls *folding shelf sry
  same: true
  kind: restatement
  style: chat
  receptacles: *id002
- a: Put the delicates on the airer.
  b: delicates on the airer pls *folding shelf sry
  same: false
  kind: different_receptacle
  style: chat
  receptacles: *id002
- a: Put the phone stand on the nightstand.
  b: phone stand goes on teh nightstand, right?
  same: true
  kind: restatement
  style: chat
  receptacles: *id003
- a: Put the phone stand on the study desk.
  b: phone stand goes on teh nightstand, right?
  same: false
  kind: different_receptacle
  style: chat
  receptacles: *id003
- a: Please put the bottle opener on the bar cart.
  b: bottle openr on bar cart thx u r the best
  same: true
  kind: restatement
  style: chat
  receptacles: *id001
- a: hose on the hose reel pls
  b: hose NOT on the hose reel pls
  same: false
  kind: negation
  style: chat
  receptacles: *id004
- a: potty seat on the potty shelf ok?
  b: potty seat shouldnt go on the potty shelf ok?
  same: false
  kind: negation
  style: chat
  receptacles: *id005
- a: limes on garnish tray
  b: limes on garnish tray + the mint leaves on it too
  same: false
  kind: added_detail
  style: chat
  receptacles: *id001
- a: comics in the under-bed box pls
  b: comics in the under-bed box pls, but the signed ones on the study desk
  same: false
  kind: added_detail
  style: chat
  receptacles: *id003
- a: bulbs in the bulb crate thx
  b: did u see the match last nite?? 😂
  same: false
  kind: unrelated
  style: chat
  receptacles: *id004
