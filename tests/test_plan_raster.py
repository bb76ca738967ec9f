"""The quick ``plan.png``: the map's colours, the soles, the feet's path and the goal drawn into pixels."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from matplotlib import colormaps
from PIL import Image

import bipedsim
from bipedsim.cli import main as cli_main
from bipedsim.grid import GridFrame
from bipedsim.planning.world_plan import WorldPlan
from bipedsim.render import style
from bipedsim.render.plan_raster import MAX_SIDE_PX, plan_raster, write_png
from bipedsim.sensing.heightmap import SURFACE, HeightMap
from bipedsim.world import World


@pytest.fixture(scope="module")
def terrain_plan(terrain_world: World, terrain_truth: HeightMap) -> WorldPlan:
    return bipedsim.plan(terrain_world, heightmap=terrain_truth)


def _rgb(colour: tuple[float, float, float]) -> np.ndarray:
    return np.asarray([round(255 * c) for c in colour], np.uint8)


def _has(img: np.ndarray, colour: np.ndarray) -> int:
    return int(np.all(img == colour, axis=-1).sum())


def test_write_png_round_trips(tmp_path: Path) -> None:
    rng = np.random.default_rng(1)
    img = rng.integers(0, 256, (17, 33, 3), dtype=np.uint8)
    write_png(tmp_path / "x.png", img)
    assert np.array_equal(np.asarray(Image.open(tmp_path / "x.png").convert("RGB")), img)


def test_the_floor_colour_is_the_colour_map_bottom() -> None:
    want = colormaps[style.HEIGHT_CMAP](0.0, bytes=True)[:3]
    assert tuple(int(v) for v in _rgb(style.HEIGHT_CMAP_BOTTOM)) == tuple(int(v) for v in want)


def test_the_picture_shows_walls_soles_path_and_goal(terrain_plan: WorldPlan, terrain_truth: HeightMap) -> None:
    img = plan_raster(terrain_truth, terrain_plan.plan, 0.2, 0.1, terrain_plan.goal_xy)
    ny, nx = terrain_truth.shape
    assert img.dtype == np.uint8 and img.shape == (ny, nx, 3)  # 850 x 200 cells: one pixel per cell
    assert _has(img, _rgb(style.TALL)) > 0  # the 2 m walls
    for side in ("left", "right"):
        assert _has(img, _rgb(style.foot_colour(side))) > 10 * len(terrain_plan.plan.footholds) // 2
    assert _has(img, _rgb(style.GOAL)) > 20
    assert _has(img, np.array([255, 255, 255], np.uint8)) > 0  # the feet's path (and the start's stripes)
    # north up: the goal's star lies in the image row of its y, counted from the top
    gx, gy = terrain_plan.goal_xy
    x0, y0 = terrain_truth.origin_xy
    row, col = ny - 1 - int((gy - y0) / terrain_truth.cell_size_m), int((gx - x0) / terrain_truth.cell_size_m)
    assert np.array_equal(img[row, col], _rgb(style.GOAL))


def test_a_big_map_is_sampled_and_a_small_one_enlarged(terrain_plan: WorldPlan) -> None:
    big = HeightMap(GridFrame((0.0, 0.0), 0.02, (1500, 4000)), np.zeros((1500, 4000), np.float32),
                    np.full((1500, 4000), SURFACE, np.uint8))
    img = plan_raster(big, terrain_plan.plan, 0.2, 0.1, terrain_plan.goal_xy)
    assert max(img.shape[:2]) <= MAX_SIDE_PX and img.shape[:2] == (500, 1334)  # every 3rd cell
    small = HeightMap(GridFrame((0.0, 0.0), 0.02, (100, 150)), np.zeros((100, 150), np.float32),
                      np.full((100, 150), SURFACE, np.uint8))
    assert plan_raster(small, terrain_plan.plan, 0.2, 0.1, terrain_plan.goal_xy).shape[:2] == (500, 750)


def test_the_command_writes_the_picture_the_figure_or_none(tmp_path: Path) -> None:
    assert cli_main(["plan", "terrain", "--out", str(tmp_path / "quick")]) == 0
    quick = Image.open(tmp_path / "quick" / "plan.png")
    assert quick.size == (850, 200)
    assert cli_main(["plan", "terrain", "--figure", "--out", str(tmp_path / "figure")]) == 0
    assert Image.open(tmp_path / "figure" / "plan.png").size != quick.size  # axes, colour bar and legend
    assert cli_main(["plan", "terrain", "--no-picture", "--out", str(tmp_path / "none")]) == 0
    assert (tmp_path / "none" / "report.json").exists() and not (tmp_path / "none" / "plan.png").exists()
