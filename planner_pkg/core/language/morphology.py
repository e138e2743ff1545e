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
from typing import Any, FrozenSet, Mapping, NamedTuple, Optional, Tuple

from planner_pkg.core.language.lexicon import lexicon_data
from planner_pkg.core.language.nlp import pipeline

__all__ = ['base_form', 'noun_lemma']

_PLURAL_ENDS = ('ss', 'us', 'is')


class _Tables(NamedTuple):
    """spaCy's lemmatiser tables and the lexicon's corrections to them."""

    rules: Mapping[str, Any]          # part of speech -> [(suffix, replacement), ...]
    exceptions: Mapping[str, Any]     # part of speech -> {word: [lemma, ...]}
    nouns: FrozenSet[str]             # known noun lemmas
    adjectives: FrozenSet[str]        # known adjective lemmas
    irregular: Mapping[str, str]      # lexicon: plural -> singular
    invariant: FrozenSet[str]         # lexicon: nouns that stay as they are
    gradable: FrozenSet[str]          # lexicon: adjectives whose comparatives fold anyway


@functools.lru_cache(maxsize=1)
def _tables() -> _Tables:
    lookups = pipeline().get_pipe('lemmatizer').lookups
    index = lookups.get_table('lemma_index')
    data = lexicon_data()
    return _Tables(
        rules=lookups.get_table('lemma_rules'), exceptions=lookups.get_table('lemma_exc'),
        nouns=frozenset(index['noun']), adjectives=frozenset(index['adj']),
        irregular={str(k): str(v) for k, v in (data.get('irregular_plurals') or {}).items()},
        invariant=frozenset(str(w) for w in data.get('invariant_nouns') or ()),
        gradable=frozenset(str(w) for w in data.get('gradable_adjectives') or ()))


def _exception(word: str, pos: str) -> Optional[str]:
    """Return the lemma spaCy's exception table gives `word`, if it is a plain word."""
    found = _tables().exceptions[pos].get(word)
    lemma = found[0] if found else None
    return lemma if lemma and lemma != word and lemma.isalpha() else None


def _by_rules(word: str, pos: str, index: FrozenSet[str]) -> Optional[Tuple[str, bool]]:
    """Return (the first rule form, whether it is a known word), or None when no rule fits."""
    forms = [word[:len(word) - len(old)] + new for old, new in _tables().rules[pos]
             if word.endswith(old) and len(word) > len(old)]
    if not forms:
        return None
    known = [f for f in forms if f in index]
    return (known[0], True) if known else (forms[0], False)


@functools.lru_cache(maxsize=65536)
def noun_lemma(word: str) -> str:
    """Return the singular of an English noun (the word itself when it is not a plural)."""
    tables = _tables()
    if word in tables.irregular:
        return tables.irregular[word]
    if word in tables.invariant or len(word) <= 3 or not word.endswith('s') \
            or word.endswith(_PLURAL_ENDS):
        return word
    exception = _exception(word, 'noun')
    if exception:
        return exception
    found = _by_rules(word, 'noun', tables.nouns)
    return found[0] if found else word


@functools.lru_cache(maxsize=65536)
def base_form(word: str) -> str:
    """Return `noun_lemma(word)`, or the base of a comparative adjective ("heavier" -> "heavy")."""
    if word.endswith(('er', 'est')) and len(word) > 4:
        exception = _exception(word, 'adj')
        if exception:
            return exception
        tables = _tables()
        found = _by_rules(word, 'adj', tables.adjectives)
        if found and found[1] and (word not in tables.nouns or found[0] in tables.gradable):
            return found[0]   # "heavier", "lighter"; not "dresser", "folder"
    return noun_lemma(word)
