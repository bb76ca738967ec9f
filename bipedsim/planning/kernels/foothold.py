"""Compiled (numba) foothold evaluation (the footing and its location cost terms) and swing check of the
footstep planner.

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
#: Residuals above the best-fit plane below this are rounding, not bumps [m].
BUMP_EPS_M = 1e-6


@numba.njit(cache=True)
def foothold_terms(heights: np.ndarray, state: np.ndarray, cx: int, cy: int, b: int, fp_off: np.ndarray,
                   fp_n: np.ndarray, support_tol: float, min_support: float, max_unknown: float,
                   cell_size: float, max_slope: float) -> tuple[bool, float, float, float, float, float, float, float]:
    """The footing of the sole centred on cell ``(cx, cy)`` at yaw bin ``b`` and its location cost terms.

    Two footings are tried: flat on the highest known cell (slope 0), and tilted on the best-fit
    (least-squares) plane of the known cells, lifted to touch the cell highest above it. A cell supports the
    sole within ``support_tol`` [m] of the resting plane. The sole takes the tilted footing when it supports
    more cells than the flat one, at least ``min_support`` of the sole, and slopes at most ``max_slope``;
    otherwise the flat footing, when that supports ``min_support``. On flat ground both are the same plane;
    on a platform's edge the flat one wins, on a ramp the tilted one.

    Args:
        heights: (ny, nx) float32 heights [m].
        state: (ny, nx) uint8 cell states.
        cx, cy: the cell holding the sole's centre.
        b: yaw bin.
        fp_off: (yaw_bins, m, 2) int32 sole cell offsets ``(dix, diy)``; fp_n: (yaw_bins,) int32 counts.
        support_tol: support tolerance [m].
        min_support: least supported fraction of the sole.
        max_unknown: largest unknown fraction of the sole.
        cell_size: map cell size [m].
        max_slope: steepest resting plane [rad].

    Returns:
        (feasible, z_m of the resting plane at the sole centre, support fraction, slope [rad], roughness [m]
        (mean gap between the resting plane and the terrain), largest bump [m] (highest cell above the
        best-fit plane), resting plane gradient dz/dx, dz/dy in the world frame [m/m]).
    """
    ny, nx = heights.shape
    n = fp_n[b]
    zmax = -1.0e30
    known = 0
    unknown = 0
    # the sums of the (integer) offsets are exact in integers: the same values as float sums in any order
    isx = 0
    isy = 0
    isxx = 0
    isxy = 0
    isyy = 0
    sz = 0.0
    sxz = 0.0
    syz = 0.0
    for m in range(n):
        ox = fp_off[b, m, 0]
        oy = fp_off[b, m, 1]
        x = cx + ox
        y = cy + oy
        if x < 0 or y < 0 or x >= nx or y >= ny:
            return False, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0
        s = state[y, x]
        if s == 1:
            h = float(heights[y, x])
            known += 1
            if h > zmax:
                zmax = h
            isx += ox
            isy += oy
            isxx += ox * ox
            isxy += ox * oy
            isyy += oy * oy
            sz += h
            sxz += ox * h
            syz += oy * h
        elif s == 2:
            return False, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0
        else:
            unknown += 1
    # neither footing can support more cells than are known
    if known == 0 or unknown > max_unknown * n or known < min_support * n:
        return False, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0
    s1 = float(known)
    sx = float(isx)
    sy = float(isy)
    sxx = float(isxx)
    sxy = float(isxy)
    syy = float(isyy)
    # best-fit plane z = a + gx * ox + gy * oy (Cramer's rule on the normal equations)
    a = sz / s1
    gx = 0.0
    gy = 0.0
    det = s1 * (sxx * syy - sxy * sxy) - sx * (sx * syy - sxy * sy) + sy * (sx * sxy - sxx * sy)
    if abs(det) > 1e-9:
        a = (sz * (sxx * syy - sxy * sxy) - sx * (sxz * syy - sxy * syz) + sy * (sxz * sxy - sxx * syz)) / det
        gx = (s1 * (sxz * syy - syz * sxy) - sz * (sx * syy - sxy * sy) + sy * (sx * syz - sxz * sy)) / det
        gy = (s1 * (sxx * syz - sxy * sxz) - sx * (sx * syz - sxz * sy) + sz * (sx * sxy - sxx * sy)) / det
    rmax = -1.0e30
    sup_flat = 0
    for m in range(n):
        x = cx + fp_off[b, m, 0]
        y = cy + fp_off[b, m, 1]
        if state[y, x] == 1:
            h = float(heights[y, x])
            if h >= zmax - support_tol:
                sup_flat += 1
            r = h - (a + gx * fp_off[b, m, 0] + gy * fp_off[b, m, 1])
            if r > rmax:
                rmax = r
    # below a micrometre the residual is rounding of the fit (flat ground costs exactly nothing)
    bump = rmax if rmax > BUMP_EPS_M else 0.0
    slope = math.atan(math.sqrt(gx * gx + gy * gy) / cell_size)
    # the tilted footing needs more support than the flat one (at most every known cell) and a slope within limits
    if sup_flat < known and slope <= max_slope:
        sup = 0
        gap = 0.0
        for m in range(n):
            x = cx + fp_off[b, m, 0]
            y = cy + fp_off[b, m, 1]
            if state[y, x] == 1:
                d = a + gx * fp_off[b, m, 0] + gy * fp_off[b, m, 1] + rmax - float(heights[y, x])
                gap += d
                if d <= support_tol:
                    sup += 1
        if sup > sup_flat and sup >= min_support * n:
            return True, a + rmax, sup / n, slope, gap / known, bump, gx / cell_size, gy / cell_size
    if sup_flat >= min_support * n:
        return True, zmax, sup_flat / n, 0.0, zmax - sz / known, bump, 0.0, 0.0
    return False, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0


@numba.njit(cache=True)
def eval_foothold(heights: np.ndarray, state: np.ndarray, cx: int, cy: int, b: int,
                  fp_off: np.ndarray, fp_n: np.ndarray, support_tol: float, min_support: float,
                  max_unknown: float, w_support: float, w_rough: float, cell_size: float = 1.0,
                  max_slope: float = math.pi / 2, w_slope: float = 0.0, w_bump: float = 0.0
                  ) -> tuple[bool, float, float]:
    """Evaluate the sole centred on cell ``(cx, cy)`` of the given arrays at yaw bin ``b``.

    Args:
        heights, state, cx, cy, b, fp_off, fp_n, support_tol, min_support, max_unknown: as for
            :func:`foothold_terms`.
        w_support, w_rough: cost weights (unsupported fraction, mean gap under the sole [m]).
        cell_size: map cell size [m] (slopes are computed from it).
        max_slope: steepest resting plane [rad].
        w_slope, w_bump: cost weights (slope of the resting plane [rad], largest bump [m]).

    Returns:
        (feasible, z_m, location cost).
    """
    ok, z, frac, slope, rough, bump, _gx, _gy = foothold_terms(heights, state, cx, cy, b, fp_off, fp_n, support_tol,
                                                                min_support, max_unknown, cell_size, max_slope)
    if not ok:
        return False, 0.0, 0.0
    cost = w_support * (1.0 - frac) + w_rough * rough + w_slope * slope + w_bump * bump
    return True, z, cost


@numba.njit(cache=True, inline="always")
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
