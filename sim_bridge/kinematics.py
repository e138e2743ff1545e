"""Inverse and forward kinematics of the Panda, solved on a robot in its own DIRECT client.

The second client holds only the robot, so that solving and checking IK never disturbs the
world.  Also here: the wrist's comfortable yaw, measured from the home posture.
"""

from __future__ import annotations

import math
from typing import List, Optional, Sequence, Tuple

import numpy as np
import pybullet as pb

from sim_bridge.panda import ARM, EE, HOME_Q, PANDA_URDF
from sim_bridge.scene_builder import use_pybullet_data
from sim_bridge.spec import ANGLE_MAX

MAX_JUMP = 0.6               # rad: a larger step between waypoints is a configuration switch

Pose = Tuple[Tuple[float, ...], Tuple[float, ...]]


def wrap(a: float) -> float:
    """Return the angle `a` wrapped into [-pi, pi)."""
    return (a + math.pi) % (2 * math.pi) - math.pi


def closing_yaw_of(orn) -> float:
    """Return the direction the fingers close along for a hand orientation (a quaternion)."""
    rot = np.array(pb.getMatrixFromQuaternion(orn)).reshape(3, 3)
    return math.atan2(rot[1, 1], rot[0, 1])


def max_joint_step(q0: Sequence[float], q1: Sequence[float]) -> float:
    """Return the largest joint difference between two arm configurations."""
    return max(abs(a - b) for a, b in zip(q0, q1))


def lerp_joints(q0: Sequence[float], q1: Sequence[float], t: float) -> List[float]:
    """Return the configuration a fraction `t` of the way from q0 to q1."""
    return [a + t * (b - a) for a, b in zip(q0, q1)]


class Kinematics:
    """IK and FK for the grasp point of a Panda, on a robot in the DIRECT client `client`."""

    def __init__(self, client: int):
        self.client = client
        use_pybullet_data(client)
        self.robot = pb.loadURDF(PANDA_URDF, (0, 0, 0), useFixedBase=True,
                                 physicsClientId=client)
        info = [pb.getJointInfo(self.robot, j, physicsClientId=client) for j in ARM]
        self.lower = [i[8] for i in info]
        self.upper = [i[9] for i in info]
        self.ranges = [u - lo for lo, u in zip(self.lower, self.upper)]
        # The palm's yaw at the home pose fixes where the wrist is comfortable (its neutral).
        home = self.fk(HOME_Q)
        self.home_pos = home[0]
        self.yaw_offset = wrap(closing_yaw_of(home[1]) - math.atan2(home[0][1],
                                                                     max(home[0][0], 1e-6)))

    def home_pose(self):
        """Return the grasp point's (position, closing yaw, q) at the home posture."""
        return self.home_pos, closing_yaw_of(self.fk(HOME_Q)[1]), list(HOME_Q)

    def comfortable(self, yaw: float, angle: float) -> float:
        """Return yaw or yaw + pi (same grasp), whichever is nearer the wrist's neutral."""
        neutral = angle + self.yaw_offset
        best = yaw + math.pi * round((neutral - yaw) / math.pi)
        return best

    def fk(self, q) -> Pose:
        """Return the grasp point's position and orientation for the arm configuration `q`."""
        c = self.client
        for j in ARM:
            pb.resetJointState(self.robot, j, q[j], physicsClientId=c)
        state = pb.getLinkState(self.robot, EE, computeForwardKinematics=True,
                                physicsClientId=c)
        return state[4], state[5]

    def ik(self, pos, yaw: float, q_seed) -> Optional[List[float]]:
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
                jump = max_joint_step(q, q_seed)
                if best is None or jump < best[0]:
                    best = (jump, q)
                if jump <= MAX_JUMP:
                    break
        return None if best is None else best[1]

    def _ik_from(self, pos, orn, seed, rest) -> Optional[List[float]]:
        c = self.client
        q = list(seed)
        for _ in range(3):
            for j in ARM:
                pb.resetJointState(self.robot, j, q[j], physicsClientId=c)
            sol = pb.calculateInverseKinematics(
                self.robot, EE, pos, orn, lowerLimits=self.lower, upperLimits=self.upper,
                jointRanges=self.ranges, restPoses=rest, maxNumIterations=100,
                residualThreshold=1e-5, physicsClientId=c)
            q = [min(max(v, lo + 1e-3), u - 1e-3)
                 for v, lo, u in zip(sol[:7], self.lower, self.upper)]
            got_p, got_o = self.fk(q)
            if math.dist(got_p, pos) <= 0.002 and abs(float(np.dot(got_o, orn))) >= 0.9995:
                return q
        got_p, got_o = self.fk(q)
        if math.dist(got_p, pos) > 0.006 or abs(float(np.dot(got_o, orn))) < 0.998:
            return None
        return q
