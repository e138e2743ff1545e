"""The offline planner plans from the rules the gate carries, not from the texts again."""

from dataclasses import replace

import pytest
import yaml

from planner_pkg.core.data import load_scenarios
from planner_pkg.core.language.rules import preference_rules_of, readings_from_rules
from planner_pkg.core.offline import OfflinePlanner
from planner_pkg.core.types import Preference, Scene

SCENE = Scene.of(['teddy bear', 'novel', 'tennis ball', 'apple', 'soda can'],
                 ['storage box', 'shelf', 'fruit bowl', 'recycling bin'])
SUMMARY = 'Put toys in the storage box, balls and books on the shelf, and fruit in the fruit bowl.'
UPDATES = ['Actually, the books go in the storage box.', 'Everything else goes in the bin.',
           'uh the ball the ball goes where the apple goes']


@pytest.fixture(scope='module')
def planner():
    return OfflinePlanner()


def carried(history, scene=SCENE, revision=None):
    revision = len(history) - 1 if revision is None else revision
    preference = Preference(text=' '.join(history), revision=revision, history=list(history))
    preference.rules = preference_rules_of(preference, scene.receptacles, scene.objects)
    return preference


def test_a_plan_from_the_carried_rules_is_the_plan_from_the_texts(planner):
    for k in range(len(UPDATES) + 1):
        history = [SUMMARY] + UPDATES[:k]
        with_rules = planner.plan(SCENE, carried(history))
        from_texts = planner.plan(SCENE, replace(carried(history), rules=[]))
        assert with_rules.as_dict() == from_texts.as_dict(), history
        assert 'rules_carried' in [r.kind for r in with_rules.diagnostics.repairs]
        assert 'rules_carried' not in [r.kind for r in from_texts.diagnostics.repairs]


def test_the_planner_follows_the_rules_not_the_words_of_the_text(planner):
    preference = carried([SUMMARY])
    # The rules say books go in the recycling bin; the text still says the shelf.
    preference.rules = [replace(r, receptacle='recycling bin') if 'books' in r.items else r
                        for r in preference.rules]
    assert planner.plan(SCENE, preference).as_dict()['novel'] == 'recycling bin'


@pytest.mark.parametrize('stale', ['other_text', 'other_scene', 'other_revision', 'old_reader'])
def test_rules_that_do_not_fit_the_history_or_the_scene_are_not_used(planner, stale):
    preference = carried([SUMMARY, UPDATES[0]])
    rules = preference.rules
    if stale == 'other_text':
        rules = [replace(r, text='Put books on the shelf.') for r in rules]
    elif stale == 'other_scene':
        rules = [replace(r, receptacle='toy chest') if r.receptacle == 'storage box' else r
                 for r in rules]
    elif stale == 'other_revision':
        rules = [replace(r, revision=r.revision + 5) for r in rules]
    else:
        rules = [replace(r, category='') for r in rules]
    preference.rules = rules
    assert readings_from_rules(preference, SCENE.receptacles) is None
    plan = planner.plan(SCENE, preference)
    assert plan.as_dict() == planner.plan(SCENE, replace(preference, rules=[])).as_dict()
    assert 'rules_carried' not in [r.kind for r in plan.diagnostics.repairs]


def test_a_history_restarted_by_a_forget_maps_rules_to_its_texts(planner):
    preference = carried([SUMMARY, UPDATES[0]], revision=7)
    assert [r.revision for r in preference.rules][-1] == 7
    readings = readings_from_rules(preference, SCENE.receptacles)
    assert readings is not None and [len(r.rules) for r in readings] == [3, 1]


def test_every_dynamic_update_plans_the_same_from_rules_and_from_texts(planner):
    # One scenario of each written and spoken/chat set: the carried reading loses nothing.
    for path in ('test/data/dynamic_unseen2.yml', 'test/data/dynamic_spoken.yml',
                 'test/data/dynamic_chat.yml'):
        with open(path, encoding='utf-8') as handle:
            assert yaml.safe_load(handle)
        for scenario in load_scenarios(path)[:3]:
            scene = scenario.unseen_scene()
            history = [scenario.annotator_notes, scenario.updated_annotator_notes]
            with_rules = planner.plan(scene, carried(history, scene))
            from_texts = planner.plan(scene, replace(carried(history, scene), rules=[]))
            assert with_rules.as_dict() == from_texts.as_dict(), (path, scenario.index)
