"""Paper Fig. 8: the sparse-graph corner of ``office``, room pairs linked to the graph by three rules.

The rules for linking start and goal: the paper's nearest vertex, the k nearest vertices in line of sight, and
the k nearest by path over the floor plan (the default).
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from bipedsim.experiments import world_variants as wv  # noqa: E402
from bipedsim.experiments.paper.drawing import draw_path, draw_world, endpoints, plan_xy, run_xy, save  # noqa: E402
from bipedsim.experiments.paper.runs import PaperRuns, Reports  # noqa: E402
from bipedsim.experiments.paper.tables import Section, edges_text, fmt, outcome, ratio, table  # noqa: E402
from bipedsim.experiments.paper.truth import FullKnowledge  # noqa: E402
from bipedsim.planning.full_knowledge import FullKnowledgePlan  # noqa: E402
from bipedsim.planning.route import WallVisibility  # noqa: E402

PAPER_CLAIM = "close to optimal except when the wrong start/goal vertex is linked"
#: Rooms without vertices; hall vertices 5-10 m apart: label, start and goal [m].
SPARSE_PAIRS = [
    ("NE0 -> NE3", (23.4, 18.0), (37.6, 18.0)),
    ("NE1 -> NE2", (28.1, 18.0), (32.9, 18.0)),
    ("NE2 -> SE3", (32.9, 18.0), (37.6, 5.0)),
    ("NE3 -> SE2", (37.6, 20.0), (32.9, 5.0)),
    ("SE2 -> NE1", (32.9, 5.0), (28.1, 18.0)),
    ("SE3 -> NE0", (37.6, 4.0), (23.4, 20.0)),
]
#: Linking rule (the ``route.linking`` option) -> its name in the write-up.
METHODS = {"nearest": "nearest-vertex", "los": "line-of-sight", "geodesic": "floor-path"}
COLOURS = {"nearest": ("tab:red", "-"), "los": ("tab:orange", ":"), "geodesic": ("tab:green", "--")}


def sparse_pairs(quick: bool) -> list[tuple[str, tuple[float, float], tuple[float, float]]]:
    """The room pairs of the experiment: the first two in the quick version."""
    return SPARSE_PAIRS[:2] if quick else SPARSE_PAIRS


def world_label(i: int) -> str:
    """The label of the world made for room pair ``i``."""
    return f"office_sparse{i}"


def run_key(i: int, method: str) -> str:
    """The run of room pair ``i`` with linking rule ``method`` (or ``carrot``: floor-path linking, carrot subgoals)."""
    return f"fig8/{i}/{method}"


def add_runs(runs: PaperRuns) -> None:
    """One world per room pair; a run per linking rule and one with carrot subgoals."""
    office = wv.world_document("office")
    for i, (_, a, b) in enumerate(sparse_pairs(runs.quick)):
        w = runs.world(world_label(i), wv.with_start_goal(office, world_label(i), a, b))
        runs.run(run_key(i, "nearest"), w, {"route.linking": "nearest"})
        runs.run(run_key(i, "los"), w, {"route.linking": "los"})
        runs.run(run_key(i, "geodesic"), w)  # the default linking
        runs.run(run_key(i, "carrot"), w, {"subgoal.method": "carrot"})


def section(out: Path, runs: PaperRuns, reps: Reports, truth: FullKnowledge
            ) -> tuple[Section, dict[int, FullKnowledgePlan]]:
    """Section 3 of the write-up and ``fig8_sparse.png``; returns the full-knowledge plan of every pair too."""
    rows: list[list[Any]] = []
    fks: dict[int, FullKnowledgePlan] = {}
    pairs = sparse_pairs(runs.quick)
    fig, axes = plt.subplots(2, math.ceil(len(pairs) / 2), figsize=(4.2 * math.ceil(len(pairs) / 2), 8.4),
                             squeeze=False)
    ratios: dict[str, list[float]] = {m: [] for m in METHODS}
    failures: list[str] = []
    for i, (label, _, _) in enumerate(pairs):
        world = runs.worlds[world_label(i)]
        fk = fks[i] = truth.plan(world, "office")
        vis = WallVisibility.from_world(world)
        sees = ["yes" if vis.visible_from(p, np.array(list(world.graph.vertices.values()))).any() else "no"
                for p in (world.start.position_xy, world.goal.position_xy)]
        row: list[Any] = [label, " / ".join(sees), fk.plan.path_length_m]
        for method in METHODS:
            r = reps[run_key(i, method)]
            q = ratio(r["path_length_m"] if r and r["reached_goal"] else None, fk.plan.path_length_m)
            ratios[method].append(q)
            row += [outcome(r), q]
            if r is not None and not r["reached_goal"]:
                failures.append(f"{label} ({METHODS[method]}): {r['failure']} after blocking "
                                f"{edges_text(r['blocked_edges']) or 'nothing'}")
        rows.append(row)
        ax = axes[i // axes.shape[1], i % axes.shape[1]]
        r0 = reps[run_key(i, "nearest")]
        draw_world(ax, world, r0["graph"] if r0 else None)
        draw_path(ax, plan_xy(fk), "tab:blue", "full knowledge")
        for method, name in METHODS.items():
            colour, ls = COLOURS[method]
            draw_path(ax, run_xy(reps[run_key(i, method)]), colour, f"{name} linking", ls=ls)
        endpoints(ax, world)
        ax.set_xlim(20, 40)
        ax.set_ylim(0, 24)
        ax.set_title(label, fontsize=9)
    for j in range(len(pairs), axes.size):
        axes.flat[j].axis("off")
    axes.flat[0].legend(loc="lower left", fontsize=7)
    fig.suptitle("office, sparse-graph corner (paper Fig. 8)", fontsize=10)
    save(fig, out / "fig8_sparse.png")
    med = {m: float(np.nanmedian(v)) if not all(math.isnan(x) for x in v) else math.nan for m, v in ratios.items()}
    fails = {m: sum(1 for x in v if math.isnan(x)) for m, v in ratios.items()}
    lines = [f"Paper: {PAPER_CLAIM}. `office` north-east corner: no vertex inside the rooms, hall vertices "
             "5-10 m apart. Three linking rules for start and goal: the paper's nearest vertex, the k nearest "
             "vertices in line of sight (nearest vertex when none is in sight), and the k nearest by path over the "
             "floor plan (the default). Ratios are executed length / full-knowledge (weight 1) length.", ""]
    header = ["pair", "start / goal see a vertex", "full knowledge [m]"]
    for name in METHODS.values():
        header += [f"{name}: outcome", f"{name}: ratio"]
    lines += table(header, rows)
    lines += ["Median ratio over the runs that arrived: "
              + ", ".join(f"{name} {fmt(med[m], 3)} ({fails[m]} of {len(pairs)} failed)"
                          for m, name in METHODS.items()) + ".", ""]
    if failures:
        lines += ["Failed runs: " + "; ".join(failures) + ". Where a start or goal sees no vertex, the nearest-vertex "
                  "rule (and the line-of-sight rule's fallback) links through a wall; the robot gets stuck on the near "
                  "side of that wall, the monitor blocks that link and the route tier may have no route left "
                  "(`no_route`).", ""]
    lines += ["![Fig. 8](fig8_sparse.png)", ""]
    worst = max((x for x in ratios["geodesic"] if not math.isnan(x)), default=math.nan)
    if fails["geodesic"]:
        verdict = f"worse: {fails['geodesic']} of {len(pairs)} pairs fail with floor-path linking"
    elif fails["nearest"]:
        verdict = (f"better: floor-path linking reaches all {len(pairs)}; the paper's rule fails "
                   f"{fails['nearest']} (no_route)")
    else:
        verdict = ("floor-path linking at least as good" if med["geodesic"] <= med["nearest"] + 1e-9
                   else "worse: floor-path linking does not beat nearest here")
    head = ["Fig. 8 office, sparse corner", "near-optimal except wrong start/goal vertex",
            f"median ratio nearest {fmt(med['nearest'], 3)}, line-of-sight {fmt(med['los'], 3)}, floor-path "
            f"{fmt(med['geodesic'], 3)} (worst {fmt(worst, 3)})", verdict]
    return Section("3. Sparse graph: linking (Fig. 8)", lines, head), fks
