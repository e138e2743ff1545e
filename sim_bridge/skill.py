"""The pick-and-place skill: plan it all first, then grasp, carry, release, and check in physics.

The skill never moves an object by hand and never attaches it to the gripper: the fingers hold
it by friction, and success is read back from the physics once the object has come to rest.
"""

from __future__ import annotations

from dataclasses import dataclass
import logging
import time
from typing import Callable, Optional, Sequence, Tuple

import pybullet as pb

from sim_bridge.grasping import Grasp, plan_grasp
from sim_bridge.gripper import Gripper
from sim_bridge.kinematics import Kinematics
from sim_bridge.motion import Motion
from sim_bridge.panda import DT, FINGER_BELOW, MAX_WIDTH, TRAVEL_Z
from sim_bridge.paths import Paths
from sim_bridge.placement import is_at_rest, object_pos, where, world_cloud
from sim_bridge.scene_builder import Scene
from sim_bridge.slots import Slot, SlotSearch, footprint
from sim_bridge.spec import ReceptacleSpec

LOG = logging.getLogger(__name__)

REASONS = ('unknown_object', 'unknown_receptacle', 'unreachable', 'grasp_failed', 'dropped',
           'receptacle_full', 'cancelled')
# The phases a pick-and-place goes through, in order, as reported to `on_phase`. A stop asked
# for (`should_stop`) is honoured when the next phase would start, never inside one; once the
# object is released (`retreat`) the skill finishes.
PHASES = ('approach', 'grasp', 'lift', 'carry', 'place', 'retreat')
HOLDING = ('lift', 'carry', 'place')   # phases that start with the object between the fingers
PhaseHook = Callable[[str], None]


@dataclass
class SkillResult:
    """Outcome of one skill call: `reason` is 'placed' or 'already_there' on success."""

    success: bool
    reason: str
    sim_time: float
    wall_time: float


class _Abort(Exception):
    """Internal: stop the skill with a failure reason (never leaves `pick_and_place`)."""

    def __init__(self, reason: str):
        super().__init__(reason)
        self.reason = reason


@dataclass
class _Plan:
    """Everything planned before the arm moves: the grasp and the paths to it and away."""

    grasp: Grasp
    at: Tuple[float, float, float]   # the grasp point
    approach: list
    descend: list
    lift: list
    carry: Tuple[list, list]         # transit to above a slot, lowering into it


class PickAndPlace:
    """Pick an object with the gripper and put it into a receptacle of `scene`."""

    def __init__(self, scene: Scene, kinematics: Kinematics, paths: Paths, motion: Motion,
                 gripper: Gripper, slots: SlotSearch):
        self.scene = scene
        self.kin = kinematics
        self.paths = paths
        self.motion = motion
        self.gripper = gripper
        self.slots = slots
        self._on_phase: Optional[PhaseHook] = None
        self._should_stop: Optional[Callable[[], bool]] = None
        self._width = MAX_WIDTH

    def __call__(self, object_name: str, receptacle: str, on_phase: Optional[PhaseHook] = None,
                 should_stop: Optional[Callable[[], bool]] = None) -> SkillResult:
        """Run the skill; failures carry one of `REASONS` and are never raised.

        `on_phase(phase)` is called as each of `PHASES` starts; when `should_stop()` is true at
        a phase boundary the skill lets go of anything it holds, retreats and ends with
        `cancelled`.
        """
        wall0, sim0 = time.perf_counter(), self.motion.sim_time
        self._on_phase, self._should_stop = on_phase, should_stop
        try:
            reason = self._sequence(object_name, receptacle)
            success = reason in ('placed', 'already_there')
        except _Abort as abort:
            reason, success = abort.reason, False
        except pb.error as err:   # a physics-server error must not escape to the executor
            LOG.warning('pick_and_place(%r, %r): pybullet error: %s', object_name,
                        receptacle, err)
            reason, success = 'unreachable', False
        finally:
            self._on_phase = self._should_stop = None
        result = SkillResult(success, reason, self.motion.sim_time - sim0,
                             time.perf_counter() - wall0)
        LOG.info('pick_and_place(%r, %r) -> %s', object_name, receptacle, result)
        return result

    def settle_and_check(self, object_name: str, receptacle: str, max_s: float = 1.5) -> bool:
        """Step until the object rests (bounded), then return whether it lies in `receptacle`.

        This is the success check of the skill: an object that bounced out, or one still
        rolling when time runs out, does not count as placed.
        """
        still = 0
        steps = int(max_s / DT)
        for _ in range(steps):
            self.motion.step('settle')
            still = still + 1 if is_at_rest(self.scene, object_name) else 0
            if still >= 15:
                break
        return still >= 15 and where(self.scene, object_name) == receptacle

    def _sequence(self, name: str, receptacle: str) -> str:
        if name not in self.scene.bodies:
            raise _Abort('unknown_object')
        if receptacle not in self.scene.receptacles:
            raise _Abort('unknown_receptacle')
        if where(self.scene, name) == receptacle:
            return 'already_there'
        rec = self.scene.receptacles[receptacle]
        inside = [o for o in self.scene.object_names
                  if o != name and where(self.scene, o) == receptacle]
        if rec.capacity and len(inside) >= rec.capacity:
            raise _Abort('receptacle_full')
        plan = self._plan(name, rec)
        self._width = plan.grasp.width
        self._phase('approach')
        self.motion.unpark()
        self._pick(name, plan)
        self._carry(name, rec, plan)
        self._let_go(plan.grasp.width)
        return 'placed' if self.settle_and_check(name, receptacle) else 'dropped'

    def _plan(self, name: str, rec: ReceptacleSpec) -> _Plan:
        """Plan the grasp, a slot and every path before the arm moves (or abort)."""
        grasp = plan_grasp(self.scene, self.kin, name)
        if grasp is None:
            LOG.info('%r: off the table', name)
            raise _Abort('unreachable')
        if grasp.width > MAX_WIDTH:
            LOG.info('%r is %.3f m wide: the gripper cannot close on it', name, grasp.width)
            raise _Abort('grasp_failed')
        outline = footprint(self.scene, name, grasp.xy)
        slots = self.slots.find(rec, grasp, outline, name, self.motion.arm_q())
        if not slots:
            raise _Abort('receptacle_full')
        start = self.kin.home_pose() if self.motion.parked else self.motion.ee_pose()
        pre = (grasp.xy[0], grasp.xy[1], grasp.z + 0.10)
        at = (grasp.xy[0], grasp.xy[1], grasp.z)
        approach = self.paths.transit(start, (pre, grasp.yaw), start[2])
        if approach is None:
            LOG.info('%r: no path to above the grasp', name)
            raise _Abort('unreachable')
        descend = self.paths.line(approach[-1], (at, grasp.yaw), 0.25)
        if descend is None:
            LOG.info('%r: cannot descend to the grasp', name)
            raise _Abort('unreachable')
        lift = self.paths.line(descend[-1], ((at[0], at[1], TRAVEL_Z), grasp.yaw), 0.35)
        carry = None if lift is None else self._first_carry(lift[-1], slots)
        if lift is None or carry is None:
            LOG.info('%r: no carry path to %r (lift ok: %s)', name, rec.name, lift is not None)
            raise _Abort('unreachable')
        return _Plan(grasp, at, approach, descend, lift, carry)

    def _pick(self, name: str, plan: _Plan) -> None:
        """Reach the grasp, close on the object and lift it a little (abort if it stays)."""
        grasp, at = plan.grasp, plan.at
        self.gripper.preshape(grasp.width)
        self.motion.follow(plan.approach, 'approach')
        self.motion.follow(plan.descend, 'descend')
        self._phase('grasp')
        self.gripper.close()
        z_before = object_pos(self.scene, name)[2]
        self.motion.follow(self.paths.line(plan.descend[-1], ((at[0], at[1], at[2] + 0.06),
                                                              grasp.yaw), 0.2), 'lift')
        self.motion.run(0.15, 'lift')
        if (not self.gripper.holding(self.scene.bodies[name])
                or object_pos(self.scene, name)[2] - z_before < 0.035):
            self._let_go(grasp.width)
            raise _Abort('grasp_failed')

    def _carry(self, name: str, rec: ReceptacleSpec, plan: _Plan) -> None:
        """Lift the held object to travel height, carry it over a slot and lower it there."""
        grasp, at = plan.grasp, plan.at
        # Re-plan the carry with the object as it actually sits between the fingers.
        lowest = float(world_cloud(self.scene, name)[:, 2].min())
        held_bottom = self.motion.ee_pose()[0][2] - lowest
        grasp.bottom = max(held_bottom, FINGER_BELOW)
        outline = footprint(self.scene, name, self.motion.ee_pose()[0])
        better = self.slots.find(rec, grasp, outline, name, self.motion.arm_q())
        rest = self.paths.line(self.motion.ee_pose(), ((at[0], at[1], TRAVEL_Z), grasp.yaw), 0.35)
        carry = plan.carry
        if better and rest is not None:
            new_carry = self._first_carry(rest[-1], better)
            if new_carry is not None:
                carry = new_carry
        if rest is None:
            rest = plan.lift
        self._phase('lift')
        self.motion.follow(rest, 'lift', self._slip_watch(name))
        transit, lower = carry
        self._phase('carry')
        self.motion.follow(transit, 'carry', self._slip_watch(name))
        self._phase('place')
        self.motion.follow(lower, 'lower', self._slip_watch(name))
        self.motion.run(0.1, 'lower')

    def _slip_watch(self, name: str) -> Callable[[], None]:
        """Return a check for `Motion.follow` that stops with 'dropped' if the object slips."""
        body = self.scene.bodies[name]
        lost = 0

        def check() -> None:
            nonlocal lost
            lost = 0 if self.gripper.holding(body) else lost + 1
            if lost >= 3:
                self._let_go(0.06)
                self.settle_and_check(name, '', max_s=0.5)
                raise _Abort('dropped')
        return check

    def _let_go(self, width: float) -> None:
        """Open the fingers fully (an object must not stay pinched), then retreat home."""
        self.gripper.release(width)
        if self._on_phase is not None:
            self._on_phase('retreat')
        pos, yaw, q = self.motion.ee_pose()
        up = self.paths.line((pos, yaw, q), ((pos[0], pos[1], max(pos[2] + 0.08, TRAVEL_Z)), yaw),
                             0.4)
        if up is not None:
            self.motion.follow(up, 'retreat')
        home = self.paths.transit(self.motion.ee_pose(), (self.kin.home_pos, self.kin.comfortable(
            yaw, 0.0)), None)
        if home is not None:
            self.motion.follow(home, 'retreat')
        self.gripper.open_fully()

    def _phase(self, phase: str) -> None:
        """Start `phase`: report it, or stop here (letting go first) when a stop is asked."""
        if self._should_stop is not None and self._should_stop():
            LOG.info('stop asked before %s: stopping the skill', phase)
            if phase in HOLDING or phase == 'grasp':
                self._let_go(self._width)
            raise _Abort('cancelled')
        if self._on_phase is not None:
            self._on_phase(phase)

    def _first_carry(self, start, slots: Sequence[Slot]) -> Optional[Tuple[list, list]]:
        for slot in slots:
            plan = self._carry_plan(start, slot)
            if plan is not None:
                return plan
        return None

    def _carry_plan(self, start, slot: Slot) -> Optional[Tuple[list, list]]:
        above = (slot.xy[0], slot.xy[1], TRAVEL_Z)
        transit = self.paths.transit(start, (above, slot.yaw), start[2])
        if transit is None:
            return None
        lower = self.paths.line(transit[-1], ((slot.xy[0], slot.xy[1], slot.z), slot.yaw), 0.25)
        if lower is None:
            return None
        return transit, lower
