"""Read a tidying preference into rules: which category of objects goes to which receptacle.

No model is needed here: this is a small, general reader of English tidying requests.

1. Receptacle mentions are found by `mentions.find_mentions`, so "the drawer inside the closet"
   names a scene's "closet drawer", "the couch" its "sofa", and "the fruit bowl on the coffee
   table" the "fruit bowl" (the coffee table is only where the bowl is).
2. The words between two target mentions are a clause; its category phrase is what is left
   once verbs, fillers and determiners are stripped ("the fruit should go in" -> "fruit").
   Pronouns ("them", "the light-colored ones") refer back; "like the box cutter" lists named
   examples; "other X", "everything else", "non-X", "except X" and "don't" are flags.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import List, Optional, Sequence, Tuple

from planner_pkg.core.language.categories import (
    category_parts,
    fold_filler_phrases,
)
from planner_pkg.core.language.examples import example_names, is_example_list, split_examples
from planner_pkg.core.language.mentions import find_mentions, skip_back
from planner_pkg.core.language.phrases import (
    antecedent,
    apposition,
    has_relative,
    head_noun,
    list_start,
    negated,
    qualifier_only,
    subject,
    without_place_relative,
)
from planner_pkg.core.language.tags import (
    Tags,
    after_placing_verb,
    content_only,
    is_placing,
    tags_of,
    word_tags,
)
from planner_pkg.core.language.tails import tail
from planner_pkg.core.language.vocabulary import load_vocabulary
from planner_pkg.core.language.words import (
    DISCOURSE_BREAK,
    ELLIPSIS_ENDS,
    ELSE_WORDS,
    EXCEPT_WORDS,
    FRONT,
    LOCATOR_PREPS,
    PART_BREAK,
    PRO_FORMS,
    PRONOUNS,
    RELATIONS,
    SENTENCE_END,
    SWAP_CUES,
    SWAP_JOINS,
    TARGET_PREPS,
    content_words,
    front_at,
    negative_prep_at,
    tokenize,
)

_NAMING = frozenset({'NOUN', 'PROPN', 'ADJ', 'NUM'})   # tags of words that name things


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
    relation: str = 'at'  # 'at' (in/on/at), 'under', 'near', 'behind', 'front', 'above'
    span: str = ''  # the words of the text the rule was read from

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
    swap_items: List[str] = field(default_factory=list)  # "swap the mugs and the glasses"
    # things named after the last place: (things, their part's words, maybe chit-chat)
    loose: List[Tuple[str, str, bool]] = field(default_factory=list)
    # "in the bin, not on the bench": the same things kept from the second place; implied by
    # the rule before, so planning needs them not, but a request with one says more
    contrasts: List[Rule] = field(default_factory=list)


def read_preference(text: str, receptacles: Sequence[str], source: int = 0) -> Reading:
    """Return the rules of one preference text, grounded to `receptacles`."""
    tokens = tokenize(text)
    tags = word_tags(text)
    mentions = find_mentions(tokens, receptacles)
    targets = [m for m in mentions if m.target]
    rules: List[Rule] = []
    contrasts: List[Rule] = []
    relative_subject = False   # the last rule's clause holds a relative word
    previous_end = 0
    previous_category: Optional[Rule] = None
    for mention in targets:
        prep, segment = _clause_words(tokens, previous_end, mention, tags)
        rule = _read_clause(segment, mention.receptacle, previous_category, source, tags)
        bare = previous_category is not None and not any(
            tags_of(w, tags) & _NAMING for w in segment)
        if rule is None and bare and (mention.negated or negated(segment, tags)):
            # "on the table instead of the chair", "in the bin, not on the bench": the same
            # things kept from that place, which the planner needs not (`Reading.contrasts`)
            contrasts.append(replace(previous_category, receptacle=mention.receptacle,
                                     negative=True, parts=list(previous_category.parts)))
        elif rule is None and bare and rules and relative_subject and any(
                is_placing(w, tags) for w in segment):
            # "anything that gets left on the stairs goes in the basket": the first place was
            # in the relative clause that says which things; the verb after it places them
            last = rules[-1]
            last.category = ' '.join(content_words(last.span.split())) or last.category
            last.parts = [last.category]   # "left on sofa": the first place says which
            last.receptacle, last.relation = mention.receptacle, _relation(tokens, prep)
        window = (previous_end, mention.end)
        previous_end = mention.end
        if rule is None:
            continue
        rule.relation = _relation(tokens, prep)
        rule.negative = rule.negative or mention.negated
        rule.span = _span(tokens, window, rule)
        if mention.like:
            noun = head_noun(rule)
            rule.like = ' '.join(noun if w in ELLIPSIS_ENDS else w
                                 for w in mention.like.split() if noun or w not in ELLIPSIS_ENDS)
            if not rule.like:
                continue
        rules.append(rule)
        previous_category = rule
        relative_subject = has_relative(segment, tags)
    # After the last place asked for: a place named there only locates ("in the tin on the
    # amp") or is a thing with a receptacle's name ("and the spare hooks go in there too").
    loose, not_there = tail(tokens, targets[-1].end if targets else len(tokens), tags)
    if not_there and rules:   # "... in the ottoman? no, not there": taken back
        rules[-1].negative = True
    swap, swap_receptacles, items = _swap(tokens, mentions)
    return Reading(rules, swap, swap_receptacles, items, loose if rules else [], contrasts)


def _clause_words(tokens: Sequence[str], start: int, mention, tags: Tags
                  ) -> Tuple[int, List[str]]:
    """Return (the preposition before `mention`, the words of its clause from `start`)."""
    prep = skip_back(tokens, mention.start)
    # The whole of a negative preposition ("out of") is left out of the clause; a word
    # before a place named with no preposition ("the bike helmets the left cubby") is in.
    cut = prep - negative_prep_at(tokens, prep) + 1 if mention.negated else prep
    if prep >= 0 and not mention.negated and not mention.like and \
            tokens[prep] not in TARGET_PREPS | LOCATOR_PREPS | {'up'}:
        cut = prep + 1
    if front_at(tokens, prep):
        cut = prep - len(FRONT) + 1   # "in front of"
    segment = list(tokens[start:max(cut, start)])
    # A clause never runs across a sentence end.
    for k in range(len(segment) - 1, -1, -1):
        if segment[k] in SENTENCE_END:
            segment = segment[k + 1:]
            break
    return prep, without_place_relative(segment, tags)


def _swap(tokens: Sequence[str], mentions) -> Tuple[bool, List[str], List[str]]:
    """Return (whether the text asks to swap, the receptacles, the two groups it names)."""
    swap = any(cue in ' '.join(tokens) for cue in SWAP_CUES)
    span = _swap_span(tokens) if swap else None
    receptacles = [m.receptacle for m in mentions if m.receptacle
                   and (span is None or span[0] <= m.start < span[1])]
    return swap, receptacles, _swap_items(tokens, mentions, span) if span else []


def _swap_span(tokens: Sequence[str]) -> Optional[Tuple[int, int]]:
    """Return the words a one-word swap cue governs: up to its sentence's end or a bracket."""
    cue = next((k for k, t in enumerate(tokens) if t in SWAP_CUES), None)
    if cue is None:
        return None
    end = next((k for k in range(cue + 1, len(tokens))
                if tokens[k] in SENTENCE_END or tokens[k] in ('(', ')')), len(tokens))
    return cue + 1, end


def _swap_items(tokens: Sequence[str], mentions, span: Tuple[int, int]) -> List[str]:
    """Return the two groups a swap names ("switch the mugs n the glasses"), else []."""
    named = {k for m in mentions for k in range(m.start, m.end)}
    groups: List[List[str]] = [[]]
    for k in range(*span):
        if tokens[k] in SWAP_JOINS or tokens[k] in PART_BREAK:
            if groups[-1]:
                groups.append([])
        elif k not in named:
            groups[-1].append(tokens[k])
    phrases = [' '.join(content_words(g)) for g in groups]
    phrases = [p for p in phrases if p]
    return phrases if len(phrases) == 2 else []


def _relation(tokens: Sequence[str], prep: int) -> str:
    """Return the spatial relation the preposition at `prep` names ('at' for in/on/to)."""
    if prep < 0:
        return 'at'
    if front_at(tokens, prep):
        return 'front'
    return RELATIONS.get(tokens[prep], RELATIONS.get(tokens[prep - 1], 'at')
                         if prep and tokens[prep] in ('to', 'of') else 'at')


def _span(tokens: Sequence[str], window: Tuple[int, int], rule: Rule) -> str:
    """Return the words of `window` from the first word of the rule's objects on."""
    start, end = window
    words = {w for p in rule.phrases for w in p.split()}
    first = next((k for k in range(start, end) if tokens[k] in words), start)
    out = [t for t in tokens[first:end] if t not in SENTENCE_END]
    return ' '.join(out).replace(' ,', ',').strip(' ,;:')


def _split_parts(segment: Sequence[str]) -> List[List[str]]:
    parts: List[List[str]] = [[]]
    for token in segment:
        if token in PART_BREAK or token in DISCOURSE_BREAK:
            if parts[-1]:
                parts.append([])
            continue
        parts[-1].append(token)
    return [p for p in parts if p]


def _read_clause(segment: Sequence[str], receptacle: str, previous: Optional[Rule],
                 source: int, tags: Tags) -> Optional[Rule]:
    """Return the rule of one clause, or None when it names no objects."""
    examples: List[str] = []
    picked = _pick_part(_split_parts(segment), examples, tags)
    if picked is None:
        return None  # "so nothing spills on the desk"
    chosen, flags_text = picked
    if chosen is None:
        if previous is None or not any(t in PRONOUNS for t in segment):
            return None
        rule = Rule(previous.category, receptacle, list(previous.parts), previous.kind,
                    False, list(previous.examples), source)
        rule.negative = negated(segment, tags)
        return rule
    words = fold_filler_phrases(apposition(subject(after_placing_verb(chosen, tags))))
    negative = negated(flags_text, tags)
    outside, at = _not_kind(words)
    if outside:
        # "anything that isn't formal": everything but that kind, not a negated rule (a
        # negation before "anything" still negates: "don't put anything that isn't ...")
        lead = chosen[:chosen.index(words[at])] if words[at] in chosen else words[:at]
        return Rule(' '.join(outside), receptacle, [' '.join(outside)], 'non',
                    negated(lead, tags), examples, source)
    kind, out, exclude = _scan_exclusion(words)
    content = content_words(out)
    if kind == 'non':
        category, parts, kind = _non_category(content, exclude, chosen)
        return Rule(category, receptacle, parts, kind, negative, examples, source)
    kind, content = _other_or_else(content)
    content = content_only(content, tags)
    if PRO_FORMS.intersection(content):
        noun = antecedent(previous, tags)
        content = [x for w in content for x in (noun if w in PRO_FORMS else [w])]
    content = [w for w in content if w not in PRONOUNS]
    if not content and kind == 'plain':
        return None
    category = ' '.join(content)
    return Rule(category, receptacle, category_parts(content), kind, negative, examples,
                source)


def _pick_part(parts: Sequence[List[str]], examples: List[str], tags: Tags
               ) -> Optional[Tuple[Optional[List[str]], List[str]]]:
    """Return (the part naming the objects or None, the part whose flags count).

    Parts are read from the last; named examples are added to `examples` on the way. Return
    None for a clause about nothing ("so nothing spills on the desk"). A comma list is one
    part ("the stapler, the tape and the glue").
    """
    chosen: Optional[List[str]] = None
    verb_part: Optional[List[str]] = None
    for index in range(len(parts) - 1, -1, -1):
        part = parts[index]
        if is_example_list(part):
            examples.extend(example_names(part))
            continue
        part, named = split_examples(part)
        examples.extend(named)
        content = content_words(part)
        if not content:
            continue
        if content[0] in ('nothing', 'none'):
            return None
        if verb_part is None:
            verb_part = part
        if all(t in PRONOUNS for t in content):
            continue
        if chosen is None and qualifier_only(content) and len(parts) > 1:
            continue  # "dresses, light or dark, hang in": the noun is in another part
        start = list_start(parts, index, tags)
        chosen = part if start is None else [w for p in parts[start:index] for w in p + [
            'and']] + part
        break
    return chosen, verb_part or []


def _scan_exclusion(words: Sequence[str]) -> Tuple[str, List[str], List[str]]:
    """Return (kind, kept words, excluded words) of 'non-food items', 'everything except food'."""
    kind = 'plain'
    exclude: List[str] = []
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
            exclude.extend(content_words(words[k + 1:]))
            break
        out.append(word)
        k += 1
    return kind, out, exclude


def _non_category(content: Sequence[str], exclude: Sequence[str],
                  chosen: Sequence[str]) -> Tuple[str, List[str], str]:
    """Return (category, parts, kind) of a "non-X" clause: an exclusion, or a kind."""
    rest = [w for w in content if w not in load_vocabulary().generic_nouns]
    if exclude and rest:
        # "non-perishable food": a kind of food, not an exclusion.
        words_kept = [w for w in chosen if w not in load_vocabulary().generic_nouns]
        category = ' '.join(content_words(words_kept))
        return category, [category], 'plain'
    category = ' '.join(exclude) if exclude else ' '.join(rest)
    return category, [category] if category else [], 'non'


def _other_or_else(content: List[str]) -> Tuple[str, List[str]]:
    """Return (kind, content) of "other X" ('other') and "everything else" ('else') clauses."""
    kind = 'plain'
    generic = load_vocabulary().generic_nouns
    if 'other' in content or 'others' in content:
        kind = 'other'
        content = [w for w in content if w not in ('other', 'others')]
        if all(w in generic or w in ELSE_WORDS for w in content):
            kind, content = 'else', []
    if any(w in ELSE_WORDS - {'everything', 'anything'} for w in content) or \
            content in (['everything'], ['anything']):
        rest = content_words([w for w in content if w not in ELSE_WORDS and w not in generic])
        kind = 'other' if rest else 'else'
        content = rest
    return kind, content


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
            rest = [w for w in content_words(words[j + 1:]) if w not in ('a', 'an')]
            if rest:
                return rest, k
    return [], 0
