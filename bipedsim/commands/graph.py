"""``bipedsim graph``: draw the floor plan with its route graph (and the generated one) and the route."""

from __future__ import annotations

import argparse
import time

from bipedsim import limits
from bipedsim.commands.common import out_dir, positive_float

NAME = "graph"
HELP = "Draw the floor plan with the route graph and the start-goal route; writes graph.png."


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("world", help="world YAML file or bundled world name (e.g. office)")
    p.add_argument("--out", default=None, help="output folder (default: runs/graph-<world>)")
    p.add_argument("--auto", action="store_true",
                   help="draw only the graph generated from the walls, even when the world has an explicit one")
    p.add_argument("--cell-size", type=positive_float, default=None,
                   help="raster cell size for graph generation [m] (default: 0.05, coarser on a floor of more than "
                        "4 M such cells, at 4 M cells; a size given here is used as given, up to the map cell "
                        "limit)")
    p.add_argument("--linking", choices=("geodesic", "los", "nearest"), default="geodesic",
                   help="start/goal linking: k nearest along the floor, k nearest in line of sight, or the paper's "
                        "nearest vertex")
    p.add_argument("--body-radius", type=float, default=None, metavar="M",
                   help="body clearance: edges whose passage is narrower than the body are left out and listed "
                        "(default: the robot's body radius; 0: the walls-only plan)")


def main(args: argparse.Namespace) -> int:
    from bipedsim.planning.route import (
        AutoGraphConfig,
        NoRoute,
        Route,
        RouteConfig,
        RouteGraph,
        RoutePlanner,
        graph_from_world,
    )
    from bipedsim.render.graph_figure import GraphPanel, save_graph_png
    from bipedsim.robot.spec import load_robot
    from bipedsim.world import load_world

    world = load_world(args.world)
    body_radius_m = load_robot().body_radius_m if args.body_radius is None else max(0.0, args.body_radius)
    directory = out_dir(args.out, f"runs/graph-{world.name}")
    config = RouteConfig(linking=args.linking)
    t0 = time.perf_counter()
    # a cell size given is used as given (the map cell limit refuses too many cells); the default one coarsens
    auto_config = (AutoGraphConfig() if args.cell_size is None else
                   AutoGraphConfig(cell_size_m=args.cell_size, max_cells=int(limits.MAP_CELLS.value)))
    auto = graph_from_world(world, auto_config)
    cell_m = auto_config.cell_for(world.size_xy)
    gen_s = time.perf_counter() - t0
    graphs: list[tuple[str, RouteGraph, dict[str, str] | None]] = []
    if not world.graph.auto and not args.auto:
        graphs.append(("explicit graph", RouteGraph.from_spec(world.graph), None))
    graphs.append((f"generated graph (cell {cell_m:g} m)",
                   RouteGraph.from_spec(auto.to_spec(), generated=True), auto.kinds))
    panels = []
    status = 0
    for title, graph, kinds in graphs:
        planner = RoutePlanner(world, config, graph=graph, body_radius_m=body_radius_m)
        for u, v, width_m in planner.narrow_edges:
            print(f"{title}: edge {u} - {v} left out: its passage is {width_m:.2f} m wide, narrower than the "
                  f"body ({2 * body_radius_m:.2f} m)")
        graph = planner.graph
        problem = planner.endpoint_problem(world.start.position_xy, world.goal.position_xy)
        if problem is not None:
            status = 1
            print(f"{title}: {problem.failure}: {problem.message}")
        result = planner.plan(world.start.position_xy, world.goal.position_xy)
        route = result if isinstance(result, Route) else None
        panels.append(GraphPanel(title, graph, route, kinds))
        n_v, n_e = graph.graph.number_of_nodes(), graph.graph.number_of_edges()
        if isinstance(result, NoRoute):
            status = 1
            print(f"{title}: {n_v} vertices, {n_e} edges; no route: {result.reason}")
        else:
            print(f"{title}: {n_v} vertices, {n_e} edges; route {result.length_m:.2f} m via "
                  f"{' '.join(result.vertices)}")
    print(f"graph generation: {gen_s * 1000:.0f} ms")
    png = directory / "graph.png"
    save_graph_png(world, panels, png)
    print(f"wrote {png}")
    return status
