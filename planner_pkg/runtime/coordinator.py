"""Run planner calls off the ROS executor: one live call, newest request wins (no rclpy).

The replanner node hands every planning request to `PlanCoordinator.request`, which returns at
once. A worker thread runs `planner.plan(...)` with a cancel event and a timeout:
- a newer request sets the cancel event of the call in flight and waits to run after it, so a
  burst of requests yields one plan, for the newest state;
- the result of a call that a newer request superseded is dropped, never published;
- the call runs under a `Deadline` of `timeout` seconds (planner_pkg.core.deadline): the LLM
  backends bound each try and their retries by it and stop at once when the call is cancelled,
  so they report their own timeout sentence; a planner that ignores the deadline is abandoned
  `ABANDON_GRACE` seconds later (status `failed`) and the next request starts.
"""

from __future__ import annotations

from dataclasses import dataclass, field
import logging
import threading
import time
from typing import Callable, Dict, List, Mapping, Optional

from planner_pkg.core.deadline import Deadline, deadline_scope
from planner_pkg.core.protocols import Planner
from planner_pkg.core.types import Plan, Preference, Scene

LOG = logging.getLogger(__name__)

ABANDON_GRACE = 1.0  # seconds after the deadline before a call that ignores it is abandoned


@dataclass
class PlanRequest:
    """What to plan for: the objects still to decide, the preference, the placed objects."""

    scene: Scene
    preference: Preference
    placed: Dict[str, str] = field(default_factory=dict)
    generation: int = 0


@dataclass
class _Call:
    request: PlanRequest
    cancel: threading.Event
    started: float
    thread: Optional[threading.Thread] = None
    abandoned: bool = False
    timer: Optional[threading.Timer] = None
    timeout: float = 0.0


PublishPlan = Callable[[Plan, PlanRequest], None]
PublishStatus = Callable[[str, int, str], None]  # state, preference revision, detail


class PlanCoordinator:
    """Serialise planner calls on worker threads; drop superseded results."""

    def __init__(self, planner: Planner, publish_plan: PublishPlan,
                 publish_status: PublishStatus, timeout: float = 60.0,
                 clock: Callable[[], float] = time.monotonic) -> None:
        self.planner = planner
        self._publish_plan = publish_plan
        self._publish_status = publish_status
        self.timeout = timeout
        self._clock = clock
        self._lock = threading.RLock()
        self._generation = 0
        self._pending: Optional[PlanRequest] = None
        self._call: Optional[_Call] = None
        self._closed = False
        self.published: List[int] = []   # generations whose plan was published
        self.superseded: List[int] = []   # generations whose result was dropped
        self.failed: List[int] = []

    @property
    def busy(self) -> bool:
        """Return True while a call is in flight or a request waits."""
        with self._lock:
            return self._call is not None or self._pending is not None

    def request(self, scene: Scene, preference: Preference,
                placed: Optional[Mapping[str, str]] = None) -> int:
        """Queue a plan for this state; cancel the call in flight. Return the generation."""
        with self._lock:
            if self._closed:
                return self._generation
            self._generation += 1
            req = PlanRequest(scene, preference, dict(placed or {}), self._generation)
            self._pending = req
            if self._call is not None:
                self._call.cancel.set()
                LOG.info('plan request %d supersedes the call in flight (%d)',
                         req.generation, self._call.request.generation)
            else:
                self._start_pending()
            return req.generation

    def _start_pending(self) -> None:
        req, self._pending = self._pending, None
        if req is None or self._closed:
            return
        call = _Call(req, threading.Event(), self._clock(), timeout=float(self.timeout))
        call.thread = threading.Thread(target=self._run, args=(call,),
                                       name=f'plan-{req.generation}', daemon=True)
        self._call = call
        self._publish_status('planning', req.preference.revision,
                             f'planning for preference revision {req.preference.revision}')
        if call.timeout > 0:
            call.timer = threading.Timer(call.timeout + ABANDON_GRACE, self._on_timeout,
                                         args=(call,))
            call.timer.daemon = True
            call.timer.start()
        call.thread.start()

    def _run(self, call: _Call) -> None:
        req = call.request
        plan: Optional[Plan] = None
        error: Optional[BaseException] = None
        try:
            with deadline_scope(Deadline.after(call.timeout, call.cancel)):
                plan = self.planner.plan(req.scene, req.preference, placed=req.placed,
                                         cancel=call.cancel)
        except Exception as exc:  # noqa: BLE001 - every planner failure is reported
            error = exc
        self._finish(call, plan, error)

    def _on_timeout(self, call: _Call) -> None:
        with self._lock:
            if self._call is not call:
                return
            call.abandoned = True
            call.cancel.set()
            self._call = None
            self.failed.append(call.request.generation)
            LOG.warning('plan request %d outlived its %.1f s plan_timeout; abandoned',
                        call.request.generation, call.timeout)
            if self._pending is None:
                self._publish_status('failed', call.request.preference.revision,
                                     f'the {self.planner.name} planner did not finish within '
                                     f'the {call.timeout:g} s plan_timeout.')
            self._start_pending()

    def _finish(self, call: _Call, plan: Optional[Plan],
                error: Optional[BaseException]) -> None:
        with self._lock:
            if call.timer is not None:
                call.timer.cancel()
            if call.abandoned:
                return
            self._call = None
            req = call.request
            superseded = self._pending is not None or req.generation != self._generation
            if self._closed:
                return
            if superseded:
                self.superseded.append(req.generation)
                LOG.info('dropped the result of superseded plan request %d', req.generation)
            elif error is not None:
                self.failed.append(req.generation)
                cancelled = call.cancel.is_set()
                LOG.error('planning failed: %s', error)
                self._publish_status('failed', req.preference.revision,
                                     'cancelled' if cancelled else f'{error}')
            elif plan is not None:
                self.published.append(req.generation)
                self._publish_plan(plan, req)
            self._start_pending()

    def close(self, join_timeout: float = 1.0) -> None:
        """Cancel everything; wait briefly for the call in flight to return."""
        with self._lock:
            self._closed = True
            self._pending = None
            call = self._call
            if call is not None:
                call.cancel.set()
                if call.timer is not None:
                    call.timer.cancel()
        if call is not None and call.thread is not None and call.thread.is_alive():
            call.thread.join(join_timeout)
