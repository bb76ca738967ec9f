"""The ground-truth height map of a world: what a vertical ray through every cell centre hits.

Two methods give the same map (cells on a footprint's edge aside, see :mod:`bipedsim.sensing.geometry_truth`):
``geometry`` (the default) rasterises the scene's world model, ``raycast`` (the reference) casts one PyBullet
ray straight down through every cell centre.
"""

from __future__ import annotations

from typing import Literal

import numpy as np

from bipedsim.errors import OptionsError
from bipedsim.sensing.geometry_truth import (
    DEFAULT_CELL_SIZE_M,
    CellBox,
    geometric_heightmap,
    ray_range_m,
    truth_frame,
    world_frame,
)
from bipedsim.sensing.heightmap import SURFACE, HeightMap
from bipedsim.sensing.rays import cast_rays
from bipedsim.world.scene import BuildingScene

__all__ = ["DEFAULT_CELL_SIZE_M", "TruthMethod", "ground_truth_heightmap"]

TruthMethod = Literal["geometry", "raycast"]


def ground_truth_heightmap(scene: BuildingScene, cell_size_m: float = DEFAULT_CELL_SIZE_M,
                           num_threads: int = 0, method: TruthMethod = "geometry",
                           box: CellBox | None = None) -> HeightMap:
    """The height map of what lies in ``scene`` now; every cell something lies under becomes SURFACE.

    Cells with nothing below (outside the floor) get height 0 and stay UNKNOWN. Heights are never below the
    floor except in pits (their bottoms are negative). Obstacles that events added, moved or removed count
    where they stand now.

    Args:
        scene: the PyBullet scene of a world.
        cell_size_m: cell size [m].
        num_threads: PyBullet's ray threads (``raycast``; 0: every core).
        method: ``geometry`` (rasterise the world model) or ``raycast`` (the reference).
        box: half-open cell box ``(ix0, iy0, ix1, iy1)`` of the whole world's map to build; None: all of it.
    """
    if method == "geometry":
        return geometric_heightmap(scene.world, cell_size_m, box, scene.standing_obstacles())
    if method != "raycast":
        raise OptionsError(f"ground-truth method must be 'geometry' or 'raycast', got {method!r}")
    world = scene.world
    frame = truth_frame(world, cell_size_m, box)
    hm = HeightMap(frame, np.zeros(frame.shape, np.float32), np.zeros(frame.shape, np.uint8))
    xs, ys = world_frame(world, cell_size_m).cell_centers()  # as the whole map computes them
    ix0, iy0 = round(frame.origin_xy[0] / cell_size_m), round(frame.origin_xy[1] / cell_size_m)
    xs, ys = xs[ix0:ix0 + frame.nx], ys[iy0:iy0 + frame.ny]
    gx, gy = np.meshgrid(xs, ys)
    bottom, top = ray_range_m(world)
    floor_z = -world.max_pit_depth_m if world.pits else 0.0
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
