"""The console's 3D scene on a real viser server: the robot with and without meshes, markers.

The URDF is the one the simulator's owner publishes (`sim_bridge.world_view.urdf_text`) and
the markers are built by the publisher's own `world_msgs.scene_markers`.
"""


from builtin_interfaces.msg import Time as TimeMsg
import pytest
from visualization_msgs.msg import Marker

from planner_pkg.nodes.console_scene import MarkerView, RobotView
from planner_pkg.nodes.world_msgs import scene_markers
from sim_bridge.world_view import Item, Pose, urdf_text

BOX = (0.6, 0.4, 0.3, 0.35)
ITEMS = [Item('shelf', 'receptacle', 'box', (0.4, 0.3, 0.1), (0.0, 0.0, 0.05), BOX, 0.1),
         Item('storage box', 'receptacle', 'box', (0.3, 0.3, 0.2), (0.0, 0.0, 0.1), BOX, 0.2),
         Item('apple', 'object', 'sphere', (0.07, 0.07, 0.07), (0.0, 0.0, 0.0),
              (0.9, 0.1, 0.1, 1.0), 0.035),
         Item('toy car', 'object', 'box', (0.1, 0.05, 0.04), (0.0, 0.0, 0.0),
              (0.1, 0.3, 0.9, 1.0), 0.02)]
RECEPTACLES = {'shelf': Pose((0.5, 0.3, 0.4)), 'storage box': Pose((0.5, -0.3, 0.4))}
OBJECTS = {'apple': Pose((0.3, 0.0, 0.45)), 'toy car': Pose((0.5, 0.3, 0.52))}



def test_the_robot_is_drawn_with_meshes_and_follows_joint_states(viser_server):
    robot = RobotView(viser_server)
    assert robot.load(urdf_text()) == 'meshes'
    assert not robot.apply()  # nothing new since the load
    robot.set_joints(['panda_joint1', 'panda_joint4'], [0.5, -2.0])
    assert robot.apply()
    names = list(robot.view.get_actuated_joint_names())
    cfg = robot.urdf.cfg
    assert cfg[names.index('panda_joint1')] == pytest.approx(0.5)
    assert cfg[names.index('panda_joint4')] == pytest.approx(-2.0)


def test_without_readable_meshes_the_links_are_drawn(viser_server):
    robot = RobotView(viser_server)
    text = urdf_text().replace('file://', 'file:///nonexistent')
    assert robot.load(text).startswith('links')
    robot.set_joints(['panda_joint1'], [1.0])
    assert robot.apply() and robot._sticks is not None


def test_markers_follow_deleteall_and_show_labels(viser_server):
    view = MarkerView(viser_server)
    markers = scene_markers(ITEMS, RECEPTACLES, OBJECTS, [('apple', 'shelf')], TimeMsg())
    drawn = view.apply(markers.markers)
    assert drawn == 2 + 2 + 4 + 1  # boxes, objects, labels, the apple's plan arrow
    assert view.counts() == {'receptacles': 2, 'objects': 2, 'labels': 4, 'plan': 1}
    assert sorted(view.labels.values()) == ['apple', 'shelf', 'storage box', 'toy car']
    one = scene_markers(ITEMS[:1], {'shelf': RECEPTACLES['shelf']}, {}, [], TimeMsg())
    assert view.apply(one.markers) == 2  # DELETEALL first: the old ones are gone
    assert view.counts() == {'receptacles': 1, 'labels': 1}
    assert view.apply([Marker(ns='labels', id=0, action=Marker.DELETE)]) == 1
    assert view.labels == {}


def test_the_robot_counts_joint_states_and_how_far_the_joints_moved(viser_server):
    robot = RobotView(viser_server)
    robot.set_joints(['panda_joint1', 'panda_joint2'], [0.2, -0.4])
    assert (robot.received, robot.travel) == (1, 0.0)
    robot.set_joints(['panda_joint1', 'panda_joint2'], [0.5, -0.5])
    robot.set_joints(['panda_joint1', 'panda_joint2'], [0.3, -0.4])
    assert robot.received == 3 and robot.travel == pytest.approx(0.3)
    assert robot.joint_positions() == {'panda_joint1': 0.3, 'panda_joint2': -0.4}
