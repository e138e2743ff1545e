"""Joint control and stepping: the motor targets, the physics step and following a plan.

`Motion` owns the simulation clock of a world: every physics step goes through `step`, which
sends the arm and finger targets, steps, and calls the step hooks.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable, List, Optional, Sequence

import numpy as np
import pybullet as pb

from sim_bridge.kinematics import closing_yaw_of, lerp_joints, max_joint_step
from sim_bridge.panda import (
    ARM,
    ARM_FORCES,
    DT,
    EE,
    FINGER_FORCE,
    FINGER_OPEN,
    FINGERS,
    HOME_Q,
    PARK_Q,
)
from sim_bridge.scene_builder import Scene

StepHook = Callable[[str], None]


@dataclass
class Drive:
    """The motor targets sent at every step: arm positions and velocities, finger opening."""

    arm_target: List[float]
    arm_velocity: List[float]
    finger_target: float = FINGER_OPEN
    finger_force: float = FINGER_FORCE


class Motion:
    """Step the world of `scene` under position control and move its arm along plans."""

    def __init__(self, scene: Scene):
        self.client = scene.client
        self.robot = scene.robot
        self.drive = Drive(list(HOME_Q), [0.0] * 7)
        self.sim_time = 0.0
        self.step_count = 0
        self.parked = False
        self.hooks: List[StepHook] = []
        self.recorder: Optional[Callable[[int], None]] = None   # called with the step count

    def arm_q(self) -> List[float]:
        """Return the arm's joint positions now."""
        states = pb.getJointStates(self.robot, ARM, physicsClientId=self.client)
        return [s[0] for s in states]

    def ee_pose(self):
        """Return the grasp point's (position, closing yaw, q) now."""
        state = pb.getLinkState(self.robot, EE, computeForwardKinematics=True,
                                physicsClientId=self.client)
        return state[4], closing_yaw_of(state[5]), self.arm_q()

    def step(self, phase: str) -> None:
        """Send the motor targets, step the physics once and call the hooks with `phase`."""
        c, drive = self.client, self.drive
        pb.setJointMotorControlArray(self.robot, ARM, pb.POSITION_CONTROL,
                                     targetPositions=drive.arm_target,
                                     targetVelocities=drive.arm_velocity, forces=ARM_FORCES,
                                     positionGains=[0.25] * 7, velocityGains=[1.0] * 7,
                                     physicsClientId=c)
        pb.setJointMotorControlArray(self.robot, FINGERS, pb.POSITION_CONTROL,
                                     targetPositions=[drive.finger_target] * 2,
                                     forces=[drive.finger_force] * 2,
                                     positionGains=[0.05] * 2, physicsClientId=c)
        pb.stepSimulation(physicsClientId=c)
        self.sim_time += DT
        self.step_count += 1
        if self.recorder is not None:
            self.recorder(self.step_count)
        for hook in self.hooks:
            hook(phase)

    def run(self, seconds: float, phase: str) -> None:
        """Step for `seconds` holding the arm still at its target."""
        self.drive.arm_velocity = [0.0] * 7
        for _ in range(max(1, int(seconds / DT))):
            self.step(phase)

    def follow(self, plan, phase: str, check: Optional[Callable[[], None]] = None) -> None:
        """Track a joint-space plan, then let the arm converge on its last configuration.

        With `check`, call it every 8th step of the world while tracking (it may raise to stop).
        """
        q_prev = self.drive.arm_target
        for _pos, _yaw, q, dur in plan:
            n = max(1, int(round(dur / DT)))
            vel = [(b - a) / (n * DT) for a, b in zip(q_prev, q)]
            for k in range(1, n + 1):
                self.drive.arm_target = [a + (b - a) * k / n for a, b in zip(q_prev, q)]
                self.drive.arm_velocity = vel
                self.step(phase)
                if check is not None and self.step_count % 8 == 0:
                    check()
            q_prev = q
        self.drive.arm_velocity = [0.0] * 7
        for _ in range(int(0.4 / DT)):
            if max_joint_step(self.arm_q(), self.drive.arm_target) < 0.004:
                break
            self.step(phase)

    def move_joints(self, q_goal: Sequence[float], phase: str) -> None:
        """Drive the arm in a straight joint-space line to `q_goal` (hand kept high)."""
        q0 = self.arm_q()
        delta = max_joint_step(q0, q_goal)
        n = max(2, int(delta / 0.05))
        plan = [(None, None, lerp_joints(q0, q_goal, t), delta / n / 1.2)
                for t in np.linspace(0.0, 1.0, n + 1)[1:]]
        self.follow(plan, phase)

    def park(self) -> None:
        """Move the arm over the back of its base, out of the pictures' way (physically)."""
        if not self.parked:
            self.move_joints(PARK_Q, 'park')
            self.parked = True

    def unpark(self) -> None:
        """Bring a parked arm back to its home posture."""
        if self.parked:
            self.move_joints(HOME_Q, 'unpark')
            self.parked = False
