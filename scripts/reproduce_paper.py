"""Reproduce the paper's results (Figs. 6-11, subgoal methods, scale, sensing) and write them up.

Usage: python scripts/reproduce_paper.py [--out results/] [--quick] [--jobs N] [--work DIR]

Experiments (issue 8), every number from a run this script makes:

1. Fig. 6: heuristic vs none on ``trap`` (``scripts/reproduce_fig6.py``), full knowledge.
2. Fig. 7: ``office``, two offices in the dense-graph corner: full-knowledge plan vs the executed run.
3. Fig. 8: the sparse-graph corner of ``office``: room pairs, nearest-vertex vs line-of-sight vs floor-path linking.
4. Fig. 9: ``cluttered`` corner to corner: steps onto and over obstacles the graph route runs into.
5. Fig. 10: ``blocked_hallway``: replans, blocked edge, extra distance vs a run that knew the blockage.
6. Fig. 11: ``double_blocked``: backtracking count and distance.
7. Subgoal methods ``vertex`` vs ``carrot`` on the setups of 2-4.
8. Scale: generated straight halls of 10-80 m, per-cycle planning time vs the full-knowledge planner.
9. Sensing: range, angular resolution and range noise on the setups of 2 and 4.

Executed runs go through the sweep engine (``bipedsim.experiments``) on ``--jobs`` local workers, with the
deterministic expansion budget, so their paths do not depend on the machine; their timings do. Worlds made
for the experiments and the sweep records go to ``--work`` (default ``runs/paper``, resumable: records of
finished runs are reused). ``--out`` gets ``README.md`` and the PNG figures. ``--quick`` is a small version
(few steps, fewer runs) for tests.
"""

from __future__ import annotations

import argparse
import datetime
import logging
import math
import os
import platform
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.patches import Polygon as PolygonPatch  # noqa: E402
from shapely.geometry import LineString  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent))
from reproduce_fig6 import run_fig6  # noqa: E402

from bipedsim.atomic import atomic_path, write_text_atomic  # noqa: E402
from bipedsim.experiments import path_metrics as pm  # noqa: E402
from bipedsim.experiments import world_variants as wv  # noqa: E402
from bipedsim.experiments.sweep import load_records, run_sweep  # noqa: E402
from bipedsim.experiments.sweep_engines import LocalEngine  # noqa: E402
from bipedsim.experiments.sweep_spec import RunSpec, SweepSpec, run_id  # noqa: E402
from bipedsim.planning.full_knowledge import ADMISSIBLE, FullKnowledgePlan, plan_with_full_knowledge  # noqa: E402
from bipedsim.planning.route import WallVisibility  # noqa: E402
from bipedsim.robot.spec import load_robot  # noqa: E402
from bipedsim.sensing.ground_truth import ground_truth_heightmap  # noqa: E402
from bipedsim.sensing.heightmap import HeightMap  # noqa: E402
from bipedsim.world import World  # noqa: E402
from bipedsim.world.scene import BuildingScene  # noqa: E402

log = logging.getLogger("reproduce_paper")

SEED = 1
#: Footstep expansions per cycle (deterministic planning; about 50 ms of search at 200k expansions/s).
BUDGET_EXPANSIONS = 10_000
#: Steps per run in ``--quick`` mode.
QUICK_MAX_STEPS = 4
#: Paper Fig. 6 budget of the partial plans [s] and the cap of the unguided search [s].
FIG6_BUDGET_S = 0.4
FIG6_CAP_S = 300.0

#: Office dense-graph corner (paper Fig. 7): south-west office 1 to north-west office 3.
DENSE_PAIR = ("office_sw1 -> office_nw3", (7.1, 4.0), (16.6, 17.0))
#: Office sparse-graph corner (paper Fig. 8): rooms without vertices; hall vertices 5-10 m apart.
SPARSE_PAIRS = [
    ("NE0 -> NE3", (23.4, 18.0), (37.6, 18.0)),
    ("NE1 -> NE2", (28.1, 18.0), (32.9, 18.0)),
    ("NE2 -> SE3", (32.9, 18.0), (37.6, 5.0)),
    ("NE3 -> SE2", (37.6, 20.0), (32.9, 5.0)),
    ("SE2 -> NE1", (32.9, 5.0), (28.1, 18.0)),
    ("SE3 -> NE0", (37.6, 4.0), (23.4, 20.0)),
]
HALL_LENGTHS_M = [10.0, 20.0, 40.0, 80.0]
#: Scale control: the first steps of every hall cross the same terrain, so their timings compare map sizes alone.
SCALE_FIRST_STEPS = 40
#: Sensor variants (one setting changed from the defaults: range 4 m, 1 degree, no noise).
SENSOR_VARIANTS: list[tuple[str, str, float, Any]] = [
    ("range [m]", "sensor.range_m", 4.0, [2.0, 8.0]),
    ("resolution [deg]", "sensor.resolution_rad", 1.0, [2.0, 4.0]),
    ("noise std [m]", "sensor.noise_std_m", 0.0, [0.01, 0.03]),
]
PAPER = {
    "fig6": "117 s without the mid tier, 560 ms with it; in 400 ms only the cost-to-go partial plan heads the "
            "right way",
    "fig7": "paths mostly similar; the run keeps to the hall centres",
    "fig8": "close to optimal except when the wrong start/goal vertex is linked",
    "fig9": "the high-level path ignores the obstacles; the robot steps around and onto them",
    "fig10": "no progress detected, edge removed, alternate route taken",
    "fig11": "backtracks twice along the path it came",
    "scale": "much larger distances with only step-cycle planning times; full plans take minutes",
}


@dataclass
class Setup:
    """What the script runs: worlds (label -> file) and the executed runs (key -> spec)."""

    quick: bool
    work: Path
    worlds: dict[str, World] = field(default_factory=dict)
    paths: dict[str, Path] = field(default_factory=dict)
    runs: dict[str, RunSpec] = field(default_factory=dict)

    def world(self, label: str, doc: dict[str, Any]) -> str:
        path = self.work / "worlds" / f"{label}.yaml"
        self.worlds[label] = wv.write_world(doc, path)
        self.paths[label] = path
        return label

    def bundled(self, name: str) -> str:
        from bipedsim.resources import resolve_world
        from bipedsim.world import load_world

        self.worlds[name] = load_world(name)
        self.paths[name] = Path(resolve_world(name))
        return name

    def run(self, key: str, world: str, overrides: dict[str, Any] | None = None) -> None:
        full: dict[str, Any] = {"footsteps.budget_expansions": BUDGET_EXPANSIONS, **(overrides or {})}
        if self.quick:
            full["max_steps"] = QUICK_MAX_STEPS
        full = dict(sorted(full.items()))
        self.runs[key] = RunSpec(run_id(world, SEED, full), world, str(self.paths[world]), SEED,
                                 tuple(full.items()), ())


def build_setup(quick: bool, work: Path) -> Setup:
    s = Setup(quick, work)
    office = wv.world_document("office")
    dense = s.world("office_dense", wv.with_start_goal(office, "office_dense", DENSE_PAIR[1], DENSE_PAIR[2],
                                                       math.pi / 2))
    s.run("exp2/vertex", dense)
    s.run("exp2/carrot", dense, {"subgoal.method": "carrot"})
    for i, (_, a, b) in enumerate(sparse_pairs(quick)):
        w = s.world(f"office_sparse{i}", wv.with_start_goal(office, f"office_sparse{i}", a, b))
        s.run(f"exp3/{i}/nearest", w, {"route.linking": "nearest"})
        s.run(f"exp3/{i}/los", w, {"route.linking": "los"})
        s.run(f"exp3/{i}/geodesic", w)  # the default linking
        s.run(f"exp3/{i}/carrot", w, {"subgoal.method": "carrot"})
    clut = s.bundled("cluttered")
    s.run("exp4/vertex", clut)
    s.run("exp4/carrot", clut, {"subgoal.method": "carrot"})
    for name, blocked in (("blocked_hallway", [1]), ("double_blocked", [1, 2])):
        s.bundled(name)
        s.run(f"{name}/blind", name)
        ids = [f"crates_{h}_{k}" for h in blocked for k in (0, 1)]
        edges = [e for h in blocked for e in ((f"w{h}", f"m{h}"), (f"m{h}", f"e{h}"))]
        known = s.world(f"{name}_known", wv.with_known_blockage(wv.world_document(name), f"{name}_known", ids,
                                                               edges))
        s.run(f"{name}/known", known)
    for length in hall_lengths(quick):
        hall = wv.long_hall(length)
        s.run(f"exp8/{length:g}", s.world(hall["name"], hall))
        s.run(f"exp8/{length:g}/first", hall["name"], {"max_steps": SCALE_FIRST_STEPS})
    for world, base_key in (("office_dense", "exp2/vertex"), ("cluttered", "exp4/vertex")):
        for _, key, _, values in sensor_variants(quick):
            for v in values:
                value = math.radians(v) if key == "sensor.resolution_rad" else v
                s.run(f"exp9/{world}/{key}={v:g}", world, {key: value})
        s.runs[f"exp9/{world}/base"] = s.runs[base_key]
    return s


def sparse_pairs(quick: bool) -> list[tuple[str, tuple[float, float], tuple[float, float]]]:
    return SPARSE_PAIRS[:2] if quick else SPARSE_PAIRS


def hall_lengths(quick: bool) -> list[float]:
    return HALL_LENGTHS_M[:2] if quick else HALL_LENGTHS_M


def sensor_variants(quick: bool) -> list[tuple[str, str, float, list[float]]]:
    return [(label, key, base, values[:1] if quick else values) for label, key, base, values in SENSOR_VARIANTS]


# -- running --------------------------------------------------------------------------------------------------
def run_executed(setup: Setup, jobs: int) -> tuple[dict[str, dict[str, Any] | None], float]:
    """Run every executed run through the sweep engine; returns key -> report (None on error) and wall time."""
    unique: dict[str, RunSpec] = {}
    for spec in setup.runs.values():
        unique.setdefault(spec.run_id, spec)
    sweep = SweepSpec("paper", "", (), tuple(unique.values()))
    t0 = time.perf_counter()

    def progress(rec: dict[str, Any], done: int, total: int) -> None:
        rep = rec.get("report") or {}
        print(f"  [{done}/{total}] {rec['world']}: {rec['status']}, reached {rep.get('reached_goal')}, "
              f"{rep.get('steps')} steps, {rep.get('wall_time_s')} s", flush=True)

    result = run_sweep(sweep, setup.work / "sweep", LocalEngine(jobs), observer=progress)
    wall_s = time.perf_counter() - t0
    print(f"executed runs: {result.done} done, {result.errors} errors, {result.skipped} reused, {wall_s:.0f} s")
    records = load_records(setup.work / "sweep", sweep)
    out: dict[str, dict[str, Any] | None] = {}
    for key, spec in setup.runs.items():
        rec = records.get(spec.run_id)
        out[key] = rec["report"] if rec is not None and rec["status"] == "done" else None
    return out, wall_s


class Truth:
    """Ground-truth maps (one per building geometry) and full-knowledge plans, timed."""

    def __init__(self, quick: bool) -> None:
        self.quick = quick
        self.robot = load_robot("biped")
        self._maps: dict[str, HeightMap] = {}
        self.map_s: dict[str, float] = {}

    def heightmap(self, world: World, geometry: str) -> HeightMap:
        if geometry not in self._maps:
            t0 = time.perf_counter()
            with BuildingScene.create(world) as scene:
                self._maps[geometry] = ground_truth_heightmap(scene)
            self.map_s[geometry] = time.perf_counter() - t0
        return self._maps[geometry]

    def plan(self, world: World, geometry: str, weight: float | str = 1.0,
             body_radius_m: float | None = None) -> FullKnowledgePlan:
        hm = self.heightmap(world, geometry)
        fk = plan_with_full_knowledge(world, hm, self.robot, heuristic_weight=weight, body_radius_m=body_radius_m,
                                      budget_s=10.0 if self.quick else 300.0)
        print(f"  full knowledge {world.name} (weight {fk.heuristic_weight:.3g}): {fk.plan.status.value}, "
              f"{fk.plan.steps} steps, {fk.plan.path_length_m:.2f} m, {fk.plan.expansions} expansions, "
              f"{fk.total_s:.2f} s", flush=True)
        return fk


# -- measures ------------------------------------------------------------------------------------------------
def ratio(a: float | None, b: float | None) -> float:
    return a / b if a is not None and b else math.nan


def planning_ms(rep: dict[str, Any]) -> float:
    """Median cost-to-go + median footstep time per cycle [ms]."""
    t = rep["timing_ms"]
    return float(t["costtogo"]["median"] + t["footstep"]["median"])


def hall_offset_m(xy: np.ndarray, y0: float, y1: float, x_max: float) -> float:
    """Mean distance from the hall centre line of path points inside an east-west hall [m]."""
    pts = np.asarray(xy).reshape(-1, 2)
    inside = (pts[:, 1] > y0 + 0.1) & (pts[:, 1] < y1 - 0.1) & (pts[:, 0] < x_max)
    return float(np.abs(pts[inside, 1] - (y0 + y1) / 2).mean()) if inside.any() else math.nan


def fmt(v: Any, digits: int = 2) -> str:
    if v is None:
        return "-"
    if isinstance(v, bool):
        return "yes" if v else "no"
    if isinstance(v, float):
        return "-" if math.isnan(v) else f"{v:.{digits}f}"
    return str(v)


def table(header: list[str], rows: list[list[Any]]) -> list[str]:
    out = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    out += ["| " + " | ".join(fmt(c) for c in r) + " |" for r in rows]
    return [*out, ""]


def outcome(rep: dict[str, Any] | None) -> str:
    if rep is None:
        return "error"
    return "reached" if rep["reached_goal"] else f"failed ({rep['failure']})"


# -- figures --------------------------------------------------------------------------------------------------
def draw_world(ax: Any, world: World, graph: dict[str, Any] | None = None, obstacles: bool = True) -> None:
    for w in world.walls:
        line = LineString([w.start_xy, w.end_xy])
        if w.extend_ends:
            d = np.subtract(w.end_xy, w.start_xy) / max(w.length_m, 1e-9) * w.thickness_m / 2
            line = LineString([np.subtract(w.start_xy, d), np.add(w.end_xy, d)])
        poly = line.buffer(w.thickness_m / 2, cap_style="flat")
        ax.add_patch(PolygonPatch(list(poly.exterior.coords), closed=True, color="#444444", lw=0))
    if obstacles:
        for o in world.obstacles:
            tall = o.top_z_m > 0.15
            ax.add_patch(PolygonPatch(list(pm.obstacle_footprint(o).exterior.coords), closed=True,
                                      color="#8c564b" if tall else "#e3c16f", alpha=0.9, lw=0))
    if graph is not None:
        for u, v in graph["edges"]:
            (x0, y0), (x1, y1) = graph["vertices"][u], graph["vertices"][v]
            ax.plot([x0, x1], [y0, y1], "-", color="#9ecae1", lw=1.0, zorder=1)
        xy = np.array(list(graph["vertices"].values())).reshape(-1, 2)
        ax.plot(xy[:, 0], xy[:, 1], "o", color="#3182bd", ms=3, zorder=2)
    ax.set_aspect("equal")


def draw_path(ax: Any, xy: np.ndarray, color: str, label: str, ls: str = "-", lw: float = 1.6) -> None:
    pts = np.asarray(xy).reshape(-1, 2)
    if len(pts):
        ax.plot(pts[:, 0], pts[:, 1], ls, color=color, lw=lw, label=label, zorder=4)


def plan_xy(fk: FullKnowledgePlan | None) -> np.ndarray:
    return fk.plan.midpoints_xy() if fk is not None else np.zeros((0, 2))


def run_xy(rep: dict[str, Any] | None) -> np.ndarray:
    return pm.midpoints_xy(rep) if rep is not None else np.zeros((0, 2))


def endpoints(ax: Any, world: World) -> None:
    ax.plot(*world.start.position_xy, "o", color="limegreen", mec="black", ms=8, zorder=6)
    ax.plot(*world.goal.position_xy, "*", color="gold", mec="black", ms=13, zorder=6)


def save(fig: Any, path: Path, dpi: int = 90) -> None:
    fig.tight_layout()
    with atomic_path(path) as tmp:
        fig.savefig(tmp, format="png", dpi=dpi)
    plt.close(fig)


def blocked_lines(ax: Any, rep: dict[str, Any]) -> None:
    mids = pm.midpoints_xy(rep)
    for step in pm.replan_steps(rep):
        ax.plot(*mids[min(step, len(mids) - 1)], "X", color="red", ms=10, mec="black", zorder=7)
    for k, e in enumerate(rep["blocked_edges"]):
        pts = [rep["graph"]["vertices"].get(v) for v in e]
        if all(p is not None for p in pts):
            ax.plot([pts[0][0], pts[1][0]], [pts[0][1], pts[1][1]], "--", color="red", lw=2.5,
                    label="blocked edge" if k == 0 else None, zorder=3)


# -- the experiments ------------------------------------------------------------------------------------------
@dataclass
class Section:
    title: str
    lines: list[str]
    headline: list[Any] | None = None  # experiment, paper, ours, verdict


def exp1(out: Path, quick: bool) -> Section:
    rep = run_fig6(out, 1.0 if quick else FIG6_CAP_S, FIG6_BUDGET_S)
    r = rep["runs"]
    e_full, c_full, e_part, c_part = r
    speedup = e_full["total_s"] / max(c_full["total_s"], 1e-9)
    rows = [[x["heuristic"], x["status"], x["expansions"], f"{x['total_s'] * 1e3:.0f}", f"{x['costtogo_s'] * 1e3:.0f}",
             x["steps"], f"{x['end_true_costtogo_m']:.2f}"] for x in r]
    cap_note = "" if rep["euclidean_complete"] else (
        f" The unguided search did not finish within its {rep['euclidean_cap_s']:g} s cap, so its figures are lower "
        "bounds.")
    lines = [f"Paper: {PAPER['fig6']}. Full knowledge of `trap`, start {tuple(rep['start_xy'])}, goal "
             f"{tuple(rep['goal_xy'])}; true cost-to-go at the start {rep['start_true_costtogo_m']:.2f} m.", ""]
    lines += table(["search", "status", "expansions", "time [ms]", "of which cost-to-go [ms]", "steps",
                    "end: true cost-to-go to goal [m]"], rows)
    lines += [f"Without the mid tier the search needs {rep['expansion_ratio']:.0f}x the expansions and "
              f"{speedup:.0f}x the time (paper: 117 s / 0.56 s = 209x). Under {FIG6_BUDGET_S:g} s the unguided "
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


def exp2(out: Path, s: Setup, reps: dict[str, Any], truth: Truth) -> tuple[Section, dict[str, Any]]:
    world = s.worlds["office_dense"]
    fk = truth.plan(world, "office")
    opt = None if s.quick else truth.plan(world, "office", ADMISSIBLE, 0.0)
    ex, car = reps["exp2/vertex"], reps["exp2/carrot"]
    yard = opt if opt is not None and opt.plan.reached_goal else fk
    rows = []
    for label, p in (("full knowledge, admissible weight (optimal)", opt), ("full knowledge, weight 1", fk)):
        if p is not None:
            rows.append([label, p.plan.status.value, p.plan.steps, p.plan.path_length_m,
                         ratio(p.plan.path_length_m, yard.plan.path_length_m), f"{p.total_s:.2f} s total",
                         hall_offset_m(p.plan.midpoints_xy(), 10.0, 12.0, 19.0)])
    for label, r in (("executed, vertex subgoals", ex), ("executed, carrot subgoals", car)):
        if r is not None:
            rows.append([label, outcome(r), r["steps"], r["path_length_m"],
                         ratio(r["path_length_m"], yard.plan.path_length_m),
                         f"{planning_ms(r):.1f} ms/cycle", hall_offset_m(pm.midpoints_xy(r), 10.0, 12.0, 19.0)])
    lines = [f"Paper: {PAPER['fig7']}. `office` from {DENSE_PAIR[0]} ({DENSE_PAIR[1]} -> {DENSE_PAIR[2]}); "
             f"ratios are to the {'optimal' if yard is opt else 'weight-1 full-knowledge'} plan.", ""]
    lines += table(["path", "status", "steps", "length [m]", "length ratio", "planning", "mean offset from "
                    "hall centre [m]"], rows)
    r_ex = ratio(ex["path_length_m"] if ex else None, yard.plan.path_length_m)
    off_ex = hall_offset_m(run_xy(ex), 10.0, 12.0, 19.0)
    off_fk = hall_offset_m(plan_xy(yard), 10.0, 12.0, 19.0)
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
    return Section("2. Dense graph: optimal vs executed (Fig. 7)", lines, head), {"fk": fk, "yard": yard}


def exp3(out: Path, s: Setup, reps: dict[str, Any], truth: Truth) -> tuple[Section, dict[int, FullKnowledgePlan]]:
    rows, fks = [], {}
    pairs = sparse_pairs(s.quick)
    fig, axes = plt.subplots(2, math.ceil(len(pairs) / 2), figsize=(4.2 * math.ceil(len(pairs) / 2), 8.4),
                             squeeze=False)
    methods = {"nearest": "nearest-vertex", "los": "line-of-sight", "geodesic": "floor-path"}
    colours = {"nearest": ("tab:red", "-"), "los": ("tab:orange", ":"), "geodesic": ("tab:green", "--")}
    ratios: dict[str, list[float]] = {m: [] for m in methods}
    failures: list[str] = []
    for i, (label, _, _) in enumerate(pairs):
        world = s.worlds[f"office_sparse{i}"]
        fk = fks[i] = truth.plan(world, "office")
        vis = WallVisibility.from_world(world)
        sees = ["yes" if vis.visible_from(p, np.array(list(world.graph.vertices.values()))).any() else "no"
                for p in (world.start.position_xy, world.goal.position_xy)]
        row: list[Any] = [label, " / ".join(sees), fk.plan.path_length_m]
        for method in methods:
            r = reps[f"exp3/{i}/{method}"]
            q = ratio(r["path_length_m"] if r and r["reached_goal"] else None, fk.plan.path_length_m)
            ratios[method].append(q)
            row += [outcome(r), q]
            if r is not None and not r["reached_goal"]:
                failures.append(f"{label} ({methods[method]}): {r['failure']} after blocking "
                                f"{', '.join('-'.join(e) for e in r['blocked_edges']) or 'nothing'}")
        rows.append(row)
        ax = axes[i // axes.shape[1], i % axes.shape[1]]
        r0 = reps[f"exp3/{i}/nearest"]
        draw_world(ax, world, r0["graph"] if r0 else None)
        draw_path(ax, plan_xy(fk), "tab:blue", "full knowledge")
        for method, name in methods.items():
            colour, ls = colours[method]
            draw_path(ax, run_xy(reps[f"exp3/{i}/{method}"]), colour, f"{name} linking", ls=ls)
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
    lines = [f"Paper: {PAPER['fig8']}. `office` north-east corner: no vertex inside the rooms, hall vertices "
             "5-10 m apart. Three linking rules for start and goal: the paper's nearest vertex, the k nearest "
             "vertices in line of sight (nearest vertex when none is in sight), and the k nearest by path over the "
             "floor plan (the default). Ratios are executed length / full-knowledge (weight 1) length.", ""]
    header = ["pair", "start / goal see a vertex", "full knowledge [m]"]
    for name in methods.values():
        header += [f"{name}: outcome", f"{name}: ratio"]
    lines += table(header, rows)
    lines += ["Median ratio over the runs that arrived: "
              + ", ".join(f"{name} {fmt(med[m], 3)} ({fails[m]} of {len(pairs)} failed)"
                          for m, name in methods.items()) + ".", ""]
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


def exp4(out: Path, s: Setup, reps: dict[str, Any], truth: Truth) -> tuple[Section, FullKnowledgePlan]:
    world = s.worlds["cluttered"]
    fk = truth.plan(world, "cluttered")
    robot = truth.robot
    rows = []
    for label, key in (("vertex", "exp4/vertex"), ("carrot", "exp4/carrot")):
        r = reps[key]
        if r is None:
            rows.append([label, "error"] + ["-"] * 10)
            continue
        u = pm.obstacle_use(world, r, robot.max_step_up_m, robot.step_over_height_m)
        rows.append([label, outcome(r), r["route_lengths_m"][0], r["path_length_m"],
                     ratio(r["path_length_m"], fk.plan.path_length_m), u.on_route, u.on_route_too_high,
                     f"{u.stepped_onto} ({u.steps_onto} steps)", f"{u.stepped_over} ({u.steps_over} steps)",
                     u.walked_around, u.footholds_inside_tall, u.swings_through_tall])
    fk_use = pm.obstacle_use(world, {"start_footholds": [fk.plan.start.left.as_list(), fk.plan.start.right.as_list()],
                                     "footholds": [f.as_list() for f in fk.plan.footholds],
                                     "routes": reps["exp4/vertex"]["routes"][:1] if reps["exp4/vertex"] else [["goal"]],
                                     "graph": reps["exp4/vertex"]["graph"] if reps["exp4/vertex"] else
                                     {"vertices": {}}, "goal_xy": list(world.goal.position_xy)},
                             robot.max_step_up_m, robot.step_over_height_m)
    rows.append(["full knowledge", fk.plan.status.value, "-", fk.plan.path_length_m, 1.0, fk_use.on_route,
                 fk_use.on_route_too_high, f"{fk_use.stepped_onto} ({fk_use.steps_onto} steps)",
                 f"{fk_use.stepped_over} ({fk_use.steps_over} steps)", fk_use.walked_around,
                 fk_use.footholds_inside_tall, fk_use.swings_through_tall])
    lines = [f"Paper: {PAPER['fig9']}. `cluttered`, corner to corner; {len(world.obstacles)} obstacles, none known "
             "to the route graph. An obstacle is on the graph route when its footprint lies within the body radius "
             "(0.25 m) of it; too high = taller than both the step-up and the step-over limits.", ""]
    lines += table(["run", "outcome", "graph route [m]", "walked [m]", "ratio to full knowledge",
                    "obstacles on graph route", "of which too high", "stepped onto", "stepped over", "walked around",
                    "footholds inside tall obstacles", "swings through tall obstacles"], rows)
    lines += ["![Fig. 9](fig9_cluttered.png)", ""]
    r = reps["exp4/vertex"]
    fig, ax = plt.subplots(figsize=(10, 7))
    draw_world(ax, world, r["graph"] if r else None)
    if r:
        pm_route = pm.route_polyline_xy(r, 0, tuple(pm.midpoints_xy(r)[0]))
        draw_path(ax, pm_route, "tab:green", "graph route", lw=2.5)
        draw_path(ax, run_xy(r), "tab:red", "executed (vertex)")
        onto = [f for f in r["footholds"] if f[2] > 0.02]
        if onto:
            xy = np.array([f[:2] for f in onto])
            ax.plot(xy[:, 0], xy[:, 1], "s", color="black", ms=3, label="footholds on obstacles", zorder=5)
    draw_path(ax, plan_xy(fk), "tab:blue", "full knowledge", ls=":")
    endpoints(ax, world)
    ax.legend(loc="upper left", fontsize=8)
    ax.set_title("cluttered: graph route through obstacles vs executed path (paper Fig. 9); low obstacles yellow, "
                 "tall brown", fontsize=9)
    save(fig, out / "fig9_cluttered.png")
    u0 = pm.obstacle_use(world, r, robot.max_step_up_m, robot.step_over_height_m) if r else None
    safe = (r is not None and r["reached_goal"] and u0 is not None and u0.footholds_inside_tall == 0
            and u0.swings_through_tall == 0)
    if not safe:
        verdict = "worse: see section 4"
    elif u0 is not None and u0.stepped_onto + u0.stepped_over == 0:
        verdict = "differs: walks around every obstacle, steps onto or over none"
        lines += ["**Differs from the paper:** the executed run (and here the carrot run too) walks around every "
                  "obstacle, low ones included; it never steps onto or over one, although the halls leave room "
                  "to go around and the full-knowledge plan does step onto one. The paper's run stepped onto "
                  "obstacles.", ""]
    else:
        verdict = "same behaviour"
    head = ["Fig. 9 cluttered", "steps around and onto obstacles",
            f"{outcome(r)}; stepped onto {u0.stepped_onto}, over {u0.stepped_over}, around {u0.walked_around} of "
            f"{u0.on_route} route obstacles" if u0 else "error", verdict]
    return Section("4. Obstacles on the route (Fig. 9)", lines, head), fk


def blocked_figure(out: Path, name: str, world: World, blind: dict[str, Any] | None,
                   known: dict[str, Any] | None, title: str) -> None:
    sx, sy = world.size_xy
    fig, ax = plt.subplots(figsize=(min(12, 1 + sx * 0.35), min(8, 1.5 + sy * 0.35)))
    draw_world(ax, world, blind["graph"] if blind else None)
    draw_path(ax, run_xy(known), "tab:blue", "knew the blockage")
    draw_path(ax, run_xy(blind), "tab:red", "executed (blockage unknown)")
    if blind:
        blocked_lines(ax, blind)
    endpoints(ax, world)
    ax.legend(loc="lower center", fontsize=8, ncol=3)
    ax.set_title(title, fontsize=9)
    save(fig, out / f"{name}.png")


def exp5(out: Path, s: Setup, reps: dict[str, Any]) -> Section:
    world = s.worlds["blocked_hallway"]
    blind, known = reps["blocked_hallway/blind"], reps["blocked_hallway/known"]
    blocked_figure(out, "fig10_blocked", world, blind, known,
                   "blocked_hallway: replanning after the blocked hall (paper Fig. 10); X = replan")
    extra = blind["path_length_m"] - known["path_length_m"] if blind and known else math.nan
    block_steps = [e["step"] for e in blind["escalations"] if e["kind"] == "block_edge"] if blind else []
    rows = [[label, outcome(r), r["steps"] if r else None, r["path_length_m"] if r else None,
             r["replans"] if r else None, ", ".join("-".join(e) for e in r["blocked_edges"]) if r else None,
             f"{planning_ms(r):.1f}" if r else None] for label, r in (("blockage unknown", blind),
                                                                        ("knew the blockage", known))]
    lines = [f"Paper: {PAPER['fig10']}. `blocked_hallway`: the short hall is closed by crates too tall to step over; "
             "the route tier does not know. The comparison run's world has a wall where the crates stand and lacks "
             "the graph edges through them.", ""]
    lines += table(["run", "outcome", "steps", "walked [m]", "replans", "blocked edges", "planning [ms/cycle]"],
                   rows)
    lines += [f"Blockage detected (edge blocked) at step {', '.join(map(str, block_steps)) or '-'}; extra distance "
              f"walked {fmt(extra)} m ({fmt(100 * ratio(extra, known['path_length_m'] if known else None), 0)} % "
              "more than the run that knew).", "", "![Fig. 10](fig10_blocked.png)", ""]
    ok = bool(blind and blind["reached_goal"] and blind["replans"] >= 1)
    head = ["Fig. 10 blocked hallway", "blockage detected, replanned, goal reached",
            f"{outcome(blind)}, {blind['replans'] if blind else '-'} replan(s), +{fmt(extra, 1)} m vs knowing",
            "same behaviour" if ok else "worse: see section 5"]
    return Section("5. Blocked hallway (Fig. 10)", lines, head)


def exp6(out: Path, s: Setup, reps: dict[str, Any]) -> Section:
    world = s.worlds["double_blocked"]
    blind, known = reps["double_blocked/blind"], reps["double_blocked/known"]
    blocked_figure(out, "fig11_double_blocked", world, blind, known,
                   "double_blocked: backtracking after two blocked halls (paper Fig. 11); X = replan")
    back = pm.backtracked_m(blind) if blind else []
    n_back = sum(1 for b in back if b > 1.0)
    extra = blind["path_length_m"] - known["path_length_m"] if blind and known else math.nan
    rows = [[label, outcome(r), r["steps"] if r else None, r["path_length_m"] if r else None,
             r["replans"] if r else None, ", ".join("-".join(e) for e in r["blocked_edges"]) if r else None]
            for label, r in (("blockages unknown", blind), ("knew the blockages", known))]
    lines = [f"Paper: {PAPER['fig11']}. `double_blocked`: the middle and north halls are closed by crates. A "
             "backtrack is a replan after which the robot walks back more than 1 m along the path it came (within "
             "1 m of it).", ""]
    lines += table(["run", "outcome", "steps", "walked [m]", "replans", "blocked edges"], rows)
    lines += [f"Backtracks: {n_back} (paper: 2); distance walked back per replan: "
              f"{', '.join(f'{b:.1f} m' for b in back) or '-'}; extra distance vs knowing both blockages "
              f"{fmt(extra)} m.", "", "![Fig. 11](fig11_double_blocked.png)", ""]
    ok = bool(blind and blind["reached_goal"] and n_back >= 2)
    if blind and not blind["reached_goal"]:
        lines += [f"**Worse than the paper:** the run ends `{blind['failure']}` after {blind['replans']} replans "
                  f"(blocked: {', '.join('-'.join(e) for e in blind['blocked_edges'])}).", ""]
    head = ["Fig. 11 double blocked", "backtracks twice, goal reached",
            f"{outcome(blind)}, {n_back} backtrack(s), {sum(back):.1f} m walked back",
            "same behaviour" if ok else "worse: see section 6"]
    return Section("6. Backtracking (Fig. 11)", lines, head)


def exp7(s: Setup, reps: dict[str, Any], fk2: FullKnowledgePlan, fk3: dict[int, FullKnowledgePlan],
         fk4: FullKnowledgePlan) -> Section:
    setups: list[tuple[str, str, str, FullKnowledgePlan]] = [("office dense", "exp2/vertex", "exp2/carrot", fk2)]
    for i, (label, _, _) in enumerate(sparse_pairs(s.quick)):
        setups.append((f"office sparse {label}", f"exp3/{i}/geodesic", f"exp3/{i}/carrot", fk3[i]))
    setups.append(("cluttered", "exp4/vertex", "exp4/carrot", fk4))
    rows = []
    agg: dict[str, dict[str, list[float]]] = {m: {"ratio": [], "ms": [], "fail": []} for m in ("vertex", "carrot")}
    for label, kv, kc, fk in setups:
        for method, key in (("vertex", kv), ("carrot", kc)):
            r = reps[key]
            q = ratio(r["path_length_m"] if r and r["reached_goal"] else None, fk.plan.path_length_m)
            rows.append([label, method, outcome(r), r["steps"] if r else None, q,
                         r["timing_ms"]["costtogo"]["median"] if r else None,
                         r["timing_ms"]["footstep"]["median"] if r else None,
                         r["timing_ms"]["footstep"]["p95"] if r else None])
            agg[method]["ratio"].append(q)
            agg[method]["ms"].append(planning_ms(r) if r else math.nan)
            agg[method]["fail"].append(0.0 if r and r["reached_goal"] else 1.0)
    summary = {m: (float(np.nanmedian(a["ratio"])) if not all(math.isnan(x) for x in a["ratio"]) else math.nan,
                   float(np.nanmedian(a["ms"])), int(sum(a["fail"]))) for m, a in agg.items()}
    lines = ["Section 3.2 of the paper offers both subgoal rules without comparing them. Same setups as sections "
             "2-4 (floor-path linking, the default); ratio = executed / full-knowledge (weight 1) length.", ""]
    lines += table(["setup", "subgoal", "outcome", "steps", "length ratio", "cost-to-go median [ms]",
                    "footstep median [ms]", "footstep p95 [ms]"], rows)
    lines += table(["subgoal", "median length ratio", "median planning [ms/cycle]", "failures"],
                   [[m, v[0], v[1], f"{v[2]} of {len(setups)}"] for m, v in summary.items()])
    better = min(summary, key=lambda m: (summary[m][2], math.inf if math.isnan(summary[m][0]) else summary[m][0]))
    head = ["Subgoals vertex vs carrot", "(no figure)",
            f"median ratio {fmt(summary['vertex'][0], 3)} vs {fmt(summary['carrot'][0], 3)}, failures "
            f"{summary['vertex'][2]} vs {summary['carrot'][2]}", f"{better} better here"]
    return Section("7. Subgoal methods: vertex vs carrot (section 3.2)", lines, head)


def exp8(out: Path, s: Setup, reps: dict[str, Any], truth: Truth) -> Section:
    rows, xs, cyc, first, fkt, wall = [], [], [], [], [], []
    for length in hall_lengths(s.quick):
        world = s.worlds[f"hall_{length:g}m"]
        fk = truth.plan(world, f"hall_{length:g}m")
        r, r0 = reps[f"exp8/{length:g}"], reps[f"exp8/{length:g}/first"]
        rows.append([f"{length:g}", outcome(r), r["steps"] if r else None, r["path_length_m"] if r else None,
                     r["timing_ms"]["costtogo"]["median"] if r else None,
                     r["timing_ms"]["footstep"]["median"] if r else None,
                     planning_ms(r) if r else None, planning_ms(r0) if r0 else None,
                     r["timing_ms"]["cycle"]["median"] if r else None,
                     r["wall_time_s"] if r else None, fk.plan.status.value, fk.plan.steps, fk.plan.expansions,
                     fk.total_s])
        xs.append(length)
        cyc.append(planning_ms(r) / 1e3 if r else math.nan)
        first.append(planning_ms(r0) / 1e3 if r0 else math.nan)
        wall.append(r["wall_time_s"] if r else math.nan)
        fkt.append(fk.total_s)
    lines = [f"Paper: {PAPER['scale']}. Generated straight halls ({wv.HALL_WIDTH_M:g} m wide, a door every "
             f"{wv.HALL_BAY_M:g} m, a low box and a pillar per bay). Executed runs plan each cycle on the sensed map "
             f"({BUDGET_EXPANSIONS} expansions at most); the full-knowledge planner (weight 1, cost-to-go "
             "heuristic on the ground-truth map, its time included) plans the whole traverse at once.", ""]
    lines += table(["traverse [m]", "executed", "steps", "walked [m]", "cost-to-go median [ms]",
                    "footstep median [ms]", "planning median [ms/cycle]",
                    f"first {SCALE_FIRST_STEPS} steps: planning median [ms/cycle]",
                    "cycle median [ms]", "run wall time [s]", "full knowledge", "steps", "expansions",
                    "full-knowledge time [s]"], rows)
    fig, ax = plt.subplots(figsize=(7, 4.5))
    ax.plot(xs, cyc, "o-", label="executed: planning per cycle (median)")
    ax.plot(xs, first, "o--", label=f"executed: planning per cycle, first {SCALE_FIRST_STEPS} steps")
    ax.plot(xs, wall, "s-", label="executed: whole run (wall clock)")
    ax.plot(xs, fkt, "^-", label="full knowledge: one plan")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xticks(xs, [f"{x:g}" for x in xs])
    ax.set_xlabel("traverse length [m]")
    ax.set_ylabel("time [s]")
    ax.legend(fontsize=8)
    ax.grid(True, which="both", alpha=0.3)
    ax.set_title("Scale: step-cycle planning vs planning the whole traverse", fontsize=10)
    save(fig, out / "fig_scale.png", dpi=100)
    growth = cyc[-1] / cyc[0] if len(cyc) > 1 and cyc[0] else math.nan
    growth_first = first[-1] / first[0] if len(first) > 1 and first[0] else math.nan
    fk_growth = fkt[-1] / fkt[0] if len(fkt) > 1 and fkt[0] else math.nan
    lines += [f"From {xs[0]:g} m to {xs[-1]:g} m the per-cycle planning time changes {fmt(growth)}x over the whole "
              f"runs and {fmt(growth_first)}x over the first {SCALE_FIRST_STEPS} steps (the same terrain in every "
              f"hall, so only the map size differs); the full-knowledge planning time changes {fmt(fk_growth)}x. "
              "Whole-run timings also differ by what else loaded the shared cores while each run went.", "",
              "![scale](fig_scale.png)", ""]
    fk_long = fkt[-1]
    if growth_first > 1.5:
        note = f"worse: per-cycle planning grows {fmt(growth_first, 1)}x with the map on the same terrain"
    elif fk_growth > 4.0 * max(growth, 1.0):
        note = "same trend" + ("" if fk_long >= 60 else " (but our full plans take seconds, not minutes)")
    else:
        note = "differs: the full plan does not grow much faster than per-cycle planning"
    if growth_first > 1.5 or fk_long < 60:
        lines += [f"**Worse than or different from the paper:** {note}." if growth_first > 1.5 else
                  f"**Differs from the paper:** the full-knowledge plan of the {xs[-1]:g} m hall takes "
                  f"{fk_long:.1f} s, not minutes (these halls are easy for the cost-to-go heuristic, and the "
                  "machine is faster).", ""]
    head = ["Scale (section 5)", "step-cycle times at any distance; full plans take minutes",
            f"{fmt(cyc[0] * 1e3, 1)} -> {fmt(cyc[-1] * 1e3, 1)} ms/cycle ({fmt(first[0] * 1e3, 1)} -> "
            f"{fmt(first[-1] * 1e3, 1)} on the same first steps); full plan {fkt[0]:.2f} -> {fk_long:.2f} s", note]
    return Section("8. Scale", lines, head)


def exp9(out: Path, s: Setup, reps: dict[str, Any], fks: dict[str, FullKnowledgePlan]) -> Section:
    rows = []
    series: dict[tuple[str, str], list[tuple[float, dict[str, Any] | None]]] = {}
    variants = sensor_variants(s.quick)
    for world in ("office_dense", "cluttered"):
        fk = fks[world]
        for label, key, base, values in variants:
            pts = [(base, reps[f"exp9/{world}/base"])] + [(v, reps[f"exp9/{world}/{key}={v:g}"]) for v in values]
            series[(world, label)] = pts
            for v, r in pts:
                q = ratio(r["path_length_m"] if r and r["reached_goal"] else None, fk.plan.path_length_m)
                rows.append([world, label, f"{v:g}" + (" (default)" if v == base else ""), outcome(r), q,
                             r["replans"] if r else None, planning_ms(r) if r else None,
                             r["timing_ms"]["sense"]["median"] if r else None])
    lines = ["Raycast sensing (no figure in the paper): one sensor setting changed at a time from the defaults "
             "(4 m range, 1 degree between rays, exact ranges); setups of sections 2 and 4.", ""]
    lines += table(["world", "setting", "value", "outcome", "length ratio", "replans", "planning [ms/cycle]",
                    "sensing [ms/cycle]"], rows)
    metrics = [("success", lambda r: 1.0 if r and r["reached_goal"] else 0.0),
               ("length ratio", None),
               ("replans", lambda r: float(r["replans"]) if r else math.nan),
               ("planning [ms/cycle]", lambda r: planning_ms(r) if r else math.nan)]
    fig, axes = plt.subplots(len(metrics), len(variants), figsize=(3.6 * len(variants), 2.3 * len(metrics)),
                             squeeze=False, sharex="col")
    for j, (label, _, _, _) in enumerate(variants):
        for world, marker in (("office_dense", "o-"), ("cluttered", "s-")):
            pts = sorted(series[(world, label)], key=lambda p: p[0])
            xv = [p[0] for p in pts]
            for i, (mname, f) in enumerate(metrics):
                if f is None:
                    yv = [ratio(r["path_length_m"] if r and r["reached_goal"] else None,
                                fks[world].plan.path_length_m) for _, r in pts]
                else:
                    yv = [f(r) for _, r in pts]
                axes[i, j].plot(xv, yv, marker, label=world)
                axes[i, j].set_ylabel(mname, fontsize=8)
        axes[-1, j].set_xlabel(label)
    axes[0, 0].legend(fontsize=7)
    fig.suptitle("Sensing: one setting varied at a time", fontsize=10)
    save(fig, out / "fig_sensing.png", dpi=85)
    fails = [r for r in rows if r[3] != "reached"]
    lines += [f"{len(fails)} of {len(rows)} runs did not reach the goal" + (
        ": " + "; ".join(f"{r[0]} {r[1]} = {r[2]} ({r[3]})" for r in fails) if fails else "") + ".", "",
        "![sensing](fig_sensing.png)", ""]
    head = ["Sensing (range, resolution, noise)", "(no figure)", f"{len(rows) - len(fails)} of {len(rows)} runs "
            "reached the goal", "robust" if not fails else "worse where settings degrade: see section 9"]
    return Section("9. Sensing", lines, head)


# -- the write-up ----------------------------------------------------------------------------------------------
def write_readme(out: Path, sections: list[Section], meta: dict[str, Any]) -> Path:
    lines = ["# Reproducing the paper's results", "",
             "Generated by `scripts/reproduce_paper.py`" + (" --quick" if meta["quick"] else "") + "; do not edit "
             "by hand. Every number below comes from a run that script made.", "",
             "## Machine and settings", "",
             f"- machine: `{meta['platform']}`, {meta['cpus']} CPUs, shared with other jobs while this ran (load "
             f"average {meta['load_start']:.1f} at the start, {meta['load_end']:.1f} at the end): timings are noisy, "
             "medians quoted",
             f"- date (UTC): {meta['date']}; Python {meta['python']}",
             f"- seed: {SEED} for every run; footstep planning deterministic: `footsteps.budget_expansions = "
             f"{BUDGET_EXPANSIONS}` per cycle (paths do not depend on the machine; times do)",
             f"- executed runs: {meta['runs']} through the sweep engine on {meta['jobs']} local worker(s), "
             f"{meta['sweep_s']:.0f} s; whole script {meta['total_s']:.0f} s",
             "- full-knowledge plans: ground-truth height map (0.02 m), the footstep A* with the cost-to-go "
             "heuristic on the whole map, weight 1 (near-optimal) unless stated", "",
             "## Headline", ""]
    lines += table(["experiment", "paper", "ours", "verdict"], [s.headline for s in sections if s.headline])
    for s in sections:
        lines += [f"## {s.title}", "", *s.lines]
    path = out / "README.md"
    write_text_atomic(path, "\n".join(lines).rstrip() + "\n")
    return path


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default=None, help="output folder (default: results, or results/quick with --quick)")
    ap.add_argument("--quick", action="store_true", help="a small version: few steps, fewer runs")
    ap.add_argument("--jobs", type=int, default=2, help="local worker processes for the executed runs")
    ap.add_argument("--work", default=None, help="worlds and sweep records (default: runs/paper[-quick])")
    args = ap.parse_args()
    logging.basicConfig(level=logging.WARNING, format="%(levelname)s %(name)s: %(message)s")
    t0 = time.perf_counter()
    load_start = os.getloadavg()[0]
    out = Path(args.out or ("results/quick" if args.quick else "results"))
    work = Path(args.work or ("runs/paper-quick" if args.quick else "runs/paper"))
    out.mkdir(parents=True, exist_ok=True)
    if args.jobs < 1:
        ap.error("--jobs must be at least 1")
    setup = build_setup(args.quick, work)
    print("experiment 1 (Fig. 6) on trap ...", flush=True)
    s1 = exp1(out, args.quick)
    print(f"{len({r.run_id for r in setup.runs.values()})} executed runs on {args.jobs} worker(s) ...", flush=True)
    reps, sweep_s = run_executed(setup, args.jobs)
    print("full-knowledge plans and write-up ...", flush=True)
    truth = Truth(args.quick)
    s2, fk2 = exp2(out, setup, reps, truth)
    s3, fk3 = exp3(out, setup, reps, truth)
    s4, fk4 = exp4(out, setup, reps, truth)
    s5 = exp5(out, setup, reps)
    s6 = exp6(out, setup, reps)
    s7 = exp7(setup, reps, fk2["fk"], fk3, fk4)
    s8 = exp8(out, setup, reps, truth)
    s9 = exp9(out, setup, reps, {"office_dense": fk2["fk"], "cluttered": fk4})
    meta = {"quick": args.quick, "platform": platform.platform(), "cpus": os.cpu_count(),
            "date": datetime.datetime.now(datetime.UTC).strftime("%Y-%m-%d %H:%M"), "python": platform.python_version(),
            "runs": len({r.run_id for r in setup.runs.values()}), "jobs": args.jobs, "sweep_s": sweep_s,
            "total_s": time.perf_counter() - t0, "load_start": load_start, "load_end": os.getloadavg()[0]}
    path = write_readme(out, [s1, s2, s3, s4, s5, s6, s7, s8, s9], meta)
    print(f"wrote {path} and its figures in {meta['total_s']:.0f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
