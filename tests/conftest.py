"""Shared fixtures: bundled worlds, scenes and ground-truth maps, built once per test session."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import pytest

import bipedsim  # noqa: F401  (imports pybullet quietly)
from bipedsim.sensing.ground_truth import ground_truth_heightmap
from bipedsim.sensing.heightmap import HeightMap
from bipedsim.world import World, load_world
from bipedsim.world.scene import BuildingScene

REPO = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="session")
def terrain_world() -> World:
    return load_world("terrain")


@pytest.fixture(scope="session")
def terrain_scene(terrain_world: World) -> Iterator[BuildingScene]:
    scene = BuildingScene.create(terrain_world)
    yield scene
    scene.close()


@pytest.fixture(scope="session")
def terrain_truth(terrain_scene: BuildingScene) -> HeightMap:
    return ground_truth_heightmap(terrain_scene, 0.02)
