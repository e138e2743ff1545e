"""What each node of the graph reports on `diagnostics` (the parts given to `Diagnostics`).

One function per node returns its parts; each part reads the node's state when asked:

- summarizer `backend`: ERROR when the summary failed (the last error), WARN while it waits
  for /scene or summarises, OK once revision 0 is out (or was not needed).
- semantic_gate `models`: WARN while the models load, then OK; `queue`: depth, capacity and
  the requests answered `overloaded` so far, WARN from 80 % full.
- replanner `planner`: ERROR when the backend cannot be built or the last call failed (the
  status detail says why), else OK with the state, backend, strategy and last plan latency.
- executor `world`: the world kind, steps done and failed, the simulator's real-time factor
  (simulated / wall seconds of the steps, where the world reports simulated time); WARN when
  the last step failed.

- sim_arm `arm`: the world kind, goals done, failed and rejected (busy), the simulator's
  real-time factor; WARN when the last goal failed.

The executor's counts come from its own /action_done, so they count what others see.
"""

from __future__ import annotations

from typing import Any, Dict, Optional

from planner_msgs.msg import ActionDone

from planner_pkg.core.backends import resolve_backend
from planner_pkg.core.fallback import UnavailablePlanner
from planner_pkg.nodes.common import ACTION_DONE_QOS, TOPIC_ACTION_DONE
from planner_pkg.nodes.diagnostics import ERROR, OK, WARN, Part, Report

QUEUE_WARN_SHARE = 0.8
WORLD_KINDS = {'World': 'pybullet', 'FakeWorld': 'fake'}  # by class: a world may be given


def summarizer_parts(node: Any) -> Dict[str, Part]:
    """Return the summarizer's parts: its backend and whether the summary came out."""
    backend = resolve_backend(node.params['backend'])[0]

    def summary() -> Report:
        values = {'backend': backend, 'examples': len(node.examples)}
        error = getattr(node, 'last_error', '')
        if error:
            return Report(ERROR, f'the summary failed: {error}', values)
        if node.published is not None:
            return Report(OK, 'published preference revision 0', values)
        if node.seen_revision:
            return Report(OK, 'a newer preference was already published', values)
        return Report(WARN, 'waiting for /scene or summarising', values)
    return {'backend': summary}


def gate_parts(node: Any) -> Dict[str, Part]:
    """Return the semantic gate's parts: its models and its request queue."""
    def models() -> Report:
        if node.queue.ready.is_set():
            return Report(OK, 'models loaded, ready', {'ready': True})
        return Report(WARN, 'loading the models; requests are held', {'ready': False})

    def queue() -> Report:
        depth, capacity = node.queue.pending(), node.queue.capacity
        values = {'depth': depth, 'capacity': capacity,
                  'overloaded': getattr(node, 'overloaded', 0)}
        if capacity and depth >= QUEUE_WARN_SHARE * capacity:
            return Report(WARN, f'{depth} of {capacity} requests waiting', values)
        return Report(OK, f'{depth} requests waiting', values)
    return {'models': models, 'queue': queue}


def replanner_parts(node: Any) -> Dict[str, Part]:
    """Return the replanner's part: can it plan, what it does, how long the last plan took."""
    def planner() -> Report:
        base = node.planner
        while getattr(base, 'primary', None) is not None:
            base = base.primary
        latency: Optional[float] = getattr(node, 'last_plan_seconds', None)
        state = getattr(node, '_state', '')
        values = {'state': state, 'backend': node.planner.name,
                  'strategy': node.planner.strategy, 'plan_revision': node.revision,
                  'last_plan_latency_s': 'none yet' if latency is None else latency}
        detail = getattr(node, 'status_detail', '')
        if isinstance(base, UnavailablePlanner):
            if base is node.planner:
                return Report(ERROR, f'backend unreachable: {base.error}', values)
            return Report(WARN, f'backend unreachable ({base.error}); the offline fallback '
                          'plans', values)
        if state == 'failed':
            return Report(ERROR, f'planning failed: {detail}', values)
        return Report(OK, f'{state or "starting"}: {detail}', values)
    return {'planner': planner}


def executor_parts(node: Any) -> Dict[str, Part]:
    """Return the executor's part: the world and its steps, counted from /action_done."""
    counts = {'done': 0, 'failed': 0, 'sim': 0.0, 'wall': 0.0, 'last': ''}

    def on_done(msg: ActionDone) -> None:
        counts['done' if msg.success else 'failed'] += 1
        counts['last'] = '' if msg.success else msg.reason or 'failed'
        if msg.sim_time > 0 and msg.wall_time > 0:
            counts['sim'] += msg.sim_time
            counts['wall'] += msg.wall_time

    node.create_subscription(ActionDone, TOPIC_ACTION_DONE, on_done, ACTION_DONE_QOS)

    def world() -> Report:
        kind = WORLD_KINDS.get(type(node.world).__name__, type(node.world).__name__)
        values = {'world': kind, 'steps_done': counts['done'], 'steps_failed': counts['failed'],
                  'busy': bool(getattr(node, 'busy', False))}
        if counts['wall'] > 0 and hasattr(node.world, 'sim_time'):
            values['real_time_factor'] = counts['sim'] / counts['wall']
        if counts['last']:
            return Report(WARN, f'the last step failed: {counts["last"]}', values)
        return Report(OK, f'{kind} world: {counts["done"]} steps done', values)
    return {'world': world}


def sim_arm_parts(node: Any) -> Dict[str, Part]:
    """Return sim_arm's part: its world and the goals it served (`node.goals` counts them)."""
    def arm() -> Report:
        kind = WORLD_KINDS.get(type(node.world).__name__, type(node.world).__name__)
        goals = node.goals
        values = {'world': kind, 'goals_done': goals['done'], 'goals_failed': goals['failed'],
                  'goals_rejected': node.rejected}
        if goals['wall'] > 0 and goals['sim'] > 0:
            values['real_time_factor'] = goals['sim'] / goals['wall']
        if goals['last']:
            return Report(WARN, f'the last goal failed: {goals["last"]}', values)
        return Report(OK, f'{kind} world: {goals["done"]} goals done', values)
    return {'arm': arm}
