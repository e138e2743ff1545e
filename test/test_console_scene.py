"""The console's 3D scene on a real viser server: the robot with and without meshes, markers."""

import socket

from console_world import panda_urdf, scene_markers
from planner_msgs.msg import Scene as SceneMsg
import pytest
from visualization_msgs.msg import Marker

from planner_pkg.nodes.console_scene import MarkerView, RobotView

viser = pytest.importorskip('viser')


@pytest.fixture
def server():
    with socket.socket() as sock:
        sock.bind(('127.0.0.1', 0))
        port = sock.getsockname()[1]
    srv = viser.ViserServer(host='127.0.0.1', port=port, verbose=False)
    yield srv
    srv.stop()


def test_the_robot_is_drawn_with_meshes_and_follows_joint_states(server):
    robot = RobotView(server)
    assert robot.load(panda_urdf()) == 'meshes'
    assert not robot.apply()  # nothing new since the load
    robot.set_joints(['panda_joint1', 'panda_joint4'], [0.5, -2.0])
    assert robot.apply()
    names = list(robot.view.get_actuated_joint_names())
    cfg = robot.urdf.cfg
    assert cfg[names.index('panda_joint1')] == pytest.approx(0.5)
    assert cfg[names.index('panda_joint4')] == pytest.approx(-2.0)


def test_without_readable_meshes_the_links_are_drawn(server):
    robot = RobotView(server)
    text = panda_urdf().replace('file://', 'file:///nonexistent')
    assert robot.load(text).startswith('links')
    robot.set_joints(['panda_joint1'], [1.0])
    assert robot.apply() and robot._sticks is not None


def test_markers_follow_deleteall_and_show_labels(server):
    view = MarkerView(server)
    scene = SceneMsg(objects=['apple', 'toy car'], receptacles=['shelf', 'storage box'],
                     object_locations=['', 'shelf'])
    drawn = view.apply(scene_markers(scene).markers)
    assert drawn == 2 + 2 + 2  # boxes, labels, spheres
    assert sorted(view.labels.values()) == ['shelf', 'storage box']
    one = scene_markers(SceneMsg(objects=[], receptacles=['shelf'], object_locations=[]))
    assert view.apply(one.markers) == 2  # DELETEALL first: the old ones are gone
    assert view.apply([Marker(ns='labels', id=0, action=Marker.DELETE)]) == 1
    assert view.labels == {}
