"""Full-knowledge footstep plans: complete over the terrain corridor's bar, the optimal weight never costs more."""

from __future__ import annotations

import math
from dataclasses import replace

from bipedsim.planning.full_knowledge import ADMISSIBLE, plan_with_full_knowledge
from bipedsim.sensing.heightmap import HeightMap
from bipedsim.world import Pose2D, World


def _short(world: World) -> World:
    """The terrain corridor's first 3.5 m: over the low bar."""
    return replace(world, goal=Pose2D((4.5, 2.0)))


def test_full_knowledge_plan_reaches_the_goal_of_the_terrain_corridor(terrain_world: World,
                                                                     terrain_truth: HeightMap) -> None:
    world = _short(terrain_world)
    fk = plan_with_full_knowledge(world, terrain_truth, budget_s=30.0)
    assert fk.plan.reached_goal
    assert fk.heuristic_weight == 1.0 and not fk.admissible
    end = fk.plan.midpoints_xy()[-1]
    assert math.dist(end, world.goal.position_xy) <= 0.25 + 1e-6
    straight = math.dist(world.start.position_xy, world.goal.position_xy)
    assert straight - 0.3 <= fk.plan.path_length_m <= 1.3 * straight
    assert fk.total_s == fk.heuristic_s + fk.planning_s > 0


def test_admissible_weight_plan_costs_no_more_than_the_weighted_one(terrain_world: World,
                                                                   terrain_truth: HeightMap) -> None:
    world = _short(terrain_world)
    greedy = plan_with_full_knowledge(world, terrain_truth, heuristic_weight=1.5, budget_s=30.0)
    optimal = plan_with_full_knowledge(world, terrain_truth, heuristic="euclidean",
                                       heuristic_weight=ADMISSIBLE, budget_s=60.0)
    assert optimal.admissible and optimal.heuristic_weight < 1.0
    assert greedy.plan.reached_goal and optimal.plan.reached_goal
    assert optimal.plan.cost <= greedy.plan.cost + 1e-9
