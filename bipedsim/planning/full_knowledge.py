"""Full-knowledge footstep plans: the whole ground-truth map, one search from start to goal, no time pressure.

The yardstick of the paper's Figs. 7 and 8: the path a footstep planner finds when it knows the whole
building and may take as long as it likes, against which an executed three-tier run is measured. The search
is the low tier's A* on the ground-truth height map with the whole map as its window. With the cost-to-go
heuristic at ``heuristic_weight=1`` the plans are near-optimal and fast. The planner's ``admissible_weight``
gives optimal plans with the Euclidean heuristic, and with the cost-to-go grid at ``body_radius_m=0`` wherever
no step-over band (costed 1.5x per metre by the grid) lies on the way; it costs far more expansions.
"""

from __future__ import annotations

import logging
import time
from dataclasses import dataclass
from typing import Literal

from bipedsim.planning.costtogo import CostToGoConfig, CostToGoPlanner
from bipedsim.planning.footsteps import (
    FootstepConfig,
    FootstepPlan,
    FootstepPlanner,
    SearchBudget,
    Stance,
    TerrainConfig,
)
from bipedsim.planning.heuristic import EuclideanHeuristic, Heuristic
from bipedsim.planning.plan_region import PlanRegion, corridor_region, plan_stays_inside, whole_region
from bipedsim.robot.spec import RobotSpec, load_robot
from bipedsim.sensing.heightmap import HeightMap
from bipedsim.world import World

log = logging.getLogger(__name__)

FullKnowledgeHeuristic = Literal["costtogo", "euclidean"]

#: ``heuristic_weight`` value that asks for the planner's admissible weight (optimal plans).
ADMISSIBLE = "admissible"


@dataclass(frozen=True)
class FullKnowledgePlan:
    """A full-knowledge plan and what it cost to make.

    Attributes:
        plan: the footstep plan (``plan.reached_goal`` tells whether it is complete).
        heuristic: ``costtogo`` or ``euclidean``.
        heuristic_weight: the A* weight used (the admissible weight when optimal plans were asked for).
        admissible: True when the weight was the planner's admissible one (see the module notes).
        heuristic_s: time to build the heuristic (the cost-to-go grid) [s].
        planning_s: time of the footstep search [s].
        start: the start stance planned from.
        region: the part of the map the footstep search used (None: all of it, no corridor was asked for).
        discarded_s: time of a search in the region that was discarded for one on the whole map [s].
    """

    plan: FootstepPlan
    heuristic: FullKnowledgeHeuristic
    heuristic_weight: float
    admissible: bool
    heuristic_s: float
    planning_s: float
    start: Stance
    region: PlanRegion | None = None
    discarded_s: float = 0.0

    @property
    def total_s(self) -> float:
        """Heuristic plus search time [s] (the ground-truth map is not included)."""
        return self.heuristic_s + self.planning_s


def full_knowledge_config(max_expansions: int = 50_000_000, check_start_feasible: bool = False) -> FootstepConfig:
    """The footstep settings of a full-knowledge plan: the whole map as the window, the expansion cap, and
    swings that never pass unknown or SIDE cells (a ground-truth map has no SIDE cells; its unknown cells are
    where nothing lies below)."""
    return FootstepConfig(window_m=None, max_expansions=max_expansions, check_start_feasible=check_start_feasible,
                          terrain=TerrainConfig.strict_swing())


def plan_with_full_knowledge(world: World, heightmap: HeightMap, robot: RobotSpec | None = None, *,
                             heuristic: FullKnowledgeHeuristic = "costtogo",
                             heuristic_weight: float | str = 1.0, body_radius_m: float | None = None,
                             budget_s: float = 120.0, max_expansions: int = 50_000_000,
                             check_start_feasible: bool = False,
                             anytime_weight: float | None = None, corridor: bool = False) -> FullKnowledgePlan:
    """Plan footsteps from the world's start to its goal on a ground-truth height map.

    Args:
        world: the world (its start pose and goal position are used).
        heightmap: the ground-truth map of the world (e.g. :func:`bipedsim.sensing.ground_truth_heightmap`).
        robot: the robot (default: the bundled biped).
        heuristic: ``costtogo`` (the mid tier's grid on the full map) or ``euclidean``.
        heuristic_weight: the A* weight (any finite value >= 0; below 1 with the Euclidean heuristic gives
            optimal plans), or ``"admissible"`` for the planner's admissible weight.
        body_radius_m: clearance of the cost-to-go grid [m]; None: the robot's (``0`` for optimal plans).
        budget_s: wall-clock cap of the search [s].
        max_expansions: expansion cap of the search.
        check_start_feasible: give a ``start_invalid`` plan when the start stance is not feasible on the map.
        anytime_weight: the anytime search's first weight (None: plain A* at ``heuristic_weight``).
        corridor: with the cost-to-go heuristic, let the footstep search use only the region of the routes from
            start to goal (:mod:`bipedsim.planning.plan_region`), searching again on the whole map when the plan
            made there is incomplete or comes near the region's border.

    Returns:
        The plan (complete, or the best partial plan when a cap was hit) and its timings.
    """
    robot = robot or load_robot("biped")
    goal_xy = (float(world.goal.position_xy[0]), float(world.goal.position_xy[1]))
    admissible = heuristic_weight == ADMISSIBLE
    planner = FootstepPlanner(robot, full_knowledge_config(max_expansions, check_start_feasible))
    weight = planner.admissible_weight if admissible else float(heuristic_weight)
    t0 = time.perf_counter()
    h: Heuristic
    region: PlanRegion | None = None
    if heuristic == "costtogo":
        # one map, classified once: no map-wide layer to keep up to date
        costtogo = CostToGoPlanner(robot, CostToGoConfig(body_radius_m=body_radius_m), map_wide_layer=False)
        h = costtogo.compute(heightmap, goal_xy)
        if corridor:
            from_start = costtogo.compute(heightmap, (float(world.start.position_xy[0]),
                                                      float(world.start.position_xy[1])))
            region = corridor_region(h, from_start, heightmap.frame)
    else:
        h = EuclideanHeuristic(goal_xy)
    t1 = time.perf_counter()
    (x, y), yaw = world.start.position_xy, world.start.yaw_rad
    start = Stance.initial(x, y, yaw, robot.stance_width_m, heightmap)

    def search(box: tuple[float, float, float, float] | None) -> FootstepPlan:
        return planner.plan(heightmap, start, goal_xy, h, budget=SearchBudget.of_seconds(budget_s),
                            heuristic_weight=weight, anytime_weight=anytime_weight, window_box_xy=box)

    plan = search(None if region is None or region.whole else region.rect_xy)
    discarded_s = 0.0
    if region is not None and not plan_stays_inside(plan, region, heightmap.frame):
        log.info("the plan in the region %s is %s or comes near its border: searching the whole map",
                 region.rect_xy, plan.status.value)
        discarded_s = time.perf_counter() - t1
        region = whole_region(heightmap.frame)
        plan = search(None)
    t2 = time.perf_counter()
    return FullKnowledgePlan(plan, heuristic, weight, admissible, t1 - t0, t2 - t1 - discarded_s, start, region,
                             discarded_s)
