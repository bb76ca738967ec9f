"""The PyBullet building and its ground-truth height map against the analytic heights of the YAML geometry."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pybullet as p

from bipedsim.sensing.ground_truth import ground_truth_heightmap
from bipedsim.sensing.heightmap import HeightMap
from bipedsim.world import World, load_world
from bipedsim.world.building import stairs_height_at
from bipedsim.world.model import Obstacle
from bipedsim.world.scene import BuildingScene, split_mesh


def analytic_heights(world: World, xy: np.ndarray) -> np.ndarray:
    """Height of the YAML geometry at points (n, 2): floor 0, wall tops, box/cylinder tops, stair treads."""
    h = np.zeros(len(xy))
    for w in world.walls:
        a, b = np.array(w.start_xy), np.array(w.end_xy)
        d = (b - a) / np.linalg.norm(b - a)
        rel = xy - a
        along = rel @ d
        across = rel @ np.array([-d[1], d[0]])
        inside = (along >= -w.thickness_m / 2) & (along <= w.length_m + w.thickness_m / 2)
        inside &= np.abs(across) <= w.thickness_m / 2
        h = np.where(inside, np.maximum(h, w.height_m), h)
    for o in world.obstacles:
        rel = xy - np.array(o.center_xy)
        if o.shape == "box":
            c, s = math.cos(o.yaw_rad), math.sin(o.yaw_rad)
            u, v = rel @ np.array([c, s]), rel @ np.array([-s, c])
            inside = (np.abs(u) <= o.size_xyz[0] / 2) & (np.abs(v) <= o.size_xyz[1] / 2)
        else:
            inside = np.hypot(rel[:, 0], rel[:, 1]) <= o.radius_m
        h = np.where(inside, np.maximum(h, o.top_z_m), h)
    for s in world.stairs:
        t = stairs_height_at(s, xy)
        h = np.where(np.isnan(t), h, np.maximum(h, np.nan_to_num(t)))
    return h


def interior_mask(hm: HeightMap, world: World) -> tuple[np.ndarray, np.ndarray]:
    """Cell centres and a mask of cells whose 3x3 analytic neighbourhood is flat (away from edges)."""
    xs, ys = hm.cell_centers()
    gx, gy = np.meshgrid(xs, ys)
    pts = np.stack([gx.ravel(), gy.ravel()], axis=1)
    c = hm.cell_size_m
    ref = analytic_heights(world, pts)
    flat = np.ones(len(pts), bool)
    for dx in (-c, 0, c):
        for dy in (-c, 0, c):
            flat &= np.isclose(analytic_heights(world, pts + (dx, dy)), ref)
    return ref.reshape(hm.shape), flat.reshape(hm.shape)


def test_ground_truth_matches_analytic_terrain(terrain_world: World, terrain_truth: HeightMap) -> None:
    ref, flat = interior_mask(terrain_truth, terrain_world)
    assert terrain_truth.known.all()
    err = np.abs(terrain_truth.heights_m - ref)
    assert flat.mean() > 0.9
    assert err[flat].max() < 1e-3
    # stair treads, the bar and the platform are all present
    for h in (0.08, 0.16, 0.24, 0.32, 0.1, 2.0):
        assert np.isclose(terrain_truth.heights_m, h, atol=1e-3).any(), h


def test_ground_truth_office_coarse() -> None:
    world = load_world("office")
    with BuildingScene.create(world) as scene:
        hm = ground_truth_heightmap(scene, 0.1)
    ref, flat = interior_mask(hm, world)
    assert np.abs(hm.heights_m - ref)[flat].max() < 1e-3
    assert np.isclose(hm.heights_m, 2.5).sum() > 1000  # walls


def test_two_scenes_in_one_process_are_independent() -> None:
    a = BuildingScene.create(load_world("trap"))
    b = BuildingScene.create(load_world("terrain"))
    try:
        assert a.client != b.client
        ha, hb = ground_truth_heightmap(a, 0.1), ground_truth_heightmap(b, 0.1)
        assert ha.shape != hb.shape
        assert np.isclose(ha.heights_m, 1.0).any() and not np.isclose(hb.heights_m, 1.0).any()
    finally:
        a.close()
        b.close()
    assert not p.isConnected(a.client)


def test_split_mesh_respects_vertex_limit() -> None:
    import trimesh

    boxes = trimesh.util.concatenate([trimesh.creation.box((0.1, 0.1, 0.1)).apply_translation((i, 0, 0))
                                      for i in range(300)])
    pieces = split_mesh(boxes, max_vertices=500)
    assert all(len(pc.vertices) <= 500 for pc in pieces)
    assert sum(len(pc.faces) for pc in pieces) == len(boxes.faces)


def test_moved_obstacle_is_seen_at_once(terrain_world: World) -> None:
    with BuildingScene.create(terrain_world, movable=["platform"]) as scene:
        body = scene.obstacle_ids["platform"]
        scene.move_body(body, (5.0, 1.0, 0.0), 0.0)
        hm = ground_truth_heightmap(scene, 0.05)
        assert np.isclose(hm.height_at(np.array([[5.0, 1.0]]))[0], 0.1)
        assert abs(hm.height_at(np.array([[13.5, 2.0]]))[0]) < 1e-6


def test_merged_obstacles_cast_the_same_rays_as_one_body_each(terrain_world: World) -> None:
    """Obstacles that stay put are merged into one mesh; a sensor sees the same heights as with a body each."""
    extra = (Obstacle("cylinder", (9.0, 3.0), (0.4, 0.4, 0.3), yaw_rad=0.3, id="drum"),
             Obstacle("box", (10.5, 1.0), (0.5, 0.3, 0.2), yaw_rad=0.6, base_z_m=0.05, id="crate"))
    world = replace(terrain_world, obstacles=terrain_world.obstacles + extra)
    names = [o.id for o in world.obstacles if o.id is not None]
    with BuildingScene.create(world) as merged, BuildingScene.create(world, movable=names) as separate:
        assert not merged.obstacle_bodies and len(separate.obstacle_bodies) == len(names)
        a, b = ground_truth_heightmap(merged, 0.05), ground_truth_heightmap(separate, 0.05)
        assert np.array_equal(a.known, b.known)
        assert np.allclose(a.heights_m[a.known], b.heights_m[b.known], atol=1e-9)
