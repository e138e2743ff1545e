"""`foxglove_bridge`: serve the graph's topics live to Foxglove over its WebSocket protocol.

An optional node on `foxglove-sdk` (`pip install 'planner_pkg[foxglove]'`). It finds topics the
way the recorder does (`TopicWatcher`: its namespace, `topics` / `exclude`, publishers' QoS
met, latched state caught, looked for again every `discovery_period` seconds) and advertises
each as a channel with the type's `ros2msg` definition as schema and `cdr` as message encoding;
the serialized bytes of each message are passed on as they arrived, never deserialized. In
Foxglove: Open connection -> Foxglove WebSocket -> `ws://<host>:<port>` (default
ws://127.0.0.1:8765); `config/foxglove_layout.json` lays out the panels.
"""

from __future__ import annotations

from typing import Any, Dict

from rclpy.node import Node

from planner_pkg.nodes.common import run_node
from planner_pkg.nodes.diagnostics import OK, Diagnostics, Report
from planner_pkg.nodes.parameters import ParamSpec, declare_parameters
from planner_pkg.nodes.topic_discovery import FoundTopic, TopicWatcher

NODE_NAME = 'foxglove_bridge'
INSTALL_HINT = "foxglove_bridge needs foxglove-sdk: pip install 'planner_pkg[foxglove]'"

PARAMS = [
    ParamSpec('host', '127.0.0.1', 'Address the WebSocket server binds (0.0.0.0 = every '
              'interface, to reach it from another host).'),
    ParamSpec('port', 8765, 'WebSocket port (0 = any free port, logged at start).', low=0,
              high=65535),
    ParamSpec('topics', [], "Serve only these topics (names resolved in the node's "
              'namespace); [] = every topic of the namespace.', kind='string_array'),
    ParamSpec('exclude', [], 'Regular expressions: a topic whose full name matches one is '
              'not served.', kind='string_array'),
    ParamSpec('discovery_period', 0.5, 'Seconds between two looks for new topics.',
              low=0.05, high=60.0),
]


def _foxglove():
    try:
        import foxglove
    except ImportError as exc:
        raise RuntimeError(INSTALL_HINT) from exc
    return foxglove


class FoxgloveBridgeNode(Node):
    """Advertise every discovered topic on a Foxglove WebSocket server; pass messages on."""

    def __init__(self, **node_kwargs: Any) -> None:
        super().__init__(NODE_NAME, **node_kwargs)
        self.params = declare_parameters(self, PARAMS)
        foxglove = _foxglove()
        self._schema = foxglove.Schema
        self._channel = foxglove.Channel
        self.fox_context = foxglove.Context()
        self.watcher = TopicWatcher(self, self.params['topics'], self.params['exclude'])
        self.server = foxglove.start_server(
            name=f'planner_pkg {self.get_namespace()}', host=self.params['host'],
            port=self.params['port'], context=self.fox_context)
        self.port = self.server.port
        self.channels: Dict[str, Any] = {}
        self.get_logger().info(f'Foxglove WebSocket server on ws://{self.params["host"]}:'
                               f'{self.port}')
        self.watcher.every(self.params['discovery_period'], self._serve)
        self.diagnostics = Diagnostics(self, {'server': self.report})

    def report(self) -> Report:
        """Say how many topics are served on which port."""
        return Report(OK, f'serving {len(self.channels)} topics',
                      {'port': self.port, 'topics': len(self.channels)})

    def _serve(self, topic: FoundTopic) -> None:
        name = topic.bag.name
        schema = self._schema(name=topic.bag.msgtype, encoding='ros2msg',
                              data=topic.bag.definition.encode('utf-8'))
        channel = self._channel(name, schema=schema, message_encoding='cdr',
                                context=self.fox_context)
        self.channels[name] = channel

        def on_message(data: bytes) -> None:
            channel.log(bytes(data), log_time=self.get_clock().now().nanoseconds)

        self.create_subscription(topic.msg_class, name, on_message, topic.qos, raw=True)
        self.get_logger().info(f'serving {name} ({topic.bag.msgtype})')

    def destroy_node(self) -> None:
        """Stop the WebSocket server, then the node."""
        self.server.stop()
        super().destroy_node()


def main(args=None) -> None:
    """Serve the graph to Foxglove until Ctrl-C."""
    run_node(FoxgloveBridgeNode, args, NODE_NAME, "serve the graph's topics live to Foxglove "
             '(WebSocket, ros2msg schemas, cdr messages); needs foxglove-sdk', PARAMS)


if __name__ == '__main__':
    main()
