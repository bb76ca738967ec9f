"""Reproduce the paper's local-minimum experiment (Fig. 6) on ``worlds/trap``, with full knowledge.

Usage: python scripts/reproduce_fig6.py [--out DIR] [--quick] [--cap-s 300] [--budget-s 0.4]

1. Euclidean heuristic, unlimited time (capped at ``--cap-s``): time and expansions to the complete plan.
2. Cost-to-go heuristic, unlimited time: the same figures, the cost-to-go computation included.
3. Both under a ``--budget-s`` total budget: where each partial plan ends, and its true cost-to-go there
   (walking distance to the goal on the ground-truth map, no body inflation).

Prints a table beside the paper's figures (117 s, 560 ms, 400 ms), writes ``DIR/fig6.png`` (two partial
plans and the complete path), ``DIR/fig4_costtogo.png`` (the cost-to-go grid) and ``DIR/fig6.json``.
``--quick`` caps the Euclidean search at 3 s so that a test or CI can run it in seconds. ``run_fig6`` is also
experiment 1 of ``scripts/reproduce_paper.py``.
"""

from __future__ import annotations

import argparse
import json
import logging
import math
import time
from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from bipedsim.atomic import atomic_path  # noqa: E402
from bipedsim.planning.costtogo import CostToGo, CostToGoConfig, CostToGoPlanner  # noqa: E402
from bipedsim.planning.footsteps import (  # noqa: E402
    FootstepConfig,
    FootstepPlan,
    FootstepPlanner,
    SearchBudget,
    Stance,
    TerrainConfig,
)
from bipedsim.planning.heuristic import EuclideanHeuristic  # noqa: E402
from bipedsim.render.costtogo_figure import save_costtogo_png  # noqa: E402
from bipedsim.render.figures import heightmap_rgb  # noqa: E402
from bipedsim.robot.spec import load_robot  # noqa: E402
from bipedsim.sensing.ground_truth import ground_truth_heightmap  # noqa: E402
from bipedsim.sensing.heightmap import HeightMap  # noqa: E402
from bipedsim.world.scene import BuildingScene  # noqa: E402
from bipedsim.world.spec import load_world  # noqa: E402

PAPER = {"euclidean_full_s": 117.0, "costtogo_full_s": 0.560, "budget_s": 0.400}


def summarize(name: str, plan: FootstepPlan, total_s: float, truth: CostToGo, ctg_s: float = 0.0) -> dict[str, Any]:
    end = plan.midpoints_xy()[-1]
    return {
        "heuristic": name, "status": plan.status.value, "expansions": plan.expansions,
        "total_s": total_s, "costtogo_s": ctg_s, "steps": plan.steps, "cost": plan.cost,
        "path_length_m": plan.path_length_m, "end_xy": [float(end[0]), float(end[1])],
        "end_true_costtogo_m": truth.estimate_m(float(end[0]), float(end[1])),
    }


def draw_plan(ax: Any, hm: HeightMap, plan: FootstepPlan, goal_xy: tuple[float, float], title: str) -> None:
    x0, y0 = hm.origin_xy
    sx, sy = hm.size_xy
    ax.imshow(heightmap_rgb(hm, 1.0), origin="lower", extent=(x0, x0 + sx, y0, y0 + sy), interpolation="nearest")
    left = np.array([(f.x_m, f.y_m) for f in plan.footholds if f.side == "left"]).reshape(-1, 2)
    right = np.array([(f.x_m, f.y_m) for f in plan.footholds if f.side == "right"]).reshape(-1, 2)
    mid = plan.midpoints_xy()
    ax.plot(mid[:, 0], mid[:, 1], "-", color="white", lw=1.0)
    ax.plot(left[:, 0], left[:, 1], "s", color="tab:orange", ms=2.5, label="left")
    ax.plot(right[:, 0], right[:, 1], "s", color="tab:cyan", ms=2.5, label="right")
    ax.plot([mid[0, 0]], [mid[0, 1]], "o", color="white", mec="black", ms=7)
    ax.plot([goal_xy[0]], [goal_xy[1]], "*", color="white", mec="black", ms=12)
    ax.set_title(title, fontsize=9)
    ax.set_aspect("equal")
    ax.set_xticks([])
    ax.set_yticks([])


def run_fig6(out: Path, cap_s: float, budget_s: float) -> dict[str, Any]:
    """Run the four plans on ``trap``, write ``out/fig6.png`` and ``out/fig4_costtogo.png``, return the report."""
    out.mkdir(parents=True, exist_ok=True)
    world = load_world("trap")
    robot = load_robot("biped")
    with BuildingScene.create(world) as scene:
        hm = ground_truth_heightmap(scene)
    goal = world.goal.position_xy
    start = Stance.initial(*world.start.position_xy, world.start.yaw_rad, robot.stance_width_m, hm)
    truth = CostToGoPlanner(robot, CostToGoConfig(cell_size_m=0.05, body_radius_m=0.0)).compute(hm, goal)
    big = FootstepConfig(budget_s=cap_s, max_expansions=2_000_000_000, heuristic_weight=1.2, window_m=None,
                         terrain=TerrainConfig.strict_swing())

    # Warm up the compiled kernels so that no timing below includes compilation.
    warm = CostToGoPlanner(robot).compute(hm, goal)
    FootstepPlanner(robot, big).plan(hm, start, goal, warm, budget=SearchBudget.of_seconds(0.05))

    rows: list[dict[str, Any]] = []
    t = time.perf_counter()
    e_full = FootstepPlanner(robot, big).plan(hm, start, goal, EuclideanHeuristic(goal))
    rows.append(summarize("euclidean, unlimited", e_full, time.perf_counter() - t, truth))

    t = time.perf_counter()
    ctg = CostToGoPlanner(robot).compute(hm, goal)
    ctg_s = time.perf_counter() - t
    c_full = FootstepPlanner(robot, big).plan(hm, start, goal, ctg)
    rows.append(summarize("costtogo, unlimited", c_full, time.perf_counter() - t, truth, ctg_s))

    t = time.perf_counter()
    e_part = FootstepPlanner(robot, big).plan(hm, start, goal, EuclideanHeuristic(goal),
                                              budget=SearchBudget.of_seconds(budget_s))
    rows.append(summarize(f"euclidean, {budget_s:g} s", e_part, time.perf_counter() - t, truth))

    t = time.perf_counter()
    ctg_b = CostToGoPlanner(robot).compute(hm, goal)
    ctg_b_s = time.perf_counter() - t
    c_part = FootstepPlanner(robot, big).plan(hm, start, goal, ctg_b,
                                                  budget=SearchBudget.of_seconds(max(budget_s - ctg_b_s, 1e-3)))
    rows.append(summarize(f"costtogo, {budget_s:g} s", c_part, time.perf_counter() - t, truth, ctg_b_s))

    fig, axes = plt.subplots(1, 3, figsize=(15, 4.6), dpi=110)
    draw_plan(axes[0], hm, e_part, goal, f"Euclidean, {budget_s:g} s: {e_part.status.value}, "
              f"{e_part.expansions} exp.")
    draw_plan(axes[1], hm, c_part, goal, f"cost-to-go, {budget_s:g} s: {c_part.status.value}, "
              f"{c_part.expansions} exp.")
    full = c_full if c_full.reached_goal else e_full
    draw_plan(axes[2], hm, full, goal, f"complete path ({'cost-to-go' if full is c_full else 'Euclidean'}): "
              f"{full.steps} steps, {full.path_length_m:.1f} m")
    axes[0].legend(loc="lower left", fontsize=7)
    fig.suptitle("Local-minimum terrain (paper Fig. 6): partial plans under a budget, and the complete path")
    fig.tight_layout()
    with atomic_path(out / "fig6.png") as tmp:
        fig.savefig(tmp, format="png")
    plt.close(fig)
    save_costtogo_png(ctg, out / "fig4_costtogo.png", f"trap: cost-to-go to the goal ({ctg.cell_size_m:g} m "
                      f"cells, {ctg_s * 1e3:.1f} ms)", start.midpoint_xy)
    if not math.isfinite(rows[3]["end_true_costtogo_m"]):
        logging.getLogger(__name__).warning("the cost-to-go partial plan ends off the reachable grid")
    return {"world": "trap", "start_xy": list(world.start.position_xy), "goal_xy": list(goal),
            "euclidean_cap_s": cap_s, "budget_s": budget_s,
            "start_true_costtogo_m": truth.estimate_m(*start.midpoint_xy), "paper": PAPER, "runs": rows,
            "euclidean_complete": e_full.reached_goal,
            "expansion_ratio": rows[0]["expansions"] / max(rows[1]["expansions"], 1)}


def print_report(report: dict[str, Any]) -> None:
    rows = report["runs"]
    print(f"trap: start {tuple(report['start_xy'])} -> goal {tuple(report['goal_xy'])}; true cost-to-go at start "
          f"{report['start_true_costtogo_m']:.2f} m; Euclidean cap {report['euclidean_cap_s']:g} s")
    print(f"{'run':<24}{'status':<10}{'expansions':>12}{'time':>11}{'ctg':>9}{'end':>16}{'end ctg [m]':>13}")
    for r in rows:
        print(f"{r['heuristic']:<24}{r['status']:<10}{r['expansions']:>12d}{r['total_s'] * 1e3:>9.0f}ms"
              f"{r['costtogo_s'] * 1e3:>7.1f}ms  ({r['end_xy'][0]:5.2f},{r['end_xy'][1]:5.2f})"
              f"{r['end_true_costtogo_m']:>13.2f}")
    print(f"paper: Euclidean {PAPER['euclidean_full_s']:g} s to the full path, cost-to-go "
          f"{PAPER['costtogo_full_s'] * 1e3:.0f} ms (~{PAPER['euclidean_full_s'] / PAPER['costtogo_full_s']:.0f}x);"
          f" partial plans in {PAPER['budget_s'] * 1e3:.0f} ms: only the cost-to-go one heads the right way")
    print(f"here: expansions ratio Euclidean / cost-to-go = {report['expansion_ratio']:.0f}x"
          f"{'' if report['euclidean_complete'] else ' (Euclidean did not finish within its cap: a lower bound)'}; "
          f"time ratio {rows[0]['total_s'] / max(rows[1]['total_s'], 1e-9):.0f}x; partial ends at "
          f"{rows[2]['end_true_costtogo_m']:.2f} m (Euclidean) vs {rows[3]['end_true_costtogo_m']:.2f} m "
          f"(cost-to-go) from the goal")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default="results/fig6")
    ap.add_argument("--quick", action="store_true", help="cap the Euclidean search at 3 s")
    ap.add_argument("--cap-s", type=float, default=300.0)
    ap.add_argument("--budget-s", type=float, default=0.4)
    args = ap.parse_args()
    logging.basicConfig(level=logging.WARNING)
    out = Path(args.out)
    report = run_fig6(out, min(args.cap_s, 3.0) if args.quick else args.cap_s, args.budget_s)
    print_report(report)
    with atomic_path(out / "fig6.json") as tmp:
        Path(tmp).write_text(json.dumps(report, indent=2, default=lambda v: None if v != v else v))


if __name__ == "__main__":
    main()
