# Reader cases: a plain request, the scene's receptacles, and the clauses the shared reader
# (planner_pkg.core.language.parse) must read from it. Each case is an example of one
# mechanism (`why`), written for that mechanism and not taken from a sentence set; the
# accuracy of the layer is measured on the sets. Read by test/test_language_reader.py.
# rules: [category, receptacle, negated] per clause, in order; contrasts likewise; loose: the
# things named after the last place; unlisted: read the places the scene lacks too.
- why: a negative preposition ("away from", "anywhere but") keeps the things from the place
  text: keep the paint tins away from the stove
  scene: [stove, shelf]
  rules: [[paint tins, stove, true]]
- why: a negative preposition ("away from", "anywhere but") keeps the things from the place
  text: the board games can go anywhere but the attic
  scene: [attic, closet]
  rules: [[board games, attic, true]]
- why: the things follow the placing verb that takes them; words before it are not the things
  text: i'd love it if you could stack the plates on the rack
  scene: [rack]
  rules: [[plates, rack, false]]
- why: adverbs and verbs around a category are no part of it
  text: carefully stow the glasses in the cabinet
  scene: [cabinet]
  rules: [[glasses, cabinet, false]]
- why: a participle said of the things after them is no part of the category
  text: the invoices get filed in the tray
  scene: [tray]
  rules: [[invoices, tray, false]]
- why: bare noun phrases before "X and Y" are one list
  text: the pens, the pencils and the rulers go in the cup
  scene: [cup]
  rules: [[pens and pencils and rulers, cup, false]]
- why: a negation before another verb negates that verb, not the placing
  text: don't forget to hang the towels on the rail
  scene: [rail]
  rules: [[towels, rail, false]]
- why: '"in A, not B" keeps the same things from B: a contrast, which planning needs not'
  text: the towels go on the rail, not on the floor
  scene: [rail, floor]
  rules: [[towels, rail, false]]
  contrasts: [[towels, floor, true]]
- why: '"no, not there" takes the place just named back'
  text: hang the coats on the hooks? no, not there.
  scene: [hooks]
  rules: [[coats, hooks, true]]
- why: things named after the last place belong to no clause but are asked for
  text: put the mugs in the sink, and the bowls with them
  scene: [sink]
  rules: [[mugs, sink, false]]
  loose: [bowls]
- why: things and then a place, with no preposition anywhere, go there
  text: the tennis balls the basket
  scene: [basket, shelf]
  rules: [[tennis balls, basket, false]]
- why: a place inside the relative clause that says which things is not where they go
  text: whatever gets left on the sofa goes in the basket
  scene: [sofa, basket]
  rules: [[left on sofa, basket, false]]
- why: a relative clause on the place before ("where the milk goes") is not the next things
  text: the juice goes in the fridge where the milk goes and the bread on the counter
  scene: [fridge, counter]
  rules: [[juice, fridge, false], [bread, counter, false]]
- why: with unlisted places, a place the scene lacks is a clause's receptacle as written
  text: put the quilts in the cedar chest
  scene: []
  unlisted: true
  rules: [[quilts, cedar chest, false]]
- why: a synonym phrase holding a filler word is folded before fillers are dropped
  text: the shirts that need washing go in the hamper
  scene: [hamper]
  rules: [[shirts dirty, hamper, false]]
- why: '"ones" after "the long scarves" are scarves, not long scarves'
  text: the long scarves go on the hook and the short ones in the drawer
  scene: [hook, drawer]
  rules: [[long scarves, hook, false], [short scarves, drawer, false]]
- why: a scene name's head alone where no place is asked for is not that place
  text: put the cans in the trash can
  scene: [trash can, shelf]
  rules: [[cans, trash can, false]]
- why: '"behind" and "in front of" place things, with their relation'
  text: lean the broom behind the door and the mop in front of the closet
  scene: [door, closet]
  rules: [[broom, door, false], [mop, closet, false]]
