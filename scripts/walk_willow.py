"""A long walk through the Willow Garage ROS map, against office: steps, per-cycle planning time and peak memory.

Usage: ``.venv/bin/python scripts/walk_willow.py [--data DIR] [--budget-expansions N] [--seed N]``.

Each world runs in a fresh process (so peak resident memory is that run's own): the bundled ``office``
(40 x 24 m) and a world whose walls come from ``rosmaps/willow-2010-02-18-0.10.yaml`` (56.6 x 60.8 m, 5,178
wall boxes) with a start in the lower room and a goal in the upper-right lab, about 48 m apart along the free
floor. Prints, per world: whether the goal was reached, steps, path and first-route length, setup time
(scene, graph, first route), the medians of sensing, cost-to-go, footstep search and the whole cycle, the
cycle median over the first and the last quarter of the walk, and peak RSS. The per-cycle cost is local
(sensor range, cost-to-go box around robot and subgoal, 6 m footstep window), so it should not grow with the
building; the sensed height map (0.02 m cells) grows only with the tiles the robot saw.
"""

from __future__ import annotations

import argparse
import concurrent.futures as cf
import multiprocessing as mp
import resource
import statistics
import tempfile
import time
from pathlib import Path
from typing import Any

#: World-frame start and goal on the Willow map [m]: the room south of the long corridor and the lab east.
WILLOW_START_XY = (28.5, 4.5)
WILLOW_GOAL_XY = (44.5, 42.5)


def _data_dir(given: str | None) -> Path:
    if given:
        return Path(given)
    here = Path(__file__).resolve().parents[2] / "shared" / "data"
    return here if here.is_dir() else Path("/work/shared/data")


def _willow_world(data: Path, folder: Path) -> Path:
    path = folder / "willow.yaml"
    ros_map = data / "rosmaps" / "willow-2010-02-18-0.10.yaml"
    path.write_text(f"name: willow\nfloorplan: {{ros_map: {ros_map}}}\ngraph: auto\n"
                    f"start: {{position: [{WILLOW_START_XY[0]}, {WILLOW_START_XY[1]}], yaw: 1.57}}\n"
                    f"goal: {{position: [{WILLOW_GOAL_XY[0]}, {WILLOW_GOAL_XY[1]}]}}\n")
    return path


def walk(world_ref: str, overrides: dict[str, Any]) -> dict[str, Any]:
    """One headless run in this process; its figures and this process's peak RSS."""
    from bipedsim.execution.executive import Executive
    from bipedsim.execution.options import RunOptions
    from bipedsim.world import load_world

    t0 = time.perf_counter()
    world = load_world(world_ref)
    t_world = time.perf_counter() - t0
    stamps: list[float] = []
    ex = Executive(world, RunOptions().with_overrides(overrides),
                   observers=[lambda _ex, _rec, _poses: stamps.append(time.perf_counter())])
    t_built = time.perf_counter() - t0
    try:
        ex.start()
        t_setup = time.perf_counter() - t0
        report = ex.run()
    finally:
        ex.close()
    cycles_s = [b - a for a, b in zip(stamps, stamps[1:], strict=False)]
    quarter = max(1, len(cycles_s) // 4)
    t = report.timing_ms
    return {
        "world": world.name, "size_m": world.size_xy, "walls": len(world.walls), "reached": report.reached_goal,
        "failure": report.failure, "steps": report.steps, "path_m": report.path_length_m,
        "route_m": report.route_lengths_m[0] if report.route_lengths_m else float("nan"), "replans": report.replans,
        "world_s": t_world, "built_s": t_built, "setup_s": t_setup, "wall_s": report.wall_time_s,
        "sense_ms": t["sense"]["median"], "costtogo_ms": t["costtogo"]["median"],
        "footstep_ms": t["footstep"]["median"], "footstep_p95_ms": t["footstep"]["p95"],
        "cycle_ms": t["cycle"]["median"], "cycle_p95_ms": t["cycle"]["p95"],
        "first_quarter_ms": 1e3 * statistics.median(cycles_s[:quarter]) if cycles_s else float("nan"),
        "last_quarter_ms": 1e3 * statistics.median(cycles_s[-quarter:]) if cycles_s else float("nan"),
        "graph_vertices": len(report.graph.get("vertices", {})),
        "map_cells": int(ex.map.shape[0] * ex.map.shape[1]), "map_allocated": int(ex.map.allocated_cells),
        "peak_rss_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0,
    }


def walk_each(refs: list[str], overrides: dict[str, Any]) -> list[dict[str, Any]]:
    """:func:`walk` every world in ``refs``, each in a fresh process, one after the other (so peak resident
    memory is that run's own)."""
    rows = []
    for ref in refs:
        with cf.ProcessPoolExecutor(1, mp_context=mp.get_context("spawn")) as pool:
            rows.append(pool.submit(walk, ref, overrides).result())
    return rows


def print_table(rows: list[dict[str, Any]], budget_expansions: int, seed: int) -> None:
    """The walks of :func:`walk_each` as one table."""
    print(f"footstep budget {budget_expansions} expansions per cycle, seed {seed}")
    print(f"{'world':8s} {'size m':>11s} {'walls':>5s} {'reached':>7s} {'steps':>5s} {'route m':>7s} {'path m':>6s} "
          f"{'setup s':>7s} {'sense':>6s} {'c-t-go':>6s} {'footstp':>7s} {'fs p95':>6s} {'cycle':>6s} "
          f"{'1st 1/4':>7s} {'last 1/4':>8s} {'cells':>10s} {'alloc':>10s} {'RSS MB':>7s}")
    for r in rows:
        print(f"{r['world']:8s} {r['size_m'][0]:5.1f}x{r['size_m'][1]:<5.1f} {r['walls']:5d} {str(r['reached']):>7s} "
              f"{r['steps']:5d} {r['route_m']:7.1f} {r['path_m']:6.1f} {r['setup_s']:7.2f} {r['sense_ms']:6.1f} "
              f"{r['costtogo_ms']:6.1f} {r['footstep_ms']:7.1f} {r['footstep_p95_ms']:6.1f} {r['cycle_ms']:6.1f} "
              f"{r['first_quarter_ms']:7.1f} {r['last_quarter_ms']:8.1f} {r['map_cells']:10d} {r['map_allocated']:10d} "
              f"{r['peak_rss_mb']:7.0f}")
        if not r["reached"]:
            print(f"  {r['world']}: did not reach the goal ({r['failure']})")
    print("timings in ms (medians per cycle; 1st/last 1/4: cycle-to-cycle wall time over the first and the last "
          "quarter of the walk); cells: the world's height map cells; alloc: cells of its allocated tiles")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--data", default=None, help="the shared data folder (default: ../shared/data)")
    ap.add_argument("--budget-expansions", type=int, default=20000, help="footstep expansions per cycle")
    ap.add_argument("--seed", type=int, default=0)
    args = ap.parse_args()
    overrides = {"seed": args.seed, "footsteps.budget_expansions": args.budget_expansions}
    with tempfile.TemporaryDirectory() as tmp:
        rows = walk_each(["office", str(_willow_world(_data_dir(args.data), Path(tmp)))], overrides)
    print_table(rows, args.budget_expansions, args.seed)

if __name__ == "__main__":
    main()
