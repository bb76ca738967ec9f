"""Occupancy grids of imported floor plans, merged into few axis-aligned wall boxes.

Frames. An imported map's grid defines the world frame: cell ``(ix, iy)`` covers
``[ix*c, (ix+1)*c] x [iy*c, (iy+1)*c]`` (``c`` the cell size), so the floor spans ``(0, 0)..(nx*c, ny*c)``
and every wall box is axis-aligned, whatever the map's own origin and yaw (the grid's
:class:`~bipedsim.grid.GridFrame` has its origin at the world origin). Where the map came with a pose of
its own (a ROS map's ``origin: [x, y, yaw]``, the pose of its lower-left corner), that pose is kept as the
world's :class:`~bipedsim.world.model.MapFrame`: ``map_xy = origin_xy + R(yaw) @ world_xy``. Nothing is
resampled, so a 180-degree map (MIT Stata, yaw 3.14) keeps its pixels exact.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass
from pathlib import Path

import numba
import numpy as np

from bipedsim.errors import OptionsError
from bipedsim.grid import GridFrame
from bipedsim.world.model import MapFrame, Wall

log = logging.getLogger(__name__)


#: The pose of a map without one of its own: the world frame is the map frame.
IDENTITY_MAP_FRAME = MapFrame((0.0, 0.0), 0.0)


@dataclass(frozen=True)
class OccupancyGrid:
    """A boolean occupancy grid in the world frame.

    Build one with :meth:`of` (the grid placed at the world origin, as every imported map is).

    Attributes:
        occupied: (ny, nx) bool; True where a wall stands. Row 0 is the world's min y (a map image is
            flipped on import: its top row is the last row here).
        frame: where the grid lies in the world (origin, cell size, shape ``occupied.shape``).
        map_frame: the pose of the world frame in the map's own frame (identity when the map has none).
        source: the file it was read from, if any.
    """

    occupied: np.ndarray
    frame: GridFrame
    map_frame: MapFrame = IDENTITY_MAP_FRAME
    source: Path | None = None

    def __post_init__(self) -> None:
        if self.occupied.ndim != 2 or self.occupied.dtype != np.bool_:
            raise ValueError(f"occupied must be a 2-D bool array, got {self.occupied.dtype} {self.occupied.shape}")
        if not self.frame.cell_size_m > 0:
            raise OptionsError(f"cell size must be positive, got {self.frame.cell_size_m:g} m")
        if tuple(self.frame.shape) != self.occupied.shape:
            raise ValueError(f"frame shape {self.frame.shape} differs from the grid's {self.occupied.shape}")

    @classmethod
    def of(cls, occupied: np.ndarray, cell_size_m: float, map_frame: MapFrame = IDENTITY_MAP_FRAME,
           source: Path | None = None) -> OccupancyGrid:
        """The grid of ``occupied`` (ny, nx) bool with square cells of ``cell_size_m`` [m] from the world origin.

        Raises:
            OptionsError: ``cell_size_m`` is not positive.
        """
        shape = (int(occupied.shape[0]), int(occupied.shape[1])) if occupied.ndim == 2 else (0, 0)
        frame = GridFrame((0.0, 0.0), float(cell_size_m), shape)
        return cls(occupied, frame, map_frame, source)

    @property
    def cell_size_m(self) -> float:
        """Edge of one square cell [m]."""
        return self.frame.cell_size_m

    @property
    def origin_xy(self) -> tuple[float, float]:
        """World position of the outer corner of cell (0, 0) [m]."""
        return self.frame.origin_xy

    @property
    def shape(self) -> tuple[int, int]:
        """(ny, nx)."""
        return (self.frame.ny, self.frame.nx)

    @property
    def size_xy(self) -> tuple[float, float]:
        """Extent of the grid in the world frame [m]: (nx*c, ny*c)."""
        return self.frame.size_xy

    def cell_center_xy(self, ix: np.ndarray | int, iy: np.ndarray | int) -> np.ndarray:
        """World coordinates of cell centres: ``(..., 2)`` float64 for integer indices ``ix``, ``iy``."""
        x, y = self.frame.cell_center_xy(ix, iy)
        return np.stack(np.broadcast_arrays(x, y), axis=-1).astype(np.float64)

    def cell_of(self, xy: np.ndarray) -> np.ndarray:
        """Cell ``(ix, iy)`` holding each world point: ``xy`` (n, 2) float -> (n, 2) int64 (may be outside)."""
        pts = np.asarray(xy, dtype=np.float64)
        ix, iy = self.frame.cell_index(pts)
        return np.stack([ix, iy], axis=-1).reshape(pts.shape[:-1] + (2,))

    def world_to_map(self, xy: np.ndarray) -> np.ndarray:
        """World points (n, 2) -> the map's own frame (n, 2) float64."""
        return self.map_frame.to_map(xy)

    def map_to_world(self, xy: np.ndarray) -> np.ndarray:
        """Points in the map's own frame (n, 2) -> world frame (n, 2) float64."""
        return self.map_frame.to_world(xy)

    def coarsen(self, factor: int) -> OccupancyGrid:
        """A grid with cells ``factor`` times larger; a coarse cell is occupied if any fine cell is.

        The grid is padded with free cells up to a multiple of ``factor``. Conservative: walls thicken by up
        to one coarse cell, so narrow doors may close.

        Raises:
            OptionsError: ``factor`` is below 1.
        """
        if factor < 1:
            raise OptionsError(f"coarsening factor must be at least 1, got {factor}")
        if factor == 1:
            return self
        ny, nx = self.shape
        py, px = -ny % factor, -nx % factor
        fine = np.pad(self.occupied, ((0, py), (0, px)), constant_values=False)
        occ = fine.reshape(fine.shape[0] // factor, factor, fine.shape[1] // factor, factor).any(axis=(1, 3))
        frame = GridFrame(self.frame.origin_xy, self.cell_size_m * factor, (int(occ.shape[0]), int(occ.shape[1])))
        return OccupancyGrid(np.asarray(occ, dtype=bool), frame, self.map_frame, self.source)

    def rectangles(self) -> np.ndarray:
        """Occupied cells merged greedily into disjoint axis-aligned rectangles.

        Returns:
            (k, 4) int64 rows ``(ix0, iy0, ix1, iy1)``, half-open cell ranges; their union is exactly the
            occupied set and they never overlap. Deterministic (raster order from cell (0, 0)).
        """
        return merge_rectangles(self.occupied)

    def walls(self, height_m: float, rectangles: np.ndarray | None = None) -> tuple[Wall, ...]:
        """One wall box per rectangle, covering exactly that rectangle in the world frame.

        Each wall runs along the rectangle's long axis through its middle, its thickness the short side, with
        ``extend_ends=False`` so the box is not lengthened by half its thickness at each end.
        """
        rects = self.rectangles() if rectangles is None else rectangles
        return rectangles_to_walls(rects, self.frame, height_m)


def rectangles_to_walls(rects: np.ndarray, frame: GridFrame, height_m: float) -> tuple[Wall, ...]:
    """Wall boxes for cell rectangles ``rects`` (k, 4) int ``(ix0, iy0, ix1, iy1)`` half-open of ``frame``."""
    (ox, oy), c = frame.origin_xy, float(frame.cell_size_m)
    walls: list[Wall] = []
    for ix0, iy0, ix1, iy1 in np.asarray(rects, dtype=np.int64).tolist():
        x0, y0, x1, y1 = ox + ix0 * c, oy + iy0 * c, ox + ix1 * c, oy + iy1 * c
        if ix1 - ix0 >= iy1 - iy0:
            ym = (y0 + y1) / 2
            walls.append(Wall((x0, ym), (x1, ym), y1 - y0, height_m, extend_ends=False))
        else:
            xm = (x0 + x1) / 2
            walls.append(Wall((xm, y0), (xm, y1), x1 - x0, height_m, extend_ends=False))
    return tuple(walls)


def rasterise_rectangles(rects: np.ndarray, shape: tuple[int, int]) -> np.ndarray:
    """Count how many rectangles cover each cell: (ny, nx) int32 from ``rects`` (k, 4) int half-open."""
    ny, nx = shape
    diff = np.zeros((ny + 1, nx + 1), dtype=np.int32)
    r = np.asarray(rects, dtype=np.int64).reshape(-1, 4)
    np.add.at(diff, (r[:, 1], r[:, 0]), 1)
    np.add.at(diff, (r[:, 1], r[:, 2]), -1)
    np.add.at(diff, (r[:, 3], r[:, 0]), -1)
    np.add.at(diff, (r[:, 3], r[:, 2]), 1)
    return np.cumsum(np.cumsum(diff, axis=0), axis=1)[:ny, :nx].astype(np.int32)


def merge_rectangles(occupied: np.ndarray) -> np.ndarray:
    """Greedy cover of the True cells of ``occupied`` (ny, nx) bool by disjoint rectangles.

    From each still-uncovered cell in raster order, two candidates are grown over uncovered occupied cells:
    first along x then along y, and first along y then along x; the larger is kept.

    Returns:
        (k, 4) int64 rows ``(ix0, iy0, ix1, iy1)``, half-open.
    """
    occ = np.ascontiguousarray(occupied, dtype=np.bool_)
    if occ.ndim != 2:
        raise ValueError(f"occupied must be 2-D, got shape {occ.shape}")
    if not occ.any():
        return np.zeros((0, 4), dtype=np.int64)
    rects = _merge(occ)
    log.debug("merged %d occupied cells into %d rectangles", int(occ.sum()), len(rects))
    return rects


@numba.njit(cache=True)
def _grow(free: np.ndarray, iy: int, ix: int, x_first: bool) -> tuple[int, int]:
    ny, nx = free.shape
    if x_first:
        x1 = ix + 1
        while x1 < nx and free[iy, x1]:
            x1 += 1
        y1 = iy + 1
        while y1 < ny:
            ok = True
            for x in range(ix, x1):
                if not free[y1, x]:
                    ok = False
                    break
            if not ok:
                break
            y1 += 1
        return x1, y1
    y1 = iy + 1
    while y1 < ny and free[y1, ix]:
        y1 += 1
    x1 = ix + 1
    while x1 < nx:
        ok = True
        for y in range(iy, y1):
            if not free[y, x1]:
                ok = False
                break
        if not ok:
            break
        x1 += 1
    return x1, y1


@numba.njit(cache=True)
def _merge(occ: np.ndarray) -> np.ndarray:
    ny, nx = occ.shape
    todo = occ.copy()
    out = np.empty((64, 4), dtype=np.int64)
    k = 0
    for iy in range(ny):
        for ix in range(nx):
            if not todo[iy, ix]:
                continue
            ax, ay = _grow(todo, iy, ix, True)
            bx, by = _grow(todo, iy, ix, False)
            if (bx - ix) * (by - iy) > (ax - ix) * (ay - iy):
                ax, ay = bx, by
            for y in range(iy, ay):
                for x in range(ix, ax):
                    todo[y, x] = False
            if k == out.shape[0]:
                bigger = np.empty((2 * k, 4), dtype=np.int64)
                bigger[:k] = out
                out = bigger
            out[k, 0] = ix
            out[k, 1] = iy
            out[k, 2] = ax
            out[k, 3] = ay
            k += 1
    return out[:k].copy()
