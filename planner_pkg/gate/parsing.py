"""Parse a tidying request into (category -> receptacle) assignments, with negations.

The parser is a small rule-based reader of household instructions, not a general grammar:
clauses are split at punctuation and conjunctions, receptacles are found after location
prepositions (or as known receptacle nouns), and the words before (or after, in "the desk is
where the books go") a receptacle name the category placed there. Clauses without a receptacle
carry their items forward ("the phone and the charger on the desk"); clauses without items
inherit the previous ones ("..., not on the chair").
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
import functools
from typing import FrozenSet, List, Optional, Sequence, Tuple

from planner_pkg.core.types import UPDATE_SEPARATOR
from planner_pkg.gate.text import Lexicon, fold, load_lexicon, stem, stem_phrase, tokens

CLAUSE_PUNCT = frozenset(',.;:!?')
CLAUSE_WORDS = frozenset({'and', 'but', 'while', 'whereas', 'then', 'also', 'plus', 'with', 'or',
                          'so', 'nor', 'otherwise', 'meanwhile'})
MULTI_PREPS = (('in', 'front', 'of'), ('out', 'of'), ('away', 'from'), ('instead', 'of'),
               ('next', 'to'), ('close', 'to'))
SINGLE_PREPS = frozenset({'in', 'into', 'inside', 'within', 'on', 'onto', 'upon', 'under',
                          'underneath', 'beneath', 'below', 'above', 'at', 'beside', 'behind',
                          'near', 'to', 'off', 'over', 'by', 'except'})
NEG_PREPS = frozenset({('out', 'of'), ('away', 'from'), ('off',), ('instead', 'of'), ('except',)})
NEG_WORDS = frozenset({'not', 'never', 'no', 'avoid', 'stop', 'nothing', 'none', 'nowhere'})
DETERMINERS = frozenset({'the', 'a', 'an', 'my', 'your', 'our', 'their', 'his', 'her', 'its',
                         'this', 'that', 'these', 'those', 'some', 'any', 'all', 'every', 'each',
                         'both', 'either'})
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
_MODAL_SUBJECTS = frozenset({'you', 'i', 'we', 'they', 'he', 'she', 'it', 'who', 'which',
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


@dataclass(frozen=True)
class Item:
    """A category of objects: its words, canonical stems, head noun and modifiers."""

    words: Tuple[str, ...]
    canon: Tuple[str, ...]
    head: str
    mods: FrozenSet[str]
    head_word: str = ''
    # Built from a clause that names no receptacle and is shaped like an aside (a condition or a
    # copula: "if that makes sense", "that would be ace"): may be chit-chat, not objects.
    aside: bool = field(default=False, compare=False)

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
    """A parsed request: its assignments, and item words no receptacle claimed."""

    assignments: Tuple[Assignment, ...]
    loose: Tuple[Item, ...] = ()

    @property
    def parsed(self) -> bool:
        """Return True when at least one assignment was found."""
        return bool(self.assignments)


def _modal_can(raw: Sequence[str], i: int) -> bool:
    """Return True when raw[i] is the modal 'can' (not the noun, as in "the cans")."""
    if raw[i] != 'can':
        return False
    after = raw[i + 1] if i + 1 < len(raw) else ''
    if all(w in FILLER for w in raw[:i]) and after in DETERMINERS | PRONOUNS:
        return True   # a question: "Can the toys go in the bin?"
    return after in VERBS or (i > 0 and raw[i - 1] in _MODAL_SUBJECTS)


def make_item(words: Sequence[str], lexicon: Lexicon) -> Optional[Item]:
    """Build an item from raw category words, or None when only filler is left."""
    raw = [w for w in words if w.isalnum()]
    raw = [w for i, w in enumerate(raw) if not _modal_can(raw, i)]
    cut = next((i for i, w in enumerate(raw) if w in RELATIVE and i > 0), len(raw))
    verb = max((i for i, w in enumerate(raw[:cut]) if w in OBJECT_VERBS and i > 0), default=-1)
    if verb > 0 and any(w not in FILLER for w in raw[verb + 1:cut]):
        raw, cut = raw[verb + 1:], cut - verb - 1
    parts = []
    for part in (raw[:cut], raw[cut:]):
        folded = fold([stem(w) for w in part], lexicon.synonyms, lexicon.max_phrase)
        parts.append([w for w in folded if w not in FILLER_STEMS])
    pre, post = parts
    content = [w for w in raw if w not in FILLER]
    if not pre and any(w in EVERYTHING for w in raw[:cut]):
        pre = [GENERIC_HEAD]   # "anything heavy", "everything that is fragile"
    if not pre and not post:
        return None
    if 'of' in raw[:cut] and pre:
        head = pre[-1]
    else:
        head = pre[-1] if pre else post[-1]
    mods = [w for w in pre + post if w != head]
    if head != GENERIC_HEAD:
        mods = [w for w in mods if w != GENERIC_HEAD]
    head_side = raw[:cut] if pre else raw[cut:]
    head_word = next((w for w in reversed(head_side) if w not in FILLER), head)
    return Item(tuple(content), tuple(pre + post), head, frozenset(mods), head_word)


@dataclass
class _Mention:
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


def _find_mentions(toks: Sequence[str], known: FrozenSet[Tuple[str, ...]],
                   lexicon: Lexicon) -> List[_Mention]:
    mentions: List[_Mention] = []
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
        if words and all(w in PRONOUNS for w in words):
            words = ()
        if prep[0] in ('except', 'to') and not _is_receptacle_like(words, known, lexicon):
            words = ()
        if prep[0] == 'by' and words and stem(words[-1]) in NOT_PLACES:
            words = ()
        if words:
            mentions.append(_Mention(i, end, words, negated, relation))
            i = end
        else:
            i += len(prep)
    if mentions:
        return mentions
    stems = [stem(t) for t in toks]
    i = 0
    while i < len(toks):
        hit = 0
        for phrase in sorted(known, key=len, reverse=True):
            if tuple(stems[i:i + len(phrase)]) == phrase:
                hit = len(phrase)
                break
        if not hit and stems[i] in lexicon.receptacle_nouns:
            hit = 1
        if hit:
            start = i
            while start > 0 and toks[start - 1] not in NP_STOP and toks[start - 1].isalnum() \
                    and toks[start - 1] not in DETERMINERS and i - start < 2:
                start -= 1
            mentions.append(_Mention(start, i + hit, tuple(toks[start:i + hit]), False))
            i += hit
        else:
            i += 1
    return mentions


def _split_clauses(toks: Sequence[str]) -> List[List[str]]:
    clauses: List[List[str]] = [[]]
    for tok in toks:
        if tok in CLAUSE_PUNCT or tok in CLAUSE_WORDS:
            if clauses[-1]:
                clauses.append([])
        else:
            clauses[-1].append(tok)
    return [c for c in clauses if c and not _discourse_only(c)]


def _discourse_only(clause: Sequence[str]) -> bool:
    """Return True for a clause of discourse words and filler ("honestly, whatever")."""
    if not any(t in DISCOURSE or t in DISMISSIVE for t in clause):
        return False
    return all(t in DISCOURSE or t in DISMISSIVE or t in FILLER and t not in NEG_WORDS
               and t not in PRONOUNS for t in clause)


def _resolve_ones(items: List[Item], previous: Optional[Sequence[Item]],
                  lexicon: Lexicon) -> List[Item]:
    if not previous:
        return items
    out = []
    for item in items:
        if 'one' in item.words or 'ones' in item.words:
            head = previous[-1].head_word or 'item'
            words = [head if w in ('one', 'ones') else w for w in item.words]
            out.append(make_item(words, lexicon) or item)
        else:
            out.append(item)
    return out


def _resolve_receptacle(words: Tuple[str, ...], previous: Optional[Tuple[str, ...]]
                        ) -> Tuple[str, ...]:
    if not previous:
        return words
    if words[-1] in ('one', 'ones'):
        return words[:-1] + previous[-1:]
    if all(w in SIDE_WORDS for w in words):
        return words + previous[-1:]
    return words


def _drop_leading_verb(clause: List[str]) -> List[str]:
    """Drop an imperative verb that is also a noun ("pop the mugs ...", "shelve the books")."""
    for i, tok in enumerate(clause):
        if tok in FILLER and tok not in LEADING_VERBS:
            continue
        if tok in LEADING_VERBS and i + 1 < len(clause):
            return clause[:i] + clause[i + 1:]
        return clause
    return clause


@functools.lru_cache(maxsize=4096)
def _parse_cached(text: str, known: FrozenSet[Tuple[str, ...]], lexicon: Lexicon) -> Request:
    toks = tokens(text.replace(UPDATE_SEPARATOR.strip(), '.'))
    assignments: List[Assignment] = []
    pending: List[Item] = []
    last_items: Optional[List[Item]] = None
    last_receptacle: Optional[Tuple[str, ...]] = None
    waiting: List[int] = []
    clauses = [_drop_leading_verb(c) for c in _split_clauses(toks)]
    found = [_find_mentions(clause, known, lexicon) for clause in clauses]
    for k, (clause, mentions) in enumerate(zip(clauses, found)):
        if not mentions:
            item = make_item(clause, lexicon)
            # "..., not there": a negated pointer back at the last receptacle.
            if item is None and assignments and last_items and set(clause) & NEG_WORDS \
                    and set(clause) & {'there', 'here'}:
                assignments.append(Assignment(tuple(last_items), assignments[-1].receptacle,
                                              True, assignments[-1].relation))
                continue
            if item is not None and waiting:
                for index in waiting:
                    a = assignments[index]
                    assignments[index] = Assignment((item,), a.receptacle, a.negated,
                                                    a.relation)
                waiting, last_items = [], [item]
            elif item is not None:
                relative = any(w in RELATIVE and i and clause[i - 1] not in FILLER
                               for i, w in enumerate(clause))
                aside = bool(set(clause) & ASIDE_CUES) and not relative
                pending.append(replace(item, aside=aside))
            continue
        # "On the hook, the robe": a receptacle-only clause takes the item-only clause after it.
        forward = k + 1 < len(clauses) and not found[k + 1] and \
            make_item(clauses[k + 1], lexicon) is not None
        trailing = make_item(clause[mentions[-1].end:], lexicon)
        previous_end = 0
        for index, mention in enumerate(mentions):
            before = clause[previous_end:mention.start]
            negated = mention.negated or any(t in NEG_WORDS for t in before)
            item = make_item(before, lexicon)
            items = [item] if item is not None else []
            if not items and index == 0 and trailing is not None and len(mentions) == 1:
                items, trailing = [trailing], None
            if pending:
                items, pending = pending + items, []
            if not items and last_items and not (forward and index == len(mentions) - 1):
                items = list(last_items)
            items = _resolve_ones(items, last_items, lexicon)
            receptacle = _resolve_receptacle(mention.words, last_receptacle)
            if not items:
                waiting.append(len(assignments))
            assignments.append(Assignment(tuple(items), receptacle, negated, mention.relation))
            last_items = items or last_items
            last_receptacle = receptacle
            previous_end = mention.end
    if pending and waiting:
        for index in waiting:
            a = assignments[index]
            assignments[index] = Assignment(tuple(pending), a.receptacle, a.negated, a.relation)
        pending = []
    elif pending and assignments:
        last = assignments[-1]
        assignments[-1] = Assignment(last.items + tuple(pending), last.receptacle, last.negated,
                                     last.relation)
        pending = []
    return Request(tuple(assignments), tuple(pending))


def parse_request(text: str, receptacles: Sequence[str] = (),
                  lexicon: Optional[Lexicon] = None) -> Request:
    """Parse `text` into assignments; `receptacles` are names known to be receptacles."""
    lexicon = lexicon or load_lexicon()
    known = frozenset(p for p in (stem_phrase(r) for r in receptacles) if p)
    return _parse_cached(text, known, lexicon)
