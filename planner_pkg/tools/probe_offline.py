"""Measure the offline planner with the evaluation harness's own protocols, with error listing.

    python -m planner_pkg.tools.probe_offline --preference human|examples|summary [--dynamic]
        [--half first|second] [--verbose]

The figures are those of `planner_pkg.evaluation.runner` (the same functions the `planner-eval`
command calls): `accuracy` is TidyBot's mean over scenarios of the share of unseen objects
placed right, `object_accuracy` the share over all objects. The probe only adds halves of the
set (to check a change on both) and a listing of every wrong placement.
"""

from __future__ import annotations

import argparse
import sys
import time
from typing import Any, Dict, List, Optional

from planner_pkg.core.data import dataset_path, load_scenarios
from planner_pkg.core.offline.context import Options
from planner_pkg.core.offline.planner import OfflinePlanner
from planner_pkg.core.offline.summary import offline_summary
from planner_pkg.evaluation.runner import run_dynamic, run_single


def _figures(result: Dict[str, Any], dynamic: bool) -> str:
    aggregated = result['aggregated']
    parts = [f'accuracy {aggregated["accuracy"]:.3f} (mean over scenarios)']
    if dynamic:
        parts += [f'{kind} {row["accuracy"]:.3f}'
                  for kind, row in aggregated['by_kind'].items()]
    else:
        parts.append(f'object accuracy {aggregated["object_accuracy"]:.3f}')
    return ', '.join(parts)


def _print_wrong(result: Dict[str, Any]) -> None:
    for row in result['per_scenario']:
        if not row['wrong']:
            continue
        print(f'#{row["index"]} {row.get("preference", row.get("kind", ""))}')
        for wrong in row['wrong']:
            got = wrong.get('predicted', wrong.get('final'))
            print(f'    {wrong["object"]}: got {got}, want {wrong["expected"]}')


def _option(text: str):
    name, _, value = text.partition('=')
    default = getattr(Options(), name, None)
    if isinstance(default, str):
        return name, value
    return name, type(default)(float(value)) if default is not None else float(value)


def main(argv: Optional[List[str]] = None) -> int:
    """Print the offline planner's harness accuracy on a shipped (or given) dataset."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--preference', default='human',
                        choices=['human', 'examples', 'summary'],
                        help='human: annotator notes + examples; examples: examples only; '
                             'summary: the offline summary + examples')
    parser.add_argument('--dynamic', action='store_true',
                        help='score the dynamic set (original, then the update mid-task)')
    parser.add_argument('--scenarios', help='a scenario file (default: the shipped set)')
    parser.add_argument('--half', choices=['first', 'second'],
                        help='score only the first or second half of the scenarios')
    parser.add_argument('--seed', type=int, default=0, help='seed of the interruption step')
    parser.add_argument('--verbose', action='store_true', help='print every wrong placement')
    parser.add_argument('--option', action='append', default=[], metavar='NAME=VALUE',
                        help='override an `Options` weight (repeatable)')
    args = parser.parse_args(argv)
    started = time.monotonic()
    path = args.scenarios or dataset_path('dynamic_dev' if args.dynamic else 'tidybot')
    scenarios = load_scenarios(path)
    if args.half:
        middle = len(scenarios) // 2
        scenarios = scenarios[:middle] if args.half == 'first' else scenarios[middle:]
    planner = OfflinePlanner(**dict(_option(o) for o in args.option))

    def summarizer(examples, receptacles):
        return offline_summary(examples, receptacles, planner.embedder)

    if args.dynamic:
        result = run_dynamic(scenarios, planner, args.seed, progress=False)
    else:
        result = run_single(scenarios, planner, args.preference, summarizer, progress=False)
    if args.verbose:
        _print_wrong(result)
    elapsed = time.monotonic() - started
    print(f'{len(scenarios)} scenarios from {path}: {_figures(result, args.dynamic)} '
          f'({elapsed:.1f} s)')
    return 0


if __name__ == '__main__':
    sys.exit(main())
