"""The categories a clause's object phrase names: "books and magazines" is two of them.

Coordinated words share the last noun when they are its modifiers ("large and heavy items"),
not when they are kinds side by side ("tea and coffee", both poles of one attribute axis).
"""

from __future__ import annotations

import functools
from typing import Dict, FrozenSet, List, Sequence, Tuple

from planner_pkg.core.language.lexicon import lexicon_data
from planner_pkg.core.language.morphology import base_form, noun_lemma
from planner_pkg.core.language.vocabulary import load_vocabulary

__all__ = ['category_parts', 'fold_filler_phrases', 'leading_attributes']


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
    """Return the attribute words that open `group` before its noun ("small" of "small pots").

    A comparative counts as its base ("bigger" of "bigger boxes").
    """
    k = 0
    while k < len(group) - 1 and (group[k] in adjectives or base_form(group[k]) in adjectives):
        k += 1
    return list(group[:k])


@functools.lru_cache(maxsize=1)
def _filler_synonyms() -> Tuple[Tuple[Tuple[str, ...], str], ...]:
    """Return the lexicon's object synonyms that hold a filler word, longest first.

    ("need washing" -> "dirty"): the reader drops fillers ("need"), so such a phrase is
    folded to its group's first word before, or its meaning is lost.
    """
    fillers = load_vocabulary().fillers
    out = []
    for group in lexicon_data()['synonyms']:
        for entry in group[1:]:
            words = entry.split()
            if len(words) > 1 and any(w in fillers for w in words):
                out.append((tuple(noun_lemma(w) for w in words), group[0]))
    return tuple(sorted(out, key=lambda pair: -len(pair[0])))


def fold_filler_phrases(words: Sequence[str]) -> List[str]:
    """Return `words` with each synonym phrase that holds a filler word folded (see above)."""
    lemmas = [noun_lemma(w) for w in words]
    out: List[str] = []
    k = 0
    while k < len(words):
        hit = next(((len(p), head) for p, head in _filler_synonyms()
                    if tuple(lemmas[k:k + len(p)]) == p), None)
        if hit:
            out.append(hit[1])
            k += hit[0]
        else:
            out.append(words[k])
            k += 1
    return out
