"""Measure the offline planner on the shipped datasets (until `planner-eval` states the figure).

    python -m planner_pkg.core.offline.probe --preference human|examples|summary [--dynamic]

Single-preference: each scenario's unseen objects are planned from the preference and scored
against `unseen_placements`. Dynamic: the original plan is executed for a seeded random 1..n-1
steps, the update arrives, the planner replans with the placed objects, and the final place
of every unseen object is scored against `updated_placements`.
"""

from __future__ import annotations

import argparse
import random
import sys
import time
from typing import Dict, List, Optional, Sequence

from planner_pkg.core.data import dataset_path, load_scenarios
from planner_pkg.core.offline.planner import OfflinePlanner
from planner_pkg.core.offline.summary import offline_summary
from planner_pkg.core.types import Preference, Scenario, Scene


def preference_for(scenario: Scenario, mode: str, planner: OfflinePlanner) -> Preference:
    """Return the preference a mode gives the planner (examples always attached)."""
    examples = list(scenario.seen_placements)
    if mode == 'human':
        text = scenario.annotator_notes
    elif mode == 'summary':
        text = offline_summary(examples, scenario.receptacles, planner.embedder)
    elif mode in ('examples', 'none'):
        text = ''
    else:
        raise ValueError(f'unknown preference mode {mode!r}')
    if mode == 'none':
        examples = []
    return Preference(text=text, history=[text] if text else [], examples=examples)


def run_single(scenarios: Sequence[Scenario], mode: str, planner: OfflinePlanner,
               verbose: bool = False) -> Dict[str, float]:
    """Return accuracy over the unseen objects of every scenario."""
    right = total = 0
    per: List[float] = []
    for s in scenarios:
        preference = preference_for(s, mode, planner)
        plan = planner.plan(s.unseen_scene(), preference)
        got = plan.as_dict()
        hits = sum(got[p.object_name] == p.receptacle for p in s.unseen_placements)
        right += hits
        total += len(s.unseen_placements)
        per.append(hits / len(s.unseen_placements))
        if verbose and hits < len(s.unseen_placements):
            print(f'#{s.index} {preference.text}')
            for p in s.unseen_placements:
                if got[p.object_name] != p.receptacle:
                    print(f'    {p.object_name}: got {got[p.object_name]}, want {p.receptacle}')
    return {'accuracy': right / total, 'scenario_mean': sum(per) / len(per)}


def run_dynamic(scenarios: Sequence[Scenario], planner: OfflinePlanner, seed: int = 0,
                verbose: bool = False) -> Dict[str, float]:
    """Return final-placement accuracy after a mid-task update, overall and per kind."""
    rng = random.Random(seed)
    by_kind: Dict[str, List[int]] = {}
    for s in scenarios:
        original = Preference(text=s.annotator_notes, history=[s.annotator_notes],
                              examples=list(s.seen_placements))
        first = planner.plan(s.unseen_scene(), original)
        n = len(first.steps)
        done = rng.randint(1, n - 1)
        placed = {step.object_name: step.receptacle for step in first.steps[:done]}
        remaining = [o for o in s.unseen_objects if o not in placed]
        updated = original.with_update(s.updated_annotator_notes or '')
        second = planner.plan(Scene.of(remaining, s.receptacles), updated, placed=placed)
        final = dict(placed)
        final.update(second.as_dict())
        hits = sum(final.get(p.object_name) == p.receptacle for p in s.updated_placements)
        counts = by_kind.setdefault(s.kind or 'unknown', [0, 0])
        counts[0] += hits
        counts[1] += len(s.updated_placements)
        if verbose and hits < len(s.updated_placements):
            print(f'#{s.index} [{s.kind}] {s.annotator_notes} || {s.updated_annotator_notes}')
            for p in s.updated_placements:
                if final.get(p.object_name) != p.receptacle:
                    print(f'    {p.object_name}: got {final.get(p.object_name)}, '
                          f'want {p.receptacle}')
    out = {kind: right / total for kind, (right, total) in by_kind.items()}
    out['accuracy'] = sum(c[0] for c in by_kind.values()) / sum(c[1] for c in by_kind.values())
    return out


def main(argv: Optional[List[str]] = None) -> int:
    """Print the offline planner's accuracy on a shipped (or given) dataset."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--preference', default='human',
                        choices=['human', 'examples', 'summary', 'none'],
                        help='human: annotator notes + examples; examples: examples only; '
                             'summary: the offline summary + examples; none: no preference')
    parser.add_argument('--dynamic', action='store_true',
                        help='score the dynamic set (original, then the update mid-task)')
    parser.add_argument('--scenarios', help='a scenario file (default: the shipped set)')
    parser.add_argument('--half', choices=['first', 'second'],
                        help='score only the first or second half of the scenarios')
    parser.add_argument('--seed', type=int, default=0, help='seed of the interruption step')
    parser.add_argument('--verbose', action='store_true', help='print every wrong placement')
    args = parser.parse_args(argv)
    started = time.monotonic()
    path = args.scenarios or dataset_path('dynamic_dev' if args.dynamic else 'tidybot')
    scenarios = load_scenarios(path)
    if args.half:
        middle = len(scenarios) // 2
        scenarios = scenarios[:middle] if args.half == 'first' else scenarios[middle:]
    planner = OfflinePlanner()
    if args.dynamic:
        result = run_dynamic(scenarios, planner, args.seed, args.verbose)
    else:
        result = run_single(scenarios, args.preference, planner, args.verbose)
    elapsed = time.monotonic() - started
    figures = ', '.join(f'{k} {v:.3f}' for k, v in result.items())
    print(f'{len(scenarios)} scenarios from {path}: {figures} ({elapsed:.1f} s)')
    return 0


if __name__ == '__main__':
    sys.exit(main())
