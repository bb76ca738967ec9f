"""The part of a world a full-knowledge plan needs: the corridor of near-shortest routes, found on a coarse map.

A plan from start to goal on a big floor plan walks a small part of it, so its ground-truth map (and the
cost-to-go grid and the footstep search's terrain model on it) need only cover that part. The region:

1. the world's ground-truth map at the cost-to-go's cell size (:data:`COARSE_CELL_M`; cheap);
2. the cost-to-go from the goal and from the start on it; the *corridor* is every coarse cell through which
   a route is at most ``1 + slack`` times the shortest one, plus :data:`CORRIDOR_EXTRA_M`;
3. its bounding box with the start and goal, grown by ``margin_m``, snapped outwards to whole coarse cells of
   the fine map and whole footstep lattice cells (so grids and lattices line up with the whole map's).

A plan made in the region is checked afterwards (:func:`plan_stays_inside`): it must be complete and keep every
foothold ``margin_m / 2`` away from the region's border (the world's own border aside). Otherwise the caller
plans again on the whole map.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from bipedsim.planning.costtogo import CostToGoConfig, CostToGoPlanner
from bipedsim.planning.footsteps import FootstepPlan, TerrainConfig
from bipedsim.robot.spec import RobotSpec
from bipedsim.sensing.geometry_truth import CellBox, geometric_heightmap, world_frame
from bipedsim.world import World

#: Cell size of the coarse map the corridor is found on [m] (the cost-to-go's).
COARSE_CELL_M = CostToGoConfig().cell_size_m
#: Routes up to this much longer than the shortest one lie in the corridor (fraction) ...
CORRIDOR_SLACK = 0.0
#: ... plus this much [m].
CORRIDOR_EXTRA_M = 0.5
#: The region reaches this far past the corridor [m].
MARGIN_M = 3.0


@dataclass(frozen=True)
class PlanRegion:
    """A cell box of a world's ground-truth map and where it came from.

    Attributes:
        box: half-open cell box ``(ix0, iy0, ix1, iy1)`` of the world's map at ``cell_size_m``.
        cell_size_m: the fine map's cell size [m].
        rect_xy: the box as a world rectangle ``(xmin, ymin, xmax, ymax)`` [m].
        whole: the box is the whole world (no corridor was found, or it covers everything).
        margin_m: how far the box reaches past the corridor [m].
    """

    box: CellBox
    cell_size_m: float
    rect_xy: tuple[float, float, float, float]
    whole: bool
    margin_m: float


def whole_region(world: World, cell_size_m: float) -> PlanRegion:
    """The region of the whole world."""
    frame = world_frame(world, cell_size_m)
    box = (0, 0, frame.nx, frame.ny)
    return PlanRegion(box, cell_size_m, frame.box_rect_xy(box), True, 0.0)


def plan_region(world: World, robot: RobotSpec, cell_size_m: float, margin_m: float = MARGIN_M,
                terrain: TerrainConfig | None = None) -> PlanRegion:
    """The region a full-knowledge plan from the world's start to its goal needs (module notes).

    Args:
        world: the world (its start and goal).
        robot: the robot (the cost-to-go's clearance and step rules).
        cell_size_m: the fine map's cell size [m].
        margin_m: how far past the corridor the region reaches [m].
        terrain: the footstep search's settings (its lattice); None: the defaults.

    Returns:
        The region; the whole world when the coarse map shows no route from start to goal.
    """
    coarse = geometric_heightmap(world, COARSE_CELL_M)
    planner = CostToGoPlanner(robot, CostToGoConfig(cell_size_m=COARSE_CELL_M))
    start = (float(world.start.position_xy[0]), float(world.start.position_xy[1]))
    goal = (float(world.goal.position_xy[0]), float(world.goal.position_xy[1]))
    to_goal = planner.compute(coarse, goal)
    from_start = planner.compute(coarse, start).values_m
    shortest = to_goal.estimate_m(*start)
    if not math.isfinite(shortest):
        return whole_region(world, cell_size_m)
    through = to_goal.values_m + from_start
    iy, ix = np.nonzero(through <= shortest * (1.0 + CORRIDOR_SLACK) + CORRIDOR_EXTRA_M)
    frame = to_goal.frame
    xs, ys = frame.cell_center_xy(ix, iy)
    half = frame.cell_size_m / 2
    xmin = min(float(xs.min()) - half, start[0], goal[0]) - margin_m
    ymin = min(float(ys.min()) - half, start[1], goal[1]) - margin_m
    xmax = max(float(xs.max()) + half, start[0], goal[0]) + margin_m
    ymax = max(float(ys.max()) + half, start[1], goal[1]) + margin_m
    fine = world_frame(world, cell_size_m)
    step = math.lcm(max(1, round(COARSE_CELL_M / cell_size_m)), (terrain or TerrainConfig()).lattice_cells)
    ix0 = max(0, math.floor(xmin / cell_size_m / step) * step)
    iy0 = max(0, math.floor(ymin / cell_size_m / step) * step)
    ix1 = min(fine.nx, math.ceil(xmax / cell_size_m))
    iy1 = min(fine.ny, math.ceil(ymax / cell_size_m))
    box = (ix0, iy0, ix1, iy1)
    whole = box == (0, 0, fine.nx, fine.ny)
    return PlanRegion(box, cell_size_m, fine.box_rect_xy(box), whole, margin_m)


def plan_stays_inside(plan: FootstepPlan, region: PlanRegion, world: World) -> bool:
    """Whether a plan made in ``region`` is complete and keeps every foothold ``margin_m / 2`` from the region's
    border wherever that border is not the world's."""
    if region.whole:
        return True
    if not plan.reached_goal:
        return False
    x0, y0, x1, y1 = region.rect_xy
    sx, sy = world_frame(world, region.cell_size_m).size_xy
    keep = region.margin_m / 2
    for f in plan.footholds:
        if (x0 > 0 and f.x_m < x0 + keep) or (y0 > 0 and f.y_m < y0 + keep):
            return False
        if (x1 < sx and f.x_m > x1 - keep) or (y1 < sy and f.y_m > y1 - keep):
            return False
    return True
