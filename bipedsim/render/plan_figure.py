"""``plan.png``: a full-knowledge footstep plan over the ground-truth height map, in the shared style."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import matplotlib.patheffects as path_effects
from matplotlib.lines import Line2D
from matplotlib.patches import Patch

from bipedsim.render import style
from bipedsim.render.figures import (
    draw_footholds,
    draw_heightmap,
    figure_size,
    foot_legend_handles,
    legend_below,
    map_legend_handles,
    map_top_m,
    marker_handle,
    plt,
    save_png,
    thinned_heightmap,
)
from bipedsim.sensing.heightmap import HeightMap

#: Resolution of ``plan.png`` [dots per inch].
DPI = 110


def plan_figure(hm: HeightMap, plan: Any, foot_length_m: float, foot_width_m: float, title: str,
                goal_xy: tuple[float, float]) -> Any:
    """The height map from above (terrain-scaled colours, walls grey) with every planned sole rectangle (a
    matplotlib ``Figure``).

    Args:
        hm: the ground-truth height map.
        plan: the :class:`~bipedsim.planning.footsteps.FootstepPlan` (``start``, ``footholds``, ``midpoints_xy()``).
        foot_length_m, foot_width_m: the sole rectangle [m].
        title: the figure's title.
        goal_xy: the goal [m].
    """
    size_in = figure_size(hm.size_xy, scale=0.7)
    fig, ax = plt.subplots(figsize=size_in, dpi=DPI, layout="constrained")
    # about one map cell per pixel of the figure: a big map is sampled, not resampled by the renderer
    top = draw_heightmap(ax, thinned_heightmap(hm, int(max(size_in) * DPI)), vmax_m=map_top_m(hm))
    start = [plan.start.left, plan.start.right]
    draw_footholds(ax, start, foot_length_m, foot_width_m, executed=False, hatch="///")
    draw_footholds(ax, plan.footholds, foot_length_m, foot_width_m, executed=False)
    mids = plan.midpoints_xy()
    outline = [path_effects.withStroke(linewidth=2.2, foreground="black")]
    ax.plot(mids[:, 0], mids[:, 1], "-", color="white", lw=0.8, zorder=7, path_effects=outline)
    ax.plot([goal_xy[0]], [goal_xy[1]], "*", color=style.GOAL, ms=15, mec="black", zorder=8)
    ax.set_title(title, fontsize=9)
    handles = [*foot_legend_handles(executed=False),
               Line2D([], [], color="white", lw=0.8, path_effects=outline, label="feet midpoints"),
               marker_handle("*", style.GOAL, "goal", ms=13), *map_legend_handles(hm, top)]
    handles.insert(2, Patch(facecolor="white", edgecolor="black", hatch="///", label="start stance"))
    legend_below(fig, handles)
    return fig


def save_plan_png(hm: HeightMap, plan: Any, foot_length_m: float, foot_width_m: float, path: str | Path, title: str,
                  goal_xy: tuple[float, float]) -> None:
    """Write :func:`plan_figure` to ``path`` as a PNG, atomically."""
    save_png(plan_figure(hm, plan, foot_length_m, foot_width_m, title, goal_xy), path)
