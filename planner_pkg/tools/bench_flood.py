"""Flood the real semantic_gate with distinct requests; count answers and watch its memory.

    python -m planner_pkg.tools.bench_flood [--requests 1000] [--rate 100] [--rate-limit -1]
                                            [--queue-size 200] [--out DIR]

The gate runs as its own process on an isolated domain with a fresh state directory; a
probe publishes the example summary (as the summarizer does), waits for `ready` on
/gate_status, then sends `--requests` distinct requests at `--rate` per second and waits
until each has its /gate_decision. It reports requests answered, missing and answered
twice, the reasons, publish -> decision latency, and the gate's resident memory (VmRSS)
before and after the flood and its peak (VmHWM). `--rate-limit -1` keeps the gate config's
limiter (30 per 10 s), 0 turns it off so every request reaches a full decision.
"""

from __future__ import annotations

import argparse
import collections
import json
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from typing import Any, Dict, List

from planner_pkg.tools.bench_graph import percentile, requests
from planner_pkg.tools.graph_probe import GraphProbe

SUMMARY = ('Put the toys in the storage box, the books on the shelf, the cups on the tray and '
           'everything else in the bin.')


def memory_kb(pid: int) -> Dict[str, int]:
    """Return VmRSS and VmHWM (peak) of process `pid`, in kB."""
    out = {}
    with open(f'/proc/{pid}/status', encoding='utf-8') as status:
        for line in status:
            key, _, value = line.partition(':')
            if key in ('VmRSS', 'VmHWM'):
                out[key] = int(value.split()[0])
    return out


class FloodProbe(GraphProbe):
    """The benchmark's node: publishes the summary and the flood, records answers and status."""

    def __init__(self, domain: int) -> None:
        from planner_msgs.msg import PlannerStatus
        from planner_msgs.msg import Preference as PreferenceMsg

        from planner_pkg.core.types import Preference
        from planner_pkg.nodes import common
        from planner_pkg.nodes.conversions import preference_to_msg

        super().__init__(domain)
        self.status: List[Any] = []
        self.node.create_subscription(PlannerStatus, common.TOPIC_GATE_STATUS,
                                      self.status.append, common.STATE_QOS)
        self.summary = self.node.create_publisher(PreferenceMsg, common.TOPIC_PREFERENCE,
                                                  common.STATE_QOS)
        self.summary.publish(preference_to_msg(Preference(SUMMARY, history=[SUMMARY])))

    @property
    def answers(self) -> List[Any]:
        """Return (arrival time, decision) pairs, in arrival order."""
        return list(zip(self.decision_times, self.decisions))

    def ready(self) -> bool:
        """Return True once the gate said ready and listens to the probe."""
        return (any(s.state == 'ready' for s in self.status)
                and self.pub.get_subscription_count() > 0)

    def flood(self, texts: List[str], rate: float) -> Dict[str, float]:
        """Publish `texts` at `rate` per second; return text -> publish time."""
        sent: Dict[str, float] = {}
        started = time.monotonic()
        for i, text in enumerate(texts):
            due = started + i / rate
            self.spin_until(lambda: time.monotonic() >= due, 10)  # noqa: B023
            sent[text] = time.monotonic()
            self.pub.publish(self.message(data=text))
        return sent


def _start_gate(folder: str, domain: int, rate_limit: int, queue_size: int) -> subprocess.Popen:
    env = dict(os.environ, ROS_DOMAIN_ID=str(domain), ROS_AUTOMATIC_DISCOVERY_RANGE='LOCALHOST',
               PLANNER_STATE_DIR=os.path.join(folder, 'state'))
    env.pop('ROS_LOCALHOST_ONLY', None)
    cmd = [sys.executable, '-m', 'planner_pkg.nodes.semantic_gate', '--ros-args',
           '-p', f'rate_limit:={rate_limit}', '-p', f'queue_size:={queue_size}']
    log = open(os.path.join(folder, 'semantic_gate.log'), 'w', encoding='utf-8')
    return subprocess.Popen(cmd, env=env, stdout=log, stderr=subprocess.STDOUT)


def summarise(texts: List[str], sent: Dict[str, float], answers: List[Any]) -> Dict[str, Any]:
    """Count answers per request and time the decided ones."""
    by_text: Dict[str, List[Any]] = collections.defaultdict(list)
    for arrived, msg in answers:
        by_text[msg.text].append((arrived, msg))
    reasons = collections.Counter(msg.reason for _, msg in answers)
    latencies = [(by_text[t][0][0] - sent[t]) * 1000.0 for t in texts
                 if by_text.get(t) and by_text[t][0][1].reason != 'overloaded']
    return {'requests': len(texts), 'answered': sum(1 for t in texts if by_text.get(t)),
            'missing': sum(1 for t in texts if not by_text.get(t)),
            'answered_twice': sum(1 for t in texts if len(by_text.get(t, [])) > 1),
            'unasked_answers': sum(len(v) for k, v in by_text.items() if k not in sent),
            'reasons': dict(reasons),
            'decision_latency_ms_p50': round(percentile(latencies, 50), 1),
            'decision_latency_ms_p95': round(percentile(latencies, 95), 1),
            'decision_latency_ms_max': round(max(latencies), 1) if latencies else None}


def run(options: argparse.Namespace, folder: str) -> Dict[str, Any]:
    """Start the gate, flood it, and return the figures."""
    import domain_coordinator

    with domain_coordinator.domain_id() as domain:
        gate = _start_gate(folder, domain, options.rate_limit, options.queue_size)
        probe = FloodProbe(domain)
        try:
            if not probe.spin_until(probe.ready, 120):
                raise RuntimeError(f'the gate was not ready within 120 s (see {folder})')
            before = memory_kb(gate.pid)
            load = open('/proc/loadavg', encoding='utf-8').read().split()[:3]
            texts = requests(options.requests)
            started = time.monotonic()
            sent = probe.flood(texts, options.rate)
            flood_s = time.monotonic() - started
            probe.spin_until(lambda: len(probe.decisions) >= len(texts), options.drain_timeout)
            drained_s = time.monotonic() - started
            after = memory_kb(gate.pid)
        finally:
            gate.send_signal(signal.SIGINT)
            code = gate.wait(timeout=30)
            probe.close()
    result = summarise(texts, sent, probe.answers)
    result.update({'rate_per_s': options.rate, 'rate_limit': options.rate_limit,
                   'queue_size': options.queue_size, 'flood_s': round(flood_s, 2),
                   'all_answered_after_s': round(drained_s, 2),
                   'rss_before_mb': round(before['VmRSS'] / 1024, 1),
                   'rss_after_mb': round(after['VmRSS'] / 1024, 1),
                   'rss_growth_mb': round((after['VmRSS'] - before['VmRSS']) / 1024, 1),
                   'rss_peak_mb': round(after['VmHWM'] / 1024, 1), 'gate_exit_code': code,
                   'loadavg_before': load})
    return result


def main(args=None) -> None:
    """Run the flood benchmark; print the figures as JSON (and write DIR/results.json)."""
    parser = argparse.ArgumentParser(prog='bench_flood', description=__doc__.split('\n')[0])
    parser.add_argument('--requests', type=int, default=1000)
    parser.add_argument('--rate', type=float, default=100.0, help='requests per second')
    parser.add_argument('--rate-limit', type=int, default=-1,
                        help="the gate's rate_limit parameter (-1: its config, 0: off)")
    parser.add_argument('--queue-size', type=int, default=200)
    parser.add_argument('--drain-timeout', type=float, default=300.0)
    parser.add_argument('--out', default='', help='folder for results.json and the gate log')
    options = parser.parse_args(args)
    folder = options.out or tempfile.mkdtemp(prefix='bench_flood-')
    os.makedirs(folder, exist_ok=True)
    result = run(options, folder)
    with open(os.path.join(folder, 'results.json'), 'w', encoding='utf-8') as out:
        json.dump(result, out, indent=2)
    print(json.dumps(result, indent=2))
    if not options.out:
        shutil.rmtree(os.path.join(folder, 'state'), ignore_errors=True)
    ok = result['missing'] == 0 and result['answered_twice'] == 0
    sys.exit(0 if ok else 1)


if __name__ == '__main__':
    main()
