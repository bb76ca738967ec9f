"""The stages of the executive's step cycle, in loop order: perception, subgoal, heuristic, footstep search,
step and monitor. Each is a small object holding its settings; the run's handles (scene client, map, rng) are
passed in, and each returns a typed result.
"""

from bipedsim.execution.stages.footstep_search import (
    FootstepSearchStage,
    SearchGoal,
    SearchResult,
)
from bipedsim.execution.stages.heuristic import HeuristicResult, HeuristicStage
from bipedsim.execution.stages.monitor import MonitorResult, MonitorStage
from bipedsim.execution.stages.perception import Perception, PerceptionStage, stamp_soles
from bipedsim.execution.stages.step import StepResult, StepStage
from bipedsim.execution.stages.subgoal import SubgoalStage, subgoal_xy

__all__ = [
    "FootstepSearchStage", "HeuristicResult", "HeuristicStage", "MonitorResult", "MonitorStage", "Perception",
    "PerceptionStage", "SearchGoal", "SearchResult", "StepResult", "StepStage", "SubgoalStage",
    "stamp_soles", "subgoal_xy",
]
