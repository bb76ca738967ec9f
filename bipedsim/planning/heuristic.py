"""The footstep planner's heuristic interface, the grid form of a heuristic, and the Euclidean heuristic.

A heuristic estimates the remaining walking distance [m] from a position to the goal (:meth:`Heuristic.estimate_m`).
The footstep search scales it into step-cost units itself (see :mod:`bipedsim.planning.footsteps`). For the
compiled search a heuristic also gives itself as a grid (:meth:`Heuristic.grid`, a :class:`HeuristicGrid` whose
lookups equal ``estimate_m`` at every cell), or None for the straight line to the search goal, which the
compiled search computes itself. The planner asks ``estimate_m`` for the start (is the goal reachable from
there at all?) and hands the grid to the compiled search.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Protocol, runtime_checkable

import numpy as np

from bipedsim.grid import FramedRaster, GridFrame


@dataclass(frozen=True)
class HeuristicGrid(FramedRaster):
    """A cost-to-go grid in metres of walking.

    Attributes:
        frame: where the grid lies (``frame.shape == values_m.shape``).
        values_m: (ny, nx) float64 cost-to-go [m]; ``inf`` where the goal cannot be reached.
    """

    frame: GridFrame
    values_m: np.ndarray

    def __post_init__(self) -> None:
        if tuple(self.values_m.shape) != tuple(self.frame.shape):
            raise ValueError(f"heuristic grid values {self.values_m.shape} do not match the frame {self.frame.shape}")

    @classmethod
    def at(cls, origin_xy: tuple[float, float], cell_size_m: float, values_m: np.ndarray) -> HeuristicGrid:
        """The grid of ``values_m`` (ny, nx) with cell [0, 0]'s outer corner at ``origin_xy`` [m]."""
        return cls(GridFrame((float(origin_xy[0]), float(origin_xy[1])), float(cell_size_m),
                             (int(values_m.shape[0]), int(values_m.shape[1]))), values_m)

    def lookup(self, x_m: float, y_m: float) -> float:
        """Cost-to-go at a world position; ``inf`` outside the grid."""
        ix, iy = self.frame.cell_of(x_m, y_m)
        if 0 <= ix < self.frame.nx and 0 <= iy < self.frame.ny:
            return float(self.values_m[iy, ix])
        return math.inf


@runtime_checkable
class Heuristic(Protocol):
    """Estimated walking distance [m] from a position to the goal; ``inf`` if unreachable."""

    def estimate_m(self, x_m: float, y_m: float) -> float:
        """The estimate at world position ``(x_m, y_m)`` [m]."""
        ...

    def grid(self) -> HeuristicGrid | None:
        """The heuristic as a grid for compiled lookups, or None for the straight line to the search goal."""
        ...


@dataclass(frozen=True)
class EuclideanHeuristic:
    """Straight-line distance to the goal (the paper's footstep planner without the mid tier)."""

    goal_xy: tuple[float, float]

    def estimate_m(self, x_m: float, y_m: float) -> float:
        return math.hypot(x_m - self.goal_xy[0], y_m - self.goal_xy[1])

    def grid(self) -> HeuristicGrid | None:
        return None
