"""The bundled campus (320 x 320 m): it loads, its route from start to goal is long and joins two buildings,
its generator is deterministic, and the setup steps that scale with the floor keep small worlds exact."""

from __future__ import annotations

import importlib.util
import math
import sys
from pathlib import Path
from types import ModuleType

import numpy as np
import pytest
import shapely

from bipedsim.planning.route import AutoGraphConfig, Route, RouteGraph, RoutePlanner, graph_from_world
from bipedsim.planning.route.floor_geodesic import FloorGeodesics
from bipedsim.world import load_world

ROOT = Path(__file__).resolve().parents[1]
DATA = Path("/work/shared/data") if Path("/work/shared/data").is_dir() else ROOT.parents[0] / "shared" / "data"
needs_maps = pytest.mark.skipif(not (DATA / "rosmaps").is_dir(), reason="the shared ROS maps are not here")


def _make_campus() -> ModuleType:
    spec = importlib.util.spec_from_file_location("make_campus", ROOT / "scripts" / "make_campus.py")
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    sys.modules.setdefault("make_campus", module)
    spec.loader.exec_module(module)
    return module


@pytest.fixture(scope="module")
def campus_route() -> tuple[RoutePlanner, Route]:
    world = load_world("campus")
    planner = RoutePlanner(world, body_radius_m=0.25)
    route = planner.plan(world.start.position_xy, world.goal.position_xy)
    assert isinstance(route, Route), route
    return planner, route


def test_campus_loads_with_its_imported_and_generated_buildings() -> None:
    world = load_world("campus")
    assert world.size_xy[0] >= 300 and world.size_xy[1] >= 300
    assert world.graph.auto and world.floorplan is None  # the imported walls are in the file itself
    flush = [w for w in world.walls if not w.extend_ends]
    assert len(flush) > 5000  # Willow's and Building 31's merged map cells
    hedges = [w for w in world.walls if w.height_m < world.wall_height_m]
    assert len(hedges) == 5 * 4  # the canal and four lawns
    assert (ROOT / "worlds" / "campus.yaml").stat().st_size < 2_000_000


def test_campus_route_walks_over_500_m_out_of_one_building_and_into_another(
        campus_route: tuple[RoutePlanner, Route]) -> None:
    planner, route = campus_route
    world = planner.world
    assert route.length_m >= 500.0
    pts = route.waypoints_xy
    assert math.dist(pts[0], world.start.position_xy) < 1e-9 and math.dist(pts[-1], world.goal.position_xy) < 1e-9
    # start in Willow (south-west), goal in the library (north-east); the route crosses the canal at its east
    # end, where the canal leaves a bridge, and passes through door crossings of the generated graph
    assert pts[0][0] < 80 and pts[0][1] < 90 and pts[-1][0] > 195 and pts[-1][1] > 205
    assert pts[:, 0].max() > world.size_xy[0] - 58.0
    assert any(v.startswith("d") for v in route.vertices)
    walls = shapely.STRtree([shapely.LineString([w.start_xy, w.end_xy]).buffer(w.thickness_m / 2 - 1e-6)
                             for w in world.walls])
    for a, b in zip(pts[:-1], pts[1:], strict=True):
        assert len(walls.query(shapely.LineString([a, b]), predicate="intersects")) == 0


def test_campus_auto_graph_raster_is_capped() -> None:
    cfg = AutoGraphConfig()
    assert cfg.cell_for((320.0, 320.0)) == pytest.approx(0.16)
    assert cfg.cell_for((40.0, 24.0)) == cfg.cell_size_m  # the small worlds keep their raster
    assert cfg.cell_for((56.6, 60.8)) == cfg.cell_size_m


def test_auto_graph_of_a_small_world_is_unchanged_by_the_cap() -> None:
    world = load_world("office")
    capped = graph_from_world(world)
    uncapped = graph_from_world(world, AutoGraphConfig(max_cells=10**9))
    assert capped == uncapped


def test_blocked_region_cells_equal_the_whole_raster_of_centres() -> None:
    world = load_world("office")
    geo = FloorGeodesics(world, cell_size_m=0.1, body_radius_m=0.25)
    region = shapely.LineString([(5.0, 11.0), (9.0, 11.3)]).buffer(0.6)
    got = geo._passable([region], (3.0, 11.0), np.array([[12.0, 11.0]]))
    iy, ix = np.mgrid[0:geo.frame.ny, 0:geo.frame.nx]
    xs, ys = geo.frame.cell_center_xy(ix, iy)
    want = geo._passable([], (3.0, 11.0), np.array([[12.0, 11.0]])) & ~shapely.contains_xy(region, xs, ys)
    assert np.array_equal(got, want) and not got.all()


@needs_maps
def test_make_campus_is_deterministic_and_matches_the_bundled_file() -> None:
    mc = _make_campus()
    first = mc.campus(1.0, DATA)
    assert first == mc.campus(1.0, DATA)
    assert first == (ROOT / "worlds" / "campus.yaml").read_text(encoding="utf-8")


@needs_maps
def test_make_campus_at_half_scale_writes_a_smaller_campus_with_a_route(tmp_path: Path) -> None:
    mc = _make_campus()
    out = tmp_path / "campus_half.yaml"
    assert mc.main(["--scale", "0.5", "--data", str(DATA), "--out", str(out)]) == 0
    world = load_world(out)
    assert world.size_xy == (160.0, 160.0)
    graph = RouteGraph.from_world(world)
    route = RoutePlanner(world, graph=graph, body_radius_m=0.25).plan(world.start.position_xy,
                                                                       world.goal.position_xy)
    assert isinstance(route, Route) and route.length_m > 250.0
    with pytest.raises(SystemExit):
        mc.main(["--scale", "0.2", "--data", str(DATA), "--out", str(out)])


def test_long_auto_graph_edges_are_split_into_pieces_on_the_line() -> None:
    world = load_world("campus")
    graph = RouteGraph.from_world(world)
    cfg = AutoGraphConfig()
    lengths = [d["length_m"] for _, _, d in graph.graph.edges(data=True)]
    assert max(lengths) <= cfg.max_edge_m + 1e-6
    paths = [n for n in graph.names if n.startswith("p")]
    assert len(paths) > 50
    for n in paths:  # a path vertex lies on the straight line between its two neighbours
        (a, b) = (graph.position(m) for m in graph.graph.neighbors(n))
        p = graph.position(n)
        assert graph.graph.degree(n) == 2
        assert abs(math.dist(a, p) + math.dist(p, b) - math.dist(a, b)) < 1e-3


def test_auto_graph_without_long_edges_is_unchanged_by_the_split() -> None:
    world = load_world("office")
    capped = graph_from_world(world, AutoGraphConfig(max_edge_m=60.0))
    uncapped = graph_from_world(world, AutoGraphConfig(max_edge_m=math.inf))
    assert capped == uncapped
