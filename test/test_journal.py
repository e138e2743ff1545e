"""Tests of the executor's action journal, the plan store and restoring a sequencer (no ROS)."""

from __future__ import annotations

import pytest

from planner_pkg.core.types import Placement, Plan
from planner_pkg.runtime.journal import INTERRUPTED, RECHECKED, ActionJournal
from planner_pkg.runtime.plan_store import PlanStore
from planner_pkg.runtime.sequencer import StepSequencer
from planner_pkg.runtime.state import DISABLED, StateDB
from sim_bridge.fake_world import FakeWorld

OBJECTS = ['toy car', 'banana', 'book']
RECEPTACLES = ['box', 'table', 'shelf']
PLAN = Plan(steps=[Placement('toy car', 'box'), Placement('banana', 'table'),
                   Placement('book', 'shelf')], revision=3, preference_revision=1,
            preference='toys in the box', backend='fake', strategy='keyword')


def journal(folder) -> ActionJournal:
    return ActionJournal(StateDB(str(folder), 'executor'))


def test_plan_store_keeps_the_highest_revision_and_the_scene(tmp_path):
    store = PlanStore(StateDB(str(tmp_path), 'replanner'))
    assert store.latest() is None and store.revision() == 0
    store.record(PLAN, OBJECTS, RECEPTACLES)
    store.record(Plan(steps=[], revision=2), OBJECTS, RECEPTACLES)
    store.record(Plan(steps=[Placement('x', 'y')], revision=3), [], [])  # revision 3 is kept
    store.db.close()
    again = PlanStore(StateDB(str(tmp_path), 'replanner')).latest()
    assert again.plan.revision == 3 and again.plan.steps == PLAN.steps
    assert (again.plan.preference_revision, again.plan.preference, again.plan.backend) == \
        (1, 'toys in the box', 'fake')
    assert again.objects == tuple(OBJECTS) and again.receptacles == tuple(RECEPTACLES)


def test_resume_after_done_failed_and_interrupted_steps(tmp_path):
    book = journal(tmp_path)
    assert book.adopt_scene(OBJECTS, RECEPTACLES) == 'new'
    book.plans.record(PLAN)
    seq = book.intent(3, 0, 1, PLAN.steps[0])
    book.outcome(seq, 3, 0, 1, PLAN.steps[0], True, '', True, {'toy car': {'receptacle': 'box'}},
                 {'toy car': 'box'})
    seq = book.intent(3, 1, 1, PLAN.steps[1])
    book.outcome(seq, 3, 1, 1, PLAN.steps[1], False, 'grasp_failed', False)
    assert (book.resume(3).index, book.resume(3).attempt) == (1, 2)  # a retry follows
    book.intent(3, 1, 2, PLAN.steps[1])  # the crash comes during the retry
    book.db.close()

    book = journal(tmp_path)
    assert book.adopt_scene(list(reversed(OBJECTS)), RECEPTACLES) == 'same'
    assert book.poses() == {'toy car': {'receptacle': 'box'}}
    [cut] = book.open_intents()
    assert (cut.plan_revision, cut.step_index, cut.attempt, cut.step) == (3, 1, 2,
                                                                          PLAN.steps[1])
    book.close_interrupted(cut, in_place=False)
    assert book.open_intents() == []
    resume = book.resume(3)
    assert (resume.index, resume.attempt) == (1, 2)  # the interrupted attempt is tried again
    assert [r['reason'] for r in book.history() if r['kind'] == 'outcome'] == \
        ['', 'grasp_failed', INTERRUPTED]
    assert book.resume(99).index == 0


def test_an_interrupted_action_found_done_is_not_repeated(tmp_path):
    book = journal(tmp_path)
    book.adopt_scene(OBJECTS, RECEPTACLES)
    book.intent(3, 0, 1, PLAN.steps[0])
    [cut] = book.open_intents()
    book.close_interrupted(cut, in_place=True)
    assert book.history()[-1]['reason'] == RECHECKED
    assert book.resume(3).index == 1


def test_state_of_another_scene_is_dropped(tmp_path):
    book = journal(tmp_path)
    book.adopt_scene(OBJECTS, RECEPTACLES)
    book.plans.record(PLAN)
    book.intent(3, 0, 1, PLAN.steps[0])
    assert book.adopt_scene(OBJECTS + ['pear'], RECEPTACLES) == 'other'
    assert book.plans.latest() is None and book.history() == [] and book.poses() == {}


def test_sequencer_restore_resumes_at_the_step_and_a_newer_plan_still_wins():
    seq = StepSequencer(replan_wait=0.0)
    seq.restore(PLAN, 1, 1)
    nxt = seq.next_step(lambda o: None, idle_timeout=0.1)
    assert (nxt.plan_revision, nxt.index, nxt.step) == (3, 1, PLAN.steps[1])
    assert not seq.offer_plan(Plan(steps=[], revision=3))  # the latched copy is ignored
    assert seq.report(True)
    assert seq.offer_plan(Plan(steps=[Placement('book', 'box')], revision=4))
    nxt = seq.next_step(lambda o: None, idle_timeout=0.1)
    assert (nxt.plan_revision, nxt.index) == (4, 0)


def test_fake_world_poses_round_trip_and_bad_poses_are_refused():
    world = FakeWorld(OBJECTS, RECEPTACLES)
    world.pick_and_place('book', 'shelf')
    again = FakeWorld(OBJECTS, RECEPTACLES)
    again.import_poses(world.export_poses())
    assert again.placements() == world.placements() == {'toy car': None, 'banana': None,
                                                        'book': 'shelf'}
    with pytest.raises(ValueError, match='pear'):
        again.import_poses({'pear': {'receptacle': 'box'}})
    with pytest.raises(ValueError, match='oven'):
        again.import_poses({'book': {'receptacle': 'oven'}})
    assert again.where('book') == 'shelf'


def test_disabled_state_keeps_nothing():
    book = ActionJournal(StateDB(DISABLED, 'executor'))
    book.plans.record(PLAN)
    assert ActionJournal(StateDB(DISABLED, 'executor')).plans.latest() is None
