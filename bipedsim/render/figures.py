"""Top-down figures of height maps (matplotlib, Agg backend, written atomically)."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from bipedsim.atomic import atomic_path  # noqa: E402
from bipedsim.sensing.heightmap import SIDE, UNKNOWN, HeightMap  # noqa: E402

UNKNOWN_RGB = (0.80, 0.80, 0.80)
SIDE_RGB = (0.85, 0.1, 0.1)


def heightmap_rgb(hm: HeightMap, vmax_m: float | None = None) -> np.ndarray:
    """(ny, nx, 3) float image: heights in a terrain colour map, unknown cells grey, side-only hits red."""
    h = hm.heights_m.astype(float)
    known = hm.known
    top = vmax_m if vmax_m is not None else max(0.3, float(h[known].max()) if known.any() else 0.3)
    cmap = plt.get_cmap("viridis")
    rgb = cmap(np.clip(h / top, 0, 1))[..., :3]
    rgb[hm.state == UNKNOWN] = UNKNOWN_RGB
    rgb[hm.state == SIDE] = SIDE_RGB
    return rgb


def show_heightmap(ax: Any, hm: HeightMap, vmax_m: float | None = None, alpha: float | None = None) -> None:
    """Show the map's image (:func:`heightmap_rgb`) in ``ax`` in world coordinates, without axes decoration."""
    x0, y0 = hm.origin_xy
    sx, sy = hm.size_xy
    ax.imshow(heightmap_rgb(hm, vmax_m), origin="lower", extent=(x0, x0 + sx, y0, y0 + sy), interpolation="nearest",
              alpha=alpha)


def draw_heightmap(ax: Any, hm: HeightMap, vmax_m: float | None = None) -> None:
    """Draw the map into ``ax`` in world coordinates, with a colour bar for heights."""
    known = hm.known
    top = vmax_m if vmax_m is not None else max(0.3, float(hm.heights_m[known].max()) if known.any() else 0.3)
    show_heightmap(ax, hm, top)
    sm = plt.cm.ScalarMappable(cmap="viridis", norm=plt.Normalize(0, top))
    plt.colorbar(sm, ax=ax, fraction=0.03, pad=0.02, label="height [m]")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_aspect("equal")


def save_heightmap_png(hm: HeightMap, path: str | Path, title: str = "",
                       robot_pose: tuple[float, float, float] | None = None) -> None:
    """Write a PNG of ``hm``; unknown cells are grey, cells seen only from the side are red."""
    sx, sy = hm.size_xy
    fig, ax = plt.subplots(figsize=(min(16.0, 4 + sx * 0.3), min(12.0, 2 + sy * 0.3)), dpi=110)
    draw_heightmap(ax, hm)
    if robot_pose is not None:
        x, y, yaw = robot_pose
        ax.plot([x], [y], "o", color="white", ms=6, mec="black")
        ax.arrow(x, y, 0.6 * math.cos(yaw), 0.6 * math.sin(yaw), color="white", width=0.04)
    ax.set_title(title + "\n(grey: unknown, red: seen only from the side)", fontsize=9)
    save_png(fig, path)


def save_png(fig: Any, path: str | Path, dpi: float | None = None) -> None:
    """Lay out ``fig``, write it to ``path`` as a PNG (atomically) at ``dpi`` (None: the figure's) and close it."""
    fig.tight_layout()
    with atomic_path(path) as tmp:
        fig.savefig(tmp, format="png", dpi=dpi)
    plt.close(fig)
