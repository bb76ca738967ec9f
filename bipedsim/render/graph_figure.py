"""Top-down figures of the floor plan with route graphs and routes (matplotlib, Agg, written atomically)."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import matplotlib.patheffects as path_effects
from matplotlib.patches import Polygon as PolygonPatch

from bipedsim.planning.route import Route, RouteGraph, wall_polygon
from bipedsim.render import style
from bipedsim.render.figures import legend_below, marker_handle, plt, save_png
from bipedsim.world import World

WALL_RGB = style.WALL


@dataclass(frozen=True)
class GraphPanel:
    """One panel of a graph figure.

    Attributes:
        title: panel title.
        graph: the graph to draw.
        route: a route to draw over it, or None.
        kinds: optional vertex name -> kind (``junction``, ``end``, ``door``, ``bend``) for marker colours.
    """

    title: str
    graph: RouteGraph
    route: Route | None = None
    kinds: dict[str, str] | None = None


#: What each vertex kind of a generated graph is, for the legend.
KIND_LABELS = {"junction": "junction (halls meet)", "door": "door", "end": "dead end", "bend": "bend",
               "path": "path (long edge split)"}


def draw_wall_footprints(ax: Any, world: World, color: Any = WALL_RGB) -> None:
    """Walls as filled rectangles (the footprints their meshes are built from), in world coordinates."""
    for w in world.walls:
        poly = wall_polygon(w)
        ax.add_patch(PolygonPatch(list(poly.exterior.coords), closed=True, color=color, lw=0))


def draw_start_goal(ax: Any, world: World, zorder: float = 5, labelled: bool = True) -> None:
    """The world's start (green dot) and goal (gold star), labelled ``start`` and ``goal`` for a legend or not."""
    sx, sy = world.start.position_xy
    gx, gy = world.goal.position_xy
    ax.plot([sx], [sy], "s", color=style.START, mec="black", ms=8, zorder=zorder, label="start" if labelled else None)
    ax.plot([gx], [gy], "*", color=style.GOAL, mec="black", ms=14, zorder=zorder, label="goal" if labelled else None)


def draw_floorplan(ax: Any, world: World) -> None:
    """Walls as filled rectangles, start and goal as markers, in world coordinates."""
    draw_wall_footprints(ax, world)
    draw_start_goal(ax, world)
    ax.set_xlim(-0.5, world.size_xy[0] + 0.5)
    ax.set_ylim(-0.5, world.size_xy[1] + 0.5)
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")


def draw_graph(ax: Any, graph: RouteGraph, kinds: dict[str, str] | None = None, labels: bool = False) -> list[Any]:
    """Graph edges as thin grey lines and vertices as dots (coloured by kind when given); vertex names in a
    readable size with a white halo when ``labels``. Returns legend handles (one per vertex kind drawn)."""
    for u, v in graph.edges():
        (ax_, ay), (bx, by) = graph.position(u), graph.position(v)
        ax.plot([ax_, bx], [ay, by], "-", color=style.GRAPH, lw=1.0, alpha=0.8, zorder=2)
    used: dict[str, Any] = {}
    halo = [path_effects.withStroke(linewidth=2.5, foreground="white")]
    for name in graph.names:
        x, y = graph.position(name)
        kind = (kinds or {}).get(name, "junction") if kinds else "vertex"
        colour = style.VERTEX_KINDS.get(kind, style.GRAPH)
        used[kind] = colour
        ax.plot([x], [y], "o", color=colour, mec="black", mew=0.4, ms=5, zorder=3)
        if labels:
            ax.annotate(name, (x, y), fontsize=8, xytext=(3, 3), textcoords="offset points", zorder=6,
                        path_effects=halo)
    handles = [marker_handle("o", colour, KIND_LABELS.get(kind, "graph vertex"), ms=6)
               for kind, colour in sorted(used.items())]
    if graph.graph.number_of_edges():
        handles.append(marker_handle("none", style.GRAPH, "graph edge", ls="-", lw=1.0))
    return handles


def draw_route(ax: Any, route: Route, color: Any = style.ROUTE, label: str | None = "route") -> None:
    """The route polyline."""
    pts = route.waypoints_xy
    ax.plot(pts[:, 0], pts[:, 1], "-", color=color, lw=2.2, alpha=0.85, zorder=4, label=label)


def graph_figure(world: World, panels: Sequence[GraphPanel]) -> Any:
    """A figure with one floor-plan panel per entry of ``panels`` (stacked vertically) and one legend."""
    sx, sy = world.size_xy
    width = min(16.0, 3.0 + sx * 0.32)
    height_each = width * sy / sx + 0.8
    fig, axes = plt.subplots(len(panels), 1, figsize=(width, min(24.0, height_each * len(panels) + 0.8)), dpi=110,
                             squeeze=False, layout="constrained")
    handles: list[Any] = [marker_handle("s", WALL_RGB, "wall", ms=8)]
    for ax, panel in zip(axes[:, 0], panels, strict=True):
        draw_floorplan(ax, world)
        handles += draw_graph(ax, panel.graph, panel.kinds, labels=not panel.graph.generated)
        g = panel.graph.graph
        title = f"{panel.title}: {g.number_of_nodes()} vertices, {g.number_of_edges()} edges"
        if panel.route is not None:
            draw_route(ax, panel.route, label=None)
            title += f"; route {panel.route.length_m:.1f} m"
        ax.set_title(title, fontsize=9)
    handles += [marker_handle("none", style.ROUTE, "route", ls="-", lw=2.2), marker_handle("s", style.START, "start"),
                marker_handle("*", style.GOAL, "goal", ms=13)]
    legend_below(fig, handles, ncol=5)
    return fig


def save_graph_png(world: World, panels: Sequence[GraphPanel], path: str | Path) -> None:
    """Write :func:`graph_figure` to ``path`` as a PNG, atomically."""
    save_png(graph_figure(world, panels), path)
