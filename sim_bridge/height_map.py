"""A receptacle and its surroundings rasterised into a height map in the receptacle's frame.

The grasp search turns the hand until it clears what the map holds; the slot search fits an
object's outline, the fingers and the palm into it.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy import ndimage

from sim_bridge import shapes
from sim_bridge.placement import to_local, world_cloud
from sim_bridge.scene_builder import Scene
from sim_bridge.spec import ReceptacleSpec

CELL = 0.005                 # height-map cell
MAP_BORDER = 0.13            # the map reaches this far beyond the inner walls (palm overhang)


@dataclass
class HeightMap:
    """Top heights, clearances and the inner floor of a receptacle's cells.

    `heights` is the top of whatever occupies each cell (table, floor, walls, objects);
    `clearance` the distance to the nearest wall or object, so that an outline fits wherever all
    its cells have enough clearance; `inner` marks the cells of the floor between the walls;
    `origin` is the receptacle-frame corner of cell (0, 0).
    """

    heights: np.ndarray
    clearance: np.ndarray
    origin: np.ndarray
    inner: np.ndarray

    def cells(self, local: np.ndarray) -> np.ndarray:
        """Return the (unclipped) cell indices of receptacle-frame points."""
        return np.floor((local - self.origin) / CELL).astype(int)

    def clipped(self, local: np.ndarray) -> np.ndarray:
        """Return the cell indices of receptacle-frame points, clipped into the map."""
        return np.clip(self.cells(local), 0, np.array(self.heights.shape) - 1)


def height_map(scene: Scene, rec: ReceptacleSpec, moving: str) -> HeightMap:
    """Rasterise the receptacle and every object but `moving` in the receptacle's frame."""
    half = np.array(rec.inner) / 2
    origin = -half - MAP_BORDER
    n = np.ceil(2 * (half + MAP_BORDER) / CELL).astype(int)
    centres = [origin[i] + (np.arange(n[i]) + 0.5) * CELL for i in (0, 1)]
    lx, ly = np.meshgrid(centres[0], centres[1], indexing='ij')
    floor = shapes.floor_top(rec)
    rim = shapes.WALL_THICKNESS
    heights = np.zeros(n)
    heights[(np.abs(lx) <= half[0] + rim) & (np.abs(ly) <= half[1] + rim)] = floor + rec.wall
    inner = (np.abs(lx) < half[0]) & (np.abs(ly) < half[1])
    heights[inner] = floor
    blocked = ~inner
    for other in scene.object_names:
        if other == moving:
            continue
        pts = world_cloud(scene, other)
        local = to_local(rec, pts[:, :2])
        idx = np.floor((local - origin) / CELL).astype(int)
        keep = (idx[:, 0] >= 0) & (idx[:, 0] < n[0]) & (idx[:, 1] >= 0) & (idx[:, 1] < n[1])
        if not keep.any():
            continue
        idx, z = idx[keep], pts[keep, 2]
        np.maximum.at(heights, (idx[:, 0], idx[:, 1]), z)
        blocked[idx[:, 0], idx[:, 1]] = True
    clearance = ndimage.distance_transform_edt(~blocked) * CELL
    return HeightMap(heights, clearance, origin, inner)
