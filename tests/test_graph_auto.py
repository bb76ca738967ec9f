"""Generated floor-plan graphs (``graph: auto``) and the ``bipedsim graph`` command."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import networkx as nx
import numpy as np
import pytest
import shapely

from bipedsim.cli import main as cli_main
from bipedsim.grid import GridFrame
from bipedsim.planning.route import (
    AutoGraphConfig,
    FloorGeodesics,
    NoRoute,
    OccupancyRaster,
    Route,
    RouteGraph,
    RoutePlanner,
    generate_graph,
    graph_from_world,
    wall_polygon,
)
from bipedsim.world import GraphSpec, Pose2D, Wall, World, load_world


@pytest.fixture(scope="module")
def office() -> World:
    return load_world("office")


@pytest.fixture(scope="module")
def office_auto(office: World) -> RouteGraph:
    return RouteGraph.from_world(dataclasses.replace(office, graph=GraphSpec(auto=True)))


def _office_rooms(world: World) -> list[shapely.Polygon]:
    """The offices of the bundled office world: between its vertical walls, south and north of the hall."""
    xs = sorted({w.start_xy[0] for w in world.walls if w.start_xy[0] == w.end_xy[0]})
    rooms = []
    for x0, x1 in zip(xs[:-1], xs[1:], strict=True):
        if x1 - x0 < 3.0:  # the north-south hall
            continue
        rooms += [shapely.box(x0 + 0.1, 0.1, x1 - 0.1, 9.9), shapely.box(x0 + 0.1, 12.1, x1 - 0.1, 23.9)]
    return rooms


def test_office_auto_graph_reaches_every_room(office: World, office_auto: RouteGraph) -> None:
    g = office_auto.graph
    assert office_auto.generated
    rooms = _office_rooms(office)
    assert len(rooms) == 16
    main = max(nx.connected_components(g), key=len)
    assert len(main) == g.number_of_nodes()  # one connected graph
    for room in rooms:
        inside = [n for n in g.nodes if room.contains(shapely.Point(office_auto.position(n)))]
        assert inside, f"no vertex in room {room.bounds}"


def test_no_generated_edge_crosses_a_wall(office: World, office_auto: RouteGraph) -> None:
    walls = [wall_polygon(w) for w in office.walls]
    tree = shapely.STRtree(walls)
    for u, v in office_auto.edges():
        line = shapely.LineString([office_auto.position(u), office_auto.position(v)])
        assert len(tree.query(line, predicate="intersects")) == 0, (u, v)


def test_auto_route_within_15_percent_of_hand_made(office: World, office_auto: RouteGraph) -> None:
    s, g = office.start.position_xy, office.goal.position_xy
    hand = RoutePlanner(office).plan(s, g)
    auto = RoutePlanner(office, graph=office_auto).plan(s, g)
    assert isinstance(hand, Route) and isinstance(auto, Route)
    assert abs(auto.length_m - hand.length_m) <= 0.15 * hand.length_m


def test_generated_vertex_kinds_include_doors(office: World) -> None:
    auto = graph_from_world(office)
    kinds = list(auto.kinds.values())
    assert kinds.count("door") == 16  # one crossing per office door
    for name, xy in auto.vertices.items():
        if auto.kinds[name] == "door":
            assert 9.8 <= xy[1] <= 10.2 or 11.8 <= xy[1] <= 12.2
        assert auto.clearance_m[name] >= AutoGraphConfig().min_clearance_m


@pytest.mark.parametrize("name", ["blocked_hallway", "double_blocked", "cluttered", "trap", "terrain"])
def test_bundled_worlds_auto_graph_connects_start_and_goal(name: str) -> None:
    world = load_world(name)
    graph = RouteGraph.from_spec(graph_from_world(world, AutoGraphConfig(cell_size_m=0.1)).to_spec(), True)
    walls = shapely.STRtree([wall_polygon(w) for w in world.walls])
    for u, v in graph.edges():
        line = shapely.LineString([graph.position(u), graph.position(v)])
        assert len(walls.query(line, predicate="intersects")) == 0
    r = RoutePlanner(world, graph=graph).plan(world.start.position_xy, world.goal.position_xy)
    assert isinstance(r, Route)


def test_a_room_without_a_door_is_its_own_component() -> None:
    outer = [((0, 0), (20, 0)), ((20, 0), (20, 10)), ((20, 10), (0, 10)), ((0, 10), (0, 0))]
    inner = [((10, 0), (10, 10))]  # no door: west and east halves never meet
    walls = tuple(Wall((float(a[0]), float(a[1])), (float(b[0]), float(b[1])), 0.2, 2.5) for a, b in outer + inner)
    world = World(name="closed", size_xy=(20.0, 10.0), wall_height_m=2.5, wall_thickness_m=0.2, walls=walls,
                  obstacles=(), stairs=(), graph=GraphSpec(auto=True), start=Pose2D((3.0, 5.0)),
                  goal=Pose2D((17.0, 5.0)))
    graph = RouteGraph.from_world(world)
    assert nx.number_connected_components(graph.graph) == 2
    assert isinstance(RoutePlanner(world, graph=graph).plan((3.0, 5.0), (17.0, 5.0)), NoRoute)


def test_raster_marks_walls_and_border() -> None:
    wall = Wall((2.0, 5.0), (8.0, 5.0), 0.2, 2.5)
    r = OccupancyRaster.from_walls([wall], (10.0, 10.0), 0.1)
    assert r.occupied.shape == (100, 100)
    assert r.occupied[50, 50] and not r.occupied[55, 50] and not r.occupied[50, 95]
    assert r.occupied[0].all() and r.occupied[:, -1].all()
    g = generate_graph(r, AutoGraphConfig(cell_size_m=0.1))
    assert len(g.vertices) >= 2 and g.edges
    assert np.all(np.array(list(g.vertices.values())) > 0)


def test_raster_lies_in_its_grid_frame() -> None:
    """The raster's frame does its world <-> cell conversion: a raster moved in the world moves its graph."""
    wall = Wall((2.0, 5.0), (8.0, 5.0), 0.2, 2.5)
    r = OccupancyRaster.from_walls([wall], (10.0, 10.0), 0.1)
    assert r.frame == GridFrame((0.0, 0.0), 0.1, (100, 100))
    assert r.origin_xy == (0.0, 0.0) and r.cell_size_m == 0.1
    np.testing.assert_allclose(r.cell_centers_xy(np.array([0, 101])), [[0.05, 0.05], [0.15, 0.15]])
    shift = (3.0, -2.0)
    moved = OccupancyRaster(r.occupied, GridFrame(shift, 0.1, r.frame.shape))
    assert moved.origin_xy == shift
    g0 = generate_graph(r, AutoGraphConfig(cell_size_m=0.1))
    g1 = generate_graph(moved, AutoGraphConfig(cell_size_m=0.1))
    assert g1.edges == g0.edges
    for name, (x, y) in g0.vertices.items():
        assert g1.vertices[name] == pytest.approx((x + shift[0], y + shift[1]), abs=1e-4)
    with pytest.raises(ValueError):
        OccupancyRaster(r.occupied, GridFrame((0.0, 0.0), 0.1, (10, 10)))


def test_floor_geodesics_use_the_frame_of_their_raster(office: World) -> None:
    geo = FloorGeodesics(office, cell_size_m=0.1)
    assert geo.frame is geo.raster.frame and geo.cell_size_m == 0.1
    ix, iy = geo.frame.cell_of(3.27, 4.91)
    assert geo.cell((3.27, 4.91)) == (iy, ix) == (49, 32)
    assert geo.cell((-5.0, 1e6)) == (geo.frame.ny - 1, 0)  # clamped to the raster


def test_graph_command_writes_png(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert cli_main(["graph", "office", "--out", str(tmp_path), "--cell-size", "0.1"]) == 0
    assert (tmp_path / "graph.png").stat().st_size > 10_000
    out = capsys.readouterr().out
    assert "explicit graph" in out and "generated graph" in out
    assert cli_main(["graph", "no_such_world", "--out", str(tmp_path)]) == 2
