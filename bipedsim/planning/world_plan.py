"""``bipedsim.plan``: one full-knowledge footstep plan from a world's start to its goal (what ``bipedsim plan`` does).

The world's ground-truth height map is built (unless one is given), the heuristic is either the straight line
to the goal or the mid tier's cost-to-go grid on that map, and the low tier's A* plans once from the start
stance, within a wall-clock budget and an expansion cap (the best partial plan when a cap is hit).
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass
from typing import Any, Literal

from bipedsim.errors import OptionsError
from bipedsim.planning.footsteps import FootstepConfig, FootstepPlan, Stance, check_search_weight, footing
from bipedsim.planning.full_knowledge import plan_with_full_knowledge
from bipedsim.robot.spec import RobotSpec
from bipedsim.sensing.heightmap import HeightMap
from bipedsim.world import World

PlanHeuristic = Literal["euclidean", "costtogo"]


@dataclass(frozen=True, eq=False)
class WorldPlan:
    """A full-knowledge footstep plan of a world and how it was made.

    Attributes:
        world: the world planned in.
        heuristic: ``euclidean`` or ``costtogo``.
        plan: the footstep plan (``plan.reached_goal`` tells whether it is complete).
        start: the start stance.
        goal_xy: the goal position [m].
        heightmap: the ground-truth map planned on.
        heuristic_s: time to build the heuristic [s].
        map_s: time to build the ground-truth height map [s] (0 when it was given).
        load_s: time to load the world, as the caller measured it [s] (0: not measured).
        robot: the robot planned for.
    """

    world: World
    heuristic: PlanHeuristic
    plan: FootstepPlan
    start: Stance
    goal_xy: tuple[float, float]
    heightmap: HeightMap
    heuristic_s: float
    map_s: float = 0.0
    load_s: float = 0.0
    robot: RobotSpec | None = None

    @property
    def reached_goal(self) -> bool:
        return bool(self.plan.reached_goal)

    def to_dict(self) -> dict[str, Any]:
        """The report of ``bipedsim plan`` (``report.json``): outcome, effort, timings and footholds."""
        p = self.plan
        return {
            "world": self.world.name,
            "heuristic": self.heuristic,
            "complete": p.reached_goal,
            "status": p.status.value,
            "expansions": p.expansions,
            "generated": p.generated,
            "planning_s": round(self.load_s + self.map_s + self.heuristic_s + p.elapsed_s, 4),
            "load_s": round(self.load_s, 4),
            "map_s": round(self.map_s, 4),
            "heuristic_s": round(self.heuristic_s, 4),
            "search_s": round(p.elapsed_s, 4),
            "epsilon": None if p.epsilon is None else round(p.epsilon, 4),
            "cost": round(p.cost, 4),
            "steps": p.steps,
            "path_length_m": round(p.path_length_m, 4),
            "start": [self.start.left.as_list(), self.start.right.as_list()],
            "goal": [self.goal_xy[0], self.goal_xy[1]],
            "footholds": [f.as_list() for f in p.footholds],
            "foothold_terms": self.foothold_terms(),
        }

    def foothold_terms(self) -> list[dict[str, float] | None]:
        """The location cost terms of each foothold (support, slope, roughness, largest bump and their weighted
        cost, :class:`~bipedsim.planning.footsteps.terrain.Footing`) on the map planned on; None where a foothold
        is not feasible there."""
        from bipedsim.planning.full_knowledge import full_knowledge_config
        from bipedsim.robot.spec import load_robot

        robot = self.robot or load_robot("biped")
        terrain = full_knowledge_config().terrain
        out: list[dict[str, float] | None] = []
        for f in self.plan.footholds:
            terms = footing(self.heightmap, f.x_m, f.y_m, f.yaw_rad, robot, terrain)
            out.append(None if terms is None else terms.as_dict())
        return out


def plan(world: World, *, heuristic: PlanHeuristic = "costtogo", budget_s: float = 30.0,
         max_expansions: int = 20_000_000, heuristic_weight: float | None = None,
         robot: RobotSpec | None = None, heightmap: HeightMap | None = None,
         anytime_weight: float | None = None, load_s: float = 0.0) -> WorldPlan:
    """Plan footsteps with full knowledge from the world's start pose to its goal.

    Args:
        world: the world (e.g. from :func:`bipedsim.load_world`).
        heuristic: ``costtogo`` (the mid tier's grid on the full map, the default) or ``euclidean`` (straight-line
            distance, the baseline).
        budget_s: wall-clock budget of the search [s].
        max_expansions: expansion cap of the search.
        heuristic_weight: A* weight of the heuristic (finite, >= 0); None: ``FootstepConfig``'s (1).
        robot: the robot (default: the bundled biped).
        heightmap: the ground-truth map to plan on; None: built from the world's scene.
        anytime_weight: the anytime search's first weight (None: plain A*; see ``FootstepConfig``).
        load_s: the caller's time to load the world [s], reported as ``load_s`` (in ``planning_s``).

    Returns:
        The plan (complete, or the best partial one when a cap was hit) with its start, map and timings.

    Raises:
        OptionsError: an unknown heuristic, or a weight, budget or cap out of range (one-line message).

    A start stance that is not feasible on the map gives a plan with status ``start_invalid``.
    """
    if heuristic not in ("euclidean", "costtogo"):
        raise OptionsError(f"plan heuristic must be 'euclidean' or 'costtogo', got {heuristic!r}")
    if not (budget_s > 0 and math.isfinite(budget_s)):
        raise OptionsError(f"plan budget_s must be a positive number of seconds, got {budget_s}")
    if max_expansions < 1:
        raise OptionsError(f"plan max_expansions must be at least 1, got {max_expansions}")
    if heuristic_weight is None:
        heuristic_weight = FootstepConfig().heuristic_weight
    else:
        heuristic_weight = check_search_weight(heuristic_weight)
    t_map = time.perf_counter()
    if heightmap is None:
        from bipedsim.sensing.ground_truth import ground_truth_heightmap
        from bipedsim.world.scene import BuildingScene

        with BuildingScene.create(world, visuals=False) as scene:
            heightmap = ground_truth_heightmap(scene)
    map_s = time.perf_counter() - t_map
    fk = plan_with_full_knowledge(world, heightmap, robot, heuristic=heuristic, heuristic_weight=heuristic_weight,
                                  budget_s=budget_s, max_expansions=max_expansions, check_start_feasible=True,
                                  anytime_weight=anytime_weight)
    goal_xy = (float(world.goal.position_xy[0]), float(world.goal.position_xy[1]))
    return WorldPlan(world, heuristic, fk.plan, fk.start, goal_xy, heightmap, fk.heuristic_s, map_s, load_s, robot)
