"""The demo's report: the run folder's summaries, and why objects are not where plans wanted."""

from __future__ import annotations

import json
import os
from typing import Any, Dict, Iterable, Optional

from planner_pkg.nodes.conversions import steps_of
from planner_pkg.runtime.plan_diff import acceptable, unsatisfied


def failure_notes(done: Iterable, needs_help: Iterable[str] = ()) -> Dict[str, str]:
    """Return object -> why it is not where a plan sent it (its last step's final failure).

    `done` are /action_done messages in arrival order; a later success clears a failure.
    `needs_help` ('object: reason' lines of /planner_status) marks the object as needing a
    person.
    """
    notes: Dict[str, str] = {}
    for msg in done:
        if msg.success:
            notes.pop(msg.object_name, None)
        elif getattr(msg, 'final', True):
            tries = int(getattr(msg, 'attempt', 0) or 1)
            notes[msg.object_name] = (f'{msg.receptacle}: {msg.reason} after {tries} '
                                      f'{"try" if tries == 1 else "tries"}')
    for line in needs_help:
        obj, _, reason = line.partition(': ')
        notes[obj] = f'{notes.get(obj, reason)}; needs help'
    return notes


def explain(obj: str, where: Optional[str], wanted: Optional[str],
            notes: Dict[str, str]) -> str:
    """Return the console mark for one object of the final state ('' when it is fine)."""
    why = notes.get(obj)
    if wanted is None:
        return f'   (a step failed: {why})' if why else ''
    return f'   <- wanted {wanted}' + (f' ({why})' if why else '')


def write_run(folder: str, timeline: Any, checks: Dict[str, Any],
              final: Dict[str, Optional[str]], expected: Dict[str, str],
              last_plan: Optional[Any], wall: float, why: Dict[str, str]) -> bool:
    """Write timeline.json, summary.json and summary.md; return True when all is well."""
    planned = dict(steps_of(last_plan)) if last_plan is not None else {}
    wrong = unsatisfied(final, expected)
    rows = []
    for obj in sorted(final):
        want = expected.get(obj)
        rows.append({'object': obj, 'final': final[obj], 'expected': want, 'why': why.get(obj),
                     'ok': want is None or final[obj] in acceptable(want)})
    ok = not wrong and all(v for k, v in checks.items() if isinstance(v, bool))
    summary = {'ok': ok, 'checks': checks, 'wall_time_s': round(wall, 2),
               'objects': rows, 'wrong': [list(w) for w in wrong],
               'final_plan_revision': last_plan.revision if last_plan is not None else None,
               'final_preference': last_plan.preference if last_plan is not None else '',
               'final_plan_destinations': planned}
    with open(os.path.join(folder, 'timeline.json'), 'w', encoding='utf-8') as out:
        json.dump(timeline.events, out, indent=2)
    with open(os.path.join(folder, 'summary.json'), 'w', encoding='utf-8') as out:
        json.dump(summary, out, indent=2)
    lines = ['# Demo run', '', f'Result: **{"PASS" if ok else "FAIL"}** '
             f'({wall:.1f} s wall)', '', f'Final preference: {summary["final_preference"]}',
             '', '| object | ended in | final preference wants | ok | failed step |',
             '|---|---|---|---|---|']
    for row in rows:
        wants = ' or '.join(acceptable(row['expected'])) if row['expected'] else '(any)'
        lines.append(f'| {row["object"]} | {row["final"] or "(table)"} | {wants} | '
                     f'{"yes" if row["ok"] else "NO"} | {row["why"] or ""} |')
    lines += ['', '| check | value |', '|---|---|']
    lines += [f'| {k} | {v} |' for k, v in checks.items()]
    with open(os.path.join(folder, 'summary.md'), 'w', encoding='utf-8') as out:
        out.write('\n'.join(lines) + '\n')
    return ok
