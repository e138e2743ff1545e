"""Receptacle mentions of a preference text, grounded to the scene's receptacle names.

A mention is found by its head noun (with plurals and synonyms) and the modifiers around it,
by a modifier alone after a target preposition ("in the right one"), or as "the same place as
the Y"; a mention is a target unless it only locates another ("the tray on the desk").
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Dict, List, Sequence, Set, Tuple

from planner_pkg.core.language.vocabulary import load_vocabulary
from planner_pkg.core.language.words import (
    DETERMINERS,
    ELLIPSIS_ENDS,
    LOCATOR_PREPS,
    MODALS,
    PART_BREAK,
    RELATIVE_WORDS,
    SENTENCE_END,
    TARGET_PREPS,
    content_words,
    front_at,
    negative_prep_at,
    singular,
    tokenize,
)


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
    negated: bool = False  # after a negative preposition: "off the table", "out of the sink"
    partial: bool = False  # some of the name's modifiers are not there ("the can": "trash can")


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
    return [t for t in tokenize(name) if t not in PART_BREAK and t not in SENTENCE_END]


def find_mentions(tokens: Sequence[str], receptacles: Sequence[str]) -> List[Mention]:
    """Return the receptacle mentions of `tokens`, grounded to scene names, in text order."""
    candidates: List[Mention] = []
    for name in receptacles:
        candidates += _head_mentions(tokens, name)
    candidates += _elliptic_mentions(tokens, receptacles)
    references = _reference_mentions(tokens)
    # "on the same shelf as the plates": the shelf is the reference's, not a scene shelf
    inside = {k for m in references for k in range(m.start, list(tokens).index('as', m.start))}
    candidates = [m for m in candidates if m.head not in inside]
    # Greedy: best-scoring, longest mentions first; no two mentions share a token.
    candidates.sort(key=lambda m: (-m.score, -(m.end - m.start), m.start))
    taken: List[Mention] = []
    for mention in candidates:
        if mention.score <= 0:
            continue
        if any(mention.start < t.end and t.start < mention.end for t in taken):
            continue
        taken.append(mention)
    for mention in references:
        if not any(mention.start < t.end and t.start < mention.end for t in taken):
            taken.append(mention)
    taken.sort(key=lambda m: m.start)
    _mark_targets(tokens, taken)
    # A part of a name where no place is asked for is not the place: "put the cans in the
    # trash can" names the trash can once.
    taken = [m for m in taken if m.target or not m.partial]
    if not any(m.target for m in taken):
        _bare_target(tokens, taken)
    _telegraphic_targets(tokens, taken)
    return taken


def _telegraphic_targets(tokens: Sequence[str], taken: Sequence[Mention]) -> None:
    """Make a mention a target when its part is "things place" ("..., dead leaves compost bin").

    The part (between commas or sentence ends) holds no other mention, opens with the things
    and ends with the place, with no preposition before it: the notes style.
    """
    breaks = PART_BREAK | SENTENCE_END
    for k, mention in enumerate(taken):
        if mention.target or mention.like:
            continue
        first = _name_start(tokens, mention)
        before = skip_back(tokens, first)
        if before < 0 or tokens[before] in TARGET_PREPS | LOCATOR_PREPS | breaks:
            continue
        start = next((j for j in range(before, -1, -1) if tokens[j] in breaks), -1)
        if k and taken[k - 1].end > start:
            continue
        if mention.end < len(tokens) and tokens[mention.end] not in breaks:
            continue
        if content_words([t for t in tokens[start + 1:before + 1] if t.isalnum()]):
            mention.start, mention.target = first, True


def _name_start(tokens: Sequence[str], mention: Mention) -> int:
    """Return where the scene name itself starts in a mention's phrase.

    The phrase may have taken the things before the name as modifiers ("dead leaves
    compost bin"): the name starts at its first word.
    """
    words = _receptacle_words(mention.receptacle)
    return next((j for j in range(mention.start, mention.head + 1)
                 if any(_same_word(tokens[j], w) for w in words)), mention.head)


def _bare_target(tokens: Sequence[str], taken: Sequence[Mention]) -> None:
    """Make the last mention a target when things come right before it, no preposition.

    "the bike helmets the left cubby", "scarves: basket": a request with no target
    preposition anywhere that names things and then a place means the things go there.
    """
    for mention in reversed(taken):
        before = skip_back(tokens, mention.start)
        if before < 0 or tokens[before] in TARGET_PREPS | LOCATOR_PREPS or \
                tokens[before] in SENTENCE_END:
            continue
        start = next((k for k in range(before, -1, -1) if tokens[k] in SENTENCE_END), -1)
        first = _name_start(tokens, mention)
        if first > mention.start:
            before = first - 1
        if content_words([t for t in tokens[start + 1:before + 1] if t.isalnum()]):
            mention.start, mention.target = first, True
            return


def _head_mentions(tokens: Sequence[str], name: str) -> List[Mention]:
    """Return the candidate mentions of receptacle `name` at each token naming its head noun."""
    words = _receptacle_words(name)
    if not words:
        return []
    heads = [i for i, w in enumerate(words) if not w.isdigit()]
    head_word = words[heads[-1]] if heads else words[-1]
    modifiers = [w for w in words if w != head_word]
    out = []
    for i, token in enumerate(tokens):
        strength = _same_word(token, head_word)
        if not strength:
            continue
        start, end = _noun_phrase(tokens, i)
        window = list(range(start, i)) + list(range(i + 1, end))
        # Also look past a locating preposition: "the drawer inside the closet".
        after = _locator_tail(tokens, end)
        matched, used = _match_modifiers(tokens, modifiers, window, after)
        unmatched = len(modifiers) - matched
        if any(w.isdigit() for w in modifiers) and not any(
                tokens[j].isdigit() for j in used):
            unmatched += 2  # 'cabinet 1' must not match 'cabinet 2'
        span_end = max([end] + [j + 1 for j in used])
        score = strength + matched - 0.5 * unmatched
        # A modifier found past a locating preposition ("the drawer inside the closet") is
        # weaker evidence than one in the phrase: "the cans in the trash can" names the can.
        score -= 0.25 * len(used & set(after))
        out.append(Mention(start, span_end, i, name, score, partial=unmatched > 0))
    return out


def _match_modifiers(tokens: Sequence[str], modifiers: Sequence[str], window: Sequence[int],
                     after: Sequence[int]) -> Tuple[float, Set[int]]:
    """Return (how many modifiers were found, their positions): in `window`, else `after`."""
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
    return matched, used


def _mark_targets(tokens: Sequence[str], taken: Sequence[Mention]) -> None:
    """Set `target` of each mention: after a target preposition and not only a locator."""
    for k, mention in enumerate(taken):
        if mention.like:
            continue  # "the same place as the Y" is always where the clause goes
        before = skip_back(tokens, mention.start)
        prep = tokens[before] if before >= 0 else ''
        mention.negated = before >= 0 and negative_prep_at(tokens, before) > 0
        mention.target = prep in TARGET_PREPS or prep == 'up' or mention.negated or \
            front_at(tokens, before)
        if k and mention.target:
            previous = taken[k - 1]
            between = [t for t in tokens[previous.end:mention.start] if t not in DETERMINERS]
            if previous.target and all(t in LOCATOR_PREPS for t in between) and between:
                mention.target = False  # "the tray on the desk": the desk only locates the tray
            relative = [t for t in tokens[previous.end:before] if t not in PART_BREAK]
            if relative and relative[0] in {'which', 'that', 'where'} and \
                    all(t in RELATIVE_WORDS for t in relative):
                mention.target = False


def _reference_mentions(tokens: Sequence[str]) -> List[Mention]:
    """Return "(in) the same place as the metal ones" as a mention of wherever those go.

    The words after "as" (up to the end of the part) name the category to follow.
    """
    out = []
    for i, token in enumerate(tokens):
        if token != 'same':
            continue
        j = next((k for k in range(i + 1, min(i + 4, len(tokens))) if tokens[k] == 'as'), None)
        if j is None or any(t in PART_BREAK | SENTENCE_END for t in tokens[i + 1:j]):
            continue
        end = j + 1
        while end < len(tokens) and tokens[end] not in PART_BREAK | SENTENCE_END | {
                'and', 'but', 'so', 'then'} | MODALS:
            end += 1
        like = [t for t in content_words(tokens[j + 1:end])
                if t not in ('go', 'goes', 'are', 'is')]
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
        before = skip_back(tokens, i)
        if before < 0:
            continue
        # "goes up top": an adverb of place names the one receptacle with that modifier
        if not (tokens[before] == 'up' and before == i - 1) and (
                tokens[before] not in TARGET_PREPS or before == i - 1):
            continue
        end = i + 1
        if end < len(tokens) and tokens[end] in ELLIPSIS_ENDS:
            end += 1
        elif end < len(tokens) and tokens[end] not in PART_BREAK | SENTENCE_END | {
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
                or previous in PART_BREAK or previous in SENTENCE_END or previous == 'and'):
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
        if token in PART_BREAK or token in SENTENCE_END or token in TARGET_PREPS or \
                token in {'and', 'or'}:
            break
        out.append(j)
        j += 1
    return out


def skip_back(tokens: Sequence[str], start: int) -> int:
    """Return the index of the word before a noun phrase and its determiners."""
    j = start - 1
    while j >= 0 and tokens[j] in DETERMINERS:
        j -= 1
    return j
