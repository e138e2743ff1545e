"""Where objects lie, read from the physics: true-shape point clouds, the receptacle holding one.

Reads only; nothing here steps the simulation or moves a body.
"""

from __future__ import annotations

import math
from typing import Optional

import numpy as np
import pybullet as pb

from sim_bridge import shapes
from sim_bridge.scene_builder import Scene
from sim_bridge.spec import ReceptacleSpec, receptacle_local


def object_pos(scene: Scene, name: str):
    """Return the position of an object's base (its centre of mass)."""
    return pb.getBasePositionAndOrientation(scene.bodies[name], physicsClientId=scene.client)[0]


def world_cloud(scene: Scene, name: str) -> np.ndarray:
    """Return points filling the object's true shape, in the world, as it lies now."""
    pos, orn = pb.getBasePositionAndOrientation(scene.bodies[name], physicsClientId=scene.client)
    rot = np.array(pb.getMatrixFromQuaternion(orn)).reshape(3, 3)
    return scene.clouds[name] @ rot.T + np.array(pos)


def to_local(rec: ReceptacleSpec, pts: np.ndarray) -> np.ndarray:
    """Return world (x, y) points in the receptacle's frame (rows of `pts`)."""
    c, s = math.cos(rec.yaw), math.sin(rec.yaw)
    d = pts - np.array(rec.position)
    return np.stack([c * d[:, 0] + s * d[:, 1], -s * d[:, 0] + c * d[:, 1]], axis=1)


def where(scene: Scene, object_name: str) -> Optional[str]:
    """Return the receptacle the object lies in now, or None.

    Read from the object's true shape: its centre of mass over the floor between the
    walls, no part of it beyond the outer walls, and nothing hanging down below the floor.
    """
    if object_name not in scene.bodies:
        return None
    pts = world_cloud(scene, object_name)
    com = object_pos(scene, object_name)
    for rec in scene.spec.receptacles:
        lx, ly = receptacle_local(rec, com[0], com[1])
        floor = shapes.floor_top(rec)
        if (abs(lx) > rec.inner[0] / 2 or abs(ly) > rec.inner[1] / 2
                or com[2] > floor + 0.3):
            continue
        local = np.abs(to_local(rec, pts[:, :2]))
        rim = shapes.WALL_THICKNESS + 0.004
        if ((local[:, 0] <= rec.inner[0] / 2 + rim).all()
                and (local[:, 1] <= rec.inner[1] / 2 + rim).all()
                and pts[:, 2].min() >= floor - 0.005):
            return rec.name
    return None


def is_at_rest(scene: Scene, object_name: str, lin: float = 0.01, ang: float = 0.15) -> bool:
    """Return True when the object is (momentarily) still."""
    v, w = pb.getBaseVelocity(scene.bodies[object_name], physicsClientId=scene.client)
    return float(np.linalg.norm(v)) < lin and float(np.linalg.norm(w)) < ang
