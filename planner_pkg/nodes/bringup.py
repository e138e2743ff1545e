"""`bringup`: the summarizer, semantic gate, replanner and executor in one process.

With no arguments it loads config/planner.yaml (installed share directory first, then the
source tree), the default scene and the default example placements, starts tidying, and keeps
listening on /user_feedback until Ctrl-C. ROS arguments are passed through after the default
file, so `bringup --ros-args --params-file my.yaml` (keyed by node name) overrides it.
"""

from __future__ import annotations

import sys
from typing import Dict, List, Optional, Sequence

import rclpy
from rclpy.executors import ExternalShutdownException, MultiThreadedExecutor
from rclpy.node import Node

from planner_pkg.nodes.common import default_params_file, wants_help

NODE_ORDER = ('executor', 'replanner', 'semantic_gate', 'summarizer')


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
    return nodes


def destroy_nodes(nodes: Dict[str, Node]) -> None:
    """Destroy nodes in reverse start order (the executor last: it finishes its step)."""
    for name in reversed(list(nodes)):
        nodes[name].destroy_node()


def main(args=None) -> None:
    """Run the whole graph in this process until Ctrl-C."""
    if wants_help(args, 'bringup', 'the summarizer, semantic_gate, replanner and executor in '
                  'one process (MultiThreadedExecutor), configured by config/planner.yaml'):
        return
    rclpy.init(args=graph_args(args))
    nodes: Dict[str, Node] = {}
    executor = MultiThreadedExecutor(num_threads=4)
    try:
        nodes = build_nodes()
        for node in nodes.values():
            executor.add_node(node)
        nodes['executor'].get_logger().info('bringup: graph running; send requests with '
                                            '`say "..."`; Ctrl-C to stop')
        executor.spin()
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        executor.shutdown(timeout_sec=1.0)
        destroy_nodes(nodes)
        rclpy.try_shutdown()


if __name__ == '__main__':
    main()
