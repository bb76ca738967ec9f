"""Tier 2's interface: a heuristic provider, its typed result and its typed failure.

In the spirit of navigation2's per-tier plugin interfaces: what goes in (a height map, a subgoal, a region),
what comes out (a :class:`~bipedsim.planning.costtogo.costtogo.CostToGo`, which satisfies the shared
:class:`~bipedsim.planning.heuristic.Heuristic` interface the footstep tier reads) and how it fails
(:class:`CostToGoRegionError`). :class:`~bipedsim.planning.costtogo.planner.CostToGoPlanner` implements it.
"""

from __future__ import annotations

from typing import Protocol, runtime_checkable

from bipedsim.errors import BipedsimError
from bipedsim.planning.costtogo.costtogo import CostToGo
from bipedsim.sensing.tiled_heightmap import AnyHeightMap

#: A world box ``(xmin, ymin, xmax, ymax)`` [m].
Box = tuple[float, float, float, float]


class CostToGoRegionError(BipedsimError, ValueError):
    """The cost-to-go cannot be computed over the asked region.

    Attributes:
        goal_xy: the goal asked for [m].
        region_xy: the region asked for [m] (None = the whole map).
        reason: what is wrong (the region misses the map, or the goal lies outside it).
    """

    def __init__(self, goal_xy: tuple[float, float], region_xy: Box | None, reason: str) -> None:
        self.goal_xy = goal_xy
        self.region_xy = region_xy
        self.reason = reason
        super().__init__(reason)


@runtime_checkable
class HeuristicProvider(Protocol):
    """Computes the footstep search's heuristic towards a (sub)goal from a height map."""

    def compute(self, heightmap: AnyHeightMap, goal_xy: tuple[float, float],
                region_xy: Box | None = None) -> CostToGo:
        """Cost-to-go from every cell of the region to ``goal_xy``.

        Args:
            heightmap: the (sensed or ground-truth) height map.
            goal_xy: goal position [m]; must lie inside the region.
            region_xy: world box to compute over, clipped to the map; None = the whole map.

        Raises:
            CostToGoRegionError: the region misses the map, or the goal lies outside the region.
        """
        ...
