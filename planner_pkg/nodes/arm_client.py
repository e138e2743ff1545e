"""The executor's side of the `pick_place` action (`arm:=external`): one blocking goal at a time.

`ActionArm.execute` runs on the executor's arm thread; the node's executor (another thread)
delivers the responses. It waits for a server as long as it takes, saying so in the log every
`log_every` seconds, and never cancels a goal except at shutdown (`stop`). A goal the server
does not answer within `ack_timeout` seconds (a server that went away after it was discovered)
is sent again once a server is up; it never counts as a failed step. A goal accepted but not
finished within `goal_timeout` seconds (0: no limit) is cancelled and fails `goal_timeout`.
"""

from __future__ import annotations

import threading
import time
from typing import Any, Callable, Optional

from planner_msgs.action import PickPlace
from rclpy.action import ActionClient
from rclpy.node import Node

from planner_pkg.runtime.arm import REASON_CANCELLED, ArmGoal, ArmResult

ACTION_PICK_PLACE = 'pick_place'
REASON_REJECTED = 'rejected'   # the server refused the goal (e.g. busy with another client's)
REASON_NO_SERVER = 'no_server'
REASON_GOAL_TIMEOUT = 'goal_timeout'   # accepted, but no result within goal_timeout: cancelled
_TIMED_OUT = object()


class ActionArm:
    """Send `ArmGoal`s to any `pick_place` server and wait for their results."""

    def __init__(self, node: Node, name: str = ACTION_PICK_PLACE,
                 log_every: float = 5.0, ack_timeout: float = 10.0,
                 goal_timeout: float = 0.0) -> None:
        self.node = node
        self.ack_timeout = ack_timeout
        self.goal_timeout = goal_timeout
        self.name = name
        self.client = ActionClient(node, PickPlace, name)
        self.log_every = log_every
        self.phases: list = []
        self._stop = threading.Event()
        self._handle: Any = None

    def wait_for_server(self) -> bool:
        """Block until a server is up (logging while none is) or `stop`; True when up."""
        started = time.monotonic()
        while not self._stop.is_set():
            if self.client.wait_for_server(timeout_sec=min(1.0, self.log_every)):
                return True
            waited = time.monotonic() - started
            if waited >= self.log_every:
                self.node.get_logger().warning(
                    f'arm:=external: no {self.name!r} action server yet '
                    f"(waited {waited:.0f} s); start sim_arm or your robot's server")
                started = time.monotonic()
        return False

    def execute(self, goal: ArmGoal,
                on_phase: Optional[Callable[[str], None]] = None) -> ArmResult:
        """Send `goal`, wait for its result; refusals and a stop are results too."""
        msg = PickPlace.Goal(object_name=goal.object_name, receptacle=goal.receptacle,
                             plan_revision=int(goal.plan_revision),
                             step_index=int(goal.step_index))

        def feedback(fb) -> None:
            self.phases.append(fb.feedback.phase)
            if on_phase is not None:
                on_phase(fb.feedback.phase)

        handle = _TIMED_OUT
        while handle is _TIMED_OUT:
            if not self.wait_for_server():
                return ArmResult(False, REASON_NO_SERVER, '')
            handle = self._wait(self.client.send_goal_async(msg, feedback_callback=feedback),
                                self.ack_timeout)
            if handle is _TIMED_OUT:
                self.node.get_logger().warning(
                    f'no answer to goal {goal.object_name!r} -> {goal.receptacle!r} within '
                    f'{self.ack_timeout:g} s; sending it again when a server is up')
        if handle is None:
            return ArmResult(False, REASON_CANCELLED, '')
        if not handle.accepted:
            return ArmResult(False, REASON_REJECTED, '')
        self._handle = handle
        try:
            response = self._wait(handle.get_result_async(), self.goal_timeout or None)
        finally:
            self._handle = None
        if response is _TIMED_OUT:
            # An arm that does not finish is stopped, as a safety stop would: its step failed.
            self.node.get_logger().error(
                f'goal {goal.object_name!r} -> {goal.receptacle!r}: no result within '
                f'goal_timeout {self.goal_timeout:g} s; cancelling it')
            handle.cancel_goal_async()
            return ArmResult(False, REASON_GOAL_TIMEOUT, '')
        if response is None:
            return ArmResult(False, REASON_CANCELLED, '')
        res = response.result
        return ArmResult(bool(res.success), str(res.reason), str(res.final_location),
                         float(res.sim_time), float(res.wall_time))

    def _wait(self, future, timeout: Optional[float] = None) -> Any:
        """Return the future's result; None once `stop` was called; _TIMED_OUT after `timeout`."""
        done = threading.Event()
        future.add_done_callback(lambda _f: done.set())
        deadline = None if timeout is None else time.monotonic() + timeout
        while not done.wait(0.1):
            if self._stop.is_set():
                return None
            if deadline is not None and time.monotonic() > deadline:
                future.cancel()
                return _TIMED_OUT
        return future.result()

    def stop(self) -> None:
        """Shut down: cancel the goal in flight (the server honours it between phases)."""
        self._stop.set()
        handle = self._handle
        if handle is not None:
            try:
                handle.cancel_goal_async()
            except Exception:  # noqa: BLE001 - best effort while the node goes down
                pass

    def destroy(self) -> None:
        """Destroy the action client."""
        self.client.destroy()
