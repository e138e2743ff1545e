"""A sliding-window rate limiter with an injectable clock (tests pass a fake one)."""

from __future__ import annotations

from collections import deque
import threading
import time
from typing import Callable, Deque


class RateLimiter:
    """Allow at most `limit` requests in any `window` seconds; `limit` 0 allows everything."""

    def __init__(self, limit: int, window: float,
                 clock: Callable[[], float] = time.monotonic) -> None:
        self.limit = int(limit)
        self.window = float(window)
        self._clock = clock
        self._times: Deque[float] = deque()
        self._lock = threading.Lock()

    def allow(self) -> bool:
        """Record one request and return False when it exceeds the limit (it is not counted)."""
        if self.limit <= 0:
            return True
        with self._lock:
            now = self._clock()
            while self._times and now - self._times[0] >= self.window:
                self._times.popleft()
            if len(self._times) >= self.limit:
                return False
            self._times.append(now)
            return True

    def retry_after(self) -> float:
        """Return the seconds until the next request would be allowed (0 when it would be)."""
        if self.limit <= 0:
            return 0.0
        with self._lock:
            if len(self._times) < self.limit:
                return 0.0
            return max(0.0, self.window - (self._clock() - self._times[0]))
