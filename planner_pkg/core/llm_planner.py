"""The LLM planner: one prompting strategy, a tolerant reader, grounding, re-ask and fill.

`LLMPlanner` renders the strategy's prompt, reads the reply with the tolerant parser, grounds
every name to the scene, asks once more for the objects the reply left out, and fills whatever
is still missing with the offline planner's constrained choice, so the plan is always complete
and valid. `plan.diagnostics` records every repair. Build one with
`planner_pkg.core.backends.make_planner`.
"""

from __future__ import annotations

from collections import Counter
import logging
import threading
import time
from typing import Any, Dict, List, Mapping, Optional, Sequence, Tuple

from planner_pkg.core.deadline import current_deadline, deadline_scope
from planner_pkg.core.errors import LLMConfigError, check_cancel
from planner_pkg.core.grounding import Grounder
from planner_pkg.core.llm.base import can_score
from planner_pkg.core.prompts import (
    Template,
    calls,
    load_template,
    quote_list,
    strategies,
    strategy_template,
)
from planner_pkg.core.protocols import LLM
from planner_pkg.core.replies import parse_plan
from planner_pkg.core.types import Placement, Plan, PlanDiagnostics, Preference, Scene

LOG = logging.getLogger(__name__)

COMMONSENSE = 'Put objects into their appropriate receptacles.'

__all__ = ['LLMPlanner', 'preference_summary']


def preference_summary(preference: Preference) -> str:
    """Return the text to put in the prompt's summary line for a first plan."""
    if preference.original.strip():
        return preference.original.strip()
    if preference.examples:
        shown = '; '.join(f'{e.object_name} -> {e.receptacle}' for e in preference.examples)
        return f'Put each object where similar objects went in these examples: {shown}.'
    return COMMONSENSE


class LLMPlanner:
    """Plan with an LLM and one prompting strategy; the plan is always complete and valid."""

    def __init__(self, llm: LLM, strategy: str = 'few_shot', self_repair: bool = False,
                 samples: Optional[int] = None, sample_temperature: float = 0.7,
                 temperature: float = 0.0, reask: bool = True, fallback: Any = None,
                 grounder: Optional[Grounder] = None, embedder: Any = None,
                 max_tokens: Optional[int] = None,
                 choice: str = 'generate') -> None:
        """Use `llm` with `strategy`.

        A strategy whose front matter sets `samples` (self-consistency) draws that many
        replies at `sample_temperature` (or `samples` here) and votes per object; the others
        make one call at `temperature`. `fallback` is any object with
        `assign(objects, receptacles, preference)` (default: the offline planner).
        `choice='score'` (strategies with `scoring: true`, backends that can score, such as a
        small local model) picks each object's receptacle by the log-probability of its call.
        """
        template = strategy_template(strategy)
        if choice not in ('generate', 'score'):
            raise LLMConfigError(f"choice must be 'generate' or 'score', not {choice!r}.")
        if choice == 'score' and (not template.scoring or not can_score(llm)):
            scorers = ', '.join(s for s in strategies() if strategy_template(s).scoring)
            raise LLMConfigError(f"choice='score' needs a strategy that scores ({scorers}) and "
                                 f'a backend that can score continuations ({llm.name} with '
                                 f'{strategy}).')
        self.choice = choice
        self.llm = llm
        self.name = llm.name
        self.strategy = strategy + ('+self_repair' if self_repair else '')
        self.base_strategy = strategy
        self.self_repair = self_repair
        # A strategy that votes says how many samples in its front matter; `samples` overrides.
        self.samples = (max(1, int(samples or template.samples))
                        if template.samples is not None else 1)
        self.sample_temperature = float(sample_temperature)
        self.temperature = float(temperature)
        self.reask = reask
        self.max_tokens = max_tokens
        self._embedder = embedder
        self._fallback = fallback
        self.grounder = grounder or Grounder(embedder=embedder)
        self.template = template
        self._block = load_template('preference')
        self._replan_block = load_template('replan')
        self._repair = load_template('self_repair')

    # ------------------------------------------------------------------ public API
    def plan(self, scene: Scene, preference: Preference,
             placed: Optional[Mapping[str, str]] = None,
             cancel: Optional[threading.Event] = None) -> Plan:
        """Return a step per scene object, plus a move per placed object that should move."""
        started = time.monotonic()
        diagnostics = PlanDiagnostics()
        placed = dict(placed or {})
        receptacles = list(dict.fromkeys(scene.receptacles))
        objects = [o for o in dict.fromkeys(scene.objects) if o not in placed]
        if len(objects) != len(scene.objects):
            diagnostics.add('dropped_duplicate', 'repeated or already placed scene objects '
                            'were planned once')
        decide = objects + [o for o in placed if o not in objects]
        assignments: Dict[str, str] = {}
        if decide:
            if not receptacles:
                raise ValueError('the scene has no receptacles')
            block = self.preference_block(preference, placed)
            if self.choice == 'score':
                scored = self._scored(decide, receptacles, block, diagnostics, cancel)
                return self._finish(objects, placed, self._avoid(scene, scored, preference,
                                                                 diagnostics, cancel),
                                    preference, diagnostics, started)
            assignments, missing = self._ask(decide, decide, receptacles, block, {},
                                             diagnostics, cancel)
            if missing and self.reask:
                diagnostics.add('reasked', f'asked again for {len(missing)} object(s) the '
                                f'reply left out: {", ".join(missing)}')
                assignments, missing = self._ask(missing, decide, receptacles, block,
                                                 assignments, diagnostics, cancel)
            if missing:
                assignments.update(self._fill(missing, receptacles, preference, diagnostics,
                                              cancel))
            if self.self_repair:
                assignments = self._self_repair(decide, receptacles, block, assignments,
                                                diagnostics, cancel)
            assignments = self._avoid(scene, assignments, preference, diagnostics, cancel)
        return self._finish(objects, placed, assignments, preference, diagnostics, started)

    def _finish(self, objects: Sequence[str], placed: Mapping[str, str],
                assignments: Mapping[str, str], preference: Preference,
                diagnostics: PlanDiagnostics, started: float) -> Plan:
        steps = [Placement(o, assignments[o]) for o in objects]
        steps += [Placement(o, assignments[o]) for o in placed
                  if o in assignments and assignments[o] != placed[o]]
        diagnostics.seconds = time.monotonic() - started
        return Plan(steps=steps, preference_revision=preference.revision,
                    preference=preference.text, strategy=self.strategy, backend=self.name,
                    diagnostics=diagnostics)

    def preference_block(self, preference: Preference,
                         placed: Optional[Mapping[str, str]] = None) -> str:
        """Return the prompt's preference lines: the summary, or summary + newer requests."""
        updates = [u.strip() for u in preference.updates if u and u.strip()]
        if not updates:
            block = self._block.render(summary=preference_summary(preference))
        else:
            if len(updates) == 1:
                lines = [f'# New request: {updates[0]}']
            else:
                lines = [f'# New request {i} of {len(updates)}: {u}'
                         for i, u in enumerate(updates, 1)]
                lines.append('# A later request wins over an earlier one where they disagree.')
            block = self._replan_block.render(original=preference_summary(preference),
                                              updates_str='\n'.join(lines))
        if placed:
            shown = ', '.join(f'"{o}" in the {r}' for o, r in placed.items())
            block += f'\n# Already put away: {shown} (plan them again; they move if needed)'
        return block

    # ------------------------------------------------------------------ steps
    def _render(self, template: Template, objects: Sequence[str], receptacles: Sequence[str],
                block: str, **extra: str) -> str:
        return template.render(preference_block=block, objects_str=quote_list(objects),
                                receptacles_str=quote_list(receptacles),
                                first_object=objects[0], **extra)

    def _call(self, prompt: str, template: Template, temperature: float,
              diagnostics: PlanDiagnostics, cancel: Optional[threading.Event]) -> str:
        check_cancel(cancel)
        # The backend bounds its tries by the current deadline; `cancel` also stops retries.
        with deadline_scope(current_deadline().with_cancel(cancel)):
            reply = self.llm.generate(prompt, stop=template.stop,
                                      max_tokens=self.max_tokens or template.max_tokens,
                                      temperature=temperature)
        diagnostics.llm_calls += 1
        diagnostics.raw_outputs.append(reply)
        check_cancel(cancel)
        return reply

    def _ask(self, objects: Sequence[str], scope: Sequence[str], receptacles: Sequence[str],
             block: str, already: Dict[str, str], diagnostics: PlanDiagnostics,
             cancel: Optional[threading.Event]) -> Tuple[Dict[str, str], List[str]]:
        """Ask the strategy's prompt about `objects`; return assignments and the missing.

        Names are grounded against `scope` (every object of the plan), so a re-ask reply
        that repeats an object decided before is not taken for an unknown name.
        """
        template = self.template
        prompt = self._render(template, objects, receptacles, block)
        first = objects[0] if template.output == 'continuation' else None
        sampled = self.samples > 1 and self.sample_temperature > 0
        count = self.samples if sampled else 1
        temperature = self.sample_temperature if sampled else self.temperature
        votes: Dict[str, Counter] = {}
        first_vote: Dict[Tuple[str, str], int] = {}
        for k in range(count):
            reply = self._call(prompt, template, temperature, diagnostics, cancel)
            parsed = parse_plan(reply, first_object=first)
            for kind, detail in parsed.notes:
                diagnostics.add(f'parse_{kind}', detail)
            grounded = self.grounder.ground(parsed.placements, scope, receptacles)
            diagnostics.repairs.extend(grounded.repairs)
            for obj, rec in grounded.assignments.items():
                if obj not in objects:
                    continue
                votes.setdefault(obj, Counter())[rec] += 1
                first_vote.setdefault((obj, rec), k)
        result = dict(already)
        for obj, counter in votes.items():
            if obj in result:
                continue
            # most votes; on a tie the receptacle an earlier sample chose
            ranked = sorted(counter.items(), key=lambda rv: (-rv[1], first_vote[(obj, rv[0])]))
            result[obj] = ranked[0][0]
            if len(ranked) > 1:
                tally = ', '.join(f'{r}: {v}' for r, v in ranked)
                diagnostics.add('voted', f'"{obj}" samples disagreed ({tally}); '
                                f'took "{result[obj]}"')
        missing = [o for o in objects if o not in result]
        return result, missing

    def _scored(self, objects: Sequence[str], receptacles: Sequence[str], block: str,
                diagnostics: PlanDiagnostics,
                cancel: Optional[threading.Event]) -> Dict[str, str]:
        """Choose each object's receptacle by the score of `"<receptacle>")` after its call."""
        result = {}
        options = [f' "{r}")' for r in receptacles]
        for obj in objects:
            check_cancel(cancel)
            prompt = self.template.render(
                preference_block=block, objects_str=quote_list(objects),
                receptacles_str=quote_list(receptacles), first_object=obj)
            scores = self.llm.score(prompt, options)  # type: ignore[attr-defined]
            diagnostics.llm_calls += 1
            best = max(range(len(receptacles)), key=lambda i: scores[i])
            result[obj] = receptacles[best]
        check_cancel(cancel)
        return result

    def _fill(self, missing: Sequence[str], receptacles: Sequence[str], preference: Preference,
              diagnostics: PlanDiagnostics,
              cancel: Optional[threading.Event]) -> Dict[str, str]:
        """Choose a receptacle for each object the LLM never placed (constrained choice)."""
        check_cancel(cancel)
        if self._fallback is None:
            from planner_pkg.core.offline import OfflinePlanner
            self._fallback = OfflinePlanner(embedder=self._embedder)
        choice = self._fallback.assign(list(missing), list(receptacles), preference)
        for obj in missing:
            diagnostics.add('filled', f'"{obj}" -> "{choice[obj]}" by the offline planner')
        return {o: choice[o] for o in missing}

    def _avoid(self, scene: Scene, assignments: Dict[str, str], preference: Preference,
               diagnostics: PlanDiagnostics,
               cancel: Optional[threading.Event]) -> Dict[str, str]:
        """Move every assignment the scene avoids to that object's next best receptacle."""
        out = dict(assignments)
        for obj, rec in scene.avoid:
            if out.get(obj) == rec:
                allowed = scene.allowed(obj)
                out[obj] = self._fill([obj], allowed, preference, diagnostics, cancel)[obj]
                diagnostics.add('avoided', f'"{obj}" not to "{rec}": "{out[obj]}" instead')
        return out

    def _self_repair(self, objects: Sequence[str], receptacles: Sequence[str], block: str,
                     assignments: Dict[str, str], diagnostics: PlanDiagnostics,
                     cancel: Optional[threading.Event]) -> Dict[str, str]:
        """Show the plan to the LLM, ask it to fix wrong calls, keep the valid fixes."""
        current = [Placement(o, assignments[o]) for o in objects]
        prompt = self._render(self._repair, objects, receptacles, block,
                              placements_str=calls(current))
        reply = self._call(prompt, self._repair, self.temperature, diagnostics, cancel)
        parsed = parse_plan(reply)
        if parsed.section != 'fixed plan':
            diagnostics.add('self_repair', 'the self-check gave no fixed plan; plan kept')
            return assignments
        grounded = self.grounder.ground(parsed.placements, objects, receptacles)
        diagnostics.repairs.extend(grounded.repairs)
        fixed = dict(assignments)
        for obj, rec in grounded.assignments.items():
            if rec != fixed[obj]:
                diagnostics.add('self_repair', f'"{obj}": "{fixed[obj]}" -> "{rec}"')
                fixed[obj] = rec
        return fixed
