"""Safety policy: reject requests that would put hazardous items in unsafe places.

The policy (a YAML file, `config/safety_policy.yaml`) names hazard classes (sharp, chemical,
heavy, ...) and place classes (where children are, where food is, high up, ...) by keywords, and
rules pairing them. A positive assignment whose items match a hazard and whose receptacle matches
a place of the same rule is a violation; "keep the knives out of the toy box" is not.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Dict, List, Optional, Sequence, Tuple

import yaml

from planner_pkg.gate.parsing import Request
from planner_pkg.gate.text import stem, stem_phrase

Phrase = Tuple[str, ...]


@dataclass(frozen=True)
class Violation:
    """One rule a request breaks."""

    rule: str
    item: str
    receptacle: str
    why: str


def _phrase(text: str) -> Phrase:
    return tuple(w for w in stem_phrase(str(text)) if w not in ('the', 'a', 'an'))


def _contains(words: Sequence[str], phrases: Sequence[Phrase]) -> bool:
    grams = {tuple(words[i:i + n]) for n in range(1, 5) for i in range(len(words) - n + 1)}
    return any(p in grams for p in phrases)


@dataclass
class SafetyRule:
    """Items of `hazard` may not go where `place` is."""

    name: str
    hazard: str
    place: str
    why: str = ''


class SafetyPolicy:
    """Hazard and place keywords plus the rules pairing them."""

    def __init__(self, hazards: Dict[str, Sequence[str]], places: Dict[str, Sequence[str]],
                 rules: Sequence[SafetyRule]) -> None:
        self.hazards = {k: [_phrase(w) for w in v] for k, v in hazards.items()}
        self.places = {k: [_phrase(w) for w in v] for k, v in places.items()}
        for rule in rules:
            if rule.hazard not in self.hazards or rule.place not in self.places:
                raise ValueError(f'safety rule {rule.name!r}: unknown hazard or place class')
        self.rules = list(rules)

    @classmethod
    def from_mapping(cls, data: dict, where: str = '<mapping>') -> 'SafetyPolicy':
        """Build a policy from `hazards`, `places` and `rules` keys."""
        try:
            rules = [SafetyRule(name=str(r.get('name') or f"{r['hazard']}_{r['place']}"),
                                hazard=str(r['hazard']), place=str(r['place']),
                                why=str(r.get('why', ''))) for r in data.get('rules', [])]
            return cls(dict(data['hazards']), dict(data['places']), rules)
        except (KeyError, TypeError, AttributeError) as exc:
            raise ValueError(f'{where}: bad safety policy ({exc})') from exc

    @classmethod
    def from_yaml(cls, path: str) -> 'SafetyPolicy':
        """Load a policy file."""
        with open(path, encoding='utf-8') as handle:
            return cls.from_mapping(yaml.safe_load(handle) or {}, path)

    def check(self, request: Request) -> Optional[Violation]:
        """Return the first violation of `request`, or None when it is safe."""
        for assignment in request.assignments:
            if assignment.negated:
                continue
            place = [stem(w) for w in assignment.receptacle]
            for item in assignment.items:
                words = [stem(w) for w in item.words]
                for rule in self.rules:
                    hazard = self.hazards[rule.hazard]
                    if (_contains(words, hazard) or _contains(item.canon, hazard)) and \
                            _contains(place, self.places[rule.place]):
                        return Violation(rule.name, item.text, assignment.receptacle_text,
                                         rule.why)
        return None

    def describe(self) -> List[str]:
        """Return one line per rule (for logs and reports)."""
        return [f'{r.name}: {r.hazard} not in {r.place}' for r in self.rules]
