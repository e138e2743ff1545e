"""Attribute axes of the offline planner: colour, cleanliness, size, weight, material, ...

A rule takes a side of an axis when its phrase says a pole ("light-colored clothes"); an
object leans to a pole by a cue word in its name, else by its closeness to the poles'
descriptions.
"""

from __future__ import annotations

from typing import Dict, Sequence

import numpy as np

from planner_pkg.core.language.clauses import Rule
from planner_pkg.core.language.vocabulary import AttributePole, load_vocabulary
from planner_pkg.core.language.words import tokenize
from planner_pkg.core.offline.context import Context, Options


def rule_poles(rule: Rule) -> Dict[str, AttributePole]:
    """Return axis -> the pole the rule's phrases say ("light-colored": colour -> light)."""
    words = set()
    for phrase in rule.phrases:
        for token in tokenize(phrase):
            words.add(token)
            words.update(token.split('-'))
    out = {}
    for pole in load_vocabulary().poles:
        if pole.name in words or (words & pole.words and pole.name in _first_cues(words)):
            out[pole.axis] = pole
    return out


def _first_cues(words) -> set:
    """Return the pole names whose own name, or a hyphenated form of it, appears in `words`."""
    names = set()
    for pole in load_vocabulary().poles:
        if pole.name in words or any(w.startswith(pole.name + '-') for w in words):
            names.add(pole.name)
    return names


def poles_conflict(a: Rule, b: Rule) -> bool:
    """Return True when the two rules take different poles of one axis."""
    pa, pb = rule_poles(a), rule_poles(b)
    return any(axis in pb and pb[axis].name != pole.name for axis, pole in pa.items())


def active_axes(rules: Sequence[Rule]) -> Dict[str, Dict[int, str]]:
    """Return axis -> {rule index: pole name} for axes on which two rules take sides."""
    per_axis: Dict[str, Dict[int, str]] = {}
    for k, rule in enumerate(rules):
        for axis, pole in rule_poles(rule).items():
            per_axis.setdefault(axis, {})[k] = pole.name
    return {axis: poles for axis, poles in per_axis.items() if len(set(poles.values())) >= 2}


def strip_poles(phrase: str) -> str:
    """Return `phrase` without its attribute words ("light-colored shirts" -> "shirts")."""
    words = load_vocabulary().attribute_words
    kept = [t for t in tokenize(phrase) if t not in words and not any(
        t.startswith(w + '-') for w in ('light', 'dark'))]
    return ' '.join(kept) or phrase


def cue(o: str, pole: AttributePole, axis: str) -> float:
    """Return +1 when the name carries a cue word of `pole` only, -1 of a rival only, else 0."""
    tokens = set()
    for t in tokenize(o):
        tokens.add(t)
        tokens.update(t.split('-'))
    poles = load_vocabulary().axis_poles(axis)
    own = bool(tokens & pole.words)
    rival = any(tokens & p.words for p in poles if p.name != pole.name)
    return 1.0 if own and not rival else -1.0 if rival and not own else 0.0


def affinity(o: str, pole: AttributePole, axis: str, ctx: Context, opt: Options) -> float:
    """Return how far `o` leans to `pole` of `axis` (-1 to 1): by a cue word, else by MiniLM."""
    said = cue(o, pole, axis)
    if said:
        return opt.cue_strength * said
    poles = load_vocabulary().axis_poles(axis)
    sims = [ctx.sim(o, p.text) for p in poles]
    return float(np.tanh(opt.attribute_scale * (ctx.sim(o, pole.text) - np.mean(sims))))


def has_poles(o: str, rule: Rule, ctx: Context) -> bool:
    """Return False when `o` leans to the rival side of an attribute the rule names.

    "Sweet snacks" narrows snacks by taste: peanuts fit "snacks", but their name or their
    embedding says savoury, so they are not taken.
    """
    for axis, pole in rule_poles(rule).items():
        if affinity(o, pole, axis, ctx, ctx.options) < -ctx.options.pole_doubt:
            return False
    return True
