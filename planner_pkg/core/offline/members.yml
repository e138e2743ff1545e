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
