"""The robot's stance in a run: where it starts and which way it faces."""

from __future__ import annotations

import math

import numpy as np

from bipedsim.planning.footsteps import Stance
from bipedsim.robot.spec import RobotSpec
from bipedsim.sensing.rays import cast_rays
from bipedsim.world import World


def stance_yaw_rad(stance: Stance) -> float:
    """Heading of the stance: the mean of both feet's yaws [rad]."""
    left, right = stance.left, stance.right
    return math.atan2(math.sin(left.yaw_rad) + math.sin(right.yaw_rad),
                      math.cos(left.yaw_rad) + math.cos(right.yaw_rad))


def ground_z_m(client: int, world: World, x_m: float, y_m: float) -> float:
    """Height of the scene's top surface at ``(x_m, y_m)`` (0 where a vertical ray hits nothing) [m]."""
    top = world.max_height_m + 1.0
    hits = cast_rays(client, np.array([[x_m, y_m, top]]), np.array([[x_m, y_m, -0.05]]))
    return float(hits.position[0, 2]) if hits.hit[0] else 0.0


def initial_stance(client: int, world: World, robot: RobotSpec) -> Stance:
    """Both feet side by side at the world's start pose, on the scene's surface; the left foot swings first."""
    (x, y), yaw = world.start.position_xy, world.start.yaw_rad
    return Stance.initial(float(x), float(y), yaw, robot.stance_width_m,
                          lambda x_m, y_m: ground_z_m(client, world, x_m, y_m))
