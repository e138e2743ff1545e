"""The one lexicon of the language layer: every hand-written word list, from `lexicon.yaml`.

Readers take the sections they need from `lexicon_data()`; nothing else holds a word list of
its own. `receptacle_word_synonyms` is the word-by-word view of the receptacle synonyms (for
readers that match one word at a time).
"""

from __future__ import annotations

import functools
import os
from typing import Any, Dict, Mapping, Optional, Set, Tuple

import yaml

__all__ = ['LEXICON_FILE', 'lexicon_data', 'receptacle_word_synonyms']

LEXICON_FILE = os.path.join(os.path.dirname(os.path.abspath(__file__)), 'lexicon.yaml')


@functools.lru_cache(maxsize=8)
def lexicon_data(path: Optional[str] = None) -> Mapping[str, Any]:
    """Return the sections of the lexicon at `path` (default: the shipped one), cached."""
    with open(path or LEXICON_FILE, encoding='utf-8') as handle:
        data = yaml.safe_load(handle) or {}
    if not isinstance(data, dict):
        raise ValueError(f'lexicon {path or LEXICON_FILE}: expected a mapping of sections')
    _no_booleans(data, path or LEXICON_FILE, [])
    return data


def _no_booleans(value: Any, path: str, where: list) -> None:
    """Raise when YAML read a word as a boolean (unquoted on, off, yes, no in YAML 1.1)."""
    if isinstance(value, bool):
        place = '/'.join(str(w) for w in where)
        raise ValueError(f'lexicon {path}: {place} is the boolean {value}; quote the word')
    items = value.items() if isinstance(value, dict) else enumerate(value) \
        if isinstance(value, list) else ()
    for key, item in items:
        if isinstance(key, bool):
            raise ValueError(f'lexicon {path}: key {key} is a boolean; quote the word')
        _no_booleans(item, path, where + [key])


@functools.lru_cache(maxsize=8)
def receptacle_word_synonyms(path: Optional[str] = None) -> Dict[str, Tuple[str, ...]]:
    """Return word -> the single words that may name the same receptacle.

    One-word members of a synonym group name each other; a `receptacle_related` word and each
    of its narrower words name each other, but those narrower words are not thereby synonyms
    of one another.
    """
    data = lexicon_data(path)
    out: Dict[str, Set[str]] = {}
    for group in data.get('receptacle_synonyms') or ():
        words = [str(w).lower() for w in group if ' ' not in str(w)]
        for word in words:
            out.setdefault(word, set()).update(w for w in words if w != word)
    for word, narrower in (data.get('receptacle_related') or {}).items():
        for other in narrower:
            out.setdefault(str(word), set()).add(str(other))
            out.setdefault(str(other), set()).add(str(word))
    return {word: tuple(sorted(others)) for word, others in out.items()}
