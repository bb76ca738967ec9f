"""Where a run's feet went: the midpoint between the feet after every step, and the length of that path.

Footholds are report rows ``[x, y, z, yaw, side]`` in the world frame [m, rad].
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np


def foot_midpoints_xy(start_footholds: Sequence[Sequence[Any]], footholds: Sequence[Sequence[Any]]) -> np.ndarray:
    """Feet midpoints of a run: the start stance, then after every step.

    Args:
        start_footholds: the start stance, ``[left, right]`` rows.
        footholds: the footholds stepped to, in order.

    Returns:
        (len(footholds) + 1, 2) float64 [m].
    """
    feet = {"left": start_footholds[0], "right": start_footholds[1]}
    out = [((feet["left"][0] + feet["right"][0]) / 2, (feet["left"][1] + feet["right"][1]) / 2)]
    for f in footholds:
        feet[f[4]] = f
        out.append(((feet["left"][0] + feet["right"][0]) / 2, (feet["left"][1] + feet["right"][1]) / 2))
    return np.asarray(out, dtype=np.float64)


def path_length_m(midpoints_xy: np.ndarray) -> float:
    """Length of the path through ``midpoints_xy`` (n, 2) [m], summed segment by segment."""
    pts = [(float(x), float(y)) for x, y in np.asarray(midpoints_xy, dtype=np.float64).reshape(-1, 2)]
    return float(sum(math.dist(a, b) for a, b in zip(pts, pts[1:], strict=False)))
