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
def square_min(values: np.ndarray, size: int) -> np.ndarray:
    """The minimum over the ``size`` x ``size`` cells centred on each cell (``size`` odd), edge cells repeated
    past the border: ``scipy.ndimage.minimum_filter(values, size=size, mode="nearest")``.

    One pass per axis of the van Herk / Gil-Werman running minimum (a block prefix and a block suffix minimum,
    about three comparisons per cell and axis whatever the size).

    Args:
        values: (ny, nx) float32, no NaN.
        size: window side [cells], odd, >= 1.

    Returns:
        (ny, nx) float32.
    """
    ny, nx = values.shape
    h = size // 2
    across = np.empty((ny, nx), np.float32)
    n = nx + 2 * h
    pre = np.empty(n, np.float32)
    suf = np.empty(n, np.float32)
    row = np.empty(n, np.float32)
    for j in range(ny):
        for i in range(n):
            row[i] = values[j, min(max(i - h, 0), nx - 1)]
        for i in range(n):
            pre[i] = row[i] if i % size == 0 else min(pre[i - 1], row[i])
        for i in range(n - 1, -1, -1):
            suf[i] = row[i] if i == n - 1 or (i + 1) % size == 0 else min(suf[i + 1], row[i])
        for i in range(nx):
            across[j, i] = min(suf[i], pre[i + size - 1])
    out = np.empty((ny, nx), np.float32)
    m = ny + 2 * h
    strip = 64  # columns per pass down the rows: the block minima of a strip stay in cache
    pre2 = np.empty((m, strip), np.float32)
    suf2 = np.empty((m, strip), np.float32)
    for c0 in range(0, nx, strip):
        w = min(strip, nx - c0)
        for r in range(m):
            src = min(max(r - h, 0), ny - 1)
            if r % size == 0:
                for k in range(w):
                    pre2[r, k] = across[src, c0 + k]
            else:
                for k in range(w):
                    pre2[r, k] = min(pre2[r - 1, k], across[src, c0 + k])
        for r in range(m - 1, -1, -1):
            src = min(max(r - h, 0), ny - 1)
            if r == m - 1 or (r + 1) % size == 0:
                for k in range(w):
                    suf2[r, k] = across[src, c0 + k]
            else:
                for k in range(w):
                    suf2[r, k] = min(suf2[r + 1, k], across[src, c0 + k])
        for j in range(ny):
            for k in range(w):
                out[j, c0 + k] = min(suf2[j, k], pre2[j + size - 1, k])
    return out
