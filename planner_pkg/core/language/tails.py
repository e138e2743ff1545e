"""What a request says after its last place: things it names there, or "not there".

"Put the shoes on the rack, except the boots", "... in the beach bag! oh and bug spray too",
"... in the toy chest but only the wooden ones": the things after the last receptacle belong
to no clause, yet the request names them, so it asks for more than the same words without
them. They are `loose`: the gate counts them (as items that may be chit-chat), the planner
does not plan them. "Store the blankets in the ottoman? No, not there." takes the place back:
a negation with "there" and no things after the last place negates the clause before it.
"""

from __future__ import annotations

import functools
from typing import List, Sequence, Tuple

from planner_pkg.core.language.lexicon import lexicon_data
from planner_pkg.core.language.tags import Tags, content_only, tags_of
from planner_pkg.core.language.words import (
    LOCATOR_PREPS,
    NEGATIONS,
    PART_BREAK,
    PRO_FORMS,
    PRONOUNS,
    SENTENCE_END,
    TARGET_PREPS,
    content_words,
)

__all__ = ['tail']

_JOINS = frozenset({'and', 'but', 'or', 'plus', 'with', 'also'})
_THERE = frozenset({'there', 'here'})
_RELATIVE = frozenset({'where', 'which', 'that', 'who', 'whose'})
_PLACING = TARGET_PREPS | LOCATOR_PREPS
_CLAUSE = frozenset({'VERB', 'AUX'})
_FUNCTION = frozenset({'DET', 'CCONJ', 'ADP'})


# A noun names things (X: a word the parse does not have), and so does a pro-form with its
# modifier ("but only the wooden ones").
_NOMINAL = frozenset({'NOUN', 'PROPN', 'X'})


@functools.lru_cache(maxsize=1)
def _social() -> frozenset:
    return frozenset(lexicon_data()['social_words'])


def tail(tokens: Sequence[str], start: int, tags: Tags
         ) -> Tuple[List[Tuple[str, str, bool]], bool]:
    """Return (the things named from `start` on, whether it says "not there").

    Each thing comes with the words of its part as written ("oh and bug spray too") and
    whether the part may be chit-chat: a bare noun phrase ("the spools of spare line") names
    things; a part with a verb ("u r a lifesaver"), a social word ("thanks heaps") or no noun
    may not, and the gate judges it with its sentence encoder, on the part's words. A part
    that opens with a relative word or a preposition is about the place, not things ("the
    cabinet where the plates go", "the tin on the amp").
    """
    parts: List[List[str]] = [[]]
    for token in tokens[start:]:
        if token in PART_BREAK or token in SENTENCE_END or token in _JOINS:
            if parts[-1]:
                parts.append([])
        else:
            parts[-1].append(token)
    loose: List[Tuple[str, str, bool]] = []
    not_there = False
    for part in (p for p in parts if p):
        if set(part) & NEGATIONS and set(part) & _THERE:
            not_there = True
        if part[0] in _RELATIVE or part[0] in _PLACING:
            continue   # "where the plates go", "on the amp": about the place
        words = content_only(content_words(part), tags)
        pro_form = bool(set(words) & PRO_FORMS) and len(words) > 1
        words = [w for w in words if w not in PRONOUNS or pro_form]
        nouns = [w for w in words if tags_of(w, tags) & _NOMINAL]
        if pro_form or nouns:
            aside = not nouns or any(tags_of(w, tags) & _CLAUSE or w in _social() and not
                                     tags_of(w, tags) & _FUNCTION for w in part)
            loose.append((' '.join(words), ' '.join(part), aside))
    return loose, not_there and not loose
