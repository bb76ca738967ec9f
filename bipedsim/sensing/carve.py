"""Free-space carving: a ray that passes below a cell's stored height proves that height is stale.

Without it, a cell keeps the height of an obstacle that has since gone until a ray happens to end in that
very cell; with it, every ray that flies through where the obstacle was clears it. Carved cells become
UNKNOWN (the ray only bounds their height from above); hits of the same scan then refill them.

Rays sample every 0.7 cells; a stretch of samples that passes above the highest stored height of the blocks
of cells around it cannot carve, and is skipped without testing its samples (the same cells are carved).
"""

from __future__ import annotations

import numba
import numpy as np

from bipedsim.sensing.heightmap import UNKNOWN, HeightMap

#: A ray must pass this far below a cell's stored height to carve it [m] (absorbs edge cells and noise).
CARVE_MARGIN_M = 0.03
#: ... plus this many standard deviations of the cell's height estimate (noisy sensing).
CARVE_SIGMAS = 3.0


#: Side of the square blocks of cells whose highest stored height lets a stretch of a ray skip its samples.
_BLOCK = 8


@numba.njit(cache=True, nogil=True)
def _block_ceiling(heights: np.ndarray, state: np.ndarray, gx0: int, gy0: int, gx1: int, gy1: int) -> np.ndarray:
    """(nby, nbx) float64: the highest stored height among seen cells of each block of cells ``[gx0, gx1) x
    [gy0, gy1)`` and its 8 neighbour blocks (-inf where none is seen)."""
    nbx = (gx1 - gx0 + _BLOCK - 1) // _BLOCK
    nby = (gy1 - gy0 + _BLOCK - 1) // _BLOCK
    top = np.full((nby, nbx), -np.inf)
    for iy in range(gy0, gy1):
        by = (iy - gy0) // _BLOCK
        for ix in range(gx0, gx1):
            if state[iy, ix] != 0:
                h = float(heights[iy, ix])
                bx = (ix - gx0) // _BLOCK
                if h > top[by, bx]:
                    top[by, bx] = h
    out = np.full((nby, nbx), -np.inf)
    for by in range(nby):
        for bx in range(nbx):
            m = -np.inf
            for qy in range(max(0, by - 1), min(nby, by + 2)):
                for qx in range(max(0, bx - 1), min(nbx, bx + 2)):
                    if top[qy, qx] > m:
                        m = top[qy, qx]
            out[by, bx] = m
    return out


@numba.njit(cache=True, nogil=True)
def _carve(heights: np.ndarray, state: np.ndarray, variance: np.ndarray, x0: float, y0: float, cell: float,
           origins: np.ndarray, points: np.ndarray, margin: float, sigmas: float) -> int:
    ny, nx = heights.shape
    step = 0.7 * cell
    carved = 0
    # the cells the rays can reach, and the ceiling of the blocks around each (carving only lowers it)
    lo_x, lo_y, hi_x, hi_y = np.inf, np.inf, -np.inf, -np.inf
    for r in range(points.shape[0]):
        for q in (origins[r], points[r]):
            lo_x, hi_x = min(lo_x, q[0]), max(hi_x, q[0])
            lo_y, hi_y = min(lo_y, q[1]), max(hi_y, q[1])
    gx0 = min(max(int(np.floor((lo_x - x0) / cell)) - 1, 0), nx)
    gy0 = min(max(int(np.floor((lo_y - y0) / cell)) - 1, 0), ny)
    gx1 = max(min(int(np.floor((hi_x - x0) / cell)) + 2, nx), gx0)
    gy1 = max(min(int(np.floor((hi_y - y0) / cell)) + 2, ny), gy0)
    ceiling = _block_ceiling(heights, state, gx0, gy0, gx1, gy1)
    nby, nbx = ceiling.shape
    for r in range(points.shape[0]):
        ox, oy, oz = origins[r, 0], origins[r, 1], origins[r, 2]
        dx, dy, dz = points[r, 0] - ox, points[r, 1] - oy, points[r, 2] - oz
        length = np.sqrt(dx * dx + dy * dy + dz * dz)
        horizontal = np.sqrt(dx * dx + dy * dy)
        if horizontal < cell:
            continue
        # stop one cell short (horizontally) of the hit so the hit's own cell is never carved
        t_end = 1.0 - cell / horizontal
        n = int(length * t_end / step)
        # stretches of samples that stay within 0.8 blocks of their middle sample, so within the 3 x 3 blocks
        # around its block: a stretch whose lowest ray height lies above those blocks' ceiling carves nothing
        stretch = max(1, int(1.6 * _BLOCK * cell * length / (step * horizontal)))
        ka = 0
        while ka < n:
            kb = min(n, ka + stretch)
            km = (ka + kb - 1) // 2
            t = (km + 0.5) * step / length
            bx = (int(np.floor((ox + t * dx - x0) / cell)) - gx0) // _BLOCK
            by = (int(np.floor((oy + t * dy - y0) / cell)) - gy0) // _BLOCK
            if 0 <= bx < nbx and 0 <= by < nby:
                # the ray's height plus margin at the stretch's ends, as the test below computes it (monotonic)
                za = oz + ((ka + 0.5) * step / length) * dz + margin
                zb = oz + ((kb - 1 + 0.5) * step / length) * dz + margin
                if ceiling[by, bx] <= min(za, zb):
                    ka = kb
                    continue
            for k in range(ka, kb):
                t = (k + 0.5) * step / length
                ix = int(np.floor((ox + t * dx - x0) / cell))
                iy = int(np.floor((oy + t * dy - y0) / cell))
                if ix < 0 or iy < 0 or ix >= nx or iy >= ny:
                    continue
                if state[iy, ix] != 0 and heights[iy, ix] > oz + t * dz + margin + sigmas * np.sqrt(variance[iy, ix]):
                    state[iy, ix] = 0
                    heights[iy, ix] = 0.0
                    variance[iy, ix] = 0.0
                    carved += 1
            ka = kb
    return carved


def carve_free_space(heightmap: HeightMap, origins_xyz: np.ndarray, points_xyz: np.ndarray,
                     margin_m: float = CARVE_MARGIN_M) -> int:
    """Clear cells whose stored height lies above a ray that flew through them.

    Args:
        heightmap: the map to update in place.
        origins_xyz: (n, 3) or (3,) float ray origins [m].
        points_xyz: (n, 3) float hit points [m].
        margin_m: how far below the stored height a ray must pass.

    Returns:
        number of cells set back to UNKNOWN.
    """
    pts = np.ascontiguousarray(points_xyz, dtype=np.float64).reshape(-1, 3)
    org = np.ascontiguousarray(np.broadcast_to(origins_xyz, pts.shape), dtype=np.float64)
    if len(pts) == 0:
        return 0
    frame = heightmap.frame
    carved = _carve(heightmap.heights_m, heightmap.state, heightmap.variance_m2, frame.origin_xy[0],
                    frame.origin_xy[1], frame.cell_size_m, org, pts, margin_m, CARVE_SIGMAS)
    assert UNKNOWN == 0
    if carved:
        heightmap.version += 1
    return int(carved)
