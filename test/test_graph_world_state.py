"""The world-state topics seen by an independent rclpy subscriber (docs/INTERFACES.md).

The world's owner runs as its own process on the PyBullet world: the executor with its
internal arm, or `sim_arm` driven by an executor with `arm:=external`. The probe checks
joint_states keep coming, robot_description and tf_static are latched (every receptacle),
a moved object's TF frame ends inside its receptacle's footprint (poses from the simulator),
the markers carry one label per item and arrows only for objects still to move, and the
camera image has the parameter size.
"""

from __future__ import annotations

import math
import time
from typing import Dict, List, Tuple

from planner_msgs.msg import ActionDone, PlacementStep, Plan
import pytest
from rclpy.qos import qos_profile_sensor_data
from sensor_msgs.msg import CameraInfo, Image, JointState
from std_msgs.msg import String
from test_graph_loop import Graph, name_list
from tf2_msgs.msg import TFMessage
from visualization_msgs.msg import Marker, MarkerArray

from planner_pkg.nodes.common import (
    ACTION_DONE_QOS,
    JOINT_STATE_QOS,
    STATE_QOS,
    TF_QOS,
    TOPIC_ACTION_DONE,
    TOPIC_PLAN,
)
from sim_bridge import scene_from_names

OBJECTS = ['apple', 'book', 'tennis ball']
RECEPTACLES = ['fruit bowl', 'shelf']
PLAN = [('apple', 'fruit bowl'), ('book', 'shelf')]
JOINTS = [f'panda_joint{i}' for i in range(1, 8)] + ['panda_finger_joint1',
                                                      'panda_finger_joint2']
WIDTH, HEIGHT = 96, 64


class Viewer:
    """What an RViz on another host would hear: every world-state topic, with arrival times."""

    def __init__(self, node) -> None:
        self.log: Dict[str, List[Tuple[float, object]]] = {}
        for kind, topic, qos in [(JointState, 'joint_states', JOINT_STATE_QOS),
                                 (String, 'robot_description', STATE_QOS),
                                 (TFMessage, 'tf', TF_QOS), (TFMessage, 'tf_static', STATE_QOS),
                                 (MarkerArray, 'scene_markers', STATE_QOS),
                                 (Image, 'camera/image', qos_profile_sensor_data),
                                 (CameraInfo, 'camera/camera_info', qos_profile_sensor_data),
                                 (ActionDone, TOPIC_ACTION_DONE, ACTION_DONE_QOS)]:
            self.log[topic] = []
            node.create_subscription(kind, topic, self._keep(topic), qos)

    def _keep(self, topic: str):
        return lambda msg: self.log[topic].append((time.monotonic(), msg))

    def msgs(self, topic: str, since: float = 0.0) -> list:
        return [m for t, m in self.log[topic] if t >= since]

    def frames(self, topic: str, since: float = 0.0) -> Dict[str, object]:
        """Return the newest transform of each child frame heard on `topic` since `since`."""
        out = {}
        for msg in self.msgs(topic, since):
            for tf in msg.transforms:
                out[tf.child_frame_id] = tf
        return out


def start_owner(graph: Graph, owner: str) -> None:
    world = dict(sim='pybullet', objects=name_list(OBJECTS), receptacles=name_list(RECEPTACLES),
                 joint_state_rate='25.0', marker_rate='5.0', camera_rate='2.0',
                 camera_width=str(WIDTH), camera_height=str(HEIGHT))
    if owner == 'executor':
        graph.start('executor', state_dir='none', **world)
    else:
        graph.start('sim_arm', publish_clock='false', **world)
        graph.start('executor', arm='external', state_dir='none')


def _local(tf, x: float, y: float) -> Tuple[float, float]:
    """Return the world point (x, y) in the frame of a yaw-only transform."""
    q = tf.transform.rotation
    yaw = math.atan2(2 * (q.w * q.z + q.x * q.y), 1 - 2 * (q.y * q.y + q.z * q.z))
    dx, dy = x - tf.transform.translation.x, y - tf.transform.translation.y
    return math.cos(yaw) * dx + math.sin(yaw) * dy, -math.sin(yaw) * dx + math.cos(yaw) * dy


def arrows(markers: MarkerArray) -> List[int]:
    return sorted(m.id for m in markers.markers if m.ns == 'plan')


@pytest.mark.parametrize('owner', ['executor', 'sim_arm'])
def test_world_state_topics_follow_the_simulator(tmp_path, owner):
    graph = Graph(str(tmp_path))
    viewer = Viewer(graph.probe)
    try:
        start_owner(graph, owner)
        _check_at_rest(graph, viewer)
        _check_after_the_plan(graph, viewer)
    finally:
        graph.stop_cleanly()


def _check_at_rest(graph: Graph, viewer: Viewer) -> None:
    graph.spin_until(lambda: viewer.msgs('robot_description') and viewer.msgs('tf_static')
                     and viewer.msgs('scene_markers'), 180, 'the latched world-state topics')
    urdf = viewer.msgs('robot_description')[-1].data
    assert '<robot' in urdf and 'file:///' in urdf and 'package://' not in urdf
    static = viewer.frames('tf_static')
    assert {'panda_link0'} | {f'receptacle/{r.replace(" ", "_")}' for r in RECEPTACLES} \
        <= set(static)
    assert all(tf.header.frame_id == 'world' for tf in static.values())
    started = time.monotonic()
    graph.spin_until(lambda: len(viewer.msgs('joint_states', started)) >= 5
                     and viewer.msgs('camera/image') and viewer.msgs('camera/camera_info'),
                     60, 'joint_states and the camera')
    joint = viewer.msgs('joint_states')[-1]
    assert list(joint.name) == JOINTS and len(joint.position) == len(joint.velocity) == 9
    image, info = viewer.msgs('camera/image')[-1], viewer.msgs('camera/camera_info')[-1]
    assert (image.width, image.height, image.encoding) == (WIDTH, HEIGHT, 'rgb8')
    assert len(image.data) == WIDTH * HEIGHT * 3 and image.step == 3 * WIDTH
    assert (info.width, info.height) == (WIDTH, HEIGHT)
    assert (info.k[2], info.k[5]) == (WIDTH / 2, HEIGHT / 2) and info.k[0] > 0
    markers = viewer.msgs('scene_markers')[-1]
    assert markers.markers[0].action == Marker.DELETEALL
    labels = [m.text for m in markers.markers if m.ns == 'labels']
    assert sorted(labels) == sorted(OBJECTS + RECEPTACLES)
    shapes = {m.ns: m for m in markers.markers if m.ns in ('objects', 'receptacles')}
    assert set(shapes) == {'objects', 'receptacles'}
    assert arrows(markers) == []                        # no plan yet


def _check_after_the_plan(graph: Graph, viewer: Viewer) -> None:
    before = viewer.frames('tf')
    assert {f'object/{o.replace(" ", "_")}' for o in OBJECTS} <= set(before)
    assert {'panda_link1', 'panda_hand', 'panda_leftfinger'} <= set(before)
    plans = graph.probe.create_publisher(Plan, TOPIC_PLAN, STATE_QOS)
    plans.publish(Plan(revision=1, steps=[PlacementStep(object_name=o, receptacle=r)
                                          for o, r in PLAN]))
    graph.spin_until(lambda: any(len(arrows(m)) == 2 for m in viewer.msgs('scene_markers')),
                     60, 'markers with the plan arrows')
    graph.spin_until(lambda: len([d for d in viewer.msgs(TOPIC_ACTION_DONE) if d.final])
                     >= len(PLAN), 300, 'both steps of the plan')
    done = {d.object_name: d for d in viewer.msgs(TOPIC_ACTION_DONE) if d.final}
    settled = time.monotonic()
    graph.spin_until(lambda: len(viewer.msgs('tf', settled)) >= 3, 30, 'tf after the steps')
    after = viewer.frames('tf', settled)
    spec = scene_from_names(OBJECTS, RECEPTACLES, seed=0)
    inner = {r.name: r.inner for r in spec.receptacles}
    static = viewer.frames('tf_static')
    for obj, rec in PLAN:
        frame = f'object/{obj.replace(" ", "_")}'
        old, new = before[frame].transform.translation, after[frame].transform.translation
        assert math.hypot(new.x - old.x, new.y - old.y) > 0.05, f'{obj} did not move in tf'
        if done[obj].success:
            lx, ly = _local(static[f'receptacle/{rec.replace(" ", "_")}'], new.x, new.y)
            assert abs(lx) < inner[rec][0] / 2 and abs(ly) < inner[rec][1] / 2, (obj, lx, ly)
    assert any(d.success for d in done.values()), 'no step succeeded'
    # The markers after the last step: arrows only for what is not where it was planned.
    still = sorted(OBJECTS).index
    want = sorted(still(o) for o, r in PLAN if done[o].final_location != r)
    graph.spin_until(lambda: arrows(viewer.msgs('scene_markers')[-1]) == want, 30,
                     f'markers with the arrows {want} of the objects still to move')
    newest = viewer.msgs('scene_markers')[-1]
    assert [m.text for m in newest.markers if m.ns == 'labels'].count('apple') == 1
