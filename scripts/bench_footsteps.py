"""Benchmark of the footstep planner: expansions per second, full-knowledge plans, per-cycle local plans.

Usage: ``python scripts/bench_footsteps.py [--worlds terrain office] [--budget 60] [--repeat 3] [--json FILE] [--page]``
(``--page``: also write the results as the ``footsteps`` section of ``docs/benchmarks.md``, see ``benchpage.py``)

Prints medians over ``--repeat`` runs (the machine is shared and noisy), the peak resident memory of the
process, expansions per second of wall-clock time (terrain preparation included) and per second of the thread's
CPU time (the whole full-knowledge plan, heuristic included: on a loaded machine the wall clock also counts the
time spent waiting for a CPU), and a per-cycle-like replanning loop: a local window around the robot, a subgoal a
few metres ahead, a small budget, the previous plan's remainder as seed, one executed step per cycle.
Targets (issue 3): >= 200,000 expansions/s; a complete `terrain` plan in < 1 s. Issue 16: >= 200,000
expansions/s on `rough_terrain` (slope, roughness and bump terms included).
"""

from __future__ import annotations

import argparse
import json
import logging
import math
import resource
import statistics
import sys
import time
from typing import Any

import benchpage

from bipedsim.planning.footsteps import FootstepConfig, FootstepPlanner, SearchBudget, Stance, TerrainConfig
from bipedsim.planning.full_knowledge import plan_with_full_knowledge
from bipedsim.planning.heuristic import EuclideanHeuristic
from bipedsim.robot.spec import load_robot
from bipedsim.sensing.ground_truth import ground_truth_heightmap
from bipedsim.sensing.heightmap import HeightMap
from bipedsim.world import load_world
from bipedsim.world.scene import BuildingScene

#: Heuristic weight of the benchmark's plans (greedier than a run's 1.0, so that Euclidean plans finish).
BENCH_WEIGHT = 1.2


def peak_rss_mb() -> float:
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


def full_plan(hm: HeightMap, world: Any, robot: Any, heuristic_name: str, budget_s: float,
              repeat: int, weight: float | None) -> dict[str, Any]:
    w = BENCH_WEIGHT if weight is None else weight
    times, rates, cpu_rates, ctg_times = [], [], [], []
    plan = None
    for r in range(repeat):  # a fresh planner each time: its terrain model is built every time
        cpu0 = time.thread_time()
        fk = plan_with_full_knowledge(world, hm, robot, heuristic=heuristic_name, heuristic_weight=w,
                                      budget_s=budget_s)
        cpu_s = time.thread_time() - cpu0
        plan = fk.plan
        ctg_times.append(fk.heuristic_s)
        times.append(fk.total_s)
        rates.append(plan.expansions / max(plan.elapsed_s, 1e-9))
        cpu_rates.append(plan.expansions / max(cpu_s, 1e-9))
        if r == 0 and not plan.reached_goal:
            break
    assert plan is not None
    return {"heuristic": heuristic_name, "weight": w, "status": plan.status.value,
            "steps": plan.steps, "expansions": plan.expansions, "path_length_m": round(plan.path_length_m, 2),
            "cost": round(plan.cost, 3), "median_total_s": round(statistics.median(times), 4),
            "median_heuristic_s": round(statistics.median(ctg_times), 4),
            "median_expansions_per_s": round(statistics.median(rates)),
            "median_expansions_per_cpu_s": round(statistics.median(cpu_rates)), "runs": len(times)}


def cycle_loop(hm: HeightMap, world: Any, robot: Any, cycles: int, budget_s: float, window_m: float,
               lookahead_m: float) -> dict[str, Any]:
    """Replan every step on a local window towards a carrot ``lookahead_m`` ahead along start->goal."""
    planner = FootstepPlanner(robot, FootstepConfig(budget_s=budget_s, window_m=window_m, heuristic_weight=BENCH_WEIGHT,
                                                    terrain=TerrainConfig.strict_swing()))
    stance = Stance.initial(world.start.position_xy[0], world.start.position_xy[1], world.start.yaw_rad,
                            robot.stance_width_m, hm)
    gx, gy = world.goal.position_xy
    seed = None
    times, exps = [], []
    for _ in range(cycles):
        mx, my = stance.midpoint_xy
        d = math.hypot(gx - mx, gy - my)
        if d < 0.3:
            break
        a = min(1.0, lookahead_m / d)
        carrot = (mx + a * (gx - mx), my + a * (gy - my))
        t0 = time.perf_counter()
        plan = planner.plan(hm, stance, carrot, EuclideanHeuristic(carrot), seed=seed)
        times.append(time.perf_counter() - t0)
        exps.append(plan.expansions)
        if not plan.footholds:
            break
        seed = plan.remainder(1)
        stance = stance.after(plan.footholds[0])
    times_ms = sorted(t * 1000 for t in times)
    return {"cycles": len(times), "window_m": window_m, "budget_s": budget_s,
            "median_ms": round(statistics.median(times_ms), 2) if times_ms else None,
            "p95_ms": round(times_ms[int(0.95 * (len(times_ms) - 1))], 2) if times_ms else None,
            "max_ms": round(times_ms[-1], 2) if times_ms else None,
            "median_expansions": statistics.median(exps) if exps else None,
            "end_distance_to_goal_m": round(math.dist(stance.midpoint_xy, (gx, gy)), 2)}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--worlds", nargs="+", default=["terrain", "office", "rough_terrain"])
    ap.add_argument("--budget", type=float, default=60.0, help="budget of a full-knowledge plan [s]")
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--cycles", type=int, default=40)
    ap.add_argument("--cycle-budget", type=float, default=0.05)
    ap.add_argument("--window", type=float, default=8.0)
    ap.add_argument("--json", default=None)
    ap.add_argument("--page", action="store_true", help="write the footsteps section of docs/benchmarks.md")
    args = ap.parse_args()
    load_before = benchpage.load_average()
    logging.basicConfig(level=logging.WARNING)
    robot = load_robot()
    try:
        import bipedsim.planning.costtogo.planner  # noqa: F401

        heuristics = ["euclidean", "costtogo"]
    except ImportError:
        heuristics = ["euclidean"]
    # warm the compiled code (cache load) outside the measurements
    warm = HeightMap.empty((1.0, 1.0), 0.02)
    warm.state[:] = 1
    FootstepPlanner(robot).plan(warm, Stance.initial(0.3, 0.5, 0.0, robot.stance_width_m), (0.8, 0.5),
                                EuclideanHeuristic((0.8, 0.5)), budget=SearchBudget.of_seconds(1.0))
    results: dict[str, Any] = {}
    for name in args.worlds:
        world = load_world(name)
        with BuildingScene.create(world) as scene:
            hm = ground_truth_heightmap(scene)
        res: dict[str, Any] = {"map_cells": list(hm.shape)}
        for h in heuristics:
            res[h] = full_plan(hm, world, robot, h, args.budget, args.repeat, None)
            print(f"{name:8s} {h:9s} {json.dumps(res[h])}", flush=True)
        if name == "terrain":
            res["euclidean_weight_1.0"] = full_plan(hm, world, robot, "euclidean", args.budget, 1, 1.0)
            print(f"{name:8s} eps=1.0   {json.dumps(res['euclidean_weight_1.0'])}", flush=True)
        res["cycle"] = cycle_loop(hm, world, robot, args.cycles, args.cycle_budget, args.window, 3.0)
        print(f"{name:8s} cycle     {json.dumps(res['cycle'])}", flush=True)
        results[name] = res
    results["peak_rss_mb"] = round(peak_rss_mb(), 1)
    print(f"peak resident memory: {results['peak_rss_mb']} MB")
    if args.json:
        from bipedsim.atomic import write_json_atomic

        write_json_atomic(args.json, results)
    if args.page:
        page = benchpage.write_section("footsteps", "Footstep planner (`scripts/bench_footsteps.py`)",
                                       "python scripts/bench_footsteps.py " + " ".join(sys.argv[1:]),
                                       page_body(results, args), load_before)
        print(f"wrote the footsteps section of {page}")


def page_body(results: dict[str, Any], args: argparse.Namespace) -> str:
    """The benchmark's results as Markdown tables: full-knowledge plans and the per-cycle loop."""
    lines = [f"Full-knowledge plans on the ground-truth map (medians of {args.repeat}; budget {args.budget} s; "
             f"weight {BENCH_WEIGHT} unless named):", "",
             "| world | heuristic | status | steps | expansions | expansions/s | plan [s] | of which heuristic [s] |",
             "|---|---|---|---|---|---|---|---|"]
    cycle_rows = []
    for world, res in results.items():
        if not isinstance(res, dict):
            continue
        for r in res.values():
            if isinstance(r, dict) and "heuristic" in r:
                name = r["heuristic"] + ("" if r["weight"] == BENCH_WEIGHT else f", weight {r['weight']}")
                lines.append(f"| {world} | {name} | {r['status']} | {r['steps']} | {r['expansions']:,} | "
                             f"{r['median_expansions_per_s']:,} | {r['median_total_s']} | {r['median_heuristic_s']} |")
        c = res.get("cycle")
        if c:
            cycle_rows.append(f"| {world} | {c['cycles']} | {c['window_m']} | {c['budget_s']} | {c['median_ms']} | "
                              f"{c['p95_ms']} | {c['max_ms']} | {c['median_expansions']} |")
    lines += ["", "Per-cycle replanning (a local window, a carrot 3 m ahead, the previous plan as seed):", "",
              "| world | cycles | window [m] | budget [s] | median [ms] | p95 [ms] | max [ms] | median expansions |",
              "|---|---|---|---|---|---|---|---|", *cycle_rows, "",
              f"Peak resident memory of the process: {results['peak_rss_mb']} MB."]
    return "\n".join(lines)


if __name__ == "__main__":
    main()
