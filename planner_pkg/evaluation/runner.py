"""The evaluation protocols, as plain functions over scenarios and a planner.

- `run_single`: plan the unseen objects of each scenario under one preference (the human
  notes, an LLM/offline summary of the seen examples, or the examples alone).
- `run_dynamic`: plan, execute a seeded random number of steps, take the update, replan the
  rest with what is already placed, and score the final receptacle of every unseen object
  against `updated_placements`; the open-loop baseline keeps the first plan.
- `run_replay`: TidyBot's summarisation pipeline, prompt for prompt, through recorded replies.
Accuracies follow TidyBot: per scenario, correct unseen objects / unseen objects; the
aggregate is the mean over scenarios.
"""

from __future__ import annotations

from collections import defaultdict
import logging
import random
import time
from typing import Any, Callable, Dict, Iterable, List, Mapping, Optional, Sequence, Tuple

from planner_pkg.core.language.rules import preference_rules_of
from planner_pkg.core.llm import LLM, LLMError
from planner_pkg.core.prompts import calls, load_template, quote_list
from planner_pkg.core.replies import parse_plan
from planner_pkg.core.types import Placement, Preference, Scenario, Scene

LOG = logging.getLogger(__name__)

PREFERENCE_MODES = ('human', 'summary', 'examples')
Summarizer = Callable[[Sequence[Placement], Sequence[str]], str]


def score_placements(predicted: Iterable[Placement],
                     correct: Sequence[Placement]) -> Tuple[List[bool], float]:
    """Return (one flag per predicted call, accuracy), scored the TidyBot way.

    Only the first call of an object counts; objects never placed count wrong; the
    accuracy is over the correct placements.
    """
    expected = {p.object_name: p.receptacle for p in correct}
    flags = []
    for p in predicted:
        flags.append(p.object_name in expected and expected.pop(p.object_name) == p.receptacle)
    return flags, (sum(flags) / len(correct) if correct else 0.0)


def _mean(values: Sequence[float]) -> float:
    return float(sum(values) / len(values)) if values else 0.0


def _by_group(rows: Sequence[Mapping[str, Any]], key: str,
              fields: Sequence[str]) -> Dict[str, Dict[str, float]]:
    groups: Dict[str, List[Mapping[str, Any]]] = defaultdict(list)
    for row in rows:
        values = row.get(key) or []
        for value in ([values] if isinstance(values, str) else values):
            groups[value].append(row)
    out = {}
    for name in sorted(groups):
        out[name] = {f: _mean([r[f] for r in groups[name]]) for f in fields}
        out[name]['n'] = len(groups[name])
    return out


def make_preference(scenario: Scenario, mode: str,
                    summarizer: Optional[Summarizer] = None) -> Preference:
    """Return the preference a scenario is planned under ('human', 'summary', 'examples')."""
    examples = list(scenario.seen_placements)
    if mode == 'human':
        text = scenario.annotator_notes
    elif mode == 'summary':
        if summarizer is None:
            raise ValueError("preference mode 'summary' needs a summarizer")
        text = summarizer(examples, scenario.receptacles)
    elif mode == 'examples':
        text = ''
    else:
        raise ValueError(f'unknown preference mode {mode!r}; choose one of '
                         f'{", ".join(PREFERENCE_MODES)}')
    return Preference(text=text, history=[text] if text else [], examples=examples)


def _progress(items: Sequence[Any], enabled: bool, desc: str):
    if not enabled:
        return items
    from tqdm import tqdm
    return tqdm(items, desc=desc, unit='scenario', leave=False)


def _repair_counts(plan) -> Dict[str, int]:
    counts: Dict[str, int] = defaultdict(int)
    for repair in plan.diagnostics.repairs:
        counts[repair.kind] += 1
    return dict(counts)


def run_single(scenarios: Sequence[Scenario], planner, preference: str = 'human',
               summarizer: Optional[Summarizer] = None, progress: bool = True) -> Dict[str, Any]:
    """Plan every scenario's unseen objects and score them against `unseen_placements`."""
    rows = []
    started = time.monotonic()
    for scenario in _progress(scenarios, progress, 'single'):
        t0 = time.monotonic()
        pref = make_preference(scenario, preference, summarizer)
        plan = planner.plan(scenario.unseen_scene(), pref)
        flags, accuracy = score_placements(plan.steps, scenario.unseen_placements)
        predicted = plan.as_dict()
        rows.append({
            'index': scenario.index, 'tags': list(scenario.tags), 'accuracy': accuracy,
            'n': len(scenario.unseen_objects), 'preference': pref.text,
            'wrong': [{'object': p.object_name, 'expected': p.receptacle,
                       'predicted': predicted.get(p.object_name)}
                      for p in scenario.unseen_placements
                      if predicted.get(p.object_name) != p.receptacle],
            'repairs': _repair_counts(plan), 'llm_calls': plan.diagnostics.llm_calls,
            'seconds': round(time.monotonic() - t0, 4),
        })
    objects = sum(r['n'] for r in rows)
    correct = sum(r['n'] - len(r['wrong']) for r in rows)
    aggregated = {
        'accuracy': _mean([r['accuracy'] for r in rows]),
        'object_accuracy': correct / objects if objects else 0.0,
        'scenarios': len(rows), 'objects': objects,
        'by_tag': _by_group(rows, 'tags', ['accuracy']),
        'llm_calls': sum(r['llm_calls'] for r in rows),
        'seconds': round(time.monotonic() - started, 3),
    }
    return {'aggregated': aggregated, 'per_scenario': rows}


def interrupt_after(scenario: Scenario, seed: int) -> int:
    """Return the seeded number of steps executed before the update (1 <= k < n when n > 1)."""
    n = len(scenario.unseen_objects)
    if n < 2:
        return n
    rng = random.Random(f'{seed}:{scenario.index}:{n}')
    return rng.randint(1, n - 1)


def run_dynamic(scenarios: Sequence[Scenario], planner, seed: int = 0,
                preference: str = 'human', summarizer: Optional[Summarizer] = None,
                progress: bool = True) -> Dict[str, Any]:
    """Run the interrupt-and-replan protocol; score closed loop and the open-loop baseline."""
    rows = []
    started = time.monotonic()
    for scenario in _progress(scenarios, progress, 'dynamic'):
        if not scenario.is_dynamic:
            raise ValueError(f'scenario {scenario.index} has no updated_annotator_notes')
        t0 = time.monotonic()
        original = make_preference(scenario, preference, summarizer)
        first = planner.plan(scenario.unseen_scene(), original)
        k = interrupt_after(scenario, seed)
        placed = {s.object_name: s.receptacle for s in first.steps[:k]}
        updated = original.with_update(scenario.updated_annotator_notes or '')
        # What the gate publishes with an accepted request: the history read once into rules.
        updated.rules = preference_rules_of(updated, scenario.receptacles,
                                            scenario.unseen_objects)
        remaining = [o for o in scenario.unseen_objects if o not in placed]
        second = planner.plan(Scene.of(remaining, scenario.receptacles), updated, placed=placed)
        final = dict(placed)
        for step in second.steps:
            final[step.object_name] = step.receptacle
        expected = {p.object_name: p.receptacle for p in scenario.updated_placements}
        open_loop = first.as_dict()
        n = len(expected)
        closed_ok = [o for o in expected if final.get(o) == expected[o]]
        open_ok = [o for o in expected if open_loop.get(o) == expected[o]]
        moved = [s.object_name for s in second.steps if s.object_name in placed]
        rows.append({
            'index': scenario.index, 'kind': scenario.kind or 'unlabelled',
            'tags': list(scenario.tags), 'executed_before_update': k,
            'accuracy': len(closed_ok) / n if n else 0.0,
            'open_loop_accuracy': len(open_ok) / n if n else 0.0,
            'n': n, 'moved': moved,
            'wrong': [{'object': o, 'expected': expected[o], 'final': final.get(o),
                       'first': open_loop.get(o)}
                      for o in expected if final.get(o) != expected[o]],
            'repairs': _repair_counts(second),
            'llm_calls': first.diagnostics.llm_calls + second.diagnostics.llm_calls,
            'seconds': round(time.monotonic() - t0, 4),
        })
    fields = ['accuracy', 'open_loop_accuracy']
    aggregated = {
        'accuracy': _mean([r['accuracy'] for r in rows]),
        'open_loop_accuracy': _mean([r['open_loop_accuracy'] for r in rows]),
        'scenarios': len(rows), 'seed': seed,
        'by_kind': _by_group(rows, 'kind', fields),
        'by_tag': _by_group(rows, 'tags', fields),
        'llm_calls': sum(r['llm_calls'] for r in rows),
        'seconds': round(time.monotonic() - started, 3),
    }
    return {'aggregated': aggregated, 'per_scenario': rows}


def tidybot_first_line(completion: str) -> str:
    """Return the first non-empty line of a summary completion, stripped (TidyBot's rule)."""
    for line in completion.split('\n'):
        if line.strip():
            return line.strip()
    return ''


def run_replay(scenarios: Sequence[Scenario], llm: LLM, grounder=None,
               progress: bool = True) -> Dict[str, Any]:
    """Replay TidyBot's summarisation pipeline: summarise the seen, place the unseen objects.

    The prompts are TidyBot's own (templates `tidybot_summary` and `tidybot_placement`), so
    the replay backend finds each recorded reply. `accuracy` scores the parsed calls exactly
    as written (TidyBot's measure); with a `grounder`, `grounded_accuracy` scores them
    after grounding to the scene names.
    """
    summary_t = load_template('tidybot_summary')
    placement_t = load_template('tidybot_placement')
    rows = []
    started = time.monotonic()
    for scenario in _progress(scenarios, progress, 'replay'):
        summary_prompt = summary_t.render(
            objects_str=quote_list(scenario.seen_objects),
            receptacles_str=quote_list(scenario.receptacles),
            placements_str=calls(scenario.seen_placements))
        row: Dict[str, Any] = {'index': scenario.index, 'tags': list(scenario.tags)}
        try:
            summary = tidybot_first_line(llm.generate(summary_prompt, stop=summary_t.stop,
                                                      max_tokens=summary_t.max_tokens))
            objects = scenario.unseen_objects
            placement_prompt = placement_t.render(
                summary=summary, objects_str=quote_list(objects),
                receptacles_str=quote_list(scenario.receptacles), first_object=objects[0])
            completion = llm.generate(placement_prompt, max_tokens=placement_t.max_tokens)
        except LLMError as exc:
            row.update(accuracy=0.0, error=str(exc), summary=None)
            rows.append(row)
            continue
        parsed = parse_plan(completion, first_object=objects[0])
        _, accuracy = score_placements(parsed.placements, scenario.unseen_placements)
        row.update(summary=summary, accuracy=accuracy, n=len(objects),
                   calls=len(parsed.placements))
        if grounder is not None:
            grounded = grounder.ground(parsed.placements, objects, scenario.receptacles)
            steps = [Placement(o, r) for o, r in grounded.assignments.items()]
            row['grounded_accuracy'] = score_placements(steps, scenario.unseen_placements)[1]
            row['missing'] = grounded.missing
        rows.append(row)
    aggregated = {
        'accuracy': _mean([r['accuracy'] for r in rows]),
        'scenarios': len(rows),
        'errors': sum(1 for r in rows if 'error' in r),
        'by_tag': _by_group(rows, 'tags', ['accuracy']),
        'seconds': round(time.monotonic() - started, 3),
    }
    if grounder is not None:
        aggregated['grounded_accuracy'] = _mean([r.get('grounded_accuracy', 0.0) for r in rows])
    return {'aggregated': aggregated, 'per_scenario': rows}
