"""The cost-to-go grid: tier 2's result and the footstep planner's heuristic."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from bipedsim.grid import FramedRaster, GridFrame
from bipedsim.planning.costtogo.classes import TerrainClasses
from bipedsim.planning.heuristic import HeuristicGrid


@dataclass(frozen=True)
class CostToGo(FramedRaster):
    """A cost-to-go grid: the footstep planner's heuristic (implements :class:`Heuristic`).

    Attributes:
        goal_xy: the goal [m].
        terrain: the coarse classes the costs were computed on (for figures); its frame is the grid's.
        values_m: (ny, nx) float64 cost-to-go [m]; ``inf`` where the goal cannot be reached.
        map_version: version of the height map it was computed from.
        compute_s: wall time of the call that produced it [s] (0 for a pure cache hit's own cost).
        reused: True when the cost grid came from the cache.
    """

    goal_xy: tuple[float, float]
    terrain: TerrainClasses
    values_m: np.ndarray
    map_version: int
    compute_s: float = 0.0
    reused: bool = False
    _grid: HeuristicGrid = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        frame = self.terrain.frame
        object.__setattr__(self, "_grid", HeuristicGrid(frame, self.values_m))

    @property
    def frame(self) -> GridFrame:
        """The coarse grid the costs lie on."""
        return self.terrain.frame

    @property
    def impassable(self) -> np.ndarray:
        """(ny, nx) bool impassable cells."""
        return self.terrain.impassable

    @property
    def unknown(self) -> np.ndarray:
        """(ny, nx) bool unknown (passable at a penalty) cells."""
        return self.terrain.unknown

    @property
    def straddle(self) -> np.ndarray:
        """(ny, nx) bool cells with a low narrow obstacle (passable at a penalty)."""
        return self.terrain.straddle

    @property
    def reachable(self) -> np.ndarray:
        """(ny, nx) bool cells with a finite cost-to-go."""
        return np.isfinite(self.values_m)

    def estimate_m(self, x_m: float, y_m: float) -> float:
        """Cost-to-go [m] at a world position (its coarse cell's value); ``inf`` outside or unreachable."""
        return self._grid.lookup(x_m, y_m)

    def grid(self) -> HeuristicGrid:
        """The costs as a grid for compiled lookups."""
        return self._grid

    def with_version(self, version: int, compute_s: float) -> CostToGo:
        """The same costs, labelled as valid for another map version."""
        return CostToGo(self.goal_xy, self.terrain, self.values_m, version, compute_s, True)
