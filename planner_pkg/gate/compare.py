"""Compare two parsed requests: same assignments (a rephrasing) or not.

Receptacle phrases are matched to anchors (the scene's receptacles, else the earlier text's own
phrases) by `ReceptacleMatcher`: exact stems, then the shipped synonym list, then (with a scene)
a shared head noun, then MiniLM similarity. Items are compared on canonical stems first;
embeddings decide only where wording differs, and opposite modifiers or an added modifier are
never the same category.

With a scene, when a single receptacle is all that differs and one of the two phrases names none
of the scene's receptacles, it is the other when that is its nearest scene receptacle by MiniLM
(`scene_receptacle`): a synonym cannot be another receptacle present in the scene. There is no
such rule for objects: MiniLM puts hyponyms and cohyponyms as close as synonyms (cups/mugs 0.71,
books/textbooks 0.81, spectacles/glasses 0.74), so it would take real changes for rephrasings.
An item-only clause shaped like an aside (a condition or a copula) whose words MiniLM puts
nearer chit-chat than objects ("..., if that makes sense") is not an item.
"""

from __future__ import annotations

from dataclasses import dataclass
import functools
from typing import Callable, Dict, FrozenSet, List, Optional, Sequence, Tuple

from planner_pkg.core.language.words import SIDE_WORDS
from planner_pkg.gate.reading import SAME_AS, Item, Request
from planner_pkg.gate.text import Lexicon, fold, stem, tokens

Similarity = Callable[[str, str], float]
Key = Tuple[str, ...]


@dataclass(frozen=True)
class Thresholds:
    """Cosine thresholds of the structural comparison (fitted by the calibration command)."""

    item: float = 0.80         # same head noun, modifiers worded differently
    head: float = 0.90         # different head nouns (outside the synonym list)
    receptacle: float = 0.80   # grounding a receptacle phrase to an anchor by embedding
    text: float = 0.85         # whole texts, when one of them has no parsable assignment
    scene_receptacle: float = 0.60   # an unlisted receptacle phrase to its nearest scene name


# Prototypes that tell an item-only clause naming objects from chit-chat.
OBJECT_PROTOTYPES = ('household objects to tidy away', 'things you can pick up and put away',
                     'toys, books, clothes, dishes and tools')
CHAT_PROTOTYPES = ('a polite remark', 'no problem, thanks, I hope that is fine',
                   'just chatting')
RECEPTACLE_TEMPLATE = 'Put it in the {}.'


def is_chatter(item: Item, sim: Similarity) -> bool:
    """Return True when an item's words read as chit-chat rather than as objects."""
    objects = max(sim(item.text, p) for p in OBJECT_PROTOTYPES)
    chat = max(sim(item.text, p) for p in CHAT_PROTOTYPES)
    return chat > objects


@dataclass(frozen=True)
class Comparison:
    """Outcome of comparing a new request with an earlier one."""

    same: bool
    detail: str   # e.g. 'same_assignments', 'swapped', 'negation', 'different_receptacle'
    structural: bool = True


def _ngrams(seq: Sequence[str], longest: int = 3) -> set:
    return {tuple(seq[i:i + n]) for n in range(1, longest + 1) for i in range(len(seq) - n + 1)}


def opposite(a: Sequence[str], b: Sequence[str], lexicon: Lexicon) -> bool:
    """Return True when `a` and `b` carry opposite modifiers (clean/dirty, left/right, ...)."""
    grams_a, grams_b = _ngrams(a), _ngrams(b)
    return any(x in grams_a and y in grams_b and y not in grams_a and x not in grams_b
               for x, y in lexicon.antonym_pairs)


def receptacle_stems(words: Sequence[str]) -> Key:
    """Return the stems of a receptacle phrase (its identity before grounding)."""
    return tuple(stem(w) for w in words if w.isalnum())


def name_stems(name: str) -> Key:
    """Return the stems of a scene's receptacle name, tokenised as requests are ("V-Berth")."""
    return receptacle_stems(tokens(name))


class ReceptacleMatcher:
    """Match receptacle phrases to anchors: a scene's receptacle names or an earlier text's.

    Not `core.grounding.Grounder`: that one maps an LLM's names onto scene names by spelling
    and MiniLM alone, so it takes "the right drawer" for a scene's "left drawer"; this one
    compares stems folded through the lexicon's synonyms, never matches across opposite or
    side words, and keeps an unmatched phrase as its own stems for the comparison.
    """

    def __init__(self, anchors: Sequence[Tuple[Key, str]], lexicon: Lexicon, sim: Similarity,
                 threshold: float, scene: bool) -> None:
        # A name with no word left ("#3") cannot anchor anything.
        self._anchors = [(k, name) for k, name in dict(anchors).items() if k]
        self._lexicon = lexicon
        self._sim = sim
        self._threshold = threshold
        self._scene = scene
        self._canon = {k: self._fold(k) for k, _ in self._anchors}

    def _fold(self, key: Key) -> Key:
        lex = self._lexicon
        folded = fold(list(key), lex.receptacle_synonyms, lex.max_phrase)
        return tuple(fold(folded, lex.synonyms, lex.max_phrase))

    @property
    def sided(self) -> FrozenSet[str]:
        """Return the words that set receptacles of one kind apart (left, big, top ...)."""
        return self._lexicon.antonym_words | SIDE_WORDS

    def names(self) -> Dict[Key, str]:
        """Return the anchors as key -> name."""
        return dict(self._anchors)

    def match(self, words: Sequence[str]) -> Key:
        """Return the anchor key of `words`, or its own stems when nothing fits."""
        if words and words[0] == SAME_AS:   # where other things go: no scene name
            return tuple(words)
        key = receptacle_stems(words)
        if not key or not self._anchors:
            return key
        if key in self._canon:
            return key
        canon = self._fold(key)
        hits = [k for k, c in self._canon.items() if c == canon]
        if len(hits) == 1:
            return hits[0]
        if hits:
            return key
        sided = self._lexicon.antonym_words
        candidates = [k for k, _ in self._anchors if not opposite(k, key, self._lexicon)
                      and not (set(self._fold(key)) ^ set(self._canon[k])) & sided]
        if self._scene:
            shared = [k for k in candidates if k[-1] == key[-1]
                      and (set(k) <= set(key) or set(key) <= set(k))]
            if len(shared) == 1:
                return shared[0]
        text = ' '.join(words)
        scored = sorted(((self._sim(text, name), k) for k, name in self._anchors
                         if k in candidates), reverse=True)
        if scored and scored[0][0] >= self._threshold:
            if len(scored) == 1 or scored[0][0] - scored[1][0] >= 0.03:
                return scored[0][1]
        return key


def item_match(a: Item, b: Item, sim: Similarity, th: Thresholds,
               lexicon: Lexicon) -> Tuple[bool, float, str]:
    """Return (same category, score, why) for two items."""
    if a.key == b.key:
        return True, 1.0, 'same'
    if opposite(a.canon, b.canon, lexicon):
        return False, 0.0, 'opposite'
    if a.head == b.head:
        if a.mods < b.mods or b.mods < a.mods:
            return False, 0.0, 'added_detail'
        score = sim(a.text, b.text)
        return score >= th.item, score, 'modifier'
    score = sim(a.text, b.text)
    return score >= th.head, score, 'different_object'


def _groups(request: Request, matcher: ReceptacleMatcher, texts: Optional[Dict[Key, str]] = None
            ) -> Dict[Tuple[Key, bool], List[Item]]:
    groups: Dict[Tuple[Key, bool], List[Item]] = {}
    for assignment in request.assignments:
        place = matcher.match(assignment.receptacle)
        if texts is not None:
            texts.setdefault(place, assignment.receptacle_text)
        if assignment.relation != 'at':
            place = place + (f'@{assignment.relation}',)
        key = (place, assignment.negated)
        bucket = groups.setdefault(key, [])
        for item in assignment.items:
            if all(item.key != other.key for other in bucket):
                bucket.append(item)
    return groups


def _without_chatter(items: List[Item], sim: Similarity) -> List[Item]:
    return [x for x in items if not (x.aside and is_chatter(x, sim))]


def _match_items(a: List[Item], b: List[Item], sim: Similarity, th: Thresholds,
                 lexicon: Lexicon) -> Tuple[Optional[List[Tuple[Item, Item, float]]], str]:
    """Pair the items of one receptacle; return (pairs or None, why)."""
    if len(a) != len(b):
        a, b = _without_chatter(a, sim), _without_chatter(b, sim)
    if len(a) != len(b):
        return None, 'added_detail' if len(b) > len(a) else 'dropped_detail'
    scored = []
    why = 'different_object'
    for x in a:
        for y in b:
            same, score, reason = item_match(x, y, sim, th, lexicon)
            if same:
                scored.append((score, id(x), id(y), x, y))
            elif reason != 'different_object':
                why = reason
    scored.sort(key=lambda s: -s[0])
    used_a, used_b, pairs = set(), set(), []
    for score, ia, ib, x, y in scored:
        if ia not in used_a and ib not in used_b:
            used_a.add(ia)
            used_b.add(ib)
            pairs.append((x, y, score))
    if len(pairs) != len(a):
        return None, why
    return pairs, 'same'


def _scene_synonym(old_key: Tuple[Key, bool], new_key: Tuple[Key, bool],
                   texts: Dict[Key, str], matcher: ReceptacleMatcher, sim: Similarity,
                   th: Thresholds) -> bool:
    """Return True when one phrase is a scene name and the other, unlisted, is nearest it."""
    (old_place, old_neg), (new_place, new_neg) = old_key, new_key
    if old_neg != new_neg:
        return False
    if [p for p in old_place if p.startswith('@')] != [p for p in new_place if p.startswith('@')]:
        return False
    old_base = tuple(p for p in old_place if not p.startswith('@'))
    new_base = tuple(p for p in new_place if not p.startswith('@'))
    names = matcher.names()
    if SAME_AS in old_base[:1] + new_base[:1]:
        return False
    if (old_base in names) == (new_base in names) or old_base not in texts \
            or new_base not in texts:
        return False
    listed, unlisted = (old_base, new_base) if old_base in names else (new_base, old_base)
    if set(listed) <= set(unlisted) or set(unlisted) & matcher.sided:
        return False   # "the big storage box" is one of its kind, not a synonym
    phrase = RECEPTACLE_TEMPLATE.format(texts[unlisted])
    scored = sorted(((sim(phrase, RECEPTACLE_TEMPLATE.format(name)), key)
                     for key, name in names.items()), reverse=True)
    if not scored or scored[0][1] != listed or scored[0][0] < th.scene_receptacle:
        return False
    return len(scored) == 1 or scored[0][0] - scored[1][0] >= 0.03


def compare(old: Request, new: Request, sim: Similarity, th: Thresholds, lexicon: Lexicon,
            scene: Sequence[str] = ()) -> Optional[Comparison]:
    """Compare parsed requests; None when either has no assignment (compare whole texts)."""
    if not old.assignments or not new.assignments:
        return None
    matcher = _matcher([old], sim, th, lexicon, scene)
    texts: Dict[Key, str] = {}
    old_groups, new_groups = _groups(old, matcher, texts), _groups(new, matcher, texts)
    old_only = set(old_groups) - set(new_groups)
    new_only = set(new_groups) - set(old_groups)
    if scene and len(old_only) == 1 and len(new_only) == 1:
        old_key, new_key = next(iter(old_only)), next(iter(new_only))
        if _scene_synonym(old_key, new_key, texts, matcher, sim, th):
            new_groups[old_key] = new_groups.pop(new_key)
    if set(old_groups) != set(new_groups):
        old_places = {k for k, _ in old_groups}
        new_places = {k for k, _ in new_groups}
        if old_places == new_places or any(n for _, n in set(new_groups) - set(old_groups)):
            return Comparison(False, 'negation')
        if len(new_groups) > len(old_groups):
            return Comparison(False, 'added_detail')
        return Comparison(False, 'different_receptacle')
    soft: List[Tuple[Tuple[Key, bool], Item]] = []
    for key, items in old_groups.items():
        pairs, why = _match_items(items, new_groups[key], sim, th, lexicon)
        if pairs is None:
            return Comparison(False, 'swapped' if _moved(items, key, new_groups) else why)
        soft.extend((key, x) for x, _, score in pairs if score < 1.0)
    for key, item in soft:
        if _moved([item], key, new_groups):
            return Comparison(False, 'swapped')
    return Comparison(True, 'same_assignments')


def _moved(items: Sequence[Item], key: Tuple[Key, bool],
           new_groups: Dict[Tuple[Key, bool], List[Item]]) -> bool:
    """Return True when one of `items` appears, worded alike, under another receptacle."""
    keys: FrozenSet[FrozenSet[str]] = frozenset(i.key for i in items)
    return any(other.key in keys for k, group in new_groups.items() if k != key
               for other in group)


def _matcher(parses: Sequence[Request], sim: Similarity, th: Thresholds, lexicon: Lexicon,
             scene: Sequence[str]) -> ReceptacleMatcher:
    """Return a matcher anchored on the scene's names, else on the parses' own phrases."""
    if scene:  # one per scene: a decision compares with every accepted text against it
        return _scene_matcher(tuple(scene), lexicon, sim, th.receptacle)
    anchors = [(receptacle_stems(a.receptacle), a.receptacle_text)
               for parse in parses for a in parse.assignments]
    return ReceptacleMatcher(anchors, lexicon, sim, th.receptacle, False)


@functools.lru_cache(maxsize=8)
def _scene_matcher(scene: Tuple[str, ...], lexicon: Lexicon, sim: Similarity,
                   threshold: float) -> ReceptacleMatcher:
    """Return the matcher of a scene (it keeps no state but its anchors, folded once)."""
    anchors = [(name_stems(r), r) for r in scene]
    return ReceptacleMatcher(anchors, lexicon, sim, threshold, True)


def overridden(request: Request, later: Sequence[Request], sim: Similarity, th: Thresholds,
               lexicon: Lexicon, scene: Sequence[str] = ()) -> bool:
    """Return True when a later accepted text said otherwise about one of the request's items.

    A request that restates an earlier text is a rephrasing of it only while that text still
    holds: when a later one moved its items elsewhere ("books on the shelf", then "books in the
    box"), saying the first again is a change back. Items match as in `compare`; a later rule
    conflicts when it puts the item at another place, or negates the same place.
    """
    if not request.assignments or not later:
        return False
    matcher = _matcher([request, *later], sim, th, lexicon, scene)
    mine = _groups(request, matcher)
    for parse in later:
        for (place, negated), items in _groups(parse, matcher).items():
            for (my_place, my_negated), my_items in mine.items():
                clash = (place != my_place and not negated and not my_negated) or (
                    place == my_place and negated != my_negated)
                if clash and any(_same_item(x, y, sim, th, lexicon)
                                 for x in my_items for y in items):
                    return True
    return False


def _same_item(a: Item, b: Item, sim: Similarity, th: Thresholds, lexicon: Lexicon) -> bool:
    """Return True when two items are one category and neither narrows the other.

    Narrowing is adding a modifier ("books", "old books"), whatever the head nouns.
    """
    narrower = a.mods < b.mods or b.mods < a.mods
    return item_match(a, b, sim, th, lexicon)[0] and (a.key == b.key or not narrower)


def holds(request: Request, accepted: Sequence[Request], sim: Similarity, th: Thresholds,
          lexicon: Lexicon, scene: Sequence[str] = ()) -> Optional[int]:
    """Return the latest accepted text relied on when the rules in force say it all, else None.

    Each of the request's items must be placed (or kept out) where the latest accepted text
    that speaks of it says, and the items must come from two texts or more: restating the
    rules in force drawn from several requests changes nothing. (A restatement of one text is
    `compare`'s to judge, and a part of one text stays a change, as with a single text.)
    """
    if not request.assignments or not accepted or any(not a.items for a in request.assignments):
        return None
    matcher = _matcher([request, *accepted], sim, th, lexicon, scene)
    history = [_groups(parse, matcher) for parse in accepted]
    used = set()
    for key, items in _groups(request, matcher).items():
        for item in items:
            said = _latest_word_on(item, history, sim, th, lexicon)
            if said is None or key not in said[1]:
                return None
            used.add(said[0])
    return max(used) if len(used) >= 2 else None


def _latest_word_on(item: Item, history: Sequence[Dict[Tuple[Key, bool], List[Item]]],
                    sim: Similarity, th: Thresholds, lexicon: Lexicon
                    ) -> Optional[Tuple[int, List[Tuple[Key, bool]]]]:
    """Return (index, places) of the latest text naming `item` (None: no text names it)."""
    for index in range(len(history) - 1, -1, -1):
        keys = [key for key, items in history[index].items()
                if any(_same_item(item, other, sim, th, lexicon) for other in items)]
        if keys:
            return index, keys
    return None
