"""Paper Fig. 7: ``office``, two offices in the dense-graph corner, the full-knowledge plan vs the executed runs."""

from __future__ import annotations

import math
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
from bipedsim.experiments.paper.stats import against  # noqa: E402
from bipedsim.experiments.paper.tables import (  # noqa: E402
    Section,
    fmt,
    length_if_reached,
    outcomes,
    per_seed,
    planning_ms,
    ratio,
    ratios,
    spread_text,
    table,
    xy_text,
)
from bipedsim.experiments.paper.truth import FullKnowledge, optimum_m, optimum_text, yardstick_label, yardstick_record  # noqa: E402
from bipedsim.planning.full_knowledge import FullKnowledgePlan  # noqa: E402

PAPER_CLAIM = "paths mostly similar; the run keeps to the hall centres"
#: South-west office 1 to north-west office 3: label, start and goal [m].
DENSE_PAIR = ("office_sw1 -> office_nw3", (7.1, 4.0), (16.6, 17.0))
#: The quick version's setup: the same corner cropped to a short walk out of office sw1 through its door into
#: the hall, whose optimal plan is quick to find: label, crop (lower and upper corner), start and goal [m], all in
#: the coordinates of ``office``.
QUICK_SETUP = ("office_sw1 -> hall, cropped", (4.75, 7.0), (11.0, 12.0), (7.1, 8.5), (8.8, 11.0))
#: The world made for it (also used by the subgoal and sensing experiments).
WORLD = "office_dense"
#: Run keys: vertex subgoals (the default) and carrot subgoals.
VERTEX_RUN = "fig7/vertex"
CARROT_RUN = "fig7/carrot"
#: The east-west hall the offset is measured in: its south and north walls (y) and east end (x) [m].
HALL_Y_M = (10.0, 12.0)
HALL_X_MAX_M = 19.0
#: A length ratio within this of 1 is "the same" as the optimum.
RATIO_TOLERANCE = 0.05
#: Hall-centre offsets within this of each other are "the same" [m].
OFFSET_TOLERANCE_M = 0.05


def add_runs(runs: PaperRuns) -> None:
    """The dense-corner world (cropped in the quick version) and its two runs."""
    office = wv.world_document("office")
    if runs.quick:
        _, lo, hi, a, b = QUICK_SETUP
        world = runs.world(WORLD, wv.cropped(office, WORLD, lo, hi, a, b, math.pi / 2), short=True)
    else:
        world = runs.world(WORLD, wv.with_start_goal(office, WORLD, DENSE_PAIR[1], DENSE_PAIR[2], math.pi / 2),
                           "office")
    runs.run(VERTEX_RUN, world)
    runs.run(CARROT_RUN, world, {"subgoal.method": "carrot"})


def setup(quick: bool) -> tuple[str, tuple[float, float]]:
    """The setup's label and the shift of its coordinates from the ``office`` ones (the crop's corner) [m]."""
    return (QUICK_SETUP[0], QUICK_SETUP[1]) if quick else (DENSE_PAIR[0], (0.0, 0.0))


def hall_offset_m(xy: np.ndarray, y0: float, y1: float, x_max: float) -> float:
    """Mean distance from the hall centre line of path points inside an east-west hall [m]."""
    pts = np.asarray(xy).reshape(-1, 2)
    inside = (pts[:, 1] > y0 + 0.1) & (pts[:, 1] < y1 - 0.1) & (pts[:, 0] < x_max)
    return float(np.abs(pts[inside, 1] - (y0 + y1) / 2).mean()) if inside.any() else math.nan


def _offset(xy: np.ndarray, shift_xy: tuple[float, float]) -> float:
    return hall_offset_m(xy, HALL_Y_M[0] - shift_xy[1], HALL_Y_M[1] - shift_xy[1], HALL_X_MAX_M - shift_xy[0])


def section(out: Path, runs: PaperRuns, reps: Reports, truth: FullKnowledge) -> tuple[Section, FullKnowledgePlan]:
    """Section 2 of the write-up and ``fig7_office.png``; returns the yardstick (the optimal plan) too."""
    world = runs.worlds[WORLD]
    setup_label, shift = setup(runs.quick)
    opt = truth.yardstick(world, runs.geometries[WORLD])
    fk1 = truth.plan(world, runs.geometries[WORLD])
    ex, car = reps[VERTEX_RUN], reps[CARROT_RUN]
    yard_m = optimum_m(opt)
    rows: list[list[Any]] = []
    for label, p in (("optimal (admissible search): the yardstick", opt), ("full knowledge, weight 1", fk1)):
        length = optimum_text(p) if p is opt else f"{p.plan.path_length_m:.2f}"
        rows.append([label, p.plan.status.value, p.plan.steps, length,
                     fmt(ratio(p.plan.path_length_m, yard_m), 3), f"{p.plan.expansions} expansions, {p.total_s:.2f} s",
                     f"{_offset(p.plan.midpoints_xy(), shift):.2f}"])
    r_ex, r_car = ratios(ex, yard_m), ratios(car, yard_m)
    off_ex = per_seed(ex, lambda r: _offset(pm.midpoints_xy(r), shift))
    off_car = per_seed(car, lambda r: _offset(pm.midpoints_xy(r), shift))
    for label, rs, q, off in (("executed, vertex subgoals", ex, r_ex, off_ex),
                              ("executed, carrot subgoals", car, r_car, off_car)):
        rows.append([label, outcomes(rs), spread_text(per_seed(rs, lambda r: float(r["steps"])), 0),
                     spread_text(per_seed(rs, length_if_reached)), spread_text(q, 3),
                     spread_text(per_seed(rs, planning_ms), 1) + " ms/cycle", spread_text(off)])
    opt_off = _offset(plan_xy(opt), shift)
    v_len = against("Fig. 7: executed (vertex) / optimal length", "length ratio", r_ex, 1.0, RATIO_TOLERANCE)
    v_off = against("Fig. 7: executed (vertex) hall-centre offset vs the optimal plan's", "offset [m]", off_ex,
                    opt_off, OFFSET_TOLERANCE_M)
    lines = [f"Paper: {PAPER_CLAIM}. `office` from {setup_label} ({xy_text(world.start.position_xy)} -> "
             f"{xy_text(world.goal.position_xy)}" + (f", cropped at {xy_text(shift)}" if runs.quick else "") + "); "
             f"{len(runs.seeds)} seeds per executed run; ratios are to the optimal plan (the yardstick). Cells over "
             "seeds read median [quartiles] (min-max, n).", ""]
    lines += table(["path", "outcome", "steps", "length [m]", "length ratio", "planning",
                    "mean offset from hall centre [m]"], rows)
    lines += [f"Executed (vertex) / optimal length: median {v_len.median_diff + 1:.3f}, 95% CI "
              f"{v_len.lo + 1:.3f}-{v_len.hi + 1:.3f}: {v_len.verdict} of 1 (tolerance {RATIO_TOLERANCE:g}). "
              f"Hall-centre offset {fmt(v_off.median_diff + opt_off)} m vs the optimal plan's {opt_off:.2f} m: "
              f"{v_off.verdict} (lower is closer to the centre, tolerance {OFFSET_TOLERANCE_M:g} m).", "",
              "![Fig. 7](fig7_office.png)", ""]
    fig, ax = plt.subplots(figsize=(6.5, 6.8))
    first_ex = next((r for r in ex if r is not None), None)
    draw_world(ax, world, first_ex["graph"] if first_ex else None)
    draw_path(ax, plan_xy(opt), "tab:blue", yardstick_label(opt))
    for k, r in enumerate(ex):
        draw_path(ax, run_xy(r), "tab:red", "executed (vertex), every seed" if k == 0 else "_", lw=0.8)
    for k, r in enumerate(car):
        draw_path(ax, run_xy(r), "tab:orange", "executed (carrot), every seed" if k == 0 else "_", ls="--", lw=0.8)
    endpoints(ax, world)
    ax.set_xlim(0, min(21.0, world.size_xy[0]))
    ax.set_ylim(0, min(24.0, world.size_xy[1]))
    ax.legend(loc="upper left", fontsize=8)
    ax.set_title("office, dense-graph corner: optimal path vs executed runs (paper Fig. 7)", fontsize=9)
    save(fig, out / "fig7_office.png")
    head = ["Fig. 7 office, dense corner", "mostly similar to optimal",
            f"executed / optimal length {spread_text(r_ex, 3)}", v_len.verdict]
    data = {"yardstick": yardstick_record(opt),
            "weight1_length_m": fk1.plan.path_length_m, "vertex_length_m": per_seed(ex, length_if_reached),
            "vertex_ratio": r_ex, "carrot_ratio": r_car, "vertex_offset_m": off_ex, "optimal_offset_m": opt_off}
    return Section("2. Dense graph: optimal vs executed (Fig. 7)", lines, head, [v_len, v_off], data), opt
