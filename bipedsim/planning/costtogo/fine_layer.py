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
      the copy bit for bit (every way of changing a map is seen, whatever it reports in ``changed_box``); the
      tiles within the reach of the changed cells are derived again on next need.
"""

from __future__ import annotations

import math
import weakref

import numpy as np

from bipedsim.grid import GridFrame
from bipedsim.planning.costtogo.classes import CellBox, TerrainClasses, TerrainClassifier
from bipedsim.sensing.heightmap import UNKNOWN, HeightMap

#: Edge of a tile of the layer [fine cells].
TILE_CELLS = 16


class FineTerrainLayer:
    """The fine rules of one height map (rules in the module doc).

    Args:
        classifier: the terrain classifier whose fine rules the layer holds.
        heightmap: the map; the layer holds it by a weak reference.

    Attributes:
        frame: the map's frame when the layer was made (a layer serves only that frame).
        blocked, straddle, wide_gap: (ny, nx) bool fine flags, valid in derived tiles.
        factor: (ny, nx) float64 surface cost factor, valid in derived tiles.
        derived: (tiles_y, tiles_x) bool, the tile is up to date.
        last_changed: fine cell box ``(ix0, iy0, ix1, iy1)`` of the cells changed since the previous refresh,
            or None when none changed.
    """

    def __init__(self, classifier: TerrainClassifier, heightmap: HeightMap) -> None:
        self.classifier = classifier
        self.map_ref = weakref.ref(heightmap)
        self.frame: GridFrame = heightmap.frame
        shape = heightmap.shape
        self.blocked = np.zeros(shape, bool)
        self.straddle = np.zeros(shape, bool)
        self.wide_gap = np.zeros(shape, bool)
        # zeros until derived: only the pages of the tiles derived are ever touched
        self.factor = np.zeros(shape, np.float64)
        ny, nx = shape
        self.derived = np.zeros((-(-ny // TILE_CELLS), -(-nx // TILE_CELLS)), bool)
        self._heights = np.empty_like(heightmap.heights_m)
        self._state = np.empty_like(heightmap.state)
        self.version = heightmap.version
        self.last_changed: CellBox | None = None
        self._watched: CellBox | None = None
        self.reach_cells = int(math.ceil(classifier.fine_reach_m / heightmap.cell_size_m - 1e-9))

    def serves(self, heightmap: HeightMap) -> bool:
        """The layer belongs to this map object, in the same frame."""
        return self.map_ref() is heightmap and self.frame == heightmap.frame

    def refresh(self, heightmap: HeightMap) -> CellBox | None:
        """Compare the map with the copy the layer was derived from; forget tiles near the changed cells.

        Returns:
            The fine cell box of the changed cells, or None when none changed (also kept in ``last_changed``
            until the map's version moves on again).
        """
        if heightmap.version == self.version:
            return None
        self.version = heightmap.version
        self.last_changed = None
        if self._watched is None:
            return None
        wx0, wy0, wx1, wy1 = self._watched
        sl = (slice(wy0, wy1), slice(wx0, wx1))
        changed = _bits(heightmap.heights_m[sl]) != _bits(self._heights[sl])
        changed |= heightmap.state[sl] != self._state[sl]
        rows = np.flatnonzero(changed.any(axis=1))
        if len(rows) == 0:
            return None
        cols = np.flatnonzero(changed[rows[0]:rows[-1] + 1].any(axis=0))
        box = (wx0 + int(cols[0]), wy0 + int(rows[0]), wx0 + int(cols[-1]) + 1, wy0 + int(rows[-1]) + 1)
        ix0, iy0, ix1, iy1 = box
        self._heights[iy0:iy1, ix0:ix1] = heightmap.heights_m[iy0:iy1, ix0:ix1]
        self._state[iy0:iy1, ix0:ix1] = heightmap.state[iy0:iy1, ix0:ix1]
        r, t = self.reach_cells, TILE_CELLS
        self.derived[max(0, iy0 - r) // t:-(-(iy1 + r) // t), max(0, ix0 - r) // t:-(-(ix1 + r) // t)] = False
        self.last_changed = box
        return box

    def ensure(self, heightmap: HeightMap, box: CellBox) -> int:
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
        missing = ~self.derived[ty0:ty1, tx0:tx1]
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

    def _watch(self, crop: CellBox, heightmap: HeightMap) -> None:
        """Grow the watched box over a crop just derived from, taking the map's cells into the copy.

        Inside the old watched box the copy already equals the map (refreshed since its last change); outside
        it no derived tile read the map, so the copy may take the map's cells as they are now.
        """
        watched = _union(self._watched, crop)
        if watched != self._watched:
            ix0, iy0, ix1, iy1 = watched
            self._heights[iy0:iy1, ix0:ix1] = heightmap.heights_m[iy0:iy1, ix0:ix1]
            self._state[iy0:iy1, ix0:ix1] = heightmap.state[iy0:iy1, ix0:ix1]
            self._watched = watched

    def classes(self, heightmap: HeightMap, frame: GridFrame) -> TerrainClasses:
        """The coarse terrain classes of every cell of the coarse grid ``frame``, equal to
        ``classifier.classify(heightmap, frame)`` (the same fine crop, coarsened the same way)."""
        clf = self.classifier
        self.refresh(heightmap)
        box = (0, 0, frame.nx, frame.ny)
        crop = clf.fine_crop(heightmap, frame, box)
        self.ensure(heightmap, crop)
        fx0, fy0, fx1, fy1 = crop
        sl = (slice(fy0, fy1), slice(fx0, fx1))
        imp, unk, strad, surf = clf.coarsen(
            heightmap.frame.window(crop), heightmap.state[sl] == UNKNOWN, np.ascontiguousarray(self.blocked[sl]),
            np.ascontiguousarray(self.straddle[sl]), np.ascontiguousarray(self.wide_gap[sl]),
            np.ascontiguousarray(self.factor[sl]), frame, box)
        return clf.terrain(frame, imp, unk, strad, surf)

    def _derive(self, heightmap: HeightMap, tiles: CellBox) -> int:
        """Derive the fine rules of the tile box ``tiles`` from a crop grown by the reach of the rules."""
        t, r = TILE_CELLS, self.reach_cells
        ny, nx = heightmap.shape
        tx0, ty0, tx1, ty1 = tiles
        ix0, iy0, ix1, iy1 = tx0 * t, ty0 * t, min(nx, tx1 * t), min(ny, ty1 * t)
        cx0, cy0, cx1, cy1 = max(0, ix0 - r), max(0, iy0 - r), min(nx, ix1 + r), min(ny, iy1 + r)
        heights = heightmap.heights_m[cy0:cy1, cx0:cx1]
        state = heightmap.state[cy0:cy1, cx0:cx1]
        f = heightmap.cell_size_m
        blocked, straddle, wide_gap = self.classifier.fine_rules(heights, state, f)
        factor = self.classifier.surface_factor(heights, state, f)
        inner = (slice(iy0 - cy0, iy1 - cy0), slice(ix0 - cx0, ix1 - cx0))
        out = (slice(iy0, iy1), slice(ix0, ix1))
        self.blocked[out] = blocked[inner]
        self.straddle[out] = straddle[inner]
        self.wide_gap[out] = wide_gap[inner]
        self.factor[out] = factor[inner]
        self.derived[ty0:ty1, tx0:tx1] = True
        self._watch((cx0, cy0, cx1, cy1), heightmap)
        return (iy1 - iy0) * (ix1 - ix0)


def _union(a: CellBox | None, b: CellBox) -> CellBox:
    """The bounding box of two cell boxes (``a`` None: ``b``)."""
    if a is None:
        return b
    return (min(a[0], b[0]), min(a[1], b[1]), max(a[2], b[2]), max(a[3], b[3]))


def _runs(row: np.ndarray) -> list[tuple[int, int]]:
    """Half-open index ranges ``(i0, i1)`` of the runs of True in a 1-d bool array."""
    edges = np.flatnonzero(np.diff(np.concatenate([[0], row.astype(np.int8), [0]])))
    return [(int(a), int(b)) for a, b in zip(edges[::2], edges[1::2], strict=True)]


def _bits(a: np.ndarray) -> np.ndarray:
    """The array's values as unsigned integers of the same width (a bit-for-bit comparison, NaN included)."""
    return np.ascontiguousarray(a).view(f"u{a.itemsize}")
