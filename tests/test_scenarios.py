"""The MovingAI scenario runner: selection, bad files, worlds per scenario, interrupted and resumed tables, runs."""

from __future__ import annotations

import csv
import json
import math
from collections.abc import Iterator, Sequence
from pathlib import Path
from typing import Any

import pytest

from bipedsim.cli import main
from bipedsim.errors import MapError, OptionsError
from bipedsim.execution.options import RunOptions
from bipedsim.experiments.scenario_results import COLUMNS
from bipedsim.experiments.scenarios import ScenarioRun, run_scenarios, select_scenarios
from bipedsim.experiments.sweep_engines import Outcome
from bipedsim.experiments.sweep_spec import RunSpec
from bipedsim.maps.movingai import Scenario, read_movingai_map, read_scenarios
from bipedsim.maps.scenario_world import ScenarioMap

# 8 x 6 cells: two rooms joined by a one-cell door in column 4 (rows 2), open to the right room's top.
MAP = "type octile\nheight 6\nwidth 8\nmap\n@@@@@@@@\n@...@..@\n@......@\n@...@..@\n@...@..@\n@@@@@@@@\n"
SCEN = ("version 1\n"
        "0\tsmall.map\t8\t6\t1\t1\t6\t4\t5.82842712\n"
        "0\tsmall.map\t8\t6\t2\t4\t5\t1\t4.82842712\n"
        "0\tsmall.map\t8\t6\t1\t4\t2\t4\t1\n")


@pytest.fixture
def files(tmp_path: Path) -> tuple[Path, Path]:
    (tmp_path / "small.map").write_text(MAP)
    (tmp_path / "small.map.scen").write_text(SCEN)
    return tmp_path / "small.map.scen", tmp_path / "small.map"


def read_rows(directory: Path) -> list[dict[str, str]]:
    with (directory / "results.csv").open(encoding="utf-8") as f:
        return list(csv.DictReader(f))


def test_selection_ids_and_worlds(files: tuple[Path, Path]) -> None:
    scen, amap = files
    runs = select_scenarios(scen, amap, cell_size_m=0.5)
    assert [r.scenario.line for r in runs] == [2, 3, 4]
    assert [r.optimal_m for r in runs] == pytest.approx([2.91421356, 2.41421356, 0.5])
    long_ones = select_scenarios(scen, amap, cell_size_m=0.5, min_optimal_m=2.5)
    assert [r.scenario.line for r in long_ones] == [2]
    assert [r.scenario.line for r in select_scenarios(scen, amap, limit=2)] == [2, 3]
    again = select_scenarios(scen, amap, cell_size_m=0.5)
    assert [r.run_id for r in again] == [r.run_id for r in runs]  # stable
    other = select_scenarios(scen, amap, cell_size_m=0.5, options=RunOptions(seed=3))
    assert len({r.run_id for r in (*runs, *other)}) == 6
    assert runs[0].options() == RunOptions()
    tuned = select_scenarios(scen, amap, options=RunOptions().with_overrides({"footsteps.budget_expansions": 99}))
    assert dict(tuned[0].overrides) == {"footsteps.budget_expansions": 99}
    assert tuned[0].options().footsteps.budget_expansions == 99

    world = ScenarioMap(read_movingai_map(amap), 0.5).world(runs[0].scenario)
    assert world.start.position_xy == (0.75, 2.25)  # column 1, row 1 from the top of 6 rows, 0.5 m cells
    assert world.goal.position_xy == (3.25, 0.75)
    assert world.graph.auto and world.size_xy == (4.0, 3.0)
    assert sum(w.thickness_m * w.length_m for w in world.walls) == pytest.approx(0.25 * MAP.count("@"))


def _data_dir() -> Path:
    for d in (Path(__file__).resolve().parents[2] / "shared" / "data", Path("/work/shared/data")):
        if d.is_dir():
            return d
    pytest.skip("shared/data with the real maps is not available")


def test_octile_lengths_match_the_benchmark_and_start_faces_the_path() -> None:
    d = _data_dir() / "movingai"
    for stem in ("room-32-32-4", "room-64-64-8", "maze-32-32-2"):
        smap = ScenarioMap(read_movingai_map(d / f"{stem}.map"))
        for sc in read_scenarios(d / f"{stem}-random-1.scen")[::25]:
            assert smap.shortest_length_cells(sc) == pytest.approx(sc.optimal_length, abs=1e-6)
    rooms = ScenarioMap(read_movingai_map(d / "room-32-32-4.map"))
    sc = next(s for s in read_scenarios(d / "room-32-32-4-random-1.scen") if s.line == 10)
    # start (6, 25) in a 3x3 room whose only door is at (4, 26): face the cell beyond the door, (3, 26), 3 moves
    # down the path (world: 3 left, 1 down), not the goal (up-right)
    door_rad = math.atan2(-1.0, -3.0)
    assert rooms.start_heading_rad(sc) == pytest.approx(door_rad)
    world = rooms.world(sc)
    assert world.start.yaw_rad == pytest.approx(door_rad) and world.start.position_xy == (6.5, 6.5)


def test_start_heading_in_every_direction(files: tuple[Path, Path]) -> None:
    """The heading follows the shortest path whichever way it leaves the start (the graph is symmetric)."""
    _, amap = files
    smap = ScenarioMap(read_movingai_map(amap))
    for start, goal, expected_deg in (((6, 4), (1, 1), 135.0), ((1, 1), (3, 1), 0.0), ((3, 1), (1, 1), 180.0),
                                      ((1, 4), (1, 1), 90.0), ((1, 1), (1, 4), -90.0)):
        sc = Scenario(0, "small.map", (8, 6), start, goal, 0.0, 2)
        heading = math.degrees(smap.start_heading_rad(sc))
        assert heading == pytest.approx(expected_deg, abs=20.0), (start, goal, heading)


@pytest.mark.parametrize(("edit", "words"), [
    (lambda m, s: s.replace("version 1", "version 2"), "version 1"),
    (lambda m, s: s.replace("\t5.82842712\n", "\n"), "9 tab-separated"),
    (lambda m, s: s.replace("small.map\t8\t6\t2", "other.map\t8\t6\t2"), "not small.map"),
    (lambda m, s: s.replace("\t8\t6\t1\t1", "\t9\t6\t1\t1"), "9x6 map"),
    (lambda m, s: s.replace("\t1\t1\t6\t4", "\t0\t1\t6\t4"), "blocked"),
])
def test_bad_scenario_files_exit_2(files: tuple[Path, Path], capsys: pytest.CaptureFixture[str], edit: Any,
                                   words: str) -> None:
    scen, amap = files
    scen.write_text(edit(MAP, SCEN))
    with pytest.raises(MapError) as exc:
        select_scenarios(scen, amap)
    assert words in str(exc.value) and str(scen) in str(exc.value)
    assert main(["scenarios", str(scen), "--map", str(amap), "--out", str(scen.parent / "out")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and words in err and "Traceback" not in err
    assert not (scen.parent / "out").exists()


def test_bad_maps_and_options_exit_2(files: tuple[Path, Path], capsys: pytest.CaptureFixture[str]) -> None:
    scen, amap = files
    ragged = amap.with_name("ragged.map")
    ragged.write_text(MAP.replace("@...@..@\n@......@", "@...@..@\n@.....@"))
    cases = [(["--map", str(amap.with_name("none.map"))], "file not found"),
             (["--map", str(ragged)], "expected width 8"),
             (["--map", str(scen)], "expected a MovingAI .map"),
             (["--map", str(amap), "--min-optimal", "50"], "no scenario")]
    for extra, words in cases:
        assert main(["scenarios", str(scen), *extra]) == 2
        err = capsys.readouterr().err
        assert words in err and "Traceback" not in err, extra
    assert main(["scenarios", str(scen.with_name("none.scen")), "--map", str(amap)]) == 2
    assert "file not found" in capsys.readouterr().err
    with pytest.raises(SystemExit) as stop:
        main(["scenarios", str(scen), "--map", str(amap), "--jobs", "0"])
    assert stop.value.code == 2 and "at least 1" in capsys.readouterr().err
    with pytest.raises(OptionsError):
        select_scenarios(scen, amap, cell_size_m=0.0)


def _fake_report(run: ScenarioRun) -> dict[str, Any]:
    reached = run.scenario.line != 3
    return {"reached_goal": reached, "failure": None if reached else "max_steps", "steps": 10 * run.scenario.line,
            "path_length_m": 1.1 * run.optimal_m, "replans": 0, "wall_time_s": 0.1,
            "timing_ms": {p: {"median": 2.0, "p95": 3.0, "max": 4.0}
                          for p in ("sense", "costtogo", "footstep", "cycle")}}


class FakeEngine:
    """Yields a canned report per run; raises KeyboardInterrupt after ``interrupt_after`` runs."""

    name = "fake"

    def __init__(self, interrupt_after: int | None = None) -> None:
        self.interrupt_after = interrupt_after
        self.ran: list[str] = []

    def map(self, specs: Sequence[RunSpec]) -> Iterator[Outcome]:
        for spec in specs:
            if self.interrupt_after is not None and len(self.ran) == self.interrupt_after:
                raise KeyboardInterrupt
            assert isinstance(spec, ScenarioRun)
            self.ran.append(spec.run_id)
            if spec.scenario.line == 4:
                yield spec, None, "RuntimeError: boom"
            else:
                yield spec, _fake_report(spec), None


def test_interrupted_table_is_kept_and_resumed(files: tuple[Path, Path], tmp_path: Path) -> None:
    scen, amap = files
    runs = select_scenarios(scen, amap)
    out = tmp_path / "out"
    first = FakeEngine(interrupt_after=1)
    with pytest.raises(KeyboardInterrupt):
        run_scenarios(runs, out, first, {"map": "small.map"})
    rows = read_rows(out)
    assert [r["run_id"] for r in rows] == [runs[0].run_id] and tuple(rows[0]) == COLUMNS
    assert json.loads((out / "summary.json").read_text())["finished"] == 1

    second = FakeEngine()
    result = run_scenarios(runs, out, second, {"map": "small.map"})
    assert second.ran == [runs[1].run_id, runs[2].run_id]  # the finished row was kept, not run again
    assert result.kept == 1 and result.ran == 2
    rows = read_rows(out)
    assert [r["line"] for r in rows] == ["2", "3", "4"]
    assert [r["status"] for r in rows] == ["done", "done", "error"] and rows[2]["error"] == "RuntimeError: boom"
    assert float(rows[0]["ratio"]) == pytest.approx(1.1) and rows[1]["failure"] == "max_steps"
    s = result.summary
    assert (s["scenarios"], s["finished"], s["reached"], s["errors"]) == (3, 3, 1, 1)
    assert s["success_rate"] == pytest.approx(1 / 3, abs=1e-4) and s["median_ratio"] == pytest.approx(1.1)
    assert s["failures"] == {"max_steps": 1, "error": 1}

    third = FakeEngine()
    run_scenarios(runs, out, third, {"map": "small.map"})
    assert third.ran == [runs[2].run_id]  # only the error is retried


def test_real_scenarios_with_two_jobs(files: tuple[Path, Path], tmp_path: Path,
                                      capsys: pytest.CaptureFixture[str]) -> None:
    """Two short scenarios through the door, walked by the biped on two worker processes."""
    scen, amap = files
    out = tmp_path / "real"
    code = main(["scenarios", str(scen), "--map", str(amap), "--min-optimal", "2", "--jobs", "2",
                 "--budget-expansions", "5000", "--out", str(out)])
    stdout = capsys.readouterr().out
    assert code == 0, stdout
    rows = read_rows(out)
    assert [r["line"] for r in rows] == ["2", "3"]
    for r in rows:
        assert r["status"] == "done" and r["reached_goal"] == "true" and int(r["steps"]) > 10
        # Lower bound: straight line minus the 0.25 m goal tolerance, over the 8-connected optimum (line 3:
        # (sqrt(5) - 0.25) / (1 + sqrt(2)) = 0.82); these walks are only 2-3 m long.
        assert 0.8 < float(r["ratio"]) < 1.3 and float(r["footstep_ms_median"]) > 0
    s = json.loads((out / "summary.json").read_text())
    assert s["success_rate"] == 1.0 and s["deterministic"] and s["options"] == {"footsteps.budget_expansions": 5000}
    assert "small.map: 2/2 reached (100%), median ratio to optimal" in stdout
    assert main(["scenarios", str(scen), "--map", str(amap), "--min-optimal", "2", "--budget-expansions", "5000",
                 "--out", str(out)]) == 0
    assert "2 already done, 0 run" in capsys.readouterr().out


def test_progress_line() -> None:
    from bipedsim.commands.scenarios import ScenarioProgress

    bar = ScenarioProgress(4)
    bar({"reached_goal": "true"}, 1, 4)
    bar({"reached_goal": "false"}, 2, 4)
    assert bar.line().startswith("scenarios: 2/4 runs, 1 reached (")


def test_ray_scenarios_give_the_local_rows(files: tuple[Path, Path], tmp_path: Path,
                                           capsys: pytest.CaptureFixture[str]) -> None:
    """``--ray`` runs the same deterministic scenarios as Ray tasks (a local Ray here): the same table."""
    pytest.importorskip("ray")
    scen, amap = files
    common = ["scenarios", str(scen), "--map", str(amap), "--min-optimal", "2", "--budget-expansions", "5000"]
    assert main([*common, "--out", str(tmp_path / "local")]) == 0
    assert main([*common, "--ray", "--jobs", "2", "--out", str(tmp_path / "ray")]) == 0
    assert "run with Ray tasks" in capsys.readouterr().out
    keys = ("line", "status", "reached_goal", "steps", "path_m", "ratio")
    local, ray = read_rows(tmp_path / "local"), read_rows(tmp_path / "ray")
    assert [[r[k] for k in keys if k in r] for r in local] == [[r[k] for k in keys if k in r] for r in ray]


# 17 x 8 cells cropped from room-64-64-8 (columns 8-24, rows 56-63): two rooms, a one-cell door in column 8,
# row 2; the goal at the bottom of the left room lies behind the wall below the door.
DOOR_ROWS = ["@@@.@@@@@@@@@@@@@", "@.......@.......@", "................@", "@.......@........",
             "@.......@.......@", "@.......@.......@", "@.......@.......@", "@.......@.......@"]


def test_the_robot_goes_through_the_door_before_heading_for_the_goal_behind_the_wall(tmp_path: Path) -> None:
    """The subgoal stays on the door until the goal is in sight: heading for the goal from in front of the door
    took the robot down the wrong side of the (not yet sensed) wall, where no progress blocked the door."""
    from bipedsim.execution.executive import run

    path = tmp_path / "door.map"
    path.write_text("type octile\nheight 8\nwidth 17\nmap\n" + "\n".join(DOOR_ROWS) + "\n")
    smap = ScenarioMap(read_movingai_map(path))
    scenario = Scenario(0, "door.map", (17, 8), (12, 2), (7, 7), 10.0, 2)
    report = run(smap.world(scenario), RunOptions(seed=0).with_overrides({"footsteps.budget_expansions": 20000}))
    assert report.reached_goal and report.blocked_edges == [] and report.replans == 0
    assert report.path_length_m < 1.1 * scenario.optimal_length
    # the wall below the door is column 8 (x 8-9 m, y < 5 m): no foothold east of it down there
    assert not [f for f in report.footholds if f[0] > 9.0 and f[1] < 4.5]


def test_the_route_on_8room_line_54_goes_through_the_doors_not_round() -> None:
    """A 512 x 512 m map: the generated graph (0.256 m cells) and the floor paths (0.512 m) keep its 1 m doors."""
    from bipedsim.planning.route import Route, RoutePlanner

    d = _data_dir() / "movingai"
    smap = ScenarioMap(read_movingai_map(d / "8room_000.map"))
    sc = next(s for s in read_scenarios(d / "8room_000.map.scen") if s.line == 54)
    world = smap.world(sc)
    route = RoutePlanner(world, body_radius_m=0.25).plan(world.start.position_xy, world.goal.position_xy)
    assert isinstance(route, Route)
    assert route.length_m < 1.2 * sc.optimal_length  # the doors of the optimal path (90 m round them)
