"""TileStore: a sparse raster of one or more named channels, held in square tiles allocated on first write.

The store spans a ``(ny, nx)`` cell frame (``[iy, ix]`` as in :mod:`bipedsim.grid`) of any size; only tiles
that were written hold memory. Tile ``(ty, tx)`` covers cells ``[ty*t, (ty+1)*t) x [tx*t, (tx+1)*t)`` (the last
row and column of tiles are cut at the frame's edge). A cell of an unallocated tile reads as zero in every
channel. Every write records the store version it happened at, per tile, so a reader can ask which tiles were
written since a version it saw.
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator, Mapping

import numpy as np

from bipedsim import limits
from bipedsim.errors import OptionsError

CellBox = tuple[int, int, int, int]


class TileStore:
    """Named 2-D channels over a ``(ny, nx)`` frame, stored in ``tile_cells`` square tiles.

    Args:
        shape: (ny, nx) cells of the whole frame.
        tile_cells: edge of a tile [cells].
        channels: channel name -> NumPy dtype; every channel reads 0 where no tile is allocated.

    Attributes:
        tiles: (ty, tx) -> channel name -> (t, t) array (cut at the frame's edge).
        written: (ty, tx) -> the ``version`` argument of the tile's last write.
    """

    def __init__(self, shape: tuple[int, int], tile_cells: int, channels: Mapping[str, np.dtype | type]) -> None:
        if tile_cells < 1:
            raise ValueError(f"tile edge must be at least one cell, got {tile_cells}")
        self.shape = (int(shape[0]), int(shape[1]))
        self.tile_cells = int(tile_cells)
        self.channels = {name: np.dtype(dt) for name, dt in channels.items()}
        self.tiles: dict[tuple[int, int], dict[str, np.ndarray]] = {}
        self.written: dict[tuple[int, int], int] = {}
        self._cells = 0

    # -- geometry ---------------------------------------------------------------------------------------
    def clip(self, box: CellBox) -> CellBox:
        """``box`` clipped to the frame (may come out empty)."""
        ny, nx = self.shape
        return (max(0, box[0]), max(0, box[1]), min(nx, box[2]), min(ny, box[3]))

    def tile_box(self, ty: int, tx: int) -> CellBox:
        """Cell box ``(ix0, iy0, ix1, iy1)`` of tile ``(ty, tx)``."""
        t = self.tile_cells
        return (tx * t, ty * t, min(self.shape[1], (tx + 1) * t), min(self.shape[0], (ty + 1) * t))

    def tiles_over(self, box: CellBox) -> Iterator[tuple[int, int]]:
        """Every tile ``(ty, tx)`` overlapping ``box`` (clipped), allocated or not, row by row."""
        ix0, iy0, ix1, iy1 = self.clip(box)
        if ix1 <= ix0 or iy1 <= iy0:
            return
        t = self.tile_cells
        for ty in range(iy0 // t, (iy1 - 1) // t + 1):
            for tx in range(ix0 // t, (ix1 - 1) // t + 1):
                yield ty, tx

    @property
    def allocated_cells(self) -> int:
        """Cells of the allocated tiles."""
        return self._cells

    @property
    def nbytes(self) -> int:
        """Bytes held by the allocated tiles."""
        return sum(a.nbytes for tile in self.tiles.values() for a in tile.values())

    def allocated_box(self) -> CellBox | None:
        """Bounding cell box of the allocated tiles, None when none is."""
        if not self.tiles:
            return None
        boxes = np.array([self.tile_box(ty, tx) for ty, tx in self.tiles])
        return (int(boxes[:, 0].min()), int(boxes[:, 1].min()), int(boxes[:, 2].max()), int(boxes[:, 3].max()))

    def written_box(self, since: int) -> CellBox | None:
        """Bounding cell box of the tiles written at a version after ``since``, None when none was."""
        boxes = [self.tile_box(ty, tx) for (ty, tx), v in self.written.items() if v > since]
        if not boxes:
            return None
        a = np.array(boxes)
        return (int(a[:, 0].min()), int(a[:, 1].min()), int(a[:, 2].max()), int(a[:, 3].max()))

    # -- reading and writing ----------------------------------------------------------------------------
    def read(self, box: CellBox, names: Iterable[str] | None = None) -> dict[str, np.ndarray]:
        """Dense copies of the channels ``names`` (None: every channel) over ``box`` (clipped to the frame):
        name -> (iy1-iy0, ix1-ix0)."""
        ix0, iy0, ix1, iy1 = self.clip(box)
        h, w = max(0, iy1 - iy0), max(0, ix1 - ix0)
        wanted = list(self.channels) if names is None else list(names)
        out = {name: np.zeros((h, w), self.channels[name]) for name in wanted}
        for key in self.tiles_over((ix0, iy0, ix1, iy1)):
            tile = self.tiles.get(key)
            if tile is None:
                continue
            src, dst = self._overlap(key, (ix0, iy0, ix1, iy1))
            for name in wanted:
                out[name][dst] = tile[name][src]
        return out

    def write(self, box: CellBox, arrays: Mapping[str, np.ndarray], version: int,
              allocate_zeros: bool = False) -> None:
        """Store dense arrays over ``box`` (already inside the frame; every channel given, shaped as the box).

        Allocated tiles take the box's cells; an unallocated tile is allocated only where the box holds a
        value inside it that is not all-zero bits (``allocate_zeros``: always), so writing unknown cells
        costs no memory.

        Raises:
            OptionsError: the allocated cells would exceed :data:`bipedsim.limits.MAP_CELLS`.
        """
        ix0, iy0, ix1, iy1 = box
        for key in self.tiles_over(box):
            src, dst = self._overlap(key, box)
            tile = self.tiles.get(key)
            if tile is None:
                if not allocate_zeros and not any(_nonzero(arrays[name][dst]) for name in self.channels):
                    continue
                tile = self._allocate(key)
            for name in self.channels:
                tile[name][src] = arrays[name][dst]
            self.written[key] = version

    def _allocate(self, key: tuple[int, int]) -> dict[str, np.ndarray]:
        x0, y0, x1, y1 = self.tile_box(*key)
        cells = (x1 - x0) * (y1 - y0)
        too_many = limits.MAP_CELLS.exceeded(float(self._cells + cells))
        if too_many is not None:
            raise OptionsError(f"a tiled map of {self.shape[1]} x {self.shape[0]} cells, allocated: {too_many}")
        tile = {name: np.zeros((y1 - y0, x1 - x0), dt) for name, dt in self.channels.items()}
        self.tiles[key] = tile
        self._cells += cells
        return tile

    def _overlap(self, key: tuple[int, int], box: CellBox) -> tuple[tuple[slice, slice], tuple[slice, slice]]:
        """Slices of tile ``key`` and of a dense array over ``box`` for the cells they share."""
        tx0, ty0, tx1, ty1 = self.tile_box(*key)
        ix0, iy0, ix1, iy1 = box
        x0, y0, x1, y1 = max(tx0, ix0), max(ty0, iy0), min(tx1, ix1), min(ty1, iy1)
        src = (slice(y0 - ty0, y1 - ty0), slice(x0 - tx0, x1 - tx0))
        dst = (slice(y0 - iy0, y1 - iy0), slice(x0 - ix0, x1 - ix0))
        return src, dst

    def gather(self, ix: np.ndarray, iy: np.ndarray) -> dict[str, np.ndarray]:
        """Every channel at cells ``(ix, iy)`` (int arrays of equal length, inside the frame): name -> (n,)."""
        ix, iy = np.asarray(ix, np.int64), np.asarray(iy, np.int64)
        out = {name: np.zeros(ix.shape, dt) for name, dt in self.channels.items()}
        if ix.size == 0:
            return out
        t = self.tile_cells
        tyx = (iy // t) * (self.shape[1] // t + 2) + ix // t
        for code in np.unique(tyx):
            sel = tyx == code
            ty, tx = int(iy[sel][0] // t), int(ix[sel][0] // t)
            tile = self.tiles.get((ty, tx))
            if tile is None:
                continue
            ly, lx = iy[sel] - ty * t, ix[sel] - tx * t
            for name in self.channels:
                out[name][sel] = tile[name][ly, lx]
        return out


def _nonzero(a: np.ndarray) -> bool:
    """Whether any element differs from zero bit for bit (so -0.0 counts: a tile read back must be equal)."""
    a = np.ascontiguousarray(a)
    return bool(a.view(f"u{a.itemsize}").any()) if a.dtype.kind in "fc" else bool(a.any())
