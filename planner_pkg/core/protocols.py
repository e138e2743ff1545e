"""The seams between the parts of the package, as typing protocols (no behaviour here).

Nodes take these in their constructors, so a test hands in a fake and a real robot hands in
its own implementation:
- `LLM`: a text generator (`planner_pkg.core.llm` builds the shipped ones);
- `Planner`: scene + preference -> plan (`planner_pkg.core.backends.make_planner`);
- `Gate`: one request -> new / rephrase / rejected (`planner_pkg.gate.SemanticGate`);
- `World`: the arm and what it acts on (`sim_bridge.World`, `sim_bridge.FakeWorld`).
"""

from __future__ import annotations

import threading
from typing import (
    Any,
    Dict,
    List,
    Mapping,
    Optional,
    Protocol,
    Sequence,
    runtime_checkable,
)

from planner_pkg.core.types import Plan, Preference, Scene

__all__ = ['Gate', 'GateVerdict', 'LLM', 'Planner', 'SkillOutcome', 'World']


@runtime_checkable
class LLM(Protocol):
    """Generate text for a prompt; `score` is optional (see `can_score`)."""

    name: str
    model: str

    def generate(self, prompt: str, stop: Optional[Sequence[str]] = None,
                 max_tokens: int = 256, temperature: float = 0.0) -> str:
        """Return the completion of `prompt` (without the prompt)."""
        ...


@runtime_checkable
class Planner(Protocol):
    """Plan every object of a scene under a preference.

    `scene.objects` are the objects still to decide; `placed` maps objects already put away
    to where they are, and the plan adds a move for each the preference sends elsewhere.
    The plan is complete and every name in it is a scene name. A set `cancel` event makes
    `plan` raise `planner_pkg.core.errors.PlanCancelled`; backend failures raise
    `planner_pkg.core.errors.LLMError` subclasses with one sentence.
    """

    name: str
    strategy: str

    def plan(self, scene: Scene, preference: Preference,
             placed: Optional[Mapping[str, str]] = None,
             cancel: Optional[threading.Event] = None) -> Plan:
        """Return the plan for `scene` under `preference`."""


class GateVerdict(Protocol):
    """A gate's answer (`planner_pkg.gate.GateResult` is the shipped one)."""

    decision: str      # 'new', 'rephrase' or 'rejected'
    reason: str        # e.g. 'new_assignment', 'same_assignments', 'empty', 'unsafe'
    similarity: float  # best cosine against the accepted texts
    matched: str       # the earlier text it matched ('' if none)
    text: str          # the cleaned text
    flags: List[str]   # e.g. ['instruction_like']


@runtime_checkable
class Gate(Protocol):
    """Decide whether a request is new, only a rephrasing, or rejected."""

    def decide(self, text: str, preference: Preference,
               receptacles: Sequence[str] = ()) -> GateVerdict:
        """Return the verdict on `text` against the accepted `preference`."""

    def warm_up(self) -> None:
        """Load models now rather than on the first request."""

    def prepare_scene(self, objects: Sequence[str], receptacles: Sequence[str]) -> None:
        """Get ready for requests about this scene (work done now, not per request)."""


class SkillOutcome(Protocol):
    """What one pick-and-place returned: never raised, always reported."""

    success: bool
    reason: str
    sim_time: float
    wall_time: float


@runtime_checkable
class World(Protocol):
    """An arm and the objects and receptacles it acts on.

    Failure reasons are `unknown_object`, `unknown_receptacle`, `unreachable`,
    `grasp_failed`, `dropped`, `receptacle_full` and `cancelled`. `pick_and_place` may take
    `on_phase` (called as each phase starts: approach, grasp, lift, carry, place, retreat) and
    `should_stop` (asked between phases) keywords; they are passed only when set.
    """

    object_names: List[str]
    receptacle_names: List[str]

    def pick_and_place(self, object_name: str, receptacle: str) -> SkillOutcome:
        """Move `object_name` into `receptacle`; report how it went."""

    def where(self, object_name: str) -> Optional[str]:
        """Return the receptacle `object_name` rests in, or None."""

    def placements(self) -> Dict[str, Optional[str]]:
        """Return object -> receptacle (None where it is not in one)."""

    def export_poses(self) -> Dict[str, Mapping[str, Any]]:
        """Return object -> pose, JSON-serialisable (what a restart gives `import_poses`)."""

    def import_poses(self, poses: Mapping[str, Mapping[str, Any]]) -> None:
        """Put objects at poses `export_poses` returned; raise ValueError on bad input."""

    def snapshot(self, path: str, view: str = 'front') -> str:
        """Write a PNG picture of the world; return its path."""

    def close(self) -> None:
        """Release the world's resources."""
