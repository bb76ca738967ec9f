"""The mid tier: a backward Dijkstra from the (sub)goal over the height map, used as the footstep heuristic.

The paper's mid-level planner (section 3.3) plans outward from the goal with a mobile-robot planner and
stores the cost in a grid, so the footstep search reads its heuristic in constant time. This one goes
beyond the paper where the paper names its weakness: low, narrow obstacles that the biped can step over
stay passable at an extra cost, instead of sending the heuristic the long way round (terrain rules in
:mod:`bipedsim.planning.costtogo.classes`).

Costs are metres of walking. The Dijkstra is exact, 8-connected, without corner cutting
(:func:`bipedsim.planning.kernels.grid_search.dijkstra_grid`). The goal cell is the source even when it is
impassable (a goal next to a wall still gets a field).

Reuse rule:
    * Same heightmap object, same version, same region and the same goal cell: the cached
      :class:`CostToGo` is returned as it is.
    * Otherwise the region's terrain classes are coarsened from the map-wide fine layer
      (:class:`bipedsim.planning.costtogo.fine_layer.FineTerrainLayer`, one per map object and frame), which
      derives only the tiles it lacks and those within the reach of the cells changed since it last looked;
      the classes equal ``TerrainClassifier.classify`` of the region. Over the same region, if no coarse class
      changed, the cost grid of a cached goal is reused (re-labelled with the new version); otherwise the
      Dijkstra is re-run over the whole region (it is the cheap part).
    * Without the layer (``map_wide_layer=False``, for a map classified once), a new map or version is
      classified afresh (``TerrainClassifier.classify``, the same classes) and nothing map-sized is kept.
"""

from __future__ import annotations

import logging
import time
import weakref
from collections import OrderedDict
from dataclasses import dataclass

import numpy as np

from bipedsim.grid import GridFrame
from bipedsim.planning.costtogo.classes import CellBox, TerrainClasses, TerrainClassifier
from bipedsim.planning.costtogo.config import CostToGoConfig
from bipedsim.planning.costtogo.costtogo import CostToGo
from bipedsim.planning.costtogo.fine_layer import FineTerrainLayer
from bipedsim.planning.costtogo.interface import Box, CostToGoRegionError
from bipedsim.planning.kernels.grid_search import dijkstra_grid
from bipedsim.robot.spec import RobotSpec
from bipedsim.sensing.tiled_heightmap import AnyHeightMap

log = logging.getLogger(__name__)


def region_frame(map_frame: GridFrame, cell_size_m: float, region_xy: Box | None) -> GridFrame | None:
    """The coarse grid of ``cell_size_m`` cells over ``region_xy`` clipped to the map; None if they miss.

    The grid starts at the clipped region's lower corner and covers it (its last cells may reach past it).
    """
    mx0, my0, mx1, my1 = map_frame.box_rect_xy((0, 0, map_frame.nx, map_frame.ny))
    if region_xy is None:
        x0, y0, x1, y1 = mx0, my0, mx1, my1
    else:
        x0, y0 = max(region_xy[0], mx0), max(region_xy[1], my0)
        x1, y1 = min(region_xy[2], mx1), min(region_xy[3], my1)
    frame = GridFrame.covering((x1 - x0, y1 - y0), cell_size_m, (x0, y0))
    if frame.nx <= 0 or frame.ny <= 0:
        return None
    return frame


@dataclass
class _TerrainCache:
    map_ref: weakref.ReferenceType[AnyHeightMap]
    geometry: tuple[GridFrame, GridFrame]
    version: int
    terrain: TerrainClasses
    goals: OrderedDict[tuple[int, int], CostToGo]


class CostToGoPlanner:
    """Builds :class:`CostToGo` grids from height maps, reusing work between calls (rule in the module doc).

    Implements :class:`bipedsim.planning.costtogo.interface.HeuristicProvider`.

    Args:
        robot: the robot (step-over height, step-up limit, body radius, footsteps).
        config: settings; defaults if None.
        map_wide_layer: coarsen regions from the map-wide fine layer, which keeps the fine rules and a copy of
            the map to update them where the map changes (the reuse rule); False: classify every region afresh
            from the map, keeping nothing (less memory and time for a map classified once, e.g. a
            full-knowledge plan; the classes are the same).

    Attributes:
        classifier: the terrain classifier (body radius, straddle width and clearance it derived).
        last_window: the coarse cell box ``(ix0, iy0, ix1, iy1)`` of the region within the reach of the rules
            of the fine cells changed since the previous call over the same region (``(0, 0, 0, 0)``: none
            changed), or None when the last call was over another region or map, or a pure cache hit.
    """

    def __init__(self, robot: RobotSpec, config: CostToGoConfig | None = None, map_wide_layer: bool = True) -> None:
        self.robot = robot
        self.config = config or CostToGoConfig()
        self.map_wide_layer = map_wide_layer
        self.classifier = TerrainClassifier(robot, self.config)
        self._cache: _TerrainCache | None = None
        self._layer: FineTerrainLayer | None = None
        self.last_window: CellBox | None = None

    def compute(self, heightmap: AnyHeightMap, goal_xy: tuple[float, float],
                region_xy: Box | None = None) -> CostToGo:
        """Cost-to-go from every coarse cell of the region to ``goal_xy``.

        Args:
            heightmap: the (sensed or ground-truth) height map.
            goal_xy: goal position [m]; must lie inside the region.
            region_xy: world box ``(xmin, ymin, xmax, ymax)`` [m] to compute over, clipped to the map;
                None = the whole map.

        Raises:
            CostToGoRegionError: (a ``ValueError``) the goal lies outside the region, or the region is empty.
        """
        t0 = time.perf_counter()
        frame = region_frame(heightmap.frame, self.config.cell_size_m, region_xy)
        if frame is None:
            raise CostToGoRegionError(goal_xy, region_xy, f"cost-to-go region {region_xy} does not overlap the map")
        gx, gy = frame.cell_of(goal_xy[0], goal_xy[1])
        if not (0 <= gx < frame.nx and 0 <= gy < frame.ny):
            raise CostToGoRegionError(goal_xy, region_xy, f"goal {goal_xy} lies outside the cost-to-go region")
        geometry = (heightmap.frame, frame)
        cache = self._cache
        same_map = cache is not None and cache.map_ref() is heightmap and cache.geometry == geometry
        self.last_window = None
        if cache is not None and same_map and cache.version == heightmap.version:
            hit = cache.goals.get((gy, gx))
            if hit is not None:
                cache.goals.move_to_end((gy, gx))
                return hit
            terrain = cache.terrain
        elif not self.map_wide_layer:
            terrain = self.classifier.classify(heightmap, frame)
            cache = _TerrainCache(weakref.ref(heightmap), geometry, heightmap.version, terrain, OrderedDict())
            self._cache = cache
        else:
            layer = self._layer
            if layer is None or not layer.serves(heightmap):
                layer = FineTerrainLayer(self.classifier, heightmap)
                self._layer = layer
            changed_box = layer.refresh(heightmap)
            if cache is not None and same_map:
                self.last_window = self._window(heightmap, frame, changed_box)
                # no cell changed: the same classes
                terrain = cache.terrain if changed_box is None else layer.classes(heightmap, frame)
                if same_classes(terrain, cache.terrain):
                    cache.goals = OrderedDict(
                        (k, v.with_version(heightmap.version, 0.0)) for k, v in cache.goals.items())
                    terrain = cache.terrain
                else:
                    cache.goals = OrderedDict()
                    cache.terrain = terrain
                cache.version = heightmap.version
                hit = cache.goals.get((gy, gx))
                if hit is not None:
                    out = hit.with_version(heightmap.version, time.perf_counter() - t0)
                    cache.goals[(gy, gx)] = out
                    return out
            else:
                terrain = layer.classes(heightmap, frame)
                cache = _TerrainCache(weakref.ref(heightmap), geometry, heightmap.version, terrain, OrderedDict())
                self._cache = cache
        values = dijkstra_grid(~terrain.impassable, terrain.weight, terrain.straddle,
                               float(self.config.step_over_penalty_m), float(frame.cell_size_m), gy, gx)
        if terrain.impassable[gy, gx]:
            log.warning("cost-to-go goal %s lies in an impassable cell; using it as the source anyway", goal_xy)
        out = CostToGo((float(goal_xy[0]), float(goal_xy[1])), terrain, values, heightmap.version,
                       time.perf_counter() - t0)
        cache.goals[(gy, gx)] = out
        while len(cache.goals) > self.config.cache_goals:
            cache.goals.popitem(last=False)
        log.debug("cost-to-go %dx%d for goal %s in %.1f ms", frame.nx, frame.ny, goal_xy, out.compute_s * 1e3)
        return out

    def _window(self, heightmap: AnyHeightMap, frame: GridFrame, changed_box: CellBox | None) -> CellBox:
        """The coarse cells of ``frame`` within the reach of the rules of the changed fine cells."""
        if changed_box is None:
            return (0, 0, 0, 0)
        margin = self.classifier.margin_m
        bx0, by0, bx1, by1 = heightmap.frame.box_rect_xy(changed_box)
        return frame.box_overlapping(bx0 - margin, by0 - margin, bx1 + margin, by1 + margin)


def same_classes(a: TerrainClasses, b: TerrainClasses) -> bool:
    """The two grids hold the same classes and weights, cell for cell."""
    return (a.frame == b.frame and np.array_equal(a.impassable, b.impassable)
            and np.array_equal(a.unknown, b.unknown) and np.array_equal(a.straddle, b.straddle)
            and np.array_equal(a.weight, b.weight) and _same_surface(a, b))


def _same_surface(a: TerrainClasses, b: TerrainClasses) -> bool:
    if a.surface is None or b.surface is None:
        return a.surface is None and b.surface is None
    return np.array_equal(a.surface, b.surface)
