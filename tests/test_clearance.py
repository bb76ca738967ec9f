"""Clearance-aware routes: what the body's width connects, and starts and goals it cannot reach."""

from __future__ import annotations

import math

from bipedsim.planning.route import NoRoute, Route, RoutePlanner
from bipedsim.planning.route.clearance import FloorClearance
from bipedsim.world import GraphSpec, Pose2D, Wall, World


def gap_world(gap_m: float, goal: tuple[float, float] = (8.0, 2.0), start: tuple[float, float] = (2.0, 2.0)
              ) -> World:
    """A 10 x 4 m floor; a wall at x = 6 with a door ``gap_m`` wide centred at y = 2; the goal behind it."""
    sx, sy = 10.0, 4.0
    lo, hi = 2.0 - gap_m / 2, 2.0 + gap_m / 2
    segs = [((0, 0), (sx, 0)), ((sx, 0), (sx, sy)), ((sx, sy), (0, sy)), ((0, sy), (0, 0)),
            ((6, 0), (6, lo)), ((6, hi), (6, sy))]
    walls = tuple(Wall((float(a[0]), float(a[1])), (float(b[0]), float(b[1])), 0.1, 2.5, extend_ends=False)
                  for a, b in segs)
    vertices = {"hall": (3.0, 2.0), "door": (6.0, 2.0), "room": (8.5, 2.0)}
    return World(name="gap", size_xy=(sx, sy), wall_height_m=2.5, wall_thickness_m=0.1, walls=walls,
                 obstacles=(), stairs=(), graph=GraphSpec(vertices=vertices,
                                                          edges=(("hall", "door"), ("door", "room"))),
                 start=Pose2D(start), goal=Pose2D(goal))


def test_a_goal_behind_a_gap_narrower_than_the_body_is_goal_invalid_with_the_gap_width() -> None:
    world = gap_world(0.3)
    routes = RoutePlanner(world, body_radius_m=0.25)
    problem = routes.endpoint_problem(world.start.position_xy, world.goal.position_xy)
    assert problem is not None and problem.failure == "goal_invalid"
    assert abs(problem.width_m - 0.3) <= 0.1 + 1e-9  # the gap's width, to the floor raster's 0.1 m
    assert math.dist(problem.at_xy, (6.0, 2.0)) < 0.3  # at the gap
    assert "0.3" in problem.message or "0.2" in problem.message or "0.4" in problem.message
    # the edges through the gap are not in the graph; the walls-only plan keeps them
    assert {(u, v) for u, v, _ in routes.narrow_edges} == {("hall", "door"), ("door", "room")}
    assert all(w < 0.5 for _, _, w in routes.narrow_edges)
    assert RoutePlanner(world).narrow_edges == ()
    assert isinstance(routes.plan(world.start.position_xy, world.goal.position_xy), NoRoute)  # no direct link
    assert isinstance(RoutePlanner(world).plan(world.start.position_xy, world.goal.position_xy), Route)
    assert RoutePlanner(world).endpoint_problem(world.start.position_xy, world.goal.position_xy) is None


def test_a_gap_the_body_fits_through_connects() -> None:
    world = gap_world(0.9)
    routes = RoutePlanner(world, body_radius_m=0.25)
    assert routes.endpoint_problem(world.start.position_xy, world.goal.position_xy) is None
    assert routes.narrow_edges == ()
    assert routes.graph.has_edge("hall", "door")


def test_a_start_shut_in_behind_the_gap_is_start_invalid() -> None:
    world = gap_world(0.3, goal=(2.0, 2.0), start=(8.0, 2.0))
    problem = RoutePlanner(world, body_radius_m=0.25).endpoint_problem(world.start.position_xy,
                                                                       world.goal.position_xy)
    assert problem is not None and problem.failure == "start_invalid"


def test_a_goal_inside_a_wall_is_goal_invalid() -> None:
    world = gap_world(0.9, goal=(6.0, 0.5))
    problem = FloorClearance(world).endpoint_problem(world.start.position_xy, world.goal.position_xy, 0.25)
    assert problem is not None and problem.failure == "goal_invalid" and problem.width_m == 0.0
    assert "inside a wall" in problem.message


def test_the_run_ends_at_step_0_as_goal_invalid_with_the_width_in_the_report() -> None:
    from bipedsim.execution.executive import run
    from bipedsim.execution.options import RunOptions

    report = run(gap_world(0.3), RunOptions(seed=0).with_overrides({"footsteps.budget_expansions": 2000}))
    assert report.failure == "goal_invalid" and report.steps == 0 and not report.reached_goal
    (entry,) = [e for e in report.escalations if e["kind"] == "goal_invalid"]
    assert entry["step"] == 0 and abs(entry["width_m"] - 0.3) <= 0.1 + 1e-9 and "0." in entry["message"]


def test_line_of_sight_links_keep_to_where_the_body_gets() -> None:
    """A vertex seen through a slot narrower than the body is not linked; the door the body fits is."""
    from bipedsim.planning.route import RouteConfig

    sx, sy = 10.0, 8.0
    segs = [((0, 0), (sx, 0)), ((sx, 0), (sx, sy)), ((sx, sy), (0, sy)), ((0, sy), (0, 0)),
            ((6, 0), (6, 1.85)), ((6, 2.15), (6, 6.5)), ((6, 7.5), (6, sy))]  # a 0.3 m slot, a 1 m door
    walls = tuple(Wall((float(a[0]), float(a[1])), (float(b[0]), float(b[1])), 0.1, 2.5, extend_ends=False)
                  for a, b in segs)
    world = World(name="slot", size_xy=(sx, sy), wall_height_m=2.5, wall_thickness_m=0.1, walls=walls,
                  obstacles=(), stairs=(), graph=GraphSpec(vertices={"far": (8.5, 2.0), "door": (6.0, 7.0)},
                                                           edges=(("door", "far"),)),
                  start=Pose2D((2.0, 2.0)), goal=Pose2D((8.5, 3.0)))
    config = RouteConfig(linking="los", direct_link=False)
    assert {link.vertex for link in RoutePlanner(world, config).linking.links((2.0, 2.0), [])} == {"far", "door"}
    body = RoutePlanner(world, config, body_radius_m=0.25)
    assert [link.vertex for link in body.linking.links((2.0, 2.0), [])] == ["door"]
    route = body.plan(world.start.position_xy, world.goal.position_xy)
    assert isinstance(route, Route) and route.vertices[1] == "door"
