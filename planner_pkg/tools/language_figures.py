"""Every figure of the offline language layer in one run, with per-item rows to compare.

Gate accuracy on the dev pairs and each pair set under test/data/gate_pairs/, the offline
planner on each dynamic set (by kind of update) and on TidyBot (human notes, examples only).
With `--out F.json` it writes the figures and every pair's and scenario's outcome, so two runs
(before and after a change to the layer) can be compared item by item with `--against`.

    python -m planner_pkg.tools.language_figures --out before.json
    python -m planner_pkg.tools.language_figures --out after.json --against before.json

It takes about 5 minutes on a quiet 2-core machine (`--no-tidybot`: about 2).
"""

from __future__ import annotations

import argparse
import glob
import json
import os
from typing import Any, Dict, List, Optional, Sequence

from planner_pkg.core.backends import make_planner
from planner_pkg.core.data import dataset_path, load_pairs, load_scenarios
from planner_pkg.evaluation.gate_eval import run_gate_eval
from planner_pkg.evaluation.runner import run_dynamic, run_single

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
DYNAMIC_SETS = ('dynamic_unseen2.yml', 'dynamic_unseen3.yml', 'dynamic_spoken.yml',
                'dynamic_chat.yml', 'dynamic_spoken_chat_m.yml', 'dynamic_spoken_chat_n.yml',
                'dynamic_spoken_chat_o.yml', 'dynamic_mixed_p.yml', 'dynamic_spoken_chat_r.yml')


def _gate_sets(repo: str) -> Dict[str, str]:
    sets = {'dev': dataset_path('semantic_pairs_dev')}
    for path in sorted(glob.glob(os.path.join(repo, 'test', 'data', 'gate_pairs', 'set_*.yml'))):
        sets[os.path.basename(path)[4:-4]] = path
    return sets


def gate_figures(repo: str) -> Dict[str, Any]:
    """Return accuracy and per-pair decisions of the gate on every pair set."""
    out: Dict[str, Any] = {}
    for name, path in _gate_sets(repo).items():
        results, _ = run_gate_eval(load_pairs(path))
        rows = results['per_pair']
        out[name] = {'accuracy': results['aggregated']['accuracy'],
                     'n': len(rows),
                     'items': {f'{r["a"]} || {r["b"]}': r['gate_same'] == r['same']
                               for r in rows}}
    return out


def dynamic_figures(repo: str) -> Dict[str, Any]:
    """Return the offline planner's dynamic accuracy by kind on every dynamic set."""
    planner = make_planner('embedding')
    paths = {'dev': dataset_path('dynamic_dev')}
    paths.update({name[8:-4]: os.path.join(repo, 'test', 'data', name) for name in DYNAMIC_SETS})
    out: Dict[str, Any] = {}
    for name, path in paths.items():
        results = run_dynamic(load_scenarios(path), planner, seed=0, progress=False)
        agg = results['aggregated']
        out[name] = {'by_kind': {k: v['accuracy'] for k, v in agg['by_kind'].items()},
                     'accuracy': agg['accuracy'],
                     'items': {f'{i}:{r["index"]}': r['accuracy']
                               for i, r in enumerate(results['per_scenario'])}}
    return out


def tidybot_figures() -> Dict[str, Any]:
    """Return the offline planner's TidyBot accuracy with human notes and examples only."""
    planner = make_planner('embedding')
    scenarios = load_scenarios(dataset_path('tidybot'))
    out: Dict[str, Any] = {}
    for mode in ('human', 'examples'):
        results = run_single(scenarios, planner, preference=mode, progress=False)
        out[mode] = {'accuracy': results['aggregated']['accuracy'],
                     'items': {f'{i}:{r["index"]}': r['accuracy']
                               for i, r in enumerate(results['per_scenario'])}}
    return out


def _lines(figures: Dict[str, Any], before: Optional[Dict[str, Any]]) -> List[str]:
    lines = []
    for group, sets in figures.items():
        for name, fig in sets.items():
            value = ' '.join(f'{k} {v:.3f}' for k, v in fig['by_kind'].items()) \
                if 'by_kind' in fig else f'{fig["accuracy"]:.3f}'
            line = f'{group:8} {name:10} {value}'
            old = (before or {}).get(group, {}).get(name)
            if old:
                changed = [k for k, v in fig['items'].items() if k in old['items']
                           and old['items'][k] != v]
                line += f'   (was {old["accuracy"]:.3f}; {len(changed)} items changed)'
                lines.append(line)
                lines.extend(f'    {k}: {old["items"][k]} -> {fig["items"][k]}'
                             for k in changed[:12])
                continue
            lines.append(line)
    return lines


def main(argv: Optional[Sequence[str]] = None) -> int:
    """Print the figures; optionally write them and compare with an earlier run."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--out', help='write figures and per-item outcomes to this JSON file')
    parser.add_argument('--against', help='an earlier --out file to compare with')
    parser.add_argument('--no-tidybot', action='store_true', help='skip the TidyBot runs')
    parser.add_argument('--only', choices=('gate', 'dynamic', 'tidybot'),
                        help='run one group only')
    args = parser.parse_args(argv)
    groups = {'gate': lambda: gate_figures(REPO), 'dynamic': lambda: dynamic_figures(REPO),
              'tidybot': tidybot_figures}
    if args.no_tidybot:
        groups.pop('tidybot')
    if args.only:
        groups = {args.only: groups[args.only]}
    figures = {name: run() for name, run in groups.items()}
    before = None
    if args.against:
        with open(args.against, encoding='utf-8') as handle:
            before = json.load(handle)
    print('\n'.join(_lines(figures, before)))
    if args.out:
        with open(args.out, 'w', encoding='utf-8') as handle:
            json.dump(figures, handle, indent=1)
    return 0


if __name__ == '__main__':
    raise SystemExit(main())
