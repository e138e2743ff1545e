"""Samples of a stepping world taken in its own thread, handed to readers in other threads.

`WorldTap` hangs on a world's step hook: every physics step it checks the wall clock and, at
most `state_rate` times a second, takes a `WorldSample` (joints, links, objects); at most
`camera_rate` times a second it renders a `CameraImage` (rendering is far dearer than reading
poses, so it never runs at the state rate, and never takes more than `camera_budget` of the
stepping thread's wall clock: after a render of d seconds the next waits at least
d / camera_budget, so a slow machine gets a slower camera, not a slower arm). `refresh()`
takes both at once where the world owner knows nothing steps (after a goal, at start).
Readers (ROS timers) call `latest()` from any thread: the samples are frozen and swapped under
a lock, so no reader touches PyBullet.
"""

from __future__ import annotations

from dataclasses import dataclass
import threading
import time
from typing import Callable, Dict, Optional

from sim_bridge.world_view import CameraImage, WorldSample, WorldView


@dataclass(frozen=True)
class Camera:
    """What `WorldTap` renders: size in pixels, vertical field of view in degrees, the view."""

    width: int = 320
    height: int = 240
    fov: float = 50.0
    view: str = 'front'


@dataclass(frozen=True)
class Latest:
    """The newest sample and image, and counters that change whenever either does."""

    sample: Optional[WorldSample]
    image: Optional[CameraImage]
    placements: Dict[str, Optional[str]]
    sample_count: int
    image_count: int


class WorldTap:
    """Throttled samples of one world, taken in the thread that steps it."""

    def __init__(self, world, state_rate: float = 25.0, camera_rate: float = 0.0,
                 camera: Camera = Camera(), clock: Callable[[], float] = time.monotonic,
                 camera_budget: float = 0.1) -> None:
        if state_rate < 0 or camera_rate < 0:
            raise ValueError(f'rates must be >= 0 (state {state_rate}, camera {camera_rate})')
        if not 0.0 < camera_budget <= 1.0:
            raise ValueError(f'camera_budget {camera_budget}: need a share in (0, 1]')
        self._camera_budget = camera_budget
        self.view = WorldView(world)
        self.camera = camera
        self._state_period = 1.0 / state_rate if state_rate > 0 else None
        self._camera_period = 1.0 / camera_rate if camera_rate > 0 else None
        self._clock = clock
        self._lock = threading.Lock()
        self._next_state = self._next_image = float('-inf')
        self._latest = Latest(None, None, {}, 0, 0)
        world.add_step_hook(self._on_step)

    def latest(self) -> Latest:
        """Return the newest sample, image and placements (safe from any thread)."""
        with self._lock:
            return self._latest

    def refresh(self) -> Latest:
        """Sample (and render, if the camera is on) now; call where nothing steps the world."""
        now = self._clock()
        if self._camera_period is not None:
            self._take_image(now)
        # The placements change with the sample's count, so a reader that drew one sample
        # never misses the placements that came to rest with it.
        self._take_sample(now, self.view.world.placements())
        return self.latest()

    def _on_step(self, _world, _phase: str) -> None:
        """Take a sample or an image when its period has passed (wall clock)."""
        now = self._clock()
        if self._state_period is not None and now >= self._next_state:
            self._take_sample(now)
        if self._camera_period is not None and now >= self._next_image:
            self._take_image(now)

    def _take_sample(self, now: float, placements: Optional[Dict[str, Optional[str]]] = None
                     ) -> None:
        sample = self.view.sample()
        if self._state_period is not None:
            self._next_state = now + self._state_period
        with self._lock:
            old = self._latest
            self._latest = Latest(sample, old.image,
                                  old.placements if placements is None else placements,
                                  old.sample_count + 1, old.image_count)

    def _take_image(self, now: float) -> None:
        cam = self.camera
        image = self.view.render(cam.width, cam.height, cam.fov, cam.view)
        spent = max(0.0, self._clock() - now)
        self._next_image = now + max(self._camera_period, spent / self._camera_budget)
        with self._lock:
            old = self._latest
            self._latest = Latest(old.sample, image, old.placements, old.sample_count,
                                  old.image_count + 1)
