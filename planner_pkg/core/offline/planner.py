"""The `embedding` planner: places objects with MiniLM sentence embeddings, no generative model.

Evidence, combined per object and receptacle:
- the rules read from the preference text (`language.read_preference`), each scored by the
  cosine between the object name and the rule's category phrase, with "other X" rules yielding
  to more specific ones, "everything else" a fixed default, "non-X" an exclusion, and attribute
  axes (colour, cleanliness, size, weight, material, ...) decided by the object's own cue words
  or its closeness to the pole descriptions, not by its noun;
- the example placements (nearest neighbours and receptacle centroids), which speak for the
  original preference only.
Later requests in `preference.history` override the earlier assignment for the objects they
speak about (a restated category moves its whole group; a new or narrower category moves the
objects that fit it better than their current rule), swaps exchange two groups, and the rest
keeps its place.
"""

from __future__ import annotations

from dataclasses import dataclass, field
import functools
import logging
import threading
import time
from typing import Dict, List, Mapping, Optional, Sequence, Tuple

import numpy as np

from planner_pkg.core.errors import check_cancel
from planner_pkg.core.offline.clauses import Reading, Rule, read_preference
from planner_pkg.core.offline.vocabulary import AttributePole, load_vocabulary
from planner_pkg.core.offline.words import mentions_object, name_tokens, singular, tokenize
from planner_pkg.core.types import Placement, Plan, PlanDiagnostics, Preference, Scene

LOG = logging.getLogger(__name__)


@dataclass
class Options:
    """Weights of the offline planner (general settings, not per-dataset)."""

    other_margin: float = 0.08     # "other X" yields this much to a specific rule
    else_score: float = 0.25       # score of an "everything else" rule
    non_weight: float = 1.0        # how hard "non-X" pushes away objects like X
    else_margin: float = 0.1       # "everything else" beats an object's mean fit by this
    missing_text: float = 0.15     # text score of a receptacle the text never names
    example_weight: float = 1.0    # weight of the example evidence against the text
    centroid_share: float = 0.7    # example score = (1 - s) * nearest + s * centroid
    attribute_weight: float = 0.5  # weight of an attribute axis between rival rules
    cue_strength: float = 1.0      # affinity of an explicit cue word in an object's name
    attribute_scale: float = 8.0   # scale of embedding affinity to a pole description
    lone_cue: float = 0.1          # bonus of a cue word for a rule's only attribute
    restate_threshold: float = 0.72  # update category this close to an old one restates it
    cover_margin: float = 0.0      # a new rule takes an object that fits it this much better
    cover_floor: float = 0.25      # ... and at least this well
    named_near: float = 0.75       # objects this close to a named example go with it
    name_prior: float = 0.1        # weight of receptacle-name similarity (commonsense)
    member_weight: float = 0.7     # share of a category's typical members in an object's fit
    member_top: int = 2            # the fit to members is the mean of the k closest members
    object_template: str = 'a {}, a kind of household item'  # an object, against a category
    category_template: str = 'a kind of {}'  # how a category phrase is embedded
    modifier_members: bool = False  # "disposable dinnerware": members carry the modifier
    profile_weight: float = 0.5    # share of concept-profile likeness in the example evidence
    example_attribute: float = 0.15  # weight of an attribute that sets example groups apart
    reference_floor: float = 0.5   # "same place as the Y": an earlier rule this close to Y
    non_floor: float = 0.45        # "anything that isn't X" leaves objects that fit X this well
    same_kind: float = 0.9         # an update rule this close to an old one names the same kind
    pole_doubt: float = 0.3        # a narrower update's attribute rejects objects leaning away


@dataclass
class _Context:
    """Embeddings of every text one plan needs, encoded in one batch."""

    vectors: Dict[str, np.ndarray] = field(default_factory=dict)
    options: Options = field(default_factory=Options)
    members: Dict[str, Tuple[str, ...]] = field(default_factory=dict)
    _fits: Dict[Tuple[str, str], float] = field(default_factory=dict)

    def sim(self, a: str, b: str) -> float:
        return float(self.vectors[a] @ self.vectors[b])

    def fit(self, o: str, phrase: str) -> float:
        """Return how well object `o` belongs to the category `phrase`."""
        key = (o, phrase)
        if key not in self._fits:
            opt = self.options
            base = self.sim(opt.object_template.format(o), opt.category_template.format(phrase))
            members = self.members.get(phrase)
            if members and opt.member_weight:
                sims = np.sort([self.sim(o, m) for m in members])[::-1]
                near = float(np.mean(sims[:max(1, opt.member_top)]))
                base = (1 - opt.member_weight) * base + opt.member_weight * near
            self._fits[key] = base
        return self._fits[key]


class OfflinePlanner:
    """Plan with sentence embeddings over the preference's clauses and its example placements."""

    name = 'embedding'
    strategy = 'offline'

    def __init__(self, embedder=None, **options) -> None:
        """Use `embedder` (default: the shared MiniLM) and override `Options` by keyword."""
        self._embedder = embedder
        unknown = set(options) - set(Options.__dataclass_fields__)
        if unknown:
            raise TypeError(f'unknown offline planner option(s): {", ".join(sorted(unknown))}')
        self.options = Options(**options)

    @property
    def embedder(self):
        """Return the embedder, loading the shared one on first use."""
        if self._embedder is None:
            from planner_pkg.core.embeddings import shared_embedder
            self._embedder = shared_embedder()
        return self._embedder

    # ------------------------------------------------------------------ public API
    def plan(self, scene: Scene, preference: Preference,
             placed: Optional[Mapping[str, str]] = None,
             cancel: Optional[threading.Event] = None) -> Plan:
        """Return a complete plan: a step per scene object, a move per misplaced object."""
        started = time.monotonic()
        placed = dict(placed or {})
        diagnostics = PlanDiagnostics()
        receptacles = list(scene.receptacles)
        objects = [o for o in scene.objects if o not in placed]
        if len(objects) != len(scene.objects):
            diagnostics.add('dropped_duplicate', 'objects already placed were not planned again')
        choice = self.assign(objects + list(placed), receptacles, preference, cancel)
        steps = [Placement(o, choice[o]) for o in placed if choice[o] != placed[o]]
        steps += [Placement(o, choice[o]) for o in objects]
        diagnostics.seconds = time.monotonic() - started
        return Plan(steps=steps, preference_revision=preference.revision,
                    preference=preference.text, strategy=self.strategy, backend=self.name,
                    diagnostics=diagnostics)

    def assign(self, objects: Sequence[str], receptacles: Sequence[str],
               preference: Preference,
               cancel: Optional[threading.Event] = None) -> Dict[str, str]:
        """Return object -> receptacle for every object, under the whole preference history."""
        objects = list(dict.fromkeys(objects))
        if not objects:
            return {}
        if not receptacles:
            raise ValueError('the scene has no receptacles')
        history = list(preference.history) or ([preference.text] if preference.text else [])
        readings = [read_preference(t, receptacles, k) for k, t in enumerate(history)]
        examples = [e for e in preference.examples if e.receptacle in receptacles]
        check_cancel(cancel)
        ctx = self._embed(objects, receptacles, readings, examples)
        check_cancel(cancel)
        original = readings[0] if readings else Reading([])
        _follow_references(original, [], {}, ctx)
        scores, member = self._score(objects, receptacles, original, examples, ctx)
        choice = {o: receptacles[int(np.argmax(scores[i]))] for i, o in enumerate(objects)}
        rules = list(original.rules)
        for reading in readings[1:]:
            check_cancel(cancel)
            _follow_references(reading, rules, choice, ctx)
            choice, member = self._apply_update(objects, receptacles, reading, rules, choice,
                                                member, scores, ctx)
            rules += reading.rules
        return choice

    # ------------------------------------------------------------------ embedding
    def _embed(self, objects, receptacles, readings, examples) -> _Context:
        texts = set(objects) | set(receptacles) | {e.object_name for e in examples}
        phrases = set()
        for reading in readings:
            for rule in reading.rules:
                phrases.update(rule.phrases)
                phrases.update(_strip_poles(p) for p in rule.phrases)
                texts.update(rule.examples)
                if rule.like:
                    phrases.add(rule.like)
        phrases.discard('')
        texts |= phrases
        for reading in readings[1:]:
            for rule in reading.rules:
                for phrase in rule.phrases:
                    named, siblings = sibling_members(phrase)
                    texts.update(named + siblings)
        for pole in load_vocabulary().poles:
            texts.add(pole.text)
        texts.discard('')
        opt = self.options
        members = {}
        for phrase in phrases:
            found = category_members(phrase, opt.modifier_members)
            if found:
                members[phrase] = found
                texts.update(found)
        texts.update(opt.object_template.format(o) for o in objects)
        texts.update(opt.object_template.format(e.object_name) for e in examples)
        texts.update(opt.category_template.format(p) for p in phrases)
        texts = sorted(texts)
        return _Context(dict(zip(texts, _encode(self.embedder, texts))), opt, members)

    # ------------------------------------------------------------------ scoring
    def _score(self, objects, receptacles, reading: Reading, examples, ctx):
        """Return (objects x receptacles scores, object -> the rule it follows or None)."""
        opt = self.options
        n, m = len(objects), len(receptacles)
        index = {r: j for j, r in enumerate(receptacles)}
        rules = [r for r in reading.rules if not r.negative]
        text = np.full((n, m), opt.missing_text if rules else 0.0)
        best_rule: List[Optional[Rule]] = [None] * n
        if rules:
            rule_scores = self._rule_scores(objects, rules, ctx)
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
            total += opt.example_weight * self._example_scores(objects, receptacles, examples,
                                                               ctx)
        if not rules and not examples:
            total += np.array([[ctx.sim(o, r) for r in receptacles] for o in objects])
        elif opt.name_prior:
            total += opt.name_prior * np.array([[ctx.sim(o, r) for r in receptacles]
                                                for o in objects])
        member: Dict[str, Optional[Rule]] = {}
        for i, o in enumerate(objects):
            j = int(np.argmax(total[i]))
            fits = [(self._rule_score(o, r, ctx), r) for r in rules
                    if r.receptacle == receptacles[j]]
            member[o] = max(fits, key=lambda x: x[0])[1] if fits else None
        del best_rule
        return total, member

    def _rule_scores(self, objects, rules: Sequence[Rule], ctx) -> np.ndarray:
        scores = np.array([[self._rule_score(o, r, ctx) for r in rules] for o in objects])
        # "Everything else" and "non-X" stand above the noise of an object's fit to the named
        # categories: an object that belongs to none fits them all about equally.
        plain = [k for k, r in enumerate(rules) if r.kind in ('plain', 'other')]
        if plain:
            level = np.maximum(self.options.else_score,
                               scores[:, plain].mean(axis=1) + self.options.else_margin)
            for k, rule in enumerate(rules):
                if rule.kind == 'else':
                    scores[:, k] = level
                elif rule.kind == 'non':
                    sim = np.array([max((ctx.fit(o, p) for p in rule.phrases), default=0.0)
                                    for o in objects])
                    scores[:, k] = level - self.options.non_weight * np.maximum(0.0, sim - level)
        # Attribute axes on which rival rules differ: decide by the attribute, not the noun.
        # The object's best-fitting pole keeps the noun's score; the others lose by how much
        # worse they fit, so an attribute never lifts an object into a rule of another noun.
        active = _active_axes(rules)
        for axis, rule_poles in active.items():
            affinity = {pole.name: np.array([_affinity(o, pole, axis, ctx, self.options)
                                             for o in objects])
                        for pole in load_vocabulary().axis_poles(axis)
                        if pole.name in rule_poles.values()}
            top = np.max(list(affinity.values()), axis=0)
            for k, pole in rule_poles.items():
                rule = rules[k]
                base = np.array([max(ctx.fit(o, _strip_poles(p)) for p in rule.phrases)
                                 for o in objects])
                if rule.kind == 'other':
                    base -= self.options.other_margin
                scores[:, k] = base + self.options.attribute_weight * (affinity[pole] - top)
        # A lone attribute ("winter clothes") still counts where the object's name says it.
        for k, rule in enumerate(rules):
            for axis, pole in _rule_poles(rule).items():
                if axis in active:
                    continue
                cues = np.array([_cue(o, pole, axis) for o in objects])
                scores[:, k] += self.options.lone_cue * cues
        return scores

    def _rule_score(self, o: str, rule: Rule, ctx) -> float:
        opt = self.options
        if rule.kind == 'else':
            return opt.else_score
        sim = max((ctx.fit(o, p) for p in rule.phrases), default=0.0)
        if rule.kind == 'other':
            return sim - opt.other_margin
        if rule.kind == 'non':
            return opt.else_score - opt.non_weight * max(0.0, sim - opt.else_score)
        return sim

    def _example_scores(self, objects, receptacles, examples, ctx) -> np.ndarray:
        opt = self.options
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
            out = (1 - opt.profile_weight) * out + opt.profile_weight * self._profile_scores(
                objects, receptacles, groups, ctx)
        if opt.example_attribute:
            out += opt.example_attribute * self._example_attributes(objects, receptacles,
                                                                    groups, ctx)
        return out

    def _example_attributes(self, objects, receptacles, groups, ctx) -> np.ndarray:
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
                    if all(_cue(x, pole, axis) > 0 for x in members):
                        decided[j] = pole
                        break
            if len({pole.name for pole in decided.values()}) < 2:
                continue
            for j, pole in decided.items():
                out[:, j] += [_affinity(o, pole, axis, ctx, self.options) for o in objects]
        return out

    def _profile_scores(self, objects, receptacles, groups, ctx) -> np.ndarray:
        """Return example evidence in concept space: how alike the objects' category fits are."""
        opt = self.options
        concepts = _concepts(self.embedder, opt)
        names = sorted({x for members in groups.values() for x in members} | set(objects))
        profile = dict(zip(names, concepts.profiles(names, ctx)))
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

    # ------------------------------------------------------------------ updates
    def _apply_update(self, objects, receptacles, reading: Reading, old_rules: List[Rule],
                      choice: Dict[str, str], member: Dict[str, Optional[Rule]], scores,
                      ctx) -> Tuple[Dict[str, str], Dict[str, Optional[Rule]]]:
        opt = self.options
        choice, member = dict(choice), dict(member)
        positive = [r for r in reading.rules if not r.negative]
        if reading.swap and not positive:
            return _swap(reading, old_rules, choice), member
        claims: Dict[str, Tuple[float, Rule]] = {}

        def claim(o: str, strength: float, rule: Rule) -> None:
            if o not in claims or strength > claims[o][0]:
                claims[o] = (strength, rule)

        # "Other X" and "everything else" take only what the update's own plain clauses
        # leave, so they come last; beside them, a plain clause is a part carved out of the
        # old group ("textbooks on the bookshelf, other books stay"), not a restatement.
        plain = [r for r in positive if r.kind not in ('other', 'else', 'non')]
        rest = [r for r in positive if r.kind in ('other', 'else')]
        outside = [r for r in positive if r.kind == 'non']
        for rule in plain + rest + outside:
            if rule.kind == 'non':
                # "Anything that isn't formal": every object the update's plain clauses leave,
                # less the kind it names (its old group, or what fits it).
                old, closeness = _closest_rule(rule, old_rules, ctx)
                group = old if old is not None and closeness >= opt.restate_threshold else None
                for o in objects:
                    if o in claims and claims[o][1].kind != 'else':
                        continue
                    if (member.get(o) is group) if group is not None else \
                            max(ctx.fit(o, p) for p in rule.phrases) >= opt.non_floor:
                        continue
                    claim(o, opt.else_score, rule)
                continue
            if rule.kind == 'else':
                # "Everything goes into the hamper": every object the update leaves unnamed.
                for o in objects:
                    if o not in claims or claims[o][1].kind == 'else':
                        claim(o, opt.else_score, rule)
                continue
            if rule.kind == 'other' and plain:
                taken = {o for o, (_, r) in claims.items() if r.kind == 'plain'}
            else:
                taken = set()
            if rule.examples:
                for o in objects:
                    if o in taken:
                        continue
                    named = [e for e in rule.examples if mentions_object(e, o)]
                    near = max((ctx.sim(o, e) for e in rule.examples), default=0.0)
                    if named or near >= opt.named_near:
                        claim(o, 2.0 + near, rule)
                continue
            old, closeness = _closest_rule(rule, old_rules, ctx)
            restated = old is not None and closeness >= opt.restate_threshold and \
                not _narrows(rule, old) and not (rule.kind == 'plain' and rest
                                                 and closeness < opt.same_kind)
            for o in objects:
                if o in taken:
                    continue
                current = member.get(o)
                if rule.kind == 'plain' and any(_names_head(p, o) for p in rule.phrases):
                    claim(o, 2.0, rule)  # the object's own name: "textbooks" -> "textbook"
                    continue
                if restated and current is old:
                    # "Keep the toys in the bin, but the stuffed animals ...": a restatement
                    # that moves nothing yields to the update's other clauses.
                    claim(o, 1.0 + closeness if rule.receptacle != old.receptacle else 0.0,
                          rule)
                    continue
                if restated and current is not None:
                    continue  # a restated rule speaks for its own group only
                fit = self._rule_score(o, rule, ctx)
                held = self._rule_score(o, current, ctx) if current is not None else \
                    opt.else_score
                if fit >= held + opt.cover_margin and fit >= opt.cover_floor and \
                        _beats_siblings(o, rule, ctx) and _has_poles(o, rule, ctx):
                    claim(o, fit, rule)
        for o, (_, rule) in claims.items():
            choice[o] = rule.receptacle
            member[o] = rule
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
        return choice, member


def _follow_references(reading: Reading, old_rules: Sequence[Rule], choice: Mapping[str, str],
                       ctx) -> None:
    """Ground "the same place as the metal ones" to where that kind goes; drop it if unknown.

    The kind is looked up among the earlier rules and the reading's own, else among the
    objects (where the one that fits it best is now).
    """
    kept = []
    for rule in reading.rules:
        if rule.like:
            probe = Rule(rule.like, '', [rule.like])
            known = [r for r in list(old_rules) + reading.rules if r.receptacle and not r.like]
            old, closeness = _closest_rule(probe, known, ctx)
            if old is not None and closeness >= ctx.options.reference_floor:
                rule.receptacle = old.receptacle
            elif choice:
                best = max(choice, key=lambda o: ctx.fit(o, rule.like))
                rule.receptacle = choice[best]
            rule.like = '' if rule.receptacle else rule.like
        if rule.receptacle:
            kept.append(rule)
    reading.rules[:] = kept


def _encode(embedder, texts: Sequence[str], chunk: int = 64) -> np.ndarray:
    """Encode `texts` in chunks of similar length (less padding, several times faster)."""
    order = sorted(range(len(texts)), key=lambda k: (len(texts[k]), texts[k]))
    out = np.zeros((len(texts), embedder.dim), dtype=np.float32)
    for start in range(0, len(order), chunk):
        part = order[start:start + chunk]
        out[part] = embedder.encode([texts[k] for k in part])
    return out


def _closest_rule(rule: Rule, old_rules: Sequence[Rule], ctx) -> Tuple[Optional[Rule], float]:
    best, best_sim = None, -1.0
    for old in old_rules:
        if old.negative or not old.phrases or not rule.phrases:
            continue
        sim = float(np.mean([max(ctx.sim(p, q) for q in old.phrases) for p in rule.phrases]))
        if _same_kind_words(rule, old):
            sim = max(sim, ctx.options.same_kind)
        if _poles_conflict(rule, old):
            sim -= 0.5
        if sim > best_sim:
            best, best_sim = old, sim
    return best, best_sim


def _has_poles(o: str, rule: Rule, ctx) -> bool:
    """Return False when `o` leans to the rival side of an attribute the rule names.

    "Sweet snacks" narrows snacks by taste: peanuts fit "snacks", but their name or their
    embedding says savoury, so they are not taken.
    """
    for axis, pole in _rule_poles(rule).items():
        if _affinity(o, pole, axis, ctx, ctx.options) < -ctx.options.pole_doubt:
            return False
    return True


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


def _beats_siblings(o: str, rule: Rule, ctx) -> bool:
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
        kinds = _member_index().get(' '.join(name_tokens(phrase)), ())
        if any(mentions_object(m, o) for m in kinds):
            return True  # "coats" names a whole category and the parka is one of its kinds
        own = max([ctx.sim(o, phrase)] + [ctx.sim(o, m) for m in named])
        if not siblings or own >= max(ctx.sim(o, m) for m in siblings):
            return True
    return False


@functools.lru_cache(maxsize=512)
def sibling_members(phrase: str) -> Tuple[Tuple[str, ...], Tuple[str, ...]]:
    """Return the vocabulary members `phrase` names and their siblings (same categories).

    "old magazines" names the member "magazine"; its siblings are the other members of the
    categories that list it (novel, textbook, letter, ...), less any kind of magazine.
    """
    table = _member_index()
    named = tuple(sorted({m for members in table.values() for m in members
                          if mentions_object(m, phrase)}))
    if not named:
        return (), ()
    siblings = {m for members in table.values() if set(members) & set(named)
                for m in members
                if not any(mentions_object(n, m) or mentions_object(m, n) for n in named)}
    return named, tuple(sorted(siblings))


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


def _rule_poles(rule: Rule) -> Dict[str, AttributePole]:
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


def _poles_conflict(a: Rule, b: Rule) -> bool:
    pa, pb = _rule_poles(a), _rule_poles(b)
    return any(axis in pb and pb[axis].name != pole.name for axis, pole in pa.items())


def _active_axes(rules: Sequence[Rule]) -> Dict[str, Dict[int, str]]:
    """Return axis -> {rule index: pole name} for axes on which two rules take sides."""
    per_axis: Dict[str, Dict[int, str]] = {}
    for k, rule in enumerate(rules):
        for axis, pole in _rule_poles(rule).items():
            per_axis.setdefault(axis, {})[k] = pole.name
    return {axis: poles for axis, poles in per_axis.items() if len(set(poles.values())) >= 2}


def _strip_poles(phrase: str) -> str:
    words = load_vocabulary().attribute_words
    kept = [t for t in tokenize(phrase) if t not in words and not any(
        t.startswith(w + '-') for w in ('light', 'dark'))]
    return ' '.join(kept) or phrase


def _cue(o: str, pole: AttributePole, axis: str) -> float:
    """Return +1 when the name carries a cue word of `pole` only, -1 of a rival only, else 0."""
    tokens = set()
    for t in tokenize(o):
        tokens.add(t)
        tokens.update(t.split('-'))
    poles = load_vocabulary().axis_poles(axis)
    own = bool(tokens & pole.words)
    rival = any(tokens & p.words for p in poles if p.name != pole.name)
    return 1.0 if own and not rival else -1.0 if rival and not own else 0.0


def _affinity(o: str, pole: AttributePole, axis: str, ctx, opt: Options) -> float:
    cue = _cue(o, pole, axis)
    if cue:
        return opt.cue_strength * cue
    poles = load_vocabulary().axis_poles(axis)
    sims = [ctx.sim(o, p.text) for p in poles]
    return float(np.tanh(opt.attribute_scale * (ctx.sim(o, pole.text) - np.mean(sims))))


def _swap(reading: Reading, old_rules: Sequence[Rule], choice: Dict[str, str]) -> Dict[str, str]:
    """Exchange two receptacles' groups: the two it names, or the original's only two."""
    pair = list(dict.fromkeys(reading.swap_receptacles))
    if len(pair) < 2:
        pair = list(dict.fromkeys(r.receptacle for r in old_rules if not r.negative))
    if len(pair) != 2:
        return choice
    a, b = pair
    return {o: (b if r == a else a if r == b else r) for o, r in choice.items()}


class _Concepts:
    """Every vocabulary category with its typical members, embedded once per embedder."""

    def __init__(self, embedder, opt: Options) -> None:
        table = _member_index()
        self.names = sorted(table)
        self.opt = opt
        members = sorted({m for name in self.names for m in table[name]})
        at = {m: k for k, m in enumerate(members)}
        self.name_vectors = _encode(embedder, [opt.category_template.format(n)
                                               for n in self.names])
        self.member_vectors = _encode(embedder, members)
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

    def profiles(self, objects: Sequence[str], ctx: _Context) -> np.ndarray:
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


def category_members(phrase: str, with_modifier: bool = True) -> Tuple[str, ...]:
    """Return typical members of the category `phrase` names, from the shipped vocabulary.

    The whole phrase is looked up first, then ever shorter tails of it ("small cookware" ->
    "cookware"); the words dropped on the way qualify the members ("small frying pan").
    """
    table = _member_index()
    tokens = [t for t in tokenize(phrase) if t.isalnum() or '-' in t or "'" in t]
    for start in range(len(tokens)):
        key = ' '.join(singular(t) for t in tokens[start:])
        if key in table:
            modifier = ' '.join(tokens[:start])
            if modifier and with_modifier:
                return tuple(f'{modifier} {m}' for m in table[key])
            return table[key]
    return ()


@functools.lru_cache(maxsize=1)
def _member_index() -> Dict[str, Tuple[str, ...]]:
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


def choose_receptacles(objects: Sequence[str], receptacles: Sequence[str],
                       preference: Preference, embedder=None) -> Dict[str, str]:
    """Return a receptacle for each object (constrained choice from the scene's names)."""
    planner = OfflinePlanner(embedder)
    return planner.assign(objects, receptacles, preference)
