"""Wait, bounded, for the plan a preference revision produces, or for the planner's failure.

The gate's `submit_request` service feeds this what it sees on /plan and /planner_status and
asks it for the outcome of the preference revision a `new` request made: `planned` (the first
plan for that revision or a newer one), `failed` (the planner said `failed` for it or a newer
one) or `timeout`. Pure Python: the node converts messages to the three numbers it needs.
"""

from __future__ import annotations

from dataclasses import dataclass
import threading
import time
from typing import Optional, Tuple

__all__ = ['PlanOutcome', 'PlanWatch', 'PLANNED', 'FAILED', 'TIMEOUT', 'NONE']

PLANNED, FAILED, TIMEOUT, NONE = 'planned', 'failed', 'timeout', 'none'


@dataclass(frozen=True)
class PlanOutcome:
    """What became of one preference revision: state, plan revision (0 if none), detail."""

    state: str
    plan_revision: int = 0
    detail: str = ''


class PlanWatch:
    """Track the newest plan and the newest planner failure; answer waits on them."""

    def __init__(self) -> None:
        self._cond = threading.Condition()
        self._plan: Optional[Tuple[int, int]] = None      # (revision, preference revision)
        self._failure: Optional[Tuple[int, str]] = None   # (preference revision, detail)
        self._closed = False

    def saw_plan(self, revision: int, preference_revision: int) -> None:
        """Record a /plan (only a higher revision replaces the one kept)."""
        with self._cond:
            if self._plan is None or revision > self._plan[0]:
                self._plan = (int(revision), int(preference_revision))
                self._cond.notify_all()

    def saw_status(self, state: str, preference_revision: int, detail: str) -> None:
        """Record a /planner_status: a `failed` is kept until a later status moves past it."""
        with self._cond:
            if state == FAILED:
                self._failure = (int(preference_revision), detail)
                self._cond.notify_all()
            elif self._failure is not None and preference_revision >= self._failure[0] \
                    and state in ('planning', 'ready'):
                self._failure = None

    def outcome(self, preference_revision: int) -> Optional[PlanOutcome]:
        """Return the outcome for `preference_revision` if there is one yet, else None."""
        with self._cond:
            return self._outcome(preference_revision)

    def _outcome(self, wanted: int) -> Optional[PlanOutcome]:
        if self._plan is not None and self._plan[1] >= wanted:
            revision, honoured = self._plan
            newer = (f' (it honours the newer preference revision {honoured})'
                     if honoured > wanted else '')
            return PlanOutcome(PLANNED, revision, f'plan revision {revision}{newer}')
        if self._failure is not None and self._failure[0] >= wanted:
            return PlanOutcome(FAILED, 0, self._failure[1])
        if self._closed:
            return PlanOutcome(TIMEOUT, 0, 'the gate is shutting down')
        return None

    def wait(self, preference_revision: int, timeout: float) -> PlanOutcome:
        """Block at most `timeout` s for the outcome of `preference_revision`."""
        deadline = time.monotonic() + max(0.0, timeout)
        with self._cond:
            while True:
                found = self._outcome(preference_revision)
                if found is not None:
                    return found
                remaining = deadline - time.monotonic()
                if remaining <= 0:
                    return PlanOutcome(TIMEOUT, 0, f'no plan for preference revision '
                                       f'{preference_revision} within {timeout:g} s')
                self._cond.wait(remaining)

    def close(self) -> None:
        """Wake every waiter (shutdown): they answer at once."""
        with self._cond:
            self._closed = True
            self._cond.notify_all()
