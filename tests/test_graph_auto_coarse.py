"""Coarse rasters of big floors keep 1 m doors: the tight wall raster of the generated graph and of the floor
paths (a 512 x 512 m map is rasterised at 0.256 m for the graph and 0.512 m for the floor paths)."""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path

import numpy as np
import pytest
from scipy import ndimage

from bipedsim.maps.movingai import Scenario, read_movingai_map
from bipedsim.maps.scenario_world import ScenarioMap
from bipedsim.planning.route import AutoGraphConfig, Route, RouteGraph, RoutePlanner, generate_graph
from bipedsim.planning.route.floor_geodesic import FloorGeodesics
from bipedsim.planning.route.graph_auto import OccupancyRaster
from bipedsim.planning.route.linking import floor_geodesics
from bipedsim.world import GraphSpec, Wall, World
from bipedsim.world.model import Pose2D

ROOMS = 9  # rooms in each of two rows, 7 x 7 cells, walls one cell thick, one-cell doors


def _two_rows_of_rooms(tmp_path: Path) -> ScenarioMap:
    """Two rows of rooms; each room of the top row has a door down in a column of its own (the doors' edges
    fall at assorted places between raster cells), the rooms of each row doors to their neighbours."""
    width, height = 8 * ROOMS + 1, 17
    grid = np.zeros((height, width), dtype=bool)
    grid[[0, 8, 16], :] = True
    grid[:, ::8] = True
    grid[[4, 12], 1:-1] = False
    for k in range(ROOMS):
        grid[8, 8 * k + 1 + (3 * k) % 7] = False
    path = tmp_path / "rooms.map"
    rows = "\n".join("".join("@" if b else "." for b in row) for row in grid)
    path.write_text(f"type octile\nheight {height}\nwidth {width}\nmap\n{rows}\n")
    return ScenarioMap(read_movingai_map(path), 1.0)


def _door_centres_xy() -> np.ndarray:
    """(ROOMS, 2) the centres of the doors between the rows [m]."""
    return np.array([[8 * k + 1 + (3 * k) % 7 + 0.5, 8.5] for k in range(ROOMS)])


def _world(smap: ScenarioMap, start_xy: tuple[float, float], goal_xy: tuple[float, float]) -> World:
    return World(name="rooms", size_xy=smap.size_xy, wall_height_m=2.5, wall_thickness_m=1.0, walls=smap.walls,
                 obstacles=(), stairs=(), graph=GraphSpec(auto=True), start=Pose2D(start_xy), goal=Pose2D(goal_xy))


def _free_cells_across_gap(tight: bool, offset_m: float, cell_m: float = 0.256) -> int:
    """Free cells along the middle of a 1 m gap between two 1 m thick walls, the gap ``offset_m`` along x."""
    x0 = 4.0 + offset_m
    walls = [Wall((1.0, 5.0), (x0, 5.0), 1.0, 2.5, extend_ends=False),
             Wall((x0 + 1.0, 5.0), (9.0, 5.0), 1.0, 2.5, extend_ends=False)]
    raster = OccupancyRaster.from_walls(walls, (10.0, 10.0), cell_m, tight=tight)
    ix0, iy, ix1, _ = raster.frame.box_of(x0 - 0.5, 5.0, x0 + 1.5, 5.0)
    return int((~raster.occupied[iy, ix0:ix1 + 1]).sum())


def test_a_tight_raster_keeps_every_cell_of_a_gap_the_half_cell_growth_closes() -> None:
    offsets = np.linspace(0.0, 0.256, 17)
    tight = [_free_cells_across_gap(True, o) for o in offsets]
    grown = [_free_cells_across_gap(False, o) for o in offsets]
    assert min(tight) >= 3  # floor(1 m / 0.256 m) at every phase
    assert min(grown) == 2  # the half-cell growth shuts up to a cell of the gap


@pytest.mark.parametrize("angle_deg", [0.0, 20.0, 45.0, 70.0])
def test_a_tight_raster_still_shuts_a_wall_thinner_than_a_cell(angle_deg: float) -> None:
    a = math.radians(angle_deg)
    c, h = (5.0, 5.0), 8.0
    wall = Wall((c[0] - h * math.cos(a), c[1] - h * math.sin(a)), (c[0] + h * math.cos(a), c[1] + h * math.sin(a)),
                0.02, 2.5)
    raster = OccupancyRaster.from_walls([wall], (10.0, 10.0), 0.256, tight=True)
    ix0, iy0, ix1, iy1 = raster.frame.box_of(c[0] - 3.0, c[1] - 3.0, c[0] + 3.0, c[1] + 3.0)  # the wall crosses it
    window = ~raster.occupied[iy0:iy1, ix0:ix1]
    labels, _ = ndimage.label(window, structure=np.ones((3, 3), dtype=bool))  # 8-connected floor
    n = (-math.sin(a), math.cos(a))
    (ax, ay), (bx, by) = (raster.frame.cell_of(c[0] + s * 2.0 * n[0], c[1] + s * 2.0 * n[1]) for s in (1.0, -1.0))
    side_a, side_b = labels[ay - iy0, ax - ix0], labels[by - iy0, bx - ix0]
    assert side_a and side_b and side_a != side_b


def test_a_coarse_auto_graph_goes_through_every_one_metre_door(tmp_path: Path) -> None:
    smap = _two_rows_of_rooms(tmp_path)
    world = _world(smap, (4.5, 12.5), (4.5, 4.5))
    auto = generate_graph(OccupancyRaster.from_walls(world.walls, world.size_xy, 0.256, tight=True),
                          AutoGraphConfig(cell_size_m=0.256))
    planner = RoutePlanner(world, graph=RouteGraph.from_spec(auto.to_spec()), body_radius_m=0.25)
    for k in range(ROOMS):  # from each room of the top row to the room below it, through their door
        route = planner.plan((8 * k + 4.5, 12.5), (8 * k + 4.5, 4.5))
        optimal = smap.shortest_length_cells(Scenario(0, "rooms.map", (0, 0), (8 * k + 4, 4), (8 * k + 4, 12),
                                                      0.0, 0))
        assert isinstance(route, Route) and route.length_m < 1.15 * optimal, k


def test_coarse_floor_paths_reach_a_vertex_in_every_one_metre_door(tmp_path: Path) -> None:
    world = _world(_two_rows_of_rooms(tmp_path), (4.5, 12.5), (4.5, 4.5))
    doors = _door_centres_xy()
    tight = FloorGeodesics(world, cell_size_m=0.512, body_radius_m=0.25, tight=True)
    grown = FloorGeodesics(world, cell_size_m=0.512, body_radius_m=0.25)
    assert len(tight.paths((4.5, 12.5), doors, ROOMS)) == ROOMS
    assert len(grown.paths((4.5, 12.5), doors, ROOMS)) < ROOMS  # walls grown by 0.256 m shut a door


def test_the_floor_raster_of_a_big_floor_is_tight(tmp_path: Path) -> None:
    rooms = _world(_two_rows_of_rooms(tmp_path), (4.5, 12.5), (4.5, 4.5))
    wide = dataclasses.replace(rooms, size_xy=(512.0, 512.0))
    geo = floor_geodesics(wide, body_radius_m=0.25)
    assert geo.cell_size_m == pytest.approx(0.512)
    assert len(geo.paths((4.5, 12.5), _door_centres_xy(), ROOMS)) == ROOMS
