"""Headless pictures of a scene: TinyRenderer images with name labels drawn by PIL, and GIFs."""

from __future__ import annotations

import math
import os
from typing import List, Sequence, Tuple

import numpy as np
from PIL import Image, ImageDraw, ImageFont
import pybullet as pb

from sim_bridge.scene_builder import Scene

VIEWS = {
    # eye, target, up
    'front': ((1.45, 0.0, 1.05), (0.15, 0.0, 0.0), (0.0, 0.0, 1.0)),
    'top': ((0.0, 0.0, 2.1), (0.0, 0.0, 0.0), (1.0, 0.0, 0.0)),
}


def _camera(view: str, width: int, height: int):
    if view not in VIEWS:
        raise ValueError(f'unknown view {view!r}; expected one of {sorted(VIEWS)}')
    eye, target, up = VIEWS[view]
    fov = 50.0 if view == 'front' else 52.0
    v = pb.computeViewMatrix(eye, target, up)
    p = pb.computeProjectionMatrixFOV(fov, width / height, 0.05, 6.0)
    return v, p


def render(scene: Scene, view: str = 'front', width: int = 800, height: int = 600,
           labels: bool = True) -> np.ndarray:
    """Return an RGB image (H, W, 3) of the scene, optionally with name labels."""
    v, p = _camera(view, width, height)
    img = pb.getCameraImage(width, height, v, p, renderer=pb.ER_TINY_RENDERER,
                            lightDirection=(0.4, -0.3, 1.0), shadow=0,
                            physicsClientId=scene.client)
    rgb = np.reshape(np.asarray(img[2], dtype=np.uint8), (height, width, 4))[:, :, :3]
    if not labels:
        return rgb
    return np.asarray(_draw_labels(scene, Image.fromarray(rgb), v, p))


def _project(point: Sequence[float], v, p, width: int, height: int) -> Tuple[float, float]:
    view = np.array(v).reshape(4, 4).T
    proj = np.array(p).reshape(4, 4).T
    clip = proj @ view @ np.array([point[0], point[1], point[2], 1.0])
    ndc = clip[:3] / clip[3]
    return (ndc[0] + 1) / 2 * width, (1 - ndc[1]) / 2 * height


def _font(size: int):
    for name in ('DejaVuSans.ttf', '/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf'):
        try:
            return ImageFont.truetype(name, size)
        except OSError:
            continue
    return ImageFont.load_default()


def _draw_labels(scene: Scene, image: Image.Image, v, p) -> Image.Image:
    draw = ImageDraw.Draw(image)
    w, h = image.size
    font = _font(max(10, h // 48))
    rec_font = _font(max(11, h // 40))
    taken: List[Tuple[float, float, float, float]] = []
    for rec in scene.spec.receptacles:
        c, s = math.cos(rec.yaw), math.sin(rec.yaw)
        # Label the receptacle at its edge nearest the robot, so objects inside stay visible.
        lx = -rec.inner[0] / 2 - 0.03
        point = (rec.position[0] + c * lx, rec.position[1] + s * lx, rec.floor + rec.wall)
        x, y = _project(point, v, p, w, h)
        _label(draw, x, y, rec.name.upper(), rec.colour, rec_font, taken)
    for name in scene.object_names:
        lo, hi = pb.getAABB(scene.bodies[name], physicsClientId=scene.client)
        point = ((lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, hi[2] + 0.01)
        x, y = _project(point, v, p, w, h)
        if not (0 <= x < w and 0 <= y < h):
            continue
        draw.ellipse((x - 3, y - 3, x + 3, y + 3), fill=(0, 0, 0))
        _label(draw, x, y - 4, name, scene.objects[name].colour, font, taken)
    return image


def _label(draw: ImageDraw.ImageDraw, x: float, y: float, text: str, colour, font,
           taken: List[Tuple[float, float, float, float]]) -> None:
    """Draw text in a box of the object's colour, nudged up until it overlaps no other label."""
    left, top, right, bottom = draw.textbbox((0, 0), text, font=font)
    tw, th = right - left + 6, bottom - top + 4
    bx, by = x - tw / 2, y - th
    for _ in range(12):
        box = (bx, by, bx + tw, by + th)
        if not any(box[0] < t[2] and t[0] < box[2] and box[1] < t[3] and t[1] < box[3]
                   for t in taken):
            break
        by -= th + 1
    taken.append((bx, by, bx + tw, by + th))
    fill = tuple(int(255 * c) for c in colour[:3])
    dark = sum(colour[:3]) / 3 < 0.55
    draw.rectangle((bx, by, bx + tw, by + th), fill=fill, outline=(0, 0, 0))
    draw.text((bx + 3 - left, by + 2 - top), text, font=font,
              fill=(255, 255, 255) if dark else (0, 0, 0))


def save_snapshot(scene: Scene, path: str, view: str = 'front', width: int = 800,
                  height: int = 600) -> str:
    """Write a labelled PNG of the scene and return its path."""
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    Image.fromarray(render(scene, view, width, height)).save(path)
    return path


def save_gif(frames: Sequence[np.ndarray], path: str, fps: int = 10) -> str:
    """Write frames as an animated GIF (at least one frame) and return its path."""
    if not frames:
        raise ValueError('no frames recorded: call start_recording() before the run')
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    images = [Image.fromarray(f) for f in frames]
    images[0].save(path, save_all=True, append_images=images[1:], duration=int(1000 / fps),
                   loop=0)
    return path


class Recorder:
    """Keep a small unlabelled frame of the scene every `every` physics steps (for a GIF)."""

    def __init__(self, scene: Scene, view: str, every: int):
        self.scene = scene
        self.view = view
        self.every = every
        self.frames: List[np.ndarray] = []

    def __call__(self, step_count: int) -> None:
        """Take a frame if `step_count` is one of every `every` steps."""
        if step_count % self.every == 0:
            self.frames.append(render(self.scene, self.view, 320, 240, labels=False))
