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

from bipedsim.experiments.paper.stats import against  # noqa: E402
from bipedsim.experiments.paper.tables import Section, spread_text, table  # noqa: E402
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
#: The heuristic weights: the executive's (1.0) and the setting this figure was first reproduced at (1.2).
WEIGHTS = (1.0, 1.2)
#: Timings of every complete search (full and quick reproduction).
REPEATS = 5
QUICK_REPEATS = 2
#: Plan costs within this fraction of each other are "the same path".
SAME_COST_TOLERANCE = 0.01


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


def _timed(fn: Any, repeats: int) -> tuple[Any, list[float]]:
    """``fn()`` run ``repeats`` times: the last result and every wall time [s]."""
    times: list[float] = []
    result = None
    for _ in range(repeats):
        t = time.perf_counter()
        result = fn()
        times.append(time.perf_counter() - t)
    return result, times


def run_fig6(out: Path, cap_s: float, budget_s: float, weights: tuple[float, ...] = WEIGHTS,
             repeats: int = REPEATS) -> dict[str, Any]:
    """Run the plans on ``trap`` at every weight, write ``out/fig6.png`` and ``out/fig4_costtogo.png``.

    Args:
        out: the output folder (made if missing).
        cap_s: time cap of the unguided searches [s].
        budget_s: total budget of the partial plans, the guided one's cost-to-go included [s].
        weights: the A* heuristic weights (the executive's 1.0, the paper's setting 1.2).
        repeats: timings of every complete search (the median is quoted; expansions do not vary).

    Returns:
        The experiment's report (JSON-ready): start, goal, per weight the rows of :func:`summarize` (with every
        timing under ``times_s``) and the expansion ratio.
    """
    out.mkdir(parents=True, exist_ok=True)
    world = load_world("trap")
    robot = load_robot("biped")
    with BuildingScene.create(world, visuals=False) as scene:
        hm = ground_truth_heightmap(scene)
    goal = world.goal.position_xy
    start = Stance.initial(*world.start.position_xy, world.start.yaw_rad, robot.stance_width_m, hm)
    truth = CostToGoPlanner(robot, CostToGoConfig(cell_size_m=0.05, body_radius_m=0.0)).compute(hm, goal)

    def config(weight: float) -> FootstepConfig:
        return FootstepConfig(budget_s=cap_s, max_expansions=100_000_000, heuristic_weight=weight, window_m=None,
                              terrain=TerrainConfig.strict_swing())

    # Warm up the compiled kernels so that no timing below includes compilation.
    warm = CostToGoPlanner(robot).compute(hm, goal)
    FootstepPlanner(robot, config(1.0)).plan(hm, start, goal, warm, budget=SearchBudget.of_seconds(0.05))
    per_weight: dict[str, Any] = {}
    drawn: dict[str, FootstepPlan] = {}
    for weight in weights:
        big = config(weight)
        rows: list[dict[str, Any]] = []
        e_full, e_times = _timed(lambda big=big: FootstepPlanner(robot, big).plan(hm, start, goal,
                                                                                    EuclideanHeuristic(goal)), repeats)
        rows.append({**summarize("euclidean, unlimited", e_full, float(np.median(e_times)), truth),
                     "times_s": e_times})

        def guided(big: FootstepConfig = big) -> tuple[FootstepPlan, float]:
            t = time.perf_counter()
            ctg = CostToGoPlanner(robot).compute(hm, goal)
            return FootstepPlanner(robot, big).plan(hm, start, goal, ctg), time.perf_counter() - t

        (c_full, ctg_s), c_times = _timed(guided, repeats)
        rows.append({**summarize("costtogo, unlimited", c_full, float(np.median(c_times)), truth, ctg_s),
                     "times_s": c_times})
        t = time.perf_counter()
        e_part = FootstepPlanner(robot, big).plan(hm, start, goal, EuclideanHeuristic(goal),
                                                  budget=SearchBudget.of_seconds(budget_s))
        rows.append({**summarize(f"euclidean, {budget_s:g} s", e_part, time.perf_counter() - t, truth),
                     "times_s": [time.perf_counter() - t]})
        t = time.perf_counter()
        ctg_b = CostToGoPlanner(robot).compute(hm, goal)
        ctg_b_s = time.perf_counter() - t
        c_part = FootstepPlanner(robot, big).plan(hm, start, goal, ctg_b,
                                                  budget=SearchBudget.of_seconds(max(budget_s - ctg_b_s, 1e-3)))
        rows.append({**summarize(f"costtogo, {budget_s:g} s", c_part, time.perf_counter() - t, truth, ctg_b_s),
                     "times_s": [time.perf_counter() - t]})
        per_weight[f"{weight:g}"] = {"runs": rows, "euclidean_complete": e_full.reached_goal,
                                     "expansion_ratio": rows[0]["expansions"] / max(rows[1]["expansions"], 1)}
        if weight == weights[-1]:
            drawn = {"e_part": e_part, "c_part": c_part, "full": c_full if c_full.reached_goal else e_full}
        if not math.isfinite(rows[3]["end_true_costtogo_m"]):
            log.warning("the cost-to-go partial plan ends off the reachable grid")
    w_last = weights[-1]
    fig, axes = plt.subplots(1, 3, figsize=(15, 4.6), dpi=110)
    e_part, c_part, full = drawn["e_part"], drawn["c_part"], drawn["full"]
    draw_plan(axes[0], hm, e_part, goal, f"Euclidean, {budget_s:g} s, weight {w_last:g}: {e_part.status.value}, "
              f"{e_part.expansions} exp.")
    draw_plan(axes[1], hm, c_part, goal, f"cost-to-go, {budget_s:g} s, weight {w_last:g}: {c_part.status.value}, "
              f"{c_part.expansions} exp.")
    draw_plan(axes[2], hm, full, goal, f"complete path: {full.steps} steps, {full.path_length_m:.1f} m")
    axes[0].legend(loc="lower left", fontsize=7)
    fig.suptitle("Local-minimum terrain (paper Fig. 6): partial plans under a budget, and the complete path")
    save_png(fig, out / "fig6.png")
    ctg = CostToGoPlanner(robot).compute(hm, goal)
    save_costtogo_png(ctg, out / "fig4_costtogo.png", f"trap: cost-to-go to the goal ({ctg.cell_size_m:g} m "
                      "cells)", start.midpoint_xy)
    return {"world": "trap", "start_xy": list(world.start.position_xy), "goal_xy": list(goal),
            "euclidean_cap_s": cap_s, "budget_s": budget_s, "repeats": repeats,
            "start_true_costtogo_m": truth.estimate_m(*start.midpoint_xy), "paper": PAPER, "weights": per_weight}


def report_lines(report: dict[str, Any]) -> list[str]:
    """The report of :func:`run_fig6` as a plain-text table beside the paper's figures."""
    lines = [f"trap: start {tuple(report['start_xy'])} -> goal {tuple(report['goal_xy'])}; true cost-to-go at start "
             f"{report['start_true_costtogo_m']:.2f} m; Euclidean cap {report['euclidean_cap_s']:g} s; "
             f"{report['repeats']} timings per complete search (median)"]
    for weight, w in report["weights"].items():
        lines.append(f"weight {weight}: {'run':<24}{'status':<10}{'expansions':>12}{'time':>11}{'cost':>9}"
                     f"{'end ctg [m]':>13}")
        for r in w["runs"]:
            lines.append(f"           {r['heuristic']:<24}{r['status']:<10}{r['expansions']:>12d}"
                         f"{r['total_s'] * 1e3:>9.0f}ms{r['cost']:>9.2f}{r['end_true_costtogo_m']:>13.2f}")
        lines.append(f"           expansions ratio Euclidean / cost-to-go = {w['expansion_ratio']:.0f}x")
    lines.append(f"paper: Euclidean {PAPER['euclidean_full_s']:g} s to the full path, cost-to-go "
                 f"{PAPER['costtogo_full_s'] * 1e3:.0f} ms")
    return lines


def section(out: Path, quick: bool) -> Section:
    """Section 1 of the write-up: run the experiment at both weights and compare it with the paper's figures."""
    rep = run_fig6(out, QUICK_CAP_S if quick else CAP_S, BUDGET_S, WEIGHTS, QUICK_REPEATS if quick else REPEATS)
    rows: list[list[Any]] = []
    verdicts = []
    head_parts = []
    for weight, w in rep["weights"].items():
        e_full, c_full, e_part, c_part = w["runs"]
        for x in w["runs"]:
            rows.append([weight, x["heuristic"], x["status"], x["expansions"], spread_text([t * 1e3 for t in
                         x["times_s"]], 0), f"{x['costtogo_s'] * 1e3:.0f}", x["steps"], f"{x['cost']:.2f}",
                         f"{x['end_true_costtogo_m']:.2f}"])
        speed = [a / b for a, b in zip(e_full["times_s"], c_full["times_s"], strict=True)]
        both = e_full["status"] == "complete" and c_full["status"] == "complete"
        same = against(f"Fig. 6 weight {weight}: guided / unguided plan cost (same path?)", "cost ratio",
                       [c_full["cost"] / e_full["cost"] if both else None], 1.0, SAME_COST_TOLERANCE)
        verdicts.append(same)
        head_parts.append(f"weight {weight}: {e_full['expansions']} vs {c_full['expansions']} expansions "
                          f"({w['expansion_ratio']:.0f}x), time {spread_text(speed, 0)}x; costs {e_full['cost']:.2f} "
                          f"vs {c_full['cost']:.2f}")
    lines = [f"Paper: {PAPER_CLAIM}; both planners return the same path. Full knowledge of `trap`, start "
             f"{tuple(rep['start_xy'])}, goal {tuple(rep['goal_xy'])}; true cost-to-go at the start "
             f"{rep['start_true_costtogo_m']:.2f} m. Both searches at the executive's weight (1.0) and at 1.2 (this "
             f"reproduction's earlier setting for the paper's figure); {rep['repeats']} timings per complete search, "
             "median [quartiles] (min-max); partial plans timed once; expansions are deterministic.", ""]
    lines += table(["weight", "search", "status", "expansions", "time [ms]", "of which cost-to-go [ms]", "steps",
                    "plan cost", "end: true cost-to-go to goal [m]"], rows)
    for weight, w in rep["weights"].items():
        e_full, c_full, e_part, c_part = w["runs"]
        bound = "" if w["euclidean_complete"] else (f" (the unguided search hit its {rep['euclidean_cap_s']:g} s "
                                                    "cap: a lower bound)")
        lines.append(f"- weight {weight}: {w['expansion_ratio']:.0f}x the expansions without the mid tier{bound}; "
                     f"guided plan cost {c_full['cost']:.2f} vs unguided {e_full['cost']:.2f} "
                     f"({100 * (c_full['cost'] / e_full['cost'] - 1):+.1f} %); under {rep['budget_s']:g} s the "
                     f"unguided partial plan ends {e_part['end_true_costtogo_m']:.2f} m from the goal, the guided "
                     f"one {c_part['end_true_costtogo_m']:.2f} m ({c_part['status']}).")
    lines += ["", "![Fig. 6](fig6.png)", "", "![cost-to-go](fig4_costtogo.png)", ""]
    w1 = rep["weights"][f"{WEIGHTS[0]:g}"]["runs"]
    head = ["Fig. 6 local minimum (trap)", "117 s vs 0.56 s (209x); same path", "; ".join(head_parts),
            "; ".join(f"same path at weight {w}? {v.verdict}" for w, v in zip(rep["weights"], verdicts, strict=True))
            + ("" if w1[3]["status"] == "complete" else "; guided partial plan incomplete")]
    return Section("1. Local minimum: heuristic vs none (Fig. 6)", lines, head, verdicts, rep)
