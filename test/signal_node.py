"""A child process for test_node_signals: a node run by run_node, taking a flood of messages.

It prints "up" once its subscription exists; its callback is cheap and each message is a
long plan, so the main thread spends most of its time inside rclpy building Python objects
from taken messages, where a signal that raises KeyboardInterrupt used to turn a clean stop
into a RuntimeError and exit status 1.
"""

import sys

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


if __name__ == '__main__':
    run_node(Sink, sys.argv, 'signal_sink', 'a test node taking a flood of messages')
