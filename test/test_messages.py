"""planner_msgs across processes: a Plan with several steps arrives intact in another process."""

import signal
import subprocess
import sys
import textwrap
import time

import pytest
from rosenv import child_env, isolated_domain

rclpy = pytest.importorskip('rclpy')
from planner_msgs.msg import Plan  # noqa: E402
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy  # noqa: E402

PUBLISHER = textwrap.dedent("""
    import rclpy
    from rclpy.executors import ExternalShutdownException
    from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
    from planner_msgs.msg import Plan, PlacementStep
    rclpy.init()
    node = rclpy.create_node('plan_talker')
    qos = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE,
                     durability=DurabilityPolicy.TRANSIENT_LOCAL)
    pub = node.create_publisher(Plan, '/plan', qos)
    msg = Plan(revision=7, preference_revision=2, preference='toys -> "box", fruit -> table',
               strategy='cot', backend='scripted', diagnostics=['grounded: couch -> sofa'])
    msg.steps = [PlacementStep(object_name=o, receptacle=r) for o, r in
                 [('toy car', 'storage box'), ('banana', 'coffee table'),
                  ("Rubik's cube", 'storage box')]]
    msg.header.frame_id = 'sim'
    pub.publish(msg)
    print('published', flush=True)
    try:
        rclpy.spin(node)
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        node.destroy_node()
        rclpy.try_shutdown()
""")


def test_plan_round_trip_between_processes():
    with isolated_domain() as domain:
        child = subprocess.Popen([sys.executable, '-c', PUBLISHER], env=child_env(domain),
                                 stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        try:
            assert child.stdout.readline().strip() == 'published', child.stderr.read()
            context = rclpy.context.Context()
            rclpy.init(context=context, domain_id=domain)
            try:
                node = rclpy.create_node('plan_listener', context=context)
                qos = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE,
                                 durability=DurabilityPolicy.TRANSIENT_LOCAL)
                received = []
                node.create_subscription(Plan, '/plan', received.append, qos)
                executor = rclpy.executors.SingleThreadedExecutor(context=context)
                executor.add_node(node)
                deadline = time.monotonic() + 30.0
                while not received and time.monotonic() < deadline:
                    executor.spin_once(timeout_sec=0.1)
                node.destroy_node()
            finally:
                rclpy.try_shutdown(context=context)
        finally:
            child.send_signal(signal.SIGINT)
            code = child.wait(timeout=20)
    assert received, 'no /plan message within 30 s'
    plan = received[0]
    assert (plan.revision, plan.preference_revision) == (7, 2)
    assert plan.preference == 'toys -> "box", fruit -> table'
    assert (plan.strategy, plan.backend, plan.header.frame_id) == ('cot', 'scripted', 'sim')
    assert [(s.object_name, s.receptacle) for s in plan.steps] == [
        ('toy car', 'storage box'), ('banana', 'coffee table'), ("Rubik's cube", 'storage box')]
    assert list(plan.diagnostics) == ['grounded: couch -> sofa']
    assert code == 0
