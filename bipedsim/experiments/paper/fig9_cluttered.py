"""Paper Fig. 9: ``cluttered`` corner to corner, stepping onto and over obstacles the graph route runs into."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from bipedsim.execution.report import RunReport, foothold_of  # noqa: E402
from bipedsim.experiments import path_metrics as pm  # noqa: E402
from bipedsim.experiments import world_variants as wv  # noqa: E402
from bipedsim.experiments.paper.drawing import draw_path, draw_world, endpoints, plan_xy, run_xy, save  # noqa: E402
from bipedsim.experiments.paper.runs import PaperRuns, Report, Reports  # noqa: E402
from bipedsim.experiments.paper.tables import (  # noqa: E402
    Section,
    length_if_reached,
    outcomes,
    per_seed,
    ratios,
    reached,
    spread_text,
    table,
    xy_text,
)
from bipedsim.experiments.paper.truth import FullKnowledge, optimum_m, optimum_text, yardstick_label, yardstick_record  # noqa: E402
from bipedsim.planning.full_knowledge import FullKnowledgePlan  # noqa: E402
from bipedsim.render.figures import legend_below  # noqa: E402

PAPER_CLAIM = "the high-level path ignores the obstacles; the robot steps around and onto them"
#: The bundled world of the experiment (also used by the subgoal and sensing experiments).
WORLD = "cluttered"
#: Run keys: vertex subgoals (the default) and carrot subgoals.
VERTEX_RUN = "fig9/vertex"
CARROT_RUN = "fig9/carrot"
#: The quick version's setup: ``cluttered`` cropped to a short walk along its south hall over a low box, whose
#: optimal plan is quick to find: crop (lower and upper corner), start and goal [m] in the ``cluttered`` coordinates.
QUICK_SETUP = ((2.0, 0.0), (7.2, 3.0), (3.0, 1.5), (6.3, 1.2))


def add_runs(runs: PaperRuns) -> None:
    """The bundled world (cropped in the quick version) and its two runs."""
    if runs.quick:
        lo, hi, a, b = QUICK_SETUP
        world = runs.world(WORLD, wv.cropped(wv.world_document(WORLD), WORLD, lo, hi, a, b), short=True)
    else:
        world = runs.bundled(WORLD)
    runs.run(VERTEX_RUN, world)
    runs.run(CARROT_RUN, world, {"subgoal.method": "carrot"})


def _plan_use(fk: FullKnowledgePlan, world: Any, run: Report | None, robot: Any) -> pm.ObstacleUse:
    """Obstacle use of the full-knowledge plan, measured against the first route of ``run`` (if any)."""
    start = fk.plan.start
    assert start is not None, "a footstep plan records the stance it was planned from"
    route = (pm.route_polyline_xy(run, 0, start.midpoint_xy) if run
             else np.array([start.midpoint_xy, world.goal.position_xy]))
    return pm.walk_obstacle_use(world, (start.left, start.right), fk.plan.footholds, route,
                                robot.max_step_up_m, robot.step_over_height_m)


def fig9_verdict(run: pm.ObstacleUse | None, plan: pm.ObstacleUse) -> str:
    """The verdict of the Fig. 9 row from the counts: the paper's robot steps onto and over obstacles.

    Args:
        run: the executed (vertex) run's obstacle use; None when it failed or was unsafe (footholds in or swings
            through tall obstacles).
        plan: the full-knowledge plan's obstacle use.
    """
    if run is None:
        return "worse: see section 4"
    missing = [what for what, n in (("steps onto", run.steps_onto), ("steps over", run.stepped_over)) if n == 0]
    if not missing:
        if plan.steps_onto and plan.stepped_over:
            return "same behaviour"
        return "same behaviour (the full-knowledge plan does not both step onto and over obstacles)"
    return f"differs: the executed run never {' or '.join(missing)} an obstacle"


def section(out: Path, runs: PaperRuns, reps: Reports, truth: FullKnowledge) -> tuple[Section, FullKnowledgePlan]:
    """Section 4 of the write-up and ``fig9_cluttered.png``; returns the yardstick (the optimal plan) too."""
    world = runs.worlds[WORLD]
    fk = truth.yardstick(world, runs.geometries[WORLD])
    robot = truth.robot
    rows: list[list[Any]] = []
    uses: dict[str, list[pm.ObstacleUse | None]] = {}
    data: dict[str, Any] = {"yardstick": yardstick_record(fk)}
    for label, key in (("vertex", VERTEX_RUN), ("carrot", CARROT_RUN)):
        rs = reps[key]
        us = uses[label] = [None if r is None else pm.obstacle_use(world, r, robot.max_step_up_m,
                                                                   robot.step_over_height_m) for r in rs]

        def col(f: Any, us: list[pm.ObstacleUse | None] = us) -> str:
            return spread_text([None if u is None else float(f(u)) for u in us], 0)

        q = ratios(rs, optimum_m(fk))
        data[label] = {"ratio": q, "stepped_onto": [None if u is None else u.stepped_onto for u in us],
                       "footholds_on_obstacles": [None if u is None else u.steps_onto for u in us],
                       "stepped_over": [None if u is None else u.stepped_over for u in us]}
        rows.append([label, outcomes(rs), spread_text(per_seed(rs, lambda r: float(r["route_lengths_m"][0]))),
                     spread_text(per_seed(rs, length_if_reached)), spread_text(q, 3),
                     col(lambda u: u.on_route), col(lambda u: u.on_route_too_high), col(lambda u: u.stepped_onto),
                     col(lambda u: u.stepped_over), col(lambda u: u.walked_around),
                     col(lambda u: u.footholds_inside_tall), col(lambda u: u.swings_through_tall)])
    r = next((x for x in reps[VERTEX_RUN] if x is not None), None)
    fk_use = _plan_use(fk, world, r, robot)
    rows.append(["optimal (yardstick)", fk.plan.status.value, "-", optimum_text(fk),
                 "1.000" if optimum_m(fk) is not None else "-",
                 fk_use.on_route, fk_use.on_route_too_high, f"{fk_use.stepped_onto} ({fk_use.steps_onto} steps)",
                 f"{fk_use.stepped_over} ({fk_use.steps_over} steps)", fk_use.walked_around,
                 fk_use.footholds_inside_tall, fk_use.swings_through_tall])
    where = f"cropped at {xy_text(QUICK_SETUP[0])}, a short walk" if runs.quick else "corner to corner"
    lines = [f"Paper: {PAPER_CLAIM}. `cluttered`, {where}, {len(runs.seeds)} seeds; {len(world.obstacles)} "
             "obstacles, none known to the route graph. An obstacle is on the graph route when its footprint lies "
             "within the body radius (0.25 m) of it; too high = taller than both the step-up and the step-over "
             f"limits. The optimal plan: {fk.plan.status.value}, {fk.plan.expansions} expansions, "
             f"{fk.total_s:.1f} s.", ""]
    lines += table(["run", "outcome", "graph route [m]", "walked [m]", "ratio to optimal",
                    "obstacles on graph route", "of which too high", "stepped onto", "stepped over", "walked around",
                    "footholds inside tall obstacles", "swings through tall obstacles"], rows)
    lines += ["![Fig. 9](fig9_cluttered.png)", ""]
    draw_figure(out / "fig9_cluttered.png", world, r, fk, robot)
    done = [u for u in uses["vertex"] if u is not None]
    n_runs = len(reps[VERTEX_RUN])
    n_reached = reached(reps[VERTEX_RUN])
    n_safe = sum(1 for u in done if u.footholds_inside_tall == 0 and u.swings_through_tall == 0)
    n_onto = sum(1 for u in done if u.stepped_onto + u.stepped_over > 0)
    if n_reached < n_runs or n_safe < len(done):
        verdict = f"worse: {n_runs - n_reached} of {n_runs} runs failed, {len(done) - n_safe} unsafe"
    else:
        per_run = [fig9_verdict(u, fk_use) for u in done]  # from the counts onto and over, run by run
        n_same = sum(v.startswith("same behaviour") for v in per_run)
        if n_same * 2 > n_runs:
            verdict = f"same behaviour: {n_same} of {n_runs} runs step onto and over obstacles"
        else:
            reasons = sorted({v.removeprefix("differs: ") for v in per_run if not v.startswith("same behaviour")})
            verdict = f"differs: {n_runs - n_same} of {n_runs} runs ({'; '.join(reasons)})"
    lines += [f"Vertex runs: {n_reached} of {n_runs} reached the goal, {n_onto} stepped onto or over at least one "
              f"obstacle, {n_safe} never put a foot in or swung through a tall obstacle; the optimal plan steps onto "
              f"{fk_use.stepped_onto} and over {fk_use.stepped_over}.", ""]
    data.update(reached=n_reached, runs=n_runs, onto_or_over=n_onto, safe=n_safe)
    data["yardstick_use"] = {"footholds_on_obstacles": fk_use.steps_onto, "stepped_onto": fk_use.stepped_onto,
                             "stepped_over": fk_use.stepped_over}
    vertex = data["vertex"]
    head = ["Fig. 9 cluttered", "steps around and onto obstacles",
            f"{outcomes(reps[VERTEX_RUN])}; footholds on obstacles {spread_text(vertex['footholds_on_obstacles'], 0)}, "
            f"obstacles stepped over {spread_text(vertex['stepped_over'], 0)} (optimal plan: {fk_use.steps_onto} "
            f"footholds on obstacles, {fk_use.stepped_over} stepped over); ratio {spread_text(vertex['ratio'], 3)}",
            verdict]
    return Section("4. Obstacles on the route (Fig. 9)", lines, head, [], data), fk


def _draw_contacts(ax: Any, world: Any, start: Any, footholds: Any, robot: Any, who: str, marker: dict[str, Any],
                   outline: dict[str, Any]) -> None:
    """Mark a walk's footholds on top of obstacles (``marker``: ``plot`` keywords) and outline the obstacles it
    stepped over (``outline``: ``plot`` keywords); the legend labels carry the counts."""
    c = pm.walk_contacts(world, start, footholds, robot.max_step_up_m, robot.step_over_height_m)
    rows = [foothold_of(footholds[k]) for k in c.on_top]
    if rows:
        ax.plot([f.x_m for f in rows], [f.y_m for f in rows], zorder=5,
                label=f"footholds on obstacles, {who} ({len(rows)})", **marker)
    over = [o for o, n in zip(world.obstacles, c.over_steps, strict=True) if n]
    for i, o in enumerate(over):
        xy = np.array(pm.obstacle_footprint(o).exterior.coords)
        ax.plot(xy[:, 0], xy[:, 1], zorder=4, label=f"obstacles stepped over, {who} ({len(over)})" if i == 0 else None,
                **outline)


def draw_figure(path: Path, world: Any, r: Report | None, fk: FullKnowledgePlan, robot: Any) -> None:
    """``fig9_cluttered.png``: the world, the first vertex run ``r`` (graph route, path, its footholds on obstacles and
    the obstacles it stepped over) and the optimal plan ``fk`` (path, its footholds on obstacles)."""
    fig, ax = plt.subplots(figsize=(10, 7.6), layout="constrained")
    draw_world(ax, world, r["graph"] if r else None)
    if r:
        route_xy = pm.route_polyline_xy(r, 0, tuple(pm.midpoints_xy(r)[0]))
        draw_path(ax, route_xy, "tab:green", "graph route", lw=2.5)
        draw_path(ax, run_xy(r), "tab:red", "executed (vertex, first seed)")
        rr = RunReport.coerce(r)
        _draw_contacts(ax, world, rr.start_foothold_records(), rr.foothold_records(), robot, "executed",
                       dict(marker="s", color="black", ms=3.5, ls="none"), dict(color="tab:purple", lw=2.5))
    draw_path(ax, plan_xy(fk), "tab:blue", yardstick_label(fk), ls=":")
    start = fk.plan.start
    assert start is not None
    _draw_contacts(ax, world, (start.left, start.right), fk.plan.footholds, robot, "optimal plan",
                   dict(marker="s", mfc="none", mec="tab:blue", ms=5, ls="none"),
                   dict(color="tab:blue", lw=1.0, ls="--"))
    endpoints(ax, world)
    legend_below(fig, ax.get_legend_handles_labels()[0], ncol=3)
    ax.set_title("cluttered: graph route through obstacles vs executed path (paper Fig. 9); low obstacles yellow, "
                 "tall brown; footholds on obstacles marked", fontsize=9)
    save(fig, path)
