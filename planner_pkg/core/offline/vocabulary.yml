# General English and household vocabulary for the offline planner (no benchmark entries).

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
  prefers, like-to, go-to, ahead, right-away, for-now, thanks, thank, mind, sure, yes, yeah,
  anyway, first, last, again, more, specific, specifically, better, best, idea, lets, time,
  neatly, carefully, simply, directly, somewhere, next, together, each, every, both, all,
  recycle, recycled, make, makes, sure, think, guess, said, say, mean, meant, had, backwards,
  swap, switch, reverse, flip, instead-of, way, around, other-way, nope, hey, mmm, um, uh,
  also, additionally, plus-also, rule, from, now-on, on-second-thought, thought, second,
  perhaps, probably, possibly, suppose, reckon, ideally, honestly, kinda, sorta, wonder]

# Head nouns that only mean "things" ("heavy stuff", "everything else").
generic_nouns: [items, item, things, thing, stuff, objects, object, belongings, everything,
                anything, ones, one, kinds, kind, types, type, sorts, pieces, piece]

irregular_plurals: {shelves: shelf, knives: knife, leaves: leaf, dishes: dish, glasses: glass,
  boxes: box, benches: bench, couches: couch, loaves: loaf, halves: half, wolves: wolf,
  children: child, feet: foot, teeth: tooth, mice: mouse, geese: goose, men: man,
  women: woman, people: person, cookies: cookie, hooks: hook, shoes: shoe, clothes: clothes,
  series: series, species: species, jeans: jeans, pants: pants, shorts: shorts, glasses-case: glasses-case,
  movies: movie, hoodies: hoodie, brownies: brownie, smoothies: smoothie, beanies: beanie,
  zombies: zombie, selfies: selfie, veggies: veggie, onesies: onesie, calories: calorie,
  goalies: goalie, rookies: rookie, pies: pie, ties: tie, lies: lie, sweeties: sweetie}

# Receptacle words people use for one another.
receptacle_synonyms:
  sofa: [couch, settee]
  couch: [sofa, settee]
  fridge: [refrigerator]
  refrigerator: [fridge]
  cupboard: [cabinet]
  cabinet: [cupboard]
  closet: [wardrobe]
  wardrobe: [closet]
  nightstand: [bedside]
  trash: [garbage, rubbish, waste]
  garbage: [trash, rubbish, waste]
  can: [bin]
  bin: [can]
  counter: [countertop, worktop]
  countertop: [counter]
  hamper: [laundry]
  mantel: [mantelpiece]
  mantelpiece: [mantel]
  dresser: [chest-of-drawers]
  rack: [stand]
  mat: [rug, doormat]
  rug: [mat]
  floor: [ground]
  ground: [floor]
  container: [box, bin, tub]
  tub: [container]
  bowl: [dish]
  backpack: [bag, rucksack, schoolbag]
  rucksack: [backpack]
  stool: [seat]
  ottoman: [footstool, pouf]
  table: [tabletop]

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

# Receptacle heads one puts things ON (the rest take IN), for readable summaries.
surface_receptacles: [table, shelf, counter, countertop, desk, sofa, couch, chair, bed, rack,
  floor, mat, tray, plate, nightstand, stool, fireplace, mantel, bench, ottoman-top, windowsill,
  sill, board, stand, dresser-top, hook, hooks, hanger, cart, platform, ledge, station,
  console, tabletop, sideboard, island, cutting, pad, step, porch, doormat, rug, corner]
