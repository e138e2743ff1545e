"""Update semantics of the offline planner: how a later request changes the assignment.

A restated category moves its whole group; a new or narrower category takes the objects that
fit it better than their current rule; "other X", "everything else" and "non-X" take what the
update's plain clauses leave; swaps exchange two groups; "don't" moves objects away; the rest
keeps its place.
"""

from __future__ import annotations

from typing import Dict, List, Mapping, Optional, Sequence, Tuple

import numpy as np

from planner_pkg.core.language.clauses import Reading, Rule
from planner_pkg.core.language.vocabulary import load_vocabulary
from planner_pkg.core.language.words import mentions_object, name_tokens, tokenize
from planner_pkg.core.offline.attributes import has_poles, poles_conflict
from planner_pkg.core.offline.concepts import member_index, sibling_members
from planner_pkg.core.offline.context import Context
from planner_pkg.core.offline.scoring import rule_score

# object -> (strength, rule) of the strongest claim an update's rules lay on it
Claims = Dict[str, Tuple[float, Rule]]


def follow_references(reading: Reading, old_rules: Sequence[Rule], choice: Mapping[str, str],
                      ctx: Context) -> None:
    """Ground "the same place as the metal ones" to where that kind goes; drop it if unknown.

    The kind is looked up among the earlier rules and the reading's own, else among the
    objects (where the one that fits it best is now).
    """
    kept = []
    for rule in reading.rules:
        if rule.like:
            probe = Rule(rule.like, '', [rule.like])
            known = [r for r in list(old_rules) + reading.rules if r.receptacle and not r.like]
            old, closeness = closest_rule(probe, known, ctx)
            if old is not None and closeness >= ctx.options.reference_floor:
                rule.receptacle = old.receptacle
            elif choice:
                best = max(choice, key=lambda o: ctx.fit(o, rule.like))
                rule.receptacle = choice[best]
            rule.like = '' if rule.receptacle else rule.like
        if rule.receptacle:
            kept.append(rule)
    reading.rules[:] = kept


def closest_rule(rule: Rule, old_rules: Sequence[Rule],
                 ctx: Context) -> Tuple[Optional[Rule], float]:
    """Return the old rule whose category is closest to the rule's, and that closeness."""
    best, best_sim = None, -1.0
    for old in old_rules:
        if old.negative or not old.phrases or not rule.phrases:
            continue
        sim = float(np.mean([max(ctx.sim(p, q) for q in old.phrases) for p in rule.phrases]))
        if _same_kind_words(rule, old):
            sim = max(sim, ctx.options.same_kind)
        if poles_conflict(rule, old):
            sim -= 0.5
        if sim > best_sim:
            best, best_sim = old, sim
    return best, best_sim


def _same_kind_words(rule: Rule, old: Rule) -> bool:
    """Return True when `rule` names the kind of `old` in fewer words ("formal stuff").

    The update's words, less generic nouns ("stuff", "things"), are all words of the old
    category; a word the old rule lacks ("small snow gear") makes it narrower instead.
    """
    generic = load_vocabulary().generic_nouns
    new_words = {w for w in name_tokens(rule.category) if w not in generic}
    old_words = set(name_tokens(old.category))
    return bool(new_words) and new_words <= old_words


def _names_head(phrase: str, o: str) -> bool:
    """Return True when `phrase` names the object's head noun ("textbooks": "math textbook").

    A noun that only modifies the object ("dresses": "dress socks") does not count.
    """
    words, name = name_tokens(phrase), name_tokens(o)
    if not words or not name:
        return False
    if words[-1] == name[-1]:
        return mentions_object(phrase, o)
    # A closed compound ends in the noun: "dresses" names a "peach sundress".
    head, last = words[-1], name[-1]
    return len(head) >= 4 and last.endswith(head) and len(last) - len(head) >= 3 and \
        all(w in name for w in words[:-1])


def _beats_siblings(o: str, rule: Rule, ctx: Context) -> bool:
    """Return True unless `o` is more like a sibling of the rule's kind than like that kind.

    "Old magazines" narrows reading material: a book fits "old magazines" better than it fits
    "balls", but it is closer to a novel (a sibling of the magazine) than to a magazine, so it
    is not one. Phrases that name no member of the vocabulary are not checked.
    """
    if rule.kind != 'plain':
        return True
    for phrase in rule.phrases:
        named, siblings = sibling_members(phrase)
        if not named:
            return True
        kinds = member_index().get(' '.join(name_tokens(phrase)), ())
        if any(mentions_object(m, o) for m in kinds):
            return True  # "coats" names a whole category and the parka is one of its kinds
        own = max([ctx.sim(o, phrase)] + [ctx.sim(o, m) for m in named])
        if not siblings or own >= max(ctx.sim(o, m) for m in siblings):
            return True
    return False


def _narrows(rule: Rule, old: Rule) -> bool:
    """Return True when `rule` names a part of `old` ("small snow gear" of "snow gear")."""
    new_words = set(tokenize(rule.category))
    old_words = set(tokenize(old.category))
    if old_words and old_words < new_words:
        return True
    # "pencils" of "textbooks and pencils": some of the old rule's categories only.
    new_parts = {' '.join(name_tokens(p)) for p in rule.phrases}
    old_parts = {' '.join(name_tokens(p)) for p in old.phrases}
    return len(old_parts) > 1 and bool(new_parts) and new_parts < old_parts


def _swap(reading: Reading, old_rules: Sequence[Rule], choice: Dict[str, str],
          ctx: Context, named_only: bool = False) -> Dict[str, str]:
    """Exchange two groups of objects.

    Those of the two receptacles it names, of the two object groups it names ("switch the
    mugs and the glasses"), or else (unless `named_only`) of the original's only two
    receptacles.
    """
    pair = list(dict.fromkeys(reading.swap_receptacles))
    if len(pair) < 2:
        if len(reading.swap_items) == 2:
            return _swap_groups(reading.swap_items, old_rules, choice, ctx)
        if named_only:
            return choice
        pair = list(dict.fromkeys(r.receptacle for r in old_rules if not r.negative))
    if len(pair) != 2:
        return choice
    a, b = pair
    return {o: (b if r == a else a if r == b else r) for o, r in choice.items()}


def _swap_groups(groups: Sequence[str], old_rules: Sequence[Rule], choice: Dict[str, str],
                 ctx: Context) -> Dict[str, str]:
    """Send the objects of each group to where the other group goes now.

    A group's place is that of the earlier rule closest to it; its objects are those in that
    place that fit it better than the other group.
    """
    known = [r for r in old_rules if not r.negative and r.receptacle]
    places = []
    for phrase in groups:
        rule, closeness = closest_rule(Rule(phrase, '', [phrase]), known, ctx)
        if rule is None or closeness < ctx.options.reference_floor:
            return choice
        places.append(rule.receptacle)
    (a, b), (ra, rb) = groups, places
    if ra == rb:
        return choice
    out = dict(choice)
    for o, r in choice.items():
        if r == ra and ctx.fit(o, a) >= ctx.fit(o, b):
            out[o] = rb
        elif r == rb and ctx.fit(o, b) >= ctx.fit(o, a):
            out[o] = ra
    return out


def apply_update(objects, receptacles, reading: Reading, old_rules: List[Rule],
                 choice: Dict[str, str], member: Dict[str, Optional[Rule]], scores,
                 ctx: Context) -> Tuple[Dict[str, str], Dict[str, Optional[Rule]]]:
    """Return (object -> receptacle, object -> the rule it follows) after one later request.

    `scores` are the original reading's (objects x receptacles) scores: an object a "don't"
    rule sends away goes to its best other receptacle.
    """
    choice, member = dict(choice), dict(member)
    positive = [r for r in reading.rules if not r.negative]
    if reading.swap:
        # beside placements, only a swap that names both sides ("..., and switch the mugs
        # and the glasses"): a lone cue word there ("the opposite shelf") is no swap
        choice = _swap(reading, old_rules, choice, ctx, named_only=bool(positive))
        if not positive:
            return choice, member
    claims = _claims(objects, positive, old_rules, member, ctx)
    for o, (_, rule) in claims.items():
        choice[o] = rule.receptacle
        member[o] = rule
    _send_away(objects, receptacles, reading, choice, claims, scores, ctx)
    return choice, member


def _claim(claims: Claims, o: str, strength: float, rule: Rule) -> None:
    """Let `rule` take `o` unless a stronger claim holds it."""
    if o not in claims or strength > claims[o][0]:
        claims[o] = (strength, rule)


def _claims(objects, positive: Sequence[Rule], old_rules: Sequence[Rule],
            member: Mapping[str, Optional[Rule]], ctx: Context) -> Claims:
    """Return object -> (strength, rule) of the strongest claim of the update's rules."""
    claims: Claims = {}
    # "Other X" and "everything else" take only what the update's own plain clauses
    # leave, so they come last; beside them, a plain clause is a part carved out of the
    # old group ("textbooks on the bookshelf, other books stay"), not a restatement.
    plain = [r for r in positive if r.kind not in ('other', 'else', 'non')]
    rest = [r for r in positive if r.kind in ('other', 'else')]
    outside = [r for r in positive if r.kind == 'non']
    for rule in plain + rest + outside:
        if rule.kind == 'non':
            _claim_outside(objects, rule, old_rules, member, claims, ctx)
            continue
        if rule.kind == 'else':
            # "Everything goes into the hamper": every object the update leaves unnamed.
            for o in objects:
                if o not in claims or claims[o][1].kind == 'else':
                    _claim(claims, o, ctx.options.else_score, rule)
            continue
        if rule.kind == 'other' and plain:
            taken = {o for o, (_, r) in claims.items() if r.kind == 'plain'}
        else:
            taken = set()
        if rule.examples:
            _claim_named(objects, rule, taken, claims, ctx)
            continue
        _claim_covered(objects, rule, taken, bool(rest), old_rules, member, claims, ctx)
    return claims


def _claim_outside(objects, rule: Rule, old_rules: Sequence[Rule],
                   member: Mapping[str, Optional[Rule]], claims: Claims, ctx: Context) -> None:
    """Claim for "anything that isn't formal" what the update's plain clauses leave.

    That is every such object less the kind the rule names (its old group, or what fits it).
    """
    opt = ctx.options
    old, closeness = closest_rule(rule, old_rules, ctx)
    group = old if old is not None and closeness >= opt.restate_threshold else None
    for o in objects:
        if o in claims and claims[o][1].kind != 'else':
            continue
        if (member.get(o) is group) if group is not None else \
                max(ctx.fit(o, p) for p in rule.phrases) >= opt.non_floor:
            continue
        _claim(claims, o, opt.else_score, rule)


def _claim_named(objects, rule: Rule, taken: set, claims: Claims, ctx: Context) -> None:
    """Claim the objects the rule's named examples mean, or that are very close to one.

    An object the rule's own category names by its head noun is claimed too: "the tea and
    coffee like the hot drinks" takes the herbal tea, whatever the examples say.
    """
    for o in objects:
        if o in taken:
            continue
        named = [e for e in rule.examples if mentions_object(e, o)] or \
            [p for p in rule.phrases if _names_head(p, o)]
        near = max((ctx.sim(o, e) for e in rule.examples), default=0.0)
        if named or near >= ctx.options.named_near:
            _claim(claims, o, 2.0 + near, rule)


def _claim_covered(objects, rule: Rule, taken: set, beside_rest: bool,
                   old_rules: Sequence[Rule], member: Mapping[str, Optional[Rule]],
                   claims: Claims, ctx: Context) -> None:
    """Claim what a plain or "other X" rule covers: its restated group, or what fits it better.

    `beside_rest` says the update also has "other X" or "everything else" clauses.
    """
    opt = ctx.options
    old, closeness = closest_rule(rule, old_rules, ctx)
    restated = old is not None and closeness >= opt.restate_threshold and \
        not _narrows(rule, old) and not (rule.kind == 'plain' and beside_rest
                                         and closeness < opt.same_kind)
    for o in objects:
        if o in taken:
            continue
        current = member.get(o)
        if rule.kind == 'plain' and any(_names_head(p, o) for p in rule.phrases):
            _claim(claims, o, 2.0, rule)  # the object's own name: "textbooks" -> "textbook"
            continue
        if restated and current is old:
            # "Keep the toys in the bin, but the stuffed animals ...": a restatement
            # that moves nothing yields to the update's other clauses.
            _claim(claims, o, 1.0 + closeness if rule.receptacle != old.receptacle else 0.0,
                   rule)
            continue
        if restated and current is not None:
            continue  # a restated rule speaks for its own group only
        fit = rule_score(o, rule, ctx)
        held = rule_score(o, current, ctx) if current is not None else opt.else_score
        if fit >= held + opt.cover_margin and fit >= opt.cover_floor and \
                _beats_siblings(o, rule, ctx) and has_poles(o, rule, ctx):
            _claim(claims, o, fit, rule)


def _send_away(objects, receptacles, reading: Reading, choice: Dict[str, str],
               claims: Claims, scores, ctx: Context) -> None:
    """Move what a "don't" rule names out of its receptacle, to its best other one.

    Objects the update claimed stay where it put them.
    """
    for rule in reading.rules:
        if rule.negative:
            j_bad = rule.receptacle
            for i, o in enumerate(objects):
                if choice[o] != j_bad or o in claims:
                    continue
                if max((ctx.fit(o, p) for p in rule.phrases), default=1.0) < 0.4:
                    continue
                order = np.argsort(-scores[i])
                for j in order:
                    if receptacles[int(j)] != j_bad:
                        choice[o] = receptacles[int(j)]
                        break
