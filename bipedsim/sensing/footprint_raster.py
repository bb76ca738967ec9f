"""Compiled kernels that rasterise footprints into a grid: the topmost surface height at each cell centre.

A *footprint* is a convex polygon (counter-clockwise vertices) carrying a planar top ``z = a + b x + c y``; a
*heightfield* is a rotated rectangle carrying a triangulated grid of heights. Each kernel visits only the cells
whose centres lie in an element's bounding box and keeps, per cell, the highest surface within
``[z_low, z_high]`` (what a vertical ray cast from ``z_high`` down to ``z_low`` would hit first). Cell centres on
a footprint's boundary count as inside. Height grids may be float32 (the comparisons round the same way the
stored heights do) or float64.

Grids are indexed ``[iy, ix]``: a window whose cell ``(0, 0)`` is cell ``(ix0, iy0)`` of a whole grid with outer
corner ``(x0, y0)``; window cell ``(ix, iy)`` has its centre at ``(x0 + (ix0 + ix + 0.5) c, y0 + (iy0 + iy + 0.5) c)``,
exactly as the whole grid computes it (:mod:`bipedsim.grid`), so a window equals the same cells of the whole.
"""

from __future__ import annotations

import math

import numba
import numpy as np


@numba.njit(cache=True, nogil=True)
def _cell_range(lo: float, hi: float, origin: float, cell: float, offset: int, n: int) -> tuple[int, int]:
    """Half-open range of window cells whose centres lie in ``[lo, hi]`` (with one cell of slack each side)."""
    i0 = int(math.floor((lo - origin) / cell - 0.5)) - 1 - offset
    i1 = int(math.ceil((hi - origin) / cell - 0.5)) + 2 - offset
    return max(i0, 0), min(i1, n)


@numba.njit(cache=True, nogil=True)
def rasterise_polygons(top: np.ndarray, x0: float, y0: float, cell: float, ix_off: int, iy_off: int,
                       vertices: np.ndarray, starts: np.ndarray, planes: np.ndarray, z_low: float,
                       z_high: float) -> None:
    """Raise ``top`` to each polygon's top surface over the cell centres it covers.

    Args:
        top: (ny, nx) float64 topmost height so far [m]; updated in place.
        x0, y0, cell: the whole grid's outer corner and cell size [m].
        ix_off, iy_off: the whole grid's cell at the window's cell (0, 0).
        vertices: (m, 2) float64 polygon vertices in the world frame [m], counter-clockwise, convex.
        starts: (n + 1,) int64: polygon ``k`` has vertices ``starts[k]:starts[k + 1]``.
        planes: (n, 3) float64 ``(a, b, c)`` of each top surface ``z = a + b x + c y`` [m].
        z_low, z_high: surfaces outside this range are not seen [m].
    """
    ny, nx = top.shape
    for k in range(starts.shape[0] - 1):
        s, e = starts[k], starts[k + 1]
        xmin, xmax = vertices[s:e, 0].min(), vertices[s:e, 0].max()
        ymin, ymax = vertices[s:e, 1].min(), vertices[s:e, 1].max()
        ix0, ix1 = _cell_range(xmin, xmax, x0, cell, ix_off, nx)
        iy0, iy1 = _cell_range(ymin, ymax, y0, cell, iy_off, ny)
        a, b, c = planes[k, 0], planes[k, 1], planes[k, 2]
        for iy in range(iy0, iy1):
            py = y0 + (iy_off + iy + 0.5) * cell
            for ix in range(ix0, ix1):
                px = x0 + (ix_off + ix + 0.5) * cell
                inside = True
                for j in range(s, e):
                    jn = j + 1 if j + 1 < e else s
                    ex, ey = vertices[jn, 0] - vertices[j, 0], vertices[jn, 1] - vertices[j, 1]
                    if ex * (py - vertices[j, 1]) - ey * (px - vertices[j, 0]) < 0.0:
                        inside = False
                        break
                if not inside:
                    continue
                z = a + b * px + c * py
                if z_low <= z <= z_high and z > top[iy, ix]:
                    top[iy, ix] = z


@numba.njit(cache=True, nogil=True)
def rasterise_heightfield(top: np.ndarray, x0: float, y0: float, cell: float, ix_off: int, iy_off: int,
                          center_x: float, center_y: float, yaw: float, size_x: float, size_y: float,
                          heights: np.ndarray, z_low: float, z_high: float) -> None:
    """Raise ``top`` to a heightfield's surface over the cell centres it covers.

    The surface is the grid's triangulation: grid square ``(i, j)`` (corners ``a = (i, j)``, ``b = (i + 1, j)``,
    ``c = (i + 1, j + 1)``, ``d = (i, j + 1)``) is split along ``a-c`` into triangles ``abc`` and ``acd``,
    each interpolated linearly (:func:`bipedsim.world.building.heightfield_mesh`).

    Args:
        top: (ny, nx) float64 topmost height so far [m]; updated in place.
        x0, y0, cell, ix_off, iy_off: the whole grid and the window, as in :func:`rasterise_polygons`.
        center_x, center_y, yaw, size_x, size_y: the heightfield's rectangle (world frame) [m, rad].
        heights: (gy, gx) float64 grid heights [m]; row ``j`` at local ``y = -size_y/2 + j size_y/(gy-1)``.
        z_low, z_high: surfaces outside this range are not seen [m].
    """
    ny, nx = top.shape
    gy, gx = heights.shape
    cs, sn = math.cos(yaw), math.sin(yaw)
    hx, hy = size_x / 2, size_y / 2
    ex = abs(cs) * hx + abs(sn) * hy
    ey = abs(sn) * hx + abs(cs) * hy
    ix0, ix1 = _cell_range(center_x - ex, center_x + ex, x0, cell, ix_off, nx)
    iy0, iy1 = _cell_range(center_y - ey, center_y + ey, y0, cell, iy_off, ny)
    du, dv = size_x / (gx - 1), size_y / (gy - 1)
    for iy in range(iy0, iy1):
        dy = y0 + (iy_off + iy + 0.5) * cell - center_y
        for ix in range(ix0, ix1):
            dx = x0 + (ix_off + ix + 0.5) * cell - center_x
            u, v = cs * dx + sn * dy, -sn * dx + cs * dy
            if abs(u) > hx or abs(v) > hy:
                continue
            fu, fv = (u + hx) / du, (v + hy) / dv
            i = min(max(int(math.floor(fu)), 0), gx - 2)
            j = min(max(int(math.floor(fv)), 0), gy - 2)
            s, t = fu - i, fv - j
            ha, hb, hc, hd = heights[j, i], heights[j, i + 1], heights[j + 1, i + 1], heights[j + 1, i]
            # triangle abc below the diagonal a-c, acd above it
            z = ha + s * (hb - ha) + t * (hc - hb) if s >= t else ha + s * (hc - hd) + t * (hd - ha)
            if z_low <= z <= z_high and z > top[iy, ix]:
                top[iy, ix] = z


@numba.njit(cache=True, nogil=True)
def mark_near_edges(mask: np.ndarray, x0: float, y0: float, cell: float, ix_off: int, iy_off: int,
                    vertices: np.ndarray, starts: np.ndarray, tolerance: np.ndarray) -> None:
    """Set ``mask`` where a cell centre lies within ``tolerance[k]`` [m] of an edge of polygon ``k``.

    Args:
        mask: (ny, nx) bool; updated in place.
        x0, y0, cell, ix_off, iy_off: the whole grid and the window, as in :func:`rasterise_polygons`.
        vertices, starts: the polygons, as in :func:`rasterise_polygons` (any orientation).
        tolerance: (n,) float64 distance from the boundary that counts as on it, per polygon [m].
    """
    ny, nx = mask.shape
    for k in range(starts.shape[0] - 1):
        s, e = starts[k], starts[k + 1]
        tol = tolerance[k]
        for j in range(s, e):
            jn = j + 1 if j + 1 < e else s
            ax, ay, bx, by = vertices[j, 0], vertices[j, 1], vertices[jn, 0], vertices[jn, 1]
            ix0, ix1 = _cell_range(min(ax, bx) - tol, max(ax, bx) + tol, x0, cell, ix_off, nx)
            iy0, iy1 = _cell_range(min(ay, by) - tol, max(ay, by) + tol, y0, cell, iy_off, ny)
            ex, ey = bx - ax, by - ay
            length2 = ex * ex + ey * ey
            for iy in range(iy0, iy1):
                py = y0 + (iy_off + iy + 0.5) * cell
                for ix in range(ix0, ix1):
                    px = x0 + (ix_off + ix + 0.5) * cell
                    t = 0.0 if length2 == 0.0 else ((px - ax) * ex + (py - ay) * ey) / length2
                    t = min(max(t, 0.0), 1.0)
                    qx, qy = ax + t * ex - px, ay + t * ey - py
                    if qx * qx + qy * qy <= tol * tol:
                        mask[iy, ix] = True


@numba.njit(cache=True, nogil=True)
def finish_heights(top: np.ndarray, floor_z: float, heights: np.ndarray, state: np.ndarray,
                   surface: int) -> None:
    """The height map of a topmost-surface grid: ``heights = max(top, floor_z)`` and ``state = surface`` where
    something lies (``top > -inf``), ``heights = 0`` and ``state = 0`` elsewhere.

    Args:
        top: (ny, nx) topmost heights [m], ``-inf`` where nothing lies.
        floor_z: the lowest height a surface may have [m] (the deepest pit's bottom, or 0).
        heights: (ny, nx) float32 output [m]; state: (ny, nx) uint8 output.
        surface: the state value of a cell something lies in.
    """
    ny, nx = top.shape
    for iy in range(ny):
        for ix in range(nx):
            z = top[iy, ix]
            if z == -np.inf:
                heights[iy, ix] = 0.0
                state[iy, ix] = 0
            else:
                heights[iy, ix] = max(z, floor_z)
                state[iy, ix] = surface
