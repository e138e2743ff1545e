"""Parse a tidying request into (category -> receptacle) assignments, with negations.

The parser is a small rule-based reader of household instructions, not a general grammar:
clauses are split at punctuation and conjunctions, receptacles are found after location
prepositions (or as known receptacle nouns), and the words before (or after, in "the desk is
where the books go") a receptacle name the category placed there. Clauses without a receptacle
carry their items forward ("the phone and the charger on the desk"); clauses without items
inherit the previous ones ("..., not on the chair").
"""


from __future__ import annotations

from dataclasses import dataclass, field, replace
import functools
from typing import FrozenSet, List, Optional, Sequence, Tuple

from planner_pkg.core.types import UPDATE_SEPARATOR
from planner_pkg.gate.items import Item, make_item, resolve_ones
from planner_pkg.gate.mentions import Mention, find_mentions, resolve_receptacle
from planner_pkg.gate.text import Lexicon, load_lexicon, stem_phrase, tokens
from planner_pkg.gate.words import (
    ASIDE_CUES,
    CLAUSE_PUNCT,
    CLAUSE_WORDS,
    DISCOURSE,
    DISMISSIVE,
    FILLER,
    LEADING_VERBS,
    NEG_WORDS,
    PRONOUNS,
    RELATIVE,
)


@dataclass(frozen=True)
class Assignment:
    """One rule of a request: `items` go (or, when `negated`, do not go) in `receptacle`."""

    items: Tuple[Item, ...]
    receptacle: Tuple[str, ...]
    negated: bool = False
    relation: str = 'at'   # 'at' (in/on/at), 'under', 'near', 'behind', 'front', 'above'

    @property
    def receptacle_text(self) -> str:
        """Return the receptacle phrase as written (determiners dropped)."""
        return ' '.join(self.receptacle)


@dataclass(frozen=True)
class Request:
    """A parsed request: its assignments, and item words no receptacle claimed."""

    assignments: Tuple[Assignment, ...]
    loose: Tuple[Item, ...] = ()

    @property
    def parsed(self) -> bool:
        """Return True when at least one assignment was found."""
        return bool(self.assignments)


def _split_clauses(toks: Sequence[str]) -> List[List[str]]:
    clauses: List[List[str]] = [[]]
    for tok in toks:
        if tok in CLAUSE_PUNCT or tok in CLAUSE_WORDS:
            if clauses[-1]:
                clauses.append([])
        else:
            clauses[-1].append(tok)
    return [c for c in clauses if c and not _discourse_only(c)]


def _discourse_only(clause: Sequence[str]) -> bool:
    """Return True for a clause of discourse words and filler ("honestly, whatever")."""
    if not any(t in DISCOURSE or t in DISMISSIVE for t in clause):
        return False
    return all(t in DISCOURSE or t in DISMISSIVE or t in FILLER and t not in NEG_WORDS
               and t not in PRONOUNS for t in clause)


def _drop_leading_verb(clause: List[str]) -> List[str]:
    """Drop an imperative verb that is also a noun ("pop the mugs ...", "shelve the books")."""
    for i, tok in enumerate(clause):
        if tok in FILLER and tok not in LEADING_VERBS:
            continue
        if tok in LEADING_VERBS and i + 1 < len(clause):
            return clause[:i] + clause[i + 1:]
        return clause
    return clause


@dataclass
class _Reader:
    """What reading the clauses of a request in order carries from one clause to the next."""

    lexicon: Lexicon
    known: FrozenSet[Tuple[str, ...]] = frozenset()   # the scene's stemmed names
    assignments: List[Assignment] = field(default_factory=list)
    pending: List[Item] = field(default_factory=list)    # items waiting for a receptacle
    last_items: Optional[List[Item]] = None
    last_receptacle: Optional[Tuple[str, ...]] = None
    waiting: List[int] = field(default_factory=list)     # assignments waiting for items

    def fill_waiting(self, items: Tuple[Item, ...]) -> None:
        """Give `items` to the assignments that named a receptacle but no items."""
        for index in self.waiting:
            a = self.assignments[index]
            self.assignments[index] = Assignment(items, a.receptacle, a.negated, a.relation)

    def item_clause(self, clause: List[str]) -> None:
        """Read a clause that names no receptacle: items for a receptacle before or after."""
        item = make_item(clause, self.lexicon)
        assignments, last_items = self.assignments, self.last_items
        # "..., not there": a negated pointer back at the last receptacle.
        if item is None and assignments and last_items and set(clause) & NEG_WORDS \
                and set(clause) & {'there', 'here'}:
            assignments.append(Assignment(tuple(last_items), assignments[-1].receptacle,
                                          True, assignments[-1].relation))
            return
        if item is not None and self.waiting:
            self.fill_waiting((item,))
            self.waiting, self.last_items = [], [item]
        elif item is not None:
            relative = any(w in RELATIVE and i and clause[i - 1] not in FILLER
                           for i, w in enumerate(clause))
            aside = bool(set(clause) & ASIDE_CUES) and not relative
            self.pending.append(replace(item, aside=aside))

    def mention_clause(self, clause: List[str], mentions: Sequence[Mention],
                       forward: bool) -> None:
        """Read a clause with receptacles: each takes the items before it (or inherits some).

        `forward` says the next clause is items only, which a last bare receptacle awaits.
        """
        lexicon = self.lexicon
        trailing = make_item(clause[mentions[-1].end:], lexicon)
        previous_end = 0
        for index, mention in enumerate(mentions):
            before = clause[previous_end:mention.start]
            negated = mention.negated or any(t in NEG_WORDS for t in before)
            item = make_item(before, lexicon)
            items = [item] if item is not None else []
            if not items and index == 0 and trailing is not None and len(mentions) == 1:
                items, trailing = [trailing], None
            if self.pending:
                items, self.pending = self.pending + items, []
            if not items and self.last_items and not (forward and index == len(mentions) - 1):
                items = list(self.last_items)
            items = resolve_ones(items, self.last_items, lexicon)
            receptacle = resolve_receptacle(mention.words, self.last_receptacle, self.known)
            if not items:
                self.waiting.append(len(self.assignments))
            self.assignments.append(Assignment(tuple(items), receptacle, negated,
                                               mention.relation))
            self.last_items = items or self.last_items
            self.last_receptacle = receptacle
            previous_end = mention.end

    def request(self) -> Request:
        """Return the request read, giving items still pending to a receptacle left waiting."""
        pending, assignments = self.pending, self.assignments
        if pending and self.waiting:
            self.fill_waiting(tuple(pending))
            pending = []
        elif pending and assignments:
            last = assignments[-1]
            assignments[-1] = Assignment(last.items + tuple(pending), last.receptacle,
                                         last.negated, last.relation)
            pending = []
        return Request(tuple(assignments), tuple(pending))


@functools.lru_cache(maxsize=4096)
def _parse_cached(text: str, known: FrozenSet[Tuple[str, ...]], lexicon: Lexicon) -> Request:
    toks = tokens(text.replace(UPDATE_SEPARATOR.strip(), '.'))
    clauses = [_drop_leading_verb(c) for c in _split_clauses(toks)]
    found = [find_mentions(clause, known, lexicon) for clause in clauses]
    reader = _Reader(lexicon, known)
    for k, (clause, mentions) in enumerate(zip(clauses, found)):
        if not mentions:
            reader.item_clause(clause)
            continue
        # "On the hook, the robe": a receptacle-only clause takes the item-only clause after it.
        forward = k + 1 < len(clauses) and not found[k + 1] and \
            make_item(clauses[k + 1], lexicon) is not None
        reader.mention_clause(clause, mentions, forward)
    return reader.request()


def parse_request(text: str, receptacles: Sequence[str] = (),
                  lexicon: Optional[Lexicon] = None) -> Request:
    """Parse `text` into assignments; `receptacles` are names known to be receptacles."""
    lexicon = lexicon or load_lexicon()
    known = frozenset(p for p in (stem_phrase(r) for r in receptacles) if p)
    return _parse_cached(text, known, lexicon)
