"""The rules the gate publishes on /preference: each text read once, the result carried.

The offline planner plans from them (test_offline_planner covers the plans themselves).
"""


from planner_msgs.msg import Preference as PreferenceMsg
from planner_msgs.msg import Scene as SceneMsg
import rclpy
from rclpy.executors import SingleThreadedExecutor
import rosenv
from std_msgs.msg import String

from planner_pkg.core.language.rules import history_rules, in_force, rules_of
from planner_pkg.core.types import Preference, PreferenceRule
from planner_pkg.gate import SemanticGate
from planner_pkg.nodes.common import (
    FEEDBACK_QOS,
    STATE_QOS,
    TOPIC_FEEDBACK,
    TOPIC_PREFERENCE,
    TOPIC_SCENE,
)
from planner_pkg.nodes.conversions import preference_from_msg, preference_to_msg
from planner_pkg.nodes.semantic_gate import SemanticGateNode

READY_WAIT = 240.0
SCENE = ['storage box', 'shelf', 'fruit bowl', 'recycling bin']
SUMMARY = 'Put toys in the storage box, balls and books on the shelf, and fruit in the fruit bowl.'


def table(rules):
    return [(r.revision, r.items, r.receptacle, r.negated) for r in rules]


def test_each_clause_is_a_rule_grounded_to_the_scene_with_its_span():
    rules = rules_of(SUMMARY, 0, SCENE)
    assert table(rules) == [(0, ('toys',), 'storage box', False),
                            (0, ('balls', 'books'), 'shelf', False),
                            (0, ('fruit',), 'fruit bowl', False)]
    assert rules[1].span == 'balls and books on the shelf' and rules[1].text == SUMMARY
    assert rules[1].category == 'balls and books' and all(r.in_force for r in rules)


def test_a_later_request_overrides_a_rule_only_once_every_item_of_it_moved():
    history = [SUMMARY, 'Actually, the books go in the storage box.',
               'Actually, the toys go on the shelf.']
    rules = history_rules(history, SCENE)
    assert table(in_force(rules)) == [
        (0, ('balls', 'books'), 'shelf', False), (0, ('fruit',), 'fruit bowl', False),
        (1, ('books',), 'storage box', False), (2, ('toys',), 'shelf', False)]
    assert [r.in_force for r in rules if r.revision == 0] == [False, True, True]


def test_a_negation_overrides_only_the_placement_it_denies():
    history = [SUMMARY, 'Do not put the fruit in the storage box.',
               'The fruit should not go in the fruit bowl.']
    rules = table(in_force(history_rules(history, SCENE)))
    assert (1, ('fruit',), 'storage box', True) in rules
    assert (2, ('fruit',), 'fruit bowl', True) in rules
    assert (0, ('fruit',), 'fruit bowl', False) not in rules
    back = history + ['Fine, the fruit can go in the storage box after all.']
    assert (1, ('fruit',), 'storage box', True) not in table(in_force(history_rules(back, SCENE)))


def test_scope_references_and_swaps_are_carried_not_left_in_the_text():
    history = [SUMMARY, 'Everything else goes in the recycling bin.',
               'Put the apple where the toys go.', 'Swap the shelf and the storage box.']
    rules = history_rules(history, SCENE, first_revision=4)
    by_revision = {r.revision: r for r in rules if r.revision > 4}
    assert (by_revision[5].scope, by_revision[5].receptacle) == ('else', 'recycling bin')
    assert (by_revision[6].items, by_revision[6].like, by_revision[6].receptacle) == (
        ('apple',), 'toys', '')
    assert (by_revision[7].scope, by_revision[7].receptacles) == ('swap',
                                                                  ('shelf', 'storage box'))
    groups = rules_of('Could you switch the toys and the books?', 8, SCENE)[-1]
    assert (groups.scope, groups.items, groups.receptacles) == ('swap', ('toys', 'books'), ())
    assert all(' Then the user said' not in r.span for r in rules)


def test_spatial_relations_come_from_the_preposition():
    rules = rules_of('Keep the shoes under the bed and the lamp next to the sofa.', 0,
                     ['bed', 'sofa'])
    assert [(r.items, r.relation) for r in rules] == [(('shoes',), 'under'),
                                                      (('lamp',), 'near')]


def test_rules_are_read_after_the_speech_front_end():
    rules = rules_of('um the toys go on the the shelf no wait in the fruit bowl', 3, SCENE)
    assert table(rules) == [(3, ('toys',), 'fruit bowl', False)]
    assert rules[0].span == 'toys go in the fruit bowl'


def test_rules_survive_the_message_round_trip():
    rules = [PreferenceRule(2, 'Books on the shelf.', 'Books on the shelf', ('books',), 'shelf',
                            'under', True, 'other', 'books', ('atlas',), '', False),
             PreferenceRule(2, 'Swap them.', 'Swap them.', (), '', scope='swap',
                            receptacles=('shelf', 'bin'))]
    preference = Preference('Books on the shelf.', revision=2, history=['a', 'b', 'c'],
                            rules=rules)
    assert preference_from_msg(preference_to_msg(preference)).rules == rules


def test_the_gate_node_publishes_the_effective_rules_with_a_new_preference(context):
    gate = SemanticGateNode(gate=SemanticGate(), context=context)
    probe = rclpy.create_node('rules_probe', context=context)
    received = []
    probe.create_subscription(PreferenceMsg, TOPIC_PREFERENCE, received.append, STATE_QOS)
    scene = probe.create_publisher(SceneMsg, TOPIC_SCENE, STATE_QOS)
    feedback = probe.create_publisher(String, TOPIC_FEEDBACK, FEEDBACK_QOS)
    summary = probe.create_publisher(PreferenceMsg, TOPIC_PREFERENCE, STATE_QOS)
    executor = SingleThreadedExecutor(context=context)
    for node in (gate, probe):
        executor.add_node(node)

    def spin_until(predicate, timeout=15.0):
        return rosenv.spin_until(executor, predicate, timeout)

    try:
        scene.publish(SceneMsg(objects=['teddy bear', 'novel'], receptacles=SCENE))
        summary.publish(preference_to_msg(Preference(SUMMARY, history=[SUMMARY])))
        assert spin_until(lambda: gate.preference is not None and gate.receptacles)
        assert spin_until(lambda: feedback.get_subscription_count() > 0)
        # The models load for 6 s on an idle machine and for a minute under load: a bound.
        assert spin_until(gate.queue.ready.is_set, READY_WAIT)
        feedback.publish(String(data='Actually, the books go in the storage box.'))
        assert spin_until(lambda: any(m.revision == 1 for m in received), 60.0)
        latest = preference_from_msg([m for m in received if m.revision == 1][-1])
        assert (1, ('books',), 'storage box', False) in table(latest.rules)
        assert (0, ('toys',), 'storage box', False) in table(in_force(latest.rules))
        assert latest.rules == history_rules(latest.history, SCENE, ['teddy bear', 'novel'])
    finally:
        executor.shutdown()
        probe.destroy_node()
        gate.destroy_node()
