"""One pick-and-place goal at a time on a world: the logic of the `pick_place` server (no ROS).

`WorldArm` is what the `sim_arm` node serves as the `pick_place` action and what the executor
calls directly with `arm:=internal`, so both modes run the same code:
- one goal at a time: a goal arriving while one runs is refused with `busy`, never queued;
- the phases the world goes through are passed on as they start (the action's feedback);
- a stop (`cancel`) is honoured only between phases, and ends the goal with `cancelled`;
- the result says where the object rests afterwards (`final_location`, '' for none).

The failure reasons the executor and the replanner act on are named here too.
"""

from __future__ import annotations

from dataclasses import dataclass
import threading
import time
from typing import Callable, Optional

from planner_pkg.core.protocols import World

# A full receptacle is not chosen again for that object while it stays full.
REASON_FULL = 'receptacle_full'
# After its retries, an object that failed so needs a person; plans leave it out.
NEEDS_HELP_REASONS = ('grasp_failed', 'unreachable', 'dropped', 'unknown_object')
REASON_BUSY = 'busy'
REASON_CANCELLED = 'cancelled'
PhaseHook = Callable[[str], None]


@dataclass
class ArmGoal:
    """One step for the arm: what to move where, and the plan step it comes from."""

    object_name: str
    receptacle: str
    plan_revision: int = 0
    step_index: int = 0


@dataclass
class ArmResult:
    """How a goal ended; `final_location` is where the object rests now ('' for none)."""

    success: bool
    reason: str
    final_location: str
    sim_time: float = 0.0
    wall_time: float = 0.0


class WorldArm:
    """Run goals on `world` one at a time, reporting phases, stopping only between them."""

    def __init__(self, world: World) -> None:
        self.world = world
        self._busy = threading.Lock()
        self.goals = 0

    @property
    def busy(self) -> bool:
        """Return True while a goal runs."""
        return self._busy.locked()

    def try_reserve(self) -> bool:
        """Take the arm for one goal; False when a goal runs already (then refuse the new one)."""
        return self._busy.acquire(blocking=False)

    def release(self) -> None:
        """Give the arm back after `run` (the reservation of `try_reserve`)."""
        self._busy.release()

    def execute(self, goal: ArmGoal, on_phase: Optional[PhaseHook] = None,
                should_stop: Optional[Callable[[], bool]] = None) -> ArmResult:
        """Reserve the arm and run `goal`; a busy arm returns `busy` at once."""
        if not self.try_reserve():
            return ArmResult(False, REASON_BUSY, self.world.where(goal.object_name) or '')
        try:
            return self.run(goal, on_phase, should_stop)
        finally:
            self.release()

    def run(self, goal: ArmGoal, on_phase: Optional[PhaseHook] = None,
            should_stop: Optional[Callable[[], bool]] = None) -> ArmResult:
        """Run `goal` on a reserved arm; a failure of the world is a result, never raised."""
        started = time.monotonic()
        self.goals += 1
        if should_stop is not None and should_stop():
            return ArmResult(False, REASON_CANCELLED, self._where(goal.object_name))
        hooks = {k: v for k, v in (('on_phase', on_phase), ('should_stop', should_stop))
                 if v is not None}   # a world without phases still takes a plain call
        try:
            outcome = self.world.pick_and_place(goal.object_name, goal.receptacle, **hooks)
            success, reason = bool(outcome.success), str(outcome.reason)
            sim_time = float(outcome.sim_time)
        except Exception as exc:  # noqa: BLE001 - a world bug is reported as the goal's end
            success, reason, sim_time = False, f'error: {exc}', 0.0
        return ArmResult(success, reason, self._where(goal.object_name), sim_time,
                         time.monotonic() - started)

    def _where(self, object_name: str) -> str:
        try:
            return self.world.where(object_name) or ''
        except Exception:  # noqa: BLE001 - an unknown object rests nowhere we know of
            return ''


class SceneMirror:
    """What the executor knows of a world it does not own (`arm:=external`).

    Kept from /scene as published by the world's owner, and from each goal's
    `final_location`; it answers the same questions as a `World` for the sequencer and the
    action journal (a pose here is only the receptacle an object rests in).
    """

    def __init__(self) -> None:
        self.object_names: list = []
        self.receptacle_names: list = []
        self._where: dict = {}
        self.ready = threading.Event()

    def update(self, objects, receptacles, locations) -> None:
        """Take a /scene: the names, and object -> receptacle for those resting in one."""
        self.object_names, self.receptacle_names = list(objects), list(receptacles)
        self._where = {name: locations.get(name) or None for name in self.object_names}
        self.ready.set()

    def moved(self, object_name: str, final_location: str) -> None:
        """Record where a goal left an object."""
        if object_name in self._where:
            self._where[object_name] = final_location or None

    def where(self, object_name: str) -> Optional[str]:
        """Return the receptacle `object_name` rests in, or None."""
        return self._where.get(object_name)

    def placements(self) -> dict:
        """Return object -> receptacle (None where in none)."""
        return dict(self._where)

    def export_poses(self) -> dict:
        """Return every object's pose as far as known here: {'receptacle': name or None}."""
        return {name: {'receptacle': where} for name, where in self._where.items()}

    def import_poses(self, poses) -> None:
        """Restore nothing: the world's owner says where things are on /scene."""

    def snapshot(self, path: str, view: str = 'front') -> str:
        """Refuse: the executor cannot photograph a world it does not own."""
        raise RuntimeError('no snapshot with arm:=external (the world is not in this process)')

    def close(self) -> None:
        """Release nothing."""
