"""Benchmark the node graph across processes (scripted LLM, in-memory world).

    python -m planner_pkg.tools.bench_graph [--requests 100] [--demo] [--out DIR]

1. Feedback -> new /plan latency: the real executor, replanner, semantic_gate and summarizer
   run as separate processes on an isolated domain; a probe sends `--requests` distinct new
   requests one at a time and times publish -> the /plan for that preference revision.
2. /action_done -> next action start: from the executor's own /action_done stamps
   (start of a step = its stamp minus its wall_time), over the consecutive steps of the first
   plan, before any request arrives (a replan makes the executor wait at the boundary on
   purpose, which is not overhead).
3. With --demo: peak resident memory (max RSS) and wall time of `planner-demo --no-snapshots`,
   the whole graph in one process on the real PyBullet world.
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
from typing import Dict, List

import yaml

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


def bench_latency(n: int, folder: str) -> Dict[str, float]:
    """Run the graph as processes and measure feedback -> plan and boundary overhead."""
    import domain_coordinator
    from planner_msgs.msg import ActionDone, GateDecision, Plan
    import rclpy
    from rclpy.executors import SingleThreadedExecutor
    from std_msgs.msg import String

    from planner_pkg.nodes.common import (
        ACTION_DONE_QOS,
        FEEDBACK_QOS,
        GATE_QOS,
        STATE_QOS,
        TOPIC_ACTION_DONE,
        TOPIC_FEEDBACK,
        TOPIC_GATE,
        TOPIC_PLAN,
    )

    scripted = _scripted(folder)
    names = '[' + ', '.join(OBJECTS) + ']'
    specs = {
        'executor': ['sim:=fake', f'objects:={names}',
                     f'receptacles:=[{", ".join(RECEPTACLES)}]', 'fake_step_time:=0.05'],
        'replanner': ['backend:=scripted', f'scripted_file:={scripted}'],
        'semantic_gate': ['rate_limit:=0'],
        'summarizer': ['backend:=scripted', f'scripted_file:={scripted}',
                       'examples:=[toy -> storage box, novel -> shelf]'],
    }
    with domain_coordinator.domain_id() as domain:
        env = dict(os.environ, ROS_DOMAIN_ID=str(domain),
                   ROS_AUTOMATIC_DISCOVERY_RANGE='LOCALHOST')
        env.pop('ROS_LOCALHOST_ONLY', None)
        procs = []
        for name, params in specs.items():
            cmd = [sys.executable, '-m', f'planner_pkg.nodes.{name}', '--ros-args']
            for p in params:
                cmd += ['-p', p]
            log = open(os.path.join(folder, f'{name}.log'), 'w', encoding='utf-8')
            procs.append(subprocess.Popen(cmd, env=env, stdout=log, stderr=subprocess.STDOUT))
        context = rclpy.Context()
        rclpy.init(context=context, domain_id=domain)
        node = rclpy.create_node('bench_probe', context=context)
        executor = SingleThreadedExecutor(context=context)
        executor.add_node(node)
        plans: List = []
        decisions: List = []
        done: List = []
        node.create_subscription(Plan, TOPIC_PLAN, lambda m: plans.append((time.monotonic(), m)),
                                 STATE_QOS)
        node.create_subscription(GateDecision, TOPIC_GATE, decisions.append, GATE_QOS)
        node.create_subscription(ActionDone, TOPIC_ACTION_DONE, done.append, ACTION_DONE_QOS)
        pub = node.create_publisher(String, TOPIC_FEEDBACK, FEEDBACK_QOS)

        def spin_until(pred, timeout):
            deadline = time.monotonic() + timeout
            while not pred() and time.monotonic() < deadline:
                executor.spin_once(timeout_sec=0.01)
            return pred()

        try:
            if not spin_until(lambda: plans and pub.get_subscription_count() > 0, 90):
                raise RuntimeError('the graph did not come up within 90 s')
            last = len(OBJECTS) - 1  # the probe may join after the first steps: wait for the last
            if not spin_until(lambda: any(d.step_index == last for d in done), 120):
                raise RuntimeError('the first plan did not finish within 120 s')
            steady = list(done)
            latencies = []
            for text in requests(n):
                seen = len(decisions)
                sent = time.monotonic()
                pub.publish(String(data=text))
                if not spin_until(lambda seen=seen: len(decisions) > seen, 10):
                    raise RuntimeError('no gate decision within 10 s')
                decision = decisions[seen]
                if decision.decision != 'new':
                    continue
                wanted = decision.preference_revision
                if not spin_until(lambda w=wanted: plans[-1][1].preference_revision >= w, 10):
                    raise RuntimeError('no plan within 10 s')
                arrived = next(t for t, m in plans if m.preference_revision >= wanted)
                latencies.append((arrived - sent) * 1000.0)
            spin_until(lambda: False, 1.0)
        finally:
            for proc in procs:
                proc.send_signal(signal.SIGINT)
            codes = [proc.wait(timeout=20) for proc in procs]
            executor.shutdown()
            node.destroy_node()
            rclpy.try_shutdown(context=context)

    def stamp(msg) -> float:
        return msg.header.stamp.sec + msg.header.stamp.nanosec * 1e-9

    gaps = [(stamp(nxt) - nxt.wall_time - stamp(prev)) * 1000.0
            for prev, nxt in zip(steady, steady[1:])
            if nxt.plan_revision == prev.plan_revision
            and nxt.step_index == prev.step_index + 1]
    return {'requests': n, 'new_decisions': len(latencies),
            'plan_latency_ms_p50': round(percentile(latencies, 50), 2),
            'plan_latency_ms_p95': round(percentile(latencies, 95), 2),
            'plan_latency_ms_max': round(max(latencies), 2) if latencies else float('nan'),
            # The gate compares each request with every accepted text: history grows by one
            # per request, so the first requests show the cost with a short history.
            'plan_latency_ms_p50_first10': round(percentile(latencies[:10], 50), 2),
            'plan_latency_ms_p95_first10': round(percentile(latencies[:10], 95), 2),
            'plan_latency_ms_each': [round(x, 1) for x in latencies],
            'boundary_overhead_ms_p50': round(percentile(gaps, 50), 3),
            'boundary_overhead_ms_p95': round(percentile(gaps, 95), 3),
            'boundary_pairs': len(gaps), 'exit_codes': codes}


def bench_demo(folder: str) -> Dict[str, float]:
    """Run planner-demo --no-snapshots as a child; return its peak RSS and wall time."""
    started = time.monotonic()
    with open(os.path.join(folder, 'demo.log'), 'w', encoding='utf-8') as log:
        code = subprocess.call([sys.executable, '-m', 'planner_pkg.tools.demo', '--no-snapshots',
                                '--out', os.path.join(folder, 'demo')], stdout=log,
                               stderr=subprocess.STDOUT)
    wall = time.monotonic() - started
    peak_kib = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
    return {'demo_exit_code': code, 'demo_wall_s': round(wall, 1),
            'demo_peak_rss_mib': round(peak_kib / 1024.0, 1)}


def main(argv=None) -> None:
    """Run the benchmarks and print (and optionally write) the figures as JSON."""
    parser = argparse.ArgumentParser(prog='bench_graph', description=__doc__.split('\n')[0])
    parser.add_argument('--requests', type=int, default=100)
    parser.add_argument('--demo', action='store_true', help='also measure planner-demo')
    parser.add_argument('--out', default='', help='folder for results.json and the logs')
    options = parser.parse_args(argv)
    folder = options.out or tempfile.mkdtemp(prefix='bench_graph_')
    os.makedirs(folder, exist_ok=True)
    results = {}
    if options.demo:
        results.update(bench_demo(folder))  # first: RUSAGE_CHILDREN keeps the maximum
    results.update(bench_latency(options.requests, folder))
    with open(os.path.join(folder, 'results.json'), 'w', encoding='utf-8') as out:
        json.dump(results, out, indent=2)
    print(json.dumps(results, indent=2))
    print(f'logs and results.json in {folder}')


if __name__ == '__main__':
    main()
