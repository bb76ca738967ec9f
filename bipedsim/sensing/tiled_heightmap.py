"""The sensed height map of a run, held in tiles: memory grows with what was explored, not with the building.

A :class:`TiledHeightMap` spans the world's whole :class:`bipedsim.grid.GridFrame` (the same cell indices as a
dense :class:`bipedsim.sensing.heightmap.HeightMap` of the world) but stores its cells in square tiles of
:data:`TILE_CELLS` cells (:class:`bipedsim.tiles.TileStore`), allocated on the first write of a cell that is
not UNKNOWN. A cell of an unallocated tile reads UNKNOWN, height 0, variance 0.

Reading: :meth:`TiledHeightMap.window` copies a cell box into a dense ``HeightMap`` (the footstep window, the
cost-to-go crop); :meth:`TiledHeightMap.cells_at` reads single cells; :meth:`TiledHeightMap.explored` is the
dense map of the bounding box of the allocated tiles (whole-run pictures and ``sensed.npz``).

Writing: :meth:`TiledHeightMap.edit` hands out a dense copy of a cell box; the map's writers (fusion, free-space
carving, hole filling, sole stamping) run their dense arithmetic on it unchanged, and when the copy's version
moved on it is stored back, so a tiled map holds exactly what a dense one would.
"""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

import numpy as np

from bipedsim.grid import GridFrame
from bipedsim.sensing.heightmap import SURFACE, HeightMap, scan_cells
from bipedsim.tiles import CellBox, TileStore

#: Edge of a tile [cells] (2.56 m at 0.02 m cells; a multiple of the cost-to-go layer's tile).
TILE_CELLS = 128

_CHANNELS = {"heights_m": np.float32, "state": np.uint8, "variance_m2": np.float32}


class TiledHeightMap:
    """A height map over ``frame`` whose cells live in tiles allocated on first write (rules in the module doc).

    Args:
        frame: the world's frame (usually ``sparse``: its cell count is not limited, only the allocated cells).
        tile_cells: edge of a tile [cells].

    Attributes:
        frame: where the grid lies in the world; cell ``[iy, ix]`` as in :mod:`bipedsim.grid`.
        tiles: the tile store, channels ``heights_m`` float32 [m], ``state`` uint8, ``variance_m2`` float32 [m^2].
        version: incremented by every change, so consumers can cache per version.
        changed_box: (ix0, iy0, ix1, iy1) half-open cell box the last fusion touched, or None.
    """

    def __init__(self, frame: GridFrame, tile_cells: int = TILE_CELLS) -> None:
        self.frame = frame
        self.tiles = TileStore(frame.shape, tile_cells, _CHANNELS)
        self.version = 0
        self.changed_box: CellBox | None = None

    @classmethod
    def empty(cls, size_xy: tuple[float, float], cell_size_m: float, origin_xy: tuple[float, float] = (0.0, 0.0),
              tile_cells: int = TILE_CELLS) -> TiledHeightMap:
        """An all-unknown map covering ``origin..origin+size`` that holds no tile yet."""
        return cls(GridFrame.covering(size_xy, cell_size_m, origin_xy, sparse=True), tile_cells)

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
        """(ny, nx) cells of the whole map."""
        return self.frame.shape

    @property
    def size_xy(self) -> tuple[float, float]:
        """(2,) extent of the map [m]."""
        return self.frame.size_xy

    # -- reading ----------------------------------------------------------------------------------------
    def window(self, box: CellBox) -> HeightMap:
        """A dense copy of the half-open cell box ``(ix0, iy0, ix1, iy1)`` (clipped to the map), on its own frame.

        Raises:
            OptionsError: the box holds more cells than :data:`bipedsim.limits.MAP_CELLS`.
        """
        ix0, iy0, ix1, iy1 = self.tiles.clip(box)
        ix1, iy1 = max(ix0, ix1), max(iy0, iy1)
        frame = self.frame.window((ix0, iy0, ix1, iy1))  # checks the window's size
        a = self.tiles.read((ix0, iy0, ix1, iy1))
        return HeightMap(frame, a["heights_m"], a["state"], self.version, None, a["variance_m2"])

    def cells_at(self, ix: np.ndarray, iy: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Heights (n,) float32 [m] and states (n,) uint8 of the cells ``(ix, iy)`` (int arrays, on the map)."""
        a = self.tiles.gather(ix, iy)
        return a["heights_m"], a["state"]

    def explored_box(self) -> CellBox | None:
        """The bounding cell box of the allocated tiles (every cell ever written lies in it); None when none."""
        return self.tiles.allocated_box()

    def explored(self) -> HeightMap | None:
        """A dense copy of :meth:`explored_box` (its frame's origin is that box's corner); None when empty."""
        box = self.explored_box()
        return None if box is None else self.window(box)

    def written_box(self, since_version: int) -> CellBox | None:
        """The bounding cell box of the tiles written after ``since_version`` (None: no cell changed since)."""
        return self.tiles.written_box(since_version)

    def height_at(self, xy: np.ndarray) -> np.ndarray:
        """Heights (n,) at world points; NaN where unknown or outside the map."""
        ix, iy = self.frame.cell_index(xy)
        ok = self.frame.in_bounds(ix, iy)
        out = np.full(len(ix), np.nan)
        h, s = self.cells_at(ix[ok], iy[ok])
        out[ok] = np.where(s == SURFACE, h, np.nan)
        return out

    def height_std_m(self, box: CellBox | None = None, quantile: float = 0.9) -> float:
        """A high quantile of the height standard deviation over the SURFACE cells of ``box`` (None: the
        allocated tiles; 0 if none) [m]; see :meth:`HeightMap.height_std_m`."""
        if box is not None:
            return self.window(box).height_std_m(None, quantile)
        # the whole map, tile by tile: the same SURFACE variances as a dense map's (their order does not matter)
        parts = [t["variance_m2"][t["state"] == SURFACE] for t in self.tiles.tiles.values()]
        var = np.concatenate(parts) if parts else np.zeros(0, np.float32)
        if len(var) == 0 or not var.any():
            return 0.0
        return float(np.sqrt(np.quantile(var, quantile)))

    def cell_index(self, xy: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Cell indices ``(ix, iy)`` (int64 arrays) of world points ``xy`` (n, 2); see :meth:`GridFrame.cell_index`."""
        return self.frame.cell_index(xy)

    def in_bounds(self, ix: np.ndarray, iy: np.ndarray) -> np.ndarray:
        """bool: the cells lie on the map; see :meth:`GridFrame.in_bounds`."""
        return self.frame.in_bounds(ix, iy)

    @property
    def allocated_cells(self) -> int:
        """Cells held in allocated tiles."""
        return self.tiles.allocated_cells

    @property
    def nbytes(self) -> int:
        """Bytes held by the allocated tiles."""
        return self.tiles.nbytes

    # -- writing ----------------------------------------------------------------------------------------
    @contextmanager
    def edit(self, box: CellBox) -> Iterator[HeightMap]:
        """A dense copy of ``box`` (clipped) to change in place; stored back when its version moved on.

        The map takes the copy's version steps and its changed box (moved to map cells). Tiles the box
        overlaps are allocated only where the copy holds a cell that is not all zero (UNKNOWN, height and
        variance 0).
        """
        w = self.window(box)
        ix0, iy0 = self.tiles.clip(box)[:2]
        yield w
        if w.version == self.version:
            return
        self.version = w.version
        ny, nx = w.shape
        self.tiles.write((ix0, iy0, ix0 + nx, iy0 + ny),
                         {"heights_m": w.heights_m, "state": w.state, "variance_m2": w.variance_m2}, self.version)
        if w.changed_box is not None:
            bx0, by0, bx1, by1 = w.changed_box
            self.changed_box = (bx0 + ix0, by0 + iy0, bx1 + ix0, by1 + iy0)

    def fuse(self, points_xyz: np.ndarray, from_above: np.ndarray, variance_m2: np.ndarray | float = 0.0) -> int:
        """Fuse one scan's hits into the map: :meth:`HeightMap.fuse` on a dense copy of the box they touch.

        Returns:
            number of cells the scan touched.
        """
        ix, iy, z, up, var = scan_cells(self.frame, points_xyz, from_above, variance_m2)
        if len(ix) == 0:
            return 0
        x0, y0 = int(ix.min()), int(iy.min())
        with self.edit((x0, y0, int(ix.max()) + 1, int(iy.max()) + 1)) as w:
            return w.fuse_cells(ix - x0, iy - y0, z, up, var)

    def save_npz(self, path: str | Path) -> None:
        """Write :meth:`explored` as :meth:`HeightMap.save_npz` does (``origin_xy`` is the explored box's
        corner); an empty map writes a 0 x 0 map at the world's origin."""
        hm = self.explored() or self.window((0, 0, 0, 0))
        hm.save_npz(path)


#: A sensed map of either kind: both read through ``window``/``cells_at`` and write through ``edit``.
AnyHeightMap = HeightMap | TiledHeightMap
