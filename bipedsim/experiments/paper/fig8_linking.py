"""Paper Fig. 8: the sparse-graph corner of ``office``, room pairs linked to the graph by three rules.

The rules for linking start and goal: the paper's nearest vertex, the k nearest vertices in line of sight, and
the k nearest by path over the floor plan (the default).

The paper's rule is run as the paper describes its planner: the single nearest vertex (walls ignored), no direct
start-goal link, a blockage removes only the graph edge (``route.block_stretch_m`` at its minimum) rather
than also the stretch of floor ahead of the robot, and the subgoal visits every route vertex (no skipping ahead
to vertices in clear sight, ``subgoal.skip_range_m`` 0). What still differs from the paper: the terrain is sensed
(4 m range) and the cost-to-go grid covers what has been seen, and the progress monitor is this project's.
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
from bipedsim.experiments.paper.runs import PaperRuns, Report, Reports  # noqa: E402
from bipedsim.experiments.paper.stats import against, compare  # noqa: E402
from bipedsim.experiments.paper.tables import (  # noqa: E402
    Section,
    edges_text,
    length_if_reached,
    outcomes,
    per_seed,
    ratios,
    spread_text,
    table,
)
from bipedsim.experiments.paper.truth import FullKnowledge, optimum_m, optimum_text, yardstick_label, yardstick_record  # noqa: E402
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
#: The pairs of the full reproduction (indices into :data:`SPARSE_PAIRS`).
FULL_PAIRS = (0, 1, 2, 5)
#: The quick version's one pair: the same corner cropped to a short walk out of room NE1 (no vertex inside) into
#: the hall, whose optimal plan is quick to find: label, crop (lower and upper corner), start and goal [m], all in
#: the coordinates of ``office``.
QUICK_PAIR = ("NE1 -> hall, cropped", (25.75, 9.0), (31.0, 16.0), (28.1, 14.0), (29.8, 11.0))
#: Linking rule (run key) -> its name in the write-up.
METHODS = {"nearest": "nearest-vertex (paper)", "los": "line-of-sight", "geodesic": "floor-path"}
#: Option overrides of every rule.
OVERRIDES: dict[str, dict[str, Any]] = {
    "nearest": {"route.linking": "nearest", "route.direct_link": False, "route.block_stretch_m": 0.01,
                "subgoal.skip_range_m": 0.0},
    "los": {"route.linking": "los"},
    "geodesic": {},  # the default linking
}
COLOURS = {"nearest": ("tab:red", "-"), "los": ("tab:orange", ":"), "geodesic": ("tab:green", "--")}
#: Ratios within this of each other are "the same".
RATIO_TOLERANCE = 0.05


def sparse_pairs(quick: bool) -> list[tuple[str, tuple[float, float], tuple[float, float]]]:
    """The room pairs of the experiment (:data:`FULL_PAIRS`, or :data:`QUICK_PAIR`), ``office`` coordinates."""
    return [(QUICK_PAIR[0], QUICK_PAIR[3], QUICK_PAIR[4])] if quick else [SPARSE_PAIRS[i] for i in FULL_PAIRS]


def world_label(i: int) -> str:
    """The label of the world made for room pair ``i``."""
    return f"office_sparse{i}"


def run_key(i: int, method: str) -> str:
    """The run of room pair ``i`` with linking rule ``method``."""
    return f"fig8/{i}/{method}"


def add_runs(runs: PaperRuns) -> None:
    """One world per room pair; a run per linking rule."""
    office = wv.world_document("office")
    for i, (_, a, b) in enumerate(sparse_pairs(runs.quick)):
        if runs.quick:
            w = runs.world(world_label(i), wv.cropped(office, world_label(i), QUICK_PAIR[1], QUICK_PAIR[2], a, b),
                           short=True)
        else:
            w = runs.world(world_label(i), wv.with_start_goal(office, world_label(i), a, b), "office")
        for method, overrides in OVERRIDES.items():
            runs.run(run_key(i, method), w, overrides)


def wall_links(rep: Report, vis: WallVisibility) -> list[str]:
    """The start and goal links of a run's first route graph that cross a wall (``u-v``)."""
    verts = rep["graph"]["vertices"]
    out = []
    for u, v in rep["graph"]["edges"]:
        if {u, v} & {"start", "goal"} and u in verts and v in verts and not vis.visible(verts[u], verts[v]):
            out.append(f"{u}-{v}")
    return out


def explain_failure(rep: Report | None, world: Any, vis: WallVisibility) -> str:
    """Why a run failed, from its report: failure and step, escalations by kind, blocked edges, where it ended,
    and the start/goal links that cross a wall."""
    if rep is None:
        return "error (no report)"
    kinds: dict[str, int] = {}
    for e in rep["escalations"]:
        kinds[e["kind"]] = kinds.get(e["kind"], 0) + 1
    end = run_xy(rep)[-1]
    gx, gy = world.goal.position_xy
    crossing = wall_links(rep, vis)
    return (f"{rep['failure']} at step {rep['steps']}; escalations "
            + (", ".join(f"{k} {n}" for k, n in sorted(kinds.items())) or "none")
            + f"; blocked {edges_text(rep['blocked_edges']) or 'nothing'}; ended "
            f"{math.hypot(end[0] - gx, end[1] - gy):.1f} m from the goal; links through a wall: "
            + (", ".join(crossing) or "none"))


def section(out: Path, runs: PaperRuns, reps: Reports, truth: FullKnowledge
            ) -> tuple[Section, dict[int, FullKnowledgePlan]]:
    """Section 3 of the write-up and ``fig8_sparse.png``; returns the yardstick of every pair too."""
    rows: list[list[Any]] = []
    fks: dict[int, FullKnowledgePlan] = {}
    pairs = sparse_pairs(runs.quick)
    ncol = math.ceil(len(pairs) / 2)
    fig, axes = plt.subplots(2, ncol, figsize=(4.2 * ncol, 8.4), squeeze=False)
    all_ratios: dict[str, list[float | None]] = {m: [] for m in METHODS}
    failures: list[str] = []
    data: dict[str, Any] = {"pairs": {}}
    for i, (label, _, _) in enumerate(pairs):
        world = runs.worlds[world_label(i)]
        fk = fks[i] = truth.yardstick(world, runs.geometries[world_label(i)])
        vis = WallVisibility.from_world(world)
        sees = ["yes" if vis.visible_from(p, np.array(list(world.graph.vertices.values()))).any() else "no"
                for p in (world.start.position_xy, world.goal.position_xy)]
        row: list[Any] = [label, " / ".join(sees), f"{optimum_text(fk)} ({fk.plan.expansions} exp., "
                          f"{fk.total_s:.1f} s)"]
        data["pairs"][label] = {"yardstick": yardstick_record(fk)}
        for method in METHODS:
            rs = reps[run_key(i, method)]
            q = ratios(rs, optimum_m(fk))
            all_ratios[method] += q
            data["pairs"][label][method] = q
            data["pairs"][label][f"{method}_walked_m"] = per_seed(rs, length_if_reached)
            row += [outcomes(rs), spread_text(q, 3)]
            for seed, r in zip(runs.seeds, rs, strict=True):
                if r is None or not r["reached_goal"]:
                    failures.append(f"{label}, {METHODS[method]}, seed {seed}: {explain_failure(r, world, vis)}")
        rows.append(row)
        ax = axes[i // ncol, i % ncol]
        r0 = next((r for r in reps[run_key(i, "nearest")] if r is not None), None)
        draw_world(ax, world, r0["graph"] if r0 else None)
        draw_path(ax, plan_xy(fk), "tab:blue", yardstick_label(fk))
        for method, name in METHODS.items():
            colour, ls = COLOURS[method]
            for k, r in enumerate(reps[run_key(i, method)]):
                draw_path(ax, run_xy(r), colour, f"{name} linking" if k == 0 else "_", ls=ls, lw=0.8)
        endpoints(ax, world)
        if not runs.quick:
            ax.set_xlim(20, 40)
            ax.set_ylim(0, 24)
        ax.set_title(label, fontsize=9)
    for j in range(len(pairs), axes.size):
        axes.flat[j].axis("off")
    axes.flat[0].legend(loc="lower left", fontsize=7)
    fig.suptitle("office, sparse-graph corner (paper Fig. 8), every seed", fontsize=10)
    save(fig, out / "fig8_sparse.png")
    n = len(pairs) * len(runs.seeds)
    success = {m: sum(1 for x in v if x is not None) for m, v in all_ratios.items()}
    lines = [f"Paper: {PAPER_CLAIM}. `office` north-east corner: no vertex inside the rooms, hall vertices "
             f"5-10 m apart; {len(pairs)} room pairs x {len(runs.seeds)} seeds. Three linking rules for start and "
             "goal: the paper's nearest vertex (walls ignored, no direct start-goal link, a blockage removes only "
             "the edge, every route vertex visited in turn, as the paper's planner), the k nearest vertices in line "
             "of sight (nearest vertex when none "
             "is in sight), and the k nearest by path over the floor plan (the default). Unlike the paper's runs, "
             "the terrain is sensed (4 m range) and the progress monitor is this project's. Ratios are executed "
             "length / the optimal plan's (admissible search, its expansions and time in the third column).", ""]
    header = ["pair", "start / goal see a vertex", "optimal [m]"]
    for name in METHODS.values():
        header += [f"{name}: outcome", f"{name}: ratio"]
    lines += table(header, rows)
    lines += ["Over all pairs and seeds: " + ", ".join(
        f"{name} reached {success[m]}/{n}, ratio {spread_text(all_ratios[m], 3)}" for m, name in METHODS.items())
        + ".", ""]
    if failures:
        lines += ["Failed runs, from their reports:", ""] + [f"- {f}" for f in failures] + [""]
    lines += ["![Fig. 8](fig8_sparse.png)", ""]
    verdicts = [compare(f"Fig. 8: {METHODS[m]} vs floor-path, same pair and seed", "length ratio",
                        all_ratios[m], all_ratios["geodesic"], RATIO_TOLERANCE) for m in ("nearest", "los")]
    verdicts.append(against("Fig. 8: floor-path / optimal length", "length ratio", all_ratios["geodesic"], 1.0,
                            RATIO_TOLERANCE))
    data["reached"] = success
    data["runs"] = n
    head = ["Fig. 8 office, sparse corner", "near-optimal except wrong start/goal vertex",
            "; ".join(f"{name}: reached {success[m]}/{n}, ratio {spread_text(all_ratios[m], 3)}"
                      for m, name in METHODS.items()),
            f"floor-path vs optimal: {verdicts[2].verdict}; nearest (paper) vs floor-path: {verdicts[0].verdict}"]
    return Section("3. Sparse graph: linking (Fig. 8)", lines, head, verdicts, data), fks
