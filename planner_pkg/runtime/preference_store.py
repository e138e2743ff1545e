"""The semantic gate's durable preference history: every accepted revision, in SQLite.

One row per /preference revision the gate took on, committed before that revision is
published, so a gate killed at any moment restarts with every revision it ever announced:

- `summary`: the example summary the summarizer published (revision 0);
- `request`: a /user_feedback request the gate accepted as `new`;
- `forget`: `say --forget` (the `reset_preference` service): back to the example summary;
- `adopted`: a newer revision seen on /preference from another publisher.

A row keeps the revision, its kind, the accepted text, the `Preference.source`, the effective
rules (JSON) and the time. A `request` row is its predecessor's history plus its text; every
other row also keeps its full history, merged text and examples, which restoring starts
from. The latest example summary is kept apart (table `summary`): it is what a forget goes
back to. Nothing is ever deleted or rewritten: revisions only grow.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass
import json
import time
from typing import Any, Callable, Dict, List, Optional, Sequence, Tuple

from planner_pkg.core.types import Placement, Preference, PreferenceRule, merge_texts
from planner_pkg.runtime.state import StateDB

__all__ = ['HistoryEntry', 'KINDS', 'PreferenceStore', 'SCHEMA', 'STATE_NAME']

STATE_NAME = 'semantic_gate'
KINDS = ('summary', 'request', 'forget', 'adopted')

SCHEMA = [
    'CREATE TABLE IF NOT EXISTS preference_revisions ('
    ' revision INTEGER PRIMARY KEY,'
    ' kind TEXT NOT NULL,'
    ' text TEXT NOT NULL,'
    ' source TEXT NOT NULL,'
    ' rules TEXT NOT NULL,'
    ' created REAL NOT NULL,'
    ' history TEXT,'      # JSON list; NULL for a request (its predecessor's plus its text)
    ' merged TEXT,'       # NULL where history is
    ' examples TEXT)',    # JSON [[object, receptacle], ...]; NULL where history is
    'CREATE TABLE IF NOT EXISTS summary ('
    ' id INTEGER PRIMARY KEY CHECK (id = 1),'
    ' text TEXT NOT NULL,'
    ' examples TEXT NOT NULL,'
    ' created REAL NOT NULL)',
]

_COLUMNS = 'revision, kind, text, source, rules, created, history, merged, examples'


@dataclass(frozen=True)
class HistoryEntry:
    """One recorded revision, as `say --history` shows it."""

    revision: int
    kind: str
    text: str
    source: str
    created: float

    def to_dict(self) -> Dict[str, Any]:
        """Return the entry as a JSON-ready dict."""
        return asdict(self)


def _rules_json(rules: Sequence[PreferenceRule]) -> str:
    return json.dumps([asdict(rule) for rule in rules])


def _rules_from(text: str) -> List[PreferenceRule]:
    return [PreferenceRule(**dict(row, items=tuple(row['items']),
                                  examples=tuple(row.get('examples', ())),
                                  receptacles=tuple(row.get('receptacles', ()))))
            for row in json.loads(text)]


def _examples_json(examples: Sequence[Placement]) -> str:
    return json.dumps([[p.object_name, p.receptacle] for p in examples])


def _examples_from(text: Optional[str]) -> List[Placement]:
    return [Placement(o, r) for o, r in json.loads(text or '[]')]


class PreferenceStore:
    """Record and restore the gate's preference revisions (one writer: the gate node)."""

    def __init__(self, db: StateDB, clock: Callable[[], float] = time.time) -> None:
        self.db = db
        self._clock = clock
        self._latest: Optional[Preference] = self._restore()

    @classmethod
    def open(cls, state_dir: str) -> 'PreferenceStore':
        """Open (or create) the store in `state_dir` (`runtime.state.DISABLED`: in memory)."""
        return cls(StateDB(state_dir, STATE_NAME, SCHEMA))

    @property
    def path(self) -> str:
        """Return the database file (':memory:' when persistence is off)."""
        return self.db.path

    def latest(self) -> Optional[Preference]:
        """Return the newest recorded preference (None when nothing was recorded)."""
        return self._latest

    def revision(self) -> int:
        """Return the newest recorded revision (-1 when nothing was recorded)."""
        return self._latest.revision if self._latest is not None else -1

    def record(self, preference: Preference, kind: str, text: str) -> None:
        """Commit `preference` as a new revision of `kind`, stated by `text`.

        Raise ValueError for an unknown kind or a revision that is not newer than the
        newest recorded one (revisions only grow).
        """
        if kind not in KINDS:
            raise ValueError(f'unknown revision kind {kind!r} (one of {", ".join(KINDS)})')
        if preference.revision <= self.revision():
            raise ValueError(f'revision {preference.revision} is not newer than the recorded '
                             f'revision {self.revision()}')
        follows = (kind == 'request' and self._latest is not None
                   and list(preference.history) == list(self._latest.history) + [text]
                   and preference.text == merge_texts(preference.history)
                   and preference.examples == self._latest.examples)
        full = (None, None, None) if follows else (
            json.dumps(list(preference.history)), preference.text,
            _examples_json(preference.examples))
        with self.db.transaction() as cur:
            cur.execute(f'INSERT INTO preference_revisions ({_COLUMNS}) VALUES '
                        '(?, ?, ?, ?, ?, ?, ?, ?, ?)',
                        (int(preference.revision), kind, text, preference.source,
                         _rules_json(preference.rules), self._clock()) + full)
        self._latest = preference

    def remember_summary(self, summary: Preference) -> None:
        """Keep `summary` as the example summary a forget goes back to (replaces the last)."""
        self.db.execute('INSERT OR REPLACE INTO summary (id, text, examples, created) '
                        'VALUES (1, ?, ?, ?)',
                        (summary.text, _examples_json(summary.examples), self._clock()))

    def summary(self) -> Optional[Preference]:
        """Return the latest example summary seen (revision 0), or None."""
        rows = self.db.query('SELECT text, examples FROM summary WHERE id = 1')
        if not rows:
            return None
        text, examples = rows[0]
        return Preference(text=text, revision=0, source='summary', history=[text],
                          examples=_examples_from(examples))

    def entries(self) -> List[HistoryEntry]:
        """Return every recorded revision, oldest first."""
        rows = self.db.query('SELECT revision, kind, text, source, created FROM '
                             'preference_revisions ORDER BY revision')
        return [HistoryEntry(int(r), k, t, s, float(c)) for r, k, t, s, c in rows]

    def _restore(self) -> Optional[Preference]:
        """Rebuild the newest preference: the last full row, then the requests after it."""
        start = self.db.scalar('SELECT max(revision) FROM preference_revisions WHERE '
                               'history IS NOT NULL')
        if start is None:
            return None
        rows = self.db.query(f'SELECT {_COLUMNS} FROM preference_revisions WHERE revision >= ? '
                             'ORDER BY revision', (start,))
        preference: Optional[Preference] = None
        for row in rows:
            preference = _next(preference, row)
        return preference


def _next(previous: Optional[Preference], row: Tuple[Any, ...]) -> Preference:
    """Return the preference a stored row describes, given the one before it."""
    revision, _kind, text, source, rules, _created, history, merged, examples = row
    if history is not None:
        return Preference(text=merged, revision=int(revision), source=source,
                          history=json.loads(history), examples=_examples_from(examples),
                          rules=_rules_from(rules))
    assert previous is not None, 'a request row always follows a full row'
    texts = list(previous.history) + [text]
    return Preference(text=merge_texts(texts), revision=int(revision), source=source,
                      history=texts, examples=list(previous.examples), rules=_rules_from(rules))
