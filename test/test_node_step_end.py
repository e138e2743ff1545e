"""The executor stamps /action_done when a step ends, and photographs the end as it stops."""

from __future__ import annotations

import time

from planner_msgs.msg import ActionDone, Plan
import rclpy
from rclpy.executors import SingleThreadedExecutor
from rclpy.node import Node
from rclpy.parameter import Parameter
import rosenv

from planner_pkg.core.types import Placement
from planner_pkg.core.types import Plan as CorePlan
from planner_pkg.nodes.common import ACTION_DONE_QOS, STATE_QOS, TOPIC_ACTION_DONE, TOPIC_PLAN
from planner_pkg.nodes.conversions import plan_to_msg
from planner_pkg.nodes.executor import ExecutorNode
from sim_bridge.fake_world import FakeWorld

OBJECTS = ['ball', 'book', 'cup']


class SlowSnapshots(FakeWorld):
    """A fake world whose pictures take a while; it notes the wall clock as each starts."""

    def __init__(self) -> None:
        super().__init__(OBJECTS, ['shelf'], step_time=0.02)
        self.pictures = []

    def snapshot(self, path: str, view: str = 'front') -> str:
        self.pictures.append((time.time(), path))
        time.sleep(0.05)  # the stand-in for rendering: the arm stands still meanwhile
        return super().snapshot(path, view)


def _run(tmp_path, **params):
    context = rclpy.Context()
    rclpy.init(context=context)
    world = SlowSnapshots()
    node = ExecutorNode(world=world, context=context, parameter_overrides=[
        Parameter('state_dir', value=str(tmp_path / 'state'))] + [
        Parameter(k, value=str(v)) for k, v in params.items()])
    probe = Node('probe', context=context)
    done = []
    probe.create_subscription(ActionDone, TOPIC_ACTION_DONE, done.append, ACTION_DONE_QOS)
    plans = probe.create_publisher(Plan, TOPIC_PLAN, STATE_QOS)
    executor = SingleThreadedExecutor(context=context)
    for each in (node, probe):
        executor.add_node(each)
    plans.publish(plan_to_msg(CorePlan([Placement(o, 'shelf') for o in OBJECTS], revision=1)))
    try:
        assert rosenv.spin_until(executor, lambda: len(done) == len(OBJECTS), 30), done
    finally:
        node.destroy_node()
        probe.destroy_node()
        executor.shutdown()
        rclpy.try_shutdown(context=context)
    return world, done


def test_action_done_is_stamped_when_the_step_ended_before_its_bookkeeping(tmp_path):
    world, done = _run(tmp_path, snapshot_dir=tmp_path / 'steps')
    step_pictures = [t for t, path in world.pictures if '/steps/' in path]
    assert len(step_pictures) == len(OBJECTS)
    for msg, picture in zip(done, step_pictures):
        stamp = msg.header.stamp.sec + msg.header.stamp.nanosec * 1e-9
        assert stamp <= picture   # the step's snapshot comes after its end, inside the gap


def test_final_pictures_are_taken_when_the_executor_stops(tmp_path):
    world, done = _run(tmp_path, final_snapshot_dir=tmp_path / 'final')
    assert [d.success for d in done] == [True] * len(OBJECTS)
    assert sorted(p.name for p in (tmp_path / 'final').iterdir()) == ['final_front.png',
                                                                      'final_top.png']
    assert [path for _, path in world.pictures] == [str(tmp_path / 'final' / 'final_front.png'),
                                                    str(tmp_path / 'final' / 'final_top.png')]
