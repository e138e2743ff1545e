"""The web console's panels as markdown, rendered from a `ConsoleModel` (no ROS, no viser)."""

from __future__ import annotations

from collections import Counter
from typing import List

from planner_pkg.runtime.console_model import (
    MARKS,
    SUPERSEDED,
    TIMELINE_ROWS,
    ConsoleModel,
    Request,
    shown,
)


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
            lines += ['', f'Changes of revision {revision} '
                      + model.diff_lines(revision)[0]]
            lines += [f'- {line}' for line in model.diff_lines(revision)[1:]]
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
        return '\n'.join(lines)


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
        if request.error:
            lines.append(f'**Not answered:** {shown(request.error, 300)}')
        elif request.verdict is None:
            lines.append('Waiting for the gate…')
        else:
            lines += _verdict_lines(model, request)
        return '\n'.join(lines)
