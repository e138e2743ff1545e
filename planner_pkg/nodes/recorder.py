"""`recorder`: write every topic of the graph into a rosbag2 folder (MCAP, CDR), as it runs.

Every `discovery_period` seconds it looks for topics it does not record yet (`TopicWatcher`:
its namespace, `topics` / `exclude`, publishers' QoS met, latched state caught) and subscribes
to each with a raw subscription: the serialized CDR bytes go to the bag as they arrived, with
the node clock's receive time, never deserialized. Every `flush_period` seconds the chunk in
progress is written and metadata.yaml refreshed, so SIGKILL loses at most that last period;
`recorder --recover FOLDER` then makes the cut file complete (`runtime/bag_recover.py`).
Ctrl-C / SIGINT / SIGTERM close the bag (summary, footer, final metadata.yaml).

`output` defaults to `runs/rec-<timestamp>/bag` under the working directory (planner-demo
passes `<run folder>/bag`). The folder must not hold anything yet.
"""

from __future__ import annotations

import datetime
import os
import sys
from typing import Any, Dict, Optional

from rclpy.node import Node
from rclpy.subscription import Subscription

from planner_pkg.nodes.common import run_node
from planner_pkg.nodes.diagnostics import OK, WARN, Diagnostics, Report
from planner_pkg.nodes.parameters import ParamSpec, declare_parameters
from planner_pkg.nodes.topic_discovery import FoundTopic, TopicWatcher
from planner_pkg.runtime.bag import BagWriter
from planner_pkg.runtime.bag_recover import recover

NODE_NAME = 'recorder'

PARAMS = [
    ParamSpec('output', '', 'Bag folder to create (must be new or empty); "" = '
              'runs/rec-<YYYYmmdd-HHMMSS>/bag under the working directory.'),
    ParamSpec('topics', [], "Record only these topics (names resolved in the node's "
              'namespace); [] = every topic of the namespace.', kind='string_array'),
    ParamSpec('exclude', [], 'Regular expressions: a topic whose full name matches one is '
              'not recorded (e.g. "camera/" for the images).', kind='string_array'),
    ParamSpec('include_hidden', False, 'Also record hidden topics (a name part starting with '
              '"_", such as action internals).'),
    ParamSpec('discovery_period', 0.5, 'Seconds between two looks for new topics.',
              low=0.05, high=60.0),
    ParamSpec('flush_period', 1.0, 'Seconds between two writes of the chunk in progress (and '
              'of metadata.yaml): the most a SIGKILL can lose.', low=0.05, high=600.0),
]


def default_output() -> str:
    """Return runs/rec-<timestamp>/bag under the working directory."""
    stamp = datetime.datetime.now().strftime('%Y%m%d-%H%M%S')
    return os.path.join('runs', f'rec-{stamp}', 'bag')


class RecorderNode(Node):
    """Subscribe raw to every discovered topic and write what arrives into one bag."""

    def __init__(self, writer: Optional[BagWriter] = None, **node_kwargs: Any) -> None:
        super().__init__(NODE_NAME, **node_kwargs)
        self.params = declare_parameters(self, PARAMS)
        self.watcher = TopicWatcher(self, self.params['topics'], self.params['exclude'],
                                    self.params['include_hidden'])
        self.writer = writer or BagWriter(self.params['output'] or default_output())
        self.subscriptions_by_topic: Dict[str, Subscription] = {}
        self.get_logger().info(f'recording to {self.writer.folder}')
        self.create_timer(self.params['flush_period'], self.writer.flush)
        self.watcher.every(self.params['discovery_period'], self._subscribe)
        self.diagnostics = Diagnostics(self, {'bag': self.report})

    def report(self) -> Report:
        """Say what is being recorded; WARN while a topic cannot be recorded."""
        refused = sorted(self.watcher.refused)
        values = {'folder': self.writer.folder, 'topics': len(self.writer.counts),
                  'messages': sum(self.writer.counts.values()),
                  'not_recorded': ', '.join(refused)}
        if refused:
            return Report(WARN, f'not recording {len(refused)} topics (see not_recorded)',
                          values)
        return Report(OK, f'recording {len(self.writer.counts)} topics', values)

    def _subscribe(self, topic: FoundTopic) -> None:
        name = topic.bag.name
        self.writer.add_topic(topic.bag)

        def on_message(data: bytes, name: str = name) -> None:
            self.writer.write(name, self.get_clock().now().nanoseconds, data)

        self.subscriptions_by_topic[name] = self.create_subscription(
            topic.msg_class, name, on_message, topic.qos, raw=True)
        self.get_logger().info(f'recording {name} ({topic.bag.msgtype})')

    def destroy_node(self) -> None:
        """Close the bag (summary, footer, final metadata.yaml), then the node."""
        self.writer.close()
        if self.context.ok():  # after Ctrl-C the context is down and /rosout with it
            self.get_logger().info(f'bag closed: {sum(self.writer.counts.values())} messages '
                                   f'on {len(self.writer.counts)} topics')
        super().destroy_node()


def recover_main(folder: str) -> int:
    """Make a bag cut short complete again; print what was kept; return the exit code."""
    try:
        result = recover(folder)
    except (OSError, ValueError) as exc:
        print(f'recorder: cannot recover {folder}: {exc}', file=sys.stderr)
        return 1
    state = 'was complete already' if result.complete else 'rewritten complete'
    print(f'recorder: {folder}: {result.messages} messages, {state}')
    return 0


def main(args=None) -> None:
    """Record until Ctrl-C; `recorder --recover FOLDER` repairs a bag cut short instead."""
    argv = list(sys.argv[1:] if args is None else args)
    if '--recover' in argv:
        rest = argv[argv.index('--recover') + 1:]
        if not rest:
            print('usage: recorder --recover BAG_FOLDER', file=sys.stderr)
            sys.exit(2)
        sys.exit(recover_main(rest[0]))
    run_node(RecorderNode, args, NODE_NAME, 'record every topic of the graph into a rosbag2 '
             'folder (MCAP, CDR, message definitions embedded); --recover FOLDER repairs a '
             'bag cut short', PARAMS)


if __name__ == '__main__':
    main()
