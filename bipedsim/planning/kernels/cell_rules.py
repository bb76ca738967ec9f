"""Compiled kernels of the cost-to-go terrain rules: fine-cell rules, square opening, clearance, coarsening.

The rules themselves are documented in :mod:`bipedsim.planning.costtogo.classes`. All kernels are
numba-compiled with ``cache=True`` and take plain arrays (grid corners and cell edges as floats), so that they
can be tested against reference implementations.
"""

from __future__ import annotations

import math

import numba
import numpy as np


@numba.njit(cache=True)
def clearance_blocked(blocked: np.ndarray, fine_x0_m: float, fine_y0_m: float, fine_m: float,
                      xs_m: np.ndarray, ys_m: np.ndarray, radius_m: float) -> np.ndarray:
    """Which sample points lie within ``radius_m`` of the centre of a blocked fine cell (exact Euclidean).

    A two-pass exact distance test, done only at the sample points: per fine row, the nearest blocked cell
    to the left and right of each sample column; then, per sample point, the minimum over the fine rows
    within the radius.

    Args:
        blocked: (fy, fx) bool fine cells; cell [j, i] has its centre at
            ``(fine_x0_m + (i + 0.5) * fine_m, fine_y0_m + (j + 0.5) * fine_m)``.
        fine_x0_m, fine_y0_m: world corner of fine cell (0, 0) [m].
        fine_m: fine cell edge [m].
        xs_m: (nx,) float64 world x of the sample columns; ys_m: (ny,) float64 world y of the sample rows.
        radius_m: clearance radius [m].

    Returns:
        (ny, nx) bool, True where a blocked cell centre is closer than ``radius_m``.
    """
    fy, fx = blocked.shape
    nx = xs_m.shape[0]
    ny = ys_m.shape[0]
    dx2 = np.full((fy, nx), np.inf)
    left = np.empty(fx, np.int64)
    right = np.empty(fx, np.int64)
    col = np.empty(nx, np.int64)
    for j in range(nx):
        col[j] = int(math.floor((xs_m[j] - fine_x0_m) / fine_m))
    for r in range(fy):
        last = -1
        any_blocked = False
        for i in range(fx):
            if blocked[r, i]:
                last = i
                any_blocked = True
            left[i] = last
        if not any_blocked:
            continue
        nxt = -1
        for i in range(fx - 1, -1, -1):
            if blocked[r, i]:
                nxt = i
            right[i] = nxt
        for j in range(nx):
            cc = min(max(col[j], 0), fx - 1)
            best = np.inf
            for k in (left[cc], right[cc]):
                if k >= 0:
                    d = xs_m[j] - (fine_x0_m + (k + 0.5) * fine_m)
                    best = min(best, d * d)
            dx2[r, j] = best
    out = np.zeros((ny, nx), np.bool_)
    r2 = radius_m * radius_m
    for i in range(ny):
        y = ys_m[i]
        r0 = max(int(math.floor((y - radius_m - fine_y0_m) / fine_m - 0.5)), 0)
        r1 = min(int(math.ceil((y + radius_m - fine_y0_m) / fine_m - 0.5)), fy - 1)
        for r in range(r0, r1 + 1):
            dy = fine_y0_m + (r + 0.5) * fine_m - y
            dy2 = dy * dy
            if dy2 >= r2:
                continue
            for j in range(nx):
                if not out[i, j] and dy2 + dx2[r, j] < r2:
                    out[i, j] = True
    return out


@numba.njit(cache=True)
def coarsen_flags(unknown: np.ndarray, straddle: np.ndarray, fine_x0_m: float, fine_y0_m: float,
                  fine_m: float, x0_m: float, y0_m: float, cell_m: float, ny: int,
                  nx: int) -> tuple[np.ndarray, np.ndarray]:
    """Aggregate fine flags into coarse cells: each fine cell belongs to the coarse cell holding its centre.

    Args:
        unknown, straddle: (fy, fx) bool fine flags.
        fine_x0_m, fine_y0_m, fine_m: fine grid corner and cell edge [m].
        x0_m, y0_m, cell_m: coarse grid corner and cell edge [m]; ny, nx: coarse grid shape.

    Returns:
        unknown_fraction: (ny, nx) float64 share of the cell's fine cells that are unknown (1 where it holds
            none); any_straddle: (ny, nx) bool, the cell holds at least one straddle fine cell.
    """
    fy, fx = unknown.shape
    count = np.zeros((ny, nx), np.int64)
    n_unknown = np.zeros((ny, nx), np.int64)
    any_straddle = np.zeros((ny, nx), np.bool_)
    for r in range(fy):
        iy = int(math.floor((fine_y0_m + (r + 0.5) * fine_m - y0_m) / cell_m))
        if iy < 0 or iy >= ny:
            continue
        for i in range(fx):
            ix = int(math.floor((fine_x0_m + (i + 0.5) * fine_m - x0_m) / cell_m))
            if ix < 0 or ix >= nx:
                continue
            count[iy, ix] += 1
            if unknown[r, i]:
                n_unknown[iy, ix] += 1
            if straddle[r, i]:
                any_straddle[iy, ix] = True
    frac = np.ones((ny, nx), np.float64)
    for iy in range(ny):
        for ix in range(nx):
            if count[iy, ix] > 0:
                frac[iy, ix] = n_unknown[iy, ix] / count[iy, ix]
    return frac, any_straddle


@numba.njit(cache=True)
def square_opening(mask: np.ndarray, k: int) -> np.ndarray:
    """Binary opening by a ``k x k`` square: the union of all ``k x k`` squares lying inside ``mask``.

    Squares must lie inside the array. Four O(n) run-length passes.

    Args:
        mask: (fy, fx) bool.
        k: square side in cells (>= 1).

    Returns:
        (fy, fx) bool.
    """
    fy, fx = mask.shape
    out = np.zeros((fy, fx), np.bool_)
    if k <= 1:
        out[:, :] = mask
        return out
    if k > fy or k > fx:
        return out
    # anchored[r, i]: the square with top-left corner (r, i) lies inside the mask.
    hrun = np.zeros((fy, fx), np.int32)
    for r in range(fy):
        run = 0
        for i in range(fx - 1, -1, -1):
            run = run + 1 if mask[r, i] else 0
            hrun[r, i] = run
    anchored = np.zeros((fy, fx), np.bool_)
    vrun = np.zeros(fx, np.int32)
    for r in range(fy - 1, -1, -1):
        for i in range(fx):
            vrun[i] = vrun[i] + 1 if hrun[r, i] >= k else 0
            anchored[r, i] = vrun[i] >= k
    # Dilate back: cell (r, i) is covered when an anchor lies in [r-k+1, r] x [i-k+1, i].
    last_row = np.full(fx, -(1 << 30), np.int64)
    for r in range(fy):
        for i in range(fx):
            if anchored[r, i]:
                last_row[i] = r
        last_col = -(1 << 30)
        for i in range(fx):
            if r - last_row[i] < k:
                last_col = i
            out[r, i] = i - last_col < k
    return out


@numba.njit(cache=True)
def raised_cells(heights: np.ndarray, state: np.ndarray, floor: np.ndarray, raised_tolerance_m: float,
                 step_over_height_m: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Relief above the local floor, raised cells and tall SIDE cells (rules in ``costtogo.classes``).

    Args:
        heights: (fy, fx) float32 heights [m]; state: (fy, fx) uint8 UNKNOWN=0 / SURFACE=1 / SIDE=2.
        floor: (fy, fx) float32 local floor height [m] (``inf`` where no surface is near).
        raised_tolerance_m: relief below which a cell is floor [m].
        step_over_height_m: the robot's step-over height [m].

    Returns:
        relief: (fy, fx) float32 [m]; raised, tall_side: (fy, fx) bool.
    """
    fy, fx = heights.shape
    relief = np.zeros((fy, fx), np.float32)
    raised = np.zeros((fy, fx), np.bool_)
    tall_side = np.zeros((fy, fx), np.bool_)
    for r in range(fy):
        for i in range(fx):
            if state[r, i] == 0:
                continue
            if not np.isfinite(floor[r, i]):
                tall_side[r, i] = state[r, i] == 2
                continue
            rel = heights[r, i] - floor[r, i]
            if state[r, i] == 2 and rel > step_over_height_m:
                tall_side[r, i] = True
                continue
            relief[r, i] = rel
            raised[r, i] = rel > raised_tolerance_m
    return relief, raised, tall_side


@numba.njit(cache=True)
def cell_rules(relief: np.ndarray, raised: np.ndarray, tall_side: np.ndarray, narrow_raised: np.ndarray,
               step_over_height_m: float, max_step_up_m: float) -> tuple[np.ndarray, np.ndarray]:
    """Blocked and straddle fine cells from the relief and which raised cells are narrow.

    Args:
        relief, raised, tall_side: from :func:`raised_cells`.
        narrow_raised: (fy, fx) bool raised cells of obstacles narrow enough to straddle.
        step_over_height_m, max_step_up_m: the robot's limits [m].

    Returns:
        blocked, straddle: (fy, fx) bool.
    """
    fy, fx = relief.shape
    blocked = np.zeros((fy, fx), np.bool_)
    straddle = np.zeros((fy, fx), np.bool_)
    for r in range(fy):
        for i in range(fx):
            if tall_side[r, i]:
                blocked[r, i] = True
                continue
            narrow = raised[r, i] and narrow_raised[r, i]
            if narrow and relief[r, i] <= step_over_height_m:
                straddle[r, i] = True
            elif narrow or relief[r, i] > max_step_up_m:
                blocked[r, i] = True
    return blocked, straddle
