"""``bipedsim.plan``: the full-knowledge plan of a world, the call ``bipedsim plan`` makes."""

from __future__ import annotations

import json
import math
from pathlib import Path

import pytest

import bipedsim
from bipedsim.cli import main as cli_main
from bipedsim.errors import OptionsError
from bipedsim.sensing.heightmap import HeightMap
from bipedsim.world import World


def test_plan_reaches_the_goal_of_the_terrain_corridor(terrain_world: World, terrain_truth: HeightMap) -> None:
    result = bipedsim.plan(terrain_world, heuristic="costtogo", budget_s=20.0, heightmap=terrain_truth)
    assert isinstance(result, bipedsim.WorldPlan)
    assert result.reached_goal and result.plan.steps > 10
    end = result.plan.midpoints_xy()[-1]
    assert math.dist(end, result.goal_xy) <= 0.3
    report = result.to_dict()
    assert report["complete"] is True and report["status"] == result.plan.status.value
    assert report["heuristic"] == "costtogo" and report["heuristic_s"] > 0
    assert len(report["footholds"]) == result.plan.steps
    assert report["goal"] == list(terrain_world.goal.position_xy)


def test_plan_caps_give_a_partial_plan(terrain_world: World, terrain_truth: HeightMap) -> None:
    result = bipedsim.plan(terrain_world, max_expansions=50, heightmap=terrain_truth)
    assert not result.reached_goal
    assert result.plan.expansions <= 60


@pytest.mark.parametrize("kwargs", [{"heuristic": "dijkstra"}, {"heuristic_weight": -1.0},
                                    {"heuristic_weight": math.nan}, {"budget_s": 0.0}, {"max_expansions": 0}])
def test_plan_refuses_bad_settings(terrain_world: World, terrain_truth: HeightMap, kwargs: dict[str, object]) -> None:
    with pytest.raises(OptionsError):
        bipedsim.plan(terrain_world, heightmap=terrain_truth, **kwargs)  # type: ignore[arg-type]


def test_the_command_writes_what_the_call_returns(tmp_path: Path, terrain_world: World,
                                                  terrain_truth: HeightMap) -> None:
    assert cli_main(["plan", "terrain", "--heuristic", "costtogo", "--out", str(tmp_path)]) == 0
    report = json.loads((tmp_path / "report.json").read_text())
    assert (tmp_path / "plan.png").stat().st_size > 0
    call = bipedsim.plan(terrain_world, heuristic="costtogo").to_dict()
    for key in ("planning_s", "load_s", "map_s", "heuristic_s", "search_s", "discarded_s"):  # timings
        report.pop(key), call.pop(key)
    assert report == json.loads(json.dumps(call))


def test_the_command_reports_a_bad_weight_in_one_line(capsys: pytest.CaptureFixture[str]) -> None:
    assert cli_main(["plan", "terrain", "--weight", "-2"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "heuristic_weight" in err[0]
