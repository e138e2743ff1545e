"""Failures close the loop without ROS: what the replanner remembers, and planners avoiding it."""

from types import SimpleNamespace

import pytest

from planner_pkg.core.llm.scripted import ScriptedLLM
from planner_pkg.core.llm_planner import LLMPlanner
from planner_pkg.core.offline import OfflinePlanner
from planner_pkg.core.types import Preference, Scene
from planner_pkg.runtime.arm import ArmGoal, SceneMirror, WorldArm
from planner_pkg.runtime.failures import FailureMemory
from planner_pkg.tools.demo_report import explain, failure_notes
from sim_bridge import FakeWorld

RECEPTACLES = ['fruit bowl', 'shelf', 'storage box']
PREFERENCE = Preference('Put the fruit in the fruit bowl, the toys in the storage box and '
                        'the books on the shelf.')


def test_full_receptacle_is_avoided_while_it_stays_full():
    memory = FailureMemory()
    placements = {'apple': 'shelf', 'banana': None}
    assert 'shelf avoided for banana' in memory.record('banana', 'shelf', 'receptacle_full',
                                                       placements)
    assert memory.avoid() == [('banana', 'shelf')] and memory.blocked() == []
    assert memory.refresh({'apple': 'shelf', 'banana': None}) == []
    assert memory.avoid() == [('banana', 'shelf')]
    assert memory.refresh({'apple': 'fruit bowl', 'banana': None}) == [
        'shelf has room again for banana']
    assert memory.avoid() == []


def test_object_that_cannot_be_grasped_needs_help_until_it_moves():
    memory = FailureMemory()
    memory.record('magazine', 'shelf', 'grasp_failed', {'magazine': None})
    assert memory.blocked() == ['magazine']
    assert memory.needs_help() == ['magazine: grasp_failed']
    assert ('needs_help', 'magazine left out: grasp_failed; a person must help') in \
        memory.notes()
    assert memory.refresh({'magazine': ''}) == []   # '' on /scene: still on the table
    assert memory.refresh({'magazine': 'shelf'}) == ['magazine moved: planned again']
    assert memory.needs_help() == []


def test_scene_allowed_leaves_out_avoided_receptacles():
    scene = Scene.of(['banana'], RECEPTACLES, [('banana', 'fruit bowl')])
    assert scene.allowed('banana') == ('shelf', 'storage box')
    assert scene.allowed('apple') == tuple(RECEPTACLES)
    everything = Scene.of(['banana'], ['shelf'], [('banana', 'shelf')])
    assert everything.allowed('banana') == ('shelf',)   # nothing else: keep the choice


@pytest.fixture(scope='module')
def offline():
    return OfflinePlanner()


def test_offline_planner_takes_the_next_best_receptacle(offline):
    free = offline.plan(Scene.of(['banana', 'toy car'], RECEPTACLES), PREFERENCE).as_dict()
    assert free == {'banana': 'fruit bowl', 'toy car': 'storage box'}
    avoided = offline.plan(Scene.of(['banana', 'toy car'], RECEPTACLES,
                                    [('banana', 'fruit bowl')]), PREFERENCE)
    assert avoided.as_dict()['banana'] in ('shelf', 'storage box')
    assert avoided.as_dict()['toy car'] == 'storage box'
    assert any(r.kind == 'avoided' for r in avoided.diagnostics.repairs)


def test_llm_planner_refills_an_avoided_assignment(offline):
    llm = ScriptedLLM(default='Plan:\npick_and_place("banana", "fruit bowl")\n'
                      'pick_and_place("toy car", "storage box")')
    planner = LLMPlanner(llm, embedder=offline.embedder)
    plan = planner.plan(Scene.of(['banana', 'toy car'], RECEPTACLES,
                                 [('banana', 'fruit bowl')]), PREFERENCE)
    assert plan.as_dict()['banana'] != 'fruit bowl'
    assert plan.as_dict()['toy car'] == 'storage box'


def test_world_arm_reports_phases_refuses_a_second_goal_and_stops_between_phases():
    world = FakeWorld(['apple', 'book'], RECEPTACLES, capacity={'shelf': 1})
    arm = WorldArm(world)
    phases = []
    done = arm.execute(ArmGoal('book', 'shelf'), on_phase=phases.append)
    assert (done.success, done.final_location) == (True, 'shelf')
    assert phases == ['approach', 'grasp', 'carry', 'place']
    full = arm.execute(ArmGoal('apple', 'shelf'))
    assert (full.success, full.reason, full.final_location) == (False, 'receptacle_full', '')
    assert arm.try_reserve()
    assert arm.execute(ArmGoal('apple', 'fruit bowl')).reason == 'busy'
    arm.release()
    seen = []
    stopped = arm.execute(ArmGoal('apple', 'fruit bowl'), on_phase=seen.append,
                          should_stop=lambda: len(seen) >= 2)
    assert (stopped.reason, stopped.final_location, seen) == ('cancelled', '',
                                                              ['approach', 'grasp'])


def test_scene_mirror_follows_scene_and_results():
    mirror = SceneMirror()
    mirror.update(['apple'], ['shelf'], {'apple': ''})
    assert mirror.ready.is_set() and mirror.where('apple') is None
    mirror.moved('apple', 'shelf')
    assert mirror.placements() == {'apple': 'shelf'}
    assert mirror.export_poses() == {'apple': {'receptacle': 'shelf'}}


def test_demo_report_says_why_an_object_is_not_where_wanted():
    def done(obj, rec, success, reason='', attempt=1, final=True):
        return SimpleNamespace(object_name=obj, receptacle=rec, success=success,
                               reason=reason, attempt=attempt, final=final)

    notes = failure_notes([done('banana', 'shelf', False, 'receptacle_full', 1, False),
                           done('banana', 'shelf', False, 'receptacle_full', 2),
                           done('banana', 'storage box', True),
                           done('magazine', 'shelf', False, 'grasp_failed', 2)],
                          ['magazine: grasp_failed'])
    assert notes == {'magazine': 'shelf: grasp_failed after 2 tries; needs help'}
    assert explain('magazine', None, 'shelf', notes) == (
        '   <- wanted shelf (shelf: grasp_failed after 2 tries; needs help)')
    assert explain('banana', 'storage box', None, notes) == ''
