"""Show how far MiniLM separates object synonyms from different objects at the gate.

Usage: python scripts/head_scores.py [SET.yml ...]   (default: the dev pairs and sets A-M)

For every `synonym` and `different_object` pair the gate decides, it records the score the
gate's item comparison gives two items with different head nouns ("life jackets" / "life
vests"), and prints both sorted lists: where they overlap, no head threshold separates the
two kinds.
"""

from __future__ import annotations

from dataclasses import replace
import glob
import os
import sys

from planner_pkg.core.data import dataset_path, load_pairs
from planner_pkg.core.types import Preference
from planner_pkg.gate import SemanticGate, default_config
import planner_pkg.gate.compare as compare

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SEEN = [dataset_path('semantic_pairs_dev')] + [
    os.path.join(REPO, 'test', 'data', 'gate_pairs', f'set_{x}.yml') for x in 'abcdefghijklm']


def head_scores(files):
    """Return {kind: sorted best head scores} and the missed synonym pairs."""
    seen = []
    original = compare.item_match

    def spy(a, b, sim, th, lexicon):
        result = original(a, b, sim, th, lexicon)
        if result[2] == 'different_object':
            seen.append(result[1])
        return result

    compare.item_match = spy
    try:
        gate = SemanticGate(replace(default_config(), rate_limit=0))
        scores = {'synonym': [], 'different_object': []}
        missed = []
        for path in files:
            for pair in load_pairs(path):
                if pair.kind not in scores:
                    continue
                seen.clear()
                result = gate.decide(pair.b, Preference(pair.a, history=[pair.a]),
                                     pair.receptacles or ())
                if seen:
                    scores[pair.kind].append(max(seen))
                if pair.kind == 'synonym' and result.decision != 'rephrase':
                    missed.append((os.path.basename(path), pair.a, pair.b))
        return {k: sorted(v) for k, v in scores.items()}, missed
    finally:
        compare.item_match = original


def main() -> None:
    """Print both lists of scores and the synonym pairs the gate missed."""
    files = sys.argv[1:] or [f for f in SEEN if glob.glob(f)]
    scores, missed = head_scores(files)
    for kind, values in scores.items():
        print(f'{kind} ({len(values)} compared): ' + ' '.join(f'{v:.2f}' for v in values))
    print(f'synonym pairs missed: {len(missed)}')
    for name, a, b in missed:
        print(f'  {name}: {a!r} / {b!r}')


if __name__ == '__main__':
    main()
