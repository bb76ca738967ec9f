"""Top-down figures of height maps (matplotlib, Agg backend, written atomically), in the shared style.

Heights are drawn in :data:`bipedsim.render.style.HEIGHT_CMAP` scaled to the terrain
(:func:`bipedsim.render.style.terrain_top_m`): walls and tall obstacles are grey and off the scale, so an 8 cm
bar stands out. Unknown cells are pale grey and cells seen only from the side purple. Legends go outside the
axes (:func:`legend_below`), so they never cover what they explain.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402
from matplotlib.patches import Patch  # noqa: E402
from matplotlib.patches import Polygon as PolygonPatch  # noqa: E402

from bipedsim.atomic import atomic_path  # noqa: E402
from bipedsim.grid import GridFrame  # noqa: E402
from bipedsim.render import style  # noqa: E402
from bipedsim.sensing.heightmap import SIDE, SURFACE, UNKNOWN, HeightMap  # noqa: E402
from bipedsim.world import World  # noqa: E402


def map_top_m(hm: HeightMap) -> float:
    """Top of the colour scale for ``hm``: its tallest known terrain (walls excluded) [m]."""
    return style.terrain_top_m(hm.heights_m[hm.known])


def heightmap_rgb(hm: HeightMap, vmax_m: float | None = None) -> np.ndarray:
    """(ny, nx, 3) float image: terrain heights in the height colour map scaled to ``0..vmax_m`` (None: the
    terrain's, :func:`map_top_m`); taller cells (walls) grey, unknown cells pale grey, side-only hits pink."""
    h = hm.heights_m.astype(float)
    top = vmax_m if vmax_m is not None else map_top_m(hm)
    rgb = plt.get_cmap(style.HEIGHT_CMAP)(np.clip(h / top, 0, 1))[..., :3]
    rgb[(hm.state == SURFACE) & (h > max(top, style.TERRAIN_CEILING_M))] = style.TALL
    rgb[hm.state == UNKNOWN] = style.UNKNOWN
    rgb[hm.state == SIDE] = style.SIDE_HIT
    return rgb


def thinned_heightmap(hm: HeightMap, max_cells: int) -> HeightMap:
    """``hm`` sampled every ``k``-th cell along x and y, ``k`` the smallest stride that leaves at most
    ``max_cells`` cells along its longer side (``hm`` itself when it has no more). The figure of a big map shows
    about as many cells as it has pixels; the sampled cells cover the same world extent, the last row and column
    of strides reaching at most ``k - 1`` cells past the map."""
    ny, nx = hm.shape
    k = -(-max(nx, ny) // max(1, max_cells))
    if k <= 1:
        return hm
    frame = GridFrame(hm.origin_xy, hm.cell_size_m * k, (-(-ny // k), -(-nx // k)))
    return HeightMap(frame, hm.heights_m[::k, ::k].copy(), hm.state[::k, ::k].copy())


def show_heightmap(ax: Any, hm: HeightMap, vmax_m: float | None = None, alpha: float | None = None) -> None:
    """Show the map's image (:func:`heightmap_rgb`) in ``ax`` in world coordinates, without axes decoration."""
    x0, y0 = hm.origin_xy
    sx, sy = hm.size_xy
    ax.imshow(heightmap_rgb(hm, vmax_m), origin="lower", extent=(x0, x0 + sx, y0, y0 + sy), interpolation="nearest",
              alpha=alpha)


def height_colorbar(ax: Any, top_m: float, alpha: float | None = None) -> Any:
    """A colour bar of terrain heights ``0..top_m`` beside ``ax`` (as faded as the map, ``alpha``); returns it."""
    sm = plt.cm.ScalarMappable(cmap=style.HEIGHT_CMAP, norm=plt.Normalize(0, top_m))
    bar = ax.figure.colorbar(sm, ax=ax, fraction=0.04, pad=0.02, label="terrain height [m]", alpha=alpha)
    return bar


def map_legend_handles(hm: HeightMap, top_m: float) -> list[Any]:
    """Legend patches for the map's grey and pink cells that are present in ``hm``."""
    handles = []
    if (hm.state == UNKNOWN).any():
        handles.append(Patch(color=style.UNKNOWN, label="unknown"))
    if ((hm.state == SURFACE) & (hm.heights_m > max(top_m, style.TERRAIN_CEILING_M))).any():
        handles.append(Patch(color=style.TALL, label=f"taller than {style.TERRAIN_CEILING_M:g} m (walls)"))
    if (hm.state == SIDE).any():
        handles.append(Patch(color=style.SIDE_HIT, label="seen only from the side"))
    return handles


def draw_heightmap(ax: Any, hm: HeightMap, vmax_m: float | None = None) -> float:
    """Draw the map into ``ax`` in world coordinates with a terrain colour bar; returns the scale's top [m]."""
    top = vmax_m if vmax_m is not None else map_top_m(hm)
    show_heightmap(ax, hm, top)
    height_colorbar(ax, top)
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_aspect("equal")
    return top


def draw_walls(ax: Any, world: World, lw: float = 1.4, label: str | None = None) -> None:
    """The world's walls as dark grey lines (one legend entry ``label`` if given)."""
    for i, w in enumerate(world.walls):
        ax.plot([w.start_xy[0], w.end_xy[0]], [w.start_xy[1], w.end_xy[1]], color=style.WALL, lw=lw,
                solid_capstyle="butt", label=label if i == 0 else None, zorder=3)


def foot_polygon(x: float, y: float, yaw: float, length_m: float, width_m: float) -> list[tuple[float, float]]:
    """The corners (4) of a sole rectangle centred at ``(x, y)`` with heading ``yaw`` [m, rad]."""
    c, s = math.cos(yaw), math.sin(yaw)
    pts = [(-length_m / 2, -width_m / 2), (length_m / 2, -width_m / 2), (length_m / 2, width_m / 2),
           (-length_m / 2, width_m / 2)]
    return [(x + c * u - s * v, y + s * u + c * v) for u, v in pts]


def draw_footholds(ax: Any, footholds: Sequence[Any], length_m: float, width_m: float, executed: bool,
                   alpha: float = 0.9, hatch: str | None = None) -> None:
    """Sole rectangles of ``footholds`` (records with ``x_m, y_m, yaw_rad, side``) in the feet's colours."""
    for f in footholds:
        colour = style.foot_colour(f.side, executed=executed)
        ax.add_patch(PolygonPatch(foot_polygon(f.x_m, f.y_m, f.yaw_rad, length_m, width_m), closed=True,
                                  facecolor=colour, edgecolor="black", lw=0.3, alpha=alpha, hatch=hatch, zorder=6))


def foot_legend_handles(executed: bool) -> list[Any]:
    """Legend patches for the left and right feet (executed or planned)."""
    word = "stepped" if executed else "planned"
    return [Patch(facecolor=style.foot_colour("left", executed), edgecolor="black", lw=0.3, label=f"left foot, {word}"),
            Patch(facecolor=style.foot_colour("right", executed), edgecolor="black", lw=0.3,
                  label=f"right foot, {word}")]


def marker_handle(marker: str, colour: Any, label: str, ms: float = 9, ls: str = "none", lw: float = 0) -> Any:
    """A legend entry for a marker or a line."""
    return Line2D([], [], marker=marker, color=colour, mec="black" if marker != "none" else None, ms=ms, ls=ls,
                  lw=lw, label=label)


def legend_below(fig: Any, handles: Sequence[Any], ncol: int | None = None) -> Any:
    """One legend for the figure, outside and below its axes (the figure must use the constrained layout)."""
    uniq = {h.get_label(): h for h in handles if h.get_label() and not h.get_label().startswith("_")}
    return fig.legend(list(uniq.values()), list(uniq.keys()), loc="outside lower center",
                      ncol=ncol or min(4, max(1, len(uniq))), fontsize=8, frameon=False)


def seen_box(hm: HeightMap, margin_m: float = 0.5) -> tuple[float, float, float, float] | None:
    """``(x0, x1, y0, y1)`` of the cells seen at all, grown by ``margin_m`` and clipped to the map; None if none."""
    iy, ix = np.nonzero(hm.seen)
    if len(ix) == 0:
        return None
    x0, y0 = hm.origin_xy
    c = hm.cell_size_m
    sx, sy = hm.size_xy
    return (max(x0, x0 + ix.min() * c - margin_m), min(x0 + sx, x0 + (ix.max() + 1) * c + margin_m),
            max(y0, y0 + iy.min() * c - margin_m), min(y0 + sy, y0 + (iy.max() + 1) * c + margin_m))


def figure_size(extent_xy: tuple[float, float], scale: float = 0.45, max_w: float = 14.0, max_h: float = 11.0
                ) -> tuple[float, float]:
    """A figure size [in] for a plan ``extent_xy`` [m] wide and tall, with room for a colour bar and a legend."""
    ex, ey = max(extent_xy[0], 0.5), max(extent_xy[1], 0.5)
    w = min(max_w, max(5.0, 2.0 + ex * scale))
    h = min(max_h, max(3.5, 1.6 + (w - 2.0) * ey / ex))
    return w, h


def heightmap_figure(hm: HeightMap, title: str = "", robot_pose: tuple[float, float, float] | None = None,
                     world: World | None = None, crop: bool = True) -> Any:
    """A figure of ``hm`` cropped to what was seen (``crop``), with the world's walls over it if given."""
    box = seen_box(hm) if crop else None
    if box is None:
        x0, y0 = hm.origin_xy
        sx, sy = hm.size_xy
        box = (x0, x0 + sx, y0, y0 + sy)
    fig, ax = plt.subplots(figsize=figure_size((box[1] - box[0], box[3] - box[2]), scale=1.2), dpi=110,
                           layout="constrained")
    top = draw_heightmap(ax, hm)
    handles = map_legend_handles(hm, top)
    if world is not None:
        draw_walls(ax, world, lw=2.0, label="walls")
        handles.append(marker_handle("none", style.WALL, "walls", ls="-", lw=2.0))
    if robot_pose is not None:
        x, y, yaw = robot_pose
        ax.plot([x], [y], "o", color="white", ms=6, mec="black", zorder=7)
        ax.arrow(x, y, 0.4 * math.cos(yaw), 0.4 * math.sin(yaw), color="white", width=0.03, zorder=7)
        handles.append(marker_handle("o", "white", "robot", ms=6))
    ax.set_xlim(box[0], box[1])
    ax.set_ylim(box[2], box[3])
    ax.set_title(title, fontsize=9)
    legend_below(fig, handles)
    return fig


def save_heightmap_png(hm: HeightMap, path: str | Path, title: str = "",
                       robot_pose: tuple[float, float, float] | None = None, world: World | None = None,
                       crop: bool = True) -> None:
    """Write :func:`heightmap_figure` to ``path`` as a PNG, atomically (``sensed.png`` of ``bipedsim sense``)."""
    save_png(heightmap_figure(hm, title, robot_pose, world, crop), path)


def save_png(fig: Any, path: str | Path, dpi: float | None = None) -> None:
    """Lay out ``fig``, write it to ``path`` as a PNG (atomically) at ``dpi`` (None: the figure's) and close it."""
    if fig.get_layout_engine() is None:
        fig.tight_layout()
    with atomic_path(path) as tmp:
        fig.savefig(tmp, format="png", dpi=dpi)
    plt.close(fig)
