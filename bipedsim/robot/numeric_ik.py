"""Numerical inverse kinematics of one leg: damped least squares with joint limits, warm-started.

Used for any leg the closed form of :mod:`bipedsim.robot.leg_ik` does not describe. Each iteration solves
``dq = J^T (J J^T + lambda^2 I)^-1 e`` for the 6-vector error ``e`` (sole position and rotation vector) and
clamps the angles to the joint limits. A solution counts as reached when the sole lands within
``position_tol_m`` and ``rotation_tol_rad`` of its target; otherwise the caller reports the pose as
kinematically infeasible.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from bipedsim.robot.leg_chain import LegChain

#: A foot counts as on its target within these (the executive's promise: 1 cm, 2 degrees).
POSITION_TOL_M = 0.01
ROTATION_TOL_RAD = math.radians(2.0)


@dataclass(frozen=True)
class NumericIKResult:
    """A numerical leg IK solution.

    Attributes:
        angles_rad: (n,) float64 joint angles [rad], within the joint limits.
        reachable: the sole is within the tolerances of its target.
        position_error_m: distance of the sole from its target [m].
        rotation_error_rad: angle between the sole's rotation and the target's [rad].
        iterations: iterations used.
    """

    angles_rad: np.ndarray
    reachable: bool
    position_error_m: float
    rotation_error_rad: float
    iterations: int


def rotation_error(target: np.ndarray, current: np.ndarray) -> np.ndarray:
    """(3,) rotation vector taking ``current`` (3, 3) to ``target`` (3, 3), in the base frame."""
    r = target @ current.T
    cos = float(np.clip((np.trace(r) - 1.0) / 2.0, -1.0, 1.0))
    angle = math.acos(cos)
    v = np.array([r[2, 1] - r[1, 2], r[0, 2] - r[2, 0], r[1, 0] - r[0, 1]])
    s = math.sin(angle)
    if s < 1e-9:
        if angle < 1e-6:
            return 0.5 * v
        # half a turn: the axis is the eigenvector of r for eigenvalue 1
        w, vecs = np.linalg.eigh((r + r.T) / 2.0)
        return angle * vecs[:, int(np.argmax(w))]
    return angle / (2.0 * s) * v


def solve_leg_ik(chain: LegChain, sole_target_in_base: np.ndarray, q0: np.ndarray, *, max_iterations: int = 60,
                 damping: float = 0.02, position_tol_m: float = POSITION_TOL_M,
                 rotation_tol_rad: float = ROTATION_TOL_RAD) -> NumericIKResult:
    """Joint angles that put the sole frame at ``sole_target_in_base`` (4, 4), starting from ``q0`` (n,).

    The iteration stops at 0.1 mm and 0.01 degrees, or after ``max_iterations``; the result is reachable
    when the remaining error is within ``position_tol_m`` and ``rotation_tol_rad``.
    """
    q = np.clip(np.asarray(q0, dtype=np.float64).copy(), chain.lower_rad, chain.upper_rad)
    target_p = sole_target_in_base[:3, 3]
    target_r = sole_target_in_base[:3, :3]
    lam2 = damping * damping
    it = 0
    err_p = err_r = math.inf
    for it in range(1, max_iterations + 1):  # noqa: B007 (the count is reported)
        jac, sole = chain.jacobian(q)
        e = np.concatenate([target_p - sole[:3, 3], rotation_error(target_r, sole[:3, :3])])
        err_p, err_r = float(np.linalg.norm(e[:3])), float(np.linalg.norm(e[3:]))
        if err_p < 1e-4 and err_r < 1.7e-4:
            break
        dq = jac.T @ np.linalg.solve(jac @ jac.T + lam2 * np.eye(6), e)
        step = float(np.max(np.abs(dq)))
        if step > 0.5:  # keep each step in the linear regime
            dq *= 0.5 / step
        q = np.clip(q + dq, chain.lower_rad, chain.upper_rad)
    else:
        sole = chain.sole_in_base(q)
        err_p = float(np.linalg.norm(target_p - sole[:3, 3]))
        err_r = float(np.linalg.norm(rotation_error(target_r, sole[:3, :3])))
    ok = err_p <= position_tol_m and err_r <= rotation_tol_rad
    return NumericIKResult(q, bool(ok), err_p, err_r, it)
