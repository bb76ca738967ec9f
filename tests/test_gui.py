"""``bipedsim run --gui``: pacing and keys, the clear failure without a display, a real window under Xvfb."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import time
from collections.abc import Iterator
from pathlib import Path

import pybullet as p
import pytest

from bipedsim.cli import main
from bipedsim.render.gui import QUIT_KEY, SPACE_KEY, Pacer


class FakeTime:
    def __init__(self) -> None:
        self.now_s = 100.0
        self.slept_s = 0.0

    def clock(self) -> float:
        return self.now_s

    def sleep(self, dt_s: float) -> None:
        self.now_s += dt_s
        self.slept_s += dt_s


def test_pacer_holds_each_frame_for_its_time() -> None:
    t = FakeTime()
    pacer = Pacer(0.25, lambda: {}, t.clock, t.sleep)
    for _ in range(8):
        pacer.wait()
    assert t.now_s - 100.0 == pytest.approx(8 * 0.25, abs=1e-9)


def test_pacer_does_not_catch_up_after_slow_frames() -> None:
    t = FakeTime()
    pacer = Pacer(0.1, lambda: {}, t.clock, t.sleep)
    pacer.wait()
    t.now_s += 5.0  # a slow cycle
    before = t.slept_s
    pacer.wait()
    pacer.wait()
    assert t.slept_s - before == pytest.approx(0.2, abs=1e-9)  # two frame times, not five seconds less


def test_space_pauses_and_q_quits() -> None:
    t = FakeTime()
    presses: list[dict[int, int]] = [{SPACE_KEY: p.KEY_WAS_TRIGGERED}] + [{}] * 20 + [{QUIT_KEY: p.KEY_WAS_TRIGGERED}]

    def keys() -> dict[int, int]:
        return presses.pop(0) if presses else {}

    pacer = Pacer(0.1, keys, t.clock, t.sleep)
    pacer.wait()  # space: paused until q
    assert pacer.quit and pacer.paused
    assert t.slept_s == pytest.approx(21 * 0.05, abs=1e-9)  # polled every 0.05 s until q
    held = Pacer(0.1, lambda: {SPACE_KEY: p.KEY_IS_DOWN}, t.clock, t.sleep)  # held, not newly pressed
    held.wait()
    assert not held.paused


def test_gui_without_display_fails_at_once(tmp_path: Path) -> None:
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    t0 = time.perf_counter()
    res = subprocess.run([sys.executable, "-m", "bipedsim", "run", "blocked_hallway", "--gui", "--out",
                          str(tmp_path / "run")], env=env, capture_output=True, text=True, timeout=120)
    assert res.returncode == 2
    lines = res.stderr.strip().splitlines()
    assert len(lines) == 1 and "--gui needs a display" in lines[0], res.stderr
    assert not (tmp_path / "run" / "report.json").exists()  # nothing was planned
    assert time.perf_counter() - t0 < 60


def test_gui_and_video_do_not_combine(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["run", "trap", "--gui", "--video"]) == 2
    assert "cannot be combined" in capsys.readouterr().err


@pytest.fixture
def xvfb_display() -> Iterator[str]:
    exe = shutil.which("Xvfb")
    if exe is None:
        pytest.skip("Xvfb is not installed")
    for n in range(91, 120):
        if not Path(f"/tmp/.X{n}-lock").exists():
            break
    display = f":{n}"
    proc = subprocess.Popen([exe, display, "-screen", "0", "1024x768x24", "-nolisten", "tcp"],
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        for _ in range(100):
            if Path(f"/tmp/.X11-unix/X{n}").exists():
                break
            time.sleep(0.05)
        yield display
    finally:
        proc.terminate()
        proc.wait(timeout=10)


def test_gui_run_under_xvfb_writes_the_report(xvfb_display: str, tmp_path: Path) -> None:
    env = {**os.environ, "DISPLAY": xvfb_display, "LIBGL_ALWAYS_SOFTWARE": "1"}
    out = tmp_path / "live"
    res = subprocess.run([sys.executable, "-m", "bipedsim", "run", "blocked_hallway", "--gui", "--speed", "50",
                          "--max-steps", "3", "--budget-expansions", "5000", "--frames-per-step", "4",
                          "--out", str(out)], env=env, capture_output=True, text=True, timeout=300)
    assert res.returncode == 1, res.stderr  # the step cap ends the run
    report = json.loads((out / "report.json").read_text())
    assert report["steps"] == 3 and report["failure"] == "max_steps"
    assert "Traceback" not in res.stderr


def test_q_in_the_window_quits_and_writes_the_report(xvfb_display: str, tmp_path: Path) -> None:
    xdotool = shutil.which("xdotool")
    if xdotool is None:
        pytest.skip("xdotool is not installed")
    env = {**os.environ, "DISPLAY": xvfb_display, "LIBGL_ALWAYS_SOFTWARE": "1"}
    out = tmp_path / "live"
    proc = subprocess.Popen([sys.executable, "-m", "bipedsim", "run", "blocked_hallway", "--gui", "--out", str(out),
                             "--budget-expansions", "5000"], env=env, stdout=subprocess.DEVNULL,
                            stderr=subprocess.PIPE, text=True)
    try:
        window = ""
        deadline = time.monotonic() + 120
        while not window and time.monotonic() < deadline and proc.poll() is None:
            time.sleep(0.5)
            found = subprocess.run([xdotool, "search", "--name", "Bullet"], env=env, capture_output=True, text=True)
            window = found.stdout.split()[0] if found.stdout.split() else ""
        assert window, "the window did not appear"
        time.sleep(3.0)  # walking by now
        # no window manager: keys go to the window under the pointer
        subprocess.run([xdotool, "mousemove", "--window", window, "200", "200"], env=env, check=True, timeout=30)
        subprocess.run([xdotool, "windowfocus", "--sync", window], env=env, check=True, timeout=30)
        for _ in range(20):  # until the run ends (one press was not always seen)
            subprocess.run([xdotool, "key", "--delay", "200", "q"], env=env, check=True, timeout=30)
            try:
                proc.wait(timeout=3.0)
                break
            except subprocess.TimeoutExpired:
                continue
        _, err = proc.communicate(timeout=120)
    finally:
        if proc.poll() is None:
            proc.kill()
    assert proc.returncode == 1, err
    report = json.loads((out / "report.json").read_text())
    assert report["failure"] == "quit"
    assert report["steps"] < 100
