"""Compiled kernels of the cost-to-go grid: exact 8-connected Dijkstra.

All kernels are numba-compiled with ``cache=True`` (first call compiles, about a second; later processes load
the cache). They take plain arrays so that they can be tested against reference implementations.
"""

from __future__ import annotations

import math

import numba
import numpy as np

from bipedsim.planning.kernels.heap import heap_new, heap_pop, heap_push, heap_reserve

# 8-neighbourhood: (dy, dx); the first four are the straight moves.
_DY = np.array([0, 0, 1, -1, 1, 1, -1, -1], dtype=np.int64)
_DX = np.array([1, -1, 0, 0, 1, -1, 1, -1], dtype=np.int64)


#: Heap room a settling pass keeps free: one cell's relaxations push at most 8 entries.
_PUSHES_PER_CELL = 8


@numba.njit(cache=True)
def _settle(keys: np.ndarray, items: np.ndarray, size: int, dist: np.ndarray, closed: np.ndarray,
            flat_pass: np.ndarray, flat_w: np.ndarray, flat_s: np.ndarray, ny: int, nx: int, cell_size_m: float,
            half_pen: float) -> int:
    """Settle cells in cost order until the open list is empty or the heap has no room for one more cell.

    Returns:
        the heap's size (0: done).
    """
    diag = math.sqrt(2.0) * cell_size_m
    room = keys.shape[0] - _PUSHES_PER_CELL
    while 0 < size <= room:
        u, size = heap_pop(keys, items, size)
        if closed[u]:
            continue
        closed[u] = True
        du = dist[u]
        uy = u // nx
        ux = u - uy * nx
        wu = flat_w[u]
        su = flat_s[u]
        for k in range(8):
            vy = uy + _DY[k]
            vx = ux + _DX[k]
            if vy < 0 or vy >= ny or vx < 0 or vx >= nx:
                continue
            v = vy * nx + vx
            if not flat_pass[v] or closed[v]:
                continue
            if k >= 4:
                if not flat_pass[uy * nx + vx] or not flat_pass[vy * nx + ux]:
                    continue
                length = diag
            else:
                length = cell_size_m
            c = du + length * 0.5 * (wu + flat_w[v])
            if su != flat_s[v]:
                c += half_pen
            if c < dist[v]:
                dist[v] = c
                size = heap_push(keys, items, size, c, v)
    return size


@numba.njit(cache=True)
def dijkstra_grid(passable: np.ndarray, weight: np.ndarray, straddle: np.ndarray, cross_penalty_m: float,
                  cell_size_m: float, goal_iy: int, goal_ix: int) -> np.ndarray:
    """Exact shortest-path cost from every cell to the goal cell on an 8-connected grid.

    Edge ``u -> v`` between passable neighbours costs ``length * (weight[u] + weight[v]) / 2`` plus
    ``cross_penalty_m / 2`` when exactly one of ``straddle[u]``, ``straddle[v]`` is set (so stepping across a
    straddle band costs ``cross_penalty_m`` once); ``length`` is ``cell_size_m`` or ``sqrt(2) * cell_size_m``.
    A diagonal move needs both cells it cuts past to be passable (no corner cutting). The goal cell is the
    source even if it is not passable. Edge costs are symmetric, so this is also the cost to walk to the goal.

    The open list is the shared heap (:mod:`bipedsim.planning.kernels.heap`) with lazy deletion: a cell whose
    cost improves is pushed again, its stale entries are skipped once it is closed, and the heap doubles when
    a settling pass runs out of room. The costs do not depend on the order in which equal keys leave the heap.

    Args:
        passable: (ny, nx) bool.
        weight: (ny, nx) float64 cost per metre (>= 0) of each cell.
        straddle: (ny, nx) bool, cells holding a low obstacle that is stepped over.
        cross_penalty_m: extra cost [m] of one crossing of a straddle band.
        cell_size_m: cell edge [m].
        goal_iy, goal_ix: goal cell.

    Returns:
        (ny, nx) float64 cost-to-go [m]; ``inf`` where the goal cannot be reached.
    """
    ny, nx = passable.shape
    n = ny * nx
    dist = np.full(n, np.inf)
    closed = np.zeros(n, np.bool_)
    keys, items = heap_new(n + 2 * _PUSHES_PER_CELL)
    flat_pass = passable.ravel()
    flat_w = weight.ravel()
    flat_s = straddle.ravel()
    g = goal_iy * nx + goal_ix
    dist[g] = 0.0
    size = heap_push(keys, items, 0, 0.0, g)
    while True:
        size = _settle(keys, items, size, dist, closed, flat_pass, flat_w, flat_s, ny, nx, cell_size_m,
                       0.5 * cross_penalty_m)
        if size == 0:
            break
        keys, items = heap_reserve(keys, items, size, keys.shape[0])
    return dist.reshape(ny, nx)
