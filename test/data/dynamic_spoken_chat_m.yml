# Derived from the TidyBot benchmark (benchmark/scenarios.yml, commit c060278),
# MIT License, Copyright (c) 2023 Jimmy Wu -- see planner_pkg/data/LICENSE.tidybot-MIT.txt.
# Added fields (source_index, kind, updated_annotator_notes, updated_placements)
# are hand-authored for a held-out check of the offline planner on spoken and typed chat
# updates. Written 2026-12-15 by an evaluation-data helper session (branch sets-m), written
# blind to the code by an evaluation-data helper: no Python of the project was read while
# writing it.
# Styles: 8 updates spoken (speech-recogniser output: lower case, no punctuation, fillers
# "um", "uh", "okay so", "like", repeated words "the the", "the pans the pans", "i mean yeah
# just swap those two", "not the floor", "not the sink", number words "cabinet one") and 8
# chat (typed: "w", "n", "pls", "thx", "r", "obv", "btw", "tonite", "2" for too/to, emoji, a
# tag question "..., ok?", a question "can the fruit go in the fridge?", chit-chat asides in
# brackets, explicit keeps "drinks stay on the floor").
# Source indices (TidyBot list, 0-based, second half 48-95). Every index 48-95 was already used
# once (planner_pkg/data/dynamic_dev.yml uses none of them; test/data/dynamic_unseen2.yml,
# dynamic_unseen3.yml, dynamic_spoken.yml and dynamic_chat.yml use all 48, each exactly once),
# so no unused index remained: this file reuses 16 of them, all equally least used, each with
# the other kind of update than before (and new wording). All but one come from the two
# written-style files (dynamic_unseen2/3), so each scene is new to the spoken/chat styles:
#   conflicting (earlier a refinement): spoken 48, 60, 77, 86 (unseen2 48, 60, 77; unseen3 86);
#                                       chat 61, 89, 93 (unseen3), 80 (dynamic_spoken)
#   refinement (earlier conflicting):   spoken 49, 51, 72 (unseen3), 54 (unseen2);
#                                       chat 50, 74 (unseen2), 53, 57 (unseen3)
# Conflicting entries keep TidyBot's receptacles; refinement entries list the receptacles the
# update adds at the end of receptacles. updated_annotator_notes is read on top of
# annotator_notes: categories it does not mention keep their original receptacle;
# updated_placements covers every unseen object.
# First run, 2026-12-15, before any code change for this set (main at 0e6b248), run once:
#   python -m planner_pkg.evaluation.cli dynamic --backend embedding --seed 0 \
#     --scenarios test/data/dynamic_spoken_chat_m.yml --no-progress --out /tmp/m_dyn
#   conflicting 0.922, refinement 0.875, all 0.898 (open loop 0.357 / 0.510, all 0.434).
#   By style (mean of scenario accuracies): spoken 0.828 (conflicting 0.844, refinement
#   0.812), chat 0.969 (conflicting 1.000, refinement 0.938). The set is frozen.
# Second run at main 2f56ea5 (after the same front-end round): unchanged, conflicting
# 0.922, refinement 0.875.
- source_index: 48
  kind: conflicting
  room: kitchen
  receptacles:
  - top cabinet
  - top drawer
  seen_objects:
  - salad plate
  - soup spoon
  - wine glass
  - dinner fork
  seen_placements:
  - - salad plate
    - top cabinet
  - - soup spoon
    - top drawer
  - - wine glass
    - top cabinet
  - - dinner fork
    - top drawer
  unseen_objects:
  - steak knife
  - cereal bowl
  - dessert knife
  - dinner plate
  unseen_placements:
  - - steak knife
    - top drawer
  - - cereal bowl
    - top cabinet
  - - dessert knife
    - top drawer
  - - dinner plate
    - top cabinet
  annotator_notes: Put tableware in the top cabinet and utensils in the top drawer.
  tags:
  - category
  updated_annotator_notes: okay so um the the dishes and glasses go in the top drawer now and the forks
    and knives and spoons they go up in the top cabinet
  updated_placements:
  - - steak knife
    - top cabinet
  - - cereal bowl
    - top drawer
  - - dessert knife
    - top cabinet
  - - dinner plate
    - top drawer
- source_index: 49
  kind: refinement
  room: kitchen
  receptacles:
  - sink
  - cabinet
  - dishwasher
  seen_objects:
  - stainless steel fork
  - stainless steel knife
  - plastic fork 2
  - plastic fork
  seen_placements:
  - - stainless steel fork
    - sink
  - - stainless steel knife
    - sink
  - - plastic fork 2
    - cabinet
  - - plastic fork
    - cabinet
  unseen_objects:
  - plastic knife
  - stainless steel spoon
  - grater
  - plastic spoon
  unseen_placements:
  - - plastic knife
    - cabinet
  - - stainless steel spoon
    - sink
  - - grater
    - sink
  - - plastic spoon
    - cabinet
  annotator_notes: Put metal utensils in the sink and plastic utensils in the cabinet.
  tags:
  - attribute
  updated_annotator_notes: oh and uh the the grater goes in the dishwasher not the sink the other metal
    stuff can stay in the sink
  updated_placements:
  - - plastic knife
    - cabinet
  - - stainless steel spoon
    - sink
  - - grater
    - dishwasher
  - - plastic spoon
    - cabinet
- source_index: 50
  kind: refinement
  room: kitchen
  receptacles:
  - counter
  - fridge
  - pantry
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
  updated_annotator_notes: berries in the fridge pls, they go bad so fast on the counter 😩 n yeast goes
    in the pantry. rest is fine
  updated_placements:
  - - cheese
    - fridge
  - - peach
    - counter
  - - blueberries
    - fridge
  - - yeast
    - pantry
- source_index: 51
  kind: refinement
  room: kitchen
  receptacles:
  - bowl
  - drawer
  - fridge
  - second drawer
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
  updated_annotator_notes: oh um and the the jerky goes in the fridge and then uh the little forks like
    the pastry forks go in the second drawer the other cutlery stays in the drawer
  updated_placements:
  - - spoon
    - drawer
  - - pastry fork
    - second drawer
  - - corn chips
    - bowl
  - - beef jerky
    - fridge
- source_index: 53
  kind: refinement
  room: kitchen
  receptacles:
  - left cupboard
  - right cupboard
  - utensil crock
  - mug hooks
  seen_objects:
  - ceramic plate
  - cast iron pan
  - porcelain bowl
  - copper pot
  seen_placements:
  - - ceramic plate
    - left cupboard
  - - cast iron pan
    - right cupboard
  - - porcelain bowl
    - left cupboard
  - - copper pot
    - right cupboard
  unseen_objects:
  - stainless steel whisk
  - metal tongs
  - porcelain mug
  - clay pot
  unseen_placements:
  - - stainless steel whisk
    - right cupboard
  - - metal tongs
    - right cupboard
  - - porcelain mug
    - left cupboard
  - - clay pot
    - left cupboard
  annotator_notes: Put porcelain items in the left cupboard and metal items in the right cupboard.
  tags:
  - attribute
  updated_annotator_notes: tongs n whisks in the utensil crock by the stove pls, mugs on the mug hooks.
    the rest stays in the cupbords thx
  updated_placements:
  - - stainless steel whisk
    - utensil crock
  - - metal tongs
    - utensil crock
  - - porcelain mug
    - mug hooks
  - - clay pot
    - left cupboard
- source_index: 54
  kind: refinement
  room: kitchen
  receptacles:
  - cabinet 1
  - cabinet 2
  - drawer
  - mug tree
  - hanging rack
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
  annotator_notes: Put pots and pans in cabinet 1, mugs and plates in cabinet 2, and silverware in the
    drawer.
  tags:
  - category
  - multiple categories
  updated_annotator_notes: um so the mugs go on the mug tree now and the the pans the pans go on the hanging
    rack and the pots stay in cabinet one
  updated_placements:
  - - fork
    - drawer
  - - stainless steel pan
    - hanging rack
  - - dessert plate
    - cabinet 2
  - - Stanford mug
    - mug tree
  - - stainless steel spoon
    - drawer
  - - aluminum pot
    - cabinet 1
- source_index: 57
  kind: refinement
  room: kitchen
  receptacles:
  - counter
  - sink
  - cabinet
  - oven
  - onion basket
  seen_objects:
  - stock pot
  - saucepan
  - dessert plate
  - tomatoes
  - lettuce
  - wine glass
  seen_placements:
  - - stock pot
    - counter
  - - saucepan
    - counter
  - - dessert plate
    - cabinet
  - - tomatoes
    - sink
  - - lettuce
    - sink
  - - wine glass
    - cabinet
  unseen_objects:
  - carrots
  - earthenware plate
  - skillet
  - onions
  - soup bowl
  - cast iron pan
  unseen_placements:
  - - carrots
    - sink
  - - earthenware plate
    - cabinet
  - - skillet
    - counter
  - - onions
    - sink
  - - soup bowl
    - cabinet
  - - cast iron pan
    - counter
  annotator_notes: Put cookware on the counter, ingredients in the sink, and dinnerware in the cabinet.
  tags:
  - category
  updated_annotator_notes: btw the cast iron pan goes in the oven not on the counter (seasoning it tonite
    lol). n onions go in the onion basket pls, rest of the veggies stay in the sink
  updated_placements:
  - - carrots
    - sink
  - - earthenware plate
    - cabinet
  - - skillet
    - counter
  - - onions
    - onion basket
  - - soup bowl
    - cabinet
  - - cast iron pan
    - oven
- source_index: 60
  kind: conflicting
  room: kitchen
  receptacles:
  - left shelf
  - right shelf
  - drawer
  - counter
  seen_objects:
  - fish sauce
  - bread flour
  - muffin
  - cake flour
  - BBQ sauce
  - tongs
  - peach
  - slotted spoon
  seen_placements:
  - - fish sauce
    - right shelf
  - - bread flour
    - left shelf
  - - muffin
    - counter
  - - cake flour
    - left shelf
  - - BBQ sauce
    - right shelf
  - - tongs
    - drawer
  - - peach
    - counter
  - - slotted spoon
    - drawer
  unseen_objects:
  - rolling pin
  - bread
  - oyster sauce
  - ketchup
  - almond flour
  - cookie
  - semolina flour
  - measuring cups
  unseen_placements:
  - - rolling pin
    - drawer
  - - bread
    - counter
  - - oyster sauce
    - right shelf
  - - ketchup
    - right shelf
  - - almond flour
    - left shelf
  - - cookie
    - counter
  - - semolina flour
    - left shelf
  - - measuring cups
    - drawer
  annotator_notes: Put flour on the left shelf, sauces on the right shelf, kitchen tools in the drawer,
    and other food on the counter.
  tags:
  - category
  - subcategory
  updated_annotator_notes: um so the flours go on the right shelf now and the sauces go on the the left
    one and uh the tools stay in the drawer and the other food stays on the counter
  updated_placements:
  - - rolling pin
    - drawer
  - - bread
    - counter
  - - oyster sauce
    - left shelf
  - - ketchup
    - left shelf
  - - almond flour
    - right shelf
  - - cookie
    - counter
  - - semolina flour
    - right shelf
  - - measuring cups
    - drawer
- source_index: 61
  kind: conflicting
  room: kitchen
  receptacles:
  - big bowl
  - counter
  - storage box
  - fridge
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
  annotator_notes: Put fruits in the big bowl, pretzels on the counter, other snacks in the storage box,
    and drinks in the fridge.
  tags:
  - category
  - subcategory
  updated_annotator_notes: hey so pretzels in the storage box w the other snacks pls, the counter is 2
    cluttered lol. n can the fruit go in the fridge? drinks stay in the fridge obv
  updated_placements:
  - - coke
    - fridge
  - - grapes
    - fridge
  - - mango
    - fridge
  - - Chips Ahoy cookies
    - storage box
  - - chocolate-covered pretzels
    - storage box
  - - seltzer water
    - fridge
  - - Dijon mustard pretzels
    - storage box
  - - Biscotti biscuits
    - storage box
- source_index: 72
  kind: refinement
  room: pantry room
  receptacles:
  - top shelf
  - bottom shelf
  - bread box
  - cabinet
  seen_objects:
  - canned soup
  - muffin
  - oatmeal
  - lemon juice
  seen_placements:
  - - canned soup
    - bottom shelf
  - - muffin
    - top shelf
  - - oatmeal
    - top shelf
  - - lemon juice
    - bottom shelf
  unseen_objects:
  - cereal
  - taco seasoning
  - canned tuna
  - croissant
  unseen_placements:
  - - cereal
    - top shelf
  - - taco seasoning
    - bottom shelf
  - - canned tuna
    - bottom shelf
  - - croissant
    - top shelf
  annotator_notes: Put breakfast foods on the top shelf and other foods on the bottom shelf.
  tags:
  - category
  - subcategory
  - function
  updated_annotator_notes: oh and the the pastries like croissants go in the bread box and uh the cans
    go in the cabinet the other stuff stays on the bottom shelf
  updated_placements:
  - - cereal
    - top shelf
  - - taco seasoning
    - bottom shelf
  - - canned tuna
    - cabinet
  - - croissant
    - bread box
- source_index: 74
  kind: refinement
  room: pantry room
  receptacles:
  - left shelf
  - right shelf
  - fridge
  - snack bin
  seen_objects:
  - tortilla chips
  - canned pears
  - turkey jerky
  - canned tomato paste
  seen_placements:
  - - tortilla chips
    - left shelf
  - - canned pears
    - right shelf
  - - turkey jerky
    - left shelf
  - - canned tomato paste
    - right shelf
  unseen_objects:
  - fruit cup
  - pretzels
  - canned coconut milk
  - canned pumpkin puree
  unseen_placements:
  - - fruit cup
    - left shelf
  - - pretzels
    - left shelf
  - - canned coconut milk
    - right shelf
  - - canned pumpkin puree
    - right shelf
  annotator_notes: Put snacks on the left shelf and canned goods on the right shelf.
  tags:
  - category
  - attribute
  updated_annotator_notes: fruit cups in the fridge pls, kids like them cold 🍑 n the pretzels go in the
    snack bin. cans stay on the right shelf
  updated_placements:
  - - fruit cup
    - fridge
  - - pretzels
    - snack bin
  - - canned coconut milk
    - right shelf
  - - canned pumpkin puree
    - right shelf
- source_index: 77
  kind: conflicting
  room: pantry room
  receptacles:
  - floor
  - shelf
  seen_objects:
  - brown rice
  - dried mangos
  - Fruit Roll-Ups
  - linguine
  seen_placements:
  - - brown rice
    - floor
  - - dried mangos
    - shelf
  - - Fruit Roll-Ups
    - shelf
  - - linguine
    - floor
  unseen_objects:
  - fruit leathers
  - macaroni pasta
  - basmati rice
  - peanuts
  unseen_placements:
  - - fruit leathers
    - shelf
  - - macaroni pasta
    - floor
  - - basmati rice
    - floor
  - - peanuts
    - shelf
  annotator_notes: Put grains on the floor and other food on the shelf.
  tags:
  - category
  - subcategory
  updated_annotator_notes: uh so the grains like the rice and the pasta go up on the shelf now not the
    floor and the other food goes down on the the floor
  updated_placements:
  - - fruit leathers
    - floor
  - - macaroni pasta
    - shelf
  - - basmati rice
    - shelf
  - - peanuts
    - floor
- source_index: 80
  kind: conflicting
  room: pantry room
  receptacles:
  - cardboard box
  - top rack
  - shelf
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
  updated_annotator_notes: condiments go on the top rack now pls, easier 2 reach lol. n breakfast stuff
    on the shelf. potatoes stay in the box
  updated_placements:
  - - red potato
    - cardboard box
  - - Cheerios
    - shelf
  - - Russet potato
    - cardboard box
  - - oatmeal
    - shelf
  - - hot sauce
    - top rack
  - - relish
    - top rack
- source_index: 86
  kind: conflicting
  room: pantry room
  receptacles:
  - top shelf
  - middle shelf
  - bottom shelf
  - floor
  seen_objects:
  - dried pineapple
  - walnuts
  - raisins
  - Rice Krispies cereal
  - chickpeas
  - Coca-Cola
  - Kellogg's Special K cereal
  - Pepsi
  seen_placements:
  - - dried pineapple
    - top shelf
  - - walnuts
    - middle shelf
  - - raisins
    - top shelf
  - - Rice Krispies cereal
    - bottom shelf
  - - chickpeas
    - middle shelf
  - - Coca-Cola
    - floor
  - - Kellogg's Special K cereal
    - bottom shelf
  - - Pepsi
    - floor
  unseen_objects:
  - prunes
  - pinto beans
  - Nature's Path cereal
  - Sprite
  - Raisin Bran cereal
  - Mountain Dew
  - dried goji berries
  - pecans
  unseen_placements:
  - - prunes
    - top shelf
  - - pinto beans
    - middle shelf
  - - Nature's Path cereal
    - bottom shelf
  - - Sprite
    - floor
  - - Raisin Bran cereal
    - bottom shelf
  - - Mountain Dew
    - floor
  - - dried goji berries
    - top shelf
  - - pecans
    - middle shelf
  annotator_notes: Put dried fruits on the top shelf, nuts and legumes on the middle shelf, cereals on
    the bottom shelf, and soda on the floor.
  tags:
  - category
  - multiple categories
  updated_annotator_notes: so uh the dried fruit goes on the middle shelf and the nuts and beans go up
    on the top shelf i mean yeah just swap those two and the cereal and the soda stay put
  updated_placements:
  - - prunes
    - middle shelf
  - - pinto beans
    - top shelf
  - - Nature's Path cereal
    - bottom shelf
  - - Sprite
    - floor
  - - Raisin Bran cereal
    - bottom shelf
  - - Mountain Dew
    - floor
  - - dried goji berries
    - middle shelf
  - - pecans
    - top shelf
- source_index: 89
  kind: conflicting
  room: pantry room
  receptacles:
  - leftmost shelf
  - floor
  - basket
  - top shelf
  seen_objects:
  - Kraft BBQ sauce
  - energy bar
  - canned chickpeas
  - vegetable oil
  - canned green chiles
  - Prego tomato sauce
  - cranberries
  - white vinegar
  seen_placements:
  - - Kraft BBQ sauce
    - top shelf
  - - energy bar
    - basket
  - - canned chickpeas
    - floor
  - - vegetable oil
    - leftmost shelf
  - - canned green chiles
    - floor
  - - Prego tomato sauce
    - top shelf
  - - cranberries
    - basket
  - - white vinegar
    - leftmost shelf
  unseen_objects:
  - canned sardines
  - ranch dressing
  - Nature Valley bar
  - rice vinegar
  - canned adzuki beans
  - Oberto beef jerky
  - Sriracha hot sauce
  - canola oil
  unseen_placements:
  - - canned sardines
    - floor
  - - ranch dressing
    - top shelf
  - - Nature Valley bar
    - basket
  - - rice vinegar
    - leftmost shelf
  - - canned adzuki beans
    - floor
  - - Oberto beef jerky
    - basket
  - - Sriracha hot sauce
    - top shelf
  - - canola oil
    - leftmost shelf
  annotator_notes: Put oil and vinegar on the leftmost shelf, canned food on the floor, snacks in the
    basket, and sauces on the top shelf.
  tags:
  - category
  - subcategory
  - multiple categories
  - attribute
  updated_annotator_notes: sauces on the leftmost shelf pls n oils + vinegars up on the top shelf, ok?
    cans n snacks r fine where they r 👍
  updated_placements:
  - - canned sardines
    - floor
  - - ranch dressing
    - leftmost shelf
  - - Nature Valley bar
    - basket
  - - rice vinegar
    - top shelf
  - - canned adzuki beans
    - floor
  - - Oberto beef jerky
    - basket
  - - Sriracha hot sauce
    - leftmost shelf
  - - canola oil
    - top shelf
- source_index: 93
  kind: conflicting
  room: pantry room
  receptacles:
  - shelf 1
  - shelf 2
  - rack
  - basket
  - floor
  seen_objects:
  - Doritos
  - Haribo gummies
  - Lipton iced tea
  - Gatorade
  - jelly beans
  - Lucky Charms cereal
  - apple
  - glutinous rice
  - mango
  - Fritos corn chips
  seen_placements:
  - - Doritos
    - shelf 2
  - - Haribo gummies
    - basket
  - - Lipton iced tea
    - floor
  - - Gatorade
    - floor
  - - jelly beans
    - basket
  - - Lucky Charms cereal
    - rack
  - - apple
    - shelf 1
  - - glutinous rice
    - rack
  - - mango
    - shelf 1
  - - Fritos corn chips
    - shelf 2
  unseen_objects:
  - Royal basmati rice
  - orange
  - Starburst
  - Tootsie Pops
  - Vitamin Water
  - Ocean Spray juice
  - Cape Cod kettle chips
  - pineapple
  - Tostitos chips
  - Frosted Flakes cereal
  unseen_placements:
  - - Royal basmati rice
    - rack
  - - orange
    - shelf 1
  - - Starburst
    - basket
  - - Tootsie Pops
    - basket
  - - Vitamin Water
    - floor
  - - Ocean Spray juice
    - floor
  - - Cape Cod kettle chips
    - shelf 2
  - - pineapple
    - shelf 1
  - - Tostitos chips
    - shelf 2
  - - Frosted Flakes cereal
    - rack
  annotator_notes: Put fruits in shelf 1, chips in shelf 2, cereal and rice in the rack, candy in the
    basket, and bottled drinks on the floor.
  tags:
  - category
  - multiple categories
  updated_annotator_notes: ok so chips on shelf 1 n fruit on shelf 2 now pls 🙏 btw the candy goes on the
    rack w the cereal n rice. drinks stay on the floor
  updated_placements:
  - - Royal basmati rice
    - rack
  - - orange
    - shelf 2
  - - Starburst
    - rack
  - - Tootsie Pops
    - rack
  - - Vitamin Water
    - floor
  - - Ocean Spray juice
    - floor
  - - Cape Cod kettle chips
    - shelf 1
  - - pineapple
    - shelf 2
  - - Tostitos chips
    - shelf 1
  - - Frosted Flakes cereal
    - rack
