"""The executor's action-boundary logic, free of ROS so it can be tested with plain pytest.

`StepSequencer` holds the plan being executed and the newest plan received. The executor's
arm thread asks it for the next step only at an action boundary; plans and planner status
arrive from ROS callbacks at any time. The rules (issue 6):
- at each boundary adopt the newest plan revision received; never start a step of an older one;
- while the replanner says `planning` for something newer than the current plan, wait at the
  boundary, at most `replan_wait` seconds per planning episode, then carry on;
- a step whose object already rests in its receptacle is reported done without moving it;
- after a restart the executor hands back the plan it was running and where it stopped
  (`restore`).
"""

from __future__ import annotations

from dataclasses import dataclass
import threading
import time
from typing import Callable, List, Optional, Tuple

from planner_pkg.core.types import Placement, Plan


@dataclass
class NextStep:
    """A step chosen at a boundary: plan revision, index in that plan, and the placement."""

    plan_revision: int
    index: int
    step: Placement
    attempt: int = 1


class StepSequencer:
    """Choose the next step at each action boundary from the newest plan revision."""

    def __init__(self, replan_wait: float = 10.0, max_retries: int = 1,
                 clock: Callable[[], float] = time.monotonic) -> None:
        self.replan_wait = replan_wait
        self.max_retries = max_retries
        self._clock = clock
        self._cond = threading.Condition()
        self._latest: Optional[Plan] = None
        self._current: Optional[Plan] = None
        self._index = 0
        self._attempt = 1
        self._status: Tuple[str, int, int] = ('idle', 0, 0)  # state, revision, preference rev
        self._waited_for: Optional[Tuple[int, int]] = None
        self._stopped = False
        self.adopted: List[int] = []
        self.waits: List[float] = []

    # -- inputs (any thread) --------------------------------------------------------------

    def offer_plan(self, plan: Plan) -> bool:
        """Keep `plan` if it is newer than every plan seen; return True when kept."""
        with self._cond:
            newest = self._latest.revision if self._latest is not None else -1
            if plan.revision <= newest:
                return False
            self._latest = plan
            self._cond.notify_all()
            return True

    def set_status(self, state: str, revision: int, preference_revision: int) -> None:
        """Record the replanner's latest /planner_status."""
        with self._cond:
            self._status = (state, int(revision), int(preference_revision))
            self._cond.notify_all()

    def stop(self) -> None:
        """Wake any waiter and make `next_step` return None from now on."""
        with self._cond:
            self._stopped = True
            self._cond.notify_all()

    # -- the boundary (arm thread) --------------------------------------------------------

    @property
    def current(self) -> Optional[Plan]:
        """Return the plan being executed."""
        return self._current

    def _planning_newer(self) -> bool:
        state, revision, pref_rev = self._status
        if state != 'planning':
            return False
        if self._current is None:
            return True
        # The status carries the last published revision while planning: if our plan is that
        # one (or older), a newer plan is on its way.
        return revision >= self._current.revision

    def _adopt_latest(self) -> None:
        if self._latest is not None and (self._current is None
                                         or self._latest.revision > self._current.revision):
            self._current = self._latest
            self._index = 0
            self._attempt = 1
            self.adopted.append(self._current.revision)

    def report(self, success: bool) -> bool:
        """Tell the sequencer how the step it gave out ended; return True when it moved on.

        A failed step is retried up to `max_retries` times, then left behind.
        """
        with self._cond:
            if success or self._attempt > self.max_retries:
                self._index += 1
                self._attempt = 1
                return True
            self._attempt += 1
            return False

    def restore(self, plan: Plan, index: int, attempt: int = 1) -> None:
        """Resume `plan` at step `index`, attempt `attempt` (after a restart).

        The plan becomes the current and newest one: a plan received later replaces it at the
        next boundary only if its revision is higher.
        """
        with self._cond:
            self._latest = self._current = plan
            self._index = max(0, int(index))
            self._attempt = max(1, int(attempt))
            self.adopted.append(plan.revision)
            self._cond.notify_all()

    def next_step(self, where: Callable[[str], Optional[str]],
                  on_skip: Callable[[NextStep], None] = lambda s: None,
                  idle_timeout: Optional[float] = None) -> Optional[NextStep]:
        """Block until a step may start and return it; None on stop or `idle_timeout`.

        `where(object)` says which receptacle an object rests in now; steps already satisfied
        are passed to `on_skip` (outside the lock) and skipped.
        """
        idle_deadline = None if idle_timeout is None else self._clock() + idle_timeout
        while True:
            skipped = None
            with self._cond:
                if self._stopped:
                    return None
                self._adopt_latest()
                if self._planning_newer():
                    episode = self._status[1:]
                    if self._waited_for != episode:
                        started = self._clock()
                        deadline = started + self.replan_wait
                        while (not self._stopped and self._planning_newer()
                               and not self._newer_plan_ready() and self._clock() < deadline):
                            self._cond.wait(timeout=min(0.05, max(0.0, deadline - self._clock())))
                        self.waits.append(self._clock() - started)
                        if self._planning_newer() and not self._newer_plan_ready():
                            self._waited_for = episode  # bounded: do not wait again for it
                        continue
                plan = self._current
                if plan is not None and self._index < len(plan.steps):
                    step = plan.steps[self._index]
                    chosen = NextStep(plan.revision, self._index, step, self._attempt)
                    if self._attempt == 1 and where(step.object_name) == step.receptacle:
                        self._index += 1
                        skipped = chosen
                    else:
                        return chosen
                else:
                    remaining = None if idle_deadline is None else idle_deadline - self._clock()
                    if remaining is not None and remaining <= 0:
                        return None
                    self._cond.wait(timeout=0.5 if remaining is None else min(0.5, remaining))
                    continue
            if skipped is not None:
                on_skip(skipped)

    def _newer_plan_ready(self) -> bool:
        if self._latest is None:
            return False
        return self._current is None or self._latest.revision > self._current.revision

    def finished(self) -> bool:
        """Return True when every step of the newest plan has been given out or skipped."""
        with self._cond:
            if self._latest is None or self._current is None:
                return False
            return (self._latest.revision == self._current.revision
                    and self._index >= len(self._current.steps))
