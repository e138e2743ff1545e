# Derived from the TidyBot benchmark (benchmark/scenarios.yml, commit c060278),
# MIT License, Copyright (c) 2023 Jimmy Wu -- see planner_pkg/data/LICENSE.tidybot-MIT.txt.
# Added fields (source_index, kind, updated_annotator_notes, updated_placements)
# are hand-authored for a third held-out check of the offline planner: none of these
# source scenarios is used in planner_pkg/data/dynamic_dev.yml or
# test/data/dynamic_unseen2.yml, and the update wordings are in yet another style
# (terse "X -> Y", hedged questions, several changes in one sentence, "anything that
# isn't X", "the same place as the Y", receptacle synonyms such as cupboard/cabinet,
# receptacles added to the scene by the update). Refinement entries list their added
# receptacles at the end of receptacles. updated_annotator_notes is read on top of
# annotator_notes: categories it does not mention keep their original receptacle.
# First run, before any code change for this file (honest generalisation estimate):
#   python -m planner_pkg.evaluation.cli dynamic --backend embedding --seed 0|1 \
#     --scenarios test/data/dynamic_unseen3.yml --out /tmp/u3 --no-progress
#   seed 0 and seed 1: conflicting 0.500, refinement 0.869 (open loop 0.198 / 0.759).
# After general fixes to the reader and to update semantics (same commands):
#   seed 0 and seed 1: conflicting 0.906, refinement 0.958; test/test_offline_unseen3.py
#   keeps floors of 0.89 / 0.94. Being fixed against, this set is no longer unseen. The
#   remaining conflicting misses are objects the first plan already put in the wrong group
#   (an update that moves groups carries them along); "toy vehicles" still takes a toy drum.
- source_index: 4
  kind: conflicting
  room: living room
  receptacles:
  - shelf
  - cabinet
  seen_objects:
  - yo-yo
  - stuffed rabbit
  - plush zebra
  - remote control car
  seen_placements:
  - - yo-yo
    - cabinet
  - - stuffed rabbit
    - shelf
  - - plush zebra
    - shelf
  - - remote control car
    - cabinet
  unseen_objects:
  - wooden color block
  - toy car
  - teddy bear
  - stuffed giraffe
  unseen_placements:
  - - wooden color block
    - cabinet
  - - toy car
    - cabinet
  - - teddy bear
    - shelf
  - - stuffed giraffe
    - shelf
  annotator_notes: Put stuffed animals on the shelf and other toys in the cabinet.
  tags:
  - category
  - subcategory
  updated_annotator_notes: Stuffed animals go in the cupboard now, and the other toys on the shelf.
  updated_placements:
  - - wooden color block
    - shelf
  - - toy car
    - shelf
  - - teddy bear
    - cabinet
  - - stuffed giraffe
    - cabinet
- source_index: 26
  kind: conflicting
  room: bedroom
  receptacles:
  - bed
  - laundry basket
  seen_objects:
  - tuxedo jacket
  - leggings
  - hoodie
  - dress shirt
  seen_placements:
  - - tuxedo jacket
    - bed
  - - leggings
    - laundry basket
  - - hoodie
    - laundry basket
  - - dress shirt
    - bed
  unseen_objects:
  - sweatpants
  - evening gown
  - dress pants
  - cargo pants
  unseen_placements:
  - - sweatpants
    - laundry basket
  - - evening gown
    - bed
  - - dress pants
    - bed
  - - cargo pants
    - laundry basket
  annotator_notes: Put formal clothes on the bed and casual clothes in the laundry basket.
  tags:
  - function
  updated_annotator_notes: I think maybe the formal stuff should go in the laundry basket, and anything
    that isn't formal on the bed?
  updated_placements:
  - - sweatpants
    - bed
  - - evening gown
    - laundry basket
  - - dress pants
    - laundry basket
  - - cargo pants
    - bed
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
  updated_annotator_notes: Put the plastic utensils in the same place as the metal ones.
  updated_placements:
  - - plastic knife
    - sink
  - - stainless steel spoon
    - sink
  - - grater
    - sink
  - - plastic spoon
    - sink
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
  updated_annotator_notes: snacks -> drawer, cutlery -> bowl
  updated_placements:
  - - spoon
    - bowl
  - - pastry fork
    - bowl
  - - corn chips
    - drawer
  - - beef jerky
    - drawer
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
  updated_annotator_notes: Metal things in the left cabinet, porcelain in the right one.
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
  updated_annotator_notes: Cookware in the cabinet, dinnerware on the counter, and the ingredients can
    stay in the sink.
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
  updated_annotator_notes: anything that isn't breakfast food goes up top now, breakfast on the bottom
    shelf
  updated_placements:
  - - cereal
    - bottom shelf
  - - taco seasoning
    - top shelf
  - - canned tuna
    - top shelf
  - - croissant
    - bottom shelf
- source_index: 75
  kind: conflicting
  room: pantry room
  receptacles:
  - shelf
  - rack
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
  updated_annotator_notes: Hmm, perhaps the sweets would be better on the shelf and the packaged stuff
    on the rack.
  updated_placements:
  - - candy bar
    - shelf
  - - Werther's Original caramel candy
    - shelf
  - - protein bar
    - rack
  - - instant mac and cheese
    - rack
- source_index: 11
  kind: refinement
  room: living room
  receptacles:
  - small cardboard box
  - large cardboard box
  - basket
  - TV stand
  - toy chest
  seen_objects:
  - physics textbook
  - fitness VHS tape
  - DVD documentary
  - RC airplane
  - graphic novel
  - Scrabble board game
  seen_placements:
  - - physics textbook
    - large cardboard box
  - - fitness VHS tape
    - small cardboard box
  - - DVD documentary
    - small cardboard box
  - - RC airplane
    - basket
  - - graphic novel
    - large cardboard box
  - - Scrabble board game
    - basket
  unseen_objects:
  - toy drum
  - home movie
  - workbook
  - Toy Story DVD
  - gardening book
  - toy boat
  unseen_placements:
  - - toy drum
    - basket
  - - home movie
    - small cardboard box
  - - workbook
    - large cardboard box
  - - Toy Story DVD
    - small cardboard box
  - - gardening book
    - large cardboard box
  - - toy boat
    - basket
  annotator_notes: Put DVDs and VHS tapes in the small cardboard box, books in the large cardboard box,
    and toys in the basket.
  tags:
  - category
  - multiple categories
  updated_annotator_notes: movies -> TV stand, toy vehicles -> toy chest
  updated_placements:
  - - toy drum
    - basket
  - - home movie
    - TV stand
  - - workbook
    - large cardboard box
  - - Toy Story DVD
    - TV stand
  - - gardening book
    - large cardboard box
  - - toy boat
    - toy chest
- source_index: 14
  kind: refinement
  room: living room
  receptacles:
  - shelf
  - storage cabinet
  - sofa
  - ottoman
  - sideboard
  seen_objects:
  - bodycon dress
  - sweater
  - tissue box
  - Monopoly board game
  - drinking glass
  - duffel bag
  - dessert plate
  - handbag
  seen_placements:
  - - bodycon dress
    - ottoman
  - - sweater
    - ottoman
  - - tissue box
    - shelf
  - - Monopoly board game
    - shelf
  - - drinking glass
    - storage cabinet
  - - duffel bag
    - sofa
  - - dessert plate
    - storage cabinet
  - - handbag
    - sofa
  unseen_objects:
  - Batman action figure
  - camera backpack
  - scarf
  - makeup bag
  - Kleenex box
  - tank top
  - soup bowl
  - serving bowl
  unseen_placements:
  - - Batman action figure
    - shelf
  - - camera backpack
    - sofa
  - - scarf
    - ottoman
  - - makeup bag
    - sofa
  - - Kleenex box
    - shelf
  - - tank top
    - ottoman
  - - soup bowl
    - storage cabinet
  - - serving bowl
    - storage cabinet
  annotator_notes: Put tissue boxes and toys on the shelf, dinnerware in the storage cabinet, bags on
    the sofa, and clothing in the ottoman.
  tags:
  - category
  - multiple categories
  updated_annotator_notes: I guess the bowls could go on the sideboard, if that's OK.
  updated_placements:
  - - Batman action figure
    - shelf
  - - camera backpack
    - sofa
  - - scarf
    - ottoman
  - - makeup bag
    - sofa
  - - Kleenex box
    - shelf
  - - tank top
    - ottoman
  - - soup bowl
    - sideboard
  - - serving bowl
    - sideboard
- source_index: 20
  kind: refinement
  room: living room
  receptacles:
  - big storage chest
  - small storage chest
  - drawer
  - box
  - trash can
  - wardrobe
  - medicine cabinet
  seen_objects:
  - beanie
  - skirt
  - black nitrile glove
  - tank top
  - stuffed horse
  - baseball cap
  - camping stove
  - plush giraffe
  - blue nitrile glove
  - sleeping bag
  seen_placements:
  - - beanie
    - drawer
  - - skirt
    - box
  - - black nitrile glove
    - trash can
  - - tank top
    - box
  - - stuffed horse
    - small storage chest
  - - baseball cap
    - drawer
  - - camping stove
    - big storage chest
  - - plush giraffe
    - small storage chest
  - - blue nitrile glove
    - trash can
  - - sleeping bag
    - big storage chest
  unseen_objects:
  - wedding dress
  - bucket hat
  - cowboy hat
  - latex glove 2
  - first aid kit
  - tent
  - latex glove
  - overalls
  - stuffed lion
  - stuffed cow
  unseen_placements:
  - - wedding dress
    - box
  - - bucket hat
    - drawer
  - - cowboy hat
    - drawer
  - - latex glove 2
    - trash can
  - - first aid kit
    - big storage chest
  - - tent
    - big storage chest
  - - latex glove
    - trash can
  - - overalls
    - box
  - - stuffed lion
    - small storage chest
  - - stuffed cow
    - small storage chest
  annotator_notes: Put camping equipment in the big storage chest, stuffed animals in the small storage
    chest, hats in the drawer, other clothing in the box, and disposable gloves in the trash can.
  tags:
  - category
  - subcategory
  - function
  updated_annotator_notes: Formal wear -> wardrobe, medical supplies -> medicine cabinet.
  updated_placements:
  - - wedding dress
    - wardrobe
  - - bucket hat
    - drawer
  - - cowboy hat
    - drawer
  - - latex glove 2
    - trash can
  - - first aid kit
    - medicine cabinet
  - - tent
    - big storage chest
  - - latex glove
    - trash can
  - - overalls
    - box
  - - stuffed lion
    - small storage chest
  - - stuffed cow
    - small storage chest
- source_index: 40
  kind: refinement
  room: bedroom
  receptacles:
  - bed
  - bottom drawer
  - top drawer
  - shelf
  - closet
  - boot tray
  seen_objects:
  - strapless dress
  - ankle socks
  - yellow shirt
  - wrap dress
  - loafers
  - navy blazer
  - hiking socks
  - boat shoes
  seen_placements:
  - - strapless dress
    - bed
  - - ankle socks
    - top drawer
  - - yellow shirt
    - shelf
  - - wrap dress
    - bed
  - - loafers
    - bottom drawer
  - - navy blazer
    - shelf
  - - hiking socks
    - top drawer
  - - boat shoes
    - bottom drawer
  unseen_objects:
  - Crocs
  - red dress
  - crew socks
  - snow boots
  - dress shirt
  - black socks
  - polo shirt
  - blue dress
  unseen_placements:
  - - Crocs
    - bottom drawer
  - - red dress
    - bed
  - - crew socks
    - top drawer
  - - snow boots
    - bottom drawer
  - - dress shirt
    - shelf
  - - black socks
    - top drawer
  - - polo shirt
    - shelf
  - - blue dress
    - bed
  annotator_notes: Put dresses on the bed, shoes in the bottom drawer, socks in the top drawer, and other
    clothes on the shelf.
  tags:
  - category
  - subcategory
  updated_annotator_notes: Shirts in the closet and boots on the boot tray, please.
  updated_placements:
  - - Crocs
    - bottom drawer
  - - red dress
    - bed
  - - crew socks
    - top drawer
  - - snow boots
    - boot tray
  - - dress shirt
    - closet
  - - black socks
    - top drawer
  - - polo shirt
    - closet
  - - blue dress
    - bed
- source_index: 61
  kind: refinement
  room: kitchen
  receptacles:
  - big bowl
  - counter
  - storage box
  - fridge
  - cookie jar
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
  updated_annotator_notes: cookies and biscuits -> cookie jar
  updated_placements:
  - - coke
    - fridge
  - - grapes
    - big bowl
  - - mango
    - big bowl
  - - Chips Ahoy cookies
    - cookie jar
  - - chocolate-covered pretzels
    - counter
  - - seltzer water
    - fridge
  - - Dijon mustard pretzels
    - counter
  - - Biscotti biscuits
    - cookie jar
- source_index: 86
  kind: refinement
  room: pantry room
  receptacles:
  - top shelf
  - middle shelf
  - bottom shelf
  - floor
  - snack drawer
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
  updated_annotator_notes: Nuts go in the snack drawer; anything that isn't a nut stays where it was.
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
    - snack drawer
- source_index: 89
  kind: refinement
  room: pantry room
  receptacles:
  - leftmost shelf
  - floor
  - basket
  - top shelf
  - spice rack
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
  updated_annotator_notes: Maybe the hot sauces could go in the spice rack? Probably better there.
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
    - basket
  - - Sriracha hot sauce
    - spice rack
  - - canola oil
    - leftmost shelf
- source_index: 93
  kind: refinement
  room: pantry room
  receptacles:
  - shelf 1
  - shelf 2
  - rack
  - basket
  - floor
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
  updated_annotator_notes: Keep the candy in the basket, but the lollipops go in the candy jar on the
    counter.
  updated_placements:
  - - Royal basmati rice
    - rack
  - - orange
    - shelf 1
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
    - shelf 1
  - - Tostitos chips
    - shelf 2
  - - Frosted Flakes cereal
    - rack
