"""The recorder as a real process: what it writes, rosbags (not the writer's library) reads back.

Known messages go out on known topics (std_msgs String, planner_msgs Plan latched before the
recorder starts, GateDecision, a topic left out by `exclude`); the bag must hold exactly them,
in order, with their types, and with planner_msgs definitions that decode them on their own
(rosbags' typestore starts empty and learns every type from the bag). A recorder killed with
SIGKILL leaves a bag readable up to its last flushed chunk. `bringup record:=true` records
its whole graph into runs/rec-<timestamp>/bag.
"""

from __future__ import annotations

import os
from pathlib import Path
import signal
import subprocess
import sys
import time
from typing import Callable, Dict, List

from diagnostic_msgs.msg import DiagnosticArray
from planner_msgs.msg import GateDecision, PlacementStep, Plan
import pytest
import rclpy
from rclpy.executors import SingleThreadedExecutor
from rclpy.publisher import Publisher
from rosbags.highlevel import AnyReader, AnyReaderError
import rosenv
from std_msgs.msg import String
from test_graph_loop import OBJECTS, RECEPTACLES, name_list, scripted_file
import yaml

from planner_pkg.nodes.common import GATE_QOS, STATE_QOS, event_qos
from planner_pkg.runtime.bag_recover import flushed_messages, mcap_file, recover


class Harness:
    """A publishing node in this process and a recorder process on the test's domain."""

    def __init__(self, folder: str) -> None:
        self.folder = folder
        self.bag = os.path.join(folder, 'bag')
        self.domain = int(os.environ['ROS_DOMAIN_ID'])
        self.context = rclpy.Context()
        rclpy.init(context=self.context)
        self.node = rclpy.create_node('known_publisher', context=self.context)
        self.executor = SingleThreadedExecutor(context=self.context)
        self.executor.add_node(self.node)
        self.proc: subprocess.Popen = None
        self.log_path = os.path.join(folder, 'recorder.log')

    def start_recorder(self, *params: str) -> None:
        cmd = [sys.executable, '-m', 'planner_pkg.nodes.recorder', '--ros-args',
               '-p', f'output:={self.bag}']
        for param in params:
            cmd += ['-p', param]
        log = open(self.log_path, 'w', encoding='utf-8')
        self.proc = subprocess.Popen(cmd, env=rosenv.child_env(self.domain), stdout=log,
                                     stderr=subprocess.STDOUT)

    def log(self) -> str:
        with open(self.log_path, encoding='utf-8') as handle:
            return handle.read()[-4000:]

    def spin_until(self, predicate: Callable[[], bool], timeout: float, what: str) -> None:
        deadline = time.monotonic() + timeout
        while not predicate():
            assert time.monotonic() < deadline, (f'timed out waiting for {what} (bag: '
                                                 f'{self.described_counts()})\n{self.log()}')
            assert self.proc is None or self.proc.poll() is None, \
                f'the recorder exited early\n{self.log()}'
            self.executor.spin_once(timeout_sec=0.05)

    def wait_subscribed(self, *publishers: Publisher) -> None:
        self.spin_until(lambda: all(p.get_subscription_count() > 0 for p in publishers), 60,
                        'the recorder to subscribe to ' + ', '.join(p.topic_name
                                                                    for p in publishers))

    def described_counts(self) -> Dict[str, int]:
        """Return topic -> count from the metadata.yaml the recorder keeps refreshing."""
        try:
            with open(os.path.join(self.bag, 'metadata.yaml'), encoding='utf-8') as handle:
                info = yaml.safe_load(handle)['rosbag2_bagfile_information']
        except (OSError, TypeError, KeyError, yaml.YAMLError):
            return {}
        return {t['topic_metadata']['name']: t['message_count']
                for t in info['topics_with_message_count']}

    def close(self) -> None:
        if self.proc is not None and self.proc.poll() is None:
            self.proc.kill()
            self.proc.wait(timeout=10)
        self.executor.shutdown()
        self.node.destroy_node()
        rclpy.try_shutdown(context=self.context)


@pytest.fixture
def harness(tmp_path):
    h = Harness(str(tmp_path))
    yield h
    h.close()


def read_bag(folder: str):
    """Return (connections by topic, [(topic, time, message)] in time order) read by rosbags."""
    with AnyReader([Path(folder)]) as reader:
        connections = {c.topic: c for c in reader.connections}
        rows = [(c.topic, t, reader.deserialize(raw, c.msgtype))
                for c, t, raw in reader.messages()]
    return connections, rows


def test_recorder_writes_what_was_published_and_rosbags_reads_it_back(harness):
    plan = harness.node.create_publisher(Plan, 'plan', STATE_QOS)
    chatter = harness.node.create_publisher(String, 'chatter', event_qos(10))
    gate = harness.node.create_publisher(GateDecision, 'gate_decision', GATE_QOS)
    skipped = harness.node.create_publisher(String, 'camera/image_name', event_qos(10))
    # latched before the recorder exists: it must still be caught (transient local)
    plan.publish(Plan(revision=4, preference='toys on the shelf',
                      steps=[PlacementStep(object_name='toy car', receptacle='shelf')]))
    harness.start_recorder('exclude:=["^/camera/"]', 'flush_period:=0.2')
    harness.wait_subscribed(plan, chatter, gate)
    sent: Dict[str, List[str]] = {'/chatter': [], '/gate_decision': []}
    for i in range(30):
        chatter.publish(String(data=f'line {i}'))
        sent['/chatter'].append(f'line {i}')
        if i % 10 == 9:
            text = f'request {i // 10}'
            gate.publish(GateDecision(text=text, decision='new', reason='conflict',
                                      similarity=0.25, preference_revision=i // 10 + 1))
            sent['/gate_decision'].append(text)
        skipped.publish(String(data='not recorded'))
        harness.executor.spin_once(timeout_sec=0.01)
    want = {'/chatter': 30, '/gate_decision': 3, '/plan': 1}
    harness.spin_until(lambda: all(harness.described_counts().get(t) == n
                                   for t, n in want.items()), 60, f'the bag to hold {want}')
    reports = []
    harness.node.create_subscription(
        DiagnosticArray, 'diagnostics', lambda m: reports.extend(
            {v.key: v.value for v in s.values} for s in m.status if s.name == 'recorder: bag'),
        event_qos(10))
    harness.spin_until(lambda: reports and int(reports[-1]['messages']) >= 34, 30,
                       'the recorder to report its bag on diagnostics')
    assert reports[-1]['folder'] == harness.bag and reports[-1]['not_recorded'] == ''
    harness.proc.send_signal(signal.SIGINT)
    assert harness.proc.wait(timeout=30) == 0, harness.log()

    connections, rows = read_bag(harness.bag)
    assert '/camera/image_name' not in connections
    assert {t: connections[t].msgtype for t in want} == {
        '/chatter': 'std_msgs/msg/String', '/gate_decision': 'planner_msgs/msg/GateDecision',
        '/plan': 'planner_msgs/msg/Plan'}
    assert {t: connections[t].msgcount for t in want} == want
    assert [m.data for t, _, m in rows if t == '/chatter'] == sent['/chatter']
    decisions = [m for t, _, m in rows if t == '/gate_decision']
    assert [m.text for m in decisions] == sent['/gate_decision']
    assert [m.preference_revision for m in decisions] == [1, 2, 3]
    assert decisions[0].similarity == pytest.approx(0.25)
    (recorded_plan,) = [m for t, _, m in rows if t == '/plan']
    assert recorded_plan.revision == 4 and recorded_plan.steps[0].receptacle == 'shelf'
    stamps = [stamp for _, stamp, _ in rows]
    assert stamps == sorted(stamps)
    # the definitions came from the bag: planner_msgs' own, with their nested types
    definition = connections['/plan'].msgdef.data
    assert 'MSG: planner_msgs/msg/PlacementStep' in definition
    assert 'uint32 preference_revision' in definition
    assert connections['/plan'].digest.startswith('RIHS01_')
    latched = connections['/plan'].ext.offered_qos_profiles[0]
    assert latched.durability.name == 'TRANSIENT_LOCAL'


def test_a_bag_cut_by_sigkill_is_readable_up_to_its_last_chunk(harness):
    chatter = harness.node.create_publisher(String, 'chatter', event_qos(100))
    harness.start_recorder('flush_period:=0.2', 'topics:=["chatter"]')
    harness.wait_subscribed(chatter)
    for i in range(20):
        chatter.publish(String(data=f'first {i}'))
    harness.spin_until(lambda: harness.described_counts().get('/chatter') == 20, 60,
                       'the first 20 messages flushed')
    for i in range(20):
        chatter.publish(String(data=f'second {i}'))
    harness.proc.send_signal(signal.SIGKILL)
    harness.proc.wait(timeout=10)

    path = mcap_file(harness.bag)
    _, kept, complete = flushed_messages(path)
    assert not complete  # no footer: the recorder never closed it
    described = harness.described_counts()['/chatter']
    assert 20 <= described <= len(kept)
    with pytest.raises(AnyReaderError, match='magic'):  # rosbags needs the footer ...
        read_bag(harness.bag)
    assert recover(harness.bag).messages == len(kept)
    connections, rows = read_bag(harness.bag)  # ... which recover() wrote
    texts = [m.data for t, _, m in rows if t == '/chatter']
    expected = [f'first {i}' for i in range(20)] + [f'second {i}' for i in range(20)]
    assert len(texts) >= 20 and texts == expected[:len(texts)]
    assert list(connections) == ['/chatter']
    assert harness.described_counts()['/chatter'] == len(texts)


def test_recorder_refuses_an_old_bag_folder(tmp_path):
    old = tmp_path / 'bag'
    old.mkdir()
    (old / 'metadata.yaml').write_text('old\n')
    run = subprocess.run([sys.executable, '-m', 'planner_pkg.nodes.recorder', '--ros-args',
                          '-p', f'output:={old}'], env=rosenv.child_env(0),
                         capture_output=True, text=True, timeout=60)
    assert run.returncode == 2, run.stdout + run.stderr
    assert 'already exists and is not empty' in run.stderr
    assert (old / 'metadata.yaml').read_text() == 'old\n'


def test_bringup_record_true_records_the_graph_into_runs(tmp_path):
    scripted = scripted_file(str(tmp_path))
    log_path = tmp_path / 'bringup.log'
    domain = int(os.environ['ROS_DOMAIN_ID'])
    with open(log_path, 'w', encoding='utf-8') as log:
        proc = subprocess.Popen(
            [sys.executable, '-m', 'planner_pkg.nodes.bringup', 'record:=true', '--ros-args',
             '-p', 'sim:=fake', '-p', f'objects:={name_list(OBJECTS)}',
             '-p', f'receptacles:={name_list(RECEPTACLES)}', '-p', 'fake_step_time:=0.1',
             '-p', 'backend:=scripted', '-p', f'scripted_file:={scripted}',
             '-p', 'examples:=[toy car -> storage box]', '-p', 'state_dir:=none'],
            cwd=tmp_path, env=rosenv.child_env(domain), stdout=log, stderr=subprocess.STDOUT)

    def bags() -> List[Path]:
        return sorted((tmp_path / 'runs').glob('rec-*/bag'))

    def counts() -> Dict[str, int]:
        if not bags():
            return {}
        try:
            info = yaml.safe_load((bags()[0] / 'metadata.yaml').read_text())
        except (OSError, yaml.YAMLError):
            return {}
        return {t['topic_metadata']['name']: t['message_count']
                for t in info['rosbag2_bagfile_information']['topics_with_message_count']}

    deadline = time.monotonic() + 180
    try:
        while counts().get('/action_done', 0) < len(OBJECTS):
            assert proc.poll() is None, log_path.read_text()[-4000:]
            assert time.monotonic() < deadline, (f'no whole plan in the bag: {counts()}\n'
                                                 + log_path.read_text()[-4000:])
            time.sleep(0.2)  # polling the bag's metadata.yaml, refreshed every second
    finally:
        proc.send_signal(signal.SIGINT)
        code = proc.wait(timeout=60)
    assert code == 0, log_path.read_text()[-4000:]
    (bag,) = bags()
    assert f'bag: {bag.relative_to(tmp_path)}' in log_path.read_text()
    connections, rows = read_bag(str(bag))
    assert {'/plan', '/scene', '/preference', '/action_done'} <= set(connections)
    done = [m.object_name for t, _, m in rows if t == '/action_done']
    assert sorted(done) == sorted(OBJECTS)
