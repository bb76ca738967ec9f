"""Time importing the real floor plans in shared/data: grid, rectangle merge, world load and scene load.

Usage: ``.venv/bin/python scripts/bench_map_import.py [--repeat N] [--data DIR]``. Prints one line per map with
the median of N runs of each stage (the first run also compiles or loads the numba merge).
"""

from __future__ import annotations

import argparse
import statistics
import tempfile
import time
from pathlib import Path

import bipedsim  # noqa: F401  (imports pybullet quietly)
from bipedsim.maps.floorplan import load_map_grid
from bipedsim.world import load_world
from bipedsim.world.scene import BuildingScene

MAPS = ("rosmaps/willow-2010-02-18-0.10.yaml", "rosmaps/building_31.yaml", "rosmaps/stata_basement.yaml",
        "rosmaps/levine.yaml", "movingai/room-64-64-8.map", "movingai/8room_000.map")


def _data_dir(given: str | None) -> Path:
    if given:
        return Path(given)
    here = Path(__file__).resolve().parents[2] / "shared" / "data"
    return here if here.is_dir() else Path("/work/shared/data")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--data", default=None)
    args = ap.parse_args()
    data = _data_dir(args.data)
    load_map_grid(data / MAPS[-1]).rectangles()  # warm the numba cache
    print(f"{'map':34s} {'cells':>11s} {'boxes':>6s} {'grid s':>7s} {'merge s':>7s} {'world s':>7s} "
          f"{'scene s':>7s} bodies")
    with tempfile.TemporaryDirectory() as tmp:
        for name in MAPS:
            path = data / name
            kind = "ros_map" if path.suffix == ".yaml" else "movingai"
            world_file = Path(tmp) / f"{path.stem}.yaml"
            world_file.write_text(f"name: bench\nfloorplan: {{{kind}: {path}}}\n"
                                  "start: {position: [0.5, 0.5]}\ngoal: {position: [1.0, 1.0]}\n")
            t_grid, t_merge, t_world, t_scene = [], [], [], []
            for _ in range(args.repeat):
                t0 = time.perf_counter()
                grid = load_map_grid(path)
                t1 = time.perf_counter()
                rects = grid.rectangles()
                t2 = time.perf_counter()
                world = load_world(world_file)
                t3 = time.perf_counter()
                scene = BuildingScene.create(world)
                t4 = time.perf_counter()
                bodies = sum(len(b) for b in scene.static_bodies.values())
                scene.close()
                t_grid.append(t1 - t0)
                t_merge.append(t2 - t1)
                t_world.append(t3 - t2)
                t_scene.append(t4 - t3)
            ny, nx = grid.shape
            print(f"{path.name:34s} {f'{nx}x{ny}':>11s} {len(rects):6d} {statistics.median(t_grid):7.3f} "
                  f"{statistics.median(t_merge):7.3f} {statistics.median(t_world):7.3f} "
                  f"{statistics.median(t_scene):7.3f} {bodies}")


if __name__ == "__main__":
    main()
