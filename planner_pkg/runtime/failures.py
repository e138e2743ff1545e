"""What the replanner remembers of steps the arm gave up on (no ROS).

A step reported final and failed (`/action_done`, after the executor's retries) is not simply
left behind:
- `receptacle_full`: that receptacle is avoided for that object while it stays full, i.e.
  until fewer objects rest in it than when it was found full;
- `grasp_failed`, `unreachable`, `dropped`, `unknown_object`: the object needs a person; plans
  leave it out, and /planner_status lists it, until it is seen somewhere else;
- any other reason (e.g. `unknown_receptacle`, an arm's own): the pair is avoided, as a full
  receptacle is.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Dict, List, Mapping, Optional, Tuple

from planner_pkg.runtime.arm import NEEDS_HELP_REASONS


@dataclass
class _Avoided:
    reason: str
    count: int          # objects in the receptacle when it was found full
    full: bool


class FailureMemory:
    """Objects that need help and (object, receptacle) pairs to avoid, kept while they hold."""

    def __init__(self) -> None:
        self._help: Dict[str, Tuple[str, Optional[str]]] = {}   # object -> (reason, where)
        self._avoid: Dict[Tuple[str, str], _Avoided] = {}

    def record(self, object_name: str, receptacle: str, reason: str,
               placements: Mapping[str, Optional[str]]) -> str:
        """Remember a final failure; return what is done about it (one line)."""
        if reason in NEEDS_HELP_REASONS:
            self._help[object_name] = (reason, placements.get(object_name) or None)
            return f'{object_name} needs help ({reason}): left out of plans until it moves'
        count = sum(1 for o, r in placements.items() if r == receptacle and o != object_name)
        self._avoid[(object_name, receptacle)] = _Avoided(reason, count,
                                                         reason == 'receptacle_full')
        return f'{receptacle} avoided for {object_name} ({reason})'

    def refresh(self, placements: Mapping[str, Optional[str]]) -> List[str]:
        """Forget what no longer holds in this world state; return one line per change."""
        changes = []
        for obj, (_reason, where) in list(self._help.items()):
            if obj in placements and (placements[obj] or None) != where:
                del self._help[obj]
                changes.append(f'{obj} moved: planned again')
        for (obj, rec), entry in list(self._avoid.items()):
            inside = sum(1 for o, r in placements.items() if r == rec and o != obj)
            if entry.full and inside < entry.count:
                del self._avoid[(obj, rec)]
                changes.append(f'{rec} has room again for {obj}')
        return changes

    def blocked(self) -> List[str]:
        """Return the objects that need help (plans leave them out)."""
        return list(self._help)

    def needs_help(self) -> List[str]:
        """Return 'object: reason' for every object that needs help."""
        return [f'{obj}: {reason}' for obj, (reason, _where) in self._help.items()]

    def avoid(self) -> List[Tuple[str, str]]:
        """Return the (object, receptacle) pairs plans must not use."""
        return list(self._avoid)

    def notes(self) -> List[Tuple[str, str]]:
        """Return (kind, detail) lines for a plan's diagnostics."""
        lines = [('needs_help', f'{obj} left out: {reason}; a person must help')
                 for obj, (reason, _w) in self._help.items()]
        lines += [('avoided', f'{obj} not to {rec}: {entry.reason}')
                  for (obj, rec), entry in self._avoid.items()]
        return lines
