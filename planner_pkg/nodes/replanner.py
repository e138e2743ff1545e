"""The replanner node: turns /scene + /preference into /plan, off the ROS executor.

Planning runs on a worker thread (`PlanCoordinator`), so callbacks never wait on an LLM.
On a new preference it plans the objects not yet placed and passes the placed ones as
`placed`, so the planner adds a move step for any the new preference sends elsewhere. A newer
preference cancels the call in flight; a burst of preferences yields one plan for the newest.
Every published plan is stored (`runtime.plan_store`, SQLite under `state_dir`): a restarted
replanner republishes its latest plan and numbers the next one after it, and a /plan of a
higher revision seen from anywhere moves the numbering on (revisions only grow).

Backend faults stay inside the node: a backend that cannot be built (no API key) or a call that
fails (dead server, timeout, bad reply) is one sentence on /planner_status (`failed`), the last
plan stays, and the next /preference or /scene plans again (with the offline planner when
`fallback` is `offline`). /planner_status is `idle` when there is nothing to plan: before the
first /scene and /preference, and once /scene shows every step of the newest plan carried out.
The `get_plan` service answers the latest plan and status (`planner_pkg.nodes.plan_service`).
"""

from __future__ import annotations

import threading
from typing import Any, Dict, Optional

from planner_msgs.msg import ActionDone, PlannerStatus
from planner_msgs.msg import Plan as PlanMsg
from planner_msgs.msg import Preference as PreferenceMsg
from planner_msgs.msg import Scene as SceneMsg
from rclpy.node import Node

from planner_pkg.core.backends import (
    OFFLINE,
    get_backend,
    llm_from_settings,
    make_planner,
    resolve_backend,
)
from planner_pkg.core.embeddings import shared_embedder
from planner_pkg.core.errors import BackendUnavailableError, MissingKeyError, PlanCancelled
from planner_pkg.core.fallback import FallbackPlanner, OnFallback, UnavailablePlanner
from planner_pkg.core.prompts import strategies
from planner_pkg.core.protocols import Planner
from planner_pkg.core.types import Plan, Preference, Scene
from planner_pkg.nodes.common import (
    ACTION_DONE_QOS,
    STATE_QOS,
    TOPIC_ACTION_DONE,
    TOPIC_PLAN,
    TOPIC_PREFERENCE,
    TOPIC_SCENE,
    TOPIC_STATUS,
    run_node,
)
from planner_pkg.nodes.conversions import (
    locations_from_msg,
    plan_to_msg,
    preference_from_msg,
    status_msg,
)
from planner_pkg.nodes.diagnostics import Diagnostics
from planner_pkg.nodes.health import replanner_parts
from planner_pkg.nodes.parameters import (
    ParamSpec,
    backend_params,
    declare_parameters,
    state_folder,
    state_params,
)
from planner_pkg.nodes.plan_service import PlanService
from planner_pkg.runtime.coordinator import PlanCoordinator, PlanRequest
from planner_pkg.runtime.failures import FailureMemory
from planner_pkg.runtime.plan_store import PlanStore
from planner_pkg.runtime.state import StateDB

NODE_NAME = 'replanner'
FALLBACKS = ('none', 'offline')

PARAMS = backend_params('Planner') + [
    ParamSpec('strategy', 'few_shot', 'Prompting strategy of an LLM backend (applied from '
              'the next plan on).', choices=strategies(), live=True),
    ParamSpec('self_repair', False, 'Run the self-repair post-pass on LLM plans (applied '
              'from the next plan on).', live=True),
    ParamSpec('plan_timeout', 60.0, 'Seconds a whole planner call may take, HTTP retries and '
              'backoff included (then status failed); 0 disables the limit. Applied from the '
              'next call on.', low=0.0,
              high=3600.0, live=True),
    ParamSpec('embedding_model', '', 'Sentence encoder of the embedding backend: minilm, '
              'mpnet (after `make mpnet`) or a sentence-transformers folder; "" = '
              '$PLANNER_EMBEDDING_MODEL, else minilm. Loaded at start-up when set.'),
    ParamSpec('fallback', 'none', 'What a failed LLM backend (no key, dead server, timeout, '
              'bad reply) leads to: none = status failed, the last plan stays, the next '
              '/preference plans again; offline = plan with the offline planner instead '
              '(status ready, the detail names the failure).', choices=FALLBACKS, live=True),
    ParamSpec('llm_delay', 0.0, 'Extra seconds every planner call takes (a test aid to '
              'exercise supersession; keep 0).', low=0.0, high=600.0, live=True),
] + state_params('the plan revisions: replanner.sqlite3')


class DelayedPlanner:
    """Wrap a planner so every call first waits `delay` seconds (cancellable)."""

    def __init__(self, planner: Planner, delay: float) -> None:
        self.primary = planner
        self.delay = delay
        self.name = planner.name
        self.strategy = planner.strategy

    def plan(self, scene: Scene, preference: Preference, placed=None, cancel=None) -> Plan:
        """Wait, then plan; raise PlanCancelled if cancelled meanwhile."""
        event = cancel or threading.Event()
        if event.wait(self.delay):
            raise PlanCancelled('cancelled by a newer preference')
        return self.primary.plan(scene, preference, placed=placed, cancel=cancel)


def build_planner(values: Dict[str, Any], logger=None,
                  on_fallback: Optional[OnFallback] = None) -> Planner:
    """Build the planner the parameters name; warn about a strategy the backend ignores.

    A backend that cannot work here (no API key, SDK missing) gives an `UnavailablePlanner`
    that fails every call with that sentence; `fallback: offline` wraps the planner in a
    `FallbackPlanner`. Bad parameter values still raise (the node does not start).
    """
    backend, _ = resolve_backend(values['backend'])  # make_planner logs which and why
    try:
        planner = _backend_planner(backend, values, logger)
    except (MissingKeyError, BackendUnavailableError) as exc:
        planner = UnavailablePlanner(backend, values['strategy'], exc)
    if values['fallback'] == 'offline' and get_backend(backend).generative:
        model = values['embedding_model']
        planner = FallbackPlanner(planner, lambda: make_planner(
            OFFLINE, embedder=shared_embedder(model) if model else None), on_fallback)
    if values['llm_delay'] > 0:
        planner = DelayedPlanner(planner, values['llm_delay'])
    return planner


def _backend_planner(backend: str, values: Dict[str, Any], logger=None) -> Planner:
    if not get_backend(backend).generative:
        if logger is not None and values['strategy'] != 'few_shot':
            logger.warning(f'strategy {values["strategy"]} is ignored: the {backend} backend '
                           'has no prompting strategies')
        model = values['embedding_model']
        planner = make_planner(backend, embedder=shared_embedder(model) if model else None)
    else:
        planner = make_planner(backend, strategy=values['strategy'],
                               self_repair=values['self_repair'],
                               llm=llm_from_settings(backend, values))
    return planner


class ReplannerNode(Node):
    """Plan on worker threads; publish /plan and /planner_status."""

    def __init__(self, planner: Optional[Planner] = None, **node_kwargs: Any) -> None:
        super().__init__(NODE_NAME, **node_kwargs)
        self.params = declare_parameters(self, PARAMS, on_change=self._on_params)
        self._own_planner = planner is None
        self._lock = threading.RLock()
        self._state = ''
        self._plan_steps: Dict[str, str] = {}  # the newest plan: object -> receptacle
        if planner is None:
            planner = build_planner(self.params, self.get_logger(), self._on_fallback)
        self.planner = planner
        self._plan_pub = self.create_publisher(PlanMsg, TOPIC_PLAN, STATE_QOS)
        self._status_pub = self.create_publisher(PlannerStatus, TOPIC_STATUS, STATE_QOS)
        self.plan_service = PlanService(self)
        self.coordinator = PlanCoordinator(self.planner, self._publish_plan,
                                           self._publish_status,
                                           timeout=self.params['plan_timeout'])
        self.scene: Optional[SceneMsg] = None
        self.preference: Optional[Preference] = None
        self.placed: Dict[str, str] = {}
        self.failures = FailureMemory()  # steps the arm gave up on: plan around them
        self.revision = 0
        self.planned_preference: Optional[int] = None
        self._scene_key: Optional[tuple] = None
        folder = state_folder(self.params)
        self.plans = PlanStore(StateDB(folder, NODE_NAME))
        self._restored: Optional[tuple] = self._restore()
        self.create_subscription(PlanMsg, TOPIC_PLAN, self._on_plan_seen, STATE_QOS)
        self.create_subscription(SceneMsg, TOPIC_SCENE, self._on_scene, STATE_QOS)
        self.create_subscription(PreferenceMsg, TOPIC_PREFERENCE, self._on_preference,
                                 STATE_QOS)
        self.create_subscription(ActionDone, TOPIC_ACTION_DONE, self._on_done, ACTION_DONE_QOS)
        self._announce_planner()
        self.diagnostics = Diagnostics(self, replanner_parts(self))

    def _announce_planner(self) -> None:
        """Say whether the planner can work: `idle`, or `failed` naming why it cannot."""
        chain = [self.planner]  # the wrappers (delay, fallback), then the backend's planner
        while getattr(chain[-1], 'primary', None) is not None:
            chain.append(chain[-1].primary)
        planner = chain[-1]
        fallback = next((p for p in chain if isinstance(p, FallbackPlanner)), None)
        if fallback is not None:
            fallback.warm_up()
        if isinstance(planner, UnavailablePlanner):
            detail = str(planner.error)
            if fallback is not None:
                detail = (f'{detail.rstrip(".")}; plans come from the offline planner '
                          '(fallback: offline).')
            self.get_logger().error(f'cannot plan with the {planner.name} backend: {detail} '
                                    'The node stays up and says so on /planner_status.')
            self._publish_status('failed', 0, detail)
            return
        self._publish_status('idle', 0, 'waiting for /scene and /preference')
        self.get_logger().info(f'planner {self.planner.name} / {self.planner.strategy} ready')

    def _on_fallback(self, error: Exception, preference: Preference) -> None:
        """Say on /planner_status that the backend failed and the offline planner takes over."""
        self._publish_status('planning', preference.revision,
                             f'{str(error).rstrip(".")}; planning with the offline planner '
                             'instead (fallback: offline).')

    def _on_params(self, changed: Dict[str, Any]) -> None:
        """Apply live parameters: the next plan uses them, the call in flight is left alone."""
        self.params.update(changed)
        if 'plan_timeout' in changed:
            self.coordinator.timeout = float(changed['plan_timeout'])
        if self._own_planner and {'strategy', 'self_repair', 'llm_delay',
                                  'fallback'} & set(changed):
            try:
                planner = build_planner(self.params, self.get_logger(), self._on_fallback)
            except Exception as exc:  # noqa: BLE001 - keep the old planner, say why
                self.get_logger().error(f'planner not changed: {exc}')
                return
            self.planner = planner
            self.coordinator.planner = planner
        self.get_logger().info('parameters applied from the next plan on: '
                               + ', '.join(f'{k}={v!r}' for k, v in changed.items()))

    def _restore(self) -> Optional[tuple]:
        """Republish the latest stored plan; return (preference revision, scene) it covers."""
        stored = self.plans.latest()
        if stored is None:
            return None
        self.revision = stored.plan.revision
        self.planned_preference = stored.plan.preference_revision
        self._plan_steps = {s.object_name: s.receptacle for s in stored.plan.steps}
        msg = plan_to_msg(stored.plan)
        msg.header.stamp = self.get_clock().now().to_msg()
        self._plan_pub.publish(msg)
        self.plan_service.published_plan(msg)
        self.get_logger().info(f'restored plan revision {self.revision} (preference revision '
                               f'{self.planned_preference}) from {self.plans.db.path}')
        return (stored.plan.preference_revision, (tuple(sorted(stored.objects)),
                                                  tuple(sorted(stored.receptacles))))

    def _on_plan_seen(self, msg: PlanMsg) -> None:
        """Reconcile with /plan: a higher revision published elsewhere moves numbering on."""
        with self._lock:
            if msg.revision > self.revision:
                self.get_logger().warning(f'/plan carries revision {msg.revision}, above ours '
                                          f'({self.revision}): numbering continues from it')
                self.revision = int(msg.revision)

    # -- inputs --------------------------------------------------------------------------

    def _on_scene(self, msg: SceneMsg) -> None:
        with self._lock:
            self.scene = msg
            self.placed = locations_from_msg(msg)
            key = (tuple(msg.objects), tuple(msg.receptacles))
            changed = key != self._scene_key
            self._scene_key = key
            freed = self.failures.refresh(dict(zip(msg.objects, msg.object_locations)))
        if freed and not changed:
            self._replan('; '.join(freed))
        if not changed:
            self._idle_if_done()
        if changed:
            self.get_logger().info(f'scene: {len(msg.objects)} objects, '
                                   f'{len(msg.receptacles)} receptacles')
            self._replan('new scene')

    def _on_preference(self, msg: PreferenceMsg) -> None:
        with self._lock:
            if self.preference is not None and msg.revision <= self.preference.revision:
                return
            if msg.revision < (self.planned_preference or 0):
                # Older than what a restored plan covers (another latched /preference).
                self.get_logger().info(f'preference revision {msg.revision} ignored: plans '
                                       f'exist for revision {self.planned_preference}')
                return
            self.preference = preference_from_msg(msg)
        self.get_logger().info(f'preference revision {msg.revision} ({msg.source})')
        self._replan(f'preference revision {msg.revision}')

    def _on_done(self, msg: ActionDone) -> None:
        with self._lock:
            self.revision = max(self.revision, int(msg.plan_revision))
            if msg.success:
                self.placed[msg.object_name] = msg.receptacle
            gave_up, note = not msg.success and msg.final, ''
            if gave_up:
                note = self.failures.record(msg.object_name, msg.receptacle, msg.reason,
                                            self.placed)
        if gave_up:
            self.get_logger().warning(f'step {msg.step_index} of plan {msg.plan_revision} '
                                      f'failed for good: {note}; planning again')
            self._replan(f'failed step: {note}')
            return
        self._idle_if_done()

    # -- planning ------------------------------------------------------------------------

    def _replan(self, why: str) -> None:
        with self._lock:
            if self.scene is None or self.preference is None:
                return
            blocked = set(self.failures.blocked())
            objects = [o for o in self.scene.objects
                       if o not in self.placed and o not in blocked]
            placed = {o: r for o, r in self.placed.items()
                      if o in self.scene.objects and o not in blocked}
            scene = Scene.of(objects, self.scene.receptacles, self.failures.avoid())
            preference = self.preference
            covered = (preference.revision, (tuple(sorted(self.scene.objects)),
                                             tuple(sorted(self.scene.receptacles))))
            if self._restored is not None and covered == self._restored:
                self.get_logger().info(f'plan revision {self.revision}, restored, already '
                                       f'covers preference revision {preference.revision}')
                return
            self._restored = None
        generation = self.coordinator.request(scene, preference, placed)
        self.get_logger().info(f'plan request {generation} ({why}): {len(objects)} to place, '
                               f'{len(placed)} already placed')

    def _publish_plan(self, plan: Plan, request: PlanRequest) -> None:
        with self._lock:
            self.revision += 1
            plan.revision = self.revision
            plan.preference_revision = request.preference.revision
            plan.preference = plan.preference or request.preference.text
            plan.backend = plan.backend or self.planner.name
            plan.strategy = plan.strategy or self.planner.strategy
            for kind, detail in self.failures.notes():
                plan.diagnostics.add(kind, detail)
            msg = plan_to_msg(plan)
            msg.header.stamp = self.get_clock().now().to_msg()
            self.plans.record(plan, request.scene.objects + tuple(request.placed),
                              request.scene.receptacles)
            self._plan_pub.publish(msg)
            self.last_plan_seconds = plan.diagnostics.seconds
            self.plan_service.published_plan(msg)
            self.planned_preference = request.preference.revision
            self._plan_steps = {s.object_name: s.receptacle for s in plan.steps}
            fallback = [r.detail for r in plan.diagnostics.repairs if r.kind == 'fallback']
            self._publish_status('ready', request.preference.revision,
                                 f'{plan.backend}/{plan.strategy}, {len(plan.steps)} steps'
                                 + ''.join(f'; {why}' for why in fallback))
            self._idle_if_done()
        self.get_logger().info(f'published plan revision {plan.revision} for preference '
                               f'revision {request.preference.revision}: '
                               f'{len(plan.steps)} steps')

    def _idle_if_done(self) -> None:
        """Go from `ready` to `idle` once every step of the newest plan is carried out.

        Call it without holding `_lock`, or from the coordinator's thread (lock order:
        coordinator, then node).
        """
        busy = self.coordinator.busy
        with self._lock:
            if self._state != 'ready' or busy:
                return
            if all(self.placed.get(o) == r for o, r in self._plan_steps.items()):
                self._publish_status('idle', self.planned_preference or 0,
                                     f'plan revision {self.revision} carried out; waiting for '
                                     'a new /preference or /scene')

    def _publish_status(self, state: str, preference_revision: int, detail: str) -> None:
        with self._lock:
            self._state, self.status_detail = state, detail
            msg = status_msg(state, self.revision, preference_revision, detail,
                             self.failures.needs_help())
            msg.header.stamp = self.get_clock().now().to_msg()
            self.plan_service.published_status(msg)
            if self.context.ok():
                self._status_pub.publish(msg)

    def destroy_node(self) -> None:
        """Cancel the call in flight, then destroy the node."""
        self.coordinator.close()
        self.plans.db.close()
        super().destroy_node()


def main(args=None) -> None:
    """Run the replanner node until Ctrl-C."""
    run_node(ReplannerNode, args, NODE_NAME, 'plan /scene + /preference into /plan', PARAMS)


if __name__ == '__main__':
    main()
