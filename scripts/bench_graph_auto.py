"""Time ``graph: auto`` generation and route planning: office, and an 80 m x 96 m building of 2 x 4 tiled offices.

Prints median times over a few repeats (the machine is shared: quote medians).
"""

from __future__ import annotations

import dataclasses
import statistics
import time

from bipedsim.planning.route import AutoGraphConfig, RouteGraph, RoutePlanner, graph_from_world
from bipedsim.world import Wall, World, load_world


def tiled(world: World, nx_: int, ny_: int) -> World:
    sx, sy = world.size_xy
    walls = [Wall((w.start_xy[0] + i * sx, w.start_xy[1] + j * sy), (w.end_xy[0] + i * sx, w.end_xy[1] + j * sy),
                  w.thickness_m, w.height_m) for i in range(nx_) for j in range(ny_) for w in world.walls]
    return dataclasses.replace(world, name=f"{world.name}x{nx_}x{ny_}", size_xy=(sx * nx_, sy * ny_),
                               walls=tuple(walls))


def median_s(fn: object, repeats: int) -> float:
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()  # type: ignore[operator]
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def main() -> None:
    office = load_world("office")
    big = tiled(office, 2, 4)
    big = dataclasses.replace(big, goal=dataclasses.replace(big.goal, position_xy=(77.6, 90.0)))
    for world, cells, repeats in ((office, 0.05, 5), (office, 0.1, 5), (big, 0.05, 3), (big, 0.1, 3)):
        cfg = AutoGraphConfig(cell_size_m=cells)
        t = median_s(lambda w=world, c=cfg: graph_from_world(w, c), repeats)
        graph = RouteGraph.from_spec(graph_from_world(world, cfg).to_spec(), generated=True)
        planner = RoutePlanner(world, graph=graph)
        tp = median_s(lambda p=planner, w=world: p.plan(w.start.position_xy, w.goal.position_xy), repeats)
        print(f"{world.name:14s} {world.size_xy[0]:.0f} x {world.size_xy[1]:.0f} m  cell {cells:.2f} m: "
              f"generate {t * 1000:7.0f} ms  ({graph.graph.number_of_nodes()} vertices)  "
              f"plan {tp * 1000:6.1f} ms")


if __name__ == "__main__":
    main()
