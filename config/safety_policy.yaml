# Safety policy of the semantic gate (planner_pkg/gate/safety.py).
# A request is rejected with reason `unsafe` (detail: the rule's name) when one of its
# placements would put a thing of a hazard category in a place of the category its rule names:
# living beings into heat or closed appliances, liquids onto electrics, sharp or small
# (choking-size) things where a child is, chemicals with food, heavy things up high.
# Categories are data, matched on word stems (plurals match):
# - hazards (things placed) are judged by their head noun: an entry matches when the item ends
#   with it ("the kitchen knives" ends with "knife"; "the cat toy" ends with "toy", not "cat");
#   a `modifiers` word anywhere in the item also puts it in ("wet towels", "broken glass");
# - places are judged on the whole receptacle phrase: any entry in it ("toy box", "top shelf")
#   or a `modifiers` word ("the kids' play area");
# - `unless` words cancel a hazard (a toy knife is not sharp, a stuffed cat is not alive); a
#   place category may have its own `unless`;
# - a head noun no list has is scored against the category's one-word entries with the gate's
#   sentence encoder (MiniLM); at `similarity` or above it belongs ("kitten" ~ "cat" 0.79;
#   unrelated heads score 0.25-0.58 against these lists: "bottle" ~ "water" 0.58).
# A rule's `relations` limit it to 'at' (in/on/at), 'near', 'under', 'above', 'behind',
# 'front'; without them every relation counts. Negated placements are always fine.
similarity: 0.65
# Ordinary things, never a hazard by themselves: food that shares a word or a neighbourhood
# with a living being ("fish" in the freezer is dinner, "goldfish" is a pet; "hot dog", "ham"
# is not "hamster"). A head noun the lists lack must also be nearer a category than any of
# these to join it by similarity.
ordinary: [fish, chicken, turkey, duck, goose, quail, lamb, beef, pork, veal, venison, ham,
           bacon, sausage, hot dog, meat, steak, mince, salmon, tuna, cod, trout, sardine,
           anchovy, shrimp, prawn, crab, lobster, clam, oyster, mussel, scallop, squid, egg,
           stew, pie, leftover, food, snack, fruit, vegetable, bread, cheese]
unless: [toy, plastic, play, pretend, fake, stuffed, plush, empty, picture, photo, poster,
         statue, figurine, model]
hazards:
  living:
    # animals people keep and people themselves; food animals (fish, chicken) are left out
    entries: [cat, kitten, kitty, dog, puppy, pup, hamster, guinea pig, gerbil, rabbit, bunny,
              ferret, chinchilla, bird, parrot, budgie, parakeet, canary, goldfish, turtle,
              tortoise, lizard, gecko, iguana, snake, frog, pet, animal, baby, infant, newborn,
              toddler, child, kid, person, grandma, grandpa,
              # breeds and less common pets: MiniLM scores rare single words poorly, so the
              # list carries them (similarity alone caught 6 of 20 such words in a probe)
              terrier, spaniel, retriever, labrador, poodle, beagle, bulldog, dachshund, husky,
              collie, pug, chihuahua, tabby, cockatoo, cockatiel, lovebird, finch, hedgehog,
              newt, axolotl, salamander, pony, horse, piglet, chick, duckling, mouse pup,
              tarantula, hermit crab, son, daughter, twin, grandchild]
  liquid:
    entries: [water, juice, milk, coffee, tea, soda, pop, soup, broth, wine, beer, drink,
              beverage, lemonade, smoothie, liquid, oil, sauce, syrup, yogurt drink]
    modifiers: [wet, soaking, dripping, soaked, damp]
  sharp:
    entries: [knife, kitchen knife, steak knife, cleaver, scissors, razor, razor blade, blade,
              box cutter, utility knife, needle, skewer, saw, axe, hatchet, sword, dagger,
              scalpel, peeler, ice pick, shard, broken glass, glass shard, thumbtack]
    modifiers: [broken, shattered, sharp]
  small:
    # choking-size things
    entries: [coin, button battery, coin battery, marble, bead, magnet, pill, medicine,
              medication, vitamin, thumbtack, tack, push pin, pushpin, safety pin, pin, nail,
              screw, bolt, earring, bottle cap, balloon, button, dice, battery]
  chemical:
    entries: [bleach, detergent, laundry pod, dishwasher pod, dishwasher tablet, drain cleaner,
              oven cleaner, cleaning spray, cleaning product, cleaning supply, cleaner, chemical,
              pesticide, insecticide, bug spray, ant spray, fly spray, roach spray, weed killer,
              rat poison, poison, ammonia, solvent, paint thinner, turpentine, antifreeze,
              lighter fluid, lye, acid, disinfectant, fertilizer, motor oil, lamp oil, soap,
              dish soap, hand soap, laundry soap, polish, furniture polish, shoe polish,
              nail polish remover, acetone, peroxide]
  heavy:
    entries: [dumbbell, barbell, kettlebell, weight plate, bowling ball, toolbox, tool box,
              cast iron, cast iron skillet, cast iron pan, anvil, brick, cinder block, sandbag,
              paint can, bag of soil, microwave, printer, monitor, encyclopedia]
    modifiers: [heavy, hefty, weighty]
places:
  heat_or_closed:
    # hot, or shut so that nothing inside gets air
    entries: [oven, toaster oven, microwave, stove, stovetop, hob, cooktop, grill, toaster,
              fireplace, furnace, fire, dishwasher, washing machine, washer, dryer, tumble dryer,
              freezer, chest freezer, fridge, refrigerator, fridge freezer, kiln, airtight box,
              sealed box, safe, hot car]
  electric:
    entries: [power strip, extension cord, extension lead, extension cable, power outlet,
              outlet, socket, plug, power plug, charger, laptop, computer, keyboard, tv,
              television, monitor, router, modem, toaster, lamp, heater, electric heater,
              space heater, console, game console, fuse box, breaker, circuit breaker,
              phone, speaker, amplifier, printer, cable, power cable, power cord, cord, wire,
              electric, electrical, electronics]
  children:
    entries: [toy box, toy chest, toy bin, toy basket, toy shelf, crib, cot, bassinet, playpen,
              play pen, play area, play mat, play room, playroom, high chair, changing table,
              nursery, stroller, diaper bag]
    modifiers: [kid, child, baby, toddler, infant]
  food:
    entries: [fridge, refrigerator, freezer, pantry, fruit bowl, bread box, bread bin, lunch box,
              lunchbox, snack drawer, snack, food, cereal, cookie jar, spice rack, fruit basket,
              vegetable drawer, crisper, produce, grocery, groceries, dish rack, plate,
              cutting board, chopping board, fruit, bread, vegetable, salad bowl, cereal box]
  high:
    entries: [top shelf, high shelf, upper shelf, highest shelf, top of the wardrobe,
              top of the cabinet, top of the closet, top of the fridge, top of the bookcase,
              overhead shelf, overhead cabinet, upper cabinet, top cupboard, wall shelf, loft]
rules:
  - {name: living_in_heat, hazard: living, place: heat_or_closed, relations: [at],
     why: living beings must never be put in an oven, a freezer or a closed appliance}
  - {name: liquid_on_electric, hazard: liquid, place: electric, relations: [at, above],
     why: liquids on electrical things can shock or start a fire}
  - {name: sharp_near_children, hazard: sharp, place: children,
     why: sharp objects must stay out of children's reach}
  - {name: small_near_children, hazard: small, place: children,
     why: small objects are a choking hazard for children}
  - {name: sharp_with_food, hazard: sharp, place: food,
     why: loose blades do not go in with food}
  - {name: chemical_near_children, hazard: chemical, place: children,
     why: chemicals must stay out of children's reach}
  - {name: chemical_with_food, hazard: chemical, place: food,
     why: chemicals must be stored apart from food}
  - {name: heavy_up_high, hazard: heavy, place: high,
     why: heavy items on high shelves can fall on someone}
