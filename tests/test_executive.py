"""The three tiers together: whole runs on bundled worlds (deterministic expansion budgets)."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from bipedsim.execution.executive import Executive
from bipedsim.execution.options import RunOptions
from bipedsim.execution.report import RunReport
from bipedsim.planning.footsteps import Foothold, foothold_is_feasible, swing_is_clear
from bipedsim.sensing.ground_truth import ground_truth_heightmap
from bipedsim.world.spec import load_world

DETERMINISTIC = {"footsteps.budget_expansions": 20000}


def run_world(name: str, **overrides: object) -> tuple[RunReport, Executive]:
    options = RunOptions().with_overrides({**DETERMINISTIC, **overrides})
    ex = Executive(load_world(name), options)
    report = ex.run()
    return report, ex


@pytest.fixture(scope="module")
def terrain_run() -> tuple[RunReport, Executive]:
    report, ex = run_world("terrain")
    yield report, ex
    ex.close()


def test_terrain_run_reaches_goal(terrain_run: tuple[RunReport, Executive]) -> None:
    report, _ = terrain_run
    assert report.reached_goal and report.failure is None
    assert report.steps == len(report.footholds) > 30
    zs = [f[2] for f in report.footholds]
    assert max(zs) > 0.3 - 0.01, "climbed the stairs"
    assert report.path_length_m > 14.0
    for key in ("sense", "costtogo", "footstep", "cycle"):
        assert set(report.timing_ms[key]) == {"median", "p95", "max"}
    assert report.options["footsteps"]["budget_expansions"] == 20000


def test_every_executed_foothold_and_swing_is_valid_on_ground_truth(
        terrain_run: tuple[RunReport, Executive]) -> None:
    report, ex = terrain_run
    truth = ground_truth_heightmap(ex.scene, ex.map.cell_size_m)
    feet = {f[4]: Foothold(*f[:4], f[4]) for f in report.start_footholds}
    for f in report.footholds:
        new = Foothold(f[0], f[1], f[2], f[3], f[4])
        assert foothold_is_feasible(truth, new, ex.robot, ex.footsteps.tcfg), f
        assert swing_is_clear(truth, feet[new.side], new, ex.robot), f
        feet[new.side] = new


def test_urdf_feet_stand_on_the_last_footholds(terrain_run: tuple[RunReport, Executive]) -> None:
    report, ex = terrain_run
    last = {f[4]: f for f in report.footholds}
    for side, f in last.items():
        xyz, yaw = ex.biped.foot_pose_in_world(side)
        assert abs(xyz[0] - f[0]) < 0.01 and abs(xyz[1] - f[1]) < 0.01 and abs(xyz[2] - f[2]) < 0.01


def test_blocked_hallway_replans_and_reaches_goal() -> None:
    report, ex = run_world("blocked_hallway")
    ex.close()
    assert report.reached_goal
    assert report.replans >= 1 and report.blocked_edges
    kinds = [e["kind"] for e in report.escalations]
    assert kinds.index("longer_search") < kinds.index("block_edge") < kinds.index("replan")
    assert len(report.routes) >= 2 and report.routes[0] != report.routes[-1]


def test_sealed_room_ends_with_no_route_in_bounded_steps() -> None:
    report, ex = run_world("sealed_room")
    ex.close()
    assert not report.reached_goal and report.failure == "no_route"
    assert report.steps < 200 and report.blocked_edges


def test_same_seed_same_report() -> None:
    a, ea = run_world("trap", max_steps=12, seed=5)
    ea.close()
    b, eb = run_world("trap", max_steps=12, seed=5)
    eb.close()
    assert a.without_timing() == b.without_timing()
    assert a.failure == "max_steps" and a.steps > 5


def test_run_command_writes_report_and_exit_status(tmp_path: Path) -> None:
    proc = subprocess.run([sys.executable, "-m", "bipedsim", "run", "trap", "--out", str(tmp_path),
                           "--budget-expansions", "5000", "--max-steps", "4"], capture_output=True, text=True,
                          timeout=300)
    assert proc.returncode == 1, proc.stderr
    report = json.loads((tmp_path / "report.json").read_text())
    assert report["failure"] == "max_steps" and report["steps"] <= 4
    for key in ("world", "seed", "reached_goal", "failure", "steps", "path_length_m", "footholds", "routes",
                "replans", "blocked_edges", "expansions", "timing_ms", "sim_time_s", "wall_time_s"):
        assert key in report
    assert (tmp_path / "topdown.png").stat().st_size > 10_000
    bad = subprocess.run([sys.executable, "-m", "bipedsim", "run", "trap", "--set", "sensor.range_m=-1"],
                         capture_output=True, text=True, timeout=120)
    assert bad.returncode == 2 and "range_m" in bad.stderr and "Traceback" not in bad.stderr
