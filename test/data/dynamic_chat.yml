# Derived from the TidyBot benchmark (benchmark/scenarios.yml, commit c060278),
# MIT License, Copyright (c) 2023 Jimmy Wu -- see planner_pkg/data/LICENSE.tidybot-MIT.txt.
# Added fields (source_index, kind, updated_annotator_notes, updated_placements)
# are hand-authored for a held-out check of the offline planner on typed chat updates.
# Written 2026-12-15 by an evaluation-data helper session (issue 10, branch issue10-sets),
# blind to the planner's code: no Python of the project was read while writing it.
# Style: typed chat: typos ("aprns", "drawr", "fridg", "bottm", "countr", "botles", "watr"),
# abbreviations ("n" for and, "pls", "thx", "u r", "w" for with, "2" for too, "sry", "btw",
# "fyi", "gr8"), tag questions ("..., ok?", "..., right?"), emoji and "lol"/"haha",
# telegraphic lists and arrows ("snacks top shelf, packaged meals middle shelf",
# "cookies -> cookie jar"), chit-chat around the one request (weather, movie night, how the
# day went, thanks), explicit keeps next to the change ("tongs can stay in the drawer").
# Source indices (TidyBot list, 0-based, all from the second half 48-95, none used in
# planner_pkg/data/dynamic_dev.yml, test/data/dynamic_unseen2.yml,
# test/data/dynamic_unseen3.yml or test/data/dynamic_spoken.yml):
#   conflicting: 65, 67, 70, 84, 87, 90, 91, 94
#   refinement:  66, 68, 69, 71, 85, 88, 92, 95
# Refinement entries list the receptacles the update adds at the end of receptacles.
# updated_annotator_notes is read on top of annotator_notes: categories it does not
# mention keep their original receptacle; updated_placements covers every unseen object.
# First run, before any code change for this set (main at bf66ec4, no speech front end):
#   python -m planner_pkg.evaluation.cli dynamic --backend embedding --seed 0 \
#     --scenarios test/data/dynamic_chat.yml --no-progress
#   conflicting 0.625, refinement 0.803 (open loop 0.538 / 0.697). The set is frozen.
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
  updated_annotator_notes: hey! aprns on the shelf n cookbooks + recipes on the stool pls, knives n boards
    stay in the top drawer. thx!!
  updated_placements:
  - - baking cookbook
    - stool
  - - granite cutting board
    - top drawer
  - - denim apron
    - shelf
  - - soup recipe
    - stool
  - - butcher knife
    - top drawer
  - - cup
    - cabinet
  - - grill apron
    - shelf
  - - plate
    - cabinet
- source_index: 66
  kind: refinement
  room: kitchen
  receptacles:
  - top drawer
  - counter
  - hanging rack
  - bucket
  - storage box
  - cookie jar
  - knife rack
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
  annotator_notes: Put cutting boards and knives in the top drawer, vegetables on the counter, pots on
    the hanging rack, cutlery in the bucket, and other snacks in the storage box.
  tags:
  - category
  - multiple categories
  - subcategory
  updated_annotator_notes: cookies -> cookie jar, knives on the knife rack pls. cutting boards stay in
    the top drawr n other snacks in the storage box :)
  updated_placements:
  - - lobster cracker tool
    - bucket
  - - serrated knife
    - knife rack
  - - aluminum pot
    - hanging rack
  - - oatmeal cookie
    - cookie jar
  - - celery
    - counter
  - - shellfish fork
    - bucket
  - - copper pot
    - hanging rack
  - - garlic
    - counter
  - - chocolate chip cookie
    - cookie jar
  - - wood cutting board
    - top drawer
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
  updated_annotator_notes: omg i mixed up the drawers lol 🤦 cutlery goes in the right drawer n kitchen
    tools in the left one, ok?
  updated_placements:
  - - slow cooker
    - counter
  - - steak knife
    - right drawer
  - - soup spoon
    - right drawer
  - - milk
    - bowl
  - - can opener
    - left drawer
  - - mixer
    - left drawer
  - - cilantro
    - cutting board
  - - cheese
    - bowl
  - - air fryer
    - counter
  - - bok choy
    - cutting board
- source_index: 68
  kind: refinement
  room: kitchen
  receptacles:
  - drying rack
  - counter
  - cabinet
  - drawer
  - fridge
  - glass cabinet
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
  updated_annotator_notes: wine glasses in the glass cabinet pls, they keep falling off the drying rack
    😬 n the metal bowls go in the drawr. thx!
  updated_placements:
  - - small mixing bowl
    - cabinet
  - - salad bowl
    - drying rack
  - - string cheese
    - fridge
  - - metal mixing bowl
    - drawer
  - - meat tenderizer
    - drawer
  - - Bundt pan
    - counter
  - - kefir
    - fridge
  - - cake pan
    - counter
  - - wine glass
    - glass cabinet
  - - meat shredder
    - drawer
- source_index: 69
  kind: refinement
  room: kitchen
  receptacles:
  - dining table
  - counter
  - storage rack
  - drawer
  - trash can
  - snack basket
  - fridge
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
  updated_annotator_notes: hiii its pouring here ☔ so movie night inside lol. chips in the snack basket
    pls n ketchup goes in the fridg. other snacks can stay on the table. thx u r the best
  updated_placements:
  - - BBQ sauce
    - storage rack
  - - soda
    - counter
  - - disposable plastic plate
    - trash can
  - - Gatorade
    - counter
  - - tortilla chips
    - snack basket
  - - ketchup
    - fridge
  - - styrofoam plate
    - trash can
  - - pretzels
    - dining table
  - - potato masher
    - drawer
  - - zester
    - drawer
- source_index: 70
  kind: conflicting
  room: kitchen
  receptacles:
  - recycling bin
  - top drawer
  - cabinet
  - bottom shelf
  - top shelf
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
  annotator_notes: Put paper products in the recycling bin, kitchen accessories in the top drawer, crockery
    in the cabinet, ingredients in the bottom shelf, and recipes in the top shelf.
  tags:
  - category
  - attribute
  updated_annotator_notes: recipes on the bottm shelf n ingredients up on the top shelf, ok? i keep reaching
    for the wrong one haha
  updated_placements:
  - - canned beans
    - top shelf
  - - dinner recipe
    - bottom shelf
  - - lemon juice
    - top shelf
  - - brownie recipe
    - bottom shelf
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
- source_index: 71
  kind: refinement
  room: kitchen
  receptacles:
  - left cabinet
  - right cabinet
  - top drawer
  - counter
  - shelf
  - upper cabinet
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
  annotator_notes: Put food in the left cabinet, kitchen appliances in the right cabinet, cutting boards
    in the top drawer, knives on the counter, and dinnerware on the shelf.
  tags:
  - category
  updated_annotator_notes: bowls -> upper cabinet pls, plates can stay on the shelf. also the big cutting
    board goes on the countr, doesnt fit in the drawer lol. knives can stay on the counter tho
  updated_placements:
  - - carving knife
    - counter
  - - lentils
    - left cabinet
  - - French press
    - right cabinet
  - - salad bowl
    - upper cabinet
  - - rice
    - left cabinet
  - - glass bowl
    - upper cabinet
  - - bread knife
    - counter
  - - plastic cutting board
    - top drawer
  - - Ninja blender
    - right cabinet
  - - large cutting board
    - counter
- source_index: 84
  kind: conflicting
  room: pantry room
  receptacles:
  - box
  - floor
  - shelf
  - basket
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
  annotator_notes: Put vegetables in the box, canned drinks on the floor, bottled drinks on the shelf,
    and snacks in the basket.
  tags:
  - category
  - attribute
  updated_annotator_notes: cans on the shelf n botles on the floor, right? the veggies n snacks r fine
    where they r
  updated_placements:
  - - Tropicana juice bottle
    - floor
  - - broccoli
    - box
  - - Triscuit crackers
    - basket
  - - trail mix
    - basket
  - - zucchini
    - box
  - - Coca-Cola can
    - shelf
  - - Smartwater
    - floor
  - - Red Bull can
    - shelf
- source_index: 85
  kind: refinement
  room: pantry room
  receptacles:
  - large storage box
  - small storage container
  - rack
  - shelf
  - cabinet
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
  updated_annotator_notes: energy drinks in the cabinet pls (hiding them from myself haha) n pasta on
    the shelf w the ramen. thx!
  updated_placements:
  - - Monster energy drink
    - cabinet
  - - black pepper
    - small storage container
  - - lemonade
    - rack
  - - Nissin cup noodles
    - shelf
  - - nutmeg
    - small storage container
  - - Barilla pasta
    - shelf
  - - Quaker oats
    - large storage box
  - - Maruchan ramen noodles
    - shelf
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
  updated_annotator_notes: snacks top shelf, packaged meals middle shelf. thx!! u r a lifesaver
  updated_placements:
  - - Nutter Butter cookies
    - top shelf
  - - Campbell's chicken noodle soup
    - middle shelf
  - - case of soda
    - bottom shelf
  - - star anise
    - drawer
  - - thyme
    - drawer
  - - Hershey's chocolate bar
    - top shelf
  - - instant rice
    - middle shelf
  - - case of pickle jars
    - bottom shelf
- source_index: 88
  kind: refinement
  room: pantry room
  receptacles:
  - top shelf
  - bottom shelf
  - fruit bowl
  - drawer
  - cabinet
  - counter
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
  updated_annotator_notes: paper towels in the cabinet pls, tongs can stay in the drawer. oh n the pineapple
    is 2 big for the fruit bowl lol, put it on the countr
  updated_placements:
  - - tongs
    - drawer
  - - canned barley soup
    - bottom shelf
  - - pineapple
    - counter
  - - jar of marinara sauce
    - bottom shelf
  - - paper towels
    - cabinet
  - - turnips
    - top shelf
  - - peaches
    - fruit bowl
  - - butternut squash
    - top shelf
- source_index: 90
  kind: conflicting
  room: pantry room
  receptacles:
  - left shelf
  - right shelf
  - bottom shelf
  - rack
  - top shelf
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
  annotator_notes: Put canned goods on the left shelf, baking ingredients on the right shelf, grains on
    the bottom shelf, fruits on the rack, and snacks on the top shelf.
  tags:
  - category
  - subcategory
  - attribute
  - function
  updated_annotator_notes: canned stuff on the right shelf n baking stuff on the left shelf, i had them
    backwards sry 🙈
  updated_placements:
  - - vegetable chips
    - top shelf
  - - De Cecco pasta
    - bottom shelf
  - - gummies
    - top shelf
  - - sugar
    - left shelf
  - - cake flour
    - left shelf
  - - canned carrots
    - right shelf
  - - Bob's Red Mill millet
    - bottom shelf
  - - canned mackerel
    - right shelf
  - - plums
    - rack
  - - apricots
    - rack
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
  updated_annotator_notes: ugh the pasta shouldnt be on the floor lol, put it in the cabinet w the rice
    pls. how was ur day btw?
  updated_placements:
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
    - cabinet
  - - rigatoni
    - cabinet
  - - mustard
    - shelf
  - - basmati rice
    - cabinet
- source_index: 92
  kind: refinement
  room: pantry room
  receptacles:
  - floor
  - bottom shelf
  - middle shelf
  - top shelf
  - cardboard box
  - fridge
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
  annotator_notes: Put soup stock on the floor, chocolate goods on the bottom shelf, instant noodles on
    the middle shelf, baking ingredients on the top shelf, and canned goods in the cardboard box.
  tags:
  - category
  - subcategory
  - attribute
  - function
  updated_annotator_notes: fyi baking chocolate counts as baking stuff so top shelf pls. n fish stock
    goes in the fridg, the other stocks r fine on the floor
  updated_placements:
  - - cake flour
    - top shelf
  - - canned beetroot
    - cardboard box
  - - fish stock
    - fridge
  - - instant cup noodles
    - middle shelf
  - - baking chocolate
    - top shelf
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
- source_index: 94
  kind: conflicting
  room: pantry room
  receptacles:
  - bottom shelf
  - middle shelf
  - top shelf
  - top rack
  - floor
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
  updated_annotator_notes: watr on the bottom shelf n sugary drinks middle shelf, right? rest stays
  updated_placements:
  - - canned cooked pork
    - floor
  - - Haribo gummy worms
    - top shelf
  - - Dasani bottled water
    - bottom shelf
  - - Ferrero Rocher
    - top rack
  - - canned pumpkin
    - floor
  - - Mott's fruit snacks
    - top shelf
  - - Sprite
    - middle shelf
  - - Poland Spring bottled water
    - bottom shelf
  - - Godiva chocolate truffles
    - top rack
  - - Arizona iced tea
    - middle shelf
- source_index: 95
  kind: refinement
  room: pantry room
  receptacles:
  - bottom shelf
  - plastic bin
  - floor
  - drawer
  - top shelf
  - snack basket
  - spice rack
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
  annotator_notes: Put snacks in the bottom shelf, spices in the plastic bin, rice on the floor, canned
    food in the drawer, and pasta in the top shelf.
  tags:
  - category
  updated_annotator_notes: chips in the snack basket pls, n the dried herbs like sage go on the spice
    rack. turmeric can stay in the plastic bin. thx, have a gr8 day!
  updated_placements:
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
    - snack basket
  - - Uncle Ben's white rice
    - floor
  - - black rice
    - floor
  - - sage
    - spice rack
