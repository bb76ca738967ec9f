"""The footstep planner's heuristic interface (one method), and the Euclidean heuristic.

A heuristic estimates the remaining walking distance [m] from a position to the goal. The footstep search
scales it into step-cost units itself (see :mod:`bipedsim.planning.footsteps.planner`). For the compiled search, a
heuristic may also expose itself as a grid (:class:`HeuristicGrid`); ``None`` means "straight-line distance
to the goal", which the compiled search computes itself.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Protocol, runtime_checkable

import numpy as np


@dataclass(frozen=True)
class HeuristicGrid:
    """A cost-to-go grid in metres of walking.

    Attributes:
        origin_xy: (2,) world position of the outer corner of cell [0, 0] [m].
        cell_size_m: edge length of a cell [m].
        values_m: (ny, nx) float64 cost-to-go [m]; ``inf`` where the goal cannot be reached.
    """

    origin_xy: tuple[float, float]
    cell_size_m: float
    values_m: np.ndarray

    def lookup(self, x_m: float, y_m: float) -> float:
        """Cost-to-go at a world position; ``inf`` outside the grid."""
        ix = int(math.floor((x_m - self.origin_xy[0]) / self.cell_size_m))
        iy = int(math.floor((y_m - self.origin_xy[1]) / self.cell_size_m))
        ny, nx = self.values_m.shape
        if 0 <= ix < nx and 0 <= iy < ny:
            return float(self.values_m[iy, ix])
        return math.inf


@runtime_checkable
class Heuristic(Protocol):
    """Estimated walking distance [m] from ``(x_m, y_m)`` to the goal; ``inf`` if unreachable."""

    def estimate_m(self, x_m: float, y_m: float) -> float: ...

    def grid(self) -> HeuristicGrid | None:
        """The heuristic as a grid for compiled lookups, or None for straight-line distance to the goal."""
        ...


@dataclass(frozen=True)
class EuclideanHeuristic:
    """Straight-line distance to the goal (the paper's footstep planner without the mid tier)."""

    goal_xy: tuple[float, float]

    def estimate_m(self, x_m: float, y_m: float) -> float:
        return math.hypot(x_m - self.goal_xy[0], y_m - self.goal_xy[1])

    def grid(self) -> HeuristicGrid | None:
        return None
