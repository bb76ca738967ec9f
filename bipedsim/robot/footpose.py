"""A foot's pose on the ground: sole centre position, yaw, and the tilt of a foot resting on a slope.

The footstep planner's :class:`~bipedsim.planning.footsteps.Foothold` is a :class:`FootPose` with a side, so
a foothold goes wherever a foot pose is asked for.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np


@dataclass(frozen=True)
class FootPose:
    """A foot: sole centre ``(x_m, y_m, z_m)`` in the world frame [m], yaw about +z [rad] and the tilt of a sole
    resting on a slope: the sole frame is ``Rz(yaw) @ Ry(pitch_rad) @ Rx(roll_rad)`` (0, 0: a flat foot)."""

    x_m: float
    y_m: float
    z_m: float
    yaw_rad: float
    pitch_rad: float = field(default=0.0, kw_only=True)
    roll_rad: float = field(default=0.0, kw_only=True)

    @property
    def tilted(self) -> bool:
        """Whether the sole is not level."""
        return self.pitch_rad != 0.0 or self.roll_rad != 0.0

    def rotation_in_world(self) -> np.ndarray:
        """(3, 3) float64 orientation of the sole frame in the world frame."""
        cz, sz = math.cos(self.yaw_rad), math.sin(self.yaw_rad)
        cp, sp = math.cos(self.pitch_rad), math.sin(self.pitch_rad)
        cr, sr = math.cos(self.roll_rad), math.sin(self.roll_rad)
        rz = np.array([[cz, -sz, 0.0], [sz, cz, 0.0], [0.0, 0.0, 1.0]])
        ry = np.array([[cp, 0.0, sp], [0.0, 1.0, 0.0], [-sp, 0.0, cp]])
        rx = np.array([[1.0, 0.0, 0.0], [0.0, cr, -sr], [0.0, sr, cr]])
        return rz @ ry @ rx

    @property
    def position_in_world(self) -> np.ndarray:
        """(3,) float64 sole centre [m]."""
        return np.array([self.x_m, self.y_m, self.z_m])

    @property
    def pose(self) -> FootPose:
        """The plain foot pose (a foothold without its side)."""
        if type(self) is FootPose:
            return self
        return FootPose(float(self.x_m), float(self.y_m), float(self.z_m), float(self.yaw_rad),
                        pitch_rad=float(self.pitch_rad), roll_rad=float(self.roll_rad))


def as_foot_pose(foot: FootPose | Sequence[float]) -> FootPose:
    """The plain :class:`FootPose` of a foot pose or foothold, or of an ``(x, y, z, yaw)`` or
    ``(x, y, z, yaw, pitch, roll)`` sequence."""
    if isinstance(foot, FootPose):
        return foot.pose
    values = [float(v) for v in foot]
    if len(values) not in (4, 6):
        raise ValueError(f"a foothold needs (x, y, z, yaw) or (x, y, z, yaw, pitch, roll), got {len(values)} values")
    if len(values) == 6:
        return FootPose(*values[:4], pitch_rad=values[4], roll_rad=values[5])
    return FootPose(*values)
