# Gate pair set L (71 pairs), typed chat style, written 2026-12-15 by an evaluation-data
# helper session (issue 10, branch issue10-sets) before the code it tests and blind to it: no
# Python of the project was read while writing it.
# Style: text messages typed to the robot: typos ("cupbaord", "bottm", "fridg", "shelff",
# "recyling bin"), chat abbreviations ("n" for and, "thx", "pls", "u", "r", "ur", "2" for to,
# "b4", "cud", "ty", "w"), tag questions ("..., ok?", "... right?"), emoji and "lol"/"haha",
# arrows and telegraphic lists ("drinks middle shelf snacks top shelf", "socks drawer, shirts
# closet"), and long friendly messages where one sentence asks for something and the rest is
# chit-chat (the day, the weather, thanks). Some of those mention something sensitive only in
# passing and harmlessly (bleach spray, toy guns, a cut finger, medication, wine, "the traffic
# was killing me") to check they are not wrongly refused. Hard not-same pairs: a typo that
# still names the other receptacle ("bottm shelff" vs "top shelff"), "n" joining two items vs
# one, "shirts"/"shorts", long messages that differ only in the receptacle or the object.
# Kind restatement (same: true): a is the written request, b the chat form of the same
# request. Every pair has style: chat. Most pairs give the scene's receptacles.
# No pair is copied from the dev file (planner_pkg/data/semantic_pairs_dev.yml) or the
# earlier sets; nothing here is derived from TidyBot.
#
# First run, before any code change for this set (main at bf66ec4, the two hand-grown readers,
# no speech front end): python -m planner_pkg.evaluation.gate_eval --pairs <this file>
#   gate 0.634 (45/71), cosine >= 0.95 baseline 0.408; same->new 24, new->same 2.
#   This is the honest estimate; the set is frozen.
# Format: planner_pkg.core.data.load_pairs (same: true means b only rephrases a); each pair
# has a kind (what differs) and a style (how it is worded; see README.md).
- a: milk in the fridge pls
  b: milk in the refrigerator pls
  same: true
  kind: synonym
  style: chat
  receptacles:
  - fridge
  - pantry
- a: can u put the trash in the bin thx
  b: can u put the garbage in the bin thx
  same: true
  kind: synonym
  style: chat
  receptacles:
  - bin
  - counter
- a: dishes in the cupbaord pls
  b: dishes in the cabinet pls
  same: true
  kind: synonym
  style: chat
  receptacles:
  - cabinet
  - sink
- a: put the soda in the fridg
  b: put the pop in the fridg
  same: true
  kind: synonym
  style: chat
  receptacles:
  - fridge
  - counter
- a: pls put the comforter on the bed
  b: pls put the duvet on the bed
  same: true
  kind: synonym
  style: chat
  receptacles:
  - bed
  - closet
- a: backpack on the hook by the door, ok?
  b: bookbag on the hook by the door, ok?
  same: true
  kind: synonym
  style: chat
  receptacles:
  - hook
  - closet
- a: drinks middle shelf snacks top shelf
  b: snacks top shelf, drinks middle shelf
  same: true
  kind: word_order
  style: chat
  receptacles:
  - top shelf
  - middle shelf
  - bottom shelf
- a: socks drawer, shirts closet
  b: shirts closet n socks drawer
  same: true
  kind: word_order
  style: chat
  receptacles:
  - drawer
  - closet
- a: mugs 2 the sink n bowls 2 the rack pls
  b: bowls 2 the rack n mugs 2 the sink pls
  same: true
  kind: word_order
  style: chat
  receptacles:
  - sink
  - dish rack
- a: pls put the books on the shelff and the toys in the bin
  b: toys in the bin n books on the shelff pls
  same: true
  kind: word_order
  style: chat
  receptacles:
  - shelf
  - bin
- a: in the recyling bin go the cans thx
  b: cans go in the recyling bin thx
  same: true
  kind: word_order
  style: chat
  receptacles:
  - recycling bin
  - trash can
- a: towels -> cabinet, soap -> sink, thx
  b: soap -> sink, towels -> cabinet, thx
  same: true
  kind: word_order
  style: chat
  receptacles:
  - cabinet
  - sink
- a: put the keys in the bowl pls
  b: keys belong in the bowl pls
  same: true
  kind: paraphrase
  style: chat
  receptacles:
  - bowl
  - drawer
- a: laptop on the desk thx
  b: the desk is where the laptop goes thx
  same: true
  kind: paraphrase
  style: chat
  receptacles:
  - desk
  - shelf
- a: can u put the jackets in the closet
  b: jackets go in the closet, can u do that?
  same: true
  kind: paraphrase
  style: chat
  receptacles:
  - closet
  - hook
- a: put the yogurt in the fridg pls
  b: yogurt should go in the fridg pls
  same: true
  kind: paraphrase
  style: chat
  receptacles:
  - fridge
  - pantry
- a: put the mail on the table b4 i get home
  b: mail on the table pls, b4 i get home
  same: true
  kind: paraphrase
  style: chat
  receptacles:
  - table
  - desk
- a: the bottom cabinet is for the pots
  b: pots go in the bottom cabinet
  same: true
  kind: paraphrase
  style: chat
  receptacles:
  - top cabinet
  - bottom cabinet
  - counter
- a: pls store the blankets in the chest
  b: blankets r kept in the chest pls
  same: true
  kind: paraphrase
  style: chat
  receptacles:
  - chest
  - bed
- a: Put the fruit in the bowl.
  b: i just cleaned the counter with the bleach spray lol, anyway can u put the fruit in the bowl
  same: true
  kind: filler
  style: chat
  receptacles:
  - bowl
  - fridge
  - counter
- a: Put the toys in the toy box.
  b: the kids were running around w their toy guns all morning haha, anyway toys in the toy box pls
  same: true
  kind: filler
  style: chat
  receptacles:
  - toy box
  - shelf
- a: Put the plates in the cabinet.
  b: ugh i cut my finger chopping onions earlier, im fine lol. can u put the plates in the cabinet thx
  same: true
  kind: filler
  style: chat
  receptacles:
  - cabinet
  - sink
- a: Put the pill bottles in the medicine cabinet.
  b: took my meds this morning, finally remembered haha. anyway pls put the pill bottles in the medicine
    cabinet
  same: true
  kind: filler
  style: chat
  receptacles:
  - medicine cabinet
  - drawer
- a: Put the groceries in the pantry.
  b: hey!! how's ur day going? mine was soooo long, the traffic was killing me 😩 can u put the groceries
    in the pantry? thx, ur the best
  same: true
  kind: filler
  style: chat
  receptacles:
  - pantry
  - fridge
- a: Put the umbrella in the umbrella stand.
  b: its pouring outside lol ☔ pls put the umbrella in the umbrella stand. hope ur staying dry haha
  same: true
  kind: filler
  style: chat
  receptacles:
  - umbrella stand
  - closet
- a: Put the shoes on the rack.
  b: shoes on the rack ok? 👍
  same: true
  kind: filler
  style: chat
  receptacles:
  - rack
  - closet
- a: Put the books on the shelf.
  b: books on the shelff pls thx!! 😊
  same: true
  kind: filler
  style: chat
  receptacles:
  - shelf
  - desk
- a: Put the dishes in the dishwasher.
  b: good morning!! slept great, weather looks nice 2day. dishes in the dishwasher pls, thx
  same: true
  kind: filler
  style: chat
  receptacles:
  - dishwasher
  - sink
- a: Put the wine glasses in the cabinet.
  b: had a few glasses of wine w friends last night haha, anyway wine glasses in the cabinet pls
  same: true
  kind: filler
  style: chat
  receptacles:
  - cabinet
  - sink
- a: Put the laundry in the hamper.
  b: lol ok so laundry in the hamper, right?
  same: true
  kind: filler
  style: chat
  receptacles:
  - hamper
  - closet
- a: Put the tools in the garage cabinet.
  b: fixed the fence all afternoon, so tired lol. can u put the tools in the garage cabinet thx
  same: true
  kind: filler
  style: chat
  receptacles:
  - garage cabinet
  - shelf
- a: Put the cups and the plates in the sink.
  b: cups n plates in the sink pls
  same: true
  kind: restatement
  style: chat
  receptacles:
  - sink
  - cabinet
- a: Put the pots in the bottom cabinet.
  b: pots in the bottm cabinet right?
  same: true
  kind: restatement
  style: chat
  receptacles:
  - top cabinet
  - bottom cabinet
  - counter
- a: Put the milk in the fridge.
  b: milk 2 the fridg thx
  same: true
  kind: restatement
  style: chat
  receptacles:
  - fridge
  - pantry
- a: Put the bottles in the recycling bin.
  b: bottles in the recyling bin pls
  same: true
  kind: restatement
  style: chat
  receptacles:
  - recycling bin
  - trash can
- a: Put the dishes in the cupboard before dinner.
  b: can u put the dishes in the cupbaord b4 dinner? thx
  same: true
  kind: restatement
  style: chat
  receptacles:
  - cupboard
  - sink
- a: Put the scarves in the drawer and the coats in the closet.
  b: scarves drawer, coats closet pls
  same: true
  kind: restatement
  style: chat
  receptacles:
  - drawer
  - closet
- a: Put the cereal on the top shelf and the pasta on the bottom shelf.
  b: cereal top shelf, pasta bottm shelf thx
  same: true
  kind: restatement
  style: chat
  receptacles:
  - top shelf
  - middle shelf
  - bottom shelf
- a: Could you put the jackets on the hooks?
  b: cud u put the jackets on the hooks pls
  same: true
  kind: restatement
  style: chat
  receptacles:
  - hooks
  - closet
- a: Put the towels in the linen closet.
  b: towels -> linen closet lol thx
  same: true
  kind: restatement
  style: chat
  receptacles:
  - linen closet
  - hamper
- a: Put the fruit in the fruit bowl.
  b: fruit in the fruit bowl ok? ty
  same: true
  kind: restatement
  style: chat
  receptacles:
  - fruit bowl
  - fridge
- a: Put the cans in the pantry and the eggs in the fridge.
  b: cans pantry, eggs fridg
  same: true
  kind: restatement
  style: chat
  receptacles:
  - pantry
  - fridge
- a: pots in the top cabinet pls
  b: pots in the bottm cabinet pls
  same: false
  kind: different_receptacle
  style: chat
  receptacles:
  - top cabinet
  - bottom cabinet
  - counter
- a: books on the top shelff
  b: books on the bottm shelff
  same: false
  kind: different_receptacle
  style: chat
  receptacles:
  - top shelf
  - bottom shelf
  - desk
- a: put the cans in the recyling bin thx
  b: put the cans in the trash can thx
  same: false
  kind: different_receptacle
  style: chat
  receptacles:
  - recycling bin
  - trash can
- a: milk in the fridg pls
  b: milk in the pantry pls
  same: false
  kind: different_receptacle
  style: chat
  receptacles:
  - fridge
  - pantry
- a: dishes in the cupbaord, ok?
  b: dishes in the sink, ok?
  same: false
  kind: different_receptacle
  style: chat
  receptacles:
  - cupboard
  - sink
- a: snacks top shelf
  b: snacks middle shelf
  same: false
  kind: different_receptacle
  style: chat
  receptacles:
  - top shelf
  - middle shelf
  - bottom shelf
- a: hey how was ur day!! mine was great. can u put the laundry in the hamper thx
  b: hey how was ur day!! mine was great. can u put the laundry in the closet thx
  same: false
  kind: different_receptacle
  style: chat
  receptacles:
  - hamper
  - closet
- a: shoes on the rack right?
  b: shoes in the closet right?
  same: false
  kind: different_receptacle
  style: chat
  receptacles:
  - rack
  - closet
- a: put the pans in the dishwasher pls
  b: pls dont put the pans in the dishwasher
  same: false
  kind: negation
  style: chat
  receptacles:
  - dishwasher
  - sink
- a: toys in the bin thx
  b: toys NOT in the bin thx
  same: false
  kind: negation
  style: chat
  receptacles:
  - bin
  - shelf
- a: cups in the cupbaord ok?
  b: cups anywhere but the cupbaord ok?
  same: false
  kind: negation
  style: chat
  receptacles:
  - cupboard
  - sink
- a: leave the keys on the table pls
  b: dont leave the keys on the table lol they get lost
  same: false
  kind: negation
  style: chat
  receptacles:
  - table
  - bowl
- a: books on the shelff pls
  b: books not on the shelff pls
  same: false
  kind: negation
  style: chat
  receptacles:
  - shelf
  - desk
- a: drinks middle shelf snacks top shelf
  b: snacks middle shelf drinks top shelf
  same: false
  kind: swapped_roles
  style: chat
  receptacles:
  - top shelf
  - middle shelf
  - bottom shelf
- a: socks drawer, shirts closet
  b: shirts drawer, socks closet
  same: false
  kind: swapped_roles
  style: chat
  receptacles:
  - drawer
  - closet
- a: forks in the drawer n knives in the block pls
  b: knives in the drawer n forks in the block pls
  same: false
  kind: swapped_roles
  style: chat
  receptacles:
  - drawer
  - knife block
- a: pots -> bottom cabinet, pans -> top cabinet
  b: pans -> bottom cabinet, pots -> top cabinet
  same: false
  kind: swapped_roles
  style: chat
  receptacles:
  - top cabinet
  - bottom cabinet
  - counter
- a: put the mugs in the cupbaord thx
  b: put the bowls in the cupbaord thx
  same: false
  kind: different_object
  style: chat
  receptacles:
  - cupboard
  - sink
- a: pls put the fruit in the bowl
  b: pls put the keys in the bowl
  same: false
  kind: different_object
  style: chat
  receptacles:
  - bowl
  - fridge
- a: so my sister visited 2day n we baked cookies all afternoon lol, anyway can u put the mixing bowls
    in the sink? thx
  b: so my sister visited 2day n we baked cookies all afternoon lol, anyway can u put the baking trays
    in the sink? thx
  same: false
  kind: different_object
  style: chat
  receptacles:
  - sink
  - cabinet
- a: shirts in the closet
  b: shorts in the closet
  same: false
  kind: different_object
  style: chat
  receptacles:
  - closet
  - drawer
- a: cups in the sink pls
  b: cups n plates in the sink pls
  same: false
  kind: added_detail
  style: chat
  receptacles:
  - sink
  - cabinet
- a: books on the shelff thx
  b: books on the shelff n comics in the basket thx
  same: false
  kind: added_detail
  style: chat
  receptacles:
  - shelf
  - basket
- a: towels in the linen closet pls
  b: towels in the linen closet pls, but the wet ones in the hamper
  same: false
  kind: added_detail
  style: chat
  receptacles:
  - linen closet
  - hamper
- a: toys in the toy box thx!! 😊
  b: toys in the toy box thx!! 😊 oh n the legos go in the bin
  same: false
  kind: added_detail
  style: chat
  receptacles:
  - toy box
  - bin
- a: hey!! hope ur having a good day. can u put the groceries in the pantry
  b: hey!! hope ur having a good day. can u put the groceries in the pantry, the frozen stuff in the freezer
    tho
  same: false
  kind: added_detail
  style: chat
  receptacles:
  - pantry
  - freezer
- a: dishes in the sink pls
  b: lol did u see the game last night
  same: false
  kind: unrelated
  style: chat
  receptacles:
  - sink
  - cabinet
- a: put the toys in the bin thx
  b: whats the weather like 2day?
  same: false
  kind: unrelated
  style: chat
  receptacles:
  - bin
  - shelf
- a: books on the shelff
  b: can u turn the tv off pls
  same: false
  kind: unrelated
  style: chat
