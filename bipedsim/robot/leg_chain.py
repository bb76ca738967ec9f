"""One leg as a serial chain read from the URDF: the revolute joints from the hip to the ankle and the sole frame.

The chain is expressed in the base (pelvis) link frame: joint ``i`` sits at ``origins[i]`` in the frame of
joint ``i - 1`` after its rotation (fixed joints in between folded in), turns about ``axes[i]``, and the sole
frame sits at ``sole_in_last`` in the last joint's frame. Forward kinematics and the geometric Jacobian are
plain numpy; :mod:`bipedsim.robot.numeric_ik` solves the inverse.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


def axis_rotation(axis: np.ndarray, angle_rad: float) -> np.ndarray:
    """(3, 3) rotation about the unit ``axis`` (3,) by ``angle_rad`` (Rodrigues)."""
    x, y, z = axis
    c, s = np.cos(angle_rad), np.sin(angle_rad)
    t = 1.0 - c
    return np.array([[t * x * x + c, t * x * y - s * z, t * x * z + s * y],
                     [t * x * y + s * z, t * y * y + c, t * y * z - s * x],
                     [t * x * z - s * y, t * y * z + s * x, t * z * z + c]])


@dataclass(frozen=True)
class LegChain:
    """A leg's kinematic chain in the base link frame.

    Attributes:
        side: ``"left"`` or ``"right"``.
        joint_names: (n,) URDF joint names, hip to ankle.
        origins: (n, 4, 4) float64 joint frames, each in the previous joint's rotated frame (the first in the
            base link frame).
        axes: (n, 3) float64 unit joint axes in their joint frames.
        lower_rad, upper_rad: (n,) float64 joint limits [rad].
        sole_in_last: (4, 4) float64 sole frame in the last joint's rotated frame.
        foot_link: the URDF link the sole frame is attached to.
    """

    side: str
    joint_names: tuple[str, ...]
    origins: np.ndarray
    axes: np.ndarray
    lower_rad: np.ndarray
    upper_rad: np.ndarray
    sole_in_last: np.ndarray
    foot_link: str

    @property
    def n(self) -> int:
        return len(self.joint_names)

    def frames(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Joint frames (n, 4, 4) after each joint's rotation, and the sole frame (4, 4), in the base frame."""
        out = np.empty((self.n, 4, 4))
        t = np.eye(4)
        for i in range(self.n):
            t = t @ self.origins[i]
            r = np.eye(4)
            r[:3, :3] = axis_rotation(self.axes[i], float(q[i]))
            t = t @ r
            out[i] = t
        return out, t @ self.sole_in_last

    def sole_in_base(self, q: np.ndarray) -> np.ndarray:
        """(4, 4) sole frame in the base frame for joint angles ``q`` (n,)."""
        return self.frames(q)[1]

    def jacobian(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Geometric Jacobian (6, n) of the sole (linear rows first) and the sole frame (4, 4), base frame."""
        f, sole = self.frames(q)
        z = np.einsum("nij,nj->ni", f[:, :3, :3], self.axes)
        p = sole[:3, 3][None, :] - f[:, :3, 3]
        return np.vstack([np.cross(z, p).T, z.T]), sole

    def joint_position(self, index: int, q: np.ndarray) -> np.ndarray:
        """(3,) origin of joint ``index`` in the base frame for angles ``q`` (n,)."""
        return self.frames(q)[0][index, :3, 3]
