"""A persistent record/replay cache (SQLite) around any backend."""

from __future__ import annotations

import hashlib
import json
import logging
import os
import sqlite3
import threading
import time
from typing import Any, Dict, List, Optional, Sequence

from planner_pkg.core.llm.base import LLM, can_score

LOG = logging.getLogger(__name__)

_SCHEMA = """
CREATE TABLE IF NOT EXISTS replies (
    key TEXT PRIMARY KEY,
    backend TEXT NOT NULL,
    model TEXT NOT NULL,
    params TEXT NOT NULL,
    prompt TEXT NOT NULL,
    reply TEXT NOT NULL,
    created REAL NOT NULL
)
"""


class CachedLLM:
    """Answer from the cache when the same backend, model, parameters and prompt were seen.

    With temperature > 0 each repeated call of one prompt is a different sample, so the
    n-th call of a prompt in this process is keyed by n: a rerun replays the same samples.
    """

    def __init__(self, inner: LLM, path: str, read_only: bool = False) -> None:
        """Wrap `inner`; the database at `path` is created on first use."""
        self.inner = inner
        self.name = inner.name
        self.model = inner.model
        self.path = path
        self.read_only = read_only
        self.hits = 0
        self.misses = 0
        self._lock = threading.Lock()
        self._conn: Optional[sqlite3.Connection] = None
        self._occurrences: Dict[str, int] = {}
        if can_score(inner):
            self.score = self._score

    def _connection(self) -> sqlite3.Connection:
        if self._conn is None:
            folder = os.path.dirname(os.path.abspath(self.path))
            os.makedirs(folder, exist_ok=True)
            self._conn = sqlite3.connect(self.path, check_same_thread=False)
            self._conn.execute(_SCHEMA)
            self._conn.commit()
        return self._conn

    def _key(self, params: Dict[str, Any], prompt: str) -> str:
        material = json.dumps([self.inner.name, self.inner.model, params, prompt],
                              sort_keys=True, ensure_ascii=False)
        return hashlib.sha256(material.encode('utf-8')).hexdigest()

    def generate(self, prompt: str, stop: Optional[Sequence[str]] = None,
                 max_tokens: int = 256, temperature: float = 0.0) -> str:
        """Return the cached reply, or ask the wrapped backend and store its reply."""
        params: Dict[str, Any] = {'stop': list(stop or []), 'max_tokens': int(max_tokens),
                                  'temperature': float(temperature)}
        with self._lock:
            if temperature > 0:
                base = self._key(params, prompt)
                params['sample'] = self._occurrences.get(base, 0)
                self._occurrences[base] = params['sample'] + 1
            key = self._key(params, prompt)
            row = self._connection().execute(
                'SELECT reply FROM replies WHERE key = ?', (key,)).fetchone()
        if row is not None:
            self.hits += 1
            return row[0]
        self.misses += 1
        reply = self.inner.generate(prompt, stop=stop, max_tokens=max_tokens,
                                    temperature=temperature)
        if not self.read_only:
            with self._lock:
                conn = self._connection()
                conn.execute('INSERT OR REPLACE INTO replies VALUES (?, ?, ?, ?, ?, ?, ?)',
                             (key, self.inner.name, self.inner.model,
                              json.dumps(params, sort_keys=True), prompt, reply, time.time()))
                conn.commit()
        return reply

    def _score(self, prompt: str, continuations: Sequence[str]) -> List[float]:
        """Return the wrapped backend's scores (not cached)."""
        return self.inner.score(prompt, continuations)  # type: ignore[attr-defined]

    def close(self) -> None:
        """Close the database."""
        with self._lock:
            if self._conn is not None:
                self._conn.close()
                self._conn = None
