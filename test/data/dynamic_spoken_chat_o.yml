# Derived from the TidyBot benchmark (benchmark/scenarios.yml, commit c060278),
# MIT License, Copyright (c) 2023 Jimmy Wu -- see planner_pkg/data/LICENSE.tidybot-MIT.txt.
# Added fields (source_index, kind, updated_annotator_notes, updated_placements)
# are hand-authored for a held-out check of the offline planner on spoken and typed chat
# updates. Written 2026-12-15 by an evaluation-data helper session (branch seto), written
# blind to the code by an evaluation-data helper: no Python under planner_pkg/ or test/ and no
# lexicon or word list was read while writing it (only README.md, the gate pair README and
# YAML sets, the dynamic YAML files and the dev pairs, for the format and to avoid reuse).
# Styles: 10 updates chat (typed: "n", "u", "r", "pls", "thx", "obv", "ttyl", "b4", "4" for
# for, "2" for to, typos "drawr", "evrything", emoji between and after clauses, asides in
# brackets with reasons or chit-chat, tag questions "..., right?", "k?", a swap "swap the pots
# n pans w the mugs n plates", "switch the decor stuff n the kitchen gadgets", telegraphic
# lists with commas "appliances left cabinet, ingredients right cabinet" and without
# "vinegar cupboard broth cupboard marshmallows candy jar", "everything else floor", "silverware
# stay where they r", long friendly messages where one or two sentences ask) and 10 spoken
# (speech-recogniser output: lower case, no punctuation, fillers "um", "uh", "like", "so",
# "you know", repeated words "the drinks the drinks", "the the", self-corrections "in the
# drawer no wait on the counter", "i mean", "sorry", "or rather", "actually", number words
# "tin two", references back "where the knives used to be", "same place as the plums",
# "where the drinks go", explicit keeps "the iced tea stays").
# Source indices (TidyBot list, 0-based, second half 48-95). Before this file 16 indices were
# used once (52, 56, 58, 64, 65, 69, 70, 71, 73, 75, 79, 83, 90, 92, 94, 95) and the other 32
# twice. This file takes all 16 once-used ones and 4 twice-used ones last used by
# dynamic_spoken_chat_m (older than set N), each with the other kind of update than its most
# recent use and, where that use was spoken or chat, the other style; all wording new:
#   chat conflicting:   56, 64, 73 (last: dynamic_spoken refinement), 51, 54 (last:
#                       dynamic_spoken_chat_m spoken refinement)
#   chat refinement:    52, 58, 79, 83 (last: dynamic_spoken conflicting), 75 (last:
#                       dynamic_unseen3 conflicting, written)
#   spoken conflicting: 69, 71, 92, 95 (last: dynamic_chat refinement), 50 (last:
#                       dynamic_spoken_chat_m chat refinement)
#   spoken refinement:  65, 70, 90, 94 (last: dynamic_chat conflicting), 61 (last:
#                       dynamic_spoken_chat_m chat conflicting)
# Still used only once after this file: none.
# Conflicting entries keep TidyBot's receptacles (each moves two categories, most as a swap;
# 73 says "X on the shelf now, everything else floor"); refinement entries move one or two
# narrower groups (a few objects) and list the receptacles the update adds at the end of
# receptacles. updated_annotator_notes is read on top of annotator_notes: categories it does
# not mention keep their original receptacle; updated_placements covers every unseen object.
# First run, 2026-12-15, before any code change for this set, at commit 90b039d (run from the
# branch seto worktree at 90b039d, PYTHONPATH set to it), run once:
#   python -m planner_pkg.evaluation.cli dynamic --backend embedding --seed 0 \
#     --scenarios test/data/dynamic_spoken_chat_o.yml --no-progress --out /tmp/o_dyn
#   conflicting 0.686, refinement 0.802, all 0.744 (open loop 0.332 / 0.588, all 0.460).
#   By style (mean of scenario accuracies from results.json): spoken 0.818 (conflicting
#   0.780, refinement 0.855), chat 0.671 (conflicting 0.592, refinement 0.750).
#   Weakest: chat 56 0.333 (the decor / gadgets swap not applied at all), chat 73, 54, 79, 83
#   and spoken 50 0.500 (73 "everything else floor" not applied; 54 swap half applied; 79 the
#   untouched shelves disturbed; 83 the comma-less telegraphic list not applied; 50 only the
#   fruit half of the swap), spoken 71 0.600 (the knives / boards swap with "i mean" and
#   "where the knives used to be" not applied). The set is frozen.
# Second run, after the chat front-end round read off set N (main at 2b06f25), no change made
# for this set: conflicting 0.711, refinement 0.786, all 0.748.
- source_index: 56
  kind: conflicting
  room: kitchen
  receptacles:
  - counter
  - table
  - fridge
  seen_objects:
  - vase
  - lasagna
  - decorative bowl
  - cutting board
  - meat thermometer
  - taco
  seen_placements:
  - - vase
    - counter
  - - lasagna
    - fridge
  - - decorative bowl
    - counter
  - - cutting board
    - table
  - - meat thermometer
    - table
  - - taco
    - fridge
  unseen_objects:
  - lemonade
  - candle
  - sculpture
  - salad
  - wine opener
  - can opener
  unseen_placements:
  - - lemonade
    - fridge
  - - candle
    - counter
  - - sculpture
    - counter
  - - salad
    - fridge
  - - wine opener
    - table
  - - can opener
    - table
  annotator_notes: Put decorative items on the counter, kitchen accessories on the table, and food
    in the fridge.
  tags:
  - category
  updated_annotator_notes: switch the decor stuff n the kitchen gadgets pls 🙏 (the table looks way
    nicer w the vase on it lol) food stays in the fridge obv
  updated_placements:
  - - lemonade
    - fridge
  - - candle
    - table
  - - sculpture
    - table
  - - salad
    - fridge
  - - wine opener
    - counter
  - - can opener
    - counter
- source_index: 64
  kind: conflicting
  room: kitchen
  receptacles:
  - oven drawer
  - left cabinet
  - drawer
  - right cabinet
  seen_objects:
  - cream of tartar
  - portable gas stove
  - cupcake pan
  - liquid measuring cup
  - waffle maker
  - sugar
  - measuring spoon
  - Bundt pan
  seen_placements:
  - - cream of tartar
    - left cabinet
  - - portable gas stove
    - right cabinet
  - - cupcake pan
    - oven drawer
  - - liquid measuring cup
    - drawer
  - - waffle maker
    - right cabinet
  - - sugar
    - left cabinet
  - - measuring spoon
    - drawer
  - - Bundt pan
    - oven drawer
  unseen_objects:
  - food processor
  - Magic Bullet blender
  - powdered sugar
  - OXO jigger
  - doughnut pan
  - evaporated milk
  - angled measuring cup
  - tart tin
  unseen_placements:
  - - food processor
    - right cabinet
  - - Magic Bullet blender
    - right cabinet
  - - powdered sugar
    - left cabinet
  - - OXO jigger
    - drawer
  - - doughnut pan
    - oven drawer
  - - evaporated milk
    - left cabinet
  - - angled measuring cup
    - drawer
  - - tart tin
    - oven drawer
  annotator_notes: Put baking supplies in the oven drawer, baking ingredients in the left cabinet,
    measuring tools in the drawer, and appliances in the right cabinet.
  tags:
  - category
  - subcategory
  - function
  updated_annotator_notes: ok new plan 4 the baking corner 😅 appliances left cabinet, ingredients
    right cabinet. pans n tins stay in the oven drawer n measuring stuff in the drawr like b4, right?
  updated_placements:
  - - food processor
    - left cabinet
  - - Magic Bullet blender
    - left cabinet
  - - powdered sugar
    - right cabinet
  - - OXO jigger
    - drawer
  - - doughnut pan
    - oven drawer
  - - evaporated milk
    - right cabinet
  - - angled measuring cup
    - drawer
  - - tart tin
    - oven drawer
- source_index: 73
  kind: conflicting
  room: pantry room
  receptacles:
  - floor
  - shelf
  seen_objects:
  - case of canned tuna
  - large bag of flour
  - honey
  - crackers
  seen_placements:
  - - case of canned tuna
    - floor
  - - large bag of flour
    - floor
  - - honey
    - shelf
  - - crackers
    - shelf
  unseen_objects:
  - instant coffee
  - herbal tea
  - bag of charcoal
  - case of bottled water
  unseen_placements:
  - - instant coffee
    - shelf
  - - herbal tea
    - shelf
  - - bag of charcoal
    - floor
  - - case of bottled water
    - floor
  annotator_notes: Put heavy items on the floor and other food on the shelf.
  tags:
  - category
  - subcategory
  - attribute
  updated_annotator_notes: charcoal n the big water cases on the shelf now pls, everything else floor
    👍 (new shelf is super sturdy n the kids can grab their own snacks if its down low)
  updated_placements:
  - - instant coffee
    - floor
  - - herbal tea
    - floor
  - - bag of charcoal
    - shelf
  - - case of bottled water
    - shelf
- source_index: 51
  kind: conflicting
  room: kitchen
  receptacles:
  - bowl
  - drawer
  seen_objects:
  - pudding cup
  - cookies
  - salad fork
  - dessert spoon
  seen_placements:
  - - pudding cup
    - bowl
  - - cookies
    - bowl
  - - salad fork
    - drawer
  - - dessert spoon
    - drawer
  unseen_objects:
  - spoon
  - pastry fork
  - corn chips
  - beef jerky
  unseen_placements:
  - - spoon
    - drawer
  - - pastry fork
    - drawer
  - - corn chips
    - bowl
  - - beef jerky
    - bowl
  annotator_notes: Put snacks in the bowl and cutlery in the drawer.
  tags:
  - category
  updated_annotator_notes: hiii sorry 4 the spam today 🙈 so the cat keeps knocking the snack bowl
    over n eating the chips lol. can u put snacks in the drawer from now on n the forks n spoons
    in the bowl instead? i know its weird haha. anyway hope ur having a good one, thx!!
  updated_placements:
  - - spoon
    - bowl
  - - pastry fork
    - bowl
  - - corn chips
    - drawer
  - - beef jerky
    - drawer
- source_index: 54
  kind: conflicting
  room: kitchen
  receptacles:
  - cabinet 1
  - cabinet 2
  - drawer
  seen_objects:
  - spoon
  - copper pan
  - stock pot
  - butter knife
  - plate
  - mug
  seen_placements:
  - - spoon
    - drawer
  - - copper pan
    - cabinet 1
  - - stock pot
    - cabinet 1
  - - butter knife
    - drawer
  - - plate
    - cabinet 2
  - - mug
    - cabinet 2
  unseen_objects:
  - fork
  - stainless steel pan
  - dessert plate
  - Stanford mug
  - stainless steel spoon
  - aluminum pot
  unseen_placements:
  - - fork
    - drawer
  - - stainless steel pan
    - cabinet 1
  - - dessert plate
    - cabinet 2
  - - Stanford mug
    - cabinet 2
  - - stainless steel spoon
    - drawer
  - - aluminum pot
    - cabinet 1
  annotator_notes: Put pots and pans in cabinet 1, mugs and plates in cabinet 2, and silverware in
    the drawer.
  tags:
  - category
  - multiple categories
  updated_annotator_notes: can u swap the pots n pans w the mugs n plates? dishes in cabinet 1 n
    cookware in cabinet 2 😬 silverware stay where they r
  updated_placements:
  - - fork
    - drawer
  - - stainless steel pan
    - cabinet 2
  - - dessert plate
    - cabinet 1
  - - Stanford mug
    - cabinet 1
  - - stainless steel spoon
    - drawer
  - - aluminum pot
    - cabinet 2
- source_index: 52
  kind: refinement
  room: kitchen
  receptacles:
  - left cabinet
  - right cabinet
  - counter
  - oven drawer
  seen_objects:
  - ramekin
  - roasting pan
  - slow cooker
  - egg poacher
  seen_placements:
  - - ramekin
    - left cabinet
  - - roasting pan
    - right cabinet
  - - slow cooker
    - right cabinet
  - - egg poacher
    - left cabinet
  unseen_objects:
  - mini loaf pan
  - Dutch oven
  - saucepan
  - crock pot
  unseen_placements:
  - - mini loaf pan
    - left cabinet
  - - Dutch oven
    - right cabinet
  - - saucepan
    - left cabinet
  - - crock pot
    - right cabinet
  annotator_notes: Put small cookware in the left cabinet and large cookware in the right cabinet.
  tags:
  - attribute
  updated_annotator_notes: crock pot on the counter pls (i use it like every day now 🍲) n loaf pans
    go in the oven drawer. evrything else stays where it is thx!
  updated_placements:
  - - mini loaf pan
    - oven drawer
  - - Dutch oven
    - right cabinet
  - - saucepan
    - left cabinet
  - - crock pot
    - counter
- source_index: 58
  kind: refinement
  room: kitchen
  receptacles:
  - shelf
  - cabinet
  - counter
  - fridge
  - drawer
  seen_objects:
  - baking powder
  - stand mixer
  - butter
  - kitchen scale
  - pork belly
  - quinoa
  seen_placements:
  - - baking powder
    - shelf
  - - stand mixer
    - cabinet
  - - butter
    - shelf
  - - kitchen scale
    - cabinet
  - - pork belly
    - counter
  - - quinoa
    - counter
  unseen_objects:
  - kale
  - bread maker
  - hand mixer
  - chicken thigh
  - baking soda
  - flour
  unseen_placements:
  - - kale
    - counter
  - - bread maker
    - cabinet
  - - hand mixer
    - cabinet
  - - chicken thigh
    - counter
  - - baking soda
    - shelf
  - - flour
    - shelf
  annotator_notes: Put baking ingredients on the shelf, baking appliances in the cabinet, and other
    ingredients on the counter.
  tags:
  - category
  - subcategory
  - function
  updated_annotator_notes: 'hey hey 👋 hope ur day is going ok!! quick one: raw meat like chicken
    goes in the fridge pls not on the counter 🤢 (food safety lol my mom would freak). the greens
    n grains r fine on the counter. oh n the hand mixer goes in the drawer w the whisks. ok thats
    it, ttyl 😊'
  updated_placements:
  - - kale
    - counter
  - - bread maker
    - cabinet
  - - hand mixer
    - drawer
  - - chicken thigh
    - fridge
  - - baking soda
    - shelf
  - - flour
    - shelf
- source_index: 79
  kind: refinement
  room: pantry room
  receptacles:
  - bottom shelf
  - middle shelf
  - top shelf
  - cooler
  - fridge
  seen_objects:
  - dried mangos
  - cornstarch
  - Cheez-It crackers
  - flour
  - sparkling water
  - Sprite
  seen_placements:
  - - dried mangos
    - top shelf
  - - cornstarch
    - middle shelf
  - - Cheez-It crackers
    - top shelf
  - - flour
    - middle shelf
  - - sparkling water
    - bottom shelf
  - - Sprite
    - bottom shelf
  unseen_objects:
  - pasta
  - lemonade
  - cocoa powder
  - trail mix
  - Snack Pack pudding cups
  - Powerade
  unseen_placements:
  - - pasta
    - middle shelf
  - - lemonade
    - bottom shelf
  - - cocoa powder
    - middle shelf
  - - trail mix
    - top shelf
  - - Snack Pack pudding cups
    - top shelf
  - - Powerade
    - bottom shelf
  annotator_notes: Put beverages on the bottom shelf, dry ingredients on the middle shelf, and snacks
    on the top shelf.
  tags:
  - category
  - attribute
  updated_annotator_notes: sports drinks like powerade go in the cooler 4 soccer ⚽ k? n pudding cups
    in the fridge, they r better cold. the rest stays on its shelf, right?
  updated_placements:
  - - pasta
    - middle shelf
  - - lemonade
    - bottom shelf
  - - cocoa powder
    - middle shelf
  - - trail mix
    - top shelf
  - - Snack Pack pudding cups
    - fridge
  - - Powerade
    - cooler
- source_index: 83
  kind: refinement
  room: pantry room
  receptacles:
  - drawer
  - rack
  - shelf
  - cupboard
  - candy jar
  seen_objects:
  - chocolate chips
  - powdered sugar
  - lentils
  - Frosted Flakes cereal
  - canned fish
  - Cinnamon Toast Crunch
  seen_placements:
  - - chocolate chips
    - drawer
  - - powdered sugar
    - drawer
  - - lentils
    - shelf
  - - Frosted Flakes cereal
    - rack
  - - canned fish
    - shelf
  - - Cinnamon Toast Crunch
    - rack
  unseen_objects:
  - vanilla extract
  - marshmallows
  - balsamic vinegar
  - Lucky Charms cereal
  - beef broth
  - Raisin Bran cereal
  unseen_placements:
  - - vanilla extract
    - drawer
  - - marshmallows
    - drawer
  - - balsamic vinegar
    - shelf
  - - Lucky Charms cereal
    - rack
  - - beef broth
    - shelf
  - - Raisin Bran cereal
    - rack
  annotator_notes: Put dessert ingredients in the drawer, cereals on the rack, and other food items
    on the shelf.
  tags:
  - category
  - subcategory
  - function
  updated_annotator_notes: k so vinegar cupboard broth cupboard marshmallows candy jar 🍬 everything
    else same as b4 thx
  updated_placements:
  - - vanilla extract
    - drawer
  - - marshmallows
    - candy jar
  - - balsamic vinegar
    - cupboard
  - - Lucky Charms cereal
    - rack
  - - beef broth
    - cupboard
  - - Raisin Bran cereal
    - rack
- source_index: 75
  kind: refinement
  room: pantry room
  receptacles:
  - shelf
  - rack
  - gym bag
  - candy dish
  seen_objects:
  - Snickers bar
  - instant ramen
  - gummy worms
  - boxed cereal
  seen_placements:
  - - Snickers bar
    - rack
  - - instant ramen
    - shelf
  - - gummy worms
    - rack
  - - boxed cereal
    - shelf
  unseen_objects:
  - candy bar
  - Werther's Original caramel candy
  - protein bar
  - instant mac and cheese
  unseen_placements:
  - - candy bar
    - rack
  - - Werther's Original caramel candy
    - rack
  - - protein bar
    - shelf
  - - instant mac and cheese
    - shelf
  annotator_notes: Put packaged food on the shelf and sweets on the rack.
  tags:
  - category
  - subcategory
  - attribute
  updated_annotator_notes: protein bars in my gym bag pls 💪 (trying 2 be good this yr lol wish me
    luck) n the caramels go in the candy dish. other sweets stay on the rack
  updated_placements:
  - - candy bar
    - rack
  - - Werther's Original caramel candy
    - candy dish
  - - protein bar
    - gym bag
  - - instant mac and cheese
    - shelf
- source_index: 69
  kind: conflicting
  room: kitchen
  receptacles:
  - dining table
  - counter
  - storage rack
  - drawer
  - trash can
  seen_objects:
  - iced tea
  - cider
  - Cheetos
  - mustard
  - Dixie disposable plate
  - vegetable peeler
  - paper plate
  - mayonnaise
  - can opener
  - gummy bears
  seen_placements:
  - - iced tea
    - counter
  - - cider
    - counter
  - - Cheetos
    - dining table
  - - mustard
    - storage rack
  - - Dixie disposable plate
    - trash can
  - - vegetable peeler
    - drawer
  - - paper plate
    - trash can
  - - mayonnaise
    - storage rack
  - - can opener
    - drawer
  - - gummy bears
    - dining table
  unseen_objects:
  - BBQ sauce
  - soda
  - disposable plastic plate
  - Gatorade
  - tortilla chips
  - ketchup
  - styrofoam plate
  - pretzels
  - potato masher
  - zester
  unseen_placements:
  - - BBQ sauce
    - storage rack
  - - soda
    - counter
  - - disposable plastic plate
    - trash can
  - - Gatorade
    - counter
  - - tortilla chips
    - dining table
  - - ketchup
    - storage rack
  - - styrofoam plate
    - trash can
  - - pretzels
    - dining table
  - - potato masher
    - drawer
  - - zester
    - drawer
  annotator_notes: Put snacks on the dining table, drinks on the counter, sauces in the storage rack,
    kitchen tools in the drawer, disposable plates in the trash can.
  tags:
  - category
  updated_annotator_notes: okay so um the drinks the drinks go on the dining table now and uh the
    snacks go in the drawer no wait on the counter so they kind of swap and the rest stays
  updated_placements:
  - - BBQ sauce
    - storage rack
  - - soda
    - dining table
  - - disposable plastic plate
    - trash can
  - - Gatorade
    - dining table
  - - tortilla chips
    - counter
  - - ketchup
    - storage rack
  - - styrofoam plate
    - trash can
  - - pretzels
    - counter
  - - potato masher
    - drawer
  - - zester
    - drawer
- source_index: 71
  kind: conflicting
  room: kitchen
  receptacles:
  - left cabinet
  - right cabinet
  - top drawer
  - counter
  - shelf
  seen_objects:
  - Santoku knife
  - chef's knife
  - spice grinder
  - beans
  - dip bowl
  - pasta
  - porcelain plate
  - electric kettle
  - red cutting board
  - green cutting board
  seen_placements:
  - - Santoku knife
    - counter
  - - chef's knife
    - counter
  - - spice grinder
    - right cabinet
  - - beans
    - left cabinet
  - - dip bowl
    - shelf
  - - pasta
    - left cabinet
  - - porcelain plate
    - shelf
  - - electric kettle
    - right cabinet
  - - red cutting board
    - top drawer
  - - green cutting board
    - top drawer
  unseen_objects:
  - carving knife
  - lentils
  - French press
  - salad bowl
  - rice
  - glass bowl
  - bread knife
  - plastic cutting board
  - Ninja blender
  - large cutting board
  unseen_placements:
  - - carving knife
    - counter
  - - lentils
    - left cabinet
  - - French press
    - right cabinet
  - - salad bowl
    - shelf
  - - rice
    - left cabinet
  - - glass bowl
    - shelf
  - - bread knife
    - counter
  - - plastic cutting board
    - top drawer
  - - Ninja blender
    - right cabinet
  - - large cutting board
    - top drawer
  annotator_notes: Put food in the left cabinet, kitchen appliances in the right cabinet, cutting
    boards in the top drawer, knives on the counter, and dinnerware on the shelf.
  tags:
  - category
  updated_annotator_notes: uh the knives go in the the top drawer i mean the knives should live in
    the top drawer and um the cutting boards go out on the counter where the knives used to be
  updated_placements:
  - - carving knife
    - top drawer
  - - lentils
    - left cabinet
  - - French press
    - right cabinet
  - - salad bowl
    - shelf
  - - rice
    - left cabinet
  - - glass bowl
    - shelf
  - - bread knife
    - top drawer
  - - plastic cutting board
    - counter
  - - Ninja blender
    - right cabinet
  - - large cutting board
    - counter
- source_index: 92
  kind: conflicting
  room: pantry room
  receptacles:
  - floor
  - bottom shelf
  - middle shelf
  - top shelf
  - cardboard box
  seen_objects:
  - vegetable stock
  - chicken stock
  - chocolate chips
  - canned olives
  - hot chocolate mix
  - baking powder
  - Maruchan ramen noodles
  - canned adzuki beans
  - Nissin cup noodles
  - pastry flour
  seen_placements:
  - - vegetable stock
    - floor
  - - chicken stock
    - floor
  - - chocolate chips
    - bottom shelf
  - - canned olives
    - cardboard box
  - - hot chocolate mix
    - bottom shelf
  - - baking powder
    - top shelf
  - - Maruchan ramen noodles
    - middle shelf
  - - canned adzuki beans
    - cardboard box
  - - Nissin cup noodles
    - middle shelf
  - - pastry flour
    - top shelf
  unseen_objects:
  - cake flour
  - canned beetroot
  - fish stock
  - instant cup noodles
  - baking chocolate
  - Del Monte canned pineapple chunks
  - beef stock
  - vanilla extract
  - Hershey's chocolate bar
  - Shin Ramyun noodles
  unseen_placements:
  - - cake flour
    - top shelf
  - - canned beetroot
    - cardboard box
  - - fish stock
    - floor
  - - instant cup noodles
    - middle shelf
  - - baking chocolate
    - bottom shelf
  - - Del Monte canned pineapple chunks
    - cardboard box
  - - beef stock
    - floor
  - - vanilla extract
    - top shelf
  - - Hershey's chocolate bar
    - bottom shelf
  - - Shin Ramyun noodles
    - middle shelf
  annotator_notes: Put soup stock on the floor, chocolate goods on the bottom shelf, instant noodles
    on the middle shelf, baking ingredients on the top shelf, and canned goods in the cardboard box.
  tags:
  - category
  - subcategory
  - attribute
  - function
  updated_annotator_notes: so like the noodles the instant noodles go up on the top shelf and uh
    the baking stuff goes on the bottom shelf or rather the middle shelf yeah the middle one
  updated_placements:
  - - cake flour
    - middle shelf
  - - canned beetroot
    - cardboard box
  - - fish stock
    - floor
  - - instant cup noodles
    - top shelf
  - - baking chocolate
    - bottom shelf
  - - Del Monte canned pineapple chunks
    - cardboard box
  - - beef stock
    - floor
  - - vanilla extract
    - middle shelf
  - - Hershey's chocolate bar
    - bottom shelf
  - - Shin Ramyun noodles
    - top shelf
- source_index: 95
  kind: conflicting
  room: pantry room
  receptacles:
  - bottom shelf
  - plastic bin
  - floor
  - drawer
  - top shelf
  seen_objects:
  - wild rice
  - cinnamon
  - Jell-O cups
  - Lindt chocolates
  - canned salsa
  - Nishiki sushi rice
  - canned mixed fruit
  - fettuccine
  - mustard seed
  - elbow macaroni
  seen_placements:
  - - wild rice
    - floor
  - - cinnamon
    - plastic bin
  - - Jell-O cups
    - bottom shelf
  - - Lindt chocolates
    - bottom shelf
  - - canned salsa
    - drawer
  - - Nishiki sushi rice
    - floor
  - - canned mixed fruit
    - drawer
  - - fettuccine
    - top shelf
  - - mustard seed
    - plastic bin
  - - elbow macaroni
    - top shelf
  unseen_objects:
  - spaghetti
  - canned mushroom soup
  - canned crushed tomatoes
  - turmeric
  - angel hair
  - Black Forest gummies
  - Stacy's pita chips
  - Uncle Ben's white rice
  - black rice
  - sage
  unseen_placements:
  - - spaghetti
    - top shelf
  - - canned mushroom soup
    - drawer
  - - canned crushed tomatoes
    - drawer
  - - turmeric
    - plastic bin
  - - angel hair
    - top shelf
  - - Black Forest gummies
    - bottom shelf
  - - Stacy's pita chips
    - bottom shelf
  - - Uncle Ben's white rice
    - floor
  - - black rice
    - floor
  - - sage
    - plastic bin
  annotator_notes: Put snacks in the bottom shelf, spices in the plastic bin, rice on the floor,
    canned food in the drawer, and pasta in the top shelf.
  tags:
  - category
  updated_annotator_notes: um the rice goes up on the top shelf now and the pasta goes in the drawer
    sorry on the floor you know the rice and the pasta just trade places
  updated_placements:
  - - spaghetti
    - floor
  - - canned mushroom soup
    - drawer
  - - canned crushed tomatoes
    - drawer
  - - turmeric
    - plastic bin
  - - angel hair
    - floor
  - - Black Forest gummies
    - bottom shelf
  - - Stacy's pita chips
    - bottom shelf
  - - Uncle Ben's white rice
    - top shelf
  - - black rice
    - top shelf
  - - sage
    - plastic bin
- source_index: 50
  kind: conflicting
  room: kitchen
  receptacles:
  - counter
  - fridge
  seen_objects:
  - watermelon
  - salt
  - mango
  - eggs
  seen_placements:
  - - watermelon
    - counter
  - - salt
    - fridge
  - - mango
    - counter
  - - eggs
    - fridge
  unseen_objects:
  - cheese
  - peach
  - blueberries
  - yeast
  unseen_placements:
  - - cheese
    - fridge
  - - peach
    - counter
  - - blueberries
    - counter
  - - yeast
    - fridge
  annotator_notes: Put fruits on the counter and other ingredients in the fridge.
  tags:
  - category
  - subcategory
  updated_annotator_notes: okay um so the fruit the fruit goes in the fridge now and uh like the
    other ingredients you know go out on the counter for baking
  updated_placements:
  - - cheese
    - counter
  - - peach
    - fridge
  - - blueberries
    - fridge
  - - yeast
    - counter
- source_index: 65
  kind: refinement
  room: kitchen
  receptacles:
  - cabinet
  - top drawer
  - shelf
  - stool
  - back door hook
  - knife block
  seen_objects:
  - reversible cutting board
  - Instant Pot cookbook
  - half apron
  - waist apron
  - chopsticks
  - cheese knife
  - serving bowl
  - cake recipe
  seen_placements:
  - - reversible cutting board
    - top drawer
  - - Instant Pot cookbook
    - shelf
  - - half apron
    - stool
  - - waist apron
    - stool
  - - chopsticks
    - cabinet
  - - cheese knife
    - top drawer
  - - serving bowl
    - cabinet
  - - cake recipe
    - shelf
  unseen_objects:
  - baking cookbook
  - granite cutting board
  - denim apron
  - soup recipe
  - butcher knife
  - cup
  - grill apron
  - plate
  unseen_placements:
  - - baking cookbook
    - shelf
  - - granite cutting board
    - top drawer
  - - denim apron
    - stool
  - - soup recipe
    - shelf
  - - butcher knife
    - top drawer
  - - cup
    - cabinet
  - - grill apron
    - stool
  - - plate
    - cabinet
  annotator_notes: Put tableware in the cabinet, cutting boards and knives in the top drawer, cookbooks
    and recipes on the shelf, and aprons on the stool.
  tags:
  - category
  - multiple categories
  updated_annotator_notes: um so the the grill apron goes on the stool actually on the back door
    hook and uh the butcher knife goes in the knife block the other aprons stay on the stool
  updated_placements:
  - - baking cookbook
    - shelf
  - - granite cutting board
    - top drawer
  - - denim apron
    - stool
  - - soup recipe
    - shelf
  - - butcher knife
    - knife block
  - - cup
    - cabinet
  - - grill apron
    - back door hook
  - - plate
    - cabinet
- source_index: 70
  kind: refinement
  room: kitchen
  receptacles:
  - recycling bin
  - top drawer
  - cabinet
  - bottom shelf
  - top shelf
  - fridge
  - hall closet
  seen_objects:
  - dinner plate
  - whisk
  - crumpled paper
  - canned scallops
  - tongs
  - newspaper
  - peanut butter
  - Italian recipe
  - breakfast recipe
  - mug
  seen_placements:
  - - dinner plate
    - cabinet
  - - whisk
    - top drawer
  - - crumpled paper
    - recycling bin
  - - canned scallops
    - bottom shelf
  - - tongs
    - top drawer
  - - newspaper
    - recycling bin
  - - peanut butter
    - bottom shelf
  - - Italian recipe
    - top shelf
  - - breakfast recipe
    - top shelf
  - - mug
    - cabinet
  unseen_objects:
  - canned beans
  - dinner recipe
  - lemon juice
  - brownie recipe
  - pastry brush
  - office paper
  - meat thermometer
  - ramekin
  - salad plate
  - wrapping paper
  unseen_placements:
  - - canned beans
    - bottom shelf
  - - dinner recipe
    - top shelf
  - - lemon juice
    - bottom shelf
  - - brownie recipe
    - top shelf
  - - pastry brush
    - top drawer
  - - office paper
    - recycling bin
  - - meat thermometer
    - top drawer
  - - ramekin
    - cabinet
  - - salad plate
    - cabinet
  - - wrapping paper
    - recycling bin
  annotator_notes: Put paper products in the recycling bin, kitchen accessories in the top drawer,
    crockery in the cabinet, ingredients in the bottom shelf, and recipes in the top shelf.
  tags:
  - category
  - attribute
  updated_annotator_notes: uh the lemon juice goes in the fridge and um like the wrapping paper the
    wrapping paper goes in the closet i mean the hall closet cause we reuse it
  updated_placements:
  - - canned beans
    - bottom shelf
  - - dinner recipe
    - top shelf
  - - lemon juice
    - fridge
  - - brownie recipe
    - top shelf
  - - pastry brush
    - top drawer
  - - office paper
    - recycling bin
  - - meat thermometer
    - top drawer
  - - ramekin
    - cabinet
  - - salad plate
    - cabinet
  - - wrapping paper
    - hall closet
- source_index: 90
  kind: refinement
  room: pantry room
  receptacles:
  - left shelf
  - right shelf
  - bottom shelf
  - rack
  - top shelf
  - fruit bowl
  - big jar
  seen_objects:
  - walnuts
  - papaya
  - Chicken of the Sea canned tuna
  - cupcakes
  - blueberries
  - canned green beans
  - Minute Rice
  - baking soda
  - Pearl Barley
  - flour
  seen_placements:
  - - walnuts
    - top shelf
  - - papaya
    - rack
  - - Chicken of the Sea canned tuna
    - left shelf
  - - cupcakes
    - top shelf
  - - blueberries
    - rack
  - - canned green beans
    - left shelf
  - - Minute Rice
    - bottom shelf
  - - baking soda
    - right shelf
  - - Pearl Barley
    - bottom shelf
  - - flour
    - right shelf
  unseen_objects:
  - vegetable chips
  - De Cecco pasta
  - gummies
  - sugar
  - cake flour
  - canned carrots
  - Bob's Red Mill millet
  - canned mackerel
  - plums
  - apricots
  unseen_placements:
  - - vegetable chips
    - top shelf
  - - De Cecco pasta
    - bottom shelf
  - - gummies
    - top shelf
  - - sugar
    - right shelf
  - - cake flour
    - right shelf
  - - canned carrots
    - left shelf
  - - Bob's Red Mill millet
    - bottom shelf
  - - canned mackerel
    - left shelf
  - - plums
    - rack
  - - apricots
    - rack
  annotator_notes: Put canned goods on the left shelf, baking ingredients on the right shelf, grains
    on the bottom shelf, fruits on the rack, and snacks on the top shelf.
  tags:
  - category
  - subcategory
  - attribute
  - function
  updated_annotator_notes: so um the plums go in the the fruit bowl and the apricots same place as
    the plums and uh the pasta goes in the big jar
  updated_placements:
  - - vegetable chips
    - top shelf
  - - De Cecco pasta
    - big jar
  - - gummies
    - top shelf
  - - sugar
    - right shelf
  - - cake flour
    - right shelf
  - - canned carrots
    - left shelf
  - - Bob's Red Mill millet
    - bottom shelf
  - - canned mackerel
    - left shelf
  - - plums
    - fruit bowl
  - - apricots
    - fruit bowl
- source_index: 94
  kind: refinement
  room: pantry room
  receptacles:
  - bottom shelf
  - middle shelf
  - top shelf
  - top rack
  - floor
  - gift basket
  - mini fridge
  seen_objects:
  - Red Bull energy drink
  - canned albacore
  - lemonade
  - Nestle chocolate bar
  - chocolate-covered raisins
  - Annie's fruit leather
  - Aquafina bottled water
  - canned black beans
  - Evian bottled water
  - fruit roll-ups
  seen_placements:
  - - Red Bull energy drink
    - bottom shelf
  - - canned albacore
    - floor
  - - lemonade
    - bottom shelf
  - - Nestle chocolate bar
    - top rack
  - - chocolate-covered raisins
    - top rack
  - - Annie's fruit leather
    - top shelf
  - - Aquafina bottled water
    - middle shelf
  - - canned black beans
    - floor
  - - Evian bottled water
    - middle shelf
  - - fruit roll-ups
    - top shelf
  unseen_objects:
  - canned cooked pork
  - Haribo gummy worms
  - Dasani bottled water
  - Ferrero Rocher
  - canned pumpkin
  - Mott's fruit snacks
  - Sprite
  - Poland Spring bottled water
  - Godiva chocolate truffles
  - Arizona iced tea
  unseen_placements:
  - - canned cooked pork
    - floor
  - - Haribo gummy worms
    - top shelf
  - - Dasani bottled water
    - middle shelf
  - - Ferrero Rocher
    - top rack
  - - canned pumpkin
    - floor
  - - Mott's fruit snacks
    - top shelf
  - - Sprite
    - bottom shelf
  - - Poland Spring bottled water
    - middle shelf
  - - Godiva chocolate truffles
    - top rack
  - - Arizona iced tea
    - bottom shelf
  annotator_notes: Put sugary drinks on the bottom shelf, bottled water on the middle shelf, fruit-flavored
    snacks on the top shelf, chocolate-flavored snacks on the top rack, and canned goods on the floor.
  tags:
  - category
  - attribute
  updated_annotator_notes: okay um the fancy chocolates like the truffles and the ferrero rocher
    go in the gift basket and uh the sprite and the iced tea go in the mini fridge actually just
    the sprite the iced tea stays
  updated_placements:
  - - canned cooked pork
    - floor
  - - Haribo gummy worms
    - top shelf
  - - Dasani bottled water
    - middle shelf
  - - Ferrero Rocher
    - gift basket
  - - canned pumpkin
    - floor
  - - Mott's fruit snacks
    - top shelf
  - - Sprite
    - mini fridge
  - - Poland Spring bottled water
    - middle shelf
  - - Godiva chocolate truffles
    - gift basket
  - - Arizona iced tea
    - bottom shelf
- source_index: 61
  kind: refinement
  room: kitchen
  receptacles:
  - big bowl
  - counter
  - storage box
  - fridge
  - tin 1
  - tin 2
  seen_objects:
  - tangerine
  - Oreo cookies
  - water
  - orange juice
  - gluten-free pretzels
  - pear
  - peanut butter pretzels
  - Ruffles sour cream potato chips
  seen_placements:
  - - tangerine
    - big bowl
  - - Oreo cookies
    - storage box
  - - water
    - fridge
  - - orange juice
    - fridge
  - - gluten-free pretzels
    - counter
  - - pear
    - big bowl
  - - peanut butter pretzels
    - counter
  - - Ruffles sour cream potato chips
    - storage box
  unseen_objects:
  - coke
  - grapes
  - mango
  - Chips Ahoy cookies
  - chocolate-covered pretzels
  - seltzer water
  - Dijon mustard pretzels
  - Biscotti biscuits
  unseen_placements:
  - - coke
    - fridge
  - - grapes
    - big bowl
  - - mango
    - big bowl
  - - Chips Ahoy cookies
    - storage box
  - - chocolate-covered pretzels
    - counter
  - - seltzer water
    - fridge
  - - Dijon mustard pretzels
    - counter
  - - Biscotti biscuits
    - storage box
  annotator_notes: Put fruits in the big bowl, pretzels on the counter, other snacks in the storage
    box, and drinks in the fridge.
  tags:
  - category
  - subcategory
  updated_annotator_notes: uh the grapes go in the fridge where the drinks go and um the mango stays
    in the big bowl and the biscotti go in tin two
  updated_placements:
  - - coke
    - fridge
  - - grapes
    - fridge
  - - mango
    - big bowl
  - - Chips Ahoy cookies
    - storage box
  - - chocolate-covered pretzels
    - counter
  - - seltzer water
    - fridge
  - - Dijon mustard pretzels
    - counter
  - - Biscotti biscuits
    - tin 2
