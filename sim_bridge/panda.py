"""The simulated Franka Panda: joint indices, postures, control period and hand dimensions.

Constants only, plus the hand's outline in its own frame, which the grasp and slot searches
test against the height map.
"""

import math
from typing import Tuple

import numpy as np

PANDA_URDF = 'franka_panda/panda.urdf'
DT = 1.0 / 240.0             # physics and control period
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
MAX_WIDTH = 0.074            # widest thing the 8 cm gripper can close on safely
FOOT_STEP = 0.006            # spacing of an outline's points


def _grid_rect(xs: Tuple[float, float], ys: Tuple[float, float], step: float) -> np.ndarray:
    """Return points filling the rectangle xs x ys (edges included) at about `step`."""
    gx = np.linspace(xs[0], xs[1], max(2, int(math.ceil((xs[1] - xs[0]) / step)) + 1))
    gy = np.linspace(ys[0], ys[1], max(2, int(math.ceil((ys[1] - ys[0]) / step)) + 1))
    return np.array([(x, y) for x in gx for y in gy])


def hand_points(width: float) -> Tuple[np.ndarray, np.ndarray]:
    """Return points of the open finger pads and of the palm in the hand frame.

    Columns are (along the closing axis, across it); the fingers are open for an object of
    `width`, as when releasing it or closing on it.
    """
    opening = min(FINGER_OPEN, width / 2 + 0.015)
    pad = _grid_rect((max(width / 2 - 0.004, 0.0), opening + 0.030), (-0.018, 0.018), FOOT_STEP)
    palm = _grid_rect((-HAND_HALF[0], HAND_HALF[0]), (-HAND_HALF[1], HAND_HALF[1]), 0.01)
    return np.vstack([pad, pad * [-1, 1]]), palm


def hand_axes(yaw: float) -> np.ndarray:
    """Return the hand's axes in the plane as rows: the closing axis at `yaw`, and across it."""
    ax = np.array([math.cos(yaw), math.sin(yaw)])
    return np.stack([ax, [-ax[1], ax[0]]])
