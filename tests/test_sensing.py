"""The raycast sensor: occlusion, range limit, agreement with ground truth, seeded noise."""

from __future__ import annotations

import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from bipedsim.errors import OptionsError
from bipedsim.sensing.heightmap import SIDE, SURFACE, UNKNOWN, HeightMap
from bipedsim.sensing.raycast import RaycastSensor, SensorConfig
from bipedsim.world import load_world
from bipedsim.world.scene import BuildingScene


@pytest.fixture(scope="module")
def office_scene():  # type: ignore[no-untyped-def]
    scene = BuildingScene.create(load_world("office"))
    yield scene
    scene.close()


def neighbourhood_range(truth: HeightMap) -> tuple[np.ndarray, np.ndarray]:
    """Per-cell min and max of the ground truth over the 3x3 neighbourhood."""
    from scipy.ndimage import maximum_filter, minimum_filter

    return minimum_filter(truth.heights_m, 3, mode="nearest"), maximum_filter(truth.heights_m, 3, mode="nearest")


def test_fused_map_agrees_with_ground_truth(terrain_scene: BuildingScene, terrain_truth: HeightMap) -> None:
    sensor = RaycastSensor(terrain_scene.client, SensorConfig(resolution_rad=math.radians(0.5)))
    hm = HeightMap.empty(terrain_scene.world.size_xy, 0.02)
    for x in (1.0, 3.0, 5.0, 7.5, 10.0):
        sensor.sense_into(hm, x, 2.0, 0.0)
    known = hm.known
    assert known.sum() > 20_000
    lo, hi = neighbourhood_range(terrain_truth)
    flat = lo == hi
    # away from height edges every known cell equals ground truth exactly
    assert np.abs(hm.heights_m - terrain_truth.heights_m)[known & flat].max() < 2e-3
    # on edge cells the sensed height lies within the ground truth of the neighbourhood
    edge = known & ~flat
    assert edge.any()
    assert (hm.heights_m[edge] >= lo[edge] - 2e-3).all() and (hm.heights_m[edge] <= hi[edge] + 2e-3).all()
    # cells seen only from the side never over-estimate: they are lower bounds
    side = hm.state == SIDE
    assert (hm.heights_m[side] <= hi[side] + 2e-3).all()


def test_occlusion_behind_wall(office_scene: BuildingScene) -> None:
    sensor = RaycastSensor(office_scene.client, SensorConfig(range_m=6.0))
    hm = HeightMap.empty(office_scene.world.size_xy, 0.05)
    # in the west hall looking south at the wall between the hall and office sw1 (wall at y = 10)
    sensor.sense_into(hm, 8.5, 11.0, -math.pi / 2)
    def rows(y0: float, y1: float) -> np.ndarray:
        return hm.state[round(y0 / 0.05):round(y1 / 0.05), round(8.0 / 0.05):round(9.0 / 0.05)]

    assert (rows(9.9, 10.1) != UNKNOWN).any(), "the wall face is seen"
    assert (rows(6.0, 9.85) == UNKNOWN).all(), "the floor behind the wall must stay unknown"
    assert (rows(10.4, 10.8) == SURFACE).mean() > 0.5


def test_range_limit(terrain_scene: BuildingScene) -> None:
    cfg = SensorConfig(range_m=2.0)
    sensor = RaycastSensor(terrain_scene.client, cfg)
    scan = sensor.scan(1.0, 2.0, 0.0)
    d = np.linalg.norm(scan.points_xyz - scan.origin_xyz, axis=1)
    assert d.max() <= cfg.range_m + 1e-6
    hm = HeightMap.empty(terrain_scene.world.size_xy, 0.02)
    sensor.sense_into(hm, 1.0, 2.0, 0.0)
    iy, ix = np.nonzero(hm.seen)
    xs, ys = hm.cell_centers()
    assert np.hypot(xs[ix] - 1.05, ys[iy] - 2.0).max() <= cfg.range_m + 0.05


def test_seeded_noise_is_reproducible_and_noisy(terrain_scene: BuildingScene) -> None:
    sensor = RaycastSensor(terrain_scene.client, SensorConfig(noise_std_m=0.01, dropout=0.1))
    a = sensor.scan(1.0, 2.0, 0.0, rng=np.random.default_rng(7))
    b = sensor.scan(1.0, 2.0, 0.0, rng=np.random.default_rng(7))
    c = sensor.scan(1.0, 2.0, 0.0, rng=np.random.default_rng(8))
    exact = RaycastSensor(terrain_scene.client).scan(1.0, 2.0, 0.0)
    np.testing.assert_array_equal(a.points_xyz, b.points_xyz)
    assert len(a.points_xyz) != len(c.points_xyz) or not np.array_equal(a.points_xyz, c.points_xyz)
    assert 0.8 * len(exact.points_xyz) < len(a.points_xyz) < 0.97 * len(exact.points_xyz)
    with pytest.raises(ValueError, match="Generator"):
        sensor.scan(1.0, 2.0, 0.0)


def test_latest_scan_clears_removed_obstacle(terrain_world) -> None:  # type: ignore[no-untyped-def]
    with BuildingScene.create(terrain_world, movable=["platform"]) as scene:
        sensor = RaycastSensor(scene.client)
        hm = HeightMap.empty(terrain_world.size_xy, 0.02)
        footprint = (slice(round(1.45 / 0.02), round(2.55 / 0.02)), slice(round(12.95 / 0.02), round(14.05 / 0.02)))
        sensor.sense_into(hm, 12.0, 2.0, 0.0)
        seen = hm.known[footprint]
        assert seen.mean() > 0.3 and np.allclose(hm.heights_m[footprint][seen], 0.1, atol=2e-3)
        scene.move_body(scene.obstacle_ids["platform"], (13.5, -5.0, 0.0), 0.0)
        sensor.sense_into(hm, 12.0, 2.0, 0.0)
        seen = hm.known[footprint]
        # stale cells were re-hit (now floor) or carved back to unknown by a ray flying beneath their old top;
        # a 0.1 m platform leaves at most a few edge cells that no ray passed low enough to clear
        stale = hm.heights_m[footprint] > 1e-3
        assert seen.mean() > 0.3 and stale.mean() < 0.02


def test_bad_sensor_config() -> None:
    with pytest.raises(OptionsError, match="range_m"):
        SensorConfig(range_m=0)
    with pytest.raises(OptionsError, match="dropout"):
        SensorConfig(dropout=1.5)


def test_sense_command_writes_png(tmp_path: Path) -> None:
    proc = subprocess.run([sys.executable, "-m", "bipedsim", "sense", "terrain", "--at", "1,2,0", "--out",
                           str(tmp_path)], capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    assert "rays cast:" in proc.stdout and "cells known:" in proc.stdout
    assert (tmp_path / "sensed.png").stat().st_size > 10_000
    bad = subprocess.run([sys.executable, "-m", "bipedsim", "sense", "terrain", "--at", "100,2,0"],
                         capture_output=True, text=True, timeout=120)
    assert bad.returncode == 2 and "outside" in bad.stderr and "Traceback" not in bad.stderr


def test_height_map_lies_on_a_grid_frame() -> None:
    from bipedsim.grid import GridFrame

    hm = HeightMap.empty((1.0, 0.5), 0.1, origin_xy=(-1.0, 2.0))
    assert hm.frame == GridFrame((-1.0, 2.0), 0.1, (5, 10))
    assert hm.origin_xy == (-1.0, 2.0) and hm.cell_size_m == 0.1 and hm.shape == (5, 10)
    hm.fuse(np.array([[-0.95, 2.05, 0.3], [5.0, 5.0, 1.0]]), np.array([True, True]))
    assert hm.state[0, 0] == SURFACE and hm.version == 1 and hm.changed_box == (0, 0, 1, 1)
    other = hm.copy()
    assert other.frame == hm.frame and other.version == hm.version and other.changed_box == hm.changed_box
    other.heights_m[0, 0] = 0.0
    assert hm.heights_m[0, 0] == pytest.approx(0.3)
    assert math.isnan(hm.height_at(np.array([[5.0, 5.0]]))[0])
    with pytest.raises(ValueError):
        HeightMap(GridFrame((0.0, 0.0), 0.1, (3, 3)), np.zeros((3, 4), np.float32), np.zeros((3, 4), np.uint8))
