# Gate pair set A (55 pairs): held-out pairs written for the gate's test suite, none from the
# dev file (planner_pkg/data/semantic_pairs_dev.yml). Moved from test/test_gate_heldout.py.
# First run, before any change made after seeing the set: 0.945 (52/55).
# Sets A-E together, first runs: 177/189 = 0.937, every first-run error a missed rephrasing.
# Status: used for development since, so a regression set now, not an unseen set.
# Style: plain written requests (style: written).
# Format: planner_pkg.core.data.load_pairs (same: true means b only rephrases a); each pair
# has a kind (what differs) and a style (how it is worded; see README.md). Floors: floors.yml.
- a: Put the remote on the couch.
  b: Put the remote on the sofa.
  same: true
  kind: synonym
  style: written
- a: Throw the wrappers in the garbage bin.
  b: Throw the wrappers in the trash can.
  same: true
  kind: synonym
  style: written
  receptacles:
  - trash can
  - desk
- a: Store the mugs in the cupboard.
  b: Store the mugs in the cabinet.
  same: true
  kind: synonym
  style: written
  receptacles:
  - cabinet
  - sink
- a: Hang the coats in the wardrobe.
  b: Hang the coats in the closet.
  same: true
  kind: synonym
  style: written
- a: Put the trousers in the dresser.
  b: Put the pants in the dresser.
  same: true
  kind: synonym
  style: written
- a: Put the jumpers on the bed.
  b: Put the sweaters on the bed.
  same: true
  kind: synonym
  style: written
- a: Put the cellphone on the night table.
  b: Put the phone on the nightstand.
  same: true
  kind: synonym
  style: written
  receptacles:
  - nightstand
  - dresser
- a: Put the plush toys in the toy box.
  b: Put the stuffed animals in the toy box.
  same: true
  kind: synonym
  style: written
- a: Put the novels on the bookshelf.
  b: Put the novels on the bookcase.
  same: true
  kind: synonym
  style: written
- a: Put the milk in the refrigerator.
  b: Put the milk in the fridge.
  same: true
  kind: synonym
  style: written
- a: Put the cups in the sink and the plates on the counter.
  b: Put the plates on the counter and the cups in the sink.
  same: true
  kind: word_order
  style: written
- a: Put the keys in the bowl and the mail on the desk.
  b: The mail goes on the desk and the keys go in the bowl.
  same: true
  kind: word_order
  style: written
- a: Put towels in the cabinet, soap by the sink, and shampoo in the shower caddy.
  b: Put shampoo in the shower caddy, towels in the cabinet, and soap by the sink.
  same: true
  kind: word_order
  style: written
- a: Put the DVDs in the drawer and the games on the shelf.
  b: Games on the shelf, DVDs in the drawer.
  same: true
  kind: word_order
  style: written
- a: Put the socks in the top drawer and the belts in the bottom drawer.
  b: The belts go in the bottom drawer and the socks go in the top drawer.
  same: true
  kind: word_order
  style: written
- a: Put wet towels in the laundry basket.
  b: Any towels that are damp should be dropped into the laundry basket.
  same: true
  kind: paraphrase
  style: written
- a: Put the large boxes on the bottom shelf and the small boxes on the top shelf.
  b: The bigger boxes belong on the bottom shelf, while the smaller ones belong on the top one.
  same: true
  kind: paraphrase
  style: written
- a: Put the markers in the cup and the paper in the tray.
  b: The cup is where the markers go, and the paper belongs in the tray.
  same: true
  kind: paraphrase
  style: written
- a: Put the dirty dishes in the sink.
  b: Dishes that need washing go in the sink.
  same: true
  kind: paraphrase
  style: written
- a: Put the winter boots in the closet and the sandals on the rack.
  b: Store the winter boots inside the closet and set the sandals on the rack.
  same: true
  kind: paraphrase
  style: written
- a: Put the fiction books on the left shelf and the cookbooks on the right shelf.
  b: The fiction books belong on the left shelf and the cookbooks on the right one.
  same: true
  kind: paraphrase
  style: written
- a: Put the shoes on the rack.
  b: Um, could you put the shoes on the rack, please?
  same: true
  kind: filler
  style: written
- a: Put the laptop on the desk.
  b: Hi! When you have a moment, I would like you to put the laptop on the desk. Thanks a lot.
  same: true
  kind: filler
  style: written
- a: Put the blankets in the chest.
  b: Just put the blankets in the chest, if possible.
  same: true
  kind: filler
  style: written
- a: Put the towels in the cabinet and the soap on the sink.
  b: Okay so, please put the towels in the cabinet and the soap on the sink, thank you!
  same: true
  kind: filler
  style: written
- a: Put the hats on the hook.
  b: Would you mind putting the hats on the hook for me?
  same: true
  kind: filler
  style: written
- a: Put the cups in the sink and the plates on the counter.
  b: Put the plates in the sink and the cups on the counter.
  same: false
  kind: swapped_roles
  style: written
- a: Put the clean towels in the cabinet and the dirty towels in the hamper.
  b: Put the dirty towels in the cabinet and the clean towels in the hamper.
  same: false
  kind: swapped_roles
  style: written
- a: Put the red blocks in the bin and the blue blocks on the mat.
  b: Put the blue blocks in the bin and the red blocks on the mat.
  same: false
  kind: swapped_roles
  style: written
- a: Put the forks in the drawer and the spoons in the cup.
  b: The spoons go in the drawer and the forks go in the cup.
  same: false
  kind: swapped_roles
  style: written
- a: Put the keys in the bowl and the wallet on the shelf.
  b: Put the wallet in the bowl and the keys on the shelf.
  same: false
  kind: swapped_roles
  style: written
- a: Put the large boxes on the top shelf and the small boxes on the bottom shelf.
  b: Put the small boxes on the top shelf and the large boxes on the bottom shelf.
  same: false
  kind: swapped_roles
  style: written
- a: Put the towels in the cabinet.
  b: Do not put the towels in the cabinet.
  same: false
  kind: negation
  style: written
- a: Put the toys on the bed.
  b: Never put the toys on the bed.
  same: false
  kind: negation
  style: written
- a: Put the shoes in the closet.
  b: Put the shoes on the rack instead of the closet.
  same: false
  kind: negation
  style: written
- a: Put the cushions on the sofa.
  b: Keep the cushions off the sofa.
  same: false
  kind: negation
  style: written
- a: Put the papers on the desk.
  b: The papers should not go on the desk.
  same: false
  kind: negation
  style: written
- a: Put the mugs in the cupboard.
  b: Put the mugs anywhere but the cupboard.
  same: false
  kind: negation
  style: written
- a: Put the plates in the cabinet.
  b: Put the bowls in the cabinet.
  same: false
  kind: different_object
  style: written
- a: Put the pens in the drawer.
  b: Put the pencils in the drawer.
  same: false
  kind: different_object
  style: written
- a: Put the socks in the basket.
  b: Put the gloves in the basket.
  same: false
  kind: different_object
  style: written
- a: Put the apples in the bowl.
  b: Put the oranges in the bowl.
  same: false
  kind: different_object
  style: written
- a: Put the clean shirts in the closet.
  b: Put the dirty shirts in the closet.
  same: false
  kind: different_object
  style: written
- a: Put the laptop on the desk.
  b: Put the laptop on the bed.
  same: false
  kind: different_receptacle
  style: written
- a: Put the plants on the windowsill.
  b: Put the plants on the table.
  same: false
  kind: different_receptacle
  style: written
- a: Put the cups in the sink.
  b: Put the cups in the dishwasher.
  same: false
  kind: different_receptacle
  style: written
- a: Put the towels in the cabinet.
  b: Put the towels on the rack.
  same: false
  kind: different_receptacle
  style: written
- a: Put the books on the top shelf.
  b: Put the books on the bottom shelf.
  same: false
  kind: different_receptacle
  style: written
- a: Put the books on the shelf.
  b: Put the books on the shelf and the magazines in the basket.
  same: false
  kind: added_detail
  style: written
- a: Put the shoes on the rack.
  b: Put the running shoes on the rack.
  same: false
  kind: added_detail
  style: written
- a: Put the dishes in the cabinet.
  b: Put the plates in the cabinet and the glasses on the shelf.
  same: false
  kind: added_detail
  style: written
- a: Put the clothes in the closet.
  b: Put the clothes in the closet, with the coats on the left and the dresses on the right.
  same: false
  kind: added_detail
  style: written
- a: Put the cups in the sink.
  b: Water the plants on the balcony.
  same: false
  kind: unrelated
  style: written
- a: Put the toys in the bin.
  b: Put the keys on the hook by the door.
  same: false
  kind: unrelated
  style: written
- a: Put the shoes on the rack.
  b: What time is it?
  same: false
  kind: unrelated
  style: written
