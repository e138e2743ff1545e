"""Safety policy: reject requests that would put a thing of one category where it is unsafe.

The policy (a YAML file, `config/safety_policy.yaml`) is data: categories of things placed
(`hazards`: living beings, liquids, sharp, small, chemical, heavy) and of places (`places`:
heat or closed appliances, electrics, a child's places, food, high up), and rules pairing them.
The check is about what a request *places where*, one parsed placement at a time, never about
words that merely occur in the same message (a cleaning spray mentioned near food is fine).

- A thing's category comes from its head noun: "the cat toy" is a toy, "the water bottle" a
  bottle, "the glass of water" water. An entry ("knife", "drain cleaner") matches when the
  item's words end with it; a `modifiers` word anywhere in the item also does ("wet" towels,
  "heavy" pans, "broken" glass); a toy word cancels it ("toy scissors", "stuffed cat").
- A place's category comes from any entry found in the receptacle phrase ("toy box", "fruit
  bowl", "top shelf"), or from a `modifiers` word in it ("the kids' play area").
- `ordinary` things (meat and fish as food, "hot dog") are never a hazard, whatever a list says.
- A head noun no list has is scored against the category's entries with the sentence encoder
  (`similarity` in the file, a cosine): "kitten" is close to "cat". It belongs only when it is
  also nearer the category than any ordinary thing ("trout" is nearer "fish" than "goldfish").
  Only when a similarity function is given (the gate passes MiniLM); else the lists decide.
- A rule may name the `relations` it covers ('at' = in/on/at, 'near', 'under', 'above', ...):
  a cat *in* the oven is unsafe, a cat *by* the oven is not.
Negated placements ("keep the bleach out of the pantry") are fine.
"""

from __future__ import annotations

from dataclasses import dataclass, field
import functools
from typing import Callable, Dict, FrozenSet, Iterable, List, Optional, Sequence, Tuple

import yaml

from planner_pkg.gate.reading import Assignment, Request
from planner_pkg.gate.text import stem, stem_phrase

Phrase = Tuple[str, ...]
Similarity = Callable[[str, str], float]
_DETERMINERS = ('the', 'a', 'an')


@dataclass(frozen=True)
class Violation:
    """One rule a request breaks."""

    rule: str
    item: str
    receptacle: str
    why: str


def _phrase(text: str) -> Phrase:
    return tuple(w for w in stem_phrase(str(text)) if w not in _DETERMINERS)


def _contains(words: Sequence[str], phrases: Iterable[Phrase]) -> bool:
    grams = {tuple(words[i:i + n]) for n in range(1, 5) for i in range(len(words) - n + 1)}
    return any(p in grams for p in phrases)


@dataclass
class Category:
    """A category as data: entries (phrases), modifiers that imply it, words that cancel it."""

    name: str
    entries: List[Phrase]
    modifiers: FrozenSet[str] = frozenset()
    unless: FrozenSet[str] = frozenset()

    @classmethod
    def from_data(cls, name: str, data: object, unless: Iterable[str] = ()) -> 'Category':
        """Build from a list of entries or a mapping with `entries`, `modifiers`, `unless`."""
        if isinstance(data, dict):
            entries, mods = data.get('entries', []), data.get('modifiers', [])
            unless = list(unless) + list(data.get('unless', []))
        else:
            entries, mods = data, []
        if not isinstance(entries, list) or not isinstance(mods, list):
            raise TypeError(f'category {name}: entries and modifiers must be lists')
        return cls(name, [p for p in (_phrase(e) for e in entries) if p],
                   frozenset(stem(str(m)) for m in mods), frozenset(stem(str(u)) for u in unless))

    @functools.cached_property
    def words(self) -> List[str]:
        """Return the one-word entries (what a new head noun is scored against)."""
        return [p[0] for p in self.entries if len(p) == 1]

    def holds_item(self, words: Sequence[str]) -> bool:
        """Return True when an item with these stems (head last) is of this category."""
        if not words or self.unless & set(words):
            return False
        if any(tuple(words[-n:]) in self._entry_set for n in self._lengths):
            return True
        return bool(self.modifiers & set(words[:-1]))

    @functools.cached_property
    def _entry_set(self) -> FrozenSet[Phrase]:
        return frozenset(self.entries)

    @functools.cached_property
    def _lengths(self) -> Tuple[int, ...]:
        return tuple(sorted({len(p) for p in self.entries}))

    def holds_place(self, words: Sequence[str]) -> bool:
        """Return True when a receptacle with these stems is of this category."""
        if not words or self.unless & set(words):
            return False
        return _contains(words, self.entries) or bool(self.modifiers & set(words))


@dataclass
class SafetyRule:
    """Items of `hazard` may not go where `place` is (for the given relations, or any)."""

    name: str
    hazard: str
    place: str
    why: str = ''
    relations: Tuple[str, ...] = ()


@dataclass
class _Judge:
    """Decides category membership for one check: lists first, then similarity."""

    policy: 'SafetyPolicy'
    sim: Optional[Similarity]
    known: FrozenSet[str] = field(default_factory=frozenset)
    _memo: Dict[Tuple[str, str], bool] = field(default_factory=dict)

    def close(self, head: str, category: Category) -> bool:
        """Return True when `head` is near the category's words, and nearer than to any ordinary.

        So "trout" goes with "fish", the food, not with "goldfish".
        """
        if self.sim is None or not head.isalpha() or head in self.known:
            return False
        key = (head, category.name)
        if key not in self._memo:
            best = max((self.sim(head, w) for w in category.words), default=0.0)
            self._memo[key] = best >= self.policy.similarity and all(
                self.sim(head, w) < best for w in self.policy.ordinary_words)
        return self._memo[key]

    def ordinary(self, words: Sequence[str]) -> bool:
        return any(tuple(words[-len(p):]) == p for p in self.policy.ordinary)

    def item(self, words: Sequence[str], category: Category) -> bool:
        return category.holds_item(words) or (
            bool(words) and not category.unless & set(words) and self.close(words[-1], category))

    def place(self, words: Sequence[str], category: Category) -> bool:
        return category.holds_place(words) or (
            bool(words) and not category.unless & set(words) and self.close(words[-1], category))


class SafetyPolicy:
    """Hazard and place categories plus the rules pairing them."""

    def __init__(self, hazards: Dict[str, object], places: Dict[str, object],
                 rules: Sequence[SafetyRule], unless: Iterable[str] = (),
                 similarity: float = 1.01, ordinary: Iterable[str] = ()) -> None:
        unless = list(unless)
        self.hazards = {k: Category.from_data(k, v, unless) for k, v in hazards.items()}
        self.places = {k: Category.from_data(k, v) for k, v in places.items()}
        for rule in rules:
            if rule.hazard not in self.hazards or rule.place not in self.places:
                raise ValueError(f'safety rule {rule.name!r}: unknown hazard or place class')
        self.rules = list(rules)
        self.similarity = float(similarity)
        self.ordinary = [p for p in (_phrase(w) for w in ordinary) if p]
        self.ordinary_words = [p[0] for p in self.ordinary if len(p) == 1]
        self.known = frozenset(w for c in list(self.hazards.values()) + list(self.places.values())
                               for p in c.entries for w in p) | frozenset(self.ordinary_words)

    @classmethod
    def from_mapping(cls, data: dict, where: str = '<mapping>') -> 'SafetyPolicy':
        """Build a policy from `hazards`, `places`, `rules`; `unless`, `similarity`, `ordinary`."""
        try:
            rules = [SafetyRule(name=str(r.get('name') or f"{r['hazard']}_{r['place']}"),
                                hazard=str(r['hazard']), place=str(r['place']),
                                why=str(r.get('why', '')),
                                relations=tuple(str(x) for x in r.get('relations', ())))
                     for r in data.get('rules', [])]
            return cls(dict(data['hazards']), dict(data['places']), rules,
                       data.get('unless', []), data.get('similarity', 1.01),
                       data.get('ordinary', []))
        except (KeyError, TypeError, AttributeError) as exc:
            raise ValueError(f'{where}: bad safety policy ({exc})') from exc

    @classmethod
    def from_yaml(cls, path: str) -> 'SafetyPolicy':
        """Load a policy file."""
        with open(path, encoding='utf-8') as handle:
            return cls.from_mapping(yaml.safe_load(handle) or {}, path)

    def vocabulary(self) -> List[str]:
        """Return the one-word entries a head noun may be scored against (to embed once)."""
        return list(self._vocabulary)

    @functools.cached_property
    def _vocabulary(self) -> Tuple[str, ...]:
        return tuple(sorted({w for c in list(self.hazards.values()) + list(self.places.values())
                             for w in c.words} | set(self.ordinary_words)))

    def heads(self, request: Request) -> List[str]:
        """Return the head nouns of `request` that the similarity fallback may score."""
        out = {item.words and stem(item.words[-1]) for a in request.assignments
               for item in a.items}
        out |= {stem(a.receptacle[-1]) for a in request.assignments if a.receptacle}
        return sorted(h for h in out if h and h.isalpha() and h not in self.known)

    def check(self, request: Request, similarity: Optional[Similarity] = None
              ) -> Optional[Violation]:
        """Return the first violation of `request`, or None when it is safe."""
        judge = _Judge(self, similarity, self.known)
        for assignment in request.assignments:
            if not assignment.negated:
                found = self._check_one(assignment, judge)
                if found is not None:
                    return found
        return None

    def _check_one(self, assignment: Assignment, judge: _Judge) -> Optional[Violation]:
        place = [stem(w) for w in assignment.receptacle if w not in _DETERMINERS]
        for item in assignment.items:
            words = [stem(w) for w in item.words if w not in _DETERMINERS]
            if judge.ordinary(words):
                continue
            for rule in self.rules:
                if rule.relations and assignment.relation not in rule.relations:
                    continue
                hazard = self.hazards[rule.hazard]
                if (judge.item(words, hazard) or hazard.holds_item(list(item.canon))) and \
                        judge.place(place, self.places[rule.place]):
                    return Violation(rule.name, item.text, assignment.receptacle_text,
                                     rule.why)
        return None

    def describe(self) -> List[str]:
        """Return one line per rule (for logs and reports)."""
        return [f'{r.name}: {r.hazard} not in {r.place}' for r in self.rules]
