"""Compiled window filters of the cost-to-go fine rules: the local floor (a square minimum) and even ground
(cells whose small neighbourhood spans a small, non-zero height).

The rules are documented in :mod:`bipedsim.planning.costtogo.classes`. The kernels are numba-compiled with
``cache=True`` and take plain arrays, so that they can be tested against their references (``scipy.ndimage``
minimum and maximum filters, ``mode="nearest"``).
"""

from __future__ import annotations

import numba
import numpy as np


@numba.njit(cache=True)
def even_cells(heights: np.ndarray, walkable: np.ndarray, max_span_m: float, min_span_m: float) -> np.ndarray:
    """Walkable cells whose 5 x 5 neighbourhood's height span lies in ``(min_span_m, max_span_m]``.

    The span is the largest minus the smallest height within +-2 cells (edge cells repeated past the border,
    as ``scipy.ndimage`` filters with ``mode="nearest"``), taken in float64.

    Args:
        heights: (fy, fx) float heights [m], no NaN.
        walkable: (fy, fx) bool cells the rule applies to.
        max_span_m, min_span_m: the span's bounds [m].

    Returns:
        (fy, fx) bool.
    """
    fy, fx = heights.shape
    out = np.zeros((fy, fx), np.bool_)
    col_max = np.empty(fx, np.float64)
    col_min = np.empty(fx, np.float64)
    for j in range(fy):
        for i in range(fx):
            hi = -np.inf
            lo = np.inf
            for dj in range(-2, 3):
                r = min(max(j + dj, 0), fy - 1)
                v = np.float64(heights[r, i])
                hi = max(hi, v)
                lo = min(lo, v)
            col_max[i] = hi
            col_min[i] = lo
        for i in range(fx):
            if not walkable[j, i]:
                continue
            hi = -np.inf
            lo = np.inf
            for di in range(-2, 3):
                c = min(max(i + di, 0), fx - 1)
                hi = max(hi, col_max[c])
                lo = min(lo, col_min[c])
            span = hi - lo
            out[j, i] = min_span_m < span <= max_span_m
    return out


@numba.njit(cache=True)
def floor_min(heights: np.ndarray, state: np.ndarray, gap: np.ndarray, surface: int, size: int) -> np.ndarray:
    """The local floor: the minimum over the ``size`` x ``size`` cells centred on each cell (edge cells repeated
    past the border, as ``scipy.ndimage.minimum_filter(..., mode="nearest")``) of the heights of the surface
    cells that are not gap cells, the other cells counting as ``inf`` (no floor evidence), without making that
    array first. One pass per axis of the van Herk / Gil-Werman running minimum (:func:`_min_along_rows`,
    :func:`_min_down_columns`): about three comparisons per cell and axis whatever the size.

    Args:
        heights: (ny, nx) float32 heights [m], no NaN; state: (ny, nx) uint8 cell states; gap: (ny, nx) bool.
        surface: the state value of a surface cell.
        size: window side [cells], odd, >= 1.

    Returns:
        (ny, nx) float32 [m].
    """
    ny, nx = heights.shape
    h = size // 2
    across = np.empty((ny, nx), np.float32)
    line = np.empty(nx + 2 * h, np.float32)
    pre, suf = np.empty_like(line), np.empty_like(line)
    for j in range(ny):
        for i in range(nx):
            line[h + i] = heights[j, i] if state[j, i] == surface and not gap[j, i] else np.float32(np.inf)
        _min_along_rows(line, across, j, size, pre, suf)
    _min_down_columns(across, size)
    return across


@numba.njit(cache=True)
def _min_along_rows(line: np.ndarray, out: np.ndarray, j: int, size: int, pre: np.ndarray,
                    suf: np.ndarray) -> None:
    """Row ``j`` of ``out``: the running minimum over ``size`` cells of ``line`` (the row's values from index
    ``size // 2``; the margins are filled here with the edge values); ``pre``, ``suf``: scratch as long as
    ``line``."""
    nx = out.shape[1]
    h = size // 2
    n = line.shape[0]
    for i in range(h):
        line[i] = line[h]
        line[n - 1 - i] = line[h + nx - 1]
    _block_minima(line, pre, suf, size)
    for i in range(nx):
        out[j, i] = min(suf[i], pre[i + size - 1])


@numba.njit(cache=True)
def _min_down_columns(a: np.ndarray, size: int) -> None:
    """The running minimum over ``size`` rows of ``a`` (edge rows repeated), in place; strips of 64 columns at a
    time, so that the block minima stay in cache."""
    ny, nx = a.shape
    h = size // 2
    m = ny + 2 * h
    strip = 64
    pre = np.empty((m, strip), np.float32)
    suf = np.empty((m, strip), np.float32)
    for c0 in range(0, nx, strip):
        w = min(strip, nx - c0)
        for b0 in range(0, m, size):
            b1 = min(b0 + size, m)
            src = min(max(b0 - h, 0), ny - 1)
            for k in range(w):
                pre[b0, k] = a[src, c0 + k]
            for r in range(b0 + 1, b1):
                src = min(max(r - h, 0), ny - 1)
                for k in range(w):
                    pre[r, k] = min(pre[r - 1, k], a[src, c0 + k])
            src = min(max(b1 - 1 - h, 0), ny - 1)
            for k in range(w):
                suf[b1 - 1, k] = a[src, c0 + k]
            for r in range(b1 - 2, b0 - 1, -1):
                src = min(max(r - h, 0), ny - 1)
                for k in range(w):
                    suf[r, k] = min(suf[r + 1, k], a[src, c0 + k])
        for j in range(ny):  # the strip's rows are all in the block minima now: write over them
            for k in range(w):
                a[j, c0 + k] = min(suf[j, k], pre[j + size - 1, k])


@numba.njit(cache=True)
def _block_minima(line: np.ndarray, pre: np.ndarray, suf: np.ndarray, size: int) -> None:
    """Per block of ``size`` cells of ``line``: the minimum from the block's start (``pre``) and to its end
    (``suf``), in place."""
    n = line.shape[0]
    for b0 in range(0, n, size):
        b1 = min(b0 + size, n)
        acc = line[b0]
        pre[b0] = acc
        for i in range(b0 + 1, b1):
            acc = min(acc, line[i])
            pre[i] = acc
        acc = line[b1 - 1]
        suf[b1 - 1] = acc
        for i in range(b1 - 2, b0 - 1, -1):
            acc = min(acc, line[i])
            suf[i] = acc
