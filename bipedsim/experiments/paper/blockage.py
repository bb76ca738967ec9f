"""What Figs. 10 and 11 share: a bundled world whose halls crates block, run blind and knowing the blockage.

The bundled worlds ``blocked_hallway`` and ``double_blocked`` close hall ``h`` with the crates
``crates_<h>_0`` and ``crates_<h>_1`` on the graph edges ``w<h>-m<h>`` and ``m<h>-e<h>``. The comparison world
knows the blockage: walls where the crates stand and no graph edges through them.
"""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from bipedsim.experiments import world_variants as wv  # noqa: E402
from bipedsim.experiments.paper.drawing import blocked_lines, draw_path, draw_world, endpoints, run_xy, save  # noqa: E402
from bipedsim.experiments.paper.runs import PaperRuns, Report  # noqa: E402
from bipedsim.world import World  # noqa: E402


def blind_run(name: str) -> str:
    """The run key of world ``name`` with the blockage unknown."""
    return f"{name}/blind"


def known_run(name: str) -> str:
    """The run key of world ``name`` knowing the blockage."""
    return f"{name}/known"


def add_blockage_runs(runs: PaperRuns, name: str, blocked_halls: list[int]) -> None:
    """The bundled world ``name`` run blind, and its variant knowing that ``blocked_halls`` are closed."""
    runs.bundled(name)
    runs.run(blind_run(name), name)
    ids = [f"crates_{h}_{k}" for h in blocked_halls for k in (0, 1)]
    edges = [e for h in blocked_halls for e in ((f"w{h}", f"m{h}"), (f"m{h}", f"e{h}"))]
    known = runs.world(f"{name}_known", wv.with_known_blockage(wv.world_document(name), f"{name}_known", ids, edges))
    runs.run(known_run(name), known)


def blocked_figure(out: Path, name: str, world: World, blind: Report | None, known: Report | None,
                   title: str) -> None:
    """``out/<name>.png``: both runs' paths over the world, the blind run's replans and blocked edges."""
    sx, sy = world.size_xy
    fig, ax = plt.subplots(figsize=(min(12, 1 + sx * 0.35), min(8, 1.5 + sy * 0.35)))
    draw_world(ax, world, blind["graph"] if blind else None)
    draw_path(ax, run_xy(known), "tab:blue", "knew the blockage")
    draw_path(ax, run_xy(blind), "tab:red", "executed (blockage unknown)")
    if blind:
        blocked_lines(ax, blind)
    endpoints(ax, world)
    ax.legend(loc="lower center", fontsize=8, ncol=3)
    ax.set_title(title, fontsize=9)
    save(fig, out / f"{name}.png")
