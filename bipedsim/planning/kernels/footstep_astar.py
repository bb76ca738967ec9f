"""The compiled footstep A* (numba): the hot loop of the low tier.

Coordinates are continuous map-cell coordinates of the planning window (a point ``(x, y)`` lies in window
cell ``(floor(x), floor(y))``); lattice point ``(i, j)`` is at ``(k*i + 0.5, k*j + 0.5)``.

A search state is the foot just placed (lattice point, yaw bin, side); the other foot, which swings next,
stands where the state's parent placed it. Node 0 is that other foot for the start (never expanded), node 1
the start's stance foot (the root; its successors come precomputed from its exact pose).

Data structures: node arrays grown by doubling, an array-backed binary min-heap on ``f = g + h`` with lazy
deletion, and a dense ``index[side, yaw bin, j, i]`` (int32, -1 = never generated) over the window lattice
for duplicate detection; the search resets the entries it set before returning. Foothold grids
(:class:`bipedsim.planning.footsteps.terrain.TerrainModel`) are filled lazily on first use.
"""

from __future__ import annotations

import math
import time

import numba
import numpy as np

from bipedsim.planning.footsteps.terrain import eval_foothold, swing_clear

STATUS_COMPLETE = 0
STATUS_PARTIAL = 1
STATUS_NO_PLAN = 2

# Indices into the float parameter vector.
P_SUPPORT_TOL, P_MIN_SUPPORT, P_MAX_UNKNOWN, P_W_SUPPORT, P_W_ROUGH = 0, 1, 2, 3, 4
P_W_HEIGHT, P_MAX_UP, P_MAX_DOWN, P_STEP_OVER = 5, 6, 7, 8
P_GOAL_X, P_GOAL_Y, P_GOAL_TOL, P_H_SCALE, P_BUDGET_S = 9, 10, 11, 12, 13
P_HG_OFF_X, P_HG_OFF_Y, P_HG_RATIO, P_H_UNREACHABLE, P_HG_INV_C = 14, 15, 16, 17, 18
N_PARAMS = 19

# Columns of the node arrays.
F_X, F_Y, F_Z, F_G, F_H = 0, 1, 2, 3, 4
I_LI, I_LJ, I_B, I_SIDE, I_PARENT = 0, 1, 2, 3, 4


@numba.njit(cache=True)
def _now() -> float:
    with numba.objmode(t="float64"):
        t = time.perf_counter()
    return t


@numba.njit(cache=True)
def _heap_push(hf: np.ndarray, hn: np.ndarray, size: int, f: float, node: int) -> tuple[np.ndarray, np.ndarray, int]:
    if size >= hf.shape[0]:
        nf = np.empty(hf.shape[0] * 2, np.float64)
        nn = np.empty(hf.shape[0] * 2, np.int32)
        nf[:size] = hf[:size]
        nn[:size] = hn[:size]
        hf, hn = nf, nn
    i = size
    while i > 0:
        p = (i - 1) >> 1
        if hf[p] <= f:
            break
        hf[i] = hf[p]
        hn[i] = hn[p]
        i = p
    hf[i] = f
    hn[i] = node
    return hf, hn, size + 1


@numba.njit(cache=True)
def _heap_pop(hf: np.ndarray, hn: np.ndarray, size: int) -> tuple[int, int]:
    top = hn[0]
    size -= 1
    if size > 0:
        f = hf[size]
        node = hn[size]
        i = 0
        while True:
            c = 2 * i + 1
            if c >= size:
                break
            if c + 1 < size and hf[c + 1] < hf[c]:
                c += 1
            if hf[c] >= f:
                break
            hf[i] = hf[c]
            hn[i] = hn[c]
            i = c
        hf[i] = f
        hn[i] = node
    return top, size


@numba.njit(cache=True)
def _grow(nf: np.ndarray, ni: np.ndarray, nc: np.ndarray, count: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    if count < nf.shape[0]:
        return nf, ni, nc
    cap = nf.shape[0] * 2
    f2 = np.empty((cap, nf.shape[1]), np.float64)
    i2 = np.empty((cap, ni.shape[1]), np.int32)
    c2 = np.zeros(cap, np.uint8)
    f2[:count] = nf[:count]
    i2[:count] = ni[:count]
    c2[:count] = nc[:count]
    return f2, i2, c2


@numba.njit(cache=True)
def _heuristic(mx: float, my: float, p: np.ndarray, hgrid: np.ndarray, use_grid: bool) -> float:
    """Heuristic in cost units at feet midpoint ``(mx, my)`` (window cells)."""
    if use_grid:
        gx = int(math.floor((mx - p[P_HG_OFF_X]) / p[P_HG_RATIO]))
        gy = int(math.floor((my - p[P_HG_OFF_Y]) / p[P_HG_RATIO]))
        v = math.inf
        if 0 <= gy < hgrid.shape[0] and 0 <= gx < hgrid.shape[1]:
            v = hgrid[gy, gx]
        if not math.isfinite(v):
            dx = mx - p[P_GOAL_X]
            dy = my - p[P_GOAL_Y]
            return p[P_H_UNREACHABLE] + p[P_H_SCALE] * math.sqrt(dx * dx + dy * dy)
        d = v * p[P_HG_INV_C] - p[P_GOAL_TOL]
    else:
        dx = mx - p[P_GOAL_X]
        dy = my - p[P_GOAL_Y]
        d = math.sqrt(dx * dx + dy * dy) - p[P_GOAL_TOL]
    if d < 0.0:
        d = 0.0
    return p[P_H_SCALE] * d


@numba.njit(cache=True)
def _step(heights: np.ndarray, state: np.ndarray, swing: np.ndarray, fp_off: np.ndarray, fp_n: np.ndarray,
          fh_status: np.ndarray, fh_z: np.ndarray, fh_cost: np.ndarray, k: int, p: np.ndarray,
          li: int, lj: int, b: int, stance_z: float, from_x: float, from_y: float, from_z: float,
          check_swing: bool) -> tuple[bool, float, float]:
    """Feasibility and cost (location + height change, without the transition's own cost) of placing a foot
    at lattice ``(li, lj, b)`` while the stance foot is at ``stance_z`` and the swing foot comes from
    ``(from_x, from_y, from_z)`` (the swing check only when ``check_swing``). Returns (ok, z, cost)."""
    nb = fh_status.shape[0]
    if li < 0 or lj < 0 or lj >= fh_status.shape[1] or li >= fh_status.shape[2]:
        return False, 0.0, 0.0
    b = b % nb
    st = fh_status[b, lj, li]
    if st == 0:
        ok, z, c = eval_foothold(heights, state, k * li, k * lj, b, fp_off, fp_n, p[P_SUPPORT_TOL],
                                 p[P_MIN_SUPPORT], p[P_MAX_UNKNOWN], p[P_W_SUPPORT], p[P_W_ROUGH])
        if ok:
            fh_status[b, lj, li] = 1
            fh_z[b, lj, li] = z
            fh_cost[b, lj, li] = c
            st = 1
        else:
            fh_status[b, lj, li] = 2
            st = 2
    if st == 2:
        return False, 0.0, 0.0
    z = float(fh_z[b, lj, li])
    dz = z - stance_z
    if dz > p[P_MAX_UP] + 1e-9 or -dz > p[P_MAX_DOWN] + 1e-9:
        return False, 0.0, 0.0
    if check_swing:
        limit = max(from_z, z) + p[P_STEP_OVER]
        if not swing_clear(swing, from_x, from_y, k * li + 0.5, k * lj + 0.5, limit):
            return False, 0.0, 0.0
    return True, z, float(fh_cost[b, lj, li]) + p[P_W_HEIGHT] * abs(dz)


@numba.njit(cache=True)
def footstep_astar(heights: np.ndarray, state: np.ndarray, swing: np.ndarray, fp_off: np.ndarray,
                   fp_n: np.ndarray, fh_status: np.ndarray, fh_z: np.ndarray, fh_cost: np.ndarray, k: int,
                   p: np.ndarray, trans: np.ndarray, trans_cost: np.ndarray, root_f: np.ndarray,
                   root_i: np.ndarray, root_succ: np.ndarray, seeds: np.ndarray, hgrid: np.ndarray,
                   use_grid: bool, index: np.ndarray, max_expansions: int, check_every: int
                   ) -> tuple[int, int, float, float, np.ndarray, np.ndarray, int, int, bool]:
    """Run the A*.

    Args:
        heights, state, swing: (ny, nx) window arrays (float32, uint8, float32).
        fp_off, fp_n: sole offsets (yaw_bins, m, 2) int32 and counts (yaw_bins,) int32.
        fh_status, fh_z, fh_cost: (yaw_bins, nly, nlx) lazily filled foothold grids.
        k: map cells per lattice cell.
        p: (N_PARAMS,) float64 parameters (``P_*`` indices); lengths in window cells, costs in cost units.
        trans: (2, yaw_bins, T, 3) int32 lattice offsets ``(di, dj, dbin)`` of each transition, by the NEW
            foot's side (0 left, 1 right) and the stance foot's yaw bin.
        trans_cost: (T,) float64 transition costs.
        root_f: (6,) float64 ``[stance x, y, z, swing x, y, z]`` of the start stance (window cells, metres).
        root_i: (3,) int32 ``[stance yaw bin, stance side, swing yaw bin]``.
        root_succ: (T, 3) int32 lattice ``(i, j, bin)`` of each transition from the exact start stance.
        seeds: (n, 3) int32 lattice ``(i, j, bin)`` of a previous plan's remaining footholds (alternating
            sides, the first swinging the start's swing foot).
        hgrid: (gy, gx) float64 heuristic grid [m] (used when ``use_grid``).
        index: (2, yaw_bins, nly, nlx) int32 all -1; restored to all -1 on return.
        max_expansions: expansion cap.
        check_every: expansions between wall-clock checks.

    Returns:
        (status, expansions, elapsed_s, cost, path_i (n, 4) int32 ``[i, j, bin, side]``, path_z (n,) float64,
        generated nodes, number of seed footholds accepted, whether the open list ran empty).
    """
    t0 = _now()
    nbins = fh_status.shape[0]
    ntrans = trans_cost.shape[0]
    cap = 4096
    nf = np.zeros((cap, 5), np.float64)
    ni = np.full((cap, 5), -1, np.int32)
    nc = np.zeros(cap, np.uint8)
    hf = np.empty(4096, np.float64)
    hn = np.empty(4096, np.int32)
    hsize = 0
    # node 0: the start's swing foot; node 1: its stance foot (the root)
    nf[0, F_X], nf[0, F_Y], nf[0, F_Z] = root_f[3], root_f[4], root_f[5]
    ni[0, I_B], ni[0, I_SIDE] = root_i[2], 1 - root_i[1]
    nc[0] = 1
    nf[1, F_X], nf[1, F_Y], nf[1, F_Z], nf[1, F_G] = root_f[0], root_f[1], root_f[2], 0.0
    ni[1, I_B], ni[1, I_SIDE], ni[1, I_PARENT] = root_i[0], root_i[1], 0
    nf[1, F_H] = _heuristic(0.5 * (root_f[0] + root_f[3]), 0.5 * (root_f[1] + root_f[4]), p, hgrid, use_grid)
    count = 2
    hf, hn, hsize = _heap_push(hf, hn, hsize, nf[1, F_H], 1)
    incumbent = -1
    best = -1
    best_h = math.inf
    best_g = math.inf
    gtol2 = p[P_GOAL_TOL] * p[P_GOAL_TOL]

    # seeds: re-validate the previous plan's remainder step by step, insert it as open states
    prev = 1
    n_seeds = 0
    for s in range(seeds.shape[0]):
        li, lj, b = seeds[s, 0], seeds[s, 1], seeds[s, 2] % nbins
        side = 1 - ni[prev, I_SIDE]
        tmatch = -1
        for t in range(ntrans):
            if prev == 1:
                if root_succ[t, 0] == li and root_succ[t, 1] == lj and root_succ[t, 2] % nbins == b:
                    tmatch = t
                    break
            else:
                pb = ni[prev, I_B]
                if (ni[prev, I_LI] + trans[side, pb, t, 0] == li and ni[prev, I_LJ] + trans[side, pb, t, 1] == lj
                        and (pb + trans[side, pb, t, 2]) % nbins == b):
                    tmatch = t
                    break
        if tmatch < 0:
            break
        if li < 0 or lj < 0 or lj >= index.shape[2] or li >= index.shape[3] or index[side, b, lj, li] >= 0:
            break
        par = ni[prev, I_PARENT]
        ok, z, c = _step(heights, state, swing, fp_off, fp_n, fh_status, fh_z, fh_cost, k, p, li, lj, b,
                         nf[prev, F_Z], nf[par, F_X], nf[par, F_Y], nf[par, F_Z], True)
        if not ok:
            break
        nf, ni, nc = _grow(nf, ni, nc, count)
        node = count
        count += 1
        x = k * li + 0.5
        y = k * lj + 0.5
        nf[node, F_X], nf[node, F_Y], nf[node, F_Z] = x, y, z
        nf[node, F_G] = nf[prev, F_G] + trans_cost[tmatch] + c
        ni[node, I_LI], ni[node, I_LJ], ni[node, I_B], ni[node, I_SIDE], ni[node, I_PARENT] = li, lj, b, side, prev
        nc[node] = 0
        mx = 0.5 * (x + nf[prev, F_X])
        my = 0.5 * (y + nf[prev, F_Y])
        h = _heuristic(mx, my, p, hgrid, use_grid)
        nf[node, F_H] = h
        index[side, b, lj, li] = node
        hf, hn, hsize = _heap_push(hf, hn, hsize, nf[node, F_G] + h, node)
        n_seeds += 1
        # a seed foothold with a valid successor is no dead end: a candidate for the best partial plan
        if prev != 1 and (nf[prev, F_H] < best_h or (nf[prev, F_H] == best_h and nf[prev, F_G] < best_g)):
            best, best_h, best_g = prev, nf[prev, F_H], nf[prev, F_G]
        ddx = mx - p[P_GOAL_X]
        ddy = my - p[P_GOAL_Y]
        if ddx * ddx + ddy * ddy <= gtol2:
            incumbent = node
            break
        prev = node

    expansions = 0
    result = -1
    timed_out = False
    while hsize > 0:
        node, hsize = _heap_pop(hf, hn, hsize)
        if nc[node]:
            continue
        nc[node] = 1
        expansions += 1
        par = ni[node, I_PARENT]
        x, y, z = nf[node, F_X], nf[node, F_Y], nf[node, F_Z]
        g = nf[node, F_G]
        mx = 0.5 * (x + nf[par, F_X])
        my = 0.5 * (y + nf[par, F_Y])
        ddx = mx - p[P_GOAL_X]
        ddy = my - p[P_GOAL_Y]
        if ddx * ddx + ddy * ddy <= gtol2:
            result = node
            break
        if expansions >= max_expansions:
            break
        if expansions % check_every == 0 and _now() - t0 > p[P_BUDGET_S]:
            timed_out = True
            break
        side = 1 - ni[node, I_SIDE]
        b0 = ni[node, I_B]
        li0 = ni[node, I_LI]
        lj0 = ni[node, I_LJ]
        fx, fy, fz = nf[par, F_X], nf[par, F_Y], nf[par, F_Z]
        has_successor = False
        for t in range(ntrans):
            if node == 1:
                li, lj, b = root_succ[t, 0], root_succ[t, 1], root_succ[t, 2] % nbins
            else:
                li = li0 + trans[side, b0, t, 0]
                lj = lj0 + trans[side, b0, t, 1]
                b = (b0 + trans[side, b0, t, 2]) % nbins
            if li < 0 or lj < 0 or lj >= index.shape[2] or li >= index.shape[3]:
                continue
            idx = index[side, b, lj, li]
            if idx >= 0 and nc[idx]:
                has_successor = True
                continue
            ok, zn, c = _step(heights, state, swing, fp_off, fp_n, fh_status, fh_z, fh_cost, k, p, li, lj, b,
                              z, fx, fy, fz, False)
            if not ok:
                continue
            gn = g + trans_cost[t] + c
            if idx >= 0 and gn >= nf[idx, F_G] - 1e-12:
                has_successor = True
                continue
            # the swing check last: it is the dearest test and depends on the parent, not on the cost
            if not swing_clear(swing, fx, fy, k * li + 0.5, k * lj + 0.5, max(fz, zn) + p[P_STEP_OVER]):
                continue
            has_successor = True
            if idx >= 0:
                nf[idx, F_G] = gn
                ni[idx, I_PARENT] = node
                # the midpoint (and so the heuristic) changes with the parent
                xn = k * li + 0.5
                yn = k * lj + 0.5
                hn_ = _heuristic(0.5 * (xn + x), 0.5 * (yn + y), p, hgrid, use_grid)
                nf[idx, F_H] = hn_
                hf, hn, hsize = _heap_push(hf, hn, hsize, gn + hn_, idx)
                continue
            nf, ni, nc = _grow(nf, ni, nc, count)
            new = count
            count += 1
            xn = k * li + 0.5
            yn = k * lj + 0.5
            nf[new, F_X], nf[new, F_Y], nf[new, F_Z], nf[new, F_G] = xn, yn, zn, gn
            ni[new, I_LI], ni[new, I_LJ], ni[new, I_B], ni[new, I_SIDE], ni[new, I_PARENT] = li, lj, b, side, node
            nc[new] = 0
            hn_ = _heuristic(0.5 * (xn + x), 0.5 * (yn + y), p, hgrid, use_grid)
            nf[new, F_H] = hn_
            index[side, b, lj, li] = new
            hf, hn, hsize = _heap_push(hf, hn, hsize, gn + hn_, new)
        # the best partial plan never ends in a dead end (a stance from which no step is feasible): the robot
        # would stand there for good, e.g. facing a wall with the swing foot on the wall's side
        if node != 1 and has_successor:
            h = nf[node, F_H]
            if h < best_h or (h == best_h and g < best_g):
                best, best_h, best_g = node, h, g

    status = STATUS_PARTIAL
    if incumbent >= 0 and (result < 0 or nf[incumbent, F_G] < nf[result, F_G]):
        result = incumbent
    if result >= 0:
        status = STATUS_COMPLETE
        end = result
    elif best >= 0:
        end = best
    else:
        status = STATUS_NO_PLAN
        end = -1
    n = 0
    cur = end
    while cur > 1:
        n += 1
        cur = ni[cur, I_PARENT]
    path_i = np.zeros((n, 4), np.int32)
    path_z = np.zeros(n, np.float64)
    cur = end
    for m in range(n - 1, -1, -1):
        path_i[m, 0], path_i[m, 1], path_i[m, 2], path_i[m, 3] = (ni[cur, I_LI], ni[cur, I_LJ], ni[cur, I_B],
                                                                  ni[cur, I_SIDE])
        path_z[m] = nf[cur, F_Z]
        cur = ni[cur, I_PARENT]
    cost = nf[end, F_G] if end >= 0 else 0.0
    if end == 1:
        cost = 0.0
    for m in range(2, count):
        index[ni[m, I_SIDE], ni[m, I_B], ni[m, I_LJ], ni[m, I_LI]] = -1
    elapsed = _now() - t0
    exhausted = hsize == 0 and result < 0 and not timed_out
    return status, expansions, elapsed, cost, path_i, path_z, count, n_seeds, exhausted
