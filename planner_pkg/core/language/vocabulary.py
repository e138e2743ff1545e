"""The offline planner's view of the lexicon (`planner_pkg.core.language.lexicon`), loaded once."""

from __future__ import annotations

from dataclasses import dataclass, field
import functools
from typing import Dict, FrozenSet, List, Tuple

from planner_pkg.core.language.lexicon import lexicon_data, receptacle_word_synonyms


@dataclass(frozen=True)
class AttributePole:
    """One side of an attribute axis: cue words and a description to embed."""

    axis: str
    name: str
    words: FrozenSet[str]
    text: str


@dataclass(frozen=True)
class Vocabulary:
    """Word lists the language reader, the planner and the summariser share."""

    fillers: FrozenSet[str]
    generic_nouns: FrozenSet[str]
    receptacle_synonyms: Dict[str, Tuple[str, ...]]
    poles: Tuple[AttributePole, ...]
    surface_receptacles: FrozenSet[str]
    members: Dict[str, Tuple[str, ...]] = field(default_factory=dict)
    display_names: Dict[str, str] = field(default_factory=dict)  # name -> its entry's first

    @property
    def attribute_words(self) -> FrozenSet[str]:
        """Return every word that names a pole of an attribute axis."""
        words = set()
        for pole in self.poles:
            words.add(pole.name)
            words.update(w for w in pole.words if not any(c == ' ' for c in w))
        return frozenset(words)

    def axis_poles(self, axis: str) -> List[AttributePole]:
        """Return the poles of one axis."""
        return [p for p in self.poles if p.axis == axis]


def _words(values) -> FrozenSet[str]:
    return frozenset(str(v).lower() for v in values or ())


@functools.lru_cache(maxsize=1)
def load_vocabulary() -> Vocabulary:
    """Return the shipped vocabulary (cached)."""
    raw = lexicon_data()
    poles = []
    for axis, sides in (raw.get('attributes') or {}).items():
        for name, spec in sides.items():
            poles.append(AttributePole(axis, name, _words(spec.get('words')), spec['text']))
    members, display = _load_members(raw)
    return Vocabulary(
        fillers=_words(raw.get('fillers')),
        generic_nouns=_words(raw.get('generic_nouns')),
        receptacle_synonyms=receptacle_word_synonyms(),
        poles=tuple(poles),
        surface_receptacles=_words(raw.get('surface_receptacles')),
        members=members,
        display_names=display,
    )


def _load_members(raw) -> Tuple[Dict[str, Tuple[str, ...]], Dict[str, str]]:
    """Return category name -> typical members, and name -> the first name of its entry."""
    out: Dict[str, Tuple[str, ...]] = {}
    display: Dict[str, str] = {}
    for entry in raw.get('categories') or ():
        members = tuple(str(m).lower() for m in entry.get('members') or ())
        names = [str(n).lower() for n in entry.get('names') or ()]
        for name in names:
            out[name] = tuple(dict.fromkeys(out.get(name, ()) + members))
            display.setdefault(name, names[0])
    return out, display
