"""The gate and the offline planner agree on what a request changes.

For every update of the dynamic sets (a real change, so the gate should say `new`) and for a
rewording of every original preference (only a rephrasing, so `rephrase`), the contract is:
when the gate decides `new`, the offline planner moves at least one object's target; when it
decides `rephrase`, the planner moves none. A disagreement means the two readers understood
the request differently (one replans for nothing, or the other ignores the user).

The agreement is measured over all the sets and held to a floor; the disagreements are
listed in the failure message. The gate decides on the shared reading and the planner plans
from the rules the gate carries (read by the same reader); they still differ in how they
compare (the gate's keys and encoder, the planner's object matching), so the floor is what
they reach today, not 1.0.
"""

from dataclasses import replace
import os

import pytest
from rosenv import REPO

from planner_pkg.core.data import dataset_path, load_scenarios
from planner_pkg.core.language.rules import preference_rules_of
from planner_pkg.core.offline import OfflinePlanner
from planner_pkg.core.types import Preference, Scene
from planner_pkg.evaluation.runner import make_preference
from planner_pkg.gate import SemanticGate, default_config
from planner_pkg.runtime.plan_diff import reworded

SETS = [dataset_path('dynamic_dev')] + [
    os.path.join(REPO, 'test', 'data', f'dynamic_{name}.yml')
    for name in ('unseen2', 'unseen3', 'spoken', 'chat', 'spoken_chat_m', 'spoken_chat_n',
                 'spoken_chat_o', 'mixed_p', 'spoken_chat_r')]


@pytest.fixture(scope='module')
def outcomes():
    gate = SemanticGate(replace(default_config(), rate_limit=0))
    planner = OfflinePlanner()
    rows = []
    for path in SETS:
        for scenario in load_scenarios(path):
            scene = scenario.unseen_scene()
            original = make_preference(scenario, 'human')
            before = planner.plan(scene, original).as_dict()
            for text in (scenario.updated_annotator_notes, reworded(scenario.annotator_notes)):
                verdict = gate.decide(text, original, scenario.receptacles).decision
                after = planner.plan(scene, accepted(original, text, scene)).as_dict()
                moved = sorted(o for o in before if after.get(o) != before[o])
                rows.append((os.path.basename(path), scenario.index, text, verdict, moved))
    return rows


def accepted(preference, text, scene):
    """Return the next revision as the gate publishes it: the history read once into rules."""
    nxt = preference.with_update(text)
    nxt.rules = preference_rules_of(nxt, scene.receptacles, scene.objects)
    return nxt


def test_the_gate_and_the_planner_agree_on_what_changes(outcomes):
    disagree = [row for row in outcomes
                if (row[3] == 'new') != bool(row[4]) and row[3] != 'rejected']
    agreement = 1.0 - len(disagree) / len(outcomes)
    shown = '\n'.join(f'{name} #{index} gate {verdict}, planner moved {moved or "nothing"}: '
                      f'{text!r}' for name, index, text, verdict, moved in disagree)
    assert agreement >= FLOOR, f'agreement {agreement:.3f} < {FLOOR}\n{shown}'


def test_no_request_is_rejected(outcomes):
    assert not [row for row in outcomes if row[3] == 'rejected']


# Measured when the test was written: 0.983 (173 of 176). Over the 344 rows of today's sets:
# 0.994 (342) with the gate's own reader, 0.997 (343) once the gate read requests with the
# shared reader; the one left is an update of the held-out mixed P set.
FLOOR = 0.99


# The issue's own example of the two readers disagreeing: the gate knew both synonyms, the
# planner neither. The lexicon and the front end's scene names now serve both.
SCENE = Scene(objects=('winter coat', 'rain jacket', 'novel', 'cookbook', 'teddy bear'),
              receptacles=('closet', 'shelf', 'toy box'))
BASE = Preference(text='Put clothes on the shelf, books in the closet and toys in the toy box.')


@pytest.mark.parametrize('request_text, objects, receptacle', [
    ('Actually, put the coats and jackets in the armoire.', ('winter coat', 'rain jacket'),
     'closet'),
    ('Put the books in the toy chest.', ('novel', 'cookbook'), 'toy box'),
])
def test_a_receptacle_synonym_changes_the_gate_and_the_plan_alike(request_text, objects,
                                                                 receptacle):
    gate = SemanticGate(replace(default_config(), rate_limit=0))
    planner = OfflinePlanner()
    assert gate.decide(request_text, BASE, SCENE.receptacles).decision == 'new'
    from_texts = planner.plan(SCENE, BASE.with_update(request_text))
    assert 'read_scene_name' in [r.kind for r in from_texts.diagnostics.repairs]
    for plan in (from_texts, planner.plan(SCENE, accepted(BASE, request_text, SCENE))):
        placed = plan.as_dict()
        assert {o: placed[o] for o in objects} == {o: receptacle for o in objects}
