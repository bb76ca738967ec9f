"""World events: parsing and validation, the event player, goal changes, temporary blockages, and footholds
never landing on an obstacle that appeared in front of the robot."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from bipedsim.errors import WorldSpecError
from bipedsim.execution.executive import Executive
from bipedsim.execution.options import RunOptions
from bipedsim.execution.report import CycleRecord, RunReport
from bipedsim.robot.biped import BipedPose
from bipedsim.sensing.rays import cast_rays
from bipedsim.specio import SpecReader
from bipedsim.world import (
    AddObstacle,
    GoalChange,
    MoveObstacle,
    RemoveObstacle,
    World,
    footprint_contains,
    load_world,
    parse_world,
)
from bipedsim.world.event_player import EventPlayer
from bipedsim.world.scene import BuildingScene

CORRIDOR = """\
name: corridor
size: [10.0, 3.0]
walls:
  - [[0, 0], [10, 0]]
  - [[10, 0], [10, 3]]
  - [[10, 3], [0, 3]]
  - [[0, 3], [0, 0]]
obstacles:
  - {shape: box, center: [8.0, 0.6], size: [0.4, 0.4, 0.5], id: cart}
graph:
  vertices: {west: [1.0, 1.5], east: [9.0, 1.5]}
  edges: [[west, east]]
start: {position: [1.0, 1.5], yaw: 0.0}
goal: {position: [8.5, 1.5]}
"""


def _world(text: str, tmp_path: Path) -> World:
    path = tmp_path / "w.yaml"
    path.write_text(text)
    return parse_world(SpecReader.from_file(path, WorldSpecError))


def _with_events(events: str) -> str:
    return CORRIDOR + "events:\n" + events


def _options(**kw: Any) -> RunOptions:
    o = {"footsteps.budget_expansions": 3000, "seed": 1, **kw}
    return RunOptions().with_overrides(o)


def _ground_z(client: int, x: float, y: float) -> float:
    hits = cast_rays(client, np.array([[x, y, 5.0]]), np.array([[x, y, -0.05]]))
    return float(hits.position[0, 2]) if hits.hit[0] else 0.0


# ----- parsing -----------------------------------------------------------------------------------------------

def test_parse_all_kinds(tmp_path: Path) -> None:
    w = _world(_with_events(
        "  - {at: 20.0, add: {shape: box, center: [5.0, 1.2], size: [0.6, 1.0, 1.7]}, id: crowd}\n"
        "  - {at: 80.0, remove: crowd}\n"
        "  - {at: 30.0, move: cart, to: [6.0, 2.0], yaw: 0.5}\n"
        "  - {at: 45.0, goal: {position: [5.0, 2.0]}}\n"), tmp_path)
    kinds = [type(e) for e in w.events]
    assert kinds == [AddObstacle, RemoveObstacle, MoveObstacle, GoalChange]
    add = w.events[0]
    assert isinstance(add, AddObstacle) and add.obstacle.id == "crowd" and add.at_s == 20.0
    move = w.events[2]
    assert isinstance(move, MoveObstacle) and move.to_xy == (6.0, 2.0) and move.yaw_rad == 0.5
    goal = w.events[3]
    assert isinstance(goal, GoalChange) and goal.goal.position_xy == (5.0, 2.0)
    assert w.max_height_m >= 1.7
    assert load_world("temporary_blockage").events and len(load_world("moving_goal").events) == 2


@pytest.mark.parametrize("events, key, words", [
    ("  - {at: -1.0, remove: cart}\n", "events[0].at", "negative"),
    ("  - {at: 1.0, explode: cart}\n", "events[0].explode", "unknown key"),
    ("  - {at: 1.0}\n", "events[0]", "exactly one"),
    ("  - {at: 1.0, remove: cart, goal: {position: [1, 1]}}\n", "events[0]", "exactly one"),
    ("  - {at: 1.0, remove: ghost}\n", "events[0].remove", "unknown obstacle id 'ghost'"),
    ("  - {at: 1.0, move: crowd, to: [1, 1]}\n"
     "  - {at: 5.0, add: {shape: box, center: [5, 1], size: [1, 1, 1]}, id: crowd}\n",
     "events[0].move", "unknown obstacle id 'crowd'"),
    ("  - {at: 1.0, remove: cart}\n  - {at: 2.0, move: cart, to: [1, 1]}\n", "events[1].move", "unknown"),
    ("  - {at: 1.0, add: {shape: box, center: [5, 1], size: [1, 1, 1]}, id: cart}\n", "events[0].id",
     "already present"),
    ("  - {at: 1.0, goal: {position: [50, 1]}}\n", "events[0].goal.position", "outside"),
    ("  - {at: 1.0, remove: cart, to: [1, 1]}\n", "events[0].to", "not a key of a remove event"),
    ("  - {at: 1.0, move: cart}\n", "events[0].to", "required"),
])
def test_validation_errors_name_key_and_line(tmp_path: Path, events: str, key: str, words: str) -> None:
    with pytest.raises(WorldSpecError) as err:
        _world(_with_events(events), tmp_path)
    assert err.value.key == key
    assert words in str(err.value)
    first_event_line = CORRIDOR.count("\n") + 2
    assert err.value.line is not None and err.value.line >= first_event_line


# ----- the player --------------------------------------------------------------------------------------------

def test_player_applies_events_when_their_time_is_reached(tmp_path: Path) -> None:
    w = _world(_with_events(
        "  - {at: 2.0, add: {shape: box, center: [5.0, 1.5], size: [0.6, 0.6, 1.2]}, id: crowd}\n"
        "  - {at: 4.0, move: crowd, to: [3.0, 2.0]}\n"
        "  - {at: 6.0, remove: crowd}\n"), tmp_path)
    with BuildingScene.create(w) as scene:
        player = EventPlayer(w.events, scene)
        assert player.apply_due(1.9) == []
        assert _ground_z(scene.client, 5.0, 1.5) == pytest.approx(0.0, abs=1e-3)
        applied = player.apply_due(2.0)
        assert [a.event.kind for a in applied] == ["add"] and applied[0].applied_at_s == 2.0
        assert _ground_z(scene.client, 5.0, 1.5) == pytest.approx(1.2, abs=1e-3)
        assert "crowd" in player.obstacles
        assert [a.event.kind for a in player.apply_due(5.0)] == ["move"]
        assert _ground_z(scene.client, 5.0, 1.5) == pytest.approx(0.0, abs=1e-3)
        assert _ground_z(scene.client, 3.0, 2.0) == pytest.approx(1.2, abs=1e-3)
        assert player.obstacles["crowd"].center_xy == (3.0, 2.0)
        applied = player.apply_due(100.0)
        assert [a.event.kind for a in applied] == ["remove"]
        assert applied[0].to_json() == {"at_s": 6.0, "applied_at_s": 100.0, "kind": "remove", "id": "crowd"}
        assert _ground_z(scene.client, 3.0, 2.0) == pytest.approx(0.0, abs=1e-3)
        assert player.pending == () and "crowd" not in player.obstacles


def test_executive_applies_event_at_the_cycle_that_passes_its_time(tmp_path: Path) -> None:
    w = _world(_with_events("  - {at: 2.5, move: cart, to: [8.0, 2.4]}\n"), tmp_path)
    ex = Executive(w, _options(max_steps=5))
    try:
        ex.start()
        for _ in range(3):
            ex.cycle()
            assert ex.report.events == []
        ex.cycle()  # starts at 3.0 s, the first cycle time past 2.5 s
        assert ex.report.events == [{"at_s": 2.5, "applied_at_s": 3.0, "kind": "move", "id": "cart",
                                     "to_xy": [8.0, 2.4], "yaw_rad": 0.0}]
    finally:
        ex.close()


# ----- runs ----------------------------------------------------------------------------------------------------

def test_moving_goal_reaches_the_last_goal() -> None:
    world = load_world("moving_goal")
    ex = Executive(world, _options())
    try:
        report = ex.run()
    finally:
        ex.close()
    last = world.events[-1]
    assert isinstance(last, GoalChange)
    assert report.reached_goal, report.failure
    assert report.goal_xy == list(last.goal.position_xy)
    assert [e["kind"] for e in report.events] == ["goal", "goal"]
    assert [e["applied_at_s"] for e in report.events] == [12.0, 30.0]
    assert sum(e["kind"] == "goal_change" for e in report.escalations) == 2
    mid = ((report.footholds[-1][0] + report.footholds[-2][0]) / 2,
           (report.footholds[-1][1] + report.footholds[-2][1]) / 2)
    assert math.dist(mid, last.goal.position_xy) <= RunOptions().footsteps.goal_tolerance_m + 1e-6


def _run(world: World, options: RunOptions) -> RunReport:
    ex = Executive(world, options)
    try:
        return ex.run()
    finally:
        ex.close()


def test_temporary_blockage_expiry_comes_back_and_is_shorter() -> None:
    world = load_world("temporary_blockage")
    # with the look-around at the start the robot rounds the first corner without stalling and reaches the
    # crowd only as it leaves (35 s); without it, it stalls in front of the crowd, as the world means it to
    late = {"sensor.look_around_at_start": False}
    never = _run(world, _options(**late))
    expiry = _run(world, _options(**late, **{"route.expiry_s": 20.0}))
    assert never.reached_goal and expiry.reached_goal, (never.failure, expiry.failure)
    assert never.edge_history and expiry.edge_history
    assert all(e["retried_at_s"] is None for e in never.edge_history)
    retried = [e for e in expiry.edge_history if e["retried_at_s"] is not None]
    assert retried, expiry.edge_history
    first = retried[0]
    assert first["retried_at_s"] >= first["expires_at_s"] >= first["blocked_at_s"]
    assert first["cleared_at_s"] is not None and first["cleared_at_s"] >= first["retried_at_s"]
    assert expiry.steps < never.steps and expiry.sim_time_s < never.sim_time_s
    assert [e["kind"] for e in expiry.events] == ["add", "remove"]


def test_obstacle_added_in_front_is_never_stepped_on(tmp_path: Path) -> None:
    w = _world(_with_events(
        "  - {at: 3.0, add: {shape: box, center: [2.4, 1.2], size: [0.4, 1.4, 0.5]}, id: crate}\n"), tmp_path)
    seen: list[tuple[float, list[Any]]] = []

    def check(ex: Executive, record: CycleRecord, poses: list[BipedPose]) -> None:
        if record.executed is None:
            return
        x, y, z, yaw, _side = record.executed
        # the scene as it is at this step: the footholds' ground truth and the obstacles then present
        assert _ground_z(ex.client, x, y) == pytest.approx(z, abs=0.02)
        hl, hw = ex.robot.foot_length_m / 2, ex.robot.foot_width_m / 2
        c, s = math.cos(yaw), math.sin(yaw)
        for obstacle in ex.dynamic.player.obstacles.values():
            for u, v in ((0.0, 0.0), (hl, hw), (hl, -hw), (-hl, hw), (-hl, -hw)):
                assert not footprint_contains(obstacle, x + c * u - s * v, y + s * u + c * v), \
                    (record.step, record.executed, obstacle)
        seen.append((record.sim_time_s, record.executed))

    ex = Executive(w, _options(max_steps=60), observers=[check])
    try:
        report = ex.run()
    finally:
        ex.close()
    assert [e["kind"] for e in report.events] == ["add"]
    after = [f for t, f in seen if t > 3.0]
    assert len(after) >= 10
    assert any(f[0] > 2.6 for f in after), "the robot got past the crate"
