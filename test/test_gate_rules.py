"""The effective rules the gate publishes on /preference (parse once, carry the result)."""


from planner_msgs.msg import Preference as PreferenceMsg
from planner_msgs.msg import Scene as SceneMsg
import rclpy
from rclpy.executors import SingleThreadedExecutor
import rosenv
from std_msgs.msg import String

from planner_pkg.core.types import Preference, PreferenceRule
from planner_pkg.gate import SemanticGate
from planner_pkg.gate.rules import effective_rules, rules_of
from planner_pkg.nodes.common import (
    FEEDBACK_QOS,
    STATE_QOS,
    TOPIC_FEEDBACK,
    TOPIC_PREFERENCE,
    TOPIC_SCENE,
)
from planner_pkg.nodes.conversions import preference_from_msg, preference_to_msg
from planner_pkg.nodes.semantic_gate import SemanticGateNode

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


def test_a_later_request_overrides_the_items_it_names_and_keeps_the_rest():
    history = [SUMMARY, 'Actually, the books go in the storage box.']
    assert table(effective_rules(history, SCENE)) == [
        (0, ('toys',), 'storage box', False), (0, ('balls',), 'shelf', False),
        (0, ('fruit',), 'fruit bowl', False), (1, ('books',), 'storage box', False)]


def test_a_negation_removes_only_the_placement_it_denies():
    history = [SUMMARY, 'Do not put the fruit in the storage box.',
               'The fruit should not go in the fruit bowl.']
    rules = table(effective_rules(history, SCENE))
    assert (1, ('fruit',), 'storage box', True) in rules
    assert (2, ('fruit',), 'fruit bowl', True) in rules
    assert (0, ('fruit',), 'fruit bowl', False) not in rules


def test_rules_are_read_after_the_speech_front_end():
    rules = rules_of('um the toys go on the the shelf no wait in the fruit bowl', 3, SCENE)
    assert table(rules) == [(3, ('toys',), 'fruit bowl', False)]
    assert rules[0].span == 'toys go in the fruit bowl'


def test_rules_survive_the_message_round_trip():
    rule = PreferenceRule(2, 'Books on the shelf.', 'Books on the shelf', ('books',), 'shelf')
    preference = Preference('Books on the shelf.', revision=2, history=['a', 'b', 'c'],
                            rules=[rule])
    assert preference_from_msg(preference_to_msg(preference)).rules == [rule]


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
        feedback.publish(String(data='Actually, the books go in the storage box.'))
        assert spin_until(lambda: any(m.revision == 1 for m in received))
        latest = preference_from_msg([m for m in received if m.revision == 1][-1])
        assert (1, ('books',), 'storage box', False) in table(latest.rules)
        assert (0, ('toys',), 'storage box', False) in table(latest.rules)
    finally:
        executor.shutdown()
        probe.destroy_node()
        gate.destroy_node()
