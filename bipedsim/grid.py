"""GridFrame: where a raster lies in the world (origin, cell size, shape) and world <-> cell conversion.

Every raster of bipedsim (height maps, occupancy rasters, cost-to-go and heuristic grids, the footstep
planner's terrain window) is an array indexed ``[iy, ix]`` plus one of these frames. Cell ``[iy, ix]`` covers
``x in [x0 + ix*c, x0 + (ix+1)*c)`` and ``y in [y0 + iy*c, y0 + (iy+1)*c)`` with ``(x0, y0) = origin_xy`` and
``c = cell_size_m``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np

from bipedsim import limits
from bipedsim.errors import OptionsError

#: Slack when a size is divided into cells, so that 4.0 m at 0.02 m is 200 cells, not 201.
_CEIL_SLACK = 1e-9


def check_cells(size_xy: tuple[float, float], cell_size_m: float, what: str = "map") -> None:
    """Raise :class:`OptionsError` when a raster of ``size_xy`` [m] at ``cell_size_m`` would be too large.

    Raises:
        OptionsError: a cell size that is not a positive finite number, or more cells than
            :data:`bipedsim.limits.MAP_CELLS` (the message names the size, the cell size and how to raise it).
    """
    if not (isinstance(cell_size_m, int | float) and math.isfinite(cell_size_m) and cell_size_m > 0):
        raise OptionsError(f"{what} cell size must be a positive number of metres, got {cell_size_m!r}")
    too_many = limits.MAP_CELLS.exceeded(limits.cells_of(size_xy, cell_size_m))
    if too_many is not None:
        raise OptionsError(f"a {what} of {size_xy[0]:g} x {size_xy[1]:g} m at {cell_size_m:g} m cells: {too_many}, "
                           "or use larger cells")


@dataclass(frozen=True)
class GridFrame:
    """The placement of an ``(ny, nx)`` raster in the world frame.

    Attributes:
        origin_xy: (2,) world position of the outer corner of cell (0, 0) [m].
        cell_size_m: edge length of a cell [m].
        shape: (ny, nx) cells.
        sparse: the frame of a raster that allocates memory only where it is written (a tiled map, see
            :mod:`bipedsim.tiles`): its cell count is not held to :data:`bipedsim.limits.MAP_CELLS` (its
            windows and allocated cells are). Not part of the frame's identity.
    """

    origin_xy: tuple[float, float]
    cell_size_m: float
    shape: tuple[int, int]
    sparse: bool = field(default=False, compare=False, repr=False)

    def __post_init__(self) -> None:
        if self.sparse:
            return
        too_many = limits.MAP_CELLS.exceeded(float(self.shape[0]) * float(self.shape[1]))
        if too_many is not None:
            raise OptionsError(f"a raster of {self.shape[1]} x {self.shape[0]} cells of {self.cell_size_m:g} m: "
                               f"{too_many}, or use larger cells")

    @classmethod
    def covering(cls, size_xy: tuple[float, float], cell_size_m: float,
                 origin_xy: tuple[float, float] = (0.0, 0.0), sparse: bool = False) -> GridFrame:
        """The frame of cells ``cell_size_m`` wide covering ``origin .. origin + size_xy``.

        Raises:
            OptionsError: the raster would hold more than :data:`bipedsim.limits.MAP_CELLS` cells (checked
                before anything is allocated; not for a ``sparse`` frame), or the cell size is not a positive
                number.
        """
        if sparse:
            check_cells((0.0, 0.0), cell_size_m)
        else:
            check_cells(size_xy, cell_size_m)
        nx = int(math.ceil(size_xy[0] / cell_size_m - _CEIL_SLACK))
        ny = int(math.ceil(size_xy[1] / cell_size_m - _CEIL_SLACK))
        return cls((float(origin_xy[0]), float(origin_xy[1])), float(cell_size_m), (ny, nx), sparse)

    @property
    def nx(self) -> int:
        return int(self.shape[1])

    @property
    def ny(self) -> int:
        return int(self.shape[0])

    @property
    def size_xy(self) -> tuple[float, float]:
        """Extent of the raster [m]."""
        return (self.nx * self.cell_size_m, self.ny * self.cell_size_m)

    def cell_index(self, xy: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Cell indices ``(ix, iy)`` (int64 arrays) of world points ``xy`` (n, 2) [m]; may be out of range."""
        pts = np.asarray(xy, dtype=np.float64).reshape(-1, 2)
        ix = np.floor((pts[:, 0] - self.origin_xy[0]) / self.cell_size_m).astype(np.int64)
        iy = np.floor((pts[:, 1] - self.origin_xy[1]) / self.cell_size_m).astype(np.int64)
        return ix, iy

    def cell_of(self, x_m: float, y_m: float) -> tuple[int, int]:
        """Cell ``(ix, iy)`` of one world point; may be out of range."""
        return (int(math.floor((x_m - self.origin_xy[0]) / self.cell_size_m)),
                int(math.floor((y_m - self.origin_xy[1]) / self.cell_size_m)))

    def in_bounds(self, ix: np.ndarray | int, iy: np.ndarray | int) -> np.ndarray:
        """bool (array, or a 0-d array for scalars): the cells lie inside the raster."""
        ix_a, iy_a = np.asarray(ix), np.asarray(iy)
        return np.asarray((ix_a >= 0) & (ix_a < self.nx) & (iy_a >= 0) & (iy_a < self.ny))

    def contains(self, x_m: float, y_m: float) -> bool:
        """The world point lies on the raster."""
        ix, iy = self.cell_of(x_m, y_m)
        return 0 <= ix < self.nx and 0 <= iy < self.ny

    def cell_center_xy(self, ix: np.ndarray | int, iy: np.ndarray | int) -> tuple[np.ndarray, np.ndarray]:
        """World ``(x, y)`` [m] of the centres of cells ``(ix, iy)`` (float64, broadcast)."""
        c = self.cell_size_m
        return (self.origin_xy[0] + (np.asarray(ix, np.float64) + 0.5) * c,
                self.origin_xy[1] + (np.asarray(iy, np.float64) + 0.5) * c)

    def cell_centers(self) -> tuple[np.ndarray, np.ndarray]:
        """World x (nx,) and y (ny,) of every cell centre [m]."""
        c = self.cell_size_m
        return (self.origin_xy[0] + (np.arange(self.nx) + 0.5) * c,
                self.origin_xy[1] + (np.arange(self.ny) + 0.5) * c)

    def flat_centers_xy(self, flat: np.ndarray) -> np.ndarray:
        """(n, 2) float64 world positions of the cells given by flat indices into a ``shape`` array."""
        iy, ix = np.unravel_index(np.asarray(flat), self.shape)
        x, y = self.cell_center_xy(ix, iy)
        return np.stack([x, y], axis=1)

    def window(self, box: tuple[int, int, int, int]) -> GridFrame:
        """The frame of the half-open cell box ``(ix0, iy0, ix1, iy1)`` of this raster."""
        ix0, iy0, ix1, iy1 = box
        c = self.cell_size_m
        return GridFrame((self.origin_xy[0] + ix0 * c, self.origin_xy[1] + iy0 * c), c, (iy1 - iy0, ix1 - ix0))

    def box_of(self, xmin_m: float, ymin_m: float, xmax_m: float, ymax_m: float) -> tuple[int, int, int, int]:
        """Half-open cell box ``(ix0, iy0, ix1, iy1)`` covering a world rectangle, clipped to the raster."""
        ix0, iy0 = self.cell_of(xmin_m, ymin_m)
        ix1, iy1 = self.cell_of(xmax_m, ymax_m)
        return (max(0, ix0), max(0, iy0), min(self.nx, ix1 + 1), min(self.ny, iy1 + 1))

    def box_rect_xy(self, box: tuple[int, int, int, int]) -> tuple[float, float, float, float]:
        """World rectangle ``(xmin, ymin, xmax, ymax)`` [m] of the half-open cell box ``(ix0, iy0, ix1, iy1)``."""
        ix0, iy0, ix1, iy1 = box
        c = self.cell_size_m
        x0, y0 = self.origin_xy
        return (x0 + ix0 * c, y0 + iy0 * c, x0 + ix1 * c, y0 + iy1 * c)

    def box_overlapping(self, xmin_m: float, ymin_m: float, xmax_m: float,
                        ymax_m: float) -> tuple[int, int, int, int]:
        """Half-open cell box ``(ix0, iy0, ix1, iy1)`` of the cells overlapping a world rectangle, clipped.

        Unlike :meth:`box_of`, a rectangle whose upper edge falls on a cell border stops at that border.
        """
        ix0, iy0 = self.cell_of(xmin_m, ymin_m)
        c = self.cell_size_m
        ix1 = int(math.ceil((xmax_m - self.origin_xy[0]) / c))
        iy1 = int(math.ceil((ymax_m - self.origin_xy[1]) / c))
        return (max(0, ix0), max(0, iy0), min(self.nx, ix1), min(self.ny, iy1))


    def cell_coords(self, x_m: float, y_m: float) -> tuple[float, float]:
        """Continuous cell coordinates ``((x - x0) / c, (y - y0) / c)`` of a world point (cell ``[iy, ix]``
        spans ``[ix, ix + 1) x [iy, iy + 1)``); may be out of range."""
        return ((x_m - self.origin_xy[0]) / self.cell_size_m, (y_m - self.origin_xy[1]) / self.cell_size_m)

class FramedRaster:
    """Mixin for a raster that holds ``frame: GridFrame``: its placement is read from the frame.

    Gives ``origin_xy``, ``cell_size_m``, ``shape`` and ``size_xy`` as read-only properties, so readers of a
    raster's placement need not reach into its frame.
    """

    if TYPE_CHECKING:  # a field or a property of the raster; declared here for type checkers only

        @property
        def frame(self) -> GridFrame: ...

    @property
    def origin_xy(self) -> tuple[float, float]:
        """(2,) world position of the outer corner of cell (0, 0) [m]."""
        return self.frame.origin_xy

    @property
    def cell_size_m(self) -> float:
        """Edge length of a cell [m]."""
        return self.frame.cell_size_m

    @property
    def shape(self) -> tuple[int, int]:
        """(ny, nx) cells."""
        return self.frame.shape

    @property
    def size_xy(self) -> tuple[float, float]:
        """Extent of the raster [m]."""
        return self.frame.size_xy
