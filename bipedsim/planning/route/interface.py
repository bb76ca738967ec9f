"""The interface of the route tier: what a route planner takes, what it gives, and how it fails.

In goes the robot's position, the goal and the simulated time; out comes a :class:`Route` (from the
pseudo-vertex ``start`` to ``goal``) or the typed failure :class:`NoRoute`. Between plans the caller reports
edges the lower tiers could not get along (:meth:`RoutePlannerInterface.block_edge`); the planner keeps them,
with their expiry and the retries after it. :class:`~bipedsim.planning.route.planner.RoutePlanner` is the
implementation the package ships.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Protocol, runtime_checkable

import numpy as np

from bipedsim.planning.route.blocks import BlockedEdge, EdgeRetry
from bipedsim.planning.route.config import RouteConfig
from bipedsim.planning.route.graph import RouteGraph
from bipedsim.planning.route.route import NoRoute, Route


@runtime_checkable
class RoutePlannerInterface(Protocol):
    """A route planner over a floor-plan graph, with blocked edges as its state."""

    @property
    def graph(self) -> RouteGraph:
        """The floor-plan graph routes run over."""
        ...

    @property
    def config(self) -> RouteConfig:
        """The planner's settings (``block_width_m`` and ``block_stretch_m`` describe its blocks)."""
        ...

    def plan(self, start_xy: Sequence[float] | np.ndarray, goal_xy: Sequence[float] | np.ndarray,
             now_s: float = 0.0) -> Route | NoRoute:
        """The shortest route from ``start_xy`` to ``goal_xy`` [m] avoiding what is blocked at ``now_s`` [s]."""
        ...

    def block_edge(self, u: str, v: str, now_s: float, reason: str = "",
                   at_xy: Sequence[float] | np.ndarray | None = None) -> None:
        """Block the edge ``u -> v`` (of the graph or of the last route) from ``now_s`` on.

        ``at_xy`` is where the robot stands [m]: the stretch of floor ahead of it along the edge is blocked too.

        Raises:
            ValueError: the edge is neither of the graph nor of the last route.
        """
        ...

    def can_block(self, u: str, v: str, at_xy: Sequence[float] | np.ndarray | None = None) -> bool:
        """Whether :meth:`block_edge` with these arguments blocks something (an edge to a pseudo-vertex is
        closed only by the floor ahead of the robot, so not when none is left between it and ``v``)."""
        ...

    def blocked_edges(self, now_s: float) -> list[BlockedEdge]:
        """The blocks that hold at ``now_s``, in the order they were made."""
        ...

    @property
    def block_history(self) -> tuple[BlockedEdge, ...]:
        """Every block ever made, in order."""
        ...

    @property
    def retries(self) -> tuple[EdgeRetry, ...]:
        """Every time a route used an edge again after its block expired, in order."""
        ...
