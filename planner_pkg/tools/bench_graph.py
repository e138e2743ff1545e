"""Benchmark the node graph (scripted LLM, in-memory world) in the ways it runs.

    python -m planner_pkg.tools.bench_graph [--requests 100] [--demo] [--mode both] [--rounds 1]
        [--out DIR] [--with recorder --with console ...]

Each mode runs the real executor, replanner, semantic_gate and summarizer on an isolated
domain, configured by one params file: `processes` starts each node as its own process (as
`ros2 run` or the launch file does); `bringup` starts the one-command graph as shipped (the
executor as bringup's child process, the other three nodes in bringup's process, as in
`planner-demo`); `one_process` starts all four in one process (`bringup --single-process`).
`--mode both` runs `processes` and `bringup`, `--mode all` all three. `--with NODE` adds a
node as its own process; in the bringup modes `--with console` lets bringup start its console
as shipped (without it they pass `console:=false`). A probe process measures, in each mode:
1. Feedback -> new /plan latency: it sends `--requests` distinct new requests one at a time and
   times publish -> the /plan for that preference revision.
2. The step-to-step gap (one step's end -> the next step's start, the time the arm stands
   still between two steps): from the executor's own /action_done stamps (taken when a step
   ends; its start is the stamp minus its wall_time), over the consecutive steps of the first
   plan, before any request arrives (a replan makes the executor wait at the boundary on
   purpose, which is not overhead). The first plan runs while the semantic gate loads and
   warms up its models, as after every start.
3. With --demo: peak resident memory (max RSS of the largest process) and wall time of
   `planner-demo --no-snapshots --camera-rate 0` on the real PyBullet world, and the
   step-to-step gap of its steps from its timeline (the demo's steps, including those of replans).
"""

from __future__ import annotations

import argparse
import itertools
import json
import os
import resource
import signal
import subprocess
import sys
import tempfile
import time
from typing import Dict, List, Sequence, Tuple

import yaml

from planner_pkg.nodes.child import niced
from planner_pkg.nodes.companions import CONSOLE_NICE
from planner_pkg.tools.graph_probe import GraphProbe

OBJECTS = [f'{c} {k}' for c in ('red', 'blue', 'green', 'yellow', 'white', 'black') for k in
           ('toy car', 'ball', 'book', 'cup', 'block', 'sock', 'pen', 'plate', 'towel', 'shoe')]
RECEPTACLES = ['storage box', 'shelf', 'bin', 'tray']


def percentile(values: List[float], q: float) -> float:
    """Return the nearest-rank q-th percentile of `values`."""
    ordered = sorted(values)
    if not ordered:
        return float('nan')
    rank = max(0, min(len(ordered) - 1, int(round(q / 100.0 * len(ordered) + 0.5)) - 1))
    return ordered[rank]


def requests(n: int) -> List[str]:
    """Return n distinct requests, each a new pair of assignments."""
    out = []
    pairs = itertools.combinations(OBJECTS, 2)
    for (a, b), (ra, rb) in zip(pairs, itertools.cycle(
            itertools.product(RECEPTACLES, RECEPTACLES))):
        out.append(f'Put the {a} in the {ra} and the {b} in the {rb}.')
        if len(out) == n:
            break
    return out


def _scripted(folder: str) -> str:
    calls = '\n'.join(f'pick_and_place("{o}", "{RECEPTACLES[i % 4]}")'
                      for i, o in enumerate(OBJECTS))
    path = os.path.join(folder, 'scripted.yaml')
    with open(path, 'w', encoding='utf-8') as out:
        yaml.safe_dump({'rules': [{'regex': r'# Summary:\s*$', 'reply': ' Tidy by kind.'}],
                        'default': ' "bin")\nPlan:\n' + calls}, out)
    return path


def _params_file(folder: str) -> str:
    """Write the benchmark graph's parameters (fake world, scripted LLM); return the path."""
    scripted = _scripted(folder)
    params = {
        'executor': {'sim': 'fake', 'objects': OBJECTS, 'receptacles': RECEPTACLES,
                     'fake_step_time': 0.05, 'camera_rate': 0.0},
        'replanner': {'backend': 'scripted', 'scripted_file': scripted},
        'semantic_gate': {'rate_limit': 0},
        'summarizer': {'backend': 'scripted', 'scripted_file': scripted,
                       'examples': ['toy -> storage box', 'novel -> shelf']},
    }
    path = os.path.join(folder, 'params.yaml')
    with open(path, 'w', encoding='utf-8') as out:
        yaml.safe_dump({name: {'ros__parameters': values} for name, values in params.items()},
                       out)
    return path


# mode -> the processes it starts: (module under planner_pkg.nodes, extra arguments)
MODES = {'processes': (('executor', ()), ('replanner', ()), ('semantic_gate', ()),
                       ('summarizer', ())),
         'bringup': (('bringup', ()),),
         'one_process': (('bringup', ('--single-process',)),)}
MODE_SETS = {'both': ('processes', 'bringup'), 'all': tuple(MODES)}
COMPANION_NICE = {'console': CONSOLE_NICE}


def _start_graph(folder: str, domain: int, mode: str,
                 extra: Sequence[str] = ()) -> List[subprocess.Popen]:
    """Start the graph on `domain` as `mode` says, and the `extra` nodes; log into `folder`."""
    # Each run starts from no durable state (never the user's, never the other mode's).
    state = tempfile.mkdtemp(prefix=f'state_{mode}_', dir=folder)
    env = dict(os.environ, ROS_DOMAIN_ID=str(domain), ROS_AUTOMATIC_DISCOVERY_RANGE='LOCALHOST',
               PLANNER_STATE_DIR=state)
    env.pop('ROS_LOCALHOST_ONLY', None)
    params = _params_file(folder)
    procs = []
    extra = list(extra)
    graph = MODES[mode]
    if mode != 'processes':
        # bringup starts the console itself unless told not to, as shipped (its own process,
        # at a lower CPU priority): with `--with console` on a free port, else not at all.
        console = 'console' in extra
        if console:
            extra.remove('console')
        switches = ('console:=true', f'console_port:={_free_port()}') if console else \
            ('console:=false',)
        graph = tuple((name, args + switches) for name, args in graph)
    for name, args in graph + tuple((node, ()) for node in extra):
        cmd = [sys.executable, '-m', f'planner_pkg.nodes.{name}', *args, '--ros-args',
               '--params-file', params]
        if name == 'console':
            cmd += ['-p', f'port:={_free_port()}']
        if name == 'recorder':
            cmd += ['-p', f'output:={os.path.join(folder, f"bag_{mode}_{domain}")}']
        log = open(os.path.join(folder, f'{mode}_{name}.log'), 'w', encoding='utf-8')
        cmd = niced(cmd, COMPANION_NICE.get(name, 0))   # as bringup and planner-demo do
        procs.append(subprocess.Popen(cmd, env=env, stdout=log, stderr=subprocess.STDOUT))
    return procs


def _free_port() -> int:
    """Return a TCP port nobody listens on now (for a console of the bench's own)."""
    import socket

    with socket.socket() as sock:
        sock.bind(('127.0.0.1', 0))
        return sock.getsockname()[1]


def _boundary_gaps(steps: List[tuple]) -> List[float]:
    """Return ms between one step's end and the next step's start, within one plan.

    `steps` are (end stamp s, wall_time s, plan revision, step index) in arrival order.
    """
    return [(end - wall - prev[0]) * 1000.0
            for prev, (end, wall, revision, index) in zip(steps, steps[1:])
            if revision == prev[2] and index == prev[3] + 1]


def _done_steps(done: List) -> List[tuple]:
    """Return the (end, wall_time, plan revision, step index) of /action_done messages."""
    return [(m.header.stamp.sec + m.header.stamp.nanosec * 1e-9, m.wall_time, m.plan_revision,
             m.step_index) for m in done]


def _gap_figures(gaps: List[float], prefix: str = 'boundary_overhead') -> Dict[str, float]:
    """Return p50, p95, max (ms) and the number of step pairs under `prefix`."""
    return {f'{prefix}_ms_p50': round(percentile(gaps, 50), 3),
            f'{prefix}_ms_p95': round(percentile(gaps, 95), 3),
            f'{prefix}_ms_max': round(max(gaps), 3) if gaps else float('nan'),
            f'{prefix}_pairs': len(gaps)}


def _wait_or_kill(proc: subprocess.Popen, timeout: float):
    """Return the exit code of `proc`, or 'hung' (and kill it) after `timeout` seconds."""
    try:
        return proc.wait(timeout=timeout)
    except subprocess.TimeoutExpired:
        proc.kill()
        proc.wait()
        return 'hung'


def run_graph(n: int, folder: str, mode: str,
              extra: Sequence[str] = ()) -> Tuple[List[Dict[str, float]], List[float], list]:
    """Run the graph once as `mode` says.

    Return the requests' latencies (`GraphProbe.plan_latency`), the step gaps (ms), exit codes.

    The `extra` nodes (e.g. recorder, console) run beside it, each as its own process.
    """
    import domain_coordinator

    with domain_coordinator.domain_id() as domain:
        procs = _start_graph(folder, domain, mode, extra)
        probe = GraphProbe(domain)
        try:
            if not probe.spin_until(lambda: probe.plans
                                    and probe.pub.get_subscription_count() > 0, 90):
                raise RuntimeError('the graph did not come up within 90 s')
            last = len(OBJECTS) - 1  # the probe may join after the first steps: wait for the last
            if not probe.spin_until(lambda: any(d.step_index == last for d in probe.done), 120):
                raise RuntimeError('the first plan did not finish within 120 s')
            steady = list(probe.done)
            if not probe.spin_until(lambda: probe.gate_state == 'ready', 120):
                raise RuntimeError('the semantic gate was not ready within 120 s')
            latencies = [ms for ms in map(probe.plan_latency, requests(n)) if ms is not None]
            probe.spin_until(lambda: False, 1.0)
        finally:
            for proc in procs:
                proc.send_signal(signal.SIGINT)
            codes = [_wait_or_kill(proc, 20) for proc in procs]
            probe.close()
    return latencies, _boundary_gaps(_done_steps(steady)), codes


def mode_figures(mode: str, n: int, runs: List[tuple]) -> Dict:
    """Pool the `runs` (results of `run_graph`) of one mode into its figures."""
    latencies = [ms['plan'] for run in runs for ms in run[0]]
    first10 = [ms['plan'] for run in runs for ms in run[0][:10]]
    gaps = [ms for run in runs for ms in run[1]]
    parts = {part: [ms[part] for run in runs for ms in run[0]]
             for part in ('decision', 'gate', 'replan', 'delivery')}
    return {'mode': mode, 'requests': n, 'rounds': len(runs), 'new_decisions': len(latencies),
            'plan_latency_ms_p50': round(percentile(latencies, 50), 2),
            'plan_latency_ms_p95': round(percentile(latencies, 95), 2),
            'plan_latency_ms_max': round(max(latencies), 2) if latencies else float('nan'),
            # The gate compares each request with every accepted text: history grows by one
            # per request, so the first requests show the cost with a short history.
            'plan_latency_ms_p50_first10': round(percentile(first10, 50), 2),
            'plan_latency_ms_p95_first10': round(percentile(first10, 95), 2),
            'plan_latency_ms_each': [round(x, 1) for x in latencies],
            # where it went: publish -> decision at the probe, and the plan latency split
            # by the nodes' stamps (see GraphProbe.plan_latency)
            **{f'{part}_ms_{q}': round(percentile(values, int(q[1:])), 2)
               for part, values in parts.items() for q in ('p50', 'p95')},
            **_gap_figures(gaps), 'boundary_gaps_ms_each': [round(x, 2) for x in gaps],
            'exit_codes': [run[2] for run in runs]}


def bench_demo(folder: str) -> Dict[str, float]:
    """Run planner-demo --no-snapshots --camera-rate 0 as a child; return peak RSS, wall time."""
    import domain_coordinator

    # Its own domain, on localhost: another graph on the machine's default domain would
    # answer the demo's topics (two executors carrying out one plan).
    with domain_coordinator.domain_id() as domain, \
            open(os.path.join(folder, 'demo.log'), 'w', encoding='utf-8') as log:
        env = dict(os.environ, ROS_DOMAIN_ID=str(domain),
                   ROS_AUTOMATIC_DISCOVERY_RANGE='LOCALHOST')
        env.pop('ROS_LOCALHOST_ONLY', None)
        started = time.monotonic()
        code = subprocess.call([sys.executable, '-m', 'planner_pkg.tools.demo', '--no-snapshots',
                                '--camera-rate', '0', '--out', os.path.join(folder, 'demo')],
                               stdout=log, stderr=subprocess.STDOUT, env=env)
        wall = time.monotonic() - started
    peak_kib = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
    steps = []
    timeline = os.path.join(folder, 'demo', 'timeline.json')
    if os.path.exists(timeline):
        with open(timeline, encoding='utf-8') as stream:
            steps = [(e['stamp'], e['wall_time'], e['plan_revision'], e['step_index'])
                     for e in json.load(stream) if e.get('kind') == 'step']
    return {'demo_exit_code': code, 'demo_wall_s': round(wall, 1),
            'demo_peak_rss_mib': round(peak_kib / 1024.0, 1),
            **_gap_figures(_boundary_gaps(steps), 'demo_gap')}


def main(argv=None) -> None:
    """Run the benchmarks and print (and optionally write) the figures as JSON."""
    parser = argparse.ArgumentParser(prog='bench_graph', description=__doc__.split('\n')[0])
    parser.add_argument('--requests', type=int, default=100)
    parser.add_argument('--demo', action='store_true', help='also measure planner-demo')
    parser.add_argument('--mode', choices=tuple(MODE_SETS) + tuple(MODES), default='both',
                        help='processes, bringup, one_process; both (default: processes and '
                        'bringup) or all')
    parser.add_argument('--rounds', type=int, default=1,
                        help='run each mode this many times, the modes taking turns, and pool '
                        'the figures (one run gives 59 step pairs per mode)')
    parser.add_argument('--out', default='', help='folder for results.json and the logs')
    parser.add_argument('--with', dest='extra', action='append', default=[],
                        metavar='NODE', help='also run this node as its own process (e.g. '
                        'recorder, console), to measure the graph with it running')
    options = parser.parse_args(argv)
    folder = options.out or tempfile.mkdtemp(prefix='bench_graph_')
    os.makedirs(folder, exist_ok=True)
    results: Dict = {'loadavg': _loadavg()}
    if options.demo:
        results.update(bench_demo(folder))  # first: RUSAGE_CHILDREN keeps the maximum
    modes = MODE_SETS.get(options.mode, (options.mode,))
    runs: Dict[str, List[tuple]] = {mode: [] for mode in modes}
    for _ in range(max(1, options.rounds)):
        for mode in modes:   # in turns, so a change of the machine's load hits every mode
            runs[mode].append(run_graph(options.requests, folder, mode, options.extra))
    for mode in modes:
        results[mode] = dict(mode_figures(mode, options.requests, runs[mode]),
                             **{'with': list(options.extra)})
    results['loadavg_after'] = _loadavg()
    with open(os.path.join(folder, 'results.json'), 'w', encoding='utf-8') as out:
        json.dump(results, out, indent=2)
    print(json.dumps(results, indent=2))
    for mode in modes:
        r = results[mode]
        print(f'{mode:>11}: step-to-step gap p50 {r["boundary_overhead_ms_p50"]:.1f} ms, '
              f'p95 {r["boundary_overhead_ms_p95"]:.1f} ms, '
              f'max {r["boundary_overhead_ms_max"]:.1f} ms '
              f'({r["boundary_overhead_pairs"]} pairs); '
              'feedback -> plan p50 '
              f'{r["plan_latency_ms_p50"]:.0f} ms, p95 {r["plan_latency_ms_p95"]:.0f} ms '
              f'(p50 gate {r["gate_ms_p50"]:.0f}, replanner {r["replan_ms_p50"]:.0f}, '
              f'delivery {r["delivery_ms_p50"]:.0f} ms)')
    if options.demo:
        print(f'planner-demo: step-to-step gap p50 {results["demo_gap_ms_p50"]:.1f} ms, '
              f'p95 {results["demo_gap_ms_p95"]:.1f} ms, max {results["demo_gap_ms_max"]:.1f} '
              f'ms ({results["demo_gap_pairs"]} pairs); {results["demo_wall_s"]} s, peak RSS '
              f'{results["demo_peak_rss_mib"]} MiB')
    print(f'load average {results["loadavg"]} -> {results["loadavg_after"]}; '
          f'logs and results.json in {folder}')


def _loadavg() -> str:
    with open('/proc/loadavg', encoding='utf-8') as stream:
        return ' '.join(stream.read().split()[:3])


if __name__ == '__main__':
    main()
