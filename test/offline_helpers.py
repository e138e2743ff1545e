"""Shared helpers of the offline planner's update tests (test_offline_unseen*.py)."""

from typing import Dict, Sequence, Tuple

from planner_pkg.core.offline.language import read_preference
from planner_pkg.core.types import Preference, Scene


def rules_of(text: str, receptacles: Sequence[str]):
    """Return (category, kind, receptacle) of every rule the reader finds in `text`."""
    return [(r.category, r.kind, r.receptacle) for r in read_preference(text, receptacles).rules]


def final_places(planner, original: str, update: str, objects: Sequence[str],
                 receptacles: Sequence[str]) -> Tuple[Dict[str, str], Dict[str, str]]:
    """Return (first plan, final places) once the first plan ran and the update replanned."""
    preference = Preference(text=original, history=[original])
    first = planner.plan(Scene.of(objects, receptacles), preference).as_dict()
    second = planner.plan(Scene.of([], receptacles), preference.with_update(update),
                          placed=first)
    final = dict(first)
    final.update(second.as_dict())
    return first, final
