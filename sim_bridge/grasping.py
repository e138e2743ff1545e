"""Where and how to grasp an object as it lies now: grasp point, closing direction and width.

Read from the object's true shape and pose; round objects in a receptacle get a closing
direction whose fingers and palm clear the walls and the neighbours.
"""

from __future__ import annotations

from dataclasses import dataclass
import math
from typing import Optional, Tuple

import numpy as np
import pybullet as pb

from sim_bridge.height_map import HeightMap, height_map
from sim_bridge.kinematics import Kinematics
from sim_bridge.panda import FINGER_BELOW, HAND_ABOVE, hand_axes, hand_points
from sim_bridge.placement import to_local, where, world_cloud
from sim_bridge.scene_builder import Scene
from sim_bridge.spec import ObjectSpec


@dataclass
class Grasp:
    """A grasp of an object: grasp point (x, y) and height, closing yaw and object width."""

    xy: Tuple[float, float]
    z: float
    yaw: float            # closing direction of the fingers in the world
    width: float
    bottom: float         # grasp height above the object's lowest point


def plan_grasp(scene: Scene, kin: Kinematics, name: str) -> Optional[Grasp]:
    """Return how to grasp the object `name` as it lies now, or None if it fell off the table."""
    obj = scene.objects[name]
    geo = scene.geometry[name]
    pos, orn = pb.getBasePositionAndOrientation(scene.bodies[name], physicsClientId=scene.client)
    # Bounds of the true shape (PyBullet's box around a tilted compound is far too big).
    cloud = world_cloud(scene, name)
    lo, hi = cloud.min(axis=0), cloud.max(axis=0)
    if lo[2] < -0.05 or math.hypot(pos[0], pos[1]) > 0.95:
        return None          # fell off the table
    rot = np.array(pb.getMatrixFromQuaternion(orn)).reshape(3, 3)
    centre = [(a + b) / 2 for a, b in zip(lo, hi)]
    top, bottom = hi[2], lo[2]
    half = local_half_extents(obj)
    if obj.shape == 'sphere':
        xy = (pos[0], pos[1])
        yaw = math.atan2(pos[1], pos[0]) + kin.yaw_offset
        width = 2 * obj.size[0]
    elif geo.grasp is not None and abs(rot[2, 2]) > 0.9:
        frame = np.array(pos) - rot @ np.array(geo.com)
        point = frame + rot @ np.array([geo.grasp[0], geo.grasp[1], 0.0])
        xy = (float(point[0]), float(point[1]))
        axis = rot @ np.array([math.cos(geo.grasp_yaw), math.sin(geo.grasp_yaw), 0.0])
        yaw = math.atan2(axis[1], axis[0])
        width = geo.grasp_width
    else:
        up = int(np.argmax(np.abs(rot[2, :])))
        sides = [i for i in range(3) if i != up]
        narrow = min(sides, key=lambda i: half[i])
        axis = rot[:, narrow]
        yaw = math.atan2(axis[1], axis[0])
        xy = (centre[0], centre[1])
        width = 2 * half[narrow]
    yaw = kin.comfortable(yaw, math.atan2(xy[1], xy[0]))
    round_top = obj.shape == 'sphere' or (obj.shape == 'cylinder' and abs(rot[2, 2]) > 0.9)
    # Close at mid height, but high enough that the palm stays above the object's top
    # (spheres always at the equator: squeezing above it would push them out downwards).
    mid = (top + bottom) / 2
    z = max(bottom + FINGER_BELOW, mid if obj.shape == 'sphere' else max(
        mid, top - HAND_ABOVE + 0.006))
    grasp = Grasp(xy, z, yaw, width, z - bottom)
    if round_top:
        grasp.yaw = _free_grasp_yaw(scene, kin, name, grasp)
    return grasp


def hand_levels(grasp: Grasp):
    """Pair the finger pads and the palm of `grasp`'s hand (hand frame) with their lowest z."""
    fingers, palm = hand_points(grasp.width)
    return ((fingers, grasp.z - FINGER_BELOW), (palm, grasp.z + HAND_ABOVE))


def _free_grasp_yaw(scene: Scene, kin: Kinematics, name: str, grasp: Grasp) -> float:
    """Turn the hand about a round object until fingers and palm clear walls and neighbours.

    Matters in a high-walled bin, where the neutral yaw can put the palm onto a wall.
    """
    rec_name = where(scene, name)
    if rec_name is None:
        return grasp.yaw
    rec = scene.receptacles[rec_name]
    hmap = height_map(scene, rec, name)
    centre = to_local(rec, np.array([grasp.xy]))[0]
    neutral = math.atan2(grasp.xy[1], grasp.xy[0]) + kin.yaw_offset
    levels = hand_levels(grasp)
    for turn in sorted(np.linspace(-math.pi / 2, math.pi / 2, 17), key=abs):
        yaw = grasp.yaw + float(turn)
        if _hand_fits(hmap, levels, centre, hand_axes(yaw - rec.yaw)):
            return kin.comfortable(yaw, neutral - kin.yaw_offset)
    return grasp.yaw


def _hand_fits(hmap: HeightMap, levels, centre: np.ndarray, hand: np.ndarray) -> bool:
    """Return True if the hand's `levels`, at `centre` turned by `hand`, clear the map's tops."""
    for pts, z in levels:
        idx = hmap.clipped(centre + pts @ hand)
        if hmap.heights[idx[:, 0], idx[:, 1]].max() >= z - 0.002:
            return False
    return True


def local_half_extents(obj: ObjectSpec) -> Tuple[float, float, float]:
    """Return an object's half extents along its body axes (templates: their bounding box)."""
    if obj.shape == 'box':
        return tuple(s / 2 for s in obj.size)
    if obj.shape == 'cylinder':
        return (obj.size[0], obj.size[0], obj.size[1] / 2)
    if obj.shape == 'sphere':
        return (obj.size[0],) * 3
    s = obj.size[0]
    return {'airplane': (0.097 * s, 0.08 * s, 0.03 * s),
            'banana': (0.1 * s, 0.04 * s, 0.016 * s),
            'car': (0.055 * s, 0.035 * s, 0.034 * s)}[obj.template]
