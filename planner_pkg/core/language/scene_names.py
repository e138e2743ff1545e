"""Name a receptacle as the scene does: "the armoire" -> "the closet", "toy chest" -> "toy box".

People name a receptacle by any of its synonyms; the scene names it once. Where a request uses
a receptacle synonym (the lexicon's `receptacle_synonyms`) that the scene does not have, and
exactly one word of that synonym group ends a scene receptacle's name, the request is rewritten
to that word, so every reader grounds it alike. Only a receptacle position counts: the phrase
follows a placement preposition within a few words ("in the big armoire"), so an object that
shares a word with a receptacle ("put the trash in the bin") is left alone.
"""

from __future__ import annotations

import functools
from typing import Dict, List, Optional, Sequence, Tuple

from planner_pkg.core.language.lexicon import lexicon_data

__all__ = ['scene_synonyms']

Phrase = Tuple[str, ...]
_REACH = 3   # words between the preposition and the receptacle phrase (the, big, old ...)


@functools.lru_cache(maxsize=256)
def _table(receptacles: Tuple[str, ...]) -> Dict[Phrase, Phrase]:
    """Return synonym phrase -> the scene's word for it, for this scene's receptacles."""
    names = [tuple(r.lower().split()) for r in receptacles]
    tails = {name[-k:] for name in names for k in range(1, len(name) + 1)}
    inside = {name[i:j] for name in names for i in range(len(name))
              for j in range(i + 1, len(name) + 1)}
    table: Dict[Phrase, Phrase] = {}
    for group in lexicon_data().get('receptacle_synonyms') or ():
        variants = [tuple(str(v).lower().split()) for v in group]
        present = [v for v in variants if v in tails]
        if len(present) != 1:
            continue   # none, or the scene holds two of them as distinct receptacles
        for variant in variants:
            if variant not in inside and variant not in table:
                table[variant] = present[0]
    return table


def _after_preposition(words: Sequence[str], start: int) -> bool:
    preps = lexicon_data()['target_prepositions']
    for k in range(start - 1, max(start - 2 - _REACH, -1), -1):
        if words[k] in preps:
            return True
        if not words[k].isalpha():
            return False
    return False


def scene_synonyms(words: Sequence[str], receptacles: Sequence[str]
                   ) -> List[Tuple[int, int, Phrase]]:
    """Return (start, end, scene words) for each receptacle synonym to rewrite in `words`.

    `words` are the request's lower-cased tokens; spans do not overlap, longest first.
    """
    table = _table(tuple(receptacles))
    if not table:
        return []
    longest = max(len(k) for k in table)
    found: List[Tuple[int, int, Phrase]] = []
    i = 0
    while i < len(words):
        hit: Optional[Tuple[int, Phrase]] = None
        for size in range(min(longest, len(words) - i), 0, -1):
            target = table.get(tuple(words[i:i + size]))
            if target is not None:
                hit = (size, target)
                break
        if hit and _after_preposition(words, i):
            found.append((i, i + hit[0], hit[1]))
            i += hit[0]
        else:
            i += 1
    return found
