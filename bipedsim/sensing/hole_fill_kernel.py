"""The compiled (numba) filling of one-cell sampling holes over a box of height-map arrays.

The rule is that of :func:`bipedsim.sensing.heightmap.fill_small_holes` (an UNKNOWN cell amid enough flat
SURFACE neighbours takes their mean height and mean variance; each pass fills holes one cell deep, from the
cells as they were at the start of the pass). This kernel gives bit-identical results to the filter
formulation with ``scipy.ndimage`` (neighbours outside the box count as unknown, sums run over the 3 x 3
neighbourhood in row-major order, the flatness test in float32 as numpy does it).
"""

from __future__ import annotations

import numba
import numpy as np

# The cell states of :mod:`bipedsim.sensing.heightmap` (repeated: that module imports this one).
_UNKNOWN = 0
_SURFACE = 1


@numba.njit(cache=True, nogil=True)
def fill_holes_in_box(heights: np.ndarray, state: np.ndarray, variance: np.ndarray, passes: int, min_neighbours: int,
                      flat_tol_m: float, cluster_sigmas: float) -> int:
    """Fill the sampling holes of a box, in place.

    Args:
        heights: (wy, wx) float32 heights [m]; state: (wy, wx) uint8 cell states; variance: (wy, wx) float32
            height variances [m^2]: the box's views of a map's arrays.
        passes: passes over the box (each fills holes one cell deep).
        min_neighbours: least SURFACE cells among the 8 neighbours of a filled hole.
        flat_tol_m: largest height spread of those neighbours with exact sensing [m]; widened by
            ``cluster_sigmas`` of their largest height standard deviation when the box holds any variance.

    Returns:
        number of cells filled.
    """
    wy, wx = heights.shape
    noisy = False
    for y in range(wy):
        for x in range(wx):
            if variance[y, x] != 0.0:
                noisy = True
    tol_flat = np.float32(flat_tol_m)
    sigmas = np.float32(cluster_sigmas)
    neg_inf = np.float32(-np.inf)
    pos_inf = np.float32(np.inf)
    fill_y = np.empty(wy * wx, np.int64)
    fill_x = np.empty(wy * wx, np.int64)
    fill_h = np.empty(wy * wx, np.float32)
    fill_v = np.empty(wy * wx, np.float32)
    filled = 0
    for _ in range(passes):
        m = 0
        for y in range(wy):
            for x in range(wx):
                if state[y, x] != _UNKNOWN:
                    continue
                n = 0
                hi = neg_inf
                lo = pos_inf
                total = 0.0
                var_hi = np.float32(0.0)
                var_total = 0.0
                for dy in range(-1, 2):
                    yy = y + dy
                    if yy < 0 or yy >= wy:
                        continue
                    for dx in range(-1, 2):
                        xx = x + dx
                        if (dy == 0 and dx == 0) or xx < 0 or xx >= wx or state[yy, xx] != _SURFACE:
                            continue
                        h = heights[yy, xx]
                        v = variance[yy, xx]
                        n += 1
                        if h > hi:
                            hi = h
                        if h < lo:
                            lo = h
                        if v > var_hi:
                            var_hi = v
                        total += float(h)
                        var_total += float(v)
                if n < min_neighbours:
                    continue
                tol = tol_flat + sigmas * np.sqrt(var_hi) if noisy else tol_flat
                if not hi - lo <= tol:
                    continue
                fill_y[m], fill_x[m] = y, x
                fill_h[m] = np.float32(total / n)
                fill_v[m] = np.float32(var_total / n)
                m += 1
        if m == 0:
            break
        for q in range(m):
            y, x = fill_y[q], fill_x[q]
            heights[y, x] = fill_h[q]
            if noisy:
                variance[y, x] = fill_v[q]
            state[y, x] = _SURFACE
        filled += m
    return filled
