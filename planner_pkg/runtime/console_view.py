"""The web console's panels as markdown, rendered from a `ConsoleModel` (no ROS, no viser)."""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass, field
from typing import Dict, List, Tuple

from planner_pkg.core.types import PreferenceRule
from planner_pkg.runtime.console_model import (
    MARKS,
    SUPERSEDED,
    TIMELINE_ROWS,
    ConsoleModel,
    Request,
    escape,
    shown,
)

# How the scene panel names the marker namespaces of docs/INTERFACES.md ("World state").
NAMESPACES = (('receptacles', 'receptacles'), ('objects', 'objects'), ('plan', 'plan arrows'))


@dataclass(frozen=True)
class SceneInfo:
    """What the page's 3D scene holds: the robot, the joints received, the markers drawn."""

    robot: str = 'waiting for robot_description'
    joint_messages: int = 0
    joint_travel: float = 0.0          # largest distance (rad or m) of a joint from its first
    markers: Dict[str, int] = field(default_factory=dict)   # namespace -> markers drawn
    labels: Tuple[str, ...] = ()


def scene_markdown(scene: SceneInfo) -> str:
    """Return the scene panel: how the robot is drawn, its joints, the markers and labels."""
    robot = scene.robot
    if not robot.startswith('waiting'):
        robot = f'drawn from robot_description ({robot})'
    lines = [f'**Robot**: {robot}']
    if scene.joint_messages:
        lines.append(f'joint_states: {scene.joint_messages} received, the joints moved up to '
                     f'{scene.joint_travel:.2f} from the first')
    else:
        lines.append('*joint_states: none yet.*')
    if not scene.markers:
        lines.append('*Markers: none yet (scene_markers).*')
        return '\n\n'.join(lines)
    known = [f'{scene.markers.get(ns, 0)} {name}' for ns, name in NAMESPACES]
    others = [f'{n} {ns}' for ns, n in sorted(scene.markers.items())
              if ns not in dict(NAMESPACES) and ns != 'labels']
    lines.append('Markers drawn: ' + ', '.join(known + others))
    lines.append('Labels: ' + (', '.join(shown(t) for t in sorted(scene.labels)) or 'none'))
    return '\n\n'.join(lines)


def plan_markdown(model: ConsoleModel) -> str:
    """Return the plan panel: the newest plan's steps with their states, then the diff."""
    with model.lock:
        revision = model.newest_revision()
        if not revision:
            return '*No plan yet: waiting for /plan.*'
        plan = model.plans[revision]
        states = model.step_states(plan)
        counts = Counter(states)
        tally = ', '.join(f'{n} {state}' for state, n in counts.items()) or 'no steps'
        lines = [f'**Plan revision {plan.revision}** (preference revision '
                 f'{plan.preference_revision}, {plan.backend}/{plan.strategy}): {tally}', '']
        lines += [f'- {MARKS[state]} {i}. {shown(obj)} → {shown(receptacle)}: {state}'
                  for i, ((obj, receptacle), state) in enumerate(zip(plan.steps, states))]
        lines += [f'- repair: {shown(d)}' for d in plan.diagnostics]
        before = model.previous_plan(revision)
        if before is not None:
            old = [step for step, state in zip(before.steps, model.step_states(before))
                   if state == SUPERSEDED]
            if old:
                lines += ['', f'Superseded steps of revision {before.revision}: '
                          + ', '.join(f'{shown(o)} → {shown(r)}' for o, r in old)]
            head, *changes = model.diff_lines(revision)
            lines += ['', f'Changes of revision {revision} {head}']
            lines += [f'- {line}' for line in changes]
        return '\n'.join(lines)


def preference_markdown(model: ConsoleModel) -> str:
    """Return the preference panel: the original summary and the accepted updates."""
    with model.lock:
        pref = model.preference
        if pref is None:
            return '*No preference yet: waiting for /preference.*'
        history = list(pref.history) or [pref.text]
        lines = [f'**Preference revision {pref.revision}** ({pref.source})', '',
                 f'Original summary: "{shown(history[0], 400)}"']
        if len(history) > 1:
            lines += ['', 'Accepted updates (the newest wins where they conflict):']
            lines += [f'{i}. "{shown(text, 400)}"' for i, text in enumerate(history[1:], 1)]
        else:
            lines += ['', 'No accepted updates yet.']
        if pref.rules:
            lines += ['', 'Understood (the rules in force):']
            lines += [f'- {escape(rule_line(rule))}' for rule in pref.rules]
        return '\n'.join(lines)


def rule_line(rule: PreferenceRule) -> str:
    """Return one rule as a person reads it: "toys -> shelf (from revision 1)"."""
    items = ' and '.join(rule.items) or rule.category
    if rule.scope == 'swap':
        pair = ' and '.join(rule.receptacles) or items
        what = f'swap {pair}'
    else:
        scope = {'else': 'everything else', 'other': f'other {items}',
                 'non': f'anything but {items}'}.get(rule.scope, items)
        place = rule.receptacle or f'where the {rule.like} go'
        relation = '' if rule.relation == 'at' else f'{rule.relation} '
        what = f'{scope} {"not " if rule.negated else ""}-> {relation}{place}'
    return f'{what} (from revision {rule.revision})'


def status_markdown(model: ConsoleModel) -> str:
    """Return the status line of the replanner."""
    with model.lock:
        status = model.status
        if status is None:
            return '*Planner status: waiting for /planner_status.*'
        line = f'**Planner: {status.state}** (plan revision {status.revision})'
        if status.detail:
            line += f': {shown(status.detail)}'
        if status.needs_help:
            line += '\n\nNeeds help: ' + ', '.join(shown(x) for x in status.needs_help)
        return line


def timeline_markdown(model: ConsoleModel) -> str:
    """Return the timeline, newest first: requests, verdicts, plans, failures, status."""
    with model.lock:
        rows = model.events[-TIMELINE_ROWS:]
        if not rows:
            return '*Nothing yet.*'
        return '\n'.join(f'- {e.t:6.1f} s: {e.text}' for e in reversed(rows))


def _verdict_lines(model: ConsoleModel, request: Request) -> List[str]:
    verdict = request.verdict
    assert verdict is not None
    lines = [f'**Verdict: {verdict.decision}** ({shown(verdict.reason, 300)})'
             + (f', request id {verdict.request_id}' if verdict.request_id else '')
             + (f', similarity {verdict.similarity:.2f}' if verdict.similarity else '')]
    if verdict.matched:
        lines.append(f'Matched: "{shown(verdict.matched)}"')
    if verdict.decision == 'new':
        if verdict.plan_revision:
            lines.append(f'**New plan revision {verdict.plan_revision}** '
                         + model.diff_lines(verdict.plan_revision)[0])
            lines += [f'- {line}' for line in model.diff_lines(verdict.plan_revision)[1:]]
        elif verdict.plan_state:
            lines.append(f'No new plan: {verdict.plan_state}'
                         + (f' ({shown(verdict.plan_detail)})' if verdict.plan_detail else ''))
        else:
            lines.append('The replanner is planning (see the plan panel).')
    elif verdict.decision == 'rephrase':
        lines.append(f'No new plan revision (still revision {model.newest_revision()}): '
                     'nothing the robot does changes.')
    else:
        lines.append('Nothing changed; your text is still in the box.')
    return lines


def answer_markdown(model: ConsoleModel) -> str:
    """Return the answer to the newest request sent from this console."""
    with model.lock:
        if not model.requests:
            return '*Type a request and press Send.*'
        request = model.requests[-1]
        lines = [f'**Request #{request.ticket}**: "{shown(request.text)}"', '']
        if request.route == 'user_feedback':
            lines += ['The submit_request service is not available: sent on user_feedback '
                      '(the verdict comes from gate_decision).', '']
        elif request.route == 'held':
            lines += ['No gate is running yet: the request is held and sent when one starts.',
                      '']
        if request.error:
            lines.append(f'**Not answered:** {shown(request.error, 300)}')
        elif request.verdict is None:
            lines.append('Waiting for the gate…')
        else:
            lines += _verdict_lines(model, request)
        return '\n'.join(lines)
