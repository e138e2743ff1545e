"""The executor node: owns the simulated world, publishes /scene, runs /plan step by step.

An arm thread executes one pick-and-place at a time; ROS callbacks only record the newest
/plan and /planner_status. At every action boundary the arm thread adopts the newest plan
revision (waiting, bounded by `replan_wait`, while the replanner is planning something newer),
so a step of a superseded plan never starts and a step in progress is never cut in half.
After each step it publishes /action_done and the updated /scene.

The action journal (`runtime.journal`, SQLite under `state_dir`) records an intent before each
action and its outcome, with the world's object poses, after it; and every plan received. A
restarted executor puts the objects back where they were, re-checks an action the crash
interrupted against that world, publishes the restored /scene and resumes the newest plan at
the first step not yet done.
"""

from __future__ import annotations

import os
import re
import threading
import time
from typing import Any, Dict, Optional

from planner_msgs.msg import ActionDone, PlannerStatus
from planner_msgs.msg import Plan as PlanMsg
from planner_msgs.msg import Scene as SceneMsg
from rclpy.node import Node

from planner_pkg.core.protocols import World
from planner_pkg.core.resources import config_path
from planner_pkg.nodes.common import (
    ACTION_DONE_QOS,
    STATE_QOS,
    TOPIC_ACTION_DONE,
    TOPIC_PLAN,
    TOPIC_SCENE,
    TOPIC_STATUS,
    run_node,
)
from planner_pkg.nodes.conversions import action_done_msg, plan_from_msg, scene_to_msg
from planner_pkg.nodes.diagnostics import Diagnostics
from planner_pkg.nodes.health import executor_parts
from planner_pkg.nodes.parameters import ParamSpec, declare_parameters, state_folder, state_params
from planner_pkg.runtime.journal import ActionJournal
from planner_pkg.runtime.sequencer import NextStep, StepSequencer
from planner_pkg.runtime.state import StateDB

NODE_NAME = 'executor'

PARAMS = [
    ParamSpec('sim', 'pybullet', 'World to drive: pybullet (sim_bridge.World) or fake '
              '(in-memory, for tests).', choices=('pybullet', 'fake')),
    ParamSpec('scene_file', 'living_room', 'Scene file: a path, or a name under '
              'config/scenes/ of the installed package (used when objects is empty).'),
    ParamSpec('objects', [], 'Object names for a generated scene (overrides scene_file).',
              kind='string_array'),
    ParamSpec('receptacles', [], 'Receptacle names for a generated scene (with objects).',
              kind='string_array'),
    ParamSpec('seed', 0, 'Random seed of the simulated world.', low=0, high=2 ** 31 - 1),
    ParamSpec('gui', False, 'Open the PyBullet GUI instead of headless DIRECT mode.'),
    ParamSpec('replan_wait', 10.0, 'Longest wait in seconds at an action boundary while the '
              'replanner is planning a newer plan; then the current plan continues.',
              low=0.0, high=3600.0, live=True),
    ParamSpec('max_retries', 1, 'Times a failed step is retried before moving on.',
              low=0, high=100, live=True),
    ParamSpec('snapshot_dir', '', 'Folder for a PNG snapshot after every step ("" = none).',
              live=True),
    ParamSpec('fake_step_time', 0.05, 'Seconds one step takes in the fake world.',
              low=0.0, high=600.0),
] + state_params('action journal, object poses, plans received: executor.sqlite3')


def make_world(values: Dict[str, Any]) -> World:
    """Build the world the parameters describe (pybullet is imported only for `pybullet`)."""
    import sim_bridge

    objects, receptacles = list(values['objects']), list(values['receptacles'])
    if values['sim'] == 'fake':
        if not objects:
            spec = sim_bridge.load_scene(config_path(values['scene_file'], 'scenes'))
            objects = [o.name for o in spec.objects]
            receptacles = [r.name for r in spec.receptacles]
        return sim_bridge.FakeWorld(objects, receptacles, step_time=values['fake_step_time'])
    if objects:
        return sim_bridge.World.from_names(objects, receptacles, seed=values['seed'],
                                           gui=values['gui'])
    return sim_bridge.World.from_file(config_path(values['scene_file'], 'scenes'),
                                      seed=values['seed'], gui=values['gui'])


def _slug(text: str) -> str:
    return re.sub(r'[^a-z0-9]+', '_', text.lower()).strip('_')


class ExecutorNode(Node):
    """Execute the newest plan on the world, one uninterrupted step at a time."""

    def __init__(self, world: Optional[World] = None,
                 sequencer: Optional[StepSequencer] = None, start: bool = True,
                 **node_kwargs: Any) -> None:
        super().__init__(NODE_NAME, **node_kwargs)
        self.params = declare_parameters(self, PARAMS, on_change=self._on_params)
        self.world = world if world is not None else make_world(self.params)
        self.sequencer = sequencer or StepSequencer(replan_wait=self.params['replan_wait'],
                                                    max_retries=self.params['max_retries'])
        self._scene_pub = self.create_publisher(SceneMsg, TOPIC_SCENE, STATE_QOS)
        self._done_pub = self.create_publisher(ActionDone, TOPIC_ACTION_DONE, ACTION_DONE_QOS)
        self.create_subscription(PlanMsg, TOPIC_PLAN, self._on_plan, STATE_QOS)
        self.create_subscription(PlannerStatus, TOPIC_STATUS, self._on_status, STATE_QOS)
        self.steps_done = 0
        self.busy = False
        self._stopping = threading.Event()
        self._arm = threading.Thread(target=self._arm_loop, name='executor-arm', daemon=True)
        folder = state_folder(self.params)
        self.journal = ActionJournal(StateDB(folder, NODE_NAME))
        self._restore()
        self.publish_scene()
        self.diagnostics = Diagnostics(self, executor_parts(self))
        self.get_logger().info(
            f'world ready ({self.params["sim"]}): {len(self.world.object_names)} objects, '
            f'receptacles {", ".join(self.world.receptacle_names)}')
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

    def _on_plan(self, msg: PlanMsg) -> None:
        plan = plan_from_msg(msg)
        if self.sequencer.offer_plan(plan):
            self.journal.plans.record(plan, self.world.object_names, self.world.receptacle_names)
            self.get_logger().info(f'received plan revision {msg.revision} '
                                   f'({len(msg.steps)} steps); adopted at the next boundary')

    def _on_status(self, msg: PlannerStatus) -> None:
        self.sequencer.set_status(msg.state, msg.revision, msg.preference_revision)

    def publish_scene(self) -> None:
        """Publish the world's objects, receptacles and where each object rests now."""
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

    def _publish_done(self, nxt: NextStep, success: bool, reason: str, sim_time: float,
                      wall_time: float) -> None:
        msg = action_done_msg(nxt.plan_revision, nxt.index, nxt.step, success, reason,
                              sim_time, wall_time)
        msg.header.stamp = self.get_clock().now().to_msg()
        self._safe_publish(self._done_pub, msg)

    # -- arm thread ----------------------------------------------------------------------

    def _on_skip(self, nxt: NextStep) -> None:
        self.get_logger().info(f'plan {nxt.plan_revision} step {nxt.index}: '
                               f'{nxt.step.object_name} already in {nxt.step.receptacle}')
        self.journal.outcome(None, nxt.plan_revision, nxt.index, nxt.attempt, nxt.step, True,
                             'already_in_place', True)
        self._publish_done(nxt, True, 'already_in_place', 0.0, 0.0)

    def _arm_loop(self) -> None:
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

    def _execute(self, nxt: NextStep) -> None:
        step = nxt.step
        retry = f' (attempt {nxt.attempt})' if nxt.attempt > 1 else ''
        self.get_logger().info(f'plan {nxt.plan_revision} step {nxt.index}: '
                               f'pick_and_place({step.object_name!r}, {step.receptacle!r})'
                               f'{retry}')
        started = time.monotonic()
        intent = self.journal.intent(nxt.plan_revision, nxt.index, nxt.attempt, step)
        try:
            result = self.world.pick_and_place(step.object_name, step.receptacle)
            success, reason = bool(result.success), str(result.reason)
            sim_time = float(result.sim_time)
        except Exception as exc:  # noqa: BLE001 - a world bug must not kill the arm thread
            success, reason, sim_time = False, f'error: {exc}', 0.0
        self.steps_done += 1
        folder = self.params['snapshot_dir']
        if folder:
            os.makedirs(folder, exist_ok=True)
            name = (f'step_{self.steps_done:02d}_p{nxt.plan_revision}_'
                    f'{_slug(step.object_name)}.png')
            try:
                self.world.snapshot(os.path.join(folder, name))
            except Exception as exc:  # noqa: BLE001 - a missing picture is not fatal
                self.get_logger().warning(f'snapshot failed: {exc}')
        wall_time = time.monotonic() - started
        advanced = self.sequencer.report(success)
        self.journal.outcome(intent, nxt.plan_revision, nxt.index, nxt.attempt, step, success,
                             reason, advanced, self.world.export_poses(),
                             self.world.placements())
        if success:
            self.get_logger().info(f'plan {nxt.plan_revision} step {nxt.index} done: ok '
                                   f'({wall_time:.2f} s)')
        else:
            self.get_logger().warning(f'plan {nxt.plan_revision} step {nxt.index} FAILED: '
                                      f'{reason} ({wall_time:.2f} s)')
        self._publish_done(nxt, success, reason, sim_time, wall_time)
        self.publish_scene()

    @property
    def arm_alive(self) -> bool:
        """Return True while the arm thread runs."""
        return self._arm.is_alive()

    @property
    def idle(self) -> bool:
        """Return True when no step runs and every step of the newest plan is done."""
        return not self.busy and self.sequencer.finished()

    def stop(self, timeout: float = 60.0) -> None:
        """Let the step in progress finish, then stop the arm thread."""
        self._stopping.set()
        self.sequencer.stop()
        if self._arm.is_alive() and threading.current_thread() is not self._arm:
            self._arm.join(timeout)

    def destroy_node(self) -> None:
        """Stop the arm (finishing its step), close the world, destroy the node."""
        self.stop()
        try:
            self.world.close()
        finally:
            self.journal.db.close()
            super().destroy_node()


def main(args=None) -> None:
    """Run the executor node until Ctrl-C."""
    run_node(ExecutorNode, args, NODE_NAME,
             'run /plan on the simulated arm, publish /scene and /action_done', PARAMS)


if __name__ == '__main__':
    main()
