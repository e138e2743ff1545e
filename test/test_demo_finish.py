"""How planner-demo tells, from the topics alone, that the executor process is done."""

from __future__ import annotations

from planner_msgs.msg import ActionDone, Plan, Scene

from planner_pkg.core.types import Placement
from planner_pkg.core.types import Plan as CorePlan
from planner_pkg.nodes.conversions import plan_to_msg, scene_to_msg
from planner_pkg.tools.demo_report import plan_carried_out, scene_placements


def _plan(revision: int, *objects: str) -> Plan:
    return plan_to_msg(CorePlan([Placement(o, 'shelf') for o in objects], revision=revision))


def _done(revision: int, index: int, stamp: float, final: bool = True,
          reason: str = '') -> ActionDone:
    msg = ActionDone(plan_revision=revision, step_index=index, final=final, reason=reason,
                     success=final and not reason)
    msg.header.stamp.sec, msg.header.stamp.nanosec = int(stamp), int(stamp % 1 * 1e9)
    return msg


def _scene(stamp: float) -> Scene:
    msg = scene_to_msg(['ball', 'book'], ['shelf'], {'ball': 'shelf'})
    msg.header.stamp.sec, msg.header.stamp.nanosec = int(stamp), int(stamp % 1 * 1e9)
    return msg


def test_done_only_when_every_step_of_the_newest_plan_is_final_and_the_scene_follows():
    plans = [_plan(1, 'ball', 'book')]
    done = [_done(1, 0, 10.0)]
    assert not plan_carried_out(plans, done, _scene(11.0))       # step 1 still to come
    done.append(_done(1, 1, 12.0, final=False, reason='grasp_failed'))
    assert not plan_carried_out(plans, done, _scene(13.0))       # it will be retried
    done.append(_done(1, 1, 14.0))
    assert not plan_carried_out(plans, done, _scene(13.0))       # the scene is older
    assert not plan_carried_out(plans, done, None)
    assert plan_carried_out(plans, done, _scene(14.5))
    plans.append(_plan(2, 'book'))                               # a replan: its steps count
    assert not plan_carried_out(plans, done, _scene(14.5))
    done.append(_done(2, 0, 15.0, reason='already_in_place'))   # no /scene after a skip
    assert plan_carried_out(plans, done, _scene(14.5))
    assert not plan_carried_out([], [], _scene(1.0))


def test_scene_placements_lists_every_object_with_none_on_the_table():
    assert scene_placements(_scene(1.0)) == {'ball': 'shelf', 'book': None}
