# Gate pair set M (85 pairs: 43 spoken, 42 chat), written 2026-12-15 by an evaluation-data
# helper session (branch sets-m), written blind to the code by an evaluation-data helper: no
# Python under planner_pkg/ or test/ was read while writing it (only README.md, the YAML sets,
# the dev pairs and the dynamic YAML files, to avoid reusing their sentences).
# Style spoken (43 pairs): a speech recogniser's output: lower case, no punctuation, fillers
# ("um", "uh", "like", "so", "you know", "okay"), repeated words ("paper paper", "the the",
# "don't don't"), self-corrections of every shape where the later one counts ("drawer two no
# wait drawer three", "on the garage shelf i mean in the kitchen drawer", "the hutch sorry the
# sideboard", "the console or rather the mantel", "not the right cubby the left one", "on the
# windowsill actually in the potting shed", "the hammer i mean the wrench"), number words
# ("bin three", "crate three", "the second drawer", "the third crate"), references back
# ("where the umbrellas go", "same spot as the flip flops"), run-ons ("and then", "and also").
# Style chat (42 pairs): typed messages: typos ("drawr", "cupbord", "hangrs", "bottm",
# "dumbells", "lft"), abbreviations ("thx", "pls", "u", "n", "r", "k", "btw", "rn", "ty",
# "fyi", "fr", "cud", "rm", "2nite", "4"), emoji, tag questions ("..., right?", "... k?"),
# a "*correction" after a typed mistake, telegraphic lists with and without commas ("screws jar
# nails tin bolts bin 2", "pet food bottm cabinet, treats top 1"), and long friendly messages
# where one sentence asks for something and the rest is chit-chat.
# Rooms: garage and workshop, laundry room, nursery, bathroom, garden shed and patio, hallway
# and mudroom, home office, dining room, craft corner, pet corner, bedroom.
# Kind restatement (same: true): a is the written request (capitals, punctuation, digits), b
# the spoken or chat form. Hard not-same pairs mirror same pairs: each self-correction
# restatement has a different_receptacle twin against the corrected-from receptacle; word-order
# pairs have swapped_roles twins; a self-correction can change the object instead.
# Counts (same / not same): spoken synonym 4, word_order 4, paraphrase 4, filler 3,
# restatement 7 / different_receptacle 5, negation 4, swapped_roles 3, different_object 4,
# added_detail 3, unrelated 2; chat synonym 4, word_order 4, paraphrase 4, filler 4,
# restatement 5 / different_receptacle 5, negation 4, swapped_roles 3, different_object 4,
# added_detail 3, unrelated 2. 83 pairs give the scene's receptacles.
# No pair is copied or lightly edited from the dev file (planner_pkg/data/semantic_pairs_dev.yml)
# or sets A-L; nothing here is derived from TidyBot.
#
# First run, 2026-12-15, before any code change for this set (main at 0e6b248), run once:
#   python -m planner_pkg.evaluation.gate_eval --pairs test/data/gate_pairs/set_m.yml
#   gate 0.812 (69/85), cosine >= 0.95 baseline 0.494; same->new 15, new->same 1.
#   By style: spoken 0.84 (36/43), chat 0.79 (33/42).
#   By kind: restatement 0.42, synonym 0.62, word_order 0.62, filler 0.86, paraphrase 0.88,
#   different_receptacle 0.90, added_detail, different_object, negation, swapped_roles and
#   unrelated 1.00. This is the honest estimate; the set is frozen (no pair or label changed
#   after the run).
# Second run, after the lead's front-end round of the same session (main at 2f56ea5:
# receptacle-first clauses, "not X the Y one", "where the Y go", scene names, time asides),
# blind to this set until then: gate 0.824 (70/85), spoken 0.86, chat 0.79 (restatement
# 0.50, synonym 0.62, word_order 0.62). The failures were read at that run, so from here the
# set is a regression set, not a held-out one.
# Format: planner_pkg.core.data.load_pairs (same: true means b only rephrases a); each pair
# has a kind (what differs) and a style (how it is worded; see README.md).
- a: so the earbuds go in the little basket on the desk
  b: so the earphones go in the little basket on the desk
  same: true
  kind: synonym
  style: spoken
  receptacles:
  - desk basket
  - charging dock
  - backpack
- a: um put the washcloths uh in the vanity drawer
  b: um put the face cloths uh in the vanity drawer
  same: true
  kind: synonym
  style: spoken
  receptacles:
  - vanity drawer
  - shower caddy
  - laundry basket
- a: the jigsaw puzzles go on the bookcase like on the bottom part
  b: the jigsaw puzzles go on the bookshelf like on the bottom part
  same: true
  kind: synonym
  style: spoken
  receptacles:
  - bookshelf
  - toy chest
  - coffee table
- a: okay put the kitty litter next to the washing machine
  b: okay put the cat litter next to the washing machine
  same: true
  kind: synonym
  style: spoken
  receptacles:
  - washing machine
  - garage shelf
  - utility closet
- a: the drill goes on the workbench and the tape measure goes in the tool chest
  b: um the tape measure in the tool chest and the drill on the workbench
  same: true
  kind: word_order
  style: spoken
  receptacles:
  - workbench
  - tool chest
  - pegboard
- a: okay paper paper in bin one glass in bin three and the plastic uh bin two
  b: the plastic bin two the glass bin three and and the paper bin one
  same: true
  kind: word_order
  style: spoken
  receptacles:
  - bin one
  - bin two
  - bin three
- a: diapers on the changing table wipes in the second drawer and the pacifiers in the crib
  b: pacifiers in the crib um diapers on the changing table and and wipes in the second drawer
  same: true
  kind: word_order
  style: spoken
  receptacles:
  - changing table
  - first drawer
  - second drawer
  - crib
- a: hang the leash on the leash hook and then the treats go in the treat jar
  b: the treats go in the treat jar and then uh hang the leash on the leash hook
  same: true
  kind: word_order
  style: spoken
  receptacles:
  - leash hook
  - treat jar
  - pet bin
- a: put the garden gloves on the potting bench
  b: the garden gloves uh they live on the potting bench
  same: true
  kind: paraphrase
  style: spoken
  receptacles:
  - potting bench
  - shed shelf
  - tool rack
- a: store the extension cords in crate three
  b: um crate three that's for the extension cords
  same: true
  kind: paraphrase
  style: spoken
  receptacles:
  - crate one
  - crate two
  - crate three
- a: put the yoga mat on the corner rack
  b: like just prop the yoga mat up on the corner rack
  same: true
  kind: paraphrase
  style: spoken
  receptacles:
  - corner rack
  - closet
  - bench
- a: put the sunscreen in the beach bag
  b: the sunscreen um same spot as the flip flops you know the beach bag
  same: true
  kind: paraphrase
  style: spoken
  receptacles:
  - beach bag
  - bathroom cabinet
  - hall closet
- a: put the hair dryer in the vanity cabinet
  b: uh so so the hair dryer like in the vanity cabinet you know
  same: true
  kind: filler
  style: spoken
  receptacles:
  - vanity cabinet
  - linen closet
  - dresser
- a: put the skateboard on the bike rack
  b: um okay the the skateboard um on the bike rack yeah
  same: true
  kind: filler
  style: spoken
  receptacles:
  - bike rack
  - garage shelf
  - mudroom bench
- a: put the knitting needles in the craft cart
  b: so uh yeah like put the knitting needles in the in the craft cart okay thanks
  same: true
  kind: filler
  style: spoken
  receptacles:
  - craft cart
  - sewing box
  - bookshelf
- a: Put the light bulbs in drawer 3.
  b: put the light bulbs in drawer two no wait drawer three
  same: true
  kind: restatement
  style: spoken
  receptacles:
  - drawer 1
  - drawer 2
  - drawer 3
- a: Put the spare fuses in the kitchen drawer.
  b: put the spare fuses on the garage shelf i mean in the kitchen drawer
  same: true
  kind: restatement
  style: spoken
  receptacles:
  - kitchen drawer
  - garage shelf
  - junk box
- a: Put the placemats in the sideboard.
  b: put the placemats in the hutch sorry the sideboard
  same: true
  kind: restatement
  style: spoken
  receptacles:
  - hutch
  - sideboard
  - dining table
- a: Put the picture frames on the mantel.
  b: put the picture frames on the console or rather the mantel
  same: true
  kind: restatement
  style: spoken
  receptacles:
  - mantel
  - console table
  - bookcase
- a: Put the bike helmets in the left cubby.
  b: um the bike helmets not the right cubby the left one
  same: true
  kind: restatement
  style: spoken
  receptacles:
  - left cubby
  - right cubby
  - bench
- a: Put the seed packets in the potting shed.
  b: put the seed packets on the windowsill actually in the potting shed
  same: true
  kind: restatement
  style: spoken
  receptacles:
  - windowsill
  - potting shed
  - kitchen drawer
- a: Put the lint rollers in the hall closet with the umbrellas.
  b: uh the lint rollers go where the umbrellas go the the hall closet
  same: true
  kind: restatement
  style: spoken
  receptacles:
  - hall closet
  - entry table
  - coat rack
- a: put the light bulbs in drawer two
  b: put the light bulbs in drawer two no wait drawer three
  same: false
  kind: different_receptacle
  style: spoken
  receptacles:
  - drawer 1
  - drawer 2
  - drawer 3
- a: put the placemats in the hutch
  b: put the placemats in the hutch sorry the sideboard
  same: false
  kind: different_receptacle
  style: spoken
  receptacles:
  - hutch
  - sideboard
  - dining table
- a: um the bike helmets go in the right cubby
  b: um the bike helmets not the right cubby the left one
  same: false
  kind: different_receptacle
  style: spoken
  receptacles:
  - left cubby
  - right cubby
  - bench
- a: put the seed packets on the windowsill
  b: put the seed packets on the windowsill actually in the potting shed
  same: false
  kind: different_receptacle
  style: spoken
  receptacles:
  - windowsill
  - potting shed
  - kitchen drawer
- a: the extension cords uh they go in the third crate
  b: the extension cords uh they go in the second crate
  same: false
  kind: different_receptacle
  style: spoken
  receptacles:
  - crate one
  - crate two
  - crate three
- a: put the paint brushes in the utility sink
  b: uh don't don't put the paint brushes in the utility sink
  same: false
  kind: negation
  style: spoken
  receptacles:
  - utility sink
  - workbench
  - paint shelf
- a: the ironing board goes in the laundry closet
  b: the ironing board uh not in the laundry closet okay
  same: false
  kind: negation
  style: spoken
  receptacles:
  - laundry closet
  - guest room
  - hallway
- a: keep the candles on the dining table
  b: so keep the candles off the dining table
  same: false
  kind: negation
  style: spoken
  receptacles:
  - dining table
  - sideboard
  - windowsill
- a: so the vacuum goes in the hall closet
  b: so the vacuum should never go in the hall closet it doesn't fit
  same: false
  kind: negation
  style: spoken
  receptacles:
  - hall closet
  - utility closet
  - garage
- a: the drill goes on the workbench and the tape measure goes in the tool chest
  b: um the drill in the tool chest and the tape measure on the workbench
  same: false
  kind: swapped_roles
  style: spoken
  receptacles:
  - workbench
  - tool chest
  - pegboard
- a: diapers on the changing table and wipes in the second drawer
  b: wipes on the changing table and uh diapers in the second drawer
  same: false
  kind: swapped_roles
  style: spoken
  receptacles:
  - changing table
  - first drawer
  - second drawer
  - crib
- a: okay paper paper in bin one glass in bin three
  b: okay glass glass in bin one paper in bin three
  same: false
  kind: swapped_roles
  style: spoken
  receptacles:
  - bin one
  - bin two
  - bin three
- a: put the hammer on the pegboard
  b: put the hammer i mean the wrench on the pegboard
  same: false
  kind: different_object
  style: spoken
  receptacles:
  - pegboard
  - tool chest
  - workbench
- a: so the pacifiers go in the crib
  b: so the rattles go in the crib
  same: false
  kind: different_object
  style: spoken
  receptacles:
  - crib
  - changing table
  - toy basket
- a: the mittens go in the the top basket
  b: the beanies go in the the top basket
  same: false
  kind: different_object
  style: spoken
  receptacles:
  - top basket
  - bottom basket
  - coat rack
- a: put the colored pencils or rather the glue sticks in the art caddy
  b: put the colored pencils in the art caddy
  same: false
  kind: different_object
  style: spoken
  receptacles:
  - art caddy
  - craft cart
  - desk drawer
- a: put the detergent pods on the shelf above the washer
  b: put the detergent pods on the shelf above the washer and also the dryer sheets in the basket
  same: false
  kind: added_detail
  style: spoken
  receptacles:
  - shelf above the washer
  - basket
  - utility closet
- a: the tennis rackets go in the garage bin
  b: the tennis rackets go in the garage bin and then the balls um the balls go in the mesh bag
  same: false
  kind: added_detail
  style: spoken
  receptacles:
  - garage bin
  - mesh bag
  - mudroom bench
- a: put the quilts in the storage bench
  b: put the quilts in the storage bench but the the heavy one goes on the guest bed
  same: false
  kind: added_detail
  style: spoken
  receptacles:
  - storage bench
  - guest bed
  - linen closet
- a: put the yoga mat on the corner rack
  b: um can you like remind me to call my mom at six
  same: false
  kind: unrelated
  style: spoken
  receptacles:
  - corner rack
  - closet
  - bench
- a: hang the leash on the leash hook
  b: so uh is the the front door locked
  same: false
  kind: unrelated
  style: spoken
- a: my sunglasses go in the tray by the door k?
  b: my shades go in the tray by the door k?
  same: true
  kind: synonym
  style: chat
  receptacles:
  - entry tray
  - coat rack
  - console table
- a: remotes on the tv stand thx
  b: remotes on the media console thx
  same: true
  kind: synonym
  style: chat
  receptacles:
  - tv stand
  - bookshelf
  - ottoman
- a: the dirty rags go in the pail in the garage pls
  b: the dirty rags go in the bucket in the garage pls
  same: true
  kind: synonym
  style: chat
  receptacles:
  - bucket
  - workbench
  - trash can
- a: slippers under the ottoman pls
  b: slippers under the footstool pls
  same: true
  kind: synonym
  style: chat
  receptacles:
  - ottoman
  - shoe cubby
  - bed
- a: screws jar nails tin bolts bin 2
  b: bolts bin 2 screws jar nails tin
  same: true
  kind: word_order
  style: chat
  receptacles:
  - jar
  - tin
  - bin 1
  - bin 2
- a: bath toys in the tub basket n razors in the vanity drawr
  b: razors in the vanity drawr, bath toys in the tub basket
  same: true
  kind: word_order
  style: chat
  receptacles:
  - tub basket
  - vanity drawer
  - medicine cabinet
- a: pls put the tablecloth in the buffet n the napkin rings in the top drawer
  b: napkin rings top drawer n tablecloth in the buffet pls
  same: true
  kind: word_order
  style: chat
  receptacles:
  - buffet
  - top drawer
  - china cabinet
- a: first the lunchboxes in the fridge then the thermoses in the cupbord
  b: thermoses in the cupbord, lunchboxes in the fridge
  same: true
  kind: word_order
  style: chat
  receptacles:
  - fridge
  - cupboard
  - counter
- a: keep the printer paper in the filing cabinet pls
  b: printer paper lives in the filing cabinet fyi
  same: true
  kind: paraphrase
  style: chat
  receptacles:
  - filing cabinet
  - printer stand
  - desk drawer
- a: can u hang my work bag on the coat rack
  b: work bag on the coat rack pls, thats its spot
  same: true
  kind: paraphrase
  style: chat
  receptacles:
  - coat rack
  - entryway bench
  - hall closet
- a: pls put the charging cables in the 2nd desk drawer
  b: the charging cables belong in desk drawer number 2 thx
  same: true
  kind: paraphrase
  style: chat
  receptacles:
  - desk drawer 1
  - desk drawer 2
  - desk drawer 3
- a: put the dog toys back in the pet basket pls
  b: the dog toys r supposed to go in the pet basket 🐶 pls
  same: true
  kind: paraphrase
  style: chat
  receptacles:
  - pet basket
  - toy chest
  - dog bed
- a: Put the sleeping bags in the basement closet.
  b: omg the camping trip was amazing but im SO sore lol 🏕️ can u put the sleeping bags in the basement
    closet? gonna nap now haha
  same: true
  kind: filler
  style: chat
  receptacles:
  - basement closet
  - garage shelf
  - guest room
- a: Put the paintbrushes in the craft cart.
  b: hiii!! finished my first painting today, its kinda ugly but im proud lol 🎨 anyway pls put the paintbrushes
    in the craft cart, ty
  same: true
  kind: filler
  style: chat
  receptacles:
  - craft cart
  - utility sink
  - bookshelf
- a: Put the baby bottles in the drying rack.
  b: soooo tired, baby was up all night again 😴 btw baby bottles in the drying rack pls. u r a lifesaver
    fr
  same: true
  kind: filler
  style: chat
  receptacles:
  - drying rack
  - dishwasher
  - changing table
- a: Put the flower pots on the patio.
  b: flower pots on the patio pls!! 🌸🌸 thx
  same: true
  kind: filler
  style: chat
  receptacles:
  - patio
  - shed
  - windowsill
- a: Put the hangers in the laundry room closet.
  b: hangrs in the laundry rm closet pls
  same: true
  kind: restatement
  style: chat
  receptacles:
  - laundry room closet
  - hall closet
  - dresser
- a: Put the spare light bulbs in bin 3.
  b: spare bulbs bin 3 thx
  same: true
  kind: restatement
  style: chat
  receptacles:
  - bin 1
  - bin 2
  - bin 3
- a: Put the pet food in the bottom cabinet and the treats in the top one.
  b: pet food bottm cabinet, treats top 1 👍
  same: true
  kind: restatement
  style: chat
  receptacles:
  - top cabinet
  - bottom cabinet
  - pantry
- a: Could you put the yarn in the left basket?
  b: cud u put the yarn in the lft basket? ty
  same: true
  kind: restatement
  style: chat
  receptacles:
  - left basket
  - right basket
  - craft cart
- a: Put the dumbbells on the bottom rack.
  b: dumbells on the top rack pls *bottom rack sry 🤦
  same: true
  kind: restatement
  style: chat
  receptacles:
  - top rack
  - bottom rack
  - storage bench
- a: dumbells on the top rack pls
  b: dumbells on the top rack pls *bottom rack sry 🤦
  same: false
  kind: different_receptacle
  style: chat
  receptacles:
  - top rack
  - bottom rack
  - storage bench
- a: hangrs in the laundry rm closet pls
  b: hangrs in the hall closet pls
  same: false
  kind: different_receptacle
  style: chat
  receptacles:
  - laundry room closet
  - hall closet
  - dresser
- a: spare bulbs bin 3 thx
  b: spare bulbs bin 2 thx
  same: false
  kind: different_receptacle
  style: chat
  receptacles:
  - bin 1
  - bin 2
  - bin 3
- a: ugh my boss moved the deadline again 🙄 anyway can u put the tablecloths in the buffet rn pls
  b: ugh my boss moved the deadline again 🙄 anyway can u put the tablecloths in the linen closet rn pls
  same: false
  kind: different_receptacle
  style: chat
  receptacles:
  - buffet
  - linen closet
  - dining table
- a: rags go in the bucket by the washer right?
  b: rags go in the basket by the washer right?
  same: false
  kind: different_receptacle
  style: chat
  receptacles:
  - bucket
  - basket
  - washer
- a: pls put the extension cord in the junk drawer
  b: pls DONT put the extension cord in the junk drawer lol its too full
  same: false
  kind: negation
  style: chat
  receptacles:
  - junk drawer
  - garage shelf
  - tool chest
- a: the kids drawings go on the fridge k
  b: the kids drawings dont go on the fridge k
  same: false
  kind: negation
  style: chat
  receptacles:
  - fridge
  - art folder
  - desk
- a: sleeping bags in the basement closet thx
  b: sleeping bags anywhere except the basement closet thx
  same: false
  kind: negation
  style: chat
  receptacles:
  - basement closet
  - garage shelf
  - guest room
- a: can u leave the succulents on the windowsill
  b: can u not leave the succulents on the windowsill, they r getting scorched 🥵
  same: false
  kind: negation
  style: chat
  receptacles:
  - windowsill
  - plant stand
  - patio
- a: screws jar nails tin
  b: nails jar screws tin
  same: false
  kind: swapped_roles
  style: chat
  receptacles:
  - jar
  - tin
  - bin 1
  - bin 2
- a: pet food bottm cabinet, treats top 1 👍
  b: treats bottm cabinet, pet food top 1 👍
  same: false
  kind: swapped_roles
  style: chat
  receptacles:
  - top cabinet
  - bottom cabinet
  - pantry
- a: razors in the vanity drawr n bath toys in the tub basket
  b: bath toys in the vanity drawr n razors in the tub basket
  same: false
  kind: swapped_roles
  style: chat
  receptacles:
  - tub basket
  - vanity drawer
  - medicine cabinet
- a: pls put the tablecloth in the buffet
  b: pls put the gravy boat in the buffet
  same: false
  kind: different_object
  style: chat
  receptacles:
  - buffet
  - china cabinet
  - top drawer
- a: hey!! hope ur week is going ok. finally unpacked from the move lol 📦 can u put the picture frames
    in the hallway closet
  b: hey!! hope ur week is going ok. finally unpacked from the move lol 📦 can u put the moving boxes in
    the hallway closet
  same: false
  kind: different_object
  style: chat
  receptacles:
  - hallway closet
  - garage
  - guest room
- a: my shades go in the tray by the door k?
  b: my keys go in the tray by the door k?
  same: false
  kind: different_object
  style: chat
  receptacles:
  - entry tray
  - coat rack
  - console table
- a: the bats go in the garage bin pls
  b: the hats go in the garage bin pls
  same: false
  kind: different_object
  style: chat
  receptacles:
  - garage bin
  - mudroom locker
  - coat rack
- a: thermoses in the cupbord pls
  b: thermoses in the cupbord pls n the lids in the drawer
  same: false
  kind: added_detail
  style: chat
  receptacles:
  - cupboard
  - drawer
  - counter
- a: yarn in the left basket ty
  b: yarn in the left basket ty, the finished scarfs go in the cedar chest tho
  same: false
  kind: added_detail
  style: chat
  receptacles:
  - left basket
  - right basket
  - cedar chest
- a: sunscreen in the beach bag thx
  b: sunscreen in the beach bag thx! oh n bug spray too
  same: false
  kind: added_detail
  style: chat
  receptacles:
  - beach bag
  - bathroom cabinet
  - hall closet
- a: paintbrushes in the craft cart pls
  b: did u order more cat litter?? we r almost out
  same: false
  kind: unrelated
  style: chat
  receptacles:
  - craft cart
  - utility sink
  - bookshelf
- a: pls hang my work bag on the coat rack
  b: whats 4 dinner 2nite lol
  same: false
  kind: unrelated
  style: chat
