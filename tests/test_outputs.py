"""A run's data outputs (``footholds.csv``, ``sensed.npz``), its progress on a non-terminal, its summary."""

from __future__ import annotations

import io
import json
import re
import time
from pathlib import Path

import numpy as np
import pytest

from bipedsim.cli import main
from bipedsim.errors import ReportError
from bipedsim.execution.footholds_csv import COLUMNS, read_footholds_csv
from bipedsim.execution.report import RunReport
from bipedsim.render.progress import Progress
from bipedsim.sensing.heightmap import SIDE, SURFACE, UNKNOWN, HeightMap

CONTROL = re.compile(r"[\x00-\x08\x0b-\x1f\x7f]")  # anything but tab and newline


@pytest.fixture(scope="module")
def short_run(tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("run")
    assert main(["run", "trap", "--out", str(out), "--max-steps", "6", "--budget-expansions", "3000"]) == 1
    return out


def test_footholds_csv_round_trips_the_report(short_run: Path) -> None:
    report = RunReport.load(short_run)
    header = (short_run / "footholds.csv").read_text().splitlines()[0]
    assert header == ",".join(COLUMNS)
    rows = read_footholds_csv(short_run / "footholds.csv")
    assert len(rows) == 2 + len(report.footholds)
    assert [r["side"] for r in rows[:2]] == ["left", "right"] and rows[0]["step"] == 0
    for row, f in zip(rows[2:], report.foothold_records(), strict=True):
        assert (row["x_m"], row["y_m"], row["z_m"], row["yaw_rad"]) == pytest.approx(
            (f.x_m, f.y_m, f.z_m, f.yaw_rad), abs=1e-6)
        assert row["side"] == f.side
    stepped = [c for c in report.cycles if c.executed is not None]
    assert [r["sim_time_s"] for r in rows[2:]] == [c.sim_time_s for c in stepped]
    assert [r["step"] for r in rows[2:]] == list(range(1, len(rows) - 1))


def test_sensed_npz_round_trips(short_run: Path, tmp_path: Path) -> None:
    hm = HeightMap.load_npz(short_run / "sensed.npz")
    assert hm.known.any() and (hm.state == UNKNOWN).any()
    with np.load(short_run / "sensed.npz") as z:  # plain numpy reads it too
        assert set(z.files) >= {"heights_m", "classes", "class_names", "cell_size_m", "origin_xy"}
        assert list(z["class_names"]) == ["unknown", "surface", "side"]
    rng = np.random.default_rng(3)
    ref = HeightMap.empty((2.0, 1.0), 0.05, origin_xy=(-1.0, 4.0))
    ref.heights_m[:] = rng.uniform(0, 0.3, ref.shape).astype(np.float32)
    ref.state[:] = rng.choice([UNKNOWN, SURFACE, SIDE], ref.shape)
    ref.variance_m2[:] = rng.uniform(0, 1e-4, ref.shape).astype(np.float32)
    ref.save_npz(tmp_path / "m.npz")
    back = HeightMap.load_npz(tmp_path / "m.npz")
    assert back.frame == ref.frame
    assert np.array_equal(back.heights_m, ref.heights_m) and np.array_equal(back.state, ref.state)
    assert np.array_equal(back.variance_m2, ref.variance_m2)


def test_bad_outputs_raise_report_errors(tmp_path: Path) -> None:
    with pytest.raises(ReportError, match="file not found"):
        HeightMap.load_npz(tmp_path / "none.npz")
    (tmp_path / "bad.npz").write_text("not an archive")
    with pytest.raises(ReportError, match="not a height map archive"):
        HeightMap.load_npz(tmp_path / "bad.npz")
    np.savez(tmp_path / "part.npz", heights_m=np.zeros((2, 2)))
    with pytest.raises(ReportError, match="classes: missing"):
        HeightMap.load_npz(tmp_path / "part.npz")
    (tmp_path / "f.csv").write_text("a,b\n1,2\n")
    with pytest.raises(ReportError, match="expected the columns"):
        read_footholds_csv(tmp_path / "f.csv")


def test_summary_counts_the_whole_process(short_run: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
                                          ) -> None:
    assert main(["run", "trap", "--out", str(tmp_path), "--max-steps", "2", "--budget-expansions", "2000",
                 "--json"]) == 1
    out = json.loads(capsys.readouterr().out)
    assert out["process_wall_time_s"] >= out["wall_time_s"] > 0


class _Tty(io.StringIO):
    def isatty(self) -> bool:
        return True


def test_progress_off_a_terminal_writes_plain_lines_only() -> None:
    log = io.StringIO()
    with Progress(total=10, label="run trap", unit="cycles", stream=log, log_interval_s=0.0) as bar:
        for i in range(1, 6):
            bar.update(done=i, total=20, state="walking")
    text = log.getvalue()
    assert text and not CONTROL.search(text)
    assert text.splitlines()[-1].startswith("run trap: 5/20 cycles, walking")
    quiet = io.StringIO()
    with Progress(total=10, stream=quiet) as bar:  # shorter than log_interval_s: nothing at all
        bar.update(done=5)
    assert quiet.getvalue() == ""


def test_progress_on_a_terminal_is_a_bar_holding_events() -> None:
    tty = _Tty()
    bar = Progress(total=10, label="run trap", unit="cycles", stream=tty, interval_s=0.0, hold_s=60.0)
    bar.update(done=1, state="walking")
    bar.update(done=2, state="replanning: edge a-b blocked")
    bar.update(done=3, state="walking")  # the event stays shown for hold_s
    assert bar.state == "replanning: edge a-b blocked"
    bar.close()
    text = tty.getvalue()
    assert "\r" in text and "3/10 cycles" in text and "replanning" in text and "%|" in text
    short = Progress(total=10, stream=_Tty(), hold_s=0.0)
    short.update(done=1, state="walking")
    short.update(done=2, state="longer search")
    time.sleep(0.01)
    short.update(done=3, state="walking")
    assert short.state == "walking"
    short.close()


def test_run_logs_have_no_control_characters(tmp_path: Path) -> None:
    import subprocess
    import sys

    proc = subprocess.run([sys.executable, "-m", "bipedsim", "run", "trap", "--out", str(tmp_path), "--max-steps",
                           "3", "--budget-expansions", "2000"], capture_output=True, text=True, timeout=300,
                          env={**__import__("os").environ, "BIPEDSIM_PROGRESS_INTERVAL_S": "0"})
    assert proc.returncode == 1, proc.stderr
    assert not CONTROL.search(proc.stderr + proc.stdout)
    assert "run trap: " in proc.stderr  # the plain progress lines
