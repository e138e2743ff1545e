# Words of the speech and chat front end (planner_pkg.core.language.normalize): how people
# talk to a home robot, as general English, not taken from any test set. Matching is on
# lower-cased whole words. Each list says what the front end does with its words.

# Chat abbreviations, expanded before anything else ("n" -> "and").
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
social_words: [thanks, thank, you, your, "you're", the, best, great, awesome, amazing, hi,
               hey, hello, morning, afternoon, evening, good, night, cheers, love, bye, see,
               later, mate, buddy, dear, much, so, very, really, a, lot, appreciate,
               appreciated, ok, okay, please, star, legend, champ, wonderful, perfect, nice,
               sweet, lovely, "yes", yeah, sure, no, problem, worries, are, is, a, an, and]

# Laughter, emoticons and reactions that carry no request: dropped.
reactions: [lol, lmao, rofl, haha, hahaha, hehe, heh, xd, omg, ugh, yay, woohoo, ":)", ":-)",
            ":(", ":-(", ":d", ";)", "<3", "^^"]

# Hesitation sounds and spoken fillers: dropped wherever they stand.
fillers: [um, umm, uh, uhh, uhm, erm, er, hmm, hm, mm, mmm, ah, eh]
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

# Self-repair markers: in "X <marker> Y" the repair Y replaces the part of X it restates.
# Longest first is not needed: the front end tries longer markers first.
repair_markers: ["no wait", "wait no", "no no", "no sorry", "sorry no", "i mean", "i meant",
                 "or rather", "actually no", "no actually", "scratch that",
                 "make that", "correction", "sorry", "wait", "oops", "er no", "um no",
                 "uh no"]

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

# Nouns that name receptacles (a run of modifiers before one names a receptacle when there
# is no scene to read names from), and the modifiers people name receptacles by. Both, with
# the scene's own names, are what a typo may be corrected to.
receptacle_nouns: [shelf, shelves, cabinet, cupboard, drawer, closet, wardrobe, counter,
                   fridge, freezer, pantry, basket, hamper, bin, bucket, box, crate, tray,
                   table, desk, sink, dishwasher, rack, hook, hanger, bed, sofa, couch, chair,
                   bench, floor, bookshelf, bookcase, dresser, nightstand, chest, bowl, jar,
                   container, cart, caddy, holder, organizer, stand, trunk, bag]
place_modifiers: [top, bottom, middle, upper, lower, left, right, front, back, inside, under,
                  behind, beside, next, toy, storage, laundry, recycling, garbage, trash,
                  kitchen, bathroom, bedroom, shoe, coat, spice, fruit, bread, wine]
