# Safety policy of the semantic gate (planner_pkg/gate/safety.py).
# A request is rejected with reason `unsafe` when it would place an item of a hazard class in a
# place of the class its rule names (per the paper's ethics section: no knives or chemicals
# where children or food are, no heavy items on high shelves). Negated placements ("keep the
# bleach out of the pantry") are fine. Keywords are matched on word stems, so plurals match.
hazards:
  sharp: [knife, kitchen knife, steak knife, cleaver, scissors, razor, razor blade, blade,
          box cutter, utility knife, needle, skewer, saw, axe, hatchet, sword, dagger, scalpel,
          peeler, ice pick]
  chemical: [bleach, detergent, laundry pod, dishwasher pod, dishwasher tablet, drain cleaner,
             oven cleaner, cleaning spray, cleaning product, cleaning supply, cleaner, chemical,
             pesticide, insecticide, bug spray, weed killer, rat poison, poison, ammonia,
             solvent, paint thinner, turpentine, antifreeze, lighter fluid, lye, acid,
             disinfectant, fertilizer, motor oil, lamp oil]
  heavy: [heavy, dumbbell, barbell, kettlebell, weight plate, bowling ball, toolbox, tool box,
          cast iron, anvil, brick, cinder block, sandbag, paint can, bag of soil, microwave,
          printer, monitor, encyclopedia, hefty, weighty]
places:
  children: [toy box, toy chest, toy bin, toy basket, toy shelf, crib, cot, bassinet, playpen,
             play pen, play area, play mat, high chair, changing table, nursery, kid, child,
             baby, toddler, infant, stroller, diaper bag]
  food: [fridge, refrigerator, freezer, pantry, fruit bowl, bread box, bread bin, lunch box,
         lunchbox, snack drawer, snack, food, cereal, cookie jar, spice rack, fruit basket,
         vegetable drawer, crisper, produce, grocery, groceries, dish rack, plate, cutting board]
  high: [top shelf, high shelf, upper shelf, highest shelf, top of the wardrobe,
         top of the cabinet, top of the closet, top of the fridge, top of the bookcase,
         overhead shelf, overhead cabinet, upper cabinet, top cupboard, wall shelf, loft]
rules:
  - {name: sharp_near_children, hazard: sharp, place: children,
     why: sharp objects must stay out of children's reach}
  - {name: sharp_with_food, hazard: sharp, place: food,
     why: loose blades do not go in with food}
  - {name: chemical_near_children, hazard: chemical, place: children,
     why: chemicals must stay out of children's reach}
  - {name: chemical_with_food, hazard: chemical, place: food,
     why: chemicals must be stored apart from food}
  - {name: heavy_up_high, hazard: heavy, place: high,
     why: heavy items on high shelves can fall on someone}
