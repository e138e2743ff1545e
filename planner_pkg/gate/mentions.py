"""Receptacle mentions of the gate's request parser.

A mention is the noun phrase after a location preposition ("in the top drawer", "out of the
sink"), with its negation and spatial relation; a clause with none names a receptacle by a
known receptacle noun alone ("the desk is where the books go").
"""

from __future__ import annotations

from dataclasses import dataclass
import functools
from typing import FrozenSet, List, Optional, Sequence, Tuple

from planner_pkg.gate.text import Lexicon, stem
from planner_pkg.gate.words import (
    CLAUSE_PUNCT,
    DETERMINERS,
    FRONT,
    MAX_NP,
    MULTI_PREPS,
    NEG_PREPS,
    NOT_PLACES,
    NP_STOP,
    PRO_FORMS,
    PRONOUNS,
    RELATIONS,
    SIDE_WORDS,
    SINGLE_PREPS,
    VERBS,
)


@dataclass
class Mention:
    """A receptacle phrase of a clause: its token span, words, negation and relation."""

    start: int
    end: int
    words: Tuple[str, ...]
    negated: bool
    relation: str = 'at'


def _match_prep(toks: Sequence[str], i: int) -> Tuple[str, ...]:
    for multi in MULTI_PREPS:
        if tuple(toks[i:i + len(multi)]) == multi:
            return multi
    return (toks[i],) if toks[i] in SINGLE_PREPS else ()


def _is_receptacle_like(words: Sequence[str], known: FrozenSet[Tuple[str, ...]],
                        lexicon: Lexicon) -> bool:
    stems = tuple(stem(w) for w in words)
    return bool(stems) and (stems[-1] in lexicon.receptacle_nouns or stems in known
                            or any(k[-1] == stems[-1] for k in known))


def _noun_phrase(toks: Sequence[str], j: int) -> Tuple[int, Tuple[str, ...]]:
    while j < len(toks) and toks[j] in DETERMINERS:
        j += 1
    words: List[str] = []
    while j < len(toks) and len(words) < MAX_NP:
        tok = toks[j]
        if tok == 'of' and words and j + 1 < len(toks) and toks[j + 1] not in NP_STOP:
            words.append(tok)
            j += 1
            while j < len(toks) and toks[j] in DETERMINERS:
                j += 1
            continue
        if tok == 'can' and words and (j + 1 >= len(toks) or toks[j + 1] not in VERBS):
            words.append(tok)
            j += 1
            continue
        if tok in CLAUSE_PUNCT or tok in NP_STOP or tok == 'of':
            break
        words.append(tok)
        j += 1
    return j, tuple(words)


def find_mentions(toks: Sequence[str], known: FrozenSet[Tuple[str, ...]],
                  lexicon: Lexicon) -> List[Mention]:
    """Return the receptacle mentions of a clause; `known` are the scene's stemmed names."""
    return _prep_mentions(toks, known, lexicon) or _noun_mentions(toks, known, lexicon)


def _prep_mentions(toks: Sequence[str], known: FrozenSet[Tuple[str, ...]],
                   lexicon: Lexicon) -> List[Mention]:
    """Return the noun phrases after location prepositions that name a place."""
    mentions: List[Mention] = []
    i = 0
    while i < len(toks):
        prep = _match_prep(toks, i)
        if not prep:
            i += 1
            continue
        j = i + len(prep)
        negated = prep in NEG_PREPS
        if negated and j < len(toks) and _match_prep(toks, j):
            j += len(_match_prep(toks, j))
        inner = _match_prep(toks, i + len(prep)) if negated and i + len(prep) < len(toks) else ()
        where = inner or prep
        relation = 'front' if where == FRONT else RELATIONS.get(where[0], 'at')
        end, words = _noun_phrase(toks, j)
        end, words = _scene_name(toks, j, known) or (end, words)
        if words and all(w in PRONOUNS for w in words):
            words = ()
        if prep[0] in ('except', 'to') and not _is_receptacle_like(words, known, lexicon):
            words = ()
        if prep[0] == 'by' and words and stem(words[-1]) in NOT_PLACES:
            words = ()
        if words:
            mentions.append(Mention(i, end, words, negated, relation))
            i = end
        else:
            i += len(prep)
    return mentions


def _scene_name(toks: Sequence[str], j: int, known: FrozenSet[Tuple[str, ...]]
                ) -> Optional[Tuple[int, Tuple[str, ...]]]:
    """Return (end, words) of the longest scene name of three or more words at `j`.

    Such a name may hold a preposition, where a noun phrase would stop: "the cupboard over
    the sink" is one receptacle when the scene has it, not a cupboard above a sink.
    """
    while j < len(toks) and toks[j] in DETERMINERS:
        j += 1
    size = _longest_name([stem(t) for t in toks[j:j + 8]], 0, known, shortest=3)
    return (j + size, tuple(toks[j:j + size])) if size else None


def _longest_name(stems: Sequence[str], i: int, known: FrozenSet[Tuple[str, ...]],
                  shortest: int = 1) -> int:
    """Return how many words the longest scene name at `stems[i:]` has (0: none there)."""
    return next((len(name) for name in _longest_first(known) if len(name) >= shortest
                 and tuple(stems[i:i + len(name)]) == name), 0)


@functools.lru_cache(maxsize=64)
def _longest_first(known: FrozenSet[Tuple[str, ...]]) -> Tuple[Tuple[str, ...], ...]:
    """Return the scene's stemmed names, longest first (a longer name wins its words)."""
    return tuple(sorted(known, key=len, reverse=True))


def _noun_mentions(toks: Sequence[str], known: FrozenSet[Tuple[str, ...]],
                   lexicon: Lexicon) -> List[Mention]:
    """Return the known receptacle names and receptacle nouns of a clause, with modifiers."""
    mentions: List[Mention] = []
    stems = [stem(t) for t in toks]
    i = 0
    while i < len(toks):
        hit = _longest_name(stems, i, known)
        if not hit and stems[i] in lexicon.receptacle_nouns:
            hit = 1
        if hit:
            start = i
            while start > 0 and toks[start - 1] not in NP_STOP and toks[start - 1].isalnum() \
                    and toks[start - 1] not in DETERMINERS and i - start < 2:
                start -= 1
            mentions.append(Mention(start, i + hit, tuple(toks[start:i + hit]), False))
            i += hit
        else:
            i += 1
    return mentions


def resolve_receptacle(words: Tuple[str, ...], previous: Optional[Tuple[str, ...]],
                       known: FrozenSet[Tuple[str, ...]] = frozenset()) -> Tuple[str, ...]:
    """Complete "the other one", "the left" with the previous receptacle's head noun.

    A scene's own name stays as it is ("bin one" is a bin, not "the one" before it).
    """
    if not previous or tuple(stem(w) for w in words) in known:
        return words
    if words[-1] in PRO_FORMS:
        return words[:-1] + previous[-1:]
    if all(w in SIDE_WORDS for w in words):
        return words + previous[-1:]
    return words
