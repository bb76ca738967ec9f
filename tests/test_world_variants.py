"""World variants: new start and goal, removed edges, a known blockage, generated long halls."""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from bipedsim.errors import OptionsError, WorldSpecError
from bipedsim.experiments import world_variants as wv
from bipedsim.planning.route import Route, RouteConfig, RoutePlanner


def test_start_and_goal_are_replaced_and_the_start_faces_the_goal(tmp_path: Path) -> None:
    doc = wv.with_start_goal(wv.world_document("office"), "pair", (23.4, 18.0), (37.6, 18.0))
    world = wv.write_world(doc, tmp_path / "pair.yaml")
    assert world.name == "pair"
    assert world.start.position_xy == (23.4, 18.0) and world.goal.position_xy == (37.6, 18.0)
    assert world.start.yaw_rad == pytest.approx(0.0)
    assert len(world.walls) == len(wv.write_world(wv.world_document("office"), tmp_path / "o.yaml").walls)


def test_known_blockage_adds_walls_on_the_crates_and_routes_around(tmp_path: Path) -> None:
    base = wv.world_document("blocked_hallway")
    blind = wv.write_world(base, tmp_path / "blind.yaml")
    doc = wv.with_known_blockage(base, "known", ["crates_1_0", "crates_1_1"], [("w1", "m1"), ("m1", "e1")])
    known = wv.write_world(doc, tmp_path / "known.yaml")
    assert len(known.walls) == len(blind.walls) + 2
    assert len(known.graph.edges) == len(blind.graph.edges) - 2
    assert len(known.obstacles) == len(blind.obstacles)
    cfg = RouteConfig()
    r_blind = RoutePlanner(blind, cfg).plan(blind.start.position_xy, blind.goal.position_xy, 0.0)
    r_known = RoutePlanner(known, cfg).plan(known.start.position_xy, known.goal.position_xy, 0.0)
    assert isinstance(r_blind, Route) and isinstance(r_known, Route)
    assert r_known.length_m > r_blind.length_m + 10.0  # the long way round the south hall
    with pytest.raises(OptionsError, match="no box obstacle"):
        wv.with_known_blockage(base, "x", ["nope"], [])
    with pytest.raises(OptionsError, match="no graph edge"):
        wv.without_edges(base, "x", [("w0", "e1")])


@pytest.mark.parametrize("length_m", [10.0, 37.0])
def test_long_hall_is_a_valid_world_with_a_route_of_its_length(tmp_path: Path, length_m: float) -> None:
    world = wv.write_world(wv.long_hall(length_m), tmp_path / "hall.yaml")
    assert math.dist(world.start.position_xy, world.goal.position_xy) == pytest.approx(length_m)
    route = RoutePlanner(world, RouteConfig(direct_link=False)).plan(world.start.position_xy,
                                                                     world.goal.position_xy, 0.0)
    assert isinstance(route, Route)
    assert length_m - 1e-6 <= route.length_m < 1.02 * length_m      # through the staggered doors
    doors = [v for v in world.graph.vertices if v.startswith("door")]
    assert len(doors) == int((length_m - 1e-9) // wv.HALL_BAY_M)
    assert all(d in route.vertices for d in doors)
    if doors:  # staggered doors: no line of sight from start to goal, even with direct linking
        direct = RoutePlanner(world, RouteConfig()).plan(world.start.position_xy, world.goal.position_xy, 0.0)
        assert isinstance(direct, Route) and direct.vertices != ("start", "goal")
    assert any(o.top_z_m > 0.5 for o in world.obstacles) and any(o.top_z_m < 0.1 for o in world.obstacles)
    with pytest.raises(OptionsError):
        wv.long_hall(1.0)


def test_an_invalid_variant_fails_on_load_with_the_file_named(tmp_path: Path) -> None:
    doc = wv.with_start_goal(wv.world_document("trap"), "bad", (3.0, 6.0), (99.0, 6.0))
    with pytest.raises(WorldSpecError, match="bad.yaml"):
        wv.write_world(doc, tmp_path / "bad.yaml")
