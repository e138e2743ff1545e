"""`bringup`: the whole graph from one command: summarizer, semantic gate, replanner, executor.

With no arguments it loads config/planner.yaml (installed share directory first, then the
source tree), the default scene and the default example placements, starts tidying, and keeps
listening on /user_feedback until Ctrl-C. ROS arguments are passed through after the default
file, so `bringup --ros-args --params-file my.yaml` (keyed by node name) overrides it.
`bringup record:=true` also records every topic into runs/rec-<timestamp>/bag (the recorder
in a process of its own, closed on Ctrl-C); off by default.

The summarizer, semantic gate and replanner share this process (one SingleThreadedExecutor);
the executor, which owns the world and runs the arm, is a child process started with the same
ROS arguments (`child.NodeProcess`), so no other node's Python work holds up its steps (the
GIL; see `planner_pkg.nodes.child`). If the executor process ends, bringup stops with its exit
code; Ctrl-C stops both, the step in progress first. `--single-process` runs all four nodes in
this process instead (how it was before; the benchmark's `one_process` mode).
"""

from __future__ import annotations

import sys
from typing import Dict, List, Optional, Sequence, Tuple

import rclpy
from rclpy.executors import ExternalShutdownException, SingleThreadedExecutor
from rclpy.node import Node

from planner_pkg.nodes.child import NodeProcess, ros_args_only
from planner_pkg.nodes.common import (
    EXIT_BAD_START,
    SPIN_WAKE,
    default_params_file,
    freeze_heap,
    stopped_by_signal,
    wants_help,
)
from planner_pkg.nodes.companions import (
    finish_recording,
    start_console,
    start_recorder,
    stop_console,
    take_companions,
)
from planner_pkg.nodes.log_bridge import bridge_logging, quiet_libraries
from planner_pkg.nodes.recorder import default_output

NODE_ORDER = ('executor', 'replanner', 'semantic_gate', 'summarizer')
SHARED = NODE_ORDER[1:]   # the nodes that share the process; the executor is a child
EXECUTOR_MODULE = 'planner_pkg.nodes.executor'
SINGLE_PROCESS = '--single-process'
# Which node logs the core's records in one process: the node that owns that part.
LOG_ROUTES = {'': 'replanner', 'planner_pkg.gate': 'semantic_gate',
              'planner_pkg.runtime.sequencer': 'executor', 'sim_bridge': 'executor'}


def graph_args(args: Optional[Sequence[str]], params_file: Optional[str] = None,
               extra: Sequence[str] = ()) -> List[str]:
    """Return rclpy.init arguments: the default params file, `extra`, then the caller's.

    Later ROS arguments win, so the caller's own `--ros-args` override both.
    """
    argv = list(sys.argv if args is None else args)
    program, rest = (argv[:1], argv[1:]) if args is None else ([], argv)
    head = ['--ros-args', '--params-file', params_file or default_params_file(), '--']
    if extra:
        head += list(extra) + (['--'] if extra[0] == '--ros-args' else [])
    return program + head + rest


def build_nodes(context=None, include: Sequence[str] = NODE_ORDER,
                **overrides) -> Dict[str, Node]:
    """Create the graph's nodes in `context`; `overrides[name]` are constructor kwargs."""
    from planner_pkg.nodes.executor import ExecutorNode
    from planner_pkg.nodes.replanner import ReplannerNode
    from planner_pkg.nodes.semantic_gate import SemanticGateNode
    from planner_pkg.nodes.summarizer import SummarizerNode

    classes = {'executor': ExecutorNode, 'replanner': ReplannerNode,
               'semantic_gate': SemanticGateNode, 'summarizer': SummarizerNode}
    nodes: Dict[str, Node] = {}
    try:
        for name in include:
            kwargs = dict(overrides.get(name, {}))
            if context is not None:
                kwargs['context'] = context
            nodes[name] = classes[name](**kwargs)
    except Exception:
        destroy_nodes(nodes)
        raise
    fallback = next(iter(nodes.values()), None)
    if fallback is not None:
        bridge_logging({prefix: nodes.get(name, fallback).get_logger()
                        for prefix, name in LOG_ROUTES.items()})
    return nodes


def destroy_nodes(nodes: Dict[str, Node]) -> None:
    """Destroy nodes in reverse start order (the executor last: it finishes its step)."""
    for name in reversed(list(nodes)):
        nodes[name].destroy_node()


def start_executor(ros_args: Sequence[str]) -> NodeProcess:
    """Start the executor as its own process with the ROS arguments of `ros_args`."""
    return NodeProcess(EXECUTOR_MODULE, ros_args_only(ros_args)).start()


def spin_graph(executor: SingleThreadedExecutor, child: Optional[NodeProcess]) -> Optional[int]:
    """Spin until shutdown, Ctrl-C or the end of `child`; return its exit code if it ended."""
    while executor.context.ok():
        if child is not None and not child.alive:
            return child.returncode
        executor.spin_once(timeout_sec=SPIN_WAKE)
    return None


def split_args(args: Optional[Sequence[str]]) -> Tuple[bool, List[str]]:
    """Return (`--single-process` given, rclpy.init arguments with the default params file)."""
    argv = list(sys.argv if args is None else args)
    program, rest = (argv[:1], argv[1:]) if args is None else ([], argv)
    single = SINGLE_PROCESS in rest
    return single, program + graph_args([a for a in rest if a != SINGLE_PROCESS])


def child_ended(code: int, program: str = 'bringup') -> SystemExit:
    """Say that the executor process ended under the graph; return the exit to raise."""
    print(f'{program}: the executor process ended (exit code {code}); stopping the graph',
          file=sys.stderr)
    return SystemExit(code if code > 0 else 1)


def main(args=None) -> None:
    """Run the whole graph until Ctrl-C: three nodes here, the executor as a child."""
    if wants_help(args, 'bringup', 'the summarizer, semantic_gate and replanner in one '
                  'process (SingleThreadedExecutor), the executor as its own child process, '
                  'configured by config/planner.yaml (--single-process: all four in one), '
                  'and the web console in a process of its own (console:=false: without it; '
                  'console_port:=N, default 8080); record:=true also records every topic '
                  '(rosbag2, MCAP)'):
        return
    try:  # before rcl, which would take record:= for an old-style remap rule
        wanted, argv = take_companions(sys.argv[1:] if args is None else args, record=False)
    except ValueError as exc:
        print(f'bringup: {exc}', file=sys.stderr)
        raise SystemExit(EXIT_BAD_START) from None
    single, ros_args = split_args(argv)
    quiet_libraries()
    output = default_output()
    recorder = start_recorder(output, argv) if wanted.record else None
    rclpy.init(args=ros_args)
    bridge_logging({'': rclpy.logging.get_logger('bringup')})
    child = None if single else start_executor(ros_args)
    nodes: Dict[str, Node] = {}
    executor = SingleThreadedExecutor()   # no callback blocks (see gate_requests)
    console = None
    ended: Optional[int] = None
    try:
        try:
            nodes = build_nodes(include=NODE_ORDER if single else SHARED)
        except Exception as exc:  # noqa: BLE001 - every start-up failure is one line
            print(f'bringup: cannot start: {exc}', file=sys.stderr)
            raise SystemExit(EXIT_BAD_START) from None
        for node in nodes.values():
            executor.add_node(node)
        freeze_heap()
        if wanted.console:
            console = start_console(argv, wanted.port)
        where = 'in this process' if single else f'as process {child.pid}'
        ways = f'the console (http://127.0.0.1:{wanted.port}) or ' if wanted.console else ''
        rclpy.logging.get_logger('bringup').info(
            f'graph running (executor {where}); send requests with {ways}`say "..."`; '
            'Ctrl-C to stop')
        ended = spin_graph(executor, child)
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    except RuntimeError:
        if not stopped_by_signal(executor.context):  # a take interrupted by Ctrl-C is clean
            raise
    finally:
        stop_console(console)
        if child is not None:
            child.interrupt()   # it finishes its step while the others go down
        executor.shutdown(timeout_sec=1.0)
        destroy_nodes(nodes)
        rclpy.try_shutdown()
        if child is not None:
            child.stop()
        if recorder is not None:
            finish_recording(recorder, output, 'bringup')
    if ended is not None:
        raise child_ended(ended)


if __name__ == '__main__':
    main()
