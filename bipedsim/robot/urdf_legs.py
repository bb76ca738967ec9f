"""The legs a robot description names, checked against its URDF and turned into chains and a leg geometry.

For each leg the description names the revolute joints from hip to ankle and the sole link (with an optional
offset from it). The joints must exist, be revolute and be exactly the moving joints on the URDF's path from
the base link to the sole link; the foot rectangle must match the foot link's shapes. Every mismatch is one
:class:`~bipedsim.errors.RobotSpecError` naming the YAML key and line.

The leg geometry (hip offset, reach, ankle above the sole) is measured from the chain at zero angles. When
the chain is the one the closed form of :mod:`bipedsim.robot.leg_ik` describes (hip yaw-roll-pitch meeting at
one point, a pitch knee, pitch-roll ankle, the links hanging straight down), that solver is used; every other
leg uses the numerical IK.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np

from bipedsim.robot.leg_chain import LegChain
from bipedsim.robot.leg_ik import SIDES, leg_forward_kinematics
from bipedsim.robot.spec_types import LegGeometry
from bipedsim.robot.urdf_model import UrdfModel, transform
from bipedsim.specio import SpecReader, join

#: Allowed keys of one leg in the robot YAML.
LEG_KEYS = ("joints", "sole_link", "sole_offset")
#: The foot rectangle may differ from the sole shapes' extent by this much on each side [m].
FOOT_TOLERANCE_M = 0.02


@dataclass(frozen=True)
class Legs:
    """Both legs: their chains, the geometry the pelvis planner uses, and whether the closed form applies."""

    chains: dict[str, LegChain]
    geometry: LegGeometry
    closed_form: bool


def _chain(r: SpecReader, model: UrdfModel, base: str, side: str, leg: Mapping[str, Any]) -> LegChain:
    k = join("legs", side)
    names = [r.string(v, join(join(k, "joints"), i)) for i, v in
             enumerate(r.sequence(r.require(leg, "joints", k), join(k, "joints")))]
    if len(names) < 6:
        r.fail(join(k, "joints"), f"needs the 6 (or more) revolute joints from hip to ankle, got {len(names)}")
    for i, name in enumerate(names):
        key = join(join(k, "joints"), i)
        if name not in model.joints:
            r.fail(key, f"joint {name!r} is not in the URDF {model.path.name}")
        kind = model.joints[name].kind
        if kind not in ("revolute", "continuous"):
            r.fail(key, f"joint {name!r} is {kind} in the URDF; a leg joint must be revolute")
    sole = r.string(r.require(leg, "sole_link", k), join(k, "sole_link"))
    if sole not in model.links:
        r.fail(join(k, "sole_link"), f"link {sole!r} is not in the URDF {model.path.name}")
    path = model.path_between(base, sole)
    if path is None:
        r.fail(join(k, "sole_link"), f"link {sole!r} does not hang below the base link {base!r}")
    moving = [j.name for j in path if j.kind != "fixed"]
    if moving != names:
        r.fail(join(k, "joints"), f"the joints do not form the leg chain from {base!r} to {sole!r}; "
                                  f"the URDF's moving joints on that path are {moving}")
    offset = np.array(r.vector(leg["sole_offset"], join(k, "sole_offset"), 3)) if "sole_offset" in leg else np.zeros(3)
    origins, axes, lo, hi = [], [], [], []
    pending = np.eye(4)
    for j in path:
        pending = pending @ j.origin
        if j.kind == "fixed":
            continue
        origins.append(pending)
        axes.append(j.axis)
        lo.append(j.lower_rad)
        hi.append(j.upper_rad)
        pending = np.eye(4)
    sole_in_last = pending @ transform(offset, np.eye(3))
    foot_link = path[[i for i, j in enumerate(path) if j.kind != "fixed"][-1]].child
    return LegChain(side, tuple(names), np.array(origins), np.array(axes), np.array(lo), np.array(hi),
                    sole_in_last, foot_link)


def _check_foot(r: SpecReader, model: UrdfModel, chain: LegChain, length_m: float, width_m: float) -> None:
    """The foot rectangle, centred on the sole frame, must match the foot link's shapes (FOOT_TOLERANCE_M)."""
    pts = model.sole_points(chain.foot_link)
    if not len(pts):
        return  # no shapes to compare with
    # sole frame in the foot link frame: the fixed joints from the foot link down to the sole, then the offset
    last_to_foot = np.eye(4)  # the last joint's frame is the foot link's frame
    sole_in_foot = np.linalg.inv(last_to_foot) @ chain.sole_in_last
    local = (pts - sole_in_foot[:3, 3][None, :]) @ sole_in_foot[:3, :3]
    lo, hi = local[:, :2].min(axis=0), local[:, :2].max(axis=0)
    got_l, got_w = float(hi[0] - lo[0]), float(hi[1] - lo[1])
    tol = FOOT_TOLERANCE_M
    if abs(got_l - length_m) > tol:
        r.fail("foot.length", f"{length_m:g} m does not match the sole of {chain.foot_link!r} "
                              f"({got_l:.3f} m long in the URDF)")
    if abs(got_w - width_m) > tol:
        r.fail("foot.width", f"{width_m:g} m does not match the sole of {chain.foot_link!r} "
                             f"({got_w:.3f} m wide in the URDF)")
    centre = (lo + hi) / 2
    if float(np.max(np.abs(centre))) > tol:
        r.fail(join(join("legs", chain.side), "sole_offset"),
               f"the sole frame is ({centre[0]:.3f}, {centre[1]:.3f}) m off the centre of {chain.foot_link!r}'s "
               "sole; offset it to the centre")


def _is_closed_form(geometry: LegGeometry, chain: LegChain) -> bool:
    """True when the closed-form leg model reproduces the chain's forward kinematics (to 1e-6 m / rad)."""
    if chain.n != 6:
        return False
    rng = np.random.default_rng(0)
    for _ in range(4):
        q = rng.uniform(-0.8, 0.8, 6)
        p, rot = leg_forward_kinematics(geometry, chain.side, np.zeros(3), np.eye(3), q)
        sole = chain.sole_in_base(q)
        if np.max(np.abs(p - sole[:3, 3])) > 1e-6 or np.max(np.abs(rot - sole[:3, :3])) > 1e-6:
            return False
    return True


def build_legs(r: SpecReader, model: UrdfModel, base: str, legs: Mapping[str, Any], home: Mapping[str, float],
               foot_length_m: float, foot_width_m: float, force_numerical: bool) -> Legs:
    """Chains of both legs, their geometry and the IK to use (see the module docstring)."""
    chains = {}
    for side in SIDES:
        leg = r.mapping(r.require(legs, side, "legs"), join("legs", side), LEG_KEYS)
        chains[side] = _chain(r, model, base, side, leg)
        _check_foot(r, model, chains[side], foot_length_m, foot_width_m)
    left = chains["left"]
    zero = np.zeros(left.n)
    hip = left.joint_position(0, zero)
    ankle = left.joint_position(left.n - 2, zero)
    knee = left.joint_position(3, zero)
    sole = left.sole_in_base(zero)
    closed = LegGeometry(hip_width_m=round(2 * abs(float(hip[1])), 9),
                         thigh_m=round(float(np.linalg.norm(knee - hip)), 9),
                         shin_m=round(float(np.linalg.norm(ankle - knee)), 9),
                         ankle_height_m=round(float(np.linalg.norm(ankle - sole[:3, 3])), 9))
    if not force_numerical and all(_is_closed_form(closed, c) for c in chains.values()):
        return Legs(chains, closed, True)
    q_home = np.array([float(home.get(n, 0.0)) for n in left.joint_names])
    f_home, sole_home = left.frames(q_home)
    hip_above_ankle = float(f_home[0, 2, 3] - f_home[left.n - 2, 2, 3]) if home else None
    ankle_in_sole = np.linalg.inv(sole) @ np.append(ankle, 1.0)
    geometry = LegGeometry(hip_width_m=closed.hip_width_m, thigh_m=closed.thigh_m, shin_m=closed.shin_m,
                           ankle_height_m=float(ankle_in_sole[2]),
                           hip_in_pelvis_m=(float(hip[0]), float(hip[1]), float(hip[2])),
                           ankle_in_sole_m=(float(ankle_in_sole[0]), float(ankle_in_sole[1]), float(ankle_in_sole[2])),
                           reach_m=float(np.linalg.norm(ankle - hip)),
                           hip_above_ankle_m=hip_above_ankle)
    del sole_home
    return Legs(chains, geometry, False)
