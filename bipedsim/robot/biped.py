"""The kinematic URDF biped: placed footstep by footstep, joints set directly, no dynamics.

The robot (``robots/biped.urdf``) is loaded into a PyBullet client with a fixed base; every pose is set with
``resetBasePositionAndOrientation`` and ``resetJointState`` (``stepSimulation`` is never called). The URDF
has no collision shapes, so the raycast sensor never sees the robot.

Typical use::

    biped = KinematicBiped(scene.client, robot)
    biped.set_stance(left_foothold, right_foothold)
    for pose in biped.step_poses("right", left_foothold, next_left, heightmap, n_frames=12):
        biped.apply(pose)   # render a frame here
"""

from __future__ import annotations

import logging
import math
import time
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import pybullet as p

from bipedsim.angles import wrap_angle
from bipedsim.errors import RobotSpecError
from bipedsim.robot.footpose import FootPose, as_foot_pose
from bipedsim.robot.leg_chain import LegChain
from bipedsim.robot.leg_ik import SIDES, leg_inverse_kinematics, rot_z
from bipedsim.robot.numeric_ik import solve_leg_ik
from bipedsim.robot.spec import RobotSpec
from bipedsim.robot.swing import (
    PelvisConfig,
    SwingConfig,
    SwingTrajectory,
    pelvis_trajectory,
    standing_pelvis,
    swing_trajectory,
)
from bipedsim.sensing.tiled_heightmap import AnyHeightMap

log = logging.getLogger(__name__)

#: Elbow bend of the relaxed arms [rad] (negative bends the forearm forward).
ELBOW_REST_RAD = -0.35
#: A closed-form joint angle may pass its URDF limit by this much (rounding) [rad].
JOINT_LIMIT_TOLERANCE_RAD = 1e-9


@dataclass(frozen=True)
class BipedPose:
    """One configuration of the whole robot.

    Attributes:
        position_pelvis_in_world: (3,) float64 pelvis frame origin (midway between the hip joints) [m].
        yaw_pelvis_rad: pelvis yaw [rad]; the pelvis stays upright.
        joint_angles_rad: URDF joint name -> angle [rad], for all leg and arm joints.
        feet: ``"left"``/``"right"`` -> the sole pose the legs were solved for.
        phase: phase of the step in [0, 1] (1 for a standing pose).
        reachable: False if a leg could not reach its sole target (it then falls short), or the closed form
            would leave a URDF joint limit (the angles are then outside the limits).
    """

    position_pelvis_in_world: np.ndarray
    yaw_pelvis_rad: float
    joint_angles_rad: dict[str, float]
    feet: dict[str, FootPose]
    phase: float = 1.0
    reachable: bool = True


def within_joint_limits(chain: LegChain, angles_rad: np.ndarray) -> bool:
    """Whether the leg angles ``angles_rad`` (n,) [rad] lie within the chain's URDF joint limits."""
    q = np.asarray(angles_rad, dtype=np.float64)
    tol = JOINT_LIMIT_TOLERANCE_RAD
    return bool(np.all(q >= chain.lower_rad - tol) and np.all(q <= chain.upper_rad + tol))


def _quat_yaw(yaw_rad: float) -> tuple[float, float, float, float]:
    return (0.0, 0.0, math.sin(yaw_rad / 2), math.cos(yaw_rad / 2))


def _side_name(value: Any) -> str | None:
    if value is None:
        return None
    v = getattr(value, "value", value)
    v = getattr(v, "name", v) if not isinstance(v, str) else v
    s = str(v).lower()
    return s if s in SIDES else None


@dataclass
class KinematicBiped:
    """The URDF biped in a PyBullet client.

    Attributes:
        client: PyBullet physics client id.
        robot: the robot description (URDF path, leg geometry, foot size, step-over height).
        swing_config: swing-foot settings.
        pelvis_config: pelvis settings.
        arm_swing_rad_per_m: shoulder pitch per metre of fore-aft foot separation (arms swing opposite
            to the legs).
        body_id: the robot's PyBullet body id (set on construction).
        footholds: where the feet are planned to stand after the last ``set_stance`` / ``step_poses``.
        last_lift_m: the swing lift of the latest ``step_poses`` [m] (None before the first step).
        joint_limits_rad: revolute joint name -> (lower, upper) [rad].
        ik_solves, ik_time_s: leg IK solves so far (closed form or numerical) and the time they took [s].
    """

    client: int
    robot: RobotSpec
    swing_config: SwingConfig = field(default_factory=SwingConfig)
    pelvis_config: PelvisConfig = field(default_factory=PelvisConfig)
    arm_swing_rad_per_m: float = 1.0
    body_id: int = field(init=False, default=-1)
    footholds: dict[str, FootPose] = field(init=False, default_factory=dict)
    last_lift_m: float | None = field(init=False, default=None)
    _joint_index: dict[str, int] = field(init=False, default_factory=dict)
    _link_index: dict[str, int] = field(init=False, default_factory=dict)
    joint_limits_rad: dict[str, tuple[float, float]] = field(init=False, default_factory=dict)
    ik_solves: int = field(init=False, default=0)
    ik_time_s: float = field(init=False, default=0.0)
    _q_warm: dict[str, np.ndarray] = field(init=False, default_factory=dict)
    _base_inertial_xyz: np.ndarray = field(init=False, default_factory=lambda: np.zeros(3))
    _base_inertial_quat: tuple[float, ...] = field(init=False, default=(0.0, 0.0, 0.0, 1.0))

    def __post_init__(self) -> None:
        path = self.robot.urdf_path
        if not path.is_file():
            raise RobotSpecError(str(self.robot.source or path), "urdf", f"URDF file not found: {path}")
        try:
            self.body_id = p.loadURDF(str(path), basePosition=(0.0, 0.0, 1.0), useFixedBase=True,
                                      physicsClientId=self.client)
        except p.error:
            raise RobotSpecError(str(self.robot.source or path), "urdf", f"PyBullet cannot load the URDF {path}",
                                 None) from None
        for j in range(p.getNumJoints(self.body_id, physicsClientId=self.client)):
            info = p.getJointInfo(self.body_id, j, physicsClientId=self.client)
            name, kind, child = info[1].decode(), info[2], info[12].decode()
            self._link_index[child] = j
            if kind == p.JOINT_REVOLUTE:
                self._joint_index[name] = j
                self.joint_limits_rad[name] = (float(info[8]), float(info[9]))
        for side, chain in self.robot.chains.items():
            missing = [n for n in chain.joint_names if n not in self._joint_index]
            if missing:
                raise RobotSpecError(str(self.robot.urdf_path), missing[0], "joint missing from the URDF")
            self._q_warm[side] = np.array([self.robot.home_rad.get(n, 0.0) for n in chain.joint_names])
        # the robot is invisible to the raycast sensor (and to every other ray): no collision group
        for link in range(-1, p.getNumJoints(self.body_id, physicsClientId=self.client)):
            p.setCollisionFilterGroupMask(self.body_id, link, 0, 0, physicsClientId=self.client)
        dyn = p.getDynamicsInfo(self.body_id, -1, physicsClientId=self.client)
        self._base_inertial_xyz = np.asarray(dyn[3], dtype=np.float64)
        self._base_inertial_quat = tuple(float(v) for v in dyn[4])

    # ----------------------------------------------------------------------------------------- poses

    def solve(self, position_pelvis_in_world: np.ndarray, yaw_pelvis_rad: float, feet: dict[str, FootPose],
              phase: float = 1.0) -> BipedPose:
        """Whole-robot pose for a pelvis pose and two sole poses (leg IK, arm swing)."""
        r_pelvis = rot_z(yaw_pelvis_rad)
        angles: dict[str, float] = dict(self.robot.home_rad)
        reachable = True
        x_in_pelvis = {}
        for side in SIDES:
            foot = feet[side]
            chain = self.robot.chains[side]
            if self.robot.closed_form:
                t0 = time.perf_counter()
                res = leg_inverse_kinematics(self.robot.legs, side, position_pelvis_in_world, r_pelvis,
                                             foot.position_in_world, foot.rotation_in_world())
                self.ik_time_s += time.perf_counter() - t0
                self.ik_solves += 1
                q = res.angles_rad
                within = within_joint_limits(chain, q)
                if not within:
                    log.debug("%s leg: the closed-form solution leaves the URDF's joint limits", side)
                reachable &= res.reachable and within
            else:
                target = np.eye(4)
                target[:3, :3] = r_pelvis.T @ foot.rotation_in_world()
                target[:3, 3] = r_pelvis.T @ (foot.position_in_world - position_pelvis_in_world)
                t0 = time.perf_counter()
                num = solve_leg_ik(chain, target, self._q_warm[side])
                self.ik_time_s += time.perf_counter() - t0
                self.ik_solves += 1
                reachable &= num.reachable
                q = num.angles_rad
                self._q_warm[side] = q
            for name, qi in zip(chain.joint_names, q, strict=True):
                angles[name] = float(qi)
            x_in_pelvis[side] = float((r_pelvis.T @ (foot.position_in_world - position_pelvis_in_world))[0])
        swing = self.arm_swing_rad_per_m * (x_in_pelvis["left"] - x_in_pelvis["right"])
        for side, sign in (("left", 1.0), ("right", -1.0)):
            if f"{side}_shoulder_pitch" in self._joint_index:
                angles[f"{side}_shoulder_pitch"] = float(np.clip(sign * swing, -0.6, 0.6))
            if f"{side}_elbow" in self._joint_index:
                angles[f"{side}_elbow"] = ELBOW_REST_RAD - 0.3 * abs(swing)
        if not reachable:
            log.debug("pose at phase %.2f: a leg cannot reach its sole target", phase)
        return BipedPose(np.asarray(position_pelvis_in_world, dtype=np.float64).copy(), float(yaw_pelvis_rad),
                         angles, dict(feet), float(phase), bool(reachable))

    def stance_pose(self, left: Any, right: Any) -> BipedPose:
        """Standing pose on two footholds (``(x, y, z, yaw)`` or objects with ``x_m, y_m, z_m, yaw_rad``; a
        tilted foothold's ankle follows its ``pitch_rad``/``roll_rad``)."""
        feet = {"left": as_foot_pose(left), "right": as_foot_pose(right)}
        position, yaw = standing_pelvis(feet["left"], feet["right"], self.robot.legs, self.pelvis_config)
        return self.solve(position, yaw, feet)

    def set_stance(self, left: Any, right: Any) -> BipedPose:
        """Stand on two footholds: compute, apply and remember the pose."""
        pose = self.stance_pose(left, right)
        self.footholds = dict(pose.feet)
        self.apply(pose)
        return pose

    def _resolve_stance(self, stance_foot: Any, swing_to: FootPose, swing_to_raw: Any) -> tuple[str, FootPose]:
        side = _side_name(stance_foot) if isinstance(stance_foot, str) else None
        if side is not None:
            if side not in self.footholds:
                raise ValueError("step_poses with a side name needs set_stance first")
            return side, self.footholds[side]
        stance = as_foot_pose(stance_foot)
        side = _side_name(getattr(stance_foot, "side", None))
        if side is None:
            other = _side_name(getattr(swing_to_raw, "side", None))
            if other is not None:
                side = "right" if other == "left" else "left"
        if side is None:  # the swing foot lands to the stance foot's left -> the stance foot is the right one
            d = np.array([swing_to.x_m - stance.x_m, swing_to.y_m - stance.y_m])
            lateral = -math.sin(stance.yaw_rad) * d[0] + math.cos(stance.yaw_rad) * d[1]
            side = "right" if lateral > 0 else "left"
        return side, stance

    def swing_trajectory(self, swing_from: Any, swing_to: Any, heightmap: AnyHeightMap | None,
                         phase: np.ndarray, lift_m: float | None = None) -> SwingTrajectory:
        """The swing foot's trajectory between two footholds (see :func:`bipedsim.robot.swing.swing_trajectory`)."""
        return swing_trajectory(as_foot_pose(swing_from), as_foot_pose(swing_to), heightmap,
                                self.robot.step_over_height_m, self.robot.foot_length_m, self.robot.foot_width_m,
                                phase, self.swing_config, lift_m)

    def step_poses(self, stance_foot: Any, swing_from: Any, swing_to: Any, heightmap: AnyHeightMap | None = None,
                   n_frames: int = 12, lift_m: float | None = None) -> list[BipedPose]:
        """Poses of one step: the swing foot travels from ``swing_from`` to ``swing_to`` over the terrain.

        Args:
            stance_foot: the planted foot: a side name (``"left"``/``"right"``, its pose taken from
                ``footholds``) or a foothold. A foothold's side comes from its ``side`` attribute, else from
                ``swing_to.side``, else from geometry (the swing foot lands on the stance foot's left or right).
            swing_from: where the swing foot starts.
            swing_to: where it lands.
            heightmap: terrain the swing must clear (ground truth or sensed); None for a bare floor.
            n_frames: number of poses; they sit at phases ``(i + 1) / n_frames``, so the last one is the
                standing pose on the new footholds and the first is one frame after the step's start.
            lift_m: the swing lift to use instead of the one the height map asks for (replaying a recorded
                step); ``last_lift_m`` holds the lift of the latest step either way.

        Returns:
            ``n_frames`` poses; ``footholds`` is updated to the new stance.
        """
        if n_frames < 1:
            raise ValueError(f"n_frames must be at least 1, got {n_frames}")
        to = as_foot_pose(swing_to)
        start = as_foot_pose(swing_from)
        stance_side, stance = self._resolve_stance(stance_foot, to, swing_to)
        swing_side = "right" if stance_side == "left" else "left"
        phase = np.arange(1, n_frames + 1, dtype=np.float64) / n_frames
        traj = self.swing_trajectory(start, to, heightmap, phase, lift_m)
        self.last_lift_m = traj.lift_m
        pelvis_xyz, pelvis_yaw = pelvis_trajectory(stance, stance_side, start, to, traj, self.robot.legs,
                                                   self.pelvis_config)
        poses = []
        for i in range(n_frames):
            if i == n_frames - 1:
                swing_pose = to
            else:
                x, y, z = traj.position_sole_in_world[i]
                # a tilted sole levels off as it lifts and takes the landing's tilt as it comes down
                w = float(phase[i])
                swing_pose = FootPose(float(x), float(y), float(z), float(wrap_angle(traj.yaw_rad[i])),
                                      pitch_rad=(1 - w) * start.pitch_rad + w * to.pitch_rad,
                                      roll_rad=(1 - w) * start.roll_rad + w * to.roll_rad)
            feet = {stance_side: stance, swing_side: swing_pose}
            poses.append(self.solve(pelvis_xyz[i], float(pelvis_yaw[i]), feet, float(phase[i])))
        self.footholds = {stance_side: stance, swing_side: to}
        return poses

    # ------------------------------------------------------------------------------------- PyBullet

    def apply(self, pose: BipedPose) -> None:
        """Set the URDF to ``pose`` (base pose and joint angles); rays and cameras see it at once."""
        # PyBullet places the base link's inertial frame: shift the pelvis frame's pose onto it
        quat = _quat_yaw(pose.yaw_pelvis_rad)
        position = pose.position_pelvis_in_world
        if np.any(self._base_inertial_xyz != 0.0):
            position = position + rot_z(pose.yaw_pelvis_rad) @ self._base_inertial_xyz
        if self._base_inertial_quat != (0.0, 0.0, 0.0, 1.0):
            quat = p.multiplyTransforms((0, 0, 0), quat, (0, 0, 0), self._base_inertial_quat)[1]
        p.resetBasePositionAndOrientation(self.body_id, position.tolist(), quat, physicsClientId=self.client)
        angles = pose.joint_angles_rad
        if angles:  # one call for all joints (a GUI client pays a round trip per call)
            p.resetJointStatesMultiDof(self.body_id, [self._joint_index[n] for n in angles],
                                       [[q] for q in angles.values()], physicsClientId=self.client)

    def joint_angles_rad(self) -> dict[str, float]:
        """Current angle of every revolute joint, read back from PyBullet [rad]."""
        return {name: float(p.getJointState(self.body_id, j, physicsClientId=self.client)[0])
                for name, j in self._joint_index.items()}

    def link_pose_in_world(self, link_name: str) -> tuple[np.ndarray, np.ndarray]:
        """``(position (3,), quaternion xyzw (4,))`` of a URDF link frame, from PyBullet's forward kinematics."""
        st = p.getLinkState(self.body_id, self._link_index[link_name], computeForwardKinematics=True,
                            physicsClientId=self.client)
        return np.asarray(st[4], dtype=np.float64), np.asarray(st[5], dtype=np.float64)

    def sole_frame_in_world(self, side: str) -> tuple[np.ndarray, np.ndarray]:
        """``(position (3,), rotation (3, 3))`` of a foot's sole frame, from PyBullet's forward kinematics."""
        chain = self.robot.chains[side]
        xyz, quat = self.link_pose_in_world(chain.foot_link)
        rot = np.asarray(p.getMatrixFromQuaternion(quat.tolist()), dtype=np.float64).reshape(3, 3)
        return xyz + rot @ chain.sole_in_last[:3, 3], rot @ chain.sole_in_last[:3, :3]

    def foot_pose_in_world(self, side: str) -> tuple[np.ndarray, float]:
        """Sole centre ``(xyz (3,), yaw_rad)`` of a foot (the description's sole frame)."""
        xyz, rot = self.sole_frame_in_world(side)
        return xyz, math.atan2(rot[1, 0], rot[0, 0])

    def foot_tilt_rad(self, side: str) -> float:
        """Angle between the sole's normal and +z [rad] (0 for a flat foot)."""
        _, rot = self.sole_frame_in_world(side)
        return float(np.arccos(np.clip(rot[2, 2], -1.0, 1.0)))

    def sensor_pose_in_world(self) -> tuple[np.ndarray, float]:
        """Position ``(3,)`` [m] and yaw [rad] of the description's sensor link (``sensor`` when none is named)."""
        xyz, quat = self.link_pose_in_world(self.robot.sensor_link or "sensor")
        return xyz, _yaw_of(quat)

    def sensor_offset_in_stance(self) -> tuple[float, float]:
        """``(forward_m, height_m)`` of the sensor link over the feet's midpoint in the nominal stance.

        The robot stands on a level floor at its nominal stance width, yaw 0; its pose is restored afterwards.
        Rounded to 1 micrometre.
        """
        saved = dict(self.footholds)
        w = self.robot.stance_width_m / 2
        self.apply(self.stance_pose((0.0, w, 0.0, 0.0), (0.0, -w, 0.0, 0.0)))
        xyz, _ = self.sensor_pose_in_world()
        if len(saved) == 2:
            self.set_stance(saved["left"], saved["right"])
        return round(float(xyz[0]), 6), round(float(xyz[2]), 6)

    def remove(self) -> None:
        """Remove the robot's body from the client."""
        p.removeBody(self.body_id, physicsClientId=self.client)


def _yaw_of(quat_xyzw: np.ndarray) -> float:
    x, y, z, w = (float(v) for v in quat_xyzw)
    return math.atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z))
