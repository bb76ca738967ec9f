"""A MovingAI scenario started facing the goal, with and without the look-around; cost of the first cycle.

Usage: python scripts/bench_look_around.py [--map room-32-32-4] [--line 10] [--repeats 5] [--json]

The scenario world (1 m cells) is built as ``bipedsim scenarios`` builds it, except that the robot starts
facing straight at the goal (yaw-to-goal) instead of along the shortest path: in a small room that can mean
facing a wall. Each setting (``sensor.look_around_scans`` 4 and 1) runs once to the end in deterministic mode
(``footsteps.budget_expansions`` 20000); then the first cycle alone (scan, look-around, planning, one step)
is timed ``--repeats`` times on a fresh executive (median and range, wall-clock, machine-dependent).
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import math
import statistics
import time
from pathlib import Path
from typing import Any

from bipedsim.execution.executive import Executive
from bipedsim.execution.options import RunOptions
from bipedsim.maps.movingai import read_movingai_map, read_scenarios
from bipedsim.maps.scenario_world import ScenarioMap
from bipedsim.world import Pose2D, World

DATA = Path(__file__).resolve().parents[1].parent / "shared" / "data" / "movingai"


def yaw_to_goal_world(map_name: str, line: int) -> World:
    """The scenario on ``line`` of ``MAP-random-1.scen``, its start turned to face the goal."""
    smap = ScenarioMap(read_movingai_map(DATA / f"{map_name}.map"))
    scenario = next(s for s in read_scenarios(DATA / f"{map_name}-random-1.scen") if s.line == line)
    world = smap.world(scenario)
    (sx, sy), (gx, gy) = world.start.position_xy, world.goal.position_xy
    return dataclasses.replace(world, start=Pose2D((sx, sy), math.atan2(gy - sy, gx - sx)))


def run_once(world: World, options: RunOptions) -> dict[str, Any]:
    ex = Executive(world, options)
    try:
        r = ex.run()
    finally:
        ex.close()
    return {"reached_goal": r.reached_goal, "failure": r.failure, "steps": r.steps,
            "escalations": [e["kind"] for e in r.escalations]}


def first_cycle_ms(world: World, options: RunOptions, repeats: int) -> dict[str, list[float]]:
    """Wall-clock of the first cycle and of its sensing part (scans and fusion) [ms], one entry per repeat."""
    out: dict[str, list[float]] = {"cycle": [], "sense": []}
    for _ in range(repeats):
        ex = Executive(world, options)
        try:
            ex.start()
            t0 = time.perf_counter()
            ex.cycle()
            out["cycle"].append((time.perf_counter() - t0) * 1e3)
            out["sense"].append(ex.finish().timing_ms["sense"]["median"])
        finally:
            ex.close()
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--map", default="room-32-32-4")
    ap.add_argument("--line", type=int, default=10)
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args()
    world = yaw_to_goal_world(args.map, args.line)
    results: dict[str, Any] = {"world": world.name, "start_yaw_rad": round(world.start.yaw_rad, 4)}
    for scans in (4, 1):
        options = RunOptions().with_overrides({"footsteps.budget_expansions": 20000,
                                               "sensor.look_around_scans": scans})
        ms = first_cycle_ms(world, options, args.repeats)
        results[f"look_around_scans={scans}"] = {
            **run_once(world, options), "first_cycle_ms_median": round(statistics.median(ms["cycle"]), 1),
            "first_cycle_ms_min": round(min(ms["cycle"]), 1), "first_cycle_ms_max": round(max(ms["cycle"]), 1),
            "first_sense_ms_median": round(statistics.median(ms["sense"]), 1)}
    if args.json:
        print(json.dumps(results, indent=2))
        return
    print(f"{results['world']} (start yaw {results['start_yaw_rad']} rad, facing the goal)")
    for key, r in results.items():
        if isinstance(r, dict):
            print(f"  {key}: reached={r['reached_goal']} failure={r['failure']} steps={r['steps']} "
                  f"escalations={r['escalations']} first cycle {r['first_cycle_ms_median']} ms median "
                  f"({r['first_cycle_ms_min']}-{r['first_cycle_ms_max']}), "
                  f"of which sensing {r['first_sense_ms_median']} ms")


if __name__ == "__main__":
    main()
