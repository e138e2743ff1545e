"""ROS messages of the world state (docs/INTERFACES.md): joints, TF, markers, camera.

Pure functions from `sim_bridge.world_view`'s plain data to sensor_msgs, tf2_msgs and
visualization_msgs messages; the node that publishes them is `world_state`. Frame ids are
`frame_prefix` + the name (`world` itself is never prefixed, so two robots share the root).
"""

from __future__ import annotations

from typing import Dict, Iterable, List, Optional, Sequence, Tuple

from builtin_interfaces.msg import Time as TimeMsg
from geometry_msgs.msg import Point, TransformStamped
from sensor_msgs.msg import CameraInfo, Image, JointState
from tf2_msgs.msg import TFMessage
from visualization_msgs.msg import Marker, MarkerArray

from sim_bridge.world_view import CameraImage, Item, Joints, Pose

WORLD = 'world'
CAMERA_FRAME = 'camera_optical_frame'
LABEL_HEIGHT = 0.03            # text height of a label (metres)
LABEL_GAP = 0.04               # a label's distance above its item
ARROW = (0.008, 0.02, 0.03)    # shaft diameter, head diameter, head length
ARROW_COLOUR = (1.0, 0.55, 0.0, 0.9)
_SHAPES = {'box': Marker.CUBE, 'cylinder': Marker.CYLINDER, 'sphere': Marker.SPHERE}


def frame(prefix: str, name: str) -> str:
    """Return the frame id of `name` (`world` stays unprefixed)."""
    return name if name == WORLD else prefix + name


def item_frame(kind: str, name: str) -> str:
    """Return an item's frame name: `object/<name>` or `receptacle/<name>`, spaces as `_`."""
    return f'{kind}/{name.replace(" ", "_")}'


def joint_state_msg(joints: Joints, stamp: TimeMsg) -> JointState:
    """Return a JointState of the joints' names, positions and velocities."""
    msg = JointState()
    msg.header.stamp = stamp
    msg.name = list(joints.names)
    msg.position = [float(v) for v in joints.positions]
    msg.velocity = [float(v) for v in joints.velocities]
    return msg


def transform(parent: str, child: str, pose: Pose, stamp: TimeMsg) -> TransformStamped:
    """Return the transform of `child` in `parent` (both already full frame ids)."""
    msg = TransformStamped()
    msg.header.stamp = stamp
    msg.header.frame_id = parent
    msg.child_frame_id = child
    t, r = msg.transform.translation, msg.transform.rotation
    t.x, t.y, t.z = (float(v) for v in pose.position)
    r.x, r.y, r.z, r.w = (float(v) for v in pose.orientation)
    return msg


def dynamic_tf(links: Dict[str, Pose], parents: Dict[str, str], objects: Dict[str, Pose],
               stamp: TimeMsg, prefix: str = '') -> TFMessage:
    """Return each Panda link in its URDF parent, and each object in `world`.

    `links` are the links' poses relative to their parents (`WorldView.relative_links`).
    """
    out = [transform(frame(prefix, parents[name]), frame(prefix, name), pose, stamp)
           for name, pose in links.items()]
    out += [transform(WORLD, frame(prefix, item_frame('object', name)), pose, stamp)
            for name, pose in objects.items()]
    return TFMessage(transforms=out)


def static_tf(base_link: str, base: Pose, receptacles: Dict[str, Pose],
              camera: Optional[Pose], stamp: TimeMsg, prefix: str = '') -> TFMessage:
    """Return the static frames: the arm's base, every receptacle and the camera in `world`."""
    out = [transform(WORLD, frame(prefix, base_link), base, stamp)]
    out += [transform(WORLD, frame(prefix, item_frame('receptacle', name)), pose, stamp)
            for name, pose in receptacles.items()]
    if camera is not None:
        out.append(transform(WORLD, frame(prefix, CAMERA_FRAME), camera, stamp))
    return TFMessage(transforms=out)


def _marker(ns: str, mid: int, kind: int, stamp: TimeMsg,
            colour: Sequence[float]) -> Marker:
    m = Marker()
    m.header.frame_id = WORLD
    m.header.stamp = stamp
    m.ns, m.id, m.type, m.action = ns, int(mid), kind, Marker.ADD
    m.color.r, m.color.g, m.color.b, m.color.a = (float(c) for c in colour)
    m.pose.orientation.w = 1.0
    return m


def _set_pose(m: Marker, position: Sequence[float], orientation: Sequence[float]) -> None:
    m.pose.position.x, m.pose.position.y, m.pose.position.z = (float(v) for v in position)
    o = m.pose.orientation
    o.x, o.y, o.z, o.w = (float(v) for v in orientation)


def _shape_marker(ns: str, mid: int, item: Item, pose: Pose, stamp: TimeMsg) -> Marker:
    m = _marker(ns, mid, _SHAPES[item.shape], stamp, item.colour)
    _set_pose(m, pose.apply(item.offset), pose.orientation)
    m.scale.x, m.scale.y, m.scale.z = (float(v) for v in item.size)
    return m


def _label(mid: int, item: Item, pose: Pose, stamp: TimeMsg) -> Marker:
    m = _marker('labels', mid, Marker.TEXT_VIEW_FACING, stamp, (1.0, 1.0, 1.0, 1.0))
    x, y, z = pose.position
    _set_pose(m, (x, y, z + item.height + LABEL_GAP), (0.0, 0.0, 0.0, 1.0))
    m.scale.z = LABEL_HEIGHT
    m.text = item.name
    return m


def _point(xyz: Sequence[float]) -> Point:
    return Point(x=float(xyz[0]), y=float(xyz[1]), z=float(xyz[2]))


def scene_markers(items: Iterable[Item], receptacles: Dict[str, Pose],
                  objects: Dict[str, Pose], arrows: Sequence[Tuple[str, str]],
                  stamp: TimeMsg) -> MarkerArray:
    """Return DELETEALL, then receptacles, objects, labels and plan arrows (docs/INTERFACES.md).

    Ids are stable per name: the index of the name in the sorted names of its namespace
    (labels: the receptacles' sorted names, then the objects'; plan: the object's index).
    `arrows` are (object, receptacle) pairs still to do; unknown names are left out.
    """
    items = list(items)
    recs = sorted(i.name for i in items if i.kind == 'receptacle')
    objs = sorted(i.name for i in items if i.kind == 'object')
    by = {(i.kind, i.name): i for i in items}
    clear = Marker(action=Marker.DELETEALL)
    clear.header.frame_id, clear.header.stamp = WORLD, stamp
    out: List[Marker] = [clear]
    for ns, kind, names, poses in (('receptacles', 'receptacle', recs, receptacles),
                                   ('objects', 'object', objs, objects)):
        out += [_shape_marker(ns, k, by[kind, n], poses[n], stamp)
                for k, n in enumerate(names) if n in poses]
    labels = [('receptacle', n, receptacles) for n in recs] + [('object', n, objects)
                                                               for n in objs]
    out += [_label(k, by[kind, n], poses[n], stamp)
            for k, (kind, n, poses) in enumerate(labels) if n in poses]
    for obj, rec in arrows:
        if obj not in objects or rec not in receptacles:
            continue
        m = _marker('plan', objs.index(obj), Marker.ARROW, stamp, ARROW_COLOUR)
        target = receptacles[rec].apply((0.0, 0.0, by['receptacle', rec].height + 0.02))
        m.points = [_point(objects[obj].position), _point(target)]
        m.scale.x, m.scale.y, m.scale.z = ARROW
        out.append(m)
    return MarkerArray(markers=out)


def camera_msgs(image: CameraImage, stamp: TimeMsg,
                frame_id: str) -> Tuple[Image, CameraInfo]:
    """Return the rgb8 Image and its CameraInfo (plumb_bob, no distortion)."""
    img = Image()
    img.header.stamp, img.header.frame_id = stamp, frame_id
    img.height, img.width = image.height, image.width
    img.encoding, img.is_bigendian, img.step = 'rgb8', 0, 3 * image.width
    img.data = image.rgb
    info = CameraInfo()
    info.header = img.header
    info.height, info.width = image.height, image.width
    info.distortion_model = 'plumb_bob'
    info.d = [0.0] * 5
    info.k = [float(v) for v in image.k]
    info.r = [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]
    fx, _, cx, _, fy, cy = image.k[:6]
    info.p = [fx, 0.0, cx, 0.0, 0.0, fy, cy, 0.0, 0.0, 0.0, 1.0, 0.0]
    return img, info
