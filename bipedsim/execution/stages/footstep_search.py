"""Footstep search stage (tier 3): the receding-horizon goal, the budget policy and the search itself.

Every cycle replans, so the search only needs to reach a few metres ahead: when the subgoal lies beyond
``horizon_m`` (or next to unsensed terrain, where no foot fits yet), the search aims at a local goal ``horizon_m``
down the cost-to-go descent (on sensed floor, stopping where a foot placed around it would touch unsensed cells;
:mod:`bipedsim.execution.local_goal`). A local goal at the robot's feet (the sensed frontier is right here) would
stop it: then the search aims at the subgoal itself, greedier (``far_heuristic_weight``) and capped at
``far_max_expansions`` (it cannot reach it: only the best partial plan can come back, and an uncapped search
would spend the whole budget learning that). The budget is the configured one
times the monitor's factor (a longer search after an escalation); the search is seeded with the rest of the
previous plan.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from bipedsim.execution.local_goal import descend, unknown_near
from bipedsim.planning.footsteps import (
    FootstepConfig,
    FootstepPlan,
    FootstepPlanner,
    SearchBudget,
    Stance,
)
from bipedsim.planning.heuristic import Heuristic, HeuristicGrid
from bipedsim.sensing.tiled_heightmap import AnyHeightMap


@dataclass(frozen=True)
class SearchGoal:
    """What the footstep search aims at this cycle.

    Attributes:
        target_xy: the goal for the feet's midpoint [m].
        goal_tolerance_m: its radius [m].
        heuristic_weight: the A* heuristic weight.
        local: True when ``target_xy`` is a receding-horizon local goal, not the subgoal.
        far: True when the search aims at a subgoal it cannot reach (no local goal): only a partial plan can
            come back, so the search is capped at ``far_max_expansions`` (times the budget factor).
    """

    target_xy: tuple[float, float]
    goal_tolerance_m: float
    heuristic_weight: float
    local: bool = False
    far: bool = False


@dataclass(frozen=True)
class SearchResult:
    """The footstep search of one cycle: its goal, its budget and the plan found."""

    plan: FootstepPlan
    goal: SearchGoal
    budget: SearchBudget


class FootstepSearchStage:
    """Plans footholds from the current stance towards this cycle's search goal.

    Args:
        planner: the footstep planner (keeps its terrain model between cycles).
        config: the footstep settings (horizon, tolerances, weights, budget).
    """

    def __init__(self, planner: FootstepPlanner, config: FootstepConfig) -> None:
        self.planner = planner
        self.config = config

    def search_goal(self, midpoint_xy: tuple[float, float], subgoal_xy: tuple[float, float], subgoal_is_goal: bool,
                    costtogo: HeuristicGrid | None, known: AnyHeightMap) -> SearchGoal:
        """The goal of the search: the subgoal, or a local goal down ``costtogo`` when the subgoal is far.

        Args:
            midpoint_xy: the feet's midpoint [m].
            subgoal_xy: this cycle's subgoal [m].
            subgoal_is_goal: whether the subgoal is the final goal (then ``goal_tolerance_m`` applies).
            costtogo: the cost-to-go grid from the subgoal (None: no local goal).
            known: the sensed map (the descent stops at the sensed frontier).
        """
        cfg = self.config
        tolerance = cfg.goal_tolerance_m if subgoal_is_goal else cfg.local_goal_tolerance_m
        robot = self.planner.robot
        foot_reach_m = 0.5 * robot.stance_width_m + 0.5 * math.hypot(robot.foot_length_m, robot.foot_width_m)
        if math.dist(midpoint_xy, subgoal_xy) <= cfg.horizon_m and (
                costtogo is None or not unknown_near(known, subgoal_xy, foot_reach_m)):
            return SearchGoal(subgoal_xy, tolerance, cfg.heuristic_weight)
        local = (descend(costtogo, midpoint_xy, cfg.horizon_m, known, snap_m=cfg.local_goal_tolerance_m,
                         clear_radius_m=foot_reach_m) if costtogo is not None else None)
        if local is not None and math.dist(local, midpoint_xy) > cfg.min_local_goal_distance_m:
            return SearchGoal(local, cfg.local_goal_tolerance_m, cfg.heuristic_weight, local=True)
        return SearchGoal(subgoal_xy, tolerance, cfg.far_heuristic_weight, far=True)

    def budget(self, factor: float) -> SearchBudget:
        """The configured budget times ``factor``."""
        return self.config.budget.scaled(factor)

    def __call__(self, heightmap: AnyHeightMap, stance: Stance, subgoal_xy: tuple[float, float], subgoal_is_goal: bool,
                 costtogo: HeuristicGrid | None, heuristic: Heuristic, budget_factor: float,
                 previous: FootstepPlan | None) -> SearchResult:
        """Search from ``stance`` on ``heightmap``, seeded with the unused rest of the ``previous`` plan."""
        goal = self.search_goal(stance.midpoint_xy, subgoal_xy, subgoal_is_goal, costtogo, heightmap)
        budget = self.budget(budget_factor)
        seed = previous.remainder() if previous is not None else None
        cap = (max(1, int(self.config.far_max_expansions * budget_factor)) if goal.far
               else max(1, int(self.config.local_max_expansions * budget_factor)) if goal.local else None)
        plan = self.planner.plan(heightmap, stance, goal.target_xy, heuristic, budget=budget,
                                 goal_tolerance_m=goal.goal_tolerance_m, heuristic_weight=goal.heuristic_weight,
                                 seed=seed, max_expansions=cap)
        return SearchResult(plan, goal, budget)

