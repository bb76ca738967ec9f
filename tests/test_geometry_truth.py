"""The ground-truth height map rasterised from the geometry equals the raycast one (off footprint edges)."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
import trimesh
from PIL import Image

from bipedsim.resources import bundled_worlds
from bipedsim.sensing.geometry_truth import (
    boundary_cells,
    geometric_heightmap,
    truth_frame,
    unit_cylinder_ring,
    world_frame,
)
from bipedsim.sensing.ground_truth import ground_truth_heightmap
from bipedsim.sensing.heightmap import HeightMap
from bipedsim.world import World, load_world
from bipedsim.world.event_player import EventPlayer
from bipedsim.world.model import (
    GraphSpec,
    Heightfield,
    MoveObstacle,
    Obstacle,
    Pit,
    Pose2D,
    Ramp,
    RemoveObstacle,
    Stairs,
    Wall,
)
from bipedsim.world.scene import BuildingScene

#: Heights off the boundary cells agree within this [m].
HEIGHT_TOL_M = 1e-5
#: Boundary cells (module notes of geometry_truth) may be at most this fraction of a map (a floor plan on a
#: 0.05 m grid read at 0.02 m cells has every other grid line through cell centres: about 3 % of its cells).
MAX_BOUNDARY_FRACTION = 0.05


def assert_same_truth(world: World, geometric: HeightMap, raycast: HeightMap,
                      obstacles: list[Obstacle] | None = None) -> int:
    """Equal states everywhere and heights within HEIGHT_TOL_M, except on boundary cells; returns their count."""
    assert geometric.frame == raycast.frame
    edge = boundary_cells(world, geometric.frame, obstacles=obstacles)
    assert edge.mean() <= MAX_BOUNDARY_FRACTION, f"{edge.sum()} boundary cells"
    off = ~edge
    bad_state = (geometric.state != raycast.state) & off
    assert not bad_state.any(), f"{bad_state.sum()} cells differ in state, first {np.argwhere(bad_state)[:3]}"
    dz = np.abs(geometric.heights_m.astype(np.float64) - raycast.heights_m) > HEIGHT_TOL_M
    assert not (dz & off).any(), f"{(dz & off).sum()} heights differ, first {np.argwhere(dz & off)[:3]}"
    assert geometric.heights_m.dtype == np.float32 and geometric.state.dtype == np.uint8
    return int(edge.sum())


def both_maps(world: World, cell_size_m: float) -> tuple[HeightMap, HeightMap]:
    with BuildingScene.create(world, visuals=False) as scene:
        raycast = ground_truth_heightmap(scene, cell_size_m, method="raycast")
    return geometric_heightmap(world, cell_size_m), raycast


@pytest.mark.parametrize("name", [n for n in bundled_worlds() if n != "campus"])  # campus: see test_campus
def test_every_bundled_world_equals_its_raycast_map(name: str) -> None:
    world = load_world(name)
    for cell in (0.05, 0.03) if world.size_xy[0] * world.size_xy[1] > 50 else (0.02, 0.03):
        geometric, raycast = both_maps(world, cell)
        assert_same_truth(world, geometric, raycast)
        assert raycast.known.mean() > 0.9


def _mixed_world() -> World:
    """Every element type at awkward poses: yawed boxes and cylinders, a floating box, stones standing in
    overlapping pits, a pit reaching past the floor, down-and-up stairs, a yawed ramp starting in the air and
    one starting below the floor, a yawed heightfield."""
    rng = np.random.default_rng(7)
    obstacles = [Obstacle("box", (1.13, 1.37), (0.43, 0.21, 0.3), yaw_rad=0.41),
                 Obstacle("cylinder", (2.21, 0.83), (0.37, 0.37, 0.25), yaw_rad=0.2),
                 Obstacle("box", (1.6, 2.4), (0.5, 0.5, 0.1), base_z_m=0.6),
                 Obstacle("box", (4.31, 1.02), (0.2, 0.3, 0.25), yaw_rad=-0.3, base_z_m=-0.3),
                 Obstacle("cylinder", (4.73, 1.41), (0.16, 0.16, 0.31), base_z_m=-0.3)]
    pits = (Pit((4.5, 1.2), (1.1, 0.9), 0.3, yaw_rad=0.15), Pit((5.0, 1.7), (0.6, 0.6), 0.2),
            Pit((5.9, 0.3), (0.5, 0.9), 0.1))
    stairs = (Stairs((0.4, 3.1), 0.05, 0.8, 3, 0.07, 0.23, landing_m=0.4, down=True),)
    ramps = (Ramp((2.6, 3.1), (3.9, 3.6), 0.7, 0.12, base_z_m=0.05), Ramp((3.0, 2.0), (3.9, 2.1), 0.5, 0.2,
                                                                          base_z_m=-0.06))
    heights = rng.uniform(0.0, 0.08, (9, 13))
    fields = (Heightfield((1.3, 4.5), (1.7, 1.1), heights, yaw_rad=0.33),)
    walls = (Wall((0.0, 0.02), (6.0, 0.02), 0.04, 1.2), Wall((3.3, 4.0), (3.3, 5.13), 0.11, 0.9, extend_ends=False))
    return World("mixed", (6.005, 5.365), 1.2, 0.1, walls, tuple(obstacles), stairs, GraphSpec(), Pose2D((0.5, 0.5)),
                 Pose2D((5.5, 4.5)), ramps=ramps, pits=pits, heightfields=fields)


@pytest.mark.parametrize("cell", [0.02, 0.017, 0.05])
def test_every_element_type_equals_its_raycast_map(cell: float) -> None:
    world = _mixed_world()
    geometric, raycast = both_maps(world, cell)
    edge = assert_same_truth(world, geometric, raycast)
    assert edge > 0
    assert geometric.heights_m.min() == pytest.approx(-0.3) and geometric.heights_m.max() == pytest.approx(1.2)
    assert (geometric.state == 0).any()  # the floor ends before the last column and row


def test_cylinder_is_the_polygon_of_its_mesh() -> None:
    v = np.asarray(trimesh.creation.cylinder(radius=1.0, height=1.0, sections=32).vertices)
    rim = v[(v[:, 2] > 0) & (np.hypot(v[:, 0], v[:, 1]) > 0.5), :2]
    ring = unit_cylinder_ring()
    assert len(rim) == len(ring)
    assert np.abs(rim[:, None, :] - ring[None, :, :]).sum(axis=2).min(axis=1).max() < 1e-12


def _synthetic_floorplan(tmp_path: Path) -> World:
    rng = np.random.default_rng(3)
    pixels = np.full((70, 90), 254, np.uint8)
    pixels[0, :] = pixels[-1, :] = pixels[:, 0] = pixels[:, -1] = 0
    for _ in range(25):
        r, c = rng.integers(1, 60), rng.integers(1, 80)
        pixels[r:r + rng.integers(1, 9), c:c + rng.integers(1, 9)] = 0
    Image.fromarray(pixels).save(tmp_path / "plan.png")
    (tmp_path / "plan.yaml").write_text("image: plan.png\nresolution: 0.05\norigin: [-1.0, 2.0, 0.0]\nnegate: 0\n"
                                        "occupied_thresh: 0.65\nfree_thresh: 0.196\n")
    (tmp_path / "w.yaml").write_text("name: fp\nfloorplan: {ros_map: plan.yaml}\nstart: {position: [0.3, 0.3]}\n"
                                     "goal: {position: [4.0, 3.0]}\n")
    return load_world(tmp_path / "w.yaml")


def test_imported_floor_plan_equals_its_raycast_map(tmp_path: Path) -> None:
    world = _synthetic_floorplan(tmp_path)
    assert len(world.walls) > 20
    for cell in (0.02, 0.025):
        geometric, raycast = both_maps(world, cell)
        assert_same_truth(world, geometric, raycast)


def test_real_floor_plan_equals_its_raycast_map(tmp_path: Path) -> None:
    ros = Path("/work/shared/data/rosmaps/building_31.yaml")
    if not ros.exists():
        pytest.skip("the shared ROS maps are not available")
    (tmp_path / "w.yaml").write_text(f"name: b31\nfloorplan: {{ros_map: {ros}}}\nstart: {{position: [1, 1]}}\n"
                                     "goal: {position: [2, 2]}\n")
    world = load_world(tmp_path / "w.yaml")
    geometric, raycast = both_maps(world, 0.05)
    assert_same_truth(world, geometric, raycast)


def test_a_cell_box_is_the_same_window_of_the_whole_map() -> None:
    world = _mixed_world()
    whole = geometric_heightmap(world, 0.02)
    box = (37, 12, 201, 250)
    part = geometric_heightmap(world, 0.02, box)
    assert part.frame == whole.frame.window(box) and part.frame.origin_xy == pytest.approx((0.74, 0.24))
    np.testing.assert_array_equal(part.heights_m, whole.heights_m[12:250, 37:201])
    np.testing.assert_array_equal(part.state, whole.state[12:250, 37:201])
    clipped = geometric_heightmap(world, 0.02, (250, 200, 10_000, 10_000))
    assert clipped.frame == truth_frame(world, 0.02, (250, 200, whole.shape[1], whole.shape[0]))
    with pytest.raises(ValueError, match="does not overlap"):
        geometric_heightmap(world, 0.02, (5000, 0, 6000, 10))
    with BuildingScene.create(world, visuals=False) as scene:
        ray_part = ground_truth_heightmap(scene, 0.02, method="raycast", box=box)
    assert_same_truth(world, part, ray_part)


def test_scene_truth_follows_moved_and_removed_obstacles() -> None:
    base = load_world("office")
    moving = Obstacle("box", (3.0, 3.0), (0.4, 0.4, 0.3), id="crate")
    going = Obstacle("cylinder", (4.0, 3.0), (0.3, 0.3, 0.3), id="bin")
    events = (MoveObstacle(1.0, "crate", (5.13, 2.71), yaw_rad=0.7), RemoveObstacle(1.0, "bin"))
    world = World(base.name, base.size_xy, base.wall_height_m, base.wall_thickness_m, base.walls,
                  base.obstacles + (moving, going), base.stairs, base.graph, base.start, base.goal, events=events)
    with BuildingScene.create(world, visuals=False) as scene:
        EventPlayer(world.events, scene).apply_due(2.0)
        now = scene.standing_obstacles()
        geometric = ground_truth_heightmap(scene, 0.05)
        raycast = ground_truth_heightmap(scene, 0.05, method="raycast")
    crate = next(o for o in now if o.id == "crate")
    assert crate.center_xy == pytest.approx((5.13, 2.71)) and math.remainder(crate.yaw_rad - 0.7, 2 * math.pi) == \
        pytest.approx(0.0, abs=1e-9)
    assert_same_truth(world, geometric, raycast, now)
    ix, iy = geometric.frame.cell_of(5.13, 2.71)
    assert geometric.heights_m[iy, ix] == pytest.approx(0.3)
    ix, iy = geometric.frame.cell_of(4.0, 3.0)
    assert geometric.heights_m[iy, ix] == 0.0
    assert not np.array_equal(geometric.heights_m, geometric_heightmap(world, 0.05).heights_m)


def test_unknown_method_is_an_options_error() -> None:
    from bipedsim.errors import OptionsError

    with BuildingScene.create(_mixed_world(), visuals=False) as scene, pytest.raises(OptionsError, match="method"):
        ground_truth_heightmap(scene, 0.1, method="sonar")  # type: ignore[arg-type]


def test_world_frame_covers_the_floor() -> None:
    world = _mixed_world()
    frame = world_frame(world, 0.02)
    assert frame.shape == (269, 301) and frame.origin_xy == (0.0, 0.0)
