"""Heuristic stage: the cost-to-go from the subgoal on the sensed map (tier 2), and the footstep heuristic."""

from __future__ import annotations

from dataclasses import dataclass

from bipedsim.planning.costtogo import CostToGo, CostToGoPlanner
from bipedsim.planning.heuristic import EuclideanHeuristic, Heuristic
from bipedsim.sensing.tiled_heightmap import AnyHeightMap

#: The cost-to-go region reaches this far beyond the footstep window around the robot and the subgoal [m].
REGION_MARGIN_M = 1.0


@dataclass(frozen=True)
class HeuristicResult:
    """The cost-to-go of this cycle and the heuristic the footstep search uses.

    Attributes:
        costtogo: the cost-to-go grid from the subgoal (the receding-horizon goal descends it).
        heuristic: ``costtogo`` itself, or the straight line to the subgoal.
    """

    costtogo: CostToGo
    heuristic: Heuristic


class HeuristicStage:
    """Computes the cost-to-go over the box spanning the robot and the subgoal, plus the footstep window.

    Args:
        planner: the cost-to-go planner.
        kind: ``costtogo`` or ``euclidean``: the heuristic handed to the footstep search.
        window_m: side of the footstep search window [m]; None: the search may use the whole map.
        world_size_xy: the world's extent [m] (the region is clipped to it).
    """

    def __init__(self, planner: CostToGoPlanner, kind: str, window_m: float | None,
                 world_size_xy: tuple[float, float]) -> None:
        self.planner = planner
        self.kind = kind
        self.window_m = window_m
        self.world_size_xy = world_size_xy

    def region_xy(self, midpoint_xy: tuple[float, float],
                  subgoal_xy: tuple[float, float]) -> tuple[float, float, float, float]:
        """The world box ``(xmin, ymin, xmax, ymax)`` the cost-to-go is computed over [m]."""
        sx, sy = self.world_size_xy
        m = (self.window_m if self.window_m is not None else 2.0 * max(sx, sy)) / 2 + REGION_MARGIN_M
        (x, y), (gx, gy) = midpoint_xy, subgoal_xy
        return (max(0.0, min(x, gx) - m), max(0.0, min(y, gy) - m), min(sx, max(x, gx) + m), min(sy, max(y, gy) + m))

    def __call__(self, heightmap: AnyHeightMap, midpoint_xy: tuple[float, float],
                 subgoal_xy: tuple[float, float]) -> HeuristicResult:
        ctg = self.planner.compute(heightmap, subgoal_xy, self.region_xy(midpoint_xy, subgoal_xy))
        heuristic: Heuristic = ctg if self.kind == "costtogo" else EuclideanHeuristic(subgoal_xy)
        return HeuristicResult(ctg, heuristic)
