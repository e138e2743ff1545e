"""What a viewer needs of a PyBullet world, as plain data: joints, links, items, URDF, camera.

`WorldView` reads a `sim_bridge.World` and returns frozen dataclasses of floats and strings
(no PyBullet types), for the ROS node that turns them into messages and for tests:
- `joints()`: the Panda's movable joints by URDF name, positions and velocities;
- `sample()`: the joints plus the pose of every Panda link (URDF link frames) and object;
- `items()`: every receptacle and object as a primitive shape with its true size and colour;
- `urdf()`: the URDF text the simulator loads, meshes rewritten to absolute file:// paths;
- `render()`: a camera image from PyBullet's TinyRenderer with its pinhole intrinsics.

PyBullet is not thread-safe: call `sample` and `render` only where the world is stepped (a
step hook, see `sim_bridge.world_tap`) or while nothing steps it. All poses are in the world
frame (the table top under the robot's base); a quaternion is (x, y, z, w).
"""

from __future__ import annotations

from dataclasses import dataclass
import math
import os
import re
from typing import Dict, List, Optional, Sequence, Tuple

import numpy as np
import pybullet as pb
import pybullet_data

from sim_bridge import shapes
from sim_bridge.panda import PANDA_URDF
from sim_bridge.render import VIEWS

Vec3 = Tuple[float, float, float]
Quat = Tuple[float, float, float, float]

NEAR, FAR = 0.05, 6.0            # the camera's clipping planes (metres)
RECEPTACLE_ALPHA = 0.35          # receptacles are drawn semi-transparent


@dataclass(frozen=True)
class Pose:
    """A position and an orientation quaternion (x, y, z, w)."""

    position: Vec3
    orientation: Quat = (0.0, 0.0, 0.0, 1.0)

    def apply(self, point: Sequence[float]) -> Vec3:
        """Return a point given in this pose's frame in the outer frame."""
        x, y, z, w = self.orientation
        q = np.array([x, y, z])
        v = np.asarray(point, float)
        t = 2.0 * np.cross(q, v)
        out = v + w * t + np.cross(q, t) + np.asarray(self.position, float)
        return (float(out[0]), float(out[1]), float(out[2]))


@dataclass(frozen=True)
class Joints:
    """Joint names (the URDF's), positions (rad or m) and velocities (rad/s or m/s)."""

    names: Tuple[str, ...]
    positions: Tuple[float, ...]
    velocities: Tuple[float, ...]


@dataclass(frozen=True)
class WorldSample:
    """The moving part of the world at one instant of simulated time."""

    sim_time: float
    joints: Joints
    links: Dict[str, Pose]          # Panda link name -> URDF link frame in the world
    objects: Dict[str, Pose]        # object name -> body frame (its centre of mass)


@dataclass(frozen=True)
class Item:
    """A receptacle or object drawn as one primitive in its own frame.

    `shape` is box, cylinder or sphere (a compound object is drawn as its bounding box);
    `size` the full extents along x, y, z (a cylinder: 2r, 2r, height); `offset` the shape's
    centre in the item's frame; `colour` RGBA in 0..1; `height` the item's top above its frame
    (where a label goes).
    """

    name: str
    kind: str                       # 'object' or 'receptacle'
    shape: str
    size: Vec3
    offset: Vec3
    colour: Tuple[float, float, float, float]
    height: float


@dataclass(frozen=True)
class CameraImage:
    """An RGB image (row-major, 3 bytes a pixel) and the pinhole camera that took it.

    `pose` is the optical frame in the world (z forward, x right, y down, the ROS camera
    convention); `k` the 3x3 intrinsic matrix row by row (fx, 0, cx, 0, fy, cy, 0, 0, 1).
    """

    width: int
    height: int
    rgb: bytes
    k: Tuple[float, ...]
    pose: Pose
    sim_time: float


def camera_matrix(width: int, height: int, fov_deg: float) -> Tuple[float, ...]:
    """Return the intrinsics of PyBullet's FOV projection: `fov_deg` is the vertical field."""
    fy = height / (2.0 * math.tan(math.radians(fov_deg) / 2.0))
    return (fy, 0.0, width / 2.0, 0.0, fy, height / 2.0, 0.0, 0.0, 1.0)


def optical_pose(eye: Sequence[float], target: Sequence[float], up: Sequence[float]) -> Pose:
    """Return the optical frame (z to the target, x right, y down) of a camera at `eye`."""
    forward = np.asarray(target, float) - np.asarray(eye, float)
    forward /= np.linalg.norm(forward)
    right = np.cross(forward, np.asarray(up, float))
    right /= np.linalg.norm(right)
    down = np.cross(forward, right)
    return Pose(tuple(float(v) for v in eye), _quat_of(np.stack([right, down, forward], 1)))


def _quat_of(m: np.ndarray) -> Quat:
    """Return the quaternion (x, y, z, w) of a rotation matrix."""
    w = math.sqrt(max(0.0, 1.0 + m[0, 0] + m[1, 1] + m[2, 2])) / 2.0
    x = math.copysign(math.sqrt(max(0.0, 1.0 + m[0, 0] - m[1, 1] - m[2, 2])) / 2.0,
                      m[2, 1] - m[1, 2])
    y = math.copysign(math.sqrt(max(0.0, 1.0 - m[0, 0] + m[1, 1] - m[2, 2])) / 2.0,
                      m[0, 2] - m[2, 0])
    z = math.copysign(math.sqrt(max(0.0, 1.0 - m[0, 0] - m[1, 1] + m[2, 2])) / 2.0,
                      m[1, 0] - m[0, 1])
    return (x, y, z, w)


def urdf_path() -> str:
    """Return the absolute path of the Panda URDF the simulator loads."""
    return os.path.join(pybullet_data.getDataPath(), PANDA_URDF)


def urdf_text(path: Optional[str] = None) -> str:
    """Return a URDF's text with every mesh `filename` an absolute file:// URL.

    A `package://` or relative reference is resolved against the URDF's folder (pybullet_data's
    Panda names `package://meshes/...` beside the URDF); the file must exist there, else
    ValueError names it.
    """
    path = path or urdf_path()
    folder = os.path.dirname(os.path.abspath(path))
    with open(path, encoding='utf-8') as f:
        text = f.read()

    def absolute(match: 're.Match[str]') -> str:
        ref = match.group(2)
        if ref.startswith('file://'):
            return match.group(0)
        rel = ref[len('package://'):] if ref.startswith('package://') else ref
        full = rel if os.path.isabs(rel) else os.path.normpath(os.path.join(folder, rel))
        if not os.path.isfile(full):
            raise ValueError(f'{path}: mesh {ref!r} not found at {full}')
        return f'{match.group(1)}file://{full}{match.group(3)}'

    return re.sub(r'(filename=")([^"]+)(")', absolute, text)


def _inverse_times(a: Pose, b: Pose) -> Pose:
    """Return a^-1 * b: the pose b expressed in the frame a."""
    inv_p, inv_q = pb.invertTransform(a.position, a.orientation)
    p, q = pb.multiplyTransforms(inv_p, inv_q, b.position, b.orientation)
    return Pose(tuple(p), tuple(q))


class WorldView:
    """Read-only views of one `sim_bridge.World` for visualisation (call in its thread)."""

    def __init__(self, world) -> None:
        self.world = world
        self.client = world.client
        self.robot = world.robot
        self._scene = world._scene
        info = [pb.getJointInfo(self.robot, j, physicsClientId=self.client)
                for j in range(pb.getNumJoints(self.robot, physicsClientId=self.client))]
        self.base_link = pb.getBodyInfo(self.robot, physicsClientId=self.client)[0].decode()
        self._movable = [i[0] for i in info if i[2] != pb.JOINT_FIXED]
        self.joint_names: Tuple[str, ...] = tuple(info[j][1].decode() for j in self._movable)
        self.link_names: Tuple[str, ...] = tuple(i[12].decode() for i in info)
        # Parent of each link in the URDF tree (the base link for the first).
        self.link_parent: Dict[str, str] = {
            i[12].decode(): (self.base_link if i[16] < 0 else info[i[16]][12].decode())
            for i in info}

    # --- the moving part ----------------------------------------------------------------------

    def joints(self) -> Joints:
        """Return the movable joints' names, positions and velocities now."""
        states = pb.getJointStates(self.robot, self._movable, physicsClientId=self.client)
        return Joints(self.joint_names, tuple(float(s[0]) for s in states),
                      tuple(float(s[1]) for s in states))

    def base_pose(self) -> Pose:
        """Return the URDF frame of the robot's base link (PyBullet reports its inertia)."""
        pos, orn = pb.getBasePositionAndOrientation(self.robot, physicsClientId=self.client)
        local = pb.getDynamicsInfo(self.robot, -1, physicsClientId=self.client)[3:5]
        inv_p, inv_q = pb.invertTransform(*local)
        p, q = pb.multiplyTransforms(pos, orn, inv_p, inv_q)
        return Pose(tuple(p), tuple(q))

    def link_poses(self) -> Dict[str, Pose]:
        """Return every Panda link's URDF frame in the world, the base link included."""
        states = pb.getLinkStates(self.robot, list(range(len(self.link_names))),
                                  computeForwardKinematics=True, physicsClientId=self.client)
        poses = {self.base_link: self.base_pose()}
        for name, state in zip(self.link_names, states):
            poses[name] = Pose(tuple(state[4]), tuple(state[5]))
        return poses

    def relative_links(self, links: Dict[str, Pose]) -> Dict[str, Pose]:
        """Return each non-base link's pose in its URDF parent's frame (for TF)."""
        return {name: _inverse_times(links[self.link_parent[name]], links[name])
                for name in self.link_names}

    def object_poses(self) -> Dict[str, Pose]:
        """Return every object's body frame (its centre of mass) in the world."""
        return self._poses(self.world.object_names, self._scene.bodies)

    def sample(self) -> WorldSample:
        """Return the joints, links and objects now."""
        return WorldSample(self.world.sim_time, self.joints(), self.link_poses(),
                           self.object_poses())

    # --- the static part ----------------------------------------------------------------------

    def receptacle_poses(self) -> Dict[str, Pose]:
        """Return every receptacle's frame (its centre on the table) in the world."""
        return self._poses(self.world.receptacle_names, self._scene.receptacle_bodies)

    def _poses(self, names: Sequence[str], bodies: Dict[str, int]) -> Dict[str, Pose]:
        """Return the base pose of each named body."""
        out = {}
        for name in names:
            pos, orn = pb.getBasePositionAndOrientation(bodies[name], physicsClientId=self.client)
            out[name] = Pose(tuple(pos), tuple(orn))
        return out

    def items(self) -> List[Item]:
        """Return the receptacles, then the objects, each as its primitive (scene order)."""
        out = [_receptacle_item(self._scene.receptacles[n]) for n in self.world.receptacle_names]
        for name in self.world.object_names:
            spec = self._scene.objects[name]
            out.append(_object_item(spec, self._scene.geometry[name]))
        return out

    def urdf(self) -> str:
        """Return the URDF the simulator loaded, meshes as absolute file:// URLs."""
        return urdf_text()

    # --- pictures -------------------------------------------------------------------------------

    @staticmethod
    def camera_pose(view: str = 'front') -> Pose:
        """Return the optical frame of the camera of one of `render.VIEWS` in the world."""
        if view not in VIEWS:
            raise ValueError(f'unknown view {view!r}; expected one of {sorted(VIEWS)}')
        return optical_pose(*VIEWS[view])

    def render(self, width: int = 320, height: int = 240, fov: float = 50.0,
               view: str = 'front') -> CameraImage:
        """Return a TinyRenderer image of the scene from one of `render.VIEWS` (no labels)."""
        if width < 1 or height < 1 or not 1.0 <= fov < 180.0:
            raise ValueError(f'camera {width}x{height} fov {fov}: need a positive size and '
                             '1 <= fov < 180 degrees')
        pose = self.camera_pose(view)
        eye, target, up = VIEWS[view]
        v = pb.computeViewMatrix(eye, target, up)
        p = pb.computeProjectionMatrixFOV(fov, width / height, NEAR, FAR)
        img = pb.getCameraImage(width, height, v, p, renderer=pb.ER_TINY_RENDERER,
                                lightDirection=(0.4, -0.3, 1.0), shadow=0,
                                physicsClientId=self.client)
        rgba = np.reshape(np.asarray(img[2], dtype=np.uint8), (height, width, 4))
        return CameraImage(width, height, np.ascontiguousarray(rgba[:, :, :3]).tobytes(),
                           camera_matrix(width, height, fov), pose,
                           self.world.sim_time)


def _receptacle_item(spec) -> Item:
    """Return a receptacle as the box around its floor and walls."""
    height = spec.floor + shapes.FLOOR_THICKNESS + spec.wall
    size = (spec.inner[0] + 2 * shapes.WALL_THICKNESS, spec.inner[1] + 2 * shapes.WALL_THICKNESS,
            height)
    colour = tuple(spec.colour[:3]) + (RECEPTACLE_ALPHA,)
    return Item(spec.name, 'receptacle', 'box', size, (0.0, 0.0, height / 2), colour, height)


def _object_item(spec, geo: shapes.ObjectGeometry) -> Item:
    """Return an object as its primitive, or a compound as its bounding box (body frame)."""
    low, high = shapes.local_bounds(geo.parts)
    centre = (low + high) / 2 - np.asarray(geo.com)
    size = tuple(float(v) for v in high - low)
    shape = spec.shape if spec.shape in ('box', 'cylinder', 'sphere') else 'box'
    top = float(high[2] - geo.com[2])
    return Item(spec.name, 'object', shape, size, tuple(float(v) for v in centre),
                tuple(spec.colour), top)
