"""Top-down figures of cost-to-go grids, like the paper's Fig. 4 (blue low cost, red high)."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.patches import Patch  # noqa: E402

from bipedsim.atomic import atomic_path  # noqa: E402
from bipedsim.planning.costtogo import CostToGo  # noqa: E402

IMPASSABLE_RGB = (0.12, 0.12, 0.12)
UNREACHABLE_RGB = (0.62, 0.62, 0.62)
UNKNOWN_TINT_RGB = (1.0, 1.0, 1.0)
STRADDLE_RGB = (1.0, 0.0, 1.0)


def costtogo_rgb(ctg: CostToGo) -> np.ndarray:
    """(ny, nx, 3) float64 image of a cost-to-go grid.

    Reachable cells run from blue (low) to red (high) in the ``jet`` colour map; impassable cells are near
    black, passable but unreachable cells grey; unknown cells are their colour washed half-way to white;
    cells with a low obstacle to step over are tinted magenta.
    """
    v = ctg.values_m
    fin = np.isfinite(v)
    top = float(v[fin].max()) if fin.any() else 1.0
    rgb = plt.get_cmap("jet")(np.clip(v / max(top, 1e-9), 0.0, 1.0))[..., :3].astype(np.float64)
    rgb[~fin] = UNREACHABLE_RGB
    unk = ctg.unknown
    rgb[unk] = 0.5 * rgb[unk] + 0.5 * np.array(UNKNOWN_TINT_RGB)
    st = ctg.straddle
    rgb[st] = 0.4 * rgb[st] + 0.6 * np.array(STRADDLE_RGB)
    rgb[ctg.impassable] = IMPASSABLE_RGB
    return rgb


def draw_costtogo(ax: Any, ctg: CostToGo, legend: bool = True) -> None:
    """Draw the grid into ``ax`` in world coordinates, with the goal, a colour bar and a legend."""
    ny, nx = ctg.values_m.shape
    x0, y0 = ctg.origin_xy
    c = ctg.cell_size_m
    ax.imshow(costtogo_rgb(ctg), origin="lower", extent=(x0, x0 + nx * c, y0, y0 + ny * c),
              interpolation="nearest")
    fin = np.isfinite(ctg.values_m)
    top = float(ctg.values_m[fin].max()) if fin.any() else 1.0
    sm = plt.cm.ScalarMappable(cmap="jet", norm=plt.Normalize(0, top))
    plt.colorbar(sm, ax=ax, fraction=0.03, pad=0.02, label="cost-to-go [m]")
    ax.plot([ctg.goal_xy[0]], [ctg.goal_xy[1]], "*", color="white", ms=14, mec="black")
    if legend:
        ax.legend(handles=[Patch(color=IMPASSABLE_RGB, label="impassable"),
                           Patch(color=UNREACHABLE_RGB, label="unreachable"),
                           Patch(color=(0.75, 0.75, 1.0), label="unknown (washed out)"),
                           Patch(color=STRADDLE_RGB, label="step over")],
                  loc="upper left", fontsize=7, framealpha=0.8)
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_aspect("equal")


def save_costtogo_png(ctg: CostToGo, path: str | Path, title: str = "",
                      start_xy: tuple[float, float] | None = None) -> None:
    """Write a Fig. 4-like PNG of ``ctg``."""
    ny, nx = ctg.values_m.shape
    sx, sy = nx * ctg.cell_size_m, ny * ctg.cell_size_m
    fig, ax = plt.subplots(figsize=(min(16.0, 4 + sx * 0.4), min(12.0, 2 + sy * 0.4)), dpi=110)
    draw_costtogo(ax, ctg)
    if start_xy is not None:
        ax.plot([start_xy[0]], [start_xy[1]], "o", color="white", ms=8, mec="black")
    if title:
        ax.set_title(title, fontsize=9)
    fig.tight_layout()
    with atomic_path(path) as tmp:
        fig.savefig(tmp, format="png")
    plt.close(fig)
