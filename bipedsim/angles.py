"""Plane angles: the one wrap into [-pi, pi)."""

from __future__ import annotations

import math
from typing import overload

import numpy as np


@overload
def wrap_angle(angle_rad: float) -> float: ...


@overload
def wrap_angle(angle_rad: np.ndarray) -> np.ndarray: ...


def wrap_angle(angle_rad: float | np.ndarray) -> float | np.ndarray:
    """The angle(s) wrapped into [-pi, pi) [rad]: a float for a number, a float64 array for an array."""
    if isinstance(angle_rad, np.ndarray):
        return np.asarray((angle_rad.astype(np.float64, copy=False) + math.pi) % (2 * math.pi) - math.pi)
    return float((angle_rad + math.pi) % (2 * math.pi) - math.pi)
