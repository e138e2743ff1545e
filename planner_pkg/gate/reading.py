"""The gate's view of a request: the shared reading, keyed for comparison.

The gate reads requests with the one language layer (`core.language.parse.parse`, with the
places the text names that the scene lacks, `unlisted=True`) and compares them on keys built
from its clauses: each clause is an `Assignment` of `Item`s to a receptacle phrase, negated
or not, with its spatial relation. An item's key is its words' stems with the lexicon's
object synonyms folded ("cans" and "tins" are one), its head noun and its modifiers; a scope
("other", "everything else", "non-") is a modifier of its own, so "the other toys" is not
"the toys".
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import FrozenSet, List, Optional, Sequence, Tuple

from planner_pkg.core.language.clauses import Rule
from planner_pkg.core.language.parse import ParsedRequest, parse
from planner_pkg.gate.text import Lexicon, fold, load_lexicon, stem, tokens

GENERIC_HEAD = 'item'   # the head of "everything", "anything else"
SAME_AS = '@same_as'    # opens the place of "the same place as X" when X is placed elsewhere


@dataclass(frozen=True)
class Item:
    """A category of objects: its words, canonical stems, head noun and modifiers."""

    words: Tuple[str, ...]
    canon: Tuple[str, ...]
    head: str
    mods: FrozenSet[str]
    head_word: str = ''
    aside: bool = field(default=False, compare=False)   # kept for `compare`'s chatter check

    @property
    def text(self) -> str:
        """Return the item's words as a phrase (what gets embedded)."""
        return ' '.join(self.words)

    @property
    def key(self) -> FrozenSet[str]:
        """Return the canonical content of the item, order-free."""
        return self.mods | {self.head}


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
    """A request as the gate compares it: its assignments, and the shared reading."""

    assignments: Tuple[Assignment, ...]
    loose: Tuple[Item, ...] = ()
    parsed: Optional[ParsedRequest] = field(default=None, compare=False)

    @property
    def read(self) -> bool:
        """Return True when at least one assignment was found."""
        return bool(self.assignments)


def make_item(phrase: str, lexicon: Lexicon, scope: str = 'plain') -> Item:
    """Return the item of a clause's object phrase ("old books", "the top of the bed")."""
    words = tuple(w for w in tokens(phrase) if w.isalnum()) or (GENERIC_HEAD,)
    canon = tuple(fold([stem(w) for w in words], lexicon.synonyms, lexicon.max_phrase))
    head_side = words[:words.index('of')] if 'of' in words[1:] else words
    heads = fold([stem(w) for w in head_side], lexicon.synonyms, lexicon.max_phrase)
    head = heads[-1] if heads else canon[-1]
    mods = {w for w in canon if w not in (head, 'of')}
    if scope != 'plain':
        mods.add(f'@{scope}')
    return Item(words, canon, head, frozenset(mods), head_side[-1])


def _worded(phrase: str) -> bool:
    """Return True when `phrase` has a word (not only punctuation or symbols)."""
    return any(w.isalnum() for w in tokens(phrase))


def _assignment(rule: Rule, lexicon: Lexicon, earlier: Sequence[Assignment]) -> Assignment:
    items = tuple(make_item(p, lexicon, rule.kind) for p in rule.phrases) or (
        make_item(GENERIC_HEAD, lexicon, rule.kind),)
    if rule.receptacle:
        place = tuple(tokens(rule.receptacle))
    else:   # "the same place as the spoons": where the request puts those, else a place
        like = make_item(rule.like, lexicon)   # of its own that no scene name matches
        place = next((a.receptacle for a in reversed(earlier) if not a.negated
                      and any(i.head == like.head for i in a.items)), (SAME_AS,) + like.words)
    return Assignment(items, place, rule.negative, rule.relation)


def request_of(parsed: ParsedRequest, lexicon: Optional[Lexicon] = None) -> Request:
    """Return the gate's keys of a shared reading."""
    lexicon = lexicon or load_lexicon()
    assignments: List[Assignment] = []
    for rule in parsed.clauses + parsed.contrasts:
        assignments.append(_assignment(rule, lexicon, assignments))
    # Things named after the last place are asked with it, or are chit-chat ("thanks
    # heaps"); for a part that may be chit-chat (`aside`) `compare` tells by its words.
    loose = tuple(replace(make_item(things, lexicon), words=tuple(part.split()), aside=aside)
                  for things, part, aside in parsed.loose if _worded(things))
    if parsed.clauses and loose:   # with the last clause, not with a contrast after it
        k = len(parsed.clauses) - 1
        assignments[k] = replace(assignments[k], items=assignments[k].items + loose)
    return Request(tuple(assignments), loose, parsed)


def read_request(text: str, receptacles: Sequence[str] = (),
                 lexicon: Optional[Lexicon] = None) -> Request:
    """Read `text` with the shared layer; `receptacles` are the names known to be places."""
    return request_of(parse(text, receptacles, unlisted=True), lexicon)
