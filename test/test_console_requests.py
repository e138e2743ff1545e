"""Requests typed into the console before any gate is up are held, then sent, never lost."""

import contextlib
import time

from planner_msgs.srv import SubmitRequest
from rclpy.executors import SingleThreadedExecutor
from rclpy.node import Node
from rclpy.parameter import Parameter

from planner_pkg.nodes.common import SERVICE_SUBMIT


def spin_until(executor, predicate, timeout=30.0, what=''):
    deadline = time.monotonic() + timeout
    while not predicate():
        assert time.monotonic() < deadline, f'not within {timeout} s: {what}'
        executor.spin_once(timeout_sec=0.1)


@contextlib.contextmanager
def running_console(context, viser_server, **kwargs):
    """Yield a console, its executor and the list of nodes to destroy afterwards."""
    from planner_pkg.nodes.console import ConsoleNode

    console = ConsoleNode(server=viser_server, context=context, **kwargs)
    executor = SingleThreadedExecutor(context=context)
    nodes = [console]
    try:
        executor.add_node(console)
        yield console, executor, nodes
    finally:
        executor.shutdown()
        for node in reversed(nodes):
            node.destroy_node()


def start_gate(context, executor, nodes, name, asked):
    """Add a stand-in gate whose submit_request records each text and decides 'new'."""
    def answer(req, response):
        asked.append(req.text)
        response.decision, response.reason, response.request_id = 'new', 'no_history', req.text
        return response

    gate = Node(name, context=context)
    nodes.append(gate)
    gate.create_service(SubmitRequest, SERVICE_SUBMIT, answer)
    executor.add_node(gate)


def test_a_request_sent_before_the_gate_starts_is_held_then_answered(context, viser_server):
    with running_console(context, viser_server) as (console, executor, nodes):
        ticket = console.send_request('Put the mugs in the cupboard.')
        request = console.model.requests[ticket - 1]
        assert request.route == 'held' and request.verdict is None
        executor.spin_once(timeout_sec=0.2)
        assert console.model.requests[ticket - 1].route == 'held'

        asked = []
        start_gate(context, executor, nodes, 'fake_gate', asked)
        spin_until(executor, lambda: request.verdict is not None, what='the held request sent')
        assert asked == ['Put the mugs in the cupboard.']
        assert (request.route, request.verdict.decision) == ('submit_request', 'new')


def test_a_held_request_fails_visibly_when_no_gate_comes(context, viser_server):
    with running_console(context, viser_server, parameter_overrides=[
            Parameter('request_timeout', value=1.0)]) as (console, executor, _):
        ticket = console.send_request('Put the mugs in the cupboard.')
        request = console.model.requests[ticket - 1]
        spin_until(executor, lambda: bool(request.error), what='the held request to fail')
        assert 'no gate came up' in request.error and request.verdict is None


def test_a_gate_with_only_the_topic_gets_the_held_request_there(context, viser_server,
                                                               monkeypatch):
    from std_msgs.msg import String

    from planner_pkg.nodes.common import FEEDBACK_QOS, TOPIC_FEEDBACK
    import planner_pkg.nodes.console as console_module

    monkeypatch.setattr(console_module, 'SERVICE_GRACE', 1.0)
    with running_console(context, viser_server) as (console, executor, nodes):
        old_gate = Node('topic_only_gate', context=context)
        nodes.append(old_gate)
        heard = []
        old_gate.create_subscription(String, TOPIC_FEEDBACK, lambda m: heard.append(m.data),
                                     FEEDBACK_QOS)
        executor.add_node(old_gate)
        ticket = console.send_request('Put the mugs in the cupboard.')
        assert console.model.requests[ticket - 1].route == 'held'
        spin_until(executor, lambda: heard, what='the held request on user_feedback')
        assert heard == ['Put the mugs in the cupboard.']
        assert console.model.requests[ticket - 1].route == 'user_feedback'


def test_requests_held_for_the_gate_keep_their_order(context, viser_server):
    with running_console(context, viser_server) as (console, executor, nodes):
        first = console.send_request('Put the mugs in the cupboard.')
        asked = []
        start_gate(context, executor, nodes, 'late_gate', asked)
        # Discovery needs no spinning: wait for the service without running the console's
        # timer, so the first request is still held when the second is sent.
        deadline = time.monotonic() + 30.0
        while not console.submit.service_is_ready():
            assert time.monotonic() < deadline, 'the service did not appear in 30 s'
            time.sleep(0.05)
        assert console.model.requests[first - 1].route == 'held'
        second = console.send_request('Put the plates in the rack.')
        assert console.model.requests[second - 1].route == 'held'
        spin_until(executor, lambda: all(console.model.requests[t - 1].verdict
                                         for t in (first, second)), what='both answers')
        assert asked == ['Put the mugs in the cupboard.', 'Put the plates in the rack.']
