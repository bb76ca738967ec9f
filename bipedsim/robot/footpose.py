"""A flat foot's pose on the ground: sole centre position and yaw, from tuples or foothold objects."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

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


def as_foot_pose(foothold: Any) -> FootPose:
    """A :class:`FootPose` from an ``(x, y, z, yaw)`` sequence or any object with ``x_m``, ``y_m``, ``z_m``
    and ``yaw_rad`` attributes (such as the footstep planner's ``Foothold``)."""
    if isinstance(foothold, FootPose):
        return foothold
    if all(hasattr(foothold, k) for k in ("x_m", "y_m", "z_m", "yaw_rad")):
        return FootPose(float(foothold.x_m), float(foothold.y_m), float(foothold.z_m), float(foothold.yaw_rad))
    values = [float(v) for v in foothold]
    if len(values) != 4:
        raise ValueError(f"a foothold needs (x, y, z, yaw), got {len(values)} values")
    return FootPose(*values)


def wrap_angle(a: float | np.ndarray) -> Any:
    """Angle(s) wrapped into [-pi, pi)."""
    return (np.asarray(a) + math.pi) % (2 * math.pi) - math.pi
