"""Tier 2, the mobile-robot planner run backwards from the subgoal: the cost-to-go grid, the footstep heuristic.

The public interface of the tier; everything outside ``planning/costtogo`` imports from here.
"""

from bipedsim.planning.costtogo.planner import CostToGo, CostToGoConfig, CostToGoPlanner

__all__ = ["CostToGo", "CostToGoConfig", "CostToGoPlanner"]
