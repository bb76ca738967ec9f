"""The value types of a robot description: a footstep transition and the leg geometry."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Footstep:
    """One transition of the footstep set: where the LEFT swing foot lands relative to the RIGHT stance foot.

    Attributes:
        dx_m: ahead of the stance foot, along its yaw [m].
        dy_m: to the left of the stance foot [m] (positive; the right-foot swing mirrors it).
        dyaw_rad: yaw of the new foot relative to the stance foot [rad].
        cost: the transition's own cost (in metres of walking, comparable with the cost-to-go).
        max_step_up_m, max_step_down_m: this step's height limits [m]; None: the robot's.
        clearance_m: this step's swing clearance (its step-over height) [m]; None: the robot's.
    """

    dx_m: float
    dy_m: float
    dyaw_rad: float
    cost: float
    max_step_up_m: float | None = None
    max_step_down_m: float | None = None
    clearance_m: float | None = None

    def mirrored(self) -> Footstep:
        """The same transition for a right-foot swing relative to a left stance foot."""
        return Footstep(self.dx_m, -self.dy_m, -self.dyaw_rad, self.cost, self.max_step_up_m,
                        self.max_step_down_m, self.clearance_m)


@dataclass(frozen=True)
class LegGeometry:
    """Leg dimensions [m], measured from the URDF at zero joint angles.

    The four lengths describe the closed-form leg (hip spacing, thigh, shin, ankle joint above the sole). The
    optional fields describe any other leg for the pelvis planner; left unset they follow from the lengths.

    Attributes:
        hip_width_m, thigh_m, shin_m, ankle_height_m: the closed-form leg's lengths [m].
        hip_in_pelvis_m: (x, y, z) of the left hip (first leg joint) in the pelvis frame [m]; the right hip
            mirrors y. None: ``(0, hip_width / 2, 0)``.
        ankle_in_sole_m: (x, y, z) of the left ankle (second-last leg joint) in the sole frame [m]; the right
            mirrors y. None: ``(0, 0, ankle_height)``.
        reach_m: hip-to-ankle distance of the stretched leg [m]; None: ``thigh + shin``.
        hip_above_ankle_m: nominal height of the hip above the ankle when standing (from the home posture)
            [m]; None: the pelvis settings' value.
    """

    hip_width_m: float = 0.18
    thigh_m: float = 0.30
    shin_m: float = 0.30
    ankle_height_m: float = 0.05
    hip_in_pelvis_m: tuple[float, float, float] | None = None
    ankle_in_sole_m: tuple[float, float, float] | None = None
    reach_m: float | None = None
    hip_above_ankle_m: float | None = None

    @property
    def reach(self) -> float:
        """Hip-to-ankle distance of the stretched leg [m]."""
        return self.reach_m if self.reach_m is not None else self.thigh_m + self.shin_m
