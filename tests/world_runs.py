"""Whole runs of bundled worlds, checked against the ground truth while they walk (used by test_executive).

A run is made in its own process so that several worlds run side by side; it returns a plain dict (the
report and what the checks found), picklable across processes.
"""

from __future__ import annotations

import math
from concurrent.futures import ProcessPoolExecutor
from multiprocessing import get_context
from typing import Any

#: Deterministic mode for whole-run tests: planning does not depend on the machine's speed.
DETERMINISTIC = {"footsteps.budget_expansions": 20000, "seed": 1}


def run_checked(name: str, overrides: dict[str, Any] | None = None) -> dict[str, Any]:
    """Run bundled world ``name`` and check every step on the ground truth of the scene as it stood then.

    Returns:
        ``report`` (the report as a dict), ``violations`` (one line per executed foothold that is infeasible
        on the true map or whose swing does not clear the true terrain), ``foot_errors`` (the URDF's last foot
        poses against the last footholds: ``[dxy_m, dz_m, dyaw_rad]`` per side).
    """
    from bipedsim.execution.executive import Executive
    from bipedsim.execution.options import RunOptions
    from bipedsim.execution.report import CycleRecord, foothold_of
    from bipedsim.planning.footsteps import foothold_is_feasible, swing_is_clear
    from bipedsim.robot.biped import BipedPose
    from bipedsim.sensing.ground_truth import ground_truth_heightmap
    from bipedsim.world import load_world

    options = RunOptions().with_overrides({**DETERMINISTIC, **(overrides or {})})
    ex = Executive(load_world(name), options)
    feet = {f.side: f for f in (ex.stance.left, ex.stance.right)}
    truth: dict[str, Any] = {"map": None, "events": -1}
    violations: list[str] = []

    def check(ex: Executive, record: CycleRecord, _poses: list[BipedPose]) -> None:
        if record.executed is None:
            return
        if truth["events"] != len(ex.report.events):  # the scene changed (or this is the first step)
            truth["map"] = ground_truth_heightmap(ex.scene, ex.map.cell_size_m)
            truth["events"] = len(ex.report.events)
        new = foothold_of(record.executed)
        side = new.side
        if not foothold_is_feasible(truth["map"], new, ex.robot, ex.footsteps.terrain):
            violations.append(f"step {record.step}: foothold {record.executed} infeasible on the true map")
        if not swing_is_clear(truth["map"], feet[side], new, ex.robot):
            violations.append(f"step {record.step}: swing to {record.executed} does not clear the true terrain")
        feet[side] = new

    ex.observers.append(check)
    try:
        report = ex.run()
        foot_errors = []
        for side, f in feet.items():
            xyz, foot_yaw = ex.biped.foot_pose_in_world(side)
            dyaw = math.atan2(math.sin(foot_yaw - f.yaw_rad), math.cos(foot_yaw - f.yaw_rad))
            foot_errors.append([math.hypot(xyz[0] - f.x_m, xyz[1] - f.y_m), abs(xyz[2] - f.z_m), abs(dyaw)])
    finally:
        ex.close()
    return {"report": report.to_dict(), "violations": violations, "foot_errors": foot_errors}


def run_many(names: list[str], workers: int) -> dict[str, dict[str, Any]]:
    """:func:`run_checked` for every world, ``workers`` processes at a time (fresh interpreters)."""
    if workers <= 1:
        return {name: run_checked(name) for name in names}
    with ProcessPoolExecutor(max_workers=workers, mp_context=get_context("spawn")) as pool:
        futures = {name: pool.submit(run_checked, name) for name in names}
        return {name: f.result() for name, f in futures.items()}
