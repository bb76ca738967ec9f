"""Tier 3, the footstep planner: A* over a fixed set of footsteps on the height map, under a budget.

The public interface of the tier; everything outside ``planning/footsteps`` imports from here.

- :mod:`.types`: :class:`Foothold`, :class:`Stance`, :class:`PlanStatus`, :class:`FootstepPlan` (what goes in
  and comes out);
- :mod:`.config`: :class:`FootstepConfig` (every setting, the ``footsteps:`` section of the run options) and
  :class:`SearchBudget` (seconds or expansions);
- :mod:`.terrain`: :class:`TerrainConfig` (``footsteps.terrain:``), the per-window terrain model and the
  search's own foothold and swing tests;
- :mod:`.lattice`: the footstep set on the search lattice, costs per metre;
- :mod:`.planner`: :class:`FootstepPlanner`.
"""

from bipedsim.planning.footsteps.config import FootstepConfig, HeuristicName, SearchBudget, check_search_weight
from bipedsim.planning.footsteps.lattice import lattice_transitions
from bipedsim.planning.footsteps.planner import FootstepPlanner
from bipedsim.planning.footsteps.terrain import (
    Footing,
    TerrainConfig,
    TerrainModel,
    body_is_clear,
    build_terrain_model,
    foothold_cost,
    foothold_is_feasible,
    footing,
    swing_is_clear,
)
from bipedsim.planning.footsteps.types import Foothold, FootstepPlan, GroundHeight, PlanStatus, Side, Stance

__all__ = [
    "Foothold", "FootstepConfig", "FootstepPlan", "FootstepPlanner", "GroundHeight", "HeuristicName", "PlanStatus",
    "SearchBudget", "Side", "Stance", "TerrainConfig", "TerrainModel", "body_is_clear", "build_terrain_model",
    "foothold_cost", "foothold_is_feasible", "check_search_weight", "lattice_transitions", "swing_is_clear", "Footing",
    "footing",
]
