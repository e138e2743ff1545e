"""Lemmas of single words, from spaCy's English lemmatiser tables, shared by every reader.

`noun_lemma` folds a plural to its singular ("movies" -> "movie", "gloves" -> "glove",
"shelves" -> "shelf"); `base_form` also folds a comparative or superlative of an adjective to
its base ("bigger" -> "big"). Both use the rule lemmatiser of `en_core_web_sm` (its suffix
rules, checked against its word index) on the word alone, so they are fast and cached. What
those tables get wrong for household English (irregular plurals, nouns that only look
plural, comparatives that are also nouns) is data in the lexicon (`irregular_plurals`,
`invariant_nouns`, `gradable_adjectives`).
"""

from __future__ import annotations

import functools
from typing import Any, FrozenSet, Mapping, Optional, Tuple

from planner_pkg.core.language.lexicon import lexicon_data
from planner_pkg.core.language.nlp import pipeline

__all__ = ['base_form', 'noun_lemma']

_PLURAL_ENDS = ('ss', 'us', 'is')


@functools.lru_cache(maxsize=1)
def _tables() -> Tuple[Mapping[str, Any], FrozenSet[str], FrozenSet[str], Mapping[str, Any]]:
    lookups = pipeline().get_pipe('lemmatizer').lookups
    index = lookups.get_table('lemma_index')
    return (lookups.get_table('lemma_rules'), frozenset(index['noun']), frozenset(index['adj']),
            lookups.get_table('lemma_exc'))


def _exception(word: str, pos: str) -> Optional[str]:
    """Return the lemma spaCy's exception table gives `word`, if it is a plain word."""
    found = _tables()[3][pos].get(word)
    lemma = found[0] if found else None
    return lemma if lemma and lemma != word and lemma.isalpha() else None


@functools.lru_cache(maxsize=1)
def _lists() -> Tuple[Mapping[str, str], FrozenSet[str], FrozenSet[str]]:
    data = lexicon_data()
    return ({str(k): str(v) for k, v in (data.get('irregular_plurals') or {}).items()},
            frozenset(str(w) for w in data.get('invariant_nouns') or ()),
            frozenset(str(w) for w in data.get('gradable_adjectives') or ()))


def _by_rules(word: str, pos: str, index: FrozenSet[str]) -> Optional[Tuple[str, bool]]:
    """Return (the first rule form, whether it is a known word), or None when no rule fits."""
    rules, _, _, _ = _tables()
    forms = [word[:len(word) - len(old)] + new for old, new in rules[pos]
             if word.endswith(old) and len(word) > len(old)]
    if not forms:
        return None
    known = [f for f in forms if f in index]
    return (known[0], True) if known else (forms[0], False)


@functools.lru_cache(maxsize=65536)
def noun_lemma(word: str) -> str:
    """Return the singular of an English noun (the word itself when it is not a plural)."""
    irregular, invariant, _ = _lists()
    if word in irregular:
        return irregular[word]
    if word in invariant or len(word) <= 3 or not word.endswith('s') \
            or word.endswith(_PLURAL_ENDS):
        return word
    exception = _exception(word, 'noun')
    if exception:
        return exception
    found = _by_rules(word, 'noun', _tables()[1])
    return found[0] if found else word


@functools.lru_cache(maxsize=65536)
def base_form(word: str) -> str:
    """Return `noun_lemma(word)`, or the base of a comparative adjective ("heavier" -> "heavy")."""
    if word.endswith(('er', 'est')) and len(word) > 4:
        exception = _exception(word, 'adj')
        if exception:
            return exception
        _, nouns, adjectives, _ = _tables()
        found = _by_rules(word, 'adj', adjectives)
        if found and found[1] and (word not in nouns or found[0] in _lists()[2]):
            return found[0]   # "heavier", "lighter"; not "dresser", "folder"
    return noun_lemma(word)
