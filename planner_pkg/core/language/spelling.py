"""Typo correction against the words a request can mean: the scene's and the place words.

A word is a typo candidate when English does not know it (`wordfreq`'s Zipf frequency under
`UNKNOWN_ZIPF`, i.e. rarer than about once in 30 million words) and it is long enough to
correct safely; it is replaced by the closest domain word by `rapidfuzz`'s edit ratio when
that is at least `MIN_RATIO` and no other domain word comes as close. A rare word (under
`RARE_ZIPF`) that is one letter off a domain word far more common (`CLOSE_RATIO`, `GAP_ZIPF`)
is a typo too: web text knows "countr", but not as a word anyone means.
"""

from __future__ import annotations

import functools
from typing import Iterable, Optional, Tuple

UNKNOWN_ZIPF = 1.5
RARE_ZIPF = 2.5
CLOSE_RATIO = 90.0
GAP_ZIPF = 2.0
MIN_RATIO = 80.0
MIN_LENGTH = 4


@functools.lru_cache(maxsize=65536)
def frequency(word: str) -> float:
    """Return how common `word` is in English: wordfreq's Zipf frequency (0 = unknown)."""
    from wordfreq import zipf_frequency

    return zipf_frequency(word, 'en')


def known_word(word: str) -> bool:
    """Return True when English uses `word` (any frequency above the typo threshold)."""
    return frequency(word) >= UNKNOWN_ZIPF


def correct(word: str, vocabulary: Tuple[str, ...]) -> Optional[str]:
    """Return the domain word `word` is a typo of, or None when it is not one."""
    lower = word.lower()
    if len(lower) < MIN_LENGTH or not lower.isalpha() or lower in vocabulary:
        return None
    rarity = frequency(lower)
    if rarity >= RARE_ZIPF:
        return None
    from rapidfuzz import fuzz, process

    best = process.extract(lower, vocabulary, scorer=fuzz.ratio, limit=2)
    if not best or best[0][1] < MIN_RATIO:
        return None
    if rarity >= UNKNOWN_ZIPF and (best[0][1] < CLOSE_RATIO
                                   or frequency(best[0][0]) - rarity < GAP_ZIPF):
        return None   # a rare word, but not a slip of a common one
    if len(best) > 1 and best[1][1] >= best[0][1]:
        return None  # two words as close: do not guess
    return best[0][0]


def vocabulary_of(names: Iterable[str], extra: Iterable[str] = ()) -> Tuple[str, ...]:
    """Return the sorted words of `names` (scene names) plus `extra` (place words)."""
    words = {w for name in names for w in name.lower().split() if w.isalpha()}
    words.update(w.lower() for w in extra)
    return tuple(sorted(words))
