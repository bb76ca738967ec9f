"""Write ``robots/biped.urdf`` from the leg geometry in ``robots/biped.yaml`` (run from the repository root).

The URDF is the source of truth that PyBullet loads; this script records how it was laid out so a change of
proportions is one edit here. ``python scripts/make_biped_urdf.py`` rewrites it.

Frames: the pelvis (base link) frame sits midway between the hip joints, x ahead, z up. Each leg is
hip yaw (z) -> hip roll (x) -> hip pitch (y) -> knee (y) -> ankle pitch (y) -> ankle roll (x); the three hip
axes meet at the hip joint, the two ankle axes at the ankle joint, thigh and shin hang along -z. The foot link
frame is at the ankle joint; a fixed ``<side>_sole`` link sits ``ankle_height`` below it at the sole centre.
A fixed ``sensor`` link on the head is 1.2 m above the floor when the robot stands at its nominal height.
There are no ``<collision>`` elements: the robot is invisible to raycasts and never senses itself.
"""

from __future__ import annotations

from pathlib import Path

from bipedsim.robot.spec import load_robot

OUT = Path(__file__).resolve().parents[1] / "robots" / "biped.urdf"

#: Nominal standing height of the pelvis frame above the ankle joints [m] (see bipedsim.robot.biped).
NOMINAL_HIP_ABOVE_ANKLE_M = 0.55
SENSOR_HEIGHT_M = 1.2
SENSOR_FORWARD_M = 0.05

COLOURS = {
    "white": (0.93, 0.93, 0.93, 1.0),
    "grey": (0.55, 0.57, 0.60, 1.0),
    "dark": (0.18, 0.19, 0.22, 1.0),
    "visor": (0.10, 0.12, 0.16, 1.0),
    "left": (0.15, 0.38, 0.92, 1.0),
    "right": (0.88, 0.16, 0.14, 1.0),
}

#: Joint limits [rad]: (lower, upper). Knee positive bends the knee forward; hip pitch negative lifts the thigh.
LIMITS = {
    "hip_yaw": (-0.9, 0.9),
    "hip_roll": (-0.6, 0.6),
    "hip_pitch": (-2.0, 0.9),
    "knee": (0.0, 2.6),
    "ankle_pitch": (-1.6, 1.0),
    "ankle_roll": (-0.6, 0.6),
    "shoulder_pitch": (-1.5, 1.5),
    "elbow": (-2.0, 0.0),
}


def f(x: float) -> str:
    return f"{x:.4f}".rstrip("0").rstrip(".") if x != 0 else "0"


def xyz(v: tuple[float, float, float]) -> str:
    return " ".join(f(c) for c in v)


def visual(geometry: str, origin: tuple[float, float, float], colour: str,
           rpy: tuple[float, float, float] = (0.0, 0.0, 0.0)) -> str:
    return (f'    <visual>\n      <origin xyz="{xyz(origin)}" rpy="{xyz(rpy)}"/>\n'
            f'      <geometry>{geometry}</geometry>\n      <material name="{colour}"/>\n    </visual>\n')


def box(sx: float, sy: float, sz: float) -> str:
    return f'<box size="{f(sx)} {f(sy)} {f(sz)}"/>'


def cyl(radius: float, length: float) -> str:
    return f'<cylinder radius="{f(radius)}" length="{f(length)}"/>'


def sph(radius: float) -> str:
    return f'<sphere radius="{f(radius)}"/>'


def link(name: str, visuals: str = "", mass: float = 0.1) -> str:
    inertial = (f'    <inertial>\n      <origin xyz="0 0 0"/>\n      <mass value="{f(mass)}"/>\n'
                f'      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/>\n'
                f'    </inertial>\n')
    return f'  <link name="{name}">\n{inertial}{visuals}  </link>\n'


def joint(name: str, kind: str, parent: str, child: str, origin: tuple[float, float, float],
          axis: tuple[float, float, float] | None = None, limit: tuple[float, float] | None = None) -> str:
    s = f'  <joint name="{name}" type="{kind}">\n    <parent link="{parent}"/>\n    <child link="{child}"/>\n'
    s += f'    <origin xyz="{xyz(origin)}" rpy="0 0 0"/>\n'
    if axis is not None:
        s += f'    <axis xyz="{xyz(axis)}"/>\n'
    if limit is not None:
        s += f'    <limit lower="{f(limit[0])}" upper="{f(limit[1])}" effort="100" velocity="10"/>\n'
    return s + "  </joint>\n"


def leg(side: str, hip_y_m: float, thigh_m: float, shin_m: float, ankle_m: float, foot_l: float,
        foot_w: float) -> str:
    acc = side
    s = ""
    chain = [("hip_yaw", (0.0, 0.0, 1.0)), ("hip_roll", (1.0, 0.0, 0.0)), ("hip_pitch", (0.0, 1.0, 0.0))]
    parent = "pelvis"
    origin = (0.0, hip_y_m, 0.0)
    for name, axis in chain:
        child = f"{side}_{name}_link" if name != "hip_pitch" else f"{side}_thigh"
        if name == "hip_yaw":
            vis = visual(cyl(0.035, 0.05), (0.0, 0.0, 0.03), "dark")
        elif name == "hip_roll":
            vis = visual(sph(0.05), (0.0, 0.0, 0.0), "dark")
        else:
            vis = (visual(cyl(0.05, thigh_m - 0.06), (0.0, 0.0, -thigh_m / 2), "white")
                   + visual(box(0.07, 0.075, 0.10), (0.015, 0.0, -thigh_m / 2), acc))
        s += link(child, vis) + joint(f"{side}_{name}", "revolute", parent, child, origin, axis, LIMITS[name])
        parent, origin = child, (0.0, 0.0, 0.0)
    shin = (visual(sph(0.048), (0.0, 0.0, 0.0), "dark")
            + visual(cyl(0.042, shin_m - 0.05), (0.0, 0.0, -shin_m / 2), "white")
            + visual(box(0.05, 0.07, shin_m * 0.55), (0.03, 0.0, -shin_m * 0.45), acc))
    s += link(f"{side}_shin", shin) + joint(f"{side}_knee", "revolute", parent, f"{side}_shin",
                                             (0.0, 0.0, -thigh_m), (0.0, 1.0, 0.0), LIMITS["knee"])
    s += link(f"{side}_ankle_link", visual(sph(0.038), (0.0, 0.0, 0.0), "dark"))
    s += joint(f"{side}_ankle_pitch", "revolute", f"{side}_shin", f"{side}_ankle_link", (0.0, 0.0, -shin_m),
               (0.0, 1.0, 0.0), LIMITS["ankle_pitch"])
    sole_t = 0.035
    foot = (visual(box(foot_l, foot_w, sole_t), (0.0, 0.0, -ankle_m + sole_t / 2), acc)
            + visual(box(foot_l * 0.55, foot_w * 0.8, ankle_m - sole_t), (-0.01, 0.0, -(ankle_m - sole_t) / 2),
                     "white"))
    s += link(f"{side}_foot", foot) + joint(f"{side}_ankle_roll", "revolute", f"{side}_ankle_link",
                                             f"{side}_foot", (0.0, 0.0, 0.0), (1.0, 0.0, 0.0),
                                             LIMITS["ankle_roll"])
    s += link(f"{side}_sole", mass=0.01) + joint(f"{side}_sole_fixed", "fixed", f"{side}_foot", f"{side}_sole",
                                                 (0.0, 0.0, -ankle_m))
    return s


def arm(side: str, shoulder: tuple[float, float, float]) -> str:
    acc = side
    upper, fore = 0.22, 0.20
    s = link(f"{side}_upper_arm", visual(sph(0.045), (0.0, 0.0, 0.0), "dark")
             + visual(cyl(0.035, upper - 0.03), (0.0, 0.0, -upper / 2), "white"))
    s += joint(f"{side}_shoulder_pitch", "revolute", "pelvis", f"{side}_upper_arm", shoulder, (0.0, 1.0, 0.0),
               LIMITS["shoulder_pitch"])
    s += link(f"{side}_forearm", visual(sph(0.035), (0.0, 0.0, 0.0), "dark")
              + visual(cyl(0.03, fore - 0.03), (0.0, 0.0, -fore / 2), "grey")
              + visual(sph(0.04), (0.0, 0.0, -fore), acc))
    s += joint(f"{side}_elbow", "revolute", f"{side}_upper_arm", f"{side}_forearm", (0.0, 0.0, -upper),
               (0.0, 1.0, 0.0), LIMITS["elbow"])
    return s


def make_urdf() -> str:
    robot = load_robot("biped")
    g = robot.legs
    hip_z = g.ankle_height_m + NOMINAL_HIP_ABOVE_ANKLE_M  # pelvis frame above the floor when standing
    sensor_z = SENSOR_HEIGHT_M - hip_z                     # sensor above the pelvis frame
    chest_bottom, chest_top = 0.12, sensor_z - 0.16
    head_z = sensor_z - 0.01
    pelvis = (visual(box(0.15, g.hip_width_m + 0.08, 0.10), (0.0, 0.0, 0.03), "grey")
              + visual(cyl(0.07, chest_bottom - 0.06), (0.0, 0.0, 0.06 + (chest_bottom - 0.06) / 2), "dark")
              + visual(box(0.17, 0.30, chest_top - chest_bottom), (0.0, 0.0, (chest_top + chest_bottom) / 2),
                       "white")
              + visual(box(0.02, 0.16, 0.12), (0.086, 0.0, chest_top - 0.09), "grey")
              + visual(cyl(0.035, 0.08), (0.0, 0.0, chest_top + 0.03), "dark")
              + visual(box(0.17, 0.16, 0.17), (0.0, 0.0, head_z), "white")
              + visual(box(0.02, 0.13, 0.05), (0.085, 0.0, sensor_z), "visor"))
    s = '<?xml version="1.0"?>\n<!-- Written by scripts/make_biped_urdf.py; edit that script, not this file. -->\n'
    s += '<robot name="biped">\n'
    for name, rgba in COLOURS.items():
        s += f'  <material name="{name}"><color rgba="{xyz(rgba[:3])} {f(rgba[3])}"/></material>\n'
    s += link("pelvis", pelvis, mass=5.0)
    s += link("sensor", mass=0.01)
    s += joint("sensor_fixed", "fixed", "pelvis", "sensor", (SENSOR_FORWARD_M, 0.0, sensor_z))
    for side, sign in (("left", 1.0), ("right", -1.0)):
        s += leg(side, sign * g.hip_width_m / 2, g.thigh_m, g.shin_m, g.ankle_height_m, robot.foot_length_m,
                 robot.foot_width_m)
        s += arm(side, (0.0, sign * 0.195, chest_top - 0.05))
    return s + "</robot>\n"


def main() -> None:
    OUT.write_text(make_urdf())
    print(f"wrote {OUT}")


if __name__ == "__main__":
    main()
