"""Regenerate the bundled Unitree G1 (``robots/g1/`` and ``robots/g1.yaml``) from its full-resolution description.

Usage::

    PYTHONPATH=$PWD python scripts/make_g1_bundle.py [--source DIR] [--faces N]

The source folder holds ``g1_23dof.urdf``, its ``meshes/`` (STL, about 20 MB) and ``LICENSE`` (BSD 3-Clause;
it is copied beside the bundle). Every mesh is simplified with trimesh's quadric decimation (the
``fast-simplification`` package) to a share of ``--faces`` faces in all, proportional to its original face
count, and written as binary STL; the URDF is copied with a tiny inertial added to its empty (sensor) links,
which PyBullet otherwise warns about on every load (its mesh paths are relative). Then the robot
description ``robots/g1.yaml`` is written and loaded, so a bundle that does not validate fails here.
"""

from __future__ import annotations

import argparse
import logging
import re
import shutil
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
DEFAULT_SOURCE = Path("/work/shared/data/robots/unitree_g1")
URDF_NAME = "g1_23dof.urdf"

log = logging.getLogger("make_g1_bundle")

#: The robot description: the six leg joints (hip pitch, roll, yaw, knee, ankle pitch, roll), the sole frame
#: at the centre of the foot's four contact spheres (their lowest points), the lidar on the head, a home
#: posture with bent knees. The footstep set is the bundled biped's shortened to the G1's legs (every step
#: reachable at 0.08 m up and down: ``bipedsim robot check robots/g1.yaml``).
YAML = """\
# Unitree G1 (23 degrees of freedom, about 1.3 m tall), from unitreerobotics/unitree_ros (BSD 3-Clause,
# g1/LICENSE). Written by scripts/make_g1_bundle.py; edit that script, not this file.
# Lengths in metres, angles in radians; footsteps as in biped.yaml (left swing relative to the right stance).
name: g1
description: Unitree G1 (1.3 m, 23 joints, lidar on the head), numerical leg IK; steps up or down 0.08 m.
urdf: g1/g1_23dof.urdf
base_link: pelvis
sensor_link: mid360_link              # the head's lidar: the raycasts start here
foot: {length: 0.18, width: 0.07}     # the four contact spheres of ankle_roll_link
stance_width: 0.24                    # the hips are 0.24 m apart
max_step_up: 0.08                     # the ankle's dorsiflexion limit (-0.87 rad) bounds the rise
max_step_down: 0.08
step_over_height: 0.12
body_radius: 0.25
legs:
  left:
    joints: [left_hip_pitch_joint, left_hip_roll_joint, left_hip_yaw_joint, left_knee_joint,
             left_ankle_pitch_joint, left_ankle_roll_joint]
    sole_link: left_ankle_roll_link
    sole_offset: [0.035, 0.0, -0.035]
  right:
    joints: [right_hip_pitch_joint, right_hip_roll_joint, right_hip_yaw_joint, right_knee_joint,
             right_ankle_pitch_joint, right_ankle_roll_joint]
    sole_link: right_ankle_roll_link
    sole_offset: [0.035, 0.0, -0.035]
home:                                 # knees bent; arms down, elbows bent
  left_hip_pitch_joint: -0.30
  left_knee_joint: 0.60
  left_ankle_pitch_joint: -0.30
  right_hip_pitch_joint: -0.30
  right_knee_joint: 0.60
  right_ankle_pitch_joint: -0.30
  left_shoulder_roll_joint: 0.20
  right_shoulder_roll_joint: -0.20
  left_elbow_joint: 0.90
  right_elbow_joint: 0.90
footsteps:
  - {dx: 0.00, dy: 0.24, dyaw: 0.0, cost: 0.10}    # close the feet
  - {dx: 0.12, dy: 0.24, dyaw: 0.0, cost: 0.16}    # short
  - {dx: 0.20, dy: 0.24, dyaw: 0.0, cost: 0.25}
  - {dx: 0.28, dy: 0.24, dyaw: 0.0, cost: 0.33}    # long: clears the bar between the feet
  - {dx: -0.08, dy: 0.24, dyaw: 0.0, cost: 0.24}   # back
  - {dx: 0.00, dy: 0.20, dyaw: 0.0, cost: 0.12}    # side in
  - {dx: 0.00, dy: 0.32, dyaw: 0.0, cost: 0.20}    # side out
  - {dx: 0.00, dy: 0.36, dyaw: 0.0, cost: 0.26}
  - {dx: 0.20, dy: 0.32, dyaw: 0.0, cost: 0.35}    # diagonal
  - {dx: 0.12, dy: 0.24, dyaw: 0.3927, cost: 0.20}   # turning out
  - {dx: 0.20, dy: 0.24, dyaw: 0.3927, cost: 0.30}
  - {dx: 0.00, dy: 0.24, dyaw: 0.3927, cost: 0.18}
  - {dx: 0.04, dy: 0.28, dyaw: 0.7854, cost: 0.30}
  - {dx: 0.24, dy: 0.24, dyaw: 0.3927, cost: 0.34}
  - {dx: 0.12, dy: 0.20, dyaw: -0.3927, cost: 0.22}  # turning in
  - {dx: 0.24, dy: 0.24, dyaw: -0.3927, cost: 0.38}
  - {dx: 0.00, dy: 0.20, dyaw: -0.3927, cost: 0.20}
  - {dx: 0.04, dy: 0.24, dyaw: -0.7854, cost: 0.30}
"""


def _with_inertials(urdf: str) -> str:
    """The URDF with a tiny inertial in every empty link (sensor frames), which PyBullet warns about otherwise."""
    return re.sub(r'<link name="([^"]+)">\s*</link>',
                  r'<link name="\1"><inertial><mass value="0.001"/><inertia ixx="1e-6" ixy="0" ixz="0" iyy="1e-6" '
                  r'iyz="0" izz="1e-6"/></inertial></link>', urdf)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--source", type=Path, default=DEFAULT_SOURCE)
    ap.add_argument("--faces", type=int, default=24000, help="faces of all meshes together")
    ap.add_argument("--out", type=Path, default=ROOT / "robots")
    args = ap.parse_args(argv)
    logging.basicConfig(level=logging.INFO, format="%(message)s")
    import trimesh

    src = args.source
    if not (src / URDF_NAME).is_file():
        log.error("%s: no %s", src, URDF_NAME)
        return 2
    bundle = args.out / "g1"
    (bundle / "meshes").mkdir(parents=True, exist_ok=True)
    meshes = sorted((src / "meshes").glob("*.STL"))
    loaded = {m.name: trimesh.load_mesh(str(m)) for m in meshes}
    total = sum(len(m.faces) for m in loaded.values())
    written = 0
    for i, (name, mesh) in enumerate(loaded.items(), 1):
        target = max(120, int(args.faces * len(mesh.faces) / total))
        small = mesh.simplify_quadric_decimation(face_count=target) if len(mesh.faces) > target else mesh
        data = small.export(file_type="stl")
        tmp = bundle / "meshes" / f".{name}.tmp"
        tmp.write_bytes(data)
        tmp.replace(bundle / "meshes" / name)
        written += len(data)
        log.info("[%2d/%d] %-36s %6d -> %5d faces", i, len(loaded), name, len(mesh.faces), len(small.faces))
    urdf = _with_inertials((src / URDF_NAME).read_text())
    tmp = bundle / f".{URDF_NAME}.tmp"
    tmp.write_text(urdf)
    tmp.replace(bundle / URDF_NAME)
    shutil.copyfile(src / "LICENSE", bundle / "LICENSE")
    yaml_path = args.out / "g1.yaml"
    tmp = yaml_path.with_suffix(".yaml.tmp")
    tmp.write_text(YAML)
    tmp.replace(yaml_path)
    sys.path.insert(0, str(ROOT))
    from bipedsim.robot.spec import load_robot

    robot = load_robot(yaml_path)
    log.info("meshes: %.2f MB; %s loads (%s IK)", written / 1e6, robot.name,
             "closed-form" if robot.closed_form else "numerical")
    return 0


if __name__ == "__main__":
    sys.exit(main())
