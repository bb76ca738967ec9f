"""Compiled kernels of the cost-to-go grid: exact 8-connected Dijkstra.

All kernels are numba-compiled with ``cache=True`` (first call compiles, about a second; later processes load
the cache). They take plain arrays so that they can be tested against reference implementations.
"""

from __future__ import annotations

import math

import numba
import numpy as np

# 8-neighbourhood: (dy, dx); the first four are the straight moves.
_DY = np.array([0, 0, 1, -1, 1, 1, -1, -1], dtype=np.int64)
_DX = np.array([1, -1, 0, 0, 1, -1, 1, -1], dtype=np.int64)


@numba.njit(cache=True)
def _heap_push(heap_key: np.ndarray, heap_node: np.ndarray, pos: np.ndarray, size: int,
               key: float, node: int) -> int:
    """Insert ``node`` or decrease its key in an indexed binary min-heap; returns the new size."""
    i = pos[node]
    if i < 0:
        i = size
        size += 1
    heap_key[i] = key
    heap_node[i] = node
    pos[node] = i
    while i > 0:
        parent = (i - 1) >> 1
        if heap_key[parent] <= key:
            break
        heap_key[i] = heap_key[parent]
        heap_node[i] = heap_node[parent]
        pos[heap_node[i]] = i
        i = parent
    heap_key[i] = key
    heap_node[i] = node
    pos[node] = i
    return size


@numba.njit(cache=True)
def _heap_pop(heap_key: np.ndarray, heap_node: np.ndarray, pos: np.ndarray, size: int) -> int:
    """Remove the minimum of the heap (read it from ``heap_node[0]`` first); returns the new size."""
    top = heap_node[0]
    pos[top] = -2
    size -= 1
    if size == 0:
        return size
    key = heap_key[size]
    node = heap_node[size]
    i = 0
    while True:
        child = 2 * i + 1
        if child >= size:
            break
        if child + 1 < size and heap_key[child + 1] < heap_key[child]:
            child += 1
        if heap_key[child] >= key:
            break
        heap_key[i] = heap_key[child]
        heap_node[i] = heap_node[child]
        pos[heap_node[i]] = i
        i = child
    heap_key[i] = key
    heap_node[i] = node
    pos[node] = i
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
    heap_key = np.empty(n, np.float64)
    heap_node = np.empty(n, np.int64)
    pos = np.full(n, -1, np.int64)
    diag = math.sqrt(2.0) * cell_size_m
    half_pen = 0.5 * cross_penalty_m
    flat_pass = passable.ravel()
    flat_w = weight.ravel()
    flat_s = straddle.ravel()
    g = goal_iy * nx + goal_ix
    dist[g] = 0.0
    size = _heap_push(heap_key, heap_node, pos, 0, 0.0, g)
    while size > 0:
        u = heap_node[0]
        du = heap_key[0]
        size = _heap_pop(heap_key, heap_node, pos, size)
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
            if not flat_pass[v] or pos[v] == -2:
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
                size = _heap_push(heap_key, heap_node, pos, size, c, v)
    return dist.reshape(ny, nx)
