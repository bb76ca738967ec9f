"""Benchmark the cost-to-go grid over a 20 m x 20 m region at 0.05 m (target: at most 30 ms on 2 cores).

Usage: python scripts/bench_costtogo.py [--world cluttered] [--cell 0.05] [--repeats 15] [--json]

Measures, on the world's ground-truth height map (0.02 m) over the region (0, 0, 20, 20):
  * full: terrain classification at the map's resolution + coarsening + Dijkstra (a new map);
  * dijkstra: a new goal on an unchanged map (terrain classes reused; the usual step-cycle case);
  * window: one small fuse (a 0.2 m box) then the same goal (the fine layer re-derives near it, then Dijkstra).
Medians of ``--repeats`` runs after one warm-up (numba compile excluded).
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import statistics
import time

import numpy as np

from bipedsim.planning.costtogo import CostToGoConfig, CostToGoPlanner
from bipedsim.robot.spec import load_robot
from bipedsim.sensing.ground_truth import ground_truth_heightmap
from bipedsim.world import load_world
from bipedsim.world.scene import BuildingScene

REGION = (0.0, 0.0, 20.0, 20.0)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--world", default="cluttered")
    ap.add_argument("--cell", type=float, default=0.05)
    ap.add_argument("--repeats", type=int, default=15)
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args()
    world = load_world(args.world)
    with BuildingScene.create(world) as scene:
        hm = ground_truth_heightmap(scene)
    robot = load_robot("biped")
    cfg = CostToGoConfig(cell_size_m=args.cell)
    goals = [(18.5, 18.5), (1.5, 18.5), (18.5, 1.5), (10.5, 10.5)]
    planner = CostToGoPlanner(robot, cfg)
    ctg = planner.compute(hm, goals[0], REGION)  # warm-up / compile
    full, dij, win = [], [], []
    rng = np.random.default_rng(0)
    for i in range(args.repeats):
        p = CostToGoPlanner(robot, cfg)
        t = time.perf_counter()
        ctg = p.compute(hm, goals[0], REGION)
        full.append(time.perf_counter() - t)
        t = time.perf_counter()
        p.compute(hm, goals[1 + i % 3], REGION)
        dij.append(time.perf_counter() - t)
        x, y = rng.uniform(2, 18, 2)
        pts = np.array([[x + 0.02 * a, y + 0.02 * b, 0.5] for a in range(10) for b in range(10)])
        hm.fuse(pts, np.ones(len(pts), bool))
        t = time.perf_counter()
        p.compute(hm, goals[1 + i % 3], REGION)
        win.append(time.perf_counter() - t)
    ny, nx = ctg.values_m.shape
    out = {
        "world": world.name, "platform": platform.platform(), "cpus": os.cpu_count(),
        "region_m": REGION, "cell_size_m": args.cell, "grid": [ny, nx], "cells": ny * nx,
        "fine_map": list(hm.shape), "fine_cell_m": hm.cell_size_m,
        "full_ms_median": 1e3 * statistics.median(full),
        "dijkstra_ms_median": 1e3 * statistics.median(dij),
        "window_ms_median": 1e3 * statistics.median(win),
        "reachable_cells": int(np.isfinite(ctg.values_m).sum()),
    }
    if args.json:
        print(json.dumps(out))
        return
    print(f"cost-to-go on {world.name}: region {REGION} m at {args.cell} m -> grid {nx} x {ny} = {ny * nx} cells "
          f"(fine map {hm.shape[1]} x {hm.shape[0]} at {hm.cell_size_m} m)")
    print(f"  full (classify + Dijkstra): median {out['full_ms_median']:.1f} ms")
    print(f"  new goal, same map (Dijkstra): median {out['dijkstra_ms_median']:.1f} ms")
    print(f"  one fuse, layer update + Dijkstra: median {out['window_ms_median']:.1f} ms")
    print("  target: <= 30 ms")


if __name__ == "__main__":
    main()
