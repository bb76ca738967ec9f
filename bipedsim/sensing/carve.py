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
from bipedsim.sensing.tiled_heightmap import TiledHeightMap

#: A ray must pass this far below a cell's stored height to carve it [m] (absorbs edge cells and noise).
CARVE_MARGIN_M = 0.03
#: ... plus this many standard deviations of the cell's height estimate (noisy sensing).
CARVE_SIGMAS = 3.0


#: Side of the square blocks of cells whose highest stored height lets a stretch of a ray skip its samples.
_BLOCK = 8


@numba.njit(cache=True, nogil=True)
def _block_ceiling(heights: np.ndarray, state: np.ndarray) -> np.ndarray:
    """(nby, nbx) float64: the highest stored height among the seen cells of each block of cells of the arrays
    and its 8 neighbour blocks (-inf where none is seen)."""
    ny, nx = heights.shape
    nbx = (nx + _BLOCK - 1) // _BLOCK
    nby = (ny + _BLOCK - 1) // _BLOCK
    top = np.full((nby, nbx), -np.inf)
    for iy in range(ny):
        by = iy // _BLOCK
        for ix in range(nx):
            if state[iy, ix] != 0:
                h = float(heights[iy, ix])
                bx = ix // _BLOCK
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
           ix_off: int, iy_off: int, origins: np.ndarray, points: np.ndarray, margin: float, sigmas: float) -> int:
    # cells are found on the frame at (x0, y0); the arrays hold the cells from (ix_off, iy_off) on
    ny, nx = heights.shape
    step = 0.7 * cell
    carved = 0
    # the ceiling of the blocks around each block of the arrays (carving only lowers it)
    ceiling = _block_ceiling(heights, state)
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
            mx = int(np.floor((ox + t * dx - x0) / cell)) - ix_off
            my = int(np.floor((oy + t * dy - y0) / cell)) - iy_off
            if 0 <= mx < nx and 0 <= my < ny:
                # the ray's height plus margin at the stretch's ends, as the test below computes it (monotonic)
                za = oz + ((ka + 0.5) * step / length) * dz + margin
                zb = oz + ((kb - 1 + 0.5) * step / length) * dz + margin
                if ceiling[my // _BLOCK, mx // _BLOCK] <= min(za, zb):
                    ka = kb
                    continue
            for k in range(ka, kb):
                t = (k + 0.5) * step / length
                ix = int(np.floor((ox + t * dx - x0) / cell)) - ix_off
                iy = int(np.floor((oy + t * dy - y0) / cell)) - iy_off
                if ix < 0 or iy < 0 or ix >= nx or iy >= ny:
                    continue
                if state[iy, ix] != 0 and heights[iy, ix] > oz + t * dz + margin + sigmas * np.sqrt(variance[iy, ix]):
                    state[iy, ix] = 0
                    heights[iy, ix] = 0.0
                    variance[iy, ix] = 0.0
                    carved += 1
            ka = kb
    return carved


def carve_free_space(heightmap: HeightMap | TiledHeightMap, origins_xyz: np.ndarray, points_xyz: np.ndarray,
                     margin_m: float = CARVE_MARGIN_M) -> int:
    """Clear cells whose stored height lies above a ray that flew through them.

    Args:
        heightmap: the map to update in place (dense, or tiled: carved on a dense copy of the rays' box).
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
    # the rays' cells lie in the box of their ends (one cell of slack for the rounding of the samples)
    ends = np.concatenate([org[:, :2], pts[:, :2]])
    lo, hi = ends.min(axis=0), ends.max(axis=0)
    (ix0, ix1), (iy0, iy1) = frame.cell_index(np.array([lo, hi]))
    wx0, wy0 = max(0, int(ix0) - 1), max(0, int(iy0) - 1)
    with heightmap.edit((wx0, wy0, int(ix1) + 2, int(iy1) + 2)) as w:
        carved = _carve(w.heights_m, w.state, w.variance_m2, frame.origin_xy[0], frame.origin_xy[1],
                        frame.cell_size_m, wx0, wy0, org, pts, margin_m, CARVE_SIGMAS)
        assert UNKNOWN == 0
        if carved:
            w.version += 1
    return int(carved)
