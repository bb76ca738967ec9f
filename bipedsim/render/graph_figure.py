"""Top-down figures of the floor plan with route graphs and routes (matplotlib, Agg, written atomically)."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Polygon as PolygonPatch  # noqa: E402

from bipedsim.atomic import atomic_path  # noqa: E402
from bipedsim.planning.route import (  # noqa: E402
    Route,
    RouteGraph,
    wall_polygon,  # noqa: E402
)
from bipedsim.world import World  # noqa: E402

WALL_RGB = (0.45, 0.40, 0.32)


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


_KIND_COLORS = {"junction": "tab:blue", "end": "tab:green", "door": "tab:orange", "bend": "tab:gray"}


def draw_wall_footprints(ax: Any, world: World, color: Any = WALL_RGB) -> None:
    """Walls as filled rectangles (the footprints their meshes are built from), in world coordinates."""
    for w in world.walls:
        poly = wall_polygon(w)
        ax.add_patch(PolygonPatch(list(poly.exterior.coords), closed=True, color=color, lw=0))


def draw_start_goal(ax: Any, world: World, zorder: float = 5, labelled: bool = True) -> None:
    """The world's start (green dot) and goal (gold star), labelled ``start`` and ``goal`` for a legend or not."""
    sx, sy = world.start.position_xy
    gx, gy = world.goal.position_xy
    ax.plot([sx], [sy], "o", color="limegreen", mec="black", ms=8, zorder=zorder, label="start" if labelled else None)
    ax.plot([gx], [gy], "*", color="gold", mec="black", ms=13, zorder=zorder, label="goal" if labelled else None)


def draw_floorplan(ax: Any, world: World) -> None:
    """Walls as filled rectangles, start and goal as markers, in world coordinates."""
    draw_wall_footprints(ax, world)
    draw_start_goal(ax, world)
    ax.set_xlim(-0.5, world.size_xy[0] + 0.5)
    ax.set_ylim(-0.5, world.size_xy[1] + 0.5)
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")


def draw_graph(ax: Any, graph: RouteGraph, kinds: dict[str, str] | None = None, labels: bool = False) -> None:
    """Graph edges as thin lines and vertices as dots (coloured by kind when given)."""
    for u, v in graph.edges():
        (ax_, ay), (bx, by) = graph.position(u), graph.position(v)
        ax.plot([ax_, bx], [ay, by], "-", color="tab:blue", lw=1.0, alpha=0.8, zorder=2)
    for name in graph.names:
        x, y = graph.position(name)
        color = _KIND_COLORS.get((kinds or {}).get(name, "junction"), "tab:blue")
        ax.plot([x], [y], "o", color=color, ms=4, zorder=3)
        if labels:
            ax.annotate(name, (x, y), fontsize=5, xytext=(2, 2), textcoords="offset points")


def draw_route(ax: Any, route: Route, color: str = "crimson", label: str | None = "route") -> None:
    """The route polyline."""
    pts = route.waypoints_xy
    ax.plot(pts[:, 0], pts[:, 1], "-", color=color, lw=2.2, alpha=0.85, zorder=4, label=label)


def save_graph_png(world: World, panels: Sequence[GraphPanel], path: str | Path) -> None:
    """Write a PNG with one floor-plan panel per entry of ``panels`` (stacked vertically)."""
    sx, sy = world.size_xy
    width = min(16.0, 3.0 + sx * 0.32)
    height_each = width * sy / sx + 0.8
    fig, axes = plt.subplots(len(panels), 1, figsize=(width, min(24.0, height_each * len(panels))), dpi=110,
                             squeeze=False)
    for ax, panel in zip(axes[:, 0], panels, strict=True):
        draw_floorplan(ax, world)
        draw_graph(ax, panel.graph, panel.kinds, labels=not panel.graph.generated)
        if panel.route is not None:
            draw_route(ax, panel.route, label=f"route {panel.route.length_m:.1f} m")
        n_v, n_e = panel.graph.graph.number_of_nodes(), panel.graph.graph.number_of_edges()
        ax.set_title(f"{panel.title}: {n_v} vertices, {n_e} edges", fontsize=9)
        ax.legend(loc="upper right", fontsize=7)
    fig.tight_layout()
    with atomic_path(path) as tmp:
        fig.savefig(tmp, format="png")
    plt.close(fig)
