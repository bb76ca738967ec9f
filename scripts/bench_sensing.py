"""Benchmark the raycast sensing: rays per second, time per default scan, ground-truth map build time.

Usage: python scripts/bench_sensing.py [--world office] [--repeats 15] [--json]
Target on a 2-core machine: at least 1 million rays per second (PyBullet numThreads=0, batches < 16,384 rays).
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import statistics
import time

import numpy as np

import bipedsim  # noqa: F401
from bipedsim.sensing.ground_truth import ground_truth_heightmap
from bipedsim.sensing.heightmap import HeightMap
from bipedsim.sensing.raycast import RaycastSensor, SensorConfig, fuse_scan
from bipedsim.sensing.rays import MAX_RAYS_PER_BATCH, cast_rays
from bipedsim.world import load_world
from bipedsim.world.scene import BuildingScene


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--world", default="office")
    ap.add_argument("--repeats", type=int, default=15)
    ap.add_argument("--json", action="store_true", help="print one JSON object instead of text")
    args = ap.parse_args()
    world = load_world(args.world)
    out: dict[str, object] = {"world": world.name, "platform": platform.platform(), "cpus": os.cpu_count()}
    with BuildingScene.create(world) as scene:
        rng = np.random.default_rng(0)
        n = MAX_RAYS_PER_BATCH * 8
        a = np.column_stack([rng.uniform(0, world.size_xy[0], n), rng.uniform(0, world.size_xy[1], n),
                             np.full(n, 1.2)])
        b = a + rng.normal(size=(n, 3)) * 2.0
        cast_rays(scene.client, a[:1000], b[:1000])
        rates = []
        for _ in range(args.repeats):
            t = time.perf_counter()
            cast_rays(scene.client, a, b)
            rates.append(n / (time.perf_counter() - t))
        out["rays_per_s_median"] = statistics.median(rates)

        sensor = RaycastSensor(scene.client, SensorConfig())
        hm = HeightMap.empty(world.size_xy, 0.02)
        x, y = world.start.position_xy
        yaw = world.start.yaw_rad
        sensor.sense_into(hm, x, y, yaw)
        scan_ms, fuse_ms = [], []
        for i in range(args.repeats):
            t = time.perf_counter()
            scan = sensor.scan(x, y, yaw + 0.01 * i)
            t1 = time.perf_counter()
            fuse_scan(hm, scan)
            t2 = time.perf_counter()
            scan_ms.append((t1 - t) * 1e3)
            fuse_ms.append((t2 - t1) * 1e3)
        out["rays_per_scan"] = sensor.rays_per_scan
        out["scan_ms_median"] = statistics.median(scan_ms)
        out["fuse_ms_median"] = statistics.median(fuse_ms)

        gt_s = []
        for _ in range(3):
            t = time.perf_counter()
            gt = ground_truth_heightmap(scene, 0.02)
            gt_s.append(time.perf_counter() - t)
        out["ground_truth_cells"] = int(gt.heights_m.size)
        out["ground_truth_s_median"] = statistics.median(gt_s)
    if args.json:
        print(json.dumps(out, indent=1))
        return
    print(f"machine: {out['platform']}, {out['cpus']} CPUs; world {world.name}")
    print(f"raycast throughput: {out['rays_per_s_median'] / 1e6:.2f} M rays/s (median of {args.repeats} x {n} rays)")
    print(f"default scan: {out['rays_per_scan']} rays, cast {out['scan_ms_median']:.1f} ms, "
          f"carve + fuse {out['fuse_ms_median']:.1f} ms (medians)")
    print(f"ground truth (geometry) at 0.02 m: {out['ground_truth_cells']} cells in "
          f"{out['ground_truth_s_median']:.3f} s (median)")


if __name__ == "__main__":
    main()
