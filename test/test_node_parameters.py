"""Node parameters mean what they say, and the core's log records reach /rosout.

Live parameters apply, read-only and out-of-range ones are refused, and a bad start-up value
is one line and exit status 2.
"""

from __future__ import annotations

import logging
import subprocess
import sys
import time

import pytest
from rcl_interfaces.msg import Log
import rclpy
from rclpy.executors import SingleThreadedExecutor
from rclpy.parameter import Parameter
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
from rosenv import child_env

from planner_pkg.nodes.executor import ExecutorNode
from planner_pkg.nodes.log_bridge import bridge_logging
from planner_pkg.nodes.replanner import ReplannerNode
from sim_bridge.fake_world import FakeWorld


@pytest.fixture
def scripted(tmp_path):
    path = tmp_path / 'replies.yaml'
    path.write_text("default: 'pick_and_place(\"ball\", \"shelf\")'\n")
    return str(path)


def scripted_replanner(context, scripted, **extra):
    overrides = [Parameter('backend', value='scripted'),
                 Parameter('scripted_file', value=scripted)]
    overrides += [Parameter(k, value=v) for k, v in extra.items()]
    return ReplannerNode(context=context, parameter_overrides=overrides)


def test_a_live_strategy_change_builds_the_next_planner(context, scripted):
    node = scripted_replanner(context, scripted)
    try:
        assert node.planner.strategy == 'few_shot'
        result = node.set_parameters([Parameter('strategy', value='cot')])[0]
        assert result.successful, result.reason
        assert node.planner.strategy == 'cot'
        assert node.coordinator.planner is node.planner
        node.set_parameters([Parameter('plan_timeout', value=7.5)])
        assert node.coordinator.timeout == 7.5
    finally:
        node.destroy_node()


def test_read_only_and_out_of_range_values_are_refused(context, scripted):
    node = scripted_replanner(context, scripted)
    try:
        backend = node.set_parameters([Parameter('backend', value='gemini')])[0]
        assert not backend.successful and 'read-only' in backend.reason
        timeout = node.set_parameters([Parameter('plan_timeout', value=-1.0)])[0]
        assert not timeout.successful
        strategy = node.set_parameters([Parameter('strategy', value='telepathy')])[0]
        assert not strategy.successful and 'must be one of' in strategy.reason
        assert node.planner.strategy == 'few_shot'
        assert node.coordinator.timeout == 60.0
    finally:
        node.destroy_node()


def test_the_executor_applies_its_live_parameters_at_the_next_boundary(context):
    world = FakeWorld(['ball'], ['shelf'])
    node = ExecutorNode(world=world, start=False, context=context)
    try:
        assert node.set_parameters([Parameter('replan_wait', value=2.5),
                                    Parameter('max_retries', value=3)])[0].successful
        assert node.sequencer.replan_wait == 2.5 and node.sequencer.max_retries == 3
        assert not node.set_parameters([Parameter('sim', value='fake')])[0].successful
    finally:
        node.destroy_node()


@pytest.mark.parametrize('args, named', [
    (['-p', 'strategy:=telepathy'], 'strategy'),
    (['-p', 'backend:=scripted'], 'scripted_file'),
    (['-p', 'plan_timeout:=-3.0'], 'plan_timeout'),
    (['-p', 'fallback:=maybe'], 'fallback'),
])
def test_a_bad_start_up_value_is_one_line_and_exit_2(args, named, tmp_path):
    # A missing API key is a backend fault, not a bad value: the node stays up and says so
    # on /planner_status (test_graph_faults.py).
    env = child_env(0)
    for key in ('GEMINI_API_KEY', 'GOOGLE_API_KEY'):
        env.pop(key, None)
    out = subprocess.run([sys.executable, '-m', 'planner_pkg.nodes.replanner', '--ros-args',
                          *args], env=env, cwd=tmp_path, capture_output=True,
                         text=True, timeout=120)
    assert out.returncode == 2, out.stdout + out.stderr
    assert 'Traceback' not in out.stderr
    lines = [line for line in out.stderr.splitlines() if 'cannot start' in line]
    assert len(lines) == 1 and named in lines[0], out.stderr


def test_core_log_records_reach_rosout_with_the_node_name_and_severity(context):
    node = rclpy.create_node('bridge_probe', context=context)
    qos = QoSProfile(depth=100, reliability=ReliabilityPolicy.RELIABLE,
                     durability=DurabilityPolicy.TRANSIENT_LOCAL)
    seen = []
    node.create_subscription(Log, '/rosout', seen.append, qos)
    executor = SingleThreadedExecutor(context=context)
    executor.add_node(node)
    try:
        bridge_logging({'': node.get_logger()})
        deadline = time.monotonic() + 15.0
        found = []
        while time.monotonic() < deadline and not found:
            logging.getLogger('planner_pkg.core.example').warning('hello from the core')
            executor.spin_once(timeout_sec=0.2)
            found = [m for m in seen if 'hello from the core' in m.msg]
        assert found, 'no /rosout message from the bridged core logger'
        assert found[0].name == 'bridge_probe'
        assert found[0].level == Log.WARN
        assert '[planner_pkg.core.example]' in found[0].msg
    finally:
        for name in ('planner_pkg', 'sim_bridge'):
            library = logging.getLogger(name)
            library.handlers.clear()
            library.propagate = True
            library.setLevel(logging.NOTSET)
        executor.shutdown()
        node.destroy_node()
