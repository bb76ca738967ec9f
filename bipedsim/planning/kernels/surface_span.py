"""Compiled kernel of the cost-to-go surface rule: which fine cells are even ground (small, non-zero height span).

The rule is documented in :mod:`bipedsim.planning.costtogo.classes`. The kernel is numba-compiled with
``cache=True`` and takes plain arrays, so that it can be tested against the reference (``scipy.ndimage``
maximum and minimum filters).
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
