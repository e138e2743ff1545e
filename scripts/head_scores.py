"""Show how far MiniLM separates object synonyms from different objects at the gate.

Usage: python scripts/head_scores.py [--model minilm|mpnet] [SET.yml ...]
(default: the dev pairs and sets A-M)

For every `synonym` and `different_object` pair the gate decides, it records the score the
gate's item comparison gives two items with different head nouns ("life jackets" / "life
vests"), and prints both sorted lists: where they overlap, no head threshold separates the
two kinds. With `--model`, it also scores the same item pairs with that sentence encoder and
prints the AUC (how often a synonym pair scores above a different-object pair) and the best
accuracy any threshold reaches.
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


def head_scores(files, pairs=None):
    """Return {kind: sorted best head scores} and the missed synonym pairs.

    `pairs`, when given, gets (kind, item text, item text) of each pair's best head match.
    """
    seen = []
    original = compare.item_match

    def spy(a, b, sim, th, lexicon):
        result = original(a, b, sim, th, lexicon)
        if result[2] == 'different_object':
            seen.append((result[1], a.text, b.text))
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
                    best = max(seen)
                    scores[pair.kind].append(best[0])
                    if pairs is not None:
                        pairs.append((pair.kind,) + best[1:])
                if pair.kind == 'synonym' and result.decision != 'rephrase':
                    missed.append((os.path.basename(path), pair.a, pair.b))
        return {k: sorted(v) for k, v in scores.items()}, missed
    finally:
        compare.item_match = original


def separation(pairs, model: str):
    """Return (AUC, best threshold accuracy) of `model`'s cosine on the item pairs."""
    import numpy as np

    from planner_pkg.core.embeddings import shared_embedder

    encoder = shared_embedder(model)
    cosines = (encoder.encode([a for _, a, _ in pairs]) *
               encoder.encode([b for _, _, b in pairs])).sum(axis=1)
    same = [c for (kind, _, _), c in zip(pairs, cosines) if kind == 'synonym']
    other = [c for (kind, _, _), c in zip(pairs, cosines) if kind != 'synonym']
    auc = float(np.mean([s > o for s in same for o in other]))
    accuracy = max(float(np.mean([(c >= t) == (kind == 'synonym')
                                  for (kind, _, _), c in zip(pairs, cosines)]))
                   for t in cosines)
    return auc, accuracy


def main() -> None:
    """Print both lists of scores and the synonym pairs the gate missed."""
    args = sys.argv[1:]
    model = None
    if args[:1] == ['--model']:
        model, args = args[1], args[2:]
    files = args or [f for f in SEEN if glob.glob(f)]
    pairs = []
    scores, missed = head_scores(files, pairs)
    for kind, values in scores.items():
        print(f'{kind} ({len(values)} compared): ' + ' '.join(f'{v:.2f}' for v in values))
    print(f'synonym pairs missed: {len(missed)}')
    for name, a, b in missed:
        print(f'  {name}: {a!r} / {b!r}')
    if model:
        auc, accuracy = separation(pairs, model)
        others = sum(1 for kind, _, _ in pairs if kind != 'synonym')
        print(f'{model}: {len(pairs)} item pairs, AUC {auc:.3f}, best threshold accuracy '
              f'{accuracy:.3f} (calling every pair different: {others / len(pairs):.3f})')


if __name__ == '__main__':
    main()
