"""Count where the offline planner's dynamic errors come from, set by set (counts only).

Usage: python scripts/dynamic_error_classes.py [NAME ...]
(names as in test/data/dynamic_NAME.yml, or `dev`; default: every dynamic set)

It runs the dynamic benchmark (`run_dynamic`, seed 0, plans from the carried rules) and sorts
each object placed wrong after the update into one of three classes:
- missed_update: the update changed the object's place and the plan did not follow;
- carried: the update left the object alone and the first plan had it wrong already;
- overreach: the update left the object alone, the first plan had it right, the second moved it.
It prints no sentence or object, so a held-out set stays unread.
"""

from __future__ import annotations

import glob
import os
import sys

from planner_pkg.core.data import dataset_path, load_scenarios
from planner_pkg.core.offline import OfflinePlanner
from planner_pkg.evaluation.runner import run_dynamic

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def classes(path: str, planner: OfflinePlanner) -> dict:
    """Return the error counts of one dynamic set."""
    scenarios = load_scenarios(path)
    rows = run_dynamic(scenarios, planner, seed=0, progress=False)['per_scenario']
    counts = {'objects': sum(r['n'] for r in rows), 'missed_update': 0, 'carried': 0,
              'overreach': 0}
    for scenario, row in zip(scenarios, rows):
        original = {p.object_name: p.receptacle for p in scenario.unseen_placements}
        for wrong in row['wrong']:
            if original.get(wrong['object']) != wrong['expected']:
                counts['missed_update'] += 1
            elif wrong['first'] != wrong['expected']:
                counts['carried'] += 1
            else:
                counts['overreach'] += 1
    return counts


def main() -> None:
    """Print the counts of each named set (default: all)."""
    names = sys.argv[1:] or ['dev'] + sorted(
        os.path.basename(p)[8:-4] for p in glob.glob(os.path.join(REPO, 'test', 'data',
                                                                   'dynamic_*.yml')))
    planner = OfflinePlanner()
    for name in names:
        path = dataset_path('dynamic_dev') if name == 'dev' else os.path.join(
            REPO, 'test', 'data', f'dynamic_{name}.yml')
        print(name, classes(path, planner))


if __name__ == '__main__':
    main()
