"""Render a few frames of the kinematic biped stepping over a low box onto a step, to a PNG strip.

``python scripts/show_biped.py [--out runs/biped_strip.png] [--frames 8] [--size 320x400]`` uses PyBullet's
TinyRenderer (no display, no GPU). The scene: a floor, a 0.10 m box to step over and a 0.12 m platform.
"""

from __future__ import annotations

import argparse
import logging
from pathlib import Path

import imageio.v3 as iio
import numpy as np
import pybullet as p

from bipedsim.pbclient import connect
from bipedsim.robot.biped import BipedPose, KinematicBiped
from bipedsim.robot.spec import load_robot
from bipedsim.sensing.heightmap import SURFACE, HeightMap


def add_box(client: int, centre: tuple[float, float, float], half: tuple[float, float, float],
            rgba: tuple[float, float, float, float]) -> int:
    vis = p.createVisualShape(p.GEOM_BOX, halfExtents=half, rgbaColor=rgba, physicsClientId=client)
    return p.createMultiBody(0, -1, vis, basePosition=centre, physicsClientId=client)


def scene_heightmap(boxes: list[tuple[tuple[float, float, float], tuple[float, float, float]]]) -> HeightMap:
    hm = HeightMap.empty((4.0, 2.0), 0.02, origin_xy=(-1.0, -1.0))
    xs, ys = hm.cell_centers()
    gx, gy = np.meshgrid(xs, ys)
    for (cx, cy, cz), (hx, hy, hz) in boxes:
        inside = (np.abs(gx - cx) <= hx) & (np.abs(gy - cy) <= hy)
        hm.heights_m[inside] = np.maximum(hm.heights_m[inside], cz + hz)
    hm.state[:] = SURFACE
    return hm


def render(client: int, target: np.ndarray, width: int, height: int, yaw_deg: float) -> np.ndarray:
    view = p.computeViewMatrixFromYawPitchRoll(target.tolist(), 2.6, yaw_deg, -12.0, 0.0, 2,
                                               physicsClientId=client)
    proj = p.computeProjectionMatrixFOV(40.0, width / height, 0.05, 20.0, physicsClientId=client)
    img = p.getCameraImage(width, height, view, proj, renderer=p.ER_TINY_RENDERER, lightDirection=[1, -1, 2],
                           shadow=1, physicsClientId=client)
    rgba = np.asarray(img[2], dtype=np.uint8).reshape(height, width, 4)
    return rgba[:, :, :3].copy()


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default="runs/biped_strip.png")
    ap.add_argument("--frames", type=int, default=8, help="frames in the strip")
    ap.add_argument("--size", default="320x400", help="frame WIDTHxHEIGHT")
    ap.add_argument("--yaw", type=float, default=60.0, help="camera yaw [deg]")
    args = ap.parse_args()
    logging.basicConfig(level=logging.INFO, format="%(message)s")
    width, height = (int(v) for v in args.size.split("x"))

    client = connect()
    add_box(client, (1.0, 0.0, -0.01), (2.5, 1.5, 0.01), (0.80, 0.80, 0.78, 1.0))
    boxes = [((0.45, 0.09, 0.05), (0.04, 0.25, 0.05)), ((1.15, 0.0, 0.06), (0.25, 0.5, 0.06))]
    for centre, half in boxes:
        add_box(client, centre, half, (0.90, 0.45, 0.20, 1.0))
    hm = scene_heightmap(boxes)

    biped = KinematicBiped(client, load_robot("biped"))
    left, right = (0.0, 0.09, 0.0, 0.0), (0.2, -0.09, 0.0, 0.0)
    biped.set_stance(left, right)
    steps = [("right", left, (0.62, 0.09, 0.0, 0.0)),       # over the 0.10 m box
             ("left", right, (0.80, -0.09, 0.0, 0.0)),
             ("right", (0.62, 0.09, 0.0, 0.0), (1.05, 0.09, 0.12, 0.0)),  # up onto the platform
             ("left", (0.80, -0.09, 0.0, 0.0), (1.15, -0.09, 0.12, 0.0))]
    poses: list[BipedPose] = []
    for stance, a, b in steps:
        poses += biped.step_poses(stance, a, b, hm, n_frames=12)
    pick = np.linspace(0, len(poses) - 1, args.frames).round().astype(int)
    frames = []
    for i in pick:
        biped.apply(poses[i])
        target = poses[i].position_pelvis_in_world.copy()
        target[2] = 0.6
        frames.append(render(client, target, width, height, args.yaw))
    strip = np.concatenate(frames, axis=1)
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    iio.imwrite(args.out, strip)
    sensor, _ = biped.sensor_pose_in_world()
    logging.info("wrote %s (%d frames of %dx%d); sensor at %.3f m; min knee %.2f rad", args.out, len(frames),
                 width, height, sensor[2], min(min(q.joint_angles_rad["left_knee"],
                                                   q.joint_angles_rad["right_knee"]) for q in poses))


if __name__ == "__main__":
    main()
