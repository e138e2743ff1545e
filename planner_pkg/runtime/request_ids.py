"""Unique ids for the requests a gate answers: `<boot>-<n>`, n counting up in intake order.

`boot` is random per gate start, so ids stay unique across restarts; `n` tells a client the
order in which the gate took two identical requests.
"""

from __future__ import annotations

import itertools
import threading
from typing import Optional
import uuid

__all__ = ['RequestIds']


class RequestIds:
    """Hand out request ids, thread-safe: `<boot>-1`, `<boot>-2`, ..."""

    def __init__(self, boot: Optional[str] = None) -> None:
        self.boot = boot or uuid.uuid4().hex[:8]
        self._counter = itertools.count(1)
        self._lock = threading.Lock()

    def next(self) -> str:
        """Return the next id."""
        with self._lock:
            return f'{self.boot}-{next(self._counter)}'
