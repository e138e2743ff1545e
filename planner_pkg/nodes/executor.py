"""The executor node: the sequencer of /plan, and the client of the arm that carries it out.

An arm thread executes one pick-and-place at a time; ROS callbacks only record the newest
/plan and /planner_status. At every action boundary the arm thread adopts the newest plan
revision (waiting, bounded by `replan_wait`, while the replanner is planning something newer),
so a step of a superseded plan never starts and a step in progress is never cut in half: a new
plan never cancels a goal (cancel is for shutdown only). After each step it publishes
/action_done (with the attempt, and `final` once it will not try that step again).

The arm (`arm` parameter):
- `internal` (default): the simulated world (sim_bridge, `sim` and the world parameters of
  `sim_arm`) is built in this process and driven through the same `WorldArm` the `sim_arm`
  node serves as the `pick_place` action; this node owns the world and publishes /scene and
  the world-state topics (`world_state`: joint_states, tf, scene_markers, camera, ...).
- `external`: any `pick_place` action server (`sim_arm`, a real robot's); the world's owner
  publishes /scene, which this node follows (and each result's `final_location`).

The action journal (`runtime.journal`, SQLite under `state_dir`) records an intent before each
action and its outcome, with the world's object poses, after it; and every plan received. A
restarted executor puts the objects back where they were (internal), re-checks an action the
crash interrupted against the world (with `external`, against the first /scene), publishes the
restored /scene (internal) and resumes the newest plan at the first step not yet done.
"""

from __future__ import annotations

import os
import re
import threading
from typing import Any, Dict, Optional

from planner_msgs.msg import ActionDone, PlannerStatus
from planner_msgs.msg import Plan as PlanMsg
from planner_msgs.msg import Scene as SceneMsg
from rclpy.node import Node
from rclpy.time import Time

from planner_pkg.core.protocols import World
from planner_pkg.nodes.common import (
    ACTION_DONE_QOS,
    STATE_QOS,
    TOPIC_ACTION_DONE,
    TOPIC_PLAN,
    TOPIC_SCENE,
    TOPIC_STATUS,
    run_node,
)
from planner_pkg.nodes.conversions import (
    action_done_msg,
    locations_from_msg,
    plan_from_msg,
    scene_to_msg,
)
from planner_pkg.nodes.diagnostics import Diagnostics
from planner_pkg.nodes.health import executor_parts
from planner_pkg.nodes.parameters import ParamSpec, declare_parameters, state_folder, state_params
from planner_pkg.nodes.world_setup import WORLD_PARAMS, make_world
from planner_pkg.nodes.world_state import WORLD_STATE_PARAMS, WorldState
from planner_pkg.runtime.arm import ArmGoal, ArmResult, SceneMirror, WorldArm
from planner_pkg.runtime.journal import ActionJournal
from planner_pkg.runtime.sequencer import NextStep, StepSequencer
from planner_pkg.runtime.state import StateDB

NODE_NAME = 'executor'

PARAMS = [
    ParamSpec('arm', 'internal', 'internal: the simulated arm in this process (the world '
              'parameters below); external: any pick_place action server (sim_arm, a real '
              'robot), waited for as long as it takes.', choices=('internal', 'external')),
] + WORLD_PARAMS + [
    ParamSpec('replan_wait', 10.0, 'Longest wait in seconds at an action boundary while the '
              'replanner is planning a newer plan; then the current plan continues.',
              low=0.0, high=3600.0, live=True),
    ParamSpec('goal_timeout', 300.0, 'arm:=external: longest wait in seconds for the result '
              'of an accepted goal; then it is cancelled and the step fails with reason '
              'goal_timeout (0 = no limit).', low=0.0, high=86400.0),
    ParamSpec('max_retries', 1, 'Times a failed step is retried before it is reported final '
              '(then the replanner plans around it).', low=0, high=100, live=True),
    ParamSpec('snapshot_dir', '', 'Folder for a PNG snapshot after every step ("" = none; '
              'arm:=internal only).', live=True),
    ParamSpec('final_snapshot_dir', '', 'Folder for final_front.png and final_top.png, taken '
              'when the node stops ("" = none; arm:=internal only).', live=True),
] + WORLD_STATE_PARAMS + state_params(
    'action journal, object poses, plans received: executor.sqlite3')

__all__ = ['ExecutorNode', 'make_world', 'PARAMS']


def _slug(text: str) -> str:
    return re.sub(r'[^a-z0-9]+', '_', text.lower()).strip('_')


class ExecutorNode(Node):
    """Execute the newest plan through the arm, one uninterrupted step at a time."""

    def __init__(self, world: Optional[World] = None,
                 sequencer: Optional[StepSequencer] = None, start: bool = True,
                 **node_kwargs: Any) -> None:
        super().__init__(NODE_NAME, **node_kwargs)
        self.params = declare_parameters(self, PARAMS, on_change=self._on_params)
        self.external = self.params['arm'] == 'external' and world is None
        self.action_arm = None
        self.world_state: Optional[WorldState] = None
        if self.external:
            from planner_pkg.nodes.arm_client import ActionArm

            self.world = SceneMirror()
            self.action_arm = ActionArm(self, goal_timeout=self.params['goal_timeout'])
            self.create_subscription(SceneMsg, TOPIC_SCENE, self._on_scene, STATE_QOS)
        else:
            self.world = world if world is not None else make_world(self.params)
            self.world_arm = WorldArm(self.world)
            self._scene_pub = self.create_publisher(SceneMsg, TOPIC_SCENE, STATE_QOS)
        self.sequencer = sequencer or StepSequencer(replan_wait=self.params['replan_wait'],
                                                    max_retries=self.params['max_retries'])
        self._done_pub = self.create_publisher(ActionDone, TOPIC_ACTION_DONE, ACTION_DONE_QOS)
        self.create_subscription(PlanMsg, TOPIC_PLAN, self._on_plan, STATE_QOS)
        self.create_subscription(PlannerStatus, TOPIC_STATUS, self._on_status, STATE_QOS)
        self.steps_done = 0
        self.busy = False
        self._stopping = threading.Event()
        self._arm = threading.Thread(target=self._arm_loop, name='executor-arm', daemon=True)
        folder = state_folder(self.params)
        self.journal = ActionJournal(StateDB(folder, NODE_NAME))
        if self.external:
            self.get_logger().info('arm:=external: steps go to any pick_place action server; '
                                   "waiting for /scene from the world's owner")
        else:
            self._restore()
            self.publish_scene()
            self.world_state = WorldState(self, self.world, self.params)
            self.get_logger().info(
                f'world ready ({self.params["sim"]}): {len(self.world.object_names)} objects, '
                f'receptacles {", ".join(self.world.receptacle_names)}')
        self.diagnostics = Diagnostics(self, executor_parts(self))
        if start:
            self._arm.start()

    # -- ROS side ------------------------------------------------------------------------

    def _on_params(self, changed: Dict[str, Any]) -> None:
        """Apply live parameters at the next action boundary."""
        self.params.update(changed)
        if 'replan_wait' in changed:
            self.sequencer.replan_wait = float(changed['replan_wait'])
        if 'max_retries' in changed:
            self.sequencer.max_retries = int(changed['max_retries'])
        self.get_logger().info('parameters applied from the next step on: '
                               + ', '.join(f'{k}={v!r}' for k, v in changed.items()))

    def _restore(self) -> None:
        """Restore the world, close interrupted actions, resume the newest stored plan."""
        log = self.get_logger()
        scene = self.journal.adopt_scene(self.world.object_names, self.world.receptacle_names)
        if scene == 'other':
            log.warning(f'state in {self.journal.db.path} was for another scene: dropped')
        poses = self.journal.poses()
        if poses:
            self.world.import_poses(poses)
            placed = sum(1 for where in self.world.placements().values() if where)
            log.info(f'restored the world from {self.journal.db.path}: {placed} of '
                     f'{len(self.world.object_names)} objects placed')
        for intent in self.journal.open_intents():
            in_place = self.world.where(intent.step.object_name) == intent.step.receptacle
            self.journal.close_interrupted(intent, in_place)
            log.warning(f'plan {intent.plan_revision} step {intent.step_index} '
                        f'({intent.step.object_name} -> {intent.step.receptacle}) was '
                        f'interrupted by a restart: {"done" if in_place else "not done"}, '
                        'as the world shows')
        stored = self.journal.plans.latest()
        if stored is not None:
            resume = self.journal.resume(stored.plan.revision)
            self.sequencer.restore(stored.plan, resume.index, resume.attempt)
            log.info(f'resuming plan revision {stored.plan.revision} at step {resume.index} '
                     f'of {len(stored.plan.steps)}')

    def _on_scene(self, msg: SceneMsg) -> None:
        """Follow the world's owner (arm:=external)."""
        first = not self.world.ready.is_set()
        self.world.update(msg.objects, msg.receptacles, locations_from_msg(msg))
        if first:
            self.get_logger().info(f"/scene from the world's owner: {len(msg.objects)} "
                                   f'objects, receptacles {", ".join(msg.receptacles)}')

    def _on_plan(self, msg: PlanMsg) -> None:
        plan = plan_from_msg(msg)
        if self.sequencer.offer_plan(plan):
            self.journal.plans.record(plan, self.world.object_names, self.world.receptacle_names)
            self.get_logger().info(f'received plan revision {msg.revision} '
                                   f'({len(msg.steps)} steps); adopted at the next boundary')

    def _on_status(self, msg: PlannerStatus) -> None:
        self.sequencer.set_status(msg.state, msg.revision, msg.preference_revision)

    def publish_scene(self) -> None:
        """Publish the world's objects, receptacles and where each object rests (internal)."""
        if self.external:
            return
        msg = scene_to_msg(self.world.object_names, self.world.receptacle_names,
                           self.world.placements())
        msg.header.stamp = self.get_clock().now().to_msg()
        self._safe_publish(self._scene_pub, msg)

    def _safe_publish(self, publisher, msg) -> None:
        try:
            if self.context.ok():
                publisher.publish(msg)
        except Exception as exc:  # noqa: BLE001 - publishing races with shutdown
            if self.context.ok():
                raise
            self.get_logger().debug(f'not published during shutdown: {exc}')

    def _publish_done(self, nxt: NextStep, result: ArmResult, final: bool,
                      ended: Optional[Time] = None) -> None:
        """Publish /action_done, stamped when the step ended (`ended`, default now)."""
        msg = action_done_msg(nxt.plan_revision, nxt.index, nxt.step, result.success,
                              result.reason, result.sim_time, result.wall_time)
        msg.attempt = int(nxt.attempt)
        msg.final = bool(final)
        msg.final_location = result.final_location
        msg.header.stamp = (ended or self.get_clock().now()).to_msg()
        self._safe_publish(self._done_pub, msg)

    # -- arm thread ----------------------------------------------------------------------

    def _on_skip(self, nxt: NextStep) -> None:
        self.get_logger().info(f'plan {nxt.plan_revision} step {nxt.index}: '
                               f'{nxt.step.object_name} already in {nxt.step.receptacle}')
        self.journal.outcome(None, nxt.plan_revision, nxt.index, nxt.attempt, nxt.step, True,
                             'already_in_place', True)
        self._publish_done(nxt, ArmResult(True, 'already_in_place', nxt.step.receptacle), True)

    def _arm_loop(self) -> None:
        if self.external and not self._start_external():
            return
        while not self._stopping.is_set():
            nxt = self.sequencer.next_step(self.world.where, on_skip=self._on_skip)
            if nxt is None:
                break
            self.busy = True
            try:
                self._execute(nxt)
            except Exception as exc:  # noqa: BLE001 - keep the arm alive, report the step
                self.get_logger().error(f'step {nxt.index} of plan {nxt.plan_revision} '
                                        f'raised: {exc!r}')
                self.sequencer.report(False)
            finally:
                self.busy = False

    def _start_external(self) -> bool:
        """Wait for a pick_place server and the first /scene, then restore (arm:=external)."""
        if not self.action_arm.wait_for_server():
            return False
        self.get_logger().info(f'pick_place action server found ({self.action_arm.name!r})')
        while not self.world.ready.wait(1.0):
            if self._stopping.is_set():
                return False
        self._restore()
        return True

    def _run_goal(self, goal: ArmGoal) -> ArmResult:
        """Carry out one goal on the arm: in this process, or through the action."""
        if self.external:
            result = self.action_arm.execute(goal)
            self.world.moved(goal.object_name, result.final_location)
            return result
        return self.world_arm.execute(goal)

    def _execute(self, nxt: NextStep) -> None:
        step = nxt.step
        retry = f' (attempt {nxt.attempt})' if nxt.attempt > 1 else ''
        self.get_logger().info(f'plan {nxt.plan_revision} step {nxt.index}: '
                               f'pick_and_place({step.object_name!r}, {step.receptacle!r})'
                               f'{retry}')
        intent = self.journal.intent(nxt.plan_revision, nxt.index, nxt.attempt, step)
        result = self._run_goal(ArmGoal(step.object_name, step.receptacle, nxt.plan_revision,
                                        nxt.index))
        # The stamp says when the arm stopped, so the stamp minus wall_time is when it started
        # and the gap between two steps includes this step's bookkeeping (bench_graph).
        ended = self.get_clock().now()
        self.steps_done += 1
        self._snapshot(nxt)
        if self.world_state is not None:
            self.world_state.refresh()   # where things came to rest (this thread steps it)
        advanced = self.sequencer.report(result.success)
        self.journal.outcome(intent, nxt.plan_revision, nxt.index, nxt.attempt, step,
                             result.success, result.reason, advanced,
                             self.world.export_poses(), self.world.placements())
        if result.success:
            self.get_logger().info(f'plan {nxt.plan_revision} step {nxt.index} done: ok '
                                   f'({result.wall_time:.2f} s)')
        else:
            then = ('given up: the replanner plans around it' if advanced
                    else 'retried next')
            self.get_logger().warning(f'plan {nxt.plan_revision} step {nxt.index} FAILED: '
                                      f'{result.reason} ({result.wall_time:.2f} s); {then}')
        self._publish_done(nxt, result, advanced, ended)
        self.publish_scene()

    def _snapshot(self, nxt: NextStep) -> None:
        folder = self.params['snapshot_dir']
        if not folder or self.external:
            return
        os.makedirs(folder, exist_ok=True)
        name = (f'step_{self.steps_done:02d}_p{nxt.plan_revision}_'
                f'{_slug(nxt.step.object_name)}.png')
        try:
            self.world.snapshot(os.path.join(folder, name))
        except Exception as exc:  # noqa: BLE001 - a missing picture is not fatal
            self.get_logger().warning(f'snapshot failed: {exc}')

    def final_snapshots(self) -> None:
        """Photograph the world from the front and the top into `final_snapshot_dir`."""
        folder = self.params['final_snapshot_dir']
        if not folder or self.external:
            return
        os.makedirs(folder, exist_ok=True)
        for view in ('front', 'top'):
            try:
                self.world.snapshot(os.path.join(folder, f'final_{view}.png'), view=view)
            except Exception as exc:  # noqa: BLE001 - a missing picture is not fatal
                self.get_logger().warning(f'final {view} snapshot failed: {exc}')

    @property
    def arm_alive(self) -> bool:
        """Return True while the arm thread runs."""
        return self._arm.is_alive()

    @property
    def idle(self) -> bool:
        """Return True when no step runs and every step of the newest plan is done."""
        return not self.busy and self.sequencer.finished()

    def stop(self, timeout: float = 60.0) -> None:
        """Stop the arm thread: internal, after the step in progress; external, cancel it.

        An external goal is cancelled (honoured by the server between phases); its intent
        stays open in the journal and is re-checked against the world on restart.
        """
        self._stopping.set()
        self.sequencer.stop()
        if self.action_arm is not None:
            self.action_arm.stop()
        if self._arm.is_alive() and threading.current_thread() is not self._arm:
            self._arm.join(timeout)

    def destroy_node(self) -> None:
        """Stop the arm (finishing its step), take the final pictures, close the world."""
        self.stop()
        try:
            self.final_snapshots()
            self.world.close()
            if self.action_arm is not None:
                self.action_arm.destroy()
        finally:
            self.journal.db.close()
            super().destroy_node()


def main(args=None) -> None:
    """Run the executor node until Ctrl-C."""
    run_node(ExecutorNode, args, NODE_NAME,
             'sequence /plan through the pick_place arm (in-process sim or external), '
             'publish /action_done (and /scene when it owns the world)', PARAMS)


if __name__ == '__main__':
    main()
