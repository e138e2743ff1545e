"""Tokens and word classes of the offline preference reader.

Tokenising, rough singulars, the closed word classes (prepositions, determiners, pronouns,
negations, ...) and the content words of a phrase; `mentions` and `clauses` read with them.
"""

from __future__ import annotations

import re
from typing import List, Sequence

from planner_pkg.core.language.lexicon import lexicon_data
from planner_pkg.core.language.morphology import noun_lemma
from planner_pkg.core.language.vocabulary import load_vocabulary

_TOKEN = re.compile(r"[a-z0-9]+(?:['’\-][a-z0-9]+)*|[,;:.!?()]")
_ARROW = re.compile(r'\s*(?:-+>|=+>|→|⇒)\s*')
_CLASSES = lexicon_data()['reader']
SENTENCE_END = {'.', '!', '?'}
PART_BREAK = {',', ';', ':', '(', ')'}
DISCOURSE_BREAK = frozenset(_CLASSES['discourse_break'])

TARGET_PREPS = frozenset(lexicon_data()['target_prepositions'])
# "off", "out of", "anywhere but": a receptacle after one is where things must not go.
NEGATIVE_PREPS = tuple(tuple(p) for p in lexicon_data()['negative_prepositions'])
LOCATOR_PREPS = frozenset(_CLASSES['locator_preps'])
DETERMINERS = frozenset(lexicon_data()['determiners'])
PRO_FORMS = frozenset(lexicon_data()['pro_forms'])
PRONOUNS = frozenset(_CLASSES['pronouns'])
EXAMPLE_MARKERS = frozenset(_CLASSES['example_markers'])
SWAP_CUES = tuple(_CLASSES['swap_cues'])
# What joins the two groups of a swap ("switch the mugs n the glasses", "... with ...").
SWAP_JOINS = frozenset(_CLASSES['swap_joins'])
ELSE_WORDS = frozenset(lexicon_data()['scope_words'])
NEGATIONS = frozenset(lexicon_data()['negations'])
EXCEPT_WORDS = frozenset(_CLASSES['except_words'])
# A modal ends the subject of a clause: "the fruit would spoil out there" is about fruit.
MODALS = frozenset(_CLASSES['modals'])
# "the pencil case, which is inside the backpack": the backpack only locates the case.
RELATIVE_WORDS = frozenset(_CLASSES['relative_words'])
ELLIPSIS_ENDS = frozenset(_CLASSES['ellipsis_ends'])
# The spatial relation a preposition names ("under the bed"), and the words of "in front of".
RELATIONS = dict(lexicon_data()['relations'])
# Words that set receptacles of one kind apart ("left", "big"): never synonyms to the gate.
SIDE_WORDS = frozenset(lexicon_data()['side_words'])
FRONT = tuple(lexicon_data()['front'])


def tokenize(text: str) -> List[str]:
    """Return lower-case word and punctuation tokens."""
    text = text.lower().replace('’', "'").replace('&', ' and ').replace('/', ' or ')
    text = _ARROW.sub(' to ', text)  # terse "fruit -> shelf"
    return _TOKEN.findall(text)


def negative_prep_at(tokens: Sequence[str], end: int) -> int:
    """Return how many words of a negative preposition end at `end` ("out of"), else 0."""
    for phrase in NEGATIVE_PREPS:
        start = end - len(phrase) + 1
        if start >= 0 and tuple(tokens[start:end + 1]) == phrase:
            return len(phrase)
    return 0


def front_at(tokens: Sequence[str], end: int) -> bool:
    """Return True when "in front of" ends at `end`."""
    start = end - len(FRONT) + 1
    return start >= 0 and tuple(tokens[start:end + 1]) == FRONT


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
