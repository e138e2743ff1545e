# Derived from the TidyBot benchmark (benchmark/scenarios.yml, commit c060278),
# MIT License, Copyright (c) 2023 Jimmy Wu -- see planner_pkg/data/LICENSE.tidybot-MIT.txt.
# Added fields (source_index, kind, updated_annotator_notes, updated_placements)
# are hand-authored for a held-out check of the offline planner on spoken and typed chat
# updates. Written 2026-12-15 by an evaluation-data helper session (worktree /work/setr at
# commit 178d202), written blind to the code by an evaluation-data helper: no Python under
# planner_pkg/ or test/, no lexicon or word list and no git diff, log or show was read while
# writing it (only docs/LANGUAGE.md, the gate pair README and YAML sets, the dynamic YAML files
# test/data/dynamic_*.yml and planner_pkg/data/dynamic_dev.yml, the dev pairs and
# planner_pkg/data/tidybot/ scenarios.yml and SOURCE.txt, for the format, the source indices and
# to avoid reuse). Every update sentence is new.
# Styles: 8 updates spoken (speech-recogniser output: lower case, no punctuation, fillers "um",
# "uh", "okay um so", "you know", "you know what", repeated words "the the", "the oats the
# oats", self-corrections "on the spice rack no wait in the spice drawer", "the baking tin i
# mean the red tin", number words "bin two", a merge "all the cookware goes in the right
# cabinet now like the the small ones too", swaps "just switch them", "so they kind of swap",
# a reason "so nothing drips on them", explicit keeps "the silverware stays in the top
# drawer", "the wheat stays on the bottom shelf", "the rest stays where it is") and 8 chat
# (typed: "n", "w", "r", "pls", "thx", "ty", "k?", "lol", "tmrw", typos "drawr", "teh", emoji,
# arrows "rice -> storage box", "-> oven drawer", "+" lists, asides in brackets with reasons,
# a tag question "..., right?", two long friendly messages where one or two sentences ask,
# explicit keeps "cutlery stays in the left drawr", "heavy stuff + meals stay put", "tea,
# sauces n pasta same as before", "gatorade can stay on the counter", "turnips can stay up
# top").
# Source indices (TidyBot list, 0-based, second half 48-95). Before this file 20 indices were
# used three times and 28 twice (52, 56, 58, 59, 62, 64, 65, 67, 68, 69, 70, 71, 73, 75, 76,
# 78, 79, 81, 82, 83, 85, 87, 88, 90, 91, 92, 94, 95). This file takes 16 twice-used ones:
# first all 12 whose latest use is the oldest (dynamic_spoken_chat_n: 59, 62, 67, 68, 76, 78,
# 81, 82, 85, 87, 88, 91), then 4 last used by dynamic_spoken_chat_o (the lowest indices that
# give the kinds and styles an 8/8 split: 52, 58, 65, 69); each gets the other kind of update
# than its most recent use and the other style (all those uses were spoken or chat):
#   spoken conflicting:  59, 81 (last: n chat refinement), 52, 58 (o chat refinement)
#   chat conflicting:    67, 87, 91 (n spoken refinement), 65 (o spoken refinement)
#   spoken refinement:   62, 76, 78, 82 (n chat conflicting)
#   chat refinement:     68, 85, 88 (n spoken conflicting), 69 (o spoken conflicting)
# Still used twice after this file: 56, 64, 70, 71, 73, 75, 79, 83, 90, 92, 94, 95.
# Conflicting entries keep TidyBot's receptacles (59, 81, 58, 87, 91 and 65 swap two of three,
# four or five categories; 67 moves vegetables in with the other ingredients and kitchen
# tools onto the appliances' counter; 52 merges the small cookware into the large cookware's
# cabinet); refinement entries move one to three narrower groups (a few objects) and list the
# receptacles the update adds at the end of receptacles. updated_annotator_notes is read on
# top of annotator_notes: categories it does not mention keep their original receptacle;
# updated_placements covers every unseen object.
# First run at commit 178d202 (before any change made after it): 0.835 (by style: spoken 0.865
# (conflicting 0.833, refinement 0.896), chat 0.806 (conflicting 0.850, refinement 0.762); by
# kind: conflicting 0.842, refinement 0.829).
#   Run once, 2026-12-15, from the worktree /work/setr at 178d202, PYTHONPATH set to it:
#   PYTHONPATH=/work/setr /work/main/.venv/bin/python -m planner_pkg.evaluation.cli dynamic \
#     --backend embedding --seed 0 --scenarios test/data/dynamic_spoken_chat_r.yml \
#     --no-progress --out /tmp/r_dyn
# Added to the repository by the lead (language_figures, the gate-planner contract test). A
# second run at d696861, after three front-end changes read off the dev sets, gave 0.842 /
# 0.829 again.
#   It ran all 16 scenarios (exit 0).
#   conflicting 0.842, refinement 0.829, all 0.835 (open loop 0.506 / 0.540, all 0.523).
#   By style: mean of scenario accuracies from results.json. 6 of 16 scenarios scored 1.000.
#   The set is frozen.
- source_index: 59
  kind: conflicting
  room: kitchen
  receptacles:
  - top drawer
  - middle drawer
  - bottom drawer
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
  updated_annotator_notes: okay um so the the kitchen tools go in the bottom drawer now and the cutting
    boards go up in the middle one you know just switch them and uh the silverware stays in the top drawer
  updated_placements:
  - - ladle
    - bottom drawer
  - - salad fork
    - top drawer
  - - bamboo cutting board
    - middle drawer
  - - glass cutting board
    - middle drawer
  - - turner
    - bottom drawer
  - - spoon
    - top drawer
- source_index: 81
  kind: conflicting
  room: pantry room
  receptacles:
  - top shelf
  - middle shelf
  - bottom shelf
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
  annotator_notes: Put powders on the top shelf, liquids on the middle shelf, and solids on the bottom
    shelf.
  tags:
  - attribute
  updated_annotator_notes: so um the the liquids go on the top shelf now and uh the powders come down
    to the middle shelf so nothing drips on them the solid stuff stays on the bottom
  updated_placements:
  - - olive oil
    - top shelf
  - - pumpkin seeds
    - bottom shelf
  - - cornstarch
    - middle shelf
  - - vinegar
    - top shelf
  - - oats
    - bottom shelf
  - - powdered sugar
    - middle shelf
- source_index: 52
  kind: conflicting
  room: kitchen
  receptacles:
  - left cabinet
  - right cabinet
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
  updated_annotator_notes: um you know what all the cookware goes in the right cabinet now like the the
    small ones too i need the left cabinet for something else
  updated_placements:
  - - mini loaf pan
    - right cabinet
  - - Dutch oven
    - right cabinet
  - - saucepan
    - right cabinet
  - - crock pot
    - right cabinet
- source_index: 58
  kind: conflicting
  room: kitchen
  receptacles:
  - shelf
  - cabinet
  - counter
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
  annotator_notes: Put baking ingredients on the shelf, baking appliances in the cabinet, and other ingredients
    on the counter.
  tags:
  - category
  - subcategory
  - function
  updated_annotator_notes: uh so the baking machines like the mixers and stuff go up on the shelf now
    and um the baking ingredients go in the the cabinet so they kind of swap and the other food stays
    on the counter
  updated_placements:
  - - kale
    - counter
  - - bread maker
    - shelf
  - - hand mixer
    - shelf
  - - chicken thigh
    - counter
  - - baking soda
    - cabinet
  - - flour
    - cabinet
- source_index: 67
  kind: conflicting
  room: kitchen
  receptacles:
  - cutting board
  - bowl
  - counter
  - left drawer
  - right drawer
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
  annotator_notes: Put vegetables on the cutting board, other ingredients in the bowl, kitchen appliances
    on the counter, cutlery in the left drawer, and kitchen tools in the right drawer.
  tags:
  - category
  - subcategory
  updated_annotator_notes: hey so im meal prepping all week 😅 veggies go in the bowl w the other ingredients
    now (need the cutting board clear) n kitchen tools on the counter pls, cutlery stays in the left drawr.
    ty!!
  updated_placements:
  - - slow cooker
    - counter
  - - steak knife
    - left drawer
  - - soup spoon
    - left drawer
  - - milk
    - bowl
  - - can opener
    - counter
  - - mixer
    - counter
  - - cilantro
    - bowl
  - - cheese
    - bowl
  - - air fryer
    - counter
  - - bok choy
    - bowl
- source_index: 87
  kind: conflicting
  room: pantry room
  receptacles:
  - bottom shelf
  - drawer
  - top shelf
  - middle shelf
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
  annotator_notes: Put heavy ingredients on the bottom shelf, seasonings in the drawer, packaged meals
    in the top shelf, and snacks on the middle shelf.
  tags:
  - category
  - attribute
  updated_annotator_notes: k so the kids found the snack shelf 🙄 snacks go in the drawer now n the seasonings
    on the middle shelf instead. heavy stuff + meals stay put, thx
  updated_placements:
  - - Nutter Butter cookies
    - drawer
  - - Campbell's chicken noodle soup
    - top shelf
  - - case of soda
    - bottom shelf
  - - star anise
    - middle shelf
  - - thyme
    - middle shelf
  - - Hershey's chocolate bar
    - drawer
  - - instant rice
    - top shelf
  - - case of pickle jars
    - bottom shelf
- source_index: 91
  kind: conflicting
  room: pantry room
  receptacles:
  - top rack
  - cabinet
  - storage box
  - shelf
  - floor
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
  annotator_notes: Put tea on the top rack, rice in the cabinet, snacks in the storage box, sauces on
    the shelf, and pasta on the floor.
  tags:
  - category
  updated_annotator_notes: 'ok new plan lol: rice -> storage box, snacks -> cabinet 🍿 (the box shuts tight
    n the ants found the rice 🐜) tea, sauces n pasta same as before, thx!!'
  updated_placements:
  - - sesame oil
    - shelf
  - - beef jerky
    - cabinet
  - - sushi rice
    - storage box
  - - herbal tea
    - top rack
  - - dried blueberries
    - cabinet
  - - Lipton loose tea
    - top rack
  - - penne
    - floor
  - - rigatoni
    - floor
  - - mustard
    - shelf
  - - basmati rice
    - storage box
- source_index: 65
  kind: conflicting
  room: kitchen
  receptacles:
  - cabinet
  - top drawer
  - shelf
  - stool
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
  updated_annotator_notes: 'hiya! quick switch: dishes on teh shelf now n the cookbooks + recipes go in
    the cabinet (grease keeps getting on them 😩). aprons stay on the stool, right?'
  updated_placements:
  - - baking cookbook
    - cabinet
  - - granite cutting board
    - top drawer
  - - denim apron
    - stool
  - - soup recipe
    - cabinet
  - - butcher knife
    - top drawer
  - - cup
    - shelf
  - - grill apron
    - stool
  - - plate
    - shelf
- source_index: 62
  kind: refinement
  room: kitchen
  receptacles:
  - top shelf
  - bottom shelf
  - cabinet
  - counter
  - crisper drawer
  - hutch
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
  annotator_notes: Put paper products on the top shelf, dinnerware on the bottom shelf, appliances in
    the cabinet, and ingredients on the counter.
  tags:
  - category
  - attribute
  updated_annotator_notes: okay um so the the veggies go in the crisper drawer now and uh the porcelain
    bowl the nice one goes in the hutch the other dishes stay on the bottom shelf
  updated_placements:
  - - soup bowl
    - bottom shelf
  - - onion
    - crisper drawer
  - - immersion blender
    - cabinet
  - - brown paper plate
    - top shelf
  - - coffee maker
    - cabinet
  - - broccoli
    - crisper drawer
  - - porcelain bowl
    - hutch
  - - table napkin
    - top shelf
- source_index: 76
  kind: refinement
  room: pantry room
  receptacles:
  - top shelf
  - bottom shelf
  - condiment caddy
  - red tin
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
  updated_annotator_notes: so uh the vinegar and the salad dressing go in the condiment caddy now and
    um the baking powder goes in the baking tin i mean the red tin the rest stays where it is
  updated_placements:
  - - vinegar
    - condiment caddy
  - - baking powder
    - red tin
  - - lemon extract
    - top shelf
  - - salad dressing
    - condiment caddy
- source_index: 78
  kind: refinement
  room: pantry room
  receptacles:
  - top shelf
  - middle shelf
  - bottom shelf
  - spice drawer
  - bin 2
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
  updated_annotator_notes: um the the garlic powder and the onion powder go on the spice rack no wait
    in the spice drawer and uh the quinoa goes in bin two the other grains stay on the bottom shelf
  updated_placements:
  - - garlic powder
    - spice drawer
  - - rolled oats
    - bottom shelf
  - - onion powder
    - spice drawer
  - - quinoa
    - bin 2
  - - nuts
    - middle shelf
  - - crackers
    - middle shelf
- source_index: 82
  kind: refinement
  room: pantry room
  receptacles:
  - bowl
  - top shelf
  - bottom shelf
  - veggie drawer
  - canister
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
  updated_annotator_notes: um so the fennel goes in the veggie drawer and uh the oats the oats go in the
    canister by the kettle the wheat stays on the bottom shelf
  updated_placements:
  - - oats
    - canister
  - - bay leaves
    - bowl
  - - fennel
    - veggie drawer
  - - mustard
    - top shelf
  - - BBQ sauce
    - top shelf
  - - wheat
    - bottom shelf
- source_index: 68
  kind: refinement
  room: kitchen
  receptacles:
  - drying rack
  - counter
  - cabinet
  - drawer
  - fridge
  - oven drawer
  - bbq box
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
  annotator_notes: Put dinnerware on the drying rack, baking pans on the counter, mixing bowls in the
    cabinet, kitchen tools in the drawer, and food in the fridge.
  tags:
  - category
  - subcategory
  updated_annotator_notes: cake tins (the bundt pan n the cake pan) -> oven drawer pls 🎂 n the meat tools,
    tenderizer + shredder, in the bbq box. all the rest stays put, ty!
  updated_placements:
  - - small mixing bowl
    - cabinet
  - - salad bowl
    - drying rack
  - - string cheese
    - fridge
  - - metal mixing bowl
    - cabinet
  - - meat tenderizer
    - bbq box
  - - Bundt pan
    - oven drawer
  - - kefir
    - fridge
  - - cake pan
    - oven drawer
  - - wine glass
    - drying rack
  - - meat shredder
    - bbq box
- source_index: 85
  kind: refinement
  room: pantry room
  receptacles:
  - large storage box
  - small storage container
  - rack
  - shelf
  - lunch bag
  - fridge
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
  annotator_notes: Put grains in the large storage box, spices in the small storage container, drinks
    on the rack, and ramen noodles on the shelf.
  tags:
  - category
  updated_annotator_notes: 'hiii 👋 hope ur week is going ok!! work is crazy lol so im bringing lunch in
    now: can the cup noodles go in my lunch bag? other ramen stays on the shelf. oh n lemonade in the
    fridge pls, its nicer cold 🍋 thx!!'
  updated_placements:
  - - Monster energy drink
    - rack
  - - black pepper
    - small storage container
  - - lemonade
    - fridge
  - - Nissin cup noodles
    - lunch bag
  - - nutmeg
    - small storage container
  - - Barilla pasta
    - large storage box
  - - Quaker oats
    - large storage box
  - - Maruchan ramen noodles
    - shelf
- source_index: 88
  kind: refinement
  room: pantry room
  receptacles:
  - top shelf
  - bottom shelf
  - fruit bowl
  - drawer
  - fridge
  - veg crate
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
  annotator_notes: Put fresh produce in the top shelf, non-perishable food items in the bottom shelf,
    fruits in the fruit bowl, and non-food items in the drawer.
  tags:
  - category
  - subcategory
  - attribute
  updated_annotator_notes: peaches r ripe so fridge pls 🍑 n the butternut squash goes in the veg crate,
    turnips can stay up top k?
  updated_placements:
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
    - fridge
  - - butternut squash
    - veg crate
- source_index: 69
  kind: refinement
  room: kitchen
  receptacles:
  - dining table
  - counter
  - storage rack
  - drawer
  - trash can
  - cooler
  - snack bowl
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
  updated_annotator_notes: party tmrw 🎉🎉 soda in the cooler pls, gatorade can stay on the counter. n pretzels
    in the snack bowl, chips stay on the table. thx!!
  updated_placements:
  - - BBQ sauce
    - storage rack
  - - soda
    - cooler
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
    - snack bowl
  - - potato masher
    - drawer
  - - zester
    - drawer
