"""Receding-horizon goal for the footstep search: a point a set distance down the cost-to-go descent.

Every cycle replans, so the footstep search only needs to reach a few metres ahead; asking it for a subgoal
far outside its window would make it spend the whole budget every cycle. The local goal is where steepest
descent over the cost-to-go grid, started at the robot, has walked ``horizon_m``.

Two cases would make the local goal unreachable and the search spend its whole budget finding that out (it
explores the whole window): a start inside the grid's clearance band along a wall (no value there: the
descent starts from the nearest cell with a value instead, within ``snap_m``), and a descent that runs
through a few sensed cells into the unsensed frontier, where no foot fits (with ``clear_radius_m`` the walk
stops before the first point with an unknown cell within that radius: a foot placed around it needs known
terrain).
"""

from __future__ import annotations

import math

import numpy as np

from bipedsim.planning.heuristic import HeuristicGrid
from bipedsim.sensing.heightmap import SURFACE, UNKNOWN
from bipedsim.sensing.tiled_heightmap import AnyHeightMap

_NEIGHBOURS = [(dx, dy) for dx in (-1, 0, 1) for dy in (-1, 0, 1) if dx or dy]


def descend(grid: HeuristicGrid, start_xy: tuple[float, float], horizon_m: float,
            known: AnyHeightMap | None = None, *, snap_m: float = 0.0,
            clear_radius_m: float = 0.0) -> tuple[float, float] | None:
    """Follow the steepest descent of ``grid`` from ``start_xy`` for ``horizon_m`` metres of path.

    With ``known``, the walk also stops before the first point whose map cell is not SURFACE: footholds can
    only be planned on sensed terrain, so a goal beyond the sensed frontier could never be reached; with
    ``clear_radius_m`` > 0 also before the first point with an UNKNOWN cell of ``known`` within that radius.

    Args:
        snap_m: a start cell without a value (e.g. inside the clearance band along a wall) starts the descent
            at the nearest cell with a value within this distance [m] (0: no snapping).

    Returns:
        the (x, y) reached [m], or None when the start cell is outside the grid or cannot reach the goal.
    """
    v = grid.values_m
    c = grid.cell_size_m
    ny, nx = v.shape
    ix = int(math.floor((start_xy[0] - grid.origin_xy[0]) / c))
    iy = int(math.floor((start_xy[1] - grid.origin_xy[1]) / c))
    if not (0 <= ix < nx and 0 <= iy < ny):
        return None
    if not np.isfinite(v[iy, ix]):
        snapped = _nearest_finite(v, ix, iy, int(math.floor(snap_m / c)))
        if snapped is None:
            return None
        ix, iy = snapped
    disc = _disc_offsets(clear_radius_m, known.cell_size_m) if known is not None and clear_radius_m > 0 else None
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
            if not known.in_bounds(kx, ky)[0] or known.cells_at(kx, ky)[1][0] != SURFACE:
                break
            if disc is not None and _unknown_near(known, int(kx[0]), int(ky[0]), disc):
                break
        ix, iy = ix + step[0], iy + step[1]
        walked += c * (math.sqrt(2.0) if step[0] and step[1] else 1.0)
    return (grid.origin_xy[0] + (ix + 0.5) * c, grid.origin_xy[1] + (iy + 0.5) * c)


def _nearest_finite(v: np.ndarray, ix: int, iy: int, radius: int) -> tuple[int, int] | None:
    """The cell with a finite value nearest to ``(ix, iy)`` within ``radius`` cells (ties: the lower value)."""
    if radius <= 0:
        return None
    ny, nx = v.shape
    x0, x1, y0, y1 = max(0, ix - radius), min(nx, ix + radius + 1), max(0, iy - radius), min(ny, iy + radius + 1)
    win = v[y0:y1, x0:x1]
    jy, jx = np.nonzero(np.isfinite(win))
    if len(jx) == 0:
        return None
    d2 = (jx + x0 - ix) ** 2 + (jy + y0 - iy) ** 2
    ok = d2 <= radius * radius
    if not ok.any():
        return None
    order = np.lexsort((win[jy[ok], jx[ok]], d2[ok]))
    m = order[0]
    return int(jx[ok][m] + x0), int(jy[ok][m] + y0)


def _disc_offsets(radius_m: float, cell_m: float) -> np.ndarray:
    """(n, 2) int offsets ``(dx, dy)`` of the map cells within ``radius_m`` of a cell's centre."""
    r = int(math.ceil(radius_m / cell_m))
    dx, dy = np.meshgrid(np.arange(-r, r + 1), np.arange(-r, r + 1))
    keep = (dx * dx + dy * dy) * cell_m * cell_m <= radius_m * radius_m
    return np.stack([dx[keep], dy[keep]], axis=1)


def _unknown_near(known: AnyHeightMap, kx: int, ky: int, disc: np.ndarray) -> bool:
    """Whether a cell of ``known`` within the ``disc`` offsets of ``(kx, ky)`` is UNKNOWN (off the map counts)."""
    ny, nx = known.shape
    xs, ys = kx + disc[:, 0], ky + disc[:, 1]
    inside = (xs >= 0) & (xs < nx) & (ys >= 0) & (ys < ny)
    if not inside.all():
        return True
    return bool((known.cells_at(xs, ys)[1] == UNKNOWN).any())


def unknown_near(known: AnyHeightMap, xy: tuple[float, float], radius_m: float) -> bool:
    """Whether ``known`` has an UNKNOWN cell (or its edge) within ``radius_m`` of ``xy``: no foot fits there yet."""
    kx, ky = known.cell_index(np.array([[xy[0], xy[1]]]))
    if not known.in_bounds(kx, ky)[0]:
        return True
    return _unknown_near(known, int(kx[0]), int(ky[0]), _disc_offsets(radius_m, known.cell_size_m))
