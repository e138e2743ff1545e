"""Helpers every node shares: topic names, QoS by meaning, the params file, running a node.

QoS follows docs/DESIGN.md: events are reliable with a queue; latest-state topics (scene,
preference, plan, status) are reliable + transient local depth 1 so that a node started late
still receives the current state.
"""

from __future__ import annotations

import faulthandler
import gc
import logging
import os
import signal
import sys
import threading
import time
from typing import Callable, Optional, Sequence

import rclpy
from rclpy.executors import ExternalShutdownException
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy
from rclpy.signals import SignalHandlerOptions

from planner_pkg.core.resources import config_path
from planner_pkg.nodes.log_bridge import bridge_logging, quiet_libraries
from planner_pkg.nodes.parameters import ParamSpec

LOG = logging.getLogger(__name__)
EXIT_BAD_START = 2

# Every name is relative, so `--ros-args -r __ns:=/robot1` moves a whole node (or, given to
# bringup or planner-demo, the whole graph) and two robots can share one ROS_DOMAIN_ID. A node
# in the root namespace still sees /scene, /plan, ... as before.
TOPIC_FEEDBACK = 'user_feedback'
TOPIC_SCENE = 'scene'
TOPIC_PREFERENCE = 'preference'
TOPIC_GATE = 'gate_decision'
TOPIC_PLAN = 'plan'
TOPIC_ACTION_DONE = 'action_done'
TOPIC_STATUS = 'planner_status'
TOPIC_GATE_STATUS = 'gate_status'
TOPIC_DIAGNOSTICS = 'diagnostics'
# The world state (docs/INTERFACES.md): published by the world's owner (nodes/world_state.py),
# read by the console and any RViz or recorder.
TOPIC_JOINT_STATES = 'joint_states'
TOPIC_ROBOT_DESCRIPTION = 'robot_description'
TOPIC_TF = 'tf'
TOPIC_TF_STATIC = 'tf_static'
TOPIC_SCENE_MARKERS = 'scene_markers'
TOPIC_IMAGE = 'camera/image'
TOPIC_CAMERA_INFO = 'camera/camera_info'
SERVICE_RESET = 'reset_preference'
SERVICE_HISTORY = 'preference_history'
SERVICE_SUBMIT = 'submit_request'
SERVICE_GET_PLAN = 'get_plan'


def event_qos(depth: int = 10) -> QoSProfile:
    """Return the QoS of an event stream: reliable, volatile, keep the last `depth`."""
    return QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=depth,
                      reliability=ReliabilityPolicy.RELIABLE,
                      durability=DurabilityPolicy.VOLATILE)


def state_qos() -> QoSProfile:
    """Return the QoS of a latest-state topic: reliable, transient local, depth 1."""
    return QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=1,
                      reliability=ReliabilityPolicy.RELIABLE,
                      durability=DurabilityPolicy.TRANSIENT_LOCAL)


# Requests and verdicts come in bursts (a flood test sends 100 a second): both ends keep up
# to BURST_DEPTH samples, so the reliable reader acks at once and nothing is overwritten
# while the gate works through its queue. Depth does not take part in QoS matching, so a
# depth-10 `ros2 topic pub` still connects.
BURST_DEPTH = 1000
FEEDBACK_QOS = event_qos(BURST_DEPTH)
GATE_QOS = event_qos(BURST_DEPTH)
ACTION_DONE_QOS = event_qos(50)
STATE_QOS = state_qos()
JOINT_STATE_QOS = event_qos(10)
TF_QOS = event_qos(100)


# ---------------------------------------------------------------------------------------------
# Config files


def default_params_file() -> str:
    """Return config/planner.yaml (installed copy first)."""
    return config_path('planner.yaml')


# ---------------------------------------------------------------------------------------------
# Running


def stopped_by_signal(context: rclpy.context.Context, grace: float = 2.0) -> bool:
    """Return True when the context goes down within `grace` s (a Ctrl-C is under way).

    rclpy shuts contexts down from its own signal thread, shortly after Python raised
    KeyboardInterrupt wherever the main thread was; inside rclpy's message conversion that
    KeyboardInterrupt surfaces as a RuntimeError while the context may still look alive.
    """
    deadline = time.monotonic() + grace
    while context.ok() and time.monotonic() < deadline:
        time.sleep(0.01)  # waiting on rclpy's signal thread; there is nothing to wait on
    return not context.ok()


# The longest a node's main thread waits inside rclpy before it looks at Python's signal
# flags again: Ctrl-C then stops a node even when rclpy's own C signal handler did not wake
# its wait (a node with no timers and no traffic used to hang on SIGINT under load).
SPIN_WAKE = 0.25


class StopOnSignal:
    """SIGINT and SIGTERM ask the spin loop to stop; a second one interrupts at once.

    A node run by `run_node` takes its signals itself instead of leaving them to rclpy, whose
    handler raises KeyboardInterrupt wherever the main thread is (inside a message conversion
    or a wait, too) and shuts the context down from its own thread while the node's threads
    still use it. Here the handler only sets a flag; the loop sees it within `SPIN_WAKE` and
    the node goes down in order: executor, node (its step in progress first), context.
    """

    def __init__(self) -> None:
        self.requested = threading.Event()
        for signum in (signal.SIGINT, signal.SIGTERM):
            signal.signal(signum, self._on_signal)

    def _on_signal(self, signum: int, _frame) -> None:
        if self.requested.is_set():
            raise KeyboardInterrupt   # asked twice: stop now
        self.requested.set()


# How long a node's clean-up after Ctrl-C may take (its own state is saved first, then rclpy
# and the middleware finish), on top of a node's `cleanup_wait` (what it waits for on purpose).
# Once, under heavy load on Kilted, rcl's node teardown never returned; a node that stops must
# stop, so the process then exits anyway, saying so.
CLEANUP_LIMIT = 10.0


def _cleanup_stuck(name: str, limit: float) -> None:
    """Exit a node whose clean-up did not finish within `limit` s, with its stacks."""
    print(f'{name}: clean-up did not finish within {limit:g} s after the stop; '
          'exiting without it (the stacks follow)', file=sys.stderr, flush=True)
    faulthandler.dump_traceback(file=sys.stderr, all_threads=True)
    sys.stderr.flush()
    os._exit(0)


def spin_node(node: Node, executor: Optional[rclpy.executors.Executor] = None,
              stop: Optional[StopOnSignal] = None) -> None:
    """Spin `node` until Ctrl-C, `stop` or an external shutdown, then clean up."""
    if executor is None:
        executor = rclpy.executors.SingleThreadedExecutor(context=node.context)
    try:
        executor.add_node(node)
        while node.context.ok() and not (stop is not None and stop.requested.is_set()):
            executor.spin_once(timeout_sec=SPIN_WAKE)
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    except RuntimeError:
        # A message being taken when Ctrl-C arrives can fail with a RuntimeError instead of
        # KeyboardInterrupt: a clean stop if the context goes down, a real error otherwise.
        if not stopped_by_signal(node.context):
            raise
    finally:
        # a node that may wait on purpose first (a model still loading) says how long
        limit = CLEANUP_LIMIT + float(getattr(node, 'cleanup_wait', 0.0))
        watchdog = threading.Timer(limit, _cleanup_stuck, args=(node.get_name(), limit))
        watchdog.daemon = True
        watchdog.start()
        executor.shutdown(timeout_sec=1.0)
        node.destroy_node()
        rclpy.try_shutdown()
        watchdog.cancel()


def freeze_heap() -> int:
    """Collect once, then move every object alive now out of the collector's sight.

    Call it when a process has loaded what it keeps for its lifetime (modules, models, the
    world). A full collection walks every tracked object: with torch, transformers and
    spaCy loaded that is about 475,000 objects and took 0.5 s here, a pause that lands on
    whichever request or step is running when the collector decides to (one in about 40
    gate decisions). Frozen objects are never walked again, so later collections only
    see what was allocated since. Returns how many objects were frozen.
    """
    gc.collect()
    gc.freeze()
    return gc.get_freeze_count()


def run_node(factory: Callable[[], Node], args: Optional[Sequence[str]], node_name: str,
             summary: str, specs: Sequence[ParamSpec] = (),
             executor: Optional[Callable[[Node], rclpy.executors.Executor]] = None) -> None:
    """Be a node's console script: `--help`, or init, build with `factory`, spin, shut down.

    `executor` builds the executor for the node (default: rclpy.spin's single thread).

    A node that cannot start (a bad parameter value, a missing file or key) prints one line
    naming the problem and exits with status 2; no traceback.
    """
    from planner_pkg.nodes.diagnostics import PARAMS as DIAGNOSTICS_PARAMS

    if wants_help(args, node_name, summary, list(specs) + DIAGNOSTICS_PARAMS):
        return
    quiet_libraries()
    # `kill -USR1 <pid>` prints every thread's stack to stderr: how a stuck node is diagnosed;
    # a crash in C (SIGSEGV, SIGABRT, ...) prints them too.
    faulthandler.register(signal.SIGUSR1, all_threads=True)
    faulthandler.enable(all_threads=True)
    stop = StopOnSignal()
    rclpy.init(args=args, signal_handler_options=SignalHandlerOptions.NO)
    bridge_logging({'': rclpy.logging.get_logger(node_name)})
    try:
        node = factory()
    except KeyboardInterrupt:   # asked twice while the node was being built
        _shutdown_after_failed_start()
        return
    except Exception as exc:  # noqa: BLE001 - every start-up failure is one line
        LOG.debug('start-up failed', exc_info=True)
        print(f'{node_name}: cannot start: {exc}', file=sys.stderr)
        _shutdown_after_failed_start()
        sys.exit(EXIT_BAD_START)
    bridge_logging({'': node.get_logger()})
    freeze_heap()
    spin_node(node, executor(node) if executor is not None else None, stop)


def _shutdown_after_failed_start() -> None:
    """Shut rclpy down; on Kilted that also destroys the half-built node, which may fail."""
    try:
        rclpy.try_shutdown()
    except Exception:  # noqa: BLE001 - a half-built node's destroy_node is not ours to fix
        LOG.debug('shutdown after a failed start', exc_info=True)


def wants_help(args: Optional[Sequence[str]], node_name: str, summary: str,
               specs: Sequence[ParamSpec] = ()) -> bool:
    """Print usage and the parameters when the non-ROS arguments ask for --help."""
    import sys

    from rclpy.utilities import remove_ros_args

    argv = list(args) if args is not None else sys.argv
    rest = remove_ros_args(argv)[1:] if args is None else remove_ros_args(argv)
    if not ({'-h', '--help'} & set(rest)):
        return False
    print(f'{node_name}: {summary}\n')
    print(f'usage: ros2 run planner_pkg {node_name} [--ros-args -p NAME:=VALUE ...]\n')
    if specs:
        print('parameters:')
        for spec in specs:
            default = spec.default if spec.default != [] else '[]'
            print(f'  {spec.name} (default {default!r}): {spec.description}')
    return True
