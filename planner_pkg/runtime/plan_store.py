"""Plan revisions kept in a node's state database, so a restarted node knows its plans.

The replanner stores every plan it publishes (its revision numbering continues after a
restart); the executor stores every plan it receives (it resumes the newest one). A row holds
the revision, the preference revision, the steps as JSON, the scene the plan was made for and
the time it was stored. Revisions are the primary key: storing one twice keeps the first.
"""

from __future__ import annotations

from dataclasses import dataclass
import json
import time
from typing import List, Optional, Sequence, Tuple

from planner_pkg.core.types import Placement, Plan
from planner_pkg.runtime.state import StateDB

__all__ = ['PLAN_SCHEMA', 'PlanStore', 'StoredPlan', 'steps_from_json', 'steps_to_json']

PLAN_SCHEMA = [
    'CREATE TABLE IF NOT EXISTS plans ('
    ' revision INTEGER PRIMARY KEY,'
    ' preference_revision INTEGER NOT NULL,'
    ' steps TEXT NOT NULL,'           # JSON [[object, receptacle], ...]
    " preference TEXT NOT NULL DEFAULT '',"
    " backend TEXT NOT NULL DEFAULT '',"
    " strategy TEXT NOT NULL DEFAULT '',"
    " scene TEXT NOT NULL DEFAULT '[]',"  # JSON [objects, receptacles] planned for
    ' stored REAL NOT NULL)',
]


def steps_to_json(steps: Sequence[Placement]) -> str:
    """Return the steps as a JSON list of [object, receptacle] pairs."""
    return json.dumps([[s.object_name, s.receptacle] for s in steps])


def steps_from_json(text: str) -> List[Placement]:
    """Return the steps of `steps_to_json` output."""
    return [Placement(str(o), str(r)) for o, r in json.loads(text)]


@dataclass
class StoredPlan:
    """A plan read back from the store, with the scene it was made for."""

    plan: Plan
    objects: Tuple[str, ...]
    receptacles: Tuple[str, ...]
    stored: float


class PlanStore:
    """Read and write the `plans` table of one node's `StateDB`."""

    def __init__(self, db: StateDB) -> None:
        self.db = db
        with db.transaction() as cur:
            for statement in PLAN_SCHEMA:
                cur.execute(statement)

    def record(self, plan: Plan, objects: Sequence[str] = (),
               receptacles: Sequence[str] = ()) -> None:
        """Store `plan` under its revision (a revision already stored is left as it was)."""
        self.db.execute(
            'INSERT OR IGNORE INTO plans (revision, preference_revision, steps, preference,'
            ' backend, strategy, scene, stored) VALUES (?, ?, ?, ?, ?, ?, ?, ?)',
            (int(plan.revision), int(plan.preference_revision), steps_to_json(plan.steps),
             plan.preference, plan.backend, plan.strategy,
             json.dumps([list(objects), list(receptacles)]), time.time()))

    def latest(self) -> Optional[StoredPlan]:
        """Return the plan with the highest revision, or None when nothing is stored."""
        rows = self.db.query('SELECT revision, preference_revision, steps, preference, backend,'
                             ' strategy, scene, stored FROM plans'
                             ' ORDER BY revision DESC LIMIT 1')
        if not rows:
            return None
        revision, pref_rev, steps, preference, backend, strategy, scene, stored = rows[0]
        objects, receptacles = (json.loads(scene) + [[], []])[:2]
        plan = Plan(steps=steps_from_json(steps), revision=int(revision),
                    preference_revision=int(pref_rev), preference=preference,
                    strategy=strategy, backend=backend)
        return StoredPlan(plan, tuple(objects), tuple(receptacles), float(stored))

    def revision(self) -> int:
        """Return the highest stored revision (0 when none)."""
        return int(self.db.scalar('SELECT max(revision) FROM plans', default=0))

    def clear(self) -> None:
        """Forget every stored plan."""
        self.db.execute('DELETE FROM plans')
