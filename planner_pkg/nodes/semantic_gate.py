"""The semantic_gate node: decides whether each /user_feedback is new, a rephrasing, or rejected.

It publishes a /gate_decision for every message and, only for a `new` request, the next
/preference revision (the merged history: old rules hold where the new request is silent),
with the effective rules read from it (`planner_pkg.gate.rules`).
The decision itself is `planner_pkg.gate.SemanticGate` (pure Python).
"""

from __future__ import annotations

import os
import threading
from typing import Any, List, Optional

from planner_msgs.msg import GateDecision
from planner_msgs.msg import Preference as PreferenceMsg
from planner_msgs.msg import Scene as SceneMsg
from rclpy.node import Node
from std_msgs.msg import String

from planner_pkg.core.embeddings import minilm_path, shared_embedder
from planner_pkg.core.protocols import Gate
from planner_pkg.core.types import Preference
from planner_pkg.gate.rules import effective_rules
from planner_pkg.nodes.common import (
    FEEDBACK_QOS,
    GATE_QOS,
    STATE_QOS,
    TOPIC_FEEDBACK,
    TOPIC_GATE,
    TOPIC_PREFERENCE,
    TOPIC_SCENE,
    run_node,
)
from planner_pkg.nodes.conversions import gate_decision_msg, preference_from_msg, preference_to_msg
from planner_pkg.nodes.parameters import ParamSpec, declare_parameters

NODE_NAME = 'semantic_gate'

PARAMS = [
    ParamSpec('config_file', '', 'Gate configuration YAML (thresholds, safety policy, rate '
              'limit); "" = the calibrated defaults shipped with planner_pkg.gate.'),
    ParamSpec('rate_limit', -1, 'Requests accepted per rate window; -1 keeps the gate '
              'config value, 0 turns the limiter off.', low=-1, high=100000),
    ParamSpec('embedding_model', '', 'Sentence encoder of the gate: minilm, mpnet (after '
              '`make mpnet`) or a sentence-transformers folder; "" = $PLANNER_EMBEDDING_MODEL, '
              'else minilm. The shipped thresholds are calibrated for minilm.'),
    ParamSpec('warm_up', True, 'Load the sentence-embedding model at start-up instead of on '
              'the first request.'),
]


def build_gate(values: dict, logger=None) -> Gate:
    """Build the `SemanticGate` the parameters describe (imported lazily).

    Warn through `logger` when its encoder is not the MiniLM its thresholds were fitted to.
    """
    import dataclasses

    from planner_pkg.gate.config import GateConfig, default_config
    from planner_pkg.gate.gate import SemanticGate

    if values['config_file']:
        config = GateConfig.from_yaml(values['config_file'])
    else:
        config = default_config()
    if values['rate_limit'] >= 0:
        config = dataclasses.replace(config, rate_limit=int(values['rate_limit']))
    model = values['embedding_model']
    gate = SemanticGate(config=config, embedder=shared_embedder(model) if model else None)
    path = os.path.realpath(gate.embedder.model_path)
    if logger is not None and path != os.path.realpath(minilm_path()):
        logger.warning(f'the gate encodes with {path}, but its thresholds are calibrated for '
                       'minilm: expect other decisions')
    return gate


class SemanticGateNode(Node):
    """Gate /user_feedback; publish /gate_decision and, on `new`, /preference."""

    def __init__(self, gate: Optional[Gate] = None, **node_kwargs: Any) -> None:
        super().__init__(NODE_NAME, **node_kwargs)
        self.params = declare_parameters(self, PARAMS)
        self.gate = gate if gate is not None else build_gate(self.params, self.get_logger())
        self._lock = threading.Lock()
        self.preference: Optional[Preference] = None
        self.receptacles: List[str] = []
        self._preference_pub = self.create_publisher(PreferenceMsg, TOPIC_PREFERENCE,
                                                     STATE_QOS)
        self._decision_pub = self.create_publisher(GateDecision, TOPIC_GATE, GATE_QOS)
        self.create_subscription(PreferenceMsg, TOPIC_PREFERENCE, self._on_preference,
                                 STATE_QOS)
        self.create_subscription(SceneMsg, TOPIC_SCENE, self._on_scene, STATE_QOS)
        self.create_subscription(String, TOPIC_FEEDBACK, self._on_feedback, FEEDBACK_QOS)
        if self.params['warm_up']:
            self._warm_up()
        self.get_logger().info('semantic gate ready')

    def _warm_up(self) -> None:
        try:
            self.gate.warm_up()
        except Exception as exc:  # noqa: BLE001 - warm-up is an optimisation only
            self.get_logger().warning(f'warm-up skipped: {exc}')

    def _on_preference(self, msg: PreferenceMsg) -> None:
        with self._lock:
            if self.preference is None or msg.revision > self.preference.revision:
                self.preference = preference_from_msg(msg)

    def _on_scene(self, msg: SceneMsg) -> None:
        with self._lock:
            self.receptacles = list(msg.receptacles)

    def _on_feedback(self, msg: String) -> None:
        with self._lock:
            current = self.preference or Preference(text='', revision=0, history=[])
            receptacles = list(self.receptacles)
        result = self.gate.decide(msg.data, current, receptacles)
        revision = 0
        if result.decision == 'new':
            if self.preference is None:
                nxt = Preference(text=result.text, revision=1, source='feedback',
                                 history=[result.text])
            else:
                nxt = current.with_update(result.text)
            nxt.rules = effective_rules(nxt.history, receptacles)
            with self._lock:
                self.preference = nxt
            revision = nxt.revision
            self._preference_pub.publish(preference_to_msg(nxt))
        decision = gate_decision_msg(result, revision)
        decision.header.stamp = self.get_clock().now().to_msg()
        self._decision_pub.publish(decision)
        detail = f' -> preference revision {revision}' if revision else ''
        matched = f', matched {result.matched!r}' if result.matched else ''
        self.get_logger().info(f'{result.decision} ({result.reason}, similarity '
                               f'{result.similarity:.2f}{matched}){detail}: '
                               f'{result.text[:80]!r}')


def main(args=None) -> None:
    """Run the semantic gate node until Ctrl-C."""
    run_node(SemanticGateNode, args, NODE_NAME,
             'gate /user_feedback into /gate_decision and /preference', PARAMS)


if __name__ == '__main__':
    main()
