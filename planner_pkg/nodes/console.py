"""`console`: a live web console of the tidying graph on viser, a pure ROS client.

It serves one page (viser's own client, no internet needed) at `http://<host>:<port>`: the 3D
scene (the Panda from `robot_description` driven by `joint_states`; receptacles, objects,
labels and plan arrows from `scene_markers`), and panels for the plan with each step's state,
the preference (the original summary, the accepted updates and the rules understood from
them), planner status, a timeline of requests and gate verdicts, what the 3D scene drew, and
the camera image (`camera/image`, at most `camera_rate` Hz; hidden when none comes). A
request typed into the box goes, on Send, through the gate's `submit_request` service, so the
page shows that very request's verdict, reason and new plan revision with its diff. Before
the service is up the request is held; if only `user_feedback` has a reader for a while (a
gate without the service), it goes there and the page says so. The console holds no state
of its own: restart it and it catches up from the latched topics.
"""

from __future__ import annotations

import threading
import time
from typing import Any, Dict, List, Optional, Tuple

from planner_msgs.msg import ActionDone, GateDecision, PlannerStatus
from planner_msgs.msg import Plan as PlanMsg
from planner_msgs.msg import Preference as PreferenceMsg
from planner_msgs.msg import Scene as SceneMsg
from planner_msgs.srv import SubmitRequest
from rclpy.callback_groups import MutuallyExclusiveCallbackGroup
from rclpy.node import Node
from rclpy.qos import qos_profile_sensor_data
from sensor_msgs.msg import Image, JointState
from std_msgs.msg import String
from visualization_msgs.msg import MarkerArray

from planner_pkg.nodes.common import (
    ACTION_DONE_QOS,
    FEEDBACK_QOS,
    GATE_QOS,
    JOINT_STATE_QOS,
    SERVICE_SUBMIT,
    STATE_QOS,
    TOPIC_ACTION_DONE,
    TOPIC_FEEDBACK,
    TOPIC_GATE,
    TOPIC_IMAGE,
    TOPIC_JOINT_STATES,
    TOPIC_PLAN,
    TOPIC_PREFERENCE,
    TOPIC_ROBOT_DESCRIPTION,
    TOPIC_SCENE,
    TOPIC_SCENE_MARKERS,
    TOPIC_STATUS,
    run_node,
)
from planner_pkg.nodes.console_scene import CameraPanel, MarkerView, RobotView
from planner_pkg.nodes.conversions import locations_from_msg, preference_from_msg, steps_of
from planner_pkg.nodes.parameters import ParamSpec, declare_parameters
from planner_pkg.runtime.console_model import (
    ConsoleModel,
    PlanInfo,
    PreferenceInfo,
    StatusInfo,
    StepOutcome,
    Verdict,
)
from planner_pkg.runtime.console_view import (
    SceneInfo,
    answer_markdown,
    plan_markdown,
    preference_markdown,
    scene_markdown,
    status_markdown,
    timeline_markdown,
)

NODE_NAME = 'console'
CAMERA_AT, CAMERA_LOOKS_AT = (1.35, -1.05, 0.95), (0.15, 0.0, 0.2)
SCENE_PANEL_PERIOD = 1.0   # seconds between updates of the scene panel (joint counts change fast)
SERVICE_GRACE = 15.0       # seconds a held request waits for submit_request once the topic is up
PARAMS = [
    ParamSpec('host', '127.0.0.1', 'Address the page is served on (0.0.0.0: every interface, '
              'to open it from another machine).'),
    ParamSpec('port', 8080, 'Port of the page; when it is taken the next free one is used '
              '(the log prints the address).', low=1, high=65535),
    ParamSpec('scene_rate', 20.0, 'Highest rate (Hz) at which the page is updated (robot '
              'pose, panels).', low=1.0, high=60.0),
    ParamSpec('camera_rate', 2.0, 'Most Hz at which the camera panel draws camera/image '
              '(0 = no camera panel).', low=0.0, high=30.0),
    ParamSpec('request_timeout', 150.0, 'Seconds to wait for the answer of a submit_request '
              "call (it waits for the plan, up to the gate's plan_wait), and for a gate to come "
              'up for a request sent before any was running.', low=1.0),
]


class Panels:
    """The GUI of the page: the request box and the markdown panels."""

    def __init__(self, server: Any, on_send, camera_rate: float = 0.0) -> None:
        gui = server.gui
        gui.configure_theme(control_width='large', dark_mode=False)
        with gui.add_folder('Request'):
            self.text = gui.add_text('Request', initial_value='', multiline=True,
                                     hint='e.g. "Actually, the toys go on the shelf."')
            self.send = gui.add_button('Send', hint='Send through the gate (submit_request)')
            self.answer = gui.add_markdown(answer_markdown(ConsoleModel()))
        with gui.add_folder('Status'):
            self.status = gui.add_markdown('')
        with gui.add_folder('Scene'):
            self.scene = gui.add_markdown(scene_markdown(SceneInfo()))
        with gui.add_folder('Plan'):
            self.plan = gui.add_markdown('')
        with gui.add_folder('Preference'):
            self.preference = gui.add_markdown('')
        self.camera: Optional[CameraPanel] = None
        if camera_rate > 0:
            with gui.add_folder('Camera'):
                self.camera = CameraPanel(gui, camera_rate)
        with gui.add_folder('Timeline', expand_by_default=True):
            self.timeline = gui.add_markdown('')
        self.send.on_click(lambda _event: on_send(self.text.value))
        self._shown: Dict[str, str] = {}

    def show(self, model: ConsoleModel) -> None:
        """Render every panel from `model` (only the ones that changed go to the page)."""
        for key, handle, render in (('answer', self.answer, answer_markdown),
                                    ('status', self.status, status_markdown),
                                    ('plan', self.plan, plan_markdown),
                                    ('preference', self.preference, preference_markdown),
                                    ('timeline', self.timeline, timeline_markdown)):
            content = render(model)
            self._set(key, handle, content)

    def show_scene(self, scene: SceneInfo) -> None:
        """Render the scene panel."""
        self._set('scene', self.scene, scene_markdown(scene))

    def _set(self, key: str, handle: Any, content: str) -> None:
        if self._shown.get(key) != content:
            handle.content = content
            self._shown[key] = content


class ConsoleNode(Node):
    """Subscribe to the graph, keep a ConsoleModel, show it on a viser page."""

    def __init__(self, server: Any = None, **node_kwargs: Any) -> None:
        super().__init__(NODE_NAME, **node_kwargs)
        self.params = declare_parameters(self, PARAMS)
        if server is None:
            import viser

            server = viser.ViserServer(host=self.params['host'], port=self.params['port'],
                                       label='planner_pkg console', verbose=False)
        self.server = server
        self.url = f'http://{self.params["host"]}:{server.get_port()}'
        self.model = ConsoleModel()
        self.robot = RobotView(server)
        self.markers = MarkerView(server)
        server.scene.add_grid('/ground', width=4.0, height=4.0, cell_size=0.25)
        server.initial_camera.position = CAMERA_AT
        server.initial_camera.look_at = CAMERA_LOOKS_AT
        self.panels = Panels(server, self.send_request, self.params['camera_rate'])
        self._dirty = threading.Event()
        self._dirty.set()
        self._pending: Dict[int, Tuple[Any, float]] = {}
        self._held: List[Tuple[int, str, float]] = []   # sent before any gate was up
        self._topic_since: Optional[float] = None       # when user_feedback got a reader
        self._lock = threading.Lock()
        self._markers: Optional[MarkerArray] = None
        self._scene_shown = 0.0
        self._subscribe()
        self.feedback = self.create_publisher(String, TOPIC_FEEDBACK, FEEDBACK_QOS)
        self.submit = self.create_client(SubmitRequest, SERVICE_SUBMIT,
                                         callback_group=MutuallyExclusiveCallbackGroup())
        self.create_timer(1.0 / self.params['scene_rate'], self._tick)
        self.get_logger().info(f'console: open {self.url} in a browser')

    def _subscribe(self) -> None:
        subs = [(PlanMsg, TOPIC_PLAN, self._on_plan, STATE_QOS),
                (ActionDone, TOPIC_ACTION_DONE, self._on_done, ACTION_DONE_QOS),
                (GateDecision, TOPIC_GATE, self._on_decision, GATE_QOS),
                (PreferenceMsg, TOPIC_PREFERENCE, self._on_preference, STATE_QOS),
                (PlannerStatus, TOPIC_STATUS, self._on_status, STATE_QOS),
                (SceneMsg, TOPIC_SCENE, self._on_scene, STATE_QOS),
                (JointState, TOPIC_JOINT_STATES, self._on_joints, JOINT_STATE_QOS),
                (String, TOPIC_ROBOT_DESCRIPTION, self._on_description, STATE_QOS),
                (MarkerArray, TOPIC_SCENE_MARKERS, self._on_markers, STATE_QOS)]
        if self.panels.camera is not None:
            subs.append((Image, TOPIC_IMAGE, self._on_image, qos_profile_sensor_data))
        for kind, topic, callback, qos in subs:
            self.create_subscription(kind, topic, callback, qos)

    # -- the graph ------------------------------------------------------------------------

    def _on_plan(self, msg: PlanMsg) -> None:
        self.model.see_plan(PlanInfo(int(msg.revision), int(msg.preference_revision),
                                     tuple(steps_of(msg)), msg.backend, msg.strategy,
                                     tuple(msg.diagnostics)))
        self._dirty.set()

    def _on_done(self, msg: ActionDone) -> None:
        self.model.see_outcome(StepOutcome(int(msg.plan_revision), int(msg.step_index),
                                           msg.object_name, msg.receptacle, bool(msg.success),
                                           msg.reason, bool(msg.final)))
        self._dirty.set()

    def _on_decision(self, msg: GateDecision) -> None:
        self.model.see_decision(Verdict(msg.decision, msg.reason, msg.text, msg.request_id,
                                        float(msg.similarity), msg.matched,
                                        int(msg.preference_revision)))
        self._dirty.set()

    def _on_preference(self, msg: PreferenceMsg) -> None:
        rules = tuple(r for r in preference_from_msg(msg).rules if r.in_force)
        self.model.see_preference(PreferenceInfo(int(msg.revision), msg.text, msg.source,
                                                 tuple(msg.history), rules))
        self._dirty.set()

    def _on_status(self, msg: PlannerStatus) -> None:
        self.model.see_status(StatusInfo(msg.state, int(msg.revision), msg.detail,
                                         tuple(msg.needs_help)))
        self._dirty.set()

    def _on_scene(self, msg: SceneMsg) -> None:
        self.model.see_placements(locations_from_msg(msg))
        self._dirty.set()

    def _on_joints(self, msg: JointState) -> None:
        self.robot.set_joints(list(msg.name), list(msg.position))

    def _on_image(self, msg: Image) -> None:
        self.panels.camera.offer(msg.width, msg.height, msg.encoding, msg.step, msg.data)

    def _on_description(self, msg: String) -> None:
        threading.Thread(target=self._load_robot, args=(msg.data,), name='console-urdf',
                         daemon=True).start()

    def _load_robot(self, text: str) -> None:
        try:
            mode = self.robot.load(text)
        except Exception as exc:  # noqa: BLE001 - a bad URDF must not stop the console
            self.get_logger().error(f'robot_description could not be drawn: {exc}')
            return
        self.get_logger().info(f'robot drawn from robot_description ({mode})')

    def _on_markers(self, msg: MarkerArray) -> None:
        with self._lock:
            self._markers = msg

    def _tick(self) -> None:
        """Push what changed to the page, at most `scene_rate` times a second."""
        try:
            self.robot.apply()
            with self._lock:
                markers, self._markers = self._markers, None
            if markers is not None:
                self.markers.apply(markers.markers)
            if self.panels.camera is not None:
                self.panels.camera.update()
            self._expire_requests()
            now = time.monotonic()
            if now - self._scene_shown >= SCENE_PANEL_PERIOD:
                self._scene_shown = now
                self.panels.show_scene(SceneInfo(
                    self.robot.mode, self.robot.received, self.robot.travel,
                    self.markers.counts(), tuple(self.markers.labels.values())))
            if self._dirty.is_set():
                self._dirty.clear()
                self.panels.show(self.model)
        except Exception as exc:  # noqa: BLE001 - the page may lag, the console stays up
            self.get_logger().error(f'page update failed: {exc!r}')

    # -- requests -------------------------------------------------------------------------

    def send_request(self, text: str) -> int:
        """Send `text` as a request (viser's thread calls this on Send); return its ticket.

        Without the gate's service the request is held and sent as soon as it comes up (on
        `user_feedback` if only that comes), or fails visibly after `request_timeout`.
        """
        with self._lock:
            waiting = bool(self._held)
        route = '' if waiting else self._route()   # after those already held, in order
        request = self.model.submit(text, route or 'held')
        if route:
            self._dispatch(request.ticket, text, route)
        else:
            with self._lock:
                self._held.append((request.ticket, text, time.monotonic()))
        self._dirty.set()
        return request.ticket

    def _route(self) -> str:
        """Return how to send a request now: the service, the topic, or '' (hold it).

        The topic only once it has had a reader for SERVICE_GRACE s and the service still is
        not there (a gate without it): just after discovery a topic message can still be
        lost, the service is found a little later than the topic, and only its answer
        carries the verdict with the plan.
        """
        if self.submit.service_is_ready():
            return 'submit_request'
        if self.feedback.get_subscription_count() == 0:
            self._topic_since = None
            return ''
        if self._topic_since is None:
            self._topic_since = time.monotonic()
        waited = time.monotonic() - self._topic_since
        return 'user_feedback' if waited >= SERVICE_GRACE else ''

    def _dispatch(self, ticket: int, text: str, route: str) -> None:
        try:
            if route == 'user_feedback':
                self.feedback.publish(String(data=text))
            else:
                future = self.submit.call_async(SubmitRequest.Request(text=text))
                with self._lock:
                    self._pending[ticket] = (future, time.monotonic())
                future.add_done_callback(lambda f, t=ticket: self._on_answer(t, f))
        except Exception as exc:  # noqa: BLE001 - e.g. text that is not valid for a string
            self.model.failed(ticket, f'could not be sent: {exc}')

    def _send_held(self) -> None:
        """Send the requests held for a gate, oldest first, once one is there."""
        route = self._route() if self._held else ''
        if not route:
            return
        with self._lock:
            held, self._held = self._held, []
        for ticket, text, _ in held:
            self.model.rerouted(ticket, route)
            self._dispatch(ticket, text, route)
        self._dirty.set()

    def _on_answer(self, ticket: int, future: Any) -> None:
        with self._lock:
            if self._pending.pop(ticket, None) is None:
                return  # expired already
        try:
            r = future.result()
        except Exception as exc:  # noqa: BLE001 - the call failed (the gate went away)
            self.model.failed(ticket, f'submit_request failed: {exc}')
        else:
            self.model.answered(ticket, Verdict(
                r.decision, r.reason, self.model.requests[ticket - 1].text, r.request_id,
                float(r.similarity), r.matched, int(r.preference_revision),
                int(r.plan_revision), r.plan_state, r.plan_detail))
        self._dirty.set()

    def _expire_requests(self) -> None:
        limit = self.params['request_timeout']
        now = time.monotonic()
        self._send_held()
        with self._lock:
            late = [t for t, (_, sent) in self._pending.items() if now - sent > limit]
            for ticket in late:
                future, _ = self._pending.pop(ticket)
                future.cancel()
            unsent = [t for t, _, held in self._held if now - held > limit]
            self._held = [h for h in self._held if h[0] not in unsent]
        for ticket in late:
            self.model.failed(ticket, f'the gate did not answer within {limit:g} s')
            self._dirty.set()
        for ticket in unsent:
            self.model.failed(ticket, f'no gate came up within {limit:g} s: not sent')
            self._dirty.set()

    def destroy_node(self) -> None:
        """Stop the web server, cancel the calls still waiting for the gate, then the node.

        A call left pending while its client is destroyed fails with "cannot use
        Destroyable" in a task nobody reads, and rclpy prints it at exit.
        """
        with self._lock:
            pending, self._pending = list(self._pending.values()), {}
        for future, _ in pending:
            future.cancel()
        try:
            self.server.stop()
        finally:
            super().destroy_node()


def main(args=None) -> None:
    """Run the console until Ctrl-C."""
    run_node(ConsoleNode, args, NODE_NAME, 'a live web console of the graph (viser): 3D '
             'scene, plan, preference, timeline, a request box', PARAMS)


if __name__ == '__main__':
    main()
