"""Benchmark the pick-and-place skill on random objects of every shape class.

    python -m planner_pkg.tools.bench_sim --trials N --seed S [--out DIR] [--objects K]

Each trial builds a fresh table (its own seed) with one random object of each shape class and
three or four random receptacles, puts every object into a random receptacle that has been sent
fewer than `PER_RECEPTACLE` objects, then moves one placed object to another such receptacle
(re-picking).  Prints success by shape class and wall time
per action; with `--out DIR` writes `DIR/results.json` with per-trial and aggregated results.
"""

from __future__ import annotations

import argparse
from collections import defaultdict
from dataclasses import asdict, dataclass
import json
import logging
import os
import platform
import random
import statistics
import sys
import time
from typing import Dict, List, Optional, Sequence

from sim_bridge.spec import PALETTE, ObjectSpec, SceneSpec, guess_receptacle, layout
from sim_bridge.world import World

SHAPE_CLASSES = ('box', 'cylinder', 'sphere', 'airplane', 'banana', 'car')
# A trial sends at most this many objects to one receptacle (the re-pick included): three of
# the largest shapes (toy airplane, toy car, paperback) fill a generated 0.42 x 0.30 m bin.
PER_RECEPTACLE = 3
RECEPTACLE_NAMES = ('tray', 'storage box', 'recycling bin', 'shelf', 'plastic box', 'basket')


@dataclass
class Action:
    """One skill call of the benchmark and its outcome."""

    trial: int
    object_name: str
    shape_class: str
    receptacle: str
    repick: bool
    success: bool
    reason: str
    sim_time: float
    wall_time: float
    cpu_time: float


def random_object(shape_class: str, index: int, rng: random.Random) -> ObjectSpec:
    """Return an object of the class with random size, mass and colour."""
    colour = PALETTE[(index * 7 + rng.randrange(len(PALETTE))) % len(PALETTE)]
    mass = rng.uniform(0.05, 0.3)
    friction = rng.uniform(0.8, 1.0)
    if shape_class == 'box':
        if rng.random() < 0.5:   # a paperback lying flat
            size = (rng.uniform(0.10, 0.15), rng.uniform(0.045, 0.06), rng.uniform(0.015, 0.035))
            name = 'book'
        else:
            size = (rng.uniform(0.035, 0.065), rng.uniform(0.03, 0.055), rng.uniform(0.03, 0.07))
            name = 'block'
        return ObjectSpec(name, 'box', size, colour, mass, friction=friction)
    if shape_class == 'cylinder':
        size = (rng.uniform(0.018, 0.03), rng.uniform(0.05, 0.13))
        return ObjectSpec('bottle', 'cylinder', size, colour, mass, friction=friction)
    if shape_class == 'sphere':
        return ObjectSpec('ball', 'sphere', (rng.uniform(0.022, 0.033),), colour, mass,
                          friction=friction)
    scale = rng.uniform(0.85, 1.1)
    return ObjectSpec(f'toy {shape_class}', 'compound', (scale,), colour, min(mass, 0.15),
                      template=shape_class, friction=friction)


def trial_scene(trial_seed: int) -> SceneSpec:
    """Return the laid-out scene of one trial: one object per class, 3-4 receptacles."""
    rng = random.Random(trial_seed)
    objects = []
    for i, cls in enumerate(SHAPE_CLASSES):
        obj = random_object(cls, i, rng)
        obj.name = f'{obj.name} {i}'
        objects.append(obj)
    rng.shuffle(objects)
    names = rng.sample(RECEPTACLE_NAMES, rng.choice((3, 4)))
    receptacles = [guess_receptacle(n, i) for i, n in enumerate(names)]
    spec = SceneSpec(objects=objects, receptacles=receptacles, name=f'bench-{trial_seed}')
    spec.validate()
    return layout(spec, trial_seed)


def choose_receptacle(rng: random.Random, names: Sequence[str], sent: Dict[str, int],
                      exclude: str = '') -> str:
    """Pick a random receptacle that has been sent fewer than `PER_RECEPTACLE` objects.

    Counts the choice in `sent`.  If every other receptacle is at its limit (only possible
    for a re-pick with few receptacles), any receptacle but `exclude` is chosen.
    """
    free = [r for r in names if r != exclude and sent.get(r, 0) < PER_RECEPTACLE]
    choice = rng.choice(free or [r for r in names if r != exclude])
    sent[choice] = sent.get(choice, 0) + 1
    return choice


def run_trial(trial: int, seed: int) -> List[Action]:
    """Run one trial and return its actions."""
    rng = random.Random(seed * 7919 + trial)
    spec = trial_scene(seed * 1000 + trial)
    actions = []
    sent: Dict[str, int] = defaultdict(int)
    with World(spec, seed=seed) as world:
        for obj in spec.objects:
            rec = choose_receptacle(rng, world.receptacle_names, sent)
            actions.append(_act(world, trial, obj, rec, False))
        placed = [a for a in actions if a.success]
        if placed:
            a = rng.choice(placed)
            other = choose_receptacle(rng, world.receptacle_names, sent, exclude=a.receptacle)
            obj = next(o for o in spec.objects if o.name == a.object_name)
            actions.append(_act(world, trial, obj, other, True))
    return actions


def _act(world: World, trial: int, obj: ObjectSpec, rec: str, repick: bool) -> Action:
    cpu0 = time.process_time()
    result = world.pick_and_place(obj.name, rec)
    return Action(trial, obj.name, obj.shape_class, rec, repick, result.success, result.reason,
                  result.sim_time, result.wall_time, time.process_time() - cpu0)


def aggregate(actions: Sequence[Action]) -> Dict:
    """Return overall and per-class success rates, reasons and wall times."""
    by_shape: Dict[str, Dict] = {}
    groups = defaultdict(list)
    for a in actions:
        groups[a.shape_class].append(a)
    for cls in sorted(groups):
        acts = groups[cls]
        reasons = defaultdict(int)
        for a in acts:
            if not a.success:
                reasons[a.reason] += 1
        by_shape[cls] = {'actions': len(acts),
                         'success_rate': sum(a.success for a in acts) / len(acts),
                         'failures': dict(reasons),
                         'wall_s_per_action': statistics.fmean(a.wall_time for a in acts)}
    walls = [a.wall_time for a in actions]
    repicks = [a for a in actions if a.repick]
    aggregated = {
        'actions': len(actions),
        'success_rate': sum(a.success for a in actions) / len(actions) if actions else 0.0,
        'repick_success_rate': (sum(a.success for a in repicks) / len(repicks)
                                if repicks else None),
        'wall_s_per_action': statistics.fmean(walls) if walls else 0.0,
        'wall_s_per_action_p95': (sorted(walls)[int(0.95 * (len(walls) - 1))]
                                  if walls else 0.0),
        'cpu_s_per_action': statistics.fmean(a.cpu_time for a in actions) if actions else 0.0,
        'sim_s_per_action': statistics.fmean(a.sim_time for a in actions) if actions else 0.0,
    }
    return {'aggregated': aggregated, 'by_shape': by_shape}


def table(results: Dict) -> str:
    """Return a markdown table of the results by shape class."""
    lines = ['| class | actions | success | wall s/action | failures |',
             '|---|---|---|---|---|']
    for cls, r in results['by_shape'].items():
        fails = ', '.join(f'{k}: {v}' for k, v in sorted(r['failures'].items())) or '-'
        lines.append(f"| {cls} | {r['actions']} | {r['success_rate']:.3f} | "
                     f"{r['wall_s_per_action']:.2f} | {fails} |")
    agg = results['aggregated']
    lines.append(f"| **all** | {agg['actions']} | {agg['success_rate']:.3f} | "
                 f"{agg['wall_s_per_action']:.2f} (p95 {agg['wall_s_per_action_p95']:.2f}) | |")
    return '\n'.join(lines)


def main(argv: Optional[Sequence[str]] = None) -> int:
    """Run the benchmark from the command line."""
    parser = argparse.ArgumentParser(prog='python -m planner_pkg.tools.bench_sim',
                                     description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument('--trials', type=int, default=10)
    parser.add_argument('--seed', type=int, default=0)
    parser.add_argument('--out', default=None, help='write DIR/results.json')
    parser.add_argument('--verbose', action='store_true')
    args = parser.parse_args(argv)
    logging.basicConfig(level=logging.INFO if args.verbose else logging.WARNING)
    t0 = time.perf_counter()
    load0 = os.getloadavg()[0] if hasattr(os, 'getloadavg') else None
    actions: List[Action] = []
    for trial in range(args.trials):
        actions.extend(run_trial(trial, args.seed))
    results = aggregate(actions)
    load = os.getloadavg()[0] if hasattr(os, 'getloadavg') else None
    results['config'] = {'trials': args.trials, 'seed': args.seed, 'mode': 'DIRECT',
                         'per_receptacle': PER_RECEPTACLE, 'load_before': load0,
                         'load_after': load, 'total_wall_s': time.perf_counter() - t0,
                         'machine': platform.platform(), 'cpus': os.cpu_count()}
    results['actions'] = [asdict(a) for a in actions]
    print(table(results))
    agg = results['aggregated']
    print(f"total wall {results['config']['total_wall_s']:.1f} s for {len(actions)} actions; "
          f"per action: wall {agg['wall_s_per_action']:.2f} s, "
          f"process cpu {agg['cpu_s_per_action']:.2f} s, sim {agg['sim_s_per_action']:.1f} s; "
          f"load average {load0} before, {load} after on {os.cpu_count()} cpus")
    if args.out:
        os.makedirs(args.out, exist_ok=True)
        path = os.path.join(args.out, 'results.json')
        with open(path, 'w', encoding='utf-8') as f:
            json.dump(results, f, indent=2)
        print(f'wrote {path}')
    return 0


if __name__ == '__main__':
    sys.exit(main())
