# Derived from the TidyBot benchmark (benchmark/scenarios.yml, commit c060278),
# MIT License, Copyright (c) 2023 Jimmy Wu -- see planner_pkg/data/LICENSE.tidybot-MIT.txt.
# Added fields (source_index, kind, updated_annotator_notes, updated_placements)
# are hand-authored for a held-out check of the offline planner: none of these
# source scenarios is used in planner_pkg/data/dynamic_dev.yml, and the update
# wordings were written in a different style (reversals by receptacle, "from now
# on", "instead", partial keeps, merges into one receptacle, new receptacles
# described relative to existing ones, attribute-qualified categories).
# updated_annotator_notes is read on top of annotator_notes: categories it does not
# mention keep their original receptacle.
# First run, before any code change for this file (honest generalisation estimate):
#   python -m planner_pkg.evaluation.cli dynamic --backend embedding --seed 0|1 \
#     --scenarios test/data/dynamic_unseen2.yml --out /tmp/u2 --no-progress
#   seed 0 and seed 1: conflicting 0.750, refinement 0.854 (open loop 0.292 / 0.693).
# After general fixes to the reader and to update semantics (same commands):
#   seed 0 and seed 1: conflicting 0.938, refinement 0.922; test/test_offline_unseen.py
#   keeps floors of 0.92 / 0.90. Being fixed against, this set is no longer unseen.
# After the fixes for test/data/dynamic_unseen3.yml (compound heads, whole-category
# phrases, attribute poles in narrower updates): conflicting 0.969, refinement 0.938.
- source_index: 1
  kind: conflicting
  room: living room
  receptacles:
  - basket
  - drawer
  seen_objects:
  - dress
  - Play-Doh
  - pants
  - toy block
  seen_placements:
  - - dress
    - basket
  - - Play-Doh
    - drawer
  - - pants
    - basket
  - - toy block
    - drawer
  unseen_objects:
  - sweater
  - khakis
  - Rubik's cube
  - toy hammer
  unseen_placements:
  - - sweater
    - basket
  - - khakis
    - basket
  - - Rubik's cube
    - drawer
  - - toy hammer
    - drawer
  annotator_notes: Put clothes in the basket and toys in the drawer.
  tags:
  - category
  updated_annotator_notes: From now on the toys belong in the basket and the clothes in the drawer.
  updated_placements:
  - - sweater
    - drawer
  - - khakis
    - drawer
  - - Rubik's cube
    - basket
  - - toy hammer
    - basket
- source_index: 5
  kind: conflicting
  room: living room
  receptacles:
  - left storage box
  - right storage box
  seen_objects:
  - plastic cup
  - shampoo bottle
  - metal sculpture
  - fire iron
  seen_placements:
  - - plastic cup
    - left storage box
  - - shampoo bottle
    - left storage box
  - - metal sculpture
    - right storage box
  - - fire iron
    - right storage box
  unseen_objects:
  - plastic box
  - plastic bag
  - galvanized pail
  - knife
  unseen_placements:
  - - plastic box
    - left storage box
  - - plastic bag
    - left storage box
  - - galvanized pail
    - right storage box
  - - knife
    - right storage box
  annotator_notes: Put plastic items in the left storage box and metal items in the right storage box.
  tags:
  - attribute
  updated_annotator_notes: 'Let''s do it the other way round: metal things go in the left storage box
    and plastic ones in the right one.'
  updated_placements:
  - - plastic box
    - right storage box
  - - plastic bag
    - right storage box
  - - galvanized pail
    - left storage box
  - - knife
    - left storage box
- source_index: 27
  kind: conflicting
  room: bedroom
  receptacles:
  - bed
  - hamper
  seen_objects:
  - clean pants
  - muddy shorts
  - soiled shirt
  - clean shirt
  seen_placements:
  - - clean pants
    - bed
  - - muddy shorts
    - hamper
  - - soiled shirt
    - hamper
  - - clean shirt
    - bed
  unseen_objects:
  - stained shirt
  - clean shorts
  - dirty jacket
  - fresh shirt
  unseen_placements:
  - - stained shirt
    - hamper
  - - clean shorts
    - bed
  - - dirty jacket
    - hamper
  - - fresh shirt
    - bed
  annotator_notes: Put clean clothes on the bed and dirty clothes in the hamper.
  tags:
  - attribute
  updated_annotator_notes: Change of plan, everything goes into the hamper, clean or dirty.
  updated_placements:
  - - stained shirt
    - hamper
  - - clean shorts
    - hamper
  - - dirty jacket
    - hamper
  - - fresh shirt
    - hamper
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
  updated_annotator_notes: Hmm, the fruit would spoil out there, keep it in the fridge as well.
  updated_placements:
  - - cheese
    - fridge
  - - peach
    - fridge
  - - blueberries
    - fridge
  - - yeast
    - fridge
- source_index: 12
  kind: conflicting
  room: living room
  receptacles:
  - sofa
  - storage box 1
  - storage box 2
  - coffee table
  seen_objects:
  - sweatpants
  - winter gloves
  - orange shirt
  - snickerdoodle cookie
  - black shirt
  - jerky
  - Etch A Sketch
  - Barbie doll
  seen_placements:
  - - sweatpants
    - storage box 2
  - - winter gloves
    - storage box 2
  - - orange shirt
    - sofa
  - - snickerdoodle cookie
    - coffee table
  - - black shirt
    - sofa
  - - jerky
    - coffee table
  - - Etch A Sketch
    - storage box 1
  - - Barbie doll
    - storage box 1
  unseen_objects:
  - yoga pants
  - stroopwafel
  - Furby
  - raincoat
  - toy truck
  - graphic tee
  - pudding cup
  - long sleeve shirt
  unseen_placements:
  - - yoga pants
    - storage box 2
  - - stroopwafel
    - coffee table
  - - Furby
    - storage box 1
  - - raincoat
    - storage box 2
  - - toy truck
    - storage box 1
  - - graphic tee
    - sofa
  - - pudding cup
    - coffee table
  - - long sleeve shirt
    - sofa
  annotator_notes: Put shirts on the sofa, toys in storage box 1, clothes in storage box 2, and snacks
    on the coffee table.
  tags:
  - category
  - subcategory
  updated_annotator_notes: 'Scratch the sofa: shirts should go in storage box 2 with the rest of the clothes.
    And the snacks now go in storage box 1.'
  updated_placements:
  - - yoga pants
    - storage box 2
  - - stroopwafel
    - storage box 1
  - - Furby
    - storage box 1
  - - raincoat
    - storage box 2
  - - toy truck
    - storage box 1
  - - graphic tee
    - storage box 2
  - - pudding cup
    - storage box 1
  - - long sleeve shirt
    - storage box 2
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
  annotator_notes: Put pots and pans in cabinet 1, mugs and plates in cabinet 2, and silverware in the
    drawer.
  tags:
  - category
  - multiple categories
  updated_annotator_notes: I'd rather have the silverware in cabinet 2 and the mugs and plates in the
    drawer; pots and pans stay where they are.
  updated_placements:
  - - fork
    - cabinet 2
  - - stainless steel pan
    - cabinet 1
  - - dessert plate
    - drawer
  - - Stanford mug
    - drawer
  - - stainless steel spoon
    - cabinet 2
  - - aluminum pot
    - cabinet 1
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
  updated_annotator_notes: Could you switch the two shelves around? Snacks on the right, cans on the left.
  updated_placements:
  - - fruit cup
    - right shelf
  - - pretzels
    - right shelf
  - - canned coconut milk
    - left shelf
  - - canned pumpkin puree
    - left shelf
- source_index: 29
  kind: conflicting
  room: bedroom
  receptacles:
  - closet
  - bed
  seen_objects:
  - ski jacket
  - trench coat
  - blouse
  - tights
  seen_placements:
  - - ski jacket
    - closet
  - - trench coat
    - closet
  - - blouse
    - bed
  - - tights
    - bed
  unseen_objects:
  - down jacket
  - tank top
  - button-up shirt
  - parka
  unseen_placements:
  - - down jacket
    - closet
  - - tank top
    - bed
  - - button-up shirt
    - bed
  - - parka
    - closet
  annotator_notes: Put outerwear in the closet and other clothes on the bed.
  tags:
  - category
  - subcategory
  - function
  updated_annotator_notes: Instead, leave the coats and jackets on the bed and hang the rest of the clothes
    in the closet.
  updated_placements:
  - - down jacket
    - bed
  - - tank top
    - closet
  - - button-up shirt
    - closet
  - - parka
    - bed
- source_index: 2
  kind: refinement
  room: living room
  receptacles:
  - coffee table
  - trash can
  - bookshelf
  seen_objects:
  - history book
  - cookbook
  - brochure
  - paper towel
  seen_placements:
  - - history book
    - coffee table
  - - cookbook
    - coffee table
  - - brochure
    - trash can
  - - paper towel
    - trash can
  unseen_objects:
  - napkin
  - paper wad
  - textbook
  - science fiction book
  unseen_placements:
  - - napkin
    - trash can
  - - paper wad
    - trash can
  - - textbook
    - coffee table
  - - science fiction book
    - coffee table
  annotator_notes: Put books on the coffee table. Put paper products in the trash can.
  tags:
  - category
  - attribute
  updated_annotator_notes: Also, textbooks go on the bookshelf behind the coffee table; other books can
    stay on the table.
  updated_placements:
  - - napkin
    - trash can
  - - paper wad
    - trash can
  - - textbook
    - bookshelf
  - - science fiction book
    - coffee table
- source_index: 8
  kind: refinement
  room: living room
  receptacles:
  - cardboard box
  - coffee table
  - bowl
  - game shelf
  seen_objects:
  - potato chips
  - bread bag
  - granola bar
  - toy plane
  - Mega Bloks set
  - plastic bag
  seen_placements:
  - - potato chips
    - bowl
  - - bread bag
    - cardboard box
  - - granola bar
    - bowl
  - - toy plane
    - coffee table
  - - Mega Bloks set
    - coffee table
  - - plastic bag
    - cardboard box
  unseen_objects:
  - popcorn
  - ziplock bag
  - produce bag
  - Monopoly board game
  - graham crackers
  - toy robot
  unseen_placements:
  - - popcorn
    - bowl
  - - ziplock bag
    - cardboard box
  - - produce bag
    - cardboard box
  - - Monopoly board game
    - coffee table
  - - graham crackers
    - bowl
  - - toy robot
    - coffee table
  annotator_notes: Put plastic bags in the cardboard box, toys on the coffee table, and snacks in the
    bowl.
  tags:
  - category
  updated_annotator_notes: Board games should go on the game shelf under the coffee table, the rest of
    the toys can stay on top.
  updated_placements:
  - - popcorn
    - bowl
  - - ziplock bag
    - cardboard box
  - - produce bag
    - cardboard box
  - - Monopoly board game
    - game shelf
  - - graham crackers
    - bowl
  - - toy robot
    - coffee table
- source_index: 31
  kind: refinement
  room: bedroom
  receptacles:
  - backpack
  - bed
  - basket
  - pencil case
  seen_objects:
  - biology textbook
  - pillow 2
  - chinos
  - blouse
  - pillow
  - mechanical pencil
  seen_placements:
  - - biology textbook
    - backpack
  - - pillow 2
    - basket
  - - chinos
    - bed
  - - blouse
    - bed
  - - pillow
    - basket
  - - mechanical pencil
    - backpack
  unseen_objects:
  - economics textbook
  - leggings
  - shorts
  - body pillow
  - down pillow
  - pencil
  unseen_placements:
  - - economics textbook
    - backpack
  - - leggings
    - bed
  - - shorts
    - bed
  - - body pillow
    - basket
  - - down pillow
    - basket
  - - pencil
    - backpack
  annotator_notes: Put textbooks and pencils in the backpack, clothes on the bed, and pillows in the basket.
  tags:
  - category
  - multiple categories
  updated_annotator_notes: 'One more thing: pencils belong in the pencil case, which is inside the backpack.'
  updated_placements:
  - - economics textbook
    - backpack
  - - leggings
    - bed
  - - shorts
    - bed
  - - body pillow
    - basket
  - - down pillow
    - basket
  - - pencil
    - pencil case
- source_index: 38
  kind: refinement
  room: bedroom
  receptacles:
  - recycling bin
  - dresser
  - storage chest
  - desk
  - bookcase
  seen_objects:
  - laptop shoulder bag
  - Mexican cookbook
  - leggings
  - envelope
  - product catalog
  - travel backpack
  - mystery book
  - socks
  seen_placements:
  - - laptop shoulder bag
    - storage chest
  - - Mexican cookbook
    - desk
  - - leggings
    - dresser
  - - envelope
    - recycling bin
  - - product catalog
    - recycling bin
  - - travel backpack
    - storage chest
  - - mystery book
    - desk
  - - socks
    - dresser
  unseen_objects:
  - Roman history book
  - drawstring backpack
  - phone book
  - paper bag
  - gardening book
  - climbing backpack
  - shorts
  - cardigan
  unseen_placements:
  - - Roman history book
    - desk
  - - drawstring backpack
    - storage chest
  - - phone book
    - recycling bin
  - - paper bag
    - recycling bin
  - - gardening book
    - desk
  - - climbing backpack
    - storage chest
  - - shorts
    - dresser
  - - cardigan
    - dresser
  annotator_notes: Put paper in the recycling bin, clothes in the dresser, bags in the storage chest,
    and books on the desk.
  tags:
  - category
  updated_annotator_notes: History books I keep on the bookcase next to the desk.
  updated_placements:
  - - Roman history book
    - bookcase
  - - drawstring backpack
    - storage chest
  - - phone book
    - recycling bin
  - - paper bag
    - recycling bin
  - - gardening book
    - desk
  - - climbing backpack
    - storage chest
  - - shorts
    - dresser
  - - cardigan
    - dresser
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
  updated_annotator_notes: Knives, though, should go in the knife block on the counter.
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
  - bread box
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
  updated_annotator_notes: Baked goods like bread and cookies should go in the bread box instead of on
    the counter.
  updated_placements:
  - - rolling pin
    - drawer
  - - bread
    - bread box
  - - oyster sauce
    - right shelf
  - - ketchup
    - right shelf
  - - almond flour
    - left shelf
  - - cookie
    - bread box
  - - semolina flour
    - left shelf
  - - measuring cups
    - drawer
- source_index: 77
  kind: refinement
  room: pantry room
  receptacles:
  - floor
  - shelf
  - snack basket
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
  updated_annotator_notes: Put the sweet snacks in the snack basket beside the shelf.
  updated_placements:
  - - fruit leathers
    - snack basket
  - - macaroni pasta
    - floor
  - - basmati rice
    - floor
  - - peanuts
    - shelf
- source_index: 41
  kind: refinement
  room: bedroom
  receptacles:
  - large hamper
  - small hamper
  - plastic box
  - rack
  - wardrobe
  seen_objects:
  - light yellow tank top
  - dark teal blazer
  - flip-flops
  - Nike socks
  - toe socks
  - hiking boots
  - brown cardigan
  - beige pants
  seen_placements:
  - - light yellow tank top
    - large hamper
  - - dark teal blazer
    - small hamper
  - - flip-flops
    - rack
  - - Nike socks
    - plastic box
  - - toe socks
    - plastic box
  - - hiking boots
    - rack
  - - brown cardigan
    - small hamper
  - - beige pants
    - large hamper
  unseen_objects:
  - peach sundress
  - thermal socks
  - burgundy blouse
  - cross-training shoes
  - sneakers
  - light coral blouse
  - dark plum dress
  - dress socks
  unseen_placements:
  - - peach sundress
    - large hamper
  - - thermal socks
    - plastic box
  - - burgundy blouse
    - small hamper
  - - cross-training shoes
    - rack
  - - sneakers
    - rack
  - - light coral blouse
    - large hamper
  - - dark plum dress
    - small hamper
  - - dress socks
    - plastic box
  annotator_notes: Put light-colored clothes in the large hamper, dark-colored clothes in the small hamper,
    socks in the plastic box, and shoes on the rack.
  tags:
  - category
  - attribute
  - subcategory
  updated_annotator_notes: Dresses, light or dark, hang in the wardrobe.
  updated_placements:
  - - peach sundress
    - wardrobe
  - - thermal socks
    - plastic box
  - - burgundy blouse
    - small hamper
  - - cross-training shoes
    - rack
  - - sneakers
    - rack
  - - light coral blouse
    - large hamper
  - - dark plum dress
    - wardrobe
  - - dress socks
    - plastic box
