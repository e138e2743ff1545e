"""`say "text"`: submit one request to the gate, print its verdict and the new plan's diff.

The stand-in for `ros2 service call submit_request planner_msgs/srv/SubmitRequest` where
ros2cli is absent. It calls the semantic gate's `submit_request` service, so the answer is the
one to this request (by request id), never another request with the same text; the gate waits
for the plan of a new request and says whether it was planned, failed or timed out. Before the
call it reads the current plan from the replanner's `get_plan` (for the diff). Every wait is
on a service or an answer, bounded by --timeout / --plan-timeout, and says what it waited for.
`say --history` prints the gate's recorded preference history, `say --forget` goes back to
the example summary (both services of the gate). Exit codes: 0 the request was taken (new
plan printed, or a rephrasing; history printed; preference reset), 1 the gate rejected it
(reason printed) or refused the reset, 2 no gate answered within --timeout, 3 the gate
accepted it but no plan for it arrived within --plan-timeout, 4 the planner failed on it
(its detail printed).
"""

from __future__ import annotations

import argparse
import datetime
import json
import sys
import time
from typing import Any, List, Optional, Sequence

from planner_msgs.msg import Plan as PlanMsg
from planner_msgs.msg import PlannerStatus
from planner_msgs.srv import GetPlan, SubmitRequest
import rclpy
from rclpy.exceptions import InvalidNamespaceException
from rclpy.executors import ExternalShutdownException
from rclpy.node import Node
from rclpy.utilities import remove_ros_args
from rclpy.validate_namespace import validate_namespace
from std_srvs.srv import Trigger

from planner_pkg.nodes.common import (
    SERVICE_GET_PLAN,
    SERVICE_HISTORY,
    SERVICE_RESET,
    SERVICE_SUBMIT,
    STATE_QOS,
    TOPIC_GATE_STATUS,
)
from planner_pkg.nodes.conversions import steps_of
from planner_pkg.runtime.plan_diff import diff_plans, format_diff, format_steps

NODE_NAME = 'say'

EXIT_OK, EXIT_REJECTED, EXIT_NO_GATE, EXIT_NO_PLAN, EXIT_PLAN_FAILED = 0, 1, 2, 3, 4
# Seconds an answer may take on top of the waits the gate was asked for (transport).
ANSWER_GRACE = 5.0


class SayNode(Node):
    """Call the gate's and the replanner's services; keep /gate_status to explain a silence."""

    def __init__(self, **node_kwargs: Any) -> None:
        super().__init__(NODE_NAME, **node_kwargs)
        self.gate_status: Optional[PlannerStatus] = None
        self.submit = self.create_client(SubmitRequest, SERVICE_SUBMIT)
        self.get_plan = self.create_client(GetPlan, SERVICE_GET_PLAN)
        self.create_subscription(PlannerStatus, TOPIC_GATE_STATUS, self._on_gate_status,
                                 STATE_QOS)

    def _on_gate_status(self, msg: PlannerStatus) -> None:
        self.gate_status = msg

    def no_gate(self, timeout: float) -> str:
        """Say why no gate answered within `timeout` (one sentence)."""
        if self.gate_status is None:
            return (f'no semantic_gate is listening '
                    f'({self.resolve_service_name(SERVICE_SUBMIT)} not available and nothing '
                    f'on {self.resolve_topic_name(TOPIC_GATE_STATUS)} after {timeout:g} s); '
                    'is the graph running (bringup, or planner-demo --interactive) on this '
                    'ROS_DOMAIN_ID and in this namespace?')
        if self.gate_status.state != 'ready':
            return (f'the semantic_gate is still {self.gate_status.state} after {timeout:g} s '
                    f'({self.gate_status.detail}); try a longer --timeout')
        return (f'the semantic_gate is ready but did not answer '
                f'{self.resolve_service_name(SERVICE_SUBMIT)} in {timeout:g} s')

    def call_client(self, client, request, timeout: float) -> Optional[Any]:
        """Wait (bounded) for `client`'s service, call it; None when it does not answer."""
        deadline = time.monotonic() + timeout
        if not self.spin_until(client.service_is_ready, timeout):
            return None
        future = client.call_async(request)
        if not self.spin_until(future.done, max(0.0, deadline - time.monotonic())):
            client.remove_pending_request(future)
            return None
        return future.result()

    def call(self, service: str, timeout: float) -> Optional[Trigger.Response]:
        """Call one of the gate's Trigger services; None when it does not answer in time."""
        return self.call_client(self.create_client(Trigger, service), Trigger.Request(),
                                timeout + ANSWER_GRACE)

    def current_plan(self, timeout: float) -> Optional[GetPlan.Response]:
        """Return the replanner's get_plan answer (None when no replanner answered)."""
        return self.call_client(self.get_plan, GetPlan.Request(), timeout)

    def spin_until(self, predicate, timeout: float) -> bool:
        """Spin this node until `predicate()` holds or `timeout` seconds pass."""
        deadline = time.monotonic() + timeout
        while not predicate():
            remaining = deadline - time.monotonic()
            if remaining <= 0:
                return False
            rclpy.spin_once(self, timeout_sec=min(0.05, remaining))
        return True


def parse_args(argv: Sequence[str]) -> argparse.Namespace:
    """Parse the command line (ROS arguments already removed)."""
    parser = argparse.ArgumentParser(
        prog='say', description="Send one request to the tidying robot (the gate's "
        'submit_request service) and print the semantic gate decision and, if it is new, the '
        'new plan as a diff. Exit codes: 0 taken, 1 rejected, 2 no gate answered, 3 no plan '
        'arrived, 4 planning failed.')
    parser.add_argument('text', nargs='?', default=None,
                        help='the request, e.g. "put the toys on the shelf"')
    parser.add_argument('--timeout', type=float, default=30.0,
                        help="seconds to wait for the semantic_gate's submit_request service "
                        'and its decision (default 30)')
    parser.add_argument('--plan-timeout', type=float, default=90.0,
                        help='seconds the gate waits for the plan of an accepted request '
                        '(default 90, its plan_wait; a failed planner ends the wait at once)')
    parser.add_argument('--no-plan', action='store_true',
                        help='print the gate decision only, do not wait for the plan')
    parser.add_argument('--history', action='store_true',
                        help="print the gate's recorded preference history and exit")
    parser.add_argument('--forget', action='store_true',
                        help='go back to the example summary (recorded in the history; the '
                        'robot replans) and exit')
    parser.add_argument('--namespace', default='',
                        help='namespace of the graph to talk to, e.g. /robot1 (default: the '
                        'root; `--ros-args -r __ns:=/robot1` does the same and wins)')
    options = parser.parse_args(list(argv))
    wanted = [options.text is not None, options.history, options.forget]
    if sum(wanted) != 1:
        parser.error('give one request text, or --history, or --forget')
    if options.namespace and not is_namespace('/' + options.namespace.lstrip('/')):
        parser.error(f'--namespace {options.namespace!r} is not a ROS namespace (letters, '
                     "digits, '_' and '/', e.g. /robot1)")
    return options


def is_namespace(namespace: str) -> bool:
    """Return True when `namespace` is a valid absolute ROS namespace."""
    try:
        return bool(validate_namespace(namespace))
    except InvalidNamespaceException:
        return False


def _print_decision(answer: SubmitRequest.Response, out) -> None:
    similarity = f', similarity {answer.similarity:.2f}' if answer.similarity else ''
    matched = f', matched "{answer.matched}"' if answer.matched else ''
    flags = f' [flags: {", ".join(answer.flags)}]' if answer.flags else ''
    print(f'gate: {answer.decision} ({answer.reason}{similarity}{matched}){flags} '
          f'[request {answer.request_id}]', file=out)


def _print_plan(plan: PlanMsg, previous: Optional[PlanMsg], latency: float, out) -> None:
    print(f'plan revision {plan.revision} for preference revision '
          f'{plan.preference_revision} ({plan.backend}/{plan.strategy}, {latency:.2f} s):',
          file=out)
    for line in format_steps(steps_of(plan)):
        print(line, file=out)
    if previous is not None:
        print(f'changes against plan revision {previous.revision}:', file=out)
        for line in format_diff(diff_plans(steps_of(previous), steps_of(plan))):
            print(line, file=out)


def format_history(answer: dict) -> List[str]:
    """Return the lines `say --history` prints for the gate's /preference_history answer."""
    lines = [f'preference history ({answer.get("state_file", "?")}), current revision '
             f'{answer.get("revision", -1)}:']
    for entry in answer.get('entries', []):
        when = datetime.datetime.fromtimestamp(entry['created']).strftime('%Y-%m-%d %H:%M:%S')
        what = ('back to the example summary' if entry['kind'] == 'forget'
                else json.dumps(entry['text'], ensure_ascii=False))
        lines.append(f'  {entry["revision"]:>4}  {when}  {entry["kind"]:<8} {what}')
    if not answer.get('entries'):
        lines.append('  (nothing recorded yet)')
    return lines


def run_service(node: SayNode, options: argparse.Namespace, out=sys.stdout) -> int:
    """Do --history or --forget through the gate's services; return the exit code."""
    service = SERVICE_HISTORY if options.history else SERVICE_RESET
    response = node.call(service, options.timeout)
    if response is None:
        print(f'say: no semantic_gate answered {node.resolve_service_name(service)} within '
              f'{options.timeout:g} s; is the graph running on this ROS_DOMAIN_ID and in this '
              'namespace?', file=sys.stderr)
        return EXIT_NO_GATE
    if options.history:
        for line in format_history(json.loads(response.message)):
            print(line, file=out)
        return EXIT_OK
    print(f'{"forgot" if response.success else "not reset"}: {response.message}', file=out)
    return EXIT_OK if response.success else EXIT_REJECTED


def _report_plan(node: SayNode, answer: SubmitRequest.Response,
                 previous: Optional[PlanMsg], started: float, timeout: float, out) -> int:
    """Print what became of the plan of a new request; return the exit code."""
    wanted = answer.preference_revision
    if answer.plan_state == 'failed':
        print(f'say: the gate accepted the request (preference revision {wanted}) but '
              f'planning failed: {answer.plan_detail}', file=sys.stderr)
        return EXIT_PLAN_FAILED
    if answer.plan_state != 'planned':
        print(f'say: the gate accepted the request (preference revision {wanted}) but no '
              f'plan arrived: {answer.plan_detail}', file=sys.stderr)
        return EXIT_NO_PLAN
    latency = time.monotonic() - started
    current = node.current_plan(timeout)
    if current is None or not current.has_plan or current.plan.revision < answer.plan_revision:
        print(f'plan revision {answer.plan_revision} for preference revision {wanted} '
              f"({latency:.2f} s); the replanner's {SERVICE_GET_PLAN} did not give it within "
              f'{timeout:g} s, so its steps are not shown', file=out)
        return EXIT_OK
    _print_plan(current.plan, previous, latency, out)
    return EXIT_OK


def run(node: SayNode, options: argparse.Namespace, out=sys.stdout) -> int:
    """Submit the request, print the verdict and the plan; return the exit code."""
    if options.history or options.forget:
        return run_service(node, options, out)
    started = time.monotonic()
    if not node.spin_until(node.submit.service_is_ready, options.timeout):
        print(f'say: {node.no_gate(options.timeout)}', file=sys.stderr)
        return EXIT_NO_GATE
    previous = None
    if not options.no_plan:
        left = max(0.0, options.timeout - (time.monotonic() - started))
        before = node.current_plan(left)
        if before is None:
            print(f'say: no replanner answered {SERVICE_GET_PLAN} within {left:.1f} s; the '
                  'plan diff is not shown', file=sys.stderr)
        previous = before.plan if before is not None and before.has_plan else None
    request = SubmitRequest.Request(text=options.text, skip_plan=bool(options.no_plan),
                                    plan_timeout=float(options.plan_timeout))
    started = time.monotonic()
    wait = options.timeout + (0.0 if options.no_plan else options.plan_timeout)
    answer = node.call_client(node.submit, request, wait + ANSWER_GRACE)
    if answer is None:
        print(f'say: no answer from {SERVICE_SUBMIT} within {wait + ANSWER_GRACE:g} s: '
              f'{node.no_gate(options.timeout)}', file=sys.stderr)
        return EXIT_NO_GATE
    _print_decision(answer, out)
    if answer.decision == 'rejected':
        print(f'rejected: {answer.reason}; the robot keeps its current plan', file=out)
        return EXIT_REJECTED
    if answer.decision != 'new' or options.no_plan:
        if answer.decision == 'rephrase':
            print('no replan: the request says what the robot already follows', file=out)
        return EXIT_OK
    return _report_plan(node, answer, previous, started, options.timeout, out)


def main(args=None) -> None:
    """Run `say`; exits with the code `run` returns."""
    argv = remove_ros_args(args if args is not None else sys.argv)
    options = parse_args(argv[1:] if args is None else argv)
    rclpy.init(args=args)
    node = SayNode(**({'namespace': options.namespace} if options.namespace else {}))
    code = EXIT_NO_GATE
    try:
        code = run(node, options)
    except (KeyboardInterrupt, ExternalShutdownException):
        code = 130
    finally:
        node.destroy_node()
        rclpy.try_shutdown()
    sys.exit(code)


if __name__ == '__main__':
    main()
