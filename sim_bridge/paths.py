"""Arm paths as joint-space plans: straight lines, moves at travel height and around the base.

A waypoint is (position, yaw, q) for the grasp point; a plan is a list of (position, yaw, q,
duration) steps, solved with `Kinematics` and checked for configuration switches.
"""

from __future__ import annotations

import math

import numpy as np
import pybullet as pb

from sim_bridge.kinematics import (
    MAX_JUMP,
    Kinematics,
    closing_yaw_of,
    lerp_joints,
    max_joint_step,
    wrap,
)
from sim_bridge.panda import DT, HOME_Q, TRAVEL_Z


class Paths:
    """Plan the grasp point's moves through `Kinematics` (nothing here moves the world)."""

    def __init__(self, kinematics: Kinematics):
        self.kin = kinematics

    def transit(self, start, goal, q_seed=None):
        """Plan up to travel height, over to above the goal, and down to it.

        The move at travel height is a straight line in joint space into the home posture
        turned to the goal, so that a long carry never drifts into an odd arm configuration;
        if that swing would dip or tilt the hand, the hand is led around the base instead.
        """
        (p0, y0), (p1, y1) = start[:2], goal
        q = list(q_seed) if q_seed is not None else list(start[2])
        z_top = max(TRAVEL_Z, p0[2], p1[2])
        up = self._solve(_vertical(p0, y0, p0[2], z_top), q, speed=0.9)
        if up is not None:
            posture = list(HOME_Q)
            posture[0] = math.atan2(p1[1], p1[0])
            q_goal = self.kin.ik((p1[0], p1[1], z_top), y1, posture)
            swing = None if q_goal is None else self._swing(up[-1][2], q_goal, z_top - 0.03)
            if swing is not None:
                down = self._solve(_vertical(p1, y1, z_top, p1[2]), q_goal, speed=0.9)
                if down is not None:
                    return up + swing + down
        return self._transit_around(start, goal, q)

    def line(self, start, goal, speed: float):
        """Plan a straight line (used for descending, lifting and lowering)."""
        if start is None:
            return None
        (p0, y0), (p1, y1) = start[:2], goal
        q = start[2]
        y1 = y0 + wrap(y1 - y0)
        n = max(2, int(math.dist(p0, p1) / 0.01))
        pts = [(tuple(np.array(p0) + t * (np.array(p1) - np.array(p0))), y0 + t * (y1 - y0))
               for t in np.linspace(0.0, 1.0, n + 1)[1:]]
        return self._solve(pts, q, speed)

    def _swing(self, q0, q1, z_min: float):
        """Plan a joint-space move; None if the hand would go below `z_min` or tilt."""
        delta = max_joint_step(q0, q1)
        n = max(2, int(delta / 0.04))
        plan = []
        prev = self.kin.fk(q0)[0]
        for t in np.linspace(0.0, 1.0, n + 1)[1:]:
            q = lerp_joints(q0, q1, t)
            pos, orn = self.kin.fk(q)
            rot = np.array(pb.getMatrixFromQuaternion(orn)).reshape(3, 3)
            if pos[2] < z_min or rot[2, 2] > -0.97:
                return None
            dur = max(math.dist(pos, prev) / 0.9, delta / n / 1.6, DT)
            plan.append((pos, closing_yaw_of(orn), q, dur))
            prev = pos
        return plan

    def _transit_around(self, start, goal, q):
        """Plan up, around the base at constant height in the Cartesian space, and down."""
        (p0, y0), (p1, y1) = start[:2], goal
        z_top = max(TRAVEL_Z, p0[2], p1[2])
        r0, a0 = math.hypot(p0[0], p0[1]), math.atan2(p0[1], p0[0])
        r1, a1 = math.hypot(p1[0], p1[1]), math.atan2(p1[1], p1[0])
        pts = _vertical(p0, y0, p0[2], z_top)
        turn = max(abs(a1 - a0) * max(r0, r1), abs(r1 - r0))
        n = max(2, int(turn / 0.03), int(abs(wrap(y1 - y0)) / 0.12))
        # The wrist turns with the base: interpolate the yaw relative to its neutral.
        offset = self.kin.yaw_offset
        rel0 = wrap(y0 - a0 - offset)
        rel1 = wrap(y1 - a1 - offset)
        for t in np.linspace(0.0, 1.0, n + 1)[1:]:
            r, a = r0 + t * (r1 - r0), a0 + t * (a1 - a0)
            yaw = a + offset + rel0 + t * (rel1 - rel0)
            pts.append(((r * math.cos(a), r * math.sin(a), z_top), yaw))
        pts += _vertical(p1, y1, z_top, p1[2])
        return self._solve(pts, q, speed=0.9)

    def _solve(self, pts, q, speed: float):
        plan = []
        prev_p = None
        for pos, yaw in pts:
            q_new = self.kin.ik(pos, yaw, q)
            if q_new is None:
                return None
            jump = max_joint_step(q_new, q)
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
        p0 = self.kin.fk(q0)[0]
        orn = pb.getQuaternionFromEuler((math.pi, 0.0, yaw + math.pi / 2))
        n = max(4, int(max_joint_step(q0, q1) / 0.1))
        for t in np.linspace(0.0, 1.0, n + 1)[1:-1]:
            got_p, got_o = self.kin.fk(lerp_joints(q0, q1, t))
            ref = np.array(p0) + t * (np.array(pos) - np.array(p0))
            tilt = abs(float(np.dot(got_o, orn)))
            if math.dist(got_p, ref) > 0.02 or got_p[2] < pos[2] - 0.005 or tilt < 0.95:
                return False
        return True


def _vertical(p, yaw: float, z0: float, z1: float):
    """Return five waypoints moving the grasp point from height z0 to z1 above (x, y) of `p`."""
    return [((p[0], p[1], z0 + t * (z1 - z0)), yaw) for t in np.linspace(0.0, 1.0, 6)[1:]]
