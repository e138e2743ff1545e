"""Small fakes for the node tests: a keyword planner, a gate, a summary (no models)."""

from __future__ import annotations

from dataclasses import dataclass, field
import threading
from typing import Dict, List, Optional

from planner_pkg.core.types import Placement, Plan, Preference, Scene


def rules_of(preference: Preference) -> Dict[str, str]:
    """Parse 'keyword -> receptacle, ...' clauses of every history text; newest wins."""
    rules: Dict[str, str] = {}
    for text in preference.history or [preference.text]:
        for clause in text.split(','):
            if '->' in clause:
                key, receptacle = (p.strip() for p in clause.split('->', 1))
                rules[key] = receptacle
    return rules


class KeywordPlanner:
    """Send each object to the receptacle of the first keyword it contains."""

    name = 'fake'
    strategy = 'keyword'

    def __init__(self, delay: float = 0.0) -> None:
        self.delay = delay
        self.calls: List[tuple] = []

    def choose(self, obj: str, rules: Dict[str, str], receptacles) -> str:
        for key, receptacle in rules.items():
            if key in obj:
                return receptacle
        return receptacles[0]

    def plan(self, scene: Scene, preference: Preference, placed=None, cancel=None) -> Plan:
        self.calls.append((scene.objects, preference.revision, dict(placed or {})))
        if self.delay and (cancel or threading.Event()).wait(self.delay):
            raise RuntimeError('cancelled')
        rules = rules_of(preference)
        steps = [Placement(o, self.choose(o, rules, scene.receptacles)) for o in scene.objects]
        for obj, where in (placed or {}).items():
            want = self.choose(obj, rules, scene.receptacles)
            if want != where:
                steps.append(Placement(obj, want))
        return Plan(steps=steps, strategy=self.strategy, backend=self.name)


@dataclass
class FakeResult:
    decision: str
    reason: str
    similarity: float = 0.0
    matched: str = ''
    text: str = ''
    flags: List[str] = field(default_factory=list)


class FakeGate:
    """New unless the cleaned text was accepted before; empty text is rejected."""

    def warm_up(self) -> None:
        """Load nothing: the fake has no model."""

    def prepare_scene(self, objects, receptacles) -> None:
        """Prepare nothing: the fake reads names as they come."""

    def decide(self, text: str, preference: Preference, receptacles=()) -> FakeResult:
        clean = text.strip()
        if not clean:
            return FakeResult('rejected', 'empty', text=clean)
        if 'knife' in clean:
            return FakeResult('rejected', 'unsafe', text=clean)
        for earlier in preference.history:
            if rules_of(Preference(earlier, history=[earlier])) == rules_of(
                    Preference(clean, history=[clean])):
                return FakeResult('rephrase', 'same_assignments', 1.0, earlier, clean)
        return FakeResult('new', 'new_assignment', 0.3, '', clean)


class HeldGate(FakeGate):
    """A fake gate whose model load lasts until the test releases it."""

    def __init__(self) -> None:
        self.loaded = threading.Event()

    def warm_up(self) -> None:
        self.loaded.wait(30)


def fake_summarize(examples, receptacles) -> str:
    """Summarise examples as 'object -> receptacle' clauses."""
    return ', '.join(f'{p.object_name} -> {p.receptacle}' for p in examples)


def placements(d: Dict[str, Optional[str]]) -> Dict[str, Optional[str]]:
    return dict(d)
