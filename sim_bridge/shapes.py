"""Build PyBullet bodies for object and receptacle specs, always through an explicit client."""

from __future__ import annotations

from dataclasses import dataclass
import math
from typing import List, Sequence, Tuple

import numpy as np
import pybullet as pb

from sim_bridge.spec import ObjectSpec, ReceptacleSpec

Vec3 = Tuple[float, float, float]
Quat = Tuple[float, float, float, float]

FLOOR_THICKNESS = 0.01
WALL_THICKNESS = 0.012


@dataclass
class Part:
    """One primitive of a body: geometry, half extents or radius/length, local pose."""

    geom: int
    dims: Tuple[float, ...]
    pos: Vec3 = (0.0, 0.0, 0.0)
    orn: Quat = (0.0, 0.0, 0.0, 1.0)
    colour: Tuple[float, float, float, float] = (1.0, 1.0, 1.0, 1.0)


@dataclass
class ObjectGeometry:
    """Parts in the body frame, where the body frame sits on the table, plus grasp hints.

    `rest_z` is the height of the body frame above the surface it rests on; `grasp` is the
    (x, y) of the preferred grasp point in the body frame (None: the footprint centre) and
    `grasp_yaw` the finger closing direction in the body frame (None: across the narrow side).
    `com` is the centre of mass in the body frame.
    """

    parts: List[Part]
    rest_z: float
    grasp: Tuple[float, float] | None = None
    grasp_yaw: float | None = None
    com: Vec3 = (0.0, 0.0, 0.0)
    grasp_width: float = 0.0


_ALONG_X = pb.getQuaternionFromEuler((0.0, math.pi / 2, 0.0))
_ALONG_Y = pb.getQuaternionFromEuler((math.pi / 2, 0.0, 0.0))


def _box(hx: float, hy: float, hz: float, pos: Vec3, colour, orn: Quat = (0, 0, 0, 1)) -> Part:
    return Part(pb.GEOM_BOX, (hx, hy, hz), pos, orn, colour)


def _shade(colour, factor: float):
    return tuple(min(1.0, c * factor) for c in colour[:3]) + (colour[3],)


def object_geometry(spec: ObjectSpec) -> ObjectGeometry:
    """Return the parts and grasp hints for an object spec."""
    c = spec.colour
    if spec.shape == 'box':
        x, y, z = spec.size
        return ObjectGeometry([_box(x / 2, y / 2, z / 2, (0, 0, 0), c)], z / 2)
    if spec.shape == 'cylinder':
        r, h = spec.size
        return ObjectGeometry([Part(pb.GEOM_CYLINDER, (r, h), colour=c)], h / 2)
    if spec.shape == 'sphere':
        (r,) = spec.size
        return ObjectGeometry([Part(pb.GEOM_SPHERE, (r,), colour=c)], r)
    s = spec.size[0]
    if spec.template == 'airplane':
        dark = _shade(c, 0.6)
        parts = [
            _box(0.085 * s, 0.016 * s, 0.016 * s, (0, 0, 0), c),                      # fuselage
            _box(0.0175 * s, 0.08 * s, 0.004 * s, (0.02 * s, 0, 0), dark),            # wings
            _box(0.0125 * s, 0.035 * s, 0.003 * s, (-0.075 * s, 0, 0.004 * s), dark),  # tailplane
            _box(0.015 * s, 0.003 * s, 0.0125 * s, (-0.075 * s, 0, 0.028 * s), dark),  # fin
            _box(0.012 * s, 0.012 * s, 0.012 * s, (0.085 * s, 0, 0), _shade(c, 1.3)),   # nose
        ]
        return ObjectGeometry(parts, 0.016 * s, grasp=(-0.03 * s, 0.0), grasp_yaw=math.pi / 2,
                              com=(-0.015 * s, 0.0, 0.0), grasp_width=0.032 * s)
    if spec.template == 'banana':
        # A straight middle long enough for the finger pads, two arms bent the same way; all
        # three capsules have one radius, so the banana lies on all of them and cannot roll.
        r, half, arm = 0.016 * s, 0.045 * s, 0.045 * s
        bend = math.radians(30.0)
        parts = [Part(pb.GEOM_CAPSULE, (r, 2 * half), (0, 0, 0), _ALONG_X, c)]
        for side in (-1, 1):
            direction = side * math.cos(bend), math.sin(bend)
            centre = (side * half + direction[0] * arm / 2, direction[1] * arm / 2, 0.0)
            yaw = math.atan2(direction[1], direction[0])
            orn = pb.getQuaternionFromEuler((0.0, math.pi / 2, yaw))
            parts.append(Part(pb.GEOM_CAPSULE, (r, arm), centre, orn, c))
        com_y = 2 * arm * (math.sin(bend) * arm / 2) / (2 * half + 2 * arm)
        return ObjectGeometry(parts, r, grasp=(0.0, 0.0), grasp_yaw=math.pi / 2,
                              com=(0.0, com_y, 0.0), grasp_width=2 * r)
    # car: body, cabin, four wheels
    dark = (0.1, 0.1, 0.1, 1.0)
    parts = [_box(0.055 * s, 0.025 * s, 0.015 * s, (0, 0, 0.027 * s), c),
             _box(0.025 * s, 0.022 * s, 0.0125 * s, (-0.012 * s, 0, 0.0545 * s), _shade(c, 0.7))]
    for wx in (-0.04, 0.04):
        for wy in (-0.027, 0.027):
            parts.append(Part(pb.GEOM_CYLINDER, (0.012 * s, 0.008 * s),
                              (wx * s, wy * s, 0.012 * s), _ALONG_Y, dark))
    return ObjectGeometry(parts, 0.0, grasp=(-0.005 * s, 0.0), grasp_yaw=math.pi / 2,
                          com=(0.0, 0.0, 0.025 * s), grasp_width=0.05 * s)


def half_extents(part: Part) -> Tuple[float, float, float]:
    """Return the half sizes of one part's own bounding box along its local axes."""
    if part.geom == pb.GEOM_BOX:
        return tuple(part.dims)
    if part.geom == pb.GEOM_SPHERE:
        return (part.dims[0],) * 3
    r, length = part.dims
    return (r, r, length / 2 + (r if part.geom == pb.GEOM_CAPSULE else 0.0))


def local_bounds(parts: Sequence[Part]) -> Tuple[np.ndarray, np.ndarray]:
    """Return the (low, high) corners of the parts' bounding box in the body frame."""
    pts = []
    for part in parts:
        half = half_extents(part)
        rot = np.array(pb.getMatrixFromQuaternion(part.orn)).reshape(3, 3)
        for sx in (-1, 1):
            for sy in (-1, 1):
                for sz in (-1, 1):
                    pts.append(rot @ np.array([sx * half[0], sy * half[1], sz * half[2]])
                               + np.array(part.pos))
    pts = np.array(pts)
    return pts.min(axis=0), pts.max(axis=0)


def point_cloud(geo: ObjectGeometry, step: float = 0.005) -> np.ndarray:
    """Return points filling the parts' true shapes, in the body (centre of mass) frame.

    Boxes are filled, spheres, cylinders and capsules are cut to their round outline, so an
    outline built from the points is the shape itself rather than its bounding box.
    """
    clouds = []
    for part in geo.parts:
        half = half_extents(part)
        axes = [np.linspace(-h, h, max(2, int(math.ceil(2 * h / step)) + 1)) for h in half]
        pts = np.stack(np.meshgrid(*axes, indexing='ij'), axis=-1).reshape(-1, 3)
        if part.geom == pb.GEOM_SPHERE:
            pts = pts[np.linalg.norm(pts, axis=1) <= part.dims[0] + 1e-9]
        elif part.geom == pb.GEOM_CYLINDER:
            pts = pts[np.hypot(pts[:, 0], pts[:, 1]) <= part.dims[0] + 1e-9]
        elif part.geom == pb.GEOM_CAPSULE:
            r, length = part.dims
            along = np.clip(pts[:, 2], -length / 2, length / 2)
            pts = pts[np.linalg.norm(pts - np.stack([0 * along, 0 * along, along], 1),
                                     axis=1) <= r + 1e-9]
        rot = np.array(pb.getMatrixFromQuaternion(part.orn)).reshape(3, 3)
        clouds.append(pts @ rot.T + np.array(part.pos) - np.array(geo.com))
    return np.vstack(clouds)


def _shape_arrays(client: int, parts: Sequence[Part], offset: Vec3 = (0.0, 0.0, 0.0)):
    kwargs_c = dict(shapeTypes=[], halfExtents=[], radii=[], lengths=[],
                    collisionFramePositions=[], collisionFrameOrientations=[])
    kwargs_v = dict(shapeTypes=[], halfExtents=[], radii=[], lengths=[], rgbaColors=[],
                    visualFramePositions=[], visualFrameOrientations=[])
    for part in parts:
        half = part.dims if part.geom == pb.GEOM_BOX else (0.0, 0.0, 0.0)
        radius = part.dims[0] if part.geom != pb.GEOM_BOX else 0.0
        length = part.dims[1] if part.geom in (pb.GEOM_CYLINDER, pb.GEOM_CAPSULE) else 0.0
        pos = tuple(p - o for p, o in zip(part.pos, offset))
        for kw in (kwargs_c, kwargs_v):
            kw['shapeTypes'].append(part.geom)
            kw['halfExtents'].append(half)
            kw['radii'].append(radius)
            kw['lengths'].append(length)
        kwargs_c['collisionFramePositions'].append(pos)
        kwargs_c['collisionFrameOrientations'].append(part.orn)
        kwargs_v['visualFramePositions'].append(pos)
        kwargs_v['visualFrameOrientations'].append(part.orn)
        kwargs_v['rgbaColors'].append(part.colour)
    col = pb.createCollisionShapeArray(physicsClientId=client, **kwargs_c)
    vis = pb.createVisualShapeArray(physicsClientId=client, **kwargs_v)
    return col, vis


def build_object(client: int, spec: ObjectSpec, surface_z: float = 0.0) -> int:
    """Create the object's body resting on a surface at height `surface_z`; return its id."""
    geo = object_geometry(spec)
    # The body frame is the centre of mass so that PyBullet's inertia is about the right point.
    col, vis = _shape_arrays(client, geo.parts, geo.com)
    yaw = spec.yaw
    c, s = math.cos(yaw), math.sin(yaw)
    cx, cy, cz = geo.com
    pos = (spec.position[0] + c * cx - s * cy, spec.position[1] + s * cx + c * cy,
           surface_z + geo.rest_z + cz + 0.001)
    body = pb.createMultiBody(baseMass=spec.mass, baseCollisionShapeIndex=col,
                              baseVisualShapeIndex=vis, basePosition=pos,
                              baseOrientation=pb.getQuaternionFromEuler((0, 0, yaw)),
                              physicsClientId=client)
    # Household balls and fruit are not perfect spheres: some rolling resistance stops them
    # within a few centimetres instead of letting them roll into a corner.
    pb.changeDynamics(body, -1, lateralFriction=spec.friction, spinningFriction=0.003,
                      rollingFriction=0.002 if spec.shape == 'sphere' else 0.0001,
                      restitution=0.0, linearDamping=0.05, angularDamping=0.1,
                      physicsClientId=client)
    return body


def receptacle_parts(spec: ReceptacleSpec) -> List[Part]:
    """Return the static parts of a receptacle in its own frame (origin on the table)."""
    hx, hy = spec.inner[0] / 2, spec.inner[1] / 2
    t = WALL_THICKNESS / 2
    c = spec.colour
    floor_top = spec.floor + FLOOR_THICKNESS
    parts = []
    if spec.kind == 'shelf':
        # A board on a block: the block is darker so the board reads as a shelf.
        parts.append(_box(hx + 2 * t, hy + 2 * t, floor_top / 2, (0, 0, floor_top / 2),
                          _shade(c, 0.6)))
    else:
        parts.append(_box(hx + 2 * t, hy + 2 * t, FLOOR_THICKNESS / 2 + spec.floor / 2,
                          (0, 0, floor_top / 2), c))
    wz = floor_top + spec.wall / 2
    wall_colour = _shade(c, 1.25)
    parts.append(_box(t, hy + 2 * t, spec.wall / 2, (hx + t, 0, wz), wall_colour))
    parts.append(_box(t, hy + 2 * t, spec.wall / 2, (-hx - t, 0, wz), wall_colour))
    parts.append(_box(hx, t, spec.wall / 2, (0, hy + t, wz), wall_colour))
    parts.append(_box(hx, t, spec.wall / 2, (0, -hy - t, wz), wall_colour))
    return parts


def build_receptacle(client: int, spec: ReceptacleSpec) -> int:
    """Create the receptacle as one static body; return its id."""
    col, vis = _shape_arrays(client, receptacle_parts(spec))
    body = pb.createMultiBody(baseMass=0.0, baseCollisionShapeIndex=col,
                              baseVisualShapeIndex=vis,
                              basePosition=(spec.position[0], spec.position[1], 0.0),
                              baseOrientation=pb.getQuaternionFromEuler((0, 0, spec.yaw)),
                              physicsClientId=client)
    pb.changeDynamics(body, -1, lateralFriction=0.9, restitution=0.0, physicsClientId=client)
    return body


def floor_top(spec: ReceptacleSpec) -> float:
    """Return the height of the receptacle's inner floor above the table."""
    return spec.floor + FLOOR_THICKNESS


def build_table(client: int, half: float = 0.92, height: float = 0.45) -> int:
    """Create the table: a static slab whose top is the plane z = 0, on short legs."""
    top = 0.03
    parts = [_box(half, half, top / 2, (0, 0, -top / 2), (0.78, 0.66, 0.50, 1.0))]
    leg = (0.30, 0.22, 0.15, 1.0)
    for sx in (-1, 1):
        for sy in (-1, 1):
            parts.append(_box(0.03, 0.03, (height - top) / 2,
                              (sx * (half - 0.05), sy * (half - 0.05), -top - (height - top) / 2),
                              leg))
    col, vis = _shape_arrays(client, parts)
    body = pb.createMultiBody(baseMass=0.0, baseCollisionShapeIndex=col,
                              baseVisualShapeIndex=vis, physicsClientId=client)
    pb.changeDynamics(body, -1, lateralFriction=0.8, restitution=0.0, physicsClientId=client)
    return body
