"""Receding-horizon goal for the footstep search: a point a set distance down the cost-to-go descent.

Every cycle replans, so the footstep search only needs to reach a few metres ahead; asking it for a subgoal
far outside its window would make it spend the whole budget every cycle. The local goal is where steepest
descent over the cost-to-go grid, started at the robot, has walked ``horizon_m``.
"""

from __future__ import annotations

import math

import numpy as np

from bipedsim.planning.heuristic import HeuristicGrid
from bipedsim.sensing.heightmap import SURFACE, HeightMap

_NEIGHBOURS = [(dx, dy) for dx in (-1, 0, 1) for dy in (-1, 0, 1) if dx or dy]


def descend(grid: HeuristicGrid, start_xy: tuple[float, float], horizon_m: float,
            known: HeightMap | None = None) -> tuple[float, float] | None:
    """Follow the steepest descent of ``grid`` from ``start_xy`` for ``horizon_m`` metres of path.

    With ``known``, the walk also stops before the first point whose map cell is not SURFACE: footholds can
    only be planned on sensed terrain, so a goal beyond the sensed frontier could never be reached.

    Returns:
        the (x, y) reached [m], or None when the start cell is outside the grid or cannot reach the goal.
    """
    v = grid.values_m
    c = grid.cell_size_m
    ny, nx = v.shape
    ix = int(math.floor((start_xy[0] - grid.origin_xy[0]) / c))
    iy = int(math.floor((start_xy[1] - grid.origin_xy[1]) / c))
    if not (0 <= ix < nx and 0 <= iy < ny) or not np.isfinite(v[iy, ix]):
        return None
    walked = 0.0
    while walked < horizon_m:
        best, step = v[iy, ix], None
        for dx, dy in _NEIGHBOURS:
            jx, jy = ix + dx, iy + dy
            if 0 <= jx < nx and 0 <= jy < ny and v[jy, jx] < best:
                best, step = v[jy, jx], (dx, dy)
        if step is None:
            break
        if known is not None:
            px = grid.origin_xy[0] + (ix + step[0] + 0.5) * c
            py = grid.origin_xy[1] + (iy + step[1] + 0.5) * c
            kx, ky = known.cell_index(np.array([[px, py]]))
            if not known.in_bounds(kx, ky)[0] or known.state[ky[0], kx[0]] != SURFACE:
                break
        ix, iy = ix + step[0], iy + step[1]
        walked += c * (math.sqrt(2.0) if step[0] and step[1] else 1.0)
    return (grid.origin_xy[0] + (ix + 0.5) * c, grid.origin_xy[1] + (iy + 0.5) * c)
