"""Receptacles a request names that the scene does not have ("the dishwasher", none here).

Only a phrase whose head is a receptacle noun (the lexicon's, plus the appliances below) is
judged: "away", "where it belongs" or "the usual spot" name no receptacle. A phrase is in the
scene when, after folding synonyms through the lexicon ("couch" -> "sofa", "cupboard" ->
"cabinet"), any content word of it (its head or a modifier: "bin 2", "left drawer", "toy box"
for a scene's "toy bin") is a word of some scene receptacle, or MiniLM puts it within the
gate's scene-receptacle threshold of one. So a receptacle of a kind the scene has is never
refused here, only one of a kind the scene lacks.
"""

from __future__ import annotations

from typing import Callable, FrozenSet, List, Sequence, Set

from planner_pkg.gate.compare import receptacle_stems
from planner_pkg.gate.parsing import Request
from planner_pkg.gate.text import Lexicon, fold
from planner_pkg.gate.words import SIDE_WORDS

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
        words = receptacle_stems(assignment.receptacle)
        if assignment.negated or not words or words[-1] not in nouns:
            continue
        if assignment.receptacle_text not in out:
            out.append(assignment.receptacle_text)
    return out


def missing_receptacles(phrases: Sequence[str], scene: Sequence[str], lexicon: Lexicon,
                        similarity: Callable[[str, str], float], threshold: float) -> List[str]:
    """Return the `phrases` (from `judged_phrases`) that name no receptacle of `scene`."""
    if not scene:
        return []
    scene_words: Set[str] = set()
    for name in scene:
        scene_words.update(_words(name.lower().split(), lexicon))
    content: FrozenSet[str] = frozenset(scene_words) - SIDE_WORDS
    missing = []
    for phrase in phrases:
        words = set(_words(phrase.split(), lexicon)) - SIDE_WORDS
        if words & content:
            continue
        if max((similarity(phrase, name) for name in scene), default=0.0) >= threshold:
            continue
        missing.append(phrase)
    return missing


def describe(missing: Sequence[str], scene: Sequence[str]) -> str:
    """Return the sentence for a refusal: what is missing and what the scene has."""
    names = ', '.join(sorted(dict.fromkeys(scene)))
    what = ' or '.join(f'"{m}"' for m in missing)
    return f'the scene has no {what}; its receptacles are: {names}'
