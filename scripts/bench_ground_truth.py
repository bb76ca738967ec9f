"""Benchmark the ground-truth height map: raycast (the reference) against geometry, side by side.

Usage: python scripts/bench_ground_truth.py [WORLD ...] [--cell 0.02] [--repeats 3] [--raycast-repeats 1] [--json]

For each world (bundled name or YAML file; default office, cluttered, rough_terrain) prints the median build
time of each method at ``--cell`` (the geometric one after one warm-up call, so numba's compile or cache load
is excluded; the scene build is not counted for the raycast), the cells, the cells where the two maps differ and
how many of the cells lie on a footprint's boundary (:func:`bipedsim.sensing.geometry_truth.boundary_cells`),
and the load average.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import time

import numpy as np

from bipedsim.sensing.geometry_truth import boundary_cells, geometric_heightmap
from bipedsim.sensing.ground_truth import ground_truth_heightmap
from bipedsim.world import load_world
from bipedsim.world.scene import BuildingScene


def _median_s(fn, repeats: int) -> tuple[float, object]:  # type: ignore[no-untyped-def]
    times, out = [], None
    for _ in range(repeats):
        t = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t)
    return statistics.median(times), out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("worlds", nargs="*", default=["office", "cluttered", "rough_terrain"])
    ap.add_argument("--cell", type=float, default=0.02)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--raycast-repeats", type=int, default=1)
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args()
    rows = []
    for name in args.worlds:
        world = load_world(name)
        geometric_heightmap(world, args.cell)  # warm-up
        geo_s, geo = _median_s(lambda w=world: geometric_heightmap(w, args.cell), args.repeats)
        with BuildingScene.create(world, visuals=False) as scene:
            ray_s, ray = _median_s(lambda s=scene: ground_truth_heightmap(s, args.cell, method="raycast"),
                                   args.raycast_repeats)
        edge = boundary_cells(world, geo.frame)  # type: ignore[attr-defined]
        differ = (geo.state != ray.state) | (  # type: ignore[attr-defined]
            np.abs(geo.heights_m.astype(np.float64) - ray.heights_m) > 1e-5)  # type: ignore[attr-defined]
        rows.append({"world": world.name, "cells": int(edge.size), "raycast_s": ray_s, "geometry_s": geo_s,
                     "differ": int(differ.sum()), "differ_off_boundary": int((differ & ~edge).sum()),
                     "boundary": int(edge.sum())})
    load = os.getloadavg()
    if args.json:
        print(json.dumps({"cell_size_m": args.cell, "load_avg": load, "worlds": rows}, indent=1))
        return
    print(f"ground truth at {args.cell:g} m; load average {load[0]:.2f} {load[1]:.2f} {load[2]:.2f}")
    print(f"{'world':26s} {'cells':>9s} {'raycast s':>10s} {'geometry s':>11s} {'speed-up':>9s} "
          f"{'differ':>7s} {'off edge':>8s} {'edge cells':>10s}")
    for r in rows:
        print(f"{r['world']:26s} {r['cells']:9d} {r['raycast_s']:10.3f} {r['geometry_s']:11.4f} "
              f"{r['raycast_s'] / r['geometry_s']:8.0f}x {r['differ']:7d} {r['differ_off_boundary']:8d} "
              f"{r['boundary']:10d}")


if __name__ == "__main__":
    main()
