"""The world's terrain features in pictures: ramps, pits and uneven ground (heightfields).

In the top-down figure (matplotlib) pits are filled dark and hatched, ramps shaded with an arrow pointing up
the slope, and heightfields drawn as a textured (hatched) patch with its outline, each kind with a legend entry;
the colours are the building's (:data:`bipedsim.world.building.COLORS`), so the figure matches the scene. In the
video the features are the scene's own meshes in those colours; :func:`video_legend` adds their labels to the
video's legend. Artists carry a ``gid`` (``pit``, ``ramp``, ``ramp-arrow``, ``heightfield``) naming what they show.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from matplotlib.patches import FancyArrowPatch, Patch, Polygon

from bipedsim.render.hud import LEGEND
from bipedsim.world import World
from bipedsim.world.building import COLORS
from bipedsim.world.model import Heightfield, Pit, Ramp

#: Legend labels of the feature kinds.
PIT_LABEL = "pit"
RAMP_LABEL = "ramp (arrow: up-slope)"
HEIGHTFIELD_LABEL = "uneven ground"
#: Drawing order: above the sensed map and the walls' fill, below obstacles (stepping stones stand in pits).
FEATURE_ZORDER = 3


def _rgb(part: str) -> tuple[float, float, float]:
    r, g, b, _ = COLORS[part]
    return (r, g, b)


def rectangle_outline_xy(center_xy: tuple[float, float], size_xy: tuple[float, float],
                         yaw_rad: float) -> np.ndarray:
    """(4, 2) corners of a rectangle of ``size_xy`` [m] centred on ``center_xy`` [m], turned by ``yaw_rad``,
    counter-clockwise, world frame [m]."""
    c, s = math.cos(yaw_rad), math.sin(yaw_rad)
    hx, hy = size_xy[0] / 2, size_xy[1] / 2
    return np.array([(center_xy[0] + c * u - s * v, center_xy[1] + s * u + c * v)
                     for u, v in ((-hx, -hy), (hx, -hy), (hx, hy), (-hx, hy))])


def ramp_outline_xy(ramp: Ramp) -> np.ndarray:
    """(4, 2) corners of a ramp's footprint, world frame [m]: its centre line grown by half its width each side."""
    (x0, y0), (x1, y1) = ramp.start_xy, ramp.end_xy
    length = max(ramp.length_m, 1e-9)
    nx, ny = -(y1 - y0) / length * ramp.width_m / 2, (x1 - x0) / length * ramp.width_m / 2
    return np.array([(x0 - nx, y0 - ny), (x1 - nx, y1 - ny), (x1 + nx, y1 + ny), (x0 + nx, y0 + ny)])


def ramp_arrow_xy(ramp: Ramp, margin: float = 0.15,
                  side: float = 0.3) -> tuple[tuple[float, float], tuple[float, float]]:
    """The up-slope arrow of a ramp: (tail, head) [m], parallel to its centre line from the low end towards the
    high end, ``margin`` of the length short of either end and ``side`` of the width off the centre line (where
    routes and footholds run)."""
    low, high = (ramp.start_xy, ramp.end_xy) if ramp.rise_m >= 0 else (ramp.end_xy, ramp.start_xy)
    dx, dy = high[0] - low[0], high[1] - low[1]
    length = max(math.hypot(dx, dy), 1e-9)
    ox, oy = -dy / length * side * ramp.width_m, dx / length * side * ramp.width_m
    tail = (low[0] + margin * dx + ox, low[1] + margin * dy + oy)
    head = (high[0] - margin * dx + ox, high[1] - margin * dy + oy)
    return tail, head


def draw_pit(ax: Any, pit: Pit) -> None:
    ax.add_patch(Polygon(rectangle_outline_xy(pit.center_xy, pit.size_xy, pit.yaw_rad), closed=True,
                         facecolor=_rgb("pits"), edgecolor="black", hatch="////", lw=0.8, alpha=0.9,
                         zorder=FEATURE_ZORDER, gid="pit"))


def draw_ramp(ax: Any, ramp: Ramp) -> None:
    ax.add_patch(Polygon(ramp_outline_xy(ramp), closed=True, facecolor=_rgb("ramps"), edgecolor="#2f5e44", lw=0.8,
                         alpha=0.75, zorder=FEATURE_ZORDER, gid="ramp"))
    tail, head = ramp_arrow_xy(ramp)
    ax.add_patch(FancyArrowPatch(tail, head, arrowstyle="-|>", mutation_scale=16, color="#1b3a29", lw=2.0,
                                 zorder=FEATURE_ZORDER + 0.1, gid="ramp-arrow"))


def draw_heightfield(ax: Any, hf: Heightfield) -> None:
    ax.add_patch(Polygon(rectangle_outline_xy(hf.center_xy, hf.size_xy, hf.yaw_rad), closed=True,
                         facecolor=(*_rgb("terrain"), 0.35), edgecolor=_rgb("terrain"), hatch="xx", lw=1.0,
                         zorder=FEATURE_ZORDER, gid="heightfield"))


def draw_terrain_features(ax: Any, world: World) -> list[Any]:
    """Draw the world's pits, ramps and heightfields on ``ax``; returns a legend handle per kind present."""
    handles: list[Any] = []
    for pit in world.pits:
        draw_pit(ax, pit)
    if world.pits:
        handles.append(Patch(facecolor=_rgb("pits"), edgecolor="black", hatch="////", label=PIT_LABEL))
    for ramp in world.ramps:
        draw_ramp(ax, ramp)
    if world.ramps:
        handles.append(Patch(facecolor=_rgb("ramps"), edgecolor="#2f5e44", alpha=0.75, label=RAMP_LABEL))
    for hf in world.heightfields:
        draw_heightfield(ax, hf)
    if world.heightfields:
        handles.append(Patch(facecolor=(*_rgb("terrain"), 0.35), edgecolor=_rgb("terrain"), hatch="xx",
                             label=HEIGHTFIELD_LABEL))
    return handles


def video_legend(world: World) -> tuple[tuple[str, tuple[float, float, float]], ...]:
    """The video's legend entries (label, RGB in 0..1) for ``world``: the standard ones, then a swatch in the
    scene's colour for each kind of terrain feature the world has."""
    extra = [(label, _rgb(part)) for label, part, items in (
        (PIT_LABEL, "pits", world.pits), ("ramp", "ramps", world.ramps),
        (HEIGHTFIELD_LABEL, "terrain", world.heightfields)) if items]
    return (*LEGEND, *extra)
