"""Closed word classes of the gate's request parser, built from the lexicon.

Clause breaks, prepositions (and the relation each names), negations, determiners, pronouns,
placement verbs in all their forms, filler and discourse words: what `items`, `mentions` and
`parsing` read a request with. The words are data (`core/language/lexicon.yaml`, section
`gate_reader`, and the shared `determiners` and `negations`); this module builds the sets.
"""

from __future__ import annotations

from planner_pkg.core.language.lexicon import lexicon_data
from planner_pkg.core.language.words import (  # noqa: F401
    DETERMINERS,
    FRONT,
    NEGATIONS,
    PRO_FORMS,
    RELATIONS,
)
from planner_pkg.gate.text import stem

# DETERMINERS, FRONT, NEGATIONS, PRO_FORMS and RELATIONS (imported above) are the shared
# reader's own tables, so the two readers cannot disagree on them.
_CLASSES = lexicon_data()['gate_reader']

CLAUSE_PUNCT = frozenset(_CLASSES['clause_punct'])
CLAUSE_WORDS = frozenset(_CLASSES['clause_words'])
MULTI_PREPS = tuple(tuple(phrase) for phrase in _CLASSES['multi_preps'])
SINGLE_PREPS = frozenset(_CLASSES['single_preps'])
NEG_PREPS = frozenset(tuple(phrase) for phrase in _CLASSES['neg_preps'])
NEG_WORDS = NEGATIONS | frozenset(lexicon_data()['negative_pronouns'])
PRONOUNS = frozenset(_CLASSES['pronouns'])
RELATIVE = frozenset(_CLASSES['relative'])
VERBS = frozenset(_CLASSES['verbs'])
_BASE_VERBS = tuple(_CLASSES['base_verbs'])
_IRREGULAR_FORMS = tuple(_CLASSES['irregular_forms'])


def _verb_forms(base: str) -> set:
    stem_ = base[:-1] if base.endswith('e') else base
    double = base + base[-1] if len(base) <= 4 and base[-1] in 'ptgnmd' and \
        base[-2] in 'aeiou' and base[-3:-2] not in ('a', 'e', 'i', 'o', 'u') else base
    forms = {base, base + 's', base + 'es', stem_ + 'ed', stem_ + 'ing', double + 'ed',
             double + 'ing', base + 'd'}
    return forms


VERB_FORMS = frozenset(set().union(*(_verb_forms(v) for v in _BASE_VERBS))
                       | set(_IRREGULAR_FORMS)) - frozenset(_CLASSES['not_verb_forms'])
VERBS = VERBS | VERB_FORMS
# Past participles of verbs that double as nouns: never a modifier ("the reports get filed").
VERBS = VERBS | frozenset(_CLASSES['noun_participles'])
FILLER = frozenset(_CLASSES['filler']) | DETERMINERS | PRONOUNS | VERBS | NEG_WORDS
SIDE_WORDS = frozenset(_CLASSES['side_words'])
NP_STOP = (frozenset(CLAUSE_WORDS) | SINGLE_PREPS | VERBS | NEG_WORDS | RELATIVE | FILLER
           | {'next'}) - frozenset(_CLASSES['np_words'])
MAX_NP = 5
# Stemmed filler ('goes' -> 'goe'), for words whose stem is a prefix of the word ('leaves' ->
# 'leaf' is a noun and stays).
FILLER_STEMS = FILLER | frozenset(stem(w) for w in FILLER if w.startswith(stem(w)))
# Words that shape a clause naming no receptacle as an aside rather than a list of objects.
ASIDE_CUES = frozenset(_CLASSES['aside_cues'])
# Placement verbs whose object follows them: words before one are not part of the item
# ("just wondering, put the mail ...").
OBJECT_VERBS = frozenset(form for base in _CLASSES['object_verbs'] for form in _verb_forms(base))
# Imperatives that double as nouns: a verb only as the first word of a clause.
LEADING_VERBS = frozenset(_CLASSES['leading_verbs'])
# Discourse words that make up a clause on their own ("Right, so, ...", "... Ta.").
DISCOURSE = frozenset(_CLASSES['discourse'])
# Dismissive words that make up a clause with filler only ("..., honestly whatever").
DISMISSIVE = frozenset(_CLASSES['dismissive'])
# Words before a modal 'can' ("you can put ..."); elsewhere 'can' is the noun.
MODAL_SUBJECTS = frozenset(_CLASSES['modal_subjects'])
EVERYTHING = frozenset(_CLASSES['everything'])
# Nouns after 'by' that do not name a place ("sort them by colour").
NOT_PLACES = frozenset(_CLASSES['not_places'])
GENERIC_HEAD = 'item'
