"""The vocabulary's categories and their typical members, as the offline planner uses them.

`category_members` looks a category phrase up ("small cookware" -> the members of "cookware"),
`sibling_members` finds the members a phrase names and their siblings, and `concepts` embeds
every category once per embedder (for the example evidence and the offline summariser).
"""

from __future__ import annotations

import functools
from typing import Dict, Optional, Sequence, Tuple

import numpy as np

from planner_pkg.core.language.vocabulary import load_vocabulary
from planner_pkg.core.language.words import mentions_object, singular, tokenize
from planner_pkg.core.offline.context import Context, Options, encode


def category_members(phrase: str, with_modifier: bool = True) -> Tuple[str, ...]:
    """Return typical members of the category `phrase` names, from the shipped vocabulary.

    The whole phrase is looked up first, then ever shorter tails of it ("small cookware" ->
    "cookware"); the words dropped on the way qualify the members ("small frying pan").
    """
    table = member_index()
    tokens = [t for t in tokenize(phrase) if t.isalnum() or '-' in t or "'" in t]
    for start in range(len(tokens)):
        key = ' '.join(singular(t) for t in tokens[start:])
        if key in table:
            modifier = ' '.join(tokens[:start])
            if modifier and with_modifier:
                return tuple(f'{modifier} {m}' for m in table[key])
            return table[key]
    return ()


@functools.lru_cache(maxsize=512)
def sibling_members(phrase: str) -> Tuple[Tuple[str, ...], Tuple[str, ...]]:
    """Return the vocabulary members `phrase` names and their siblings (same categories).

    "old magazines" names the member "magazine"; its siblings are the other members of the
    categories that list it (novel, textbook, letter, ...), less any kind of magazine.
    """
    table = member_index()
    named = tuple(sorted({m for members in table.values() for m in members
                          if mentions_object(m, phrase)}))
    if not named:
        return (), ()
    siblings = {m for members in table.values() if set(members) & set(named)
                for m in members
                if not any(mentions_object(n, m) or mentions_object(m, n) for n in named)}
    return named, tuple(sorted(siblings))


class _Concepts:
    """Every vocabulary category with its typical members, embedded once per embedder."""

    def __init__(self, embedder, opt: Options) -> None:
        table = member_index()
        self.names = sorted(table)
        self.opt = opt
        members = sorted({m for name in self.names for m in table[name]})
        at = {m: k for k, m in enumerate(members)}
        self.name_vectors = encode(embedder, [opt.category_template.format(n)
                                               for n in self.names])
        self.member_vectors = encode(embedder, members)
        self.index = [np.array([at[m] for m in table[n]]) for n in self.names]
        display = _display_names()
        self.display = [display[n] for n in self.names]

    def fits(self, raw: np.ndarray, templated: np.ndarray) -> np.ndarray:
        """Return objects x categories fits from plain and templated object vectors."""
        opt = self.opt
        base = templated @ self.name_vectors.T
        sims = raw @ self.member_vectors.T
        k = max(1, opt.member_top)
        near = np.stack([np.sort(sims[:, idx], axis=1)[:, -k:].mean(axis=1)
                         for idx in self.index], axis=1)
        return (1 - opt.member_weight) * base + opt.member_weight * near

    def profiles(self, objects: Sequence[str], ctx: Context) -> np.ndarray:
        """Return unit, centred category-fit profiles of `objects` (one row each)."""
        opt = self.opt
        raw = np.stack([ctx.vectors[o] for o in objects])
        templated = np.stack([ctx.vectors[opt.object_template.format(o)] for o in objects])
        fit = self.fits(raw, templated)
        fit -= fit.mean(axis=1, keepdims=True)
        return fit / (np.linalg.norm(fit, axis=1, keepdims=True) + 1e-9)


_CONCEPTS: Dict[Tuple[int, str, str, float, int], _Concepts] = {}


def concepts(embedder, opt: Optional[Options] = None) -> _Concepts:
    """Return the embedded vocabulary categories (computed once per embedder and options)."""
    return _concepts(embedder, opt or Options())


def _concepts(embedder, opt: Options) -> _Concepts:
    key = (id(embedder), opt.object_template, opt.category_template, opt.member_weight,
           opt.member_top)
    if key not in _CONCEPTS:
        _CONCEPTS[key] = _Concepts(embedder, opt)
    return _CONCEPTS[key]


@functools.lru_cache(maxsize=1)
def member_index() -> Dict[str, Tuple[str, ...]]:
    """Return category key (singular words) -> its typical members, from the vocabulary."""
    index: Dict[str, Tuple[str, ...]] = {}
    for name, members in load_vocabulary().members.items():
        key = ' '.join(singular(t) for t in tokenize(name))
        index[key] = tuple(dict.fromkeys(index.get(key, ()) + members))
    return index


@functools.lru_cache(maxsize=1)
def _display_names() -> Dict[str, str]:
    """Return member-index key -> the name a summary uses (the first name of its entry)."""
    out: Dict[str, str] = {}
    for name, shown in load_vocabulary().display_names.items():
        out.setdefault(' '.join(singular(t) for t in tokenize(name)), shown)
    return out
