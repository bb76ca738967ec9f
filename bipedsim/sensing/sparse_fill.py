"""Filling the gaps between sparse rays on flat floor.

With several degrees between rays, hits on the floor a metre away lie a decimetre or more apart: far wider
than the one-cell holes :func:`bipedsim.sensing.heightmap.fill_small_holes` closes, so no sole ever lies on
known cells only. An UNKNOWN cell is filled when the known cells around it, within a square of half-size
``radius_m``, surround it and show flat free floor:

    * every one of the four quadrants around the cell holds a SURFACE cell (the cell lies between hits, not
      beyond the last one: frontiers stay unknown);
    * no SIDE cell lies in the square (a face was seen there: an obstacle's edge may lie in the gap);
    * the SURFACE heights in the square agree within ``flat_tol_m`` widened by ``CLUSTER_SIGMAS`` of their
      largest standard deviation (a step or an obstacle top hit in the square leaves the gap unknown).

The cell takes the mean height and mean variance of the known cells in the square. An obstacle narrower than
the gap between rays can be missed by the rays themselves, filled or not; one that any ray hit blocks the
filling around it.
"""

from __future__ import annotations

import numpy as np
from scipy import ndimage

from bipedsim.sensing.heightmap import CLUSTER_SIGMAS, SIDE, SURFACE, UNKNOWN, HeightMap
from bipedsim.sensing.tiled_heightmap import TiledHeightMap


def _box_sum(integral: np.ndarray, y0: np.ndarray, y1: np.ndarray, x0: np.ndarray, x1: np.ndarray) -> np.ndarray:
    """Sums over half-open boxes ``[y0, y1) x [x0, x1)`` from a zero-padded integral image."""
    return integral[y1, x1] - integral[y0, x1] - integral[y1, x0] + integral[y0, x0]


def fill_sparse_holes(hm: HeightMap | TiledHeightMap, radius_m: float, box: tuple[int, int, int, int] | None = None,
                      flat_tol_m: float = 0.01) -> int:
    """Fill gaps between sparse hits on flat floor (rule in the module docstring).

    Args:
        hm: the map (dense or tiled), updated in place.
        radius_m: half-size of the square searched around each unknown cell [m]; about the ray spacing.
        box: (ix0, iy0, ix1, iy1) cells to fill; None = the whole map (a tiled map: its allocated tiles).
        flat_tol_m: largest height spread of the known cells around a filled cell (exact sensing) [m].

    Returns:
        number of cells filled.
    """
    r = int(np.floor(radius_m / hm.cell_size_m + 1e-9))
    if r < 1:
        return 0
    ny, nx = hm.shape
    whole = box if box is not None else hm.explored_box()
    if whole is None:
        return 0
    bx0, by0, bx1, by1 = whole
    # work on the box grown by r, so every square around a box cell is complete
    ix0, iy0, ix1, iy1 = max(0, bx0 - r), max(0, by0 - r), min(nx, bx1 + r), min(ny, by1 + r)
    if ix1 <= ix0 or iy1 <= iy0:
        return 0
    with hm.edit((ix0, iy0, ix1, iy1)) as window:
        filled = _fill(window, r, (bx0 - ix0, by0 - iy0, bx1 - ix0, by1 - iy0), flat_tol_m)
    return filled


def _fill(window: HeightMap, r: int, box: tuple[int, int, int, int], flat_tol_m: float) -> int:
    """:func:`fill_sparse_holes` over the window's cells ``box`` (window cells), updated in place."""
    h, s, var = window.heights_m, window.state, window.variance_m2
    bx0, by0, bx1, by1 = box
    iy0, iy1, ix0, ix1 = 0, h.shape[0], 0, h.shape[1]
    hole = s == UNKNOWN
    hole[:max(0, by0 - iy0)] = False
    hole[min(iy1, by1) - iy0:] = False
    hole[:, :max(0, bx0 - ix0)] = False
    hole[:, min(ix1, bx1) - ix0:] = False
    if not hole.any():
        return 0
    known = s == SURFACE
    size = 2 * r + 1
    side_near = ndimage.maximum_filter(s == SIDE, size=size, mode="constant", cval=False)
    hi = ndimage.maximum_filter(np.where(known, h, -np.inf), size=size, mode="constant", cval=-np.inf)
    lo = ndimage.minimum_filter(np.where(known, h, np.inf), size=size, mode="constant", cval=np.inf)
    var_hi = ndimage.maximum_filter(np.where(known, var, 0.0), size=size, mode="constant", cval=0.0)
    hole &= ~side_near & (hi - lo <= flat_tol_m + CLUSTER_SIGMAS * np.sqrt(var_hi))
    if not hole.any():
        return 0
    yy, xx = np.nonzero(hole)
    wy, wx = h.shape

    def integral(a: np.ndarray) -> np.ndarray:
        out = np.zeros((wy + 1, wx + 1), np.float64)
        out[1:, 1:] = np.cumsum(np.cumsum(a, axis=0), axis=1)
        return out

    n_int = integral(known.astype(np.float64))

    def count(dy0: int, dy1: int, dx0: int, dx1: int, img: np.ndarray = n_int) -> np.ndarray:
        """Sum of ``img`` over offsets dy in [dy0, dy1], dx in [dx0, dx1] around every hole (clipped)."""
        return _box_sum(img, np.clip(yy + dy0, 0, wy), np.clip(yy + dy1 + 1, 0, wy),
                        np.clip(xx + dx0, 0, wx), np.clip(xx + dx1 + 1, 0, wx))

    # four quadrants that partition the square around the centre
    surrounded = ((count(0, r, 1, r) > 0) & (count(1, r, -r, 0) > 0) & (count(-r, 0, -r, -1) > 0)
                  & (count(-r, -1, 0, r) > 0))
    yy, xx = yy[surrounded], xx[surrounded]
    if len(yy) == 0:
        return 0
    n = count(-r, r, -r, r)
    h_sum = count(-r, r, -r, r, integral(np.where(known, h, 0.0)))
    h[yy, xx] = (h_sum / n).astype(np.float32)
    if var.any():
        var_sum = count(-r, r, -r, r, integral(np.where(known, var, 0.0)))
        var[yy, xx] = (var_sum / n).astype(np.float32)
    s[yy, xx] = SURFACE
    window.version += 1
    return int(len(yy))
