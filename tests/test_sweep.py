"""Experiment sweeps: the spec, local workers (interrupted and resumed, crashes, errors), Ray, bad files."""

from __future__ import annotations

import csv
import functools
import io
import json
import os
import signal
import subprocess
import sys
import time
from contextlib import redirect_stdout
from pathlib import Path
from typing import Any

import pytest

from bipedsim.cli import main
from bipedsim.experiments.sweep import run_sweep
from bipedsim.experiments.sweep_engines import LocalEngine, execute_run
from bipedsim.experiments.sweep_spec import RunSpec, load_sweep

SMALL = """\
name: small
worlds: [terrain, trap]
seeds: [0, 1]
base_options:
  max_steps: 3
  footsteps:
    budget_expansions: 2000
options:
  footsteps.heuristic: [euclidean, costtogo]
"""

#: Columns that depend on the wall clock or on which engine ran a run.
CLOCK_COLUMNS = {"sense_ms_median", "costtogo_ms_median", "footstep_ms_median", "cycle_ms_median", "wall_time_s"}


def read_rows(directory: Path) -> list[dict[str, str]]:
    with (directory / "results.csv").open(encoding="utf-8") as f:
        return list(csv.DictReader(f))


def reports_without_timing(directory: Path) -> dict[str, dict[str, Any]]:
    out = {}
    for p in sorted((directory / "runs").glob("*.json")):
        rep = json.loads(p.read_text())["report"]
        rep.pop("timing_ms")
        rep.pop("wall_time_s")
        out[p.stem] = rep
    return out


@pytest.fixture(scope="module")
def small_yaml(tmp_path_factory: pytest.TempPathFactory) -> Path:
    p = tmp_path_factory.mktemp("sweep") / "small.yaml"
    p.write_text(SMALL)
    return p


@pytest.fixture(scope="module")
def local_sweep(small_yaml: Path) -> tuple[Path, list[int], str]:
    """The small sweep with --jobs 2, killed after its first results, then resumed.

    Returns the folder, the mtimes of the records written before the kill and the resumed sweep's stdout.
    """
    out = small_yaml.parent / "local"
    proc = subprocess.Popen([sys.executable, "-m", "bipedsim", "sweep", str(small_yaml), "--out", str(out),
                             "--jobs", "2"], start_new_session=True, stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL)
    deadline = time.monotonic() + 60
    while not list((out / "runs").glob("*.json")) and time.monotonic() < deadline and proc.poll() is None:
        time.sleep(0.05)
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait()
    before = sorted((out / "runs").glob("*.json"))
    assert 1 <= len(before) < 8, "the sweep was killed after its first results"
    mtimes = [p.stat().st_mtime_ns for p in before]
    buf = io.StringIO()
    with redirect_stdout(buf):
        assert main(["sweep", str(small_yaml), "--out", str(out), "--jobs", "2"]) == 0
    assert [p.stat().st_mtime_ns for p in before] == mtimes, "finished runs are skipped on resume"
    return out, mtimes, buf.getvalue()


def test_spec_product_ids_and_values(small_yaml: Path) -> None:
    spec = load_sweep(small_yaml)
    assert spec.name == "small" and spec.varied_keys == ("footsteps.heuristic",)
    assert len(spec.runs) == 8 and len({r.run_id for r in spec.runs}) == 8
    assert {(r.world, r.seed, dict(r.varied)["footsteps.heuristic"]) for r in spec.runs} == {
        (w, s, h) for w in ("terrain", "trap") for s in (0, 1) for h in ("euclidean", "costtogo")}
    assert [r.run_id for r in load_sweep(small_yaml).runs] == [r.run_id for r in spec.runs]  # stable
    opts = spec.runs[0].options()
    assert opts.max_steps == 3 and opts.footsteps.budget_expansions == 2000 and opts.deterministic


def test_explicit_runs_and_canonical_values(tmp_path: Path) -> None:
    p = tmp_path / "runs.yaml"
    p.write_text("worlds: [trap]\nseeds: 2\nruns:\n  - {seed: 5, options: {sensor.range_m: 2}}\n"
                 "  - options: {sensor: {range_m: 3.5}, max_steps: 4}\n")
    spec = load_sweep(p)
    assert spec.name == "runs" and spec.varied_keys == ("sensor.range_m", "max_steps")
    assert [(r.seed, dict(r.varied)["sensor.range_m"]) for r in spec.runs] == [(5, 2.0), (0, 3.5), (1, 3.5)]
    assert dict(spec.runs[0].varied)["max_steps"] is None  # the default where a run does not set it
    assert isinstance(dict(spec.runs[0].overrides)["sensor.range_m"], float)


def test_local_interrupted_and_resumed(local_sweep: tuple[Path, list[int], str], small_yaml: Path) -> None:
    out, before, stdout = local_sweep
    assert f"{len(before)} already done" in stdout
    spec = load_sweep(small_yaml)
    rows = read_rows(out)
    assert [r["run_id"] for r in rows] == [r.run_id for r in spec.runs]  # rebuilt in sweep order
    assert list(rows[0])[:4] == ["run_id", "world", "seed", "footsteps.heuristic"]
    for row, run in zip(rows, spec.runs, strict=True):
        assert (row["world"], int(row["seed"]), row["footsteps.heuristic"]) == (
            run.world, run.seed, dict(run.varied)["footsteps.heuristic"])
        assert row["status"] == "done" and row["error"] == "" and row["attempts"] == "1"
        assert row["failure"] == "max_steps" and row["steps"] == "3" and float(row["path_length_m"]) > 0
        assert float(row["cycle_ms_median"]) > 0
    summary = (out / "summary.md").read_text()
    assert "### footsteps.heuristic" in summary and "| euclidean | 4 | 0 |" in summary
    assert (out / "plot_footsteps_heuristic.png").stat().st_size > 1000


def _flaky_runner(marker_dir: Path, spec: RunSpec) -> dict[str, Any]:
    """Seed 1's worker dies on its first attempt; seed 2 always raises."""
    if spec.seed == 1 and not (marker_dir / "crashed").exists():
        (marker_dir / "crashed").touch()
        os._exit(3)
    if spec.seed == 2:
        raise RuntimeError("planner exploded")
    return execute_run(spec)


def test_crashed_worker_retried_and_errors_recorded(tmp_path: Path) -> None:
    p = tmp_path / "flaky.yaml"
    p.write_text("worlds: [trap]\nseeds: [0, 1, 2]\nbase_options: {max_steps: 2, "
                 "footsteps.budget_expansions: 1000}\n")
    spec = load_sweep(p)
    engine = LocalEngine(2, runner=functools.partial(_flaky_runner, tmp_path))
    result = run_sweep(spec, tmp_path / "out", engine)
    assert (result.total, result.done, result.errors, result.attempts) == (3, 2, 1, 5)
    rows = {r["seed"]: r for r in read_rows(tmp_path / "out")}
    assert rows["0"]["status"] == "done" and rows["0"]["attempts"] == "1"
    assert rows["1"]["status"] == "done" and rows["1"]["attempts"] == "2"
    assert rows["2"]["status"] == "error" and rows["2"]["attempts"] == "2"
    assert rows["2"]["error"] == "RuntimeError: planner exploded"
    record = json.loads((tmp_path / "out" / "runs" / f"{spec.runs[2].run_id}.json").read_text())
    assert record["report"] is None and record["status"] == "error"


def test_ray_rows_equal_local(local_sweep: tuple[Path, list[int], str], small_yaml: Path) -> None:
    pytest.importorskip("ray")
    out = small_yaml.parent / "ray"
    assert main(["sweep", str(small_yaml), "--out", str(out), "--ray", "--jobs", "2"]) == 0
    local_rows, ray_rows = read_rows(local_sweep[0]), read_rows(out)

    def stable(rows: list[dict[str, str]]) -> list[dict[str, str]]:
        return [{k: v for k, v in r.items() if k not in CLOCK_COLUMNS} for r in rows]

    assert len(ray_rows) == 8 and stable(ray_rows) == stable(local_rows)
    assert reports_without_timing(out) == reports_without_timing(local_sweep[0])
    assert {json.loads(p.read_text())["engine"] for p in (out / "runs").glob("*.json")} == {"ray"}


@pytest.mark.parametrize(("text", "where"), [
    ("worlds: [trap]\noptions:\n  sensor.rang_m: [2, 4]\n", ":3: options.sensor.rang_m[0]: unknown option"),
    ("worlds: [trap]\noptions:\n  sensor.range_m:\n    - 2\n    - far\n", ":5: options.sensor.range_m[1]:"),
    ("worlds: [trap, nowhere]\n", ":1: worlds[1]: no such world"),
    ("seeds: [0]\n", ":1: worlds: required key is missing"),
    ("worlds: [trap]\nseeds: [0]\nrepeats: 3\n", ":3: repeats: unknown key"),
    ("worlds: [trap]\noptions:\n  seed: [1, 2]\n", ":3: options.seed: set seeds with the top-level seeds list"),
    ("worlds: [trap]\noptions: {max_steps: [3]}\nruns: [{seed: 1}]\n", ":3: runs: give either options"),
    ("worlds: [trap]\nruns:\n  - {seed: 1, option: {}}\n", ":3: runs[0].option: unknown key"),
    ("worlds: [trap]\noptions:\n  robot: [biped, nosuch]\n", ":3: options.robot[1]: nosuch: no such file"),
])
def test_bad_sweep_file_exits_2(tmp_path: Path, capsys: pytest.CaptureFixture[str], text: str,
                                where: str) -> None:
    p = tmp_path / "bad.yaml"
    p.write_text(text)
    assert main(["sweep", str(p), "--out", str(tmp_path / "out")]) == 2
    err = capsys.readouterr().err.strip()
    assert err.count("\n") == 0 and f"{p}{where}" in err, err
