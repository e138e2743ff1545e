"""`planner-demo`: the offline closed loop end to end, with a scripted user.

The summarizer, semantic gate and replanner run in this process on a SingleThreadedExecutor
(the embedding backend, no network); the executor, which owns the PyBullet world, runs as a
child process, as in `bringup` (planner_pkg.nodes.child says why). The executor loads the
default scene, the summarizer generalises the example placements, the arm tidies, and a
scripted user (`DemoUser`, from the `demo:` section of the
examples file) sends (1) a rephrasing of the current preference, which must cause no replan,
and (2) a conflicting request mid-task, which must cause a replan that also moves objects
already put where the new request no longer wants them.

It prints a readable timeline and writes a run folder: `timeline.json`, `steps/*.png` (one
snapshot after every step), `final_front.png` / `final_top.png`, `summary.json`,
`summary.md` (where every object ended versus the final preference) and `bag/`, a rosbag2
(MCAP) of every topic of the run written by the recorder process (`record:=false` skips it).
The exit code is 0 only when every object ends where the final preference wants it and both
scripted checks held.
`--interactive` runs the graph until Ctrl-C instead, for requests sent with `say` or typed into
the web console, which both modes start in a process of its own (http://127.0.0.1:8080;
`console:=false` leaves it out, `console_port:=N` moves it).
"""

from __future__ import annotations

import os
import sys
import threading
import time
from typing import Any, Callable, Dict, List, Optional

from planner_msgs.msg import ActionDone, GateDecision, PlannerStatus
from planner_msgs.msg import Plan as PlanMsg
from planner_msgs.msg import Preference as PreferenceMsg
from planner_msgs.msg import Scene as SceneMsg
import rclpy
from rclpy.executors import ExternalShutdownException, SingleThreadedExecutor
from rclpy.node import Node
from std_msgs.msg import String

from planner_pkg.nodes.bringup import (
    SHARED,
    build_nodes,
    child_ended,
    destroy_nodes,
    spin_graph,
    start_executor,
)
from planner_pkg.nodes.child import NodeProcess
from planner_pkg.nodes.common import (
    ACTION_DONE_QOS,
    FEEDBACK_QOS,
    GATE_QOS,
    STATE_QOS,
    TOPIC_ACTION_DONE,
    TOPIC_FEEDBACK,
    TOPIC_GATE,
    TOPIC_PLAN,
    TOPIC_PREFERENCE,
    TOPIC_SCENE,
    TOPIC_STATUS,
    freeze_heap,
)
from planner_pkg.nodes.companions import (
    finish_recording,
    start_console,
    start_recorder,
    stop_console,
)
from planner_pkg.nodes.conversions import steps_of
from planner_pkg.nodes.log_bridge import quiet_libraries
from planner_pkg.runtime.plan_diff import (
    acceptable,
    diff_plans,
    format_diff,
    format_steps,
    reworded,
    unsatisfied,
)
from planner_pkg.tools.demo_args import DemoRun, parse_args, prepare
from planner_pkg.tools.demo_report import (
    Timeline,
    explain,
    failure_notes,
    plan_carried_out,
    scene_placements,
    stamp_seconds,
    write_run,
)

NODE_NAME = 'demo_user'


class DemoUser(Node):
    """Watch the graph's topics into a timeline; publish the scripted user's requests."""

    def __init__(self, timeline: Timeline, **node_kwargs: Any) -> None:
        super().__init__(NODE_NAME, **node_kwargs)
        self.timeline = timeline
        self.cond = threading.Condition()
        self.plans: List[PlanMsg] = []
        self.done: List[ActionDone] = []
        self.decisions: List[GateDecision] = []
        self.preferences: List[PreferenceMsg] = []
        self.status: Optional[PlannerStatus] = None
        self.scene: Optional[SceneMsg] = None
        self.healthy: Callable[[], bool] = lambda: True
        self.feedback = self.create_publisher(String, TOPIC_FEEDBACK, FEEDBACK_QOS)
        self.create_subscription(PlanMsg, TOPIC_PLAN, self._on_plan, STATE_QOS)
        self.create_subscription(ActionDone, TOPIC_ACTION_DONE, self._on_done, ACTION_DONE_QOS)
        self.create_subscription(GateDecision, TOPIC_GATE, self._on_decision, GATE_QOS)
        self.create_subscription(PreferenceMsg, TOPIC_PREFERENCE, self._on_preference,
                                 STATE_QOS)
        self.create_subscription(PlannerStatus, TOPIC_STATUS, self._on_status, STATE_QOS)
        self.create_subscription(SceneMsg, TOPIC_SCENE, self._on_scene, STATE_QOS)

    def _on_scene(self, msg: SceneMsg) -> None:
        self.scene = msg
        self._notify()

    def _notify(self) -> None:
        with self.cond:
            self.cond.notify_all()

    def _on_plan(self, msg: PlanMsg) -> None:
        previous = self.plans[-1] if self.plans else None
        self.plans.append(msg)
        steps = steps_of(msg)
        lines = [f'PLAN revision {msg.revision} for preference revision '
                 f'{msg.preference_revision} ({msg.backend}/{msg.strategy}, {len(steps)} steps)']
        lines += format_steps(steps)
        if previous is not None:
            lines.append(f'changes against revision {previous.revision}:')
            lines += format_diff(diff_plans(steps_of(previous), steps))
        lines += [f'  repair: {d}' for d in msg.diagnostics]
        self.timeline.add('plan', lines, revision=msg.revision,
                          preference_revision=msg.preference_revision, steps=steps,
                          diagnostics=list(msg.diagnostics))
        self._notify()

    def _on_done(self, msg: ActionDone) -> None:
        self.done.append(msg)
        outcome = 'ok' if msg.success else f'FAILED ({msg.reason}{", given up" * msg.final})'
        outcome = 'already there' if msg.reason == 'already_in_place' else outcome
        self.timeline.add('step', [f'STEP plan {msg.plan_revision} #{msg.step_index}: '
                                   f'{msg.object_name} -> {msg.receptacle}: {outcome} '
                                   f'({msg.wall_time:.2f} s)'],
                          plan_revision=msg.plan_revision, step_index=msg.step_index,
                          object=msg.object_name, receptacle=msg.receptacle,
                          success=msg.success, reason=msg.reason, wall_time=msg.wall_time,
                          stamp=stamp_seconds(msg))
        self._notify()

    def _on_decision(self, msg: GateDecision) -> None:
        self.decisions.append(msg)
        matched = f', matched "{msg.matched}"' if msg.matched else ''
        revision = (f' -> preference revision {msg.preference_revision}'
                    if msg.preference_revision else '')
        self.timeline.add('gate', [f'GATE {msg.decision} ({msg.reason}, similarity '
                                   f'{msg.similarity:.2f}{matched}){revision}'],
                          text=msg.text, decision=msg.decision, reason=msg.reason,
                          similarity=round(float(msg.similarity), 4), matched=msg.matched,
                          preference_revision=msg.preference_revision)
        self._notify()

    def _on_preference(self, msg: PreferenceMsg) -> None:
        if self.preferences and msg.revision <= self.preferences[-1].revision:
            return
        self.preferences.append(msg)
        self.timeline.add('preference', [f'PREFERENCE revision {msg.revision} ({msg.source}): '
                                         f'"{msg.text}"'],
                          revision=msg.revision, source=msg.source, text=msg.text,
                          history=list(msg.history))
        self._notify()

    def _on_status(self, msg: PlannerStatus) -> None:
        if msg.needs_help and list(msg.needs_help) != list(getattr(self.status, 'needs_help', [])):
            self.timeline.add('needs_help', [f'NEEDS HELP: {", ".join(msg.needs_help)}'],
                              objects=list(msg.needs_help))
        self.status = msg
        self._notify()

    def say(self, text: str, why: str) -> None:
        """Publish one request as the scripted user."""
        self.timeline.add('user', [f'USER ({why}): "{text}"'], text=text, why=why)
        self.feedback.publish(String(data=text))

    def wait_for(self, predicate: Callable[[], bool], timeout: float, what: str) -> None:
        """Block until `predicate()` holds; raise TimeoutError naming `what`."""
        deadline = time.monotonic() + timeout
        with self.cond:
            while not predicate():
                if not self.healthy():
                    raise TimeoutError(f'the executor stopped while waiting for {what}')
                remaining = deadline - time.monotonic()
                if remaining <= 0:
                    raise TimeoutError(f'timed out after {timeout:g} s waiting for {what}')
                self.cond.wait(min(0.1, remaining))


def run_script(user: DemoUser, nodes: Dict[str, Node], script: Dict[str, Any],
               timeout: float, arm: NodeProcess) -> Dict[str, Any]:
    """Drive the scripted user; return the checks it made."""
    checks: Dict[str, Any] = {}
    user.healthy = lambda: arm.alive
    user.wait_for(lambda: bool(user.plans), timeout, 'the first plan')
    rephrase = script.get('rephrase', '')
    if rephrase:
        after = int(script.get('rephrase_after_steps', 1))
        user.wait_for(lambda: len(user.done) >= after, timeout, f'{after} steps')
        revision_before = user.plans[-1].revision
        if rephrase == 'auto':
            rephrase = reworded(user.preferences[-1].text)
        seen = len(user.decisions)
        user.say(rephrase, 'a rephrasing of the current preference')
        user.wait_for(lambda: len(user.decisions) > seen, 30.0, 'the gate decision')
        decision = user.decisions[seen]
        checks['rephrase_decision'] = decision.decision
        checks['rephrase_ignored'] = decision.decision == 'rephrase'
    request = script.get('request', '')
    if request:
        after = int(script.get('request_after_steps', 3))
        user.wait_for(lambda: len(user.done) >= after, timeout, f'{after} steps')
        if rephrase:
            checks['rephrase_no_new_revision'] = user.plans[-1].revision == revision_before
        seen = len(user.decisions)
        user.say(request, 'a conflicting request, mid-task')
        user.wait_for(lambda: len(user.decisions) > seen, 30.0, 'the gate decision')
        decision = user.decisions[seen]
        checks['request_decision'] = decision.decision
        checks['request_replanned'] = False
        if decision.decision == 'new':
            wanted = decision.preference_revision
            user.wait_for(lambda: any(p.preference_revision >= wanted for p in user.plans),
                          timeout, 'the new plan')
            checks['request_replanned'] = True
    user.wait_for(lambda: plan_carried_out(user.plans, user.done, user.scene)
                  and not nodes['replanner'].coordinator.busy,
                  timeout, 'the arm to finish the newest plan')
    return checks


def finish_run(user: 'DemoUser', arm: NodeProcess, script: Dict[str, Any],
               checks: Dict[str, Any], folder: str, started: float,
               timeline: Timeline) -> bool:
    """Stop the arm (it takes the final pictures), write the run folder, print the verdict."""
    final = scene_placements(user.scene) if user.scene is not None else {}
    code = arm.stop()
    if code:
        print(f'planner-demo: the executor exited with code {code}', file=sys.stderr)
    for view in ('front', 'top'):
        if not os.path.exists(os.path.join(folder, f'final_{view}.png')):
            print(f'planner-demo: no final {view} snapshot (see the log above)',
                  file=sys.stderr)
    expected = dict(script.get('expected_final') or {})
    why = failure_notes(user.done, user.status.needs_help if user.status else ())
    ok = write_run(folder, timeline, checks, final, expected,
                   user.plans[-1] if user.plans else None, time.monotonic() - started, why)
    wrong = unsatisfied(final, expected)
    print(f'\nfinal state ({len(final)} objects), run folder {folder}:')
    for obj, where in sorted(final.items()):
        want = expected.get(obj)
        wanted = None if want is None or where in acceptable(want) else ' or '.join(
            acceptable(want))
        print(f'  {obj}: {where or "(table)"}{explain(obj, where, wanted, why)}')
    print(f'checks: {checks}')
    print(f'{"PASS" if ok else "FAIL"}: {len(expected) - len(wrong)}/{len(expected)} '
          f'objects where the final preference wants them '
          f'({time.monotonic() - started:.1f} s)')
    return ok


def _start_console(argv: List[str], port: int, folder: str) -> NodeProcess:
    """Start the web console as a child process logging into the run folder."""
    log = open(os.path.join(folder, 'console.log'), 'w', encoding='utf-8')
    print(f'console: http://127.0.0.1:{port} (log: {log.name})', flush=True)
    return start_console(argv, port, log)


def _carry_out(options, run: DemoRun, user: 'DemoUser', nodes: Dict[str, Node],
               executor: SingleThreadedExecutor, arm: NodeProcess, started: float) -> int:
    """Run the script (or, with --interactive, the graph until Ctrl-C); return the exit code."""
    if options.interactive:
        print('interactive: the graph runs until Ctrl-C; try  say "put the toys on the '
              'shelf"', flush=True)
        ended = spin_graph(executor, arm)
        if ended is not None:
            raise child_ended(ended, 'planner-demo')
        return 0
    try:
        checks = run_script(user, nodes, run.script, options.timeout, arm)
    except TimeoutError as exc:
        print(f'planner-demo: {exc}', file=sys.stderr)
        checks = {'finished': False}
    ok = finish_run(user, arm, run.script, checks, run.folder, started, user.timeline)
    return 0 if ok else 1


def main(args=None) -> None:
    """Run the demo (or the interactive graph); exit 0 only on a satisfied final state."""
    options = parse_args(list(sys.argv[1:] if args is None else args))
    run = prepare(options)
    started = time.monotonic()
    quiet_libraries()
    bag = os.path.join(run.folder, 'bag')
    recorder = start_recorder(bag, options.ros_argv, 'warn') \
        if options.companions.record else None
    rclpy.init(args=run.ros_args)
    arm = start_executor(run.ros_args)
    executor = SingleThreadedExecutor()   # no callback blocks (see gate_requests)
    nodes: Dict[str, Node] = {}
    code = 1
    spinner: Optional[threading.Thread] = None
    console = None
    try:
        user = DemoUser(Timeline())
        executor.add_node(user)
        nodes = build_nodes(include=SHARED)
        for node in nodes.values():
            executor.add_node(node)
        freeze_heap()
        if options.companions.console:
            console = _start_console(options.ros_argv, options.companions.port, run.folder)
        if not options.interactive:
            spinner = threading.Thread(target=executor.spin, name='demo-spin', daemon=True)
            spinner.start()
        code = _carry_out(options, run, user, nodes, executor, arm, started)
    except (KeyboardInterrupt, ExternalShutdownException):
        code = 0 if options.interactive else 130
    finally:
        stop_console(console)
        arm.interrupt()   # it finishes its step while the others go down
        executor.shutdown(timeout_sec=1.0)
        destroy_nodes(nodes)
        rclpy.try_shutdown()
        arm.stop()
        if spinner is not None:
            spinner.join(2.0)
        if recorder is not None:
            finish_recording(recorder, bag, 'planner-demo')
    sys.exit(code)


if __name__ == '__main__':
    main()
