"""``bipedsim robot check|footsteps``: report a robot's legs and check its footsteps; derive a footstep set."""

from __future__ import annotations

import argparse
import logging
import math
from pathlib import Path
from typing import Any

from bipedsim.commands.common import positive_int

NAME = "robot"
HELP = ("Check a robot description (its URDF chains, leg length, reach, foot size, every footstep's reach), or "
        "derive a footstep set from its kinematics.")

log = logging.getLogger(__name__)

#: Default size of a derived footstep set.
DEFAULT_FOOTSTEP_COUNT = 20


def add_arguments(p: argparse.ArgumentParser) -> None:
    sub = p.add_subparsers(dest="action", metavar="ACTION", required=True)
    c = sub.add_parser("check", help="report the legs and check every footstep is reachable by the IK "
                                     "(level, max_step_up higher, max_step_down lower); exit 1 naming one that is not")
    c.add_argument("robot", metavar="ROBOT.yaml", help="robot description YAML or bundled name")
    c.add_argument("--out", default=None, metavar="DIR",
                   help="folder for robot.png and footsteps.png (default: runs/robot-<name>)")
    f = sub.add_parser("footsteps", help="derive a footstep set from the robot's kinematics: landings the leg IK "
                                         "reaches with margin to the joint limits and no foot collision, a spread "
                                         "set of them; written as a copy of the description with that set")
    f.add_argument("robot", metavar="ROBOT.yaml", help="robot description YAML or bundled name")
    f.add_argument("--count", type=positive_int, default=DEFAULT_FOOTSTEP_COUNT,
                   help=f"number of footsteps (default: {DEFAULT_FOOTSTEP_COUNT})")
    f.add_argument("--out", default=None, metavar="FILE",
                   help="robot YAML to write: the description with its footsteps replaced, usable as --robot FILE "
                        "(default: runs/robot-<name>/footsteps.yaml); '-' prints only the footsteps: block")


def main(args: argparse.Namespace) -> int:
    if args.action == "footsteps":
        return _footsteps(args)
    return _check(args)


def _check(args: argparse.Namespace) -> int:
    from bipedsim.commands.common import out_dir
    from bipedsim.pbclient import connect
    from bipedsim.robot.biped import KinematicBiped
    from bipedsim.robot.reach_check import check_footsteps
    from bipedsim.robot.spec import load_robot

    robot = load_robot(args.robot)
    directory = out_dir(args.out, f"runs/robot-{robot.name}")
    client = connect()
    try:
        biped = KinematicBiped(client, robot)
        leg = robot.legs
        print(f"{robot.name}: {robot.urdf_path.name}, base {robot.base_link}, sensor {robot.sensor_link or '-'}, "
              f"{'closed-form' if robot.closed_form else 'numerical'} leg IK")
        for side, chain in robot.chains.items():
            print(f"  {side} leg: {' -> '.join(chain.joint_names)} -> sole on {chain.foot_link}")
        print(f"  leg length (thigh + shin) {leg.thigh_m + leg.shin_m:.3f} m, reach (hip to ankle, stretched) "
              f"{leg.reach:.3f} m, foot {robot.foot_length_m:.3f} x {robot.foot_width_m:.3f} m, "
              f"step up {robot.max_step_up_m:.3f} m / down {robot.max_step_down_m:.3f} m")
        results = check_footsteps(biped)
        _robot_picture(client, biped, directory / "robot.png")
    finally:
        import pybullet as p

        p.disconnect(physicsClientId=client)
    bad = [r for r in results if not r.reachable]
    _footsteps_picture(robot, {r.index for r in bad}, directory / "footsteps.png")
    print(f"  {len(robot.footsteps)} footsteps, {len(results)} checks; wrote {directory / 'robot.png'} and "
          f"{directory / 'footsteps.png'}")
    for r in bad:
        f = robot.footsteps[r.index]
        print(f"unreachable: footsteps[{r.index}] (dx {f.dx_m:g}, dy {f.dy_m:g}, dyaw {f.dyaw_rad:g}) landing "
              f"{r.dz_m:+.3f} m")
    return 1 if bad else 0


def _footsteps(args: argparse.Namespace) -> int:
    import sys

    import pybullet as p

    from bipedsim.atomic import write_text_atomic
    from bipedsim.commands.common import refuse_overwriting_inputs, run_folder_name
    from bipedsim.errors import OptionsError
    from bipedsim.pbclient import connect
    from bipedsim.planning.footsteps import TerrainConfig
    from bipedsim.robot.biped import KinematicBiped
    from bipedsim.robot.footstep_derivation import DerivationConfig, derive_footsteps
    from bipedsim.robot.footstep_yaml import description_with_footsteps, footsteps_block
    from bipedsim.robot.spec import load_robot
    from bipedsim.sensing.ground_truth import DEFAULT_CELL_SIZE_M

    robot = load_robot(args.robot)
    to_stdout = args.out == "-"
    out = None if to_stdout else Path(args.out or Path("runs") / run_folder_name(f"robot-{robot.name}")
                                      / "footsteps.yaml")
    if out is not None:
        refuse_overwriting_inputs(out, [p_ for p_ in (robot.source, robot.urdf_path) if p_ is not None])
        try:
            out.parent.mkdir(parents=True, exist_ok=True)
        except OSError as exc:
            raise OptionsError(f"--out {out}: cannot create its folder ({exc.strerror})") from None
    terrain = TerrainConfig()
    cfg = DerivationConfig(count=args.count, lattice_m=terrain.lattice_cells * DEFAULT_CELL_SIZE_M,
                           yaw_step_rad=terrain.yaw_step_rad)
    client = connect()
    try:
        derivation = derive_footsteps(KinematicBiped(client, robot), cfg)
    finally:
        p.disconnect(physicsClientId=client)
    if not derivation.footsteps:
        print(f"{robot.name}: no landing passed the checks ({derivation.tried} tried); nothing written",
              file=sys.stderr)
        return 1
    comment = (f"Derived by `bipedsim robot footsteps` from the kinematics of {robot.name}: {len(derivation.footsteps)}"
               f" of {len(derivation.kept)} landings\nthe leg IK reaches with {cfg.joint_margin_rad:g} rad to "
               f"the joint limits and {cfg.foot_gap_m:g} m between the feet (lattice {cfg.lattice_m:g} m, "
               f"{cfg.yaw_step_rad:.4f} rad).")
    if out is None:
        sys.stdout.write(footsteps_block(derivation.footsteps, comment))
        return 0
    text = description_with_footsteps(robot, derivation.footsteps, out, comment)
    write_text_atomic(out, text)
    longest = max(derivation.footsteps, key=lambda f: f.dx_m)
    turn = max(abs(f.dyaw_rad) for f in derivation.footsteps)
    print(f"{robot.name}: {len(derivation.footsteps)} footsteps of {len(derivation.kept)} reachable landings "
          f"({derivation.tried} checked by the IK); longest forward {longest.dx_m:g} m, sharpest turn {turn:g} rad")
    print(f"wrote {out} (use it as --robot {out})")
    return 0


def _robot_picture(client: int, biped: Any, path: Path) -> None:
    """The robot standing in its nominal stance, seen from the front-left (PyBullet's offscreen renderer)."""
    import imageio.v3 as iio
    import numpy as np
    import pybullet as p

    from bipedsim.atomic import atomic_path

    w = biped.robot.stance_width_m / 2
    pose = biped.set_stance((0.0, w, 0.0, 0.0), (0.0, -w, 0.0, 0.0))
    h = float(pose.position_pelvis_in_world[2])
    view = p.computeViewMatrix((1.6, 1.0, h + 0.2), (0.0, 0.0, h * 0.8), (0, 0, 1), physicsClientId=client)
    proj = p.computeProjectionMatrixFOV(40, 0.75, 0.05, 10.0, physicsClientId=client)
    img = p.getCameraImage(480, 640, view, proj, renderer=p.ER_TINY_RENDERER, physicsClientId=client)
    rgb = np.asarray(img[2], dtype=np.uint8).reshape(640, 480, 4)[:, :, :3]
    with atomic_path(path) as tmp:
        iio.imwrite(tmp, rgb, extension=".png")


def _footsteps_picture(robot: Any, bad: set[int], path: Path) -> None:
    """The footstep set: the stance foot and every landing rectangle (unreachable ones in red)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import Polygon

    from bipedsim.atomic import atomic_path

    def rect(x: float, y: float, yaw: float) -> list[tuple[float, float]]:
        hl, hw = robot.foot_length_m / 2, robot.foot_width_m / 2
        c, s = math.cos(yaw), math.sin(yaw)
        return [(x + c * u - s * v, y + s * u + c * v) for u, v in ((hl, hw), (-hl, hw), (-hl, -hw), (hl, -hw))]

    fig, ax = plt.subplots(figsize=(5, 5), constrained_layout=True)
    ax.add_patch(Polygon(rect(0, 0, 0), closed=True, fc="0.3", ec="k", label="stance (right)"))
    for i, f in enumerate(robot.footsteps):
        ax.add_patch(Polygon(rect(f.dx_m, f.dy_m, f.dyaw_rad), closed=True, fill=False,
                             ec="red" if i in bad else "tab:blue", lw=1.5 if i in bad else 0.8))
        ax.annotate(str(i), (f.dx_m, f.dy_m), fontsize=6, ha="center", va="center")
    ax.set_aspect("equal")
    ax.autoscale_view()
    ax.margins(0.15)
    ax.set_xlabel("x ahead of the stance foot [m]")
    ax.set_ylabel("y to its left [m]")
    ax.set_title(f"{robot.name}: {len(robot.footsteps)} footsteps (left swing), {len(bad)} unreachable")
    with atomic_path(path) as tmp:
        fig.savefig(tmp, dpi=120, format="png")
    plt.close(fig)
