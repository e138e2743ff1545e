"""`bringup`: the summarizer, semantic gate, replanner and executor in one process.

With no arguments it loads config/planner.yaml (installed share directory first, then the
source tree), the default scene and the default example placements, starts tidying, and keeps
listening on /user_feedback until Ctrl-C. ROS arguments are passed through after the default
file, so `bringup --ros-args --params-file my.yaml` (keyed by node name) overrides it.
`bringup record:=true` also records every topic into runs/rec-<timestamp>/bag (the recorder
in a process of its own, closed on Ctrl-C); off by default.
"""

from __future__ import annotations

import sys
from typing import Dict, List, Optional, Sequence

import rclpy
from rclpy.executors import ExternalShutdownException, MultiThreadedExecutor
from rclpy.node import Node

from planner_pkg.nodes.common import (
    EXIT_BAD_START,
    default_params_file,
    stopped_by_signal,
    wants_help,
)
from planner_pkg.nodes.console_process import console_options, start_console, stop_console
from planner_pkg.nodes.gate_requests import SERVICE_THREADS
from planner_pkg.nodes.log_bridge import bridge_logging, quiet_libraries
from planner_pkg.nodes.recorder import default_output
from planner_pkg.nodes.recording import finish_recording, start_recorder, take_switch

NODE_ORDER = ('executor', 'replanner', 'semantic_gate', 'summarizer')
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


def main(args=None) -> None:
    """Run the whole graph in this process until Ctrl-C."""
    if wants_help(args, 'bringup', 'the summarizer, semantic_gate, replanner and executor in '
                  'one process (MultiThreadedExecutor), configured by config/planner.yaml, '
                  'and the web console in a process of its own (console:=false: without it; '
                  'console_port:=N, default 8080); record:=true also records every topic '
                  '(rosbag2, MCAP)'):
        return
    try:  # before rcl, which would take record:= for an old-style remap rule
        wanted, port, argv = console_options(sys.argv[1:] if args is None else args)
        record, argv = take_switch(argv, 'record', False)
    except ValueError as exc:
        print(f'bringup: {exc}', file=sys.stderr)
        raise SystemExit(EXIT_BAD_START) from None
    quiet_libraries()
    output = default_output()
    recorder = start_recorder(output, argv) if record else None
    rclpy.init(args=graph_args(argv))
    bridge_logging({'': rclpy.logging.get_logger('bringup')})
    nodes: Dict[str, Node] = {}
    executor = MultiThreadedExecutor(num_threads=4 + SERVICE_THREADS)
    console = None
    try:
        try:
            nodes = build_nodes()
        except Exception as exc:  # noqa: BLE001 - every start-up failure is one line
            print(f'bringup: cannot start: {exc}', file=sys.stderr)
            raise SystemExit(EXIT_BAD_START) from None
        for node in nodes.values():
            executor.add_node(node)
        if wanted:
            console = start_console(argv, port)
        where = f'the console (http://127.0.0.1:{port}) or ' if wanted else ''
        nodes['executor'].get_logger().info(f'bringup: graph running; send requests with '
                                            f'{where}`say "..."`; Ctrl-C to stop')
        executor.spin()
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    except RuntimeError:
        if not stopped_by_signal(executor.context):  # a take interrupted by Ctrl-C is clean
            raise
    finally:
        stop_console(console)
        executor.shutdown(timeout_sec=1.0)
        destroy_nodes(nodes)
        rclpy.try_shutdown()
        if recorder is not None:
            finish_recording(recorder, output, 'bringup')


if __name__ == '__main__':
    main()
