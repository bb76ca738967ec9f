"""Tier 3, the footstep planner: A* over a fixed set of footsteps on the height map, under a budget.

The public interface of the tier; everything outside ``planning/footsteps`` imports from here.
"""

from bipedsim.planning.footsteps.config import SearchBudget
from bipedsim.planning.footsteps.planner import (
    Foothold,
    FootstepPlan,
    FootstepPlanner,
    FootstepPlannerConfig,
    PlanStatus,
    Stance,
    foothold_cost,
    foothold_is_feasible,
    lattice_transitions,
    swing_is_clear,
)
from bipedsim.planning.footsteps.terrain import TerrainConfig, build_terrain_model

__all__ = [
    "Foothold", "FootstepPlan", "FootstepPlanner", "FootstepPlannerConfig", "PlanStatus", "SearchBudget", "Stance",
    "TerrainConfig",
    "build_terrain_model", "foothold_cost", "foothold_is_feasible", "lattice_transitions", "swing_is_clear",
]
