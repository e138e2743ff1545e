"""A bounded FIFO worked by one thread: intake never blocks, a full queue says no.

The semantic gate takes /user_feedback on its executor thread and decides on this worker,
so a burst never waits behind a 10-25 ms decision (or the seconds of a model load) and
nothing is dropped unseen: `submit` returns False when the queue is full, and the caller
answers that item itself (the gate: `rejected`/`overloaded`). The worker first runs
`prepare` (the model load); items submitted meanwhile wait and are handled once it is done.
"""

from __future__ import annotations

from collections import deque
import logging
import threading
from typing import Callable, Deque, Generic, List, Optional, TypeVar

__all__ = ['WorkQueue']

LOG = logging.getLogger(__name__)
T = TypeVar('T')


class WorkQueue(Generic[T]):
    """Hand items to `handle` on one worker thread, in order, at most `capacity` waiting."""

    def __init__(self, handle: Callable[[T], None], capacity: int,
                 prepare: Optional[Callable[[], None]] = None,
                 on_ready: Optional[Callable[[], None]] = None, name: str = 'worker') -> None:
        if capacity < 1:
            raise ValueError(f'queue capacity must be at least 1 (got {capacity})')
        self.capacity = int(capacity)
        self._handle = handle
        self._prepare = prepare
        self._on_ready = on_ready
        self._items: Deque[T] = deque()
        self._cond = threading.Condition()
        self._stopping = False
        self._busy = False
        self.ready = threading.Event()
        self._thread = threading.Thread(target=self._run, name=name, daemon=True)

    def start(self) -> None:
        """Start the worker: `prepare`, then `on_ready`, then the items in order."""
        self._thread.start()

    def submit(self, item: T) -> bool:
        """Queue `item`; return False (and keep nothing) when full or stopping."""
        with self._cond:
            if self._stopping or len(self._items) >= self.capacity:
                return False
            self._items.append(item)
            self._cond.notify()
            return True

    def pending(self) -> int:
        """Return the number of items queued or being handled."""
        with self._cond:
            return len(self._items) + (1 if self._busy else 0)

    def stop(self, timeout: float = 5.0) -> List[T]:
        """Stop taking items, let the one in hand finish; return those never handled."""
        with self._cond:
            self._stopping = True
            self._cond.notify_all()
        if self._thread.is_alive() and threading.current_thread() is not self._thread:
            self._thread.join(timeout)
        with self._cond:
            left = list(self._items)
            self._items.clear()
        return left

    def _run(self) -> None:
        if self._prepare is not None:
            try:
                self._prepare()
            except Exception:  # noqa: BLE001 - the items still deserve an answer
                LOG.exception('worker preparation failed; handling items anyway')
        self.ready.set()
        if self._on_ready is not None:
            self._on_ready()
        while True:
            with self._cond:
                while not self._items and not self._stopping:
                    self._cond.wait()
                if self._stopping:
                    return
                item = self._items.popleft()
                self._busy = True
            try:
                self._handle(item)
            except Exception:  # noqa: BLE001 - one bad item must not stop the worker
                LOG.exception('worker failed on one item')
            finally:
                with self._cond:
                    self._busy = False
