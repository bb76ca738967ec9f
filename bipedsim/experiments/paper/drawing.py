"""Figure pieces shared by the experiments: the floor plan with obstacles and route graph, paths, replans.

Walls, start and goal are drawn by the package's floor-plan figure code (:mod:`bipedsim.render.graph_figure`),
figures are written by :func:`bipedsim.render.figures.save_png`.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")
import numpy as np  # noqa: E402
from matplotlib.patches import Polygon as PolygonPatch  # noqa: E402

from bipedsim.experiments import path_metrics as pm  # noqa: E402
from bipedsim.experiments.paper.runs import Report  # noqa: E402
from bipedsim.planning.full_knowledge import FullKnowledgePlan  # noqa: E402
from bipedsim.render.figures import save_png  # noqa: E402
from bipedsim.render.graph_figure import draw_start_goal, draw_wall_footprints  # noqa: E402
from bipedsim.world import World  # noqa: E402

WALL_COLOR = "#444444"
#: Obstacles taller than this are drawn brown, lower ones yellow [m].
TALL_OBSTACLE_M = 0.15
LOW_OBSTACLE_COLOR = "#e3c16f"
TALL_OBSTACLE_COLOR = "#8c564b"


def draw_world(ax: Any, world: World, graph: dict[str, Any] | None = None, obstacles: bool = True) -> None:
    """Walls, obstacles (low yellow, tall brown) and a report's route graph (``{"vertices", "edges"}``)."""
    draw_wall_footprints(ax, world, WALL_COLOR)
    if obstacles:
        for o in world.obstacles:
            tall = o.top_z_m > TALL_OBSTACLE_M
            ax.add_patch(PolygonPatch(list(pm.obstacle_footprint(o).exterior.coords), closed=True,
                                      color=TALL_OBSTACLE_COLOR if tall else LOW_OBSTACLE_COLOR, alpha=0.9, lw=0))
    if graph is not None:
        for u, v in graph["edges"]:
            (x0, y0), (x1, y1) = graph["vertices"][u], graph["vertices"][v]
            ax.plot([x0, x1], [y0, y1], "-", color="#9ecae1", lw=1.0, zorder=1)
        xy = np.array(list(graph["vertices"].values())).reshape(-1, 2)
        ax.plot(xy[:, 0], xy[:, 1], "o", color="#3182bd", ms=3, zorder=2)
    ax.set_aspect("equal")


def draw_path(ax: Any, xy: np.ndarray, color: str, label: str, ls: str = "-", lw: float = 1.6) -> None:
    """A path polyline, (n, 2) [m]; nothing for an empty one."""
    pts = np.asarray(xy).reshape(-1, 2)
    if len(pts):
        ax.plot(pts[:, 0], pts[:, 1], ls, color=color, lw=lw, label=label, zorder=4)


def plan_xy(fk: FullKnowledgePlan | None) -> np.ndarray:
    """Feet midpoints of a full-knowledge plan, (n, 2) float64 [m]; empty without a plan."""
    return fk.plan.midpoints_xy() if fk is not None else np.zeros((0, 2))


def run_xy(rep: Report | None) -> np.ndarray:
    """Feet midpoints of an executed run, (n, 2) float64 [m]; empty without a report."""
    return pm.midpoints_xy(rep) if rep is not None else np.zeros((0, 2))


def endpoints(ax: Any, world: World) -> None:
    """The world's start and goal markers, above the paths and out of the legend."""
    draw_start_goal(ax, world, zorder=6, labelled=False)


def save(fig: Any, path: Path, dpi: int = 90) -> None:
    """Write ``fig`` as a PNG at ``dpi`` and close it."""
    save_png(fig, path, dpi)


def blocked_lines(ax: Any, rep: Report) -> None:
    """Where the run replanned (red crosses on its path) and the graph edges it blocked (dashed red)."""
    mids = pm.midpoints_xy(rep)
    for step in pm.replan_steps(rep):
        ax.plot(*mids[min(step, len(mids) - 1)], "X", color="red", ms=10, mec="black", zorder=7)
    for k, e in enumerate(rep["blocked_edges"]):
        pts = [rep["graph"]["vertices"].get(v) for v in e]
        if all(p is not None for p in pts):
            ax.plot([pts[0][0], pts[1][0]], [pts[0][1], pts[1][1]], "--", color="red", lw=2.5,
                    label="blocked edge" if k == 0 else None, zorder=3)
