"""Domain types shared by the planning core, the gate, the simulator bridge and the nodes.

Everything here is plain Python (no rclpy): nodes convert messages to and from these types.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Dict, List, Optional, Sequence, Tuple


@dataclass(frozen=True)
class Placement:
    """One `pick_and_place(object_name, receptacle)` step or example."""

    object_name: str
    receptacle: str

    def as_call(self) -> str:
        """Return the step in the prompt's function-call syntax."""
        return f'pick_and_place("{self.object_name}", "{self.receptacle}")'


@dataclass(frozen=True)
class Scene:
    """What the robot sees: objects to tidy and the receptacles it may use.

    `avoid` holds (object, receptacle) pairs the plan must not use, e.g. a receptacle the arm
    found full for that object; a planner picks the object's next best receptacle instead.
    """

    objects: Tuple[str, ...]
    receptacles: Tuple[str, ...]
    avoid: Tuple[Tuple[str, str], ...] = ()

    @classmethod
    def of(cls, objects: Sequence[str], receptacles: Sequence[str],
           avoid: Sequence[Tuple[str, str]] = ()) -> 'Scene':
        """Build a scene from any two sequences of names (and pairs to avoid)."""
        return cls(tuple(objects), tuple(receptacles), tuple((o, r) for o, r in avoid))

    def allowed(self, object_name: str) -> Tuple[str, ...]:
        """Return the receptacles `object_name` may go to (all of them if every one is avoided)."""
        banned = {r for o, r in self.avoid if o == object_name}
        return tuple(r for r in self.receptacles if r not in banned) or self.receptacles


@dataclass
class Scenario:
    """One benchmark entry (TidyBot format), optionally with a mid-task update (dynamic format)."""

    index: int
    room: str
    receptacles: List[str]
    seen_placements: List[Placement]
    unseen_objects: List[str]
    unseen_placements: List[Placement]
    annotator_notes: str
    tags: List[str] = field(default_factory=list)
    kind: Optional[str] = None
    updated_annotator_notes: Optional[str] = None
    updated_placements: List[Placement] = field(default_factory=list)
    source_index: Optional[int] = None
    note: Optional[str] = None

    @property
    def seen_objects(self) -> List[str]:
        """Return the objects of the example placements, in order."""
        return [p.object_name for p in self.seen_placements]

    @property
    def is_dynamic(self) -> bool:
        """Return True when the scenario carries a mid-task update."""
        return self.updated_annotator_notes is not None

    def unseen_scene(self) -> Scene:
        """Return the scene of the unseen objects (what the planner must place)."""
        return Scene.of(self.unseen_objects, self.receptacles)


@dataclass(frozen=True)
class SentencePair:
    """A gate test case: `same` is True when `b` only rephrases `a`.

    `kind` names what changed between the two texts (synonym, negation, ...); `style` names how
    they are worded (written, terse, chatty, ...), so accuracy can be read along both axes.
    """

    a: str
    b: str
    same: bool
    kind: str = ''
    receptacles: Tuple[str, ...] = ()
    style: str = ''


@dataclass(frozen=True)
class PreferenceRule:
    """One rule of a preference: where a group of objects goes, or must not go.

    `revision` is the preference revision whose text stated it (0: the summary), `text` that
    accepted text as the user gave it, `span` the words the rule was read from (after the
    speech and chat front end). `scope` says which objects it covers: 'plain' (those `items`
    name), 'other' ("other toys": those no more specific rule takes), 'else' ("everything
    else"), 'non' ("anything that isn't a toy") or 'swap' (two groups change places: the
    groups of the two `receptacles`, or the two object groups in `items`). `like` stands for
    the receptacle when the text only refers to one ("where the plates go"). `in_force` is
    False once later rules have overridden it whole.
    """

    revision: int
    text: str
    span: str
    items: Tuple[str, ...]
    receptacle: str
    relation: str = 'at'  # 'at' (in/on/at), 'under', 'near', 'behind', 'front', 'above'
    negated: bool = False
    scope: str = 'plain'
    category: str = ''
    examples: Tuple[str, ...] = ()
    like: str = ''
    in_force: bool = True
    receptacles: Tuple[str, ...] = ()


@dataclass
class Preference:
    """The user's current preference: merged text plus the accepted texts, oldest first.

    `rules` are the effective rules read from the history (later requests override earlier
    ones), filled by the semantic gate; empty where nobody has read them (the summary alone).
    """

    text: str
    revision: int = 0
    source: str = 'summary'  # 'summary' or 'feedback'
    history: List[str] = field(default_factory=list)
    examples: List[Placement] = field(default_factory=list)
    rules: List[PreferenceRule] = field(default_factory=list)

    @property
    def original(self) -> str:
        """Return the first accepted text (the summary), or the text itself."""
        return self.history[0] if self.history else self.text

    @property
    def updates(self) -> List[str]:
        """Return the accepted requests after the original, oldest first."""
        return self.history[1:]

    def with_update(self, request: str) -> 'Preference':
        """Return the next revision: `request` appended to the history, the old rules kept."""
        history = list(self.history) if self.history else [self.text]
        history.append(request)
        return Preference(text=merge_texts(history), revision=self.revision + 1,
                          source='feedback', history=history, examples=list(self.examples))


UPDATE_SEPARATOR = ' Then the user said: '


def merge_texts(history: Sequence[str]) -> str:
    """Join accepted preference texts into one readable merged preference, oldest first.

    Later requests win where they conflict; earlier ones hold where later ones are silent.
    """
    texts = [t.strip() for t in history if t and t.strip()]
    return UPDATE_SEPARATOR.join(texts)


@dataclass
class Repair:
    """One repair the output handling made to a raw LLM plan."""

    kind: str  # e.g. 'grounded', 'dropped_unknown', 'dropped_duplicate', 'reasked', 'filled'
    detail: str


@dataclass
class PlanDiagnostics:
    """What happened while producing a plan: raw output, repairs, timings."""

    raw_outputs: List[str] = field(default_factory=list)
    repairs: List[Repair] = field(default_factory=list)
    llm_calls: int = 0
    seconds: float = 0.0

    def add(self, kind: str, detail: str) -> None:
        """Record one repair."""
        self.repairs.append(Repair(kind, detail))


@dataclass
class Plan:
    """An ordered list of placements for one preference revision."""

    steps: List[Placement]
    revision: int = 0
    preference_revision: int = 0
    preference: str = ''
    strategy: str = ''
    backend: str = ''
    diagnostics: PlanDiagnostics = field(default_factory=PlanDiagnostics)

    def as_dict(self) -> Dict[str, str]:
        """Return object name -> receptacle."""
        return {s.object_name: s.receptacle for s in self.steps}
