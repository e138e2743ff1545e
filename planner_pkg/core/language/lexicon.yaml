# The lexicon of planner_pkg's language layer: every hand-written word list of the offline
# reading of requests (the one reader that the gate, the offline planner and summary share, and
# the speech and chat front end), in one file, loaded by planner_pkg.core.language.lexicon. General household English, not fitted to any
# test sentence. Words are matched lower-cased; nouns are compared by lemma (plurals folded), so
# list singular forms where a section says so. A user may point the gate at a copy of this file
# (gate config `lexicon: PATH`).

# ============================================================ receptacles
# Receptacle synonyms: applied only when the scene (or the earlier text) does not hold both
# variants as distinct receptacles.
receptacle_synonyms:
  - [sofa, couch, settee, loveseat, love seat, chesterfield, davenport]
  - [trash can, garbage can, trash bin, garbage bin, rubbish bin, waste bin, wastebasket,
     waste basket, wastepaper basket, dustbin, bin, trash, garbage, rubbish, waste]
  - [recycling bin, recycle bin, recycling box, recycling]
  - [cabinet, cupboard]
  - [nightstand, night stand, bedside table, night table, bedside cabinet, bedside]
  - [dresser, chest of drawers, chest-of-drawers, bureau]
  - [closet, wardrobe, armoire]
  - [bookcase, bookshelf, book shelf]
  - [shelf, shelving, shelving unit, ledge]
  - [rack, stand]
  - [shoe rack, shoe stand, shoe shelf]
  - [coat rack, coat stand, coat hook, hat stand]
  - [toy chest, toy box, toy bin]
  - [storage box, storage bin, storage container]
  - [laundry basket, clothes basket, wash basket, hamper, laundry hamper, clothes hamper,
     linen basket]
  - [desk, writing desk, work desk]
  - [table, dining table, kitchen table]
  - [coffee table, cocktail table]
  - [side table, end table, accent table]
  - [counter, countertop, worktop, kitchen counter]
  - [fridge, refrigerator, icebox]
  - [sink, basin, washbasin]
  - [drawer, drawers]
  - [bed, mattress]
  - [chair, armchair, seat]
  - [ottoman, footstool, pouf, pouffe]
  - [floor, ground]
  - [hook, peg]
  - [tub, bathtub, bath]
  - [bench, settle]
  - [cot, crib]
  - [pantry, larder]
  - [hob, stove, cooker]
  # third round: common household words from general usage
  - [bucket, pail]
  - [dish rack, drying rack, dish drainer, draining rack, plate rack]
  - [cubby, cubbyhole, cubby hole]
  - [trunk, chest]
  - [tote, tote bag]
  # words the offline reader matched word by word, now shared
  - [mantel, mantelpiece]
  - [mat, rug, doormat]

# Receptacle words that loosely name a receptacle of another kind ("the container" for a scene's
# box, bin or tub): the reader may ground the first to any of the others, one way only, and the
# others are not synonyms of each other.
receptacle_related:
  container: [box, bin, tub]
  can: [bin]
  hamper: [laundry]
  bowl: [dish]
  backpack: [bag, rucksack, schoolbag]
  stool: [seat]
  table: [tabletop]

# Nouns that name receptacles even without a preposition in front ("The desk is where ..."); with
# no scene, a run of modifiers before one names a receptacle, and a typo may be corrected to one.
receptacle_nouns: [shelf, shelves, shelving, bookcase, bookshelf, cabinet, cupboard, closet, wardrobe,
  drawer, dresser, bureau, nightstand, desk, table, counter, countertop, bed, sofa, couch, chair,
  armchair, bench, ottoman, basket, hamper, bin, box, chest, crate, tray, rack, hook, peg, stand,
  fridge, refrigerator, freezer, pantry, sink, dishwasher, tub, bathtub, floor, windowsill,
  mantel, mantelpiece, trunk, locker, cubby, bucket, container, bowl, case, organizer, caddy,
  stool, ledge, nook, cart, trolley, suitcase, backpack, tote, can, wastebasket, dustbin, jar, holder, hanger, bag]

# Receptacle heads one puts things ON (the rest take IN), for readable summaries.
surface_receptacles: [table, shelf, counter, countertop, desk, sofa, couch, chair, bed, rack,
  floor, mat, tray, plate, nightstand, stool, fireplace, mantel, bench, ottoman-top, windowsill,
  sill, board, stand, dresser-top, hook, hooks, hanger, cart, platform, ledge, station,
  console, tabletop, sideboard, island, cutting, pad, step, porch, doormat, rug, corner]

# Prepositions that put something somewhere ("in", "onto", "next to" is read as "to"): a
# receptacle word after one (and a few determiners or modifiers) names where things go.
target_prepositions: [in, "on", into, onto, inside, to, at, under, within, atop, beside, near, by,
  underneath, beneath, towards, toward, over, above, upon, behind]
# Prepositions that keep something away from a place ("keep the bleach out of the pantry",
# "anywhere but the shelf"): a receptacle after one is where the things must not go.
negative_prepositions: [[away, from], [instead, of], ["off"], [out, of], [anywhere,
    but], [anywhere, except], [anywhere, other, than], [everywhere, but]]

# Determiners and negations (the reader keeps "don't" whole, so both spellings are listed).
determiners: [the, a, an, my, your, our, their, his, her, its, this, that, these, those, some,
  any, all, every, each, both, either]
negations: [not, never, "no", avoid, stop, "don't", dont, "doesn't", doesnt, "shouldn't",
  shouldnt, "mustn't", mustnt, "can't", cant, cannot, "aren't", arent, "isn't", isnt, "won't",
  wont]
# The spatial relation a preposition before a receptacle names: in/on/into/at are one
# relation (tidying speech uses them interchangeably); under, beside, behind, in front of and
# above are distinct placements. Every reader takes them from here.
relations: {under: under, underneath: under, beneath: under, below: under, beside: near, near:
    near, by: near, next: near, close: near, behind: behind, above: above}
front: [in, front, of]

# ============================================================ objects and their kinds
# Object and modifier synonyms: folded everywhere in category phrases.
synonyms:
  - [item, thing, object, stuff, belonging, piece, article, one]
  - [clothes, clothing, garment, apparel, outfit, attire]
  - [laundry, washing]
  - [sneaker, trainer, running shoe, tennis shoe, gym shoe, kick]
  - [pants, trousers, slacks]
  - [sweater, jumper, pullover]
  - [tshirt, t shirt, tee, tee shirt]
  - [sweatshirt, hoodie]
  - [stuffed animal, stuffed toy, plush toy, plushie, plush, soft toy, teddy bear, teddy]
  - [toy, plaything]
  - [phone, cellphone, cell phone, mobile phone, mobile, smartphone]
  - [tv remote, remote control, remote]
  - [television, tv, telly]
  - [laptop, notebook computer]
  - [soda, pop, soft drink, fizzy drink]
  - [trash, garbage, rubbish, waste, litter]
  - [sofa, couch]
  - [pillow, cushion]
  - [blanket, throw blanket]
  - [book, volume]
  - [magazine, mag]
  - [kid, child, children]
  - [dish, dishware]
  - [cutlery, silverware, flatware]
  - [mug, coffee cup]
  - [bag, sack]
  - [handbag, purse]
  - [jacket, coat]
  - [cap, baseball cap]
  - [glass, drinking glass]
  - [vegetable, veggie, veg]
  - [snack, treat]
  - [medicine, medication, pill, drug]
  - [bottle, flask]
  - [bedding, bed linen, linen, sheet]
  - [towel, bath towel]
  - [charger, charging cable, power adapter]
  - [cable, cord, wire]
  - [pen, biro]
  - [notebook, notepad, jotter]
  - [paper product, paper item, paper good]
  # third round: common household words from general usage
  - [glasses, spectacles, eyeglasses, specs]
  - [toilet paper, toilet roll, loo roll, bog roll, toilet tissue]
  - [tissue, kleenex, facial tissue]
  - [grocery, shopping, food shopping]
  - [equipment, gear, kit]
  - [ornament, knick knack, knickknack, trinket]
  - [paperwork, document]
  - [hanger, coat hanger, clothes hanger]
  - [clothes peg, clothespin, clothes pin]
  - [foil, tinfoil, tin foil, aluminium foil, aluminum foil]
  - [food container, tupperware, plastic container]
  - [nail clipper, nail cutter]
  - [dishcloth, dish cloth, dish rag]
  - [duster, dust cloth, dusting cloth]
  - [lego, lego brick, lego piece]
  - [flip flop, thong sandal]
  - [couch cushion, sofa cushion]
  - [slipper, house shoe]
  # British / American household words (British first where both are common)
  - [nappy, diaper]
  - [crisp, potato chip, chip]
  - [tin, can, tin can]
  - [spanner, wrench]
  - [rubber, eraser]
  - [marker, felt tip, felt tip pen, felt pen, marker pen]
  - [bathrobe, dressing gown, robe]
  - [sellotape, scotch tape, sticky tape]
  - [torch, flashlight]
  - [biscuit, cookie]
  - [jug, pitcher]
  - [flannel, washcloth, face cloth, facecloth]
  - [dummy, pacifier]
  - [pushchair, stroller, pram, buggy]
  - [welly, wellington, wellington boot, rain boot, rubber boot, gumboot]
  - [duvet, comforter]
  - [pyjamas, pajamas, pjs, pyjama, pajama]
  - [cling film, plastic wrap, cling wrap]
  - [tea towel, dish towel]
  - [kitchen roll, paper towel]
  - [washing up liquid, dish soap, dishwashing liquid]
  - [hoover, vacuum cleaner, vacuum]
  - [rucksack, backpack]
  - [plaster, band aid, sticking plaster]
  - [cotton bud, q tip, cotton swab]
  - [lorry, truck]
  - [football, soccer ball]
  - [sweet, candy]
  - [courgette, zucchini]
  - [aubergine, eggplant]
  - [jam, jelly]
  - [fringe, bangs]
  - [mail, post]
  - [parcel, package]
  - [rubbish bag, bin bag, bin liner, trash bag, garbage bag]
  - [holdall, duffel bag, duffle bag]
  - [waistcoat, vest]
  - [colour, color]
  - [colouring, coloring]
  - [grey, gray]
  - [jewellery, jewelry]
  - [favourite, favorite]
  # modifiers
  - [formal, dressy, fancy, smart]
  - [casual, everyday, informal, daily, relaxed]
  - [dirty, soiled, unwashed, used, need washing, need to be washed, to be washed,
     need a wash, not clean, need cleaning]
  - [clean, freshly washed, washed, laundered, fresh, just washed, newly washed]
  - [big, large, huge, bigger, larger, oversized]
  - [small, little, tiny, smaller, mini]
  - [heavy, weighty, hefty]
  - [light, lightweight]
  - [left, lefthand, left hand, left side, leftmost]
  - [right, righthand, right hand, right side, rightmost]
  - [top, upper, uppermost, highest, high]
  - [bottom, lower, lowest, low]
  - [middle, center, centre, central]
  - [old, aged]
  - [new, brand new, newest]
  - [wet, damp, soaked, moist]
  - [dry]
  - [broken, damaged]
  - [winter, cold weather]
  - [summer, warm weather, hot weather]
  - [light colored, light coloured, pale, pastel, light color]
  - [dark colored, dark coloured, dark color, dark]
  - [spare, extra]
  - [folded]
  - [plastic]
  - [metal, metallic]
  - [wooden, wood]
  - [glass]

# Pairs of opposite modifiers (canonical forms): one on each side is never a rephrasing.
antonyms:
  - [clean, dirty]
  - [big, small]
  - [heavy, light]
  - [left, right]
  - [top, bottom]
  - [top, middle]
  - [bottom, middle]
  - [front, back]
  - [old, new]
  - [formal, casual]
  - [winter, summer]
  - [wet, dry]
  - [light colored, dark colored]
  - [hot, cold]
  - [full, empty]
  - [open, closed]
  - [long, short]
  - [soft, hard]
  - [fragile, sturdy]
  - [broken, working]
  - [plastic, metal]
  - [plastic, glass]
  - [plastic, wooden]
  - [metal, wooden]
  - [metal, glass]
  - [inside, outside]
  - [indoor, outdoor]
  - [upstairs, downstairs]
  - [fiction, nonfiction]
  - [paperback, hardcover]
  - [adult, kid]

# Pro-forms that stand for a noun said before ("the big ones", "the bottom one").
pro_forms: ["one", ones]

# Head nouns that only mean "things" ("heavy stuff", "everything else").
generic_nouns: [items, item, things, thing, stuff, objects, object, belongings, everything,
                anything, ones, one, kinds, kind, types, type, sorts, pieces, piece]

# Plurals the English pipeline's rules get wrong or do not know (irregular, Latin-looking, or
# shortened words), and nouns that stay as they are (pluralia tantum and words that only look
# plural). Every other plural is lemmatised by spaCy's English rules and tables.
irregular_plurals: {shelves: shelf, knives: knife, leaves: leaf, dishes: dish, glasses: glass,
  boxes: box, benches: bench, couches: couch, loaves: loaf, halves: half, wolves: wolf,
  scarves: scarf, children: child, kids: kid, feet: foot, teeth: tooth, mice: mouse,
  geese: goose, men: man, women: woman, people: person, cookies: cookie, hooks: hook,
  shoes: shoe, movies: movie, hoodies: hoodie, brownies: brownie, smoothies: smoothie,
  beanies: beanie, zombies: zombie, selfies: selfie, veggies: veggie, onesies: onesie,
  calories: calorie, goalies: goalie, rookies: rookie, pies: pie, ties: tie, lies: lie,
  sweeties: sweetie}
# Adjectives whose comparatives are also nouns ("lighter", "cleaner", "cooler"): folded to the
# adjective all the same, as a request means it far more often than the noun. Other words
# ending in -er fold only when they are not nouns ("dresser", "folder" stay).
gradable_adjectives: [light, small, large, heavy, dark, clean, old, new, long, short, tall, high,
  low, soft, hard, warm, cool, cold, thick, thin, wide, narrow, fresh, dirty, dry, wet, tiny,
  big, fat, hot, young, great, bright, sharp, safe, close, near, far, deep, flat, full, loose,
  tight, late, early, cheap, fancy, messy, easy, pretty, nice, dressy]
invariant_nouns: [clothes, series, species, jeans, pants, shorts, glasses-case, scissors, news,
  bus, gas, lens, canvas, atlas, iris, tennis, trousers, leggings, tights, pyjamas, pajamas,
  tongs, tweezers, headphones, earphones, goggles, sweatpants, clothing, data, this, is, was,
  has, its, his, as, us, "yes", always, perhaps, sometimes, downstairs, upstairs, less, thanks,
  towards, backwards, afterwards, electronics, whereas, cds, dvds]

# Attribute axes: a category word of one pole tells an object's side from its own name
# (cue words) or, failing that, from its embedding closeness to the pole descriptions.
attributes:
  colour:
    light: {words: [light, light-colored, light-coloured, lighter, pale, white, ivory, cream,
                    beige, khaki, tan, pastel, off-white, bright, yellow, pink, lavender,
                    sky-blue, baby-blue, peach, mint, silver, champagne, sand, light-blue,
                    light-gray, light-grey, ecru, eggshell],
            text: light-colored white beige pastel clothing}
    dark: {words: [dark, dark-colored, dark-coloured, darker, black, navy, charcoal, maroon,
                   burgundy, brown, chocolate, espresso, dark-blue, dark-gray, dark-grey,
                   midnight, olive, forest, plum, wine, indigo, denim, graphite, onyx, jet],
           text: dark-colored black navy charcoal clothing}
  cleanliness:
    clean: {words: [clean, fresh, freshly, washed, laundered, ironed, folded, spotless,
                    unworn, pressed],
            text: clean freshly washed folded clothes}
    dirty: {words: [dirty, muddy, stained, worn, used, sweaty, smelly, soiled, grimy, greasy,
                    dusty, filthy, wet, damp, grass-stained, mud, sweat],
            text: dirty muddy stained worn sweaty clothes}
  size:
    small: {words: [small, little, mini, tiny, miniature, compact, petite, short, travel,
                    pocket, handheld, baby],
            text: a small little compact object that fits in one hand}
    large: {words: [large, big, huge, giant, jumbo, oversized, tall, long, massive, bulky,
                    king-size, queen-size, floor, full-size, extra-large, xl, family-size,
                    stock],
            text: a large big bulky object}
  weight:
    heavy: {words: [heavy, weighty, dense, cast, iron, stone, rock, marble, brick, granite,
                    steel, lead, concrete, sack, bag-of],
            text: a heavy object such as a dumbbell or stone or cast iron}
    light: {words: [light, lightweight, feather, paper, tissue, foam, plastic, balloon, airy,
                    featherweight],
            text: a light lightweight object such as a feather or paper or tissue}
  material:
    plastic: {words: [plastic, vinyl, acrylic, polyester, nylon, pvc, lego, tupperware,
                      rubber, silicone, melamine],
              text: a plastic object}
    metal: {words: [metal, metallic, steel, stainless, iron, aluminum, aluminium, copper, brass,
                    tin, silver, chrome, cast-iron, titanium, bronze, wire, galvanized, zinc,
                    nickel, pewter, foil],
            text: a metal steel object}
    wooden: {words: [wooden, wood, bamboo, oak, pine, maple, walnut, timber, cedar, birch,
                     teak, cork, rattan, wicker],
             text: a wooden object}
    porcelain: {words: [porcelain, ceramic, china, stoneware, earthenware, terracotta,
                        bone-china],
                text: a porcelain ceramic object}
    glass: {words: [glass, crystal, glassware],
            text: a glass object}
    paper: {words: [paper, cardboard, carton, tissue, newspaper, napkin],
            text: a paper object}
  state:
    powder: {words: [powder, powdered, flour, sugar, salt, baking, cocoa, ground, dust,
                     starch, mix, spice],
             text: a dry powder such as flour sugar salt or spices}
    liquid: {words: [liquid, juice, milk, oil, vinegar, sauce, water, soda, syrup, broth,
                     soup, wine, beer, drink, beverage, coffee, tea, lemonade, extract, honey],
             text: a liquid such as a drink juice oil or sauce in a bottle}
    solid: {words: [solid, bar, block, can, canned, box, boxed, bag, jar, loaf, stick, piece],
            text: a solid food item}
  season:
    winter: {words: [winter, wool, woolen, woollen, fleece, thermal, down, insulated, snow,
                     ski, puffer, flannel, knit, knitted, cashmere, fur, parka, beanie, mittens,
                     earmuffs, scarf, turtleneck, heavy],
             text: warm winter clothing such as a wool coat, scarf, gloves and thermal wear}
    summer: {words: [summer, swim, swimsuit, bathing, linen, sleeveless, tank, sundress,
                     shorts, sandals, flip-flops, beach, sun, cotton, lightweight, bikini],
             text: light summer clothing such as shorts, tank tops, swimsuits and sundresses}
  formality:
    formal: {words: [formal, dress, suit, tuxedo, blazer, tie, gown, cocktail, evening, silk,
                     dressy, business, oxford, pumps, heels, cufflinks, satin],
             text: formal dressy clothing such as a suit, a tie, a blazer or an evening gown}
    casual: {words: [casual, jeans, t-shirt, tee, hoodie, sweatpants, sweatshirt, shorts,
                     sneakers, joggers, leggings, henley, polo, flannel, tank, cargo,
                     everyday, lounge],
             text: casual everyday clothing such as jeans, a t-shirt, a hoodie or sweatpants}
  taste:
    sweet: {words: [sweet, sugary, sweetened, candied, frosted],
            text: sweet sugary treats such as candy, chocolate, cookies and fruit snacks}
    savory: {words: [savory, savoury, salty, salted, spicy],
             text: salty savory snacks such as chips, crackers, pretzels, nuts and jerky}
  perishability:
    perishable: {words: [fresh, perishable, produce, raw, ripe, frozen, refrigerated, meat,
                         fish, dairy, milk, yogurt, cheese, lettuce, berries],
                 text: fresh perishable food such as produce, dairy, meat or fresh vegetables}
    nonperishable: {words: [non-perishable, canned, dried, dry, boxed, packaged, shelf-stable,
                            instant, jar, bottled, preserved, pasta, rice, cereal],
                    text: non-perishable packaged food such as canned goods, pasta, rice and cereal}

# General household knowledge: category words and a few typical members of each, written from
# common knowledge (not from any benchmark). The planner compares an object with a rule's
# category phrase *and* with the typical members of that category, which separates membership
# better than the category word alone ("utensils" vs "tableware": a spatula is like a whisk).
# Each entry: names (the words people use for the category; the first one names it in a
# summary) and members.
categories:
  - names: [fruits, fruit, fresh fruit]
    members: [apple, banana, orange, pear, grapes, strawberry, peach, mango, lemon, pineapple,
              watermelon, kiwi, plum, cherries, blueberries]
  - names: [vegetables, vegetable, veggies, greens]
    members: [carrot, broccoli, lettuce, tomato, cucumber, onion, potato, bell pepper, spinach,
              zucchini, celery, cabbage, garlic, corn, eggplant]
  - names: [produce, fresh produce, fruits and vegetables]
    members: [apple, banana, carrot, lettuce, tomato, onion, potato, avocado, lemon, berries]
  - names: [snacks, snack, snack food, junk food]
    members: [potato chips, pretzels, crackers, popcorn, granola bar, cookies, trail mix,
              candy bar, tortilla chips, nuts, cheese puffs, rice cakes, beef jerky]
  - names: [sweets, candy, candies, treats, confectionery, sweet snacks]
    members: [chocolate bar, gummy bears, lollipop, jelly beans, candy bar, cookies,
              marshmallows, licorice, mints, caramel, cupcake, donut]
  - names: [desserts, dessert, baked goods, pastries]
    members: [cake, cookies, brownie, pie, muffin, cupcake, croissant, donut, ice cream,
              pudding, cheesecake]
  - names: [bread, breads, bakery]
    members: [loaf of bread, bagel, baguette, tortillas, pita bread, rolls, english muffin,
              croissant]
  - names: [breakfast foods, breakfast food, breakfast items, cereal, cereals]
    members: [cereal box, oatmeal, granola, pancake mix, waffles, maple syrup, eggs, bagel,
              jam, peanut butter]
  - names: [grains, grain, dry goods, pantry staples, staples]
    members: [rice, pasta, flour, oats, quinoa, couscous, lentils, beans, cornmeal, barley,
              sugar, cereal]
  - names: [pasta, noodles]
    members: [spaghetti, penne, macaroni, lasagna noodles, ramen noodles, fettuccine, egg noodles]
  - names: [canned goods, canned food, cans, tinned food, canned items]
    members: [can of soup, canned beans, canned tuna, canned tomatoes, canned corn,
              canned peaches, can of chickpeas, canned soup]
  - names: [condiments, condiment, sauces, dressings]
    members: [ketchup, mustard, mayonnaise, soy sauce, hot sauce, salad dressing, barbecue sauce,
              relish, salsa, vinegar]
  - names: [spices, spice, seasoning, seasonings, herbs]
    members: [salt, black pepper, cinnamon, paprika, cumin, oregano, basil, chili powder,
              garlic powder, nutmeg, thyme]
  - names: [baking supplies, baking ingredients, baking goods]
    members: [flour, sugar, baking soda, baking powder, yeast, vanilla extract, cocoa powder,
              brown sugar, chocolate chips, cornstarch]
  - names: [oil, oils, cooking oil]
    members: [olive oil, vegetable oil, canola oil, coconut oil, sesame oil, cooking spray]
  - names: [nuts, seeds, nuts and seeds]
    members: [almonds, peanuts, cashews, walnuts, pistachios, sunflower seeds, pecans]
  - names: [dairy, dairy products]
    members: [milk, cheese, yogurt, butter, cream, sour cream, cottage cheese, eggs]
  - names: [meat, meats, poultry, protein]
    members: [chicken breast, ground beef, steak, pork chops, bacon, sausages, ham, turkey]
  - names: [seafood, fish]
    members: [salmon fillet, shrimp, tuna, cod, crab, lobster, sardines]
  - names: [frozen food, frozen foods, frozen items]
    members: [ice cream, frozen pizza, frozen peas, ice pops, frozen waffles, frozen dinner,
              frozen berries]
  - names: [drinks, drink, beverage, beverages]
    members: [bottle of water, soda can, juice box, orange juice, milk carton, coffee, tea,
              lemonade, sports drink, beer, wine bottle]
  - names: [alcohol, alcoholic drinks, liquor]
    members: [wine bottle, beer, whiskey, vodka, rum, champagne]
  - names: [food, foods, groceries, edibles, food items]
    members: [apple, bread, cheese, pasta, cereal box, canned soup, crackers, eggs, rice,
              chicken, milk, cookies]
  - names: [perishable food, perishables, perishable items]
    members: [milk, cheese, yogurt, raw chicken, fresh fish, lettuce, berries, eggs, butter]
  - names: [leftovers]
    members: [leftover pizza, container of leftovers, leftover pasta, takeout box]

  - names: [tableware, dishes, dishware, dinnerware, crockery, plates and bowls]
    members: [dinner plate, bowl, mug, cup, saucer, salad plate, serving platter, teacup,
              drinking glass, wine glass]
  - names: [drinkware, cups, glasses, glassware, mugs]
    members: [mug, cup, drinking glass, wine glass, tumbler, teacup, water bottle, coffee mug]
  - names: [cutlery, silverware, flatware, eating utensils]
    members: [fork, knife, spoon, teaspoon, butter knife, steak knife, soup spoon, chopsticks]
  - names: [utensils, utensil, kitchen utensils, cooking utensils, kitchen tools]
    members: [spatula, whisk, ladle, tongs, wooden spoon, peeler, can opener, measuring cups,
              grater, rolling pin, colander, slotted spoon]
  - names: [cookware, pots and pans, pots, pans]
    members: [frying pan, saucepan, stockpot, skillet, wok, dutch oven, baking sheet,
              casserole dish, roasting pan, sauté pan]
  - names: [bakeware]
    members: [baking sheet, muffin tin, cake pan, loaf pan, pie dish, cookie sheet]
  - names: [kitchen appliances, kitchen appliance, appliances, small appliances]
    members: [toaster, blender, coffee maker, microwave, kettle, mixer, food processor,
              slow cooker, rice cooker, air fryer]
  - names: [food storage, containers, food containers]
    members: [tupperware, plastic container, glass jar, zip bag, lunch box, thermos,
              aluminum foil, plastic wrap]

  - names: [clothes, clothing, garments, apparel, laundry]
    members: [t-shirt, jeans, sweater, dress, socks, shirt, pants, skirt, hoodie, jacket,
              shorts, blouse, underwear, pajamas]
  - names: [shirts, tops]
    members: [t-shirt, blouse, button-down shirt, polo shirt, tank top, sweater, flannel shirt]
  - names: [pants, bottoms, trousers]
    members: [jeans, trousers, shorts, leggings, sweatpants, skirt, khakis, chinos]
  - names: [outerwear, coats, jackets]
    members: [coat, jacket, parka, raincoat, windbreaker, blazer, vest, puffer jacket,
              trench coat, fleece jacket]
  - names: [winter clothes, winter clothing, winter gear, cold weather gear, snow gear]
    members: [winter coat, scarf, gloves, mittens, beanie, wool hat, snow boots, thermal
              underwear, earmuffs, ski jacket]
  - names: [summer clothes, summer clothing, beachwear, swimwear]
    members: [swimsuit, shorts, tank top, sundress, flip-flops, sun hat, bikini, swim trunks]
  - names: [underwear, undergarments, intimates]
    members: [boxers, briefs, bra, panties, undershirt, socks, boxer shorts]
  - names: [sleepwear, pajamas, nightwear]
    members: [pajamas, nightgown, robe, pajama pants, sleep shirt, slippers]
  - names: [formal wear, formal clothes, dress clothes, business attire]
    members: [suit, tuxedo, tie, blazer, evening gown, dress shirt, dress shoes, cocktail dress]
  - names: [athletic wear, activewear, workout clothes, gym clothes, sportswear]
    members: [yoga pants, sports bra, running shorts, gym shirt, track jacket, leggings,
              sweatband, running shoes]
  - names: [shoes, footwear]
    members: [sneakers, boots, sandals, high heels, loafers, slippers, flip-flops,
              running shoes, dress shoes]
  - names: [accessories, fashion accessories]
    members: [belt, scarf, hat, sunglasses, watch, necklace, handbag, wallet, tie, gloves,
              bracelet, earrings]
  - names: [jewelry, jewellery]
    members: [necklace, ring, bracelet, earrings, watch, brooch, pendant, anklet]
  - names: [hats, headwear]
    members: [baseball cap, beanie, sun hat, fedora, cowboy hat, beret]
  - names: [bags, handbags, luggage]
    members: [backpack, purse, tote bag, suitcase, duffel bag, handbag, briefcase]

  - names: [toys, toy, playthings, kids toys, children's toys]
    members: [teddy bear, doll, toy car, lego bricks, action figure, puzzle, rubber duck,
              ball, yo-yo, toy train, building blocks, stuffed animal, jump rope]
  - names: [stuffed animals, plush toys, plushies, soft toys]
    members: [teddy bear, stuffed bunny, plush dog, stuffed elephant, plush unicorn]
  - names: [building toys, building blocks, construction toys]
    members: [lego bricks, duplo blocks, wooden blocks, k'nex, magnetic tiles, lincoln logs]
  - names: [games, board games, puzzles]
    members: [chess set, playing cards, jigsaw puzzle, monopoly, dice, checkers, rubik's cube]
  - names: [video games, gaming]
    members: [video game controller, game console, game cartridge, gaming headset, nintendo switch]

  - names: [electronics, electronic devices, gadgets, devices, tech]
    members: [smartphone, laptop, tablet, headphones, remote control, charger, camera,
              speaker, smartwatch, e-reader, game controller, usb cable]
  - names: [cables, chargers, cords, wires]
    members: [usb cable, phone charger, hdmi cable, extension cord, power adapter, charging cable]
  - names: [batteries]
    members: [aa batteries, aaa batteries, 9-volt battery, button cell, battery pack]
  - names: [computer accessories, computer peripherals]
    members: [mouse, keyboard, usb drive, webcam, mouse pad, external hard drive]

  - names: [office supplies, stationery, desk supplies]
    members: [pen, pencil, stapler, paper clips, tape, scissors, sticky notes, highlighter,
              eraser, ruler, notebook, envelope, rubber bands, binder clip]
  - names: [school supplies]
    members: [notebook, pencil case, crayons, ruler, glue stick, backpack, calculator,
              binder, markers, eraser]
  - names: [writing tools, writing utensils, pens and pencils]
    members: [pen, pencil, marker, highlighter, crayon, fountain pen, colored pencils]
  - names: [art supplies, craft supplies, crafts]
    members: [paintbrush, watercolors, crayons, markers, colored pencils, glue, glitter,
              sketchbook, yarn, canvas, modeling clay]
  - names: [paper, papers, documents, mail, paperwork]
    members: [letter, envelope, bill, receipt, printer paper, folder, newspaper, magazine]
  - names: [books, reading material, reading materials]
    members: [novel, paperback, textbook, cookbook, magazine, comic book, dictionary,
              hardcover book, notebook]

  - names: [tools, tool, hand tools, hardware]
    members: [hammer, screwdriver, wrench, pliers, tape measure, drill, saw, level,
              utility knife, allen key, box cutter]
  - names: [fasteners, hardware parts]
    members: [screws, nails, bolts, nuts and bolts, washers, wall anchors, tacks]
  - names: [garden tools, gardening supplies, gardening tools]
    members: [trowel, pruning shears, watering can, garden gloves, rake, hose nozzle,
              flower pot, seed packet]

  - names: [cleaning supplies, cleaning products, cleaners, cleaning tools]
    members: [sponge, spray bottle, dish soap, broom, mop, scrub brush, paper towels,
              disinfectant wipes, bleach, glass cleaner, duster, rubber gloves]
  - names: [laundry supplies]
    members: [laundry detergent, fabric softener, dryer sheets, stain remover, clothespins]
  - names: [trash, garbage, rubbish, waste]
    members: [empty can, candy wrapper, banana peel, crumpled paper, empty bottle, used tissue,
              food scraps, plastic wrapper]
  - names: [recyclables, recycling]
    members: [empty can, plastic bottle, cardboard box, newspaper, glass jar, aluminum can,
              milk carton]

  - names: [toiletries, bathroom items, personal care, hygiene products, grooming products]
    members: [toothbrush, toothpaste, shampoo, conditioner, soap, deodorant, razor, comb,
              hairbrush, lotion, floss, mouthwash]
  - names: [cosmetics, makeup, beauty products]
    members: [lipstick, mascara, foundation, eyeliner, nail polish, blush, makeup brush,
              perfume, eyeshadow palette]
  - names: [hair care, hair accessories]
    members: [hairbrush, comb, hair tie, hair dryer, hair clip, headband, hair gel]
  - names: [towels, linens]
    members: [bath towel, hand towel, washcloth, beach towel, tea towel, bed sheet,
              pillowcase, tablecloth]
  - names: [medicine, medicines, medication, medications, medical supplies, first aid]
    members: [aspirin, pill bottle, vitamins, bandages, cough syrup, thermometer, ibuprofen,
              antibiotic ointment, allergy pills, band-aids]

  - names: [bedding, bed linens]
    members: [pillow, blanket, duvet, comforter, bed sheet, pillowcase, quilt, mattress pad]
  - names: [pillows, cushions]
    members: [throw pillow, cushion, bed pillow, body pillow, neck pillow]
  - names: [blankets, throws]
    members: [throw blanket, fleece blanket, quilt, comforter, afghan]

  - names: [decor, decorations, home decor, ornaments, decorative items]
    members: [vase, candle, picture frame, figurine, plant, wall art, candle holder, clock,
              sculpture, decorative bowl]
  - names: [plants, houseplants]
    members: [potted plant, succulent, cactus, fern, orchid, bonsai]
  - names: [candles]
    members: [candle, tea light, scented candle, candle holder, pillar candle]
  - names: [holiday decorations, christmas decorations]
    members: [christmas ornament, string lights, wreath, tinsel, stocking]

  - names: [sports equipment, sports gear, sporting goods, exercise equipment]
    members: [basketball, soccer ball, tennis racket, baseball bat, football, yoga mat,
              dumbbell, jump rope, hockey stick, golf club, frisbee, skateboard]
  - names: [balls]
    members: [basketball, soccer ball, tennis ball, baseball, football, volleyball, beach ball]
  - names: [outdoor gear, camping gear]
    members: [tent, sleeping bag, flashlight, compass, hiking boots, water bottle, lantern]

  - names: [musical instruments, instruments]
    members: [guitar, violin, flute, harmonica, ukulele, drumsticks, keyboard, trumpet]
  - names: [pet supplies, pet items, pet toys]
    members: [dog leash, pet bowl, dog toy, cat toy, pet food, dog collar, chew toy, pet brush]
  - names: [baby items, baby supplies, baby things]
    members: [baby bottle, pacifier, diaper, baby wipes, rattle, bib, onesie]
  - names: [keys, everyday carry, personal items, valuables]
    members: [keys, wallet, phone, sunglasses, watch, id card, keychain]
  - names: [media, movies, music]
    members: [dvd, blu-ray disc, cd, vinyl record, cassette tape]
  - names: [umbrellas, rain gear]
    members: [umbrella, raincoat, rain boots, rain jacket, poncho]

# ============================================================ reading requests
# Words that carry no category meaning in a tidying request: verbs of placing, auxiliaries,
# discourse markers, pronouns of the speaker.
fillers: [
  put, puts, putting, place, places, placing, placed, move, moves, moving, moved, set, sets,
  store, stores, storing, stored, keep, keeps, keeping, kept, leave, leaves, left-over,
  toss, tosses, throw, throws, stack, stacks, stacked, hang, hangs, hanging, hung, fold, folds,
  folded, slip, slips, tuck, tucks, plug, plugs, go, goes, going, went, belong, belongs, stay,
  stays, staying, sit, sits, lie, lies, live, lives, return, returns, bring, take, drop, drops,
  pack, packs, arrange, organize, organise, sort, file, shelve, tidy, clean-up, load, dump,
  want, wants, wanted, would, should, can, could, will, must, may, might, need, needs, shall,
  to, be, is, are, was, were, been, being, do, does, did, have, has, had, get, gets, let, "let's",
  lets, us, i, "i'd", "i'm", we, "we'd", you, me, my, our, your, please, pls, just, also, still,
  instead, now, actually, oh, hmm, hm, ok, okay, sorry, wait, well, too, really, maybe, rather,
  here, there, away, back, up, down, only, always, then, change, plan, differently, prefer,
  prefers, like-to, go-to, ahead, right-away, for-now, thanks, thank, mind, sure, "yes", yeah,
  anyway, first, last, again, more, specific, specifically, better, best, idea, lets, time,
  neatly, carefully, simply, directly, somewhere, next, together, each, every, both, all,
  recycle, recycled, make, makes, sure, think, guess, said, say, mean, meant, had, backwards,
  swap, switch, reverse, flip, instead-of, way, around, other-way, nope, hey, mmm, um, uh,
  also, additionally, plus-also, rule, from, now-on, on-second-thought, thought, second,
  perhaps, probably, possibly, suppose, reckon, ideally, honestly, kinda, sorta, wonder]

# ============================================================ speech and chat (front end)
# Chat abbreviations, expanded before anything else ("n" -> "and").
# English words of one letter (a one-letter abbreviation may stand next to them)
one_letter_words: [a, i]
abbreviations:
  n: and
  "&": and
  "+": and
  nd: and
  thx: thanks
  thnx: thanks
  thanx: thanks
  ty: thank you
  tysm: thank you so much
  pls: please
  plz: please
  plse: please
  u: you
  r: are
  ur: your
  yr: your
  b4: before
  bc: because
  cuz: because
  coz: because
  abt: about
  w/: with
  w/o: without
  tmrw: tomorrow
  tho: though
  thru: through
  rly: really
  prob: probably
  obv: obviously
  k: okay
  kk: okay
  ok: okay
  2day: today
  2morrow: tomorrow
  2nite: tonight
  gr8: great
  l8r: later
  bday: birthday

# "2" means "to" before these words ("mugs 2 the sink"); elsewhere it is a number.
to_before: [the, a, an, my, your, ur, his, her, our, their, this, that, these, those]

# Words of greeting, thanks and praise: a sentence made only of these asks for nothing.
social_words: [thanks, thank, ta, you, your, "you're", the, best, great, awesome, amazing, hi,
               hey, hello, morning, afternoon, evening, good, night, cheers, love, bye, see,
               later, mate, buddy, dear, much, so, very, really, a, lot, appreciate,
               appreciated, ok, okay, please, star, legend, champ, wonderful, perfect, nice,
               sweet, lovely, "yes", yeah, sure, "no", problem, worries, are, is, a, an, and]

# Laughter, emoticons and reactions that carry no request: dropped.
reactions: [lol, lmao, rofl, haha, hahaha, hehe, heh, xd, omg, ugh, yay, woohoo, ":)", ":-)",
            ":(", ":-(", ":d", ";)", "<3", "^^"]

# Hesitation sounds and spoken fillers: dropped wherever they stand.
hesitations: [um, umm, uh, uhh, uhm, erm, er, hmm, hm, mm, mmm, ah, eh]
# Multi-word fillers: dropped wherever they stand.
filler_phrases: ["you know", "you know what", "i guess", "kind of like", "or something",
                 "or whatever", "and stuff", "and all that"]
# Discourse phrases that frame a request without saying where anything goes: dropped. (A
# change of mind needs no marker: a later request wins where it disagrees anyway.)
discourse_phrases: ["change of plan", "change of plans", "on second thought",
                    "on second thoughts", "never mind that", "come to think of it",
                    "thinking about it", "now that i think about it", "to be honest",
                    "if you don't mind", "if possible", "when you get a chance",
                    "when you have a moment", "when you get a sec", "at some point"]
# Discourse words dropped at the start of a clause only ("so put ...", "like the cups go ...",
# "okay so ..."); elsewhere they can carry meaning ("things like books", "so that").
# ("actually" and "now" are not among them: written requests announce a change with them, and
# clean written text must come back unchanged.)
clause_openers: [so, like, well, okay, ok, alright, right, anyway, anyways, basically, yeah,
                 "yes", oh, hey]
# Words that change the topic: a sentence ends before them ("..., anyway the cups ...") and,
# opening a clause, they are discourse like the openers above.
topic_shifts: [anyway, anyways, btw, anyhow]

# Self-repair markers: in "X <marker> Y" the repair Y replaces the part of X it restates.
# Longest first is not needed: the front end tries longer markers first.
repair_markers: ["no wait", "wait no", "no no", "no sorry", "sorry no", "i mean", "i meant",
                 "or rather", "actually no", "no actually", "scratch that",
                 "make that", "correction", "sorry", "wait", "oops", "er no", "um no",
                 "uh no", "actually"]

# Words that end a request as a tag question ("..., right?", "..., ok?"): dropped at the end
# of a sentence. A tag is never taken from after a determiner ("on the right").
tag_words: [right, ok, okay, yeah, "yes", alright, "isn't it", "won't you", "will you",
            "can you", "could you", "would you"]

# Number words, for receptacle names that carry a number ("bin one" / "bin 1").
numbers: {zero: 0, one: 1, two: 2, three: 3, four: 4, five: 5, six: 6, seven: 7, eight: 8,
          nine: 9, ten: 10, eleven: 11, twelve: 12}
ordinals: {first: 1, second: 2, third: 3, fourth: 4, fifth: 5, sixth: 6, seventh: 7,
           eighth: 8, ninth: 9, tenth: 10}

# Verbs of placing (lemmas): a sentence with one of these (or naming a receptacle) asks for
# something; a sentence with neither, next to one that does, is chit-chat.
placement_verbs: [put, place, store, keep, move, go, belong, leave, toss, throw, stack, hang,
                  set, drop, stick, shove, pop, tuck, file, shelve, sort, organize, organise,
                  arrange, return, bring, take, carry, load, dump, stash, lay, live, sit,
                  stay, fold, pack, tidy, want, need, prefer]

# Words that open a clause of time or condition ("before i get home", "once you finish"): such
# a clause, when it names no receptacle and places nothing, is an aside and is dropped.
aside_openers: [before, after, when, whenever, while, until, till, once, because, since, if,
  as]

# Verbs (lemmas) whose subject is a place and whose object is the things it receives: "crate
# one gets the blocks", "the top drawer holds the forks" (with "be for" and "be where ... go").
receiving_verbs: [get, hold, take, keep, store, house, contain]
# Nouns that name a receptacle's role: "the basket is the place for the remotes", "under the
# sink is the spot for the sprays".
place_nouns: [place, spot, home, location, spot]

# Modifiers people name receptacles by (with receptacle_nouns and the scene's own names, what a
# typo may be corrected to).
# words that name the objects no other rule takes ("everything else", "the rest"); also
# names in a telegraphic list ("everything else top shelf")
scope_words: [anything, else, everything, leftover, leftovers, remaining, rest]
place_modifiers: [top, bottom, middle, upper, lower, left, right, front, back, inside, under,
                  behind, beside, next, toy, storage, laundry, recycling, garbage, trash,
                  kitchen, bathroom, bedroom, shoe, coat, spice, fruit, bread, wine]

# ============================================================ the reader's word classes
# Closed word classes of the reader (planner_pkg/core/language: clauses, mentions, examples).
reader:
  # words that end a part of a clause like a comma
  discourse_break: [although, because, but, since, so, then, though, while]
  # prepositions after which a receptacle only locates another ("the tray on the desk")
  locator_preps: [above, at, atop, below, beneath, beside, by, from, in, inside, near, of, "on",
    over, under, underneath, upon, within]
  # pronouns that point back at the previous category
  pronouns: [em, it, one, ones, that, them, these, they, this, those]
  # words that open a list of named examples ("like the box cutter")
  example_markers: [e, "e.g", eg, especially, including, like, namely]
  # words after which "like" is the verb, not a list of examples ("i'd like them in ...")
  like_as_verb_after: [i, "i'd", would, we, "we'd", you, really, also, just, "not"]
  # phrases that ask to swap two groups
  swap_cues: [swap, switch, "other way around", "the other way", backwards, reverse, opposite,
    flip, interchange, "trade places"]
  # words that join the two groups of a swap ("switch the mugs and the glasses")
  swap_joins: [and, "&", with, for]
  # scope words for "everything else" / "the rest"
  # words that open an exclusion ("everything except food")
  except_words: [besides, but, except]
  # modals that end the subject of a clause ("the fruit would spoil out there")
  modals: [could, may, might, must, shall, should, will, would]
  # words after which a receptacle only locates the thing before ("the case, which is inside the
  # backpack")
  relative_words: [are, is, just, kept, lives, located, now, right, sit, sits, stand, stands, that,
    where, which]
  # words that stand for the previous head noun ("the metal ones")
  ellipsis_ends: [one, ones]

# Words that set receptacles of one kind apart ("the left drawer", "the big box"): two
# phrases that differ in one are two receptacles to the gate, never synonyms.
side_words: [back, big, bottom, first, front, large, last, left, little, lower, middle, other,
  right, second, small, third, top, upper]

