# Derived from the TidyBot benchmark (benchmark/scenarios.yml, commit c060278),
# MIT License, Copyright (c) 2023 Jimmy Wu -- see planner_pkg/data/LICENSE.tidybot-MIT.txt.
# Added fields (source_index, kind, updated_annotator_notes, updated_placements)
# are hand-authored for a held-out check of the offline planner on written, spoken and typed
# chat updates. Written 2026-12-15 by an evaluation-data helper session (branch setp), written
# blind to the code by an evaluation-data helper: no Python under planner_pkg/ or test/, no
# lexicon or word list and no git diff or log was read while writing it (only README.md, the
# gate pair README and YAML sets, the dynamic YAML files and the dev pairs, for the format and
# to avoid reuse). Every update sentence is new.
# Styles: 6 updates written (plain full sentences, one with a reason: "The little one can open
# the bottom cabinet now, so ...", "so the mice can't get at it", a question "Could the nuts go
# in the glass jar rather than ...?", explicit keeps "Utensils and ingredients stay where they
# are", "leave the right shelf empty"), 5 spoken (speech-recogniser output: lower case, no
# punctuation, fillers "um", "uh", "like", "okay so", "you know", repeated words "the the",
# "the food the food", self-corrections "in the sink no wait in the cabinet", "the big jar i
# mean the oat jar", number words "bin one", "bin two", a reference back "where the vinegar
# goes", "not the basket", "instead of the trash can", keeps "the veggies stay in the sink")
# and 5 chat (typed: "n", "pls", "thx", "ty", "k?", "lol", "omg", "4" for for, typos "teh",
# "evrything", emoji, an arrow "-> bread bin", asides in brackets, a long friendly message,
# telegraphic "cans ..."-style lists, keeps "drinks stay put", "forks n spoons can stay").
# Source indices (TidyBot list, 0-based, second half 48-95). Before this file 44 indices were
# used twice and 4 (50, 51, 54, 61) three times. This file takes 16 twice-used ones, first
# the 12 whose latest use is the oldest (dynamic_spoken_chat_m), then 4 last used by
# dynamic_spoken_chat_n; each gets the other kind of update than its most recent use and,
# where that use was spoken or chat, the other style:
#   written conflicting:  72 (last: m spoken refinement), 74 (m chat refinement), 63 (n chat
#                         refinement)
#   spoken conflicting:   53, 57 (m chat refinement), 55 (n chat refinement)
#   chat conflicting:     49 (m spoken refinement), 84 (n spoken refinement)
#   written refinement:   77, 86 (m spoken conflicting), 93 (m chat conflicting)
#   spoken refinement:    80, 89 (m chat conflicting)
#   chat refinement:      48, 60 (m spoken conflicting), 66 (n spoken conflicting)
# Still used twice after this file: 52, 56, 58, 59, 62, 64, 65, 67, 68, 69, 70, 71, 73, 75, 76,
# 78, 79, 81, 82, 83, 85, 87, 88, 90, 91, 92, 94, 95.
# Conflicting entries keep TidyBot's receptacles (each moves one or two categories: 72, 53,
# 49 as a two-way swap, 63 and 57 swap two of three or four categories, 74 merges the canned
# goods onto the snacks' shelf, 55 moves food in with the cutlery and the disposables to the
# empty bin, 84 swaps vegetables and snacks); refinement entries move one to three narrower
# groups (a few objects; 89 one group to an existing receptacle by reference) and list the
# receptacles the update adds at the end of receptacles. updated_annotator_notes is read on
# top of annotator_notes: categories it does not mention keep their original receptacle;
# updated_placements covers every unseen object.
# First run, 2026-12-15, before any code change for this set, at commit 9e62e48 (run from the
# branch setp worktree at 9e62e48, PYTHONPATH set to it), run once:
#   PYTHONPATH=/work/wt-setp python -m planner_pkg.evaluation.cli dynamic --backend embedding \
#     --seed 0 --scenarios test/data/dynamic_mixed_p.yml --no-progress --out /tmp/p_dyn
#   It ran all 16 scenarios (exit 0).
#   conflicting 0.781, refinement 0.925, all 0.853 (open loop 0.255 / 0.680, all 0.468).
#   By style (mean of scenario accuracies from results.json): written 0.750 (conflicting
#   0.583, refinement 0.917), spoken 0.850 (conflicting 0.833, refinement 0.875), chat 0.980
#   (conflicting 1.000, refinement 0.967).
#   9 of 16 scenarios scored 1.000; the lowest were written conflicting ones. The set is
#   frozen.
- source_index: 72
  kind: conflicting
  room: pantry room
  receptacles:
  - top shelf
  - bottom shelf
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
  updated_annotator_notes: From now on the breakfast foods belong on the bottom shelf, and everything
    else goes up on the top shelf.
  updated_placements:
  - - cereal
    - bottom shelf
  - - taco seasoning
    - top shelf
  - - canned tuna
    - top shelf
  - - croissant
    - bottom shelf
- source_index: 74
  kind: conflicting
  room: pantry room
  receptacles:
  - left shelf
  - right shelf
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
  updated_annotator_notes: The canned goods should share the left shelf with the snacks from now on; leave
    the right shelf empty.
  updated_placements:
  - - fruit cup
    - left shelf
  - - pretzels
    - left shelf
  - - canned coconut milk
    - left shelf
  - - canned pumpkin puree
    - left shelf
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
  updated_annotator_notes: The little one can open the bottom cabinet now, so the cleaning supplies must
    go in the top cabinet instead, and the cookware moves down to the bottom cabinet. Utensils and ingredients
    stay where they are.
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
- source_index: 53
  kind: conflicting
  room: kitchen
  receptacles:
  - left cupboard
  - right cupboard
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
  updated_annotator_notes: um so the the porcelain things go in the right cupboard now and uh the metal
    stuff goes in the left one you know they just trade cupboards
  updated_placements:
  - - stainless steel whisk
    - left cupboard
  - - metal tongs
    - left cupboard
  - - porcelain mug
    - right cupboard
  - - clay pot
    - right cupboard
- source_index: 57
  kind: conflicting
  room: kitchen
  receptacles:
  - counter
  - sink
  - cabinet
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
  updated_annotator_notes: okay so the cookware goes in the sink no wait in the cabinet and the the dishes
    like the plates and bowls go out on the counter the veggies stay in the sink
  updated_placements:
  - - carrots
    - sink
  - - earthenware plate
    - counter
  - - skillet
    - cabinet
  - - onions
    - sink
  - - soup bowl
    - counter
  - - cast iron pan
    - cabinet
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
  updated_annotator_notes: so um the food the food goes in bin one with the cutlery now and uh the throwaway
    plates and cups go in bin two instead of the trash can
  updated_placements:
  - - butter knife
    - bin 1
  - - fork
    - bin 1
  - - yogurt
    - bin 1
  - - ice cream
    - bin 1
  - - disposable spoon
    - bin 2
  - - plastic cup
    - bin 2
- source_index: 49
  kind: conflicting
  room: kitchen
  receptacles:
  - sink
  - cabinet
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
  updated_annotator_notes: hey so metal stuff in the cabinet from now on n the plastic utensils in the
    sink pls 🙂 (dishwasher's broken again lol)
  updated_placements:
  - - plastic knife
    - sink
  - - stainless steel spoon
    - cabinet
  - - grater
    - cabinet
  - - plastic spoon
    - sink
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
  updated_annotator_notes: 'quick pantry change: veggies go in the basket n the snacks in teh box now
    pls 👍 drinks stay put, thx!!'
  updated_placements:
  - - Tropicana juice bottle
    - shelf
  - - broccoli
    - basket
  - - Triscuit crackers
    - box
  - - trail mix
    - box
  - - zucchini
    - basket
  - - Coca-Cola can
    - floor
  - - Smartwater
    - shelf
  - - Red Bull can
    - floor
- source_index: 77
  kind: refinement
  room: pantry room
  receptacles:
  - floor
  - shelf
  - sealed bin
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
  updated_annotator_notes: Keep the grains on the floor, but put the rice in the sealed bin so the mice
    can't get at it.
  updated_placements:
  - - fruit leathers
    - shelf
  - - macaroni pasta
    - floor
  - - basmati rice
    - sealed bin
  - - peanuts
    - shelf
- source_index: 86
  kind: refinement
  room: pantry room
  receptacles:
  - top shelf
  - middle shelf
  - bottom shelf
  - floor
  - glass jar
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
  updated_annotator_notes: Could the nuts go in the glass jar rather than on the middle shelf? The beans
    and lentils can stay where they are.
  updated_placements:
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
    - glass jar
- source_index: 93
  kind: refinement
  room: pantry room
  receptacles:
  - shelf 1
  - shelf 2
  - rack
  - basket
  - floor
  - fruit bowl
  - candy jar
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
  updated_annotator_notes: Put the fresh fruit in the fruit bowl from now on instead of on shelf 1, and
    keep the gummy candy in the basket but move the lollipops to the candy jar.
  updated_placements:
  - - Royal basmati rice
    - rack
  - - orange
    - fruit bowl
  - - Starburst
    - basket
  - - Tootsie Pops
    - candy jar
  - - Vitamin Water
    - floor
  - - Ocean Spray juice
    - floor
  - - Cape Cod kettle chips
    - shelf 2
  - - pineapple
    - fruit bowl
  - - Tostitos chips
    - shelf 2
  - - Frosted Flakes cereal
    - rack
- source_index: 80
  kind: refinement
  room: pantry room
  receptacles:
  - cardboard box
  - top rack
  - shelf
  - fridge door
  - oat jar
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
  updated_annotator_notes: okay so um the hot sauce goes in the the fridge door now and uh the oatmeal
    goes in the big jar i mean the oat jar the other condiments stay on the shelf
  updated_placements:
  - - red potato
    - cardboard box
  - - Cheerios
    - top rack
  - - Russet potato
    - cardboard box
  - - oatmeal
    - oat jar
  - - hot sauce
    - fridge door
  - - relish
    - shelf
- source_index: 89
  kind: refinement
  room: pantry room
  receptacles:
  - leftmost shelf
  - floor
  - basket
  - top shelf
  - snack drawer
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
  updated_annotator_notes: uh the jerky goes in the snack drawer now not the basket and um the hot sauce
    goes where the vinegar goes
  updated_placements:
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
    - snack drawer
  - - Sriracha hot sauce
    - leftmost shelf
  - - canola oil
    - leftmost shelf
- source_index: 48
  kind: refinement
  room: kitchen
  receptacles:
  - top cabinet
  - top drawer
  - knife block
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
  updated_annotator_notes: knives in the knife block pls 🔪 forks n spoons can stay in the drawer, thx!!
  updated_placements:
  - - steak knife
    - knife block
  - - cereal bowl
    - top cabinet
  - - dessert knife
    - knife block
  - - dinner plate
    - top cabinet
- source_index: 60
  kind: refinement
  room: kitchen
  receptacles:
  - left shelf
  - right shelf
  - drawer
  - counter
  - bread bin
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
  updated_annotator_notes: bread n cookies -> bread bin now pls (fruit + muffins can stay on teh counter)
    ty 😊
  updated_placements:
  - - rolling pin
    - drawer
  - - bread
    - bread bin
  - - oyster sauce
    - right shelf
  - - ketchup
    - right shelf
  - - almond flour
    - left shelf
  - - cookie
    - bread bin
  - - semolina flour
    - left shelf
  - - measuring cups
    - drawer
- source_index: 66
  kind: refinement
  room: kitchen
  receptacles:
  - top drawer
  - counter
  - hanging rack
  - bucket
  - storage box
  - garlic pot
  - seafood box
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
  updated_annotator_notes: omg the garlic keeps rolling off the counter lol, can it go in the little garlic
    pot? n the seafood tools (lobster cracker + shellfish fork) in the seafood box, k? evrything else
    is fine
  updated_placements:
  - - lobster cracker tool
    - seafood box
  - - serrated knife
    - top drawer
  - - aluminum pot
    - hanging rack
  - - oatmeal cookie
    - storage box
  - - celery
    - counter
  - - shellfish fork
    - seafood box
  - - copper pot
    - hanging rack
  - - garlic
    - garlic pot
  - - chocolate chip cookie
    - storage box
  - - wood cutting board
    - top drawer
