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
        on the true map or whose swing does not clear the true terrain), ``body_violations`` (one line per
        executed stance with true terrain more than the robot's body clearance height above the higher foot
        within the body radius of the feet's midpoint, where the pelvis stands), ``foot_errors`` (the URDF's last foot
        poses against the last footholds: ``[dxy_m, dz_m, dyaw_rad]`` per side), ``max_foot_error`` (the
        largest ``[distance_m, dyaw_rad]`` of a foot link from its foothold after any step, both feet).
    """
    from bipedsim.execution.executive import Executive
    from bipedsim.execution.options import RunOptions
    from bipedsim.execution.report import CycleRecord, foothold_of
    from bipedsim.planning.footsteps import Foothold, foothold_is_feasible, swing_is_clear
    from bipedsim.robot.biped import BipedPose
    from bipedsim.sensing.ground_truth import ground_truth_heightmap
    from bipedsim.world import load_world

    options = RunOptions().with_overrides({**DETERMINISTIC, **(overrides or {})})
    ex = Executive(load_world(name), options)
    feet = {f.side: f for f in (ex.stance.left, ex.stance.right)}
    truth: dict[str, Any] = {"map": None, "events": -1}
    violations: list[str] = []
    worst = [0.0, 0.0]

    def foot_error(ex: Executive, side: str, f: Foothold) -> tuple[float, float]:
        xyz, foot_yaw = ex.biped.foot_pose_in_world(side)
        dyaw = math.atan2(math.sin(foot_yaw - f.yaw_rad), math.cos(foot_yaw - f.yaw_rad))
        return math.dist((float(xyz[0]), float(xyz[1]), float(xyz[2])), (f.x_m, f.y_m, f.z_m)), abs(dyaw)
    body_violations: list[str] = []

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
        for s, f in feet.items():
            d, a = foot_error(ex, s, f)
            worst[0], worst[1] = max(worst[0], d), max(worst[1], a)
        near = _nearest_tall_m(truth["map"], feet["left"], feet["right"], ex.robot.body_radius_m,
                               ex.robot.body_clearance_height_m)
        if near < ex.robot.body_radius_m:
            body_violations.append(f"step {record.step}: a wall or tall obstacle {near:.3f} m from the pelvis")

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
    return {"report": report.to_dict(), "violations": violations, "body_violations": body_violations,
            "foot_errors": foot_errors, "max_foot_error": worst}


def _nearest_tall_m(hm: Any, a: Any, b: Any, radius_m: float, clearance_m: float) -> float:
    """Distance from the midpoint of feet ``a`` and ``b`` to the nearest cell centre of ``hm`` (within
    ``radius_m`` plus a cell) rising more than ``clearance_m`` above the higher foot; ``inf`` when none."""
    import numpy as np

    mx, my = (a.x_m + b.x_m) / 2, (a.y_m + b.y_m) / 2
    c = hm.cell_size_m
    ox, oy = hm.origin_xy
    r = int(math.ceil(radius_m / c)) + 1
    ix, iy = int((mx - ox) / c), int((my - oy) / c)
    x0, y0 = max(0, ix - r), max(0, iy - r)
    x1, y1 = min(hm.shape[1], ix + r + 1), min(hm.shape[0], iy + r + 1)
    tall = hm.heights_m[y0:y1, x0:x1] > max(a.z_m, b.z_m) + clearance_m + 1e-6
    jy, jx = np.nonzero(tall)
    if not len(jx):
        return math.inf
    d = np.hypot(ox + (x0 + jx + 0.5) * c - mx, oy + (y0 + jy + 0.5) * c - my)
    return float(d.min())


def run_many(names: list[str], workers: int) -> dict[str, dict[str, Any]]:
    """:func:`run_checked` for every world, ``workers`` processes at a time (fresh interpreters)."""
    if workers <= 1:
        return {name: run_checked(name) for name in names}
    with ProcessPoolExecutor(max_workers=workers, mp_context=get_context("spawn")) as pool:
        futures = {name: pool.submit(run_checked, name) for name in names}
        return {name: f.result() for name, f in futures.items()}


def run_jobs(jobs: dict[str, tuple[str, dict[str, Any]]], workers: int) -> dict[str, dict[str, Any]]:
    """:func:`run_checked` for every ``key -> (world, overrides)``, ``workers`` processes at a time."""
    if workers <= 1:
        return {key: run_checked(name, o) for key, (name, o) in jobs.items()}
    with ProcessPoolExecutor(max_workers=workers, mp_context=get_context("spawn")) as pool:
        futures = {key: pool.submit(run_checked, name, o) for key, (name, o) in jobs.items()}
        return {key: f.result() for key, f in futures.items()}
