"""The executor's action journal: what it was about to do, what happened, where things are.

Rows of the `actions` table, in order (`seq`):
- an `intent` row is written (and committed) before an action starts;
- an `outcome` row closes it after the action, in the same transaction as the world's object
  poses (`poses` table), so the journal and the stored world never disagree;
- a step found already done is an `outcome` row with no intent (nothing moved).
An intent with no outcome is an action a crash interrupted. On restart the executor restores
the poses, re-checks each interrupted action against the restored world (`close_interrupted`)
and resumes the newest stored plan at `resume(...)`: the first step not yet done, at the
attempt it had reached. The journal belongs to one scene (`adopt_scene`).
"""

from __future__ import annotations

from dataclasses import dataclass
import json
import time
from typing import Any, Dict, List, Mapping, Optional, Sequence

from planner_pkg.core.types import Placement
from planner_pkg.runtime.plan_store import PlanStore
from planner_pkg.runtime.state import StateDB

__all__ = ['ActionJournal', 'Intent', 'INTERRUPTED', 'RECHECKED', 'Resume']

INTERRUPTED = 'interrupted'            # outcome of an action a crash cut: not in place
RECHECKED = 'in_place_after_restart'   # outcome of an action a crash cut: found done

JOURNAL_SCHEMA = [
    'CREATE TABLE IF NOT EXISTS actions ('
    ' seq INTEGER PRIMARY KEY AUTOINCREMENT,'
    " kind TEXT NOT NULL CHECK (kind IN ('intent', 'outcome')),"
    ' intent INTEGER REFERENCES actions(seq),'  # the intent an outcome closes (NULL: skipped)
    ' plan_revision INTEGER NOT NULL,'
    ' step_index INTEGER NOT NULL,'
    ' attempt INTEGER NOT NULL,'
    ' object_name TEXT NOT NULL,'
    ' receptacle TEXT NOT NULL,'
    ' success INTEGER,'
    ' reason TEXT,'
    ' advanced INTEGER,'                        # 1 when the sequencer moved past the step
    ' time REAL NOT NULL)',
    'CREATE TABLE IF NOT EXISTS poses ('
    ' object_name TEXT PRIMARY KEY,'
    ' receptacle TEXT,'                         # where it rests (NULL: in no receptacle)
    ' pose TEXT NOT NULL,'                      # JSON, as World.export_poses gives it
    ' updated REAL NOT NULL)',
    'CREATE TABLE IF NOT EXISTS meta (key TEXT PRIMARY KEY, value TEXT NOT NULL)',
]


@dataclass(frozen=True)
class Intent:
    """An action the journal recorded as started."""

    seq: int
    plan_revision: int
    step_index: int
    attempt: int
    step: Placement


@dataclass(frozen=True)
class Resume:
    """Where to go on with a plan: the first step not done, and that step's attempt."""

    index: int
    attempt: int


class ActionJournal:
    """The executor's durable state: its plans, its actions and the world's poses."""

    def __init__(self, db: StateDB) -> None:
        self.db = db
        self.plans = PlanStore(db)
        with db.transaction() as cur:
            for statement in JOURNAL_SCHEMA:
                cur.execute(statement)

    def adopt_scene(self, objects: Sequence[str], receptacles: Sequence[str]) -> str:
        """Tie the journal to this scene: 'new', 'same', or 'other' (the old state is dropped).

        State kept for another scene (other objects or receptacles) means nothing here.
        """
        signature = json.dumps([sorted(objects), sorted(receptacles)])
        with self.db.transaction() as cur:
            row = cur.execute("SELECT value FROM meta WHERE key = 'scene'").fetchone()
            if row is not None and row[0] == signature:
                return 'same'
            if row is not None:
                for table in ('actions', 'poses', 'plans'):
                    cur.execute(f'DELETE FROM {table}')
            cur.execute("INSERT OR REPLACE INTO meta VALUES ('scene', ?)", (signature,))
            return 'new' if row is None else 'other'

    # -- writing ---------------------------------------------------------------------------

    def intent(self, plan_revision: int, index: int, attempt: int, step: Placement) -> int:
        """Record that an action starts now; return its row number."""
        with self.db.transaction() as cur:
            cur.execute('INSERT INTO actions (kind, plan_revision, step_index, attempt,'
                        ' object_name, receptacle, time) VALUES (?, ?, ?, ?, ?, ?, ?)',
                        ('intent', plan_revision, index, attempt, step.object_name,
                         step.receptacle, time.time()))
            return int(cur.lastrowid)

    def outcome(self, intent: Optional[int], plan_revision: int, index: int, attempt: int,
                step: Placement, success: bool, reason: str, advanced: bool,
                poses: Optional[Mapping[str, Any]] = None,
                placements: Optional[Mapping[str, Optional[str]]] = None) -> None:
        """Record how an action (or a skip, `intent` None) ended, with the world's poses."""
        now = time.time()
        with self.db.transaction() as cur:
            cur.execute('INSERT INTO actions (kind, intent, plan_revision, step_index, attempt,'
                        ' object_name, receptacle, success, reason, advanced, time)'
                        ' VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)',
                        ('outcome', intent, plan_revision, index, attempt, step.object_name,
                         step.receptacle, int(success), reason, int(advanced), now))
            for name, pose in (poses or {}).items():
                where = (placements or {}).get(name)
                cur.execute('INSERT OR REPLACE INTO poses VALUES (?, ?, ?, ?)',
                            (name, where, json.dumps(pose), now))

    def close_interrupted(self, intent: Intent, in_place: bool) -> None:
        """Close an intent a crash left open, after re-checking the world (`in_place`)."""
        self.outcome(intent.seq, intent.plan_revision, intent.step_index, intent.attempt,
                     intent.step, in_place, RECHECKED if in_place else INTERRUPTED, in_place)

    # -- reading ---------------------------------------------------------------------------

    def poses(self) -> Dict[str, Any]:
        """Return object -> pose as stored after the last action (empty when none)."""
        return {name: json.loads(pose)
                for name, pose in self.db.query('SELECT object_name, pose FROM poses')}

    def open_intents(self) -> List[Intent]:
        """Return the intents no outcome closes (actions a crash interrupted), oldest first."""
        rows = self.db.query(
            "SELECT seq, plan_revision, step_index, attempt, object_name, receptacle"
            " FROM actions AS a WHERE kind = 'intent' AND NOT EXISTS"
            " (SELECT 1 FROM actions AS o WHERE o.kind = 'outcome' AND o.intent = a.seq)"
            ' ORDER BY seq')
        return [Intent(int(seq), int(plan), int(index), int(attempt), Placement(obj, rec))
                for seq, plan, index, attempt, obj, rec in rows]

    def resume(self, plan_revision: int) -> Resume:
        """Return the first step of a plan not done yet and the attempt it had reached.

        A step is done once an outcome moved past it; each failed attempt that did not (a
        retry follows) counts, an interrupted one does not: it is tried again as it was.
        """
        rows = self.db.query("SELECT step_index, attempt, reason, advanced FROM actions"
                             " WHERE kind = 'outcome' AND plan_revision = ? ORDER BY seq",
                             (plan_revision,))
        index, attempt = 0, 1
        for step_index, tried, reason, advanced in rows:
            if advanced:
                index, attempt = max(index, step_index + 1), 1
            elif step_index >= index:
                index = step_index
                attempt = tried + (0 if reason == INTERRUPTED else 1)
        return Resume(index, attempt)

    def history(self) -> List[Dict[str, Any]]:
        """Return every row, oldest first (for tests and inspection)."""
        keys = ('seq', 'kind', 'intent', 'plan_revision', 'step_index', 'attempt',
                'object_name', 'receptacle', 'success', 'reason', 'advanced')
        rows = self.db.query(f'SELECT {", ".join(keys)} FROM actions ORDER BY seq')
        return [dict(zip(keys, row)) for row in rows]
