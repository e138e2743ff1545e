"""Loaders for the benchmark formats: TidyBot scenarios, dynamic scenarios, sentence pairs.

A malformed file raises `DataError` naming the entry and the field.
"""

from __future__ import annotations

import os
from typing import Any, Dict, List, Sequence, Tuple

import yaml

from planner_pkg.core.types import Placement, Scenario, SentencePair

DATA_DIR = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), 'data')

_SHIPPED = {
    'tidybot': os.path.join('tidybot', 'scenarios.yml'),
    'davinci': os.path.join('tidybot', 'davinci_completions.json'),
    'dynamic_dev': 'dynamic_dev.yml',
    'semantic_pairs_dev': 'semantic_pairs_dev.yml',
}


class DataError(ValueError):
    """A dataset file does not have the expected shape."""


def dataset_path(name: str) -> str:
    """Return the path of a dataset shipped with the package, by short name or file name."""
    relative = _SHIPPED.get(name, name)
    path = os.path.join(DATA_DIR, relative)
    if not os.path.exists(path):
        raise DataError(f'no shipped dataset {name!r}; known: {", ".join(sorted(_SHIPPED))}')
    return path


def load_examples(path: str) -> Dict[str, Any]:
    """Read an example-placements file (config/examples/*.yaml).

    Returns a dict with `examples` (list of (object, receptacle)), `receptacles` (may be
    empty), `scene` (scene name or '') and `demo` (the scripted user's plan, may be {}).
    """
    with open(path, encoding='utf-8') as stream:
        data = yaml.safe_load(stream) or {}
    if not isinstance(data, dict) or not isinstance(data.get('examples'), list):
        raise DataError(f'{path}: expected a mapping with an `examples` list')
    examples = []
    for i, pair in enumerate(data['examples']):
        if isinstance(pair, dict):
            pair = (pair.get('object'), pair.get('receptacle'))
        if (not isinstance(pair, (list, tuple)) or len(pair) != 2
                or not all(isinstance(x, str) and x.strip() for x in pair)):
            raise DataError(f'{path}: examples item {i} should be [object, receptacle]')
        examples.append((pair[0].strip(), pair[1].strip()))
    return {'examples': examples, 'receptacles': list(data.get('receptacles') or []),
            'scene': str(data.get('scene') or ''), 'demo': dict(data.get('demo') or {})}


def parse_inline_examples(items: Sequence[str]) -> List[Tuple[str, str]]:
    """Parse `object -> receptacle` strings (the summarizer's `examples` parameter)."""
    out = []
    for item in items:
        if '->' not in item:
            raise DataError(f'example {item!r} should read "object -> receptacle"')
        obj, receptacle = (part.strip() for part in item.split('->', 1))
        if not obj or not receptacle:
            raise DataError(f'example {item!r} should read "object -> receptacle"')
        out.append((obj, receptacle))
    return out


def _read_yaml_list(path: str) -> List[Any]:
    try:
        with open(path, encoding='utf-8') as stream:
            entries = yaml.safe_load(stream)
    except OSError as exc:
        raise DataError(f'{path}: cannot read ({exc.strerror})') from exc
    except yaml.YAMLError as exc:
        raise DataError(f'{path}: not valid YAML ({exc})') from exc
    if not isinstance(entries, list):
        raise DataError(f'{path}: expected a YAML list of entries')
    return entries


def _field(entry: Dict[str, Any], key: str, where: str, kind: type, required: bool = True):
    if key not in entry or entry[key] is None:
        if required:
            raise DataError(f'{where}: missing field {key!r}')
        return None
    value = entry[key]
    if not isinstance(value, kind):
        raise DataError(f'{where}: field {key!r} should be {kind.__name__}, '
                        f'got {type(value).__name__}')
    return value


def _names(entry: Dict[str, Any], key: str, where: str, required: bool = True) -> List[str]:
    values = _field(entry, key, where, list, required) or []
    for i, value in enumerate(values):
        if not isinstance(value, str) or not value.strip():
            raise DataError(f'{where}: field {key!r} item {i} should be a non-empty string')
    return [v.strip() for v in values]


def _placements(entry: Dict[str, Any], key: str, where: str,
                required: bool = True) -> List[Placement]:
    values = _field(entry, key, where, list, required) or []
    out = []
    for i, pair in enumerate(values):
        if (not isinstance(pair, (list, tuple)) or len(pair) != 2
                or not all(isinstance(x, str) and x.strip() for x in pair)):
            raise DataError(f'{where}: field {key!r} item {i} should be [object, receptacle]')
        out.append(Placement(pair[0].strip(), pair[1].strip()))
    return out


def _check_receptacles(placements: Sequence[Placement], receptacles: Sequence[str],
                       key: str, where: str) -> None:
    known = set(receptacles)
    for i, p in enumerate(placements):
        if p.receptacle not in known:
            raise DataError(f'{where}: field {key!r} item {i} names receptacle '
                            f'{p.receptacle!r}, which is not in receptacles')


def parse_scenario(entry: Any, index: int, source: str = '<memory>') -> Scenario:
    """Return one scenario from a parsed YAML mapping (TidyBot or dynamic format)."""
    where = f'{source}: entry {index}'
    if not isinstance(entry, dict):
        raise DataError(f'{where}: expected a mapping')
    receptacles = _names(entry, 'receptacles', where)
    if not receptacles:
        raise DataError(f"{where}: field 'receptacles' is empty")
    seen = _placements(entry, 'seen_placements', where)
    unseen_objects = _names(entry, 'unseen_objects', where)
    unseen = _placements(entry, 'unseen_placements', where)
    _check_receptacles(seen, receptacles, 'seen_placements', where)
    _check_receptacles(unseen, receptacles, 'unseen_placements', where)
    if [p.object_name for p in unseen] != unseen_objects:
        raise DataError(f'{where}: unseen_placements do not list the unseen_objects in order')
    notes = _field(entry, 'annotator_notes', where, str)
    updated_notes = _field(entry, 'updated_annotator_notes', where, str, required=False)
    updated = _placements(entry, 'updated_placements', where, required=updated_notes is not None)
    _check_receptacles(updated, receptacles, 'updated_placements', where)
    if updated_notes is not None and [p.object_name for p in updated] != unseen_objects:
        raise DataError(f'{where}: updated_placements do not list the unseen_objects in order')
    source_index = _field(entry, 'source_index', where, int, required=False)
    return Scenario(
        index=index,
        room=_field(entry, 'room', where, str, required=False) or '',
        receptacles=receptacles,
        seen_placements=seen,
        unseen_objects=unseen_objects,
        unseen_placements=unseen,
        annotator_notes=notes.strip(),
        tags=_names(entry, 'tags', where, required=False),
        kind=_field(entry, 'kind', where, str, required=False),
        updated_annotator_notes=updated_notes.strip() if updated_notes else None,
        updated_placements=updated,
        source_index=source_index,
        note=_field(entry, 'note', where, str, required=False),
    )


def load_scenarios(path: str) -> List[Scenario]:
    """Load a TidyBot `scenarios.yml` or a dynamic-format file."""
    return [parse_scenario(e, i, path) for i, e in enumerate(_read_yaml_list(path))]


def load_pairs(path: str) -> List[SentencePair]:
    """Load a sentence-pair file: a YAML list of mappings, one per pair.

    Fields: `a`, `b` (the two texts), `same` (True when `b` only rephrases `a`), and optional
    `kind` (what differs: synonym, negation, ...), `receptacles` (a scene in which to decide)
    and `style` (how the pair is worded: written, terse, chatty, ...). A missing optional
    field loads as empty, so files written before `style` existed load unchanged.
    """
    pairs = []
    for i, entry in enumerate(_read_yaml_list(path)):
        where = f'{path}: entry {i}'
        if not isinstance(entry, dict):
            raise DataError(f'{where}: expected a mapping')
        same = _field(entry, 'same', where, bool)
        pairs.append(SentencePair(
            a=_field(entry, 'a', where, str), b=_field(entry, 'b', where, str), same=same,
            kind=_field(entry, 'kind', where, str, required=False) or '',
            receptacles=tuple(_names(entry, 'receptacles', where, required=False)),
            style=_field(entry, 'style', where, str, required=False) or ''))
    return pairs
