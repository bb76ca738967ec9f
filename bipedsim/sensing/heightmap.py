"""The 2.5D height map: a grid of heights with a per-cell observation state.

The map lies on a :class:`bipedsim.grid.GridFrame` (cell ``[iy, ix]`` as documented there).

States:
    UNKNOWN: never hit. Never stand on it.
    SURFACE: the top of whatever is there was hit from above; ``heights_m`` is its height.
    SIDE: only a near-vertical face was hit (a wall or tall box seen from the side); ``heights_m`` is a lower
        bound of the true height.

Fusion rule (also in docs/manual/sensing.md): a scan touches the cells its hits fall in. Each hit carries a height
variance (zero for an exact sensor). In each touched cell the scan's estimate is the mean of its *upper cluster*:
the hits within ``CLUSTER_SIGMAS`` standard deviations of the highest hit (with exact ranges, the highest hit
itself, so a cell straddling an edge takes the upper surface); its variance is the cluster's mean variance over
its size. The state is SURFACE when an upward-facing hit is in the upper cluster, SIDE otherwise (SIDE heights
stay the highest hit: a lower bound). The scan's estimate then meets what the cell held:
    * consistent (both SURFACE and within ``GATE_SIGMAS`` of their combined standard deviation): the
      minimum-variance (inverse-variance weighted) mean of the two, with the reduced variance; repeated noisy
      hits of the same floor converge on it;
    * otherwise the latest scan wins: cells it touches are overwritten, so an obstacle that has gone is cleared
      once its cells are seen again. Cells it does not touch keep what they had.
With an exact sensor every variance is zero and this is "highest hit, latest scan wins".
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Iterator
from contextlib import AbstractContextManager, contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import Protocol

import numpy as np

from bipedsim.errors import ReportError
from bipedsim.grid import FramedRaster, GridFrame
from bipedsim.sensing.fuse_kernel import fuse_hits
from bipedsim.sensing.hole_fill_kernel import fill_holes_in_box
from bipedsim.sensing.npz_stream import npz_stream

UNKNOWN = np.uint8(0)
SURFACE = np.uint8(1)
SIDE = np.uint8(2)
#: The names of the states, indexed by their value (``classes`` of a saved ``sensed.npz``).
STATE_NAMES = ("unknown", "surface", "side")
#: Format version of :meth:`HeightMap.save_npz` files.
NPZ_VERSION = 1

#: Hits within this many standard deviations of a cell's highest hit form its upper cluster.
CLUSTER_SIGMAS = 3.0
#: A scan's cell estimate within this many combined standard deviations of the stored one is fused with it.
GATE_SIGMAS = 3.0
#: Heights closer than this are equal [m] (exact sensors).
HEIGHT_EPS_M = 1e-6


@dataclass
class HeightMap(FramedRaster):
    """A height grid over a rectangle of the world.

    Attributes:
        frame: where the grid lies in the world (origin, cell size, shape); cell ``[iy, ix]`` as in
            :mod:`bipedsim.grid`. ``origin_xy``, ``cell_size_m``, ``shape`` and ``size_xy`` read from it.
        heights_m: (ny, nx) float32 heights above the floor [m]; 0 where unknown.
        state: (ny, nx) uint8, one of UNKNOWN, SURFACE, SIDE.
        variance_m2: (ny, nx) float32 variance of each cell's height estimate [m^2]; 0 for exact sensing.
        version: incremented by every change, so consumers can cache per version.
        changed_box: (ix0, iy0, ix1, iy1) half-open cell box the last change touched, or None.
    """

    frame: GridFrame
    heights_m: np.ndarray
    state: np.ndarray
    version: int = 0
    changed_box: tuple[int, int, int, int] | None = None
    variance_m2: np.ndarray = None  # type: ignore[assignment]  # zeros when not given

    def __post_init__(self) -> None:
        if self.heights_m.shape != self.frame.shape or self.state.shape != self.frame.shape:
            raise ValueError(f"height map arrays {self.heights_m.shape}, {self.state.shape} do not match the "
                             f"frame's shape {self.frame.shape}")
        if self.variance_m2 is None:
            self.variance_m2 = np.zeros(self.heights_m.shape, np.float32)

    @classmethod
    def empty(cls, size_xy: tuple[float, float], cell_size_m: float,
              origin_xy: tuple[float, float] = (0.0, 0.0)) -> HeightMap:
        """An all-unknown map covering ``origin..origin+size``."""
        frame = GridFrame.covering(size_xy, cell_size_m, origin_xy)
        return cls(frame, heights_m=np.zeros(frame.shape, np.float32), state=np.zeros(frame.shape, np.uint8))

    @property
    def known(self) -> np.ndarray:
        """(ny, nx) bool: cells whose top surface has been observed."""
        return self.state == SURFACE

    @property
    def seen(self) -> np.ndarray:
        """(ny, nx) bool: cells hit at all (SURFACE or SIDE)."""
        return self.state != UNKNOWN

    def copy(self) -> HeightMap:
        """An independent copy (arrays copied; the same version and changed box)."""
        return HeightMap(self.frame, self.heights_m.copy(), self.state.copy(), self.version, self.changed_box,
                         self.variance_m2.copy())

    def window(self, box: tuple[int, int, int, int]) -> HeightMap:
        """A copy of the half-open cell box ``(ix0, iy0, ix1, iy1)`` (clipped to the map), on its own frame."""
        ix0, iy0 = max(0, box[0]), max(0, box[1])
        ix1, iy1 = min(self.shape[1], box[2]), min(self.shape[0], box[3])
        cut = (slice(iy0, iy1), slice(ix0, ix1))
        return HeightMap(self.frame.window((ix0, iy0, ix1, iy1)), self.heights_m[cut].copy(), self.state[cut].copy(),
                         self.version, None, self.variance_m2[cut].copy())

    @contextmanager
    def edit(self, box: tuple[int, int, int, int]) -> Iterator[HeightMap]:
        """The cells of ``box`` (clipped) as a map on its own frame whose arrays are views of this map's.

        Changes made through it are this map's; its version steps and changed box (window cells) are carried
        over when the block ends. :class:`bipedsim.sensing.tiled_heightmap.TiledHeightMap` has the same method
        (there the window is a copy, stored back into the tiles).
        """
        ix0, iy0 = max(0, box[0]), max(0, box[1])
        ix1, iy1 = max(ix0, min(self.shape[1], box[2])), max(iy0, min(self.shape[0], box[3]))
        cut = (slice(iy0, iy1), slice(ix0, ix1))
        w = HeightMap(self.frame.window((ix0, iy0, ix1, iy1)), self.heights_m[cut], self.state[cut], self.version,
                      None, self.variance_m2[cut])
        yield w
        self.version = w.version
        if w.changed_box is not None:
            bx0, by0, bx1, by1 = w.changed_box
            self.changed_box = (bx0 + ix0, by0 + iy0, bx1 + ix0, by1 + iy0)

    def cells_at(self, ix: np.ndarray, iy: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Heights (n,) float32 [m] and states (n,) uint8 of the cells ``(ix, iy)`` (int arrays, on the map)."""
        return self.heights_m[iy, ix], self.state[iy, ix]

    def explored_box(self) -> tuple[int, int, int, int] | None:
        """The cell box that holds every cell ever written: the whole map (a tiled map: its allocated tiles)."""
        return (0, 0, self.shape[1], self.shape[0])

    def explored(self) -> HeightMap | None:
        """The map over :meth:`explored_box`: the map itself (a tiled map: a dense copy of its allocated box)."""
        return self

    def overview(self, max_cells: int = 0) -> HeightMap | None:
        """The map for a picture: the map itself (a tiled map pools a very large explored box)."""
        return self

    def written_box(self, since_version: int) -> tuple[int, int, int, int] | None:
        """A cell box holding every cell changed after ``since_version``: the whole map unless the version is
        still that one (a tiled map answers per tile)."""
        return None if since_version == self.version else (0, 0, self.shape[1], self.shape[0])

    def save_npz(self, path: str | Path) -> None:
        """Write the map as a compressed NumPy archive (``sensed.npz`` of a run), atomically.

        The archive holds ``heights_m`` (ny, nx) float32 [m], ``classes`` (ny, nx) uint8 (the state: 0 unknown,
        1 surface, 2 side; names in ``class_names``), ``variance_m2`` (ny, nx) float32 [m^2], ``cell_size_m``
        () float64 [m], ``origin_xy`` (2,) float64, the world position of the outer corner of cell ``[0, 0]``
        [m], and ``version`` () int64. Cell ``[iy, ix]`` covers ``origin + (ix, iy) * cell_size`` to one cell
        further. Read it back with :meth:`load_npz`, or with plain ``numpy.load``.
        """
        channels = {"heights_m": self.heights_m, "state": self.state, "variance_m2": self.variance_m2}
        save_dense_npz(path, self.shape, self.cell_size_m, self.origin_xy, lambda name: [channels[name]])

    @classmethod
    def load_npz(cls, path: str | Path) -> HeightMap:
        """Read a map written by :meth:`save_npz` (e.g. ``RUN_DIR/sensed.npz``).

        Raises:
            ReportError: the file is missing, not a NumPy archive, or lacks an array or has one of the wrong shape.
        """
        p = Path(path)
        arrays = read_npz(p)
        if "tile_heights_m" in arrays:
            raise ReportError(str(p), "tile_heights_m", "a tiled archive (a map too large to hold densely): read it "
                              "with bipedsim.sensing.tiled_heightmap.TiledHeightMap.load_npz")
        for key in ("heights_m", "classes", "cell_size_m", "origin_xy"):
            if key not in arrays:
                raise ReportError(str(p), key, "missing from the archive")
        heights, classes = arrays["heights_m"], arrays["classes"]
        if heights.ndim != 2 or classes.shape != heights.shape or arrays["origin_xy"].shape != (2,):
            raise ReportError(str(p), "heights_m", f"shapes {heights.shape}, {classes.shape} and origin "
                              f"{arrays['origin_xy'].shape} do not form a (ny, nx) map")
        cell = float(arrays["cell_size_m"])
        if not cell > 0:
            raise ReportError(str(p), "cell_size_m", f"must be positive, got {cell}")
        ny, nx = heights.shape
        frame = GridFrame((float(arrays["origin_xy"][0]), float(arrays["origin_xy"][1])), cell, (int(ny), int(nx)))
        variance = arrays.get("variance_m2")
        if variance is None or variance.shape != heights.shape:
            variance = np.zeros(heights.shape, np.float32)
        return cls(frame, heights.astype(np.float32), classes.astype(np.uint8), variance_m2=variance.astype(np.float32))

    def height_std_m(self, box: tuple[int, int, int, int] | None = None, quantile: float = 0.9) -> float:
        """A high quantile of the height standard deviation over the SURFACE cells of ``box`` (0 if none) [m]."""
        ny, nx = self.shape
        ix0, iy0, ix1, iy1 = box if box is not None else (0, 0, nx, ny)
        var = self.variance_m2[iy0:iy1, ix0:ix1][self.state[iy0:iy1, ix0:ix1] == SURFACE]
        if len(var) == 0 or not var.any():
            return 0.0
        return float(np.sqrt(np.quantile(var, quantile)))

    def cell_index(self, xy: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Cell indices ``(ix, iy)`` (int64 arrays) of world points ``xy`` (n, 2); see :meth:`GridFrame.cell_index`."""
        return self.frame.cell_index(xy)

    def cell_centers(self) -> tuple[np.ndarray, np.ndarray]:
        """World x (nx,) and y (ny,) of cell centres; see :meth:`GridFrame.cell_centers`."""
        return self.frame.cell_centers()

    def in_bounds(self, ix: np.ndarray, iy: np.ndarray) -> np.ndarray:
        """bool: the cells lie on the map; see :meth:`GridFrame.in_bounds`."""
        return self.frame.in_bounds(ix, iy)

    def height_at(self, xy: np.ndarray) -> np.ndarray:
        """Heights (n,) at world points; NaN where unknown or outside the map."""
        ix, iy = self.frame.cell_index(xy)
        ok = self.frame.in_bounds(ix, iy)
        out = np.full(len(ix), np.nan)
        out[ok] = np.where(self.state[iy[ok], ix[ok]] == SURFACE, self.heights_m[iy[ok], ix[ok]], np.nan)
        return out

    def fuse(self, points_xyz: np.ndarray, from_above: np.ndarray, variance_m2: np.ndarray | float = 0.0) -> int:
        """Fuse one scan's hits into the map (rule in the module docstring).

        Args:
            points_xyz: (n, 3) float hit points in the world frame; for side hits, already moved half a cell
                into the surface so they fall in the cell behind the face.
            from_above: (n,) bool, True where the hit surface faces up.
            variance_m2: (n,) float or scalar variance of each hit's height [m^2].

        Returns:
            number of cells the scan touched.
        """
        ix, iy, z, up, var = scan_cells(self.frame, points_xyz, from_above, variance_m2)
        if len(ix) == 0:
            return 0
        return self.fuse_cells(ix, iy, z, up, var)

    def fuse_cells(self, ix: np.ndarray, iy: np.ndarray, z: np.ndarray, up: np.ndarray, var: np.ndarray) -> int:
        """Fuse hits already binned into cells of this map (:func:`scan_cells`); the body of :meth:`fuse`.

        Args:
            ix, iy: (n,) int64 cells of the hits, on the map.
            z: (n,) float64 hit heights [m]; up: (n,) bool upward-facing; var: (n,) float64 variances [m^2].

        Returns:
            number of cells the hits touched.
        """
        cells, bx0, by0, bx1, by1 = fuse_hits(self.heights_m, self.state, self.variance_m2,
                                              np.ascontiguousarray(ix, np.int64), np.ascontiguousarray(iy, np.int64),
                                              np.ascontiguousarray(z, np.float64), np.ascontiguousarray(up, np.bool_),
                                              np.ascontiguousarray(var, np.float64), CLUSTER_SIGMAS, GATE_SIGMAS,
                                              HEIGHT_EPS_M)
        self.version += 1
        self.changed_box = (int(bx0), int(by0), int(bx1), int(by1))
        return int(cells)


def scan_cells(frame: GridFrame, points_xyz: np.ndarray, from_above: np.ndarray,
               variance_m2: np.ndarray | float = 0.0) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray,
                                                            np.ndarray]:
    """The hits of a scan that fall on ``frame``, binned into its cells (the first half of :meth:`HeightMap.fuse`).

    Returns:
        ix, iy: (m,) int64 cells; z: (m,) float64 heights [m]; up: (m,) bool; var: (m,) float64 [m^2].
    """
    pts = np.asarray(points_xyz, dtype=np.float64).reshape(-1, 3)
    if len(pts) == 0:
        e = np.zeros(0, np.int64)
        return e, e, np.zeros(0), np.zeros(0, bool), np.zeros(0)
    ix, iy = frame.cell_index(pts[:, :2])
    ok = frame.in_bounds(ix, iy)
    var_all = np.broadcast_to(np.asarray(variance_m2, dtype=np.float64), (len(pts),))
    return ix[ok], iy[ok], pts[ok, 2], np.asarray(from_above, bool)[ok], var_all[ok]


class EditableMap(Protocol):
    """What the map writers need of a map, dense or tiled: its shape, where it holds cells, and dense windows
    to change in place (:meth:`HeightMap.edit`)."""

    @property
    def shape(self) -> tuple[int, int]: ...

    def explored_box(self) -> tuple[int, int, int, int] | None: ...

    def edit(self, box: tuple[int, int, int, int]) -> AbstractContextManager[HeightMap]: ...


def save_dense_npz(path: str | Path, shape: tuple[int, int], cell_size_m: float, origin_xy: tuple[float, float],
                   rows: Callable[[str], Iterable[np.ndarray]]) -> None:
    """Write a dense ``sensed.npz`` (format 1, :meth:`HeightMap.save_npz`), atomically, channel by channel.

    Args:
        path: the archive.
        shape: (ny, nx) cells.
        cell_size_m: cell edge [m].
        origin_xy: world position of the outer corner of cell ``[0, 0]`` [m].
        rows: channel name (``heights_m``, ``state``, ``variance_m2``) -> its cells in row order, in pieces of
            whole rows (e.g. bands of rows, or the whole (ny, nx) array), so no piece need hold the whole map.
    """
    with npz_stream(path) as z:
        z.chunks("heights_m", shape, np.float32, rows("heights_m"))
        z.chunks("classes", shape, np.uint8, rows("state"))
        z.array("class_names", np.array(STATE_NAMES))
        z.chunks("variance_m2", shape, np.float32, rows("variance_m2"))
        z.array("cell_size_m", np.float64(cell_size_m))
        z.array("origin_xy", np.asarray(origin_xy, np.float64))
        z.array("version", np.int64(NPZ_VERSION))


def read_npz(path: Path) -> dict[str, np.ndarray]:
    """Every array of a NumPy archive.

    Raises:
        ReportError: the file is missing or not a NumPy archive.
    """
    try:
        with np.load(path, allow_pickle=False) as z:
            return {k: z[k] for k in z.files}
    except FileNotFoundError:
        raise ReportError(str(path), "", "file not found") from None
    except (OSError, ValueError) as exc:
        raise ReportError(str(path), "", f"not a height map archive ({exc.__class__.__name__})") from None


def fill_small_holes(hm: EditableMap, box: tuple[int, int, int, int] | None = None, passes: int = 2,
                     min_neighbours: int = 6, flat_tol_m: float = 0.01) -> int:
    """Fill sampling holes: UNKNOWN cells amid a flat patch of SURFACE cells become SURFACE.

    Rays a degree apart land a few centimetres apart a couple of metres away, so a 2 cm map has holes between
    hits even on open floor. A hole is filled only when at least ``min_neighbours`` of its 8 neighbours are
    SURFACE and their heights agree within ``flat_tol_m`` widened by ``CLUSTER_SIGMAS`` of their largest height
    standard deviation (noisy floor is still flat); it takes their mean and mean variance. Holes at height
    edges stay UNKNOWN. Each pass fills holes one cell deep.

    Args:
        hm: the map (dense or tiled), updated in place.
        box: (ix0, iy0, ix1, iy1) cells to work on; None = the whole map (a tiled map: its allocated tiles).

    Returns:
        number of cells filled.
    """
    ny, nx = hm.shape
    whole = box if box is not None else hm.explored_box()
    if whole is None:
        return 0
    ix0, iy0, ix1, iy1 = whole
    ix0, iy0 = max(0, ix0 - passes), max(0, iy0 - passes)
    ix1, iy1 = min(nx, ix1 + passes), min(ny, iy1 + passes)
    if ix1 - ix0 < 3 or iy1 - iy0 < 3:
        return 0
    with hm.edit((ix0, iy0, ix1, iy1)) as window:
        filled = _fill_small_holes(window, passes, min_neighbours, flat_tol_m)
    return filled


def _fill_small_holes(window: HeightMap, passes: int, min_neighbours: int, flat_tol_m: float) -> int:
    """The passes of :func:`fill_small_holes` over every cell of ``window``, updated in place."""
    filled = int(fill_holes_in_box(window.heights_m, window.state, window.variance_m2, passes, min_neighbours,
                                   flat_tol_m, CLUSTER_SIGMAS))
    if filled:
        window.version += 1
    return filled
