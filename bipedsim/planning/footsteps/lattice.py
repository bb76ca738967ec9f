"""The footstep set on the search lattice: lattice offsets of each transition and the costs per metre.

A transition of the robot's footstep set (``robots/biped.yaml``) places the swing foot at ``(dx, dy, dyaw)``
in the stance foot's frame (mirrored for a right swing). On the lattice (``TerrainConfig.lattice_cells`` map
cells per lattice cell, ``TerrainConfig.yaw_bins`` yaws) each becomes an integer offset per stance yaw bin.
"""

from __future__ import annotations

import math

import numpy as np

from bipedsim.planning.footsteps.terrain import TerrainConfig
from bipedsim.robot.spec import RobotSpec


def straight_cost_per_m(robot: RobotSpec) -> float:
    """Cost per metre of the cheapest straight step (the heuristic's unit)."""
    rates = [f.cost / f.dx_m for f in robot.footsteps if f.dx_m > 0 and abs(f.dyaw_rad) < 1e-9]
    if not rates:
        rates = [f.cost / math.hypot(f.dx_m, f.dy_m) for f in robot.footsteps]
    return min(rates)


def admissible_cost_per_m(robot: RobotSpec) -> float:
    """A cost per metre of feet-midpoint motion no step can beat.

    A step moves the midpoint by half the swing foot's travel, at most ``(|offset| + longest reach) / 2``.
    """
    reach = robot.max_step_length_m
    return min(2 * f.cost / (math.hypot(f.dx_m, f.dy_m) + reach) for f in robot.footsteps)


def lattice_transitions(robot: RobotSpec, terrain: TerrainConfig, cell_size_m: float) -> np.ndarray:
    """Lattice offsets of the footstep set.

    Returns:
        (2, yaw_bins, T, 3) int32 ``(di, dj, dbin)`` for a new LEFT (index 0) or RIGHT (1) foot relative to
        the stance foot at each yaw bin.
    """
    lat = terrain.lattice_cells * cell_size_m
    out = np.zeros((2, terrain.yaw_bins, len(robot.footsteps), 3), np.int32)
    for side in (0, 1):
        sgn = 1.0 if side == 0 else -1.0
        for b in range(terrain.yaw_bins):
            yaw = b * terrain.yaw_step_rad
            c, s = math.cos(yaw), math.sin(yaw)
            for t, f in enumerate(robot.footsteps):
                dx, dy = f.dx_m, sgn * f.dy_m
                out[side, b, t] = (round_half_away((c * dx - s * dy) / lat), round_half_away((s * dx + c * dy) / lat),
                                   round_half_away(sgn * f.dyaw_rad / terrain.yaw_step_rad))
    return out


def transition_costs(robot: RobotSpec) -> np.ndarray:
    """(T,) float64 own cost of each transition of the footstep set."""
    return np.array([f.cost for f in robot.footsteps], np.float64)


def round_half_away(v: float) -> int:
    """Round half away from zero (Python's ``round`` rounds half to even, which would bias the lattice)."""
    return int(math.copysign(math.floor(abs(v) + 0.5), v))
