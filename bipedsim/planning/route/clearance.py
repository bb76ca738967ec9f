"""Body clearance on the floor plan: which places a body of a given radius reaches, and where it cannot pass.

The floor plan (walls only, :class:`~bipedsim.planning.route.graph_auto.OccupancyRaster`) gives each free cell
its clearance: the distance from its centre to the nearest occupied cell's centre (the Euclidean distance
transform; occupied cells are those within half a cell of a wall, so this is the distance to the wall face
to about half a cell). A body of radius ``r`` passes where the clearance is at least ``r``; the width of a passage is
twice the clearance along its middle. Widths are known to the raster's cell: a passage counts as narrower than
the body only when it is narrower by more than one cell (so a coarse raster never refuses a door the body fits).
Near a start and a goal every free cell within the body radius (and two cells) counts, so a robot standing by
a wall may always step away from it; of a graph edge only its two vertex cells are left out.

- :meth:`FloorClearance.endpoint_problem`: ``start_invalid`` / ``goal_invalid`` when the start or the goal lies
  in a wall (or an obstacle's footprint) or when no path of the body's width joins them: the narrowest width on
  the widest path and where it is (the bottleneck), blamed on the end in the smaller pocket.
- :meth:`FloorClearance.passes`: whether a body joins two points within a box around them (graph edges).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from scipy import ndimage

from bipedsim.planning.route.graph_auto import OccupancyRaster
from bipedsim.world import World
from bipedsim.world.model import footprint_contains

_EIGHT = np.ones((3, 3), dtype=bool)


@dataclass(frozen=True)
class EndpointProblem:
    """Why a run cannot start: the start or the goal is unreachable for the body.

    Attributes:
        failure: ``start_invalid`` or ``goal_invalid``.
        width_m: the narrowest width on the widest path between start and goal (0: inside a wall) [m].
        at_xy: where that narrowest place is [m].
        message: the problem in words.
    """

    failure: str
    width_m: float
    at_xy: tuple[float, float]
    message: str

    def to_dict(self) -> dict[str, Any]:
        return {"failure": self.failure, "width_m": round(self.width_m, 4),
                "at_xy": [round(self.at_xy[0], 4), round(self.at_xy[1], 4)], "message": self.message}


class FloorClearance:
    """The clearance of every free cell of a world's floor plan.

    Args:
        world: the world (walls, size; obstacles for the inside-an-obstacle test).
        cell_size_m: raster cell size [m].
    """

    def __init__(self, world: World, cell_size_m: float = 0.1) -> None:
        self.world = world
        self.raster = OccupancyRaster.from_walls(world.walls, world.size_xy, cell_size_m)
        free = ~self.raster.occupied
        self.free = free
        c = self.raster.frame.cell_size_m
        self.clearance_m = np.where(free, ndimage.distance_transform_edt(free) * c, 0.0)

    @property
    def cell_size_m(self) -> float:
        return self.raster.frame.cell_size_m

    def cell(self, xy: Sequence[float]) -> tuple[int, int]:
        """(iy, ix) of the cell holding ``xy``, clamped to the raster."""
        frame = self.raster.frame
        ix, iy = frame.cell_of(float(xy[0]), float(xy[1]))
        return min(max(iy, 0), frame.ny - 1), min(max(ix, 0), frame.nx - 1)

    def xy(self, iy: int, ix: int) -> tuple[float, float]:
        x, y = self.raster.frame.cell_center_xy(ix, iy)
        return float(x), float(y)

    def _relaxed(self, ends: Sequence[Sequence[float]], reach_m: float,
                 box: tuple[int, int, int, int] | None = None) -> np.ndarray:
        """The clearance field (of ``box``: iy0, ix0, iy1, ix1) with every free cell within ``reach_m`` of ``ends``
        set to inf."""
        iy0, ix0, iy1, ix1 = box or (0, 0, *self.free.shape)
        field = self.clearance_m[iy0:iy1, ix0:ix1].copy()
        free = self.free[iy0:iy1, ix0:ix1]
        c = self.cell_size_m
        reach = reach_m
        r = int(math.ceil(reach / c))
        for e in ends:
            cy, cx = self.cell(e)
            cy, cx = cy - iy0, cx - ix0
            y0, y1 = max(0, cy - r), min(field.shape[0], cy + r + 1)
            x0, x1 = max(0, cx - r), min(field.shape[1], cx + r + 1)
            yy, xx = np.mgrid[y0:y1, x0:x1]
            near = ((yy - cy) ** 2 + (xx - cx) ** 2) * c * c <= reach * reach
            sub = field[y0:y1, x0:x1]
            sub[near & free[y0:y1, x0:x1]] = np.inf
        return field

    def _cells_and_box(self, a_xy: Sequence[float], b_xy: Sequence[float], margin_m: float
                       ) -> tuple[tuple[int, int], tuple[int, int], tuple[int, int, int, int]]:
        """The cells of ``a_xy`` and ``b_xy`` and the cell box ``(iy0, ix0, iy1, ix1)`` around both, grown by
        ``margin_m`` and clipped to the raster."""
        (ay, ax), (by, bx) = self.cell(a_xy), self.cell(b_xy)
        m = int(math.ceil(margin_m / self.cell_size_m))
        ny, nx = self.free.shape
        box = (max(0, min(ay, by) - m), max(0, min(ax, bx) - m), min(ny, max(ay, by) + m + 1),
               min(nx, max(ax, bx) + m + 1))
        return (ay, ax), (by, bx), box

    def passes(self, a_xy: Sequence[float], b_xy: Sequence[float], radius_m: float, margin_m: float = 1.0) -> bool:
        """Whether a body of ``radius_m`` joins ``a_xy`` and ``b_xy`` within their box grown by ``margin_m``.

        Only the two end cells themselves are left out of the question (a graph vertex in a door narrower than
        the body does not pass).
        """
        if radius_m <= 0:
            return True
        (ay, ax), (by, bx), box = self._cells_and_box(a_xy, b_xy, margin_m)
        field = self._relaxed((a_xy, b_xy), 0.0, box)
        labels, _ = ndimage.label(field >= radius_m - self.cell_size_m, structure=_EIGHT)
        la, lb = labels[ay - box[0], ax - box[1]], labels[by - box[0], bx - box[1]]
        return bool(la and la == lb)

    def passage_width_m(self, a_xy: Sequence[float], b_xy: Sequence[float], margin_m: float = 1.0) -> float:
        """The narrowest width on the widest path from ``a_xy`` to ``b_xy`` within their box grown by
        ``margin_m`` (the ends' surroundings left out, as in :meth:`passes`); 0 when none joins them [m]."""
        (ay, ax), (by, bx), box = self._cells_and_box(a_xy, b_xy, margin_m)
        field = self._relaxed((a_xy, b_xy), 0.0, box)
        level = _widest_level(field, (ay - box[0], ax - box[1]), (by - box[0], bx - box[1]))
        return 0.0 if level is None else 2.0 * max(0.0, min(level, float(np.max(field[np.isfinite(field)],
                                                                                  initial=0.0))))

    def _inside(self, xy: Sequence[float], tall_m: float) -> str | None:
        iy, ix = self.cell(xy)
        if not self.free[iy, ix]:
            return "a wall"
        for o in self.world.obstacles:
            if o.base_z_m <= tall_m < o.top_z_m and footprint_contains(o, float(xy[0]), float(xy[1])):
                return f"obstacle {o.id}" if o.id else "an obstacle"
        return None

    def endpoint_problem(self, start_xy: Sequence[float], goal_xy: Sequence[float],
                         radius_m: float, tall_m: float = 0.0) -> EndpointProblem | None:
        """The reason a body of ``radius_m`` cannot get from ``start_xy`` to ``goal_xy``; None when it can.

        A start or goal on the footprint of an obstacle taller than ``tall_m`` [m] lies inside it.

        Start and goal in floor that no path joins at all (closed rooms) are left to the route planner.
        """
        for failure, name, xy in (("start_invalid", "start", start_xy), ("goal_invalid", "goal", goal_xy)):
            inside = self._inside(xy, tall_m)
            if inside is not None:
                at = (float(xy[0]), float(xy[1]))
                return EndpointProblem(failure, 0.0, at, f"the {name} ({at[0]:.2f}, {at[1]:.2f}) lies inside {inside}")
        if radius_m <= 0:
            return None
        field = self._relaxed((start_xy, goal_xy), radius_m + 2 * self.cell_size_m)
        s, g = self.cell(start_xy), self.cell(goal_xy)

        def joined(t: float) -> tuple[bool, np.ndarray]:
            labels, _ = ndimage.label(field >= t, structure=_EIGHT)
            return bool(labels[s] and labels[s] == labels[g]), labels

        need = radius_m - self.cell_size_m
        ok, _ = joined(need)
        if ok:
            return None
        levels = np.unique(field[self.free & np.isfinite(field)])
        levels = levels[levels < need]
        if not len(levels) or not joined(float(levels[0]))[0]:
            return None  # not joined by any path: the route planner says no_route
        lo, hi = 0, len(levels) - 1  # joined at levels[lo]; find the highest joined level
        while lo < hi:
            mid = (lo + hi + 1) // 2
            if joined(float(levels[mid]))[0]:
                lo = mid
            else:
                hi = mid - 1
        level = float(levels[lo])
        _, above = joined(float(levels[lo + 1])) if lo + 1 < len(levels) else joined(need)
        sizes = np.bincount(above.ravel())
        size_s = sizes[above[s]] if above[s] else 0
        size_g = sizes[above[g]] if above[g] else 0
        blame_goal = size_g <= size_s
        end, failure, name = (g, "goal_invalid", "goal") if blame_goal else (s, "start_invalid", "start")
        other_end = s if blame_goal else g
        pocket = above == above[end] if above[end] else np.zeros_like(self.free)
        other = above == above[other_end] if above[other_end] else np.zeros_like(self.free)
        # the bottleneck: a cell at the level, beside the pocket, nearest to the other end's floor
        bottleneck = (np.abs(field - level) < 1e-9) & ndimage.binary_dilation(pocket, structure=_EIGHT)
        iy, ix = np.nonzero(bottleneck)
        if len(iy) and other.any():
            to_other = ndimage.distance_transform_edt(~other)
            k = int(np.argmin(to_other[iy, ix]))
            at = self.xy(int(iy[k]), int(ix[k]))
        else:
            at = self.xy(*end)
        width = 2.0 * max(0.0, level)
        xy = goal_xy if blame_goal else start_xy
        return EndpointProblem(
            failure, width, at,
            f"no path of the body's width ({2 * radius_m:.2f} m) reaches the {name} ({float(xy[0]):.2f}, "
            f"{float(xy[1]):.2f}): the widest way narrows to {width:.2f} m at ({at[0]:.2f}, {at[1]:.2f})")


def _joined(field: np.ndarray, s: tuple[int, int], g: tuple[int, int], t: float) -> bool:
    labels, _ = ndimage.label(field >= t, structure=_EIGHT)
    return bool(labels[s] and labels[s] == labels[g])


def _widest_level(field: np.ndarray, s: tuple[int, int], g: tuple[int, int]) -> float | None:
    """The highest clearance ``t`` at which cells ``s`` and ``g`` join through cells of ``field >= t``."""
    levels = np.unique(field[np.isfinite(field) & (field > 0)])
    if not len(levels) or not _joined(field, s, g, float(levels[0])):
        return None
    if _joined(field, s, g, np.inf):
        return math.inf
    lo, hi = 0, len(levels) - 1
    while lo < hi:
        mid = (lo + hi + 1) // 2
        if _joined(field, s, g, float(levels[mid])):
            lo = mid
        else:
            hi = mid - 1
    return float(levels[lo])
