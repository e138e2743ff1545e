"""Shared pieces of the gate's pair-set suites (test_gate_heldout, test_gate_unseen*)."""

from collections import defaultdict
from typing import Dict, List

from planner_pkg.core.types import SentencePair


def pair(a: str, b: str, same: bool, kind: str, receptacles=()) -> SentencePair:
    """Return one sentence pair (`same`: b only rephrases a)."""
    return SentencePair(a, b, same, kind, tuple(receptacles))


def hits_by_kind(results: dict) -> Dict[str, List[bool]]:
    """Return, per pair kind, whether the gate got each pair right."""
    by_kind: Dict[str, List[bool]] = defaultdict(list)
    for row in results['per_pair']:
        by_kind[row['kind']].append(row['gate_same'] == row['same'])
    return by_kind


def assert_every_kind_mostly_right(results: dict, markdown: str, floor: float = 0.75) -> None:
    """Fail when any kind's accuracy is under `floor`."""
    for kind, hits in hits_by_kind(results).items():
        assert sum(hits) / len(hits) >= floor, (kind, markdown)
