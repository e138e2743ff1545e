"""Durable node state: one SQLite database per node under a household's state directory.

Each node keeps what it must not lose in its own file (`<state_dir>/<node>.sqlite3`), so every
database has one writer. The database runs in WAL mode with `synchronous=NORMAL`: a process
killed at any moment loses no committed transaction (only a power cut may lose the last
ones). Tables are created by the node's own schema statements, which must be idempotent
(`CREATE TABLE IF NOT EXISTS ...`).

The directory is, in order: the node's `state_dir` parameter, `$PLANNER_STATE_DIR`, else
`$XDG_DATA_HOME/planner_pkg/<household>` (by default `~/.local/share/planner_pkg/default`).
`state_dir: none` turns persistence off (an in-memory database: nothing survives a restart).
"""

from __future__ import annotations

import contextlib
import os
import sqlite3
import threading
from typing import Any, Iterator, List, Optional, Sequence, Tuple

__all__ = ['DISABLED', 'StateDB', 'resolve_state_dir']

DISABLED = 'none'
ENV_STATE_DIR = 'PLANNER_STATE_DIR'


def resolve_state_dir(state_dir: str = '', household: str = 'default') -> str:
    """Return the state directory to use, or `DISABLED` when persistence is off."""
    chosen = (state_dir or os.environ.get(ENV_STATE_DIR, '')).strip()
    if chosen.lower() == DISABLED:
        return DISABLED
    if chosen:
        return os.path.abspath(os.path.expanduser(chosen))
    data = os.environ.get('XDG_DATA_HOME') or os.path.join(os.path.expanduser('~'), '.local',
                                                           'share')
    return os.path.join(data, 'planner_pkg', household or 'default')


class StateDB:
    """A node's SQLite database: WAL mode, one lock, every write inside a transaction."""

    def __init__(self, state_dir: str, name: str, schema: Sequence[str] = ()) -> None:
        if state_dir == DISABLED:
            self.path = ':memory:'
        else:
            os.makedirs(state_dir, exist_ok=True)
            self.path = os.path.join(state_dir, f'{name}.sqlite3')
        self._lock = threading.RLock()
        try:
            self._conn = sqlite3.connect(self.path, check_same_thread=False,
                                         isolation_level=None, timeout=10.0)
            self._conn.execute('PRAGMA journal_mode=WAL')
            self._conn.execute('PRAGMA synchronous=NORMAL')
            with self.transaction() as cur:
                for statement in schema:
                    cur.execute(statement)
        except sqlite3.DatabaseError as exc:
            raise RuntimeError(f'state database {self.path} cannot be opened: {exc}; move it '
                               'away or set state_dir to another directory') from exc

    @property
    def durable(self) -> bool:
        """Return True when the state survives a restart (a file, not memory)."""
        return self.path != ':memory:'

    @contextlib.contextmanager
    def transaction(self) -> Iterator[sqlite3.Cursor]:
        """Yield a cursor inside one transaction: committed on exit, rolled back on error."""
        with self._lock:
            cur = self._conn.cursor()
            cur.execute('BEGIN IMMEDIATE')
            try:
                yield cur
            except BaseException:
                cur.execute('ROLLBACK')
                raise
            else:
                cur.execute('COMMIT')
            finally:
                cur.close()

    def execute(self, sql: str, params: Sequence[Any] = ()) -> None:
        """Run one write statement in its own transaction."""
        with self.transaction() as cur:
            cur.execute(sql, tuple(params))

    def query(self, sql: str, params: Sequence[Any] = ()) -> List[Tuple[Any, ...]]:
        """Return the rows of one read statement."""
        with self._lock:
            return list(self._conn.execute(sql, tuple(params)).fetchall())

    def scalar(self, sql: str, params: Sequence[Any] = (), default: Optional[Any] = None) -> Any:
        """Return the first column of the first row of a read, or `default`."""
        rows = self.query(sql, params)
        return rows[0][0] if rows and rows[0][0] is not None else default

    def close(self) -> None:
        """Close the connection (safe to call twice)."""
        with self._lock:
            self._conn.close()
