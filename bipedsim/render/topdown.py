"""The run's top-down picture: floor plan, sensed map, terrain features, obstacles, route graph, routes, blocks,
footholds.

Drawn in the shared style (:mod:`bipedsim.render.style`): the sensed map in the terrain colour map with a height
colour bar; walls dark grey; pits, ramps (an arrow up the slope) and uneven ground as
:mod:`bipedsim.render.terrain_features` draws them; the world's obstacles as outlines (those appearing later,
from events, dashed); the graph grey and dotted; the first route green and dashed, the last (after replans) dark
green; blocked edges red, with the stretch of floor found blocked as a thick red bar; executed footholds in the
dark left/right shades; start and goal. The legend sits below the axes, outside the map.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np
from matplotlib.collections import LineCollection
from matplotlib.patches import Rectangle

from bipedsim.execution.report import RunReport
from bipedsim.render import style
from bipedsim.render.figures import (
    draw_footholds,
    draw_walls,
    figure_size,
    foot_legend_handles,
    height_colorbar,
    heightmap_rgb,
    legend_below,
    map_legend_handles,
    map_top_m,
    marker_handle,
    plt,
    save_png,
)
from bipedsim.render.terrain_features import draw_terrain_features
from bipedsim.sensing.heightmap import HeightMap
from bipedsim.world import World
from bipedsim.world.model import AddObstacle, Obstacle

#: The sensed map is faded so the footholds and routes over it stand out.
MAP_ALPHA = 0.55


def obstacle_outline_xy(o: Obstacle) -> np.ndarray:
    """(k, 2) closed outline of an obstacle's footprint [m] (a box's 5 corners, a cylinder's 33 points)."""
    cx, cy = o.center_xy
    if o.shape == "cylinder":
        t = np.linspace(0, 2 * math.pi, 33)
        return np.column_stack([cx + o.radius_m * np.cos(t), cy + o.radius_m * np.sin(t)])
    c, s = math.cos(o.yaw_rad), math.sin(o.yaw_rad)
    hx, hy = o.size_xyz[0] / 2, o.size_xyz[1] / 2
    pts = [(-hx, -hy), (hx, -hy), (hx, hy), (-hx, hy), (-hx, -hy)]
    return np.array([(cx + c * u - s * v, cy + s * u + c * v) for u, v in pts])


def draw_obstacles(ax: Any, world: World) -> list[Any]:
    """Outlines of the world's obstacles (solid) and of those events add later (dashed); legend handles."""
    handles = []
    if world.obstacles:  # one collection, not one line each: worlds may hold 100k obstacles
        ax.add_collection(LineCollection([obstacle_outline_xy(o) for o in world.obstacles], colors="black",
                                         linewidths=0.9, zorder=4))
        handles.append(marker_handle("none", "black", "obstacle", ls="-", lw=0.9))
    added = [e.obstacle for e in world.events if isinstance(e, AddObstacle)]
    if added:
        ax.add_collection(LineCollection([obstacle_outline_xy(o) for o in added], colors="black",
                                         linewidths=0.9, linestyles="--", zorder=4))
        handles.append(marker_handle("none", "black", "obstacle from an event", ls="--", lw=0.9))
    return handles


def _outside(outer: tuple[float, float, float, float],
             inner: tuple[float, float, float, float]) -> list[tuple[float, float, float, float]]:
    """Up to four rectangles ``(x0, y0, x1, y1)`` covering ``outer`` minus ``inner`` (clipped to ``outer``)."""
    ox0, oy0, ox1, oy1 = outer
    ix0, iy0 = min(max(inner[0], ox0), ox1), min(max(inner[1], oy0), oy1)
    ix1, iy1 = max(min(inner[2], ox1), ix0), max(min(inner[3], oy1), iy0)
    parts = [(ox0, oy0, ox1, iy0), (ox0, iy1, ox1, oy1), (ox0, iy0, ix0, iy1), (ix1, iy0, ox1, iy1)]
    return [p for p in parts if p[2] - p[0] > 1e-9 and p[3] - p[1] > 1e-9]


def topdown_figure(report: RunReport | Mapping[str, Any], world: World, heightmap: HeightMap | None,
                   foot_length_m: float, foot_width_m: float) -> Any:
    """The run's top-down figure (a matplotlib ``Figure``) from its report or the report's dict and the sensed
    map (if given)."""
    report = RunReport.coerce(report)
    sx, sy = world.size_xy
    fig, ax = plt.subplots(figsize=figure_size((sx, sy)), dpi=110, layout="constrained")
    handles: list[Any] = []
    if heightmap is not None:
        top = map_top_m(heightmap)
        x0, y0 = heightmap.origin_xy
        hx, hy = heightmap.size_xy
        ax.imshow(heightmap_rgb(heightmap, top), origin="lower", extent=(x0, x0 + hx, y0, y0 + hy),
                  interpolation="nearest", alpha=MAP_ALPHA)
        # a run's map covers only its explored box: the rest of the building is unknown, drawn as unknown cells
        for rx0, ry0, rx1, ry1 in _outside((0.0, 0.0, sx, sy), (x0, y0, x0 + hx, y0 + hy)):
            ax.add_patch(Rectangle((rx0, ry0), rx1 - rx0, ry1 - ry0, color=style.UNKNOWN, alpha=MAP_ALPHA, lw=0,
                                   zorder=0))
        height_colorbar(ax, top, MAP_ALPHA)
        handles += map_legend_handles(heightmap, top)
    draw_walls(ax, world)
    handles.append(marker_handle("none", style.WALL, "wall", ls="-", lw=1.4))
    handles += draw_terrain_features(ax, world)
    handles += draw_obstacles(ax, world)
    graph = report.route_graph()
    vertices = graph.vertices_xy
    for u, v in graph.edges:
        ax.plot([vertices[u][0], vertices[v][0]], [vertices[u][1], vertices[v][1]], color=style.GRAPH, lw=0.8,
                ls=":", zorder=2)
    if vertices:
        ax.plot([p[0] for p in vertices.values()], [p[1] for p in vertices.values()], "o", color=style.GRAPH, ms=3,
                zorder=2)
        handles.append(marker_handle("o", style.GRAPH, "route graph", ms=4, ls=":", lw=0.8))
    routes = report.route_records()
    if routes:
        xy = routes[0].waypoints_xy
        ax.plot(xy[:, 0], xy[:, 1], "--", color=style.ROUTE, lw=2.5, alpha=0.9, zorder=5)
        handles.append(marker_handle("none", style.ROUTE, "first route", ls="--", lw=2.5))
        if len(routes) > 1:
            xy = routes[-1].waypoints_xy
            ax.plot(xy[:, 0], xy[:, 1], "-", color=style.ROUTE_FINAL, lw=2.0, alpha=0.9, zorder=5)
            handles.append(marker_handle("none", style.ROUTE_FINAL, "last route", ls="-", lw=2.0))
    ends: dict[str, Any] = dict(vertices)  # blocked edges may join the start or goal pseudo-vertices
    ends.setdefault("start", tuple(report.start_xy))
    if report.goal_position_xy is not None:
        ends.setdefault("goal", tuple(report.goal_position_xy))
    blocked = False
    for u, v in report.blocked_edge_pairs():
        if u in ends and v in ends:
            ax.plot([ends[u][0], ends[v][0]], [ends[u][1], ends[v][1]], color=style.BLOCKED, lw=2.0,
                    ls=(0, (4, 2)), zorder=5)
            blocked = True
    if blocked:
        handles.append(marker_handle("none", style.BLOCKED, "blocked edge", ls="--", lw=2.0))
    stretches: list[Any] = [e["stretch_xy"] for e in report.edge_history if e.get("stretch_xy")]
    for (x0_, y0_), (x1_, y1_) in stretches:
        ax.plot([x0_, x1_], [y0_, y1_], "-", color=style.BLOCKED, lw=7, alpha=0.6, solid_capstyle="butt", zorder=5)
    if stretches:
        handles.append(marker_handle("none", style.BLOCKED, "floor found blocked", ls="-", lw=6))
    draw_footholds(ax, report.foothold_records(), foot_length_m, foot_width_m, executed=True)
    if report.footholds:
        handles += foot_legend_handles(executed=True)
    start_xy = report.start_xy
    ax.plot([start_xy[0]], [start_xy[1]], "s", color=style.START, ms=7, zorder=7)
    handles.append(marker_handle("s", style.START, "start", ms=7))
    goal_xy = report.goal_position_xy
    if goal_xy is not None:
        ax.plot([goal_xy[0]], [goal_xy[1]], "*", color=style.GOAL, mec="black", ms=15, zorder=7)
        handles.append(marker_handle("*", style.GOAL, "goal", ms=13))
    outcome = "reached the goal" if report.reached_goal else f"failed: {report.failure}"
    ax.set_title(f"{report.world}: {outcome}; {report.steps} steps, "
                 f"{report.path_length_m:.1f} m, {report.replans} replans", fontsize=10)
    ax.set_xlim(0, sx)
    ax.set_ylim(0, sy)
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    legend_below(fig, handles, ncol=5)
    return fig


def save_topdown_png(report: RunReport | Mapping[str, Any], world: World, heightmap: HeightMap | None, path: str | Path,
                     foot_length_m: float, foot_width_m: float) -> None:
    """Write :func:`topdown_figure` to ``path`` as a PNG, atomically."""
    save_png(topdown_figure(report, world, heightmap, foot_length_m, foot_width_m), path)
