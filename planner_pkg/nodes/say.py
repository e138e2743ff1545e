"""`say "text"`: publish one /user_feedback, print the gate's decision and the new plan's diff.

The stand-in for `ros2 topic pub --once /user_feedback std_msgs/msg/String "{data: ...}"`
where ros2cli is absent. It publishes only once the semantic gate says `ready` on the
latched /gate_status and both topics are matched, so a request is never sent into
discovery. `say --history` prints the gate's recorded preference history, `say --forget`
goes back to the example summary (both services of the gate). Exit codes: 0 the request was
taken (new plan printed, or a rephrasing; history printed; preference reset), 1 the gate
rejected it (reason printed) or refused the reset, 2 no gate answered within --timeout,
3 the gate accepted it but no plan for it arrived within --plan-timeout.
"""

from __future__ import annotations

import argparse
import datetime
import json
import sys
import time
from typing import Any, List, Optional, Sequence

from planner_msgs.msg import GateDecision, PlannerStatus
from planner_msgs.msg import Plan as PlanMsg
import rclpy
from rclpy.exceptions import InvalidNamespaceException
from rclpy.executors import ExternalShutdownException
from rclpy.node import Node
from rclpy.utilities import remove_ros_args
from rclpy.validate_namespace import validate_namespace
from std_msgs.msg import String
from std_srvs.srv import Trigger

from planner_pkg.nodes.common import (
    FEEDBACK_QOS,
    GATE_QOS,
    SERVICE_HISTORY,
    SERVICE_RESET,
    STATE_QOS,
    TOPIC_FEEDBACK,
    TOPIC_GATE,
    TOPIC_GATE_STATUS,
    TOPIC_PLAN,
    TOPIC_STATUS,
)
from planner_pkg.nodes.conversions import steps_of
from planner_pkg.runtime.plan_diff import diff_plans, format_diff, format_steps

NODE_NAME = 'say'

EXIT_OK, EXIT_REJECTED, EXIT_NO_GATE, EXIT_NO_PLAN = 0, 1, 2, 3


class SayNode(Node):
    """Publish one request and collect the answers."""

    def __init__(self, **node_kwargs: Any) -> None:
        super().__init__(NODE_NAME, **node_kwargs)
        self.decisions: List[GateDecision] = []
        self.plans: List[PlanMsg] = []
        self.status: Optional[PlannerStatus] = None
        self.gate_status: Optional[PlannerStatus] = None
        self.publisher = self.create_publisher(String, TOPIC_FEEDBACK, FEEDBACK_QOS)
        self.decision_sub = self.create_subscription(GateDecision, TOPIC_GATE,
                                                     self.decisions.append, GATE_QOS)
        self.create_subscription(PlanMsg, TOPIC_PLAN, self.plans.append, STATE_QOS)
        self.create_subscription(PlannerStatus, TOPIC_STATUS, self._on_status, STATE_QOS)
        self.create_subscription(PlannerStatus, TOPIC_GATE_STATUS, self._on_gate_status,
                                 STATE_QOS)

    def _on_status(self, msg: PlannerStatus) -> None:
        self.status = msg

    def _on_gate_status(self, msg: PlannerStatus) -> None:
        self.gate_status = msg

    def gate_ready(self) -> bool:
        """Return True when the gate said `ready` and both request topics are matched."""
        return (self.gate_status is not None and self.gate_status.state == 'ready'
                and self.publisher.get_subscription_count() > 0
                and self.decision_sub.get_publisher_count() > 0)

    def wait_for_gate(self, timeout: float) -> Optional[str]:
        """Wait until the gate is ready; return None, or why it is not (one sentence)."""
        if self.spin_until(self.gate_ready, timeout):
            return None
        if self.gate_status is None:
            return (f'no semantic_gate is listening on {self.publisher.topic_name} after '
                    f'{timeout:g} s (nothing on {self.resolve_topic_name(TOPIC_GATE_STATUS)}); '
                    'is the graph running (bringup, or planner-demo --interactive) on this '
                    'ROS_DOMAIN_ID and in this namespace?')
        if self.gate_status.state != 'ready':
            return (f'the semantic_gate is still {self.gate_status.state} after {timeout:g} s '
                    f'({self.gate_status.detail}); try a longer --timeout')
        return (f'the semantic_gate is ready but {self.publisher.topic_name} or '
                f'{self.decision_sub.topic_name} did not connect within {timeout:g} s')

    def call(self, service: str, timeout: float) -> Optional[Trigger.Response]:
        """Call one of the gate's Trigger services; None when it does not answer in time."""
        client = self.create_client(Trigger, service)
        deadline = time.monotonic() + timeout
        if not client.wait_for_service(timeout_sec=timeout):
            return None
        future = client.call_async(Trigger.Request())
        if not self.spin_until(future.done, max(0.0, deadline - time.monotonic()) + 5.0):
            return None
        return future.result()

    def current_plan(self, timeout: float) -> Optional[PlanMsg]:
        """Return the plan the robot follows now (None when the replanner has published none).

        The replanner's latched /planner_status names its last plan revision, so this waits
        for that plan's latched copy instead of guessing from discovery how long it takes.
        """
        self.spin_until(lambda: self.status is not None, timeout)
        wanted = self.status.revision if self.status is not None else 0
        if wanted > 0:
            self.spin_until(lambda: bool(self.plans) and self.plans[-1].revision >= wanted,
                            timeout)
        return self.plans[-1] if self.plans else None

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
        prog='say', description='Send one request to the tidying robot on /user_feedback and '
        'print the semantic gate decision and, if it is new, the new plan as a diff. '
        'Exit codes: 0 taken, 1 rejected, 2 no gate answered, 3 no plan arrived.')
    parser.add_argument('text', nargs='?', default=None,
                        help='the request, e.g. "put the toys on the shelf"')
    parser.add_argument('--timeout', type=float, default=30.0,
                        help='seconds to wait for the semantic_gate to be ready and answer '
                        '(default 30)')
    parser.add_argument('--plan-timeout', type=float, default=60.0,
                        help='seconds to wait for the plan of an accepted request (default 60)')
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


def _normal(text: str) -> str:
    return ' '.join(''.join(ch for ch in text if ch.isprintable() or ch.isspace()).split())


def _matches(decision: GateDecision, text: str) -> bool:
    return _normal(decision.text) == _normal(text)


def _await_decision(node: SayNode, text: str, seen: int,
                    timeout: float) -> Optional[GateDecision]:
    """Return the gate's decision on `text` (the first new one if the gate rewrote it)."""
    def answer() -> Optional[GateDecision]:
        return next((d for d in node.decisions[seen:] if _matches(d, text)), None)

    if node.spin_until(lambda: answer() is not None, timeout):
        return answer()
    # the gate rewrote the text (e.g. cut an oversized one): take its first answer
    return node.decisions[seen] if len(node.decisions) > seen else None


def _print_decision(decision: GateDecision, out) -> None:
    similarity = f', similarity {decision.similarity:.2f}' if decision.similarity else ''
    matched = f', matched "{decision.matched}"' if decision.matched else ''
    flags = f' [flags: {", ".join(decision.flags)}]' if decision.flags else ''
    print(f'gate: {decision.decision} ({decision.reason}{similarity}{matched}){flags}',
          file=out)


def _await_plan(node: SayNode, wanted: int, previous: Optional[PlanMsg],
                timeout: float) -> Optional[PlanMsg]:
    """Return the first plan newer than `previous` for preference revision `wanted`."""
    def new_plan() -> Optional[PlanMsg]:
        for plan in reversed(node.plans):
            if plan.preference_revision >= wanted and (
                    previous is None or plan.revision > previous.revision):
                return plan
        return None

    return new_plan() if node.spin_until(lambda: new_plan() is not None, timeout) else None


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


def run(node: SayNode, options: argparse.Namespace, out=sys.stdout) -> int:
    """Publish the request, wait for the answers, print them; return the exit code."""
    if options.history or options.forget:
        return run_service(node, options, out)
    problem = node.wait_for_gate(options.timeout)
    if problem is not None:
        print(f'say: {problem}', file=sys.stderr)
        return EXIT_NO_GATE
    previous = None if options.no_plan else node.current_plan(options.timeout)
    seen = len(node.decisions)
    node.publisher.publish(String(data=options.text))
    started = time.monotonic()
    decision = _await_decision(node, options.text, seen, options.timeout)
    if decision is None:
        print(f'say: no gate decision within {options.timeout:g} s (the semantic_gate node '
              'did not answer)', file=sys.stderr)
        return EXIT_NO_GATE
    _print_decision(decision, out)
    if decision.decision == 'rejected':
        print(f'rejected: {decision.reason}; the robot keeps its current plan', file=out)
        return EXIT_REJECTED
    if decision.decision != 'new' or options.no_plan:
        if decision.decision == 'rephrase':
            print('no replan: the request says what the robot already follows', file=out)
        return EXIT_OK
    wanted = decision.preference_revision
    plan = _await_plan(node, wanted, previous, options.plan_timeout)
    if plan is None:
        print(f'say: the gate accepted the request (preference revision {wanted}) but no '
              f'plan arrived within {options.plan_timeout:g} s', file=sys.stderr)
        return EXIT_NO_PLAN
    _print_plan(plan, previous, time.monotonic() - started, out)
    return EXIT_OK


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
