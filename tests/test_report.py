"""The typed run report: a run's report read back, reports of bipedsim 0.1.0, malformed reports."""

from __future__ import annotations

import copy
import json
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from bipedsim.errors import ReportError
from bipedsim.execution.report import CycleRecord, ReportSummary, RunReport, foot_midpoints_xy, polyline_length_m
from bipedsim.planning.footsteps import Foothold

#: A report as bipedsim 0.1.0 wrote it (``bipedsim run trap --budget-expansions 5000 --max-steps 8``).
OLD_REPORT = Path(__file__).parent / "fixtures" / "report_0_1_0_trap.json"


@pytest.fixture(scope="module")
def run_report() -> RunReport:
    from bipedsim.execution.executive import run
    from bipedsim.execution.options import RunOptions
    from bipedsim.world import load_world

    options = RunOptions().with_overrides({"max_steps": 5, "footsteps.budget_expansions": 5000, "seed": 1})
    return run(load_world("trap"), options)


def test_a_runs_report_reads_back_the_same(run_report: RunReport, tmp_path: Path) -> None:
    run_report.write(tmp_path / "report.json")
    back = RunReport.load(tmp_path)  # the run folder
    assert back.to_dict() == run_report.to_dict()
    assert RunReport.load(tmp_path / "report.json").to_dict() == run_report.to_dict()
    assert back.cycles and all(isinstance(c, CycleRecord) for c in back.cycles)
    assert back.cycles == run_report.cycles
    feet = back.foothold_records()
    assert len(feet) == back.steps == 5 and all(isinstance(f, Foothold) for f in feet)
    assert [f.as_list() for f in feet] == run_report.footholds
    left, right = back.start_foothold_records()
    assert (left.side, right.side) == ("left", "right")
    mids = back.foot_midpoints_xy()
    assert mids.shape == (6, 2) and mids.dtype == np.float64
    np.testing.assert_array_equal(mids, foot_midpoints_xy((left, right), feet))
    assert round(back.walked_length_m(), 4) == run_report.path_length_m
    routes = back.route_records()
    assert len(routes) == len(run_report.routes) and all(r.recorded for r in routes)
    for route, names, xy in zip(routes, run_report.routes, run_report.route_waypoints_xy, strict=True):
        assert route.vertices == tuple(names)
        np.testing.assert_array_equal(route.waypoints_xy, np.asarray(xy, dtype=np.float64))
    assert [e.kind for e in back.escalation_records()] == [e["kind"] for e in run_report.escalations]
    assert back.option("footsteps.budget_expansions") == 5000 and back.option("no.such", 3) == 3
    assert back.summary() == ReportSummary.from_dict(run_report.to_dict())
    executed = [c.executed_foothold() for c in back.cycles]
    assert [f.as_list() for f in executed if f is not None] == run_report.footholds


def test_the_written_report_is_the_text_of_its_dict(run_report: RunReport, tmp_path: Path) -> None:
    """``write`` streams cycle by cycle, yet writes exactly ``json.dumps(to_dict(), indent=1)``."""
    with_video = copy.deepcopy(run_report)
    with_video.video = {"status": "failed", "frames": 3, "expected_frames": 9, "error": "encoder died:\n\"x\" é"}
    with_video.failure = "line one\nline two"
    with_video.cycles[0].epsilon = 1.5
    no_cycles = copy.deepcopy(run_report)
    no_cycles.cycles = []
    for i, report in enumerate((run_report, with_video, no_cycles)):
        report.write(tmp_path / f"r{i}.json")
        text = (tmp_path / f"r{i}.json").read_text(encoding="utf-8")
        assert text == json.dumps(report.to_dict(), indent=1) + "\n"
        assert RunReport.load(tmp_path / f"r{i}.json").to_dict() == report.to_dict()
    assert '"epsilon": 1.5' in (tmp_path / "r1.json").read_text() and len(run_report.cycles) > 1


def test_a_report_of_bipedsim_0_1_0_loads_and_renders_a_topdown(tmp_path: Path) -> None:
    from bipedsim.render.topdown import save_topdown_png
    from bipedsim.world import load_world

    raw = json.loads(OLD_REPORT.read_text())
    report = RunReport.load(OLD_REPORT)
    assert report.to_dict() == raw  # nothing dropped, nothing added
    assert (report.world, report.steps, report.failure) == ("trap", 8, "max_steps")
    assert len(report.foothold_records()) == 8 and len(report.cycles) == 8
    assert report.foot_midpoints_xy().shape == (9, 2)
    assert round(report.walked_length_m(), 4) == report.path_length_m == 1.6867
    np.testing.assert_array_equal(report.route_polylines_xy()[0], [[3.0, 6.0], [11.5, 6.0]])
    assert report.route_graph().edges == (("west", "north"), ("north", "east"))
    assert report.escalation_records()[0].kind == "look_around"
    png = tmp_path / "topdown.png"
    save_topdown_png(report, load_world(report.world), None, png, 0.22, 0.1)
    assert png.stat().st_size > 10_000
    raw.pop("route_waypoints_xy")  # older still: routes drawn through the graph's vertices
    older = RunReport.from_dict(raw)
    route = older.route_record(0)
    assert not route.recorded and route.vertices == ("start", "goal")
    np.testing.assert_array_equal(route.waypoints_xy, [older.start_xy, [11.5, 6.0]])
    save_topdown_png(raw, load_world(report.world), None, tmp_path / "older.png", 0.22, 0.1)


def _broken(change: Any) -> dict[str, Any]:
    d = copy.deepcopy(json.loads(OLD_REPORT.read_text()))
    change(d)
    return d


@pytest.mark.parametrize(("change", "key", "words"), [
    (lambda d: d.pop("graph"), "graph", "missing"),
    (lambda d: d.pop("seed"), "seed", "missing"),
    (lambda d: d.update(seed="one"), "seed", "expected an integer"),
    (lambda d: d["footholds"][2].__setitem__(4, "middle"), "footholds[2]", "side must be"),
    (lambda d: d["footholds"][3].pop(), "footholds[3]", "expected [x, y, z, yaw, side]"),
    (lambda d: d["start_footholds"].reverse(), "start_footholds", "left foot, then the right foot"),
    (lambda d: d["cycles"][1].update(route_index=4), "cycles[1].route_index", "names no route"),
    (lambda d: d["cycles"][1].pop("plan"), "cycles[1].plan", "missing"),
    (lambda d: d["cycles"][2].update(partial="no"), "cycles[2].partial", "expected true or false"),
    (lambda d: d["graph"]["edges"].append(["west", "nowhere"]), "graph.edges[2]", "names no vertex"),
    (lambda d: d["route_waypoints_xy"][0].pop(), "route_waypoints_xy[0]", "1 waypoints for the 2 vertices"),
    (lambda d: d["escalations"][0].pop("kind"), "escalations[0].kind", "missing"),
    (lambda d: d.update(goal_xy=[1.0]), "goal_xy", "expected [x, y]"),
])
def test_a_malformed_field_is_named(change: Any, key: str, words: str) -> None:
    with pytest.raises(ReportError) as err:
        RunReport.from_dict(_broken(change), source="run/report.json")
    assert err.value.key == key and err.value.path == "run/report.json"
    assert words in err.value.reason
    assert str(err.value).startswith(f"run/report.json: {key}: ")


def test_load_names_the_file(tmp_path: Path) -> None:
    with pytest.raises(ReportError, match="no such run folder"):
        RunReport.load(tmp_path / "nope")
    with pytest.raises(ReportError, match="no report.json"):
        RunReport.load(tmp_path)
    (tmp_path / "report.json").write_text("[1, 2]")
    with pytest.raises(ReportError, match="expected a JSON object"):
        RunReport.load(tmp_path)
    (tmp_path / "report.json").write_text(json.dumps(_broken(lambda d: d["footholds"][0].__setitem__(0, "x"))))
    with pytest.raises(ReportError) as err:
        RunReport.load(tmp_path)
    assert err.value.path == str(tmp_path / "report.json") and err.value.key == "footholds[0]"


def test_midpoints_and_length_of_footholds() -> None:
    start = [Foothold(0.0, 0.1, 0.0, 0.0, "left"), [0.0, -0.1, 0.0, 0.0, "right"]]
    steps = [[0.3, 0.1, 0.0, 0.0, "left"], Foothold(0.6, -0.1, 0.0, 0.0, "right")]
    mids = foot_midpoints_xy(start, steps)
    np.testing.assert_allclose(mids, [[0.0, 0.0], [0.15, 0.0], [0.45, 0.0]])
    assert polyline_length_m(mids) == pytest.approx(0.45)
    assert polyline_length_m(mids[:1]) == 0.0
    with pytest.raises(ValueError, match="side"):
        foot_midpoints_xy(start, [[0.3, 0.1, 0.0, 0.0, "up"]])


def test_summary_of_a_report_without_its_bulky_parts() -> None:
    d = json.loads(OLD_REPORT.read_text())
    for bulky in ("cycles", "footholds"):
        d.pop(bulky)
    s = ReportSummary.from_dict(d)
    assert (s.reached_goal, s.failure, s.steps, s.replans) == (False, "max_steps", 8, 0)
    assert s.timing_stat_ms("footstep", "p95") == d["timing_ms"]["footstep"]["p95"]
    assert s.timing_stat_ms("nothing") is None
    assert ReportSummary.from_dict(None) == ReportSummary()
