"""The Panda's two-finger gripper: opening, closing and feeling whether it holds an object."""

from __future__ import annotations

import pybullet as pb

from sim_bridge.motion import Motion
from sim_bridge.panda import DT, FINGER_FORCE, FINGER_OPEN, FINGERS


class Gripper:
    """Set the finger targets that `motion` sends and step until the fingers got there."""

    def __init__(self, motion: Motion):
        self.motion = motion

    def preshape(self, width: float) -> None:
        """Open the fingers a little wider than an object of `width` (applied while moving)."""
        drive = self.motion.drive
        drive.finger_target, drive.finger_force = min(FINGER_OPEN, width / 2 + 0.016), FINGER_FORCE

    def close(self) -> None:
        """Close the fingers on whatever lies between them."""
        drive = self.motion.drive
        drive.finger_target, drive.finger_force = 0.0, FINGER_FORCE
        self.motion.run(0.3, 'close')

    def release(self, width: float) -> None:
        """Open the fingers clear of an object of `width` and wait (bounded) until they are."""
        motion = self.motion
        motion.drive.finger_target = min(FINGER_OPEN, width / 2 + 0.015)
        motion.run(0.2, 'release')
        for _ in range(int(0.5 / DT)):
            opened = [pb.getJointState(motion.robot, j, physicsClientId=motion.client)[0]
                      for j in FINGERS]
            if min(opened) > motion.drive.finger_target - 0.003:
                break
            motion.step('release')

    def open_fully(self) -> None:
        """Set the fingers to open all the way (applied from the next step)."""
        self.motion.drive.finger_target = FINGER_OPEN

    def holding(self, body: int) -> bool:
        """Return True when both fingers touch the body."""
        m = self.motion
        touching = [bool(pb.getContactPoints(m.robot, body, f, -1, physicsClientId=m.client))
                    for f in FINGERS]
        return all(touching)
