"""`bringup` as shipped: the executor in its own child process, the other nodes in bringup's.

One command still runs the whole graph: it tidies, the child gets bringup's ROS arguments (a
namespace here), Ctrl-C stops both cleanly, and an executor that cannot start stops bringup
with its exit code.
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from typing import List

import rclpy
from rclpy.executors import SingleThreadedExecutor
import rosenv
from test_graph_loop import OBJECTS, RECEPTACLES, Probe, name_list, scripted_file

NAMESPACE = '/gap_test'
GRAPH = ('executor', 'replanner', 'semantic_gate', 'summarizer')


def _bringup(folder: str, *params: str) -> subprocess.Popen:
    cmd = [sys.executable, '-m', 'planner_pkg.nodes.bringup', '--ros-args',
           '-r', f'__ns:={NAMESPACE}', '-p', 'sim:=fake', '-p', f'objects:={name_list(OBJECTS)}',
           '-p', f'receptacles:={name_list(RECEPTACLES)}', '-p', 'fake_step_time:=0.1',
           '-p', 'backend:=scripted', '-p', f'scripted_file:={scripted_file(folder)}',
           '-p', 'rate_limit:=0', '-p', f'state_dir:={os.path.join(folder, "state")}',
           '-p', f'examples:={name_list(["toy train -> storage box", "novel -> shelf"])}']
    for param in params:
        cmd += ['-p', param]
    log = open(os.path.join(folder, 'bringup.log'), 'w', encoding='utf-8')
    return subprocess.Popen(cmd, env=rosenv.child_env(int(os.environ['ROS_DOMAIN_ID'])),
                            stdout=log, stderr=subprocess.STDOUT)


def _log(folder: str) -> str:
    with open(os.path.join(folder, 'bringup.log'), encoding='utf-8') as stream:
        return stream.read()[-4000:]


def _children(pid: int) -> List[int]:
    out = []
    for entry in filter(str.isdigit, os.listdir('/proc')):
        try:
            with open(f'/proc/{entry}/stat', encoding='utf-8') as stat:
                fields = stat.read().rpartition(')')[2].split()
        except (FileNotFoundError, ProcessLookupError):
            continue   # a process that ended meanwhile
        if int(fields[1]) == pid and fields[0] != 'Z':
            out.append(int(entry))
    return out


def _cmdline(pid: int) -> List[str]:
    with open(f'/proc/{pid}/cmdline', 'rb') as stream:
        return stream.read().decode().split('\0')


def test_bringup_tidies_with_the_executor_as_its_child_and_stops_both_on_sigint(tmp_path):
    folder = str(tmp_path)
    proc = _bringup(folder)
    context = rclpy.Context()
    rclpy.init(context=context)
    probe = Probe(context, namespace=NAMESPACE)
    executor = SingleThreadedExecutor(context=context)
    executor.add_node(probe)

    def spin_until(predicate, timeout: float, what: str) -> None:
        deadline = time.monotonic() + timeout
        while not predicate():
            assert proc.poll() is None, 'bringup exited early\n' + _log(folder)
            assert time.monotonic() < deadline, f'no {what} in {timeout:g} s\n' + _log(folder)
            executor.spin_once(timeout_sec=0.05)

    try:
        spin_until(lambda: {(n, NAMESPACE) for n in GRAPH}
                   <= set(probe.get_node_names_and_namespaces()), 120, 'graph in the namespace')
        spin_until(lambda: {d.object_name for d in probe.log['done'] if d.success}
                   == set(OBJECTS), 120, 'tidied scene')
        children = _children(proc.pid)
        commands = {pid: _cmdline(pid) for pid in children}
        arms = [pid for pid, cmd in commands.items() if 'planner_pkg.nodes.executor' in cmd]
        assert len(arms) == 1, commands     # beside the console (a companion: test_companions)
        cmd = commands[arms[0]]
        assert 'planner_pkg.nodes.child' in cmd and f'__ns:={NAMESPACE}' in cmd, cmd
        proc.send_signal(signal.SIGINT)
        assert proc.wait(timeout=60) == 0, _log(folder)
        left = [pid for pid in children if os.path.exists(f'/proc/{pid}')
                and _cmdline(pid) == commands[pid]]
        assert not left, f'children outlived bringup: {[commands[p] for p in left]}'
    finally:
        if proc.poll() is None:
            proc.kill()
        executor.shutdown()
        probe.destroy_node()
        rclpy.try_shutdown(context=context)


def test_an_executor_that_cannot_start_stops_bringup_with_its_exit_code(tmp_path):
    folder = str(tmp_path)
    proc = _bringup(folder, 'replan_wait:=-1.0')
    try:
        code = proc.wait(timeout=180)
    finally:
        if proc.poll() is None:
            proc.kill()
    log = _log(folder)
    assert code == 2, log
    assert 'executor: cannot start' in log and 'replan_wait' in log, log
    assert 'the executor process ended (exit code 2)' in log, log
