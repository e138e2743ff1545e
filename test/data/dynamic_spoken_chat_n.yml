# Derived from the TidyBot benchmark (benchmark/scenarios.yml, commit c060278),
# MIT License, Copyright (c) 2023 Jimmy Wu -- see planner_pkg/data/LICENSE.tidybot-MIT.txt.
# Added fields (source_index, kind, updated_annotator_notes, updated_placements)
# are hand-authored for a held-out check of the offline planner on spoken and typed chat
# updates. Written 2026-12-15 by an evaluation-data helper session (branch setn), written
# blind to the code by an evaluation-data helper: no Python of the project and no lexicon or
# word list was read while writing it.
# Styles: 8 updates spoken (speech-recogniser output: lower case, no punctuation, fillers
# "um", "uh", "okay so", "like", repeated words "the the", "the pots the pots", "the
# chocolate the chocolate bars", self-corrections "on the counter no wait on the drying rack",
# "under the counter no wait in the lower cupboard", "so basically they trade places", number
# words "bin two", explicit keeps "the veggies stay on the counter", "just the herbal one") and
# 8 chat (typed: "n", "pls", "thx", "ty", "r", "k?", "obv", "lol", "2" for too, "4" for for,
# typos "bottm", "drawr", emoji, an arrow "olive oil → the door rack", a tag question
# "..., right?", chit-chat asides in brackets, explicit keeps "vinegar can stay on the middle
# shelf", "paper stuff + dishes stay where they r").
# Source indices (TidyBot list, 0-based, second half 48-95). Every index 48-95 was used once
# by dynamic_unseen2/3, dynamic_spoken and dynamic_chat, and 16 were used a second time by
# dynamic_spoken_chat_m; this file takes 16 of the 32 still used only once (the least used),
# each with the other kind of update than its one earlier use and the other style (an index
# first used in dynamic_chat gets a spoken update here, one from dynamic_spoken a chat
# update), all with new wording:
#   conflicting (earlier a refinement): spoken 66, 68, 85, 88 (dynamic_chat);
#                                       chat 62, 76, 78, 82 (dynamic_spoken)
#   refinement (earlier conflicting):   spoken 67, 84, 87, 91 (dynamic_chat);
#                                       chat 55, 59, 63, 81 (dynamic_spoken)
# Still used only once after this file: 52, 56, 58, 64, 65, 69, 70, 71, 73, 75, 79, 83, 90,
# 92, 94, 95.
# Conflicting entries keep TidyBot's receptacles (each moves two categories, most as a swap);
# refinement entries move one or two narrower groups and list the receptacles the update adds
# at the end of receptacles. updated_annotator_notes is read on top of annotator_notes:
# categories it does not mention keep their original receptacle; updated_placements covers
# every unseen object.
# First run, 2026-12-15, before any code change for this set (main at 4596a0f; run from the
# branch setn worktree, same code), run once:
#   python -m planner_pkg.evaluation.cli dynamic --backend embedding --seed 0 \
#     --scenarios test/data/dynamic_spoken_chat_n.yml --no-progress --out /tmp/n_dyn
#   conflicting 0.716, refinement 0.857, all 0.786 (open loop 0.411 / 0.621, all 0.516).
#   By style (mean of scenario accuracies from results.json): spoken 0.875 (conflicting
#   0.806, refinement 0.944), chat 0.698 (conflicting 0.625, refinement 0.771).
#   Weakest: chat 82 0.333 (the sauces/grains swap not applied at all), chat 76 0.500
#   ("everything else top shelf" not applied), spoken 68 0.600 (the dishes and two kitchen
#   tools sent to the drying rack with the mixing bowls), chat 81 and 78 0.667. The set is
#   frozen.
- source_index: 55
  kind: refinement
  room: kitchen
  receptacles:
  - bin 1
  - trash can
  - bin 2
  - freezer
  - fridge
  seen_objects:
  - salad spoon
  - compostable fork
  - tomato
  - paper plate
  - boxed pasta
  - steak knife
  seen_placements:
  - - salad spoon
    - bin 1
  - - compostable fork
    - trash can
  - - tomato
    - bin 2
  - - paper plate
    - trash can
  - - boxed pasta
    - bin 2
  - - steak knife
    - bin 1
  unseen_objects:
  - butter knife
  - fork
  - yogurt
  - ice cream
  - disposable spoon
  - plastic cup
  unseen_placements:
  - - butter knife
    - bin 1
  - - fork
    - bin 1
  - - yogurt
    - bin 2
  - - ice cream
    - bin 2
  - - disposable spoon
    - trash can
  - - plastic cup
    - trash can
  annotator_notes: Put cutlery in bin 1, disposable dinnerware in the trash can, and food in bin 2.
  tags:
  - category
  updated_annotator_notes: frozen stuff like ice cream goes in the freezer obv 🍦 n the yogurt in the fridge.
    rest of the food bin 2 still thx
  updated_placements:
  - - butter knife
    - bin 1
  - - fork
    - bin 1
  - - yogurt
    - fridge
  - - ice cream
    - freezer
  - - disposable spoon
    - trash can
  - - plastic cup
    - trash can
- source_index: 59
  kind: refinement
  room: kitchen
  receptacles:
  - top drawer
  - middle drawer
  - bottom drawer
  - counter
  - utensil jar
  seen_objects:
  - fork
  - fruit cutting board
  - wooden cutting board
  - whisk
  - spatula
  - knife
  seen_placements:
  - - fork
    - top drawer
  - - fruit cutting board
    - bottom drawer
  - - wooden cutting board
    - bottom drawer
  - - whisk
    - middle drawer
  - - spatula
    - middle drawer
  - - knife
    - top drawer
  unseen_objects:
  - ladle
  - salad fork
  - bamboo cutting board
  - glass cutting board
  - turner
  - spoon
  unseen_placements:
  - - ladle
    - middle drawer
  - - salad fork
    - top drawer
  - - bamboo cutting board
    - bottom drawer
  - - glass cutting board
    - bottom drawer
  - - turner
    - middle drawer
  - - spoon
    - top drawer
  annotator_notes: Put silverware in the top drawer, kitchen tools in the middle drawer, and cutting boards
    in the bottom drawer.
  tags:
  - category
  updated_annotator_notes: the glass cutting board is 2 heavy 4 the drawer lol, pls just leave it on the counter.
    n ladles go in the utensil jar now, other tools stay in the middle drawr
  updated_placements:
  - - ladle
    - utensil jar
  - - salad fork
    - top drawer
  - - bamboo cutting board
    - bottom drawer
  - - glass cutting board
    - counter
  - - turner
    - middle drawer
  - - spoon
    - top drawer
- source_index: 62
  kind: conflicting
  room: kitchen
  receptacles:
  - top shelf
  - bottom shelf
  - cabinet
  - counter
  seen_objects:
  - Vitamix blender
  - carrots
  - food processor
  - mug
  - sour cream
  - paper plate
  - plate
  - napkin
  seen_placements:
  - - Vitamix blender
    - cabinet
  - - carrots
    - counter
  - - food processor
    - cabinet
  - - mug
    - bottom shelf
  - - sour cream
    - counter
  - - paper plate
    - top shelf
  - - plate
    - bottom shelf
  - - napkin
    - top shelf
  unseen_objects:
  - soup bowl
  - onion
  - immersion blender
  - brown paper plate
  - coffee maker
  - broccoli
  - porcelain bowl
  - table napkin
  unseen_placements:
  - - soup bowl
    - bottom shelf
  - - onion
    - counter
  - - immersion blender
    - cabinet
  - - brown paper plate
    - top shelf
  - - coffee maker
    - cabinet
  - - broccoli
    - counter
  - - porcelain bowl
    - bottom shelf
  - - table napkin
    - top shelf
  annotator_notes: Put paper products on the top shelf, dinnerware on the bottom shelf, appliances in the cabinet,
    and ingredients on the counter.
  tags:
  - category
  - attribute
  updated_annotator_notes: 'hey! switching things up lol: appliances on the counter now, veggies n stuff go
    in the cabinet. paper stuff + dishes stay where they r 👍'
  updated_placements:
  - - soup bowl
    - bottom shelf
  - - onion
    - cabinet
  - - immersion blender
    - counter
  - - brown paper plate
    - top shelf
  - - coffee maker
    - counter
  - - broccoli
    - cabinet
  - - porcelain bowl
    - bottom shelf
  - - table napkin
    - top shelf
- source_index: 63
  kind: refinement
  room: kitchen
  receptacles:
  - basket
  - rack
  - top cabinet
  - bottom cabinet
  - counter
  - sink cabinet
  seen_objects:
  - Instant Pot
  - bleach
  - sugar
  - soup spoon
  - Clorox wipes
  - Dutch oven
  - gravy powder
  - dinner fork
  seen_placements:
  - - Instant Pot
    - top cabinet
  - - bleach
    - bottom cabinet
  - - sugar
    - rack
  - - soup spoon
    - basket
  - - Clorox wipes
    - bottom cabinet
  - - Dutch oven
    - top cabinet
  - - gravy powder
    - rack
  - - dinner fork
    - basket
  unseen_objects:
  - steak seasoning
  - spoon
  - Windex
  - egg poacher
  - yeast
  - Swiffer wet pad
  - rice cooker
  - steak knife
  unseen_placements:
  - - steak seasoning
    - rack
  - - spoon
    - basket
  - - Windex
    - bottom cabinet
  - - egg poacher
    - top cabinet
  - - yeast
    - rack
  - - Swiffer wet pad
    - bottom cabinet
  - - rice cooker
    - top cabinet
  - - steak knife
    - basket
  annotator_notes: Put utensils in the basket, ingredients on the rack, cookware in the top cabinet, and cleaning
    supplies in the bottom cabinet.
  tags:
  - category
  - function
  updated_annotator_notes: 'quick one: the rice cooker lives on the counter now (way 2 big 4 the cabinet 😅)
    n sprays like windex go in the sink cabinet. wipes n pads stay in the bottom cabinet ty'
  updated_placements:
  - - steak seasoning
    - rack
  - - spoon
    - basket
  - - Windex
    - sink cabinet
  - - egg poacher
    - top cabinet
  - - yeast
    - rack
  - - Swiffer wet pad
    - bottom cabinet
  - - rice cooker
    - counter
  - - steak knife
    - basket
- source_index: 66
  kind: conflicting
  room: kitchen
  receptacles:
  - top drawer
  - counter
  - hanging rack
  - bucket
  - storage box
  seen_objects:
  - shallot
  - potato
  - stock pot
  - stainless steel pot
  - Wheat Thins crackers
  - bamboo cutting board
  - soup spoon
  - rice crackers
  - paring knife
  - fork
  seen_placements:
  - - shallot
    - counter
  - - potato
    - counter
  - - stock pot
    - hanging rack
  - - stainless steel pot
    - hanging rack
  - - Wheat Thins crackers
    - storage box
  - - bamboo cutting board
    - top drawer
  - - soup spoon
    - bucket
  - - rice crackers
    - storage box
  - - paring knife
    - top drawer
  - - fork
    - bucket
  unseen_objects:
  - lobster cracker tool
  - serrated knife
  - aluminum pot
  - oatmeal cookie
  - celery
  - shellfish fork
  - copper pot
  - garlic
  - chocolate chip cookie
  - wood cutting board
  unseen_placements:
  - - lobster cracker tool
    - bucket
  - - serrated knife
    - top drawer
  - - aluminum pot
    - hanging rack
  - - oatmeal cookie
    - storage box
  - - celery
    - counter
  - - shellfish fork
    - bucket
  - - copper pot
    - hanging rack
  - - garlic
    - counter
  - - chocolate chip cookie
    - storage box
  - - wood cutting board
    - top drawer
  annotator_notes: Put cutting boards and knives in the top drawer, vegetables on the counter, pots on the
    hanging rack, cutlery in the bucket, and other snacks in the storage box.
  tags:
  - category
  - multiple categories
  - subcategory
  updated_annotator_notes: okay so um the pots the pots go in the bucket now and the forks and spoons and all
    the cutlery uh goes up on the hanging rack and the veggies stay on the counter
  updated_placements:
  - - lobster cracker tool
    - hanging rack
  - - serrated knife
    - top drawer
  - - aluminum pot
    - bucket
  - - oatmeal cookie
    - storage box
  - - celery
    - counter
  - - shellfish fork
    - hanging rack
  - - copper pot
    - bucket
  - - garlic
    - counter
  - - chocolate chip cookie
    - storage box
  - - wood cutting board
    - top drawer
- source_index: 67
  kind: refinement
  room: kitchen
  receptacles:
  - cutting board
  - bowl
  - counter
  - left drawer
  - right drawer
  - fridge
  - lower cupboard
  seen_objects:
  - egg
  - toaster oven
  - napa cabbage
  - whisk
  - butter knife
  - measuring cup
  - fork
  - meat
  - potato
  - blender
  seen_placements:
  - - egg
    - bowl
  - - toaster oven
    - counter
  - - napa cabbage
    - cutting board
  - - whisk
    - right drawer
  - - butter knife
    - left drawer
  - - measuring cup
    - right drawer
  - - fork
    - left drawer
  - - meat
    - bowl
  - - potato
    - cutting board
  - - blender
    - counter
  unseen_objects:
  - slow cooker
  - steak knife
  - soup spoon
  - milk
  - can opener
  - mixer
  - cilantro
  - cheese
  - air fryer
  - bok choy
  unseen_placements:
  - - slow cooker
    - counter
  - - steak knife
    - left drawer
  - - soup spoon
    - left drawer
  - - milk
    - bowl
  - - can opener
    - right drawer
  - - mixer
    - right drawer
  - - cilantro
    - cutting board
  - - cheese
    - bowl
  - - air fryer
    - counter
  - - bok choy
    - cutting board
  annotator_notes: Put vegetables on the cutting board, other ingredients in the bowl, kitchen appliances on
    the counter, cutlery in the left drawer, and kitchen tools in the right drawer.
  tags:
  - category
  - subcategory
  updated_annotator_notes: oh and um the dairy stuff like the milk and the cheese goes in the fridge and the
    slow cooker and the air fryer go under the counter no wait in the lower cupboard
  updated_placements:
  - - slow cooker
    - lower cupboard
  - - steak knife
    - left drawer
  - - soup spoon
    - left drawer
  - - milk
    - fridge
  - - can opener
    - right drawer
  - - mixer
    - right drawer
  - - cilantro
    - cutting board
  - - cheese
    - fridge
  - - air fryer
    - lower cupboard
  - - bok choy
    - cutting board
- source_index: 68
  kind: conflicting
  room: kitchen
  receptacles:
  - drying rack
  - counter
  - cabinet
  - drawer
  - fridge
  seen_objects:
  - can opener
  - plate
  - milk
  - baking pan
  - glass mixing bowl
  - soup bowl
  - plastic mixing bowl
  - peeler
  - baking pan 2
  - tofu
  seen_placements:
  - - can opener
    - drawer
  - - plate
    - drying rack
  - - milk
    - fridge
  - - baking pan
    - counter
  - - glass mixing bowl
    - cabinet
  - - soup bowl
    - drying rack
  - - plastic mixing bowl
    - cabinet
  - - peeler
    - drawer
  - - baking pan 2
    - counter
  - - tofu
    - fridge
  unseen_objects:
  - small mixing bowl
  - salad bowl
  - string cheese
  - metal mixing bowl
  - meat tenderizer
  - Bundt pan
  - kefir
  - cake pan
  - wine glass
  - meat shredder
  unseen_placements:
  - - small mixing bowl
    - cabinet
  - - salad bowl
    - drying rack
  - - string cheese
    - fridge
  - - metal mixing bowl
    - cabinet
  - - meat tenderizer
    - drawer
  - - Bundt pan
    - counter
  - - kefir
    - fridge
  - - cake pan
    - counter
  - - wine glass
    - drying rack
  - - meat shredder
    - drawer
  annotator_notes: Put dinnerware on the drying rack, baking pans on the counter, mixing bowls in the cabinet,
    kitchen tools in the drawer, and food in the fridge.
  tags:
  - category
  - subcategory
  updated_annotator_notes: so uh the mixing bowls go on the counter no wait on the drying rack and the dishes
    like the plates and the glasses they go in the cabinet now
  updated_placements:
  - - small mixing bowl
    - drying rack
  - - salad bowl
    - cabinet
  - - string cheese
    - fridge
  - - metal mixing bowl
    - drying rack
  - - meat tenderizer
    - drawer
  - - Bundt pan
    - counter
  - - kefir
    - fridge
  - - cake pan
    - counter
  - - wine glass
    - cabinet
  - - meat shredder
    - drawer
- source_index: 76
  kind: conflicting
  room: pantry room
  receptacles:
  - top shelf
  - bottom shelf
  seen_objects:
  - canned salmon
  - all-purpose flour
  - hot sauce
  - sugar
  seen_placements:
  - - canned salmon
    - bottom shelf
  - - all-purpose flour
    - top shelf
  - - hot sauce
    - bottom shelf
  - - sugar
    - top shelf
  unseen_objects:
  - vinegar
  - baking powder
  - lemon extract
  - salad dressing
  unseen_placements:
  - - vinegar
    - bottom shelf
  - - baking powder
    - top shelf
  - - lemon extract
    - top shelf
  - - salad dressing
    - bottom shelf
  annotator_notes: Put baking ingredients on the top shelf and other ingredients on the bottom shelf.
  tags:
  - category
  - subcategory
  - function
  updated_annotator_notes: baking stuff on the bottom shelf from now on, everything else top shelf k? thx
  updated_placements:
  - - vinegar
    - top shelf
  - - baking powder
    - bottom shelf
  - - lemon extract
    - bottom shelf
  - - salad dressing
    - top shelf
- source_index: 78
  kind: conflicting
  room: pantry room
  receptacles:
  - top shelf
  - middle shelf
  - bottom shelf
  seen_objects:
  - brown rice
  - fruit gummy
  - paprika
  - chips
  - cumin
  - steel cut oats
  seen_placements:
  - - brown rice
    - bottom shelf
  - - fruit gummy
    - middle shelf
  - - paprika
    - top shelf
  - - chips
    - middle shelf
  - - cumin
    - top shelf
  - - steel cut oats
    - bottom shelf
  unseen_objects:
  - garlic powder
  - rolled oats
  - onion powder
  - quinoa
  - nuts
  - crackers
  unseen_placements:
  - - garlic powder
    - top shelf
  - - rolled oats
    - bottom shelf
  - - onion powder
    - top shelf
  - - quinoa
    - bottom shelf
  - - nuts
    - middle shelf
  - - crackers
    - middle shelf
  annotator_notes: Put spices on the top shelf, snacks on the middle shelf, and grains on the bottom shelf.
  tags:
  - category
  - function
  updated_annotator_notes: ok so my kid keeps climbing up 4 the chips 🙄 snacks go on the top shelf now n spices
    on the middle shelf pls. grains stay on the bottm
  updated_placements:
  - - garlic powder
    - middle shelf
  - - rolled oats
    - bottom shelf
  - - onion powder
    - middle shelf
  - - quinoa
    - bottom shelf
  - - nuts
    - top shelf
  - - crackers
    - top shelf
- source_index: 81
  kind: refinement
  room: pantry room
  receptacles:
  - top shelf
  - middle shelf
  - bottom shelf
  - door rack
  - seed jar
  seen_objects:
  - ground cinnamon
  - potato starch
  - soy sauce
  - canned chicken
  - chicken stock
  - pasta
  seen_placements:
  - - ground cinnamon
    - top shelf
  - - potato starch
    - top shelf
  - - soy sauce
    - middle shelf
  - - canned chicken
    - bottom shelf
  - - chicken stock
    - middle shelf
  - - pasta
    - bottom shelf
  unseen_objects:
  - olive oil
  - pumpkin seeds
  - cornstarch
  - vinegar
  - oats
  - powdered sugar
  unseen_placements:
  - - olive oil
    - middle shelf
  - - pumpkin seeds
    - bottom shelf
  - - cornstarch
    - top shelf
  - - vinegar
    - middle shelf
  - - oats
    - bottom shelf
  - - powdered sugar
    - top shelf
  annotator_notes: Put powders on the top shelf, liquids on the middle shelf, and solids on the bottom shelf.
  tags:
  - attribute
  updated_annotator_notes: olive oil → the door rack, pumpkin seeds in the seed jar pls. vinegar can stay on
    the middle shelf. thx!! 😊
  updated_placements:
  - - olive oil
    - door rack
  - - pumpkin seeds
    - seed jar
  - - cornstarch
    - top shelf
  - - vinegar
    - middle shelf
  - - oats
    - bottom shelf
  - - powdered sugar
    - top shelf
- source_index: 82
  kind: conflicting
  room: pantry room
  receptacles:
  - bowl
  - top shelf
  - bottom shelf
  seen_objects:
  - barley
  - rice
  - garlic
  - mayonnaise
  - salad dressing
  - thyme
  seen_placements:
  - - barley
    - bottom shelf
  - - rice
    - bottom shelf
  - - garlic
    - bowl
  - - mayonnaise
    - top shelf
  - - salad dressing
    - top shelf
  - - thyme
    - bowl
  unseen_objects:
  - oats
  - bay leaves
  - fennel
  - mustard
  - BBQ sauce
  - wheat
  unseen_placements:
  - - oats
    - bottom shelf
  - - bay leaves
    - bowl
  - - fennel
    - bowl
  - - mustard
    - top shelf
  - - BBQ sauce
    - top shelf
  - - wheat
    - bottom shelf
  annotator_notes: Put aromatics in the bowl, sauces in the top shelf, and grains in the bottom shelf.
  tags:
  - category
  - function
  updated_annotator_notes: sauces bottom shelf, grains top shelf pls (the sauce bottles keep tipping over lol).
    herbs n garlic stay in the bowl, right?
  updated_placements:
  - - oats
    - top shelf
  - - bay leaves
    - bowl
  - - fennel
    - bowl
  - - mustard
    - bottom shelf
  - - BBQ sauce
    - bottom shelf
  - - wheat
    - top shelf
- source_index: 84
  kind: refinement
  room: pantry room
  receptacles:
  - box
  - floor
  - shelf
  - basket
  - cooler
  - snack jar
  seen_objects:
  - Pringles potato chips
  - Fanta can
  - Arizona iced tea can
  - Dasani water
  - Gatorade
  - Jell-O pudding cups
  - pumpkin
  - kale
  seen_placements:
  - - Pringles potato chips
    - basket
  - - Fanta can
    - floor
  - - Arizona iced tea can
    - floor
  - - Dasani water
    - shelf
  - - Gatorade
    - shelf
  - - Jell-O pudding cups
    - basket
  - - pumpkin
    - box
  - - kale
    - box
  unseen_objects:
  - Tropicana juice bottle
  - broccoli
  - Triscuit crackers
  - trail mix
  - zucchini
  - Coca-Cola can
  - Smartwater
  - Red Bull can
  unseen_placements:
  - - Tropicana juice bottle
    - shelf
  - - broccoli
    - box
  - - Triscuit crackers
    - basket
  - - trail mix
    - basket
  - - zucchini
    - box
  - - Coca-Cola can
    - floor
  - - Smartwater
    - shelf
  - - Red Bull can
    - floor
  annotator_notes: Put vegetables in the box, canned drinks on the floor, bottled drinks on the shelf, and
    snacks in the basket.
  tags:
  - category
  - attribute
  updated_annotator_notes: um so the energy drinks like the red bull go in the cooler and uh the trail mix
    goes in the the snack jar the other snacks stay in the basket
  updated_placements:
  - - Tropicana juice bottle
    - shelf
  - - broccoli
    - box
  - - Triscuit crackers
    - basket
  - - trail mix
    - snack jar
  - - zucchini
    - box
  - - Coca-Cola can
    - floor
  - - Smartwater
    - shelf
  - - Red Bull can
    - cooler
- source_index: 85
  kind: conflicting
  room: pantry room
  receptacles:
  - large storage box
  - small storage container
  - rack
  - shelf
  seen_objects:
  - Nestea iced tea
  - kombucha
  - dried oregano
  - couscous
  - Sapporo Ichiban noodles
  - paprika
  - Nongshim ramen noodles
  - jasmine rice
  seen_placements:
  - - Nestea iced tea
    - rack
  - - kombucha
    - rack
  - - dried oregano
    - small storage container
  - - couscous
    - large storage box
  - - Sapporo Ichiban noodles
    - shelf
  - - paprika
    - small storage container
  - - Nongshim ramen noodles
    - shelf
  - - jasmine rice
    - large storage box
  unseen_objects:
  - Monster energy drink
  - black pepper
  - lemonade
  - Nissin cup noodles
  - nutmeg
  - Barilla pasta
  - Quaker oats
  - Maruchan ramen noodles
  unseen_placements:
  - - Monster energy drink
    - rack
  - - black pepper
    - small storage container
  - - lemonade
    - rack
  - - Nissin cup noodles
    - shelf
  - - nutmeg
    - small storage container
  - - Barilla pasta
    - large storage box
  - - Quaker oats
    - large storage box
  - - Maruchan ramen noodles
    - shelf
  annotator_notes: Put grains in the large storage box, spices in the small storage container, drinks on the
    rack, and ramen noodles on the shelf.
  tags:
  - category
  updated_annotator_notes: um the drinks go on the shelf from now on and uh the ramen the ramen noodles go
    on the rack so basically they trade places
  updated_placements:
  - - Monster energy drink
    - shelf
  - - black pepper
    - small storage container
  - - lemonade
    - shelf
  - - Nissin cup noodles
    - rack
  - - nutmeg
    - small storage container
  - - Barilla pasta
    - large storage box
  - - Quaker oats
    - large storage box
  - - Maruchan ramen noodles
    - rack
- source_index: 87
  kind: refinement
  room: pantry room
  receptacles:
  - bottom shelf
  - drawer
  - top shelf
  - middle shelf
  - candy tin
  - bin 2
  seen_objects:
  - Kraft macaroni and cheese
  - large bag of rice
  - box of canned beans
  - coriander
  - Progresso Vegetable Soup
  - Rold Gold pretzels
  - dill seed
  - Planters peanuts
  seen_placements:
  - - Kraft macaroni and cheese
    - top shelf
  - - large bag of rice
    - bottom shelf
  - - box of canned beans
    - bottom shelf
  - - coriander
    - drawer
  - - Progresso Vegetable Soup
    - top shelf
  - - Rold Gold pretzels
    - middle shelf
  - - dill seed
    - drawer
  - - Planters peanuts
    - middle shelf
  unseen_objects:
  - Nutter Butter cookies
  - Campbell's chicken noodle soup
  - case of soda
  - star anise
  - thyme
  - Hershey's chocolate bar
  - instant rice
  - case of pickle jars
  unseen_placements:
  - - Nutter Butter cookies
    - middle shelf
  - - Campbell's chicken noodle soup
    - top shelf
  - - case of soda
    - bottom shelf
  - - star anise
    - drawer
  - - thyme
    - drawer
  - - Hershey's chocolate bar
    - middle shelf
  - - instant rice
    - top shelf
  - - case of pickle jars
    - bottom shelf
  annotator_notes: Put heavy ingredients on the bottom shelf, seasonings in the drawer, packaged meals in the
    top shelf, and snacks on the middle shelf.
  tags:
  - category
  - attribute
  updated_annotator_notes: uh the chocolate the chocolate bars go in the candy tin and the soups stay on the
    top shelf but the the instant rice goes in bin two
  updated_placements:
  - - Nutter Butter cookies
    - middle shelf
  - - Campbell's chicken noodle soup
    - top shelf
  - - case of soda
    - bottom shelf
  - - star anise
    - drawer
  - - thyme
    - drawer
  - - Hershey's chocolate bar
    - candy tin
  - - instant rice
    - bin 2
  - - case of pickle jars
    - bottom shelf
- source_index: 88
  kind: conflicting
  room: pantry room
  receptacles:
  - top shelf
  - bottom shelf
  - fruit bowl
  - drawer
  seen_objects:
  - apples
  - jarred ham
  - stainless steel pot
  - lemons
  - eggplant
  - canned tomatoes
  - bell peppers
  - napkins
  seen_placements:
  - - apples
    - fruit bowl
  - - jarred ham
    - bottom shelf
  - - stainless steel pot
    - drawer
  - - lemons
    - fruit bowl
  - - eggplant
    - top shelf
  - - canned tomatoes
    - bottom shelf
  - - bell peppers
    - top shelf
  - - napkins
    - drawer
  unseen_objects:
  - tongs
  - canned barley soup
  - pineapple
  - jar of marinara sauce
  - paper towels
  - turnips
  - peaches
  - butternut squash
  unseen_placements:
  - - tongs
    - drawer
  - - canned barley soup
    - bottom shelf
  - - pineapple
    - fruit bowl
  - - jar of marinara sauce
    - bottom shelf
  - - paper towels
    - drawer
  - - turnips
    - top shelf
  - - peaches
    - fruit bowl
  - - butternut squash
    - top shelf
  annotator_notes: Put fresh produce in the top shelf, non-perishable food items in the bottom shelf, fruits
    in the fruit bowl, and non-food items in the drawer.
  tags:
  - category
  - subcategory
  - attribute
  updated_annotator_notes: okay so like the fresh veggies go on the bottom shelf now and the cans and jars
    and stuff that keeps uh they go up on the top shelf the fruit stays in the fruit bowl
  updated_placements:
  - - tongs
    - drawer
  - - canned barley soup
    - top shelf
  - - pineapple
    - fruit bowl
  - - jar of marinara sauce
    - top shelf
  - - paper towels
    - drawer
  - - turnips
    - bottom shelf
  - - peaches
    - fruit bowl
  - - butternut squash
    - bottom shelf
- source_index: 91
  kind: refinement
  room: pantry room
  receptacles:
  - top rack
  - cabinet
  - storage box
  - shelf
  - floor
  - spice caddy
  - tea tin
  seen_objects:
  - farfalle
  - fish sauce
  - Twinings tea leaves
  - macaroni
  - wild rice
  - Ritz crackers
  - white rice
  - Heinz ketchup
  - black tea
  - air-popped popcorn
  seen_placements:
  - - farfalle
    - floor
  - - fish sauce
    - shelf
  - - Twinings tea leaves
    - top rack
  - - macaroni
    - floor
  - - wild rice
    - cabinet
  - - Ritz crackers
    - storage box
  - - white rice
    - cabinet
  - - Heinz ketchup
    - shelf
  - - black tea
    - top rack
  - - air-popped popcorn
    - storage box
  unseen_objects:
  - sesame oil
  - beef jerky
  - sushi rice
  - herbal tea
  - dried blueberries
  - Lipton loose tea
  - penne
  - rigatoni
  - mustard
  - basmati rice
  unseen_placements:
  - - sesame oil
    - shelf
  - - beef jerky
    - storage box
  - - sushi rice
    - cabinet
  - - herbal tea
    - top rack
  - - dried blueberries
    - storage box
  - - Lipton loose tea
    - top rack
  - - penne
    - floor
  - - rigatoni
    - floor
  - - mustard
    - shelf
  - - basmati rice
    - cabinet
  annotator_notes: Put tea on the top rack, rice in the cabinet, snacks in the storage box, sauces on the shelf,
    and pasta on the floor.
  tags:
  - category
  updated_annotator_notes: okay so the sesame oil goes in the spice caddy by the stove and um the herbal tea
    goes in the tea tin just the herbal one the the other teas stay on the top rack
  updated_placements:
  - - sesame oil
    - spice caddy
  - - beef jerky
    - storage box
  - - sushi rice
    - cabinet
  - - herbal tea
    - tea tin
  - - dried blueberries
    - storage box
  - - Lipton loose tea
    - top rack
  - - penne
    - floor
  - - rigatoni
    - floor
  - - mustard
    - shelf
  - - basmati rice
    - cabinet
