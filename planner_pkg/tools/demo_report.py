"""The demo's report: the run folder's summaries, and why objects are not where plans wanted."""

from __future__ import annotations

from dataclasses import dataclass, field
import json
import os
import threading
import time
from typing import Any, Dict, Iterable, List, Optional, Sequence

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


def stamp_seconds(msg: Any) -> float:
    """Return a message's header stamp in seconds."""
    return msg.header.stamp.sec + msg.header.stamp.nanosec * 1e-9


def plan_carried_out(plans: Sequence, done: Sequence, scene: Any = None) -> bool:
    """Return True when every step of the newest plan has a final /action_done.

    `plans` and `done` are /plan and /action_done messages in arrival order. With `scene`
    (the newest /scene) it must also be stamped no earlier than the last step, so the world
    it describes includes that step (the executor publishes /scene right after /action_done).
    """
    if not plans:
        return False
    plan = plans[-1]
    finals = {d.step_index for d in done if d.plan_revision == plan.revision and d.final}
    if not finals.issuperset(range(len(steps_of(plan)))):
        return False
    moved = [d for d in done if d.reason != 'already_in_place']
    if not moved:
        return True
    return scene is not None and stamp_seconds(scene) >= stamp_seconds(moved[-1])


def scene_placements(scene: Any) -> Dict[str, Optional[str]]:
    """Return object -> receptacle it rests in (None on the table) from a /scene message."""
    where = dict(zip(scene.objects, scene.object_locations))
    return {name: where.get(name) or None for name in scene.objects}


@dataclass
class Timeline:
    """Events with their time since the start, printed as they happen."""

    started: float = field(default_factory=time.monotonic)
    events: List[Dict[str, Any]] = field(default_factory=list)
    echo: bool = True
    lock: threading.Lock = field(default_factory=threading.Lock)

    def add(self, kind: str, lines: List[str], **data: Any) -> None:
        """Record one event and print its lines."""
        t = time.monotonic() - self.started
        with self.lock:
            self.events.append({'t': round(t, 3), 'kind': kind, **data})
            if self.echo:
                head, *rest = lines
                print(f'[{t:6.1f} s] {head}', flush=True)
                for line in rest:
                    print(f'{"":11}{line}', flush=True)
