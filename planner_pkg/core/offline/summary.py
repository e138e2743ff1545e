"""Offline preference summaries: name each receptacle's example group with a category word.

"banana, apple -> coffee table; Lego brick, toy car -> storage box" becomes "Put fruits on the
coffee table and toys in the storage box." The names are the household categories of the
shipped lexicon (`core/language/lexicon.yaml`, `categories`); an object fits a category
through the category word and its typical members, and a group is named by the category its
members fit best on average and at the weakest, less how well the other groups fit it. An
attribute shared by a whole group and absent from the others ("clean", "dark-colored",
"plastic") is named instead when the groups share a noun.
"""

from __future__ import annotations

from typing import Dict, List, Optional, Sequence

import numpy as np

from planner_pkg.core.language.vocabulary import load_vocabulary
from planner_pkg.core.language.words import singular, tokenize
from planner_pkg.core.offline.concepts import concepts
from planner_pkg.core.offline.context import Options
from planner_pkg.core.types import Placement


def offline_summary(examples: Sequence[Placement], receptacles: Sequence[str],
                    embedder=None) -> str:
    """Return a readable TidyBot-style preference sentence from example placements."""
    groups: Dict[str, List[str]] = {}
    for e in examples:
        groups.setdefault(e.receptacle, []).append(e.object_name)
    order = [r for r in receptacles if r in groups] + [r for r in groups if r not in receptacles]
    if not order:
        return ''
    if embedder is None:
        from planner_pkg.core.embeddings import shared_embedder
        embedder = shared_embedder()
    names = _group_names(groups, order, embedder)
    clauses = [f'{name} {_preposition(r)} {_article(r)}{r}' for name, r in zip(names, order)]
    if len(clauses) == 1:
        body = clauses[0]
    else:
        body = ', '.join(clauses[:-1]) + (',' if len(clauses) > 2 else '') + ' and ' + \
            clauses[-1]
    return f'Put {body}.'


def _group_names(groups: Dict[str, List[str]], order: Sequence[str], embedder) -> List[str]:
    """Return a category name for each group: fits all its members, not the other groups."""
    opt = Options()
    table = concepts(embedder, opt)
    fits = []
    for r in order:
        raw = embedder.encode(groups[r])
        templated = embedder.encode([opt.object_template.format(o) for o in groups[r]])
        fits.append(table.fits(raw, templated))
    means = np.stack([f.mean(axis=0) for f in fits])
    names: List[str] = []
    used: set = set()
    for j, r in enumerate(order):
        rival = np.delete(means, j, axis=0).max(axis=0) if len(order) > 1 else 0.0
        # The word must fit the whole group (its weakest member too), not only its centre,
        # and must not fit another group as well.
        score = _MEAN * means[j] + _WEAKEST * fits[j].min(axis=0) - _RIVAL * rival
        ranked = [int(k) for k in np.argsort(-score) if table.display[int(k)] not in used]
        chosen = _cover(fits[j], score, rival, ranked, table.display)
        word = _join([table.display[k] for k in chosen])
        attribute = _shared_attribute(groups, r)
        if attribute and attribute not in word:
            word = f'{attribute} {_noun_of(word)}'
        used.add(word)
        names.append(word)
    return names


_MEAN, _WEAKEST, _RIVAL = 0.5, 0.5, 0.5
_SPLIT_GAIN = 0.05   # a second category must improve the group's score this much
_SPLIT_SUPPORT = 2   # ... and be the better name of at least this many of its examples
_SPLIT_POOL = 10     # categories considered for a split (the best single names)
_MAX_NAMES = 3


def _cover(fit: np.ndarray, score: np.ndarray, rival: np.ndarray, ranked: Sequence[int],
           display: Sequence[str]) -> List[int]:
    """Return the categories that name a group: one, or more when one does not cover it.

    `fit` is members x categories. A group of balls and books is not named "balls": a further
    category joins when it is the better name of several examples (one example alone does not
    make a category) and the group's score (mean and weakest member fit of the best name per
    member, less the rivals' fit) rises clearly.
    """
    chosen = [ranked[0]]
    current = float(score[ranked[0]])
    pool = ranked[:_SPLIT_POOL]
    while len(chosen) < _MAX_NAMES:
        best = None
        for k in pool:
            if k in chosen or display[k] in {display[c] for c in chosen}:
                continue
            names = chosen + [k]
            own = fit[:, names]
            winner = own.argmax(axis=1)
            if min(int((winner == n).sum()) for n in range(len(names))) < _SPLIT_SUPPORT:
                continue
            covered = own.max(axis=1)
            against = float(np.max(rival[names])) if np.ndim(rival) else 0.0
            value = _MEAN * covered.mean() + _WEAKEST * covered.min() - _RIVAL * against
            if value >= current + _SPLIT_GAIN and (best is None or value > best[0]):
                best = (value, k)
        if best is None:
            break
        current, k = best
        chosen.append(k)
    return chosen


def _join(words: Sequence[str]) -> str:
    """Return "a", "a and b" or "a, b and c"."""
    words = list(words)
    return words[0] if len(words) == 1 else ', '.join(words[:-1]) + ' and ' + words[-1]


def _article(receptacle: str) -> str:
    """Return 'the ' except before a numbered name ("cabinet 1")."""
    return '' if tokenize(receptacle)[-1:] and tokenize(receptacle)[-1].isdigit() else 'the '


def _preposition(receptacle: str) -> str:
    words = [singular(t) for t in tokenize(receptacle) if not t.isdigit()]
    surfaces = load_vocabulary().surface_receptacles
    return 'on' if words and words[-1] in surfaces else 'in'


def _noun_of(word: str) -> str:
    """Return the noun of a category phrase ("clean clothes" -> "clothes")."""
    attributes = load_vocabulary().attribute_words
    kept = [t for t in tokenize(word) if t not in attributes and not t.endswith('-colored')]
    return ' '.join(kept) or 'items'


def _shared_attribute(groups: Dict[str, List[str]], receptacle: str) -> Optional[str]:
    """Return an attribute cue word every object of the group has and no other group uses."""
    vocabulary = load_vocabulary()

    def poles_of(name: str) -> set:
        tokens = set()
        for t in tokenize(name):
            tokens.add(t)
            tokens.update(t.split('-'))
        return {(p.axis, p.name) for p in vocabulary.poles if tokens & p.words}

    mine = [poles_of(o) for o in groups[receptacle]]
    if not mine:
        return None
    shared = set.intersection(*mine)
    others = set()
    for r, names in groups.items():
        if r != receptacle:
            for o in names:
                others |= poles_of(o)
    rival_groups = [[poles_of(o) for o in names] for r, names in groups.items()
                    if r != receptacle]
    for axis, name in sorted(shared):
        if axis not in ('colour', 'cleanliness', 'material', 'size'):
            continue
        # Named only when another whole group sits on another pole of the same axis.
        rivals = {n for a, n in others if a == axis}
        opposed = any(members and all(any(a == axis and n != name for a, n in m)
                                      for m in members) for members in rival_groups)
        if opposed and name not in rivals:
            return {'light': 'light-colored', 'dark': 'dark-colored'}.get(name, name) \
                if axis == 'colour' else name
    return None
