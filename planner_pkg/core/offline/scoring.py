"""Rules and their scoring: how well each object fits each receptacle under one reading.

The text evidence scores each object against each rule (the cosine to its category phrase,
"other X" yielding to specific rules, "everything else" a fixed level, "non-X" an exclusion,
attribute axes decided by the attribute, not the noun); the example evidence scores it
against the example placements (nearest neighbours, centroids and concept profiles).
"""

from __future__ import annotations

from typing import Dict, List, Optional, Sequence

import numpy as np

from planner_pkg.core.language.clauses import Reading, Rule
from planner_pkg.core.language.vocabulary import AttributePole, load_vocabulary
from planner_pkg.core.offline.attributes import (
    active_axes,
    affinity,
    cue,
    rule_poles,
    strip_poles,
)
from planner_pkg.core.offline.concepts import concepts
from planner_pkg.core.offline.context import Context


def score(objects, receptacles, reading: Reading, examples, ctx: Context, embedder):
    """Return (objects x receptacles scores, object -> the rule it follows or None)."""
    opt = ctx.options
    n, m = len(objects), len(receptacles)
    index = {r: j for j, r in enumerate(receptacles)}
    rules = [r for r in reading.rules if not r.negative]
    text = np.full((n, m), opt.missing_text if rules else 0.0)
    best_rule: List[Optional[Rule]] = [None] * n
    if rules:
        rule_scores = _rule_scores(objects, rules, ctx)
        best_per = np.full((n, m), -np.inf)
        for k, rule in enumerate(rules):
            j = index[rule.receptacle]
            best_per[:, j] = np.maximum(best_per[:, j], rule_scores[:, k])
        named = np.isfinite(best_per)
        text = np.where(named, best_per, text)
        choice = np.argmax(rule_scores, axis=1)
        best_rule = [rules[int(k)] for k in choice]
    for rule in reading.rules:
        if rule.negative:
            j = index[rule.receptacle]
            for i, o in enumerate(objects):
                if max(ctx.fit(o, p) for p in rule.phrases or [o]) > 0.45:
                    text[i, j] -= 1.0
    total = text.copy()
    if examples:
        total += opt.example_weight * _example_scores(objects, receptacles, examples, ctx,
                                                      embedder)
    if not rules and not examples:
        total += np.array([[ctx.sim(o, r) for r in receptacles] for o in objects])
    elif opt.name_prior:
        total += opt.name_prior * np.array([[ctx.sim(o, r) for r in receptacles]
                                            for o in objects])
    member: Dict[str, Optional[Rule]] = {}
    for i, o in enumerate(objects):
        j = int(np.argmax(total[i]))
        fits = [(rule_score(o, r, ctx), r) for r in rules
                if r.receptacle == receptacles[j]]
        member[o] = max(fits, key=lambda x: x[0])[1] if fits else None
    del best_rule
    return total, member


def _rule_scores(objects, rules: Sequence[Rule], ctx: Context) -> np.ndarray:
    scores = np.array([[rule_score(o, r, ctx) for r in rules] for o in objects])
    # "Everything else" and "non-X" stand above the noise of an object's fit to the named
    # categories: an object that belongs to none fits them all about equally.
    plain = [k for k, r in enumerate(rules) if r.kind in ('plain', 'other')]
    if plain:
        level = np.maximum(ctx.options.else_score,
                           scores[:, plain].mean(axis=1) + ctx.options.else_margin)
        for k, rule in enumerate(rules):
            if rule.kind == 'else':
                scores[:, k] = level
            elif rule.kind == 'non':
                sim = np.array([max((ctx.fit(o, p) for p in rule.phrases), default=0.0)
                                for o in objects])
                scores[:, k] = level - ctx.options.non_weight * np.maximum(0.0, sim - level)
    # Attribute axes on which rival rules differ: decide by the attribute, not the noun.
    # The object's best-fitting pole keeps the noun's score; the others lose by how much
    # worse they fit, so an attribute never lifts an object into a rule of another noun.
    active = active_axes(rules)
    for axis, sides in active.items():
        leaning = {pole.name: np.array([affinity(o, pole, axis, ctx, ctx.options)
                                        for o in objects])
                   for pole in load_vocabulary().axis_poles(axis)
                   if pole.name in sides.values()}
        top = np.max(list(leaning.values()), axis=0)
        for k, pole in sides.items():
            rule = rules[k]
            base = np.array([max(ctx.fit(o, strip_poles(p)) for p in rule.phrases)
                             for o in objects])
            if rule.kind == 'other':
                base -= ctx.options.other_margin
            scores[:, k] = base + ctx.options.attribute_weight * (leaning[pole] - top)
    # A lone attribute ("winter clothes") still counts where the object's name says it.
    for k, rule in enumerate(rules):
        for axis, pole in rule_poles(rule).items():
            if axis in active:
                continue
            cues = np.array([cue(o, pole, axis) for o in objects])
            scores[:, k] += ctx.options.lone_cue * cues
    return scores


def rule_score(o: str, rule: Rule, ctx: Context) -> float:
    """Return how well object `o` fits `rule` alone."""
    opt = ctx.options
    if rule.kind == 'else':
        return opt.else_score
    sim = max((ctx.fit(o, p) for p in rule.phrases), default=0.0)
    if rule.kind == 'other':
        return sim - opt.other_margin
    if rule.kind == 'non':
        return opt.else_score - opt.non_weight * max(0.0, sim - opt.else_score)
    return sim


def _example_scores(objects, receptacles, examples, ctx: Context, embedder) -> np.ndarray:
    opt = ctx.options
    out = np.zeros((len(objects), len(receptacles)))
    groups: Dict[str, List[str]] = {}
    for e in examples:
        groups.setdefault(e.receptacle, []).append(e.object_name)
    obj = np.stack([ctx.vectors[o] for o in objects])
    floor = 0.0
    for j, r in enumerate(receptacles):
        names = groups.get(r)
        if not names:
            out[:, j] = floor
            continue
        vec = np.stack([ctx.vectors[x] for x in names])
        sims = obj @ vec.T
        centroid = vec.mean(axis=0)
        centroid /= np.linalg.norm(centroid) or 1.0
        out[:, j] = (1 - opt.centroid_share) * sims.max(axis=1) + \
            opt.centroid_share * (obj @ centroid)
    if opt.profile_weight:
        out = (1 - opt.profile_weight) * out + opt.profile_weight * _profile_scores(
            objects, receptacles, groups, ctx, embedder)
    if opt.example_attribute:
        out += opt.example_attribute * _example_attributes(objects, receptacles, groups,
                                                           ctx)
    return out


def _example_attributes(objects, receptacles, groups, ctx: Context) -> np.ndarray:
    """Return attribute evidence of the examples: "white t-shirt, ivory blouse -> hamper".

    An axis counts when at least two groups each say one of its poles in every member's
    name (light things here, dark things there); an object then leans to the groups whose
    pole it has, and away from those whose pole it lacks.
    """
    out = np.zeros((len(objects), len(receptacles)))
    vocabulary = load_vocabulary()
    for axis in dict.fromkeys(p.axis for p in vocabulary.poles):
        decided: Dict[int, AttributePole] = {}
        for j, r in enumerate(receptacles):
            members = groups.get(r)
            if not members:
                continue
            for pole in vocabulary.axis_poles(axis):
                if all(cue(x, pole, axis) > 0 for x in members):
                    decided[j] = pole
                    break
        if len({pole.name for pole in decided.values()}) < 2:
            continue
        for j, pole in decided.items():
            out[:, j] += [affinity(o, pole, axis, ctx, ctx.options) for o in objects]
    return out


def _profile_scores(objects, receptacles, groups, ctx: Context, embedder) -> np.ndarray:
    """Return example evidence in concept space: how alike the objects' category fits are."""
    opt = ctx.options
    table = concepts(embedder, opt)
    names = sorted({x for members in groups.values() for x in members} | set(objects))
    profile = dict(zip(names, table.profiles(names, ctx)))
    obj = np.stack([profile[o] for o in objects])
    out = np.zeros((len(objects), len(receptacles)))
    for j, r in enumerate(receptacles):
        members = groups.get(r)
        if not members:
            continue
        vec = np.stack([profile[x] for x in members])
        centroid = vec.mean(axis=0)
        centroid /= np.linalg.norm(centroid) or 1.0
        out[:, j] = (1 - opt.centroid_share) * (obj @ vec.T).max(axis=1) + \
            opt.centroid_share * (obj @ centroid)
    return out

