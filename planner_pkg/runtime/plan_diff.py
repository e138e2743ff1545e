"""Plan diffing and formatting for the nodes and the command-line tools (no rclpy)."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Dict, List, Mapping, Optional, Sequence, Tuple

Step = Tuple[str, str]


@dataclass
class PlanDiff:
    """How a new plan's destinations differ from the previous plan's."""

    added: List[Step] = field(default_factory=list)
    changed: List[Tuple[str, str, str]] = field(default_factory=list)  # object, old, new
    removed: List[Step] = field(default_factory=list)
    unchanged: List[Step] = field(default_factory=list)

    @property
    def empty(self) -> bool:
        """Return True when no destination changed."""
        return not (self.added or self.changed or self.removed)


def destinations(steps: Sequence[Step]) -> Dict[str, str]:
    """Return object -> final receptacle of a step list (a later step wins)."""
    out: Dict[str, str] = {}
    for obj, receptacle in steps:
        out[obj] = receptacle
    return out


def diff_plans(old: Optional[Sequence[Step]], new: Sequence[Step]) -> PlanDiff:
    """Compare two step lists by destination; `old` None means there was no plan before."""
    before = destinations(old or [])
    after = destinations(new)
    diff = PlanDiff()
    for obj, receptacle in after.items():
        if obj not in before:
            diff.added.append((obj, receptacle))
        elif before[obj] != receptacle:
            diff.changed.append((obj, before[obj], receptacle))
        else:
            diff.unchanged.append((obj, receptacle))
    diff.removed = [(obj, r) for obj, r in before.items() if obj not in after]
    return diff


def format_diff(diff: PlanDiff, indent: str = '  ') -> List[str]:
    """Return readable lines: `~` changed, `+` added, `=` no longer in the plan.

    After a replan most objects are already put away and drop out of the new plan; they are
    named on one line instead of one line each.
    """
    lines = [f'{indent}~ {obj}: {old} -> {new}' for obj, old, new in diff.changed]
    lines += [f'{indent}+ {obj} -> {r}' for obj, r in diff.added]
    if diff.removed:
        lines.append(f'{indent}= no longer in the plan (done, or staying where they are): '
                     + ', '.join(obj for obj, _ in diff.removed))
    if not lines:
        lines.append(f'{indent}(no destination changed)')
    return lines


def format_steps(steps: Sequence[Step], indent: str = '  ') -> List[str]:
    """Return one numbered line per step."""
    return [f'{indent}{i}. {obj} -> {r}' for i, (obj, r) in enumerate(steps)]


def acceptable(want: object) -> List[str]:
    """Return the receptacles an expectation accepts (a name, or a list of names)."""
    return [str(w) for w in want] if isinstance(want, (list, tuple)) else [str(want)]


def unsatisfied(final: Mapping[str, Optional[str]],
                expected: Mapping[str, object]) -> List[Tuple[str, object, Optional[str]]]:
    """Return (object, expected, actual) for every object not where `expected` wants it.

    An expected value is a receptacle name or a list of acceptable names.
    """
    return [(obj, want, final.get(obj)) for obj, want in expected.items()
            if final.get(obj) not in acceptable(want)]


def reworded(summary: str) -> str:
    """Restate a 'Put A in X, B on Y, and C in Z.' preference as a question, clauses reversed.

    The meaning is unchanged (same objects, same receptacles): only the order and the framing
    differ, which is what a rephrasing is. Text without a clause list comes back as a question.
    """
    import re

    body = summary.strip().rstrip('.!?').strip()
    body = re.sub(r'^(please\s+)?put\s+', '', body, flags=re.I)
    placing = re.compile(r'\b(in|on|into|onto|inside|at|under|beside|next to)\b', re.I)
    clauses = []
    for part in re.split(r',\s*(?:and\s+)?', body):
        # "A in X and B on Y" is two clauses; "balls and books on the shelf" is one.
        pieces = re.split(r'\s+and\s+', part)
        if len(pieces) > 1 and all(placing.search(p) for p in pieces):
            clauses += pieces
        else:
            clauses.append(part)
    clauses = [c.strip() for c in clauses if c.strip()]
    if len(clauses) > 1:
        clauses.reverse()
        body = ', '.join(clauses[:-1]) + ', and ' + clauses[-1]
    return f'Could you put {body}?'
