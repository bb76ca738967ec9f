"""The ground-truth height map of a whole world, from vertical raycasts at every cell centre."""

from __future__ import annotations

import numpy as np

from bipedsim.sensing.heightmap import SURFACE, HeightMap
from bipedsim.sensing.rays import cast_rays
from bipedsim.world.scene import BuildingScene

DEFAULT_CELL_SIZE_M = 0.02


def ground_truth_heightmap(scene: BuildingScene, cell_size_m: float = DEFAULT_CELL_SIZE_M,
                           num_threads: int = 0) -> HeightMap:
    """Cast one ray straight down through every cell centre; every cell becomes SURFACE.

    Cells whose ray misses (nothing below, outside the floor) get height 0 and stay UNKNOWN. Heights are
    never below the floor except in pits (their bottoms are negative).
    """
    world = scene.world
    hm = HeightMap.empty(world.size_xy, cell_size_m)
    xs, ys = hm.frame.cell_centers()
    gx, gy = np.meshgrid(xs, ys)
    top = world.max_height_m + 1.0
    floor_z = -world.max_pit_depth_m if world.pits else 0.0
    bottom = floor_z - 0.05
    n = gx.size
    a = np.empty((n, 3))
    a[:, 0], a[:, 1], a[:, 2] = gx.ravel(), gy.ravel(), top
    b = a.copy()
    b[:, 2] = bottom
    hits = cast_rays(scene.client, a, b, num_threads)
    z = np.where(hits.hit, hits.position[:, 2], 0.0)
    hm.heights_m[:] = np.maximum(z, floor_z).reshape(hm.shape).astype(np.float32)
    hm.state[:] = np.where(hits.hit, SURFACE, 0).reshape(hm.shape).astype(np.uint8)
    hm.version = 1
    hm.changed_box = (0, 0, hm.shape[1], hm.shape[0])
    return hm
