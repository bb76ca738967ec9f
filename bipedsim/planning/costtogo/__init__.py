"""Tier 2, the mobile-robot planner run backwards from the subgoal: the cost-to-go grid, the footstep heuristic.

The public interface of the tier; everything outside ``planning/costtogo`` imports from here.

Modules: ``interface`` (the :class:`HeuristicProvider` protocol and its typed failure), ``config``
(:class:`CostToGoConfig`), ``classes`` (the terrain rules: :class:`TerrainClasses`, :class:`TerrainClassifier`),
``fine_layer`` (the map-wide fine rules that regions are coarsened from),
``costtogo`` (the result, :class:`CostToGo`), ``planner`` (:class:`CostToGoPlanner`, its cache and reuse rule).
"""

from bipedsim.planning.costtogo.classes import TerrainClasses, TerrainClassifier
from bipedsim.planning.costtogo.config import CostToGoConfig
from bipedsim.planning.costtogo.costtogo import CostToGo
from bipedsim.planning.costtogo.interface import CostToGoRegionError, HeuristicProvider
from bipedsim.planning.costtogo.planner import CostToGoPlanner

__all__ = ["CostToGo", "CostToGoConfig", "CostToGoPlanner", "CostToGoRegionError", "HeuristicProvider",
           "TerrainClasses", "TerrainClassifier"]
