"""The semantic_gate node: decides whether each /user_feedback is new, a rephrasing, or rejected.

Every /user_feedback message gets exactly one /gate_decision. The subscription takes it on
the executor thread into a bounded queue (`queue_size`) that one worker thread decides in
order, so a burst never waits behind a decision; when the queue is full the request is
answered at once `rejected`/`overloaded`. Requests that arrive while the models load are
held and decided once the gate is ready; the latched /gate_status says `starting`, then
`ready`.

Every answered request has a unique id on its /gate_decision; the `submit_request` service
(`planner_pkg.nodes.gate_requests`) takes a request through the same queue and answers the
caller with its own verdict and id and, for a new request, the plan it produced.

Only a `new` request makes the next /preference revision (the merged history: old rules hold
where the new request is silent), with the effective rules read from it
(`planner_pkg.core.language.rules`). Every revision is committed to the household's state database
(`planner_pkg.runtime.preference_store`) before it is published; on restart the gate
restores the full history and reconciles with the latched /preference (the highest revision
wins). The services /reset_preference (back to the example summary, recorded) and
/preference_history (the recorded revisions as JSON) are `std_srvs/srv/Trigger`.
The decision itself is `planner_pkg.gate.SemanticGate` (pure Python).
"""

from __future__ import annotations

from dataclasses import dataclass, field
import json
import os
import threading
import time
from typing import Any, List, Optional

from planner_msgs.msg import GateDecision, PlannerStatus
from planner_msgs.msg import Preference as PreferenceMsg
from planner_msgs.msg import Scene as SceneMsg
from rclpy.node import Node
from std_msgs.msg import String
from std_srvs.srv import Trigger

from planner_pkg.core.embeddings import minilm_path, shared_embedder
from planner_pkg.core.language.rules import preference_rules_of
from planner_pkg.core.protocols import Gate
from planner_pkg.core.types import Preference
from planner_pkg.gate.text import strip_controls
from planner_pkg.nodes.common import (
    FEEDBACK_QOS,
    GATE_QOS,
    SERVICE_HISTORY,
    SERVICE_RESET,
    STATE_QOS,
    TOPIC_FEEDBACK,
    TOPIC_GATE,
    TOPIC_GATE_STATUS,
    TOPIC_PREFERENCE,
    TOPIC_SCENE,
    freeze_heap,
    run_node,
)
from planner_pkg.nodes.conversions import (
    gate_decision_msg,
    preference_from_msg,
    preference_to_msg,
    status_msg,
)
from planner_pkg.nodes.diagnostics import Diagnostics
from planner_pkg.nodes.gate_requests import SERVICE_PARAMS, Pending, RequestDesk
from planner_pkg.nodes.health import gate_parts
from planner_pkg.nodes.parameters import ParamSpec, declare_parameters, state_folder, state_params
from planner_pkg.runtime.preference_store import PreferenceStore
from planner_pkg.runtime.work_queue import WorkQueue

NODE_NAME = 'semantic_gate'

PARAMS = [
    ParamSpec('config_file', '', 'Gate configuration YAML (thresholds, safety policy, rate '
              'limit); "" = the calibrated defaults shipped with planner_pkg.gate.'),
    ParamSpec('rate_limit', -1, 'Requests accepted per rate window; -1 keeps the gate '
              'config value, 0 turns the limiter off.', low=-1, high=100000),
    ParamSpec('embedding_model', '', 'Sentence encoder of the gate: minilm, mpnet (after '
              '`make mpnet`) or a sentence-transformers folder; "" = $PLANNER_EMBEDDING_MODEL, '
              'else minilm. The shipped thresholds are calibrated for minilm.'),
    ParamSpec('warm_up', True, 'Load the sentence-embedding model at start-up instead of on '
              'the first request (requests that arrive meanwhile are held, then decided).'),
    ParamSpec('queue_size', 200, 'Requests waiting for a decision at most; one more is '
              'answered rejected/overloaded at once.', low=1, high=100000),
    ParamSpec('preference_wait', 10.0, 'Seconds the gate, once its models are loaded, waits '
              'for a first /preference (the summary, or its restored history) before it '
              'says ready and decides held requests; a request decided with no preference '
              'would start a history without the summary.', low=0.0, high=600.0),
    ParamSpec('max_wait', 5.0, 'Seconds a request may wait in the queue once the gate is '
              'ready; one that waited longer is answered rejected/overloaded instead of '
              'decided late. 0 = no limit.', low=0.0, high=3600.0),
] + SERVICE_PARAMS + state_params('the preference history: semantic_gate.sqlite3')

NEW, REJECTED, OVERLOADED = 'new', 'rejected', 'overloaded'
STOP_WAIT = 60.0   # seconds destroy_node waits for the worker (a model load under load: 31 s)


@dataclass
class Verdict:
    """A decision the node makes itself (overloaded, shutting down, internal error)."""

    decision: str
    reason: str
    text: str
    similarity: float = 0.0
    matched: str = ''
    flags: List[str] = field(default_factory=list)


def build_gate(values: dict, logger=None) -> Gate:
    """Build the `SemanticGate` the parameters describe (imported lazily).

    Warn through `logger` when its encoder is not the MiniLM its thresholds were fitted to.
    """
    import dataclasses

    from planner_pkg.gate.config import GateConfig, default_config
    from planner_pkg.gate.gate import SemanticGate

    if values['config_file']:
        config = GateConfig.from_yaml(values['config_file'])
    else:
        config = default_config()
    if values['rate_limit'] >= 0:
        config = dataclasses.replace(config, rate_limit=int(values['rate_limit']))
    model = values['embedding_model']
    gate = SemanticGate(config=config, embedder=shared_embedder(model) if model else None)
    path = os.path.realpath(gate.embedder.model_path)
    if logger is not None and path != os.path.realpath(minilm_path()):
        logger.warning(f'the gate encodes with {path}, but its thresholds are calibrated for '
                       'minilm: expect other decisions')
    return gate


class SemanticGateNode(Node):
    """Gate /user_feedback; publish /gate_decision and, on `new`, /preference."""

    def __init__(self, gate: Optional[Gate] = None, store: Optional[PreferenceStore] = None,
                 **node_kwargs: Any) -> None:
        super().__init__(NODE_NAME, **node_kwargs)
        self.params = declare_parameters(self, PARAMS)
        self.store = store if store is not None else PreferenceStore.open(
            state_folder(self.params))
        self.gate = gate if gate is not None else build_gate(self.params, self.get_logger())
        self._lock = threading.RLock()          # preference, receptacles, store, publishing
        self._closing = False
        self.preference: Optional[Preference] = self.store.latest()
        self._have_preference = threading.Event()
        if self.preference is not None:
            self._have_preference.set()
        self.seen_revision = -1                 # the newest revision seen on /preference
        self.receptacles: List[str] = []
        self.objects: List[str] = []
        self._preference_pub = self.create_publisher(PreferenceMsg, TOPIC_PREFERENCE,
                                                     STATE_QOS)
        self._decision_pub = self.create_publisher(GateDecision, TOPIC_GATE, GATE_QOS)
        self._status_pub = self.create_publisher(PlannerStatus, TOPIC_GATE_STATUS, STATE_QOS)
        self._ready_at = 0.0
        self.queue: WorkQueue[Pending] = WorkQueue(
            self._decide, self.params['queue_size'], name='gate',
            prepare=self._prepare, on_ready=self._on_ready)
        self._publish_status()
        self.overloaded = 0
        self.diagnostics = Diagnostics(self, gate_parts(self))
        self.create_subscription(PreferenceMsg, TOPIC_PREFERENCE, self._on_preference,
                                 STATE_QOS)
        self.create_subscription(SceneMsg, TOPIC_SCENE, self._on_scene, STATE_QOS)
        self.create_subscription(String, TOPIC_FEEDBACK, self._on_feedback, FEEDBACK_QOS)
        self.desk = RequestDesk(self, self.params, self._take, self._shed)
        self.create_service(Trigger, SERVICE_RESET, self._on_reset)
        self.create_service(Trigger, SERVICE_HISTORY, self._on_history)
        restored = self.preference.revision if self.preference is not None else 'none'
        self.get_logger().info(f'semantic gate starting: history in {self.store.path} '
                               f'(restored revision {restored})')
        self.queue.start()

    # -- readiness ----------------------------------------------------------------------
    def _prepare(self) -> None:
        """Load the models (with `warm_up`), then wait a while for a first preference."""
        if self.params['warm_up']:
            self._warm_up()
            freeze_heap()   # the models stay for the node's life: out of the collector's way
        if not self._have_preference.wait(timeout=self.params['preference_wait']):
            self.get_logger().warning(
                f'no /preference within {self.params["preference_wait"]:g} s: deciding '
                'requests against an empty history')

    def _warm_up(self) -> None:
        try:
            self.gate.warm_up()
        except Exception as exc:  # noqa: BLE001 - warm-up is an optimisation only
            self.get_logger().warning(f'warm-up skipped: {exc}')

    @property
    def cleanup_wait(self) -> float:
        """Return how long stopping may wait on purpose: for a model still loading."""
        return 0.0 if self.queue.ready.is_set() else STOP_WAIT

    def _on_ready(self) -> None:
        """Announce the restored preference (unless a newer one was seen), then readiness."""
        self._ready_at = time.monotonic()
        with self._lock:
            restored = self.preference
            if restored is not None and restored.revision > max(0, self.seen_revision):
                self._publish(self._preference_pub, preference_to_msg(restored))
            self._publish_status()
        self.get_logger().info('semantic gate ready')

    def _publish_status(self) -> None:
        state = 'ready' if self.queue.ready.is_set() else 'starting'
        revision = self.preference.revision if self.preference is not None else 0
        detail = (f'history in {self.store.path}' if state == 'ready' else
                  'loading the models; requests are held and decided once ready')
        self._publish(self._status_pub, status_msg(state, revision, revision, detail))

    def _publish(self, publisher, msg) -> None:
        if self._closing or not self.context.ok():
            return
        try:
            publisher.publish(msg)
        except Exception as exc:  # noqa: BLE001 - a shutdown race must not kill the worker
            self.get_logger().warning(f'publish on {publisher.topic_name} failed: {exc}')

    # -- inputs -------------------------------------------------------------------------
    def _on_preference(self, msg: PreferenceMsg) -> None:
        """Reconcile with /preference: the highest revision wins, and is recorded."""
        incoming = preference_from_msg(msg)
        with self._lock:
            self.seen_revision = max(self.seen_revision, incoming.revision)
            self._have_preference.set()
            if incoming.source == 'summary' and incoming.revision == 0:
                self.store.remember_summary(incoming)
            if self.preference is not None and incoming.revision <= self.preference.revision:
                return
            kind = 'summary' if incoming.revision == 0 else 'adopted'
            said = incoming.history[-1] if incoming.history else incoming.text
            self.store.record(incoming, kind, said)
            self.preference = incoming
            self._publish_status()

    def _on_scene(self, msg: SceneMsg) -> None:
        with self._lock:
            changed = (list(msg.receptacles), list(msg.objects)) != (self.receptacles,
                                                                     self.objects)
            self.receptacles, self.objects = list(msg.receptacles), list(msg.objects)
        if changed:
            self.gate.prepare_scene(self.objects, self.receptacles)

    def _on_feedback(self, msg: String) -> None:
        """Give the request an id and take it."""
        self._take(self.desk.pending(msg.data))

    def _take(self, item: Pending) -> None:
        """Queue the request for the worker; answer `overloaded` at once when it is full."""
        if not self.queue.submit(item):
            self._shed(item, f'gate queue full ({self.queue.capacity} waiting)')

    def _shed(self, item: Pending, why: str) -> None:
        """Answer the request rejected/overloaded without deciding it."""
        self.overloaded += 1
        self._answer(Verdict(REJECTED, OVERLOADED, strip_controls(item.text)[:500]), 0,
                     item.request_id)
        self.get_logger().warning(f'{why}: requests are rejected as overloaded',
                                  throttle_duration_sec=5.0)

    # -- decisions ----------------------------------------------------------------------
    def _decide(self, item: Pending) -> None:
        """Decide one request against the current preference; commit and answer it."""
        text = item.text
        waited = time.monotonic() - max(item.arrived, self._ready_at)
        if self.desk.abandoned(item.request_id):
            self._shed(item, 'a submit_request caller stopped waiting')
            return
        if 0 < self.params['max_wait'] < waited:
            self._shed(item, f'a request waited {waited:.1f} s (max_wait '
                       f'{self.params["max_wait"]:g} s)')
            return
        with self._lock:
            current = self.preference or Preference(text='', revision=0, history=[])
            receptacles = list(self.receptacles)
            try:
                result = self.gate.decide(text, current, receptacles)
                revision = self._accept(result, receptacles) if result.decision == NEW else 0
            except Exception as exc:  # noqa: BLE001 - every request gets its answer
                self.get_logger().error(f'deciding a request failed: {exc!r}')
                result = Verdict(REJECTED, 'internal_error',
                                 text[:500] if isinstance(text, str) else '')
                revision = 0
            self._answer(result, revision, item.request_id)
        detail = f' -> preference revision {revision}' if revision else ''
        matched = f', matched {result.matched!r}' if result.matched else ''
        self.get_logger().info(f'{result.decision} ({result.reason}, similarity '
                               f'{result.similarity:.2f}{matched}){detail}: '
                               f'{result.text[:80]!r}')

    def _accept(self, result: Any, receptacles: List[str]) -> int:
        """Record and publish the next revision for an accepted request; return it."""
        if self.preference is None:
            nxt = Preference(text=result.text, revision=max(1, self.store.revision() + 1),
                             source='feedback', history=[result.text])
        else:
            nxt = self.preference.with_update(result.text)
        self._commit(nxt, 'request', result.text, receptacles)
        return nxt.revision

    def _commit(self, nxt: Preference, kind: str, text: str, receptacles: List[str]) -> None:
        """Read `nxt`'s rules, record it (durable first), adopt and publish it."""
        nxt.rules = preference_rules_of(nxt, receptacles, self.objects)
        self.store.record(nxt, kind, text)
        self.preference = nxt
        self._publish(self._preference_pub, preference_to_msg(nxt))
        self._publish_status()

    def _answer(self, result: Any, revision: int, request_id: str) -> None:
        decision = gate_decision_msg(result, revision)
        decision.request_id = request_id
        decision.header.stamp = self.get_clock().now().to_msg()
        self._publish(self._decision_pub, decision)
        self.desk.resolve(request_id, decision)

    # -- services -----------------------------------------------------------------------
    def _on_reset(self, request: Trigger.Request, response: Trigger.Response
                  ) -> Trigger.Response:
        """Go back to the example summary as a new revision (recorded, nothing deleted)."""
        with self._lock:
            summary = self.store.summary()
            if summary is None:
                response.success = False
                response.message = ('no example summary has been seen on /preference yet; '
                                    'there is nothing to go back to')
                return response
            current = self.preference.revision if self.preference is not None else 0
            forgotten = len(self.preference.updates) if self.preference is not None else 0
            nxt = Preference(text=summary.text, revision=max(current, self.store.revision()) + 1,
                             source='summary', history=[summary.text],
                             examples=list(summary.examples))
            self._commit(nxt, 'forget', summary.text, list(self.receptacles))
        self.get_logger().info(f'preference reset to the example summary: revision '
                               f'{nxt.revision} ({forgotten} requests forgotten)')
        response.success = True
        response.message = (f'preference revision {nxt.revision}: back to the example summary '
                            f'({forgotten} requests forgotten; the history keeps them)')
        return response

    def _on_history(self, request: Trigger.Request, response: Trigger.Response
                    ) -> Trigger.Response:
        """Answer the recorded revisions as JSON (`say --history` prints them)."""
        with self._lock:
            entries = [entry.to_dict() for entry in self.store.entries()]
            revision = self.preference.revision if self.preference is not None else -1
        response.success = True
        response.message = json.dumps({'revision': revision, 'state_file': self.store.path,
                                       'entries': entries})
        return response

    def destroy_node(self) -> None:
        """Stop the worker; answer what it never reached (`shutting_down`); close the store.

        A worker still loading the models is waited for (up to `STOP_WAIT` s): a process that
        exits while a thread of its is inside torch can abort ("terminate called without an
        active exception", seen once when bringup stopped during the gate's warm-up).
        """
        self._have_preference.set()   # a warm-up waiting for the first preference goes on
        for item in self.queue.stop(timeout=STOP_WAIT):
            self._answer(Verdict(REJECTED, 'shutting_down', strip_controls(item.text)[:500]), 0,
                         item.request_id)
        self.desk.close()
        with self._lock:
            self._closing = True
            self.store.db.close()
        super().destroy_node()


def main(args=None) -> None:
    """Run the semantic gate node until Ctrl-C."""
    # The node's callbacks never block (the submit_request service has its own node and
    # executor, `gate_requests`): rclpy's single-threaded executor, which delivers promptly.
    run_node(SemanticGateNode, args, NODE_NAME,
             'gate /user_feedback into /gate_decision and /preference', PARAMS)


if __name__ == '__main__':
    main()
