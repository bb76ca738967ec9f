"""Time and memory of each setup step of a run on one world, without stepping.

Usage: ``python scripts/bench_setup.py WORLD [--body-radius M]`` (a bundled world name or a world file), or
``python scripts/bench_setup.py MAP.scen --map MAP.map [--cell-size 1] [--min-optimal 20]``: the world of the
first MovingAI scenario with an optimal length of at least ``--min-optimal`` m, as ``bipedsim scenarios`` makes it.

Steps, in the order a run takes them: load the world file, build the PyBullet scene (collision shapes only),
generate the route graph (``graph: auto``), the route planner (narrow edges dropped against the body
clearance raster, wall visibility), the start/goal check on the clearance raster, and the first route (floor
geodesic links). Per step: wall-clock seconds and the process's peak resident memory after it (MB); with
``--alloc`` also the peak of memory the step allocated through Python and numpy (tracemalloc, MB; PyBullet's own
memory is not seen), which slows Python-heavy steps several times: take times from a run without it. Quote the
load average beside the times: the machine may be shared.
"""

from __future__ import annotations

import argparse
import resource
import time
import tracemalloc
from collections.abc import Callable
from typing import Any

#: Whether :func:`_measured` traces allocations (``--alloc``).
TRACE = False


def _measured(name: str, fn: Callable[[], Any], rows: list[tuple[str, float, float, float]]) -> Any:
    if TRACE:
        tracemalloc.start()
    t0 = time.perf_counter()
    out = fn()
    dt = time.perf_counter() - t0
    peak = float("nan")
    if TRACE:
        _, peak = tracemalloc.get_traced_memory()
        tracemalloc.stop()
    rss = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0
    rows.append((name, dt, peak / 1e6, rss))
    return out


def _scenario_world(scen: str, amap: str, cell_size_m: float, min_optimal_m: float) -> Any:
    """The world of the first scenario of ``scen`` with an optimal length of at least ``min_optimal_m``."""
    from bipedsim.maps.movingai import read_movingai_map, read_scenarios
    from bipedsim.maps.scenario_world import ScenarioMap

    chosen = next(s for s in read_scenarios(scen) if s.optimal_length * cell_size_m >= min_optimal_m - 1e-9)
    return ScenarioMap(read_movingai_map(amap), cell_size_m).world(chosen)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("world", help="bundled world name or world file (or a MovingAI .scen file, with --map)")
    ap.add_argument("--map", default=None, help="the MovingAI .map file of the .scen file given as WORLD")
    ap.add_argument("--cell-size", type=float, default=1.0, help="MovingAI: metres per cell")
    ap.add_argument("--min-optimal", type=float, default=0.0, help="MovingAI: least optimal length [m]")
    ap.add_argument("--body-radius", type=float, default=None,
                    help="body clearance radius [m] (default: the biped's, as a run uses)")
    ap.add_argument("--alloc", action="store_true", help="also trace each step's allocations (slower)")
    args = ap.parse_args()
    global TRACE
    TRACE = args.alloc

    from bipedsim.execution.options import RunOptions
    from bipedsim.planning.costtogo import CostToGoPlanner
    from bipedsim.planning.route import RouteGraph, RoutePlanner
    from bipedsim.robot.spec import load_robot
    from bipedsim.world import load_world
    from bipedsim.world.scene import BuildingScene

    o = RunOptions()
    radius = args.body_radius
    if radius is None:
        radius = CostToGoPlanner(load_robot(o.robot), o.costtogo).classifier.body_radius_m
    rows: list[tuple[str, float, float, float]] = []
    if args.map is None:
        world = _measured("world load", lambda: load_world(args.world), rows)
    else:
        world = _measured("world load", lambda: _scenario_world(args.world, args.map, args.cell_size,
                                                                args.min_optimal), rows)
    scene = _measured("scene build", lambda: BuildingScene.create(world, visuals=False), rows)
    graph = _measured("route graph", lambda: RouteGraph.from_world(world), rows)
    routes = _measured("route planner", lambda: RoutePlanner(world, o.route, graph=graph, body_radius_m=radius), rows)
    start, goal = world.start.position_xy, world.goal.position_xy
    problem = _measured("start/goal check", lambda: routes.endpoint_problem(start, goal), rows)
    route = _measured("first route", lambda: routes.plan(start, goal), rows)
    scene.close()
    print(f"{world.name}: {world.size_xy[0]:g} x {world.size_xy[1]:g} m, {len(world.walls)} walls, "
          f"graph {graph.graph.number_of_nodes()} vertices / {graph.graph.number_of_edges()} edges, "
          f"{len(routes.narrow_edges)} narrow edges dropped, body radius {radius:.3f} m")
    print(f"start/goal check: {problem.message if problem else 'ok'}")
    length = getattr(route, "length_m", None)
    print(f"first route: {type(route).__name__}" + (f", {length:.1f} m, {len(route.vertices)} vertices"
                                                    if length is not None else ""))
    print(f"{'step':18s} {'s':>7s} {'alloc MB':>9s} {'RSS MB':>7s}")
    for name, dt, peak, rss in rows:
        print(f"{name:18s} {dt:7.2f} {peak:9.1f} {rss:7.0f}")


if __name__ == "__main__":
    main()
