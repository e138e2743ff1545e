"""Where to set an object down: release poses in a receptacle found on its height map.

An object's true outline must keep clear of walls and neighbours, the opening fingers and the
palm must fit at the release, and preferably the object can be grasped again where it lands
without its blocking the hand from a neighbour's grasp.
"""

from __future__ import annotations

from dataclasses import dataclass
import logging
import math
from typing import List, Optional, Sequence, Tuple

import numpy as np
from scipy import ndimage

from sim_bridge import shapes
from sim_bridge.grasping import Grasp, hand_levels, plan_grasp
from sim_bridge.height_map import CELL, HeightMap, height_map
from sim_bridge.kinematics import Kinematics
from sim_bridge.panda import FINGER_BELOW, FOOT_STEP, HAND_ABOVE, hand_axes, hand_points
from sim_bridge.placement import to_local, where, world_cloud
from sim_bridge.scene_builder import Scene
from sim_bridge.spec import ReceptacleSpec, receptacle_world

LOG = logging.getLogger(__name__)

SLOT_STEP = 0.01             # spacing of the release positions tried
SLOT_MARGIN = 0.007          # gap kept between a released object and walls or neighbours


@dataclass
class Slot:
    """A release pose: grasp point over the receptacle, closing yaw and release height."""

    xy: Tuple[float, float]   # grasp-point position over the receptacle
    yaw: float
    z: float                  # grasp-point height at release


def footprint(scene: Scene, name: str, ref) -> np.ndarray:
    """Return the object's outline as (x, y) points relative to the point `ref` (x, y, ...)."""
    pts = world_cloud(scene, name)[:, :2]
    rel = pts - np.array(ref[:2])
    return np.unique(np.round(rel / FOOT_STEP), axis=0) * FOOT_STEP


@dataclass
class _Candidates:
    """The release positions tried in one receptacle: its frame, the world, and map lookups."""

    local: np.ndarray        # (k, 2) in the receptacle's frame
    world: np.ndarray        # (k, 2) in the world
    azimuth: np.ndarray      # seen from the robot's base
    corner: np.ndarray       # distance from the receptacle's first corner (tie-break)
    to_local: np.ndarray     # rotation of row vectors, world -> receptacle frame
    hmap: HeightMap

    @classmethod
    def over(cls, rec: ReceptacleSpec, hmap: HeightMap) -> Optional['_Candidates']:
        """Return a grid of positions over the receptacle's floor, a little in from the walls.

        None if the floor is too small for any.
        """
        half = np.array(rec.inner) / 2
        steps = [np.arange(-half[i] + 0.015, half[i] - 0.014, SLOT_STEP) for i in (0, 1)]
        cand = np.array([(x, y) for x in steps[0] for y in steps[1]])
        if not len(cand):
            return None
        world = np.array([receptacle_world(rec, x, y) for x, y in cand])
        azimuth = np.arctan2(world[:, 1], world[:, 0])
        corner = np.hypot(cand[:, 0] + half[0], cand[:, 1] + half[1])
        c_rec, s_rec = math.cos(rec.yaw), math.sin(rec.yaw)
        to_local = np.array([[c_rec, -s_rec], [s_rec, c_rec]])
        return cls(cand, world, azimuth, corner, to_local, hmap)

    def lookup(self, table: np.ndarray, offsets: np.ndarray, fill: float) -> np.ndarray:
        """Return `table` at every candidate plus every offset; `fill` outside the map."""
        n = np.array(self.hmap.heights.shape)
        idx = self.hmap.cells(self.local[:, None, :] + offsets[None, :, :])
        ok = (idx[..., 0] >= 0) & (idx[..., 0] < n[0]) & (idx[..., 1] >= 0) & (
            idx[..., 1] < n[1])
        vals = table[np.clip(idx[..., 0], 0, n[0] - 1), np.clip(idx[..., 1], 0, n[1] - 1)]
        return np.where(ok, vals, fill)


class SlotSearch:
    """Find release poses in a receptacle for the object in hand, reachable by `kinematics`."""

    def __init__(self, scene: Scene, kinematics: Kinematics):
        self.scene = scene
        self.kin = kinematics

    def find(self, rec: ReceptacleSpec, grasp: Grasp, outline: np.ndarray, moving: str,
             q_now: Sequence[float]) -> List[Slot]:
        """Return release poses, best first, where object, fingers and palm all fit in `rec`.

        The object's true outline must keep clear of the walls and of what already lies there;
        the opening fingers and the palm only count where something reaches up to their
        height.  A low release is tried first, then one with the palm above the walls.
        """
        hmap = height_map(self.scene, rec, moving)
        floor = shapes.floor_top(rec)
        tallest = float(hmap.heights[hmap.inner].max())
        cloud_z = world_cloud(self.scene, moving)[:, 2]
        tall = float(cloud_z.max() - cloud_z.min())
        keepout = self._keepout(rec, moving, hmap)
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
                slots = self._slots_at(rec, grasp, outline, hmap, release_z, margin,
                                       keepout - floor - tall, q_now)
                if slots:
                    return slots
        return []

    def _keepout(self, rec: ReceptacleSpec, moving: str, hmap: HeightMap) -> np.ndarray:
        """Return, per cell, how low the hand comes there to grasp an object already inside.

        A new object that rises above that height in such a cell would block the hand the next
        time that neighbour is picked up (e.g. a bottle stood beside a toy airplane in a bin).
        """
        keepout = np.full(hmap.heights.shape, np.inf)
        for other in self.scene.object_names:
            if other == moving or where(self.scene, other) != rec.name:
                continue
            g = plan_grasp(self.scene, self.kin, other)
            if g is None:
                continue
            hand = hand_axes(g.yaw)
            for pts, z in hand_levels(g):
                idx = hmap.clipped(to_local(rec, np.array(g.xy) + pts @ hand))
                keepout[idx[:, 0], idx[:, 1]] = np.minimum(keepout[idx[:, 0], idx[:, 1]], z)
        return keepout

    def _slots_at(self, rec: ReceptacleSpec, grasp: Grasp, outline: np.ndarray,
                  hmap: HeightMap, release_z: float, margin: float, headroom: np.ndarray,
                  q_now: Sequence[float]) -> List[Slot]:
        """Rank release poses; `headroom` > 0 where the object would not block a neighbour."""
        cands = _Candidates.over(rec, hmap)
        if cands is None:
            return []
        found = self._rank(rec, grasp, outline, cands, release_z, margin, headroom)
        LOG.debug('%s at z %.3f: %d release poses, %d where all can be grasped again', rec.name,
                  release_z, len(found), sum(not f[0] for f in found))
        return self._reachable(found, cands.world, release_z, q_now)

    def _rank(self, rec: ReceptacleSpec, grasp: Grasp, outline: np.ndarray,
              cands: _Candidates, release_z: float, margin: float,
              headroom: np.ndarray) -> List[tuple]:
        """Return (not graspable again, -clearance, corner, index, yaw) of every pose that fits.

        The hand must fit at the release, fingertips never below the floor; a slot where it
        also fits at the grasp height (to pick the object up again later) sorts first.
        """
        floor = shapes.floor_top(rec)
        finger_z = max(release_z - FINGER_BELOW, floor + 0.004)
        palm_z = release_z + HAND_ABOVE
        regrasp_z = floor + grasp.bottom
        regrasp_finger = max(regrasp_z - FINGER_BELOW, floor + 0.004)
        regrasp_palm = regrasp_z + HAND_ABOVE
        fingers, palm = hand_points(grasp.width)
        heights = cands.hmap.heights
        # For grasping again, allow the object to settle (roll, slide) a centimetre away.
        slack = ndimage.maximum_filter(heights, size=2 * int(round(0.01 / CELL)) + 1)
        found = []
        choices = {grasp.yaw, rec.yaw, rec.yaw + math.pi / 2, rec.yaw + math.pi / 4,
                   rec.yaw - math.pi / 4}
        for base in choices:
            for flip in (0.0, math.pi):
                yaw = base + flip
                # Keep only the positions where this yaw is the wrist's comfortable one.
                near = np.abs((yaw - cands.azimuth - self.kin.yaw_offset + math.pi)
                              % (2 * math.pi) - math.pi) <= math.pi / 2
                if not near.any():
                    continue
                delta = yaw - grasp.yaw
                c, s = math.cos(delta), math.sin(delta)
                obj = outline @ np.array([[c, s], [-s, c]]) @ cands.to_local
                clear = cands.lookup(cands.hmap.clearance, obj, 0.0).min(axis=1)
                hand = hand_axes(yaw)                      # rows: closing axis, across
                f_off, p_off = fingers @ hand @ cands.to_local, palm @ hand @ cands.to_local
                f_top = cands.lookup(heights, f_off, 0.0).max(axis=1)
                p_top = cands.lookup(heights, p_off, 0.0).max(axis=1)
                ok = near & (clear >= margin) & (f_top < finger_z - 0.002) & (
                    p_top < palm_z - 0.003)
                f_near = cands.lookup(slack, f_off, 0.0).max(axis=1)
                p_near = cands.lookup(slack, p_off, 0.0).max(axis=1)
                again = (f_near < regrasp_finger - 0.002) & (p_near < regrasp_palm - 0.003)
                again &= cands.lookup(headroom, obj, np.inf).min(axis=1) > 0.003
                for i in np.flatnonzero(ok):
                    found.append((not again[i], -min(float(clear[i]), 0.015),
                                  float(cands.corner[i]), i, yaw))
        found.sort()
        return found

    def _reachable(self, found: List[tuple], world: np.ndarray, release_z: float,
                   q_now: Sequence[float]) -> List[Slot]:
        """Return up to four well-spread poses of `found`, in order, that the arm can reach."""
        slots: List[Slot] = []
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
            if self.kin.ik((wx, wy, release_z), yaw, q_now) is not None:
                slots.append(Slot((float(wx), float(wy)), yaw, release_z))
        return slots
