"""``bipedsim sense``: one raycast scan from a pose, written as a PNG of the sensed height map."""

from __future__ import annotations

import argparse
import math
import time

import numpy as np

from bipedsim.commands.common import nonneg_float, out_dir, parse_pose, positive_float
from bipedsim.errors import OptionsError

NAME = "sense"
HELP = "Cast one sensor scan from a pose and write a PNG of the sensed height map."


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("world", help="world YAML file or bundled world name (e.g. office)")
    p.add_argument("--at", type=parse_pose, default=None, metavar="X,Y,YAW",
                   help="robot pose [m, m, rad]; default: the world's start pose")
    p.add_argument("--out", default=None, help="output folder (default: runs/sense-<world>)")
    p.add_argument("--cell-size", type=positive_float, default=0.02, help="height map cell size [m]")
    p.add_argument("--range", type=positive_float, default=4.0, help="sensor range [m]")
    p.add_argument("--resolution-deg", type=positive_float, default=1.0, help="angle between rays [deg]")
    p.add_argument("--hfov-deg", type=positive_float, default=120.0, help="horizontal field of view [deg]")
    p.add_argument("--vfov-deg", type=positive_float, default=90.0, help="vertical field of view [deg]")
    p.add_argument("--noise", type=nonneg_float, default=0.0, help="Gaussian range noise std [m]")
    p.add_argument("--dropout", type=nonneg_float, default=0.0, help="probability a ray returns nothing")
    p.add_argument("--seed", type=int, default=0, help="seed for noise and dropout")


def main(args: argparse.Namespace) -> int:
    from bipedsim.render.figures import save_heightmap_png
    from bipedsim.sensing.heightmap import HeightMap
    from bipedsim.sensing.raycast import RaycastSensor, SensorConfig
    from bipedsim.world import load_world
    from bipedsim.world.scene import BuildingScene

    world = load_world(args.world)
    x, y, yaw = args.at if args.at is not None else (*world.start.position_xy, world.start.yaw_rad)
    if not (0 <= x <= world.size_xy[0] and 0 <= y <= world.size_xy[1]):
        raise OptionsError(f"--at {x:g},{y:g}: outside the building (0, 0)..{world.size_xy}")
    config = SensorConfig(range_m=args.range, resolution_rad=math.radians(args.resolution_deg),
                          hfov_rad=math.radians(args.hfov_deg), vfov_rad=math.radians(args.vfov_deg),
                          noise_std_m=args.noise, dropout=args.dropout)
    directory = out_dir(args.out, f"runs/sense-{world.name}")
    with BuildingScene.create(world, visuals=False) as scene:
        sensor = RaycastSensor(scene.client, config)
        hm = HeightMap.empty(world.size_xy, args.cell_size)
        t0 = time.perf_counter()
        scan = sensor.sense_into(hm, x, y, yaw, rng=np.random.default_rng(args.seed))
        dt = time.perf_counter() - t0
    png = directory / "sensed.png"
    save_heightmap_png(hm, png, title=f"{world.name}: one scan from ({x:.2f}, {y:.2f}, {yaw:.2f} rad)",
                       robot_pose=(x, y, yaw), world=world)
    print(f"rays cast: {scan.rays_cast}  hits: {len(scan.points_xyz)}  cells known: {int(hm.known.sum())}"
          f"  cells seen from the side: {int((hm.seen & ~hm.known).sum())}  time: {dt * 1000:.1f} ms")
    print(f"wrote {png}")
    return 0
