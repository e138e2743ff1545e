"""The world-state messages built from plain data (planner_pkg.nodes.world_msgs, no rclpy)."""

from __future__ import annotations

import os

from builtin_interfaces.msg import Time
import pytest
from visualization_msgs.msg import Marker
import yaml

from planner_pkg.nodes import world_msgs
from sim_bridge.world_view import CameraImage, Item, Joints, Pose

STAMP = Time(sec=3, nanosec=5)
ITEMS = [Item('shelf', 'receptacle', 'box', (0.3, 0.4, 0.1), (0, 0, 0.05), (0.3, 0.3, 0.3, 0.35),
              0.1),
         Item('bin', 'receptacle', 'box', (0.3, 0.3, 0.08), (0, 0, 0.04), (0.5, 0.5, 0.5, 0.35),
              0.08),
         Item('toy car', 'object', 'box', (0.1, 0.06, 0.06), (0, 0, 0.01), (1, 0, 0, 1), 0.04),
         Item('apple', 'object', 'sphere', (0.06, 0.06, 0.06), (0, 0, 0), (1, 0, 0, 1), 0.03)]
RECS = {'shelf': Pose((0.5, 0.3, 0.0)), 'bin': Pose((0.5, -0.3, 0.0), (0, 0, 0.7071068,
                                                                      0.7071068))}
OBJS = {'toy car': Pose((0.4, 0.0, 0.03)), 'apple': Pose((0.45, 0.1, 0.03))}


def test_markers_start_with_deleteall_and_keep_ids_per_sorted_name():
    msg = world_msgs.scene_markers(ITEMS, RECS, OBJS, [('apple', 'bin'), ('ghost', 'bin')],
                                   STAMP)
    assert msg.markers[0].action == Marker.DELETEALL
    by = {(m.ns, m.id): m for m in msg.markers[1:]}
    assert by['receptacles', 0].scale.x == pytest.approx(0.3)          # bin < shelf
    assert by['receptacles', 1].pose.position.z == pytest.approx(0.05)  # shelf's offset
    assert by['objects', 0].type == Marker.SPHERE                      # apple < toy car
    assert by['objects', 1].type == Marker.CUBE
    assert by['objects', 1].pose.position.z == pytest.approx(0.04)
    labels = [m for m in msg.markers if m.ns == 'labels']
    assert [m.text for m in labels] == ['bin', 'shelf', 'apple', 'toy car']
    assert [m.id for m in labels] == [0, 1, 2, 3]
    assert all(m.type == Marker.TEXT_VIEW_FACING for m in labels)
    assert labels[2].pose.position.z > OBJS['apple'].position[2] + 0.03
    plan = [m for m in msg.markers if m.ns == 'plan']
    assert [m.id for m in plan] == [0]              # the unknown object drew no arrow
    start, end = plan[0].points
    assert (start.x, start.y) == pytest.approx(OBJS['apple'].position[:2])
    assert (end.x, end.y, end.z) == pytest.approx((0.5, -0.3, 0.1))
    assert all(m.header.frame_id == 'world' and m.header.stamp == STAMP for m in msg.markers)


def test_frames_are_prefixed_except_world_and_spaces_become_underscores():
    static = world_msgs.static_tf('panda_link0', Pose((0, 0, 0)), RECS, Pose((1, 0, 1)), STAMP,
                                  'robot1/')
    assert [(t.header.frame_id, t.child_frame_id) for t in static.transforms] == [
        ('world', 'robot1/panda_link0'), ('world', 'robot1/receptacle/shelf'),
        ('world', 'robot1/receptacle/bin'), ('world', 'robot1/camera_optical_frame')]
    tf = world_msgs.dynamic_tf({'panda_link1': Pose((0, 0, 0.333))},
                               {'panda_link1': 'panda_link0'}, OBJS, STAMP)
    assert [(t.header.frame_id, t.child_frame_id) for t in tf.transforms] == [
        ('panda_link0', 'panda_link1'), ('world', 'object/toy_car'), ('world', 'object/apple')]
    assert tf.transforms[0].transform.translation.z == pytest.approx(0.333)


def test_joint_state_and_camera_messages():
    joints = world_msgs.joint_state_msg(Joints(('a', 'b'), (0.1, 0.2), (0.0, -1.0)), STAMP)
    assert list(joints.name) == ['a', 'b'] and list(joints.velocity) == [0.0, -1.0]
    image = CameraImage(4, 2, bytes(range(24)), (10.0, 0, 2.0, 0, 10.0, 1.0, 0, 0, 1),
                        Pose((0, 0, 1)), 0.5)
    img, info = world_msgs.camera_msgs(image, STAMP, 'camera_optical_frame')
    assert (img.width, img.height, img.step, img.encoding) == (4, 2, 12, 'rgb8')
    assert bytes(img.data) == bytes(range(24))
    assert list(info.k) == [10.0, 0, 2.0, 0, 10.0, 1.0, 0, 0, 1]
    assert list(info.p)[:3] == [10.0, 0.0, 2.0] and info.header.frame_id == img.header.frame_id


def test_rviz_config_shows_every_world_state_topic_in_the_world_frame():
    from planner_pkg.nodes import common

    path = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), 'config',
                        'planner.rviz')
    with open(path, encoding='utf-8') as f:
        manager = yaml.safe_load(f)['Visualization Manager']
    assert manager['Global Options']['Fixed Frame'] == world_msgs.WORLD
    displays = {d['Class'].split('/')[-1]: d for d in manager['Displays']}
    assert {'RobotModel', 'TF', 'MarkerArray', 'Image'} <= set(displays)
    robot = displays['RobotModel']
    assert robot['Description Source'] == 'Topic'
    assert robot['Description Topic']['Value'] == '/' + common.TOPIC_ROBOT_DESCRIPTION
    assert robot['Description Topic']['Durability Policy'] == 'Transient Local'
    assert displays['MarkerArray']['Topic']['Value'] == '/' + common.TOPIC_SCENE_MARKERS
    assert displays['Image']['Topic']['Value'] == '/' + common.TOPIC_IMAGE
    assert displays['Image']['Topic']['Reliability Policy'] == 'Best Effort'
