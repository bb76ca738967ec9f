"""Paper Fig. 7: ``office``, two offices in the dense-graph corner, the full-knowledge plan vs the executed runs."""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from bipedsim.experiments import path_metrics as pm  # noqa: E402
from bipedsim.experiments import world_variants as wv  # noqa: E402
from bipedsim.experiments.paper.drawing import draw_path, draw_world, endpoints, plan_xy, run_xy, save  # noqa: E402
from bipedsim.experiments.paper.runs import PaperRuns, Reports  # noqa: E402
from bipedsim.experiments.paper.tables import Section, outcome, planning_ms, ratio, table  # noqa: E402
from bipedsim.experiments.paper.truth import FullKnowledge  # noqa: E402
from bipedsim.planning.full_knowledge import ADMISSIBLE, FullKnowledgePlan  # noqa: E402

PAPER_CLAIM = "paths mostly similar; the run keeps to the hall centres"
#: South-west office 1 to north-west office 3: label, start and goal [m].
DENSE_PAIR = ("office_sw1 -> office_nw3", (7.1, 4.0), (16.6, 17.0))
#: The world made for it (also used by the subgoal and sensing experiments).
WORLD = "office_dense"
#: Run keys: vertex subgoals (the default) and carrot subgoals.
VERTEX_RUN = "fig7/vertex"
CARROT_RUN = "fig7/carrot"
#: The east-west hall the offset is measured in: its south and north walls (y) and east end (x) [m].
HALL_Y_M = (10.0, 12.0)
HALL_X_MAX_M = 19.0


@dataclass(frozen=True)
class Fig7Plans:
    """The experiment's full-knowledge plans.

    Attributes:
        weight1: the weight-1 plan (the reference of the subgoal and sensing experiments).
        reference: the plan the executed runs are compared with: the optimal one where it reached the goal (not
            planned in the quick version), else the weight-1 plan.
    """

    weight1: FullKnowledgePlan
    reference: FullKnowledgePlan


def add_runs(runs: PaperRuns) -> None:
    """The dense-corner world and its two runs."""
    doc = wv.with_start_goal(wv.world_document("office"), WORLD, DENSE_PAIR[1], DENSE_PAIR[2], math.pi / 2)
    world = runs.world(WORLD, doc)
    runs.run(VERTEX_RUN, world)
    runs.run(CARROT_RUN, world, {"subgoal.method": "carrot"})


def hall_offset_m(xy: np.ndarray, y0: float, y1: float, x_max: float) -> float:
    """Mean distance from the hall centre line of path points inside an east-west hall [m]."""
    pts = np.asarray(xy).reshape(-1, 2)
    inside = (pts[:, 1] > y0 + 0.1) & (pts[:, 1] < y1 - 0.1) & (pts[:, 0] < x_max)
    return float(np.abs(pts[inside, 1] - (y0 + y1) / 2).mean()) if inside.any() else math.nan


def _offset(xy: np.ndarray) -> float:
    return hall_offset_m(xy, HALL_Y_M[0], HALL_Y_M[1], HALL_X_MAX_M)


def section(out: Path, runs: PaperRuns, reps: Reports, truth: FullKnowledge) -> tuple[Section, Fig7Plans]:
    """Section 2 of the write-up and ``fig7_office.png``."""
    world = runs.worlds[WORLD]
    fk = truth.plan(world, "office")
    opt = None if runs.quick else truth.plan(world, "office", ADMISSIBLE, 0.0)
    ex, car = reps[VERTEX_RUN], reps[CARROT_RUN]
    yard = opt if opt is not None and opt.plan.reached_goal else fk
    rows: list[list[Any]] = []
    for label, p in (("full knowledge, admissible weight (optimal)", opt), ("full knowledge, weight 1", fk)):
        if p is not None:
            rows.append([label, p.plan.status.value, p.plan.steps, p.plan.path_length_m,
                         ratio(p.plan.path_length_m, yard.plan.path_length_m), f"{p.total_s:.2f} s total",
                         _offset(p.plan.midpoints_xy())])
    for label, r in (("executed, vertex subgoals", ex), ("executed, carrot subgoals", car)):
        if r is not None:
            rows.append([label, outcome(r), r["steps"], r["path_length_m"],
                         ratio(r["path_length_m"], yard.plan.path_length_m),
                         f"{planning_ms(r):.1f} ms/cycle", _offset(pm.midpoints_xy(r))])
    lines = [f"Paper: {PAPER_CLAIM}. `office` from {DENSE_PAIR[0]} ({DENSE_PAIR[1]} -> {DENSE_PAIR[2]}); "
             f"ratios are to the {'optimal' if yard is opt else 'weight-1 full-knowledge'} plan.", ""]
    lines += table(["path", "status", "steps", "length [m]", "length ratio", "planning", "mean offset from "
                    "hall centre [m]"], rows)
    r_ex = ratio(ex["path_length_m"] if ex else None, yard.plan.path_length_m)
    off_ex = _offset(run_xy(ex))
    off_fk = _offset(plan_xy(yard))
    centre = "keeps closer to" if off_ex < off_fk else "does not keep closer to"
    yard_name = "optimal" if yard is opt else "full-knowledge"
    lines += [f"The executed run is {100 * (r_ex - 1):.1f} % longer than the {yard_name} path and {centre} the hall "
              f"centre than it does ({off_ex:.2f} m vs {off_fk:.2f} m mean offset in the hall).", "",
              "![Fig. 7](fig7_office.png)", ""]
    fig, ax = plt.subplots(figsize=(6.5, 6.8))
    draw_world(ax, world, ex["graph"] if ex else None)
    draw_path(ax, plan_xy(yard), "tab:blue", "full knowledge" + (" (optimal)" if yard is opt else ""))
    draw_path(ax, run_xy(ex), "tab:red", "executed (vertex)")
    draw_path(ax, run_xy(car), "tab:orange", "executed (carrot)", ls="--", lw=1.2)
    endpoints(ax, world)
    ax.set_xlim(0, 21)
    ax.set_ylim(0, 24)
    ax.legend(loc="upper left", fontsize=8)
    ax.set_title("office, dense-graph corner: full-knowledge path vs executed runs (paper Fig. 7)", fontsize=9)
    save(fig, out / "fig7_office.png")
    verdict = "similar" if r_ex < 1.15 else "worse: executed path clearly longer"
    head = ["Fig. 7 office, dense corner", "mostly similar to optimal",
            f"executed / {'optimal' if yard is opt else 'full-knowledge'} length {r_ex:.3f}", verdict]
    return Section("2. Dense graph: optimal vs executed (Fig. 7)", lines, head), Fig7Plans(fk, yard)
