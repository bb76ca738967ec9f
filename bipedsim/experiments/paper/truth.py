"""Ground truth for the experiments: the exact height map of a building and full-knowledge plans on it, timed."""

from __future__ import annotations

import logging
import time

from bipedsim.planning.full_knowledge import ADMISSIBLE, FullKnowledgePlan, plan_with_full_knowledge
from bipedsim.robot.spec import load_robot
from bipedsim.sensing.ground_truth import ground_truth_heightmap
from bipedsim.sensing.heightmap import HeightMap
from bipedsim.world import World
from bipedsim.world.scene import BuildingScene

log = logging.getLogger(__name__)


class FullKnowledge:
    """Ground-truth height maps (one per building geometry, computed once) and full-knowledge plans on them.

    The yardstick of every length ratio is :meth:`yardstick`: the optimal plan of an admissible search (the
    footstep A* at the planner's admissible weight over the cost-to-go grid without body inflation, which never
    overestimates; full knowledge; a generous budget).

    Args:
        quick: cap every plan at 60 s instead of 600 s.
    """

    def __init__(self, quick: bool) -> None:
        self.quick = quick
        self.robot = load_robot("biped")
        self._maps: dict[str, HeightMap] = {}
        self._yardsticks: dict[tuple[str, str], FullKnowledgePlan] = {}
        #: Geometry -> seconds its ground-truth map took.
        self.map_s: dict[str, float] = {}

    def heightmap(self, world: World, geometry: str) -> HeightMap:
        """The ground-truth map of ``world``, shared by every world of the same ``geometry`` label."""
        if geometry not in self._maps:
            t0 = time.perf_counter()
            with BuildingScene.create(world) as scene:
                self._maps[geometry] = ground_truth_heightmap(scene)
            self.map_s[geometry] = time.perf_counter() - t0
        return self._maps[geometry]

    def plan(self, world: World, geometry: str, weight: float | str = 1.0,
             body_radius_m: float | None = None) -> FullKnowledgePlan:
        """Plan from the world's start to its goal knowing the whole map (see ``plan_with_full_knowledge``)."""
        hm = self.heightmap(world, geometry)
        fk = plan_with_full_knowledge(world, hm, self.robot, heuristic_weight=weight, body_radius_m=body_radius_m,
                                      budget_s=60.0 if self.quick else 600.0)
        log.info("  full knowledge %s (weight %.3g): %s, %d steps, %.2f m, %d expansions, %.2f s", world.name,
                 fk.heuristic_weight, fk.plan.status.value, fk.plan.steps, fk.plan.path_length_m, fk.plan.expansions,
                 fk.total_s)
        return fk

    def yardstick(self, world: World, geometry: str) -> FullKnowledgePlan:
        """The optimal plan from the world's (nominal) start to its goal: the admissible search (class notes),
        planned once per world and geometry."""
        key = (world.name, geometry)
        if key not in self._yardsticks:
            fk = self.plan(world, geometry, ADMISSIBLE, 0.0)
            if not fk.plan.reached_goal:
                log.warning("the admissible search of %s ended %s: its length is no optimum", world.name,
                            fk.plan.status.value)
            self._yardsticks[key] = fk
        return self._yardsticks[key]
