"""Fit the gate's cosine thresholds on a development pair file and write them to YAML.

    python -m planner_pkg.tools.calibrate_gate --pairs PATH [--out config/gate_calibration.yaml]

Coordinate ascent over each threshold on a grid. A threshold keeps its prior value (the
GateConfig default) when the prior already reaches the best dev accuracy, since a small dev set
often bounds a threshold on one side only; otherwise it moves to the middle of the widest run
of grid values with the best dev accuracy (the largest margin either side).
"""

from __future__ import annotations

import argparse
from dataclasses import replace
import datetime
import logging
import os
from typing import Dict, List, Optional, Sequence, Tuple

import numpy as np
import yaml

from planner_pkg.core.types import Preference, SentencePair
from planner_pkg.gate.compare import Thresholds
from planner_pkg.gate.config import GateConfig
from planner_pkg.gate.gate import REPHRASE, SemanticGate

LOG = logging.getLogger(__name__)

DEFAULT_OUT = os.path.join('config', 'gate_calibration.yaml')
GRID = tuple(round(float(v), 3) for v in np.arange(0.60, 0.981, 0.01))
FIELDS = ('item', 'head', 'receptacle', 'text', 'scene_receptacle')

HEADER = """\
# Semantic-gate thresholds (cosines of MiniLM all-MiniLM-L6-v2), fitted on a development pair
# file. Regenerate with:
#   python -m planner_pkg.tools.calibrate_gate --pairs planner_pkg/data/semantic_pairs_dev.yml
#     --out config/gate_calibration.yaml
# (or the console script `planner-gate-calibrate`). Keys under `gate:` are GateConfig fields
# (other keys there survive a re-run); `calibration:` records the fit, ignored when loading.
"""


def accuracy(gate: SemanticGate, pairs: Sequence[SentencePair]) -> float:
    """Return the gate's accuracy on `pairs` (b rephrases a exactly when `same`)."""
    hits = 0
    for pair in pairs:
        preference = Preference(text=pair.a, history=[pair.a])
        decided = gate.decide(pair.b, preference, pair.receptacles)
        hits += (decided.decision == REPHRASE) == bool(pair.same)
    return hits / len(pairs) if pairs else 0.0


def _best_run(values: Sequence[float], scores: Sequence[float],
              prior: float) -> Tuple[Optional[float], float]:
    """Return the value to use (None: keep the prior) and the best score."""
    best = max(scores)
    if min(scores) == best:
        return None, best
    runs: List[List[float]] = []
    previous_best = False
    for value, score in zip(values, scores):
        if score == best:
            if previous_best:
                runs[-1].append(value)
            else:
                runs.append([value])
        previous_best = score == best
    if any(run[0] - 1e-9 <= prior <= run[-1] + 1e-9 for run in runs):
        return None, best
    widest = max(runs, key=len)
    return widest[len(widest) // 2], best


def calibrate(pairs: Sequence[SentencePair], config: Optional[GateConfig] = None,
              embedder=None, sweeps: int = 2, grid: Sequence[float] = GRID) -> Dict[str, object]:
    """Return the fitted thresholds and the dev accuracy before and after."""
    config = replace(config or GateConfig(), rate_limit=0)
    gate = SemanticGate(config, embedder=embedder)
    current = config.thresholds
    start = accuracy(gate, pairs)
    grid = list(grid)
    for _ in range(sweeps):
        for name in FIELDS:
            scores = []
            for value in grid:
                gate.config = config.with_thresholds(replace(current, **{name: value}))
                scores.append(accuracy(gate, pairs))
            chosen, best = _best_run(grid, scores, getattr(current, name))
            if chosen is not None:
                current = replace(current, **{name: chosen})
            LOG.info('%s threshold: %s (dev accuracy %.3f)', name,
                     getattr(current, name), best)
    gate.config = config.with_thresholds(current)
    final = accuracy(gate, pairs)
    return {'thresholds': current, 'accuracy_before': start, 'accuracy': final}


def write_calibration(path: str, thresholds: Thresholds, meta: Dict[str, object]) -> None:
    """Write `thresholds` as GateConfig keys plus a `calibration` record, with the header.

    Other `gate:` keys already in the file (e.g. `torch_threads`) are kept.
    """
    settings: Dict[str, object] = {}
    if os.path.isfile(path):
        with open(path, encoding='utf-8') as handle:
            previous = yaml.safe_load(handle) or {}
        if isinstance(previous, dict) and isinstance(previous.get('gate'), dict):
            settings.update(previous['gate'])
    settings.update({f'{name}_threshold': float(getattr(thresholds, name)) for name in FIELDS})
    body = {'gate': settings, 'calibration': meta}
    folder = os.path.dirname(path)
    if folder:
        os.makedirs(folder, exist_ok=True)
    with open(path, 'w', encoding='utf-8') as handle:
        handle.write(HEADER)
        yaml.safe_dump(body, handle, sort_keys=False)


def main(argv: Optional[Sequence[str]] = None) -> int:
    """Fit thresholds on --pairs and write them to --out."""
    from planner_pkg.core.data import load_pairs

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--pairs', required=True, help='development sentence-pair YAML file')
    parser.add_argument('--out', default=DEFAULT_OUT, help=f'output YAML (default {DEFAULT_OUT})')
    parser.add_argument('--sweeps', type=int, default=2, help='coordinate-ascent sweeps')
    args = parser.parse_args(argv)
    logging.basicConfig(level=logging.INFO, format='%(message)s')
    pairs = load_pairs(args.pairs)
    fitted = calibrate(pairs, sweeps=args.sweeps)
    meta = {'pairs': os.path.basename(args.pairs), 'n_pairs': len(pairs),
            'dev_accuracy': round(float(fitted['accuracy']), 4),
            'dev_accuracy_with_priors': round(float(fitted['accuracy_before']), 4),
            'grid': [GRID[0], GRID[-1], 0.01],
            'date': datetime.date.today().isoformat()}
    write_calibration(args.out, fitted['thresholds'], meta)
    print(f"wrote {args.out}: {fitted['thresholds']} (dev accuracy {fitted['accuracy']:.3f})")
    return 0


if __name__ == '__main__':
    raise SystemExit(main())
