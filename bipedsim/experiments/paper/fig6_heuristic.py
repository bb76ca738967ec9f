"""Paper Fig. 6 (and Fig. 4): the local-minimum terrain ``trap``, footstep search with and without the mid tier.

With full knowledge of ``trap``:

1. Euclidean heuristic, unlimited time (capped): time and expansions to the complete plan.
2. Cost-to-go heuristic, unlimited time: the same figures, the cost-to-go computation included.
3. Both under a total budget: where each partial plan ends, and its true cost-to-go there (walking distance to
   the goal on the ground-truth map, no body inflation).

Writes ``fig6.png`` (two partial plans and the complete path) and ``fig4_costtogo.png`` (the cost-to-go grid).
"""

from __future__ import annotations

import logging
import math
import time
from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from bipedsim.experiments.paper.tables import Section, table  # noqa: E402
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
from bipedsim.render.figures import save_png, show_heightmap  # noqa: E402
from bipedsim.robot.spec import load_robot  # noqa: E402
from bipedsim.sensing.ground_truth import ground_truth_heightmap  # noqa: E402
from bipedsim.sensing.heightmap import HeightMap  # noqa: E402
from bipedsim.world import load_world  # noqa: E402
from bipedsim.world.scene import BuildingScene  # noqa: E402

log = logging.getLogger(__name__)

#: The paper's figures: the unguided search to the full path [s], the guided one [s], the partial-plan budget [s].
PAPER = {"euclidean_full_s": 117.0, "costtogo_full_s": 0.560, "budget_s": 0.400}
PAPER_CLAIM = ("117 s without the mid tier, 560 ms with it; in 400 ms only the cost-to-go partial plan heads the "
               "right way")
#: Budget of the partial plans [s] and the cap of the unguided search [s].
BUDGET_S = 0.4
CAP_S = 300.0
#: The unguided search's cap in the quick version of the reproduction [s].
QUICK_CAP_S = 1.0


def summarize(name: str, plan: FootstepPlan, total_s: float, truth: CostToGo, ctg_s: float = 0.0) -> dict[str, Any]:
    """One row of the experiment's report: the plan's outcome, time and where it ends."""
    end = plan.midpoints_xy()[-1]
    return {
        "heuristic": name, "status": plan.status.value, "expansions": plan.expansions,
        "total_s": total_s, "costtogo_s": ctg_s, "steps": plan.steps, "cost": plan.cost,
        "path_length_m": plan.path_length_m, "end_xy": [float(end[0]), float(end[1])],
        "end_true_costtogo_m": truth.estimate_m(float(end[0]), float(end[1])),
    }


def draw_plan(ax: Any, hm: HeightMap, plan: FootstepPlan, goal_xy: tuple[float, float], title: str) -> None:
    """A footstep plan over the height map: foot centres (left orange, right cyan), their midpoints, start, goal."""
    show_heightmap(ax, hm, 1.0)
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
    """Run the four plans on ``trap``, write ``out/fig6.png`` and ``out/fig4_costtogo.png``.

    Args:
        out: the output folder (made if missing).
        cap_s: time cap of the unguided searches [s].
        budget_s: total budget of the partial plans, the guided one's cost-to-go included [s].

    Returns:
        The experiment's report (JSON-ready): start, goal, the four rows of :func:`summarize`, the expansion ratio.
    """
    out.mkdir(parents=True, exist_ok=True)
    world = load_world("trap")
    robot = load_robot("biped")
    with BuildingScene.create(world) as scene:
        hm = ground_truth_heightmap(scene)
    goal = world.goal.position_xy
    start = Stance.initial(*world.start.position_xy, world.start.yaw_rad, robot.stance_width_m, hm)
    truth = CostToGoPlanner(robot, CostToGoConfig(cell_size_m=0.05, body_radius_m=0.0)).compute(hm, goal)
    big = FootstepConfig(budget_s=cap_s, max_expansions=100_000_000, heuristic_weight=1.2, window_m=None,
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
    save_png(fig, out / "fig6.png")
    save_costtogo_png(ctg, out / "fig4_costtogo.png", f"trap: cost-to-go to the goal ({ctg.cell_size_m:g} m "
                      f"cells, {ctg_s * 1e3:.1f} ms)", start.midpoint_xy)
    if not math.isfinite(rows[3]["end_true_costtogo_m"]):
        log.warning("the cost-to-go partial plan ends off the reachable grid")
    return {"world": "trap", "start_xy": list(world.start.position_xy), "goal_xy": list(goal),
            "euclidean_cap_s": cap_s, "budget_s": budget_s,
            "start_true_costtogo_m": truth.estimate_m(*start.midpoint_xy), "paper": PAPER, "runs": rows,
            "euclidean_complete": e_full.reached_goal,
            "expansion_ratio": rows[0]["expansions"] / max(rows[1]["expansions"], 1)}


def report_lines(report: dict[str, Any]) -> list[str]:
    """The report of :func:`run_fig6` as a plain-text table beside the paper's figures."""
    rows = report["runs"]
    lines = [f"trap: start {tuple(report['start_xy'])} -> goal {tuple(report['goal_xy'])}; true cost-to-go at start "
             f"{report['start_true_costtogo_m']:.2f} m; Euclidean cap {report['euclidean_cap_s']:g} s",
             f"{'run':<24}{'status':<10}{'expansions':>12}{'time':>11}{'ctg':>9}{'end':>16}{'end ctg [m]':>13}"]
    for r in rows:
        lines.append(f"{r['heuristic']:<24}{r['status']:<10}{r['expansions']:>12d}{r['total_s'] * 1e3:>9.0f}ms"
                     f"{r['costtogo_s'] * 1e3:>7.1f}ms  ({r['end_xy'][0]:5.2f},{r['end_xy'][1]:5.2f})"
                     f"{r['end_true_costtogo_m']:>13.2f}")
    lines.append(f"paper: Euclidean {PAPER['euclidean_full_s']:g} s to the full path, cost-to-go "
                 f"{PAPER['costtogo_full_s'] * 1e3:.0f} ms "
                 f"(~{PAPER['euclidean_full_s'] / PAPER['costtogo_full_s']:.0f}x);"
                 f" partial plans in {PAPER['budget_s'] * 1e3:.0f} ms: only the cost-to-go one heads the right way")
    bound = "" if report["euclidean_complete"] else " (Euclidean did not finish within its cap: a lower bound)"
    lines.append(f"here: expansions ratio Euclidean / cost-to-go = {report['expansion_ratio']:.0f}x{bound}"
                 f"; time ratio {rows[0]['total_s'] / max(rows[1]['total_s'], 1e-9):.0f}x; partial ends at "
                 f"{rows[2]['end_true_costtogo_m']:.2f} m (Euclidean) vs {rows[3]['end_true_costtogo_m']:.2f} m "
                 f"(cost-to-go) from the goal")
    return lines


def section(out: Path, quick: bool) -> Section:
    """Section 1 of the write-up: run the experiment and compare it with the paper's figures."""
    rep = run_fig6(out, QUICK_CAP_S if quick else CAP_S, BUDGET_S)
    r = rep["runs"]
    e_full, c_full, e_part, c_part = r
    speedup = e_full["total_s"] / max(c_full["total_s"], 1e-9)
    rows = [[x["heuristic"], x["status"], x["expansions"], f"{x['total_s'] * 1e3:.0f}", f"{x['costtogo_s'] * 1e3:.0f}",
             x["steps"], f"{x['end_true_costtogo_m']:.2f}"] for x in r]
    cap_note = "" if rep["euclidean_complete"] else (
        f" The unguided search did not finish within its {rep['euclidean_cap_s']:g} s cap, so its figures are lower "
        "bounds.")
    lines = [f"Paper: {PAPER_CLAIM}. Full knowledge of `trap`, start {tuple(rep['start_xy'])}, goal "
             f"{tuple(rep['goal_xy'])}; true cost-to-go at the start {rep['start_true_costtogo_m']:.2f} m.", ""]
    lines += table(["search", "status", "expansions", "time [ms]", "of which cost-to-go [ms]", "steps",
                    "end: true cost-to-go to goal [m]"], rows)
    lines += [f"Without the mid tier the search needs {rep['expansion_ratio']:.0f}x the expansions and "
              f"{speedup:.0f}x the time (paper: 117 s / 0.56 s = 209x). Under {BUDGET_S:g} s the unguided "
              f"partial plan ends {e_part['end_true_costtogo_m']:.2f} m (walking) from the goal, the guided one "
              f"{c_part['end_true_costtogo_m']:.2f} m ({c_part['status']}).{cap_note} Our absolute times are far "
              "below the paper's (a 2004 Pentium 4 and a different search implementation); the ratio is what "
              "compares.", "", "![Fig. 6](fig6.png)", "", "![cost-to-go](fig4_costtogo.png)", ""]
    worse = speedup < 209
    verdict = (f"same effect, smaller ratio ({speedup:.0f}x vs 209x)" if worse and c_part["status"] == "complete"
               else "same effect" if c_part["status"] == "complete" else "worse: guided partial plan incomplete")
    head = ["Fig. 6 local minimum (trap)", "117 s vs 0.56 s (209x)",
            f"{e_full['total_s']:.2f} s vs {c_full['total_s'] * 1e3:.0f} ms ({speedup:.0f}x), "
            f"{rep['expansion_ratio']:.0f}x expansions", verdict]
    return Section("1. Local minimum: heuristic vs none (Fig. 6)", lines, head)
