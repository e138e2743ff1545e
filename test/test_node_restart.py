"""In-process restarts: the executor on the real PyBullet world (DIRECT mode), the replanner.

The graph tests kill real processes on the fake world; this one shows the PyBullet path: the
poses the journal stored go back into a new world, the action a "crash" interrupted (an arm
frozen mid-action, its node abandoned) is re-checked and done once more, nothing else twice.
"""

from __future__ import annotations

import collections
import threading
import time

from node_fakes import KeywordPlanner
from test_sim_world import small_scene

from planner_pkg.core.types import Placement, Plan, Preference
from planner_pkg.nodes.conversions import plan_to_msg, preference_to_msg, scene_to_msg
from planner_pkg.nodes.executor import ExecutorNode
from planner_pkg.nodes.replanner import ReplannerNode
from planner_pkg.runtime.journal import INTERRUPTED
from sim_bridge import World

PLAN = Plan(steps=[Placement('toy block', 'tray'), Placement('apple', 'bin')], revision=4,
            preference_revision=2, backend='fake', strategy='keyword')


class FreezingWorld:
    """A world whose arm freezes on one object: the process is as good as dead from then on."""

    def __init__(self, world: World, freeze_on: str) -> None:
        self.world, self.freeze_on = world, freeze_on
        self.frozen, self.release = threading.Event(), threading.Event()

    def __getattr__(self, name: str):
        """Pass everything else to the real world."""
        return getattr(self.world, name)

    def pick_and_place(self, object_name: str, receptacle: str):
        if object_name != self.freeze_on:
            return self.world.pick_and_place(object_name, receptacle)
        self.frozen.set()
        self.release.wait()
        raise RuntimeError('this process died long ago')


def wait_for(predicate, timeout: float) -> bool:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline and not predicate():
        time.sleep(0.05)  # polling the arm thread's progress (no ROS spin needed)
    return predicate()


def test_restarted_executor_restores_the_pybullet_world_and_resumes(context):
    dead = FreezingWorld(World(small_scene(), seed=0), freeze_on='apple')
    first = ExecutorNode(world=dead, context=context)
    world = World(small_scene(), seed=0)
    second = None
    try:
        first._on_plan(plan_to_msg(PLAN))
        assert dead.frozen.wait(120), 'the arm never reached the apple'
        # The first process "dies" in the middle of the apple's action; a new one starts.
        second = ExecutorNode(world=world, context=context)
        assert world.where('toy block') == 'tray'  # restored from the stored poses
        assert world.where('apple') is None
        assert wait_for(lambda: second.idle, 120)
        assert world.placements() == {'toy block': 'tray', 'apple': 'bin'}
        rows = second.journal.history()
    finally:
        first.journal.db.close()  # the dead process writes nothing more
        dead.release.set()
        first.destroy_node()
        if second is not None:
            second.destroy_node()
    intents = collections.Counter(r['step_index'] for r in rows if r['kind'] == 'intent')
    assert intents == {0: 1, 1: 2}, rows  # the block once; the apple once more, as it was cut
    outcomes = [(r['step_index'], r['success'], r['reason']) for r in rows
                if r['kind'] == 'outcome']
    assert outcomes == [(0, 1, 'placed'), (1, 0, INTERRUPTED), (1, 1, 'placed')], rows


def replan(node: ReplannerNode, revision: int, text: str) -> None:
    history = ['toy -> storage box'] + ([text] if revision else [])
    node._on_preference(preference_to_msg(Preference(text, revision=revision, history=history)))
    assert wait_for(lambda: not node.coordinator.busy, 30)


def test_restarted_replanner_numbers_on_and_ignores_an_older_latched_preference(context):
    scene = scene_to_msg(['toy car', 'apple'], ['storage box', 'shelf'])
    first = ReplannerNode(planner=KeywordPlanner(), context=context)
    first._on_scene(scene)
    replan(first, 0, 'toy -> storage box')
    replan(first, 1, 'toy -> shelf')
    assert first.revision == 2
    first.destroy_node()

    planner = KeywordPlanner()
    second = ReplannerNode(planner=planner, context=context)
    try:
        assert second.revision == 2 and second.planned_preference == 1
        second._on_scene(scene)
        replan(second, 0, 'toy -> storage box')  # the summarizer's latched revision: stale
        replan(second, 1, 'toy -> shelf')        # the gate's: plan 2 already covers it
        assert planner.calls == []
        replan(second, 2, 'apple -> shelf')
        assert [c[1] for c in planner.calls] == [2]
        latest = second.plans.latest().plan
        assert (second.revision, latest.revision, latest.preference_revision) == (3, 3, 2)
    finally:
        second.destroy_node()
