"""The deadline of one planner call, handed down to the LLM transport (no rclpy).

The replanner gives each planner call `plan_timeout` seconds in all. `PlanCoordinator` makes a
`Deadline` current on the worker thread (`deadline_scope`) and the LLM backends read it
(`current_deadline`): each HTTP try is bounded by the time left, the retry loop stops when the
call is cancelled or the time is up, and a backoff wait ends early on cancel. The deadline
travels in a context variable, so the `LLM` and `Planner` protocols stay as they are and a
backend written without it still works (unbounded, as before).
"""

from __future__ import annotations

from contextlib import contextmanager
from contextvars import ContextVar
from dataclasses import dataclass, replace
import threading
import time
from typing import Callable, Iterator, Optional

from planner_pkg.core.errors import PlanCancelled

__all__ = ['Deadline', 'current_deadline', 'deadline_scope']

MIN_TRY = 0.05  # seconds: the shortest HTTP try worth starting


@dataclass(frozen=True)
class Deadline:
    """When a call must be over (`at`, on `clock`; None = never) and the event cancelling it.

    `seconds` is the whole allowance and `label` the setting that gave it, for messages.
    """

    at: Optional[float] = None
    seconds: float = 0.0
    cancel: Optional[threading.Event] = None
    label: str = 'plan_timeout'
    clock: Callable[[], float] = time.monotonic

    @classmethod
    def after(cls, seconds: float, cancel: Optional[threading.Event] = None,
              label: str = 'plan_timeout',
              clock: Callable[[], float] = time.monotonic) -> 'Deadline':
        """Return a deadline `seconds` from now (0 or less = no time limit)."""
        at = clock() + seconds if seconds > 0 else None
        return cls(at, max(0.0, float(seconds)), cancel, label, clock)

    def with_cancel(self, cancel: Optional[threading.Event]) -> 'Deadline':
        """Return this deadline cancelled by `cancel` too, when it has no event of its own."""
        if cancel is None or self.cancel is cancel or self.cancel is not None:
            return self
        return replace(self, cancel=cancel)

    def remaining(self) -> Optional[float]:
        """Return the seconds left (never below 0), or None when there is no time limit."""
        return None if self.at is None else max(0.0, self.at - self.clock())

    def cancelled(self) -> bool:
        """Return True once the call was cancelled."""
        return self.cancel is not None and self.cancel.is_set()

    def expired(self) -> bool:
        """Return True when too little time is left to start another try."""
        left = self.remaining()
        return left is not None and left < MIN_TRY

    def check(self) -> None:
        """Raise `PlanCancelled` when the call was cancelled."""
        if self.cancelled():
            raise PlanCancelled('planning was cancelled')

    def bound(self, seconds: float) -> float:
        """Return `seconds` cut to the time left (a try's timeout; never below `MIN_TRY`)."""
        left = self.remaining()
        return seconds if left is None else max(MIN_TRY, min(seconds, left))

    def limits(self, seconds: float) -> bool:
        """Return True when the time left, not `seconds`, bounds the next try."""
        left = self.remaining()
        return left is not None and left < seconds

    def describe(self) -> str:
        """Return the allowance in words, e.g. 'the 5 s plan_timeout'."""
        return f'the {self.seconds:g} s {self.label}'

    def sleep(self, seconds: float) -> None:
        """Wait `seconds` (cut to the time left); raise `PlanCancelled` if cancelled meanwhile."""
        wait = self.bound(seconds) if self.at is not None else seconds
        if self.cancel is None:
            time.sleep(wait)
        elif self.cancel.wait(wait):
            raise PlanCancelled('planning was cancelled')


UNBOUNDED = Deadline()
_CURRENT: ContextVar[Optional[Deadline]] = ContextVar('planner_deadline', default=None)


def current_deadline() -> Deadline:
    """Return the deadline of the call running on this thread (an unbounded one if none)."""
    return _CURRENT.get() or UNBOUNDED


@contextmanager
def deadline_scope(deadline: Deadline) -> Iterator[Deadline]:
    """Make `deadline` current on this thread for the duration of the `with` block."""
    token = _CURRENT.set(deadline)
    try:
        yield deadline
    finally:
        _CURRENT.reset(token)
