"""An in-memory stand-in for `sim_bridge.World`, for fast node and graph tests (`sim:=fake`).

Same methods as the PyBullet world (docs/INTERFACES.md), no physics: a step takes
`step_time` seconds and succeeds unless the names are unknown, the receptacle holds its
`capacity` already (`receptacle_full`), or the object is listed in `fail_once` (it then fails
with `grasp_failed` the first time it is picked). It reports a reduced set of phases
(`FAKE_PHASES`) and honours a stop between them. An object's pose (`export_poses`,
`import_poses`) is only the receptacle it rests in.
"""

from __future__ import annotations

from dataclasses import dataclass
import time
from typing import Any, Callable, Dict, Iterable, List, Mapping, Optional, Sequence

FAKE_PHASES = ('approach', 'grasp', 'carry', 'place')


@dataclass
class FakeSkillResult:
    """Mirror of `sim_bridge.SkillResult`."""

    success: bool
    reason: str
    sim_time: float
    wall_time: float


class FakeWorld:
    """Objects and receptacles as names; pick_and_place moves a name."""

    def __init__(self, objects: Sequence[str], receptacles: Sequence[str],
                 step_time: float = 0.0, fail_once: Iterable[str] = (),
                 locations: Optional[Dict[str, str]] = None,
                 capacity: Optional[Mapping[str, int]] = None) -> None:
        self.object_names: List[str] = list(objects)
        self.receptacle_names: List[str] = list(receptacles)
        self.step_time = step_time
        self._where: Dict[str, Optional[str]] = {name: None for name in self.object_names}
        self._where.update(locations or {})
        self._fail_once = set(fail_once)
        self.capacity = {name: int(n) for name, n in (capacity or {}).items() if n}
        self.calls: List[tuple] = []

    def pick_and_place(self, object_name: str, receptacle: str,
                       on_phase: Optional[Callable[[str], None]] = None,
                       should_stop: Optional[Callable[[], bool]] = None) -> FakeSkillResult:
        """Move `object_name` into `receptacle` after `step_time` seconds."""
        started = time.monotonic()
        self.calls.append((object_name, receptacle))
        if object_name not in self._where:
            return FakeSkillResult(False, 'unknown_object', 0.0, 0.0)
        if receptacle not in self.receptacle_names:
            return FakeSkillResult(False, 'unknown_receptacle', 0.0, 0.0)
        if self._where[object_name] == receptacle:
            return FakeSkillResult(True, 'already_there', 0.0, 0.0)
        inside = sum(1 for o, r in self._where.items() if r == receptacle and o != object_name)
        if receptacle in self.capacity and inside >= self.capacity[receptacle]:
            return FakeSkillResult(False, 'receptacle_full', 0.0, time.monotonic() - started)
        for phase in FAKE_PHASES:
            if should_stop is not None and should_stop():
                return FakeSkillResult(False, 'cancelled', 0.0, time.monotonic() - started)
            if on_phase is not None:
                on_phase(phase)
            if self.step_time > 0:
                time.sleep(self.step_time / len(FAKE_PHASES))  # the simulated motion
        if object_name in self._fail_once:
            self._fail_once.discard(object_name)
            return FakeSkillResult(False, 'grasp_failed', self.step_time,
                                   time.monotonic() - started)
        self._where[object_name] = receptacle
        return FakeSkillResult(True, '', self.step_time, time.monotonic() - started)

    def where(self, object_name: str) -> Optional[str]:
        """Return the receptacle `object_name` rests in, or None."""
        return self._where.get(object_name)

    def placements(self) -> Dict[str, Optional[str]]:
        """Return object -> receptacle (None where on the table)."""
        return dict(self._where)

    def export_poses(self) -> Dict[str, Dict[str, Optional[str]]]:
        """Return every object's pose: here only {'receptacle': name or None}."""
        return {name: {'receptacle': where} for name, where in self._where.items()}

    def import_poses(self, poses: Mapping[str, Mapping[str, Any]]) -> None:
        """Put objects where `export_poses` said; unknown names or receptacles raise ValueError."""
        checked = {}
        for name, pose in poses.items():
            if name not in self._where:
                raise ValueError(f'no object {name!r} in this world')
            where = pose.get('receptacle') if isinstance(pose, Mapping) else pose
            if where is not None and where not in self.receptacle_names:
                raise ValueError(f'pose of {name!r} names no receptacle of this world: '
                                 f'{pose!r}')
            checked[name] = where
        self._where.update(checked)

    def snapshot(self, path: str, view: str = 'front') -> str:
        """Write a small PNG listing where every object is; return its path."""
        from PIL import Image, ImageDraw

        lines = [f'{view} view'] + [f'{o}: {r or "table"}' for o, r in self._where.items()]
        image = Image.new('RGB', (360, 16 * len(lines) + 8), 'white')
        draw = ImageDraw.Draw(image)
        for i, line in enumerate(lines):
            draw.text((6, 4 + 16 * i), line, fill='black')
        image.save(path)
        return path

    def close(self) -> None:
        """Release nothing: the world is in memory."""
