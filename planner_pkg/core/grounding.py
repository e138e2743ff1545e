"""Ground every name an LLM wrote to a name of the scene.

Each object and receptacle is matched exactly, then after normalisation (case, quotes,
articles, punctuation, a plural "s"), then by spelling (a typo), then to the nearest scene
name by MiniLM cosine when it clears a threshold and is not a near tie. Calls with unknown
names are dropped, so are repeated objects (the first call wins); every repair is recorded.
"""

from __future__ import annotations

from dataclasses import dataclass, field
import difflib
import logging
import re
from typing import Dict, List, Mapping, Optional, Sequence, Tuple
import unicodedata

from planner_pkg.core.types import Placement, Repair

LOG = logging.getLogger(__name__)

_ARTICLES = {'the', 'a', 'an', 'my', 'your', 'our', 'their', 'some'}


def normalise(name: str) -> str:
    """Return a comparison key: lower case, no quotes/punctuation/articles, singular last word."""
    text = unicodedata.normalize('NFKC', name).lower()
    text = re.sub(r'[_\-/]', ' ', text)
    text = re.sub(r"[^\w\s']", ' ', text).replace("'", '')
    words = text.split()
    while words and words[0] in _ARTICLES and len(words) > 1:
        words = words[1:]
    if words:
        last = words[-1]
        if len(last) > 3 and (last.endswith(('ches', 'shes')) or
                              last.endswith('es') and last[-3] in 'sxz'):
            words[-1] = last[:-2]
        elif len(last) > 3 and last.endswith('s') and not last.endswith('ss'):
            words[-1] = last[:-1]
    return ' '.join(words)


@dataclass
class GroundingResult:
    """The grounded plan: object -> receptacle, the objects left without one, the repairs."""

    assignments: Dict[str, str] = field(default_factory=dict)
    missing: List[str] = field(default_factory=list)
    repairs: List[Repair] = field(default_factory=list)

    def add(self, kind: str, detail: str) -> None:
        """Record one repair."""
        self.repairs.append(Repair(kind, detail))


class Grounder:
    """Map free-form names onto the scene's names (exact, normalised, then by embedding)."""

    def __init__(self, embedder=None, threshold: float = 0.75,
                 object_threshold: float = 0.85, margin: float = 0.05,
                 spelling: float = 0.85, use_embeddings: bool = True) -> None:
        """Use `embedder` (default: the shared MiniLM, loaded only when a name needs it).

        `threshold` / `object_threshold` are the cosines a receptacle / an object name must
        reach; `margin` is how far the best must lead the second; `spelling` is the
        character-level ratio that accepts a misspelling.
        """
        self._embedder = embedder
        self.threshold = float(threshold)
        self.object_threshold = float(object_threshold)
        self.margin = float(margin)
        self.spelling = float(spelling)
        self.use_embeddings = use_embeddings

    @property
    def embedder(self):
        """Return the embedder, loading the shared one on first use."""
        if self._embedder is None:
            from planner_pkg.core.embeddings import shared_embedder
            self._embedder = shared_embedder()
        return self._embedder

    def match(self, name: str, candidates: Sequence[str],
              threshold: Optional[float] = None) -> Tuple[Optional[str], str, float]:
        """Return (scene name or None, how it matched, similarity) for one written name."""
        threshold = self.threshold if threshold is None else threshold
        if name in candidates:
            return name, 'exact', 1.0
        key = normalise(name)
        same = [c for c in candidates if normalise(c) == key]
        if len(set(same)) == 1:
            return same[0], 'normalised', 1.0
        spelled = _closest_spelling(key, candidates, self.spelling)
        if spelled is not None:
            return spelled
        if not self.use_embeddings or not candidates or not key:
            return None, 'unknown', 0.0
        try:
            sims = self.embedder.similarity([name], list(candidates))[0]
        except (RuntimeError, OSError) as exc:  # model missing: no embedding step
            LOG.warning('grounding by embedding is off: %s', exc)
            self.use_embeddings = False
            return None, 'unknown', 0.0
        order = sims.argsort()[::-1]
        best = float(sims[order[0]])
        second = float(sims[order[1]]) if len(order) > 1 else -1.0
        if best >= threshold and best - second >= self.margin:
            return candidates[int(order[0])], 'embedding', best
        return None, 'ambiguous' if best >= threshold else 'unknown', best

    def ground(self, placements: Sequence[Placement], objects: Sequence[str],
               receptacles: Sequence[str],
               already: Optional[Mapping[str, str]] = None) -> GroundingResult:
        """Return the valid assignments of `placements` to the scene, and what is missing.

        `already` holds assignments decided before (a re-ask only fills the gaps).
        """
        result = GroundingResult(assignments=dict(already or {}))
        objects = list(objects)
        receptacles = list(receptacles)
        for p in placements:
            obj, how_o, sim_o = self.match(p.object_name, objects, self.object_threshold)
            if obj is None:
                result.add('dropped_unknown', f'object "{p.object_name}" is not in the scene '
                           f'({how_o}, best similarity {sim_o:.2f})')
                continue
            rec, how_r, sim_r = self.match(p.receptacle, receptacles)
            if rec is None:
                result.add('dropped_unknown', f'receptacle "{p.receptacle}" for "{obj}" is not in '
                           f'the scene ({how_r}, best similarity {sim_r:.2f})')
                continue
            if how_o != 'exact':
                result.add('grounded', f'object "{p.object_name}" -> "{obj}" ({how_o}'
                           + (f', {sim_o:.2f})' if how_o in ('embedding', 'spelling') else ')'))
            if how_r != 'exact':
                result.add('grounded', f'receptacle "{p.receptacle}" -> "{rec}" ({how_r}'
                           + (f', {sim_r:.2f})' if how_r in ('embedding', 'spelling') else ')'))
            if obj in result.assignments:
                kept = result.assignments[obj]
                result.add('dropped_duplicate', f'"{obj}" placed again in "{rec}"; kept "{kept}"')
                continue
            result.assignments[obj] = rec
        result.missing = [o for o in dict.fromkeys(objects) if o not in result.assignments]
        return result


def _closest_spelling(key: str, candidates: Sequence[str],
                      ratio: float) -> Optional[Tuple[str, str, float]]:
    """Return the one candidate spelt like `key` (a typo away), or None."""
    scored = sorted(((difflib.SequenceMatcher(None, key, normalise(c)).ratio(), c)
                     for c in dict.fromkeys(candidates)), reverse=True)
    if not scored or scored[0][0] < ratio:
        return None
    if len(scored) > 1 and scored[1][0] >= ratio:
        return None
    return scored[0][1], 'spelling', scored[0][0]
