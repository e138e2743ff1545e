"""Write an evaluation's results: results.json, a markdown table and a PNG bar chart."""

from __future__ import annotations

import json
import logging
import os
from typing import Any, Dict, List, Mapping, Optional, Sequence

LOG = logging.getLogger(__name__)


def markdown_table(header: Sequence[str], rows: Sequence[Sequence[Any]],
                   align: Optional[Sequence[str]] = None) -> str:
    """Return a markdown table; floats are shown with three decimals."""
    align = list(align or (['---'] + ['---:'] * (len(header) - 1)))
    lines = ['| ' + ' | '.join(str(h) for h in header) + ' |', '|' + '|'.join(align) + '|']
    for row in rows:
        lines.append('| ' + ' | '.join(_cell(v) for v in row) + ' |')
    return '\n'.join(lines) + '\n'


def _cell(value: Any) -> str:
    if isinstance(value, float):
        return f'{value:.3f}'
    return '' if value is None else str(value)


def bar_chart(path: str, groups: Mapping[str, Mapping[str, float]], title: str,
              ylabel: str = 'accuracy') -> str:
    """Save a grouped bar chart (group -> series -> value, values 0-1) as a PNG; return path."""
    import matplotlib
    matplotlib.use('Agg')
    from matplotlib import pyplot as plt

    names = list(groups)
    series: List[str] = []
    for values in groups.values():
        series += [s for s in values if s not in series]
    width = 0.8 / max(1, len(series))
    figure, axes = plt.subplots(figsize=(max(4.0, 1.2 * len(names) * max(1, len(series)) / 2
                                             + 2), 3.6))
    for k, name in enumerate(series):
        xs = [i + (k - (len(series) - 1) / 2) * width for i in range(len(names))]
        ys = [float(groups[g].get(name, 0.0)) for g in names]
        bars = axes.bar(xs, ys, width=width * 0.95, label=name)
        for bar, y in zip(bars, ys):
            axes.text(bar.get_x() + bar.get_width() / 2, y + 0.01, f'{y:.2f}', ha='center',
                      va='bottom', fontsize=7)
    axes.set_xticks(range(len(names)))
    axes.set_xticklabels(names, rotation=20 if len(names) > 4 else 0, ha='right'
                         if len(names) > 4 else 'center', fontsize=8)
    axes.set_ylim(0, 1.1)
    axes.set_ylabel(ylabel)
    axes.set_title(title, fontsize=10)
    if len(series) > 1:
        axes.legend(fontsize=7, loc='lower right')
    figure.tight_layout()
    folder = os.path.dirname(os.path.abspath(path))
    os.makedirs(folder, exist_ok=True)
    figure.savefig(path, dpi=120)
    plt.close(figure)
    return path


def write_report(out_dir: str, results: Dict[str, Any], markdown: str,
                 chart: Optional[Mapping[str, Mapping[str, float]]] = None,
                 chart_title: str = '', name: str = 'report') -> Dict[str, str]:
    """Write results.json, `<name>.md` and (with `chart`) `<name>.png` into `out_dir`."""
    os.makedirs(out_dir, exist_ok=True)
    paths = {'results': os.path.join(out_dir, 'results.json'),
             'markdown': os.path.join(out_dir, f'{name}.md')}
    with open(paths['results'], 'w', encoding='utf-8') as stream:
        json.dump(results, stream, indent=2, ensure_ascii=False, default=str)
        stream.write('\n')
    with open(paths['markdown'], 'w', encoding='utf-8') as stream:
        stream.write(markdown)
    if chart:
        paths['chart'] = bar_chart(os.path.join(out_dir, f'{name}.png'), chart,
                                   chart_title or name)
    LOG.info('wrote %s', ', '.join(paths.values()))
    return paths


def gate_chart(results: Mapping[str, Any]) -> Dict[str, Dict[str, float]]:
    """Return the chart groups of a gate evaluation: per kind, gate (and baseline) accuracy."""
    aggregated = results.get('aggregated', {})
    baseline = aggregated.get('baseline') or {}
    groups: Dict[str, Dict[str, float]] = {}
    for kind, value in (aggregated.get('by_kind') or {}).items():
        groups[kind] = {'gate': _number(value)}
        if kind in (baseline.get('by_kind') or {}):
            groups[kind]['baseline'] = _number(baseline['by_kind'][kind])
    groups['all'] = {'gate': _number(aggregated.get('accuracy', 0.0))}
    if 'accuracy' in baseline:
        groups['all']['baseline'] = _number(baseline['accuracy'])
    return groups


def _number(value: Any) -> float:
    if isinstance(value, Mapping):
        value = value.get('accuracy', 0.0)
    return float(value)
