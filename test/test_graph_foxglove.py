"""`foxglove_bridge` as a real process: a WebSocket client sees the graph's topics as channels.

The client is the `websockets` package speaking Foxglove's WebSocket protocol (JSON control
messages, binary message data): it must be offered the topics with their ros2msg schemas and
cdr encoding, and after subscribing receive the very bytes a publisher sent.
"""

from __future__ import annotations

import asyncio
import json
import os
import re
import signal
import struct
import subprocess
import sys
import time
from typing import Any, Dict

from planner_msgs.msg import Plan
import pytest
import rclpy
from rclpy.executors import SingleThreadedExecutor
from rclpy.serialization import deserialize_message
import rosenv
from std_msgs.msg import String

from planner_pkg.nodes.common import STATE_QOS, event_qos

websockets = pytest.importorskip(
    'websockets', reason='the Foxglove bridge test needs the websockets package '
    '(requirements.txt installs it)')
pytest.importorskip('foxglove', reason="foxglove_bridge needs foxglove-sdk (pip install "
                    "'planner_pkg[foxglove]'; requirements.txt installs it for the tests)")

SUBPROTOCOLS = ['foxglove.sdk.v1', 'foxglove.websocket.v1']
MESSAGE_DATA = 0x01


def wait_for_port(proc: subprocess.Popen, log_path: str, timeout: float = 60.0) -> int:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        assert proc.poll() is None, 'the bridge exited early\n' + open(log_path).read()
        with open(log_path, encoding='utf-8') as handle:
            found = re.search(r'ws://127\.0\.0\.1:(\d+)', handle.read())
        if found:
            return int(found.group(1))
        time.sleep(0.1)  # polling the bridge's log for its port line; nothing to wait on
    raise AssertionError('no port line in the bridge log\n' + open(log_path).read())


async def watch(port: int, want: Dict[str, str], payload_topic: str, payload: String,
                publish, timeout: float) -> Dict[str, Any]:
    """Collect advertised channels until `want` is there; subscribe; await `payload`.

    The bytes are compared decoded: DDS may pad a CDR payload that rclpy would not.
    """
    channels: Dict[str, Dict[str, Any]] = {}
    async with websockets.connect(f'ws://127.0.0.1:{port}', subprotocols=SUBPROTOCOLS,
                                  open_timeout=timeout) as ws:
        deadline = time.monotonic() + timeout
        subscribed = False
        while time.monotonic() < deadline:
            try:
                frame = await asyncio.wait_for(ws.recv(), 0.5)
            except asyncio.TimeoutError:
                if subscribed:
                    publish()  # a volatile topic: send again until the data comes through
                continue
            if isinstance(frame, str):
                message = json.loads(frame)
                if message.get('op') == 'advertise':
                    channels.update({c['topic']: c for c in message['channels']})
                if not subscribed and set(want) <= set(channels):
                    await ws.send(json.dumps({'op': 'subscribe', 'subscriptions': [
                        {'id': 1, 'channelId': channels[payload_topic]['id']}]}))
                    subscribed = True
                    publish()
            elif frame[0] == MESSAGE_DATA:
                subscription = struct.unpack_from('<I', frame, 1)[0]
                if subscription == 1 and deserialize_message(frame[13:], String) == payload:
                    return channels
        raise AssertionError(f'no message data for {payload_topic} within {timeout} s; '
                             f'channels {sorted(channels)}')


def test_a_websocket_client_sees_the_graph_topics_and_their_data(tmp_path):
    domain = int(os.environ['ROS_DOMAIN_ID'])
    context = rclpy.Context()
    rclpy.init(context=context)
    node = rclpy.create_node('fox_publisher', context=context)
    executor = SingleThreadedExecutor(context=context)
    executor.add_node(node)
    plan = node.create_publisher(Plan, 'plan', STATE_QOS)
    chatter = node.create_publisher(String, 'chatter', event_qos(10))
    plan.publish(Plan(revision=9))
    log_path = str(tmp_path / 'bridge.log')
    with open(log_path, 'w', encoding='utf-8') as log:
        proc = subprocess.Popen([sys.executable, '-m', 'planner_pkg.nodes.foxglove_bridge',
                                 '--ros-args', '-p', 'port:=0'],
                                env=rosenv.child_env(domain), stdout=log,
                                stderr=subprocess.STDOUT)
    text = String(data='hello foxglove')

    def publish() -> None:
        chatter.publish(text)
        executor.spin_once(timeout_sec=0.01)

    try:
        port = wait_for_port(proc, log_path)
        channels = asyncio.run(watch(port, {'/plan': 'planner_msgs/msg/Plan',
                                            '/chatter': 'std_msgs/msg/String'},
                                     '/chatter', text, publish, 60.0))
    finally:
        proc.send_signal(signal.SIGINT)
        code = proc.wait(timeout=30)
        executor.shutdown()
        node.destroy_node()
        rclpy.try_shutdown(context=context)
    assert code == 0, open(log_path).read()
    for topic, msgtype in (('/plan', 'planner_msgs/msg/Plan'),
                           ('/chatter', 'std_msgs/msg/String')):
        channel = channels[topic]
        assert (channel['schemaName'], channel['encoding']) == (msgtype, 'cdr')
        assert channel['schemaEncoding'] == 'ros2msg'
    assert 'MSG: planner_msgs/msg/PlacementStep' in channels['/plan']['schema']
