"""The footstep planner's body check: a stance whose body footprint meets a wall or a tall obstacle is infeasible."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest
from scipy import ndimage

from bipedsim.planning.footsteps import (
    FootstepConfig,
    FootstepPlanner,
    SearchBudget,
    Stance,
    TerrainConfig,
    body_is_clear,
)
from bipedsim.planning.footsteps.terrain import disc_footprint, disc_max_filter
from bipedsim.planning.heuristic import EuclideanHeuristic
from bipedsim.robot.spec import RobotSpec, load_robot
from bipedsim.sensing.heightmap import SURFACE, HeightMap


@pytest.fixture(scope="module")
def robot() -> RobotSpec:
    return load_robot()


def slot_map(slot_m: float, wall_y_m: tuple[float, float] = (0.0, 2.4)) -> HeightMap:
    """A 3.0 x 2.4 m floor cut by a 1 m tall, 0.1 m thick wall at x = 1.5 spanning ``wall_y_m``, with a slot
    ``slot_m`` wide centred at y = 1.2."""
    hm = HeightMap.empty((3.0, 2.4), 0.02)
    hm.state[:] = SURFACE
    c = hm.cell_size_m
    y0, y1 = wall_y_m
    hm.heights_m[int(round(y0 / c)):int(round(y1 / c)), int(round(1.45 / c)):int(round(1.55 / c))] = 1.0
    lo, hi = int(round((1.2 - slot_m / 2) / c)), int(round((1.2 + slot_m / 2) / c))
    hm.heights_m[lo:hi, int(round(1.45 / c)):int(round(1.55 / c))] = 0.0
    hm.version = 1
    return hm


def stance_midpoints(plan_start: Stance, footholds: tuple) -> list[tuple[float, float]]:  # type: ignore[type-arg]
    feet = {plan_start.left.side: plan_start.left, plan_start.right.side: plan_start.right}
    mids = []
    for f in footholds:
        feet[f.side] = f
        mids.append(((feet["left"].x_m + feet["right"].x_m) / 2, (feet["left"].y_m + feet["right"].y_m) / 2))
    return mids


def nearest_wall_m(hm: HeightMap, xy: tuple[float, float], above_m: float) -> float:
    """Distance from ``xy`` to the nearest cell centre higher than ``above_m`` [m]."""
    iy, ix = np.nonzero(hm.heights_m > above_m)
    cx, cy = hm.origin_xy[0] + (ix + 0.5) * hm.cell_size_m, hm.origin_xy[1] + (iy + 0.5) * hm.cell_size_m
    return float(np.min(np.hypot(cx - xy[0], cy - xy[1])))


def plan_through(hm: HeightMap, robot: RobotSpec, check_body: bool) -> tuple[Stance, tuple]:  # type: ignore[type-arg]
    cfg = FootstepConfig(window_m=None, heuristic_weight=1.5,
                         terrain=replace(TerrainConfig.strict_swing(), check_body=check_body))
    planner = FootstepPlanner(robot, cfg)
    start = Stance.initial(0.6, 1.2, 0.0, robot.stance_width_m, hm)
    goal = (2.4, 1.2)
    plan = planner.plan(hm, start, goal, EuclideanHeuristic(goal), budget=SearchBudget(expansions=400000))
    assert plan.reached_goal, plan.status
    return start, plan.footholds


def test_the_body_does_not_pass_through_a_slot_in_a_wall(robot: RobotSpec) -> None:
    # a 0.36 m slot: wide enough for both soles (0.28 m across), not for the 0.5 m wide body
    hm = slot_map(0.36, wall_y_m=(0.0, 1.8))
    start, feet_only = plan_through(hm, robot, check_body=False)
    closest_feet_only = min(nearest_wall_m(hm, m, 0.5) for m in stance_midpoints(start, feet_only))
    assert closest_feet_only < robot.body_radius_m  # without the check the body goes through the slot
    start, with_body = plan_through(hm, robot, check_body=True)
    mids = stance_midpoints(start, with_body)
    assert min(nearest_wall_m(hm, m, 0.5) for m in mids) > robot.body_radius_m - 1e-6
    assert max(y for _, y in mids) > 1.8  # round the wall's end, not through the slot


def test_a_stance_beside_a_step_it_can_climb_is_not_a_body_collision(robot: RobotSpec) -> None:
    hm = slot_map(0.0, wall_y_m=(0.0, 2.4))
    hm.heights_m[hm.heights_m > 0] = robot.max_step_up_m  # a step the feet may climb, not a wall
    hm.version += 1
    start = Stance.initial(1.35, 1.2, 0.0, robot.stance_width_m, hm)
    assert body_is_clear(hm, start.left, start.right, robot)
    hm.heights_m[hm.heights_m > 0] = robot.max_step_up_m + 0.05
    hm.version += 1
    assert not body_is_clear(hm, start.left, start.right, robot)


def test_a_box_body_is_turned_with_the_stance(robot: RobotSpec) -> None:
    boxed = replace(robot, body_box_m=(0.2, 0.6))  # narrow ahead, wide to the sides
    hm = slot_map(0.0, wall_y_m=(0.0, 2.4))
    facing = Stance.initial(1.2, 1.2, 0.0, robot.stance_width_m, hm)  # the wall 0.25 m ahead
    sideways = Stance.initial(1.2, 1.2, math.pi / 2, robot.stance_width_m, hm)  # the wall 0.25 m to its right
    assert body_is_clear(hm, facing.left, facing.right, boxed)
    assert not body_is_clear(hm, sideways.left, sideways.right, boxed)
    assert not body_is_clear(hm, facing.left, facing.right, robot)  # the 0.25 m disc touches it


@pytest.mark.parametrize("radius_m", [0.0, 0.02, 0.05, 0.07, 0.25, 0.2641, 0.37, 0.6])
def test_the_strip_disc_filter_equals_the_2d_filter(radius_m: float) -> None:
    rng = np.random.default_rng(3)
    values = rng.uniform(0, 1, (61, 47)).astype(np.float32)
    values[rng.random(values.shape) < 0.05] = -np.inf
    values[rng.random(values.shape) < 0.05] = 5.0  # walls
    for v in (values, values[:9, :], values[:, :3], values.astype(np.float64)):
        want = ndimage.maximum_filter(v, footprint=disc_footprint(radius_m, 0.02), mode="nearest")
        got = disc_max_filter(v, radius_m, 0.02)
        assert got.dtype == v.dtype and np.array_equal(got, want)


def test_the_robot_file_may_give_a_body_box(tmp_path: object) -> None:
    from pathlib import Path

    from bipedsim.errors import RobotSpecError
    from bipedsim.resources import resolve_robot

    src = Path(resolve_robot("biped"))
    folder = Path(str(tmp_path))
    text = src.read_text().replace(f"urdf: {load_robot().urdf_path.name}", f"urdf: {load_robot().urdf_path}")
    (folder / "boxed.yaml").write_text(text + "body_box: {length: 0.3, width: 0.5}\n")
    assert load_robot(folder / "boxed.yaml").body_box_m == (0.3, 0.5)
    (folder / "bad.yaml").write_text(text + "body_box: {length: -1, width: 0.5}\n")
    with pytest.raises(RobotSpecError, match="body_box.length"):
        load_robot(folder / "bad.yaml")
