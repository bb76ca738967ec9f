"""``bipedsim plan``: a full-knowledge footstep plan from a world's start to its goal."""

from __future__ import annotations

import argparse
import logging
import math
from pathlib import Path
from typing import Any

from bipedsim.commands.common import out_dir, positive_float, positive_int

NAME = "plan"
HELP = "Plan footsteps with full knowledge (ground-truth height map) from the world's start to its goal."

log = logging.getLogger(__name__)



def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("world", help="world YAML file or bundled world name (e.g. terrain)")
    p.add_argument("--heuristic", choices=("euclidean", "costtogo"), default="euclidean",
                   help="footstep heuristic: straight-line distance or the mid tier's cost-to-go grid")
    p.add_argument("--budget", type=positive_float, default=30.0, help="planning budget [s]")
    p.add_argument("--max-expansions", type=positive_int, default=20_000_000, help="expansion cap")
    p.add_argument("--weight", type=float, default=None, help="heuristic weight (default: the planner's)")
    p.add_argument("--anytime-weight", type=float, default=None, metavar="W",
                   help="anytime search (ARA*): first weight W, lowered to --weight while the budget lasts; the "
                        "report's epsilon is the bound reached")
    p.add_argument("--robot", default="biped", help="robot description YAML or bundled name")
    p.add_argument("--out", default=None, help="output folder (default: runs/plan-<world>)")


def main(args: argparse.Namespace) -> int:
    import time

    import bipedsim
    from bipedsim.atomic import write_json_atomic
    from bipedsim.robot.spec import load_robot

    t0 = time.perf_counter()
    world = bipedsim.load_world(args.world)
    load_s = time.perf_counter() - t0
    robot = load_robot(args.robot)
    directory = out_dir(args.out, f"runs/plan-{world.name}")
    result = bipedsim.plan(world, heuristic=args.heuristic, budget_s=args.budget, max_expansions=args.max_expansions,
                           heuristic_weight=args.weight, robot=robot, anytime_weight=args.anytime_weight,
                           load_s=load_s)
    plan = result.plan
    write_json_atomic(directory / "report.json", result.to_dict())
    _figure(result.heightmap, plan, robot, directory / "plan.png", f"{world.name}: {plan.status.value}, "
            f"{plan.steps} steps, {plan.expansions} expansions, {plan.elapsed_s:.2f} s ({args.heuristic})",
            result.goal_xy)
    eps = "" if plan.epsilon is None else f", epsilon {plan.epsilon:.3f}"
    print(f"{plan.status.value}: {plan.steps} steps, {plan.path_length_m:.2f} m, {plan.expansions} expansions{eps}; "
          f"load {result.load_s:.3f} s, map {result.map_s:.3f} s, heuristic {result.heuristic_s:.3f} s, "
          f"search {plan.elapsed_s:.3f} s")
    print(f"wrote {directory / 'report.json'} and {directory / 'plan.png'}")
    return 0 if plan.reached_goal else 1


LEFT_RGB = (0.15, 0.35, 0.95)
RIGHT_RGB = (0.95, 0.55, 0.1)


def _figure(hm: Any, plan: Any, robot: Any, path: Path, title: str, goal: tuple[float, float]) -> None:
    """The height map from above with every foothold drawn as its sole rectangle (start feet hatched)."""
    from matplotlib.patches import Polygon

    from bipedsim.atomic import atomic_path
    from bipedsim.render.figures import draw_heightmap, plt

    sx, sy = hm.size_xy
    fig, ax = plt.subplots(figsize=(min(16.0, 3 + sx * 0.6), min(12.0, 1.5 + sy * 0.6)), dpi=110)
    draw_heightmap(ax, hm)
    half_l, half_w = robot.foot_length_m / 2, robot.foot_width_m / 2
    feet = [(f, True) for f in (plan.start.left, plan.start.right)] + [(f, False) for f in plan.footholds]
    for f, is_start in feet:
        c, s = math.cos(f.yaw_rad), math.sin(f.yaw_rad)
        corners = [(f.x_m + c * u - s * v, f.y_m + s * u + c * v)
                   for u, v in ((half_l, half_w), (-half_l, half_w), (-half_l, -half_w), (half_l, -half_w))]
        colour = LEFT_RGB if f.side == "left" else RIGHT_RGB
        ax.add_patch(Polygon(corners, closed=True, facecolor=colour, edgecolor="black", linewidth=0.4,
                             alpha=0.85, hatch="///" if is_start else None))
    mids = plan.midpoints_xy()
    ax.plot(mids[:, 0], mids[:, 1], "-", color="white", lw=0.6, alpha=0.8)
    ax.plot([goal[0]], [goal[1]], "*", color="gold", ms=14, mec="black")
    ax.set_title(title + "\n(left feet blue, right feet orange, start hatched)", fontsize=9)
    fig.tight_layout()
    with atomic_path(path) as tmp:
        fig.savefig(tmp, format="png")
    plt.close(fig)
