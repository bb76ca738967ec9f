"""``bipedsim run --video`` and ``bipedsim render``: frame counts, title/end cards, re-rendered frames."""

from __future__ import annotations

import json
from pathlib import Path

import imageio
import numpy as np
import pytest

from bipedsim.cli import main

FPS = 5  # title and end cards last 2 s each: 10 frames
FRAMES_PER_STEP = 3
VIDEO = ["--video", "--renderer", "tiny", "--size", "160x128", "--fps", str(FPS),
         "--frames-per-step", str(FRAMES_PER_STEP)]


def read(path: Path) -> list[np.ndarray]:
    return [np.asarray(f) for f in imageio.mimread(path, memtest=False)]


def mean_abs_diff(a: np.ndarray, b: np.ndarray) -> float:
    return float(np.abs(a.astype(int) - b.astype(int)).mean())


@pytest.fixture(scope="module")
def short_run(tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("run")
    status = main(["run", "blocked_hallway", "--out", str(out), "--max-steps", "4", "--budget-expansions", "5000",
                   *VIDEO])
    assert status == 1  # the step cap ends it
    return out


def test_live_video_frame_count_and_cards(short_run: Path) -> None:
    report = json.loads((short_run / "report.json").read_text())
    cycles = report["cycles"]
    assert len(cycles) == 4
    assert all(c["swing_lift_m"] >= 0.05 for c in cycles if c["executed"] is not None)
    assert len(report["route_waypoints_xy"]) == len(report["routes"])
    assert report["world_path"].endswith("blocked_hallway.yaml")
    frames = read(short_run / "run.mp4")
    title = end = 2 * FPS
    assert len(frames) == title + len(cycles) * FRAMES_PER_STEP + end
    assert all(float(f.std()) > 5.0 for f in frames)  # not blank
    # the cards are stills (up to the encoder's noise); the walk in between moves
    assert mean_abs_diff(frames[0], frames[title - 1]) < 1.0
    assert mean_abs_diff(frames[-1], frames[-end]) < 1.0
    walk = frames[title:-end]
    assert mean_abs_diff(walk[0], walk[-1]) > 1.0


def test_render_matches_the_live_video(short_run: Path, tmp_path: Path) -> None:
    out = tmp_path / "again.mp4"
    status = main(["render", str(short_run), "--out", str(out), "--renderer", "tiny", "--size", "160x128",
                   "--fps", str(FPS), "--frames-per-step", str(FRAMES_PER_STEP)])
    assert status == 0
    live, again = read(short_run / "run.mp4"), read(out)
    assert len(again) == len(live)
    diff = [mean_abs_diff(a, b) for a, b in zip(live, again, strict=True)]
    assert max(diff) < 1.0, diff


def test_render_at_another_size_and_camera(short_run: Path, tmp_path: Path) -> None:
    out = tmp_path / "overhead.mp4"
    status = main(["render", str(short_run / "report.json"), "--out", str(out), "--renderer", "tiny",
                   "--size", "128x96", "--fps", str(FPS), "--frames-per-step", "2", "--camera", "overhead"])
    assert status == 0
    frames = read(out)
    assert len(frames) == 2 * FPS + 4 * 2 + 2 * FPS
    assert frames[0].shape == (96, 128, 3)


def test_render_bad_run_dir_exits_2(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["render", str(tmp_path / "nope")]) == 2
    assert "no such run folder" in capsys.readouterr().err
    assert main(["render", str(tmp_path)]) == 2
    assert "no report.json" in capsys.readouterr().err
    (tmp_path / "report.json").write_text('{"world": "office",\n "cycles": [')
    assert main(["render", str(tmp_path)]) == 2
    err = capsys.readouterr().err
    assert "report.json:2" in err and "not valid JSON" in err and "Traceback" not in err
    (tmp_path / "report.json").write_text(json.dumps({"world": "office"}))
    assert main(["render", str(tmp_path)]) == 2
    assert "start_footholds: missing" in capsys.readouterr().err


def test_render_bad_cycle_record_exits_2(short_run: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    report = json.loads((short_run / "report.json").read_text())
    report["cycles"][2]["route_index"] = 7
    (tmp_path / "report.json").write_text(json.dumps(report))
    assert main(["render", str(tmp_path)]) == 2
    assert "cycles[2]" in capsys.readouterr().err
