"""The sim_arm node: the simulated world (sim_bridge) as a `pick_place` action server.

It owns the world (PyBullet, or the in-memory fake with `sim:=fake`; the world parameters are
the executor's) and serves `planner_msgs/action/PickPlace` under the relative name
`pick_place`:
- one goal at a time: a goal sent while one runs is rejected, never queued;
- feedback names each phase as it starts (approach, grasp, lift, carry, place, retreat; the
  fake world reports approach, grasp, carry, place);
- cancel is for shutdown and safety stops: it is honoured between phases (the arm lets go of
  what it holds and retreats) and the goal ends `canceled` with reason `cancelled`;
- the result: success, the reason (sim_bridge REASONS), where the object rests now, times.
It publishes /scene (as the executor does with `arm:=internal`) at start and after every
goal, /clock (rosgraph_msgs/Clock, the simulated time) while the PyBullet world steps, and
the world-state topics (`world_state`: joint_states, tf, scene_markers, camera, ...).
Run the executor with `arm:=external` to drive it.
"""

from __future__ import annotations

from typing import Any, Optional

from planner_msgs.action import PickPlace
from planner_msgs.msg import Scene as SceneMsg
from rclpy.action import ActionServer, CancelResponse, GoalResponse
from rclpy.callback_groups import ReentrantCallbackGroup
from rclpy.executors import MultiThreadedExecutor
from rclpy.node import Node
from rclpy.time import Time
from rosgraph_msgs.msg import Clock

from planner_pkg.core.protocols import World
from planner_pkg.nodes.arm_client import ACTION_PICK_PLACE
from planner_pkg.nodes.common import STATE_QOS, TOPIC_SCENE, event_qos, run_node
from planner_pkg.nodes.conversions import scene_to_msg
from planner_pkg.nodes.diagnostics import Diagnostics
from planner_pkg.nodes.health import sim_arm_parts
from planner_pkg.nodes.parameters import ParamSpec, declare_parameters
from planner_pkg.nodes.world_setup import WORLD_PARAMS, make_world
from planner_pkg.nodes.world_state import WORLD_STATE_PARAMS, WorldState
from planner_pkg.runtime.arm import REASON_CANCELLED, ArmGoal, WorldArm

NODE_NAME = 'sim_arm'
TOPIC_CLOCK = '/clock'   # absolute by ROS convention: use_sim_time listens on /clock
CLOCK_EVERY = 8          # physics steps between two /clock messages

PARAMS = WORLD_PARAMS + [
    ParamSpec('publish_clock', True, 'Publish the simulated time on /clock (PyBullet only).'),
] + WORLD_STATE_PARAMS


class SimArmNode(Node):
    """Serve `pick_place` on a simulated world, one goal at a time; publish /scene."""

    def __init__(self, world: Optional[World] = None, **node_kwargs: Any) -> None:
        super().__init__(NODE_NAME, **node_kwargs)
        self.params = declare_parameters(self, PARAMS)
        self.world = world if world is not None else make_world(self.params)
        self.arm = WorldArm(self.world)
        self.rejected = 0
        self.goals = {'done': 0, 'failed': 0, 'last': '', 'sim': 0.0, 'wall': 0.0}
        self.diagnostics = Diagnostics(self, sim_arm_parts(self))
        self._scene_pub = self.create_publisher(SceneMsg, TOPIC_SCENE, STATE_QOS)
        self._clock_pub = None
        if self.params['publish_clock'] and hasattr(self.world, 'add_step_hook'):
            self._clock_pub = self.create_publisher(Clock, TOPIC_CLOCK, event_qos(1))
            self.world.add_step_hook(self._on_step)
        self._server = ActionServer(
            self, PickPlace, ACTION_PICK_PLACE, self._execute,
            goal_callback=self._on_goal, cancel_callback=self._on_cancel,
            callback_group=ReentrantCallbackGroup())
        self.publish_scene()
        self.world_state = WorldState(self, self.world, self.params)
        self.get_logger().info(
            f'{self.params["sim"]} world ready: {len(self.world.object_names)} objects, '
            f'receptacles {", ".join(self.world.receptacle_names)}; serving pick_place')

    def publish_scene(self) -> None:
        """Publish the world's objects, receptacles and where each object rests now."""
        msg = scene_to_msg(self.world.object_names, self.world.receptacle_names,
                           self.world.placements())
        msg.header.stamp = self.get_clock().now().to_msg()
        if self.context.ok():
            self._scene_pub.publish(msg)

    def _on_step(self, world, phase: str) -> None:
        """Publish the simulated time every CLOCK_EVERY physics steps."""
        motion = getattr(world, 'motion', None)
        if motion is None or motion.step_count % CLOCK_EVERY or not self.context.ok():
            return
        msg = Clock()
        msg.clock = Time(nanoseconds=int(world.sim_time * 1e9)).to_msg()
        self._clock_pub.publish(msg)

    def _on_goal(self, goal: PickPlace.Goal) -> GoalResponse:
        """Accept a goal only when the arm is free (it is then reserved for it)."""
        if self.arm.try_reserve():
            return GoalResponse.ACCEPT
        self.rejected += 1
        self.get_logger().warning(f'goal {goal.object_name!r} -> {goal.receptacle!r} rejected: '
                                  'the arm is busy with another goal')
        return GoalResponse.REJECT

    def _on_cancel(self, handle) -> CancelResponse:
        self.get_logger().warning('cancel requested: the goal stops at the next phase')
        return CancelResponse.ACCEPT

    def _execute(self, handle) -> PickPlace.Result:
        """Run the reserved goal; feedback per phase; end succeeded, canceled or aborted."""
        req = handle.request
        goal = ArmGoal(req.object_name, req.receptacle, req.plan_revision, req.step_index)

        def on_phase(phase: str) -> None:
            handle.publish_feedback(PickPlace.Feedback(phase=phase))

        try:
            self.get_logger().info(f'goal: {goal.object_name!r} -> {goal.receptacle!r} '
                                   f'(plan {goal.plan_revision} step {goal.step_index})')
            result = self.arm.run(goal, on_phase, lambda: handle.is_cancel_requested)
        finally:
            self.world_state.refresh()
            self.arm.release()
        self.publish_scene()
        self._count(result)
        if result.success:
            handle.succeed()
        elif result.reason == REASON_CANCELLED and handle.is_cancel_requested:
            handle.canceled()
        else:
            handle.abort()
        self.get_logger().info(f'goal {goal.object_name!r} -> {goal.receptacle!r}: '
                               f'{"ok" if result.success else "FAILED"} {result.reason} '
                               f'(rests in {result.final_location or "no receptacle"})')
        return PickPlace.Result(success=result.success, reason=result.reason,
                                final_location=result.final_location,
                                sim_time=result.sim_time, wall_time=result.wall_time)

    def _count(self, result) -> None:
        """Count a finished goal for diagnostics."""
        self.goals['done' if result.success else 'failed'] += 1
        self.goals['last'] = '' if result.success else result.reason
        self.goals['sim'] += result.sim_time
        self.goals['wall'] += result.wall_time

    def destroy_node(self) -> None:
        """Destroy the action server, close the world, destroy the node."""
        self._server.destroy()
        try:
            self.world.close()
        finally:
            super().destroy_node()


def main(args=None) -> None:
    """Run the sim_arm node until Ctrl-C (a goal runs beside the other callbacks)."""
    run_node(SimArmNode, args, NODE_NAME, 'serve the pick_place action on the simulated world, '
             'publish /scene and /clock', PARAMS,
             executor=lambda node: MultiThreadedExecutor(num_threads=2))


if __name__ == '__main__':
    main()
