"""The run's top-down picture: floor plan, sensed map, route graph, routes, blocked edges, footholds."""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Polygon  # noqa: E402

from bipedsim.atomic import atomic_path  # noqa: E402
from bipedsim.execution.report import RunReport  # noqa: E402
from bipedsim.planning.footsteps import Foothold  # noqa: E402
from bipedsim.render.figures import heightmap_rgb  # noqa: E402
from bipedsim.sensing.heightmap import HeightMap  # noqa: E402
from bipedsim.world import World  # noqa: E402

LEFT_COLOR = "#1f5fd6"
RIGHT_COLOR = "#d62728"


def foot_polygon(x: float, y: float, yaw: float, length_m: float, width_m: float) -> list[tuple[float, float]]:
    c, s = math.cos(yaw), math.sin(yaw)
    pts = [(-length_m / 2, -width_m / 2), (length_m / 2, -width_m / 2), (length_m / 2, width_m / 2),
           (-length_m / 2, width_m / 2)]
    return [(x + c * u - s * v, y + s * u + c * v) for u, v in pts]


def draw_footholds(ax: Any, footholds: Sequence[Foothold], length_m: float, width_m: float, alpha: float = 0.8,
                   outline: bool = False) -> None:
    """Foot rectangles, left and right in two colours."""
    for f in footholds:
        color = LEFT_COLOR if f.side == "left" else RIGHT_COLOR
        ax.add_patch(Polygon(foot_polygon(f.x_m, f.y_m, f.yaw_rad, length_m, width_m), closed=True,
                             facecolor="none" if outline else color, edgecolor=color, alpha=alpha, lw=0.6))


def draw_walls(ax: Any, world: World) -> None:
    for w in world.walls:
        ax.plot([w.start_xy[0], w.end_xy[0]], [w.start_xy[1], w.end_xy[1]], color="#333333", lw=1.2,
                solid_capstyle="butt")


def draw_route(ax: Any, xy: np.ndarray, color: str, label: str, lw: float = 2.0, ls: str = "-") -> None:
    """A route's polyline, ``xy`` (k, 2) [m]."""
    ax.plot(xy[:, 0], xy[:, 1], color=color, lw=lw, ls=ls, label=label, alpha=0.9)


def save_topdown_png(report: RunReport | Mapping[str, Any], world: World, heightmap: HeightMap | None, path: str | Path,
                     foot_length_m: float, foot_width_m: float) -> None:
    """Write the run's top-down figure from its report or the report's dict (and the sensed map, if given)."""
    report = RunReport.coerce(report)
    sx, sy = world.size_xy
    fig, ax = plt.subplots(figsize=(min(18.0, 3 + sx * 0.35), min(14.0, 2 + sy * 0.35)), dpi=110)
    if heightmap is not None:
        x0, y0 = heightmap.origin_xy
        hx, hy = heightmap.size_xy
        ax.imshow(heightmap_rgb(heightmap), origin="lower", extent=(x0, x0 + hx, y0, y0 + hy),
                  interpolation="nearest", alpha=0.85)
    draw_walls(ax, world)
    graph = report.route_graph()
    vertices = graph.vertices_xy
    for u, v in graph.edges:
        ax.plot([vertices[u][0], vertices[v][0]], [vertices[u][1], vertices[v][1]], color="#888888", lw=0.8,
                ls=":")
    if vertices:
        ax.plot([p[0] for p in vertices.values()], [p[1] for p in vertices.values()], "o", color="#555555", ms=3)
    start_xy = report.start_xy
    routes = report.route_records()
    if routes:
        draw_route(ax, routes[0].waypoints_xy, "#2ca02c", "initial route", 2.5, "--")
        if len(routes) > 1:
            draw_route(ax, routes[-1].waypoints_xy, "#17becf", "final route", 2.0)
    for u, v in report.blocked_edge_pairs():
        if u in vertices and v in vertices:
            ax.plot([vertices[u][0], vertices[v][0]], [vertices[u][1], vertices[v][1]], color="red", lw=3.5,
                    label="blocked edge")
    draw_footholds(ax, report.foothold_records(), foot_length_m, foot_width_m)
    ax.plot([start_xy[0]], [start_xy[1]], "s", color="black", ms=7, label="start")
    goal_xy = report.goal_position_xy
    if goal_xy is not None:
        ax.plot([goal_xy[0]], [goal_xy[1]], "*", color="gold", mec="black", ms=14, label="goal")
    handles, labels = ax.get_legend_handles_labels()
    uniq = dict(zip(labels, handles, strict=True))
    ax.legend(uniq.values(), uniq.keys(), loc="upper right", fontsize=8, framealpha=0.85)
    outcome = "reached the goal" if report.reached_goal else f"failed: {report.failure}"
    ax.set_title(f"{report.world}: {outcome}; {report.steps} steps, "
                 f"{report.path_length_m:.1f} m, {report.replans} replans", fontsize=10)
    ax.set_xlim(0, sx)
    ax.set_ylim(0, sy)
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    fig.tight_layout()
    with atomic_path(path) as tmp:
        fig.savefig(tmp, format="png")
    plt.close(fig)
