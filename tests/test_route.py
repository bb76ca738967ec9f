"""Route planning: linking, route choice, blocked edges and expiry, no_route, route geometry."""

from __future__ import annotations

import math

import networkx as nx
import numpy as np
import pytest
import shapely

from bipedsim.errors import OptionsError
from bipedsim.planning.route import (
    GOAL,
    LINKING_OPTIONS,
    LINKING_RULES,
    START,
    EdgeBlocks,
    FloorPathLinking,
    LineOfSightLinking,
    LinkingStrategy,
    NearestVertexLinking,
    NoRoute,
    Route,
    RouteConfig,
    RouteGraph,
    RoutePlanner,
    RoutePlannerInterface,
    WallVisibility,
    linking_strategy,
)
from bipedsim.world import GraphSpec, Pose2D, Wall, World, load_world


def _world(walls: list[tuple[tuple[float, float], tuple[float, float]]], size: tuple[float, float],
           vertices: dict[str, tuple[float, float]], edges: list[tuple[str, str]],
           start: tuple[float, float], goal: tuple[float, float]) -> World:
    sx, sy = size
    outer = [((0, 0), (sx, 0)), ((sx, 0), (sx, sy)), ((sx, sy), (0, sy)), ((0, sy), (0, 0))]
    ws = tuple(Wall((float(a[0]), float(a[1])), (float(b[0]), float(b[1])), 0.2, 2.5) for a, b in outer + walls)
    return World(name="test", size_xy=size, wall_height_m=2.5, wall_thickness_m=0.2, walls=ws, obstacles=(),
                 stairs=(), graph=GraphSpec(vertices=vertices, edges=tuple(edges)), start=Pose2D(start),
                 goal=Pose2D(goal))


def paper_failure_world() -> World:
    """A wall splits the floor up to x = 16; the start's nearest vertex lies behind the wall (wrong way)."""
    vertices = {"s_w": (3.0, 2.0), "s_m": (10.0, 2.0), "s_e": (18.0, 2.5),
                "n_w": (4.0, 5.8), "n_e": (18.0, 7.5)}
    edges = [("s_w", "s_m"), ("s_m", "s_e"), ("s_e", "n_e"), ("n_w", "n_e")]
    return _world([((0.0, 5.0), (16.0, 5.0))], (20.0, 10.0), vertices, edges, (3.0, 4.6), (12.0, 3.0))


def test_paper_nearest_vertex_linking_goes_the_wrong_way_and_los_fixes_it() -> None:
    world = paper_failure_world()
    start, goal = world.start.position_xy, world.goal.position_xy
    nearest = RoutePlanner(world, RouteConfig(linking="nearest")).plan(start, goal)
    assert isinstance(nearest, Route)
    assert nearest.vertices[1] == "n_w"  # the nearest vertex, behind the wall
    assert "s_e" in nearest.vertices and nearest.length_m > 30.0
    fixed = RoutePlanner(world, RouteConfig(linking="los", direct_link=False)).plan(start, goal)
    assert isinstance(fixed, Route)
    assert "n_w" not in fixed.vertices and "n_e" not in fixed.vertices
    assert fixed.length_m < 12.0
    assert fixed.length_m < 0.4 * nearest.length_m
    # every link of the fixed route is in line of sight on the floor plan
    vis = WallVisibility.from_world(world)
    for a, b in zip(fixed.waypoints_xy[:-1], fixed.waypoints_xy[1:], strict=True):
        assert vis.visible(a, b)


def test_direct_link_when_goal_is_visible() -> None:
    world = paper_failure_world()
    r = RoutePlanner(world).plan(world.start.position_xy, world.goal.position_xy)
    assert isinstance(r, Route)
    assert r.vertices == (START, GOAL)
    assert r.length_m == pytest.approx(math.dist(world.start.position_xy, world.goal.position_xy))


def test_fallback_to_nearest_vertex_when_none_is_visible() -> None:
    world = _world([((0.0, 5.0), (20.0, 5.0))], (20.0, 10.0), {"a": (5.0, 2.0), "b": (15.0, 2.0)},
                   [("a", "b")], (6.0, 8.0), (14.0, 1.0))
    r = RoutePlanner(world).plan(world.start.position_xy, world.goal.position_xy)
    assert isinstance(r, Route)
    assert r.vertices[1] == "a"  # nothing visible from the closed north half: the nearest vertex


def test_office_route_uses_the_hallway_and_ends_at_goal() -> None:
    world = load_world("office")
    r = RoutePlanner(world).plan(world.start.position_xy, world.goal.position_xy)
    assert isinstance(r, Route)
    assert r.vertices[0] == START and r.vertices[-1] == GOAL
    assert "cross" in r.vertices
    vis = WallVisibility.from_world(world)
    assert all(vis.visible(a, b) for a, b in zip(r.waypoints_xy[:-1], r.waypoints_xy[1:], strict=True))
    assert r.waypoints_xy.shape == (len(r.vertices), 2)
    seg = np.linalg.norm(np.diff(r.waypoints_xy, axis=0), axis=1).sum()
    assert r.length_m == pytest.approx(seg)
    np.testing.assert_allclose(r.waypoints_xy[0], world.start.position_xy)
    np.testing.assert_allclose(r.waypoints_xy[-1], world.goal.position_xy)
    assert r.cost_to_go_m(world.start.position_xy) == pytest.approx(r.length_m)


def test_route_graph_has_euclidean_lengths() -> None:
    g = RouteGraph.from_world(load_world("office"))
    for u, v in g.edges():
        assert g.graph.edges[u, v]["length_m"] == pytest.approx(math.dist(g.position(u), g.position(v)))


def test_cost_to_go_and_edge_at_on_an_l_route() -> None:
    r = Route(("start", "a", "goal"), np.array([[0.0, 0.0], [10.0, 0.0], [10.0, 5.0]]), 15.0)
    assert r.cost_to_go_m((0.0, 0.0)) == pytest.approx(15.0)
    assert r.cost_to_go_m((5.0, 1.0)) == pytest.approx(11.0)
    assert r.cost_to_go_m((10.0, 2.0)) == pytest.approx(3.0)
    assert r.cost_to_go_m((12.0, 5.0)) == pytest.approx(2.0)
    assert r.cost_to_go_m((9.0, 0.0)) > r.cost_to_go_m((10.0, 1.0))
    assert r.edge_at((5.0, 0.3)) == ("start", "a")
    assert r.edge_at((10.0, 0.0)) == ("a", "goal")
    assert r.edge_at((10.4, 3.0)) == ("a", "goal")
    np.testing.assert_allclose(r.point_at(12.0), [10.0, 2.0])


def test_cost_to_go_via_a_vertex_in_sight_counts_cutting_the_corner_as_progress() -> None:
    """A robot heading straight from the start for the goal of an L route: along the route its lateral
    distance cancels its gain (no progress), via the goal in sight every step counts."""
    r = Route(("start", "a", "goal"), np.array([[0.0, 0.0], [10.0, 0.0], [10.0, 10.0]]), 20.0)
    path = [np.array([t, t]) for t in (4.0, 4.5, 5.0)]
    along = [r.cost_to_go_m(p) for p in path]
    assert along[0] == pytest.approx(along[-1])  # lateral gain = arc-length gain at 45 degrees
    via = [r.cost_to_go_m(p, lambda a, b: True, 12.0) for p in path]
    assert via == pytest.approx([math.dist(p, (10.0, 10.0)) for p in path])
    assert r.cost_to_go_m(path[0], lambda a, b: False, 12.0) == pytest.approx(along[0])  # goal out of sight
    assert r.cost_to_go_m(path[0], lambda a, b: True, 5.0) == pytest.approx(along[0])  # goal out of range


def test_blocking_replans_around_and_expiry_allows_a_retry() -> None:
    world = load_world("blocked_hallway")
    planner = RoutePlanner(world, RouteConfig(expiry_s=30.0))
    start, goal = world.start.position_xy, world.goal.position_xy
    first = planner.plan(start, goal, now_s=0.0)
    assert isinstance(first, Route) and first.length_m == pytest.approx(27.6)
    stuck = (10.0, 11.0)  # in front of the crates
    planner.block_edge(*first.edge_at(stuck), now_s=12.0, reason="no progress", at_xy=stuck)
    [blocked] = planner.blocked_edges(12.0)
    assert (blocked.u, blocked.v) == first.edge_at(stuck)
    assert blocked.blocked_at_s == 12.0 and blocked.expires_at_s == 42.0 and blocked.reason == "no progress"
    second = planner.plan(stuck, goal, now_s=12.0)
    assert isinstance(second, Route)
    assert "m0" in second.vertices and "e0" in second.vertices  # around by the south hall
    line = shapely.LineString(second.waypoints_xy)
    assert not line.intersects(shapely.box(10.5, 10.1, 13.0, 11.9))
    assert second.length_m > 40.0
    assert planner.retries == ()
    # still blocked before expiry
    again = planner.plan(stuck, goal, now_s=30.0)
    assert isinstance(again, Route) and "m0" in again.vertices
    # after expiry the short hall is tried again and the retry is recorded
    assert planner.blocked_edges(42.0) == []
    later = planner.plan(stuck, goal, now_s=42.0)
    assert isinstance(later, Route) and later.vertices == (START, GOAL)
    [retry] = planner.retries
    assert retry.blocked_at_s == 12.0 and retry.expired_at_s == 42.0 and retry.retried_at_s == 42.0


def test_blocks_never_expire_by_default() -> None:
    world = load_world("blocked_hallway")
    planner = RoutePlanner(world)
    r = planner.plan(world.start.position_xy, world.goal.position_xy)
    assert isinstance(r, Route)
    planner.block_edge(START, GOAL, now_s=1.0, at_xy=(10.0, 11.0))
    assert len(planner.blocked_edges(1e9)) == 1
    assert planner.blocked_edges(1e9)[0].expires_at_s is None


def test_graph_edge_block_and_no_route() -> None:
    world = load_world("blocked_hallway")
    planner = RoutePlanner(world, RouteConfig(linking="nearest"))
    start, goal = world.start.position_xy, world.goal.position_xy
    r = planner.plan(start, goal)
    assert isinstance(r, Route)
    assert r.vertices == (START, "w1", "m1", "e1", GOAL)
    planner.block_edge("w1", "m1", now_s=5.0, reason="no progress")
    r2 = planner.plan(start, goal, now_s=5.0)
    assert isinstance(r2, Route)
    assert r2.vertices == (START, "w1", "w0", "m0", "e0", "e1", GOAL)
    planner.block_edge("m0", "w0", now_s=9.0)
    r3 = planner.plan(start, goal, now_s=9.0)
    assert isinstance(r3, NoRoute)
    assert r3.failure == "no_route"
    assert {b.key for b in r3.blocked_edges} == {("m1", "w1"), ("m0", "w0")}
    assert "blocked" in r3.reason


def test_disconnected_graph_gives_no_route() -> None:
    world = _world([((0.0, 5.0), (20.0, 5.0))], (20.0, 10.0), {"a": (5.0, 2.0), "b": (5.0, 8.0)}, [],
                   (2.0, 2.0), (2.0, 8.0))
    r = RoutePlanner(world).plan(world.start.position_xy, world.goal.position_xy)
    assert isinstance(r, NoRoute)
    assert r.blocked_edges == ()


def test_a_start_link_is_blockable_only_where_a_stretch_of_floor_fits_ahead() -> None:
    world = paper_failure_world()
    start, goal = world.start.position_xy, world.goal.position_xy
    edge_only = RoutePlanner(world, RouteConfig(linking="nearest", block_stretch_m=0.01))
    r = edge_only.plan(start, goal)
    assert isinstance(r, Route) and r.vertices[:3] == (START, "n_w", "n_e")
    n_w = world.graph.vertices["n_w"]
    assert math.dist(start, n_w) > 1.0   # far from n_w: a 1 cm stretch ends before the gap left ahead of the robot
    assert not edge_only.can_block(START, "n_w", start) and edge_only.can_block("n_w", "n_e", start)
    with pytest.raises(ValueError, match="none fits in the 1.56 m to 'n_w'"):
        edge_only.block_edge(START, "n_w", 1.0, at_xy=start)
    assert edge_only.blocked_edges(1.0) == []
    default = RoutePlanner(world, RouteConfig(linking="nearest"))
    assert isinstance(default.plan(start, goal), Route)
    assert default.can_block(START, "n_w", start) and not default.can_block(START, "n_w", n_w)   # at n_w already
    default.block_edge(START, "n_w", 1.0, at_xy=start)
    assert len(default.blocked_edges(1.0)) == 1


def test_bad_blocks_and_bad_config_are_refused() -> None:
    world = load_world("blocked_hallway")
    planner = RoutePlanner(world)
    with pytest.raises(ValueError):
        planner.block_edge("w0", "e1", now_s=0.0)  # not an edge
    with pytest.raises(ValueError):
        planner.block_edge(START, "w0", now_s=0.0)  # no plan yet
    with pytest.raises(OptionsError):
        RouteConfig(linking="bogus")  # type: ignore[arg-type]
    with pytest.raises(OptionsError):
        RouteConfig(k_link=0)
    with pytest.raises(OptionsError):
        RouteConfig(expiry_s=-1.0)


@pytest.mark.parametrize("name", ["office", "blocked_hallway", "double_blocked", "cluttered", "trap", "terrain"])
def test_every_bundled_world_has_a_route(name: str) -> None:
    world = load_world(name)
    r = RoutePlanner(world).plan(world.start.position_xy, world.goal.position_xy)
    assert isinstance(r, Route)
    assert r.length_m >= math.dist(world.start.position_xy, world.goal.position_xy) - 1e-9


def test_blocked_links_are_not_replaced_by_a_link_through_a_wall() -> None:
    """Both vertices in sight of the start are blocked off: no route, rather than a link through the wall."""
    vertices = {"a": (1.0, 1.0), "b": (9.0, 1.0), "c": (5.0, 4.0), "d": (9.0, 4.0)}
    world = _world([((0.0, 2.5), (10.0, 2.5))], (10.0, 5.0), vertices, [("a", "b"), ("c", "d")],
                   (5.0, 1.0), (9.5, 4.5))
    planner = RoutePlanner(world)
    start, goal = world.start.position_xy, world.goal.position_xy
    assert isinstance(planner.plan(start, goal), NoRoute)  # the wall splits the graph
    planner.block_edge(START, "a", 1.0, at_xy=start)
    planner.block_edge(START, "b", 1.0, at_xy=start)
    result = planner.plan(start, goal, 2.0)
    assert isinstance(result, NoRoute), result.vertices
    # with nothing in sight at all, the nearest vertex is still the fallback
    boxed = _world([((0.0, 2.5), (10.0, 2.5)), ((3.0, 0.0), (3.0, 2.5)), ((7.0, 0.0), (7.0, 2.5))], (10.0, 5.0),
                   vertices, [("a", "b"), ("c", "d")], (5.0, 1.0), (9.5, 4.5))
    route = RoutePlanner(boxed).plan((5.0, 1.0), (9.5, 4.5))
    assert isinstance(route, Route) and route.vertices[:2] == (START, "c")


def corner_room_world() -> World:
    """A room in the south-west corner whose door (north wall, x 4.6..5.9) leads round its corner to the only
    vertex, east of the room's east wall; the start inside sees no vertex."""
    walls = [((0.0, 6.0), (4.6, 6.0)), ((6.0, 0.0), (6.0, 6.0))]
    return _world(walls, (20.0, 10.0), {"v": (12.0, 2.0), "w": (18.0, 8.0)}, [("v", "w")], (1.5, 1.5),
                  (18.0, 8.5))


def test_floor_link_through_the_door_round_the_corner() -> None:
    world = corner_room_world()
    start, goal = world.start.position_xy, world.goal.position_xy
    vis = WallVisibility.from_world(world)
    assert not vis.visible(start, (12.0, 2.0)) and not vis.visible(start, (18.0, 8.0))
    r = RoutePlanner(world, RouteConfig(direct_link=False)).plan(start, goal)
    assert isinstance(r, Route)
    assert r.vertices[0] == START and r.vertices[-1] == GOAL
    link = [n for n in r.vertices if n.startswith("start.")]
    assert link and r.vertices[1:1 + len(link)] == tuple(link)  # corner waypoints between start and vertex
    assert math.isfinite(r.length_m) and r.length_m > math.dist(start, (12.0, 2.0)) + 3.0
    seg = np.linalg.norm(np.diff(r.waypoints_xy, axis=0), axis=1).sum()
    assert r.length_m == pytest.approx(seg)
    for a, b in zip(r.waypoints_xy[:-1], r.waypoints_xy[1:], strict=True):
        assert vis.visible(a, b), (a, b)  # the polyline never crosses a wall
    door = r.waypoints_xy[1:1 + len(link)]
    assert any(4.6 < x < 6.0 and 5.5 < y < 6.5 for x, y in door), door  # it runs through the door
    # line-of-sight linking falls back to the nearest vertex, straight through the wall
    los = RoutePlanner(world, RouteConfig(linking="los", direct_link=False)).plan(start, goal)
    assert isinstance(los, Route) and not vis.visible(los.waypoints_xy[0], los.waypoints_xy[1])


def test_vertex_subgoals_follow_the_floor_link_through_the_door() -> None:
    from bipedsim.planning.route import SubgoalConfig, SubgoalSelector

    world = corner_room_world()
    r = RoutePlanner(world).plan(world.start.position_xy, world.goal.position_xy)
    assert isinstance(r, Route)
    sel = SubgoalSelector(SubgoalConfig(method="vertex", switch_radius_m=0.5))
    sel.reset(r)
    first = sel.update(world.start.position_xy)
    assert first.vertex == "start.1" and not first.is_goal
    assert WallVisibility.from_world(world).visible(world.start.position_xy, first.position_xy)


def test_blocking_a_floor_link_replans_from_the_robot() -> None:
    """A blocked door: the link waypoint edge is blocked like a start link, and no way through it is left."""
    world = corner_room_world()
    planner = RoutePlanner(world)
    start, goal = world.start.position_xy, world.goal.position_xy
    first = planner.plan(start, goal)
    assert isinstance(first, Route)
    at = (5.2, 5.0)  # below the door, heading up through it
    u, v = first.edge_at(at)
    assert u.startswith("start") and v.startswith("start.")
    planner.block_edge(u, v, 5.0, reason="no progress", at_xy=at)
    [block] = planner.blocked_edges(5.0)
    assert block.stretch_xy is not None
    again = planner.plan(at, goal, 5.0)
    # the door is the room's only way out; the fallback link through the wall is all that is left
    assert isinstance(again, Route) and not WallVisibility.from_world(world).visible(at, again.waypoints_xy[1])


def test_link_waypoint_names_are_reserved() -> None:
    from bipedsim.planning.route import link_owner

    assert link_owner("start") == START and link_owner("goal.3") == GOAL
    assert link_owner("start_hall") is None and link_owner("goal.x") is None
    g = nx.Graph()
    g.add_node("start.1", xy=(0.0, 0.0))
    with pytest.raises(OptionsError):
        RouteGraph(g)


# The links each rule gives the start and the goal of two small worlds: (vertex, length [m], corner waypoints).
_LINKS: dict[tuple[str, str], dict[str, list[tuple[str, float, list[tuple[float, float]]]]]] = {
    ("paper", "geodesic"): {
        "start": [("s_w", 2.6, []), ("s_m", 7.467261881, []), ("s_e", 15.146286674, [])],
        "goal": [("s_m", 2.236067977, []), ("s_e", 6.020797289, []), ("n_e", 7.895840024, [(16.35, 4.75)])]},
    ("paper", "los"): {
        "start": [("s_w", 2.6, []), ("s_m", 7.467261881, []), ("s_e", 15.146286674, [])],
        "goal": [("s_m", 2.236067977, []), ("s_e", 6.020797289, []), ("s_w", 9.055385138, [])]},
    ("paper", "nearest"): {"start": [("n_w", 1.562049935, [])], "goal": [("s_m", 2.236067977, [])]},
    ("corner", "geodesic"): {
        "start": [("v", 14.29232226, [(5.85, 6.45), (9.45, 4.65)]), ("w", 18.838234083, [(5.85, 6.45)])],
        "goal": [("w", 0.5, []), ("v", 8.845903006, [])]},
    ("corner", "los"): {"start": [("v", 10.511898021, [])], "goal": [("w", 0.5, []), ("v", 8.845903006, [])]},
    ("corner", "nearest"): {"start": [("v", 10.511898021, [])], "goal": [("w", 0.5, [])]},
}
_RULES = {"geodesic": FloorPathLinking, "los": LineOfSightLinking, "nearest": NearestVertexLinking}


@pytest.mark.parametrize(("world_name", "option"), sorted(_LINKS))
def test_each_linking_rule_is_chosen_by_its_option_and_gives_its_links(world_name: str, option: str) -> None:
    world = paper_failure_world() if world_name == "paper" else corner_room_world()
    planner = RoutePlanner(world, RouteConfig(linking=option))  # type: ignore[arg-type]
    assert type(planner.linking) is _RULES[option] and planner.linking.option == option
    made = linking_strategy(option, world, planner.graph, planner.visibility, k_link=3)
    assert type(made) is _RULES[option]
    for end in ("start", "goal"):
        xy = (world.start if end == "start" else world.goal).position_xy
        for rule in (planner.linking, made):
            links = rule.links((float(xy[0]), float(xy[1])), [])
            expected = _LINKS[(world_name, option)][end]
            assert [link.vertex for link in links] == [name for name, _, _ in expected]
            for link, (_, length_m, via) in zip(links, expected, strict=True):
                assert link.length_m == pytest.approx(length_m, abs=1e-6)
                got = [] if link.via_xy is None else link.via_xy.tolist()
                assert np.allclose(got, via, atol=1e-6) if via else got == []
    assert planner.linking.allows_direct_link == (option != "nearest")


def test_linking_registry_matches_the_option_names() -> None:
    assert set(LINKING_RULES) == set(LINKING_OPTIONS) == set(_RULES)
    assert all(issubclass(rule, LinkingStrategy) and rule.option == name for name, rule in LINKING_RULES.items())
    world = paper_failure_world()
    planner = RoutePlanner(world)
    with pytest.raises(OptionsError):
        linking_strategy("bogus", world, planner.graph, planner.visibility, k_link=3)


def test_route_planner_is_a_route_planner_interface() -> None:
    planner: RoutePlannerInterface = RoutePlanner(paper_failure_world())
    assert isinstance(planner, RoutePlannerInterface)


def test_geodesic_blocks_close_the_passage_and_los_blocks_a_strip() -> None:
    """A block's region comes from the linking rule: the floor rule closes the whole passage across it."""
    world = corner_room_world()
    stretch = ((5.2, 5.5), (5.2, 7.0))  # up through the door
    floor = RoutePlanner(world).linking.region(stretch, 0.8)
    strip = RoutePlanner(world, RouteConfig(linking="los")).linking.region(stretch, 0.8)
    assert strip.equals(shapely.LineString(stretch).buffer(0.4))
    assert floor.contains(strip.buffer(-1e-6)) and floor.area > strip.area


def test_edge_blocks_refresh_expire_and_record_retries() -> None:
    blocks = EdgeBlocks(expiry_s=10.0)
    blocks.add("a", "b", 1.0, "no progress")
    blocks.add("b", "a", 2.0, "again")  # the same edge, no stretch: refreshed
    [held] = blocks.active(5.0)
    assert held.blocked_at_s == 2.0 and held.expires_at_s == 12.0 and held.reason == "again"
    assert len(blocks.history) == 2 and blocks.active(12.0) == []
    pts = np.array([[0.0, 0.0], [1.0, 0.0], [2.0, 0.0]])
    blocks.record_retries(("start", "c", "goal"), pts, 13.0, lambda b: None)
    assert blocks.retries == ()  # the route does not use the edge
    blocks.record_retries(("start", "a", "b", "goal"), np.vstack([pts, [[3.0, 0.0]]]), 13.0, lambda b: None)
    [retry] = blocks.retries
    assert (retry.u, retry.v, retry.blocked_at_s, retry.expired_at_s, retry.retried_at_s) == ("b", "a", 2.0, 12.0, 13.0)
