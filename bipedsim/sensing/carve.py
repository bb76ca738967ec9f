"""Free-space carving: a ray that passes below a cell's stored height proves that height is stale.

Without it, a cell keeps the height of an obstacle that has since gone until a ray happens to end in that
very cell; with it, every ray that flies through where the obstacle was clears it. Carved cells become
UNKNOWN (the ray only bounds their height from above); hits of the same scan then refill them.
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


@numba.njit(cache=True, nogil=True)
def _carve(heights: np.ndarray, state: np.ndarray, variance: np.ndarray, x0: float, y0: float, cell: float,
           ix_off: int, iy_off: int, origins: np.ndarray, points: np.ndarray, margin: float, sigmas: float) -> int:
    # cells are found on the frame at (x0, y0); the arrays hold the cells from (ix_off, iy_off) on
    ny, nx = heights.shape
    step = 0.7 * cell
    carved = 0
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
        for k in range(n):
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
