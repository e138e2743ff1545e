# Derived from the TidyBot benchmark (benchmark/scenarios.yml, commit c060278),
# MIT License, Copyright (c) 2023 Jimmy Wu -- see planner_pkg/data/LICENSE.tidybot-MIT.txt.
# Added fields (source_index, kind, updated_annotator_notes, updated_placements)
# are hand-authored for a held-out check of the offline planner on spoken updates. Written
# 2026-12-15 by an evaluation-data helper session (issue 10, branch issue10-sets), blind to
# the planner's code: no Python of the project was read while writing it.
# Style: spoken, as a speech recogniser would hand it over: all lower case, no punctuation,
# fillers ("um", "uh", "like", "okay so", "you know"), repeated words ("the the", "the
# blenders the blenders"), self-corrections where the later receptacle counts ("in the
# trash can no wait in bin one", "the middle or rather the bottom drawer", "the right no
# sorry the left cabinet", "not the top cabinet the bottom one", "i mean yeah swap those
# two"), number words for numbered receptacles ("bin two" for bin 2), references back
# ("where the snacks go", "the same place as the measuring cups"), run-ons ("and then").
# Source indices (TidyBot list, 0-based, all from the second half 48-95, none used in
# planner_pkg/data/dynamic_dev.yml, test/data/dynamic_unseen2.yml,
# test/data/dynamic_unseen3.yml or test/data/dynamic_chat.yml):
#   conflicting: 52, 55, 58, 59, 63, 79, 81, 83
#   refinement:  56, 62, 64, 73, 76, 78, 80, 82
# Refinement entries list the receptacles the update adds at the end of receptacles.
# updated_annotator_notes is read on top of annotator_notes: categories it does not
# mention keep their original receptacle; updated_placements covers every unseen object.
# First run, before any code change for this set (main at bf66ec4, no speech front end):
#   python -m planner_pkg.evaluation.cli dynamic --backend embedding --seed 0 \
#     --scenarios test/data/dynamic_spoken.yml --no-progress
#   conflicting 0.589, refinement 0.802 (open loop 0.307 / 0.594). The set is frozen.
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
  updated_annotator_notes: okay so um the small pots and pans go in the right cabinet now and the big
    ones go in the right no sorry the left cabinet
  updated_placements:
  - - mini loaf pan
    - right cabinet
  - - Dutch oven
    - left cabinet
  - - saucepan
    - right cabinet
  - - crock pot
    - left cabinet
- source_index: 55
  kind: conflicting
  room: kitchen
  receptacles:
  - bin 1
  - trash can
  - bin 2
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
  updated_annotator_notes: okay so um the the cutlery goes in bin two now and the food goes in the trash
    can no wait in bin one and uh the disposable stuff stays in the trash can
  updated_placements:
  - - butter knife
    - bin 2
  - - fork
    - bin 2
  - - yogurt
    - bin 1
  - - ice cream
    - bin 1
  - - disposable spoon
    - trash can
  - - plastic cup
    - trash can
- source_index: 56
  kind: refinement
  room: kitchen
  receptacles:
  - counter
  - table
  - fridge
  - windowsill
  - drawer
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
  annotator_notes: Put decorative items on the counter, kitchen accessories on the table, and food in
    the fridge.
  tags:
  - category
  updated_annotator_notes: oh and um the candles go on the windowsill and uh all the openers you know
    the openers go in the drawer the rest of the kitchen stuff can stay on the table
  updated_placements:
  - - lemonade
    - fridge
  - - candle
    - windowsill
  - - sculpture
    - counter
  - - salad
    - fridge
  - - wine opener
    - drawer
  - - can opener
    - drawer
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
  updated_annotator_notes: uh so actually the baking ingredients go on the counter and like the other
    ingredients go on the the shelf and the appliances can stay in the cabinet
  updated_placements:
  - - kale
    - shelf
  - - bread maker
    - cabinet
  - - hand mixer
    - cabinet
  - - chicken thigh
    - shelf
  - - baking soda
    - counter
  - - flour
    - counter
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
  updated_annotator_notes: so uh the cutting boards go in the top drawer now and the silverware goes in
    the the middle or rather the bottom drawer and the tools stay in the middle one
  updated_placements:
  - - ladle
    - middle drawer
  - - salad fork
    - bottom drawer
  - - bamboo cutting board
    - top drawer
  - - glass cutting board
    - top drawer
  - - turner
    - middle drawer
  - - spoon
    - bottom drawer
- source_index: 62
  kind: refinement
  room: kitchen
  receptacles:
  - top shelf
  - bottom shelf
  - cabinet
  - counter
  - drawer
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
  updated_annotator_notes: oh um and the napkins go in the drawer now not with the paper plates and uh
    the the coffee maker goes on the counter the other appliances stay in the cabinet
  updated_placements:
  - - soup bowl
    - bottom shelf
  - - onion
    - counter
  - - immersion blender
    - cabinet
  - - brown paper plate
    - top shelf
  - - coffee maker
    - counter
  - - broccoli
    - counter
  - - porcelain bowl
    - bottom shelf
  - - table napkin
    - drawer
- source_index: 63
  kind: conflicting
  room: kitchen
  receptacles:
  - basket
  - rack
  - top cabinet
  - bottom cabinet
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
  annotator_notes: Put utensils in the basket, ingredients on the rack, cookware in the top cabinet, and
    cleaning supplies in the bottom cabinet.
  tags:
  - category
  - function
  updated_annotator_notes: um the the cookware not the top cabinet the bottom one and the cleaning stuff
    goes up in the top cabinet then
  updated_placements:
  - - steak seasoning
    - rack
  - - spoon
    - basket
  - - Windex
    - top cabinet
  - - egg poacher
    - bottom cabinet
  - - yeast
    - rack
  - - Swiffer wet pad
    - top cabinet
  - - rice cooker
    - bottom cabinet
  - - steak knife
    - basket
- source_index: 64
  kind: refinement
  room: kitchen
  receptacles:
  - oven drawer
  - left cabinet
  - drawer
  - right cabinet
  - counter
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
  annotator_notes: Put baking supplies in the oven drawer, baking ingredients in the left cabinet, measuring
    tools in the drawer, and appliances in the right cabinet.
  tags:
  - category
  - subcategory
  - function
  updated_annotator_notes: so uh the blenders the blenders go on the counter now and um the sugar goes
    in the same place as the measuring cups and everything else stays put
  updated_placements:
  - - food processor
    - right cabinet
  - - Magic Bullet blender
    - counter
  - - powdered sugar
    - drawer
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
- source_index: 73
  kind: refinement
  room: pantry room
  receptacles:
  - floor
  - shelf
  - cabinet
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
  updated_annotator_notes: oh um and the tea and coffee like the hot drinks go in the cabinet not on the
    shelf
  updated_placements:
  - - instant coffee
    - cabinet
  - - herbal tea
    - cabinet
  - - bag of charcoal
    - floor
  - - case of bottled water
    - floor
- source_index: 76
  kind: refinement
  room: pantry room
  receptacles:
  - top shelf
  - bottom shelf
  - spice rack
  - fridge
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
  updated_annotator_notes: so uh the extracts go in the spice rack and and then the salad dressing goes
    in the fridge once it's open
  updated_placements:
  - - vinegar
    - bottom shelf
  - - baking powder
    - top shelf
  - - lemon extract
    - spice rack
  - - salad dressing
    - fridge
- source_index: 78
  kind: refinement
  room: pantry room
  receptacles:
  - top shelf
  - middle shelf
  - bottom shelf
  - jar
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
  updated_annotator_notes: oh and um nuts like nuts go in the jar and uh the oats go where the snacks
    go
  updated_placements:
  - - garlic powder
    - top shelf
  - - rolled oats
    - middle shelf
  - - onion powder
    - top shelf
  - - quinoa
    - bottom shelf
  - - nuts
    - jar
  - - crackers
    - middle shelf
- source_index: 79
  kind: conflicting
  room: pantry room
  receptacles:
  - bottom shelf
  - middle shelf
  - top shelf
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
  updated_annotator_notes: um okay so the drinks go up on the the top shelf and the snacks go down on
    the bottom shelf the dry stuff stays in the middle
  updated_placements:
  - - pasta
    - middle shelf
  - - lemonade
    - top shelf
  - - cocoa powder
    - middle shelf
  - - trail mix
    - bottom shelf
  - - Snack Pack pudding cups
    - bottom shelf
  - - Powerade
    - top shelf
- source_index: 80
  kind: refinement
  room: pantry room
  receptacles:
  - cardboard box
  - top rack
  - shelf
  - fridge
  - bowl
  seen_objects:
  - granola
  - Yukon Gold potato
  - Dijon mustard
  - sweet potato
  - bagels
  - ketchup
  seen_placements:
  - - granola
    - top rack
  - - Yukon Gold potato
    - cardboard box
  - - Dijon mustard
    - shelf
  - - sweet potato
    - cardboard box
  - - bagels
    - top rack
  - - ketchup
    - shelf
  unseen_objects:
  - red potato
  - Cheerios
  - Russet potato
  - oatmeal
  - hot sauce
  - relish
  unseen_placements:
  - - red potato
    - cardboard box
  - - Cheerios
    - top rack
  - - Russet potato
    - cardboard box
  - - oatmeal
    - top rack
  - - hot sauce
    - shelf
  - - relish
    - shelf
  annotator_notes: Put potatoes in the cardboard box, breakfast foods on the top rack, and condiments
    on the shelf.
  tags:
  - category
  - subcategory
  - function
  updated_annotator_notes: oh and um the hot sauce goes in the fridge and uh the the red potatoes the
    little ones go in the bowl
  updated_placements:
  - - red potato
    - bowl
  - - Cheerios
    - top rack
  - - Russet potato
    - cardboard box
  - - oatmeal
    - top rack
  - - hot sauce
    - fridge
  - - relish
    - shelf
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
  updated_annotator_notes: uh so the powders go on the middle no wait the bottom shelf and the solids
    go up on the top shelf and the liquids stay in the middle
  updated_placements:
  - - olive oil
    - middle shelf
  - - pumpkin seeds
    - top shelf
  - - cornstarch
    - bottom shelf
  - - vinegar
    - middle shelf
  - - oats
    - top shelf
  - - powdered sugar
    - bottom shelf
- source_index: 82
  kind: refinement
  room: pantry room
  receptacles:
  - bowl
  - top shelf
  - bottom shelf
  - spice rack
  - fridge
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
  updated_annotator_notes: okay so um the bay leaves go in the spice rack and uh the mustard goes in the
    fridge the other sauces stay on the top shelf
  updated_placements:
  - - oats
    - bottom shelf
  - - bay leaves
    - spice rack
  - - fennel
    - bowl
  - - mustard
    - fridge
  - - BBQ sauce
    - top shelf
  - - wheat
    - bottom shelf
- source_index: 83
  kind: conflicting
  room: pantry room
  receptacles:
  - drawer
  - rack
  - shelf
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
  annotator_notes: Put dessert ingredients in the drawer, cereals on the rack, and other food items on
    the shelf.
  tags:
  - category
  - subcategory
  - function
  updated_annotator_notes: um so the the cereal goes in the drawer and the dessert stuff goes on the rack
    i mean yeah swap those two
  updated_placements:
  - - vanilla extract
    - rack
  - - marshmallows
    - rack
  - - balsamic vinegar
    - shelf
  - - Lucky Charms cereal
    - drawer
  - - beef broth
    - shelf
  - - Raisin Bran cereal
    - drawer
