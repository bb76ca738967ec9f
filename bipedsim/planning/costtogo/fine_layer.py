"""The fine terrain rules of a whole height map, derived lazily per tile and refreshed where the map changed.

The fine rules (blocked, straddle and wide-gap cells, the surface cost factor; see
:mod:`bipedsim.planning.costtogo.classes`) are the costly part of the terrain classes. Their value at a fine
cell depends only on the map within the reach of the rules (:attr:`TerrainClassifier.fine_reach_m`), so a region's
coarse classes can be coarsened from a crop of one map-wide layer instead of re-deriving the fine rules over
every region the robot asks for.

Layout and upkeep:
    * The map is split into square tiles of :data:`TILE_CELLS` fine cells. A tile is derived on first need,
      from a fine crop grown by the reach (clipped to the map), like a region's crop.
    * The layer keeps a copy of the map it was derived from, over the box the derived tiles read (their bounding
      box grown by the reach). When the map's version moves on, the heights and states there are compared with
      the copy bit for bit (every way of changing a map is seen, whatever it reports in ``changed_box``), over
      the part of that box the map may have written since (:meth:`HeightMap.written_box`: all of it for a dense
      map, the tiles written since for a tiled one); the tiles within the reach of the changed cells are
      derived again on next need.
    * Every per-cell array (the rules, the copy, the derived flags) is held in tiles of
      :data:`STORE_TILE_CELLS` cells (:class:`bipedsim.tiles.TileStore`), allocated only where a value is not
      zero, so the layer's memory grows with the known part of the map, not with the world.
"""

from __future__ import annotations

import math
import weakref

import numpy as np

from bipedsim.grid import GridFrame
from bipedsim.planning.costtogo.classes import CellBox, TerrainClasses, TerrainClassifier
from bipedsim.sensing.heightmap import UNKNOWN
from bipedsim.sensing.tiled_heightmap import AnyHeightMap
from bipedsim.tiles import TileStore

#: Edge of a tile of the layer [fine cells]: the unit derived at once.
TILE_CELLS = 16
#: Edge of a storage tile of the layer's arrays [fine cells] (a multiple of :data:`TILE_CELLS`).
STORE_TILE_CELLS = 8 * TILE_CELLS

_RULES = {"blocked": np.bool_, "straddle": np.bool_, "wide_gap": np.bool_, "factor": np.float64}
_COPY = {"heights_m": np.float32, "state": np.uint8}


class FineTerrainLayer:
    """The fine rules of one height map (rules in the module doc).

    Args:
        classifier: the terrain classifier whose fine rules the layer holds.
        heightmap: the map; the layer holds it by a weak reference.

    Attributes:
        frame: the map's frame when the layer was made (a layer serves only that frame).
        rules: tiled (ny, nx) channels ``blocked``, ``straddle``, ``wide_gap`` (bool fine flags) and ``factor``
            (float64 surface cost factor), valid in derived tiles.
        derived: tiled (tiles_y, tiles_x) channel ``derived``, bool: the tile is up to date.
        last_changed: fine cell box ``(ix0, iy0, ix1, iy1)`` of the cells changed since the previous refresh,
            or None when none changed.
    """

    def __init__(self, classifier: TerrainClassifier, heightmap: AnyHeightMap) -> None:
        self.classifier = classifier
        self.map_ref = weakref.ref(heightmap)
        self.frame: GridFrame = heightmap.frame
        shape = heightmap.shape
        self.rules = TileStore(shape, STORE_TILE_CELLS, _RULES)
        ny, nx = shape
        self.derived = TileStore((-(-ny // TILE_CELLS), -(-nx // TILE_CELLS)), STORE_TILE_CELLS // TILE_CELLS,
                                 {"derived": np.bool_})
        self._copy = TileStore(shape, STORE_TILE_CELLS, _COPY)
        self.version = heightmap.version
        self.last_changed: CellBox | None = None
        self._watched: CellBox | None = None
        self.reach_cells = int(math.ceil(classifier.fine_reach_m / heightmap.cell_size_m - 1e-9))

    @property
    def nbytes(self) -> int:
        """Bytes held by the layer's tiles."""
        return self.rules.nbytes + self.derived.nbytes + self._copy.nbytes

    def serves(self, heightmap: AnyHeightMap) -> bool:
        """The layer belongs to this map object, in the same frame."""
        return self.map_ref() is heightmap and self.frame == heightmap.frame

    def refresh(self, heightmap: AnyHeightMap) -> CellBox | None:
        """Compare the map with the copy the layer was derived from; forget tiles near the changed cells.

        Returns:
            The fine cell box of the changed cells, or None when none changed (also kept in ``last_changed``
            until the map's version moves on again).
        """
        if heightmap.version == self.version:
            return None
        written = heightmap.written_box(self.version)
        self.version = heightmap.version
        self.last_changed = None
        if self._watched is None or written is None:
            return None
        wx0, wy0, wx1, wy1 = _intersection(self._watched, written)
        if wx1 <= wx0 or wy1 <= wy0:
            return None
        now = heightmap.window((wx0, wy0, wx1, wy1))
        then = self._copy.read((wx0, wy0, wx1, wy1))
        changed = _bits(now.heights_m) != _bits(then["heights_m"])
        changed |= now.state != then["state"]
        rows = np.flatnonzero(changed.any(axis=1))
        if len(rows) == 0:
            return None
        cols = np.flatnonzero(changed[rows[0]:rows[-1] + 1].any(axis=0))
        box = (wx0 + int(cols[0]), wy0 + int(rows[0]), wx0 + int(cols[-1]) + 1, wy0 + int(rows[-1]) + 1)
        ix0, iy0, ix1, iy1 = box
        sl = (slice(iy0 - wy0, iy1 - wy0), slice(ix0 - wx0, ix1 - wx0))
        self._copy.write(box, {"heights_m": now.heights_m[sl], "state": now.state[sl]}, self.version)
        r, t = self.reach_cells, TILE_CELLS
        stale = (max(0, ix0 - r) // t, max(0, iy0 - r) // t, -(-(ix1 + r) // t), -(-(iy1 + r) // t))
        stale = self.derived.clip(stale)
        self.derived.write(stale, {"derived": np.zeros((stale[3] - stale[1], stale[2] - stale[0]), bool)},
                           self.version)
        self.last_changed = box
        return box

    def ensure(self, heightmap: AnyHeightMap, box: CellBox) -> int:
        """Derive the tiles overlapping the fine cell box ``box`` that are not up to date.

        Call :meth:`refresh` first, after the map's last change. Runs of missing tiles along a tile row are
        derived together, and equal runs of consecutive tile rows merge into one box (a region moving along x
        or y needs one box per side).

        Returns:
            number of fine cells derived.
        """
        t = TILE_CELLS
        ix0, iy0, ix1, iy1 = box
        tx0, ty0, tx1, ty1 = ix0 // t, iy0 // t, -(-ix1 // t), -(-iy1 // t)
        missing = ~self.derived.read((tx0, ty0, tx1, ty1))["derived"]
        if not missing.any():
            return 0
        runs_per_row = [_runs(row) for row in missing]
        done = 0
        open_runs: dict[tuple[int, int], int] = {}
        for ty, runs in enumerate([*runs_per_row, []]):
            for run in list(open_runs):
                if run not in runs:
                    done += self._derive(heightmap, (tx0 + run[0], ty0 + open_runs.pop(run), tx0 + run[1], ty0 + ty))
            for run in runs:
                open_runs.setdefault(run, ty)
        return done

    def _watch(self, crop: CellBox, heightmap: AnyHeightMap) -> None:
        """Grow the watched box over a crop just derived from, taking the map's cells into the copy.

        Inside the old watched box the copy already equals the map (refreshed since its last change); outside
        it no derived tile read the map, so the copy takes the map's cells as they are now (only there).
        """
        watched = _union(self._watched, crop)
        if watched != self._watched:
            for part in _difference(watched, self._watched):
                now = heightmap.window(part)
                self._copy.write(part, {"heights_m": now.heights_m, "state": now.state}, self.version)
            self._watched = watched

    def classes(self, heightmap: AnyHeightMap, frame: GridFrame) -> TerrainClasses:
        """The coarse terrain classes of every cell of the coarse grid ``frame``, equal to
        ``classifier.classify(heightmap, frame)`` (the same fine crop, coarsened the same way)."""
        clf = self.classifier
        self.refresh(heightmap)
        box = (0, 0, frame.nx, frame.ny)
        crop = clf.fine_crop(heightmap, frame, box)
        self.ensure(heightmap, crop)
        rules = self.rules.read(crop)
        imp, unk, strad, surf = clf.coarsen(
            heightmap.frame.window(crop), heightmap.window(crop).state == UNKNOWN, rules["blocked"],
            rules["straddle"], rules["wide_gap"], rules["factor"], frame, box)
        return clf.terrain(frame, imp, unk, strad, surf)

    def _derive(self, heightmap: AnyHeightMap, tiles: CellBox) -> int:
        """Derive the fine rules of the tile box ``tiles`` from a crop grown by the reach of the rules."""
        t, r = TILE_CELLS, self.reach_cells
        ny, nx = heightmap.shape
        tx0, ty0, tx1, ty1 = tiles
        ix0, iy0, ix1, iy1 = tx0 * t, ty0 * t, min(nx, tx1 * t), min(ny, ty1 * t)
        cx0, cy0, cx1, cy1 = max(0, ix0 - r), max(0, iy0 - r), min(nx, ix1 + r), min(ny, iy1 + r)
        crop = heightmap.window((cx0, cy0, cx1, cy1))
        heights, state = crop.heights_m, crop.state
        f = heightmap.cell_size_m
        blocked, straddle, wide_gap = self.classifier.fine_rules(heights, state, f)
        factor = self.classifier.surface_factor(heights, state, f)
        inner = (slice(iy0 - cy0, iy1 - cy0), slice(ix0 - cx0, ix1 - cx0))
        self.rules.write((ix0, iy0, ix1, iy1), {"blocked": blocked[inner], "straddle": straddle[inner],
                                                "wide_gap": wide_gap[inner], "factor": factor[inner]}, self.version)
        self.derived.write((tx0, ty0, tx1, ty1), {"derived": np.ones((ty1 - ty0, tx1 - tx0), bool)}, self.version)
        self._watch((cx0, cy0, cx1, cy1), heightmap)
        return (iy1 - iy0) * (ix1 - ix0)


def _union(a: CellBox | None, b: CellBox) -> CellBox:
    """The bounding box of two cell boxes (``a`` None: ``b``)."""
    if a is None:
        return b
    return (min(a[0], b[0]), min(a[1], b[1]), max(a[2], b[2]), max(a[3], b[3]))


def _intersection(a: CellBox, b: CellBox) -> CellBox:
    """The overlap of two cell boxes (may be empty: ``x1 <= x0`` or ``y1 <= y0``)."""
    return (max(a[0], b[0]), max(a[1], b[1]), min(a[2], b[2]), min(a[3], b[3]))


def _difference(outer: CellBox, inner: CellBox | None) -> list[CellBox]:
    """Up to four boxes covering ``outer`` minus ``inner`` (``inner`` lies inside ``outer``; None: empty)."""
    if inner is None:
        return [outer]
    ox0, oy0, ox1, oy1 = outer
    ix0, iy0, ix1, iy1 = inner
    parts = [(ox0, oy0, ox1, iy0), (ox0, iy1, ox1, oy1), (ox0, iy0, ix0, iy1), (ix1, iy0, ox1, iy1)]
    return [p for p in parts if p[2] > p[0] and p[3] > p[1]]


def _runs(row: np.ndarray) -> list[tuple[int, int]]:
    """Half-open index ranges ``(i0, i1)`` of the runs of True in a 1-d bool array."""
    edges = np.flatnonzero(np.diff(np.concatenate([[0], row.astype(np.int8), [0]])))
    return [(int(a), int(b)) for a, b in zip(edges[::2], edges[1::2], strict=True)]


def _bits(a: np.ndarray) -> np.ndarray:
    """The array's values as unsigned integers of the same width (a bit-for-bit comparison, NaN included)."""
    return np.ascontiguousarray(a).view(f"u{a.itemsize}")
