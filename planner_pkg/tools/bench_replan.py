"""Benchmark feedback -> new plan offline: the gate's decision plus the replan of the rest.

    python -m planner_pkg.tools.bench_replan [--model minilm|mpnet|PATH] [--gate-model ...]

In process, no ROS: every TidyBot scenario is planned once first (model loaded, category
tables embedded). Then, for each dynamic scenario (the shipped development set and the two
held-out sets of test/data), the first plan is made untimed (the scene is known before the
feedback arrives) and the gate's decision on the update plus the replan of the objects not yet
placed are timed. Every update text is new to the embedder's cache. The load average is printed
too: wall-clock latency depends on what else runs on the machine.
"""

from __future__ import annotations

import argparse
from dataclasses import replace
import os
import time
from typing import Dict, List, Optional, Sequence

import numpy as np

from planner_pkg.core.data import dataset_path, load_scenarios
from planner_pkg.core.embeddings import shared_embedder
from planner_pkg.core.offline.planner import OfflinePlanner
from planner_pkg.core.types import Scene
from planner_pkg.evaluation.runner import interrupt_after, make_preference
from planner_pkg.gate.config import default_config
from planner_pkg.gate.gate import SemanticGate

HELD_OUT = ('dynamic_unseen2.yml', 'dynamic_unseen3.yml')


def scenario_files() -> List[str]:
    """Return the dynamic sets: the shipped development set, then the held-out ones present."""
    here = os.path.dirname(os.path.abspath(__file__))
    data = os.path.join(here, '..', '..', 'test', 'data')
    held_out = [os.path.join(data, name) for name in HELD_OUT]
    return [dataset_path('dynamic_dev')] + [p for p in held_out if os.path.isfile(p)]


def measure(planner: OfflinePlanner, gate: SemanticGate,
            paths: Sequence[str]) -> Dict[str, List[float]]:
    """Return the gate, replan and total milliseconds of every dynamic scenario's update."""
    times: Dict[str, List[float]] = {'gate': [], 'replan': [], 'feedback -> plan': []}
    for path in paths:
        for scenario in load_scenarios(path):
            original = make_preference(scenario, 'human')
            first = planner.plan(scenario.unseen_scene(), original)
            placed = {s.object_name: s.receptacle
                      for s in first.steps[:interrupt_after(scenario, 0)]}
            remaining = [o for o in scenario.unseen_objects if o not in placed]
            text = scenario.updated_annotator_notes or ''
            t0 = time.perf_counter()
            gate.decide(text, original, scenario.receptacles)
            t1 = time.perf_counter()
            planner.plan(Scene.of(remaining, scenario.receptacles),
                         original.with_update(text), placed=placed)
            t2 = time.perf_counter()
            times['gate'].append((t1 - t0) * 1e3)
            times['replan'].append((t2 - t1) * 1e3)
            times['feedback -> plan'].append((t2 - t0) * 1e3)
    return times


def main(argv: Optional[Sequence[str]] = None) -> int:
    """Print p50/p95/max of the gate, the replan and both, per update."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--model', default='', help='encoder of the planner: minilm, mpnet '
                        'or a folder ("" = $PLANNER_EMBEDDING_MODEL, else minilm)')
    parser.add_argument('--gate-model', default='', help='encoder of the gate ("" = --model)')
    args = parser.parse_args(argv)

    start = time.perf_counter()
    embedder = shared_embedder(args.model or None)
    load = time.perf_counter() - start
    gate_embedder = shared_embedder(args.gate_model or args.model or None)
    planner = OfflinePlanner(embedder)
    gate = SemanticGate(replace(default_config(), rate_limit=0), embedder=gate_embedder)
    for scenario in load_scenarios(dataset_path('tidybot')):
        planner.plan(scenario.unseen_scene(), make_preference(scenario, 'human'))
    times = measure(planner, gate, scenario_files())
    print(f'planner encoder {embedder.model_path} ({embedder.dim} dimensions, loaded in '
          f'{load:.2f} s); gate encoder {gate_embedder.model_path}')
    for name, values in times.items():
        ms = np.array(values)
        print(f'{name:17s} n={len(ms)}  p50 {np.percentile(ms, 50):6.1f} ms  '
              f'p95 {np.percentile(ms, 95):6.1f} ms  max {ms.max():6.1f} ms')
    if hasattr(os, 'getloadavg'):
        print('load average while measuring: %.2f %.2f %.2f' % os.getloadavg())
    return 0


if __name__ == '__main__':
    raise SystemExit(main())
