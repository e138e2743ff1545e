"""A stand-in for the world-state topics (joint_states, robot_description, scene_markers).

Test only: the executor with `sim:=fake` has no PyBullet world, so this process publishes what
the contract (docs/DESIGN.md, issue 13 item 1) promises, well enough for the console's browser
test: pybullet_data's Panda URDF with absolute `file://` mesh paths (latched), joint states
that swing joint 1 a little with every finished step, and markers built from `/scene` (each
receptacle a box, each object a sphere in its receptacle or in a row on the floor, labels).
Run: `python test/console_world.py` with the test's ROS environment.
"""

from __future__ import annotations

import math
import os

from geometry_msgs.msg import Point
from planner_msgs.msg import ActionDone
from planner_msgs.msg import Scene as SceneMsg
import pybullet_data
import rclpy
from rclpy.node import Node
from sensor_msgs.msg import JointState
from std_msgs.msg import String
from visualization_msgs.msg import Marker, MarkerArray

from planner_pkg.nodes.common import ACTION_DONE_QOS, STATE_QOS, event_qos, spin_node

JOINTS = [f'panda_joint{i}' for i in range(1, 8)] + ['panda_finger_joint1',
                                                     'panda_finger_joint2']
HOME = [0.0, -0.4, 0.0, -2.2, 0.0, 1.9, 0.8, 0.04, 0.04]


def panda_urdf() -> str:
    """Return the Panda URDF with its mesh references as absolute file:// paths."""
    folder = os.path.join(pybullet_data.getDataPath(), 'franka_panda')
    with open(os.path.join(folder, 'panda.urdf'), encoding='utf-8') as handle:
        return handle.read().replace('package://', f'file://{folder}/')


def marker(ns: str, index: int, kind: int, xyz, scale, rgba, text: str = '') -> Marker:
    """Return one ADD marker in frame `world`."""
    m = Marker(ns=ns, id=index, type=kind, action=Marker.ADD, text=text)
    m.header.frame_id = 'world'
    m.pose.position.x, m.pose.position.y, m.pose.position.z = (float(v) for v in xyz)
    m.pose.orientation.w = 1.0
    m.scale.x, m.scale.y, m.scale.z = (float(v) for v in scale)
    m.color.r, m.color.g, m.color.b, m.color.a = (float(v) for v in rgba)
    return m


def scene_markers(msg: SceneMsg) -> MarkerArray:
    """Return the markers of a scene: DELETEALL, boxes, spheres, labels."""
    out = [Marker(action=Marker.DELETEALL)]
    where = dict(zip(msg.objects, msg.object_locations))
    spots = {name: (0.5, -0.6 + 0.6 * i, 0.1) for i, name in enumerate(sorted(msg.receptacles))}
    for i, name in enumerate(sorted(msg.receptacles)):
        out.append(marker('receptacles', i, Marker.CUBE, spots[name], (0.3, 0.3, 0.2),
                          (0.6, 0.4, 0.2, 0.5)))
        out.append(marker('labels', i, Marker.TEXT_VIEW_FACING,
                          (spots[name][0], spots[name][1], 0.35), (0, 0, 0.05), (1, 1, 1, 1),
                          name))
    for i, name in enumerate(sorted(msg.objects)):
        base = spots.get(where.get(name, ''))
        xyz = (base[0], base[1] - 0.1 + 0.04 * (i % 5), 0.25) if base else (
            0.25, -0.5 + 0.2 * i, 0.03)
        out.append(marker('objects', i, Marker.SPHERE, xyz, (0.05, 0.05, 0.05),
                          (0.1, 0.5, 0.9, 1.0)))
    return MarkerArray(markers=out)


class ConsoleWorld(Node):
    """Publish the world-state topics the console draws."""

    def __init__(self) -> None:
        super().__init__('console_world')
        self.steps = 0
        self.description = self.create_publisher(String, 'robot_description', STATE_QOS)
        self.description.publish(String(data=panda_urdf()))
        self.joints = self.create_publisher(JointState, 'joint_states', event_qos(10))
        self.markers = self.create_publisher(MarkerArray, 'scene_markers', STATE_QOS)
        self.create_subscription(SceneMsg, 'scene', self._on_scene, STATE_QOS)
        self.create_subscription(ActionDone, 'action_done', self._on_done, ACTION_DONE_QOS)
        self.create_timer(0.1, self._publish_joints)

    def _on_done(self, _msg: ActionDone) -> None:
        self.steps += 1

    def _on_scene(self, msg: SceneMsg) -> None:
        arrows = scene_markers(msg)
        start, end = Point(x=0.0, y=0.0, z=0.5), Point(x=0.5, y=0.0, z=0.4)
        arrow = marker('plan', 0, Marker.ARROW, (0, 0, 0), (0.01, 0.02, 0.03), (1, 0, 0, 1))
        arrow.points = [start, end]
        arrows.markers.append(arrow)
        self.markers.publish(arrows)

    def _publish_joints(self) -> None:
        msg = JointState(name=JOINTS, position=list(HOME))
        msg.position[0] = 0.8 * math.sin(0.7 * self.steps)
        msg.header.stamp = self.get_clock().now().to_msg()
        self.joints.publish(msg)


def main() -> None:
    """Publish until Ctrl-C."""
    rclpy.init()
    spin_node(ConsoleWorld())


if __name__ == '__main__':
    main()
