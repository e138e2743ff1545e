"""What the web console shows, without ROS: plan progress, preference, timeline, answers.

The console node feeds this model plain values taken from the graph's topics and from its own
`submit_request` calls; the model keeps them (thread-safe) and renders each panel as markdown.
Nothing here knows about viser or rclpy, so the rules (which step is done, in progress, failed
or superseded; which verdict answers which request; what a plan revision changed) are tested
on their own.
"""

from __future__ import annotations

from dataclasses import dataclass, field
import threading
import time
from typing import Callable, Dict, List, Optional, Tuple

from planner_pkg.core.types import PreferenceRule
from planner_pkg.runtime.plan_diff import Step, diff_plans, format_diff

# Step states, as the plan panel shows them.
DONE = 'done'
IN_PROGRESS = 'in progress'
FAILED = 'failed'
RETRYING = 'retrying'
PENDING = 'pending'
SUPERSEDED = 'superseded'
MARKS = {DONE: '✔', IN_PROGRESS: '▶', FAILED: '✘', RETRYING: '↻', PENDING: '·',
         SUPERSEDED: '⤫'}
# How much of a request's text the page repeats (a huge request is shown cut, never lost:
# the text box keeps it whole).
SHOWN_CHARS = 160
TIMELINE_ROWS = 40
MARKDOWN_SPECIAL = '\\`*_[]<|~#'


@dataclass(frozen=True)
class PlanInfo:
    """One `/plan` revision."""

    revision: int
    preference_revision: int
    steps: Tuple[Step, ...]
    backend: str = ''
    strategy: str = ''
    diagnostics: Tuple[str, ...] = ()


@dataclass(frozen=True)
class StepOutcome:
    """One `/action_done`: the outcome of step `index` of plan `plan_revision`."""

    plan_revision: int
    index: int
    object_name: str
    receptacle: str
    success: bool
    reason: str = ''
    final: bool = True


@dataclass(frozen=True)
class Verdict:
    """A gate decision: from `/gate_decision` or a `submit_request` answer."""

    decision: str
    reason: str
    text: str = ''
    request_id: str = ''
    similarity: float = 0.0
    matched: str = ''
    preference_revision: int = 0
    plan_revision: int = 0
    plan_state: str = ''
    plan_detail: str = ''


@dataclass(frozen=True)
class PreferenceInfo:
    """One `/preference` revision: merged text, accepted texts (oldest first), rules in force.

    The rules are those the gate read from the texts and no later request overrode.
    """

    revision: int
    text: str
    source: str = ''
    history: Tuple[str, ...] = ()
    rules: Tuple[PreferenceRule, ...] = ()


@dataclass(frozen=True)
class StatusInfo:
    """The replanner's `/planner_status`."""

    state: str
    revision: int = 0
    detail: str = ''
    needs_help: Tuple[str, ...] = ()


@dataclass
class Request:
    """A request typed into the console, and what became of it."""

    ticket: int
    text: str
    sent: float
    route: str = 'submit_request'   # or 'user_feedback' (no service), 'held' (no gate yet)
    verdict: Optional[Verdict] = None
    error: str = ''
    plan_before: int = 0            # the newest plan revision when it was sent


@dataclass
class Event:
    """One timeline row."""

    t: float
    text: str


def escape(text: str) -> str:
    """Return `text` with markdown's special characters escaped (user text is data)."""
    return ''.join('\\' + c if c in MARKDOWN_SPECIAL else c for c in text)


def shown(text: str, limit: int = SHOWN_CHARS) -> str:
    """Return `text` escaped and cut to `limit` characters, saying how long it was."""
    flat = ' '.join(text.split())
    if len(flat) <= limit:
        return escape(flat)
    return escape(flat[:limit]) + f'… ({len(text)} characters)'


@dataclass
class ConsoleModel:
    """The console's state; every method may be called from any thread."""

    clock: Callable[[], float] = time.monotonic
    plans: Dict[int, PlanInfo] = field(default_factory=dict)
    outcomes: Dict[Tuple[int, int], StepOutcome] = field(default_factory=dict)
    preference: Optional[PreferenceInfo] = None
    summary: Optional[PreferenceInfo] = None
    status: Optional[StatusInfo] = None
    requests: List[Request] = field(default_factory=list)
    events: List[Event] = field(default_factory=list)
    seen_ids: Dict[str, Event] = field(default_factory=dict)   # request id -> its row
    placements: Dict[str, str] = field(default_factory=dict)

    def __post_init__(self) -> None:
        """Add the lock and the start time."""
        self.lock = threading.RLock()
        self.started = self.clock()

    # -- what the graph says ------------------------------------------------------------

    def _event(self, text: str) -> Event:
        event = Event(self.clock() - self.started, text)
        self.events.append(event)
        return event

    def see_plan(self, plan: PlanInfo) -> bool:
        """Record a plan revision; return False when it was known already."""
        with self.lock:
            if plan.revision in self.plans:
                return False
            self.plans[plan.revision] = plan
            self._event(f'plan revision {plan.revision} (preference revision '
                        f'{plan.preference_revision}, {len(plan.steps)} steps)')
            return True

    def see_outcome(self, outcome: StepOutcome) -> None:
        """Record a step's outcome (a later attempt replaces an earlier one)."""
        with self.lock:
            self.outcomes[(outcome.plan_revision, outcome.index)] = outcome
            if not outcome.success:
                self._event(f'step {outcome.index} of plan {outcome.plan_revision} failed: '
                            f'{escape(outcome.object_name)} ({outcome.reason}'
                            f'{", given up" if outcome.final else ", will retry"})')

    def see_preference(self, preference: PreferenceInfo) -> bool:
        """Record a preference revision; older ones than the newest seen are ignored."""
        with self.lock:
            if preference.source == 'summary' or preference.revision == 0:
                if self.summary is None or preference.revision >= self.summary.revision:
                    self.summary = preference
            if self.preference is not None and preference.revision <= self.preference.revision:
                return False
            self.preference = preference
            return True

    def see_status(self, status: StatusInfo) -> None:
        """Record the replanner's status."""
        with self.lock:
            if self.status is None or self.status.state != status.state:
                self._event(f'planner {status.state}'
                            + (f': {escape(status.detail)}' if status.detail else ''))
            self.status = status

    def see_placements(self, placements: Dict[str, str]) -> None:
        """Record where `/scene` says each object is ('' = not in a receptacle)."""
        with self.lock:
            self.placements = dict(placements)

    def see_decision(self, verdict: Verdict) -> None:
        """Record a `/gate_decision`; one answering a console request completes it."""
        with self.lock:
            if verdict.request_id and verdict.request_id in self.seen_ids:
                return  # the submit_request answer came first: the same decision
            waiting = next((r for r in self.requests if r.route == 'user_feedback'
                            and r.verdict is None and r.text.strip() == verdict.text.strip()),
                           None)
            if waiting is not None:
                waiting.verdict = verdict
            event = self._event(f'gate: {verdict.decision} ({verdict.reason}) for '
                                f'"{shown(verdict.text, 80)}"'
                                + (f' [{verdict.request_id}]' if verdict.request_id else ''))
            if verdict.request_id:
                self.seen_ids[verdict.request_id] = event

    # -- the console's own requests -----------------------------------------------------

    def submit(self, text: str, route: str = 'submit_request') -> Request:
        """Record a request the user sent; return it (its ticket names it later)."""
        with self.lock:
            request = Request(len(self.requests) + 1, text, self.clock() - self.started,
                              route, plan_before=self.newest_revision())
            self.requests.append(request)
            self._event(f'request #{request.ticket} sent ({route}): "{shown(text, 80)}"')
            return request

    def answered(self, ticket: int, verdict: Verdict) -> None:
        """Record the `submit_request` answer of request `ticket`."""
        with self.lock:
            request = self.requests[ticket - 1]
            request.verdict = verdict
            plan = (f', plan revision {verdict.plan_revision}' if verdict.plan_revision
                    else '')
            text = (f'gate: {verdict.decision} ({verdict.reason}) for request #{ticket} '
                    f'[{verdict.request_id}]{plan}')
            row = self.seen_ids.get(verdict.request_id) if verdict.request_id else None
            if row is not None:
                row.text = text  # /gate_decision came first: one row for one decision
            else:
                row = self._event(text)
            if verdict.request_id:
                self.seen_ids[verdict.request_id] = row

    def failed(self, ticket: int, why: str) -> None:
        """Record that request `ticket` could not be sent or answered."""
        with self.lock:
            self.requests[ticket - 1].error = why
            self._event(f'request #{ticket}: {escape(why)}')

    def rerouted(self, ticket: int, route: str) -> None:
        """Record that request `ticket` went another way (no service: the topic)."""
        with self.lock:
            self.requests[ticket - 1].route = route
            self._event(f'request #{ticket} sent on {route} instead')

    # -- derived state --------------------------------------------------------------------

    def newest_revision(self) -> int:
        """Return the newest plan revision seen (0: none yet)."""
        with self.lock:
            return max(self.plans, default=0)

    def previous_plan(self, revision: int) -> Optional[PlanInfo]:
        """Return the newest plan seen before `revision` (None: it is the first)."""
        with self.lock:
            older = [r for r in self.plans if r < revision]
            return self.plans[max(older)] if older else None

    def step_states(self, plan: PlanInfo) -> List[str]:
        """Return the state of each step of `plan`.

        A step is done or failed by its outcome (retrying while a failed try is not final);
        steps of a plan older than the newest that have no final outcome are superseded; in
        the newest plan the first step without one is in progress while the planner is not
        idle, the rest pending.
        """
        with self.lock:
            newest = plan.revision == self.newest_revision()
            idle = self.status is not None and self.status.state == 'idle'
            states: List[str] = []
            running = False
            for index, _ in enumerate(plan.steps):
                outcome = self.outcomes.get((plan.revision, index))
                if outcome is not None and outcome.success:
                    states.append(DONE)
                elif outcome is not None and outcome.final:
                    states.append(FAILED)
                elif not newest:
                    states.append(SUPERSEDED)
                elif outcome is not None:
                    states.append(RETRYING)
                    running = True
                elif not running and not idle:
                    states.append(IN_PROGRESS)
                    running = True
                else:
                    states.append(PENDING)
            return states

    def diff_lines(self, revision: int) -> List[str]:
        """Return the readable diff of plan `revision` against the plan before it."""
        with self.lock:
            plan = self.plans.get(revision)
            if plan is None:
                return [f'(plan revision {revision} not received yet)']
            before = self.previous_plan(revision)
            if before is None:
                return ['(the first plan this console saw)']
            head = f'against revision {before.revision}:'
            return [head] + [escape(line) for line in format_diff(
                diff_plans(before.steps, plan.steps), indent='')]
