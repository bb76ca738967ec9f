"""The top tier: routes over the floor-plan graph, start/goal linking, blocked edges and their expiry.

The paper (section 3.1) links start and goal to their nearest graph vertex and searches the graph; its only
errors with sparse graphs came from that linking. Here each is linked by default (``linking="geodesic"``) to
its ``k_link`` nearest vertices along the free floor of the floor plan (walls only,
:mod:`bipedsim.planning.route.floor_geodesic`): a link's cost is the length of that path and its corner waypoints
(named ``start.1``, ``start.2``, ... and ``goal.1``, ...) become route vertices, so subgoals lead through the
doors of a room that sees no vertex. ``linking="los"`` links to the ``k_link`` nearest vertices in line of
sight with straight-line costs and falls back to the nearest vertex, through walls, when none is visible;
``linking="nearest"`` keeps the paper's rule.

When the lower tiers cannot get along an edge, the caller blocks it (:meth:`RoutePlanner.block_edge`) and
plans again from where the robot stands. A block may expire after ``expiry_s`` (the paper cannot tell a
temporary blockage from a permanent one); a later route that uses an expired edge again is recorded as a
retry. When no route remains, :meth:`RoutePlanner.plan` returns a :class:`NoRoute` listing the blocked edges.
"""

from __future__ import annotations

import logging
import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from functools import cached_property
from typing import TYPE_CHECKING, Literal

import networkx as nx
import numpy as np
import shapely

from bipedsim.errors import OptionsError
from bipedsim.planning.route.floor_geodesic import FloorGeodesics
from bipedsim.planning.route.visibility import WallVisibility
from bipedsim.world import GraphSpec, World

if TYPE_CHECKING:
    from bipedsim.planning.route.graph_auto import AutoGraphConfig

log = logging.getLogger(__name__)

LinkingMethod = Literal["geodesic", "los", "nearest"]

#: Names of the pseudo-vertices a route starts and ends at. Graph vertices may not use them.
START = "start"
GOAL = "goal"
PSEUDO_VERTICES = (START, GOAL)
#: Upper bound on the cells of the floor raster geodesic links are searched on.
MAX_LINK_CELLS = 1_000_000


def link_owner(name: str) -> str | None:
    """``start``/``goal`` for a pseudo-vertex or one of its link waypoints (``start.2``), else None."""
    head, _, tail = name.partition(".")
    if head in PSEUDO_VERTICES and (not tail or tail.isdigit()):
        return head
    return None


@dataclass(frozen=True)
class RouteConfig:
    """Settings of the route planner.

    Attributes:
        linking: ``geodesic`` (the k nearest vertices along the free floor, through doors), ``los`` (k nearest
            vertices in line of sight, fall back to the nearest) or ``nearest`` (the paper: the single nearest
            vertex, walls ignored).
        k_link: how many vertices start and goal are each linked to (``geodesic`` and ``los``).
        expiry_s: a blocked edge may be used again this long after it was blocked [s]; None: never.
        direct_link: with ``geodesic`` or ``los``, also link start straight to goal when they see each other.
        block_stretch_m: a block made with the robot's position also blocks the stretch of floor ahead of it
            along the edge, this long [m]: later start/goal links and graph edges across it are not used.
        block_width_m: full width of that blocked stretch [m].
    """

    linking: LinkingMethod = "geodesic"
    k_link: int = 3
    expiry_s: float | None = None
    direct_link: bool = True
    block_stretch_m: float = 3.0
    block_width_m: float = 0.8

    def __post_init__(self) -> None:
        if self.linking not in ("geodesic", "los", "nearest"):
            raise OptionsError(f"route linking must be 'geodesic', 'los' or 'nearest', got {self.linking!r}")
        if self.k_link < 1:
            raise OptionsError(f"route k_link must be at least 1, got {self.k_link}")
        if self.expiry_s is not None and not (self.expiry_s > 0 and math.isfinite(self.expiry_s)):
            raise OptionsError(f"route expiry_s must be a positive number of seconds or None, got {self.expiry_s}")
        if not (self.block_stretch_m > 0 and self.block_width_m > 0):
            raise OptionsError("route block_stretch_m and block_width_m must be > 0")


def edge_key(u: str, v: str) -> tuple[str, str]:
    """The order-independent key of an undirected edge."""
    return (u, v) if u <= v else (v, u)


@dataclass(frozen=True)
class BlockedEdge:
    """An edge the lower tiers could not get along.

    Attributes:
        u: one end (a graph vertex or a pseudo-vertex ``start``/``goal``).
        v: the other end.
        blocked_at_s: simulated time it was blocked [s].
        reason: why, in words (e.g. ``no progress``).
        expires_at_s: from this time on it may be used again [s]; None: never.
        stretch_xy: ((x0, y0), (x1, y1)): the blocked stretch of floor ahead of the robot along the edge when
            the block was made with its position [m]; None otherwise.
    """

    u: str
    v: str
    blocked_at_s: float
    reason: str = ""
    expires_at_s: float | None = None
    stretch_xy: tuple[tuple[float, float], tuple[float, float]] | None = None

    def active(self, now_s: float) -> bool:
        """True while the block holds at simulated time ``now_s``."""
        return self.expires_at_s is None or now_s < self.expires_at_s

    @property
    def key(self) -> tuple[str, str]:
        return edge_key(self.u, self.v)


@dataclass(frozen=True)
class EdgeRetry:
    """A route used an edge again after its block expired.

    Attributes:
        u, v: the edge.
        blocked_at_s: when it had been blocked [s].
        expired_at_s: when the block expired [s].
        retried_at_s: simulated time of the plan that used it again [s].
        reason: why it had been blocked.
    """

    u: str
    v: str
    blocked_at_s: float
    expired_at_s: float
    retried_at_s: float
    reason: str = ""


class RouteGraph:
    """The floor-plan graph: a networkx graph whose vertices carry ``xy`` and edges ``length_m``.

    Args:
        graph: vertices named by strings with attribute ``xy`` ((x, y) [m]); edges with ``length_m``.
        generated: True when the graph was generated from the walls (``graph: auto``).
    """

    def __init__(self, graph: nx.Graph, generated: bool = False) -> None:
        for name in graph.nodes:
            if link_owner(str(name)) is not None:
                raise OptionsError(f"a graph vertex may not be named {name!r} (reserved for routes)")
        self.graph = graph
        self.generated = generated

    @classmethod
    def from_spec(cls, spec: GraphSpec, generated: bool = False) -> RouteGraph:
        """An explicit graph from the world file, with Euclidean edge lengths."""
        g = nx.Graph()
        for name, xy in spec.vertices.items():
            g.add_node(name, xy=(float(xy[0]), float(xy[1])))
        for u, v in spec.edges:
            g.add_edge(u, v, length_m=math.dist(spec.vertices[u], spec.vertices[v]))
        return cls(g, generated)

    @classmethod
    def from_world(cls, world: World, auto_config: AutoGraphConfig | None = None) -> RouteGraph:
        """The world's graph; generated from its walls when the world says ``graph: auto``."""
        if world.graph.auto:
            from bipedsim.planning.route.graph_auto import AutoGraphConfig, graph_from_world

            auto = graph_from_world(world, auto_config or AutoGraphConfig())
            return cls.from_spec(auto.to_spec(), generated=True)
        return cls.from_spec(world.graph)

    @property
    def names(self) -> tuple[str, ...]:
        """Vertex names in insertion order."""
        return tuple(self.graph.nodes)

    def position(self, name: str) -> tuple[float, float]:
        """(x, y) of a vertex [m]."""
        xy: tuple[float, float] = self.graph.nodes[name]["xy"]
        return xy

    def positions_xy(self) -> np.ndarray:
        """(n, 2) float64 vertex positions [m], in the order of :attr:`names`."""
        if self.graph.number_of_nodes() == 0:
            return np.zeros((0, 2))
        return np.array([self.graph.nodes[n]["xy"] for n in self.graph.nodes], dtype=float)

    def edges(self) -> list[tuple[str, str]]:
        return [(str(u), str(v)) for u, v in self.graph.edges]

    def has_edge(self, u: str, v: str) -> bool:
        return bool(self.graph.has_edge(u, v))


@dataclass(frozen=True)
class RouteProjection:
    """Where a position projects onto a route polyline.

    Attributes:
        s_m: arc length from the route start to the projected point [m].
        segment: index of the route segment (``vertices[segment] -> vertices[segment + 1]``).
        point_xy: (2,) float64 projected point [m].
        lateral_m: distance from the position to the projected point [m].
    """

    s_m: float
    segment: int
    point_xy: np.ndarray
    lateral_m: float


@dataclass(frozen=True, eq=False)
class Route:
    """A route from the robot to the goal.

    Attributes:
        vertices: vertex names, from ``start`` to ``goal`` (the pseudo-vertices included).
        waypoints_xy: (n, 2) float64 positions of ``vertices`` [m].
        length_m: length of the polyline [m].
        planned_at_s: simulated time of planning [s].
    """

    vertices: tuple[str, ...]
    waypoints_xy: np.ndarray
    length_m: float
    planned_at_s: float = 0.0

    @cached_property
    def cumulative_m(self) -> np.ndarray:
        """(n,) float64 arc length from the start to each waypoint [m]."""
        seg = np.linalg.norm(np.diff(self.waypoints_xy, axis=0), axis=1)
        return np.concatenate([[0.0], np.cumsum(seg)])

    @property
    def edges(self) -> tuple[tuple[str, str], ...]:
        """Consecutive vertex pairs, pseudo-vertex edges included."""
        return tuple(zip(self.vertices[:-1], self.vertices[1:], strict=True))

    @property
    def goal_xy(self) -> np.ndarray:
        return self.waypoints_xy[-1]

    def project(self, xy: Sequence[float] | np.ndarray, s_min_m: float = 0.0,
                s_max_m: float = math.inf) -> RouteProjection:
        """The nearest point of the polyline to ``xy`` among arc lengths in ``[s_min_m, s_max_m]``.

        Ties go to the earlier segment.
        """
        p = np.asarray(xy, dtype=float)[:2]
        pts = self.waypoints_xy
        cum = self.cumulative_m
        if len(pts) == 1:
            return RouteProjection(0.0, 0, pts[0].copy(), float(np.linalg.norm(p - pts[0])))
        a, b = pts[:-1], pts[1:]
        d = b - a
        seg_len = cum[1:] - cum[:-1]
        l2 = np.einsum("ij,ij->i", d, d)
        with np.errstate(invalid="ignore", divide="ignore"):
            t = np.where(l2 > 0, np.einsum("ij,ij->i", p - a, d) / np.where(l2 > 0, l2, 1.0), 0.0)
        s = np.clip(cum[:-1] + np.clip(t, 0.0, 1.0) * seg_len, max(0.0, s_min_m), min(self.length_m, s_max_m))
        ok = (cum[1:] >= s_min_m) & (cum[:-1] <= s_max_m)
        if not ok.any():
            ok[:] = True
        s = np.clip(s, cum[:-1], cum[1:])
        frac = np.where(seg_len > 0, (s - cum[:-1]) / np.where(seg_len > 0, seg_len, 1.0), 0.0)
        proj = a + frac[:, None] * d
        dist = np.linalg.norm(proj - p, axis=1)
        dist[~ok] = np.inf
        i = int(np.argmin(dist))
        return RouteProjection(float(s[i]), i, proj[i].copy(), float(dist[i]))

    def point_at(self, s_m: float) -> np.ndarray:
        """(2,) float64 point at arc length ``s_m`` (clamped to the route) [m]."""
        cum = self.cumulative_m
        s = min(max(s_m, 0.0), float(cum[-1]))
        x = np.interp(s, cum, self.waypoints_xy[:, 0])
        y = np.interp(s, cum, self.waypoints_xy[:, 1])
        return np.array([x, y])

    def segment_at(self, s_m: float) -> int:
        """Index of the segment containing arc length ``s_m`` (the later one at a shared vertex)."""
        n_seg = len(self.vertices) - 1
        if n_seg <= 0:
            return 0
        i = int(np.searchsorted(self.cumulative_m, s_m, side="right")) - 1
        return min(max(i, 0), n_seg - 1)

    def cost_to_go_m(self, xy: Sequence[float] | np.ndarray) -> float:
        """Distance from ``xy`` to the goal along the route [m].

        The position is projected onto the nearest point of the polyline; the result is the distance to
        that point plus the route length remaining from it (so at the start it is :attr:`length_m`).
        """
        pr = self.project(xy)
        return pr.lateral_m + (self.length_m - pr.s_m)

    def edge_at(self, xy: Sequence[float] | np.ndarray) -> tuple[str, str]:
        """The route edge the robot at ``xy`` is on or heading along (pseudo-vertex edges included).

        A position that projects onto a vertex is heading along the edge leaving it.
        """
        pr = self.project(xy)
        i = pr.segment
        if i + 1 < len(self.vertices) - 1 and pr.s_m >= self.cumulative_m[i + 1] - 1e-9:
            i += 1
        return (self.vertices[i], self.vertices[i + 1])


@dataclass(frozen=True)
class NoRoute:
    """The outcome ``no_route``: no route joins start and goal avoiding the blocked edges.

    Attributes:
        blocked_edges: the edges blocked at planning time.
        reason: why, in words.
        start_xy: where the plan started [m].
        goal_xy: the goal [m].
    """

    blocked_edges: tuple[BlockedEdge, ...]
    reason: str
    start_xy: tuple[float, float] = (0.0, 0.0)
    goal_xy: tuple[float, float] = (0.0, 0.0)

    failure: str = field(default="no_route", init=False)


class RoutePlanner:
    """Plans routes over the floor-plan graph and keeps the blocked edges (the route state).

    Args:
        world: the world (its walls for line of sight, its graph unless ``graph`` is given).
        config: planner settings.
        graph: a graph to use instead of the world's.
    """

    def __init__(self, world: World, config: RouteConfig | None = None, graph: RouteGraph | None = None) -> None:
        self.world = world
        self.config = config or RouteConfig()
        self.graph = graph if graph is not None else RouteGraph.from_world(world)
        self.visibility = WallVisibility.from_world(world)
        self._blocks: dict[tuple[str | float, ...], BlockedEdge] = {}
        self._history: list[BlockedEdge] = []
        self._retries: list[EdgeRetry] = []
        self._last_start_xy: tuple[float, float] | None = None
        self._last_goal_xy: tuple[float, float] | None = None
        self._link_xy: dict[str, tuple[float, float]] = {}
        self._geodesics: FloorGeodesics | None = None

    @property
    def geodesics(self) -> FloorGeodesics:
        """Paths along the free floor (built on first use)."""
        if self._geodesics is None:
            # 0.1 m cells, coarser on big floors so that one Dijkstra stays near a million cells
            sx, sy = self.world.size_xy
            cell_m = max(0.1, math.sqrt(sx * sy / MAX_LINK_CELLS))
            self._geodesics = FloorGeodesics(self.world, cell_size_m=cell_m)
        return self._geodesics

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
        last plan (``start.1``). Blocking again refreshes the block.

        Raises:
            ValueError: the edge is neither a graph edge nor an edge to a pseudo-vertex, or a pseudo-vertex
                edge is blocked before any plan.
        """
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
        stretch = None
        if here is not None and head is not None and math.dist(here, head) > 1e-9:
            d = math.dist(here, head)
            hx, hy = (head[0] - here[0]) / d, (head[1] - here[1]) / d
            a = min(self.config.block_width_m, 0.5 * d)  # the region stays clear of the robot itself
            b = min(self.config.block_stretch_m, d)
            if b > a:
                stretch = ((here[0] + a * hx, here[1] + a * hy), (here[0] + b * hx, here[1] + b * hy))
        if pseudo and stretch is None:
            raise ValueError(f"cannot block ({u}, {v}): the robot is already at {v!r}")
        expires = None if self.config.expiry_s is None else now_s + self.config.expiry_s
        block = BlockedEdge(u, v, float(now_s), reason, expires, stretch)
        self._blocks[(*block.key, *_stretch_key(stretch))] = block
        self._history.append(block)
        log.info("blocked edge (%s, %s) at %.1f s%s", u, v, now_s, f": {reason}" if reason else "")

    def blocked_edges(self, now_s: float) -> list[BlockedEdge]:
        """The blocks that hold at ``now_s``, in the order they were made."""
        return [b for b in self._blocks.values() if b.active(now_s)]

    @property
    def block_history(self) -> tuple[BlockedEdge, ...]:
        """Every block ever made, in order (re-blocks included)."""
        return tuple(self._history)

    @property
    def retries(self) -> tuple[EdgeRetry, ...]:
        """Every time a route used an edge again after its block expired, in order."""
        return tuple(self._retries)

    def _region(self, block: BlockedEdge) -> shapely.Geometry | None:
        """The floor a block closes: its stretch, and with ``geodesic`` linking the passage across it."""
        if block.stretch_xy is None:
            return None
        if self.config.linking == "geodesic":
            return self.geodesics.gate(block.stretch_xy, self.config.block_width_m)
        return shapely.LineString(block.stretch_xy).buffer(0.5 * self.config.block_width_m)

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
            for name, dist, via in self._links(end_xy, regions):
                h.add_edge(end, name, length_m=dist, via_xy=via, via_from=end)
        if (self.config.linking != "nearest" and self.config.direct_link and self.visibility.visible(s_xy, g_xy)
                and not _crosses(s_xy, g_xy, regions)):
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
        self._record_retries(names, pts, now_s)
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

    def _links(self, xy: tuple[float, float], regions: list[shapely.Geometry]
               ) -> list[tuple[str, float, np.ndarray | None]]:
        """The vertices ``xy`` is linked to, with link lengths [m] and corner waypoints ((m, 2) [m] or None).

        ``geodesic``: the ``k_link`` nearest vertices along the free floor avoiding the blocked regions (each
        a stretch closed across its whole passage, :meth:`FloorGeodesics.gate`), with
        the floor paths' lengths and corners (waypoints from ``xy`` towards the vertex). When the floor reaches
        no vertex (a closed room, or one closed by blocks), the ``los`` rule below applies.

        ``los``: the ``k_link`` nearest vertices in line of sight whose link crosses no blocked stretch. The
        nearest vertex regardless of walls is the fallback only when no vertex at all is in sight: when some
        are, but every link to them is blocked, the point has no links (a link through a wall would let the
        route forget the blocks).
        """
        names = list(self.graph.names)
        pts = self.graph.positions_xy()
        if self.config.linking == "geodesic":
            found = self.geodesics.paths(xy, pts, self.config.k_link, regions)
            if found:
                return [(names[i], p.length_m, p.via_xy) for i, p in found]
            log.info("no vertex reachable along the floor from (%.2f, %.2f): line-of-sight linking", *xy)
        dist = np.hypot(pts[:, 0] - xy[0], pts[:, 1] - xy[1])
        order = [int(i) for i in np.argsort(dist, kind="stable")]
        clear = [i for i in order if not _crosses(xy, (pts[i, 0], pts[i, 1]), regions)]
        clear_set = set(clear)
        if not clear:
            return []
        nearest: list[tuple[str, float, np.ndarray | None]] = [(names[clear[0]], float(dist[clear[0]]), None)]
        if self.config.linking == "nearest":
            return nearest
        visible: list[tuple[str, float, np.ndarray | None]] = []
        any_visible = False
        for i in order:
            if not self.visibility.visible(xy, pts[i]):
                continue
            any_visible = True
            if i in clear_set:
                visible.append((names[i], float(dist[i]), None))
                if len(visible) >= self.config.k_link:
                    break
        return visible if any_visible else nearest

    def _record_retries(self, names: tuple[str, ...], pts: np.ndarray, now_s: float) -> None:
        polyline = shapely.LineString(pts) if len(pts) >= 2 else None
        used = {edge_key(a, b) for a, b in zip(names[:-1], names[1:], strict=True)}
        for key, block in list(self._blocks.items()):
            if block.active(now_s):
                continue
            region = self._region(block)
            again = block.key in used if region is None else (
                polyline is not None and bool(polyline.intersects(region)))
            if not again:
                continue
            assert block.expires_at_s is not None
            self._retries.append(EdgeRetry(block.u, block.v, block.blocked_at_s, block.expires_at_s,
                                           float(now_s), block.reason))
            del self._blocks[key]
            log.info("retrying edge (%s, %s), blocked at %.1f s", block.u, block.v, block.blocked_at_s)


def _stretch_key(stretch: tuple[tuple[float, float], tuple[float, float]] | None) -> tuple[float, ...]:
    if stretch is None:
        return ()
    return tuple(round(c, 3) for p in stretch for c in p)


def _crosses(a: tuple[float, float], b: tuple[float, float], regions: list[shapely.Geometry]) -> bool:
    if not regions:
        return False
    line = shapely.LineString([a, b]) if a != b else shapely.Point(a)
    return any(bool(line.intersects(r)) for r in regions)
