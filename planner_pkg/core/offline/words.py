"""Tokens and word classes of the offline preference reader.

Tokenising, rough singulars, the closed word classes (prepositions, determiners, pronouns,
negations, ...) and the content words of a phrase; `mentions` and `clauses` read with them.
"""

from __future__ import annotations

import re
from typing import List, Sequence

from planner_pkg.core.language.lexicon import lexicon_data
from planner_pkg.core.language.morphology import noun_lemma
from planner_pkg.core.offline.vocabulary import load_vocabulary

_TOKEN = re.compile(r"[a-z0-9]+(?:['’\-][a-z0-9]+)*|[,;:.!?()]")
_ARROW = re.compile(r'\s*(?:-+>|=+>|→|⇒)\s*')
SENTENCE_END = {'.', '!', '?'}
PART_BREAK = {',', ';', ':', '(', ')'}
DISCOURSE_BREAK = {'so', 'but', 'then', 'while', 'because', 'since', 'though', 'although'}

TARGET_PREPS = frozenset(lexicon_data()['target_prepositions'])
LOCATOR_PREPS = {'of', 'in', 'on', 'inside', 'over', 'at', 'under', 'above', 'below', 'beside',
                 'by', 'near', 'within', 'underneath', 'beneath', 'atop', 'upon', 'from'}
DETERMINERS = frozenset(lexicon_data()['determiners'])
PRONOUNS = {'them', 'it', 'they', 'those', 'these', 'this', 'that', 'one', 'ones', 'em'}
EXAMPLE_MARKERS = {'like', 'including', 'e', 'eg', 'e.g', 'namely', 'especially'}
SWAP_CUES = ('swap', 'switch', 'other way around', 'the other way', 'backwards', 'reverse',
             'opposite', 'flip', 'interchange', 'trade places')
ELSE_WORDS = {'else', 'rest', 'remaining', 'leftover', 'leftovers', 'everything', 'anything'}
NEGATIONS = frozenset(lexicon_data()['negations'])
EXCEPT_WORDS = {'except', 'besides', 'but'}
# A modal ends the subject of a clause: "the fruit would spoil out there" is about fruit.
MODALS = {'would', 'should', 'could', 'will', 'must', 'might', 'may', 'shall'}
# "the pencil case, which is inside the backpack": the backpack only locates the case.
RELATIVE_WORDS = {'which', 'that', 'where', 'is', 'are', 'sits', 'sit', 'stands', 'stand',
                  'lives', 'located', 'kept', 'just', 'right', 'now'}
ELLIPSIS_ENDS = {'one', 'ones'}


def tokenize(text: str) -> List[str]:
    """Return lower-case word and punctuation tokens."""
    text = text.lower().replace('’', "'").replace('&', ' and ').replace('/', ' or ')
    text = _ARROW.sub(' to ', text)  # terse "fruit -> shelf"
    return _TOKEN.findall(text)


def singular(word: str) -> str:
    """Return the singular of an English noun (spaCy's lemmatiser tables, plus the lexicon)."""
    return noun_lemma(word)


def content_words(words: Sequence[str]) -> List[str]:
    """Return the content words of a part: no verbs, fillers, determiners or prepositions."""
    fillers = load_vocabulary().fillers
    out = [w for w in words if w not in fillers and w not in DETERMINERS and w not in NEGATIONS]
    # Prepositions are content only inside a phrase ("toys with little pieces").
    while out and (out[0] in TARGET_PREPS or out[0] in LOCATOR_PREPS or out[0] in {'and', 'or',
                                                                                   'with', 'for'}):
        out.pop(0)
    while out and (out[-1] in TARGET_PREPS or out[-1] in LOCATOR_PREPS or out[-1] in {
            'and', 'or', 'with', 'for'}):
        out.pop()
    return out


def name_tokens(name: str) -> List[str]:
    """Return the singular content tokens of an object name (for matching named examples)."""
    return [singular(t) for t in tokenize(name) if t.isalnum() or '-' in t or "'" in t]


def mentions_object(example: str, object_name: str) -> bool:
    """Return True when a named example ("the Duplo") refers to a scene object."""
    want = [t for t in name_tokens(example) if t not in DETERMINERS]
    have = set(name_tokens(object_name))
    return bool(want) and all(t in have for t in want)
