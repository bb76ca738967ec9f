"""Linking rules: which graph vertices the start and the goal of a route are joined to, and at what cost.

The paper (section 3.1) links start and goal to their nearest graph vertex; its only errors with sparse graphs
came from that linking. Three rules, each a :class:`LinkingStrategy` named by its option (``route.linking``):

- ``geodesic`` (:class:`FloorPathLinking`, the default): the ``k_link`` nearest vertices along the free floor
  of the floor plan (walls only, :mod:`bipedsim.planning.route.floor_geodesic`) where the robot's body passes
  (:mod:`bipedsim.planning.route.clearance`); a link's cost is the length of that path and its corner
  waypoints become route vertices, so a route leaves a room that sees no vertex through its door. When the
  floor reaches no vertex, the ``los`` rule applies.
- ``los`` (:class:`LineOfSightLinking`): the ``k_link`` nearest vertices in line of sight with straight-line
  costs; the nearest vertex, through walls, when none is visible.
- ``nearest`` (:class:`NearestVertexLinking`): the paper's rule.

Every rule leaves out links across the floor that blocks close (the ``regions``), and says which floor a
blocked stretch closes (:meth:`LinkingStrategy.region`). :func:`linking_strategy` resolves an option name once.
"""

from __future__ import annotations

import logging
import math
from abc import ABC, abstractmethod
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import ClassVar

import numpy as np
import shapely

from bipedsim.errors import OptionsError
from bipedsim.planning.route.blocks import Stretch, crosses
from bipedsim.planning.route.floor_geodesic import FloorGeodesics
from bipedsim.planning.route.graph import RouteGraph
from bipedsim.planning.route.visibility import WallVisibility
from bipedsim.world import World

log = logging.getLogger(__name__)

#: ``passes(a_xy, b_xy)``: whether the robot's body gets from one floor point to another [m].
BodyPasses = Callable[[tuple[float, float], tuple[float, float]], bool]

#: Upper bound on the cells of the floor raster geodesic links are searched on.
MAX_LINK_CELLS = 1_000_000

#: The floor raster's cell on floors of up to :data:`MAX_LINK_CELLS` such cells [m].
FLOOR_CELL_M = 0.1


@dataclass(frozen=True, eq=False)
class Link:
    """A link from a point (the start or the goal) to a graph vertex.

    Attributes:
        vertex: the graph vertex.
        length_m: the cost of the link: the length of the way from the point to the vertex [m].
        via_xy: (m, 2) float64 corner waypoints from the point towards the vertex [m]; None: straight.
    """

    vertex: str
    length_m: float
    via_xy: np.ndarray | None = None


def floor_cell_size_m(world: World) -> float:
    """The floor raster's cell: :data:`FLOOR_CELL_M`, coarser on big floors (about a million cells)."""
    sx, sy = world.size_xy
    return max(FLOOR_CELL_M, math.sqrt(sx * sy / MAX_LINK_CELLS))


def floor_geodesics(world: World, body_radius_m: float = 0.0) -> FloorGeodesics:
    """Paths along the free floor of ``world`` (:func:`floor_cell_size_m`) where a body of ``body_radius_m`` passes.

    A raster coarser than :data:`FLOOR_CELL_M` is tight (:meth:`OccupancyRaster.from_walls`): walls grown by half
    of a 0.5 m cell leave a 1 m door one free cell or none, and a door vertex off its middle in a wall cell.
    """
    cell = floor_cell_size_m(world)
    return FloorGeodesics(world, cell_size_m=cell, body_radius_m=body_radius_m, tight=cell > FLOOR_CELL_M)


class LinkingStrategy(ABC):
    """A rule joining a point to the route graph.

    Attributes:
        option: the name of the rule in ``route.linking``.
        allows_direct_link: whether the planner may also join start straight to goal (``direct_link``).
    """

    option: ClassVar[str]
    allows_direct_link: ClassVar[bool] = True

    def __init__(self, graph: RouteGraph) -> None:
        self.graph = graph

    @classmethod
    @abstractmethod
    def create(cls, world: World, graph: RouteGraph, visibility: WallVisibility, k_link: int) -> LinkingStrategy:
        """The rule for routes over ``graph`` in ``world``, linking to at most ``k_link`` vertices."""

    @abstractmethod
    def links(self, xy: tuple[float, float], regions: Sequence[shapely.Geometry]) -> list[Link]:
        """The links of the point ``xy`` [m] that cross none of the blocked ``regions``, best first."""

    def region(self, stretch_xy: Stretch, width_m: float) -> shapely.Geometry:
        """The floor a block of the stretch ``stretch_xy`` closes: the strip ``width_m`` wide along it."""
        return shapely.LineString(stretch_xy).buffer(0.5 * width_m)

    def _by_distance(self, xy: tuple[float, float]) -> tuple[list[str], np.ndarray, np.ndarray, list[int]]:
        """Vertex names, (n, 2) positions [m], (n,) straight distances from ``xy`` [m], indices nearest first."""
        names = list(self.graph.names)
        pts = self.graph.positions_xy()
        dist = np.hypot(pts[:, 0] - xy[0], pts[:, 1] - xy[1])
        order = [int(i) for i in np.argsort(dist, kind="stable")]
        return names, pts, dist, order


def _first_clear(xy: tuple[float, float], pts: np.ndarray, order: list[int],
                 regions: Sequence[shapely.Geometry]) -> int | None:
    """The first index of ``order`` whose straight link from ``xy`` crosses no region; None: none."""
    for i in order:
        if not crosses(xy, (pts[i, 0], pts[i, 1]), regions):
            return i
    return None


class NearestVertexLinking(LinkingStrategy):
    """The paper's rule: the single nearest vertex whose straight link crosses no block, walls ignored."""

    option = "nearest"
    allows_direct_link = False

    @classmethod
    def create(cls, world: World, graph: RouteGraph, visibility: WallVisibility, k_link: int
               ) -> NearestVertexLinking:
        return cls(graph)

    def links(self, xy: tuple[float, float], regions: Sequence[shapely.Geometry]) -> list[Link]:
        names, pts, dist, order = self._by_distance(xy)
        i = _first_clear(xy, pts, order, regions)
        return [] if i is None else [Link(names[i], float(dist[i]))]


class LineOfSightLinking(LinkingStrategy):
    """The ``k_link`` nearest vertices in line of sight (walls only) whose links cross no block.

    The nearest vertex regardless of walls is the fallback only when no vertex at all is in sight: when some
    are, but every link to them is blocked, the point has no links (a link through a wall would let the route
    forget the blocks). With a body check (``passes``), a vertex counts as in sight only where the body also
    gets there (a slot in a wall may be in sight but narrower than the body).

    Args:
        graph: the route graph.
        visibility: line of sight on the floor plan.
        k_link: how many vertices to link to at most.
        passes: ``passes(a_xy, b_xy)``: whether the robot's body gets from one point to the other (None: no
            body check).
    """

    option = "los"

    def __init__(self, graph: RouteGraph, visibility: WallVisibility, k_link: int,
                 passes: BodyPasses | None = None) -> None:
        super().__init__(graph)
        self.visibility = visibility
        self.k_link = k_link
        self.passes = passes

    @classmethod
    def create(cls, world: World, graph: RouteGraph, visibility: WallVisibility, k_link: int
               ) -> LineOfSightLinking:
        return cls(graph, visibility, k_link)

    def links(self, xy: tuple[float, float], regions: Sequence[shapely.Geometry]) -> list[Link]:
        names, pts, dist, order = self._by_distance(xy)
        nearest = _first_clear(xy, pts, order, regions)
        if nearest is None:
            return []
        visible: list[Link] = []
        any_visible = False
        for i in order:
            if not self.visibility.visible(xy, pts[i]):
                continue
            if self.passes is not None and not self.passes(xy, (float(pts[i, 0]), float(pts[i, 1]))):
                continue
            any_visible = True
            if not crosses(xy, (pts[i, 0], pts[i, 1]), regions):
                visible.append(Link(names[i], float(dist[i])))
                if len(visible) >= self.k_link:
                    break
        return visible if any_visible else [Link(names[nearest], float(dist[nearest]))]


class FloorPathLinking(LinkingStrategy):
    """The ``k_link`` nearest vertices along the free floor, with the floor paths' lengths and corners.

    The floor paths avoid the blocked regions, each a stretch closed across its whole passage
    (:meth:`FloorGeodesics.gate`). When the floor reaches no vertex (a closed room, or one closed by blocks),
    the :class:`LineOfSightLinking` rule applies.

    Args:
        world: the world (its walls and size), for the floor raster (built on first use).
        graph: the route graph.
        visibility: line of sight on the floor plan (for the fallback).
        k_link: how many vertices to link to at most.
    """

    option = "geodesic"

    def __init__(self, world: World, graph: RouteGraph, visibility: WallVisibility, k_link: int,
                 body_radius_m: float = 0.0) -> None:
        super().__init__(graph)
        self.world = world
        self.k_link = k_link
        self.body_radius_m = body_radius_m
        self.fallback = LineOfSightLinking(graph, visibility, k_link)
        self._geodesics: FloorGeodesics | None = None

    @classmethod
    def create(cls, world: World, graph: RouteGraph, visibility: WallVisibility, k_link: int) -> FloorPathLinking:
        return cls(world, graph, visibility, k_link)

    @property
    def geodesics(self) -> FloorGeodesics:
        """Paths along the free floor where the body passes (built on first use)."""
        if self._geodesics is None:
            self._geodesics = floor_geodesics(self.world, self.body_radius_m)
        return self._geodesics

    def links(self, xy: tuple[float, float], regions: Sequence[shapely.Geometry]) -> list[Link]:
        found = self.geodesics.paths(xy, self.graph.positions_xy(), self.k_link, regions)
        if found:
            names = self.graph.names
            return [Link(names[i], p.length_m, p.via_xy) for i, p in found]
        log.info("no vertex reachable along the floor from (%.2f, %.2f): line-of-sight linking", *xy)
        return self.fallback.links(xy, regions)

    def region(self, stretch_xy: Stretch, width_m: float) -> shapely.Geometry:
        """The stretch closed across its whole passage, so floor paths cannot slip past it sideways."""
        return self.geodesics.gate(stretch_xy, width_m)


#: The linking rules by option name.
LINKING_RULES: dict[str, type[LinkingStrategy]] = {
    cls.option: cls for cls in (FloorPathLinking, LineOfSightLinking, NearestVertexLinking)
}


def linking_strategy(option: str, world: World, graph: RouteGraph, visibility: WallVisibility,
                     k_link: int, body_radius_m: float = 0.0, passes: BodyPasses | None = None) -> LinkingStrategy:
    """The linking rule named ``option`` (``route.linking``) for routes over ``graph`` in ``world``.

    Floor paths (``geodesic``) keep to floor where a body of ``body_radius_m`` passes; line-of-sight links (the
    ``los`` rule and the floor paths' fallback) keep to vertices the body reaches by ``passes`` (see
    :class:`LineOfSightLinking`).

    Raises:
        OptionsError: no rule has that name.
    """
    try:
        rule = LINKING_RULES[option]
    except KeyError:
        raise OptionsError(f"route linking must be one of {', '.join(map(repr, LINKING_RULES))}, "
                           f"got {option!r}") from None
    strategy = rule.create(world, graph, visibility, k_link)
    if isinstance(strategy, FloorPathLinking):
        strategy.body_radius_m = body_radius_m
        strategy.fallback.passes = passes
    elif isinstance(strategy, LineOfSightLinking):
        strategy.passes = passes
    return strategy
