"""Compiled (numba) maximum filter over a disc of cells, the disc given as one row strip per row offset.

Output cell ``[y, x]`` is the maximum of ``values[y + dy, x - h(dy) .. x + h(dy)]`` over the row offsets
``dy`` in ``-r .. r``, indices clamped to the array (``mode="nearest"`` of ``scipy.ndimage``). A maximum is
exact in any order, so the result equals ``ndimage.maximum_filter`` with the same footprint.
"""

from __future__ import annotations

import numba
import numpy as np


@numba.njit(cache=True, nogil=True)
def strip_max_filter(values: np.ndarray, halves: np.ndarray) -> np.ndarray:
    """The maximum over the row strips around every cell.

    Args:
        values: (ny, nx) float array (no NaN).
        halves: (2r+1,) int64 half-width of the strip of each row offset ``dy = -r .. r`` [cells].

    Returns:
        (ny, nx) array of the dtype of ``values``.
    """
    ny, nx = values.shape
    r = (halves.shape[0] - 1) // 2
    out = np.empty_like(values)
    out[:] = -np.inf
    # run[y, x]: the maximum of values[y, x - h .. x + h], widened one cell per step of h
    run = values.copy()
    for h in range(halves.max() + 1):
        if h > 0:
            for y in range(ny):
                for x in range(nx):
                    a = values[y, max(x - h, 0)]
                    b = values[y, min(x + h, nx - 1)]
                    c = run[y, x]
                    if a > c:
                        c = a
                    if b > c:
                        c = b
                    run[y, x] = c
        for k in range(2 * r + 1):
            if halves[k] != h:
                continue
            for y in range(ny):
                sy = min(max(y + k - r, 0), ny - 1)
                for x in range(nx):
                    v = run[sy, x]
                    if v > out[y, x]:
                        out[y, x] = v
    return out
