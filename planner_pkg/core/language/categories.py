"""The categories a clause's object phrase names: "books and magazines" is two of them.

Coordinated words share the last noun when they are its modifiers ("large and heavy items"),
not when they are kinds side by side ("tea and coffee", both poles of one attribute axis).
"""

from __future__ import annotations

import functools
from typing import Dict, FrozenSet, List, Sequence

from planner_pkg.core.language.vocabulary import load_vocabulary

__all__ = ['category_parts', 'leading_attributes']


def category_parts(content: Sequence[str]) -> List[str]:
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
    lead = leading_attributes(groups[0], adjectives)
    parts = []
    for k, group in enumerate(groups):
        if k < len(groups) - 1 and all(w in adjectives for w in group) and \
                not _siblings(group, noun):
            group = group + [noun]
        elif k and len(group) == 1:
            group = lead + group   # "small pots and pans": small pans too
        parts.append(' '.join(group))
    return parts


def _siblings(group: Sequence[str], noun: str) -> bool:
    """Return True when `group` and `noun` are poles of one attribute axis ("tea", "coffee").

    Such words are two kinds side by side, not modifiers sharing the noun ("red and white
    wine": a colour and a drink).
    """
    axes = _axes()
    return any(axes.get(w, frozenset()) & axes.get(noun, frozenset()) for w in group)


@functools.lru_cache(maxsize=1)
def _axes() -> Dict[str, FrozenSet[str]]:
    """Return word -> the attribute axes one of whose poles it names."""
    axes: Dict[str, set] = {}
    for pole in load_vocabulary().poles:
        for word in pole.words | {pole.name}:
            axes.setdefault(word, set()).add(pole.axis)
    return {w: frozenset(a) for w, a in axes.items()}


def leading_attributes(group: Sequence[str], adjectives: FrozenSet[str]) -> List[str]:
    """Return the attribute words that open `group` before its noun ("small" of "small pots")."""
    k = 0
    while k < len(group) - 1 and group[k] in adjectives:
        k += 1
    return list(group[:k])
