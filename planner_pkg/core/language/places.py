"""The places a text names, whether or not the scene has them, from spaCy's parse.

The reader grounds receptacle mentions to the names it is given. The planner gives the
scene's receptacles: a place the scene lacks cannot be planned to. The gate must judge such
places too ("put the books in the armoire" when there is no armoire is refused; two requests
that name the same unlisted place agree), so it also gives the places the text names: each
noun phrase that is the object of a target, locating or negative preposition ("in the left
cupboard", "out of the pantry"), and each receptacle noun of the lexicon ("the desk is where
the books go"). A phrase is its noun with the modifiers right before it (adjectives,
compounds, numbers, possessives) and a number right after it ("bin 2"); determiners go.
"""

from __future__ import annotations

import functools
from typing import Any, List, Tuple

from planner_pkg.core.language.lexicon import lexicon_data
from planner_pkg.core.language.nlp import parse
from planner_pkg.core.language.words import (
    DETERMINERS,
    LOCATOR_PREPS,
    PRO_FORMS,
    RELATIONS,
    TARGET_PREPS,
    negative_prep_at,
)

__all__ = ['named_places']

# "of" and "from" mostly join things ("the spools of spare line"): after them only a
# receptacle noun names a place ("the back of the cupboard").
_PREPOSITIONS = (TARGET_PREPS | LOCATOR_PREPS | set(RELATIONS)) - {'of', 'from'}
_MODIFIERS = frozenset({'amod', 'compound', 'nmod', 'nummod', 'poss'})
_NOMINAL = frozenset({'NOUN', 'PROPN', 'NUM', 'ADJ'})


@functools.lru_cache(maxsize=1)
def _receptacle_nouns() -> frozenset:
    return frozenset(lexicon_data()['receptacle_nouns'])


def _phrase(token: Any) -> str:
    """Return the noun phrase of `token`: the modifiers right before it, a number after it."""
    words = [token]
    while True:
        first = words[0]
        before = [c for w in words for c in w.lefts
                  if c.dep_ in _MODIFIERS and c.i == first.i - 1]
        if not before:
            break
        words.insert(0, before[0])
    after = [c for c in token.rights if c.dep_ == 'nummod' and c.i == token.i + 1]
    # A receptacle noun right after is the phrase's head, whatever its tag ("the trash can").
    doc, end = token.doc, token.i + 1
    while not after and end < len(doc) and doc[end].lower_ in _receptacle_nouns():
        after.append(doc[end])
        end += 1
    return ' '.join(w.lower_ for w in words + after if w.lower_ not in DETERMINERS)


def _pro_form_place(token: Any, previous: str) -> str:
    """Return "the top one" after "the bottom shelf" as "top shelf" ('' when it is not one)."""
    if not previous or token.dep_ != 'pobj':
        return ''
    modifiers = _phrase(token).split()[:-1]
    return ' '.join(modifiers + previous.split()[-1:]) if modifiers else ''


@functools.lru_cache(maxsize=2048)
def named_places(text: str) -> Tuple[str, ...]:
    """Return the places `text` names, in text order, each once."""
    nouns = _receptacle_nouns()
    doc = parse(text)
    lowers = [t.lower_ for t in doc]
    out: List[str] = []
    for token in doc:
        word = token.lower_
        if word in PRO_FORMS:
            phrase = _pro_form_place(token, out[-1] if out else '')
            if phrase and phrase not in out:
                out.append(phrase)
            continue
        if word in DETERMINERS:
            continue
        receptacle = token.pos_ in ('NOUN', 'PROPN') and (
            word in nouns or token.lemma_.lower() in nouns)   # not "whenever you can"
        head = token.head
        placed = token.pos_ in _NOMINAL and token.dep_ == 'pobj' and (
            head.lower_ in _PREPOSITIONS or negative_prep_at(lowers, head.i) > 0)
        if receptacle or placed:
            phrase = _phrase(token)
            if phrase and phrase not in out:
                out.append(phrase)
    return tuple(out)
