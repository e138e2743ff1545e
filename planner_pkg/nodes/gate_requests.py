"""The semantic gate's `submit_request` service: the answer to one's own request, by id.

Every request the gate answers, from /user_feedback or from this service, gets a unique id
(`planner_pkg.runtime.request_ids`) that its /gate_decision carries. A service call goes
through the gate's own intake (the same bounded queue, the same decision path and the same
refusals: overloaded, shutting_down, internal_error, held while the models load); the call
waits for its decision on a ticket the gate's answer resolves. For a `new` request it then
waits, bounded, for the /plan of the preference revision it made, or for a `failed`
/planner_status for it (`planner_pkg.runtime.plan_watch`).

The service callbacks block, so the desk serves them from a node of its own,
`<gate name>_requests` (same namespace and context), spun by a MultiThreadedExecutor with
`service_concurrency` + 2 threads on a thread of its own; at most `service_concurrency`
calls are in progress at once, and one more is answered `rejected`/`overloaded` at once.
The gate itself then spins on a SingleThreadedExecutor: with rclpy's MultiThreadedExecutor
/user_feedback reached the gate's callback 100 ms to 2 s late now and then (graph bench,
60 requests: publish -> callback p90 49 ms, max 489 ms; with the gate on a single thread,
max 5 ms), and the service is what needed it. Its loop re-offers every task not yet
running, so while a pool thread waits for the GIL it spins holding the GIL (compare
ros2/rclpy issue 1452, "Performance issues with MultiThreadedExecutor").
"""

from __future__ import annotations

from dataclasses import dataclass, field
import threading
import time
from typing import Callable, Dict, NamedTuple, Optional

from planner_msgs.msg import GateDecision, PlannerStatus
from planner_msgs.msg import Plan as PlanMsg
from planner_msgs.srv import SubmitRequest
from rclpy.callback_groups import ReentrantCallbackGroup
from rclpy.executors import MultiThreadedExecutor
from rclpy.node import Node

from planner_pkg.nodes.common import SERVICE_SUBMIT, STATE_QOS, TOPIC_PLAN, TOPIC_STATUS
from planner_pkg.nodes.parameters import ParamSpec
from planner_pkg.runtime.plan_watch import NONE, PlanOutcome, PlanWatch
from planner_pkg.runtime.request_ids import RequestIds

__all__ = ['Pending', 'RequestDesk', 'SERVICE_PARAMS', 'SERVICE_THREADS']

# submit_request calls in progress at most, by default (service_concurrency).
SERVICE_THREADS = 8

SERVICE_PARAMS = [
    ParamSpec('plan_wait', 90.0, 'Seconds a submit_request call for a new request waits at '
              'most for its plan (or a failed /planner_status) before it answers plan_state '
              'timeout; a call may ask for less.', low=0.0, high=3600.0),
    ParamSpec('decision_wait', 120.0, 'Seconds a submit_request call waits at most for its '
              'decision (model load included); then it is answered rejected/overloaded and '
              'shed when the worker reaches it.', low=1.0, high=3600.0),
    ParamSpec('service_concurrency', SERVICE_THREADS, 'submit_request calls in progress at '
              'most; one more is answered rejected/overloaded at once.', low=1, high=256),
]


class Pending(NamedTuple):
    """A request waiting for its decision: text, arrival (monotonic s), its id."""

    text: str
    arrived: float
    request_id: str


@dataclass
class _Ticket:
    done: threading.Event = field(default_factory=threading.Event)
    decision: Optional[GateDecision] = None
    abandoned: bool = False


class RequestDesk:
    """Ids for every request; the submit_request service; what became of /plan requests."""

    def __init__(self, node: Node, params: dict, take: Callable[[Pending], None],
                 shed: Callable[[Pending, str], None]) -> None:
        self._log = node.get_logger()
        self._params = params
        self._take = take
        self._shed = shed
        self.ids = RequestIds()
        self.watch = PlanWatch()
        self._lock = threading.Lock()
        self._tickets: Dict[str, _Ticket] = {}
        self._calls = 0                          # submit_request calls in progress
        self._calls_done = threading.Condition()
        node.create_subscription(PlanMsg, TOPIC_PLAN, self._on_plan, STATE_QOS)
        node.create_subscription(PlannerStatus, TOPIC_STATUS, self._on_status, STATE_QOS)
        # The service's own node: its blocking callbacks never hold up the gate's executor.
        # Nothing else is on it: rclpy's MultiThreadedExecutor, while it hands a callback to
        # a thread the GIL keeps waiting, submits that callback again and again, which slows
        # every thread of the process (see the module docstring).
        self._node = Node(f'{node.get_name()}_requests', namespace=node.get_namespace(),
                          context=node.context)
        self._node.create_service(SubmitRequest, SERVICE_SUBMIT, self._on_submit,
                                  callback_group=ReentrantCallbackGroup())
        self._executor = MultiThreadedExecutor(
            num_threads=int(params['service_concurrency']) + 2, context=node.context)
        self._executor.add_node(self._node)
        self._spinner = threading.Thread(target=self._spin, name=f'{node.get_name()}-requests',
                                         daemon=True)
        self._spinner.start()

    def _spin(self) -> None:
        try:
            self._executor.spin()
        except Exception:  # noqa: BLE001 - the context going down ends the spin
            if self._node.context.ok():
                raise

    def pending(self, text: str) -> Pending:
        """Return `text` as a request with a fresh id, arriving now."""
        return Pending(text, time.monotonic(), self.ids.next())

    def resolve(self, request_id: str, decision: GateDecision) -> None:
        """Hand the gate's answer to the call waiting for it (if one is)."""
        with self._lock:
            ticket = self._tickets.get(request_id)
            if ticket is not None:
                if ticket.abandoned:
                    del self._tickets[request_id]
                ticket.decision = decision
                ticket.done.set()

    def abandoned(self, request_id: str) -> bool:
        """Return True when the call behind `request_id` stopped waiting (shed it)."""
        with self._lock:
            ticket = self._tickets.get(request_id)
            return ticket is not None and ticket.abandoned

    def close(self, timeout: float = 2.0) -> None:
        """Wake the calls waiting for a plan (shutdown); give them `timeout` s to answer.

        Then stop the service's executor and destroy its node.
        """
        self.watch.close()
        with self._calls_done:
            self._calls_done.wait_for(lambda: self._calls == 0, timeout)
        self._executor.shutdown(timeout_sec=timeout)
        self._spinner.join(timeout)
        self._node.destroy_node()

    def _on_plan(self, msg: PlanMsg) -> None:
        self.watch.saw_plan(msg.revision, msg.preference_revision)

    def _on_status(self, msg: PlannerStatus) -> None:
        self.watch.saw_status(msg.state, msg.preference_revision, msg.detail)

    # -- the service ------------------------------------------------------------------------
    def _on_submit(self, request: SubmitRequest.Request, response: SubmitRequest.Response
                   ) -> SubmitRequest.Response:
        """Take the request like a /user_feedback one, wait for its decision, then its plan."""
        item = self.pending(request.text)
        with self._lock:
            self._tickets[item.request_id] = ticket = _Ticket()
        with self._calls_done:
            admitted = self._calls < int(self._params['service_concurrency'])
            self._calls += 1 if admitted else 0
        outcome = PlanOutcome(NONE)
        try:
            decision = self._decision(item, ticket, admitted)
            if admitted and decision.decision == 'new' and not request.skip_plan:
                limit = float(self._params['plan_wait'])
                wait = min(limit, request.plan_timeout) if request.plan_timeout > 0 else limit
                outcome = self.watch.wait(decision.preference_revision, wait)
        finally:
            with self._calls_done:
                self._calls -= 1 if admitted else 0
                self._calls_done.notify_all()
        _fill(response, decision, item.request_id)
        response.plan_state = outcome.state
        response.plan_revision = outcome.plan_revision
        response.plan_detail = outcome.detail
        return response

    def _decision(self, item: Pending, ticket: _Ticket, admitted: bool) -> GateDecision:
        """Queue `item` (shed it when not `admitted`: too many calls); await its answer."""
        try:
            if not admitted:
                self._shed(item, f'{self._params["service_concurrency"]} submit_request '
                           'calls in progress')
                return ticket.decision or _overloaded(item)
            self._take(item)
            wait = float(self._params['decision_wait'])
            if ticket.done.wait(wait):
                return ticket.decision or _overloaded(item)
            with self._lock:
                if ticket.decision is not None:
                    return ticket.decision
                ticket.abandoned = True      # the worker sheds it when it gets there
            self._log.warning(f'request {item.request_id} not decided within '
                              f'decision_wait {wait:g} s: answered overloaded')
            return _overloaded(item)
        finally:
            with self._lock:
                if not ticket.abandoned:
                    self._tickets.pop(item.request_id, None)


def _overloaded(item: Pending) -> GateDecision:
    return GateDecision(text=item.text[:500], decision='rejected', reason='overloaded',
                        request_id=item.request_id)


def _fill(response: SubmitRequest.Response, decision: GateDecision, request_id: str) -> None:
    response.request_id = request_id
    response.decision = decision.decision
    response.reason = decision.reason
    response.similarity = decision.similarity
    response.matched = decision.matched
    response.preference_revision = decision.preference_revision
    response.flags = list(decision.flags)
