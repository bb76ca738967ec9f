"""Look-around scans: a robot that starts facing a wall pans its head, sees the floor behind it and turns round."""

from __future__ import annotations

import math

import numpy as np
import pytest

from bipedsim.errors import OptionsError
from bipedsim.execution.executive import Executive
from bipedsim.execution.options import RunOptions
from bipedsim.sensing.heightmap import UNKNOWN, HeightMap
from bipedsim.sensing.raycast import RaycastSensor, SensorConfig
from bipedsim.world import GraphSpec, Pose2D, Wall, World
from bipedsim.world.scene import BuildingScene

#: The room's inner corners [m] and its door in the east wall (y range) [m].
ROOM_X_M, ROOM_Y_M = (0.5, 3.5), (0.5, 3.5)
DOOR_Y_M = (1.6, 2.4)
#: The robot starts 0.7 m from the west wall, facing it (the door is behind it); the goal lies outside.
START_XY, START_YAW_RAD = (1.2, 2.0), math.pi
GOAL_XY = (5.0, 2.0)


def room_world() -> World:
    """A 3 x 3 m room with one door in its east wall, in a 6 x 4 m world; a route graph through the door."""
    (x0, x1), (y0, y1), (d0, d1) = ROOM_X_M, ROOM_Y_M, DOOR_Y_M
    walls = tuple(Wall(a, b, 0.2, 2.5) for a, b in (
        ((x0, y0), (x0, y1)), ((x0, y1), (x1, y1)), ((x0, y0), (x1, y0)),
        ((x1, y0), (x1, d0 - 0.1)), ((x1, d1 + 0.1), (x1, y1))))
    graph = GraphSpec(vertices={"room": (2.0, 2.0), "door": (x1, 2.0), "out": GOAL_XY},
                      edges=(("room", "door"), ("door", "out")))
    return World(name="room_facing_wall", size_xy=(6.0, 4.0), wall_height_m=2.5, wall_thickness_m=0.2,
                 walls=walls, obstacles=(), stairs=(), graph=graph, start=Pose2D(START_XY, START_YAW_RAD),
                 goal=Pose2D(GOAL_XY))


def deterministic(**overrides: object) -> RunOptions:
    return RunOptions().with_overrides({"footsteps.budget_expansions": 20000, **overrides})


def test_offsets_spread_over_a_full_turn() -> None:
    np.testing.assert_allclose(SensorConfig(look_around_scans=3).look_around_offsets_rad(),
                               [2 * math.pi / 3, -2 * math.pi / 3])
    np.testing.assert_allclose(SensorConfig(look_around_scans=4).look_around_offsets_rad(),
                               [math.pi / 2, -math.pi / 2, math.pi])
    assert SensorConfig(look_around_scans=1).look_around_offsets_rad().size == 0
    with pytest.raises(OptionsError, match="look_around_scans"):
        SensorConfig(look_around_scans=0)


def test_look_around_sees_the_floor_behind_the_robot() -> None:
    world = room_world()
    scene = BuildingScene.create(world)
    try:
        sensor = RaycastSensor(scene.client)
        forward_only, panned = (HeightMap.empty(world.size_xy, 0.02) for _ in range(2))
        x, y = START_XY
        sensor.sense_into(forward_only, x, y, START_YAW_RAD)
        sensor.sense_into(panned, x, y, START_YAW_RAD)
        scans = sensor.look_around_into(panned, x, y, START_YAW_RAD)
    finally:
        scene.close()
    assert len(scans) == 3
    # the fan origin turns with the head: forward_m along each panned heading
    for scan, offset in zip(scans, SensorConfig().look_around_offsets_rad(), strict=True):
        heading = START_YAW_RAD + offset
        np.testing.assert_allclose(scan.origin_xyz[:2], [x + 0.05 * math.cos(heading), y + 0.05 * math.sin(heading)])
    # floor 0.3-1.1 m behind the robot (towards the door; farther, the rays thin out as they do ahead)
    ix, iy = forward_only.cell_index(np.array([[x + d, y + s] for d in np.arange(0.3, 1.1, 0.1)
                                               for s in np.arange(-0.5, 0.5, 0.1)]))
    assert np.mean(forward_only.state[iy, ix] != UNKNOWN) < 0.05
    assert np.mean(panned.state[iy, ix] != UNKNOWN) > 0.95
    # to either side too
    ix, iy = panned.cell_index(np.array([[x + 0.3, y + s] for s in (-1.0, -0.8, 0.8, 1.0)]))
    assert np.all(panned.state[iy, ix] != UNKNOWN)


def test_robot_facing_the_wall_sees_behind_it_and_leaves_by_the_door() -> None:
    ex = Executive(room_world(), deterministic())
    try:
        report = ex.run()
    finally:
        ex.close()
    assert report.reached_goal, report.failure
    first = report.cycles[0]
    assert first.state == "looking around" and first.look_around_scans == 3
    assert report.escalations[0]["kind"] == "look_around" and report.escalations[0]["step"] == 0
    # it left by the door, which lay behind it (it may back out: the footstep set has backward steps, and with
    # the body check a turn in the room costs more than stepping backwards to the door)
    xs = [f[0] for f in report.footholds]
    assert xs[0] < 2.0 and max(xs) > 4.0


def test_without_look_around_the_robot_cannot_turn() -> None:
    ex = Executive(room_world(), deterministic(**{"sensor.look_around_scans": 1}))
    try:
        report = ex.run()
    finally:
        ex.close()
    assert not report.reached_goal
    assert all(c.look_around_scans == 0 for c in report.cycles)
    assert not any(e["kind"] == "look_around" for e in report.escalations)


def test_an_escalation_looks_around_when_the_start_did_not() -> None:
    # after the look-around the turn takes 5 steps and the walk out wiggles: with the default 6-step window
    # the route cost-to-go (lateral offset included) drops 0.28 m < 0.3 m and the only edge is blocked
    overrides = {"sensor.look_around_at_start": False, "monitor.window_steps": 7}
    ex = Executive(room_world(), deterministic(**overrides))
    try:
        report = ex.run()
    finally:
        ex.close()
    assert report.reached_goal, report.failure
    kinds = [e["kind"] for e in report.escalations]
    assert kinds[:2] == ["longer_search", "look_around"]
    looked = [c for c in report.cycles if c.look_around_scans]
    assert len(looked) >= 1 and looked[0].state == "looking around" and looked[0].step > 1


def test_restart_window_keeps_the_escalation_level() -> None:
    from bipedsim.execution.monitor import Escalation, ProgressMonitor
    from bipedsim.execution.options import MonitorOptions

    monitor = ProgressMonitor(MonitorOptions(window_steps=2, min_progress_m=0.3))
    assert [monitor.record(5.0) for _ in range(3)][-1] == Escalation.LONGER_SEARCH
    monitor.restart_window()
    assert monitor.level == 1 and monitor.progress_m() is None
    assert [monitor.record(5.0) for _ in range(2)] == [Escalation.NONE, Escalation.NONE]
    assert monitor.record(5.0) == Escalation.BLOCK_EDGE
