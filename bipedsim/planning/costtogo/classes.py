"""Coarse terrain classes of the cost-to-go grid: impassable, unknown and straddle cells, and their weights.

Terrain rules, at the height map's own resolution (fine cells):
    * ``relief = height - (lowest known height within +-floor_window_m)``: how far a cell stands above the
      floor around it. Unknown and SIDE cells give no floor evidence.
    * ``gap``: a surface more than ``max_step_down`` below the floor datum (z = 0): a pit's bottom. Gap cells
      give no floor evidence either (the floor beside a pit is floor, a stepping stone in it is a low obstacle).
      Where the gap is no wider than the straddle width (not covered by a disc of that diameter inside the
      gap: a distance transform), it is crossed like a low obstacle (straddle); a wider gap is impassable
      where it is (a coarse cell with more than half its fine cells in it), without the body clearance (the
      body can lean over a pit, the feet cannot land in it).
    * ``raised``: relief > ``raised_tolerance_m``. A raised cell is *narrow* when its obstacle (its connected
      component of raised cells no higher than ``max_step_up``; higher ones are blocked either way) has an
      inscribed width (from the largest distance-transform value of the component) of at most
      ``straddle_width_m``; the default straddle width is the longest forward step minus the foot length: the
      widest obstacle the swing foot can clear. A wide obstacle has no narrow cells, rotated or not.
    * ``straddle`` (passable at a cost): narrow and relief <= ``step_over_height``.
    * ``blocked``: SIDE cells (only a vertical face was seen: a wall or tall box) whose height, a lower
      bound, stands more than ``step_over_height`` above the local floor or that have no floor near, narrow
      cells too high to step over, and wide cells with relief > ``max_step_up`` (too high to step onto).
      A lower SIDE cell is ruled like a surface of that height: the head's fan hits any face in range up
      high, so a face seen only up to a few centimetres is a low obstacle's (the front of a bar to step
      over, a platform's edge). Everything else, including low wide obstacles (platforms, stairs), is floor.

Uneven walkable ground (slopes, rubble) costs more per metre: where the heights within +-2 fine cells span at
most ``raised_tolerance_m`` (no obstacle edge), a fine cell's factor is ``1 + slope_cost_per_rad * slope +
roughness_cost_per_m * (standard deviation of those heights)``; a coarse cell's weight is at least the mean
factor of its fine cells. Flat floor keeps factor 1. The means are summed in a fixed order per cell, so a
cell's factor does not depend on where the crop it is derived in starts.

Coarse grid (``cell_size_m``, 0.05-0.1 m), sampled at coarse cell centres:
    * impassable: a blocked fine cell centre within the clearance radius
      ``max(body_radius_m, cell_size_m / sqrt(2))`` of the coarse centre (an exact distance test at the
      fine resolution, so a thin wall grows by the body radius, not by whole coarse cells);
    * unknown: more than half of the cell's fine cells are unknown; costs ``unknown_cost_factor`` per metre;
    * straddle: the cell holds a straddle fine cell; costs ``straddle_cost_factor`` per metre, and crossing a
      straddle band costs ``step_over_penalty_m`` once (half on entering, half on leaving).

The compiled parts are in :mod:`bipedsim.planning.kernels.cell_rules`; the map-wide layer of the fine rules
that regions are coarsened from is :mod:`bipedsim.planning.costtogo.fine_layer`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from bipedsim.grid import FramedRaster, GridFrame
from bipedsim.planning.costtogo.config import CostToGoConfig
from bipedsim.planning.kernels.cell_rules import cell_rules, clearance_blocked, coarsen_flags, raised_cells
from bipedsim.planning.kernels.fine_filters import even_cells, floor_min
from bipedsim.robot.spec import RobotSpec
from bipedsim.sensing.heightmap import SURFACE, UNKNOWN
from bipedsim.sensing.tiled_heightmap import AnyHeightMap

CellBox = tuple[int, int, int, int]


@dataclass(frozen=True)
class TerrainClasses(FramedRaster):
    """Coarse terrain classes over a region.

    Attributes:
        frame: the coarse grid (origin, cell edge, shape ``(ny, nx)``); ``origin_xy``, ``cell_size_m`` and
            ``shape`` read from it.
        impassable: (ny, nx) bool.
        unknown: (ny, nx) bool (passable at ``unknown_cost_factor``).
        straddle: (ny, nx) bool (a low narrow obstacle to step over, or a gap narrow enough to step across).
        weight: (ny, nx) float64 cost per metre of each cell.
        surface: (ny, nx) float64 cost factor of uneven ground (1 on flat floor); None: all 1.
    """

    frame: GridFrame
    impassable: np.ndarray
    unknown: np.ndarray
    straddle: np.ndarray
    weight: np.ndarray
    surface: np.ndarray | None = None


class TerrainClassifier:
    """Classifies a height map into :class:`TerrainClasses` (rules in the module doc).

    Args:
        robot: the robot (step-over height, step-up limit, body radius, footsteps).
        config: the cost-to-go settings.

    Attributes:
        body_radius_m: clearance kept from blocked cells [m].
        straddle_width_m: widest obstacle that can be stepped over [m].
        clearance_m: the clearance radius around coarse cell centres [m].
    """

    def __init__(self, robot: RobotSpec, config: CostToGoConfig) -> None:
        self.robot = robot
        self.config = config
        c = config
        self.body_radius_m = robot.body_radius_m if c.body_radius_m is None else c.body_radius_m
        if c.straddle_width_m is None:
            longest = max(f.dx_m for f in robot.footsteps)
            self.straddle_width_m = max(longest - robot.foot_length_m, 0.0)
        else:
            self.straddle_width_m = c.straddle_width_m
        self.clearance_m = max(self.body_radius_m, c.cell_size_m / math.sqrt(2.0))

    @property
    def margin_m(self) -> float:
        """Reach of the rules [m]: how far a fine cell can change the class of a coarse cell, plus slack."""
        return self.config.floor_window_m + self.straddle_width_m + self.clearance_m + \
            2.0 * self.config.cell_size_m

    @property
    def fine_reach_m(self) -> float:
        """Reach of the fine rules [m]: how far a height can change a fine cell's rules (the floor window, the
        straddle width of the obstacle and gap widths, the 5-cell surface windows), plus two coarse cells."""
        return self.config.floor_window_m + self.straddle_width_m + 2.0 * self.config.cell_size_m

    def classify(self, heightmap: AnyHeightMap, frame: GridFrame) -> TerrainClasses:
        """Coarse terrain classes of every cell of the coarse grid ``frame``."""
        ny, nx = frame.shape
        imp, unk, strad, surf = self.classify_box(heightmap, frame, (0, 0, nx, ny))
        return self.terrain(frame, imp, unk, strad, surf)

    def terrain(self, frame: GridFrame, imp: np.ndarray, unk: np.ndarray, strad: np.ndarray,
                surface: np.ndarray | None = None) -> TerrainClasses:
        """The classes with their per-cell weights (cost per metre)."""
        c = self.config
        weight = np.ones(imp.shape, np.float64) if surface is None else np.maximum(surface, 1.0)
        weight[unk] = np.maximum(weight[unk], c.unknown_cost_factor)
        weight[strad] = np.maximum(weight[strad], c.straddle_cost_factor)
        return TerrainClasses(frame, imp, unk, strad, weight, surface)

    def classify_box(self, hm: AnyHeightMap, frame: GridFrame,
                     box: CellBox) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Classes of the coarse cells ``[iy0:iy1, ix0:ix1]`` of ``frame`` (box = (ix0, iy0, ix1, iy1)).

        Returns:
            impassable, unknown, straddle: (iy1-iy0, ix1-ix0) bool; surface: same shape, float64 factor.
        """
        crop = self.fine_crop(hm, frame, box)
        fine = hm.window(crop)
        heights, state = fine.heights_m, fine.state
        f = hm.frame.cell_size_m
        blocked, straddle, wide_gap = self.fine_rules(heights, state, f)
        factor = self.surface_factor(heights, state, f)
        return self.coarsen(hm.frame.window(crop), state == UNKNOWN, blocked, straddle, wide_gap, factor, frame,
                            box)

    def fine_crop(self, hm: AnyHeightMap, frame: GridFrame, box: CellBox) -> CellBox:
        """The fine cell box ``(fx0, fy0, fx1, fy1)`` of ``hm`` covering the coarse box ``box`` of ``frame``
        plus the reach of the rules (:attr:`margin_m`), clipped to the map."""
        margin = self.margin_m
        wx0, wy0, wx1, wy1 = frame.box_rect_xy(box)
        return hm.frame.box_overlapping(wx0 - margin, wy0 - margin, wx1 + margin, wy1 + margin)

    def coarsen(self, fine: GridFrame, unknown_fine: np.ndarray, blocked: np.ndarray, straddle: np.ndarray,
                wide_gap: np.ndarray, factor: np.ndarray, frame: GridFrame,
                box: CellBox) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """The coarse classes of the box ``box`` of ``frame`` from the fine rules over the fine crop ``fine``.

        Args:
            fine: the fine crop's frame (it covers the box plus the reach of the rules).
            unknown_fine, blocked, straddle, wide_gap: (fy, fx) bool fine flags over ``fine``.
            factor: (fy, fx) float64 surface cost factor over ``fine``.

        Returns:
            impassable, unknown, straddle: (iy1-iy0, ix1-ix0) bool; surface: same shape, float64 factor.
        """
        ix0, iy0, ix1, iy1 = box
        f = fine.cell_size_m
        cx0, cy0 = fine.origin_xy
        xs, ys = frame.cell_center_xy(np.arange(ix0, ix1), np.arange(iy0, iy1))
        impassable = clearance_blocked(blocked, cx0, cy0, f, xs, ys, float(self.clearance_m))
        coarse = frame.window(box)
        args = (cx0, cy0, f, coarse.origin_xy[0], coarse.origin_xy[1], coarse.cell_size_m, coarse.ny, coarse.nx)
        frac, strad = coarsen_flags(unknown_fine, straddle, *args)
        if wide_gap.any():
            gap_frac, _ = coarsen_flags(wide_gap, straddle, *args)
            impassable |= gap_frac > 0.5
        unknown = (frac > 0.5) & ~impassable
        strad = strad & ~impassable
        surface = self._coarse_surface(factor, cx0, cy0, f, xs, ys, coarse.cell_size_m)
        return impassable, unknown, strad, surface

    def surface_factor(self, heights: np.ndarray, state: np.ndarray, f: float) -> np.ndarray:
        """(fy, fx) float64 cost factor of uneven walkable ground (module doc; 1 on flat floor); a read-only
        array when every cell's factor is 1."""
        cfg = self.config
        flat = np.broadcast_to(np.float64(1.0), heights.shape)  # read-only: no memory for a flat map
        if cfg.slope_cost_per_rad == 0 and cfg.roughness_cost_per_m == 0:
            return flat
        surface = state == SURFACE
        if np.isnan(heights).any():  # the compiled test takes no NaN: the filters' own ordering
            even = surface & even_span_reference(heights, float(cfg.raised_tolerance_m), 1e-6)
        else:
            even = even_cells(heights, surface, float(cfg.raised_tolerance_m), 1e-6)
        if not even.any():
            return flat
        out = np.ones(heights.shape, np.float64)
        h = heights.astype(np.float64)
        gy, gx = np.gradient(h, f)
        slope = np.arctan(np.hypot(gx, gy))
        mean = box_mean5(h)
        var = np.maximum(box_mean5(h * h) - mean * mean, 0.0)
        factor = 1.0 + cfg.slope_cost_per_rad * slope + cfg.roughness_cost_per_m * np.sqrt(var)
        out[even] = factor[even]
        return out

    @staticmethod
    def _coarse_surface(factor: np.ndarray, x0: float, y0: float, f: float, xs: np.ndarray, ys: np.ndarray,
                        cell_m: float) -> np.ndarray:
        """Mean of the fine factors around each coarse cell centre (a box of the coarse cell's size, edge cells
        repeated past the crop), summed in a fixed order: it does not depend on where the crop starts."""
        if np.all(factor == 1.0):
            return np.ones((len(ys), len(xs)), np.float64)
        size = max(1, int(round(cell_m / f)))
        offsets = np.arange(size) - size // 2
        fy_n, fx_n = factor.shape
        fx = np.clip(np.floor((xs - x0) / f).astype(np.int64), 0, fx_n - 1)
        fy = np.clip(np.floor((ys - y0) / f).astype(np.int64), 0, fy_n - 1)
        rows = np.clip(fy[:, None] + offsets, 0, fy_n - 1)
        cols = np.clip(fx[:, None] + offsets, 0, fx_n - 1)
        down = factor[rows[:, 0]]
        for k in range(1, size):
            down = down + factor[rows[:, k]]
        down = down / size
        across = down[:, cols[:, 0]]
        for k in range(1, size):
            across = across + down[:, cols[:, k]]
        return np.asarray(across / size, np.float64)

    def fine_rules(self, heights: np.ndarray, state: np.ndarray,
                   f: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Blocked, straddle and wide-gap fine cells of a crop of ``f``-metre cells (rules in the module doc).

        Args:
            heights: (fy, fx) float32 heights [m]; state: (fy, fx) uint8 cell states.
            f: fine cell edge [m].

        Returns:
            blocked, straddle, wide_gap: (fy, fx) bool.
        """
        cfg = self.config
        gap = (state == SURFACE) & (heights < -self.robot.max_step_down_m)
        win = 2 * int(round(cfg.floor_window_m / f)) + 1
        if np.isnan(heights).any():  # the compiled filter takes no NaN: the filter's own ordering
            from scipy import ndimage

            floor_src = np.asarray(np.where((state == SURFACE) & ~gap, heights, np.float32(np.inf)), np.float32)
            floor = ndimage.minimum_filter(floor_src, size=win, mode="nearest")
        else:  # the minimum of the surface heights that are not gaps
            floor = floor_min(np.ascontiguousarray(heights, np.float32), np.ascontiguousarray(state), gap,
                              int(SURFACE), win)
        relief, raised, tall_side = raised_cells(np.ascontiguousarray(heights, np.float32),
                                                 np.ascontiguousarray(state), floor, float(cfg.raised_tolerance_m),
                                                 float(self.robot.step_over_height_m))
        raised &= ~gap
        # obstacles too high to step onto are blocked either way: they do not join the low ones they touch
        # (a bar across a corridor stays a bar, not part of the walls)
        narrow = narrow_obstacles(raised & (relief <= self.robot.max_step_up_m), self.straddle_width_m / f)
        blocked, straddle = cell_rules(relief, raised, tall_side, narrow, float(self.robot.step_over_height_m),
                                       float(self.robot.max_step_up_m))
        wide_gap = np.zeros(gap.shape, bool)
        if gap.any():
            wide_gap = wide_region(gap, self.straddle_width_m / f)
            straddle |= gap & ~wide_gap
        return blocked, straddle, wide_gap


def box_mean5(a: np.ndarray) -> np.ndarray:
    """Mean over the 5 x 5 cells around each cell (edge cells repeated past the border), summed in a fixed
    order per cell, so that a cell's value does not depend on where the array starts (a running sum's does).

    Args:
        a: (fy, fx) float64.

    Returns:
        (fy, fx) float64.
    """
    fy, fx = a.shape
    p = np.pad(a, 2, mode="edge")
    rows = (p[0:fy] + p[1:fy + 1] + p[2:fy + 2] + p[3:fy + 3] + p[4:fy + 4]) / 5.0
    return np.asarray((rows[:, 0:fx] + rows[:, 1:fx + 1] + rows[:, 2:fx + 2] + rows[:, 3:fx + 3]
                       + rows[:, 4:fx + 4]) / 5.0, np.float64)


def even_span_reference(heights: np.ndarray, max_span_m: float, min_span_m: float) -> np.ndarray:
    """Cells whose 5 x 5 height span (edge cells repeated, float64) lies in ``(min_span_m, max_span_m]``: the
    filter form of :func:`~bipedsim.planning.kernels.fine_filters.even_cells` (that kernel takes no NaN).

    Args:
        heights: (fy, fx) float heights [m].

    Returns:
        (fy, fx) bool.
    """
    from scipy import ndimage  # imported on need: only maps with NaN heights take this form

    h = heights.astype(np.float64)
    span = ndimage.maximum_filter(h, size=5, mode="nearest") - ndimage.minimum_filter(h, size=5, mode="nearest")
    return np.asarray((span <= max_span_m) & (span > min_span_m), bool)


def narrow_obstacles(raised: np.ndarray, width_cells: float) -> np.ndarray:
    """Raised cells whose connected component has an inscribed width of at most ``width_cells``.

    The inscribed width of a component, in cells, is ``2 * d - 1`` where ``d`` is its largest Euclidean
    distance-transform value (centre to the nearest cell outside): the cells across its widest inscribed disc
    (a one-cell line: 1, a three-cell bar: 3).

    Args:
        raised: (fy, fx) bool.
        width_cells: the straddle width in cells.

    Returns:
        (fy, fx) bool.
    """
    if not raised.any():
        return np.zeros(raised.shape, bool)
    from scipy import ndimage  # imported on need: most maps have no low raised obstacles

    labels, n = ndimage.label(raised)
    edt = ndimage.distance_transform_edt(raised)
    widest = np.asarray(ndimage.maximum(edt, labels, index=np.arange(1, n + 1)), np.float64)
    narrow_label = np.concatenate([[False], 2.0 * widest - 1.0 <= width_cells + 1e-9])
    return np.asarray(narrow_label[labels], bool)


def wide_region(mask: np.ndarray, width_cells: float) -> np.ndarray:
    """Cells of ``mask`` covered by a disc of diameter ``width_cells`` lying inside it (a disc opening done
    with two distance transforms): where the region is wider than the straddle width."""
    from scipy import ndimage  # imported on need: most maps have no gaps

    radius = width_cells / 2.0
    core = ndimage.distance_transform_edt(mask) > radius
    if not core.any():
        return np.zeros(mask.shape, bool)
    return np.asarray(ndimage.distance_transform_edt(~core) <= radius, bool) & mask
