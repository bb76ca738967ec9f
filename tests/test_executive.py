"""The three tiers together: whole runs on bundled worlds (deterministic expansion budgets)."""

from __future__ import annotations

import json
import math
import os
import subprocess
import sys
from pathlib import Path
from typing import Any

import golden_runs
import pytest
import world_runs as world_runs_module

from bipedsim.execution.executive import Executive
from bipedsim.execution.options import RunOptions
from bipedsim.execution.report import RunReport
from bipedsim.resources import bundled_worlds
from bipedsim.world import load_world

DETERMINISTIC = world_runs_module.DETERMINISTIC

#: The world built to be unreachable (a goal room without a door).
UNREACHABLE = "sealed_room"
#: Bundled worlds too large to walk in the test run (their setup and route are tested in test_campus.py).
LONG_WALKS = ("campus",)
#: The bundled worlds every run test walks.
WALKED = [n for n in bundled_worlds() if n not in LONG_WALKS]
#: Longest runs first, so that two processes finish at about the same time.
LONGEST_FIRST = ["double_blocked", "blocked_hallway", "office", "moving_goal", "temporary_blockage"]


def run_world(name: str, **overrides: object) -> tuple[RunReport, Executive]:
    options = RunOptions().with_overrides({**DETERMINISTIC, **overrides})
    ex = Executive(load_world(name), options)
    report = ex.run()
    return report, ex


@pytest.fixture(scope="module")
def world_runs() -> dict[str, dict[str, Any]]:
    """Every bundled world run once with default options in deterministic mode, checked on the ground truth."""
    names = sorted(WALKED, key=lambda n: (LONGEST_FIRST.index(n) if n in LONGEST_FIRST else 99, n))
    return world_runs_module.run_many(names, workers=min(2, os.cpu_count() or 1))


@pytest.mark.parametrize("name", WALKED)
def test_every_bundled_world_reaches_the_goal_except_the_sealed_room(
        world_runs: dict[str, dict[str, Any]], name: str) -> None:
    r = world_runs[name]["report"]
    if name == UNREACHABLE:
        assert not r["reached_goal"] and r["failure"] == "no_route"
        assert r["steps"] < 200 and r["blocked_edges"]
    else:
        assert r["reached_goal"] and r["failure"] is None, (r["failure"], r["steps"], r["blocked_edges"])
        assert r["steps"] == len(r["footholds"]) > 10


@pytest.mark.parametrize("name", WALKED)
def test_every_executed_foothold_and_swing_is_valid_on_ground_truth(
        world_runs: dict[str, dict[str, Any]], name: str) -> None:
    run = world_runs[name]
    assert run["report"]["footholds"] or name == UNREACHABLE
    assert run["violations"] == []


@pytest.mark.parametrize("name", WALKED)
def test_no_executed_stance_brings_a_wall_within_the_body_radius_of_the_pelvis(
        world_runs: dict[str, dict[str, Any]], name: str) -> None:
    assert world_runs[name]["body_violations"] == []


@pytest.mark.parametrize("name", WALKED)
def test_urdf_feet_stand_on_the_last_footholds(world_runs: dict[str, dict[str, Any]], name: str) -> None:
    for dxy_m, dz_m, dyaw_rad in world_runs[name]["foot_errors"]:
        assert dxy_m < 0.01 and dz_m < 0.01 and dyaw_rad < math.radians(2)


@pytest.mark.parametrize("name", WALKED)
def test_runs_match_the_recorded_golden_runs(world_runs: dict[str, dict[str, Any]], name: str) -> None:
    """Same footholds, routes, replans, blocks and outcome as the runs recorded before the tier redesign."""
    golden = golden_runs.load_golden()
    assert name in golden, f"{name}: no recorded run (python tests/golden_runs.py record)"
    got = golden_runs.summary(world_runs[name]["report"])
    want = golden[name]
    for key in ("failure", "reached_goal", "replans", "blocked_edges", "routes", "steps"):
        assert got[key] == want[key], (key, got[key], want[key])
    assert got["footholds"] == want["footholds"]


def test_terrain_run_climbs_the_stairs(world_runs: dict[str, dict[str, Any]]) -> None:
    r = world_runs["terrain"]["report"]
    zs = [f[2] for f in r["footholds"]]
    assert max(zs) > 0.3 - 0.01, "climbed the stairs"
    assert r["path_length_m"] > 14.0
    for key in ("sense", "costtogo", "footstep", "cycle"):
        assert set(r["timing_ms"][key]) == {"median", "p95", "max"}
    assert r["options"]["footsteps"]["budget_expansions"] == 20000


def test_blocked_hallway_replans_and_reaches_goal(world_runs: dict[str, dict[str, Any]]) -> None:
    r = world_runs["blocked_hallway"]["report"]
    assert r["reached_goal"]
    assert r["replans"] >= 1 and r["blocked_edges"]
    kinds = [e["kind"] for e in r["escalations"]]
    assert kinds.index("longer_search") < kinds.index("block_edge") < kinds.index("replan")
    assert len(r["routes"]) >= 2 and r["routes"][0] != r["routes"][-1]


def test_double_blocked_blocks_two_halls_and_backtracks(world_runs: dict[str, dict[str, Any]]) -> None:
    r = world_runs["double_blocked"]["report"]
    assert r["reached_goal"]
    assert len(r["blocked_edges"]) >= 2 and r["replans"] >= 2
    # backtracking: the robot comes back to a vertex of the final route it had left long before
    mids = _midpoints(r)
    revisited = []
    for name, xy in zip(r["routes"][-1][1:-1], r["route_waypoints_xy"][-1][1:-1], strict=True):
        near = [i for i, m in enumerate(mids) if math.dist(m, xy) < 1.5]
        if any(b - a > 50 for a, b in zip(near, near[1:], strict=False)):  # left it, and came back
            revisited.append(name)
    assert revisited, r["routes"]


def _midpoints(report: dict[str, Any]) -> list[tuple[float, float]]:
    feet = {f[4]: f for f in report["start_footholds"]}
    out = []
    for f in report["footholds"]:
        feet[f[4]] = f
        out.append(((feet["left"][0] + feet["right"][0]) / 2, (feet["left"][1] + feet["right"][1]) / 2))
    return out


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


def test_release_frees_the_walks_state_and_keeps_the_report() -> None:
    import pybullet as p

    from bipedsim.execution.executive import RELEASED_STATE
    from bipedsim.heap import return_freed_memory

    report, ex = run_world("trap", max_steps=3)
    try:
        client, before = ex.client, report.to_dict()
        assert ex.map.allocated_cells > 0 and p.isConnected(client)
        ex.release()
        assert not p.isConnected(client)
        for name in RELEASED_STATE:
            assert not hasattr(ex, name), name
        assert ex.report is report and report.to_dict() == before and ex.step == 3
        ex.release()  # idempotent, as is close afterwards
        assert return_freed_memory() == sys.platform.startswith("linux")
    finally:
        ex.close()
