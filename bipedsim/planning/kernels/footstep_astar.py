"""The compiled footstep A* (numba): the hot loop of the low tier.

Coordinates are continuous map-cell coordinates of the planning window (a point ``(x, y)`` lies in window
cell ``(floor(x), floor(y))``); lattice point ``(i, j)`` is at ``(k*i + 0.5, k*j + 0.5)``.

A search state is the foot just placed (lattice point, yaw bin, side); the other foot, which swings next,
stands where the state's parent placed it. Node 0 is that other foot for the start (never expanded), node 1
the start's stance foot (the root; its successors come precomputed from its exact pose).

The search is made of four parts: successor generation (:func:`successor`: the lattice pose a transition
leads to), foothold evaluation (:func:`place_foot`: the lazily filled foothold grids, the height limits and
the swing check of :mod:`bipedsim.planning.kernels.foothold`), seeding with a previous plan (:func:`seed`) and
the search loop (:func:`footstep_astar`, which expands nodes and ends with :func:`extract_path`).

The expansion is written out in the search loop, with the window's arrays read once before it, and applies
the rules of :func:`successor`, :func:`place_foot` and :func:`bipedsim.planning.kernels.body.body_clear`
inline: numba counts references of every array read from a tuple or passed to a function, and that
bookkeeping cost about a fifth of the search's time when done for each of the ~19 transitions per expansion.
The yaw bin varies fastest in the foothold grids and the node index: successors of a node share lattice
points, and so cache lines.

Data structures: node arrays grown by doubling, the shared binary min-heap
(:mod:`bipedsim.planning.kernels.heap`) on ``f = g + h`` with lazy deletion, and a dense
``index[side, j, i, yaw bin]`` (int32, -1 = never generated) over the window lattice for duplicate detection;
the search resets the entries it set before returning.
"""

from __future__ import annotations

import math
import time
from typing import NamedTuple

import numba
import numpy as np

from bipedsim.planning.kernels.body import body_bin, body_clear
from bipedsim.planning.kernels.foothold import FH_BAD, FH_OK, FH_UNSEEN, eval_foothold, swing_clear
from bipedsim.planning.kernels.heap import heap_new, heap_pop, heap_push, heap_reserve

STATUS_COMPLETE = 0
STATUS_PARTIAL = 1
STATUS_NO_PLAN = 2

# Columns of the node arrays.
F_X, F_Y, F_Z, F_G, F_H = 0, 1, 2, 3, 4
I_LI, I_LJ, I_B, I_SIDE, I_PARENT = 0, 1, 2, 3, 4

# Node states (``nc``): open (or never expanded), closed this round, closed and improved since (the anytime
# search's INCONS list), expanded in an earlier anytime round and not reopened since.
_OPEN, _CLOSED, _INCONS, _SETTLED = 0, 1, 2, 3

#: Initial capacity of the node arrays and the heap.
_INITIAL_NODES = 4096


class SearchParams(NamedTuple):
    """The scalar settings of one search; lengths in window cells unless a unit is named, costs in cost units.

    Attributes:
        support_tol_m: a sole cell supports the foot within this of the foothold height [m].
        min_support: least supported fraction of the sole.
        max_unknown: largest unknown fraction of the sole.
        support_weight: cost per unsupported fraction of the sole.
        roughness_weight: cost per metre of mean gap under the sole.
        height_change_weight: cost per metre of height change from the stance foot.
        max_step_up_m, max_step_down_m: height limits of a step [m] (the robot's; ``step_limits`` per transition).
        step_over_height_m: highest terrain a swing may pass above the higher foothold [m] (the robot's).
        goal_x, goal_y: the goal for the feet's midpoint.
        goal_tol: goal radius.
        h_scale: heuristic cost per window cell of remaining distance (weight included).
        h_unreachable: heuristic added where the grid says unreachable.
        budget_s: wall-clock budget of the search [s]; ``inf``: the clock is never read for a cap.
        grid_off_x, grid_off_y: the heuristic grid's origin in window cells.
        grid_ratio: heuristic grid cells per window cell.
        grid_inv_cell: 1 / window cell size [1/m] (heuristic metres -> window cells).
        cell_size_m: window cell size [m].
        max_slope_rad: steepest plane a sole may rest on [rad].
        slope_weight: cost per radian of slope of the resting plane.
        bump_weight: cost per metre of the largest bump under the sole.
        step_limits: (T, 3) float64 ``[max_step_up_m, max_step_down_m, clearance_m]`` of each transition.
    """

    support_tol_m: float
    min_support: float
    max_unknown: float
    support_weight: float
    roughness_weight: float
    height_change_weight: float
    max_step_up_m: float
    max_step_down_m: float
    step_over_height_m: float
    goal_x: float
    goal_y: float
    goal_tol: float
    h_scale: float
    h_unreachable: float
    budget_s: float
    grid_off_x: float
    grid_off_y: float
    grid_ratio: float
    grid_inv_cell: float
    cell_size_m: float
    max_slope_rad: float
    slope_weight: float
    bump_weight: float
    step_limits: np.ndarray


class WindowArrays(NamedTuple):
    """The arrays of one planning window (:class:`bipedsim.planning.footsteps.terrain.TerrainModel`).

    Attributes:
        heights: (ny, nx) float32 heights [m]; state: (ny, nx) uint8 cell states; swing: (ny, nx) float32 swing grid.
        fp_off: (yaw_bins, m, 2) int32 sole offsets; fp_n: (yaw_bins,) int32 counts.
        fh_status: (nly, nlx, yaw_bins) int8 lazily filled foothold states (FH_UNSEEN / FH_OK / FH_BAD); the yaw
            bin varies fastest, so that the successors of a node, which share lattice points, share cache lines.
        fh_z: (nly, nlx, yaw_bins) float32 foothold heights [m]; fh_cost: same shape, float32 location costs.
        k: map cells per lattice cell.
        body: (body_bins, ny, nx) float32 body grid (:mod:`bipedsim.planning.kernels.body`).
    """

    heights: np.ndarray
    state: np.ndarray
    swing: np.ndarray
    fp_off: np.ndarray
    fp_n: np.ndarray
    fh_status: np.ndarray
    fh_z: np.ndarray
    fh_cost: np.ndarray
    k: int
    body: np.ndarray


@numba.njit(cache=True)
def _now() -> float:
    with numba.objmode(t="float64"):
        t = time.perf_counter()
    return t


@numba.njit(cache=True)
def _reserve_nodes(nf: np.ndarray, ni: np.ndarray, nc: np.ndarray, count: int,
                   room: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Node arrays with space for ``room`` more nodes (doubled until they fit)."""
    cap = nf.shape[0]
    if count + room <= cap:
        return nf, ni, nc
    while count + room > cap:
        cap *= 2
    f2 = np.empty((cap, nf.shape[1]), np.float64)
    i2 = np.empty((cap, ni.shape[1]), np.int32)
    c2 = np.zeros(cap, np.uint8)
    f2[:count] = nf[:count]
    i2[:count] = ni[:count]
    c2[:count] = nc[:count]
    return f2, i2, c2


@numba.njit(cache=True, inline="always")
def heuristic(mx: float, my: float, p: SearchParams, hgrid: np.ndarray, use_grid: bool) -> float:
    """Heuristic in cost units at feet midpoint ``(mx, my)`` (window cells).

    With ``use_grid`` the grid's metres (minus the goal tolerance), else the straight line to the goal; grid
    cells that are unreachable (or off the grid) cost ``h_unreachable`` plus the straight line.
    """
    if use_grid:
        gx = int(math.floor((mx - p.grid_off_x) / p.grid_ratio))
        gy = int(math.floor((my - p.grid_off_y) / p.grid_ratio))
        v = math.inf
        if 0 <= gy < hgrid.shape[0] and 0 <= gx < hgrid.shape[1]:
            v = hgrid[gy, gx]
        if not math.isfinite(v):
            dx = mx - p.goal_x
            dy = my - p.goal_y
            return p.h_unreachable + p.h_scale * math.sqrt(dx * dx + dy * dy)
        d = v * p.grid_inv_cell - p.goal_tol
    else:
        dx = mx - p.goal_x
        dy = my - p.goal_y
        d = math.sqrt(dx * dx + dy * dy) - p.goal_tol
    if d < 0.0:
        d = 0.0
    return p.h_scale * d


@numba.njit(cache=True)
def fill_foothold(w: WindowArrays, p: SearchParams, li: int, lj: int, b: int) -> np.int8:
    """Evaluate the foothold at lattice ``(li, lj, b)`` (in the lattice, ``b`` in range) into the foothold grids.

    Returns:
        its state, :data:`FH_OK` or :data:`FH_BAD`.
    """
    ok, z, c = eval_foothold(w.heights, w.state, w.k * li, w.k * lj, b, w.fp_off, w.fp_n, p.support_tol_m,
                             p.min_support, p.max_unknown, p.support_weight, p.roughness_weight, p.cell_size_m,
                             p.max_slope_rad, p.slope_weight, p.bump_weight)
    if ok:
        w.fh_status[lj, li, b] = FH_OK
        w.fh_z[lj, li, b] = z
        w.fh_cost[lj, li, b] = c
        return FH_OK
    w.fh_status[lj, li, b] = FH_BAD
    return FH_BAD


@numba.njit(cache=True)
def place_foot(w: WindowArrays, p: SearchParams, li: int, lj: int, b: int, stance_z: float, from_x: float,
               from_y: float, from_z: float, check_swing: bool, t: int) -> tuple[bool, float, float]:
    """Foothold evaluation: place a foot at lattice ``(li, lj, b)`` by transition ``t`` (its step limits).

    The stance foot stands at height ``stance_z``; the swing foot comes from ``(from_x, from_y, from_z)``
    (swing check only when ``check_swing``). The foothold grids are filled on first use. (The search loop of
    :func:`footstep_astar` applies the same rules inline, with the swing check after the body check.)

    Returns:
        (ok, z_m, cost): cost is the location cost plus the height change's, without the transition's own.
    """
    nb = w.fh_status.shape[2]
    if li < 0 or lj < 0 or lj >= w.fh_status.shape[0] or li >= w.fh_status.shape[1]:
        return False, 0.0, 0.0
    b = b % nb
    st = w.fh_status[lj, li, b]
    if st == FH_UNSEEN:
        st = fill_foothold(w, p, li, lj, b)
    if st == FH_BAD:
        return False, 0.0, 0.0
    z = float(w.fh_z[lj, li, b])
    dz = z - stance_z
    if dz > p.step_limits[t, 0] + 1e-9 or -dz > p.step_limits[t, 1] + 1e-9:
        return False, 0.0, 0.0
    if check_swing:
        limit = max(from_z, z) + p.step_limits[t, 2]
        if not swing_clear(w.swing, from_x, from_y, w.k * li + 0.5, w.k * lj + 0.5, limit):
            return False, 0.0, 0.0
    return True, z, float(w.fh_cost[lj, li, b]) + p.height_change_weight * abs(dz)


@numba.njit(cache=True, inline="always")
def successor(trans: np.ndarray, root_succ: np.ndarray, nbins: int, node: int, side: int, b0: int, li0: int,
              lj0: int, t: int) -> tuple[int, int, int]:
    """Successor generation: the lattice pose ``(i, j, bin)`` transition ``t`` leads to from ``node``.

    The root (node 1) takes its successors from ``root_succ`` (its exact pose); other nodes add the lattice
    offsets ``trans[side, b0, t]`` of the new foot's ``side`` to their own pose ``(li0, lj0, b0)``.
    """
    if node == 1:
        return root_succ[t, 0], root_succ[t, 1], root_succ[t, 2] % nbins
    return li0 + trans[side, b0, t, 0], lj0 + trans[side, b0, t, 1], (b0 + trans[side, b0, t, 2]) % nbins


@numba.njit(cache=True)
def seed(w: WindowArrays, p: SearchParams, nf: np.ndarray, ni: np.ndarray, nc: np.ndarray, count: int,
         keys: np.ndarray, items: np.ndarray, hsize: int, trans: np.ndarray, trans_cost: np.ndarray,
         root_succ: np.ndarray, seeds: np.ndarray, hgrid: np.ndarray, use_grid: bool,
         index: np.ndarray) -> tuple[int, int, int, int, float, float, int]:
    """Re-validate a previous plan's remainder step by step from the root and open its valid prefix.

    The node arrays and the heap must have room for ``len(seeds)`` more entries.

    Returns:
        (count, hsize, incumbent node (-1: none reached the goal), best partial node (-1: none), its
        heuristic, its cost, seed footholds accepted).
    """
    nbins = w.fh_status.shape[2]
    ntrans = trans_cost.shape[0]
    incumbent = -1
    best = -1
    best_h = math.inf
    best_g = math.inf
    gtol2 = p.goal_tol * p.goal_tol
    prev = 1
    n_seeds = 0
    for s in range(seeds.shape[0]):
        li, lj, b = seeds[s, 0], seeds[s, 1], seeds[s, 2] % nbins
        side = 1 - ni[prev, I_SIDE]
        tmatch = -1
        for t in range(ntrans):
            ti, tj, tb = successor(trans, root_succ, nbins, prev, side, ni[prev, I_B], ni[prev, I_LI],
                                   ni[prev, I_LJ], t)
            if ti == li and tj == lj and tb == b:
                tmatch = t
                break
        if tmatch < 0:
            break
        if li < 0 or lj < 0 or lj >= index.shape[1] or li >= index.shape[2] or index[side, lj, li, b] >= 0:
            break
        par = ni[prev, I_PARENT]
        ok, z, c = place_foot(w, p, li, lj, b, nf[prev, F_Z], nf[par, F_X], nf[par, F_Y], nf[par, F_Z], True,
                              tmatch)
        if not ok:
            break
        x = w.k * li + 0.5
        y = w.k * lj + 0.5
        if not body_clear(w.body, nf[prev, F_X], nf[prev, F_Y], nf[prev, F_Z], ni[prev, I_B], x, y, z, b, nbins):
            break
        node = count
        count += 1
        nf[node, F_X], nf[node, F_Y], nf[node, F_Z] = x, y, z
        nf[node, F_G] = nf[prev, F_G] + trans_cost[tmatch] + c
        ni[node, I_LI], ni[node, I_LJ], ni[node, I_B], ni[node, I_SIDE], ni[node, I_PARENT] = li, lj, b, side, prev
        nc[node] = 0
        mx = 0.5 * (x + nf[prev, F_X])
        my = 0.5 * (y + nf[prev, F_Y])
        h = heuristic(mx, my, p, hgrid, use_grid)
        nf[node, F_H] = h
        index[side, lj, li, b] = node
        hsize = heap_push(keys, items, hsize, nf[node, F_G] + h, node)
        n_seeds += 1
        # a seed foothold with a valid successor is no dead end: a candidate for the best partial plan
        if prev != 1 and (nf[prev, F_H] < best_h or (nf[prev, F_H] == best_h and nf[prev, F_G] < best_g)):
            best, best_h, best_g = prev, nf[prev, F_H], nf[prev, F_G]
        ddx = mx - p.goal_x
        ddy = my - p.goal_y
        if ddx * ddx + ddy * ddy <= gtol2:
            incumbent = node
            break
        prev = node
    return count, hsize, incumbent, best, best_h, best_g, n_seeds


@numba.njit(cache=True)
def extract_path(nf: np.ndarray, ni: np.ndarray, end: int) -> tuple[np.ndarray, np.ndarray]:
    """The footholds from the root to node ``end`` (none for ``end`` <= 1).

    Returns:
        path_i: (n, 4) int32 ``[i, j, bin, side]``; path_z: (n,) float64 heights [m].
    """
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
    return path_i, path_z


@numba.njit(cache=True)
def footstep_astar(w: WindowArrays, p: SearchParams, trans: np.ndarray, trans_cost: np.ndarray,
                   root_f: np.ndarray, root_i: np.ndarray, root_succ: np.ndarray, seeds: np.ndarray,
                   hgrid: np.ndarray, use_grid: bool, index: np.ndarray, max_expansions: int, check_every: int,
                   eps0: float = 1.0, eps_step: float = 0.5
                   ) -> tuple[int, int, float, float, np.ndarray, np.ndarray, int, int, bool, float]:
    """Run the A*, or with ``eps0`` > 1 the anytime search (ARA*, Likhachev et al. 2003).

    The anytime search runs rounds of weighted A* on the keys ``g + eps * h``, from ``eps = eps0`` down by
    ``eps_step`` to 1, reusing the search between rounds: a round stops once no open key is below the best
    goal's cost; nodes improved after their expansion are kept (INCONS) and reopened with the open list under
    the next, lower ``eps``. It stops at ``eps = 1``, when the open list runs empty, or when the budget is
    spent, returning the best complete plan found (else the best partial plan, as plain A*).

    Args:
        w: the window's arrays (the foothold grids are filled as the search needs them).
        p: the search's settings.
        trans: (2, yaw_bins, T, 3) int32 lattice offsets ``(di, dj, dbin)`` of each transition, by the NEW
            foot's side (0 left, 1 right) and the stance foot's yaw bin.
        trans_cost: (T,) float64 transition costs.
        root_f: (6,) float64 ``[stance x, y, z, swing x, y, z]`` of the start stance (window cells, metres).
        root_i: (3,) int32 ``[stance yaw bin, stance side, swing yaw bin]``.
        root_succ: (T, 3) int32 lattice ``(i, j, bin)`` of each transition from the exact start stance.
        seeds: (n, 3) int32 lattice ``(i, j, bin)`` of a previous plan's remaining footholds (alternating
            sides, the first swinging the start's swing foot).
        hgrid: (gy, gx) float64 heuristic grid [m] (used when ``use_grid``).
        use_grid: look the heuristic up in ``hgrid``; else the straight line to the goal.
        index: (2, nly, nlx, yaw_bins) int32 all -1; restored to all -1 on return.
        max_expansions: expansion cap.
        check_every: expansions between wall-clock checks (when ``p.budget_s`` is finite).
        eps0: the anytime search's first inflation of the heuristic (1: plain A*, one round).
        eps_step: its decrease per round.

    Returns:
        (status, expansions, elapsed_s, cost, path_i (n, 4) int32 ``[i, j, bin, side]``, path_z (n,) float64,
        generated nodes, number of seed footholds accepted, whether the open list ran empty, bound): ``bound``
        is the suboptimality bound of a complete plan relative to the heuristic as given (``cost <= bound *``
        the optimal cost when ``h`` never overestimates; plain A*: 1), ``inf`` for a partial plan.
    """
    t0 = _now()
    clocked = math.isfinite(p.budget_s)
    ntrans = trans_cost.shape[0]
    nf = np.zeros((_INITIAL_NODES, 5), np.float64)
    ni = np.full((_INITIAL_NODES, 5), -1, np.int32)
    nc = np.zeros(_INITIAL_NODES, np.uint8)
    keys, items = heap_new(_INITIAL_NODES)
    # node 0: the start's swing foot; node 1: its stance foot (the root)
    nf[0, F_X], nf[0, F_Y], nf[0, F_Z] = root_f[3], root_f[4], root_f[5]
    ni[0, I_B], ni[0, I_SIDE] = root_i[2], 1 - root_i[1]
    nc[0] = 1
    nf[1, F_X], nf[1, F_Y], nf[1, F_Z], nf[1, F_G] = root_f[0], root_f[1], root_f[2], 0.0
    ni[1, I_B], ni[1, I_SIDE], ni[1, I_PARENT] = root_i[0], root_i[1], 0
    nf[1, F_H] = heuristic(0.5 * (root_f[0] + root_f[3]), 0.5 * (root_f[1] + root_f[4]), p, hgrid, use_grid)
    count = 2
    hsize = heap_push(keys, items, 0, nf[1, F_H], 1)
    gtol2 = p.goal_tol * p.goal_tol

    nf, ni, nc = _reserve_nodes(nf, ni, nc, count, seeds.shape[0])
    keys, items = heap_reserve(keys, items, hsize, seeds.shape[0])
    count, hsize, incumbent, best, best_h, best_g, n_seeds = seed(
        w, p, nf, ni, nc, count, keys, items, hsize, trans, trans_cost, root_succ, seeds, hgrid, use_grid, index)

    expansions = 0
    result = -1
    timed_out = False
    capped = False
    anytime = eps0 > 1.0
    eps = eps0
    bound = math.inf
    if anytime:
        # seeding pushed with unweighted keys: re-key the open list under eps0
        hsize = 0
        for m in range(1, count):
            if nc[m] == _OPEN:
                hsize = heap_push(keys, items, hsize, nf[m, F_G] + eps * nf[m, F_H], m)
    g_inc = nf[incumbent, F_G] if incumbent >= 0 else math.inf
    # the arrays and settings of the expansion loop as locals, read once: an array read from a tuple, or passed
    # to a function, inside the loop costs reference counting on every expansion
    nbins = w.fh_status.shape[2]
    k = w.k
    fh_status, fh_z, fh_cost, body, swing = w.fh_status, w.fh_z, w.fh_cost, w.body, w.swing
    step_limits = p.step_limits
    hcw = p.height_change_weight
    nli, nlj = index.shape[2], index.shape[1]
    body_bins, body_ny, body_nx = body.shape
    swing_ny, swing_nx = swing.shape
    while True:
        while hsize > 0:
            if anytime and keys[0] >= g_inc:
                break
            node, hsize = heap_pop(keys, items, hsize)
            if nc[node] != _OPEN:
                continue
            nc[node] = _CLOSED
            expansions += 1
            par = ni[node, I_PARENT]
            g = nf[node, F_G]
            ddx = 0.5 * (nf[node, F_X] + nf[par, F_X]) - p.goal_x
            ddy = 0.5 * (nf[node, F_Y] + nf[par, F_Y]) - p.goal_y
            if ddx * ddx + ddy * ddy <= gtol2:
                if not anytime:
                    result = node
                    break
                if g < g_inc:
                    incumbent, g_inc = node, g
                continue
            if expansions >= max_expansions:
                capped = True
                break
            if clocked and expansions % check_every == 0 and _now() - t0 > p.budget_s:
                timed_out = True
                break
            if count + ntrans > nf.shape[0]:
                nf, ni, nc = _reserve_nodes(nf, ni, nc, count, ntrans)
            if hsize + ntrans > keys.shape[0]:
                keys, items = heap_reserve(keys, items, hsize, ntrans)
            # the expansion: generate, evaluate and open (or improve) the successors of ``node``
            x, y, z = nf[node, F_X], nf[node, F_Y], nf[node, F_Z]
            side = 1 - ni[node, I_SIDE]
            b0 = ni[node, I_B]
            li0 = ni[node, I_LI]
            lj0 = ni[node, I_LJ]
            fx, fy, fz = nf[par, F_X], nf[par, F_Y], nf[par, F_Z]
            has_successor = False
            for t in range(ntrans):
                # :func:`successor`, written out (an inlined call with array arguments costs reference counting)
                if node == 1:
                    li, lj, b = root_succ[t, 0], root_succ[t, 1], root_succ[t, 2] % nbins
                else:
                    li, lj = li0 + trans[side, b0, t, 0], lj0 + trans[side, b0, t, 1]
                    b = (b0 + trans[side, b0, t, 2]) % nbins
                if li < 0 or lj < 0 or lj >= nlj or li >= nli:
                    continue
                idx = index[side, lj, li, b]
                xn = k * li + 0.5
                yn = k * lj + 0.5
                closed = idx >= 0 and (nc[idx] == _CLOSED or nc[idx] == _INCONS)
                # :func:`body_clear` written out below: the body cell at the feet's midpoint, clamped to the window
                mcx = min(max(int(math.floor(0.5 * (x + xn))), 0), body_nx - 1)
                mcy = min(max(int(math.floor(0.5 * (y + yn))), 0), body_ny - 1)
                bb = body_bin(b0, b, nbins, body_bins)
                if closed and not anytime:
                    has_successor = has_successor or body[bb, mcy, mcx] <= max(z, nf[idx, F_Z]) + 1e-9
                    continue
                # the foothold (:func:`place_foot` without the swing check, which comes last)
                fst = fh_status[lj, li, b]
                if fst == FH_UNSEEN:
                    fst = fill_foothold(w, p, li, lj, b)
                if fst == FH_BAD:
                    continue
                zn = float(fh_z[lj, li, b])
                dz = zn - z
                if dz > step_limits[t, 0] + 1e-9 or -dz > step_limits[t, 1] + 1e-9:
                    continue
                c = float(fh_cost[lj, li, b]) + hcw * abs(dz)
                # the body of the new stance (feet at the node and the new foothold) clear of walls and tall obstacles
                if not body[bb, mcy, mcx] <= max(z, zn) + 1e-9:
                    continue
                gn = g + trans_cost[t] + c
                if idx >= 0 and gn >= nf[idx, F_G] - 1e-12:
                    has_successor = True
                    continue
                # the swing check last: it is the dearest test and depends on the parent, not on the cost
                # :func:`swing_clear` written out (samples at most a cell apart, off the grid blocked)
                limit = max(fz, zn) + step_limits[t, 2]
                sdx = xn - fx
                sdy = yn - fy
                ns = max(1, int(math.ceil(math.sqrt(sdx * sdx + sdy * sdy))))
                clear = True
                for q in range(ns + 1):
                    u = q / ns
                    sx = int(math.floor(fx + sdx * u))
                    sy = int(math.floor(fy + sdy * u))
                    if sx < 0 or sy < 0 or sx >= swing_nx or sy >= swing_ny or swing[sy, sx] > limit:
                        clear = False
                        break
                if not clear:
                    continue
                has_successor = True
                # the midpoint (and so the heuristic) changes with the parent
                hn = heuristic(0.5 * (xn + x), 0.5 * (yn + y), p, hgrid, use_grid)
                if idx >= 0:
                    nf[idx, F_G] = gn
                    ni[idx, I_PARENT] = node
                    nf[idx, F_H] = hn
                    if closed:
                        nc[idx] = _INCONS
                    else:
                        nc[idx] = _OPEN
                        hsize = heap_push(keys, items, hsize, gn + eps * hn, idx)
                    continue
                new = count
                count += 1
                nf[new, F_X], nf[new, F_Y], nf[new, F_Z], nf[new, F_G] = xn, yn, zn, gn
                ni[new, I_LI], ni[new, I_LJ], ni[new, I_B], ni[new, I_SIDE], ni[new, I_PARENT] = li, lj, b, side, node
                nc[new] = 0
                nf[new, F_H] = hn
                index[side, lj, li, b] = new
                hsize = heap_push(keys, items, hsize, gn + eps * hn, new)
            # the best partial plan never ends in a dead end (a stance from which no step is feasible): the
            # robot would stand there for good, e.g. facing a wall with the swing foot on the wall's side
            if node != 1 and has_successor:
                h = nf[node, F_H]
                if h < best_h or (h == best_h and g < best_g):
                    best, best_h, best_g = node, h, g
        if not anytime:
            if result >= 0:
                bound = 1.0
            break
        if incumbent >= 0 and not (timed_out or capped):
            # ARA*'s bound after a whole round: its eps, or better, the incumbent's cost over the least
            # unweighted f left in the open and inconsistent nodes (an interrupted round keeps the last bound)
            f_min = math.inf
            for m in range(1, count):
                if nc[m] == _OPEN or nc[m] == _INCONS:
                    f = nf[m, F_G] + nf[m, F_H]
                    if f < f_min:
                        f_min = f
            round_bound = eps
            if f_min >= g_inc:
                round_bound = 1.0
            elif f_min > 0.0:
                round_bound = min(eps, g_inc / f_min)
            bound = min(bound, round_bound)
        if timed_out or capped or eps <= 1.0 or incumbent < 0:
            break
        eps = max(1.0, eps - eps_step)
        hsize = 0
        for m in range(1, count):
            st = nc[m]
            if st == _OPEN or st == _INCONS:  # noqa: SIM109 (numba: plain comparisons)
                nc[m] = _OPEN
                hsize = heap_push(keys, items, hsize, nf[m, F_G] + eps * nf[m, F_H], m)
            elif st == _CLOSED:
                nc[m] = _SETTLED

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
    path_i, path_z = extract_path(nf, ni, end)
    cost = nf[end, F_G] if end > 1 else 0.0
    for m in range(2, count):
        index[ni[m, I_SIDE], ni[m, I_LJ], ni[m, I_LI], ni[m, I_B]] = -1
    elapsed = _now() - t0
    exhausted = hsize == 0 and result < 0 and not timed_out and (not anytime or incumbent < 0)
    return status, expansions, elapsed, cost, path_i, path_z, count, n_seeds, exhausted, bound
