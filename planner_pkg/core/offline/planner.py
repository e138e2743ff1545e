"""The `embedding` planner: places objects with MiniLM sentence embeddings, no generative model.

Evidence, combined per object and receptacle (`scoring`):
- the rules of the preference (`Preference.rules` as the gate read them, else the texts read
  with `core.language.parse`, the same reader), each scored by the
  cosine between the object name and the rule's category phrase, with "other X" rules yielding
  to more specific ones, "everything else" a fixed default, "non-X" an exclusion, and attribute
  axes (colour, cleanliness, size, weight, material, ...) decided by the object's own cue words
  or its closeness to the pole descriptions, not by its noun (`attributes`);
- the example placements (nearest neighbours and receptacle centroids), which speak for the
  original preference only.
Later requests in `preference.history` override the earlier assignment for the objects they
speak about (`updates`: a restated category moves its whole group; a new or narrower category
moves the objects that fit it better than their current rule), swaps exchange two groups, and
the rest keeps its place. This module holds the planner class that runs those steps.
"""


from __future__ import annotations

import logging
import threading
import time
from typing import Dict, List, Mapping, Optional, Sequence, Tuple

import numpy as np

from planner_pkg.core.errors import check_cancel
from planner_pkg.core.language.clauses import Reading
from planner_pkg.core.language.parse import ParsedRequest, parse
from planner_pkg.core.language.rules import accepted_texts, readings_from_rules
from planner_pkg.core.language.vocabulary import load_vocabulary
from planner_pkg.core.offline.attributes import strip_poles
from planner_pkg.core.offline.concepts import category_members, sibling_members
from planner_pkg.core.offline.context import Context, Options, encode
from planner_pkg.core.offline.scoring import score
from planner_pkg.core.offline.updates import apply_update, follow_references
from planner_pkg.core.types import Placement, Plan, PlanDiagnostics, Preference, Scene

LOG = logging.getLogger(__name__)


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
        planned = list(dict.fromkeys(objects + list(placed)))
        readings, parsed = _read(preference, receptacles, planned)
        if parsed is None:
            diagnostics.add('rules_carried', f'planned from the {len(preference.rules)} rules '
                            'read at the gate (/preference), the texts not read again')
        for request in parsed or ():
            for rewrite in request.rewrites:
                diagnostics.add(f'read_{rewrite.kind}', f'{rewrite.before!r} -> '
                                f'{rewrite.after!r} in {request.text!r}')
        choice = self._assign(planned, receptacles, preference, readings, cancel,
                              avoid=scene.avoid)
        for obj, rec in scene.avoid:
            if obj in choice:
                diagnostics.add('avoided', f'"{obj}" not to "{rec}": "{choice[obj]}" instead')
        steps = [Placement(o, choice[o]) for o in placed if choice[o] != placed[o]]
        steps += [Placement(o, choice[o]) for o in objects]
        diagnostics.seconds = time.monotonic() - started
        return Plan(steps=steps, preference_revision=preference.revision,
                    preference=preference.text, strategy=self.strategy, backend=self.name,
                    diagnostics=diagnostics)

    def assign(self, objects: Sequence[str], receptacles: Sequence[str],
               preference: Preference, cancel: Optional[threading.Event] = None,
               avoid: Sequence[Tuple[str, str]] = ()) -> Dict[str, str]:
        """Return object -> receptacle for every object, under the whole preference history.

        An object whose choice is one of its `avoid` pairs gets its best-scoring receptacle
        among the others (when there is another).
        """
        objects = list(dict.fromkeys(objects))
        readings, _ = _read(preference, receptacles, objects)
        return self._assign(objects, receptacles, preference, readings, cancel, avoid)

    def _assign(self, objects: Sequence[str], receptacles: Sequence[str],
                preference: Preference, readings: Sequence[Reading],
                cancel: Optional[threading.Event] = None,
                avoid: Sequence[Tuple[str, str]] = ()) -> Dict[str, str]:
        """Return `assign`'s answer from the readings of the preference's texts."""
        if not objects:
            return {}
        if not receptacles:
            raise ValueError('the scene has no receptacles')
        examples = [e for e in preference.examples if e.receptacle in receptacles]
        check_cancel(cancel)
        ctx = self._embed(objects, receptacles, readings, examples)
        check_cancel(cancel)
        original = readings[0] if readings else Reading([])
        follow_references(original, [], {}, ctx)
        scores, member = score(objects, receptacles, original, examples, ctx, self.embedder)
        choice = {o: receptacles[int(np.argmax(scores[i]))] for i, o in enumerate(objects)}
        rules = list(original.rules)
        for reading in readings[1:]:
            check_cancel(cancel)
            follow_references(reading, rules, choice, ctx)
            choice, member = apply_update(objects, receptacles, reading, rules, choice, member,
                                          scores, ctx)
            rules += reading.rules
        for obj, rec in avoid:
            if choice.get(obj) == rec:
                choice[obj] = _next_best(objects.index(obj), receptacles, scores,
                                         {r for o, r in avoid if o == obj})
        return choice

    # ------------------------------------------------------------------ embedding
    def _embed(self, objects, receptacles, readings, examples) -> Context:
        texts = set(objects) | set(receptacles) | {e.object_name for e in examples}
        phrases = set()
        for reading in readings:
            phrases.update(reading.swap_items)
            for rule in reading.rules:
                phrases.update(rule.phrases)
                phrases.update(strip_poles(p) for p in rule.phrases)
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
        return Context(dict(zip(texts, encode(self.embedder, texts))), opt, members)


def choose_receptacles(objects: Sequence[str], receptacles: Sequence[str],
                       preference: Preference, embedder=None) -> Dict[str, str]:
    """Return a receptacle for each object (constrained choice from the scene's names)."""
    planner = OfflinePlanner(embedder)
    return planner.assign(objects, receptacles, preference)


def _next_best(row: int, receptacles: Sequence[str], scores, banned) -> str:
    """Return the best-scoring receptacle of object `row` that is not `banned`."""
    order = np.argsort(-np.asarray(scores[row]), kind='stable')
    allowed = [receptacles[int(j)] for j in order if receptacles[int(j)] not in banned]
    return allowed[0] if allowed else receptacles[int(order[0])]


def _read(preference: Preference, receptacles: Sequence[str], objects: Sequence[str]
          ) -> Tuple[List[Reading], Optional[List[ParsedRequest]]]:
    """Return a `Reading` per accepted text, and the parses when the texts were read here.

    The parses are None when the rules the gate carried fit (`readings_from_rules`).
    """
    carried = readings_from_rules(preference, receptacles)
    if carried is not None:
        return carried, None
    parsed = [parse(text, receptacles, objects) for text in accepted_texts(preference)]
    return [request.reading(k) for k, request in enumerate(parsed)], parsed
