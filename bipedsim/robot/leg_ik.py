"""Analytic inverse and forward kinematics of one 6-joint leg of the URDF biped.

Chain (``robots/biped.urdf``): the hip joint sits at ``(0, +-hip_width/2, 0)`` in the pelvis frame; hip yaw
(about z), hip roll (x) and hip pitch (y) meet there; the thigh hangs ``thigh_m`` along -z to the knee (y);
the shin hangs ``shin_m`` to the ankle, where ankle pitch (y) and ankle roll (x) meet; the sole centre is
``ankle_height_m`` below the ankle along the foot's -z. Knee angles are positive when the knee bends forward.

The inverse solution is the closed form for this joint order (yaw-roll-pitch hip, pitch knee, pitch-roll
ankle) given in Kajita et al., *Introduction to Humanoid Robotics* (2014), section 2.5.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from bipedsim.robot.spec_types import LegGeometry

#: Leg joint names, in the order of the angle arrays (prefix ``left_`` / ``right_`` in the URDF).
LEG_JOINTS = ("hip_yaw", "hip_roll", "hip_pitch", "knee", "ankle_pitch", "ankle_roll")
SIDES = ("left", "right")


def rot_x(a: float) -> np.ndarray:
    """(3, 3) rotation about x by ``a`` [rad]."""
    c, s = np.cos(a), np.sin(a)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


def rot_y(a: float) -> np.ndarray:
    """(3, 3) rotation about y by ``a`` [rad]."""
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def rot_z(a: float) -> np.ndarray:
    """(3, 3) rotation about z by ``a`` [rad]."""
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def side_sign(side: str) -> float:
    """+1 for the left leg, -1 for the right leg."""
    if side not in SIDES:
        raise ValueError(f"side must be 'left' or 'right', got {side!r}")
    return 1.0 if side == "left" else -1.0


def position_hip_in_pelvis(leg: LegGeometry, side: str) -> np.ndarray:
    """(3,) hip joint position in the pelvis frame [m]."""
    if leg.hip_in_pelvis_m is not None:
        x, y, z = leg.hip_in_pelvis_m
        return np.array([x, side_sign(side) * y, z])
    return np.array([0.0, side_sign(side) * leg.hip_width_m / 2, 0.0])


def position_ankle_in_sole(leg: LegGeometry, side: str) -> np.ndarray:
    """(3,) ankle joint position in the sole frame [m]."""
    if leg.ankle_in_sole_m is not None:
        x, y, z = leg.ankle_in_sole_m
        return np.array([x, side_sign(side) * y, z])
    return np.array([0.0, 0.0, leg.ankle_height_m])


@dataclass(frozen=True)
class LegIKResult:
    """One leg's inverse kinematics solution.

    Attributes:
        angles_rad: (6,) float64 joint angles in ``LEG_JOINTS`` order [rad].
        reachable: False when the ankle target was beyond the stretched leg (the knee is then straight and
            the sole falls short of its target along the hip-ankle line).
        hip_to_ankle_m: distance from the hip joint to the ankle target [m].
    """

    angles_rad: np.ndarray
    reachable: bool
    hip_to_ankle_m: float


def leg_forward_kinematics(leg: LegGeometry, side: str, position_pelvis_in_world: np.ndarray,
                           rotation_pelvis_in_world: np.ndarray, angles_rad: np.ndarray
                           ) -> tuple[np.ndarray, np.ndarray]:
    """Sole centre pose from the pelvis pose and the six leg angles.

    Args:
        leg: leg geometry.
        side: ``"left"`` or ``"right"``.
        position_pelvis_in_world: (3,) pelvis frame origin [m].
        rotation_pelvis_in_world: (3, 3) pelvis frame rotation.
        angles_rad: (6,) joint angles in ``LEG_JOINTS`` order [rad].

    Returns:
        ``(position_sole_in_world (3,), rotation_sole_in_world (3, 3))``.
    """
    q = np.asarray(angles_rad, dtype=np.float64)
    r = np.asarray(rotation_pelvis_in_world, dtype=np.float64)
    p = np.asarray(position_pelvis_in_world, dtype=np.float64) + r @ position_hip_in_pelvis(leg, side)
    r = r @ rot_z(q[0]) @ rot_x(q[1]) @ rot_y(q[2])
    p = p + r @ np.array([0.0, 0.0, -leg.thigh_m])
    r = r @ rot_y(q[3])
    p = p + r @ np.array([0.0, 0.0, -leg.shin_m])
    r = r @ rot_y(q[4]) @ rot_x(q[5])
    return p + r @ np.array([0.0, 0.0, -leg.ankle_height_m]), r


def leg_inverse_kinematics(leg: LegGeometry, side: str, position_pelvis_in_world: np.ndarray,
                           rotation_pelvis_in_world: np.ndarray, position_sole_in_world: np.ndarray,
                           rotation_sole_in_world: np.ndarray) -> LegIKResult:
    """Six joint angles that put the sole centre at a pose.

    Args:
        leg: leg geometry.
        side: ``"left"`` or ``"right"``.
        position_pelvis_in_world: (3,) pelvis frame origin [m].
        rotation_pelvis_in_world: (3, 3) pelvis frame rotation.
        position_sole_in_world: (3,) desired sole centre [m].
        rotation_sole_in_world: (3, 3) desired foot rotation (``rot_z(yaw)`` for a flat foot).

    Returns:
        the solution; exact (to rounding) when ``reachable``.
    """
    r_pelvis = np.asarray(rotation_pelvis_in_world, dtype=np.float64)
    r_foot = np.asarray(rotation_sole_in_world, dtype=np.float64)
    hip = np.asarray(position_pelvis_in_world, dtype=np.float64) + r_pelvis @ position_hip_in_pelvis(leg, side)
    ankle = np.asarray(position_sole_in_world, dtype=np.float64) + r_foot @ np.array([0.0, 0.0,
                                                                                      leg.ankle_height_m])
    a, b = leg.thigh_m, leg.shin_m
    r = r_foot.T @ (hip - ankle)  # hip seen from the ankle, in the foot frame
    c = float(np.linalg.norm(r))
    reachable = c <= a + b
    c_eff = min(max(c, abs(a - b) + 1e-9, 1e-9), a + b)
    cos_knee = (c_eff**2 - a * a - b * b) / (2.0 * a * b)
    knee = float(np.arccos(np.clip(cos_knee, -1.0, 1.0)))
    alpha = float(np.arcsin(np.clip(a * np.sin(np.pi - knee) / c_eff, -1.0, 1.0)))
    ankle_roll = float(np.arctan2(r[1], r[2]))
    if ankle_roll > np.pi / 2:
        ankle_roll -= np.pi
    elif ankle_roll < -np.pi / 2:
        ankle_roll += np.pi
    ankle_pitch = float(-np.arctan2(r[0], np.sign(r[2]) * np.hypot(r[1], r[2])) - alpha)
    rr = r_pelvis.T @ r_foot @ rot_x(-ankle_roll) @ rot_y(-ankle_pitch - knee)
    hip_yaw = float(np.arctan2(-rr[0, 1], rr[1, 1]))
    cz, sz = np.cos(hip_yaw), np.sin(hip_yaw)
    hip_roll = float(np.arctan2(rr[2, 1], -rr[0, 1] * sz + rr[1, 1] * cz))
    hip_pitch = float(np.arctan2(-rr[2, 0], rr[2, 2]))
    angles = np.array([hip_yaw, hip_roll, hip_pitch, knee, ankle_pitch, ankle_roll])
    return LegIKResult(angles_rad=angles, reachable=bool(reachable), hip_to_ankle_m=c)
