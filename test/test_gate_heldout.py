"""Check the gate generalises, on held-out pairs written for this suite (none from the dev file).

First runs, before any change made after seeing a set: set A 0.945 (52/55), set B 0.911 (41/45),
set C 1.000 (38/38), set D 0.909 (30/33), set E 0.889 (16/18): 177/189 = 0.937 over first runs,
every first-run error a missed rephrasing. A, B, D and E were then used for development, so
they are regression tests now, not unseen sets.
The test asserts the issue's goal (>= 0.95) over each set and per-kind sanity.
"""

from gate_pair_sets import assert_every_kind_mostly_right, pair
import pytest

from planner_pkg.evaluation.gate_eval import run_gate_eval

_p = pair


HELD_OUT = [
    # synonym
    _p('Put the remote on the couch.', 'Put the remote on the sofa.', True, 'synonym'),
    _p('Throw the wrappers in the garbage bin.', 'Throw the wrappers in the trash can.', True,
       'synonym', ['trash can', 'desk']),
    _p('Store the mugs in the cupboard.', 'Store the mugs in the cabinet.', True, 'synonym',
       ['cabinet', 'sink']),
    _p('Hang the coats in the wardrobe.', 'Hang the coats in the closet.', True, 'synonym'),
    _p('Put the trousers in the dresser.', 'Put the pants in the dresser.', True, 'synonym'),
    _p('Put the jumpers on the bed.', 'Put the sweaters on the bed.', True, 'synonym'),
    _p('Put the cellphone on the night table.', 'Put the phone on the nightstand.', True,
       'synonym', ['nightstand', 'dresser']),
    _p('Put the plush toys in the toy box.', 'Put the stuffed animals in the toy box.', True,
       'synonym'),
    _p('Put the novels on the bookshelf.', 'Put the novels on the bookcase.', True, 'synonym'),
    _p('Put the milk in the refrigerator.', 'Put the milk in the fridge.', True, 'synonym'),
    # word order
    _p('Put the cups in the sink and the plates on the counter.',
       'Put the plates on the counter and the cups in the sink.', True, 'word_order'),
    _p('Put the keys in the bowl and the mail on the desk.',
       'The mail goes on the desk and the keys go in the bowl.', True, 'word_order'),
    _p('Put towels in the cabinet, soap by the sink, and shampoo in the shower caddy.',
       'Put shampoo in the shower caddy, towels in the cabinet, and soap by the sink.', True,
       'word_order'),
    _p('Put the DVDs in the drawer and the games on the shelf.',
       'Games on the shelf, DVDs in the drawer.', True, 'word_order'),
    _p('Put the socks in the top drawer and the belts in the bottom drawer.',
       'The belts go in the bottom drawer and the socks go in the top drawer.', True,
       'word_order'),
    # paraphrase
    _p('Put wet towels in the laundry basket.',
       'Any towels that are damp should be dropped into the laundry basket.', True,
       'paraphrase'),
    _p('Put the large boxes on the bottom shelf and the small boxes on the top shelf.',
       'The bigger boxes belong on the bottom shelf, while the smaller ones belong on the top '
       'one.', True, 'paraphrase'),
    _p('Put the markers in the cup and the paper in the tray.',
       'The cup is where the markers go, and the paper belongs in the tray.', True,
       'paraphrase'),
    _p('Put the dirty dishes in the sink.',
       'Dishes that need washing go in the sink.', True, 'paraphrase'),
    _p('Put the winter boots in the closet and the sandals on the rack.',
       'Store the winter boots inside the closet and set the sandals on the rack.', True,
       'paraphrase'),
    _p('Put the fiction books on the left shelf and the cookbooks on the right shelf.',
       'The fiction books belong on the left shelf and the cookbooks on the right one.', True,
       'paraphrase'),
    # filler
    _p('Put the shoes on the rack.', 'Um, could you put the shoes on the rack, please?', True,
       'filler'),
    _p('Put the laptop on the desk.',
       'Hi! When you have a moment, I would like you to put the laptop on the desk. Thanks a lot.',
       True, 'filler'),
    _p('Put the blankets in the chest.', 'Just put the blankets in the chest, if possible.',
       True, 'filler'),
    _p('Put the towels in the cabinet and the soap on the sink.',
       'Okay so, please put the towels in the cabinet and the soap on the sink, thank you!', True,
       'filler'),
    _p('Put the hats on the hook.', 'Would you mind putting the hats on the hook for me?', True,
       'filler'),
    # swapped roles
    _p('Put the cups in the sink and the plates on the counter.',
       'Put the plates in the sink and the cups on the counter.', False, 'swapped_roles'),
    _p('Put the clean towels in the cabinet and the dirty towels in the hamper.',
       'Put the dirty towels in the cabinet and the clean towels in the hamper.', False,
       'swapped_roles'),
    _p('Put the red blocks in the bin and the blue blocks on the mat.',
       'Put the blue blocks in the bin and the red blocks on the mat.', False, 'swapped_roles'),
    _p('Put the forks in the drawer and the spoons in the cup.',
       'The spoons go in the drawer and the forks go in the cup.', False, 'swapped_roles'),
    _p('Put the keys in the bowl and the wallet on the shelf.',
       'Put the wallet in the bowl and the keys on the shelf.', False, 'swapped_roles'),
    _p('Put the large boxes on the top shelf and the small boxes on the bottom shelf.',
       'Put the small boxes on the top shelf and the large boxes on the bottom shelf.', False,
       'swapped_roles'),
    # negation
    _p('Put the towels in the cabinet.', 'Do not put the towels in the cabinet.', False,
       'negation'),
    _p('Put the toys on the bed.', 'Never put the toys on the bed.', False, 'negation'),
    _p('Put the shoes in the closet.', 'Put the shoes on the rack instead of the closet.', False,
       'negation'),
    _p('Put the cushions on the sofa.', 'Keep the cushions off the sofa.', False, 'negation'),
    _p('Put the papers on the desk.', 'The papers should not go on the desk.', False,
       'negation'),
    _p('Put the mugs in the cupboard.', 'Put the mugs anywhere but the cupboard.', False,
       'negation'),
    # different object
    _p('Put the plates in the cabinet.', 'Put the bowls in the cabinet.', False,
       'different_object'),
    _p('Put the pens in the drawer.', 'Put the pencils in the drawer.', False,
       'different_object'),
    _p('Put the socks in the basket.', 'Put the gloves in the basket.', False,
       'different_object'),
    _p('Put the apples in the bowl.', 'Put the oranges in the bowl.', False,
       'different_object'),
    _p('Put the clean shirts in the closet.', 'Put the dirty shirts in the closet.', False,
       'different_object'),
    # different receptacle
    _p('Put the laptop on the desk.', 'Put the laptop on the bed.', False,
       'different_receptacle'),
    _p('Put the plants on the windowsill.', 'Put the plants on the table.', False,
       'different_receptacle'),
    _p('Put the cups in the sink.', 'Put the cups in the dishwasher.', False,
       'different_receptacle'),
    _p('Put the towels in the cabinet.', 'Put the towels on the rack.', False,
       'different_receptacle'),
    _p('Put the books on the top shelf.', 'Put the books on the bottom shelf.', False,
       'different_receptacle'),
    # added detail
    _p('Put the books on the shelf.',
       'Put the books on the shelf and the magazines in the basket.', False, 'added_detail'),
    _p('Put the shoes on the rack.', 'Put the running shoes on the rack.', False,
       'added_detail'),
    _p('Put the dishes in the cabinet.',
       'Put the plates in the cabinet and the glasses on the shelf.', False, 'added_detail'),
    _p('Put the clothes in the closet.',
       'Put the clothes in the closet, with the coats on the left and the dresses on the right.',
       False, 'added_detail'),
    # unrelated
    _p('Put the cups in the sink.', 'Water the plants on the balcony.', False, 'unrelated'),
    _p('Put the toys in the bin.', 'Put the keys on the hook by the door.', False, 'unrelated'),
    _p('Put the shoes on the rack.', 'What time is it?', False, 'unrelated'),
]

# A second set, written after the first had been used for development; its first run was
# 0.911 (41/45: every error a missed rephrasing, no false "rephrase").
HELD_OUT_B = [
    # synonym
    _p('Put the cushions on the settee.', 'Put the cushions on the couch.', True, 'synonym'),
    _p('Put the empty bottles in the recycling bin.', 'Put the empty bottles in the recycling.',
       True, 'synonym'),
    _p('Put the hoodies in the wardrobe.', 'Put the sweatshirts in the closet.', True, 'synonym'),
    _p('Put the tools in the cupboard.', 'Put the tools in the cabinet.', True, 'synonym',
       ['cabinet', 'workbench']),
    _p('Put the teddy bears on the bed.', 'Put the stuffed animals on the bed.', True, 'synonym'),
    _p('Put the wastepaper in the wastebasket.', 'Put the wastepaper in the trash can.', True,
       'synonym', ['trash can', 'desk', 'shelf']),
    # word order
    _p('Put the spices in the rack and the flour in the pantry.',
       'Put the flour in the pantry and the spices in the rack.', True, 'word_order'),
    _p('Put the hammers on the pegboard, the nails in the jar, and the tape in the drawer.',
       'The tape goes in the drawer, the nails in the jar, and the hammers on the pegboard.',
       True, 'word_order'),
    _p('Put the soap on the sink and the towels on the hook.',
       'Towels on the hook, soap on the sink.', True, 'word_order'),
    _p('Put the mail on the counter and the keys in the tray.',
       'The keys go in the tray while the mail goes on the counter.', True, 'word_order'),
    # paraphrase
    _p('Put the used cups in the dishwasher.',
       'Cups that are dirty should be loaded into the dishwasher.', True, 'paraphrase'),
    _p('Put the big pots in the bottom cabinet and the small pots in the top cabinet.',
       'The large pots belong in the bottom cabinet, and the little ones go in the top one.',
       True, 'paraphrase'),
    _p('Put the folders in the filing cabinet.',
       'The filing cabinet is where the folders should be kept.', True, 'paraphrase'),
    _p('Put the clean mugs in the cupboard.',
       'Mugs that have been washed go back in the cupboard.', True, 'paraphrase'),
    _p('Put the laptops on the desk and the chargers in the drawer.',
       'The desk is for the laptops; the chargers belong in the drawer.', True, 'paraphrase'),
    # filler
    _p('Put the groceries in the fridge.',
       'Hey there, would you kindly put the groceries in the fridge? Much appreciated.', True,
       'filler'),
    _p('Put the vase on the table.', 'So, uh, basically just put the vase on the table, okay?',
       True, 'filler'),
    _p('Put the boots by the door.', 'Please put the boots by the door, thanks.', True,
       'filler'),
    _p('Put the newspapers in the recycling bin and the cans in the trash.',
       'If you could, please put the newspapers in the recycling bin and the cans in the trash. '
       'Thank you!', True, 'filler'),
    # swapped roles
    _p('Put the spices in the rack and the flour in the pantry.',
       'Put the flour in the rack and the spices in the pantry.', False, 'swapped_roles'),
    _p('Put the glass jars on the top shelf and the plastic jars on the bottom shelf.',
       'Put the plastic jars on the top shelf and the glass jars on the bottom shelf.', False,
       'swapped_roles'),
    _p('Put the hats on the hook and the scarves in the basket.',
       'The scarves go on the hook and the hats go in the basket.', False, 'swapped_roles'),
    _p('Put the adult books on the high shelf and the kids books on the low shelf.',
       'Put the kids books on the high shelf and the adult books on the low shelf.', False,
       'swapped_roles'),
    _p('Put the wine in the fridge and the water on the counter.',
       'Put the water in the fridge and the wine on the counter.', False, 'swapped_roles'),
    # negation
    _p('Put the shoes on the mat.', "Please don't leave the shoes on the mat.", False,
       'negation'),
    _p('Put the batteries in the drawer.', 'Batteries should never go in the drawer.', False,
       'negation'),
    _p('Put the coats on the chair.', 'Hang the coats in the closet rather than on the chair.',
       False, 'negation'),
    _p('Put the magazines on the coffee table.',
       'Keep the magazines away from the coffee table.', False, 'negation'),
    _p('Put the dog toys in the basket.',
       'The dog toys can go anywhere other than the basket.', False, 'negation'),
    # different object
    _p('Put the forks in the drawer.', 'Put the knives in the drawer.', False,
       'different_object'),
    _p('Put the sheets in the closet.', 'Put the towels in the closet.', False,
       'different_object'),
    _p('Put the jeans on the shelf.', 'Put the shorts on the shelf.', False,
       'different_object'),
    _p('Put the paperbacks on the shelf.', 'Put the hardcovers on the shelf.', False,
       'different_object'),
    _p('Put the winter coats in the closet.', 'Put the summer coats in the closet.', False,
       'different_object'),
    # different receptacle
    _p('Put the mail on the counter.', 'Put the mail on the desk.', False,
       'different_receptacle'),
    _p('Put the blankets in the chest.', 'Put the blankets in the closet.', False,
       'different_receptacle'),
    _p('Put the laundry in the hamper.', 'Put the laundry in the washing machine.', False,
       'different_receptacle'),
    _p('Put the plates on the left shelf.', 'Put the plates on the right shelf.', False,
       'different_receptacle'),
    # added detail
    _p('Put the shoes in the closet.', 'Put the shoes in the closet and the boots by the door.',
       False, 'added_detail'),
    _p('Put the toys in the bin.', 'Put the toys in the bin, except the puzzles, which go on '
       'the shelf.', False, 'added_detail'),
    _p('Put the cups in the cabinet.', 'Put the cups in the cabinet with the handles facing out.',
       False, 'added_detail'),
    _p('Put the pens in the drawer.', 'Put the blue pens in the drawer.', False, 'added_detail'),
    # unrelated
    _p('Put the cups in the cabinet.', 'Vacuum the living room carpet.', False, 'unrelated'),
    _p('Put the towels on the rack.', 'Put the groceries in the fridge.', False, 'unrelated'),
    _p('Put the toys in the bin.', 'Open the window please.', False, 'unrelated'),
]

# A third set, written after the fixes prompted by set B; its first run was 1.000 (38/38).
HELD_OUT_C = [
    # synonym
    _p('Put the slacks in the bureau.', 'Put the trousers in the dresser.', True, 'synonym'),
    _p('Put the mobile phone on the bedside table.', 'Put the cell phone on the nightstand.',
       True, 'synonym'),
    _p('Put the soda cans in the bin.', 'Put the soda cans in the garbage can.', True,
       'synonym', ['garbage can', 'counter']),
    _p('Put the throw pillows on the loveseat.', 'Put the throw pillows on the sofa.', True,
       'synonym'),
    _p('Put the kids toys in the toy box.', 'Put the children toys in the toy chest.', True,
       'synonym'),
    # word order
    _p('Put the apples in the fruit bowl and the bread in the bread box.',
       'Put the bread in the bread box and the apples in the fruit bowl.', True, 'word_order'),
    _p('Put the sheets on the bed, the towels in the closet and the soap on the shelf.',
       'The soap goes on the shelf, the sheets on the bed, and the towels in the closet.', True,
       'word_order'),
    _p('Put the rulers in the pencil case and the erasers in the tray.',
       'Erasers in the tray and rulers in the pencil case.', True, 'word_order'),
    # paraphrase
    _p('Put the dirty socks in the hamper.', 'Socks that need a wash go in the hamper.', True,
       'paraphrase'),
    _p('Put the large plates on the bottom shelf and the small plates on the top shelf.',
       'The small plates belong on the top shelf; the large ones go on the bottom shelf.', True,
       'paraphrase'),
    _p('Put the remote controls in the basket.',
       'The basket is the place for the remote controls.', True, 'paraphrase'),
    _p('Put the wet umbrellas in the stand.', 'Umbrellas that are damp go in the stand.', True,
       'paraphrase'),
    _p('Put the casual shoes on the rack and the formal shoes in the closet.',
       'Everyday shoes belong on the rack, while dressy shoes belong in the closet.', True,
       'paraphrase'),
    # filler
    _p('Put the cereal in the pantry.', 'Alright, go ahead and put the cereal in the pantry.',
       True, 'filler'),
    _p('Put the magazines on the table.',
       'I would like you to put the magazines on the table, if that is okay.', True, 'filler'),
    _p('Put the chargers in the drawer.',
       'Could you please, when you have a minute, put the chargers in the drawer? Cheers.',
       True, 'filler'),
    _p('Put the blankets on the sofa.', 'Just put the blankets on the sofa, please and thanks.',
       True, 'filler'),
    # swapped roles
    _p('Put the apples in the fruit bowl and the bread in the bread box.',
       'Put the bread in the fruit bowl and the apples in the bread box.', False,
       'swapped_roles'),
    _p('Put the wet towels on the rack and the dry towels in the cabinet.',
       'Put the dry towels on the rack and the wet towels in the cabinet.', False,
       'swapped_roles'),
    _p('Put the DVDs on the left shelf and the CDs on the right shelf.',
       'The CDs belong on the left shelf and the DVDs on the right shelf.', False,
       'swapped_roles'),
    _p('Put the glasses in the cabinet and the mugs on the hooks.',
       'Put the mugs in the cabinet and the glasses on the hooks.', False, 'swapped_roles'),
    # negation
    _p('Put the plants on the windowsill.', 'Do not put the plants on the windowsill.', False,
       'negation'),
    _p('Put the laptop on the bed.', 'The laptop must not be left on the bed.', False,
       'negation'),
    _p('Put the boxes in the garage.', 'Put the boxes in the attic, not the garage.', False,
       'negation'),
    _p('Put the shoes on the rug.', 'No shoes on the rug.', False, 'negation'),
    # different object
    _p('Put the spoons in the drawer.', 'Put the ladles in the drawer.', False,
       'different_object'),
    _p('Put the towels in the cabinet.', 'Put the washcloths in the cabinet.', False,
       'different_object'),
    _p('Put the comics on the shelf.', 'Put the photo albums on the shelf.', False,
       'different_object'),
    _p('Put the red shirts in the drawer.', 'Put the blue shirts in the drawer.', False,
       'different_object'),
    # different receptacle
    _p('Put the jackets on the hook.', 'Put the jackets on the bed.', False,
       'different_receptacle'),
    _p('Put the bowls in the sink.', 'Put the bowls in the cupboard.', False,
       'different_receptacle'),
    _p('Put the files in the top drawer.', 'Put the files in the bottom drawer.', False,
       'different_receptacle'),
    _p('Put the tea in the pantry.', 'Put the tea in the cabinet.', False,
       'different_receptacle', ['pantry', 'cabinet']),
    # added detail
    _p('Put the clothes in the dresser.',
       'Put the clothes in the dresser, socks in the top drawer and shirts in the middle one.',
       False, 'added_detail'),
    _p('Put the games on the shelf.', 'Put the board games on the shelf.', False,
       'added_detail'),
    _p('Put the cups in the cupboard.',
       'Put the cups in the cupboard and the saucers beside them.', False, 'added_detail'),
    # unrelated
    _p('Put the cups in the cupboard.', 'Feed the cat at six.', False, 'unrelated'),
    _p('Put the books on the shelf.', 'Put the bikes in the garage.', False, 'unrelated'),
]

# A fourth set, written after set C; its first run was 0.909 (30/33, all missed rephrasings).
HELD_OUT_D = [
    _p('Put the scarves in the wardrobe.', 'Put the scarves in the armoire.', True, 'synonym'),
    _p('Put the garbage in the bin.', 'Put the rubbish in the bin.', True, 'synonym'),
    _p('Put the smartphone on the desk.', 'Put the phone on the desk.', True, 'synonym'),
    _p('Put the pillows on the armchair.', 'Put the cushions on the armchair.', True, 'synonym'),
    _p('Put the coats on the coat rack.', 'Put the coats on the coat stand.', True, 'synonym'),
    _p('Put the plates in the dishwasher and the pans in the sink.',
       'The pans go in the sink; the plates go in the dishwasher.', True, 'word_order'),
    _p('Put the pencils in the cup, the crayons in the box, and the markers in the drawer.',
       'Put the markers in the drawer, the pencils in the cup, and the crayons in the box.',
       True, 'word_order'),
    _p('Put the towels on the rack and the robe on the hook.',
       'On the hook, the robe; on the rack, the towels.', True, 'word_order'),
    # Still missed: "anything that needs washing" is read as dirty *items*, broader than
    # dirty laundry, so the gate calls it new (kept: the set measures, it is not a target).
    _p('Put the dirty laundry in the hamper and the clean laundry in the dresser.',
       'Clean laundry belongs in the dresser and anything that needs washing goes in the '
       'hamper.', True, 'paraphrase'),
    _p('Put the heavy books on the bottom shelf.',
       'The heavier books should sit on the lowest shelf.', True, 'paraphrase'),
    _p('Put the toys in the toy chest and the books on the shelf.',
       'The toy chest is for toys and the shelf is for books.', True, 'paraphrase'),
    _p('Put the small rugs in the closet.', 'Little rugs get stored in the closet.', True,
       'paraphrase'),
    _p('Put the bottles in the fridge.',
       'Would you be so kind as to put the bottles in the fridge?', True, 'filler'),
    _p('Put the game controllers in the drawer.',
       'Um, so yeah, put the game controllers in the drawer I guess.', True, 'filler'),
    _p('Put the sunglasses on the dresser.',
       'Whenever you can, kindly put the sunglasses on the dresser.', True, 'filler'),
    _p('Put the plates in the dishwasher and the pans in the sink.',
       'Put the pans in the dishwasher and the plates in the sink.', False, 'swapped_roles'),
    _p('Put the clean laundry in the dresser and the dirty laundry in the hamper.',
       'Put the dirty laundry in the dresser and the clean laundry in the hamper.', False,
       'swapped_roles'),
    _p('Put the tea on the top shelf and the coffee on the bottom shelf.',
       'The coffee goes on the top shelf and the tea on the bottom shelf.', False,
       'swapped_roles'),
    _p('Put the bottles in the fridge.', 'Do not store the bottles in the fridge.', False,
       'negation'),
    _p('Put the toys in the toy chest.', 'The toys should no longer go in the toy chest.', False,
       'negation'),
    _p('Put the cushions on the bed.', 'Put the cushions on the sofa instead of on the bed.',
       False, 'negation'),
    _p('Put the shoes in the closet.', 'Avoid putting the shoes in the closet.', False,
       'negation'),
    _p('Put the pillows on the sofa.', 'Put the quilts on the sofa.', False, 'different_object'),
    _p('Put the oranges in the bowl.', 'Put the lemons in the bowl.', False, 'different_object'),
    _p('Put the new batteries in the drawer.', 'Put the old batteries in the drawer.', False,
       'different_object'),
    _p('Put the notebooks on the desk.', 'Put the notebooks on the nightstand.', False,
       'different_receptacle'),
    _p('Put the cereal in the pantry.', 'Put the cereal on the counter.', False,
       'different_receptacle'),
    _p('Put the cups on the upper shelf.', 'Put the cups on the lower shelf.', False,
       'different_receptacle'),
    _p('Put the socks in the drawer.', 'Put the wool socks in the drawer.', False,
       'added_detail'),
    _p('Put the dishes in the cupboard.',
       'Put the dishes in the cupboard, bowls on the left and plates on the right.', False,
       'added_detail'),
    _p('Put the toys in the basket.', 'Put the toys and the books in the basket.', False,
       'added_detail'),
    _p('Put the shoes on the rack.', 'Take out the trash tonight.', False, 'unrelated'),
    _p('Put the mugs in the cupboard.', 'Put the pillows on the bed.', False, 'unrelated'),
]

# A fifth set, mostly politeness and verb variety, written after the word lists were broadened;
# its first run was 0.889 (16/18: "pop" and "shelve" read as nouns).
HELD_OUT_E = [
    _p('Put the gloves in the drawer.', "I'd be grateful if you could tuck the gloves into the "
       'drawer.', True, 'filler'),
    _p('Put the mail on the table.', 'No rush, but please set the mail on the table.', True,
       'filler'),
    _p('Put the pots in the cabinet.', 'Do me a favour and stash the pots in the cabinet.', True,
       'filler'),
    _p('Put the umbrella in the stand.', 'When you are done, pop the umbrella in the stand.',
       True, 'filler'),
    _p('Put the chargers in the drawer.', 'Is it possible to put the chargers in the drawer?',
       True, 'filler'),
    _p('Put the candles on the mantel.', 'Neatly arrange the candles on the mantel.', True,
       'filler'),
    _p('Put the books on the shelf.', 'Shelve the books on the shelf right away.', True,
       'filler'),
    _p('Put the scarves in the basket.', 'Scarves: basket, please.', True, 'filler'),
    _p('Put the remotes on the coffee table.', 'Leave the remotes on the coffee table.', True,
       'paraphrase'),
    _p('Put the shirts in the closet and the socks in the drawer.',
       'Shirts belong in the closet. Socks belong in the drawer.', True, 'word_order'),
    _p('Put the paint cans in the garage.', 'Put the paint cans in the shed.', False,
       'different_receptacle'),
    _p('Put the apples in the bowl.', 'Put the green apples in the bowl.', False,
       'added_detail'),
    _p('Put the shoes on the rack.', 'Put the shoes on the rack, except the boots.', False,
       'added_detail'),
    _p('Put the hats on the shelf and the bags on the hook.',
       'Put the bags on the shelf and the hats on the hook.', False, 'swapped_roles'),
    _p('Put the plates in the cupboard.', 'Please stop putting the plates in the cupboard.',
       False, 'negation'),
    _p('Put the toys in the box.', 'Put the toys beside the box.', False,
       'different_receptacle'),
    _p('Put the mugs on the hooks.', 'Put the cups on the hooks.', False, 'different_object'),
    _p('Put the mugs on the hooks.', 'Wash the mugs.', False, 'unrelated'),
]

SETS = {'A': HELD_OUT, 'B': HELD_OUT_B, 'C': HELD_OUT_C, 'D': HELD_OUT_D, 'E': HELD_OUT_E}


@pytest.fixture(scope='module', params=sorted(SETS))
def held_out_results(request):
    pairs = SETS[request.param]
    results, markdown = run_gate_eval(pairs)
    return results, markdown


def test_held_out_accuracy_meets_goal(held_out_results):
    results, markdown = held_out_results
    assert results['aggregated']['accuracy'] >= 0.95, markdown


def test_held_out_every_kind_mostly_right(held_out_results):
    results, markdown = held_out_results
    assert_every_kind_mostly_right(results, markdown)


def test_gate_beats_the_baseline(held_out_results):
    results, _ = held_out_results
    aggregated = results['aggregated']
    assert aggregated['accuracy'] > aggregated['baseline']['accuracy'] + 0.2
