"""Receptacles a request names that the scene does not have ("the dishwasher", none here).

Only a phrase whose head is a receptacle noun (the lexicon's, plus the appliances below) is
judged: "away", "where it belongs" or "the usual spot" name no receptacle. A phrase is in the
scene when, after folding synonyms through the lexicon ("couch" -> "sofa", "cupboard" ->
"cabinet"), any content word of it (its head or a modifier: "bin 2", "left drawer", "toy box"
for a scene's "toy bin") is a word of some scene receptacle, or MiniLM puts it within the
gate's scene-receptacle threshold of one. So a receptacle of a kind the scene has is never
refused here, only one of a kind the scene lacks, or a number the scene does not give a kind
it numbers ("bin 4" where the scene has bins 1 to 3).
"""

from __future__ import annotations

import re
from typing import Callable, FrozenSet, List, Sequence, Set, Tuple

from planner_pkg.core.language.words import SIDE_WORDS
from planner_pkg.gate.compare import name_stems, receptacle_stems
from planner_pkg.gate.reading import Request
from planner_pkg.gate.text import Lexicon, fold

# Receptacle-like heads the gate's lexicon does not list (appliances and a child's places).
APPLIANCES = frozenset({'oven', 'microwave', 'stove', 'dryer', 'washer', 'machine', 'toaster',
                        'cooler', 'crib', 'playpen', 'jar', 'tin', 'bag'})


def _words(words: Sequence[str], lexicon: Lexicon) -> List[str]:
    key = [w for w in receptacle_stems(words) if not w.isdigit()]
    folded = fold(key, lexicon.receptacle_synonyms, lexicon.max_phrase)
    return list(fold(folded, lexicon.synonyms, lexicon.max_phrase))


def judged_phrases(request: Request, lexicon: Lexicon) -> List[str]:
    """Return the receptacle phrases of `request`'s placements that name a receptacle noun."""
    nouns = lexicon.receptacle_nouns | APPLIANCES
    out: List[str] = []
    for assignment in request.assignments:
        words = [w for w in receptacle_stems(assignment.receptacle) if not w.isdigit()]
        if assignment.negated or not words or words[-1] not in nouns:
            continue
        if assignment.receptacle_text not in out:
            out.append(assignment.receptacle_text)
    return out


_PREP = r'(?:in|into|inside|on|onto|at|under|underneath|beneath|beside|by|near|next to|behind|' \
        r'above|over|below|to|2)'
_DET = r'(?:(?:the|a|an|my|our|that|this)\s+)?'


def _placed_into(phrase: str, text: str) -> bool:
    """Return True when `text` puts things at `phrase` after a preposition ("in the X")."""
    return re.search(rf'\b{_PREP}\s+{_DET}{re.escape(phrase)}\b', text) is not None


def _locates(phrase: str, text: str, scene: Sequence[str]) -> bool:
    """Return True when `phrase` only says where a scene receptacle is ("the jar on the X")."""
    names = '|'.join(re.escape(n.lower()) for n in scene)
    return re.search(rf'\b(?:{names})\s+{_PREP}\s+{_DET}{re.escape(phrase)}\b', text) is not None


def missing_receptacles(phrases: Sequence[str], scene: Sequence[str], lexicon: Lexicon,
                        similarity: Callable[[str, str], float], threshold: float,
                        text: str = '') -> List[str]:
    """Return the `phrases` (from `judged_phrases`) that name no receptacle of `scene`.

    With the request's `text` (normalised, as parsed), a phrase counts only when a preposition
    puts things there ("in the cans" is a place, "the cans crate two" is not) and not when it
    only locates a scene receptacle ("the knife block on the counter").
    """
    if not scene:
        return []
    if text:
        low = text.lower()
        phrases = [p for p in phrases if _placed_into(p, low) and not _locates(p, low, scene)]
    scene_words: Set[str] = set()
    for name in scene:
        scene_words.update(_words(name.lower().split(), lexicon))
    content: FrozenSet[str] = frozenset(scene_words) - SIDE_WORDS
    missing = []
    for phrase in phrases:
        if _wrong_number(phrase, scene, lexicon):
            missing.append(phrase)
            continue
        words = set(_words(phrase.split(), lexicon)) - SIDE_WORDS
        if words & content:
            continue
        if max((similarity(phrase, name) for name in scene), default=0.0) >= threshold:
            continue
        missing.append(phrase)
    return missing


def _numbered(name: str, lexicon: Lexicon) -> Tuple[Tuple[str, ...], str]:
    """Return (folded words without digits, the digit) of a name like "bin 2" ('' if none)."""
    stems = name_stems(name)
    digits = [w for w in stems if w.isdigit()]
    return tuple(_words(list(stems), lexicon)), (digits[0] if len(digits) == 1 else '')


def _wrong_number(phrase: str, scene: Sequence[str], lexicon: Lexicon) -> bool:
    """Return True for "bin 4" when the scene numbers its bins and has no bin 4."""
    words, number = _numbered(phrase, lexicon)
    if not number:
        return False
    numbers = {n for w, n in (_numbered(name, lexicon) for name in scene) if w == words and n}
    return bool(numbers) and number not in numbers


def describe(missing: Sequence[str], scene: Sequence[str]) -> str:
    """Return the sentence for a refusal: what is missing and what the scene has."""
    names = ', '.join(sorted(dict.fromkeys(scene)))
    what = ' or '.join(f'"{m}"' for m in missing)
    return f'the scene has no {what}; its receptacles are: {names}'
