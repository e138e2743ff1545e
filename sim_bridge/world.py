"""The simulated tidying table: a Franka Panda that picks and places objects with its gripper.

Everything goes through explicit PyBullet client ids: one client for the world (DIRECT unless a
GUI is asked for) and a second DIRECT client holding only the robot, used to solve and check
inverse kinematics without disturbing the world.  The skill never moves an object by hand and
never attaches it to the gripper: the fingers hold it by friction, and success is read back from
the physics once the object has come to rest.
"""

from __future__ import annotations

from dataclasses import dataclass
import logging
import math
import time
from typing import Callable, Dict, List, Optional, Sequence, Tuple

import numpy as np
import pybullet as pb
import pybullet_data
from scipy import ndimage

from sim_bridge import shapes
from sim_bridge.spec import (
    ANGLE_MAX,
    ObjectSpec,
    ReceptacleSpec,
    SceneSpec,
    load_scene,
    receptacle_local,
    receptacle_world,
    scene_from_names,
)

LOG = logging.getLogger(__name__)

DT = 1.0 / 240.0
ARM = list(range(7))
FINGERS = [9, 10]
EE = 11                      # panda_grasptarget: between the fingertips
ARM_FORCES = [87.0] * 4 + [12.0] * 3
FINGER_FORCE = 40.0
FINGER_OPEN = 0.04
HOME_Q = [0.0, -0.55, 0.0, -2.35, 0.0, 1.85, math.pi / 4]
# Tucked over the back of the base, clear of every receptacle the layout makes (for pictures).
PARK_Q = [2.8, -0.6, 0.0, -2.9, 0.0, 2.3, 0.8]
TRAVEL_Z = 0.27              # grasp-point height for carrying over walls
FINGER_BELOW = 0.013         # fingertips reach this far below the grasp point
HAND_ABOVE = 0.035           # the palm starts this far above the grasp point
HAND_HALF = (0.107, 0.032)   # palm half extents: along the closing axis, across it
MAX_JUMP = 0.6               # rad: a larger step between waypoints is a configuration switch
MAX_WIDTH = 0.074            # widest thing the 8 cm gripper can close on safely
CELL = 0.005                 # height-map cell for the slot search
MAP_BORDER = 0.13            # the map reaches this far beyond the inner walls (palm overhang)
FOOT_STEP = 0.006            # spacing of an outline's points
SLOT_STEP = 0.01             # spacing of the release positions tried
SLOT_MARGIN = 0.007          # gap kept between a released object and walls or neighbours
REASONS = ('unknown_object', 'unknown_receptacle', 'unreachable', 'grasp_failed', 'dropped',
           'receptacle_full')


@dataclass
class SkillResult:
    """Outcome of one skill call: `reason` is 'placed' or 'already_there' on success."""

    success: bool
    reason: str
    sim_time: float
    wall_time: float


@dataclass
class _Grasp:
    xy: Tuple[float, float]
    z: float
    yaw: float            # closing direction of the fingers in the world
    width: float
    bottom: float         # grasp height above the object's lowest point


@dataclass
class _Slot:
    xy: Tuple[float, float]   # grasp-point position over the receptacle
    yaw: float
    z: float                  # grasp-point height at release


class _Abort(Exception):
    """Internal: stop the skill with a failure reason (never leaves `pick_and_place`)."""

    def __init__(self, reason: str):
        super().__init__(reason)
        self.reason = reason


def _grid_rect(xs: Tuple[float, float], ys: Tuple[float, float], step: float) -> np.ndarray:
    """Return points filling the rectangle xs x ys (edges included) at about `step`."""
    gx = np.linspace(xs[0], xs[1], max(2, int(math.ceil((xs[1] - xs[0]) / step)) + 1))
    gy = np.linspace(ys[0], ys[1], max(2, int(math.ceil((ys[1] - ys[0]) / step)) + 1))
    return np.array([(x, y) for x in gx for y in gy])


def _hand_points(width: float) -> Tuple[np.ndarray, np.ndarray]:
    """Return points of the open finger pads and of the palm in the hand frame.

    Columns are (along the closing axis, across it); the fingers are open for an object of
    `width`, as when releasing it or closing on it.
    """
    opening = min(FINGER_OPEN, width / 2 + 0.015)
    pad = _grid_rect((max(width / 2 - 0.004, 0.0), opening + 0.030), (-0.018, 0.018), FOOT_STEP)
    palm = _grid_rect((-HAND_HALF[0], HAND_HALF[0]), (-HAND_HALF[1], HAND_HALF[1]), 0.01)
    return np.vstack([pad, pad * [-1, 1]]), palm


def _wrap(a: float) -> float:
    return (a + math.pi) % (2 * math.pi) - math.pi


class World:
    """A table with a Panda, objects and receptacles, and the pick-and-place skill."""

    def __init__(self, spec: SceneSpec, seed: int = 0, gui: bool = False):
        spec.validate()
        self.spec = spec
        self.seed = seed
        self.sim_time = 0.0
        self._hooks: List[Callable[['World', str], None]] = []
        self._frames: List[np.ndarray] = []
        self._record_every = 0
        self._record_view = 'front'
        self._step_count = 0
        self.client = pb.connect(pb.GUI if gui else pb.DIRECT)
        self._ik_client = pb.connect(pb.DIRECT)
        try:
            self._build()
        except Exception:
            self.close()
            raise

    # --- construction ----------------------------------------------------------------------

    @classmethod
    def from_file(cls, path: str, seed: int = 0, gui: bool = False) -> 'World':
        """Build the world of a scene YAML file."""
        return cls(load_scene(path), seed=seed, gui=gui)

    @classmethod
    def from_names(cls, objects: Sequence[str], receptacles: Sequence[str], seed: int = 0,
                   gui: bool = False) -> 'World':
        """Build a world of labelled primitives from bare names (a TidyBot scenario)."""
        return cls(scene_from_names(objects, receptacles, seed=seed), seed=seed, gui=gui)

    def _build(self) -> None:
        c = self.client
        for client in (c, self._ik_client):
            pb.setAdditionalSearchPath(pybullet_data.getDataPath(), physicsClientId=client)
        pb.setPhysicsEngineParameter(fixedTimeStep=DT, numSolverIterations=60,
                                     deterministicOverlappingPairs=1, physicsClientId=c)
        pb.setGravity(0, 0, -9.81, physicsClientId=c)
        pb.configureDebugVisualizer(pb.COV_ENABLE_GUI, 0, physicsClientId=c)
        self.plane = pb.loadURDF('plane.urdf', (0, 0, -0.45), physicsClientId=c)
        self.table = shapes.build_table(c)
        self.robot = pb.loadURDF('franka_panda/panda.urdf', (0, 0, 0), useFixedBase=True,
                                 flags=pb.URDF_USE_INERTIA_FROM_FILE, physicsClientId=c)
        self._ik_robot = pb.loadURDF('franka_panda/panda.urdf', (0, 0, 0), useFixedBase=True,
                                     physicsClientId=self._ik_client)
        info = [pb.getJointInfo(self._ik_robot, j, physicsClientId=self._ik_client)
                for j in ARM]
        self._lower = [i[8] for i in info]
        self._upper = [i[9] for i in info]
        self._ranges = [u - lo for lo, u in zip(self._lower, self._upper)]
        for j, q in enumerate(HOME_Q):
            pb.resetJointState(self.robot, j, q, physicsClientId=c)
        for j in FINGERS:
            pb.resetJointState(self.robot, j, FINGER_OPEN, physicsClientId=c)
            pb.changeDynamics(self.robot, j, lateralFriction=1.5, spinningFriction=0.02,
                              frictionAnchor=0, physicsClientId=c)
        self._finger_target = FINGER_OPEN
        self._finger_force = FINGER_FORCE
        self._arm_target = list(HOME_Q)
        self._parked = False
        self._arm_velocity = [0.0] * 7
        # The palm's yaw at the home pose fixes where the wrist is comfortable (its neutral).
        home = self._fk(HOME_Q)
        self._home_pos = home[0]
        self._yaw_offset = _wrap(self._closing_yaw_of(home[1]) - math.atan2(home[0][1],
                                                                            max(home[0][0], 1e-6)))
        self.receptacles: Dict[str, ReceptacleSpec] = {r.name: r for r in self.spec.receptacles}
        self.objects: Dict[str, ObjectSpec] = {o.name: o for o in self.spec.objects}
        self._rec_body = {r.name: shapes.build_receptacle(c, r) for r in self.spec.receptacles}
        self._body: Dict[str, int] = {}
        for obj in self.spec.objects:
            surface = 0.0
            for rec in self.spec.receptacles:
                lx, ly = receptacle_local(rec, *obj.position)
                if abs(lx) < rec.inner[0] / 2 and abs(ly) < rec.inner[1] / 2:
                    surface = shapes.floor_top(rec)
            self._body[obj.name] = shapes.build_object(c, obj, surface)
        self._geometry = {o.name: shapes.object_geometry(o) for o in self.spec.objects}
        self._clouds = {n: shapes.point_cloud(g) for n, g in self._geometry.items()}
        self._local_bounds = {n: shapes.local_bounds(g.parts) for n, g in self._geometry.items()}
        self.object_names: List[str] = [o.name for o in self.spec.objects]
        self.receptacle_names: List[str] = [r.name for r in self.spec.receptacles]
        self._run(0.4, 'settle')

    def close(self) -> None:
        """Disconnect both PyBullet clients (safe to call twice)."""
        for attr in ('client', '_ik_client'):
            cid = getattr(self, attr, -1)
            if cid is not None and cid >= 0:
                try:
                    pb.disconnect(physicsClientId=cid)
                except pb.error:
                    pass
                setattr(self, attr, -1)

    def __enter__(self) -> 'World':
        """Return the world itself (closed on exit)."""
        return self

    def __exit__(self, *exc) -> None:
        """Close the world."""
        self.close()

    # --- state -------------------------------------------------------------------------------

    def body_id(self, object_name: str) -> int:
        """Return the PyBullet body id of an object (for tests and renderers)."""
        return self._body[object_name]

    def add_step_hook(self, hook: Callable[['World', str], None]) -> None:
        """Call `hook(world, phase)` after every physics step (for tests and recording)."""
        self._hooks.append(hook)

    def where(self, object_name: str) -> Optional[str]:
        """Return the receptacle the object lies in now, or None.

        Read from the object's true shape: its centre of mass over the floor between the
        walls, no part of it beyond the outer walls, and nothing hanging down below the floor.
        """
        if object_name not in self._body:
            return None
        pts = self._world_cloud(object_name)
        com = self._object_pos(object_name)
        for rec in self.spec.receptacles:
            lx, ly = receptacle_local(rec, com[0], com[1])
            floor = shapes.floor_top(rec)
            if (abs(lx) > rec.inner[0] / 2 or abs(ly) > rec.inner[1] / 2
                    or com[2] > floor + 0.3):
                continue
            local = np.abs(self._to_local(rec, pts[:, :2]))
            rim = shapes.WALL_THICKNESS + 0.004
            if ((local[:, 0] <= rec.inner[0] / 2 + rim).all()
                    and (local[:, 1] <= rec.inner[1] / 2 + rim).all()
                    and pts[:, 2].min() >= floor - 0.005):
                return rec.name
        return None

    def placements(self) -> Dict[str, Optional[str]]:
        """Return where every object lies now (None: not in any receptacle)."""
        return {name: self.where(name) for name in self.object_names}

    def is_at_rest(self, object_name: str, lin: float = 0.01, ang: float = 0.15) -> bool:
        """Return True when the object is (momentarily) still."""
        v, w = pb.getBaseVelocity(self._body[object_name], physicsClientId=self.client)
        return float(np.linalg.norm(v)) < lin and float(np.linalg.norm(w)) < ang

    def settle_and_check(self, object_name: str, receptacle: str, max_s: float = 1.5) -> bool:
        """Step until the object rests (bounded), then return whether it lies in `receptacle`.

        This is the success check of the skill: an object that bounced out, or one still
        rolling when time runs out, does not count as placed.
        """
        still = 0
        steps = int(max_s / DT)
        for _ in range(steps):
            self._step('settle')
            still = still + 1 if self.is_at_rest(object_name) else 0
            if still >= 15:
                break
        return still >= 15 and self.where(object_name) == receptacle

    # --- the skill ---------------------------------------------------------------------------

    def pick_and_place(self, object_name: str, receptacle: str) -> SkillResult:
        """Pick the object with the gripper and put it into the receptacle.

        Returns a `SkillResult`; failures carry one of `REASONS` and are never raised.
        """
        wall0, sim0 = time.perf_counter(), self.sim_time
        try:
            reason = self._pick_and_place(object_name, receptacle)
            success = reason in ('placed', 'already_there')
        except _Abort as abort:
            reason, success = abort.reason, False
        except pb.error as err:   # a physics-server error must not escape to the executor
            LOG.warning('pick_and_place(%r, %r): pybullet error: %s', object_name,
                        receptacle, err)
            reason, success = 'unreachable', False
        result = SkillResult(success, reason, self.sim_time - sim0, time.perf_counter() - wall0)
        LOG.info('pick_and_place(%r, %r) -> %s', object_name, receptacle, result)
        return result

    def _pick_and_place(self, name: str, receptacle: str) -> str:
        if name not in self._body:
            raise _Abort('unknown_object')
        if receptacle not in self.receptacles:
            raise _Abort('unknown_receptacle')
        if self.where(name) == receptacle:
            return 'already_there'
        rec = self.receptacles[receptacle]
        inside = [o for o in self.object_names if o != name and self.where(o) == receptacle]
        if rec.capacity and len(inside) >= rec.capacity:
            raise _Abort('receptacle_full')
        grasp = self._plan_grasp(name)
        if grasp is None:
            LOG.info('%r: off the table', name)
            raise _Abort('unreachable')
        if grasp.width > MAX_WIDTH:
            LOG.info('%r is %.3f m wide: the gripper cannot close on it', name, grasp.width)
            raise _Abort('grasp_failed')
        footprint = self._footprint(name, grasp)
        slots = self._find_slots(rec, grasp, footprint, name)
        if not slots:
            raise _Abort('receptacle_full')
        start = self._home_pose() if self._parked else self._ee_pose()
        pre = (grasp.xy[0], grasp.xy[1], grasp.z + 0.10)
        at = (grasp.xy[0], grasp.xy[1], grasp.z)
        approach = self._transit(start, (pre, grasp.yaw), start[2])
        if approach is None:
            LOG.info('%r: no path to above the grasp', name)
            raise _Abort('unreachable')
        descend = self._line(approach[-1], (at, grasp.yaw), 0.25)
        if descend is None:
            LOG.info('%r: cannot descend to the grasp', name)
            raise _Abort('unreachable')
        lift = self._line(descend[-1], ((at[0], at[1], TRAVEL_Z), grasp.yaw), 0.35)
        carry = None if lift is None else self._first_carry(lift[-1], slots)
        if lift is None or carry is None:
            LOG.info('%r: no carry path to %r (lift ok: %s)', name, receptacle, lift is not None)
            raise _Abort('unreachable')
        self._unpark()
        opening = min(FINGER_OPEN, grasp.width / 2 + 0.016)
        self._finger_target, self._finger_force = opening, FINGER_FORCE
        self._follow(approach, 'approach')
        self._follow(descend, 'descend')
        self._close_gripper()
        z_before = self._object_pos(name)[2]
        self._follow(self._line(descend[-1], ((at[0], at[1], at[2] + 0.06), grasp.yaw), 0.2),
                     'lift')
        self._run(0.15, 'lift')
        if not self._holding(name) or self._object_pos(name)[2] - z_before < 0.035:
            self._let_go(name, grasp.width)
            raise _Abort('grasp_failed')
        # Re-plan the carry with the object as it actually sits between the fingers.
        held_bottom = self._ee_pose()[0][2] - float(self._world_cloud(name)[:, 2].min())
        grasp.bottom = max(held_bottom, FINGER_BELOW)
        footprint = self._footprint(name, None)
        better = self._find_slots(rec, grasp, footprint, name)
        rest = self._line(self._ee_pose(), ((at[0], at[1], TRAVEL_Z), grasp.yaw), 0.35)
        if better and rest is not None:
            new_carry = self._first_carry(rest[-1], better)
            if new_carry is not None:
                carry = new_carry
        if rest is None:
            rest = lift
        self._follow(rest, 'lift', watch=name)
        transit, lower = carry
        self._follow(transit, 'carry', watch=name)
        self._follow(lower, 'lower', watch=name)
        self._run(0.1, 'lower')
        self._let_go(name, grasp.width)
        return 'placed' if self.settle_and_check(name, receptacle) else 'dropped'

    # --- planning ----------------------------------------------------------------------------

    def _plan_grasp(self, name: str) -> Optional[_Grasp]:
        body = self._body[name]
        obj = self.objects[name]
        geo = self._geometry[name]
        pos, orn = pb.getBasePositionAndOrientation(body, physicsClientId=self.client)
        # Bounds of the true shape (PyBullet's box around a tilted compound is far too big).
        cloud = self._world_cloud(name)
        lo, hi = cloud.min(axis=0), cloud.max(axis=0)
        if lo[2] < -0.05 or math.hypot(pos[0], pos[1]) > 0.95:
            return None          # fell off the table
        rot = np.array(pb.getMatrixFromQuaternion(orn)).reshape(3, 3)
        centre = [(a + b) / 2 for a, b in zip(lo, hi)]
        top, bottom = hi[2], lo[2]
        half = self._local_half_extents(obj)
        if obj.shape == 'sphere':
            xy = (pos[0], pos[1])
            yaw = math.atan2(pos[1], pos[0]) + self._yaw_offset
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
        yaw = self._comfortable(yaw, math.atan2(xy[1], xy[0]))
        round_top = obj.shape == 'sphere' or (obj.shape == 'cylinder' and abs(rot[2, 2]) > 0.9)
        # Close at mid height, but high enough that the palm stays above the object's top
        # (spheres always at the equator: squeezing above it would push them out downwards).
        mid = (top + bottom) / 2
        z = max(bottom + FINGER_BELOW, mid if obj.shape == 'sphere' else max(
            mid, top - HAND_ABOVE + 0.006))
        grasp = _Grasp(xy, z, yaw, width, z - bottom)
        if round_top:
            grasp.yaw = self._free_grasp_yaw(name, grasp)
        return grasp

    def _free_grasp_yaw(self, name: str, grasp: _Grasp) -> float:
        """Turn the hand about a round object until fingers and palm clear walls and neighbours.

        Matters in a high-walled bin, where the neutral yaw can put the palm onto a wall.
        """
        rec_name = self.where(name)
        if rec_name is None:
            return grasp.yaw
        rec = self.receptacles[rec_name]
        heights, _, origin, _ = self._height_map(rec, name)
        n = np.array(heights.shape)
        fingers, palm = _hand_points(grasp.width)
        centre = self._to_local(rec, np.array([grasp.xy]))[0]
        neutral = math.atan2(grasp.xy[1], grasp.xy[0]) + self._yaw_offset
        for turn in sorted(np.linspace(-math.pi / 2, math.pi / 2, 17), key=abs):
            yaw = grasp.yaw + float(turn)
            ax = np.array([math.cos(yaw - rec.yaw), math.sin(yaw - rec.yaw)])
            hand = np.stack([ax, [-ax[1], ax[0]]])
            fits = True
            for pts, z in ((fingers, grasp.z - FINGER_BELOW), (palm, grasp.z + HAND_ABOVE)):
                idx = np.floor((centre + pts @ hand - origin) / CELL).astype(int)
                idx = np.clip(idx, 0, n - 1)
                if heights[idx[:, 0], idx[:, 1]].max() >= z - 0.002:
                    fits = False
                    break
            if fits:
                return self._comfortable(yaw, neutral - self._yaw_offset)
        return grasp.yaw

    @staticmethod
    def _local_half_extents(obj: ObjectSpec) -> Tuple[float, float, float]:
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

    def _comfortable(self, yaw: float, angle: float) -> float:
        """Return yaw or yaw + pi (same grasp), whichever is nearer the wrist's neutral."""
        neutral = angle + self._yaw_offset
        best = yaw + math.pi * round((neutral - yaw) / math.pi)
        return best

    def _footprint(self, name: str, grasp: Optional[_Grasp]) -> np.ndarray:
        """Return the object's outline as (x, y) points relative to the grasp point."""
        pts = self._world_cloud(name)[:, :2]
        ref = self._ee_pose()[0] if grasp is None else (grasp.xy[0], grasp.xy[1])
        rel = pts - np.array(ref[:2])
        return np.unique(np.round(rel / FOOT_STEP), axis=0) * FOOT_STEP

    def _world_cloud(self, name: str) -> np.ndarray:
        """Return points filling the object's true shape, in the world, as it lies now."""
        pos, orn = pb.getBasePositionAndOrientation(self._body[name], physicsClientId=self.client)
        rot = np.array(pb.getMatrixFromQuaternion(orn)).reshape(3, 3)
        return self._clouds[name] @ rot.T + np.array(pos)

    def _height_map(self, rec: ReceptacleSpec, moving: str):
        """Rasterise the receptacle and everything around it in the receptacle's frame.

        Returns (heights, clearance, origin, inner): the top height of whatever occupies each cell
        (table, floor, walls, objects), and for each cell the distance to the nearest wall or
        object, so that an outline fits wherever all its cells have enough clearance; `inner`
        marks the cells of the floor between the walls.
        """
        half = np.array(rec.inner) / 2
        origin = -half - MAP_BORDER
        n = np.ceil(2 * (half + MAP_BORDER) / CELL).astype(int)
        centres = [origin[i] + (np.arange(n[i]) + 0.5) * CELL for i in (0, 1)]
        lx, ly = np.meshgrid(centres[0], centres[1], indexing='ij')
        floor = shapes.floor_top(rec)
        rim = shapes.WALL_THICKNESS
        heights = np.zeros(n)
        heights[(np.abs(lx) <= half[0] + rim) & (np.abs(ly) <= half[1] + rim)] = floor + rec.wall
        inner = (np.abs(lx) < half[0]) & (np.abs(ly) < half[1])
        heights[inner] = floor
        blocked = ~inner
        for other in self.object_names:
            if other == moving:
                continue
            pts = self._world_cloud(other)
            local = self._to_local(rec, pts[:, :2])
            idx = np.floor((local - origin) / CELL).astype(int)
            keep = (idx[:, 0] >= 0) & (idx[:, 0] < n[0]) & (idx[:, 1] >= 0) & (idx[:, 1] < n[1])
            if not keep.any():
                continue
            idx, z = idx[keep], pts[keep, 2]
            np.maximum.at(heights, (idx[:, 0], idx[:, 1]), z)
            blocked[idx[:, 0], idx[:, 1]] = True
        clearance = ndimage.distance_transform_edt(~blocked) * CELL
        return heights, clearance, origin, inner

    def _find_slots(self, rec: ReceptacleSpec, grasp: _Grasp, footprint: np.ndarray,
                    moving: str) -> List[_Slot]:
        """Return release poses, best first, where object, fingers and palm all fit in `rec`.

        The object's true outline must keep clear of the walls and of what already lies there;
        the opening fingers and the palm only count where something reaches up to their
        height.  A low release is tried first, then one with the palm above the walls.
        """
        heights, clearance, origin, inner = self._height_map(rec, moving)
        floor = shapes.floor_top(rec)
        tallest = float(heights[inner].max())
        cloud_z = self._world_cloud(moving)[:, 2]
        tall = float(cloud_z.max() - cloud_z.min())
        keepout = self._keepout(rec, moving, heights.shape, origin)
        # An object held well above its bottom is set down gently (4 mm drop: the fingertips
        # stay clear of the floor), so balls hardly roll; a tall one is also kept away from a
        # low edge so that it stays inside if it topples.
        gap = 0.004 if grasp.bottom >= FINGER_BELOW + 0.008 else 0.012
        tip = min(0.04, max(0.0, tall - rec.wall - 0.04) / 2)
        low = floor + grasp.bottom + gap
        high = max(floor + rec.wall, tallest) + 0.008 - HAND_ABOVE
        releases = [low] + ([high] if high > low and high - grasp.bottom - floor < 0.07 else [])
        for margin in sorted({SLOT_MARGIN + tip, SLOT_MARGIN}, reverse=True):
            for release_z in releases:
                slots = self._slots_at(rec, grasp, footprint, heights, clearance, origin,
                                       release_z, margin, keepout - floor - tall)
                if slots:
                    return slots
        return []

    def _keepout(self, rec: ReceptacleSpec, moving: str, shape, origin) -> np.ndarray:
        """Return, per cell, how low the hand comes there to grasp an object already inside.

        A new object that rises above that height in such a cell would block the hand the next
        time that neighbour is picked up (e.g. a bottle stood beside a toy airplane in a bin).
        """
        keepout = np.full(shape, np.inf)
        n = np.array(shape)
        for other in self.object_names:
            if other == moving or self.where(other) != rec.name:
                continue
            g = self._plan_grasp(other)
            if g is None:
                continue
            ax = np.array([math.cos(g.yaw), math.sin(g.yaw)])
            hand = np.stack([ax, [-ax[1], ax[0]]])
            fingers, palm = _hand_points(g.width)
            for pts, z in ((fingers, g.z - FINGER_BELOW), (palm, g.z + HAND_ABOVE)):
                local = self._to_local(rec, np.array(g.xy) + pts @ hand)
                idx = np.clip(np.floor((local - origin) / CELL).astype(int), 0, n - 1)
                keepout[idx[:, 0], idx[:, 1]] = np.minimum(keepout[idx[:, 0], idx[:, 1]], z)
        return keepout

    def _slots_at(self, rec: ReceptacleSpec, grasp: _Grasp, footprint: np.ndarray, heights,
                  clearance, origin, release_z: float, margin: float,
                  headroom: np.ndarray) -> List[_Slot]:
        """Rank release poses; `headroom` > 0 where the object would not block a neighbour."""
        n = np.array(heights.shape)
        half = np.array(rec.inner) / 2
        floor = shapes.floor_top(rec)
        # The hand must fit at the release, fingertips never below the floor; a slot where it
        # also fits at the grasp height (to pick the object up again later) is preferred.
        finger_z = max(release_z - FINGER_BELOW, floor + 0.004)
        palm_z = release_z + HAND_ABOVE
        regrasp_z = floor + grasp.bottom
        regrasp_finger = max(regrasp_z - FINGER_BELOW, floor + 0.004)
        regrasp_palm = regrasp_z + HAND_ABOVE
        fingers, palm = _hand_points(grasp.width)
        steps = [np.arange(-half[i] + 0.015, half[i] - 0.014, SLOT_STEP) for i in (0, 1)]
        cand = np.array([(x, y) for x in steps[0] for y in steps[1]])
        if not len(cand):
            return []
        world = np.array([receptacle_world(rec, x, y) for x, y in cand])
        azimuth = np.arctan2(world[:, 1], world[:, 0])
        corner = np.hypot(cand[:, 0] + half[0], cand[:, 1] + half[1])
        c_rec, s_rec = math.cos(rec.yaw), math.sin(rec.yaw)
        to_local = np.array([[c_rec, -s_rec], [s_rec, c_rec]])   # row vectors: world -> local
        # For grasping again, allow the object to settle (roll, slide) a centimetre away.
        slack = ndimage.maximum_filter(heights, size=2 * int(round(0.01 / CELL)) + 1)

        def lookup(table, offsets, fill):
            idx = np.floor((cand[:, None, :] + offsets[None, :, :] - origin) / CELL).astype(int)
            ok = (idx[..., 0] >= 0) & (idx[..., 0] < n[0]) & (idx[..., 1] >= 0) & (
                idx[..., 1] < n[1])
            vals = table[np.clip(idx[..., 0], 0, n[0] - 1), np.clip(idx[..., 1], 0, n[1] - 1)]
            return np.where(ok, vals, fill)

        found = []
        choices = {grasp.yaw, rec.yaw, rec.yaw + math.pi / 2, rec.yaw + math.pi / 4,
                   rec.yaw - math.pi / 4}
        for base in choices:
            for flip in (0.0, math.pi):
                yaw = base + flip
                # Keep only the positions where this yaw is the wrist's comfortable one.
                near = np.abs((yaw - azimuth - self._yaw_offset + math.pi) % (2 * math.pi)
                              - math.pi) <= math.pi / 2
                if not near.any():
                    continue
                delta = yaw - grasp.yaw
                c, s = math.cos(delta), math.sin(delta)
                obj = footprint @ np.array([[c, s], [-s, c]]) @ to_local
                clear = lookup(clearance, obj, 0.0).min(axis=1)
                ax = np.array([math.cos(yaw), math.sin(yaw)])
                hand = np.stack([ax, [-ax[1], ax[0]]])          # rows: closing axis, across
                f_top = lookup(heights, fingers @ hand @ to_local, 0.0).max(axis=1)
                p_top = lookup(heights, palm @ hand @ to_local, 0.0).max(axis=1)
                ok = near & (clear >= margin) & (f_top < finger_z - 0.002) & (
                    p_top < palm_z - 0.003)
                f_near = lookup(slack, fingers @ hand @ to_local, 0.0).max(axis=1)
                p_near = lookup(slack, palm @ hand @ to_local, 0.0).max(axis=1)
                again = (f_near < regrasp_finger - 0.002) & (p_near < regrasp_palm - 0.003)
                again &= lookup(headroom, obj, np.inf).min(axis=1) > 0.003
                for i in np.flatnonzero(ok):
                    found.append((not again[i], -min(float(clear[i]), 0.015), float(corner[i]),
                                  i, yaw))
        found.sort()
        LOG.debug('%s at z %.3f: %d release poses, %d where all can be grasped again', rec.name,
                  release_z, len(found), sum(not f[0] for f in found))
        slots: List[_Slot] = []
        tried = 0
        for _, _, _, i, yaw in found:
            wx, wy = world[i]
            if math.hypot(wx, wy) > 0.78:
                continue
            tried += 1
            if tried > 60 or len(slots) >= 4:
                break
            if any(math.dist(sl.xy, (wx, wy)) < 0.03 for sl in slots):
                continue
            if self._ik((wx, wy, release_z), yaw, self._arm_q()) is not None:
                slots.append(_Slot((float(wx), float(wy)), yaw, release_z))
        return slots

    @staticmethod
    def _to_local(rec: ReceptacleSpec, pts: np.ndarray) -> np.ndarray:
        c, s = math.cos(rec.yaw), math.sin(rec.yaw)
        d = pts - np.array(rec.position)
        return np.stack([c * d[:, 0] + s * d[:, 1], -s * d[:, 0] + c * d[:, 1]], axis=1)

    def _first_carry(self, start, slots: Sequence[_Slot]):
        for slot in slots:
            plan = self._carry_plan(start, slot)
            if plan is not None:
                return plan
        return None

    def _carry_plan(self, start, slot: _Slot):
        above = (slot.xy[0], slot.xy[1], TRAVEL_Z)
        transit = self._transit(start, (above, slot.yaw), start[2])
        if transit is None:
            return None
        lower = self._line(transit[-1], ((slot.xy[0], slot.xy[1], slot.z), slot.yaw), 0.25)
        if lower is None:
            return None
        return transit, lower

    # Waypoints are (position, yaw, q); a plan is a list of them.

    def _transit(self, start, goal, q_seed=None):
        """Plan up to travel height, over to above the goal, and down to it.

        The move at travel height is a straight line in joint space into the home posture
        turned to the goal, so that a long carry never drifts into an odd arm configuration;
        if that swing would dip or tilt the hand, the hand is led around the base instead.
        """
        (p0, y0), (p1, y1) = start[:2], goal
        q = list(q_seed) if q_seed is not None else list(start[2])
        z_top = max(TRAVEL_Z, p0[2], p1[2])
        up = self._solve([((p0[0], p0[1], p0[2] + t * (z_top - p0[2])), y0)
                          for t in np.linspace(0.0, 1.0, 6)[1:]], q, speed=0.9)
        if up is not None:
            posture = list(HOME_Q)
            posture[0] = math.atan2(p1[1], p1[0])
            q_goal = self._ik((p1[0], p1[1], z_top), y1, posture)
            swing = None if q_goal is None else self._swing(up[-1][2], q_goal, z_top - 0.03)
            if swing is not None:
                down = self._solve([((p1[0], p1[1], z_top + t * (p1[2] - z_top)), y1)
                                    for t in np.linspace(0.0, 1.0, 6)[1:]], q_goal, speed=0.9)
                if down is not None:
                    return up + swing + down
        return self._transit_around(start, goal, q)

    def _swing(self, q0, q1, z_min: float):
        """Plan a joint-space move; None if the hand would go below `z_min` or tilt."""
        delta = max(abs(a - b) for a, b in zip(q0, q1))
        n = max(2, int(delta / 0.04))
        plan = []
        prev = self._fk(q0)[0]
        for t in np.linspace(0.0, 1.0, n + 1)[1:]:
            q = [a + t * (b - a) for a, b in zip(q0, q1)]
            pos, orn = self._fk(q)
            rot = np.array(pb.getMatrixFromQuaternion(orn)).reshape(3, 3)
            if pos[2] < z_min or rot[2, 2] > -0.97:
                return None
            dur = max(math.dist(pos, prev) / 0.9, delta / n / 1.6, DT)
            plan.append((pos, self._closing_yaw_of(orn), q, dur))
            prev = pos
        return plan

    def _transit_around(self, start, goal, q):
        """Plan up, around the base at constant height in the Cartesian space, and down."""
        (p0, y0), (p1, y1) = start[:2], goal
        z_top = max(TRAVEL_Z, p0[2], p1[2])
        r0, a0 = math.hypot(p0[0], p0[1]), math.atan2(p0[1], p0[0])
        r1, a1 = math.hypot(p1[0], p1[1]), math.atan2(p1[1], p1[0])
        pts = []
        for t in np.linspace(0.0, 1.0, 6)[1:]:
            pts.append(((p0[0], p0[1], p0[2] + t * (z_top - p0[2])), y0))
        turn = max(abs(a1 - a0) * max(r0, r1), abs(r1 - r0))
        n = max(2, int(turn / 0.03), int(abs(_wrap(y1 - y0)) / 0.12))
        # The wrist turns with the base: interpolate the yaw relative to its neutral.
        rel0 = _wrap(y0 - a0 - self._yaw_offset)
        rel1 = _wrap(y1 - a1 - self._yaw_offset)
        for t in np.linspace(0.0, 1.0, n + 1)[1:]:
            r, a = r0 + t * (r1 - r0), a0 + t * (a1 - a0)
            yaw = a + self._yaw_offset + rel0 + t * (rel1 - rel0)
            pts.append(((r * math.cos(a), r * math.sin(a), z_top), yaw))
        for t in np.linspace(0.0, 1.0, 6)[1:]:
            pts.append(((p1[0], p1[1], z_top + t * (p1[2] - z_top)), y1))
        return self._solve(pts, q, speed=0.9)

    def _line(self, start, goal, speed: float):
        """Plan a straight line (used for descending, lifting and lowering)."""
        if start is None:
            return None
        (p0, y0), (p1, y1) = start[:2], goal
        q = start[2] if len(start) > 2 else self._arm_q()
        y1 = y0 + _wrap(y1 - y0)
        n = max(2, int(math.dist(p0, p1) / 0.01))
        pts = [(tuple(np.array(p0) + t * (np.array(p1) - np.array(p0))), y0 + t * (y1 - y0))
               for t in np.linspace(0.0, 1.0, n + 1)[1:]]
        return self._solve(pts, q, speed)

    def _solve(self, pts, q, speed: float):
        plan = []
        prev_p = None
        for pos, yaw in pts:
            q_new = self._ik(pos, yaw, q)
            if q_new is None:
                return None
            jump = max(abs(a - b) for a, b in zip(q_new, q))
            if jump > MAX_JUMP and not self._smooth_between(q, q_new, pos, yaw):
                return None     # another arm configuration, not reachable without a detour
            dist = 0.0 if prev_p is None else math.dist(pos, prev_p)
            dur = max(dist / speed, jump / 1.6, DT)
            plan.append((pos, yaw, q_new, dur))
            q, prev_p = q_new, pos
        return plan

    def _smooth_between(self, q0, q1, pos, yaw: float) -> bool:
        """Return True if moving straight in joint space from q0 to q1 keeps the hand in place.

        A solver switching arm configuration between two close waypoints is harmless when the
        hand stays near the path and pointing down while the joints swing over.
        """
        p0 = self._fk(q0)[0]
        orn = pb.getQuaternionFromEuler((math.pi, 0.0, yaw + math.pi / 2))
        n = max(4, int(max(abs(a - b) for a, b in zip(q0, q1)) / 0.1))
        for t in np.linspace(0.0, 1.0, n + 1)[1:-1]:
            q = [a + t * (b - a) for a, b in zip(q0, q1)]
            got_p, got_o = self._fk(q)
            ref = np.array(p0) + t * (np.array(pos) - np.array(p0))
            tilt = abs(float(np.dot(got_o, orn)))
            if math.dist(got_p, ref) > 0.02 or got_p[2] < pos[2] - 0.005 or tilt < 0.95:
                return False
        return True

    def _ik(self, pos, yaw: float, q_seed) -> Optional[List[float]]:
        """Solve IK for the grasp point at `pos` with fingers closing along `yaw`; check it.

        The solver starts from `q_seed` and is pulled in the null space towards the home
        posture turned to face the target (so a long path does not drift to the joint limits);
        if that fails it starts again from that posture itself and from a folded variant.
        """
        if math.hypot(pos[0], pos[1]) > 0.86 or abs(math.atan2(pos[1], pos[0])) > ANGLE_MAX + 0.3:
            return None
        orn = pb.getQuaternionFromEuler((math.pi, 0.0, yaw + math.pi / 2))
        azimuth = math.atan2(pos[1], pos[0])
        rest = list(HOME_Q)
        rest[0] = azimuth
        rest[6] = q_seed[6]
        near = list(q_seed)
        near[0] = azimuth
        folded = list(rest)
        folded[1], folded[3] = 0.3, -2.6
        best = None
        for seed, pull in ((q_seed, rest), (q_seed, near), (rest, rest), (folded, rest)):
            q = self._ik_from(pos, orn, seed, pull)
            if q is not None:
                jump = max(abs(a - b) for a, b in zip(q, q_seed))
                if best is None or jump < best[0]:
                    best = (jump, q)
                if jump <= MAX_JUMP:
                    break
        return None if best is None else best[1]

    def _ik_from(self, pos, orn, seed, rest) -> Optional[List[float]]:
        c = self._ik_client
        q = list(seed)
        for _ in range(3):
            for j in ARM:
                pb.resetJointState(self._ik_robot, j, q[j], physicsClientId=c)
            sol = pb.calculateInverseKinematics(
                self._ik_robot, EE, pos, orn, lowerLimits=self._lower, upperLimits=self._upper,
                jointRanges=self._ranges, restPoses=rest, maxNumIterations=100,
                residualThreshold=1e-5, physicsClientId=c)
            q = [min(max(v, lo + 1e-3), u - 1e-3)
                 for v, lo, u in zip(sol[:7], self._lower, self._upper)]
            got_p, got_o = self._fk(q)
            if math.dist(got_p, pos) <= 0.002 and abs(float(np.dot(got_o, orn))) >= 0.9995:
                return q
        got_p, got_o = self._fk(q)
        if math.dist(got_p, pos) > 0.006 or abs(float(np.dot(got_o, orn))) < 0.998:
            return None
        return q

    def _fk(self, q) -> Tuple[Tuple[float, ...], Tuple[float, ...]]:
        c = self._ik_client
        for j in ARM:
            pb.resetJointState(self._ik_robot, j, q[j], physicsClientId=c)
        state = pb.getLinkState(self._ik_robot, EE, computeForwardKinematics=True,
                                physicsClientId=c)
        return state[4], state[5]

    @staticmethod
    def _closing_yaw_of(orn) -> float:
        rot = np.array(pb.getMatrixFromQuaternion(orn)).reshape(3, 3)
        return math.atan2(rot[1, 1], rot[0, 1])

    # --- execution ---------------------------------------------------------------------------

    def _arm_q(self) -> List[float]:
        states = pb.getJointStates(self.robot, ARM, physicsClientId=self.client)
        return [s[0] for s in states]

    def _ee_pose(self):
        state = pb.getLinkState(self.robot, EE, computeForwardKinematics=True,
                                physicsClientId=self.client)
        return state[4], self._closing_yaw_of(state[5]), self._arm_q()

    def _object_pos(self, name: str):
        return pb.getBasePositionAndOrientation(self._body[name], physicsClientId=self.client)[0]

    def _step(self, phase: str) -> None:
        c = self.client
        pb.setJointMotorControlArray(self.robot, ARM, pb.POSITION_CONTROL,
                                     targetPositions=self._arm_target,
                                     targetVelocities=self._arm_velocity, forces=ARM_FORCES,
                                     positionGains=[0.25] * 7, velocityGains=[1.0] * 7,
                                     physicsClientId=c)
        pb.setJointMotorControlArray(self.robot, FINGERS, pb.POSITION_CONTROL,
                                     targetPositions=[self._finger_target] * 2,
                                     forces=[self._finger_force] * 2,
                                     positionGains=[0.05] * 2, physicsClientId=c)
        pb.stepSimulation(physicsClientId=c)
        self.sim_time += DT
        self._step_count += 1
        if self._record_every and self._step_count % self._record_every == 0:
            from sim_bridge.render import render
            self._frames.append(render(self, self._record_view, 320, 240, labels=False))
        for hook in self._hooks:
            hook(self, phase)

    def _run(self, seconds: float, phase: str) -> None:
        self._arm_velocity = [0.0] * 7
        for _ in range(max(1, int(seconds / DT))):
            self._step(phase)

    def _follow(self, plan, phase: str, watch: Optional[str] = None) -> None:
        """Track a joint-space plan; with `watch`, stop with 'dropped' if the object slips."""
        q_prev = self._arm_target
        lost = 0
        for _pos, _yaw, q, dur in plan:
            n = max(1, int(round(dur / DT)))
            vel = [(b - a) / (n * DT) for a, b in zip(q_prev, q)]
            for k in range(1, n + 1):
                self._arm_target = [a + (b - a) * k / n for a, b in zip(q_prev, q)]
                self._arm_velocity = vel
                self._step(phase)
                if watch is not None and self._step_count % 8 == 0:
                    lost = 0 if self._holding(watch) else lost + 1
                    if lost >= 3:
                        self._let_go(watch, 0.06)
                        self.settle_and_check(watch, '', max_s=0.5)
                        raise _Abort('dropped')
            q_prev = q
        self._arm_velocity = [0.0] * 7
        for _ in range(int(0.4 / DT)):
            err = max(abs(a - b) for a, b in zip(self._arm_q(), self._arm_target))
            if err < 0.004:
                break
            self._step(phase)

    def _close_gripper(self) -> None:
        self._finger_target, self._finger_force = 0.0, FINGER_FORCE
        self._run(0.3, 'close')

    def _holding(self, name: str) -> bool:
        body = self._body[name]
        c = self.client
        touching = [bool(pb.getContactPoints(self.robot, body, f, -1, physicsClientId=c))
                    for f in FINGERS]
        return all(touching)

    def _let_go(self, name: str, width: float) -> None:
        """Open the fingers fully (an object must not stay pinched), then retreat home."""
        self._finger_target = min(FINGER_OPEN, width / 2 + 0.015)
        self._run(0.2, 'release')
        for _ in range(int(0.5 / DT)):
            opened = [pb.getJointState(self.robot, j, physicsClientId=self.client)[0]
                      for j in FINGERS]
            if min(opened) > self._finger_target - 0.003:
                break
            self._step('release')
        pos, yaw, q = self._ee_pose()
        up = self._line((pos, yaw, q), ((pos[0], pos[1], max(pos[2] + 0.08, TRAVEL_Z)), yaw),
                        0.4)
        if up is not None:
            self._follow(up, 'retreat')
        home = self._transit(self._ee_pose(), (self._home_pos, self._comfortable(
            yaw, 0.0)), None)
        if home is not None:
            self._follow(home, 'retreat')
        self._finger_target = FINGER_OPEN

    def _home_pose(self):
        return self._home_pos, self._closing_yaw_of(self._fk(HOME_Q)[1]), list(HOME_Q)

    def _move_joints(self, q_goal: Sequence[float], phase: str) -> None:
        """Drive the arm in a straight joint-space line to `q_goal` (hand kept high)."""
        q0 = self._arm_q()
        delta = max(abs(a - b) for a, b in zip(q0, q_goal))
        n = max(2, int(delta / 0.05))
        plan = [(None, None, [a + t * (b - a) for a, b in zip(q0, q_goal)], delta / n / 1.2)
                for t in np.linspace(0.0, 1.0, n + 1)[1:]]
        self._follow(plan, phase)

    def park(self) -> None:
        """Move the arm over the back of its base, out of the pictures' way (physically)."""
        if not self._parked:
            self._move_joints(PARK_Q, 'park')
            self._parked = True

    def _unpark(self) -> None:
        if self._parked:
            self._move_joints(HOME_Q, 'unpark')
            self._parked = False

    # --- pictures ----------------------------------------------------------------------------

    def snapshot(self, path: str, view: str = 'front') -> str:
        """Write a labelled PNG of the scene ('front' or 'top' view); return the path.

        The arm is parked over the back of its base first, so that it hides no receptacle.
        """
        from sim_bridge.render import save_snapshot
        self.park()
        return save_snapshot(self, path, view)

    def start_recording(self, view: str = 'front', every_s: float = 0.1) -> None:
        """Keep a small frame every `every_s` of sim time for an animated GIF."""
        self._frames = []
        self._record_view = view
        self._record_every = max(1, int(every_s / DT))

    def save_gif(self, path: str, fps: int = 10) -> str:
        """Write the recorded frames as an animated GIF and stop recording; return the path."""
        from sim_bridge.render import save_gif
        self._record_every = 0
        return save_gif(self._frames, path, fps)
