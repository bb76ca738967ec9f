"""``bipedsim run --video`` and ``bipedsim render``: frame counts, title/end cards, re-rendered frames."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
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
    info = json.loads((short_run / "run.json").read_text())
    assert (info["frames"], info["title_frames"], info["renderer"]) == (len(frames), title, "tiny")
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


def test_background_video_equals_the_in_process_recorder(short_run: Path, tmp_path: Path) -> None:
    from bipedsim.execution.executive import Executive
    from bipedsim.execution.options import RunOptions
    from bipedsim.pbclient import connect
    from bipedsim.render.renderer import Renderer, disconnect
    from bipedsim.render.run_video import RunVideo
    from bipedsim.render.video import VideoConfig, VideoRecorder
    from bipedsim.world import load_world

    world = load_world("blocked_hallway")
    config = VideoConfig(width=160, height=128, fps=FPS, renderer="tiny", frames_per_step=FRAMES_PER_STEP)
    client = connect()
    renderer = Renderer.open(client, "tiny")
    recorder = VideoRecorder(client, config, tmp_path / "inline.mp4", bounds_xy=((0, 0), world.size_xy),
                             renderer=renderer)
    recorder.check()
    video = RunVideo(recorder)
    options = RunOptions().with_overrides({"max_steps": 4, "footsteps.budget_expansions": 5000})
    ex = Executive(world, options, frames_per_step=FRAMES_PER_STEP, observers=[video], client=client)
    try:
        video.title(ex)
        report = ex.run()
        video.end(ex, report)
    finally:
        recorder.close()
        ex.close()
        disconnect(client)
    inline, background = read(tmp_path / "inline.mp4"), read(short_run / "run.mp4")
    assert len(inline) == len(background)
    assert max(mean_abs_diff(a, b) for a, b in zip(inline, background, strict=True)) < 1.0


def test_failing_encoder_exits_2_before_planning(tmp_path: Path) -> None:
    env = {**os.environ, "IMAGEIO_FFMPEG_EXE": str(tmp_path / "no-ffmpeg")}
    out = tmp_path / "run"
    res = subprocess.run([sys.executable, "-m", "bipedsim", "run", "blocked_hallway", "--out", str(out), *VIDEO],
                         env=env, capture_output=True, text=True, timeout=180)
    assert res.returncode == 2, res.stderr
    lines = res.stderr.strip().splitlines()
    assert len(lines) == 1 and "encoder" in lines[0], res.stderr
    assert not (out / "report.json").exists()


def test_interrupted_video_run_leaves_a_playable_mp4(tmp_path: Path) -> None:
    out = tmp_path / "run"
    proc = subprocess.Popen([sys.executable, "-m", "bipedsim", "run", "office", "--out", str(out), *VIDEO],
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    try:
        deadline = time.monotonic() + 120
        while not list(out.glob(".run.*.mp4")) and time.monotonic() < deadline:  # the encoder is open
            time.sleep(0.2)
        time.sleep(8.0)  # title card and first steps rendered by now, on a loaded machine too (office takes far longer)
        proc.send_signal(signal.SIGINT)
        _, err = proc.communicate(timeout=120)
    finally:
        if proc.poll() is None:
            proc.kill()
    assert "Traceback" not in err
    assert proc.returncode == 130  # the same in every command (see bipedsim.interrupt)
    report = json.loads((out / "report.json").read_text())
    assert report["failure"] == "interrupted"
    frames = read(out / "run.mp4")
    assert len(frames) >= 2 * FPS + FRAMES_PER_STEP


def test_render_an_older_report_without_the_video_fields(short_run: Path, tmp_path: Path) -> None:
    report = json.loads((short_run / "report.json").read_text())
    for key in ("world_path", "route_waypoints_xy"):
        report.pop(key)
    for c in report["cycles"]:
        c.pop("swing_lift_m")
    (tmp_path / "report.json").write_text(json.dumps(report))
    out = tmp_path / "old.mp4"
    assert main(["render", str(tmp_path), "--out", str(out), "--renderer", "tiny", "--size", "160x128",
                 "--fps", str(FPS), "--frames-per-step", str(FRAMES_PER_STEP)]) == 0
    old, live = read(out), read(short_run / "run.mp4")
    assert len(old) == len(live)
    assert float(np.mean([mean_abs_diff(a, b) for a, b in zip(old, live, strict=True)])) < 5.0


def test_render_a_report_of_bipedsim_0_1_0(tmp_path: Path) -> None:
    report = Path(__file__).parent / "fixtures" / "report_0_1_0_trap.json"
    out = tmp_path / "old.mp4"
    assert main(["render", str(report), "--out", str(out), "--renderer", "tiny", "--size", "160x128",
                 "--fps", str(FPS), "--frames-per-step", str(FRAMES_PER_STEP)]) == 0
    frames = read(out)
    assert len(frames) == 2 * FPS + 8 * FRAMES_PER_STEP + 2 * FPS
    assert all(float(f.std()) > 5.0 for f in frames)
