"""The route planner: shortest routes over the floor-plan graph, start and goal linked in, blocked edges avoided.

Start and goal are joined to the graph by the linking rule ``config.linking``
(:mod:`bipedsim.planning.route.linking`); link waypoints along the floor (``start.1``, ... ``goal.1``, ...)
become route vertices, so subgoals lead through the doors of a room that sees no vertex.

When the lower tiers cannot get along an edge, the caller blocks it (:meth:`RoutePlanner.block_edge`) and
plans again from where the robot stands. A block may expire after ``expiry_s`` (the paper cannot tell a
temporary blockage from a permanent one); a later route that uses an expired edge again is recorded as a
retry (:mod:`bipedsim.planning.route.blocks`). When no route remains, :meth:`RoutePlanner.plan` returns a
:class:`NoRoute` listing the blocked edges.
"""

from __future__ import annotations

import logging
import math
from collections.abc import Sequence

import networkx as nx
import numpy as np
import shapely

from bipedsim.planning.route.blocks import BlockedEdge, EdgeBlocks, EdgeRetry, Stretch, crosses, stretch_ahead
from bipedsim.planning.route.clearance import EndpointProblem, FloorClearance
from bipedsim.planning.route.config import RouteConfig
from bipedsim.planning.route.floor_geodesic import FloorGeodesics
from bipedsim.planning.route.graph import GOAL, PSEUDO_VERTICES, START, RouteGraph, edge_key, link_owner
from bipedsim.planning.route.linking import (
    FloorPathLinking,
    LinkingStrategy,
    floor_cell_size_m,
    floor_geodesics,
    linking_strategy,
)
from bipedsim.planning.route.route import NoRoute, Route
from bipedsim.planning.route.visibility import WallVisibility
from bipedsim.world import World

log = logging.getLogger(__name__)


class RoutePlanner:
    """Plans routes over the floor-plan graph and keeps the blocked edges (the route state).

    Args:
        world: the world (its walls for line of sight, its graph unless ``graph`` is given).
        config: planner settings.
        graph: a graph to use instead of the world's.
        body_radius_m: the robot's body clearance (the cost-to-go's inflation) [m]: floor-path links keep to
            floor the body passes, graph edges whose passage is narrower than the body are left out
            (:attr:`narrow_edges`), and :meth:`endpoint_problem` tells a start or goal the body cannot reach.
            0: any free floor connects (the walls-only plan).

    Attributes:
        narrow_edges: the graph's edges left out because their passage is narrower than the body, as
            ``(u, v, width_m)`` with the passage's narrowest width at the raster's resolution.
    """

    def __init__(self, world: World, config: RouteConfig | None = None, graph: RouteGraph | None = None,
                 body_radius_m: float = 0.0) -> None:
        self.world = world
        self.config = config or RouteConfig()
        self.body_radius_m = float(body_radius_m)
        graph = graph if graph is not None else RouteGraph.from_world(world)
        self.narrow_edges: tuple[tuple[str, str, float], ...] = ()
        self._clearance: FloorClearance | None = None
        if self.body_radius_m > 0:
            graph, self.narrow_edges = self._without_narrow_edges(graph)
        self.graph = graph
        self.visibility = WallVisibility.from_world(world)
        #: sight that keeps the body's clearance: walls grown by the body radius
        self.clear_visibility = WallVisibility.from_world(world, self.body_radius_m)
        self.linking: LinkingStrategy = linking_strategy(
            self.config.linking, world, self.graph, self.visibility, self.config.k_link, self.body_radius_m,
            self._body_passes if self.body_radius_m > 0 else None)
        self.blocks = EdgeBlocks(self.config.expiry_s)
        self._last_start_xy: tuple[float, float] | None = None
        self._last_goal_xy: tuple[float, float] | None = None
        self._link_xy: dict[str, tuple[float, float]] = {}
        self._geodesics: FloorGeodesics | None = None

    @property
    def geodesics(self) -> FloorGeodesics:
        """Paths along the free floor (built on first use; those of the linking rule when it has them)."""
        if isinstance(self.linking, FloorPathLinking):
            return self.linking.geodesics
        if self._geodesics is None:
            self._geodesics = floor_geodesics(self.world, self.body_radius_m)
        return self._geodesics

    @property
    def clearance(self) -> FloorClearance:
        """The body clearance of the floor plan (built on first use, on the floor raster's cells)."""
        if self._clearance is None:
            self._clearance = FloorClearance(self.world, floor_cell_size_m(self.world))
        return self._clearance

    def _body_passes(self, a_xy: tuple[float, float], b_xy: tuple[float, float]) -> bool:
        return self.clearance.passes(a_xy, b_xy, self.body_radius_m)

    def _without_narrow_edges(self, graph: RouteGraph) -> tuple[RouteGraph, tuple[tuple[str, str, float], ...]]:
        narrow = []
        for u, v in graph.edges():
            a, b = graph.position(u), graph.position(v)
            if not self.clearance.passes(a, b, self.body_radius_m):
                narrow.append((u, v, self.clearance.passage_width_m(a, b)))
        if not narrow:
            return graph, ()
        kept = graph.graph.copy()
        kept.remove_edges_from([(u, v) for u, v, _ in narrow])
        for u, v, w in narrow:
            log.info("route graph: edge (%s, %s) left out: its passage is %.2f m wide, the body %.2f m", u, v, w,
                     2 * self.body_radius_m)
        return RouteGraph(kept, generated=graph.generated), tuple(narrow)

    def endpoint_problem(self, start_xy: Sequence[float], goal_xy: Sequence[float],
                         tall_m: float = 0.0) -> EndpointProblem | None:
        """Why the body cannot get from ``start_xy`` to ``goal_xy`` (:mod:`.clearance`); None when it may.

        Args:
            start_xy, goal_xy: the run's start and goal [m].
            tall_m: an obstacle whose top is above this [m] and whose footprint holds start or goal holds it.
        """
        return self.clearance.endpoint_problem(start_xy, goal_xy, self.body_radius_m, tall_m)

    # ----- blocked edges -------------------------------------------------------------------------------

    def _position(self, name: str) -> tuple[float, float] | None:
        if name == START:
            return self._last_start_xy
        if name == GOAL:
            return self._last_goal_xy
        if name in self._link_xy:
            return self._link_xy[name]
        return self.graph.position(name) if name in self.graph.graph else None

    def block_edge(self, u: str, v: str, now_s: float, reason: str = "",
                   at_xy: Sequence[float] | np.ndarray | None = None) -> None:
        """Mark the edge ``u -> v`` blocked from ``now_s`` on, until ``config.expiry_s`` later (None: never).

        With ``at_xy`` (where the robot stands, heading from ``u`` towards ``v``) the stretch of floor ahead
        of it along the edge (``config.block_stretch_m``) is blocked too: later start/goal links and graph
        edges across it are not used. An edge to a pseudo-vertex (``start``/``goal``) is blocked only that
        way; without ``at_xy`` it is taken from the last plan's start. So is an edge to a link waypoint of the
        last plan (``start.1``). Blocking again refreshes the block. :meth:`can_block` tells beforehand
        whether such a stretch fits.

        Raises:
            ValueError: the edge is neither a graph edge nor an edge to a pseudo-vertex, a pseudo-vertex
                edge is blocked before any plan, or no stretch of floor fits between the robot and ``v``.
        """
        pseudo, stretch, ahead_m = self._block_stretch(u, v, at_xy)
        if pseudo and stretch is None:
            raise ValueError(f"cannot block ({u}, {v}): an edge to a pseudo-vertex is blocked by the floor ahead "
                             f"of the robot, and none fits in the {ahead_m:.2f} m to {v!r} (route.block_stretch_m "
                             f"{self.config.block_stretch_m:g}, block_width_m {self.config.block_width_m:g})")
        self.blocks.add(u, v, now_s, reason, stretch)
        log.info("blocked edge (%s, %s) at %.1f s%s", u, v, now_s, f": {reason}" if reason else "")

    def can_block(self, u: str, v: str, at_xy: Sequence[float] | np.ndarray | None = None) -> bool:
        """Whether :meth:`block_edge` with these arguments blocks something: a graph edge always; an edge to a
        pseudo-vertex or link waypoint only when a stretch of floor fits between the robot and ``v`` (not when
        the robot already stands at ``v``, nor when ``config.block_stretch_m`` is shorter than the gap the
        stretch leaves in front of the robot).

        Raises:
            ValueError: as :meth:`block_edge`, for an edge that is not one or a pseudo-vertex edge before any plan.
        """
        pseudo, stretch, _ = self._block_stretch(u, v, at_xy)
        return not pseudo or stretch is not None

    def _block_stretch(self, u: str, v: str, at_xy: Sequence[float] | np.ndarray | None
                       ) -> tuple[bool, Stretch | None, float]:
        """Whether ``(u, v)`` is a pseudo-vertex edge, the stretch its block closes (None: none), and how far
        ``v`` lies ahead of the robot [m] (NaN when unknown); raises as :meth:`block_edge`."""
        pseudo = link_owner(u) is not None or link_owner(v) is not None
        for name in (u, v):
            if name in self._link_xy:
                continue
            if name not in PSEUDO_VERTICES and name not in self.graph.graph:
                raise ValueError(f"cannot block ({u}, {v}): {name!r} is not a graph vertex")
        if not pseudo and not self.graph.has_edge(u, v):
            raise ValueError(f"cannot block ({u}, {v}): not an edge of the route graph")
        head = self._position(v)
        here = self._position(u) if pseudo else None
        if at_xy is not None:
            here = (float(at_xy[0]), float(at_xy[1]))
        if pseudo and (here is None or head is None):
            raise ValueError(f"cannot block ({u}, {v}) before any route was planned")
        if here is None or head is None:
            return pseudo, None, math.nan
        stretch = stretch_ahead(here, head, self.config.block_width_m, self.config.block_stretch_m)
        return pseudo, stretch, math.dist(here, head)

    def blocked_edges(self, now_s: float) -> list[BlockedEdge]:
        """The blocks that hold at ``now_s``, in the order they were made."""
        return self.blocks.active(now_s)

    @property
    def block_history(self) -> tuple[BlockedEdge, ...]:
        """Every block ever made, in order (re-blocks included)."""
        return self.blocks.history

    @property
    def retries(self) -> tuple[EdgeRetry, ...]:
        """Every time a route used an edge again after its block expired, in order."""
        return self.blocks.retries

    def _region(self, block: BlockedEdge) -> shapely.Geometry | None:
        """The floor a block closes (see :meth:`LinkingStrategy.region`); None when it has no stretch."""
        if block.stretch_xy is None:
            return None
        return self.linking.region(block.stretch_xy, self.config.block_width_m)

    # ----- planning ------------------------------------------------------------------------------------

    def plan(self, start_xy: Sequence[float] | np.ndarray, goal_xy: Sequence[float] | np.ndarray,
             now_s: float = 0.0) -> Route | NoRoute:
        """The shortest route from ``start_xy`` to ``goal_xy`` avoiding what is blocked at ``now_s``.

        Returns:
            A :class:`Route` from the pseudo-vertex ``start`` to ``goal``, or :class:`NoRoute`.
        """
        s_xy = (float(start_xy[0]), float(start_xy[1]))
        g_xy = (float(goal_xy[0]), float(goal_xy[1]))
        self._last_start_xy, self._last_goal_xy = s_xy, g_xy
        active = self.blocked_edges(now_s)
        active_keys = {b.key for b in active if link_owner(b.u) is None and link_owner(b.v) is None}
        regions = [r for r in (self._region(b) for b in active) if r is not None]
        base = self.graph.graph
        if base.number_of_nodes() == 0:
            return NoRoute(tuple(active), "the route graph has no vertices", s_xy, g_xy)
        h = nx.Graph()
        h.add_nodes_from(base.nodes(data=True))
        kept = [(u, v, d) for u, v, d in base.edges(data=True) if edge_key(u, v) not in active_keys]
        if regions and kept:
            lines = shapely.linestrings([[base.nodes[u]["xy"], base.nodes[v]["xy"]] for u, v, _ in kept])
            hit = np.zeros(len(kept), dtype=bool)
            for region in regions:
                hit |= shapely.intersects(lines, region)
            kept = [e for e, bad in zip(kept, hit, strict=True) if not bad]
        h.add_edges_from(kept)
        h.add_node(START, xy=s_xy)
        h.add_node(GOAL, xy=g_xy)
        for end, end_xy in ((START, s_xy), (GOAL, g_xy)):
            for link in self.linking.links(end_xy, regions):
                h.add_edge(end, link.vertex, length_m=link.length_m, via_xy=link.via_xy, via_from=end)
        if (self.linking.allows_direct_link and self.config.direct_link and self.visibility.visible(s_xy, g_xy)
                and not crosses(s_xy, g_xy, regions)
                and (self.body_radius_m <= 0 or self.clearance.passes(s_xy, g_xy, self.body_radius_m))):
            h.add_edge(START, GOAL, length_m=math.dist(s_xy, g_xy))

        def heuristic(a: str, b: str) -> float:
            return math.dist(h.nodes[a]["xy"], h.nodes[b]["xy"])

        try:
            path = nx.astar_path(h, START, GOAL, heuristic=heuristic, weight="length_m")
        except nx.NetworkXNoPath:
            reason = "every route to the goal uses a blocked edge" if active else \
                "start and goal lie in parts of the route graph that do not connect"
            log.info("no route from %s to %s at %.1f s: %s", s_xy, g_xy, now_s, reason)
            return NoRoute(tuple(active), reason, s_xy, g_xy)
        length = float(sum(h.edges[a, b]["length_m"] for a, b in zip(path[:-1], path[1:], strict=True)))
        names, pts = self._expand_links(h, [str(n) for n in path])
        self.blocks.record_retries(names, pts, now_s, self._region)
        log.debug("route %s (%.2f m)", " -> ".join(names), length)
        return Route(names, pts, length, float(now_s))

    def _expand_links(self, h: nx.Graph, path: list[str]) -> tuple[tuple[str, ...], np.ndarray]:
        """Route vertex names and (n, 2) positions [m], the corner waypoints of floor links inserted."""
        names: list[str] = [path[0]]
        pts: list[tuple[float, float]] = [h.nodes[path[0]]["xy"]]
        self._link_xy = {}
        for a, b in zip(path[:-1], path[1:], strict=True):
            data = h.edges[a, b]
            via = data.get("via_xy")
            if via is not None and len(via):
                owner = str(data["via_from"])
                labelled = [(f"{owner}.{k + 1}", (float(x), float(y))) for k, (x, y) in enumerate(via)]
                if a != owner:
                    labelled.reverse()
                for name, xy in labelled:
                    names.append(name)
                    pts.append(xy)
                    self._link_xy[name] = xy
            names.append(b)
            pts.append(h.nodes[b]["xy"])
        return tuple(names), np.array(pts, dtype=float)
