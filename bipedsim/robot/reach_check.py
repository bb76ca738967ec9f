"""Is every footstep of a robot's set reachable by its legs? The kinematic check behind ``bipedsim robot check``.

Each transition is stepped from the nominal stance (right foot at the origin, left foot ``stance_width`` to
its left) on a level floor, and again landing ``max_step_up`` higher and ``max_step_down`` lower; every pose
of the swing (``frames`` of them) must be reachable by the leg IK (1 cm, 2 degrees).
"""

from __future__ import annotations

from dataclasses import dataclass

from bipedsim.robot.biped import BipedPose, KinematicBiped
from bipedsim.robot.footpose import FootPose


@dataclass(frozen=True)
class FootstepReach:
    """One footstep at one landing height.

    Attributes:
        index: index in the robot's ``footsteps``.
        dz_m: landing height relative to the stance foot [m].
        reachable: every pose of the step is reachable.
    """

    index: int
    dz_m: float
    reachable: bool


def step_from_nominal_stance(biped: KinematicBiped, dx_m: float, dy_m: float, dyaw_rad: float, dz_m: float,
                             frames: int = 8) -> list[BipedPose]:
    """The ``frames`` poses of a left swing from the nominal stance (right foot at the origin, left foot
    ``stance_width`` to its left, level) to ``(dx_m, dy_m, dz_m)`` [m] and yaw ``dyaw_rad`` [rad] in the right
    foot's frame."""
    robot = biped.robot
    stance = FootPose(0.0, 0.0, 0.0, 0.0)
    start = FootPose(0.0, robot.stance_width_m, 0.0, 0.0)
    biped.set_stance(start, stance)
    return biped.step_poses("right", start, FootPose(dx_m, dy_m, dz_m, dyaw_rad), None, frames)


def check_footsteps(biped: KinematicBiped, frames: int = 8) -> list[FootstepReach]:
    """Step every transition of ``biped.robot`` from the nominal stance at level, up and down (see module)."""
    robot = biped.robot
    heights = sorted({0.0, robot.max_step_up_m, -robot.max_step_down_m})
    out = []
    for i, f in enumerate(robot.footsteps):
        for dz in heights:
            poses = step_from_nominal_stance(biped, f.dx_m, f.dy_m, f.dyaw_rad, dz, frames)
            out.append(FootstepReach(i, dz, all(p.reachable for p in poses)))
    return out
