"""Paper Fig. 9: ``cluttered`` corner to corner, stepping onto and over obstacles the graph route runs into."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from bipedsim.experiments import path_metrics as pm  # noqa: E402
from bipedsim.experiments.paper.drawing import draw_path, draw_world, endpoints, plan_xy, run_xy, save  # noqa: E402
from bipedsim.experiments.paper.runs import PaperRuns, Report, Reports  # noqa: E402
from bipedsim.experiments.paper.tables import Section, outcome, ratio, table  # noqa: E402
from bipedsim.experiments.paper.truth import FullKnowledge  # noqa: E402
from bipedsim.planning.full_knowledge import FullKnowledgePlan  # noqa: E402

PAPER_CLAIM = "the high-level path ignores the obstacles; the robot steps around and onto them"
#: The bundled world of the experiment (also used by the subgoal and sensing experiments).
WORLD = "cluttered"
#: Run keys: vertex subgoals (the default) and carrot subgoals.
VERTEX_RUN = "fig9/vertex"
CARROT_RUN = "fig9/carrot"
#: Footholds higher than this are on an obstacle [m].
ON_OBSTACLE_Z_M = 0.02


def add_runs(runs: PaperRuns) -> None:
    """The bundled world and its two runs."""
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
    """Section 4 of the write-up and ``fig9_cluttered.png``; returns the full-knowledge plan too."""
    world = runs.worlds[WORLD]
    fk = truth.plan(world, WORLD)
    robot = truth.robot
    rows: list[list[Any]] = []
    for label, key in (("vertex", VERTEX_RUN), ("carrot", CARROT_RUN)):
        rk = reps[key]
        if rk is None:
            rows.append([label, "error"] + ["-"] * 10)
            continue
        u = pm.obstacle_use(world, rk, robot.max_step_up_m, robot.step_over_height_m)
        rows.append([label, outcome(rk), rk["route_lengths_m"][0], rk["path_length_m"],
                     ratio(rk["path_length_m"], fk.plan.path_length_m), u.on_route, u.on_route_too_high,
                     f"{u.stepped_onto} ({u.steps_onto} steps)", f"{u.stepped_over} ({u.steps_over} steps)",
                     u.walked_around, u.footholds_inside_tall, u.swings_through_tall])
    r = reps[VERTEX_RUN]
    fk_use = _plan_use(fk, world, r, robot)
    rows.append(["full knowledge", fk.plan.status.value, "-", fk.plan.path_length_m, 1.0, fk_use.on_route,
                 fk_use.on_route_too_high, f"{fk_use.stepped_onto} ({fk_use.steps_onto} steps)",
                 f"{fk_use.stepped_over} ({fk_use.steps_over} steps)", fk_use.walked_around,
                 fk_use.footholds_inside_tall, fk_use.swings_through_tall])
    lines = [f"Paper: {PAPER_CLAIM}. `cluttered`, corner to corner; {len(world.obstacles)} obstacles, none known "
             "to the route graph. An obstacle is on the graph route when its footprint lies within the body radius "
             "(0.25 m) of it; too high = taller than both the step-up and the step-over limits.", ""]
    lines += table(["run", "outcome", "graph route [m]", "walked [m]", "ratio to full knowledge",
                    "obstacles on graph route", "of which too high", "stepped onto", "stepped over", "walked around",
                    "footholds inside tall obstacles", "swings through tall obstacles"], rows)
    lines += ["![Fig. 9](fig9_cluttered.png)", ""]
    fig, ax = plt.subplots(figsize=(10, 7))
    draw_world(ax, world, r["graph"] if r else None)
    if r:
        route_xy = pm.route_polyline_xy(r, 0, tuple(pm.midpoints_xy(r)[0]))
        draw_path(ax, route_xy, "tab:green", "graph route", lw=2.5)
        draw_path(ax, run_xy(r), "tab:red", "executed (vertex)")
        onto = [f for f in r["footholds"] if f[2] > ON_OBSTACLE_Z_M]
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
    verdict = fig9_verdict(u0 if safe else None, fk_use)
    if verdict.startswith("differs"):
        lines += [f"**Differs from the paper:** {verdict.removeprefix('differs: ')}. The paper's robot steps onto "
                  "and over the obstacles on its way.", ""]
    head = ["Fig. 9 cluttered", "steps around and onto obstacles",
            f"{outcome(r)}; {u0.steps_onto} footholds on {u0.stepped_onto} obstacles, {u0.stepped_over} obstacles "
            f"stepped over, {u0.walked_around} of {u0.on_route} route obstacles walked around" if u0 else "error",
            verdict]
    return Section("4. Obstacles on the route (Fig. 9)", lines, head), fk
