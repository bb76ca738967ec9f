"""The robot as a sweep axis: one tiny sweep walks the bundled biped and the G1 a few steps on one world."""

from __future__ import annotations

import contextlib
import csv
import io
import json
import math
from pathlib import Path

import pytest

from bipedsim.cli import main
from bipedsim.experiments.sweep_spec import load_sweep
from bipedsim.robot.spec import load_robot

SWEEP = """\
name: robots
worlds: [trap]
seeds: [0]
base_options:
  max_steps: 3
  footsteps.budget_expansions: 2000
options:
  robot: [biped, g1]
"""


def test_sweep_varies_the_robot(tmp_path: Path) -> None:
    path = tmp_path / "robots.yaml"
    path.write_text(SWEEP)
    spec = load_sweep(path)
    assert spec.varied_keys == ("robot",)
    assert [dict(r.varied)["robot"] for r in spec.runs] == ["biped", "g1"]
    with contextlib.redirect_stdout(io.StringIO()):
        assert main(["sweep", str(path), "--out", str(tmp_path / "out"), "--jobs", "1"]) == 0
    with (tmp_path / "out" / "results.csv").open(encoding="utf-8") as f:
        rows = list(csv.DictReader(f))
    assert [(r["robot"], r["status"], r["steps"]) for r in rows] == [("biped", "done", "3"), ("g1", "done", "3")]
    for row in rows:
        report = json.loads((tmp_path / "out" / "runs" / f"{row['run_id']}.json").read_text())["report"]
        assert report["options"]["robot"] == row["robot"]
        # each run stood on its own robot's feet: the start stance is that robot's stance width
        (lx, ly, *_), (rx, ry, *_) = report["start_footholds"]
        assert math.dist((lx, ly), (rx, ry)) == pytest.approx(load_robot(row["robot"]).stance_width_m, abs=1e-6)
    summary = (tmp_path / "out" / "summary.md").read_text()
    assert "### robot" in summary and "| g1 | 1 | 0 |" in summary
