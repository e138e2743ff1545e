"""Read a tidying preference into rules: which category of objects goes to which receptacle.

No model is needed here: this is a small, general reader of English tidying requests.

1. Receptacle mentions are found by their head noun (with plurals and synonyms) and the
   modifiers around it, so "the drawer inside the closet" names a scene's "closet drawer",
   "the couch" its "sofa", and "the fruit bowl on the coffee table" the "fruit bowl" (the
   coffee table is only where the bowl is).
2. The words between two target mentions are a clause; its category phrase is what is left
   once verbs, fillers and determiners are stripped ("the fruit should go in" -> "fruit").
   Pronouns ("them", "the light-colored ones") refer back; "like the box cutter" lists named
   examples; "other X", "everything else", "non-X", "except X" and "don't" are flags.
"""

from __future__ import annotations

from dataclasses import dataclass, field
import re
from typing import Dict, List, Optional, Sequence, Tuple

from planner_pkg.core.offline.vocabulary import load_vocabulary

_TOKEN = re.compile(r"[a-z0-9]+(?:['’\-][a-z0-9]+)*|[,;:.!?()]")
_ARROW = re.compile(r'\s*(?:-+>|=+>|→|⇒)\s*')
_SENTENCE_END = {'.', '!', '?'}
_PART_BREAK = {',', ';', ':', '(', ')'}
_DISCOURSE_BREAK = {'so', 'but', 'then', 'while', 'because', 'since', 'though', 'although'}

TARGET_PREPS = {'in', 'on', 'into', 'onto', 'inside', 'to', 'at', 'under', 'within', 'atop',
                'beside', 'near', 'by', 'underneath', 'beneath', 'towards', 'toward', 'over',
                'above', 'upon'}
LOCATOR_PREPS = {'of', 'in', 'on', 'inside', 'over', 'at', 'under', 'above', 'below', 'beside',
                 'by', 'near', 'within', 'underneath', 'beneath', 'atop', 'upon', 'from'}
DETERMINERS = {'the', 'a', 'an', 'my', 'your', 'our', 'their', 'his', 'her', 'its', 'this',
               'that', 'these', 'those', 'some', 'any'}
PRONOUNS = {'them', 'it', 'they', 'those', 'these', 'this', 'that', 'one', 'ones', 'em'}
EXAMPLE_MARKERS = {'like', 'including', 'e', 'eg', 'e.g', 'namely', 'especially'}
SWAP_CUES = ('swap', 'switch', 'other way around', 'the other way', 'backwards', 'reverse',
             'opposite', 'flip', 'interchange', 'trade places')
ELSE_WORDS = {'else', 'rest', 'remaining', 'leftover', 'leftovers', 'everything', 'anything'}
NEGATIONS = {'not', "don't", 'dont', 'never', 'no', "doesn't", 'doesnt', "shouldn't",
             'shouldnt', "mustn't", "can't", 'cannot', "aren't", "isn't", "won't"}
EXCEPT_WORDS = {'except', 'besides', 'but'}
# A modal ends the subject of a clause: "the fruit would spoil out there" is about fruit.
MODALS = {'would', 'should', 'could', 'will', 'must', 'might', 'may', 'shall'}
# "the pencil case, which is inside the backpack": the backpack only locates the case.
RELATIVE_WORDS = {'which', 'that', 'where', 'is', 'are', 'sits', 'sit', 'stands', 'stand',
                  'lives', 'located', 'kept', 'just', 'right', 'now'}
ELLIPSIS_ENDS = {'one', 'ones'}


@dataclass
class Mention:
    """A receptacle named in the text: token span, grounded scene name and match score."""

    start: int
    end: int  # exclusive
    head: int
    receptacle: str
    score: float
    target: bool = True
    like: str = ''  # "the same place as the metal ones": where those go, not a scene name


@dataclass
class Rule:
    """One clause: objects of `category` go to (or, if `negative`, not to) `receptacle`."""

    category: str
    receptacle: str
    parts: List[str] = field(default_factory=list)
    kind: str = 'plain'  # 'plain', 'other' (other X), 'else' (everything else), 'non' (non-X)
    negative: bool = False
    examples: List[str] = field(default_factory=list)
    source: int = 0  # index of the text in the preference history
    like: str = ''  # set instead of a receptacle: "with the same place as <like>"

    @property
    def phrases(self) -> List[str]:
        """Return the phrases an object is compared with (the parts, or the category)."""
        return [p for p in self.parts if p] or ([self.category] if self.category else [])


@dataclass
class Reading:
    """What one preference text says: its rules and whether it asks to swap."""

    rules: List[Rule]
    swap: bool = False
    swap_receptacles: List[str] = field(default_factory=list)


def tokenize(text: str) -> List[str]:
    """Return lower-case word and punctuation tokens."""
    text = text.lower().replace('’', "'").replace('&', ' and ').replace('/', ' or ')
    text = _ARROW.sub(' to ', text)  # terse "fruit -> shelf"
    return _TOKEN.findall(text)


def singular(word: str) -> str:
    """Return a rough singular form of an English noun (enough for matching names)."""
    irregular = load_vocabulary().irregular_plurals
    if word in irregular:
        return irregular[word]
    if len(word) > 4 and word.endswith('ies'):
        return word[:-3] + 'y'
    if len(word) > 4 and word.endswith('ves'):
        return word[:-3] + 'f'
    if len(word) > 3 and word.endswith(('ches', 'shes', 'sses', 'xes', 'zes')):
        return word[:-2]
    if len(word) > 3 and word.endswith('s') and not word.endswith(('ss', 'us', 'is')):
        return word[:-1]
    return word


def _same_word(token: str, word: str) -> float:
    """Return 1 for the same word, 0.9 for a synonym, else 0."""
    a, b = singular(token), singular(word)
    if a == b:
        return 1.0
    synonyms = load_vocabulary().receptacle_synonyms
    if b in synonyms.get(a, ()) or a in synonyms.get(b, ()):
        return 0.9
    return 0.0


def _receptacle_words(name: str) -> List[str]:
    return [t for t in tokenize(name) if t not in _PART_BREAK and t not in _SENTENCE_END]


def find_mentions(tokens: Sequence[str], receptacles: Sequence[str]) -> List[Mention]:
    """Return the receptacle mentions of `tokens`, grounded to scene names, in text order."""
    candidates: List[Mention] = []
    for name in receptacles:
        words = _receptacle_words(name)
        if not words:
            continue
        heads = [i for i, w in enumerate(words) if not w.isdigit()]
        head_word = words[heads[-1]] if heads else words[-1]
        modifiers = [w for w in words if w != head_word]
        for i, token in enumerate(tokens):
            strength = _same_word(token, head_word)
            if not strength:
                continue
            start, end = _noun_phrase(tokens, i)
            window = list(range(start, i)) + list(range(i + 1, end))
            # Also look past a locating preposition: "the drawer inside the closet".
            after = _locator_tail(tokens, end)
            matched, used = 0.0, set()
            for word in modifiers:
                hit = next((j for j in window if j not in used
                            and _same_word(tokens[j], word)), None)
                if hit is None:
                    hit = next((j for j in after if j not in used
                                and _same_word(tokens[j], word)), None)
                if hit is not None:
                    used.add(hit)
                    matched += 1
            unmatched = len(modifiers) - matched
            if any(w.isdigit() for w in modifiers) and not any(
                    tokens[j].isdigit() for j in used):
                unmatched += 2  # 'cabinet 1' must not match 'cabinet 2'
            span_end = max([end] + [j + 1 for j in used])
            score = strength + matched - 0.5 * unmatched
            candidates.append(Mention(start, span_end, i, name, score))
    candidates += _elliptic_mentions(tokens, receptacles)
    # Greedy: best-scoring, longest mentions first; no two mentions share a token.
    candidates.sort(key=lambda m: (-m.score, -(m.end - m.start), m.start))
    taken: List[Mention] = []
    for mention in candidates:
        if mention.score <= 0:
            continue
        if any(mention.start < t.end and t.start < mention.end for t in taken):
            continue
        taken.append(mention)
    for mention in _reference_mentions(tokens):
        if not any(mention.start < t.end and t.start < mention.end for t in taken):
            taken.append(mention)
    taken.sort(key=lambda m: m.start)
    for k, mention in enumerate(taken):
        if mention.like:
            continue  # "the same place as the Y" is always where the clause goes
        before = _skip_back(tokens, mention.start)
        prep = tokens[before] if before >= 0 else ''
        mention.target = prep in TARGET_PREPS or prep == 'up'
        if k and mention.target:
            previous = taken[k - 1]
            between = [t for t in tokens[previous.end:mention.start] if t not in DETERMINERS]
            if previous.target and all(t in LOCATOR_PREPS for t in between) and between:
                mention.target = False  # "the tray on the desk": the desk only locates the tray
            relative = [t for t in tokens[previous.end:before] if t not in _PART_BREAK]
            if relative and relative[0] in {'which', 'that', 'where'} and \
                    all(t in RELATIVE_WORDS for t in relative):
                mention.target = False
    return taken


def _reference_mentions(tokens: Sequence[str]) -> List[Mention]:
    """Return "(in) the same place as the metal ones" as a mention of wherever those go.

    The words after "as" (up to the end of the part) name the category to follow.
    """
    out = []
    for i, token in enumerate(tokens):
        if token != 'same':
            continue
        j = next((k for k in range(i + 1, min(i + 4, len(tokens))) if tokens[k] == 'as'), None)
        if j is None or any(t in _PART_BREAK | _SENTENCE_END for t in tokens[i + 1:j]):
            continue
        end = j + 1
        while end < len(tokens) and tokens[end] not in _PART_BREAK | _SENTENCE_END | {
                'and', 'but', 'so', 'then'} | MODALS:
            end += 1
        like = [t for t in _content(tokens[j + 1:end]) if t not in ('go', 'goes', 'are', 'is')]
        if like:
            out.append(Mention(i, end, i, '', 1.0, True, ' '.join(like)))
    return out


def _elliptic_mentions(tokens: Sequence[str], receptacles: Sequence[str]) -> List[Mention]:
    """Return mentions by a modifier alone: "in the right one", "cans on the left".

    Only after a target preposition, only when the modifier ends the phrase, and only when
    one scene receptacle carries that modifier.
    """
    owners: Dict[str, List[str]] = {}
    for name in receptacles:
        words = _receptacle_words(name)
        for word in words[:-1]:
            if not word.isdigit():
                owners.setdefault(word, []).append(name)
    out = []
    for i, token in enumerate(tokens):
        names = owners.get(token, [])
        if len(names) != 1:
            continue
        before = _skip_back(tokens, i)
        if before < 0:
            continue
        # "goes up top": an adverb of place names the one receptacle with that modifier
        if not (tokens[before] == 'up' and before == i - 1) and (
                tokens[before] not in TARGET_PREPS or before == i - 1):
            continue
        end = i + 1
        if end < len(tokens) and tokens[end] in ELLIPSIS_ENDS:
            end += 1
        elif end < len(tokens) and tokens[end] not in _PART_BREAK | _SENTENCE_END | {
                'and', 'or', 'too', 'instead', 'now'}:
            continue
        out.append(Mention(i, end, i, names[0], 0.9))
    return out


def _noun_phrase(tokens: Sequence[str], head: int) -> Tuple[int, int]:
    """Return the span of modifiers before `head` (up to a determiner or a preposition)."""
    start = head
    while start > 0 and head - start < 4:
        previous = tokens[start - 1]
        if (previous in DETERMINERS or previous in TARGET_PREPS or previous in LOCATOR_PREPS
                or previous in _PART_BREAK or previous in _SENTENCE_END or previous == 'and'):
            break
        start -= 1
    end = head + 1
    if end < len(tokens) and tokens[end].isdigit():
        end += 1
    return start, end


def _locator_tail(tokens: Sequence[str], end: int) -> List[int]:
    """Return the positions of a locating phrase right after a mention ("of the closet")."""
    if end >= len(tokens) or tokens[end] not in LOCATOR_PREPS or tokens[end] == 'from':
        return []
    j = end + 1
    while j < len(tokens) and tokens[j] in DETERMINERS:
        j += 1
    out = []
    while j < len(tokens) and len(out) < 3:
        token = tokens[j]
        if token in _PART_BREAK or token in _SENTENCE_END or token in TARGET_PREPS or \
                token in {'and', 'or'}:
            break
        out.append(j)
        j += 1
    return out


def _skip_back(tokens: Sequence[str], start: int) -> int:
    """Return the index of the word before a noun phrase and its determiners."""
    j = start - 1
    while j >= 0 and tokens[j] in DETERMINERS:
        j -= 1
    return j


def read_preference(text: str, receptacles: Sequence[str], source: int = 0) -> Reading:
    """Return the rules of one preference text, grounded to `receptacles`."""
    tokens = tokenize(text)
    mentions = find_mentions(tokens, receptacles)
    targets = [m for m in mentions if m.target]
    rules: List[Rule] = []
    previous_end = 0
    previous_category: Optional[Rule] = None
    for mention in targets:
        prep = _skip_back(tokens, mention.start)
        segment = list(tokens[previous_end:max(prep, previous_end)])
        # A clause never runs across a sentence end.
        for k in range(len(segment) - 1, -1, -1):
            if segment[k] in _SENTENCE_END:
                segment = segment[k + 1:]
                break
        rule = _read_clause(segment, mention.receptacle, previous_category, source)
        previous_end = mention.end
        if rule is None:
            continue
        if mention.like:
            noun = _head_noun(rule)
            rule.like = ' '.join(noun if w in ELLIPSIS_ENDS else w
                                 for w in mention.like.split() if noun or w not in ELLIPSIS_ENDS)
            if not rule.like:
                continue
        rules.append(rule)
        previous_category = rule
    swap = any(cue in ' '.join(tokens) for cue in SWAP_CUES)
    swap_receptacles = [m.receptacle for m in mentions if m.receptacle]
    return Reading(rules, swap, swap_receptacles)


def _split_parts(segment: Sequence[str]) -> List[List[str]]:
    parts: List[List[str]] = [[]]
    for token in segment:
        if token in _PART_BREAK or token in _DISCOURSE_BREAK:
            if parts[-1]:
                parts.append([])
            continue
        parts[-1].append(token)
    return [p for p in parts if p]


def _read_clause(segment: Sequence[str], receptacle: str, previous: Optional[Rule],
                 source: int) -> Optional[Rule]:
    """Return the rule of one clause, or None when it names no objects."""
    examples: List[str] = []
    parts = _split_parts(segment)
    chosen: Optional[List[str]] = None
    flags_text: List[str] = []
    verb_part: Optional[List[str]] = None
    for part in reversed(parts):
        if _is_example_list(part):
            examples.extend(_example_names(part))
            continue
        part, named = _split_examples(part)
        examples.extend(named)
        content = _content(part)
        if not content:
            continue
        if content[0] in ('nothing', 'none'):
            return None  # "so nothing spills on the desk"
        if verb_part is None:
            verb_part = part
        if all(t in PRONOUNS for t in content):
            continue
        if chosen is None and _qualifier_only(content) and len(parts) > 1:
            continue  # "dresses, light or dark, hang in": the noun is in another part
        chosen = part
        break
    flags_text = verb_part or []
    if chosen is None:
        if previous is None or not any(t in PRONOUNS for t in segment):
            return None
        rule = Rule(previous.category, receptacle, list(previous.parts), previous.kind,
                    False, list(previous.examples), source)
        rule.negative = _negated(segment)
        return rule
    words = _subject(chosen)
    negative = _negated(flags_text)
    kind = 'plain'
    # 'non-food items', 'everything except food'
    exclude: List[str] = []
    outside, at = _not_kind(words)
    if outside:
        # "anything that isn't formal": everything but that kind, not a negated rule
        return Rule(' '.join(outside), receptacle, [' '.join(outside)], 'non',
                    _negated(words[:at]), examples, source)
    out: List[str] = []
    k = 0
    while k < len(words):
        word = words[k]
        if word.startswith('non-') or word == 'non':
            kind = 'non'
            rest = word[4:] if word.startswith('non-') else ''
            if rest:
                exclude.append(rest)
            k += 1
            continue
        if word in EXCEPT_WORDS and any(w in ELSE_WORDS or w in {'all', 'items', 'things'}
                                        for w in words[:k]) and k + 1 < len(words):
            kind = 'non'
            exclude.extend(_content(words[k + 1:]))
            break
        out.append(word)
        k += 1
    content = _content(out)
    if kind != 'non':
        generic = load_vocabulary().generic_nouns
        if 'other' in content or 'others' in content:
            kind = 'other'
            content = [w for w in content if w not in ('other', 'others')]
            if all(w in generic or w in ELSE_WORDS for w in content):
                kind, content = 'else', []
        if any(w in ELSE_WORDS - {'everything', 'anything'} for w in content) or \
                content in (['everything'], ['anything']):
            rest = _content([w for w in content if w not in ELSE_WORDS and w not in generic])
            kind = 'other' if rest else 'else'
            content = rest
    if kind == 'non':
        rest = [w for w in content if w not in load_vocabulary().generic_nouns]
        if exclude and rest:
            # "non-perishable food": a kind of food, not an exclusion.
            words_kept = [w for w in chosen if w not in load_vocabulary().generic_nouns]
            content = _content(words_kept)
            category = ' '.join(content)
            return Rule(category, receptacle, [category], 'plain', negative, examples, source)
        category = ' '.join(exclude) if exclude else ' '.join(rest)
        return Rule(category, receptacle, [category] if category else [], 'non', negative,
                    examples, source)
    if 'ones' in content or 'one' in content:
        noun = _head_noun(previous)
        content = [noun if w in ('ones', 'one') else w for w in content if noun or w not in
                   ('ones', 'one')]
    content = [w for w in content if w not in PRONOUNS]
    if not content and kind == 'plain':
        return None
    category = ' '.join(content)
    return Rule(category, receptacle, _category_parts(content), kind, negative, examples,
                source)


_COPULA = {'that', 'which', 'what', 'is', 'are', "that's", 'thats', "what's", 'whats'}
_NOT_KIND = {'not', "isn't", 'isnt', "aren't", 'arent', "ain't"}


def _not_kind(words: Sequence[str]) -> Tuple[List[str], int]:
    """Return (X, where) of "anything that isn't X" / "everything not X", else ([], 0)."""
    wide = {'anything', 'everything', 'whatever', "whatever's", 'all', 'stuff', 'things',
            'items', 'rest'} | set(load_vocabulary().generic_nouns)
    for k, word in enumerate(words):
        if word not in wide:
            continue
        j = k + 1
        while j < len(words) and words[j] in _COPULA:
            j += 1
        if j < len(words) and words[j] in _NOT_KIND:
            rest = [w for w in _content(words[j + 1:]) if w not in ('a', 'an')]
            if rest:
                return rest, k
    return [], 0


def _qualifier_only(content: Sequence[str]) -> bool:
    """Return True for a part of attribute words only ("light or dark")."""
    adjectives = load_vocabulary().attribute_words
    return all(w in adjectives or w in ('and', 'or') for w in content)


def _subject(words: Sequence[str]) -> List[str]:
    """Return the words before a modal verb once they hold content, else all words."""
    for k, word in enumerate(words):
        if word in MODALS and _content(words[:k]):
            return list(words[:k])
    return list(words)


def _negated(words: Sequence[str]) -> bool:
    return any(w in NEGATIONS for w in words)


def _head_noun(rule: Optional[Rule]) -> str:
    if rule is None or not rule.category:
        return ''
    return rule.category.split()[-1]


def _content(words: Sequence[str]) -> List[str]:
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


def _category_parts(content: Sequence[str]) -> List[str]:
    """Split "books and magazines" into its categories; share a noun: "large and heavy items"."""
    groups: List[List[str]] = [[]]
    for word in content:
        if word in ('and', 'or', 'plus', 'nor'):
            if groups[-1]:
                groups.append([])
            continue
        groups[-1].append(word)
    groups = [g for g in groups if g]
    if len(groups) <= 1:
        return [' '.join(content)] if content else []
    adjectives = load_vocabulary().attribute_words
    noun = groups[-1][-1]
    parts = []
    for group in groups:
        if all(w in adjectives for w in group):
            group = group + [noun]
        parts.append(' '.join(group))
    return parts


def _is_example_list(part: Sequence[str]) -> bool:
    return part[0] in EXAMPLE_MARKERS or list(part[:2]) in (['such', 'as'], ['for', 'example'])


def _split_examples(part: List[str]) -> Tuple[List[str], List[str]]:
    """Split "small snow gear like gloves" into the category and its named examples."""
    for k in range(1, len(part)):
        if part[k] in EXAMPLE_MARKERS or part[k:k + 2] == ['such', 'as']:
            if part[k] == 'like' and part[k - 1] in {'i', "i'd", 'would', 'we', "we'd", 'you',
                                                     'really', 'also', 'just', 'not'}:
                continue
            return part[:k], _example_names(part[k:])
    return part, []


def _example_names(part: Sequence[str]) -> List[str]:
    words = list(part)
    if words[:2] in (['such', 'as'], ['for', 'example']):
        words = words[2:]
    else:
        words = words[1:]
    names, current = [], []
    fillers = load_vocabulary().fillers
    for word in words:
        if word in fillers:
            continue
        if word in ('and', 'or') or word in DETERMINERS:
            if current:
                names.append(' '.join(current))
                current = []
            continue
        current.append(word)
    if current:
        names.append(' '.join(current))
    return names


def name_tokens(name: str) -> List[str]:
    """Return the singular content tokens of an object name (for matching named examples)."""
    return [singular(t) for t in tokenize(name) if t.isalnum() or '-' in t or "'" in t]


def mentions_object(example: str, object_name: str) -> bool:
    """Return True when a named example ("the Duplo") refers to a scene object."""
    want = [t for t in name_tokens(example) if t not in DETERMINERS]
    have = set(name_tokens(object_name))
    return bool(want) and all(t in have for t in want)


def receptacle_groups(rules: Sequence[Rule]) -> Dict[str, List[Rule]]:
    """Return the positive rules of each receptacle."""
    out: Dict[str, List[Rule]] = {}
    for rule in rules:
        if not rule.negative:
            out.setdefault(rule.receptacle, []).append(rule)
    return out
