"""Benchmark the gate: model load time and per-decision latency after warm-up.

    python -m planner_pkg.tools.bench_gate [--requests 300] [--warmup 30] [--threads N]
        [--model minilm|mpnet|PATH]

Every timed request is a distinct text (no embedding cache hits for the new text), decided
against a preference with a summary and two accepted updates, in a five-receptacle scene.
Wall-clock latency depends on what else runs on the machine, so the CPU time per decision
(all threads of this process) and the load average are printed too.
"""

from __future__ import annotations

import argparse
from dataclasses import replace
import itertools
import os
import random
import time
from typing import List, Optional, Sequence

import numpy as np

from planner_pkg.core.types import Preference
from planner_pkg.gate.config import default_config

OBJECTS = ['books', 'toys', 'shirts', 'socks', 'mugs', 'plates', 'pillows', 'blankets', 'shoes',
           'magazines', 'pens', 'towels', 'cables', 'jackets', 'games', 'hats', 'bags', 'cups']
MODIFIERS = ['', 'clean ', 'dirty ', 'small ', 'large ', 'old ', 'spare ', 'winter ', 'red ']
RECEPTACLES = ['shelf', 'drawer', 'basket', 'closet', 'desk']
FORMS = ['Put the {o} in the {r}.', 'Could you please put the {o} on the {r}?',
         'The {o} go in the {r}.', 'Do not put the {o} in the {r}.',
         'Put the {o} in the {r} and the {o2} on the {r2}.',
         'The {r} is where the {o} belong, thanks.',
         'Put the {o2} on the {r2} and the {o} in the {r}.']


def requests(count: int, seed: int = 0) -> List[str]:
    """Return `count` distinct request texts."""
    rng = random.Random(seed)
    out, seen = [], set()
    combos = list(itertools.product(MODIFIERS, OBJECTS, RECEPTACLES, FORMS))
    rng.shuffle(combos)
    for modifier, obj, receptacle, form in combos:
        text = form.format(o=modifier + obj, r=receptacle, o2=rng.choice(OBJECTS),
                           r2=rng.choice(RECEPTACLES))
        if text not in seen:
            seen.add(text)
            out.append(text)
        if len(out) == count:
            break
    return out


def main(argv: Optional[Sequence[str]] = None) -> int:
    """Print model load time and p50/p95/max decision latency."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--requests', type=int, default=300)
    parser.add_argument('--warmup', type=int, default=30)
    parser.add_argument('--threads', type=int, default=0,
                        help='torch intra-op threads (0: leave the torch default)')
    parser.add_argument('--model', default='',
                        help='sentence encoder: minilm, mpnet or a folder ("" = '
                        '$PLANNER_EMBEDDING_MODEL, else minilm)')
    args = parser.parse_args(argv)

    start = time.perf_counter()
    from planner_pkg.core.embeddings import Embedder, resolve_model
    embedder = Embedder(resolve_model(args.model))
    load = time.perf_counter() - start
    import torch
    if args.threads > 0:
        torch.set_num_threads(args.threads)
    from planner_pkg.gate.gate import SemanticGate
    gate = SemanticGate(replace(default_config(), rate_limit=0), embedder=embedder)

    summary = 'Put the books on the shelf, the toys in the basket and the shirts in the closet.'
    preference = Preference(text=summary, history=[summary]).with_update(
        'Put the socks in the drawer.').with_update('Put the mugs on the desk.')
    texts = requests(args.warmup + args.requests)
    for text in texts[:args.warmup]:
        gate.decide(text, preference, RECEPTACLES)
    latencies, cpu = [], []
    for text in texts[args.warmup:]:
        t0, c0 = time.perf_counter(), time.process_time()
        gate.decide(text, preference, RECEPTACLES)
        latencies.append((time.perf_counter() - t0) * 1000.0)
        cpu.append((time.process_time() - c0) * 1000.0)
    lat, cpu_ms = np.array(latencies), np.array(cpu)
    print(f'model load: {load:.2f} s (tokenizer + encoder, incl. torch import): '
          f'{embedder.model_path}, {embedder.dim} dimensions')
    print(f'decisions: {len(lat)} after {args.warmup} warm-up, history of '
          f'{len(gate.history_texts(preference))} texts, torch threads '
          f'{torch.get_num_threads()}')
    print(f'latency ms: p50 {np.percentile(lat, 50):.2f}  p95 {np.percentile(lat, 95):.2f}  '
          f'max {lat.max():.2f}  mean {lat.mean():.2f}')
    print(f'cpu ms per decision (all threads): p50 {np.percentile(cpu_ms, 50):.2f}  '
          f'p95 {np.percentile(cpu_ms, 95):.2f}')
    if hasattr(os, 'getloadavg'):
        print('load average while measuring: %.2f %.2f %.2f' % os.getloadavg())
    return 0


if __name__ == '__main__':
    raise SystemExit(main())
