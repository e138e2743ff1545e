"""One reading of a request, shared by every consumer: `parse(text, receptacles, objects)`.

The speech and chat front end (`normalize`) turns the text into the plain request it makes;
the reader (`clauses.read_preference`) turns that into typed clauses grounded to the scene's
receptacles: the objects with their modifiers, negation, the receptacle and its spatial
relation, the scope ("other", "everything else", "non-X"), named examples and references back
("where the plates go"). The gate reads an accepted request once with it, carries the result
as `PreferenceRule`s on /preference, and the offline planner plans from those rules.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
import functools
from typing import List, Sequence, Tuple

from planner_pkg.core.language.clauses import Reading, Rule, read_preference
from planner_pkg.core.language.normalize import Rewrite, normalize, rewrite_kinds
from planner_pkg.core.language.places import named_places
from planner_pkg.core.types import PreferenceRule

__all__ = ['parse', 'ParsedRequest', 'preference_rules', 'reading_of']


@dataclass(frozen=True)
class ParsedRequest:
    """A request as read: its plain form, what the front end rewrote, and its clauses."""

    text: str
    plain: str
    rewrites: Tuple[Rewrite, ...]
    clauses: Tuple[Rule, ...]
    swap: bool = False
    swap_receptacles: Tuple[str, ...] = ()
    swap_items: Tuple[str, ...] = ()
    # things named after the last place: (things, their part's words, maybe chit-chat)
    loose: Tuple[Tuple[str, str, bool], ...] = ()
    contrasts: Tuple[Rule, ...] = ()   # "..., not on the bench" (`Reading.contrasts`)

    @property
    def kinds(self) -> List[str]:
        """Return the kinds of rewrite the front end applied, each once, in order."""
        return rewrite_kinds(self.rewrites)

    def reading(self, source: int = 0) -> Reading:
        """Return the clauses as a fresh `Reading` (its rules may be changed by the caller)."""
        rules = [replace(r, parts=list(r.parts), examples=list(r.examples), source=source)
                 for r in self.clauses]
        return Reading(rules, self.swap, list(self.swap_receptacles), list(self.swap_items))


def parse(text: str, receptacles: Sequence[str] = (), objects: Sequence[str] = (),
          unlisted: bool = False) -> ParsedRequest:
    """Return what `text` asks, grounded to the scene's `receptacles` (and its `objects`).

    With `unlisted`, a place the text names that is none of `receptacles` is a clause's
    receptacle too, as written (`places.named_places`): the gate judges such places, the
    planner plans only to the scene's.
    """
    return _parse(text or '', tuple(receptacles), tuple(objects), unlisted)


@functools.lru_cache(maxsize=2048)
def _parse(text: str, receptacles: Tuple[str, ...], objects: Tuple[str, ...],
           unlisted: bool) -> ParsedRequest:
    plain = normalize(text, receptacles, objects)
    names = receptacles
    if unlisted:
        names += tuple(p for p in named_places(plain.text) if p not in receptacles)
    reading = read_preference(plain.text, names)
    return ParsedRequest(text, plain.text, tuple(plain.rewrites), tuple(reading.rules),
                         reading.swap, tuple(reading.swap_receptacles),
                         tuple(reading.swap_items), tuple(reading.loose),
                         tuple(reading.contrasts))


def preference_rules(parsed: ParsedRequest, revision: int) -> List[PreferenceRule]:
    """Return the clauses of one accepted text as `PreferenceRule`s of `revision`."""
    rules = [PreferenceRule(revision=revision, text=parsed.text, span=r.span,
                            items=tuple(r.phrases), receptacle=r.receptacle,
                            relation=r.relation, negated=r.negative, scope=r.kind,
                            category=r.category, examples=tuple(r.examples), like=r.like)
             for r in parsed.clauses]
    if parsed.swap:
        pair = tuple(dict.fromkeys(parsed.swap_receptacles))
        rules.append(PreferenceRule(revision=revision, text=parsed.text, span=parsed.plain,
                                    items=parsed.swap_items, receptacle='', scope='swap',
                                    category=' and '.join(parsed.swap_items),
                                    receptacles=pair))
    return rules


def reading_of(rules: Sequence[PreferenceRule], source: int = 0) -> Reading:
    """Return the `Reading` that one text's `PreferenceRule`s carry (the inverse of the above)."""
    clauses = [Rule(r.category, r.receptacle, list(r.items), r.scope, r.negated,
                    list(r.examples), source, r.like, r.relation, r.span)
               for r in rules if r.scope != 'swap']
    swaps = [r for r in rules if r.scope == 'swap']
    return Reading(clauses, bool(swaps), [x for r in swaps for x in r.receptacles],
                   [x for r in swaps for x in r.items])
