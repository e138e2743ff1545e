"""The simulated tidying table: a Franka Panda that picks and places objects with its gripper.

`World` is a facade over the parts that do the work: `scene_builder` (bodies from a SceneSpec),
`kinematics` and `paths` (IK and arm paths), `motion` and `gripper` (joint control and
stepping), `placement` (where objects lie), `grasping`, `slots` and `skill` (the pick-and-place
sequence and its success check) and `render` (pictures).

Everything goes through explicit PyBullet client ids: one client for the world (DIRECT unless a
GUI is asked for) and a second DIRECT client holding only the robot, used to solve and check
inverse kinematics without disturbing the world.
"""

from __future__ import annotations

from typing import Any, Callable, Dict, List, Mapping, Optional, Sequence

import pybullet as pb

from sim_bridge import placement
from sim_bridge.gripper import Gripper
from sim_bridge.kinematics import Kinematics
from sim_bridge.motion import Motion
from sim_bridge.panda import DT
from sim_bridge.paths import Paths
from sim_bridge.render import Recorder, save_gif, save_snapshot
from sim_bridge.scene_builder import build_scene
from sim_bridge.skill import PHASES, REASONS, PickAndPlace, SkillResult
from sim_bridge.slots import SlotSearch
from sim_bridge.spec import ObjectSpec, ReceptacleSpec, SceneSpec, load_scene, scene_from_names

__all__ = ['PHASES', 'REASONS', 'SkillResult', 'World']


class World:
    """A table with a Panda, objects and receptacles, and the pick-and-place skill."""

    def __init__(self, spec: SceneSpec, seed: int = 0, gui: bool = False):
        spec.validate()
        self.spec = spec
        self.seed = seed
        self._recorder: Optional[Recorder] = None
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
        self._scene = scene = build_scene(self.client, self.spec)
        self.plane, self.table, self.robot = scene.plane, scene.table, scene.robot
        self.receptacles: Dict[str, ReceptacleSpec] = scene.receptacles
        self.objects: Dict[str, ObjectSpec] = scene.objects
        self.object_names: List[str] = scene.object_names
        self.receptacle_names: List[str] = scene.receptacle_names
        self.kinematics = Kinematics(self._ik_client)
        self.paths = Paths(self.kinematics)
        self.motion = Motion(scene)
        self._skill = PickAndPlace(scene, self.kinematics, self.paths, self.motion,
                                   Gripper(self.motion), SlotSearch(scene, self.kinematics))
        self.motion.run(0.4, 'settle')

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

    @property
    def sim_time(self) -> float:
        """Return the simulated seconds since the world was built."""
        return self.motion.sim_time

    def body_id(self, object_name: str) -> int:
        """Return the PyBullet body id of an object (for tests and renderers)."""
        return self._scene.bodies[object_name]

    def add_step_hook(self, hook: Callable[['World', str], None]) -> None:
        """Call `hook(world, phase)` after every physics step (for tests and recording)."""
        self.motion.hooks.append(lambda phase: hook(self, phase))

    def where(self, object_name: str) -> Optional[str]:
        """Return the receptacle the object lies in now, or None (see `placement.where`)."""
        return placement.where(self._scene, object_name)

    def placements(self) -> Dict[str, Optional[str]]:
        """Return where every object lies now (None: not in any receptacle)."""
        return {name: self.where(name) for name in self.object_names}

    def export_poses(self) -> Dict[str, Dict[str, List[float]]]:
        """Return every object's base pose: {'position': [x, y, z], 'orientation': [x, y, z, w]}.

        Plain lists of floats, so the result can be stored as JSON and given to `import_poses`.
        """
        poses = {}
        for name in self.object_names:
            pos, orn = pb.getBasePositionAndOrientation(self._scene.bodies[name],
                                                        physicsClientId=self.client)
            poses[name] = {'position': [float(v) for v in pos],
                           'orientation': [float(v) for v in orn]}
        return poses

    def import_poses(self, poses: Mapping[str, Mapping[str, Any]]) -> None:
        """Put objects at the poses `export_poses` gave (at rest), then let the world settle.

        Objects not named keep their pose. An unknown object or a malformed pose raises
        ValueError before anything moves.
        """
        checked = {}
        for name, pose in poses.items():
            if name not in self._scene.bodies:
                raise ValueError(f'no object {name!r} in this world (objects: '
                                 f'{", ".join(self.object_names)})')
            try:
                pos = [float(v) for v in pose['position']]
                orn = [float(v) for v in pose['orientation']]
            except (KeyError, TypeError, ValueError) as exc:
                raise ValueError(f'pose of {name!r} is not position + orientation: '
                                 f'{pose!r}') from exc
            if len(pos) != 3 or len(orn) != 4:
                raise ValueError(f'pose of {name!r} needs 3 + 4 numbers: {pose!r}')
            checked[name] = (pos, orn)
        for name, (pos, orn) in checked.items():
            body = self._scene.bodies[name]
            pb.resetBasePositionAndOrientation(body, pos, orn, physicsClientId=self.client)
            pb.resetBaseVelocity(body, [0, 0, 0], [0, 0, 0], physicsClientId=self.client)
        if checked:
            self.motion.run(0.2, 'settle')

    def is_at_rest(self, object_name: str, lin: float = 0.01, ang: float = 0.15) -> bool:
        """Return True when the object is (momentarily) still."""
        return placement.is_at_rest(self._scene, object_name, lin, ang)

    def settle_and_check(self, object_name: str, receptacle: str, max_s: float = 1.5) -> bool:
        """Step until the object rests (bounded), then return whether it lies in `receptacle`."""
        return self._skill.settle_and_check(object_name, receptacle, max_s)

    # --- the skill ---------------------------------------------------------------------------

    def pick_and_place(self, object_name: str, receptacle: str,
                       on_phase: Optional[Callable[[str], None]] = None,
                       should_stop: Optional[Callable[[], bool]] = None) -> SkillResult:
        """Pick the object with the gripper and put it into the receptacle.

        Returns a `SkillResult`; failures carry one of `REASONS` and are never raised.
        `on_phase` hears each of `PHASES` start; `should_stop` is asked at every phase
        boundary (a stop lets go, retreats and ends with `cancelled`).
        """
        return self._skill(object_name, receptacle, on_phase, should_stop)

    def park(self) -> None:
        """Move the arm over the back of its base, out of the pictures' way (physically)."""
        self.motion.park()

    # --- pictures ----------------------------------------------------------------------------

    def snapshot(self, path: str, view: str = 'front') -> str:
        """Write a labelled PNG of the scene ('front' or 'top' view); return the path.

        The arm is parked over the back of its base first, so that it hides no receptacle.
        """
        self.park()
        return save_snapshot(self._scene, path, view)

    def start_recording(self, view: str = 'front', every_s: float = 0.1) -> None:
        """Keep a small frame every `every_s` of sim time for an animated GIF."""
        self._recorder = Recorder(self._scene, view, max(1, int(every_s / DT)))
        self.motion.recorder = self._recorder

    def save_gif(self, path: str, fps: int = 10) -> str:
        """Write the recorded frames as an animated GIF and stop recording; return the path."""
        self.motion.recorder = None
        frames = self._recorder.frames if self._recorder is not None else []
        return save_gif(frames, path, fps)
