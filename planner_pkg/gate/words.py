"""Closed word classes of the gate's request parser.

Clause breaks, prepositions (and the relation each names), negations, determiners, pronouns,
placement verbs in all their forms, filler and discourse words: what `items`, `mentions` and
`parsing` read a request with.
"""

from __future__ import annotations

from planner_pkg.core.language.lexicon import lexicon_data
from planner_pkg.gate.text import stem

CLAUSE_PUNCT = frozenset(',.;:!?')
CLAUSE_WORDS = frozenset({'and', 'but', 'while', 'whereas', 'then', 'also', 'plus', 'with', 'or',
                          'so', 'nor', 'otherwise', 'meanwhile'})
MULTI_PREPS = (('in', 'front', 'of'), ('out', 'of'), ('away', 'from'), ('instead', 'of'),
               ('next', 'to'), ('close', 'to'))
SINGLE_PREPS = frozenset({'in', 'into', 'inside', 'within', 'on', 'onto', 'upon', 'under',
                          'underneath', 'beneath', 'below', 'above', 'at', 'beside', 'behind',
                          'near', 'to', 'off', 'over', 'by', 'except'})
NEG_PREPS = frozenset({('out', 'of'), ('away', 'from'), ('off',), ('instead', 'of'), ('except',)})
NEG_WORDS = frozenset(lexicon_data()['negations']) | frozenset(
    lexicon_data()['negative_pronouns'])
DETERMINERS = frozenset(lexicon_data()['determiners'])
PRONOUNS = frozenset({'it', 'them', 'they', 'these', 'those', 'this', 'that', 'there', 'here',
                      'everything', 'anything', 'something'})
RELATIVE = frozenset({'that', 'which', 'who', 'whose', 'with', 'from', 'without', 'where'})
VERBS = frozenset({
    'put', 'puts', 'putting', 'place', 'places', 'placed', 'placing', 'go', 'goes', 'going',
    'gone', 'belong', 'belongs', 'belonging', 'be', 'is', 'are', 'was', 'were', 'been', 'being',
    'should', 'must', 'can', 'could', 'will', 'would', 'shall', 'may', 'might', 'do', 'does',
    'did', 'get', 'gets', 'keep', 'keeps', 'kept', 'store', 'stores', 'stored', 'storing',
    'leave', 'leaves', 'lay', 'lays', 'laid', 'drop', 'drops', 'toss', 'tosses',
    'throw', 'throws', 'stack', 'stacks', 'stash', 'tuck', 'tucks', 'hang', 'hangs', 'hung',
    'sets',
    'move', 'moves', 'moved', 'bring', 'brings', 'take', 'takes', 'sit', 'sits', 'live', 'lives',
    'stay', 'stays', 'up', 'out', 'away', 'back', 'down', 'want', 'wants', 'like', 'have',
    'has', 'had', 'organize', 'organise', 'arrange', 'tidy', 'sort', 'return', 'pile', 'pop',
    'shove', 'make', 'need', 'needs', 'needed', 'ought', 'slide',
    'reside', 'resides', 'rest', 'rests', 'lies', 'relocate',
    'tidied', 'fold', 'folds', 'holds', 'contain', 'contains', 'meant',
    'supposed', 'designated', 'reserved',
})
_BASE_VERBS = ('put', 'place', 'drop', 'store', 'set', 'lay', 'toss', 'throw', 'stack', 'stash',
               'tuck', 'hang', 'move', 'bring', 'take', 'keep', 'leave', 'stow', 'pile',
               'arrange', 'organize', 'organise', 'return', 'carry', 'sort',
               'tidy', 'dump', 'slot', 'slide', 'pack', 'load', 'unload', 'deposit', 'belong',
               'go', 'sit', 'stay', 'live', 'rest', 'park', 'lean', 'prop', 'position',
               'shift', 'transfer', 'insert', 'chuck', 'plop', 'plonk', 'settle', 'lodge',
               'hide', 'gather', 'collect', 'display', 'clear', 'stick', 'shove', 'fit',
               'squeeze', 'relocate', 'reposition', 'hang', 'belong', 'end', 'wind')
_IRREGULAR_FORMS = ('threw', 'thrown', 'took', 'taken', 'brought', 'kept', 'left', 'laid',
                    'hung', 'went', 'gone', 'sat')


def _verb_forms(base: str) -> set:
    stem_ = base[:-1] if base.endswith('e') else base
    double = base + base[-1] if len(base) <= 4 and base[-1] in 'ptgnmd' and \
        base[-2] in 'aeiou' and base[-3:-2] not in ('a', 'e', 'i', 'o', 'u') else base
    forms = {base, base + 's', base + 'es', stem_ + 'ed', stem_ + 'ing', double + 'ed',
             double + 'ing', base + 'd'}
    return forms


VERB_FORMS = frozenset(set().union(*(_verb_forms(v) for v in _BASE_VERBS))
                       | set(_IRREGULAR_FORMS)) - {'left', 'set', 'places', 'sites', 'slides',
                                                   'sited', 'god', 'ends', 'fits', 'sticks',
                                                   'displays', 'winds'}
VERBS = VERBS | VERB_FORMS
# Past participles of verbs that double as nouns: never a modifier ("the reports get filed").
VERBS = VERBS | frozenset({'filed', 'shelved', 'binned', 'popped', 'racked', 'hooked',
                           'parked', 'dumped', 'stowed', 'stacked', 'piled', 'slotted'})
FILLER = frozenset({
    'please', 'kindly', 'just', 'really', 'okay', 'ok', 'so', 'um', 'umm', 'uh', 'er', 'erm',
    'hmm', 'hey', 'hi', 'hello', 'well', 'alright', 'actually', 'basically', 'maybe', 'then',
    'now', 'also', 'too', 'anywhere', 'somewhere', 'everywhere', 'only', 'thank', 'thanks', 'you',
    'i', 'we', 'me', 'us', 'much', 'very', 'always', 'usually', 'generally', 'normally',
    'ahead', 'still', 'instead', 'for', 'of', 'other', 'others', 'remaining', 'rest', 'else',
    'what', 'whatever', 'if', 'when', 'whenever', 'as', 'to', 'away', 'neatly', 'nicely',
    'carefully', 'properly', 'where', 'which', 'who', 'that', 'whose', 'all', 'each', 'every',
    'own', 'place', 'spot', 'area', 'proper', 'correct', 'appropriate', 'designated', 'usual',
    'once', 'again', 'sure', 'yes', 'yeah', 'hereby', 'except', 'mind', 'set',
    'gently', 'quickly', 'immediately', 'promptly', 'tidily', 'safely', 'securely',
    'correctly', 'simply', 'probably', 'definitely', 'certainly', 'honestly', 'absolutely',
    'possibly', 'preferably', 'ideally', 'hopefully', 'typically', 'mostly', 'often',
    'later', 'soon', 'today', 'tonight', 'tomorrow', 'afterwards', 'afterward', 'first',
    'finally', 'eventually', 'straight', 'directly', 'literally', 'totally', 'completely',
    'exactly', 'precisely', 'anyway', 'anyways', 'though', 'guess', 'think', 'suppose',
    'reckon', 'mean', 'like', 'pls', 'plz', 'thx', 'ty', 'ta',
}) | DETERMINERS | PRONOUNS | VERBS | NEG_WORDS
SIDE_WORDS = frozenset({'left', 'right', 'top', 'bottom', 'middle', 'upper', 'lower', 'front',
                        'back', 'first', 'second', 'third', 'last', 'other', 'big', 'small',
                        'large', 'little'})
NP_STOP = (frozenset(CLAUSE_WORDS) | SINGLE_PREPS | VERBS | NEG_WORDS | RELATIVE | FILLER
           | {'next'}) - frozenset(
    {'other', 'back', 'place', 'spot', 'area', 'own', 'proper', 'usual', 'designated', 'set',
     'display', 'first', 'stick', 'clear', 'end', 'fit',
     'file', 'rest', 'sort', 'pack'})
MAX_NP = 5
# Stemmed filler ('goes' -> 'goe'), for words whose stem is a prefix of the word ('leaves' ->
# 'leaf' is a noun and stays).
FILLER_STEMS = FILLER | frozenset(stem(w) for w in FILLER if w.startswith(stem(w)))
# Words that shape a clause naming no receptacle as an aside rather than a list of objects.
ASIDE_CUES = frozenset({'if', 'be', 'is', 'am', 'are', 'was', 'were', 'would'})
# Placement verbs whose object follows them: words before one are not part of the item
# ("just wondering, put the mail ...").
OBJECT_VERBS = frozenset(_verb_forms('put') | _verb_forms('place') | _verb_forms('pop')
                         | _verb_forms('stick') | _verb_forms('store') | _verb_forms('keep')
                         | _verb_forms('stow') | _verb_forms('stash') | _verb_forms('hang')
                         | _verb_forms('stack') | _verb_forms('toss') | _verb_forms('throw')
                         | _verb_forms('chuck') | _verb_forms('shove') | _verb_forms('move')
                         | _verb_forms('bring') | _verb_forms('take') | _verb_forms('leave'))
# Imperatives that double as nouns: a verb only as the first word of a clause.
LEADING_VERBS = frozenset({'pop', 'shelve', 'file', 'box', 'stack', 'stand', 'bin', 'bag',
                           'pile', 'line', 'hang', 'set', 'store', 'stow', 'park', 'dump',
                           'drop', 'place', 'put', 'slot', 'rack', 'hook', 'stick'})
# Discourse words that make up a clause on their own ("Right, so, ...", "... Ta.").
DISCOURSE = frozenset({'right', 'ta', 'cheers', 'great', 'perfect', 'cool', 'fine', 'good',
                       'lovely', 'brilliant', 'awesome', 'sorry', 'look', 'listen', 'oh', 'ah',
                       'anyway', 'alright', 'okay', 'ok', 'so', 'well', 'now'})
# Dismissive words that make up a clause with filler only ("..., honestly whatever").
DISMISSIVE = frozenset({'whatever', 'whichever', 'anyhow'})
# Words before a modal 'can' ("you can put ..."); elsewhere 'can' is the noun.
MODAL_SUBJECTS = frozenset({'you', 'i', 'we', 'they', 'he', 'she', 'it', 'who', 'which',
                             'that', 'one'})
EVERYTHING = frozenset({'anything', 'everything', 'something', 'whatever'})
# Spatial relation of a receptacle mention: in/on/into/at are one relation (tidying speech uses
# them interchangeably); under, beside, behind, in front of and above are distinct placements.
RELATIONS = {'under': 'under', 'underneath': 'under', 'beneath': 'under', 'below': 'under',
             'beside': 'near', 'near': 'near', 'by': 'near', 'next': 'near', 'close': 'near',
             'behind': 'behind', 'above': 'above'}
FRONT = ('in', 'front', 'of')
# Nouns after 'by' that do not name a place ("sort them by colour").
NOT_PLACES = frozenset({'hand', 'color', 'colour', 'size', 'type', 'kind', 'name', 'date',
                        'shape', 'height', 'weight', 'owner', 'person', 'room', 'day', 'week',
                        'category', 'brand', 'length', 'default', 'mistake', 'accident'})
GENERIC_HEAD = 'item'
