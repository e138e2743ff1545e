"""Shared helpers of the offline planner's update tests (test_offline_unseen*.py)."""

from typing import Dict, Sequence, Tuple

from planner_pkg.core.data import load_scenarios
from planner_pkg.core.language.clauses import read_preference
from planner_pkg.core.types import Placement, Preference, Scene
from planner_pkg.evaluation.runner import run_dynamic


def rules_of(text: str, receptacles: Sequence[str]):
    """Return (category, kind, receptacle) of every rule the reader finds in `text`."""
    return [(r.category, r.kind, r.receptacle) for r in read_preference(text, receptacles).rules]


def final_places(planner, original: str, update: str, objects: Sequence[str],
                 receptacles: Sequence[str], examples: Sequence[Placement] = ()
                 ) -> Tuple[Dict[str, str], Dict[str, str]]:
    """Return (first plan, final places) once the first plan ran and the update replanned."""
    preference = Preference(text=original, history=[original], examples=list(examples))
    first = planner.plan(Scene.of(objects, receptacles), preference).as_dict()
    second = planner.plan(Scene.of([], receptacles), preference.with_update(update),
                          placed=first)
    final = dict(first)
    final.update(second.as_dict())
    return first, final


def dynamic_by_kind(planner, path: str, seed: int) -> Dict[str, dict]:
    """Run the dynamic protocol on an 8 + 8 held-out file; return its per-kind aggregates."""
    scenarios = load_scenarios(path)
    assert {s.kind for s in scenarios} == {'conflicting', 'refinement'}
    by_kind = run_dynamic(scenarios, planner, seed=seed, progress=False)['aggregated']['by_kind']
    assert by_kind['conflicting']['n'] == 8 and by_kind['refinement']['n'] == 8
    return by_kind
