"""Importing floor plans: ROS map_server and MovingAI readers, rectangle merge, floorplan key, import-map."""

from __future__ import annotations

import ast
import math
import subprocess
import sys
from pathlib import Path

import networkx as nx
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from PIL import Image

from bipedsim.cli import main as cli_main
from bipedsim.errors import MapError, WorldSpecError
from bipedsim.maps.endpoints import enclosed_free_cells, largest_region, pick_far_apart, walkable_cells
from bipedsim.maps.floorplan import load_map_grid
from bipedsim.maps.movingai import check_scenarios, read_movingai_map, read_scenarios
from bipedsim.maps.occupancy import OccupancyGrid, merge_rectangles, rasterise_rectangles
from bipedsim.maps.rosmap import read_ros_map_info
from bipedsim.world import load_world
from bipedsim.world.building import walls_mesh


def _data_dir() -> Path:
    for d in (Path(__file__).resolve().parents[2] / "shared" / "data", Path("/work/shared/data")):
        if d.is_dir():
            return d
    pytest.skip("shared/data with the real maps is not available")


def _maps() -> list[str]:
    names = ["rosmaps/" + n for n in ("willow-2010-02-18-0.10.yaml", "building_31.yaml", "stata_basement.yaml",
                                      "levine.yaml")]
    return names + ["movingai/" + n for n in ("room-32-32-4.map", "room-64-64-8.map", "room-64-64-16.map",
                                              "maze-32-32-2.map", "den312d.map", "8room_000.map")]


ROS_MAPS = [m for m in _maps() if m.startswith("rosmaps/")]


def _walls_raster(grid: OccupancyGrid, walls: tuple) -> np.ndarray:
    """Rasterise the wall boxes as built for the scene back onto the grid (count per cell)."""
    v = np.asarray(walls_mesh(walls).vertices).reshape(len(walls), 8, 3)
    lo, hi = v.min(axis=1)[:, :2] / grid.cell_size_m, v.max(axis=1)[:, :2] / grid.cell_size_m
    assert np.allclose(lo, np.round(lo), atol=1e-6) and np.allclose(hi, np.round(hi), atol=1e-6)
    rects = np.concatenate([np.round(lo), np.round(hi)], axis=1).astype(np.int64)
    return rasterise_rectangles(rects, grid.shape)


@pytest.mark.parametrize("name", _maps())
def test_every_map_imports_and_walls_cover_exactly_the_occupied_cells(name: str) -> None:
    path = _data_dir() / name
    grid = load_map_grid(path)
    assert grid.occupied.any() and (~grid.occupied).any()
    rects = grid.rectangles()
    assert len(rects) < grid.occupied.sum() / 2  # merging pays off on every map
    counts = rasterise_rectangles(rects, grid.shape)
    assert counts.max() == 1
    np.testing.assert_array_equal(counts == 1, grid.occupied)
    walls = grid.walls(2.5, rects)
    counts = _walls_raster(grid, walls)
    assert counts.max() == 1
    np.testing.assert_array_equal(counts == 1, grid.occupied)


def test_ros_map_sizes_and_frames() -> None:
    d = _data_dir() / "rosmaps"
    willow = load_map_grid(d / "willow-2010-02-18-0.10.yaml")
    assert willow.shape == (608, 566) and willow.cell_size_m == pytest.approx(0.1)
    assert willow.size_xy == pytest.approx((56.6, 60.8))
    info = read_ros_map_info(d / "stata_basement.yaml")
    assert info.origin_xy == (25.9, 48.5) and info.origin_yaw_rad == pytest.approx(3.14)
    # Willow: 205 is unknown (occupancy 0.19608 > free_thresh 0.196), so unknown=free frees more cells
    free = load_map_grid(d / "willow-2010-02-18-0.10.yaml", unknown="free")
    assert free.occupied.sum() < willow.occupied.sum()
    assert not (free.occupied & ~willow.occupied).any()


def test_stata_pixel_lands_where_the_yaml_says(tmp_path: Path) -> None:
    """A black pixel of the rotated Stata map, placed by the map_server rule, is inside a wall of the world."""
    d = _data_dir() / "rosmaps"
    img = np.asarray(Image.open(d / "stata_basement.png").convert("RGB")).astype(float).mean(axis=2)
    h, w = img.shape
    res, (ox, oy, yaw) = 0.0504, (25.9, 48.5, 3.14)
    world = load_world(_floorplan_world(tmp_path, d / "stata_basement.yaml"))
    assert world.map_frame is not None and world.map_frame.yaw_rad == pytest.approx(3.14)
    grid = load_map_grid(d / "stata_basement.yaml")
    counts = _walls_raster(grid, world.walls)
    rows, cols = np.nonzero(img == 0)
    free_rows, free_cols = np.nonzero(img == 255)
    for r, c, occupied in ((rows[0], cols[0], True), (rows[len(rows) // 2], cols[len(rows) // 2], True),
                           (free_rows[len(free_rows) // 3], free_cols[len(free_rows) // 3], False)):
        # map_server: pixel column c, row r from the top; cell (c, h-1-r) from the lower-left origin pose
        u, v = (c + 0.5) * res, (h - 1 - r + 0.5) * res
        map_xy = np.array([ox + math.cos(yaw) * u - math.sin(yaw) * v, oy + math.sin(yaw) * u + math.cos(yaw) * v])
        xy = world.map_frame.to_world(map_xy)
        np.testing.assert_allclose(world.map_frame.to_map(xy), map_xy, atol=1e-9)
        ix, iy = (int(k) for k in np.floor(xy / res))
        assert 0 <= ix < w and 0 <= iy < h
        assert (counts[iy, ix] == 1) == occupied


def _write_ros_map(folder: Path, pixels: np.ndarray, yaml_text: str, image: str = "m.png") -> Path:
    Image.fromarray(pixels.astype(np.uint8)).save(folder / image)
    path = folder / "m.yaml"
    path.write_text(yaml_text)
    return path


def test_rotated_synthetic_map_by_hand(tmp_path: Path) -> None:
    px = np.full((2, 3), 254)
    px[0, 0] = 0  # top-left pixel occupied
    px[1, 2] = 205  # unknown (between the thresholds)
    path = _write_ros_map(tmp_path, px, "image: m.png\nresolution: 1.0\norigin: [10.0, 20.0, 1.5707963267948966]\n"
                                        "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n")
    grid = load_map_grid(path, unknown="free")
    assert grid.occupied.tolist() == [[False, False, False], [True, False, False]]  # row 0 is the bottom
    # the top-left pixel's centre is (0.5, 1.5) in the grid; rotated 90 degrees about (10, 20): (8.5, 20.5)
    np.testing.assert_allclose(grid.world_to_map(np.array([0.5, 1.5])), [8.5, 20.5], atol=1e-12)
    assert load_map_grid(path).occupied[0, 2]  # unknown -> wall by default
    negated = _write_ros_map(tmp_path, 255 - px, "image: m.png\nresolution: 1.0\norigin: [0, 0, 0]\nnegate: 1\n"
                                                 "occupied_thresh: 0.65\nfree_thresh: 0.196\n")
    np.testing.assert_array_equal(load_map_grid(negated).occupied, grid.occupied | np.array([[0, 0, 1], [0, 0, 0]],
                                                                                             dtype=bool))


GOOD = "image: m.png\nresolution: 0.05\norigin: [0.0, 0.0, 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n"


@pytest.mark.parametrize(("text", "key", "words"), [
    (GOOD.replace("m.png", "missing.png"), "image", "not found"),
    (GOOD.replace("occupied_thresh: 0.65", "occupied_thresh: 1.5"), "occupied_thresh", "at most 1"),
    (GOOD.replace("free_thresh: 0.196", "free_thresh: 0.9"), "free_thresh", "must not exceed"),
    (GOOD.replace("resolution: 0.05", "resolution: -1"), "resolution", "positive"),
    (GOOD.replace("resolution: 0.05\n", ""), "resolution", "missing"),
    (GOOD.replace("origin: [0.0, 0.0, 0.0]", "origin: [0.0, 0.0]"), "origin", "3 numbers"),
    (GOOD.replace("negate: 0", "negate: 2"), "negate", "0 or 1"),
    (GOOD + "occupied_threshold: 0.5\n", "occupied_threshold", "unknown key"),
])
def test_bad_ros_maps(tmp_path: Path, text: str, key: str, words: str) -> None:
    path = _write_ros_map(tmp_path, np.zeros((4, 4)), text)
    with pytest.raises(MapError) as exc:
        load_map_grid(path)
    assert exc.value.key == key and words in str(exc.value) and str(path) in str(exc.value)
    assert exc.value.line is not None or key == "resolution"


def test_ros_map_image_not_an_image_and_cli_exit_2(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    (tmp_path / "m.png").write_text("not a png")
    path = tmp_path / "m.yaml"
    path.write_text(GOOD)
    with pytest.raises(MapError, match="cannot read image"):
        load_map_grid(path)
    assert cli_main(["import-map", str(path), "--out", str(tmp_path / "w.yaml")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "image" in err and "Traceback" not in err


MAP = "type octile\nheight 3\nwidth 4\nmap\n@@@@\n@.G@\n@TOW\n"


@pytest.mark.parametrize(("text", "line", "words"), [
    (MAP.replace("@.G@", "@.G"), 6, "expected width 4"),
    (MAP.replace("@.G@", "@.X@"), 6, "unknown character 'X'"),
    (MAP.replace("height 3", "height three"), 2, "integer"),
    (MAP.replace("height 3", "height 4"), 2, "file has 3"),
    (MAP.replace("type octile", "octile"), 1, "type octile"),
    (MAP.replace("\nmap\n", "\nmapp\n"), 4, "'map'"),
])
def test_bad_movingai_maps(tmp_path: Path, text: str, line: int, words: str) -> None:
    path = tmp_path / "bad.map"
    path.write_text(text)
    with pytest.raises(MapError) as exc:
        read_movingai_map(path)
    assert exc.value.line == line and words in str(exc.value)


def test_movingai_cells_and_world_flip(tmp_path: Path) -> None:
    path = tmp_path / "m.map"
    path.write_text(MAP)
    amap = read_movingai_map(path)
    assert amap.blocked.tolist() == [[True] * 4, [True, False, False, True], [True] * 4]
    grid = amap.to_grid(2.0)
    assert grid.size_xy == (8.0, 6.0)
    assert amap.cell_center_xy(1, 1, 2.0) == (3.0, 3.0)
    assert amap.cell_center_xy(0, 0, 2.0) == (1.0, 5.0)  # the top row is the highest y


def test_scenarios_read_and_match_their_maps(tmp_path: Path) -> None:
    d = _data_dir() / "movingai"
    for stem, count in (("room-32-32-4", 341), ("room-64-64-8", 1000), ("maze-32-32-2", 333)):
        scen = read_scenarios(d / f"{stem}-random-1.scen")
        assert len(scen) == count
        check_scenarios(scen, read_movingai_map(d / f"{stem}.map"), d / f"{stem}-random-1.scen")
    for scen_path in sorted(d.glob("*.scen")):  # every scenario file in the data fits its map
        scen = read_scenarios(scen_path)
        map_name = Path(scen[0].map_name).name
        assert scen and all(Path(x.map_name).name == map_name for x in scen)
        check_scenarios(scen, read_movingai_map(d / map_name), scen_path)
    first = read_scenarios(d / "room-32-32-4-random-1.scen")[0]
    assert (first.bucket, first.start_cell, first.goal_cell) == (5, (21, 14), (9, 0))
    assert first.optimal_length == pytest.approx(23.65685425)
    rooms = read_scenarios(d / "8room_000.map.scen")
    assert len(rooms) == 1940 and rooms[0].map_name.endswith("8room_000.map")
    bad = tmp_path / "bad.scen"
    bad.write_text("version 1\n1\tm.map\t4\t3\t1\t1\t2\t1\t1.0\n1\tm.map\t4\t3\t1\t1\t2\n")
    with pytest.raises(MapError) as exc:
        read_scenarios(bad)
    assert exc.value.line == 3 and "9 tab-separated" in str(exc.value)
    bad.write_text("version 2\n")
    with pytest.raises(MapError, match="version 1"):
        read_scenarios(bad)


@settings(max_examples=60, deadline=None)
@given(st.integers(1, 12), st.integers(1, 12), st.integers(0, 2**32 - 1), st.floats(0.1, 0.9))
def test_merge_rectangles_is_an_exact_disjoint_cover(ny: int, nx_: int, seed: int, density: float) -> None:
    occ = np.random.default_rng(seed).random((ny, nx_)) < density
    rects = merge_rectangles(occ)
    counts = rasterise_rectangles(rects, occ.shape)
    assert counts.max(initial=0) <= 1
    np.testing.assert_array_equal(counts == 1, occ)


def test_coarsen_is_conservative() -> None:
    occ = np.zeros((5, 7), dtype=bool)
    occ[4, 6] = True
    grid = OccupancyGrid.of(occ, 0.05).coarsen(2)
    assert grid.shape == (3, 4) and grid.cell_size_m == pytest.approx(0.1)
    assert grid.occupied.sum() == 1 and grid.occupied[2, 3]


def _floorplan_world(folder: Path, map_path: Path) -> Path:
    """A world file in ``folder`` whose walls come from the ROS map ``map_path`` (read in place)."""
    out = folder / "w.yaml"
    out.write_text(f"name: fp\nfloorplan: {{ros_map: {map_path}}}\nstart: {{position: [1, 1]}}\n"
                   "goal: {position: [2, 2]}\n")
    return out


def test_floorplan_key(tmp_path: Path) -> None:
    d = _data_dir() / "movingai"
    (tmp_path / "maps").mkdir()
    (tmp_path / "maps" / "m.map").write_text((d / "room-32-32-4.map").read_text())
    world_path = tmp_path / "w.yaml"
    world_path.write_text("name: rooms\nfloorplan: {movingai: maps/m.map, cell_size: 2.0}\nwall_height: 1.5\n"
                          "walls:\n- {from: [1, 1], to: [1, 3], thickness: 0.1}\n"
                          "obstacles:\n- {shape: box, center: [3, 3], size: [0.2, 0.2, 0.1]}\n"
                          "graph: auto\nstart: {position: [2.5, 2.5]}\ngoal: {position: [60, 60]}\n")
    world = load_world(world_path)
    grid = load_map_grid(tmp_path / "maps" / "m.map", cell_size_m=2.0)
    assert world.size_xy == (64.0, 64.0) and world.graph.auto and len(world.obstacles) == 1
    assert len(world.walls) == len(grid.rectangles()) + 1
    assert world.walls[-1].extend_ends and not world.walls[0].extend_ends
    assert all(w.height_m == 1.5 for w in world.walls)
    assert world.floorplan is not None and world.floorplan.path == tmp_path / "maps" / "m.map"
    assert world.map_frame is None

    def fails(text: str, key: str) -> None:
        world_path.write_text(text)
        with pytest.raises(WorldSpecError) as exc:
            load_world(world_path)
        assert exc.value.key == key and exc.value.line is not None

    tail = "start: {position: [2.5, 2.5]}\ngoal: {position: [3, 3]}\n"
    fails("name: x\nfloorplan: {movingai: maps/none.map}\n" + tail, "floorplan.movingai")
    fails("name: x\nfloorplan: {movingai: maps/m.map, ros_map: a.yaml}\n" + tail, "floorplan")
    fails("name: x\nfloorplan: {movingai: maps/m.map}\nsize: [10, 10]\n" + tail, "size")
    fails("name: x\nfloorplan: {movingai: maps/m.map, unknown: free}\n" + tail, "floorplan.unknown")
    fails("name: x\nfloorplan: {movingai: maps/m.map}\nstart: {position: [40, 2]}\ngoal: {position: [3, 3]}\n",
          "start.position")
    ros = _data_dir() / "rosmaps" / "willow-2010-02-18-0.10.yaml"
    fails(f"name: x\nfloorplan: {{ros_map: {ros}, cell_size: 0.25}}\n" + tail, "floorplan.cell_size")
    world_path.write_text(f"name: x\nfloorplan: {{ros_map: {ros}, cell_size: 0.2, unknown: free}}\n" + tail)
    coarse = load_world(world_path)
    assert coarse.size_xy == pytest.approx((56.6, 60.8)) and coarse.map_frame is not None


def test_import_map_command(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    d = _data_dir()
    out = tmp_path / "rooms.yaml"
    assert cli_main(["import-map", str(d / "movingai" / "room-32-32-4.map"), "--out", str(out)]) == 0
    world = load_world(out)
    grid = load_map_grid(d / "movingai" / "room-32-32-4.map")
    np.testing.assert_array_equal(_walls_raster(grid, world.walls) == 1, grid.occupied)
    assert world.graph.auto and world.size_xy == (32.0, 32.0)
    walk = largest_region(walkable_cells(grid, 0.3))
    for pose in (world.start, world.goal):
        ix, iy = (int(v) for v in np.floor(np.array(pose.position_xy)))
        assert walk[iy, ix]
    assert math.dist(world.start.position_xy, world.goal.position_xy) > 20.0

    stata = d / "rosmaps" / "stata_basement.yaml"
    out2 = tmp_path / "stata.yaml"
    coarse = load_map_grid(stata, cell_size_m=0.1008)
    ends = pick_far_apart(coarse, 0.3)
    s_map, g_map = coarse.world_to_map(np.array([ends.start_xy, ends.goal_xy]))
    args = ["import-map", str(stata), "--out", str(out2), "--cell-size", "0.1008", "--wall-height", "2.0",
            "--map-frame", f"--start={s_map[0]:.6f},{s_map[1]:.6f}", f"--goal={g_map[0]:.6f},{g_map[1]:.6f},1.0"]
    assert cli_main(args) == 0
    w2 = load_world(out2)
    assert w2.map_frame is not None and w2.wall_height_m == 2.0
    np.testing.assert_allclose(w2.start.position_xy, ends.start_xy, atol=1e-5)
    np.testing.assert_allclose(w2.map_frame.to_map(np.array(w2.goal.position_xy)), g_map, atol=1e-5)
    assert w2.goal.yaw_rad == pytest.approx(math.remainder(1.0 - 3.14, 2 * math.pi), abs=1e-6)
    capsys.readouterr()
    assert cli_main(["import-map", str(d / "movingai" / "room-32-32-4.map"), "--out", str(out),
                     "--start", "0.5,0.5"]) == 2
    assert "inside a wall" in capsys.readouterr().err
    assert cli_main(["import-map", str(tmp_path / "x.txt"), "--out", str(out)]) == 2


def test_endpoints_far_apart_in_walkable_space() -> None:
    grid = load_map_grid(_data_dir() / "rosmaps" / "willow-2010-02-18-0.10.yaml")
    ends = pick_far_apart(grid, 0.3)
    walk = largest_region(walkable_cells(grid, 0.3))
    for xy in (ends.start_xy, ends.goal_xy):
        ix, iy = grid.cell_of(np.array([xy]))[0]
        assert walk[iy, ix]
    assert ends.path_length_m > 60.0 and ends.region_cells == int(walk.sum())


def test_levine_endpoints_inside_the_building(tmp_path: Path) -> None:
    """Levine's grey (216) is free by its thresholds, but neither clear floor nor (outside) enclosed."""
    d = _data_dir() / "rosmaps"
    grid = load_map_grid(d / "levine.yaml")
    img = np.flipud(np.asarray(Image.open(d / "levine.png").convert("L")))  # row 0 = world min y
    assert not enclosed_free_cells(grid)[0, 0]  # the surroundings fill the map edge: open
    floor = load_map_grid(d / "levine.yaml", floor_only=True)
    np.testing.assert_array_equal(~floor.occupied, img > 255 * (1 - 0.098))
    assert enclosed_free_cells(floor)[img == 255].mean() > 0.99
    assert not (~floor.occupied & grid.occupied).any()
    ends = pick_far_apart(floor, 0.3)
    for xy in (ends.start_xy, ends.goal_xy):
        ix, iy = grid.cell_of(np.array([xy]))[0]
        assert img[iy, ix] == 255  # white: inside the mapped building
    assert ends.path_length_m > 30.0
    assert cli_main(["import-map", str(d / "levine.yaml"), "--out", str(tmp_path / "levine.yaml")]) == 0
    world = load_world(tmp_path / "levine.yaml")
    for pose in (world.start, world.goal):
        ix, iy = grid.cell_of(np.array([pose.position_xy]))[0]
        assert img[iy, ix] == 255
    # the MovingAI rooms open onto the map's border are still enclosed (the border is the map's wall)
    rooms = load_map_grid(_data_dir() / "movingai" / "room-32-32-4.map")
    np.testing.assert_array_equal(enclosed_free_cells(rooms), ~rooms.occupied)


@pytest.mark.parametrize("name", ROS_MAPS)
def test_auto_graph_on_imported_ros_maps(tmp_path: Path, name: str) -> None:
    """``graph: auto`` connects the walkable free space of each imported ROS map, with no edge through a wall."""
    from bipedsim.planning.route import AutoGraphConfig, graph_from_world

    path = _data_dir() / name
    grid = load_map_grid(path)
    world = load_world(_floorplan_world(tmp_path, path))
    graph = graph_from_world(world, AutoGraphConfig(cell_size_m=max(0.1, grid.cell_size_m)))
    assert graph.vertices
    xy = np.array(list(graph.vertices.values()))
    names = list(graph.vertices)
    cells = grid.cell_of(xy)
    assert not grid.occupied[cells[:, 1], cells[:, 0]].any()
    for a, b in graph.edges:
        assert _segment_clear(grid, graph.vertices[a], graph.vertices[b]), f"edge {a}-{b} crosses a wall"
    g = nx.Graph(list(graph.edges))
    g.add_nodes_from(names)
    walk = largest_region(walkable_cells(grid, 0.3) & enclosed_free_cells(grid))
    inside = [nm for nm, (ix, iy) in zip(names, cells.tolist(), strict=True) if walk[iy, ix]]
    assert inside
    comps = [c for c in nx.connected_components(g) if set(inside) & c]
    biggest = max(comps, key=lambda c: len(set(inside) & c))
    assert len(set(inside) & biggest) >= 0.9 * len(inside)
    ends = pick_far_apart(grid.coarsen(2) if grid.cell_size_m < 0.1 else grid, 0.3)
    for end in (ends.start_xy, ends.goal_xy):  # the start and goal the importer picks can link to the graph
        assert any(_segment_clear(grid, graph.vertices[nm], end) for nm in biggest)


def _segment_clear(grid: OccupancyGrid, a: tuple[float, float], b: tuple[float, float]) -> bool:
    pa, pb = np.array(a), np.array(b)
    n = int(np.ceil(np.linalg.norm(pb - pa) / (0.25 * grid.cell_size_m))) + 2
    q = grid.cell_of(pa + np.linspace(0, 1, n)[:, None] * (pb - pa))
    return not bool(grid.occupied[q[:, 1], q[:, 0]].any())


def _imports(path: Path) -> set[str]:
    """Every bipedsim module a module imports, at its top or inside functions (``TYPE_CHECKING`` included)."""
    out: set[str] = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.ImportFrom) and node.module and node.module.startswith("bipedsim"):
            out.add(node.module)
        elif isinstance(node, ast.Import):
            out.update(a.name for a in node.names if a.name.startswith("bipedsim"))
    return out


def test_no_import_circle_between_world_and_maps() -> None:
    """The world model at the bottom, the map readers above it, world parsing above both; no cycle."""
    root = Path(load_world.__code__.co_filename).resolve().parents[1]
    graph = nx.DiGraph()
    for folder in ("world", "maps"):
        for path in (root / folder).glob("*.py"):
            name = f"bipedsim.{folder}.{path.stem}".removesuffix(".__init__")
            graph.add_node(name)
            for target in _imports(path):
                if target.startswith(("bipedsim.world", "bipedsim.maps")):
                    graph.add_edge(name, target)
    assert list(nx.simple_cycles(graph)) == []
    assert set(graph.successors("bipedsim.world.model")) == set()
    for name in graph:
        if name.startswith("bipedsim.maps"):
            world = {t for t in graph.successors(name) if t.startswith("bipedsim.world")}
            assert world <= {"bipedsim.world.model"}, f"{name} imports {world}"
    assert nx.has_path(graph, "bipedsim.world.parse", "bipedsim.maps.floorplan")


@pytest.mark.parametrize("modules", [
    "bipedsim.maps.floorplan, bipedsim.world", "bipedsim.world, bipedsim.maps.floorplan",
    "bipedsim.maps.scenario_world", "bipedsim.maps.rosmap", "bipedsim.world.model",
])
def test_world_and_maps_import_in_any_order(modules: str) -> None:
    """Each order works in a fresh interpreter, and the world model alone does not pull in numba."""
    code = (f"import sys, {modules}; from bipedsim.world import World, load_world, parse_world; "
            "assert 'numba' not in sys.modules or 'bipedsim.maps.occupancy' in sys.modules")
    subprocess.run([sys.executable, "-c", code], check=True, cwd=Path(__file__).resolve().parents[1])
