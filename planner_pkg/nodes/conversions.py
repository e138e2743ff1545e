"""Convert between planner_msgs messages and the planning core's dataclasses.

Nodes stay thin: they receive a message, convert it here, call the core, and convert back.
"""

from __future__ import annotations

from typing import Dict, List, Mapping, Optional, Sequence, Tuple

from planner_msgs.msg import ActionDone, GateDecision, PlacementStep, PlannerStatus
from planner_msgs.msg import Plan as PlanMsg
from planner_msgs.msg import Preference as PreferenceMsg
from planner_msgs.msg import PreferenceRule as PreferenceRuleMsg
from planner_msgs.msg import Scene as SceneMsg

from planner_pkg.core.types import Placement, Plan, Preference, PreferenceRule, Scene

__all__ = [
    'action_done_msg', 'gate_decision_msg', 'locations_from_msg', 'plan_from_msg',
    'plan_to_msg', 'preference_from_msg', 'preference_to_msg', 'scene_from_msg',
    'scene_to_msg', 'status_msg',
]


def scene_to_msg(objects: Sequence[str], receptacles: Sequence[str],
                 locations: Optional[Mapping[str, Optional[str]]] = None,
                 frame_id: str = 'sim') -> SceneMsg:
    """Build a /scene message; `locations` maps object -> receptacle it rests in (or None)."""
    msg = SceneMsg()
    msg.header.frame_id = frame_id
    msg.objects = list(objects)
    msg.receptacles = list(receptacles)
    locations = locations or {}
    msg.object_locations = [locations.get(name) or '' for name in objects]
    return msg


def scene_from_msg(msg: SceneMsg) -> Scene:
    """Return the core `Scene` of a /scene message (every object, every receptacle)."""
    return Scene.of(msg.objects, msg.receptacles)


def locations_from_msg(msg: SceneMsg) -> Dict[str, str]:
    """Return object -> receptacle for the objects of a /scene message that rest in one."""
    return {name: where for name, where in zip(msg.objects, msg.object_locations) if where}


def preference_to_msg(preference: Preference) -> PreferenceMsg:
    """Build a /preference message from a core `Preference`."""
    msg = PreferenceMsg()
    msg.revision = int(preference.revision)
    msg.text = preference.text
    msg.source = preference.source
    msg.history = list(preference.history) if preference.history else [preference.text]
    msg.example_objects = [p.object_name for p in preference.examples]
    msg.example_receptacles = [p.receptacle for p in preference.examples]
    msg.rules = [_rule_to_msg(rule) for rule in preference.rules]
    return msg


def _rule_to_msg(rule: PreferenceRule) -> PreferenceRuleMsg:
    msg = PreferenceRuleMsg()
    msg.revision = int(rule.revision)
    msg.text, msg.span = rule.text, rule.span
    msg.items = list(rule.items)
    msg.receptacle, msg.relation, msg.negated = rule.receptacle, rule.relation, rule.negated
    msg.scope, msg.category, msg.like = rule.scope, rule.category, rule.like
    msg.examples, msg.in_force = list(rule.examples), bool(rule.in_force)
    msg.receptacles = list(rule.receptacles)
    return msg


def preference_from_msg(msg: PreferenceMsg) -> Preference:
    """Return the core `Preference` of a /preference message."""
    examples = [Placement(o, r) for o, r in zip(msg.example_objects, msg.example_receptacles)]
    rules = [PreferenceRule(int(r.revision), r.text, r.span, tuple(r.items), r.receptacle,
                            r.relation or 'at', bool(r.negated), r.scope or 'plain',
                            r.category, tuple(r.examples), r.like, bool(r.in_force),
                            tuple(r.receptacles))
             for r in msg.rules]
    return Preference(text=msg.text, revision=int(msg.revision), source=msg.source or 'summary',
                      history=list(msg.history) or [msg.text], examples=examples, rules=rules)


def plan_to_msg(plan: Plan, diagnostics: Sequence[str] = ()) -> PlanMsg:
    """Build a /plan message from a core `Plan`; `diagnostics` defaults to its repairs."""
    msg = PlanMsg()
    msg.header.frame_id = 'sim'
    msg.revision = int(plan.revision)
    msg.preference_revision = int(plan.preference_revision)
    msg.preference = plan.preference
    msg.strategy = plan.strategy
    msg.backend = plan.backend
    msg.steps = [PlacementStep(object_name=s.object_name, receptacle=s.receptacle)
                 for s in plan.steps]
    if not diagnostics:
        diagnostics = [f'{r.kind}: {r.detail}' for r in plan.diagnostics.repairs]
    msg.diagnostics = list(diagnostics)
    return msg


def plan_from_msg(msg: PlanMsg) -> Plan:
    """Return the core `Plan` of a /plan message (diagnostics are not carried back)."""
    return Plan(steps=[Placement(s.object_name, s.receptacle) for s in msg.steps],
                revision=int(msg.revision), preference_revision=int(msg.preference_revision),
                preference=msg.preference, strategy=msg.strategy, backend=msg.backend)


def status_msg(state: str, revision: int, preference_revision: int,
               detail: str = '', needs_help: Sequence[str] = ()) -> PlannerStatus:
    """Build a /planner_status message (`needs_help`: 'object: reason' lines)."""
    msg = PlannerStatus()
    msg.needs_help = list(needs_help)
    msg.state = state
    msg.revision = int(revision)
    msg.preference_revision = int(preference_revision)
    msg.detail = detail
    return msg


def action_done_msg(plan_revision: int, step_index: int, step: Placement, success: bool,
                    reason: str = '', sim_time: float = 0.0,
                    wall_time: float = 0.0) -> ActionDone:
    """Build an /action_done message for one finished step."""
    msg = ActionDone()
    msg.header.frame_id = 'sim'
    msg.plan_revision = int(plan_revision)
    msg.step_index = int(step_index)
    msg.object_name = step.object_name
    msg.receptacle = step.receptacle
    msg.success = bool(success)
    msg.reason = reason
    msg.sim_time = float(sim_time)
    msg.wall_time = float(wall_time)
    return msg


# Gate refusals whose /gate_decision reason carries the gate's detail after the token (the
# language seen, the scene's receptacles, the safety rule broken).
EXPLAINED_REASONS = frozenset({'invalid_utf8', 'instruction_like', 'unsupported_language',
                               'unknown_receptacle', 'unsafe'})


def gate_decision_msg(result: object, preference_revision: int = 0) -> GateDecision:
    """Build a /gate_decision message from a gate `GateResult` (duck-typed)."""
    msg = GateDecision()
    msg.text = str(getattr(result, 'text', ''))
    msg.decision = str(getattr(result, 'decision', ''))
    msg.reason = str(getattr(result, 'reason', ''))
    detail = str(getattr(result, 'detail', '') or '')
    if msg.reason in EXPLAINED_REASONS and detail:
        msg.reason = f'{msg.reason}: {detail}'
    msg.similarity = float(getattr(result, 'similarity', 0.0) or 0.0)
    msg.matched = str(getattr(result, 'matched', '') or '')
    msg.preference_revision = int(preference_revision)
    msg.flags = [str(f) for f in (getattr(result, 'flags', None) or [])]
    return msg


def steps_of(msg: PlanMsg) -> List[Tuple[str, str]]:
    """Return the (object, receptacle) pairs of a /plan message, in order."""
    return [(s.object_name, s.receptacle) for s in msg.steps]
