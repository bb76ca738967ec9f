"""``--rerun FILE.rrd``: the run on a Rerun timeline, read back; the one-line error without the extra."""

from __future__ import annotations

import collections
import sys
from pathlib import Path
from typing import Any

import numpy as np
import pytest

import bipedsim
from bipedsim.cli import main
from bipedsim.execution.report import RunReport
from bipedsim.render import style
from bipedsim.render.rerun_log import MAP_EVERY_CYCLES, RerunLog, height_map_rgba
from bipedsim.sensing.heightmap import SIDE, SURFACE, UNKNOWN, HeightMap

ENTITIES = {"/world/walls", "/world/graph", "/world/graph/vertices", "/world/start", "/world/goal", "/map/sensed",
            "/robot/pelvis", "/robot/pelvis/body", "/robot/feet", "/plan/footholds", "/plan/path", "/plan/subgoal",
            "/footholds/executed", "/route/current", "/events", "/stats/expansions", "/stats/distance_to_goal_m"}


def _read(path: Path) -> dict[str, list[Any]]:
    """Entity path -> its record batches, read back with rerun's own reader."""
    chunk = pytest.importorskip("rerun.chunk")
    batches: dict[str, list[Any]] = collections.defaultdict(list)
    for ch in chunk.RrdReader(path).stream():
        batches[ch.entity_path].append(ch.to_record_batch())
    return batches


def _column(batches: list[Any], name: str) -> list[Any]:
    return [v for b in batches for v in b.column(name).to_pylist()]


@pytest.fixture(scope="module")
def trap_run(tmp_path_factory: pytest.TempPathFactory) -> Path:
    pytest.importorskip("rerun")
    out = tmp_path_factory.mktemp("rerun")
    assert main(["run", "trap", "--out", str(out), "--max-steps", "10", "--budget-expansions", "3000",
                 "--rerun", str(out / "trap.rrd")]) == 1  # the step cap ends it
    return out


def test_the_recording_holds_every_entity_on_the_step_timeline(trap_run: Path) -> None:
    report = RunReport.load(trap_run)
    rrd = trap_run / "trap.rrd"
    assert 0 < rrd.stat().st_size < 2_000_000
    assert [p.name for p in trap_run.iterdir() if p.name.startswith(".")] == [], "a temporary file was left"
    got = _read(rrd)
    assert set(got) >= ENTITIES, ENTITIES - set(got)
    # one plan and one stance per cycle, on the step and sim_time timelines
    assert sum(b.num_rows for b in got["/plan/footholds"]) == len(report.cycles)
    assert _column(got["/robot/feet"], "step") == [c.step for c in report.cycles]
    sim_ns = _column(got["/robot/feet"], "sim_time")
    assert [t.total_seconds() if hasattr(t, "total_seconds") else t / 1e9 for t in sim_ns] == pytest.approx(
        [c.sim_time_s for c in report.cycles], abs=1e-6)
    # every foothold stepped to: the last log of footholds/executed holds them all
    last = got["/footholds/executed"][-1]
    centres = last.column("Boxes3D:centers").to_pylist()[-1]
    assert len(centres) == report.steps == len(report.footholds)
    assert np.allclose([c[:2] for c in centres], [f[:2] for f in report.footholds], atol=1e-4)
    # the height map at a sane rate, the route, the events with the end of the run
    maps = sum(b.num_rows for b in got["/map/sensed"])
    assert 1 <= maps <= len(report.cycles) // MAP_EVERY_CYCLES + 2
    assert sum(b.num_rows for b in got["/route/current"]) == len(report.routes)
    # the last map is the final sensed.npz, cropped to the cells seen, its top row first, placed on the floor
    hm = HeightMap.load_npz(trap_run / "sensed.npz")
    rows, cols = np.flatnonzero(hm.seen.any(axis=1)), np.flatnonzero(hm.seen.any(axis=0))
    crop = np.s_[rows[0]:rows[-1] + 1, cols[0]:cols[-1] + 1]
    fmt = _column(got["/map/sensed"], "GridMap:format")[-1][0]
    assert (fmt["height"], fmt["width"]) == hm.heights_m[crop].shape
    data = np.array(_column(got["/map/sensed"], "GridMap:data")[-1][0], np.uint8).reshape(fmt["height"], -1, 4)
    assert np.array_equal(data, height_map_rgba(hm.heights_m[crop], hm.state[crop])[::-1])
    corner = _column(got["/map/sensed"], "GridMap:translation")[-1][0]
    assert corner[:2] == pytest.approx([hm.origin_xy[0] + cols[0] * hm.cell_size_m,
                                        hm.origin_xy[1] + rows[0] * hm.cell_size_m], abs=1e-5)
    texts = [t for t in _column(got["/events"], "TextLog:text") for t in (t if isinstance(t, list) else [t])]
    assert any("look_around" in t for t in texts)
    assert texts[-1] == f"step {report.steps}: did not reach the goal (max_steps)"


def test_the_python_api_records_through_an_observer(tmp_path: Path) -> None:
    pytest.importorskip("rerun")
    world = bipedsim.load_world("trap")
    options = bipedsim.RunOptions(seed=0, max_steps=3).with_overrides({"footsteps.budget_expansions": 2000})
    with RerunLog(tmp_path / "api.rrd") as rerun_log:
        report = bipedsim.run(world, options, observers=[rerun_log])
    assert rerun_log.cycles_logged == len(report.cycles) > 0
    got = _read(tmp_path / "api.rrd")
    assert sum(b.num_rows for b in got["/robot/pelvis"]) == len(report.cycles)  # one pose per step without video


def test_a_log_closed_by_an_error_leaves_no_file(tmp_path: Path) -> None:
    pytest.importorskip("rerun")
    with pytest.raises(RuntimeError), RerunLog(tmp_path / "half.rrd"):
        raise RuntimeError("the run failed")
    assert list(tmp_path.iterdir()) == []


def test_without_the_extra_rerun_is_a_one_line_error(tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
                                                     capsys: pytest.CaptureFixture[str]) -> None:
    monkeypatch.setitem(sys.modules, "rerun", None)  # import rerun now raises ImportError
    assert main(["run", "trap", "--out", str(tmp_path), "--rerun", str(tmp_path / "x.rrd")]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "Traceback" not in err
    assert "pip install 'bipedsim[rerun]'" in err
    assert not (tmp_path / "x.rrd").exists() and not (tmp_path / "report.json").exists()


def test_height_map_pixels_use_the_figures_colours() -> None:
    heights = np.array([[0.0, 0.1, 2.0, 0.5]], np.float32)
    state = np.array([[SURFACE, SURFACE, SURFACE, UNKNOWN]], np.uint8)
    state2 = state.copy()
    state2[0, 0] = SIDE
    rgba = height_map_rgba(heights, state)
    assert rgba.shape == (1, 4, 4) and rgba.dtype == np.uint8
    assert rgba[0, 3, 3] == 0  # unknown: transparent
    assert list(rgba[0, 2]) == [round(255 * c) for c in (*style.TALL, 1.0)]  # a wall: grey, off the scale
    assert rgba[0, 0, 3] == rgba[0, 1, 3] == 255 and not np.array_equal(rgba[0, 0], rgba[0, 1])
    assert list(height_map_rgba(heights, state2)[0, 0]) == [round(255 * c) for c in (*style.SIDE_HIT, 1.0)]
