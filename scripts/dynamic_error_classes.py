"""Count where the offline planner's dynamic errors come from, set by set (counts only).

Usage: python scripts/dynamic_error_classes.py [NAME ...]
(names as in test/data/dynamic_NAME.yml, or `dev`; default: every dynamic set)

It runs the dynamic benchmark's protocol (seed 0, plans from the carried rules) and sorts each
object placed wrong after the update into one of three classes:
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
from planner_pkg.core.language.rules import preference_rules_of
from planner_pkg.core.offline import OfflinePlanner
from planner_pkg.core.types import Scene
from planner_pkg.evaluation.runner import interrupt_after, make_preference

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def classes(path: str, planner: OfflinePlanner) -> dict:
    """Return the error counts of one dynamic set."""
    counts = {'objects': 0, 'missed_update': 0, 'carried': 0, 'overreach': 0}
    for s in load_scenarios(path):
        original = make_preference(s, 'human')
        first = planner.plan(s.unseen_scene(), original)
        placed = {st.object_name: st.receptacle for st in first.steps[:interrupt_after(s, 0)]}
        updated = original.with_update(s.updated_annotator_notes or '')
        updated.rules = preference_rules_of(updated, s.receptacles, s.unseen_objects)
        remaining = [o for o in s.unseen_objects if o not in placed]
        second = planner.plan(Scene.of(remaining, s.receptacles), updated, placed=placed)
        final = dict(placed)
        final.update({st.object_name: st.receptacle for st in second.steps})
        before, orig = first.as_dict(), {p.object_name: p.receptacle for p in s.unseen_placements}
        for p in s.updated_placements:
            counts['objects'] += 1
            if final.get(p.object_name) == p.receptacle:
                continue
            if orig.get(p.object_name) != p.receptacle:
                counts['missed_update'] += 1
            elif before.get(p.object_name) != p.receptacle:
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
