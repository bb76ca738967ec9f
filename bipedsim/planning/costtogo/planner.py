"""The mid tier: a backward Dijkstra from the (sub)goal over the height map, used as the footstep heuristic.

The paper's mid-level planner (section 3.3) plans outward from the goal with a mobile-robot planner and
stores the cost in a grid, so the footstep search reads its heuristic in constant time. This one goes
beyond the paper where the paper names its weakness: low, narrow obstacles that the biped can step over
stay passable at an extra cost, instead of sending the heuristic the long way round.

Terrain rules, at the height map's own resolution (fine cells):
    * ``relief = height - (lowest known height within +-floor_window_m)``: how far a cell stands above the
      floor around it. Unknown and SIDE cells give no floor evidence.
    * ``raised``: relief > ``raised_tolerance_m``. A raised cell is *narrow* when it is not covered by any
      raised square of side ``straddle_width_m`` plus one cell (a square opening); the default straddle width
      is the longest forward step minus the foot length: the widest obstacle the swing foot can clear.
    * ``straddle`` (passable at a cost): narrow and relief <= ``step_over_height``.
    * ``blocked``: SIDE cells (only a vertical face was seen: a wall or tall box) whose height, a lower
      bound, stands more than ``step_over_height`` above the local floor or that have no floor near, narrow
      cells too high to step over, and wide cells with relief > ``max_step_up`` (too high to step onto).
      A lower SIDE cell is ruled like a surface of that height: the head's fan hits any face in range up
      high, so a face seen only up to a few centimetres is a low obstacle's (the front of a bar to step
      over, a platform's edge). Everything else, including low wide obstacles (platforms, stairs), is floor.

Coarse grid (``cell_size_m``, 0.05-0.1 m), sampled at coarse cell centres:
    * impassable: a blocked fine cell centre within the clearance radius
      ``max(body_radius_m, cell_size_m / sqrt(2))`` of the coarse centre (an exact distance test at the
      fine resolution, so a thin wall grows by the body radius, not by whole coarse cells);
    * unknown: more than half of the cell's fine cells are unknown; costs ``unknown_cost_factor`` per metre;
    * straddle: the cell holds a straddle fine cell; costs ``straddle_cost_factor`` per metre, and crossing a
      straddle band costs ``step_over_penalty_m`` once (half on entering, half on leaving).
Costs are metres of walking. The Dijkstra is exact, 8-connected, without corner cutting
(:func:`bipedsim.planning.kernels.grid_search.dijkstra_grid`). The goal cell is the source even when it is
impassable (a goal next to a wall still gets a field).

Reuse rule:
    * Same heightmap object, same version, same region and the same goal cell: the cached
      :class:`CostToGo` is returned as it is.
    * Same heightmap object one version on (a single ``fuse``) with ``changed_box`` set: the coarse terrain
      classes are recomputed only in a window, the changed cells grown by the reach of the rules
      (``floor_window_m + straddle_width_m + clearance radius + 2 cells``), from a fine crop grown by the
      same margin again. If no coarse class changed, the cost grid of a cached goal is reused (re-labelled
      with the new version); otherwise the Dijkstra is re-run over the whole region (it is the cheap part).
    * Anything else (another map object, several versions on, another region or geometry): full recompute.
"""

from __future__ import annotations

import logging
import math
import time
import weakref
from collections import OrderedDict
from dataclasses import dataclass, field

import numpy as np
from scipy import ndimage

from bipedsim.errors import OptionsError
from bipedsim.planning.heuristic import HeuristicGrid
from bipedsim.planning.kernels.grid_search import clearance_blocked, coarsen_flags, dijkstra_grid, fine_rules
from bipedsim.robot.spec import RobotSpec
from bipedsim.sensing.heightmap import SURFACE, UNKNOWN, HeightMap

log = logging.getLogger(__name__)

Box = tuple[float, float, float, float]


@dataclass(frozen=True)
class CostToGoConfig:
    """Settings of the cost-to-go grid.

    Attributes:
        cell_size_m: coarse cell edge [m], 0.05-0.1.
        unknown_cost_factor: cost per metre of walking through unknown cells (>= 1).
        straddle_cost_factor: cost per metre inside a band of low narrow obstacles (>= 1).
        step_over_penalty_m: extra cost of one crossing of such a band [m].
        body_radius_m: clearance kept from blocked cells [m]; None = the robot's ``body_radius_m``.
        straddle_width_m: widest obstacle that can be stepped over [m]; None = longest forward step minus the
            foot length.
        floor_window_m: half-size of the square window in which the local floor is the lowest height [m].
        raised_tolerance_m: relief below this is floor [m].
        cache_goals: how many goals' cost grids are kept for reuse.
    """

    cell_size_m: float = 0.1
    unknown_cost_factor: float = 1.5
    straddle_cost_factor: float = 1.5
    step_over_penalty_m: float = 0.3
    body_radius_m: float | None = None
    straddle_width_m: float | None = None
    floor_window_m: float = 0.25
    raised_tolerance_m: float = 0.03
    cache_goals: int = 4

    def __post_init__(self) -> None:
        if not 0.05 - 1e-9 <= self.cell_size_m <= 0.1 + 1e-9:
            raise OptionsError(f"costtogo cell_size_m must be within 0.05-0.1 m, got {self.cell_size_m:g}")
        if self.unknown_cost_factor < 1.0 or self.straddle_cost_factor < 1.0:
            raise OptionsError("costtogo cost factors must be >= 1 (the heuristic counts metres of walking)")
        for name in ("step_over_penalty_m", "floor_window_m", "raised_tolerance_m"):
            if getattr(self, name) < 0:
                raise OptionsError(f"costtogo {name} must be >= 0")
        for name in ("body_radius_m", "straddle_width_m"):
            v = getattr(self, name)
            if v is not None and v < 0:
                raise OptionsError(f"costtogo {name} must be >= 0")
        if self.cache_goals < 1:
            raise OptionsError("costtogo cache_goals must be >= 1")


@dataclass(frozen=True)
class TerrainClasses:
    """Coarse terrain classes over a region.

    Attributes:
        origin_xy: world corner of coarse cell [0, 0] [m].
        cell_size_m: coarse cell edge [m].
        impassable: (ny, nx) bool.
        unknown: (ny, nx) bool (passable at ``unknown_cost_factor``).
        straddle: (ny, nx) bool (a low narrow obstacle to step over).
        weight: (ny, nx) float64 cost per metre of each cell.
    """

    origin_xy: tuple[float, float]
    cell_size_m: float
    impassable: np.ndarray
    unknown: np.ndarray
    straddle: np.ndarray
    weight: np.ndarray

    @property
    def shape(self) -> tuple[int, int]:
        return (int(self.impassable.shape[0]), int(self.impassable.shape[1]))


@dataclass(frozen=True)
class CostToGo:
    """A cost-to-go grid: the footstep planner's heuristic (implements :class:`Heuristic`).

    Attributes:
        goal_xy: the goal [m].
        terrain: the coarse classes the costs were computed on (for figures).
        values_m: (ny, nx) float64 cost-to-go [m]; ``inf`` where the goal cannot be reached.
        map_version: version of the height map it was computed from.
        compute_s: wall time of the call that produced it [s] (0 for a pure cache hit's own cost).
        reused: True when the cost grid came from the cache.
    """

    goal_xy: tuple[float, float]
    terrain: TerrainClasses
    values_m: np.ndarray
    map_version: int
    compute_s: float = 0.0
    reused: bool = False
    _grid: HeuristicGrid = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "_grid", HeuristicGrid.at(self.terrain.origin_xy, self.terrain.cell_size_m,
                                                           self.values_m))

    @property
    def origin_xy(self) -> tuple[float, float]:
        return self.terrain.origin_xy

    @property
    def cell_size_m(self) -> float:
        return self.terrain.cell_size_m

    @property
    def impassable(self) -> np.ndarray:
        """(ny, nx) bool impassable cells."""
        return self.terrain.impassable

    @property
    def unknown(self) -> np.ndarray:
        """(ny, nx) bool unknown (passable at a penalty) cells."""
        return self.terrain.unknown

    @property
    def straddle(self) -> np.ndarray:
        """(ny, nx) bool cells with a low narrow obstacle (passable at a penalty)."""
        return self.terrain.straddle

    @property
    def reachable(self) -> np.ndarray:
        """(ny, nx) bool cells with a finite cost-to-go."""
        return np.isfinite(self.values_m)

    def estimate_m(self, x_m: float, y_m: float) -> float:
        """Cost-to-go [m] at a world position (its coarse cell's value); ``inf`` outside or unreachable."""
        return self._grid.lookup(x_m, y_m)

    def grid(self) -> HeuristicGrid:
        return self._grid

    def with_version(self, version: int, compute_s: float) -> CostToGo:
        """The same costs, labelled as valid for another map version."""
        return CostToGo(self.goal_xy, self.terrain, self.values_m, version, compute_s, True)


@dataclass
class _TerrainCache:
    map_ref: weakref.ReferenceType[HeightMap]
    geometry: tuple[object, ...]
    version: int
    terrain: TerrainClasses
    goals: OrderedDict[tuple[int, int], CostToGo]


class CostToGoPlanner:
    """Builds :class:`CostToGo` grids from height maps, reusing work between calls (rule in the module doc).

    Args:
        robot: the robot (step-over height, step-up limit, body radius, footsteps).
        config: settings; defaults if None.
    """

    def __init__(self, robot: RobotSpec, config: CostToGoConfig | None = None) -> None:
        self.robot = robot
        self.config = config or CostToGoConfig()
        c = self.config
        self.body_radius_m = robot.body_radius_m if c.body_radius_m is None else c.body_radius_m
        if c.straddle_width_m is None:
            longest = max(f.dx_m for f in robot.footsteps)
            self.straddle_width_m = max(longest - robot.foot_length_m, 0.0)
        else:
            self.straddle_width_m = c.straddle_width_m
        self.clearance_m = max(self.body_radius_m, c.cell_size_m / math.sqrt(2.0))
        self._cache: _TerrainCache | None = None
        self.last_window: tuple[int, int, int, int] | None = None  # coarse box of the last window update

    # -- public -----------------------------------------------------------------------------------------

    def compute(self, heightmap: HeightMap, goal_xy: tuple[float, float],
                region_xy: Box | None = None) -> CostToGo:
        """Cost-to-go from every coarse cell of the region to ``goal_xy``.

        Args:
            heightmap: the (sensed or ground-truth) height map.
            goal_xy: goal position [m]; must lie inside the region.
            region_xy: world box ``(xmin, ymin, xmax, ymax)`` [m] to compute over, clipped to the map;
                None = the whole map.

        Raises:
            ValueError: the goal lies outside the region, or the region is empty.
        """
        t0 = time.perf_counter()
        origin, shape = self._coarse_geometry(heightmap, region_xy)
        c = self.config.cell_size_m
        gx = int(math.floor((goal_xy[0] - origin[0]) / c))
        gy = int(math.floor((goal_xy[1] - origin[1]) / c))
        if not (0 <= gx < shape[1] and 0 <= gy < shape[0]):
            raise ValueError(f"goal {goal_xy} lies outside the cost-to-go region")
        geometry = (heightmap.origin_xy, heightmap.cell_size_m, heightmap.shape, origin, shape)
        cache = self._cache
        same_map = cache is not None and cache.map_ref() is heightmap and cache.geometry == geometry
        self.last_window = None
        if cache is not None and same_map and cache.version == heightmap.version:
            hit = cache.goals.get((gy, gx))
            if hit is not None:
                cache.goals.move_to_end((gy, gx))
                return hit
            terrain = cache.terrain
        elif (cache is not None and same_map and heightmap.version == cache.version + 1
              and heightmap.changed_box is not None):
            terrain, changed = self._window_update(heightmap, cache.terrain, heightmap.changed_box)
            if not changed:
                relabelled: OrderedDict[tuple[int, int], CostToGo] = OrderedDict(
                    (k, v.with_version(heightmap.version, 0.0)) for k, v in cache.goals.items())
                cache.goals = relabelled
            else:
                cache.goals = OrderedDict()
            cache.version = heightmap.version
            cache.terrain = terrain
            hit = cache.goals.get((gy, gx))
            if hit is not None:
                out = hit.with_version(heightmap.version, time.perf_counter() - t0)
                cache.goals[(gy, gx)] = out
                return out
        else:
            terrain = self.classify(heightmap, origin, shape)
            cache = _TerrainCache(weakref.ref(heightmap), geometry, heightmap.version, terrain, OrderedDict())
            self._cache = cache
        values = dijkstra_grid(~terrain.impassable, terrain.weight, terrain.straddle,
                               float(self.config.step_over_penalty_m), float(c), gy, gx)
        if terrain.impassable[gy, gx]:
            log.warning("cost-to-go goal %s lies in an impassable cell; using it as the source anyway", goal_xy)
        out = CostToGo((float(goal_xy[0]), float(goal_xy[1])), terrain, values, heightmap.version,
                       time.perf_counter() - t0)
        assert self._cache is not None
        self._cache.goals[(gy, gx)] = out
        while len(self._cache.goals) > self.config.cache_goals:
            self._cache.goals.popitem(last=False)
        log.debug("cost-to-go %dx%d for goal %s in %.1f ms", shape[1], shape[0], goal_xy, out.compute_s * 1e3)
        return out

    def classify(self, heightmap: HeightMap, origin_xy: tuple[float, float],
                 shape: tuple[int, int]) -> TerrainClasses:
        """Coarse terrain classes of the whole coarse grid ``origin_xy``, ``shape`` (rules in the module doc)."""
        ny, nx = shape
        imp, unk, strad = self._classify_box(heightmap, origin_xy, (0, 0, nx, ny))
        return self._terrain(origin_xy, imp, unk, strad)

    # -- internals --------------------------------------------------------------------------------------

    def _coarse_geometry(self, hm: HeightMap, region_xy: Box | None) -> tuple[tuple[float, float],
                                                                                tuple[int, int]]:
        mx0, my0 = hm.origin_xy
        sx, sy = hm.size_xy
        if region_xy is None:
            x0, y0, x1, y1 = mx0, my0, mx0 + sx, my0 + sy
        else:
            x0, y0 = max(region_xy[0], mx0), max(region_xy[1], my0)
            x1, y1 = min(region_xy[2], mx0 + sx), min(region_xy[3], my0 + sy)
        c = self.config.cell_size_m
        nx = int(math.ceil((x1 - x0) / c - 1e-9))
        ny = int(math.ceil((y1 - y0) / c - 1e-9))
        if nx <= 0 or ny <= 0:
            raise ValueError(f"cost-to-go region {region_xy} does not overlap the map")
        return (float(x0), float(y0)), (ny, nx)

    def _margin_m(self) -> float:
        return self.config.floor_window_m + self.straddle_width_m + self.clearance_m + \
            2.0 * self.config.cell_size_m

    def _terrain(self, origin_xy: tuple[float, float], imp: np.ndarray, unk: np.ndarray,
                 strad: np.ndarray) -> TerrainClasses:
        c = self.config
        weight = np.ones(imp.shape, np.float64)
        weight[unk] = c.unknown_cost_factor
        weight[strad] = np.maximum(weight[strad], c.straddle_cost_factor)
        return TerrainClasses(origin_xy, c.cell_size_m, imp, unk, strad, weight)

    def _classify_box(self, hm: HeightMap, origin_xy: tuple[float, float],
                      box: tuple[int, int, int, int]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Classes of the coarse cells ``[iy0:iy1, ix0:ix1]`` (box = (ix0, iy0, ix1, iy1)).

        Returns:
            impassable, unknown, straddle: (iy1-iy0, ix1-ix0) bool.
        """
        cfg = self.config
        c = cfg.cell_size_m
        ix0, iy0, ix1, iy1 = box
        f = hm.cell_size_m
        margin = self._margin_m()
        # Fine crop covering the coarse box plus the reach of the rules.
        wx0 = origin_xy[0] + ix0 * c - margin
        wy0 = origin_xy[1] + iy0 * c - margin
        wx1 = origin_xy[0] + ix1 * c + margin
        wy1 = origin_xy[1] + iy1 * c + margin
        fny, fnx = hm.shape
        fx0 = max(int(math.floor((wx0 - hm.origin_xy[0]) / f)), 0)
        fy0 = max(int(math.floor((wy0 - hm.origin_xy[1]) / f)), 0)
        fx1 = min(int(math.ceil((wx1 - hm.origin_xy[0]) / f)), fnx)
        fy1 = min(int(math.ceil((wy1 - hm.origin_xy[1]) / f)), fny)
        heights = hm.heights_m[fy0:fy1, fx0:fx1]
        state = hm.state[fy0:fy1, fx0:fx1]
        blocked, straddle = self._fine_rules(heights, state, f)
        cx0 = hm.origin_xy[0] + fx0 * f
        cy0 = hm.origin_xy[1] + fy0 * f
        xs = origin_xy[0] + (np.arange(ix0, ix1) + 0.5) * c
        ys = origin_xy[1] + (np.arange(iy0, iy1) + 0.5) * c
        impassable = clearance_blocked(blocked, cx0, cy0, f, xs, ys, float(self.clearance_m))
        frac, strad = coarsen_flags(state == UNKNOWN, straddle, cx0, cy0, f,
                                    origin_xy[0] + ix0 * c, origin_xy[1] + iy0 * c, c,
                                    iy1 - iy0, ix1 - ix0)
        unknown = (frac > 0.5) & ~impassable
        strad = strad & ~impassable
        return impassable, unknown, strad

    def _fine_rules(self, heights: np.ndarray, state: np.ndarray, f: float) -> tuple[np.ndarray, np.ndarray]:
        """Blocked and straddle fine cells (rules in the module doc); both (fy, fx) bool."""
        cfg = self.config
        floor_src = np.where(state == SURFACE, heights, np.float32(np.inf)).astype(np.float32)
        win = 2 * int(round(cfg.floor_window_m / f)) + 1
        floor = ndimage.minimum_filter(floor_src, size=win, mode="nearest")
        k = int(round(self.straddle_width_m / f)) + 1
        blocked, straddle = fine_rules(np.ascontiguousarray(heights, np.float32), np.ascontiguousarray(state),
                                       floor, float(cfg.raised_tolerance_m), k,
                                       float(self.robot.step_over_height_m), float(self.robot.max_step_up_m))
        return blocked, straddle

    def _window_update(self, hm: HeightMap, old: TerrainClasses,
                       changed_box: tuple[int, int, int, int]) -> tuple[TerrainClasses, bool]:
        """Recompute coarse classes near the changed fine cells; returns the new classes and whether any changed."""
        c = old.cell_size_m
        f = hm.cell_size_m
        margin = self._margin_m()
        bx0 = hm.origin_xy[0] + changed_box[0] * f - margin
        by0 = hm.origin_xy[1] + changed_box[1] * f - margin
        bx1 = hm.origin_xy[0] + changed_box[2] * f + margin
        by1 = hm.origin_xy[1] + changed_box[3] * f + margin
        ny, nx = old.shape
        ix0 = max(int(math.floor((bx0 - old.origin_xy[0]) / c)), 0)
        iy0 = max(int(math.floor((by0 - old.origin_xy[1]) / c)), 0)
        ix1 = min(int(math.ceil((bx1 - old.origin_xy[0]) / c)), nx)
        iy1 = min(int(math.ceil((by1 - old.origin_xy[1]) / c)), ny)
        if ix0 >= ix1 or iy0 >= iy1:
            self.last_window = (0, 0, 0, 0)
            return old, False
        self.last_window = (ix0, iy0, ix1, iy1)
        imp, unk, strad = self._classify_box(hm, old.origin_xy, (ix0, iy0, ix1, iy1))
        sl = (slice(iy0, iy1), slice(ix0, ix1))
        changed = not (np.array_equal(imp, old.impassable[sl]) and np.array_equal(unk, old.unknown[sl])
                       and np.array_equal(strad, old.straddle[sl]))
        if not changed:
            return old, False
        new_imp, new_unk, new_strad = old.impassable.copy(), old.unknown.copy(), old.straddle.copy()
        new_imp[sl], new_unk[sl], new_strad[sl] = imp, unk, strad
        return self._terrain(old.origin_xy, new_imp, new_unk, new_strad), True
