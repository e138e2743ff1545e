"""A child process for test_node_signals: a node run by run_node, taking a flood of messages.

It prints "up" once its subscription exists; its callback is cheap and each message is a
long plan, so the main thread spends most of its time inside rclpy building Python objects
from taken messages, where a signal that raises KeyboardInterrupt used to turn a clean stop
into a RuntimeError and exit status 1. With SIGNAL_NODE_STUCK set, its clean-up never ends
(as rcl's node teardown once did), and the clean-up limit is 1 s.
"""

import os
import sys
import threading

from planner_msgs.msg import Plan
from rclpy.node import Node

from planner_pkg.nodes.common import event_qos, run_node


class Sink(Node):
    def __init__(self) -> None:
        super().__init__('signal_sink')
        self.taken = 0
        self.create_subscription(Plan, '/signal_flood', self._on_msg, event_qos(1000))
        print('up', flush=True)

    def _on_msg(self, msg: Plan) -> None:
        self.taken += 1

    def destroy_node(self) -> None:
        if os.environ.get('SIGNAL_NODE_STUCK'):
            threading.Event().wait()   # a teardown that never returns
        super().destroy_node()


if __name__ == '__main__':
    if os.environ.get('SIGNAL_NODE_STUCK'):
        import planner_pkg.nodes.common as common
        common.CLEANUP_LIMIT = 1.0
    run_node(Sink, sys.argv, 'signal_sink', 'a test node taking a flood of messages')
