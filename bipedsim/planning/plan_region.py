"""The part of a world a full-knowledge footstep search needs: the corridor of near-shortest routes.

A plan from start to goal on a big floor plan walks a small part of it, so the footstep search's terrain model
(its foothold and body grids) need only cover that part. The region is found on the cost-to-go grids of the
whole map: the one from the goal (the search's heuristic) and one from the start (the same terrain classes, one
more Dijkstra). The *corridor* is every coarse cell through which a route is at most ``1 + slack`` times the
shortest one, plus :data:`CORRIDOR_EXTRA_M`; the region is its bounding box with the start and goal, grown by
``margin_m``.

A plan made in the region is checked afterwards (:func:`plan_stays_inside`): it must be complete and keep every
foothold ``margin_m / 2`` away from the region's border (the map's own border aside). Otherwise the caller plans
again on the whole map.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from bipedsim.grid import GridFrame
from bipedsim.planning.costtogo import CostToGo
from bipedsim.planning.footsteps import FootstepPlan

#: Routes up to this much longer than the shortest one lie in the corridor (fraction) ...
CORRIDOR_SLACK = 0.0
#: ... plus this much [m].
CORRIDOR_EXTRA_M = 0.5
#: The region reaches this far past the corridor [m].
MARGIN_M = 3.0


@dataclass(frozen=True)
class PlanRegion:
    """A world rectangle of a map that a footstep search may use.

    Attributes:
        rect_xy: ``(xmin, ymin, xmax, ymax)`` [m], inside the map.
        whole: the rectangle is the whole map (no corridor was found, or it covers everything).
        margin_m: how far the rectangle reaches past the corridor [m].
    """

    rect_xy: tuple[float, float, float, float]
    whole: bool
    margin_m: float


def whole_region(frame: GridFrame) -> PlanRegion:
    """The region of a whole map."""
    return PlanRegion(frame.box_rect_xy((0, 0, frame.nx, frame.ny)), True, 0.0)


def corridor_region(to_goal: CostToGo, from_start: CostToGo, map_frame: GridFrame,
                    margin_m: float = MARGIN_M) -> PlanRegion:
    """The region of the routes from start to goal (module notes).

    Args:
        to_goal: the cost-to-go to the goal over the whole map.
        from_start: the cost-to-go to the start, on the same grid.
        map_frame: the height map's frame (the region is clipped to it).
        margin_m: how far past the corridor the region reaches [m].

    Returns:
        The region; the whole map when the grid shows no route from start to goal.
    """
    start, goal = from_start.goal_xy, to_goal.goal_xy
    shortest = to_goal.estimate_m(*start)
    if to_goal.frame != from_start.frame or not math.isfinite(shortest):
        return whole_region(map_frame)
    through = to_goal.values_m + from_start.values_m
    iy, ix = np.nonzero(through <= shortest * (1.0 + CORRIDOR_SLACK) + CORRIDOR_EXTRA_M)
    xs, ys = to_goal.frame.cell_center_xy(ix, iy)
    half = to_goal.frame.cell_size_m / 2
    mx0, my0, mx1, my1 = map_frame.box_rect_xy((0, 0, map_frame.nx, map_frame.ny))
    rect = (max(mx0, min(float(xs.min()) - half, start[0], goal[0]) - margin_m),
            max(my0, min(float(ys.min()) - half, start[1], goal[1]) - margin_m),
            min(mx1, max(float(xs.max()) + half, start[0], goal[0]) + margin_m),
            min(my1, max(float(ys.max()) + half, start[1], goal[1]) + margin_m))
    return PlanRegion(rect, rect == (mx0, my0, mx1, my1), margin_m)


def plan_stays_inside(plan: FootstepPlan, region: PlanRegion, map_frame: GridFrame) -> bool:
    """Whether a plan made in ``region`` is complete and keeps every foothold ``margin_m / 2`` from the region's
    border wherever that border is not the map's."""
    if region.whole:
        return True
    if not plan.reached_goal:
        return False
    x0, y0, x1, y1 = region.rect_xy
    mx0, my0, mx1, my1 = map_frame.box_rect_xy((0, 0, map_frame.nx, map_frame.ny))
    keep = region.margin_m / 2
    for f in plan.footholds:
        if (x0 > mx0 and f.x_m < x0 + keep) or (y0 > my0 and f.y_m < y0 + keep):
            return False
        if (x1 < mx1 and f.x_m > x1 - keep) or (y1 < my1 and f.y_m > y1 - keep):
            return False
    return True
