"""Stopping a node: Ctrl-C or SIGTERM while it is busy taking messages ends with status 0.

A ROS user stops nodes with Ctrl-C and launch escalates to SIGTERM; a supervisor reads a
non-zero status as a crash. Each child here is flooded with messages, so the signal lands
while rclpy is taking one, the moment at which a stop used to fail with a RuntimeError.
"""

from __future__ import annotations

import contextlib
import os
import random
import signal
import subprocess
import sys
import threading
import time

from planner_msgs.msg import PlacementStep, Plan
import pytest
import rclpy
from rosenv import child_env, isolated_domain

from planner_pkg.nodes.common import event_qos

HERE = os.path.dirname(os.path.abspath(__file__))
ROUNDS = 10


def start_sink(domain: int) -> subprocess.Popen:
    child = subprocess.Popen([sys.executable, os.path.join(HERE, 'signal_node.py')],
                             env=child_env(domain), stdout=subprocess.PIPE,
                             stderr=subprocess.PIPE, text=True)
    line = child.stdout.readline()
    assert line.strip() == 'up', f'sink did not start: {line!r} {child.stderr.read()}'
    return child


def flood(domain: int, stop: threading.Event) -> None:
    """Publish as fast as this process can until `stop`, once the sink is matched."""
    context = rclpy.Context()
    rclpy.init(context=context, domain_id=domain)
    node = rclpy.create_node('signal_flooder', context=context)
    try:
        pub = node.create_publisher(Plan, '/signal_flood', event_qos(1000))
        msg = Plan(steps=[PlacementStep(object_name=f'object {i}', receptacle='shelf')
                          for i in range(300)])
        while not stop.is_set():
            pub.publish(msg)
    finally:
        node.destroy_node()
        rclpy.try_shutdown(context=context)


def matched(domain: int, timeout: float = 30.0) -> bool:
    """Wait until the sink's subscription is visible on `domain`."""
    context = rclpy.Context()
    rclpy.init(context=context, domain_id=domain)
    node = rclpy.create_node('signal_probe', context=context)
    try:
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            if node.count_subscribers('/signal_flood'):
                return True
            time.sleep(0.05)  # discovery: polled, bounded by the deadline
        return False
    finally:
        node.destroy_node()
        rclpy.try_shutdown(context=context)


@pytest.mark.parametrize('signum', [signal.SIGINT, signal.SIGTERM], ids=['SIGINT', 'SIGTERM'])
def test_a_busy_node_stops_cleanly_on_a_signal(signum):
    rng = random.Random(signum)
    with isolated_domain() as domain:
        codes = []
        for _ in range(ROUNDS):
            child = start_sink(domain)
            stop = threading.Event()
            assert matched(domain), 'the sink never appeared on the graph'
            publisher = threading.Thread(target=flood, args=(domain, stop), daemon=True)
            publisher.start()
            try:
                time.sleep(rng.uniform(0.3, 0.8))  # let the flood reach the sink, at random
                child.send_signal(signum)
                code = child.wait(timeout=20)
            finally:
                stop.set()
                publisher.join(timeout=10)
                if child.poll() is None:
                    child.kill()
            codes.append((code, child.stderr.read()[-2000:]))
        failed = [(code, err) for code, err in codes if code != 0]
        assert not failed, f'{len(failed)} of {ROUNDS} stops failed: {failed[:2]}'



@contextlib.contextmanager
def sink_logging_to(err, **env):
    """Run signal_node.py with its stderr in `err`; yield it once up; kill it if still alive."""
    with isolated_domain() as domain, open(err, 'w', encoding='utf-8') as stream:
        child = subprocess.Popen([sys.executable, os.path.join(HERE, 'signal_node.py')],
                                 env=dict(child_env(domain), **env), stdout=subprocess.PIPE,
                                 stderr=stream, text=True)
        try:
            assert child.stdout.readline().strip() == 'up'
            yield child
        finally:
            if child.poll() is None:
                child.kill()


def test_sigusr1_prints_every_threads_stack_and_the_node_keeps_running(tmp_path):
    """How a stuck node is diagnosed: `kill -USR1 <pid>` (the graph tests do it on a hang)."""
    err = tmp_path / 'sink.err'
    with sink_logging_to(err) as child:
        child.send_signal(signal.SIGUSR1)
        deadline = time.monotonic() + 20
        while 'most recent call first' not in err.read_text() and time.monotonic() < deadline:
            time.sleep(0.05)  # polling the child's stderr file, bounded
        assert child.poll() is None, 'SIGUSR1 stopped the node'
        child.send_signal(signal.SIGINT)
        code = child.wait(timeout=20)
    dump = err.read_text()
    assert 'most recent call first' in dump and 'run_node' in dump, dump  # building or spinning
    assert code == 0


def test_a_node_whose_clean_up_never_ends_still_exits_and_says_why(tmp_path):
    err = tmp_path / 'sink.err'
    with sink_logging_to(err, SIGNAL_NODE_STUCK='1') as child:
        child.send_signal(signal.SIGINT)
        code = child.wait(timeout=30)
    dump = err.read_text()
    assert code == 0
    assert 'clean-up did not finish within 1 s' in dump and 'destroy_node' in dump, dump
