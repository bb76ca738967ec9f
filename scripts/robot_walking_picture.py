"""One picture of a robot walking a run's footholds, with the rays of its sensor: for the README and the manual.

Reads ``RUN_DIR/report.json`` (written by ``bipedsim run``), builds the run's world, replays the executed
footholds up to ``--step`` with the run's robot, and renders the middle of that step (the swing foot in the
air) with PyBullet's TinyRenderer (no display, no GPU). The run's sensor fan (its default sensor settings,
facing the stance's heading) is cast from the robot's sensor link where it is in that pose, and every
``--ray-stride``-th ray that hit is drawn to its hit as a thin yellow rod; the sensor link is a red dot.

Usage::

    bipedsim run office --robot g1 --max-steps 24 --budget-expansions 20000 --out runs/g1-office
    python scripts/robot_walking_picture.py runs/g1-office --step 15 --ray-stride 120 --camera 2.3,300,-25 \
        --out docs/images/g1_walking.png       # the picture in the README (seen from behind, on the left)
"""

from __future__ import annotations

import argparse
import json
import math
from pathlib import Path

import numpy as np
import pybullet as p
from PIL import Image

from bipedsim.execution.executive import robot_sensor_config
from bipedsim.execution.options import RunOptions
from bipedsim.robot.biped import KinematicBiped
from bipedsim.robot.footpose import FootPose
from bipedsim.robot.spec import load_robot
from bipedsim.sensing.raycast import RaycastSensor
from bipedsim.world import load_world
from bipedsim.world.scene import BuildingScene


def rod(client: int, a: np.ndarray, b: np.ndarray, radius_m: float, rgba: tuple[float, ...]) -> None:
    """A visual-only cylinder from ``a`` (3,) to ``b`` (3,) [m]."""
    d = b - a
    length = float(np.linalg.norm(d))
    if length < 1e-6:
        return
    z = d / length
    axis = np.cross([0.0, 0.0, 1.0], z)
    angle = math.acos(float(np.clip(z[2], -1.0, 1.0)))
    n = float(np.linalg.norm(axis))
    quat = (0.0, 0.0, 0.0, 1.0) if n < 1e-9 else tuple(np.append(axis / n * math.sin(angle / 2), math.cos(angle / 2)))
    vis = p.createVisualShape(p.GEOM_CYLINDER, radius=radius_m, length=length, rgbaColor=rgba, physicsClientId=client)
    p.createMultiBody(0, -1, vis, basePosition=((a + b) / 2).tolist(), baseOrientation=quat, physicsClientId=client)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("run_dir", type=Path)
    ap.add_argument("--step", type=int, default=16, help="executed step to show (1 = the first)")
    ap.add_argument("--out", type=Path, default=Path("docs/images/robot_walking.png"))
    ap.add_argument("--size", default="640x400", help="WIDTHxHEIGHT")
    ap.add_argument("--ray-stride", type=int, default=40, help="draw every N-th ray that hit")
    ap.add_argument("--camera", default="2.6,135,-18", help="distance [m], yaw and pitch [deg] of the camera "
                                                            "about the pelvis, yaw relative to the robot's heading")
    args = ap.parse_args()
    report = json.loads((args.run_dir / "report.json").read_text())
    robot = load_robot(report["options"]["robot"])
    world = load_world(report["world_path"])
    width, height = (int(v) for v in args.size.split("x"))
    distance, cam_yaw, cam_pitch = (float(v) for v in args.camera.split(","))

    feet = [FootPose(x, y, z, yaw) for x, y, z, yaw, _side in report["start_footholds"]]
    sides = [s for *_, s in report["start_footholds"]]
    for x, y, z, yaw, side in report["footholds"][:args.step]:
        feet.append(FootPose(x, y, z, yaw))
        sides.append(side)
    if len(feet) < 3:
        raise SystemExit(f"{args.run_dir}: fewer than {args.step} executed steps")
    to, swing_from, stance = feet[-1], feet[-3], feet[-2]
    scene = BuildingScene.create(world)
    client = scene.client
    biped = KinematicBiped(client, robot)
    sensor = RaycastSensor(client, robot_sensor_config(RunOptions().sensor, robot, biped))
    heading = math.atan2(math.sin(stance.yaw_rad) + math.sin(swing_from.yaw_rad),
                         math.cos(stance.yaw_rad) + math.cos(swing_from.yaw_rad))
    stance_side = sides[-2]
    left, right = (stance, swing_from) if stance_side == "left" else (swing_from, stance)
    biped.set_stance(left, right)
    poses = biped.step_poses(stance_side, swing_from, to, None, n_frames=8)
    pose = poses[3]
    biped.apply(pose)
    # the fan as the run casts it, from where the sensor link is in the pose shown
    link_xyz, _ = biped.sensor_pose_in_world()
    c = sensor.config
    scan = sensor.scan(float(link_xyz[0]) - c.forward_m * math.cos(heading),
                       float(link_xyz[1]) - c.forward_m * math.sin(heading), heading, float(link_xyz[2]) - c.height_m)
    for hit in scan.points_xyz[::max(1, args.ray_stride)]:
        rod(client, scan.origin_xyz, hit, 0.004, (1.0, 0.85, 0.1, 1.0))
    vis = p.createVisualShape(p.GEOM_SPHERE, radius=0.03, rgbaColor=(0.9, 0.1, 0.1, 1.0), physicsClientId=client)
    p.createMultiBody(0, -1, vis, basePosition=scan.origin_xyz.tolist(), physicsClientId=client)
    target = pose.position_pelvis_in_world.copy()
    target[2] *= 0.8
    view = p.computeViewMatrixFromYawPitchRoll(target.tolist(), distance, math.degrees(heading) + cam_yaw, cam_pitch,
                                               0.0, 2, physicsClientId=client)
    proj = p.computeProjectionMatrixFOV(45.0, width / height, 0.05, 30.0, physicsClientId=client)
    img = p.getCameraImage(width, height, view, proj, renderer=p.ER_TINY_RENDERER, lightDirection=[1, -1, 2],
                           shadow=1, physicsClientId=client)
    rgb = np.asarray(img[2], dtype=np.uint8).reshape(height, width, 4)[:, :, :3]
    args.out.parent.mkdir(parents=True, exist_ok=True)
    tmp = args.out.with_name(f".{args.out.name}")
    Image.fromarray(rgb).quantize(colors=128).save(tmp, format="PNG", optimize=True)
    tmp.replace(args.out)
    scene.close()
    print(f"wrote {args.out} ({width}x{height}, {args.out.stat().st_size // 1024} KB): {robot.name} in {world.name}, "
          f"step {args.step}, {len(scan.points_xyz)} ray hits ({len(scan.points_xyz[::max(1, args.ray_stride)])} "
          f"drawn) from {scan.origin_xyz.round(3).tolist()}")


if __name__ == "__main__":
    main()
