"""Nothing lost, nothing hangs: bounded inputs, one-line errors, outputs that are never damaged, SIGTERM.

Each case asserts the exit status, that stderr holds one line naming the problem (no traceback), and that an
output written earlier is still there, byte for byte.
"""

from __future__ import annotations

import json
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from bipedsim import interrupt
from bipedsim.cli import main
from bipedsim.errors import RendererError, WorldSpecError
from bipedsim.resources import resolve_world
from bipedsim.specio import SpecReader

FIXTURES = Path(__file__).parent / "fixtures"
ROBOTS = Path(__file__).parent.parent / "robots"
TRAP = resolve_world("trap").read_text()
GOOD = b"an earlier output that must survive\n"


def cli(argv: list[str], capsys: pytest.CaptureFixture[str]) -> tuple[int, list[str]]:
    """Run the CLI in-process; returns the exit status and the non-empty lines of stderr."""
    capsys.readouterr()
    rc = main(argv)
    err = [ln for ln in capsys.readouterr().err.splitlines() if ln.strip()]
    return rc, err


def one_line_error(rc: int, err: list[str], *words: str, status: int = 2) -> None:
    assert rc == status, err
    assert len(err) == 1, err
    assert "Traceback" not in err[0]
    for w in words:
        assert w in err[0], err


@pytest.fixture()
def earlier(tmp_path: Path) -> Path:
    """An output folder holding an earlier output that no failing command may touch."""
    out = tmp_path / "out"
    out.mkdir()
    (out / "keep.txt").write_bytes(GOOD)
    return out


def intact(folder: Path) -> None:
    assert (folder / "keep.txt").read_bytes() == GOOD
    leftovers = [p.name for p in folder.iterdir() if p.name.startswith(".")]
    assert not leftovers, f"temporary files left behind: {leftovers}"


def world_file(tmp_path: Path, text: str, name: str = "w.yaml") -> Path:
    p = tmp_path / name
    p.write_text(text)
    return p


# -- YAML bombs ------------------------------------------------------------------------------------------------
BOMB = 'a: &a ["lol","lol","lol","lol","lol","lol","lol","lol","lol"]\n' + "".join(
    f"{chr(98 + i)}: &{chr(98 + i)} [" + ",".join([f"*{chr(97 + i)}"] * 9) + "]\n" for i in range(9))


@pytest.mark.parametrize("command", ["graph", "sweep"])
def test_a_billion_laughs_is_refused_at_once(command: str, tmp_path: Path, earlier: Path,
                                             capsys: pytest.CaptureFixture[str]) -> None:
    bomb = world_file(tmp_path, BOMB, "bomb.yaml")
    assert len(BOMB) < 1200
    t0 = time.perf_counter()
    rc, err = cli([command, str(bomb), "--out", str(earlier)], capsys)
    assert time.perf_counter() - t0 < 30.0  # refused before expanding, not after minutes and gigabytes
    one_line_error(rc, err, "bomb.yaml", "aliases", "BIPEDSIM_MAX_ALIAS_NODES")
    intact(earlier)


@pytest.mark.parametrize("text", ["x: &x [*x]\n", "name: &n {a: *n}\n"])
def test_a_recursive_alias_is_one_line(text: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    rc, err = cli(["graph", str(world_file(tmp_path, text)), "--out", str(tmp_path / "o")], capsys)
    one_line_error(rc, err, "w.yaml:1", "refers to its own anchor")


def test_small_aliases_still_load(tmp_path: Path) -> None:
    r = SpecReader.from_text("a: &a [1, 2]\nb: *a\nc: [*a, *a]\n", tmp_path / "x.yaml", WorldSpecError)
    assert r.data == {"a": [1, 2], "b": [1, 2], "c": [[1, 2], [1, 2]]}


def test_deep_nesting_and_long_integers(tmp_path: Path) -> None:
    with pytest.raises(WorldSpecError, match="nested deeper"):
        SpecReader.from_text("x: " + "[" * 150 + "]" * 150, tmp_path / "x.yaml", WorldSpecError)
    with pytest.raises(WorldSpecError, match="too many digits"):
        SpecReader.from_text("x: " + "9" * 5000, tmp_path / "x.yaml", WorldSpecError)


# -- sweeps ----------------------------------------------------------------------------------------------------
@pytest.mark.parametrize("body", ["seeds: 1000000000\n",
                                  "seeds: 10\noptions:\n" + "".join(
                                      f"  {k}: [{', '.join(str(v / 10 + 0.5) for v in range(10))}]\n"
                                      for k in ("sensor.range_m", "footsteps.budget_s", "footsteps.horizon_m",
                                                "subgoal.carrot_m"))])
def test_sweep_size_is_capped(body: str, tmp_path: Path, earlier: Path, capsys: pytest.CaptureFixture[str]) -> None:
    sweep = world_file(tmp_path, "name: big\nworlds: [trap]\n" + body, "big.yaml")
    t0 = time.perf_counter()
    rc, err = cli(["sweep", str(sweep), "--out", str(earlier)], capsys)
    assert time.perf_counter() - t0 < 60.0  # refused before the runs are listed, not after a MemoryError
    one_line_error(rc, err, "big.yaml", "--max-runs", "BIPEDSIM_MAX_RUNS")
    intact(earlier)


def test_max_runs_lowers_the_cap(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    sweep = world_file(tmp_path, "name: s\nworlds: [trap]\nseeds: 3\n", "s.yaml")
    rc, err = cli(["sweep", str(sweep), "--max-runs", "2", "--out", str(tmp_path / "o")], capsys)
    one_line_error(rc, err, "3 runs", "cap of 2")


def test_sweep_checks_its_worlds_before_the_first_run(tmp_path: Path, earlier: Path,
                                                      capsys: pytest.CaptureFixture[str]) -> None:
    bad = world_file(tmp_path, TRAP.replace("wall_height: 2.5", "wall_height: high"), "bad.yaml")
    sweep = world_file(tmp_path, f"name: s\nworlds: [trap, {bad}]\nseeds: 2\n", "s.yaml")
    rc, err = cli(["sweep", str(sweep), "--out", str(earlier)], capsys)
    one_line_error(rc, err, "bad.yaml:", "wall_height")
    intact(earlier)
    assert not (earlier / "results.csv").exists()


def test_sweep_checks_its_robots_before_the_first_run(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    robot = world_file(tmp_path, (ROBOTS / "biped.yaml").read_text().replace("urdf: biped.urdf", "urdf: /etc/passwd"),
                       "robot.yaml")
    sweep = world_file(tmp_path, f"name: s\nworlds: [trap]\nbase_options: {{robot: {robot}}}\n", "s.yaml")
    rc, err = cli(["sweep", str(sweep), "--out", str(tmp_path / "o")], capsys)
    one_line_error(rc, err, "robot.yaml:", "not a URDF")
    assert "root:" not in err[0]  # the file's content is never quoted


# -- traceback cases -------------------------------------------------------------------------------------------
def _variant(tmp_path: Path, old: str, new: str) -> str:
    assert old in TRAP
    return str(world_file(tmp_path, TRAP.replace(old, new)))


BAD_RUNS = {
    "seed -1": (["--seed", "-1"], "seed must be within 0.."),
    "set seed=-5": (["--set", "seed=-5"], "seed must be within 0.."),
    "tiny sensor resolution": (["--set", "sensor.resolution_rad=0.00001"], "BIPEDSIM_MAX_RAYS"),
    "huge expansion budget": (["--budget-expansions", "99999999999999999999"], "BIPEDSIM_MAX_EXPANSIONS"),
    "tiny map cells": (["--set", "map_cell_size_m=0.005", "--set", "sensor.range_m=1"], None),
    "huge video": (["--video", "--size", "100000x100000"], "BIPEDSIM_MAX_FRAME_SIDE_PX"),
    "set bomb": (["--set", "sensor.range_m=" + BOMB.replace("\n", " ")], None),
}


@pytest.mark.parametrize("case", sorted(BAD_RUNS))
def test_bad_run_options_are_one_line(case: str, earlier: Path, capsys: pytest.CaptureFixture[str]) -> None:
    args, words = BAD_RUNS[case]
    if case == "tiny map cells":  # 14 x 12 m at 0.005 m is 6.7 M cells: allowed; lower the cap to see it refused
        os.environ["BIPEDSIM_MAX_MAP_CELLS"] = "1000000"
        words = "BIPEDSIM_MAX_MAP_CELLS"
    try:
        rc, err = cli(["run", "trap", "--max-steps", "1", "--out", str(earlier), *args], capsys)
    finally:
        os.environ.pop("BIPEDSIM_MAX_MAP_CELLS", None)
    one_line_error(rc, err, *([words] if words else []))
    intact(earlier)
    assert not (earlier / "report.json").exists()


BAD_WORLDS = {
    "size 1e9": (("size: [14.0, 12.0]", "size: [1.0e+9, 1.0e+9]"), "BIPEDSIM_MAX_WORLD_SIDE_M"),
    "size 1e5": (("size: [14.0, 12.0]", "size: [1.0e+5, 1.0e+5]"), "BIPEDSIM_MAX_WORLD_SIDE_M"),
    "5000 digits": (("size: [14.0, 12.0]", f"size: [{'1' * 5000}, 12]"), "too many digits"),
    "wall outside": (("- [[0.0, 0.0], [14.0, 0.0]]", "- [[0.0, 0.0], [140.0, 0.0]]"), "outside the building"),
    "duplicate id": (("  center: [6.5, 9.0]", "  center: [6.5, 9.0]\n  id: a"), None),
}


@pytest.mark.parametrize("case", sorted(BAD_WORLDS))
def test_bad_worlds_are_one_line(case: str, tmp_path: Path, earlier: Path, capsys: pytest.CaptureFixture[str]) -> None:
    (old, new), words = BAD_WORLDS[case]
    text = TRAP.replace(old, new)
    if case == "duplicate id":
        text = text.replace("  center: [6.5, 3.0]", "  center: [6.5, 3.0]\n  id: a")
        words = "duplicate obstacle id 'a'"
    path = world_file(tmp_path, text)
    rc, err = cli(["graph", str(path), "--out", str(earlier)], capsys)
    one_line_error(rc, err, "w.yaml:", words or "")
    intact(earlier)


@pytest.mark.parametrize("command", [["sense", "trap", "--cell-size", "0.0001"],
                                     ["sense", "trap", "--resolution-deg", "0.0001"],
                                     ["graph", "trap", "--cell-size", "0.0001"]])
def test_tiny_cells_and_rays_are_refused_before_allocating(command: list[str], earlier: Path,
                                                            capsys: pytest.CaptureFixture[str]) -> None:
    rc, err = cli([*command, "--out", str(earlier)], capsys)
    one_line_error(rc, err, "exceeds the limit", "BIPEDSIM_MAX_")
    intact(earlier)


def _robot(tmp_path: Path, old: str, new: str) -> Path:
    text = (ROBOTS / "biped.yaml").read_text().replace("urdf: biped.urdf", f"urdf: {ROBOTS / 'biped.urdf'}")
    assert old in text
    robot = world_file(tmp_path, text.replace(old, new), "robot.yaml")
    return world_file(tmp_path, f"robot: {robot}\n", "options.yaml")


@pytest.mark.parametrize(("old", "new", "words"), [
    (f"urdf: {ROBOTS / 'biped.urdf'}", "urdf: /etc/passwd", "robot.yaml:6: urdf: /etc/passwd is not a URDF"),
    (f"urdf: {ROBOTS / 'biped.urdf'}", "urdf: /nonexistent.urdf", "robot.yaml:6: urdf: URDF file not found"),
    (f"urdf: {ROBOTS / 'biped.urdf'}", f"urdf: {FIXTURES}", "is a folder"),
    ("{dx: 0.40, dy: 0.20", "{dx: 1000, dy: 0.20", "longer than the legs reach"),
])
def test_bad_robots_are_one_line(old: str, new: str, words: str, tmp_path: Path, earlier: Path,
                                 capsys: pytest.CaptureFixture[str]) -> None:
    options = _robot(tmp_path, old, new)
    rc, err = cli(["run", "trap", "--config", str(options), "--max-steps", "1", "--out", str(earlier)], capsys)
    one_line_error(rc, err, words)
    assert "root:" not in err[0]
    intact(earlier)


def _ros_map(tmp_path: Path, header: str, resolution: float = 0.05, pixels: bytes = b"") -> Path:
    (tmp_path / "m.pgm").write_bytes(header.encode() + pixels)
    y = tmp_path / "m.yaml"
    y.write_text(f"image: m.pgm\nresolution: {resolution}\norigin: [0, 0, 0]\nnegate: 0\n"
                 "occupied_thresh: 0.65\nfree_thresh: 0.196\n")
    return y


def test_a_pgm_decompression_bomb_is_refused(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    src = _ros_map(tmp_path, "P5\n30000 30000\n255\n", pixels=bytes(100))
    rc, err = cli(["import-map", str(src), "--out", str(tmp_path / "w.yaml")], capsys)
    one_line_error(rc, err, "m.yaml", "image")
    assert not (tmp_path / "w.yaml").exists()


def test_a_map_of_absurd_resolution_is_refused(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    src = _ros_map(tmp_path, "P5\n20 20\n255\n", resolution=100000, pixels=bytes([254]) * 400)
    rc, err = cli(["import-map", str(src), "--out", str(tmp_path / "w.yaml")], capsys)
    one_line_error(rc, err, "m.yaml", "BIPEDSIM_MAX_WORLD_SIDE_M", "resolution")
    assert not (tmp_path / "w.yaml").exists()


@pytest.mark.parametrize("target", ["map", "image", "folder", "unwritable"])
def test_import_map_never_writes_over_an_input(target: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    src = _ros_map(tmp_path, "P5\n20 20\n255\n", pixels=bytes([254]) * 400)
    before = {p.name: p.read_bytes() for p in tmp_path.iterdir() if p.is_file()}
    out = {"map": src, "image": tmp_path / "m.pgm", "folder": tmp_path,
           "unwritable": Path("/proc/no-such-folder/w.yaml")}[target]
    rc, err = cli(["import-map", str(src), "--out", str(out)], capsys)
    one_line_error(rc, err, "--out")
    assert {p.name: p.read_bytes() for p in tmp_path.iterdir() if p.is_file()} == before


def test_movingai_out_equal_to_input(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    src = tmp_path / "m.map"
    src.write_text("type octile\nheight 3\nwidth 3\nmap\n...\n...\n...\n")
    rc, err = cli(["import-map", str(src), "--out", str(src)], capsys)
    one_line_error(rc, err, "is an input")
    assert src.read_text().startswith("type octile")


@pytest.mark.parametrize(("key", "value", "words"), [
    ("cycles", "x", "cycles[0].sim_time_s"),
    ("options", "far", "options.sensor.range_m"),
])
def test_render_of_a_malformed_report_is_one_line(key: str, value: object, words: str, tmp_path: Path,
                                                  capsys: pytest.CaptureFixture[str]) -> None:
    report = json.loads((FIXTURES / "report_0_1_0_trap.json").read_text())
    if key == "cycles":
        report["cycles"][0]["sim_time_s"] = value
    elif key == "options":
        report["options"]["sensor"]["range_m"] = value
    (tmp_path / "report.json").write_text(json.dumps(report))
    (tmp_path / "render.mp4").write_bytes(GOOD)
    rc, err = cli(["render", str(tmp_path), "--renderer", "tiny", "--size", "160x128"], capsys)
    one_line_error(rc, err, "report.json", words)
    assert (tmp_path / "render.mp4").read_bytes() == GOOD


def test_a_5000_digit_number_in_a_report(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    text = (FIXTURES / "report_0_1_0_trap.json").read_text()
    (tmp_path / "report.json").write_text(text.replace('"seed":0', '"seed":' + "1" * 5000, 1))
    rc, err = cli(["render", str(tmp_path), "--renderer", "tiny", "--size", "160x128"], capsys)
    one_line_error(rc, err, "report.json")


def test_an_unwritable_cache_is_one_line(tmp_path: Path, earlier: Path, capsys: pytest.CaptureFixture[str],
                                         monkeypatch: pytest.MonkeyPatch) -> None:
    blocker = tmp_path / "file"
    blocker.write_text("not a folder")
    monkeypatch.setenv("BIPEDSIM_CACHE", str(blocker / "meshes"))
    # the visual meshes are cached only where something renders: a run without video needs no cache
    rc, err = cli(["run", "trap", "--max-steps", "1", "--video", "--size", "64x48", "--out", str(earlier)], capsys)
    one_line_error(rc, err, "BIPEDSIM_CACHE")
    intact(earlier)


# -- output folders --------------------------------------------------------------------------------------------
def test_a_world_name_never_leads_out_of_runs(tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
                                              capsys: pytest.CaptureFixture[str]) -> None:
    work = tmp_path / "a" / "b"
    work.mkdir(parents=True)
    monkeypatch.chdir(work)
    world = world_file(tmp_path, TRAP.replace("name: trap", 'name: "../../escaped_run"'))
    rc, _ = cli(["graph", str(world)], capsys)
    assert rc == 0
    (made,) = list((work / "runs").iterdir())
    assert made.is_dir() and made.name.startswith("graph-") and made.name.endswith("escaped_run")
    assert not list(tmp_path.glob("*escaped*"))


# -- videos ----------------------------------------------------------------------------------------------------
def test_the_encoder_is_probed_at_the_requested_size() -> None:
    from bipedsim.render.video import check_encoder

    check_encoder("libx264", 64, 48)
    with pytest.raises(RendererError, match="32768x16"):
        check_encoder("libx264", 32768, 16)


def test_render_with_a_size_the_encoder_refuses_keeps_the_earlier_video(tmp_path: Path,
                                                                         monkeypatch: pytest.MonkeyPatch,
                                                                         capsys: pytest.CaptureFixture[str]) -> None:
    shutil.copy(FIXTURES / "report_0_1_0_trap.json", tmp_path / "report.json")
    (tmp_path / "render.mp4").write_bytes(GOOD)
    monkeypatch.setenv("BIPEDSIM_MAX_FRAME_SIDE_PX", "40000")
    rc, err = cli(["render", str(tmp_path), "--renderer", "tiny", "--size", "32768x16"], capsys)
    one_line_error(rc, err, "32768x16")
    assert (tmp_path / "render.mp4").read_bytes() == GOOD
    assert not [p for p in tmp_path.iterdir() if p.name.startswith(".")]


VIDEO = ["--video", "--renderer", "tiny", "--size", "160x128", "--fps", "5", "--frames-per-step", "2"]


def test_a_killed_render_process_is_reported(earlier: Path, monkeypatch: pytest.MonkeyPatch,
                                             capsys: pytest.CaptureFixture[str],
                                             caplog: pytest.LogCaptureFixture) -> None:
    from bipedsim.render.background import BackgroundVideo

    (earlier / "run.mp4").write_bytes(GOOD)
    original = BackgroundVideo.__call__

    def kill_then_send(self: BackgroundVideo, ex: object, record: object, poses: object) -> None:
        if self._proc is not None and self._proc.is_alive():
            os.kill(self._proc.pid, signal.SIGKILL)
            self._proc.join(timeout=30)
        original(self, ex, record, poses)

    monkeypatch.setattr(BackgroundVideo, "__call__", kill_then_send)
    rc, err = cli(["run", "trap", "--max-steps", "3", "--budget-expansions", "2000", "--out", str(earlier), *VIDEO],
                  capsys)
    assert rc == 3, err
    assert "Traceback" not in "\n".join(err)
    logged = err + caplog.text.splitlines()  # warnings reach stderr through logging (captured here by pytest)
    assert any("render process died" in ln and "SIGKILL" in ln for ln in logged), logged
    report = json.loads((earlier / "report.json").read_text())
    assert report["video"]["status"] == "failed"
    assert report["video"]["frames"] < report["video"]["expected_frames"]
    assert "SIGKILL" in report["video"]["error"]
    assert (earlier / "topdown.png").is_file()
    assert (earlier / "run.mp4").read_bytes() == GOOD  # the failed video never replaced the earlier one
    intact(earlier)


def test_sigterm_is_handled_like_ctrl_c(tmp_path: Path) -> None:
    import imageio

    out = tmp_path / "run"
    env = {**os.environ, "PYTHONPATH": str(Path(__file__).parent.parent)}
    proc = subprocess.Popen([sys.executable, "-m", "bipedsim", "run", "office", "--out", str(out), *VIDEO],
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True, env=env)
    try:
        deadline = time.monotonic() + 180
        while not list(out.glob(".run.*.mp4")) and time.monotonic() < deadline:  # the encoder is open
            time.sleep(0.2)
        time.sleep(5.0)
        proc.send_signal(signal.SIGTERM)
        _, err = proc.communicate(timeout=180)
    finally:
        if proc.poll() is None:
            proc.kill()
    assert "Traceback" not in err, err
    assert proc.returncode == interrupt.EXIT_SIGTERM, err
    assert "SIGTERM" in err.strip().splitlines()[-1]
    report = json.loads((out / "report.json").read_text())
    assert report["failure"] == "interrupted"
    assert report["video"]["status"] in ("ok", "interrupted")
    assert (out / "topdown.png").is_file()
    assert len(imageio.mimread(out / "run.mp4", memtest=False)) == report["video"]["frames"] >= 10
    assert not list(out.glob(".*"))


def test_the_stop_flag_ends_a_run_after_its_cycle(earlier: Path, capsys: pytest.CaptureFixture[str],
                                                  monkeypatch: pytest.MonkeyPatch) -> None:
    """A signal in ``flag`` mode never raises inside the run: the loop sees the flag and writes everything."""
    from bipedsim.execution.executive import Executive

    original = Executive.cycle

    def cycle_then_signal(self: Executive) -> object:
        record = original(self)
        if self.step >= 1:
            os.kill(os.getpid(), signal.SIGTERM)
        return record

    monkeypatch.setattr(Executive, "cycle", cycle_then_signal)
    rc, err = cli(["run", "trap", "--budget-expansions", "2000", "--max-steps", "50", "--out", str(earlier)], capsys)
    assert rc == interrupt.EXIT_SIGTERM, err
    assert err[-1] == "bipedsim: stopped by SIGTERM"
    report = json.loads((earlier / "report.json").read_text())
    assert report["failure"] == "interrupted" and 1 <= report["steps"] <= 2
    assert (earlier / "topdown.png").is_file()
    intact(earlier)
    assert signal.getsignal(signal.SIGTERM) is signal.SIG_DFL  # the handlers are restored


# -- large inputs ----------------------------------------------------------------------------------------------
def test_obstacle_ids_are_checked_in_linear_time(tmp_path: Path) -> None:
    """30k obstacles with ids load, and a duplicate id at the end is named (the old pairwise duplicate check
    took minutes at 100k; the generous bound only guards against that coming back, the load time itself is a
    benchmark figure)."""
    from bipedsim.world.parse import parse_world

    lines = [TRAP.split("obstacles:")[0], "obstacles:\n"]
    for i in range(30_000):
        x, y = 0.5 + (i % 300) * 0.04, 0.5 + (i // 300) * 0.1
        lines.append(f"- {{shape: box, id: o{i}, center: [{x:.2f}, {y:.2f}], size: [0.01, 0.01, 0.01]}}\n")
    lines.append("start:\n  position: [3.0, 6.0]\ngoal:\n  position: [12.0, 6.0]\n")
    reader = SpecReader.from_text("".join(lines), tmp_path / "many.yaml", WorldSpecError)
    t0 = time.perf_counter()
    world = parse_world(reader)
    elapsed = time.perf_counter() - t0
    assert len(world.obstacles) == 30_000
    assert elapsed < 60.0, f"{elapsed:.1f} s"
    lines.insert(-1, "- {shape: box, id: o7, center: [1.0, 1.0], size: [0.01, 0.01, 0.01]}\n")
    with pytest.raises(WorldSpecError, match="o7"):
        parse_world(SpecReader.from_text("".join(lines), tmp_path / "dup.yaml", WorldSpecError))
