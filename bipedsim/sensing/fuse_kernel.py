"""The compiled (numba) fusion rule of one scan's hits into dense height-map arrays.

The rule is that of :mod:`bipedsim.sensing.heightmap` (module docstring: upper cluster, minimum-variance
fusion of consistent estimates, otherwise the latest scan wins). This kernel applies it to plain arrays, a
whole map's or a window's, so that every caller fuses with the same code. It gives bit-identical results to
the vectorised formulation: the hits of a cell are summed in their input order, as ``numpy.bincount`` does.
"""

from __future__ import annotations

import math

import numba
import numpy as np

# The cell states of :mod:`bipedsim.sensing.heightmap` (repeated: that module imports this one).
_SURFACE = 1
_SIDE = 2


@numba.njit(cache=True, inline="always")
def _max_acc(acc: float, v: float) -> float:
    """``numpy.maximum(acc, v)``: the accumulator stays when it is not smaller (and when it is NaN)."""
    return acc if (acc >= v or math.isnan(acc)) else v


@numba.njit(cache=True, inline="always")
def _floor_zero(v: float) -> float:
    """``numpy.maximum(v, 0.0)`` as numpy's vectorised loop gives it (NaN stays; -0.0 becomes 0.0)."""
    return v if (v > 0.0 or math.isnan(v)) else 0.0


@numba.njit(cache=True, nogil=True)
def fuse_hits(heights: np.ndarray, state: np.ndarray, variance: np.ndarray, ix: np.ndarray, iy: np.ndarray,
              z: np.ndarray, up: np.ndarray, var: np.ndarray, cluster_sigmas: float, gate_sigmas: float,
              eps_m: float) -> tuple[int, int, int, int, int]:
    """Fuse hits into the cells they fall in, in place.

    Args:
        heights: (ny, nx) float32 heights [m]; state: (ny, nx) uint8 cell states (0 unknown, 1 surface,
            2 side); variance: (ny, nx) float32 height variances [m^2]. A map's arrays or a window's.
        ix, iy: (n,) int64 cell of each hit in these arrays (in range).
        z: (n,) float64 hit heights [m]; up: (n,) bool, the hit surface faces up; var: (n,) float64 variance
            of each hit's height [m^2].
        cluster_sigmas, gate_sigmas, eps_m: ``CLUSTER_SIGMAS``, ``GATE_SIGMAS``, ``HEIGHT_EPS_M`` of the rule.

    Returns:
        (cells touched, ix0, iy0, ix1, iy1): the half-open cell box of the touched cells ((0, 0, 0, 0, 0)
        when there are no hits).
    """
    n = ix.shape[0]
    if n == 0:
        return 0, 0, 0, 0, 0
    nx = heights.shape[1]
    flat = iy * nx + ix
    order = np.argsort(flat, kind="mergesort")  # stable: a cell's hits stay in input order
    exact = True
    for m in range(n):
        if var[m] != 0.0:
            exact = False
            break
    cells = 0
    ix0, iy0, ix1, iy1 = nx, heights.shape[0], -1, -1
    i = 0
    while i < n:
        c = flat[order[i]]
        j = i + 1
        while j < n and flat[order[j]] == c:
            j += 1
        cx, cy = c % nx, c // nx
        if variance[cy, cx] != 0.0:
            exact = False
        cells += 1
        ix0, iy0, ix1, iy1 = min(ix0, cx), min(iy0, cy), max(ix1, cx), max(iy1, cy)
        i = j
    i = 0
    while i < n:
        c = flat[order[i]]
        j = i + 1
        while j < n and flat[order[j]] == c:
            j += 1
        cx, cy = c % nx, c // nx
        zmax = -math.inf
        for m in range(i, j):
            zmax = _max_acc(zmax, z[order[m]])
        if exact:
            # the highest hit of the scan, the latest scan wins
            top = -math.inf
            for m in range(i, j):
                h = order[m]
                top = _max_acc(top, z[h] if up[h] else -math.inf)
            heights[cy, cx] = np.float32(_floor_zero(zmax))
            state[cy, cx] = _SURFACE if top >= zmax - eps_m else _SIDE
            i = j
            continue
        # upper cluster: hits within cluster_sigmas of the highest hit of the cell
        var_max = 0.0
        for m in range(i, j):
            var_max = _max_acc(var_max, var[order[m]])
        floor_z = zmax - (cluster_sigmas * math.sqrt(2.0 * var_max) + eps_m)
        n_up = 0
        z_sum = 0.0
        var_sum_up = 0.0
        top_hit = False
        for m in range(i, j):
            h = order[m]
            if z[h] >= floor_z:
                n_up += 1
                z_sum += z[h]
                var_sum_up += var[h]
                top_hit = top_hit or up[h]
        nu = float(n_up)
        z_new = z_sum / nu if top_hit else zmax  # a SIDE height stays a lower bound
        var_new = var_sum_up / (nu * nu)
        # meet the stored estimate: min-variance fusion when consistent, otherwise the latest scan wins
        z_old = float(heights[cy, cx])
        var_old = float(variance[cy, cx])
        var_sum = var_old + var_new
        if (state[cy, cx] == _SURFACE and top_hit and var_sum > 0
                and abs(z_new - z_old) <= gate_sigmas * math.sqrt(var_sum) + eps_m):
            z_out = (z_old * var_new + z_new * var_old) / var_sum
            var_out = var_old * var_new / var_sum
        else:
            z_out = z_new
            var_out = var_new
        heights[cy, cx] = np.float32(_floor_zero(z_out))
        variance[cy, cx] = np.float32(var_out)
        state[cy, cx] = _SURFACE if top_hit else _SIDE
        i = j
    return cells, ix0, iy0, ix1 + 1, iy1 + 1
