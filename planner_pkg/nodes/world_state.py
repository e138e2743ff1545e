"""The world-state topics of whoever owns the PyBullet world (executor arm:=internal, sim_arm).

`WorldState` hangs a `sim_bridge.world_tap.WorldTap` on the world's step hook (PyBullet is
read only in the thread that steps it) and publishes from ROS timers what the tap last took
(docs/INTERFACES.md, "World state"):
- `joint_states` (sensor_msgs/JointState) and `tf` (the Panda's links, each object) at
  `joint_state_rate`;
- `robot_description` (the URDF, file:// meshes) and `tf_static` (world -> the arm's base,
  each receptacle, the camera), latched, once;
- `scene_markers` (visualization_msgs/MarkerArray), latched, when the world or the plan
  changed, at most `marker_rate`; arrows from each object still to move to its receptacle in
  the newest /plan (the node subscribes to `plan` itself, in both owners);
- `camera/image` + `camera/camera_info` at `camera_rate` (sensor-data QoS; 0 = off).
The owner calls `refresh()` where nothing steps the world (after a goal), so the topics show
where things came to rest. A world without poses (the fake world) publishes none of it.
"""

from __future__ import annotations

import threading
from typing import Any, Dict, List, Optional, Tuple

from planner_msgs.msg import Plan as PlanMsg
from rclpy.node import Node
from rclpy.qos import qos_profile_sensor_data
from sensor_msgs.msg import CameraInfo, Image, JointState
from std_msgs.msg import String
from tf2_msgs.msg import TFMessage
from visualization_msgs.msg import MarkerArray

from planner_pkg.nodes import world_msgs
from planner_pkg.nodes.common import (  # the topic names and QoS, one of each (common.py)
    JOINT_STATE_QOS,
    STATE_QOS,
    TF_QOS,
    TOPIC_CAMERA_INFO,
    TOPIC_IMAGE,
    TOPIC_JOINT_STATES,
    TOPIC_PLAN,
    TOPIC_ROBOT_DESCRIPTION,
    TOPIC_SCENE_MARKERS,
    TOPIC_TF,
    TOPIC_TF_STATIC,
)
from planner_pkg.nodes.parameters import ParamSpec

WORLD_STATE_PARAMS = [
    ParamSpec('joint_state_rate', 25.0, 'Hz of joint_states and tf (the Panda and the '
              'objects from the simulator; 0 = off).', low=0.0, high=240.0),
    ParamSpec('marker_rate', 5.0, 'Most Hz of scene_markers, sent when the world or the plan '
              'changed (0 = off).', low=0.0, high=100.0),
    ParamSpec('camera_rate', 2.0, 'Hz of camera/image and camera/camera_info from the '
              "simulator's TinyRenderer (0 = off; benchmarks set 0).", low=0.0, high=30.0),
    ParamSpec('camera_budget', 0.1, "Most share of the simulator thread's wall clock spent "
              'rendering: a slow renderer lowers the camera rate, never the arm.',
              low=0.01, high=1.0),
    ParamSpec('camera_width', 320, 'Camera image width in pixels.', low=16, high=4096),
    ParamSpec('camera_height', 240, 'Camera image height in pixels.', low=16, high=4096),
    ParamSpec('camera_fov', 50.0, "Camera's vertical field of view in degrees.",
              low=1.0, high=179.0),
    ParamSpec('frame_prefix', '', 'Prefix of every TF frame id but world (two robots in one '
              'TF tree); the default keeps the names of docs/INTERFACES.md.'),
]


class WorldState:
    """Publish the world-state topics of a PyBullet world owned by `node`."""

    def __init__(self, node: Node, world: Any, values: Dict[str, Any]) -> None:
        self.node = node
        self.tap = None
        if not hasattr(world, 'add_step_hook') or not hasattr(world, 'robot'):
            node.get_logger().info('world state topics (joint_states, tf, scene_markers, '
                                   'camera) are off: this world has no poses')
            return
        from sim_bridge.world_tap import Camera, WorldTap

        self.prefix = str(values['frame_prefix'])
        camera = Camera(int(values['camera_width']), int(values['camera_height']),
                        float(values['camera_fov']))
        self.tap = WorldTap(world, float(values['joint_state_rate']),
                            float(values['camera_rate']), camera,
                            camera_budget=float(values['camera_budget']))
        view = self.tap.view
        self._items = view.items()
        self._receptacles = view.receptacle_poses()
        self._arrows_lock = threading.Lock()
        self._plan: List[Tuple[str, str]] = []
        self._shown: Optional[Tuple[int, int]] = None     # (sample count, plan count) drawn
        self._plan_count = 0
        self._publish_static(values, camera)
        self._markers = node.create_publisher(MarkerArray, TOPIC_SCENE_MARKERS, STATE_QOS)
        if values['joint_state_rate'] > 0:
            self._joints = node.create_publisher(JointState, TOPIC_JOINT_STATES,
                                                 JOINT_STATE_QOS)
            self._tf = node.create_publisher(TFMessage, TOPIC_TF, TF_QOS)
        if values['camera_rate'] > 0:
            self._image = node.create_publisher(Image, TOPIC_IMAGE, qos_profile_sensor_data)
            self._info = node.create_publisher(CameraInfo, TOPIC_CAMERA_INFO,
                                               qos_profile_sensor_data)
        if values['marker_rate'] > 0:
            node.create_subscription(PlanMsg, TOPIC_PLAN, self._on_plan, STATE_QOS)
        self.refresh()
        self._timers = []
        self._every(values['joint_state_rate'], self._publish_joints)
        self._every(values['marker_rate'], self._publish_markers)
        self._every(values['camera_rate'], self._publish_camera)

    def _publish_static(self, values: Dict[str, Any], camera) -> None:
        """Publish robot_description and tf_static once (both latched)."""
        view = self.tap.view
        description = self.node.create_publisher(String, TOPIC_ROBOT_DESCRIPTION, STATE_QOS)
        description.publish(String(data=view.urdf()))
        static = self.node.create_publisher(TFMessage, TOPIC_TF_STATIC, STATE_QOS)
        camera_pose = view.camera_pose(camera.view) if values['camera_rate'] > 0 else None
        static.publish(world_msgs.static_tf(view.base_link, view.base_pose(),
                                            self._receptacles, camera_pose, self._now(),
                                            self.prefix))

    @property
    def active(self) -> bool:
        """Return True when this world has poses and the topics are published."""
        return self.tap is not None

    def refresh(self) -> None:
        """Sample the world now (call only where nothing steps it: start, after a goal)."""
        if self.tap is not None:
            self.tap.refresh()

    def _every(self, rate: float, callback) -> None:
        if rate > 0:
            self._timers.append(self.node.create_timer(1.0 / float(rate), callback))

    def _now(self):
        return self.node.get_clock().now().to_msg()

    def _ok(self) -> bool:
        return self.node.context.ok()

    def _on_plan(self, msg: PlanMsg) -> None:
        with self._arrows_lock:
            self._plan = [(s.object_name, s.receptacle) for s in msg.steps]
            self._plan_count += 1

    def _publish_joints(self) -> None:
        sample = self.tap.latest().sample
        if sample is None or not self._ok():
            return
        stamp = self._now()
        self._joints.publish(world_msgs.joint_state_msg(sample.joints, stamp))
        view = self.tap.view
        self._tf.publish(world_msgs.dynamic_tf(view.relative_links(sample.links),
                                               view.link_parent, sample.objects, stamp,
                                               self.prefix))

    def _publish_markers(self) -> None:
        latest = self.tap.latest()
        with self._arrows_lock:
            plan, plan_count = list(self._plan), self._plan_count
        if latest.sample is None or (latest.sample_count, plan_count) == self._shown:
            return
        todo = [(o, r) for o, r in plan if latest.placements.get(o) != r]
        if self._ok():
            self._markers.publish(world_msgs.scene_markers(
                self._items, self._receptacles, latest.sample.objects, todo, self._now()))
            self._shown = (latest.sample_count, plan_count)

    def _publish_camera(self) -> None:
        image = self.tap.latest().image
        if image is None or not self._ok():
            return
        frame_id = world_msgs.frame(self.prefix, world_msgs.CAMERA_FRAME)
        img, info = world_msgs.camera_msgs(image, self._now(), frame_id)
        self._image.publish(img)
        self._info.publish(info)
