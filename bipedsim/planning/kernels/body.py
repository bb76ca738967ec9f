"""Compiled (numba) body check of the footstep planner: the body footprint of a stance against the terrain.

The rule is that of :mod:`bipedsim.planning.footsteps.terrain` ("Body clearance"); this kernel reads the
window's precomputed body grid: per body yaw bin (one bin for a disc), the highest terrain within the body
footprint around each cell minus the robot's body clearance height, float32 of shape (body_bins, ny, nx).
"""

from __future__ import annotations

import math

import numba
import numpy as np


@numba.njit(cache=True, inline="always")
def body_bin(b0: int, b1: int, yaw_bins: int, body_bins: int) -> int:
    """The body grid's yaw bin of a stance whose feet stand at yaw bins ``b0`` and ``b1`` (0 for a disc)."""
    if body_bins <= 1:
        return 0
    half = yaw_bins // 2
    d = (b1 - b0 + half) % yaw_bins - half
    return (b0 + d // 2) % yaw_bins


@numba.njit(cache=True, inline="always")
def body_clear(body: np.ndarray, x0: float, y0: float, z0: float, b0: int, x1: float, y1: float, z1: float,
               b1: int, yaw_bins: int) -> bool:
    """Whether the stance of feet ``(x0, y0, z0, b0)`` and ``(x1, y1, z1, b1)`` keeps its body clear.

    Args:
        body: (body_bins, ny, nx) float32 body grid (see the module docstring).
        x0, y0, x1, y1: the feet in continuous window cells; z0, z1: their heights [m].
        b0, b1: their yaw bins; yaw_bins: the planner's yaw bins.

    Returns:
        True when the terrain around the feet's midpoint stays within the clearance above the higher foot
        (a midpoint outside the window is clear: the window's edge cells stand for what lies beyond).
    """
    cx = int(math.floor(0.5 * (x0 + x1)))
    cy = int(math.floor(0.5 * (y0 + y1)))
    ny, nx = body.shape[1], body.shape[2]
    cx = min(max(cx, 0), nx - 1)
    cy = min(max(cy, 0), ny - 1)
    bb = body_bin(b0, b1, yaw_bins, body.shape[0])
    return body[bb, cy, cx] <= max(z0, z1) + 1e-9
