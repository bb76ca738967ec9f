"""Sensing with range noise and sparse rays: per-cell fusion, gap filling, and whole runs that still arrive."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
import world_runs

from bipedsim.experiments import world_variants as wv
from bipedsim.planning.footsteps import Foothold, TerrainConfig, build_terrain_model, foothold_is_feasible
from bipedsim.robot.spec import load_robot
from bipedsim.sensing.heightmap import SIDE, SURFACE, UNKNOWN, HeightMap
from bipedsim.sensing.raycast import RaycastSensor, SensorConfig
from bipedsim.sensing.sparse_fill import fill_sparse_holes
from bipedsim.world import load_world
from bipedsim.world.scene import BuildingScene

#: Open floor of ``cluttered`` ahead of its start (1.5, 1.5), facing +x.
START_XY = (1.5, 1.5)


@pytest.fixture(scope="module")
def cluttered_scene():  # type: ignore[no-untyped-def]
    scene = BuildingScene.create(load_world("cluttered"))
    yield scene
    scene.close()


def feasible_fraction(hm: HeightMap, seed: int = 0) -> float:
    """Fraction of soles on the open floor 0.5-1.2 m ahead of the start that are feasible on ``hm``."""
    robot, rng = load_robot(), np.random.default_rng(seed)
    ok = []
    for _ in range(150):
        x, y = START_XY[0] + rng.uniform(0.5, 1.2), START_XY[1] + rng.uniform(-0.6, 0.6)
        ok.append(foothold_is_feasible(hm, Foothold(x, y, 0.0, rng.uniform(-0.5, 0.5), "left"), robot))
    return float(np.mean(ok))


def sensed_map(scene: BuildingScene, config: SensorConfig, scans: int, seed: int = 3) -> HeightMap:
    sensor, rng = RaycastSensor(scene.client, config), np.random.default_rng(seed)
    hm = HeightMap.empty(scene.world.size_xy, 0.02)
    for _ in range(scans):
        sensor.sense_into(hm, START_XY[0], START_XY[1], 0.0, 0.0, rng)
    return hm


def test_noisy_scans_of_flat_floor_give_feasible_footholds(cluttered_scene: BuildingScene) -> None:
    exact = sensed_map(cluttered_scene, SensorConfig(), 1)
    noisy = sensed_map(cluttered_scene, SensorConfig(noise_std_m=0.01), 3)
    assert feasible_fraction(exact) > 0.4
    # with the highest hit per cell, the latest scan winning and a fixed support tolerance, 1 % were feasible
    assert feasible_fraction(noisy) > 0.8
    floor = noisy.known & exact.known
    err = np.abs(noisy.heights_m[floor] - exact.heights_m[floor])
    assert np.median(err) < 0.004 and np.quantile(err, 0.99) < 0.02
    assert (noisy.state[exact.state == SURFACE] != SIDE).mean() > 0.999
    # exact maps carry no variance and keep the configured support tolerance
    assert not exact.variance_m2.any()
    model = build_terrain_model(exact, (0, 0, 200, 200), load_robot(), TerrainConfig())
    assert model.support_tol_m == TerrainConfig().support_tol_m


def test_repeated_noisy_hits_converge_and_a_change_still_wins() -> None:
    hm = HeightMap.empty((1.0, 1.0), 0.1)
    rng = np.random.default_rng(0)
    cell = np.array([[0.55, 0.55]])
    for _ in range(50):
        hm.fuse(np.column_stack([cell, rng.normal(0.2, 0.01, (1, 1))]), np.array([True]), 1e-4)
    assert abs(hm.heights_m[5, 5] - 0.2) < 0.006
    assert hm.variance_m2[5, 5] == pytest.approx(1e-4 / 50, rel=1e-3)
    hm.fuse(np.array([[0.55, 0.55, 0.0]]), np.array([True]), 1e-4)  # the box has gone: far outside the gate
    assert hm.heights_m[5, 5] == 0.0 and hm.variance_m2[5, 5] == pytest.approx(1e-4)
    # exact hits: highest hit of the scan, latest scan wins
    hm.fuse(np.array([[0.15, 0.15, 0.1], [0.15, 0.16, 0.3]]), np.array([True, True]))
    assert hm.heights_m[1, 1] == pytest.approx(0.3)
    hm.fuse(np.array([[0.15, 0.15, 0.1]]), np.array([True]))
    assert hm.heights_m[1, 1] == pytest.approx(0.1)


def lattice_of_hits(step: int, n: int = 41, height_m: float = 0.0) -> HeightMap:
    hm = HeightMap.empty((n * 0.02, n * 0.02), 0.02)
    hm.state[::step, ::step] = SURFACE
    hm.heights_m[::step, ::step] = height_m
    return hm


def test_gap_filling_between_sparse_hits() -> None:
    hm = lattice_of_hits(5)
    assert fill_sparse_holes(hm, 0.1) > 0
    inner = hm.state[5:36, 5:36]
    assert (inner == SURFACE).all()
    # an obstacle top hit in the gap, or a face seen there, leaves the gaps around it unknown
    for mark in ("top", "side"):
        hm = lattice_of_hits(5)
        if mark == "top":
            hm.heights_m[20, 20] = 0.1
        else:
            hm.state[18, 18], hm.heights_m[18, 18] = SIDE, 0.3
        fill_sparse_holes(hm, 0.1)
        assert (hm.state[16:23, 16:23] == UNKNOWN).sum() > 30
    # nothing is filled beyond the last hit (the frontier stays unknown), nor with too small a radius
    hm = lattice_of_hits(5)
    hm.state[:, 21:] = UNKNOWN
    fill_sparse_holes(hm, 0.1)
    assert (hm.state[:, 21:] == UNKNOWN).all()
    assert fill_sparse_holes(lattice_of_hits(5), 0.02) == 0


def test_four_degree_rays_give_feasible_footholds(cluttered_scene: BuildingScene) -> None:
    sparse = SensorConfig(resolution_rad=math.radians(4.0))
    assert feasible_fraction(sensed_map(cluttered_scene, sparse, 1)) > 0.3
    off = SensorConfig(resolution_rad=math.radians(4.0), gap_fill_radius_m=0.0)
    assert feasible_fraction(sensed_map(cluttered_scene, off, 1)) == 0.0
    assert SensorConfig().gap_fill_radius_for(0.02) == 0.0  # 1 degree: one-cell holes only, as before


@pytest.mark.parametrize("overrides", [{"sensor.noise_std_m": 0.03}, {"sensor.resolution_rad": math.radians(4.0)}],
                         ids=["noise_0.03", "rays_4deg"])
def test_short_run_with_poor_sensing_reaches_goal_on_feasible_footholds(tmp_path: Path,
                                                                        overrides: dict[str, float]) -> None:
    doc = wv.with_start_goal(wv.world_document("cluttered"), "cluttered_short", START_XY, (6.5, 1.5))
    path = tmp_path / "cluttered_short.yaml"
    wv.write_world(doc, path)
    out = world_runs.run_checked(str(path), {"seed": 5, **overrides})
    assert out["report"]["reached_goal"], out["report"].get("failure")
    assert out["violations"] == []
