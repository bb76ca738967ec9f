"""``bipedsim plan``: a full-knowledge footstep plan from a world's start to its goal."""

from __future__ import annotations

import argparse
import logging

from bipedsim.commands.common import out_dir, positive_float, positive_int

NAME = "plan"
HELP = "Plan footsteps with full knowledge (ground-truth height map) from the world's start to its goal."

log = logging.getLogger(__name__)



def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("world", help="world YAML file or bundled world name (e.g. terrain)")
    p.add_argument("--heuristic", choices=("costtogo", "euclidean"), default="costtogo",
                   help="footstep heuristic: the mid tier's cost-to-go grid, or the straight-line baseline")
    p.add_argument("--budget", type=positive_float, default=30.0, help="planning budget [s]")
    p.add_argument("--max-expansions", type=positive_int, default=20_000_000, help="expansion cap")
    p.add_argument("--weight", type=float, default=None, help="heuristic weight (default: the planner's)")
    p.add_argument("--anytime-weight", type=float, default=None, metavar="W",
                   help="anytime search (ARA*): first weight W, lowered to --weight while the budget lasts; the "
                        "report's epsilon is the bound reached")
    p.add_argument("--whole-map", action="store_true",
                   help="let the footstep search use the whole map (default: only the region of the routes from start "
                        "to goal, unless the plan made there is incomplete or comes near its border)")
    picture = p.add_mutually_exclusive_group()
    picture.add_argument("--figure", action="store_true",
                         help="write plan.png as the annotated figure (axes, colour bar, legend; slower) instead of "
                              "the map with the plan drawn in")
    picture.add_argument("--no-picture", action="store_true", help="write no plan.png")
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
                           load_s=load_s, whole_map=args.whole_map)
    plan = result.plan
    write_json_atomic(directory / "report.json", result.to_dict())
    written = [directory / "report.json"]
    if not args.no_picture:
        shown = result.heightmap  # the picture shows the part of the map the search used
        if result.region is not None and not result.region.whole:
            shown = shown.window(shown.frame.box_overlapping(*result.region.rect_xy))
        picture = directory / "plan.png"
        if args.figure:
            from bipedsim.render.plan_figure import save_plan_png

            save_plan_png(shown, plan, robot.foot_length_m, robot.foot_width_m, picture,
                          f"{world.name}: {plan.status.value}, {plan.steps} steps, {plan.expansions} expansions, "
                          f"{plan.elapsed_s:.2f} s ({args.heuristic} heuristic)", result.goal_xy)
        else:
            from bipedsim.render.plan_raster import save_plan_raster_png

            save_plan_raster_png(shown, plan, robot.foot_length_m, robot.foot_width_m, picture, result.goal_xy)
        written.append(picture)
    eps = "" if plan.epsilon is None else f", epsilon {plan.epsilon:.3f}"
    print(f"{plan.status.value}: {plan.steps} steps, {plan.path_length_m:.2f} m, {plan.expansions} expansions{eps}; "
          f"load {result.load_s:.3f} s, map {result.map_s:.3f} s, heuristic {result.heuristic_s:.3f} s, "
          f"search {plan.elapsed_s:.3f} s")
    print("wrote " + " and ".join(str(p) for p in written))
    return 0 if plan.reached_goal else 1
