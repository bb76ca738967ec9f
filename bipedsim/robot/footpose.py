"""A flat foot's pose on the ground: sole centre position and yaw.

The footstep planner's :class:`~bipedsim.planning.footsteps.Foothold` is a :class:`FootPose` with a side, so
a foothold goes wherever a foot pose is asked for.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class FootPose:
    """A flat foot: sole centre ``(x_m, y_m, z_m)`` in the world frame [m] and yaw about +z [rad]."""

    x_m: float
    y_m: float
    z_m: float
    yaw_rad: float

    @property
    def position_in_world(self) -> np.ndarray:
        """(3,) float64 sole centre [m]."""
        return np.array([self.x_m, self.y_m, self.z_m])

    @property
    def pose(self) -> FootPose:
        """The plain foot pose (a foothold without its side)."""
        if type(self) is FootPose:
            return self
        return FootPose(float(self.x_m), float(self.y_m), float(self.z_m), float(self.yaw_rad))


def as_foot_pose(foot: FootPose | Sequence[float]) -> FootPose:
    """The plain :class:`FootPose` of a foot pose or foothold, or of an ``(x, y, z, yaw)`` sequence."""
    if isinstance(foot, FootPose):
        return foot.pose
    values = [float(v) for v in foot]
    if len(values) != 4:
        raise ValueError(f"a foothold needs (x, y, z, yaw), got {len(values)} values")
    return FootPose(*values)
