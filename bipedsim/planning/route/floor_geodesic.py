"""Shortest paths along the free floor of the floor plan (walls only), for linking start and goal to the graph.

The floor plan is rasterised (:class:`~bipedsim.planning.route.graph_auto.OccupancyRaster`) and an exact 8-connected
Dijkstra (:func:`~bipedsim.planning.kernels.grid_search.dijkstra_grid`) runs from the point. Cells closer to a wall
than ``clearance_m`` cost more per metre, so paths keep to the middle of doors and away from wall corners. A
path is traced back down the distance field and shortened by string pulling against the walls, so a link into
a room that sees no vertex runs through its door with a few corner waypoints instead of straight through a wall.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import shapely
from scipy import ndimage

from bipedsim.grid import GridFrame
from bipedsim.planning.kernels.grid_search import dijkstra_grid
from bipedsim.planning.route.graph_auto import OccupancyRaster
from bipedsim.planning.route.visibility import WallVisibility
from bipedsim.world import World

# 8-neighbourhood (dy, dx); the first four are the straight moves.
_MOVES = ((0, 1), (0, -1), (1, 0), (-1, 0), (1, 1), (1, -1), (-1, 1), (-1, -1))


@dataclass(frozen=True, eq=False)
class FloorPath:
    """A path along the free floor.

    Attributes:
        points_xy: (n, 2) float64 polyline from the source point to the target, both included [m].
        length_m: length of the polyline [m].
    """

    points_xy: np.ndarray
    length_m: float

    @property
    def via_xy(self) -> np.ndarray:
        """(n - 2, 2) float64 the corner waypoints between source and target [m]."""
        return self.points_xy[1:-1]


class FloorGeodesics:
    """Geodesic distances and paths over the walls-only floor plan of a world.

    Args:
        world: the world (its walls and size).
        cell_size_m: raster cell size [m].
        clearance_m: cells closer than this to a wall cost up to ``1 + wall_penalty`` per metre [m].
        wall_penalty: extra cost per metre right at a wall (falls linearly to 0 at ``clearance_m``).
        pull_margin_m: string pulling keeps straight segments this far from the walls [m].
        body_radius_m: paths keep to floor where a body of this radius passes
            (:mod:`bipedsim.planning.route.clearance`), except near their two ends [m]; 0: any free cell.
        tight: rasterise the walls without the half-cell growth (:meth:`OccupancyRaster.from_walls`), so a
            coarse raster keeps the cells of a door.
    """

    def __init__(self, world: World, cell_size_m: float = 0.1, clearance_m: float = 0.35,
                 wall_penalty: float = 3.0, pull_margin_m: float = 0.15, body_radius_m: float = 0.0,
                 tight: bool = False) -> None:
        self.raster = OccupancyRaster.from_walls(world.walls, world.size_xy, cell_size_m, tight=tight)
        free = ~self.raster.occupied
        wall_dist_m = ndimage.distance_transform_edt(free) * cell_size_m
        self.body_radius_m = body_radius_m
        # clearance as in planning.route.clearance (to the nearest wall cell), known to a cell
        self._body_free = free & (wall_dist_m >= body_radius_m - cell_size_m)
        self._weight = 1.0 + wall_penalty * np.clip((clearance_m - wall_dist_m) / clearance_m, 0.0, 1.0)
        self._free = free
        self._straddle = np.zeros_like(free)
        self._pull = WallVisibility.from_world(world, inflate_m=pull_margin_m)
        self._walls = WallVisibility.from_world(world)

    @property
    def frame(self) -> GridFrame:
        """Where the floor raster lies in the world."""
        return self.raster.frame

    @property
    def cell_size_m(self) -> float:
        """Edge length of a raster cell [m]."""
        return self.raster.frame.cell_size_m

    def cell(self, xy: Sequence[float] | np.ndarray) -> tuple[int, int]:
        """(iy, ix) of the cell holding ``xy``, clamped to the raster."""
        frame = self.frame
        ix, iy = frame.cell_of(float(xy[0]), float(xy[1]))
        return min(max(iy, 0), frame.ny - 1), min(max(ix, 0), frame.nx - 1)

    def gate(self, stretch_xy: tuple[tuple[float, float], tuple[float, float]], width_m: float,
             max_half_m: float = 3.0) -> shapely.Geometry:
        """A blocked stretch of floor closed across its whole passage.

        The stretch (a strip ``width_m`` wide along ``stretch_xy``) is joined by bars across it at its start,
        middle and end, each reaching the walls on either side (at most ``max_half_m``), so floor paths cannot
        slip past it sideways through a wide hall or a door the stretch runs through at a slant.

        Args:
            stretch_xy: ((x0, y0), (x1, y1)) the stretch, robot side first [m].
            width_m: full width of the strip [m].
            max_half_m: a bar reaches at most this far either side of the stretch [m].
        """
        (x0, y0), (x1, y1) = stretch_xy
        length = math.hypot(x1 - x0, y1 - y0)
        strip = shapely.LineString(stretch_xy).buffer(0.5 * width_m)
        if length <= 0:
            return strip
        nx_, ny_ = -(y1 - y0) / length, (x1 - x0) / length
        parts = [strip]
        for t in (0.0, 0.5, 1.0):
            cx, cy = x0 + t * (x1 - x0), y0 + t * (y1 - y0)
            ends = []
            for sign in (1.0, -1.0):
                reach = 0.0
                while reach < max_half_m:
                    iy, ix = self.cell((cx + sign * nx_ * reach, cy + sign * ny_ * reach))
                    if not self._free[iy, ix]:
                        break
                    reach += 0.5 * self.cell_size_m
                reach += self.cell_size_m
                ends.append((cx + sign * nx_ * reach, cy + sign * ny_ * reach))
            parts.append(shapely.LineString(ends).buffer(1.5 * self.cell_size_m, cap_style="flat"))
        return shapely.union_all(parts)

    def _passable(self, regions: Sequence[shapely.Geometry], source_xy: tuple[float, float] | None = None,
                  targets_xy: np.ndarray | None = None) -> np.ndarray:
        passable = self._free.copy()
        if self.body_radius_m > 0 and source_xy is not None:
            # the body's floor, every free cell near the source (a robot by a wall may step away from it) and
            # the target cells themselves (a vertex in a door narrower than the body stays out of reach)
            near = np.zeros_like(passable)
            near[self.cell(source_xy)] = True
            r = int(math.ceil(self.body_radius_m / self.cell_size_m)) + 2
            yy, xx = np.mgrid[-r:r + 1, -r:r + 1]
            near = ndimage.binary_dilation(near, structure=yy * yy + xx * xx <= r * r)
            for x, y in np.asarray(targets_xy if targets_xy is not None else (), dtype=float).reshape(-1, 2):
                near[self.cell((x, y))] = True
            passable &= self._body_free | near
        for region in regions:
            x0, y0, x1, y1 = region.bounds
            (iy0, ix0), (iy1, ix1) = self.cell((x0, y0)), self.cell((x1, y1))
            # the centres of the region's box of cells only (never a raster of centres over the whole floor)
            xs, ys = self.frame.cell_center_xy(np.arange(ix0, ix1 + 1)[None, :], np.arange(iy0, iy1 + 1)[:, None])
            inside = shapely.contains_xy(region, *np.broadcast_arrays(xs, ys))
            passable[iy0:iy1 + 1, ix0:ix1 + 1] &= ~inside
        return passable

    def paths(self, source_xy: Sequence[float] | np.ndarray, targets_xy: np.ndarray, k: int,
              regions: Sequence[shapely.Geometry] = ()) -> list[tuple[int, FloorPath]]:
        """Paths from ``source_xy`` to the ``k`` targets nearest along the floor.

        Args:
            source_xy: (2,) the point to link [m].
            targets_xy: (n, 2) float candidate targets (graph vertices) [m].
            k: how many to return at most.
            regions: blocked stretches of floor the paths may not enter.

        Returns:
            (target index, path) pairs, shortest path first; targets that cannot be reached are left out.
        """
        src = (float(source_xy[0]), float(source_xy[1]))
        passable = self._passable(regions, src, np.asarray(targets_xy, dtype=float))
        sy, sx = self.cell(src)
        dist = dijkstra_grid(passable, self._weight, self._straddle, 0.0, self.cell_size_m, sy, sx)
        cells = [self.cell(t) for t in np.asarray(targets_xy, dtype=float).reshape(-1, 2)]
        cost = np.array([dist[c] for c in cells])
        out: list[tuple[int, FloorPath]] = []
        for i in np.argsort(cost, kind="stable")[:k]:
            if not math.isfinite(cost[i]):
                break
            trace = self._trace(dist, passable, cells[int(i)], (sy, sx))
            pts = np.vstack([[src], trace[::-1][1:-1], [targets_xy[int(i)]]]) if len(trace) > 2 else \
                np.array([src, targets_xy[int(i)]], dtype=float)
            pulled = self._string_pull(pts, regions)
            length = float(np.linalg.norm(np.diff(pulled, axis=0), axis=1).sum())
            out.append((int(i), FloorPath(pulled, length)))
        out.sort(key=lambda p: p[1].length_m)
        return out

    def _trace(self, dist: np.ndarray, passable: np.ndarray, target: tuple[int, int],
               source: tuple[int, int]) -> np.ndarray:
        """(m, 2) cell centres from the target cell down the distance field to the source cell [m]."""
        ny, nx = dist.shape
        iy, ix = target
        path = [(iy, ix)]
        while (iy, ix) != source:
            best, nxt = dist[iy, ix], None
            for k, (dy, dx) in enumerate(_MOVES):
                vy, vx = iy + dy, ix + dx
                if not (0 <= vy < ny and 0 <= vx < nx):
                    continue
                if k >= 4 and not (passable[iy, vx] and passable[vy, ix]):
                    continue  # no corner cutting, as in the Dijkstra
                if dist[vy, vx] < best:
                    best, nxt = dist[vy, vx], (vy, vx)
            if nxt is None:
                break
            iy, ix = nxt
            path.append(nxt)
        cells = np.array(path, dtype=np.int64).reshape(-1, 2)
        return np.stack(self.frame.cell_center_xy(cells[:, 1], cells[:, 0]), axis=1)

    def _clear(self, a: np.ndarray, b: np.ndarray, regions: Sequence[shapely.Geometry]) -> bool:
        if not self._pull.visible(a, b):
            return False
        if not regions:
            return True
        line = shapely.LineString([a, b])
        return not any(bool(line.intersects(r)) for r in regions)

    def _string_pull(self, pts: np.ndarray, regions: Sequence[shapely.Geometry]) -> np.ndarray:
        """(m, 2) a shortcut of the polyline ``pts``: greedy longest clear segments, endpoints kept."""
        if len(pts) <= 2:
            return pts
        out = [pts[0]]
        anchor = 0
        j = anchor + 1
        while j < len(pts):
            if j - anchor > 1 and not self._clear(pts[anchor], pts[j], regions):
                anchor = j - 1
                out.append(pts[anchor])
            j += 1
        out.append(pts[-1])
        return np.array(out, dtype=float)

    def crosses_wall(self, points_xy: np.ndarray) -> bool:
        """True when the polyline ``points_xy`` (n, 2) touches a wall footprint."""
        pts = np.asarray(points_xy, dtype=float)
        return any(not self._walls.visible(a, b) for a, b in zip(pts[:-1], pts[1:], strict=True))
