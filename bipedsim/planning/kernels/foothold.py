"""Compiled (numba) foothold evaluation and swing check of the footstep planner.

The rules are those of :mod:`bipedsim.planning.footsteps.terrain` (location cost, support, swing clearance);
these kernels apply them to plain window arrays: heights (float32), cell states (uint8: 0 UNKNOWN, 1 SURFACE,
2 SIDE), the disc max-filtered swing grid (float32), and the sole's cell offsets per yaw bin.
"""

from __future__ import annotations

import math

import numba
import numpy as np

#: Foothold cache states of the lazily filled foothold grids.
FH_UNSEEN = np.int8(0)
FH_OK = np.int8(1)
FH_BAD = np.int8(2)


@numba.njit(cache=True)
def eval_foothold(heights: np.ndarray, state: np.ndarray, cx: int, cy: int, b: int,
                  fp_off: np.ndarray, fp_n: np.ndarray, support_tol: float, min_support: float,
                  max_unknown: float, w_support: float, w_rough: float) -> tuple[bool, float, float]:
    """Evaluate the sole centred on cell ``(cx, cy)`` of the given arrays at yaw bin ``b``.

    Args:
        heights: (ny, nx) float32 heights [m].
        state: (ny, nx) uint8 cell states.
        cx, cy: the cell holding the sole's centre.
        b: yaw bin.
        fp_off: (yaw_bins, m, 2) int32 sole cell offsets ``(dix, diy)``; fp_n: (yaw_bins,) int32 counts.
        support_tol: a cell supports the sole within this of the foothold height [m].
        min_support: least supported fraction of the sole.
        max_unknown: largest unknown fraction of the sole.
        w_support, w_rough: cost weights (unsupported fraction, mean gap under the sole [m]).

    Returns:
        (feasible, z_m, location cost).
    """
    ny, nx = heights.shape
    n = fp_n[b]
    zmax = -1.0e30
    total = 0.0
    known = 0
    unknown = 0
    for m in range(n):
        x = cx + fp_off[b, m, 0]
        y = cy + fp_off[b, m, 1]
        if x < 0 or y < 0 or x >= nx or y >= ny:
            return False, 0.0, 0.0
        s = state[y, x]
        if s == 1:
            h = heights[y, x]
            known += 1
            total += h
            if h > zmax:
                zmax = h
        elif s == 2:
            return False, 0.0, 0.0
        else:
            unknown += 1
    if known == 0 or unknown > max_unknown * n:
        return False, 0.0, 0.0
    sup = 0
    for m in range(n):
        x = cx + fp_off[b, m, 0]
        y = cy + fp_off[b, m, 1]
        if state[y, x] == 1 and heights[y, x] >= zmax - support_tol:
            sup += 1
    frac = sup / n
    if frac < min_support:
        return False, 0.0, 0.0
    cost = w_support * (1.0 - frac) + w_rough * (zmax - total / known)
    return True, zmax, cost


@numba.njit(cache=True)
def swing_clear(swing: np.ndarray, ax: float, ay: float, bx: float, by: float, limit: float) -> bool:
    """True when the swing grid stays at or below ``limit`` along the segment A->B.

    Coordinates are in cells of ``swing`` (a point ``(x, y)`` lies in cell ``(floor(x), floor(y))``); samples
    are at most one cell apart, endpoints included. Samples outside the grid count as blocked.
    """
    ny, nx = swing.shape
    dx = bx - ax
    dy = by - ay
    n = int(math.ceil(math.sqrt(dx * dx + dy * dy)))
    if n < 1:
        n = 1
    for i in range(n + 1):
        t = i / n
        x = int(math.floor(ax + dx * t))
        y = int(math.floor(ay + dy * t))
        if x < 0 or y < 0 or x >= nx or y >= ny:
            return False
        if swing[y, x] > limit:
            return False
    return True
