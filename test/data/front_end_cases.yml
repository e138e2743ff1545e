# Front-end cases: a spoken or typed request, the scene's receptacles, and the plain request
# the speech and chat front end (planner_pkg.core.language.normalize) must make of it. Each
# case is an example of one mechanism (`why`), not a sentence the code knows; the accuracy of
# the whole layer is measured on the sentence sets. Read by test/test_language_front_end.py.
- why: '"actually" between two places is a self-repair; opening a request it stays'
  text: hang the keys on the hook actually in the bowl
  scene: [hook, bowl]
  expected: hang the keys in the bowl
- why: '"actually" between two places is a self-repair; opening a request it stays'
  text: Actually, hang the keys on the hook.
  scene: [hook]
  expected: Actually, hang the keys on the hook.
- why: discourse after the marker does not start the repair
  text: the keys go in the bowl no wait um yeah on the hook
  scene: [hook, bowl]
  expected: the keys go on the hook
- why: a repair that is a whole clause is not aligned with a word before it
  text: the keys go in the bowl i mean yeah just leave them
  scene: [bowl]
  expected: the keys go in the bowl yeah just leave them
- why: a repair that is a whole noun phrase restates the whole earlier one, modifiers too, spoken
    or typed with a star; a one-word repair restates one word
  text: the coats go in the front closet i mean hall cupboard
  scene: []
  expected: the coats go in the hall cupboard
- why: a repair that is a whole noun phrase restates the whole earlier one, modifiers too, spoken
    or typed with a star; a one-word repair restates one word
  text: umbrellas in the porch bin pls *garden shed
  scene: [porch bin, garden shed]
  expected: umbrellas in the garden shed
- why: a repair that is a whole noun phrase restates the whole earlier one, modifiers too, spoken
    or typed with a star; a one-word repair restates one word
  text: the coats go in the front closet i mean cupboard
  scene: []
  expected: the coats go in the front cupboard
- why: 'a noun phrase started again at once: the second, fuller one counts'
  text: the towels the beach towels go in the basket
  scene: [basket]
  expected: the beach towels go in the basket
- why: a repair that names the earlier noun again restates from that noun phrase on
  text: the hats go in the basket i mean the hats should go on the coat rack
  scene: [basket, coat rack]
  expected: the hats should go on the coat rack
- why: a placing verb's particle before the place says nothing about where
  text: the other tools go out on the bench
  scene: [bench, wall]
  expected: the other tools go on the bench
- why: a placing verb's particle before the place says nothing about where
  text: put the scarves back in the basket
  scene: [basket]
  expected: put the scarves in the basket
- why: a placing verb's particle before the place says nothing about where
  text: put the scarves next to the basket
  scene: [basket]
  expected: put the scarves next to the basket
- why: where the things are now is no new place
  text: the hats go on the rack and the rest stays on its shelf
  scene: [rack, top shelf]
  expected: the hats go on the rack and the rest stays
- why: where the things are now is no new place
  text: hats on the rack, everything else same as usual
  scene: [rack, shelf]
  expected: hats on the rack, everything else
- why: where the things are now is no new place
  text: put the shoes in my closet
  scene: [closet]
  expected: put the shoes in my closet
- why: '"same place as" right after the things gets its preposition'
  text: the hats on the rack and the caps same place as the hats
  scene: [rack]
  expected: the hats on the rack and the caps in the same place as the hats
- why: a bracketed aside bounds a telegraphic part; a chat "k" opens a message
  text: hats on the rack, everything else shelf (the rack is new)
  scene: [rack, shelf]
  expected: hats on the rack, everything else -> shelf (the rack is new)
- why: a bracketed aside bounds a telegraphic part; a chat "k" opens a message
  text: k so hats rack scarves basket
  scene: [rack, basket]
  expected: hats -> rack, scarves -> basket
- why: a typed arrow is a placement; a chat "n" after a question mark or a bracket is "and"
  text: hats ➡️ rack, scarves → basket
  scene: [rack, basket]
  expected: hats -> rack, scarves -> basket
- why: a typed arrow is a placement; a chat "n" after a question mark or a bracket is "and"
  text: hats on the rack k? n scarves in the basket
  scene: [rack, basket]
  expected: hats on the rack? and scarves in the basket
- why: a list may end a part after "and"; a rare word one letter off a scene word is a typo
  text: hats on the rack and scarves basket
  scene: [rack, basket]
  expected: hats on the rack and scarves -> basket
- why: a list may end a part after "and"; a rare word one letter off a scene word is a typo
  text: the hats go on the countr
  scene: [counter]
  expected: the hats go on the counter
- why: '"it" placed by a request is the last thing named before it, not a receptacle'
  text: the umbrella is too long for the basket, put it on the rack
  scene: [rack, basket]
  expected: the umbrella is too long for the basket, put the umbrella on the rack
- why: '"it" placed by a request is the last thing named before it, not a receptacle'
  text: the scarves are wet, put them on the rack
  scene: [rack]
  expected: the scarves are wet, put the scarves on the rack
- why: '"it" placed by a request is the last thing named before it, not a receptacle'
  text: i like the new rack, put the hats on it
  scene: [rack]
  expected: i like the new rack, put the hats on it
- why: a spoken "like" after a determiner or a place preposition is a filler
  text: put the hats on the like top shelf
  scene: [top shelf]
  expected: put the hats on the top shelf
- why: a spoken "like" after a determiner or a place preposition is a filler
  text: put the hats in like the basket
  scene: [basket]
  expected: put the hats in the basket
- why: a spoken "like" after a determiner or a place preposition is a filler
  text: put things like hats in the basket
  scene: [basket]
  expected: put things like hats in the basket
- why: a list before the first "and", names with their articles, after "and then"
  text: scarves basket and hats on the rack
  scene: [rack, basket]
  expected: scarves -> basket and hats on the rack
- why: a list before the first "and", names with their articles, after "and then"
  text: hats go on the rack and then the scarves the basket
  scene: [rack, basket]
  expected: hats go on the rack and then the scarves -> the basket
- why: the things said twice, by name and by pronoun; verbs on the way to the placing verb
  text: the scarves they go in the basket
  scene: [basket]
  expected: the scarves go in the basket
- why: the things said twice, by name and by pronoun; verbs on the way to the placing verb
  text: the mats get rolled up and stored in the basket
  scene: [basket]
  expected: the mats get stored in the basket
- why: the things said twice, by name and by pronoun; verbs on the way to the placing verb
  text: wash the mugs and put them in the basket
  scene: [basket]
  expected: put the mugs in the basket
- why: but a first verb that places is a request of its own, and so is its negation
  text: put the hats in the basket sorry no dont put them in the basket
  scene: [basket]
  expected: put the hats in the basket dont put the hats in the basket
- why: a sign-off after the last receptacle goes; a lone "please" stays
  text: the scarves go in the hall basket, cheers you are a legend
  scene: [hall basket]
  expected: the scarves go in the hall basket
- why: a sign-off after the last receptacle goes; a lone "please" stays
  text: the scarves go in the hall basket, please
  scene: [hall basket]
  expected: the scarves go in the hall basket, please
- why: one-letter abbreviations next to each other and at the end of a question
  text: scarves hall basket k? u r great
  scene: [hall basket]
  expected: scarves -> hall basket?
- why: a topic shift opening a clause is discourse, whatever follows it
  text: btw scarves in the hall basket
  scene: [hall basket]
  expected: scarves in the hall basket
- why: a star or a clock is a reaction, an arrow a placement
  text: scarves in the hall basket ⭐⏰
  scene: [hall basket]
  expected: scarves in the hall basket
- why: a place named first goes after its things (with a comma, an inverted verb, or "the
    place for")
  text: on the top shelf, the cookbooks
  scene: [top shelf, counter]
  expected: the cookbooks on the top shelf
- why: a place named first goes after its things (with a comma, an inverted verb, or "the
    place for")
  text: In the freezer go the ice packs.
  scene: [freezer, fridge]
  expected: the ice packs in the freezer.
- why: a place named first goes after its things (with a comma, an inverted verb, or "the
    place for")
  text: behind the door is the spot for the ironing board
  scene: [door, closet]
  expected: the ironing board behind the door
