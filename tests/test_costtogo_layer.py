"""The map-wide fine terrain layer: a region's classes from it equal a from-scratch classification."""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest
from scipy import ndimage
from world_runs import DETERMINISTIC

from bipedsim.grid import GridFrame
from bipedsim.planning.costtogo import CostToGoConfig, CostToGoPlanner, TerrainClasses
from bipedsim.planning.costtogo.classes import box_mean5
from bipedsim.planning.costtogo.fine_layer import FineTerrainLayer
from bipedsim.planning.costtogo.planner import region_frame
from bipedsim.robot.spec import RobotSpec, load_robot
from bipedsim.sensing.heightmap import SIDE, SURFACE, UNKNOWN, HeightMap

FIELDS = ("impassable", "unknown", "straddle", "weight", "surface")


@pytest.fixture(scope="module")
def robot() -> RobotSpec:
    return load_robot("biped")


def assert_same(a: TerrainClasses, b: TerrainClasses, what: str = "") -> None:
    assert a.frame == b.frame, what
    for name in FIELDS:
        x, y = getattr(a, name), getattr(b, name)
        assert np.array_equal(x, y), f"{what}: {name} differs in {int(np.sum(x != y))} cells"


def rough_map(seed: int = 3) -> HeightMap:
    """A 6 m x 4 m map at 0.02 m: rubble, a low bar, a wall, a pit and unknown patches."""
    rng = np.random.default_rng(seed)
    hm = HeightMap.empty((6.0, 4.0), 0.02)
    hm.state[:] = SURFACE
    hm.heights_m[:] = rng.uniform(0.0, 0.02, hm.shape).astype(np.float32)
    hm.heights_m[50:60, 40:250] = 0.08  # a low bar
    hm.heights_m[120:200, 100:104] = 0.9  # a wall
    hm.state[120:200, 100:104] = SIDE
    hm.heights_m[20:40, 200:240] = 0.0  # a pit bottom
    hm.heights_m[20:40, 200:240] -= 0.4
    hm.state[150:170, 200:260] = UNKNOWN
    return hm


def test_box_mean5_does_not_depend_on_where_the_array_starts() -> None:
    a = np.random.default_rng(1).normal(size=(60, 70))
    whole = box_mean5(a)
    for y0, x0 in ((3, 5), (7, 2), (11, 13)):
        part = box_mean5(a[y0:, x0:])
        assert np.array_equal(part[2:-2, 2:-2], whole[y0 + 2:-2, x0 + 2:-2])
    assert np.allclose(whole, ndimage.uniform_filter(a, size=5, mode="nearest"))


def test_layer_equals_classify_on_shifted_regions(robot: RobotSpec) -> None:
    hm = rough_map()
    planner = CostToGoPlanner(robot)
    layer = FineTerrainLayer(planner.classifier, hm)
    layer.refresh(hm)
    for region in ((0.31, 0.07, 4.0, 3.1), (0.0, 0.0, 6.0, 4.0), (1.234, 0.55, 5.9, 3.97), (2.0, 1.0, 9.0, 9.0)):
        frame = region_frame(hm.frame, planner.config.cell_size_m, region)
        assert frame is not None
        assert_same(layer.classes(hm, frame), planner.classifier.classify(hm, frame), str(region))


@pytest.mark.parametrize("world", ["terrain", "cluttered"])
def test_a_planner_without_the_layer_gives_the_same_costs(robot: RobotSpec, world: str) -> None:
    from bipedsim.sensing.geometry_truth import geometric_heightmap
    from bipedsim.world import load_world

    w = load_world(world)
    hm = geometric_heightmap(w)
    goal = (float(w.goal.position_xy[0]), float(w.goal.position_xy[1]))
    start = (float(w.start.position_xy[0]), float(w.start.position_xy[1]))
    layered, fresh = CostToGoPlanner(robot), CostToGoPlanner(robot, map_wide_layer=False)
    for xy in (goal, start):
        a, b = layered.compute(hm, xy), fresh.compute(hm, xy)
        assert_same(a.terrain, b.terrain, world)
        assert np.array_equal(a.values_m, b.values_m)
    assert fresh._layer is None  # nothing map-sized is kept


def test_layer_sees_changes_the_map_does_not_report(robot: RobotSpec) -> None:
    """Direct edits with only a version bump (no changed box), and a fuse, are both seen."""
    hm = rough_map()
    planner = CostToGoPlanner(robot, CostToGoConfig(cell_size_m=0.05))
    region = (0.5, 0.5, 5.5, 3.5)
    planner.compute(hm, (5.0, 2.0), region)
    hm.heights_m[100:104, 150:260] = 0.1  # a new bar
    hm.version += 1
    frame = region_frame(hm.frame, 0.05, region)
    assert frame is not None
    got = planner.compute(hm, (5.0, 2.0), region)
    assert_same(got.terrain, planner.classifier.classify(hm, frame), "edit")
    pts = np.array([[3.0 + 0.02 * i, 2.5 + 0.02 * j, 0.6] for i in range(10) for j in range(10)])
    hm.fuse(pts, np.ones(len(pts), bool))
    got = planner.compute(hm, (5.0, 2.0), region)
    assert_same(got.terrain, planner.classifier.classify(hm, frame), "fuse")
    assert got.terrain.impassable[frame.cell_of(3.1, 2.6)[::-1]]
    other = hm.copy()  # another map object: a layer of its own
    assert_same(planner.compute(other, (5.0, 2.0), region).terrain, got.terrain, "copy")


def test_layer_serves_one_frame(robot: RobotSpec) -> None:
    hm = rough_map()
    layer = FineTerrainLayer(CostToGoPlanner(robot).classifier, hm)
    assert layer.serves(hm)
    assert not layer.serves(HeightMap(GridFrame((1.0, 0.0), 0.02, hm.shape), hm.heights_m, hm.state))


@pytest.mark.parametrize(("name", "regions"), [("office", 3), ("rough_terrain", 1)])
def test_each_cycle_of_a_run_equals_a_fresh_classification(name: str, regions: int) -> None:
    """In the first cycles of a deterministic run, each region's classes equal a from-scratch classify."""
    from bipedsim.execution.executive import Executive
    from bipedsim.execution.options import RunOptions
    from bipedsim.world import load_world

    ex = Executive(load_world(name), RunOptions().with_overrides({**DETERMINISTIC, "max_steps": 6}))
    planner = ex.costtogo
    compute = planner.compute
    checked: list[Any] = []

    def checked_compute(heightmap: HeightMap, goal_xy: tuple[float, float], region_xy: Any = None) -> Any:
        out = compute(heightmap, goal_xy, region_xy)
        frame = region_frame(heightmap.frame, planner.config.cell_size_m, region_xy)
        assert frame is not None
        assert_same(out.terrain, planner.classifier.classify(heightmap, frame), f"{name} call {len(checked)}")
        checked.append(region_xy)
        return out

    planner.compute = checked_compute  # type: ignore[method-assign]
    try:
        ex.run()
    finally:
        ex.close()
    assert len(checked) >= 5 and len(set(checked)) >= regions  # office: the region moves with the robot


def test_a_change_outside_the_tiles_read_so_far_is_seen_later(robot: RobotSpec) -> None:
    hm = rough_map()
    planner = CostToGoPlanner(robot)
    planner.compute(hm, (1.0, 1.0), (0.0, 0.0, 2.0, 2.0))
    hm.heights_m[150:160, 230:290] = 0.12  # far from the first region's tiles
    hm.version += 1
    planner.compute(hm, (1.0, 1.0), (0.0, 0.0, 2.1, 2.0))
    hm.heights_m[30:34, 250:290] = 0.5
    hm.version += 1
    region = (0.0, 0.0, 6.0, 4.0)
    frame = region_frame(hm.frame, planner.config.cell_size_m, region)
    assert frame is not None
    assert_same(planner.compute(hm, (1.0, 1.0), region).terrain, planner.classifier.classify(hm, frame))


def test_layer_on_a_tiled_map_equals_a_dense_classification(robot: RobotSpec) -> None:
    """A tiled map's layer (per-tile arrays, only written tiles compared) gives the dense map's classes."""
    from bipedsim.sensing.tiled_heightmap import TiledHeightMap

    dense = rough_map()
    dense.state[:, 250:] = UNKNOWN  # a strip never seen: tiles there stay unallocated
    dense.heights_m[:, 250:] = 0.0
    tiled = TiledHeightMap.empty((6.0, 4.0), 0.02, tile_cells=64)
    with tiled.edit((0, 0, 300, 200)) as w:
        w.heights_m[:], w.state[:] = dense.heights_m, dense.state
        w.version += 1
    assert tiled.tiles.allocated_box() == (0, 0, 256, 200)
    planner = CostToGoPlanner(robot)
    layer = FineTerrainLayer(planner.classifier, tiled)
    regions = ((0.31, 0.07, 4.0, 3.1), (0.0, 0.0, 6.0, 4.0), (1.234, 0.55, 5.9, 3.97))
    for region in regions:
        frame = region_frame(tiled.frame, planner.config.cell_size_m, region)
        assert frame is not None
        assert_same(layer.classes(tiled, frame), planner.classifier.classify(dense, frame), str(region))
    with tiled.edit((140, 90, 160, 110)) as w:
        w.heights_m[:], w.state[:] = np.float32(0.3), SURFACE
        w.version += 1
    dense.heights_m[90:110, 140:160], dense.state[90:110, 140:160] = np.float32(0.3), SURFACE
    assert layer.refresh(tiled) == (140, 90, 160, 110)
    for region in regions:
        frame = region_frame(tiled.frame, planner.config.cell_size_m, region)
        assert frame is not None
        assert_same(layer.classes(tiled, frame), planner.classifier.classify(dense, frame), f"after edit {region}")
