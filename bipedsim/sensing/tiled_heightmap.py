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

from bipedsim import limits
from bipedsim.errors import ReportError
from bipedsim.grid import FramedRaster, GridFrame
from bipedsim.sensing.heightmap import (
    SIDE,
    STATE_NAMES,
    SURFACE,
    UNKNOWN,
    HeightMap,
    read_npz,
    save_dense_npz,
    scan_cells,
)
from bipedsim.sensing.npz_stream import npz_stream
from bipedsim.tiles import CellBox, TileStore

#: Edge of a tile [cells] (2.56 m at 0.02 m cells; a multiple of the cost-to-go layer's tile).
TILE_CELLS = 128
#: An explored box of more cells than this is pictured pooled (:meth:`TiledHeightMap.overview`) [cells].
PICTURE_CELLS = 4_000_000
#: Format version of a tiled ``sensed.npz`` (a map whose explored box is too large to hold densely).
NPZ_TILED_VERSION = 2

_CHANNELS = {"heights_m": np.float32, "state": np.uint8, "variance_m2": np.float32}


class TiledHeightMap(FramedRaster):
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

    frame: GridFrame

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

    def overview(self, max_cells: int = PICTURE_CELLS) -> HeightMap | None:
        """The explored box for a picture: :meth:`explored` when it holds at most ``max_cells`` cells, else pooled.

        Pooled, each pixel is a block of k x k cells, k the smallest power of two (at most a tile) that brings
        the box within ``max_cells``: SURFACE at the highest SURFACE height when any cell of the block is
        SURFACE, else SIDE at the highest SIDE height when any is SIDE, else UNKNOWN; its variance is the
        block's largest. The frame's cells are then k times larger. None when nothing was sensed.
        """
        box = self.explored_box()
        if box is None:
            return None
        ix0, iy0, ix1, iy1 = box
        t, k = self.tiles.tile_cells, 1
        while (ix1 - ix0) * (iy1 - iy0) > max_cells * k * k and t % (2 * k) == 0:
            k *= 2
        if k == 1:
            return self.window(box)
        nyc, nxc = -(-(iy1 - iy0) // k), -(-(ix1 - ix0) // k)
        heights = np.zeros((nyc, nxc), np.float32)
        state = np.zeros((nyc, nxc), np.uint8)
        variance = np.zeros((nyc, nxc), np.float32)
        for (ty, tx), tile in self.tiles.tiles.items():
            bx0, by0 = tx * t, ty * t  # a multiple of k, as is the explored box's corner
            h, s, v = (_pad_to(tile[name], k) for name in ("heights_m", "state", "variance_m2"))
            by, bx = h.shape[0] // k, h.shape[1] // k
            blocks = (by, k, bx, k)
            surface, side = (s == SURFACE).reshape(blocks), (s == SIDE).reshape(blocks)
            top = np.where(surface, h.reshape(blocks), -np.inf).max(axis=(1, 3))
            wall = np.where(side, h.reshape(blocks), -np.inf).max(axis=(1, 3))
            any_top, any_side = surface.any(axis=(1, 3)), side.any(axis=(1, 3))
            cy, cx = (by0 - iy0) // k, (bx0 - ix0) // k
            cut = (slice(cy, cy + by), slice(cx, cx + bx))
            heights[cut] = np.where(any_top, top, np.where(any_side, wall, 0.0))
            state[cut] = np.where(any_top, SURFACE, np.where(any_side, SIDE, UNKNOWN))
            variance[cut] = v.reshape(blocks).max(axis=(1, 3))
        x0, y0 = self.frame.origin_xy
        c = self.frame.cell_size_m
        frame = GridFrame((x0 + ix0 * c, y0 + iy0 * c), c * k, (nyc, nxc))
        return HeightMap(frame, heights, state, self.version, None, variance)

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
        """Write the map as ``sensed.npz``, atomically (formats in docs/manual/outputs.md).

        An explored box within :data:`bipedsim.limits.MAP_CELLS` is written as :meth:`HeightMap.save_npz`
        does (``origin_xy`` is the box's corner; an empty map writes a 0 x 0 map at the world's origin). A
        larger one is written tile by tile: ``tile_heights_m``, ``tile_classes``, ``tile_variance_m2``
        (n, t, t) (tiles cut at the map's edge padded with unknown cells), ``tile_yx`` (n, 2) int64 tile
        rows and columns, ``tile_cells`` () int64, ``shape`` (2,) int64 cells of the whole map, ``origin_xy``
        (2,) float64 the world corner of cell ``[0, 0]``, ``cell_size_m``, ``class_names`` and ``version``
        (2). :meth:`load_npz` reads both. Either is written straight from the tiles (a band of tile rows, or
        one tile, at a time), never from a dense copy of the box.
        """
        box = self.explored_box()
        if box is None:
            self.window((0, 0, 0, 0)).save_npz(path)
        elif limits.MAP_CELLS.exceeded(float(box[2] - box[0]) * float(box[3] - box[1])) is None:
            self._save_dense_npz(path, box)
        else:
            self._save_tiled_npz(path)

    def _save_dense_npz(self, path: str | Path, box: CellBox) -> None:
        """The explored ``box`` as a dense archive, read from the tiles one band of tile rows at a time."""
        ix0, iy0, ix1, iy1 = box
        t = self.tiles.tile_cells

        def rows(name: str) -> Iterator[np.ndarray]:
            for r0 in range(iy0, iy1, t):
                yield self.tiles.read((ix0, r0, ix1, min(iy1, r0 + t)), (name,))[name]

        frame = self.frame.window(box)
        save_dense_npz(path, frame.shape, frame.cell_size_m, frame.origin_xy, rows)

    def _save_tiled_npz(self, path: str | Path) -> None:
        """Every allocated tile (format 2), one tile at a time."""
        keys = sorted(self.tiles.tiles)
        t = self.tiles.tile_cells
        shape = (len(keys), t, t)

        def tiles(name: str) -> Iterator[np.ndarray]:
            return (_pad_to(self.tiles.tiles[key][name], t, t) for key in keys)

        with npz_stream(path) as z:
            z.chunks("tile_heights_m", shape, np.float32, tiles("heights_m"))
            z.chunks("tile_classes", shape, np.uint8, tiles("state"))
            z.chunks("tile_variance_m2", shape, np.float32, tiles("variance_m2"))
            z.array("tile_yx", np.array(keys, np.int64).reshape(-1, 2))
            z.array("tile_cells", np.int64(t))
            z.array("shape", np.array(self.shape, np.int64))
            z.array("class_names", np.array(STATE_NAMES))
            z.array("cell_size_m", np.float64(self.cell_size_m))
            z.array("origin_xy", np.asarray(self.origin_xy, np.float64))
            z.array("version", np.int64(NPZ_TILED_VERSION))

    @classmethod
    def load_npz(cls, path: str | Path) -> TiledHeightMap:
        """Read a ``sensed.npz`` of either format (:meth:`save_npz`) into a tiled map.

        A dense archive becomes a tiled map on the archive's own frame (its ``origin_xy`` is its corner).

        Raises:
            ReportError: the file is missing, not a NumPy archive, or lacks an array or has one of the wrong shape.
        """
        p = Path(path)
        arrays = read_npz(p)
        if "tile_heights_m" not in arrays:
            hm = HeightMap.load_npz(p)
            out = cls(GridFrame(hm.origin_xy, hm.cell_size_m, hm.shape, sparse=True))
            with out.edit((0, 0, hm.shape[1], hm.shape[0])) as w:
                w.heights_m[...], w.state[...], w.variance_m2[...] = hm.heights_m, hm.state, hm.variance_m2
                w.version += 1
            return out
        for key in ("tile_classes", "tile_variance_m2", "tile_yx", "tile_cells", "shape", "cell_size_m", "origin_xy"):
            if key not in arrays:
                raise ReportError(str(p), key, "missing from the tiled archive")
        t = int(arrays["tile_cells"])
        heights, classes, var, yx = (arrays[k] for k in ("tile_heights_m", "tile_classes", "tile_variance_m2",
                                                         "tile_yx"))
        n = len(yx)
        if (t < 1 or yx.shape != (n, 2) or any(a.shape != (n, t, t) for a in (heights, classes, var))
                or arrays["shape"].shape != (2,) or arrays["origin_xy"].shape != (2,)):
            raise ReportError(str(p), "tile_heights_m", f"tile arrays {heights.shape}, {classes.shape}, {var.shape} "
                              f"and tile_yx {yx.shape} do not form (n, {t}, {t}) tiles")
        cell = float(arrays["cell_size_m"])
        if not cell > 0:
            raise ReportError(str(p), "cell_size_m", f"must be positive, got {cell}")
        ny, nx = (int(v) for v in arrays["shape"])
        ox, oy = (float(v) for v in arrays["origin_xy"])
        out = cls(GridFrame((ox, oy), cell, (ny, nx), sparse=True), t)
        for i, (ty, tx) in enumerate(yx.tolist()):
            bx0, by0, bx1, by1 = out.tiles.tile_box(int(ty), int(tx))
            if bx1 <= bx0 or by1 <= by0:
                raise ReportError(str(p), "tile_yx", f"tile ({ty}, {tx}) lies outside the {nx} x {ny} cell map")
            cut = (slice(0, by1 - by0), slice(0, bx1 - bx0))
            out.tiles.write((bx0, by0, bx1, by1), {"heights_m": heights[i][cut].astype(np.float32),
                                                   "state": classes[i][cut].astype(np.uint8),
                                                   "variance_m2": var[i][cut].astype(np.float32)}, 1)
        out.version = 1
        return out


def _pad_to(a: np.ndarray, k: int, size: int | None = None) -> np.ndarray:
    """``a`` (h, w) padded with zeros (UNKNOWN cells) at its far edges to a multiple of ``k`` (or to ``size``)."""
    h, w = a.shape
    ph = (size - h) if size is not None else -h % k
    pw = (size - w) if size is not None else -w % k
    return a if ph == 0 and pw == 0 else np.pad(a, ((0, ph), (0, pw)))


#: A sensed map of either kind: both read through ``window``/``cells_at`` and write through ``edit``.
AnyHeightMap = HeightMap | TiledHeightMap
