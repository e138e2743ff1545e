"""Gate accuracy on sentence pairs: the paper's cosine baseline and the gate, side by side.

Command line (until `planner-eval gate` wraps it):
    python -m planner_pkg.evaluation.gate_eval --pairs PATH [--out DIR] [--config YAML]
"""

from __future__ import annotations

import argparse
from collections import Counter, defaultdict
from dataclasses import replace
import json
import logging
import os
from typing import Dict, List, Optional, Sequence, Tuple

from planner_pkg.core.types import Preference, SentencePair
from planner_pkg.gate.config import GateConfig, default_config
from planner_pkg.gate.gate import REPHRASE, SemanticGate

LOG = logging.getLogger(__name__)


def _accuracy_by(rows: Sequence[dict], key: str, group: str) -> Tuple[dict, dict]:
    hits: Dict[str, List[bool]] = defaultdict(list)
    for row in rows:
        hits[row[group]].append(row[key] == row['same'])
    return ({g: sum(v) / len(v) for g, v in sorted(hits.items())},
            {g: len(v) for g, v in sorted(hits.items())})


def _summary(rows: Sequence[dict], key: str) -> dict:
    confusion: Counter = Counter()
    for row in rows:
        truth = 'same' if row['same'] else 'new'
        predicted = 'same' if row[key] else 'new'
        confusion[f'{truth}->{predicted}'] += 1
    correct = sum(row[key] == row['same'] for row in rows)
    by_kind, n_by_kind = _accuracy_by(rows, key, 'kind')
    by_style, n_by_style = _accuracy_by(rows, key, 'style')
    return {
        'accuracy': correct / len(rows) if rows else 0.0,
        'correct': correct,
        'n': len(rows),
        'by_kind': by_kind,
        'n_by_kind': n_by_kind,
        'by_style': by_style,
        'n_by_style': n_by_style,
        'confusion': {k: confusion.get(k, 0)
                      for k in ('same->same', 'same->new', 'new->same', 'new->new')},
    }


def evaluate_pairs(pairs: Sequence[SentencePair], gate: SemanticGate) -> List[dict]:
    """Return one row per pair: truth, baseline and gate predictions and the gate's evidence."""
    rows = []
    for index, pair in enumerate(pairs):
        preference = Preference(text=pair.a, history=[pair.a])
        result = gate.decide(pair.b, preference, pair.receptacles)
        base = gate.baseline(pair.b, preference)
        rows.append({
            'index': index, 'kind': pair.kind or 'unlabelled',
            'style': pair.style or 'unstyled', 'a': pair.a, 'b': pair.b,
            'same': bool(pair.same), 'gate_same': result.decision == REPHRASE,
            'baseline_same': base.decision == REPHRASE, 'decision': result.decision,
            'reason': result.reason, 'detail': result.detail,
            'similarity': round(float(base.similarity), 4), 'flags': list(result.flags),
        })
    return rows


def _group_table(group: str, gate: dict, base: dict) -> List[str]:
    """Return markdown rows of accuracy per `group` ('kind' or 'style'), baseline and gate."""
    rows = [f'| {group} | n | baseline | gate |', '|---|---:|---:|---:|']
    rows += [f"| {name} | {n} | {base[f'by_{group}'][name]:.2f} | "
             f"{gate[f'by_{group}'][name]:.2f} |" for name, n in gate[f'n_by_{group}'].items()]
    return rows


def markdown_report(results: dict) -> str:
    """Render the side-by-side tables (by kind, by style if styled) and the confusion table."""
    gate, base = results['aggregated'], results['aggregated']['baseline']
    lines = [f"Gate accuracy on {gate['n']} pairs (baseline: raw cosine >= "
             f"{base['threshold']:.2f})", '']
    lines += _group_table('kind', gate, base)
    lines.append(f"| **all** | {gate['n']} | {base['accuracy']:.3f} | {gate['accuracy']:.3f} |")
    if set(gate['n_by_style']) - {'unstyled'}:
        lines += [''] + _group_table('style', gate, base)
    lines += ['', '| truth -> predicted | baseline | gate |', '|---|---:|---:|']
    for key in ('same->same', 'same->new', 'new->same', 'new->new'):
        lines.append(f"| {key} | {base['confusion'][key]} | {gate['confusion'][key]} |")
    wrong = [r for r in results['per_pair'] if r['gate_same'] != r['same']]
    if wrong:
        lines += ['', 'Gate errors:']
        lines += [f"- [{r['kind']}] {r['a']!r} / {r['b']!r}: {r['decision']} ({r['detail']})"
                  for r in wrong]
    return '\n'.join(lines) + '\n'


def run_gate_eval(pairs: List[SentencePair], config: Optional[GateConfig] = None,
                  embedder=None) -> Tuple[dict, str]:
    """Evaluate the gate and the baseline on `pairs`; return (results, markdown)."""
    config = replace(config or default_config(), rate_limit=0)
    gate = SemanticGate(config, embedder=embedder)
    rows = evaluate_pairs(pairs, gate)
    aggregated = _summary(rows, 'gate_same')
    aggregated['baseline'] = dict(_summary(rows, 'baseline_same'),
                                  threshold=config.baseline_threshold)
    aggregated['thresholds'] = {k: v for k, v in config.as_dict().items()
                                if k.endswith('_threshold')}
    results = {'aggregated': aggregated, 'per_pair': rows}
    return results, markdown_report(results)


def main(argv: Optional[Sequence[str]] = None) -> int:
    """Print the gate table for a pair file; with --out also write results.json and report.md."""
    from planner_pkg.core.data import load_pairs

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--pairs', required=True, help='sentence-pair YAML file')
    parser.add_argument('--out', help='folder for results.json and report.md')
    parser.add_argument('--config', help='gate config YAML (default: the shipped calibration)')
    args = parser.parse_args(argv)
    config = GateConfig.from_yaml(args.config) if args.config else None
    results, markdown = run_gate_eval(load_pairs(args.pairs), config)
    print(markdown, end='')
    if args.out:
        os.makedirs(args.out, exist_ok=True)
        with open(os.path.join(args.out, 'results.json'), 'w', encoding='utf-8') as handle:
            json.dump(results, handle, indent=2)
        with open(os.path.join(args.out, 'report.md'), 'w', encoding='utf-8') as handle:
            handle.write(markdown)
    return 0


if __name__ == '__main__':
    raise SystemExit(main())
