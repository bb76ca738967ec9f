"""The kinematic URDF biped: leg IK, swing clearance, foot placement, joint limits, invisibility to rays."""

from __future__ import annotations

import math
from collections.abc import Iterator

import numpy as np
import pybullet as p
import pytest

from bipedsim.angles import wrap_angle
from bipedsim.pbclient import connect
from bipedsim.robot.biped import BipedPose, KinematicBiped
from bipedsim.robot.footpose import FootPose, as_foot_pose
from bipedsim.robot.leg_ik import leg_forward_kinematics, leg_inverse_kinematics, rot_z
from bipedsim.robot.spec import LegGeometry, RobotSpec, load_robot
from bipedsim.robot.swing import SwingConfig, swing_trajectory
from bipedsim.sensing.heightmap import SURFACE, HeightMap
from bipedsim.sensing.rays import cast_rays

POS_TOL_M = 0.01
YAW_TOL_RAD = math.radians(2.0)


@pytest.fixture(scope="module")
def robot() -> RobotSpec:
    return load_robot("biped")


@pytest.fixture(scope="module")
def client() -> Iterator[int]:
    cid = connect()
    yield cid
    p.disconnect(cid)


@pytest.fixture()
def biped(client: int, robot: RobotSpec) -> Iterator[KinematicBiped]:
    b = KinematicBiped(client, robot)
    yield b
    b.remove()


def relative(stance: FootPose, dx: float, dy: float, dz: float, dyaw: float) -> FootPose:
    """A foothold placed relative to ``stance`` in its own frame."""
    c, s = math.cos(stance.yaw_rad), math.sin(stance.yaw_rad)
    return FootPose(stance.x_m + c * dx - s * dy, stance.y_m + s * dx + c * dy, stance.z_m + dz,
                    float(wrap_angle(stance.yaw_rad + dyaw)))


def assert_feet_on(biped: KinematicBiped, feet: dict[str, FootPose]) -> None:
    for side, target in feet.items():
        xyz, yaw = biped.foot_pose_in_world(side)
        assert np.linalg.norm(xyz - target.position_in_world) < POS_TOL_M, (side, xyz, target)
        assert abs(wrap_angle(yaw - target.yaw_rad)) < YAW_TOL_RAD, (side, yaw, target)
        assert biped.foot_tilt_rad(side) < YAW_TOL_RAD, side


def assert_within_limits(biped: KinematicBiped, pose: BipedPose) -> None:
    assert pose.reachable
    for name, q in pose.joint_angles_rad.items():
        lo, hi = biped.joint_limits_rad[name]
        assert lo - 1e-9 <= q <= hi + 1e-9, (name, q, lo, hi, pose.phase)


def box_heightmap(boxes: list[tuple[float, float, float, float, float]]) -> HeightMap:
    """A fully known 0.02 m map over (-2, -2)..(2, 2) with axis-aligned boxes (x0, y0, x1, y1, height)."""
    hm = HeightMap.empty((4.0, 4.0), 0.02, origin_xy=(-2.0, -2.0))
    xs, ys = hm.cell_centers()
    gx, gy = np.meshgrid(xs, ys)
    for x0, y0, x1, y1, h in boxes:
        hm.heights_m[(gx >= x0) & (gx <= x1) & (gy >= y0) & (gy <= y1)] = h
    hm.state[:] = SURFACE
    return hm


# ---------------------------------------------------------------------------------------------- leg IK

def test_leg_ik_inverts_forward_kinematics() -> None:
    leg = LegGeometry()
    rng = np.random.default_rng(1)
    for i in range(500):
        side = "left" if i % 2 else "right"
        pelvis = rng.uniform(-1.0, 1.0, 3)
        r_pelvis = rot_z(rng.uniform(-math.pi, math.pi))
        sole_in_pelvis = np.array([rng.uniform(-0.25, 0.25), (1 if side == "left" else -1) * 0.09
                                   + rng.uniform(-0.1, 0.1), rng.uniform(-0.6, -0.25)])
        r_foot = r_pelvis @ rot_z(rng.uniform(-0.8, 0.8))
        res = leg_inverse_kinematics(leg, side, pelvis, r_pelvis, pelvis + r_pelvis @ sole_in_pelvis, r_foot)
        assert res.reachable
        pos, rot = leg_forward_kinematics(leg, side, pelvis, r_pelvis, res.angles_rad)
        np.testing.assert_allclose(pos, pelvis + r_pelvis @ sole_in_pelvis, atol=1e-9)
        np.testing.assert_allclose(rot, r_foot, atol=1e-9)


def test_leg_ik_flags_unreachable_targets() -> None:
    leg = LegGeometry()
    res = leg_inverse_kinematics(leg, "left", np.zeros(3), np.eye(3), np.array([0.0, 0.09, -0.8]), np.eye(3))
    assert not res.reachable
    assert res.angles_rad[3] == pytest.approx(0.0, abs=1e-6)  # straight knee


def test_urdf_matches_numpy_forward_kinematics(biped: KinematicBiped, robot: RobotSpec) -> None:
    rng = np.random.default_rng(2)
    for _ in range(20):
        angles = {}
        for name, (lo, hi) in biped.joint_limits_rad.items():
            angles[name] = float(rng.uniform(lo, hi))
        pelvis = rng.uniform(-1.0, 1.0, 3)
        yaw = float(rng.uniform(-math.pi, math.pi))
        biped.apply(BipedPose(pelvis, yaw, angles, {}))
        for side in ("left", "right"):
            q = np.array([angles[f"{side}_{j}"] for j in ("hip_yaw", "hip_roll", "hip_pitch", "knee",
                                                           "ankle_pitch", "ankle_roll")])
            pos, _ = leg_forward_kinematics(robot.legs, side, pelvis, rot_z(yaw), q)
            xyz, _ = biped.foot_pose_in_world(side)
            np.testing.assert_allclose(xyz, pos, atol=1e-6)


# ------------------------------------------------------------------------------------------ standing

@pytest.mark.parametrize("yaw", [0.0, 0.7, -2.5, math.pi])
@pytest.mark.parametrize("width", [0.14, 0.18, 0.34])
@pytest.mark.parametrize("dz", [0.0, 0.15, -0.15])
def test_set_stance_puts_the_feet_on_the_footholds(biped: KinematicBiped, yaw: float, width: float,
                                                   dz: float) -> None:
    right = FootPose(1.0, -2.0, 0.3, yaw)
    left = relative(right, 0.1, width, dz, 0.3)
    pose = biped.set_stance((left.x_m, left.y_m, left.z_m, left.yaw_rad), right)
    assert_within_limits(biped, pose)
    assert_feet_on(biped, {"left": left, "right": right})


def test_sensor_is_at_head_height_when_standing(biped: KinematicBiped, robot: RobotSpec) -> None:
    biped.set_stance((2.0, 1.0 + robot.stance_width_m / 2, 0.0, 0.0), (2.0, 1.0 - robot.stance_width_m / 2, 0.0, 0.0))
    xyz, yaw = biped.sensor_pose_in_world()
    assert xyz[2] == pytest.approx(1.2, abs=0.01)
    assert xyz[:2] == pytest.approx([2.05, 1.0], abs=0.01)
    assert yaw == pytest.approx(0.0, abs=1e-6)
    # a humanoid's knees are bent forward when standing
    assert biped.joint_angles_rad()["left_knee"] > 0.3


def test_foothold_objects_and_sides(biped: KinematicBiped) -> None:
    from bipedsim.planning.footsteps import Foothold  # a FootPose with a side

    left, right = Foothold(0.0, 0.09, 0.0, 0.0, "left"), Foothold(0.0, -0.09, 0.0, 0.0, "right")
    biped.set_stance(left, right)
    new_left = Foothold(0.3, 0.09, 0.0, 0.0, "left")
    poses = biped.step_poses(right, left, new_left, None, n_frames=5)
    assert len(poses) == 5 and poses[-1].phase == 1.0
    assert poses[0].feet["right"] == as_foot_pose(right)  # the stance foot never moves
    biped.apply(poses[-1])
    assert_feet_on(biped, {"left": as_foot_pose(new_left), "right": as_foot_pose(right)})
    # plain tuples: the side follows from geometry (the swing foot lands to the left of the stance foot)
    poses = biped.step_poses((0.0, -0.09, 0.0, 0.0), (0.3, 0.09, 0.0, 0.0), (0.6, 0.09, 0.0, 0.0), None, 4)
    assert poses[-1].feet["left"].x_m == pytest.approx(0.6)
    # a side name takes the stance foot's pose from the last stance
    poses = biped.step_poses("left", (0.0, -0.09, 0.0, 0.0), (0.8, -0.09, 0.0, 0.0), None, 4)
    assert poses[-1].feet["left"].x_m == pytest.approx(0.6)
    assert poses[-1].feet["right"].x_m == pytest.approx(0.8)


# ---------------------------------------------------------------------------------------------- steps

def walk(rng: np.random.Generator, n_steps: int) -> Iterator[tuple[str, FootPose, FootPose, FootPose]]:
    """Random steps within the robot's range: (stance side, stance, swing from, swing to)."""
    feet = {"left": FootPose(0.0, 0.09, 0.0, 0.0), "right": FootPose(0.0, -0.09, 0.0, 0.0)}
    stance_side = "right"
    for _ in range(n_steps):
        swing_side = "left" if stance_side == "right" else "right"
        sign = 1.0 if swing_side == "left" else -1.0
        dx = float(rng.uniform(-0.10, 0.45))
        dy = float(rng.uniform(0.14, 0.34 if abs(dx) < 0.3 else 0.26))
        dyaw = float(rng.uniform(-0.35, 0.7 if abs(dx) < 0.25 else 0.3))
        dz = float(rng.uniform(-0.15, 0.15))
        to = relative(feet[stance_side], dx, sign * dy, dz, sign * dyaw)
        yield stance_side, feet[stance_side], feet[swing_side], to
        feet[swing_side] = to
        stance_side = swing_side


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_every_step_lands_on_its_foothold_within_joint_limits(biped: KinematicBiped, seed: int) -> None:
    rng = np.random.default_rng(seed)
    biped.set_stance((0.0, 0.09, 0.0, 0.0), (0.0, -0.09, 0.0, 0.0))
    for stance_side, stance, swing_from, swing_to in walk(rng, 15):
        poses = biped.step_poses(stance, swing_from, swing_to, None, n_frames=10)
        for pose in poses:
            assert_within_limits(biped, pose)
        biped.apply(poses[-1])
        swing_side = "left" if stance_side == "right" else "right"
        assert_feet_on(biped, {stance_side: stance, swing_side: swing_to})


@pytest.mark.parametrize(("dx", "width", "dz"), [(0.45, 0.18, 0.0), (0.45, 0.34, 0.0), (0.40, 0.14, 0.15),
                                                 (0.40, 0.26, -0.15), (0.0, 0.34, 0.15), (-0.10, 0.18, -0.15)])
def test_extreme_steps(biped: KinematicBiped, dx: float, width: float, dz: float) -> None:
    right = FootPose(0.0, -0.09, 0.0, 0.3)
    start = relative(right, -dx, width, -dz, 0.0)
    end = relative(right, dx, width, dz, 0.0)
    biped.set_stance(start, right)
    poses = biped.step_poses("right", start, end, None, n_frames=12)
    for pose in poses:
        assert_within_limits(biped, pose)
    biped.apply(poses[-1])
    assert_feet_on(biped, {"left": end, "right": right})


# -------------------------------------------------------------------------------------------- swing

def test_swing_apex_clears_an_obstacle_under_its_path(biped: KinematicBiped, robot: RobotSpec) -> None:
    obstacle = (0.15, -0.5, 0.25, 0.5, 0.10)  # a 0.1 m high, 0.1 m wide bar across the path
    hm = box_heightmap([obstacle])
    start, end = FootPose(0.0, 0.09, 0.0, 0.0), FootPose(0.40, 0.09, 0.0, 0.0)
    biped.set_stance(start, FootPose(0.2 - 0.0, -0.09, 0.0, 0.0))
    poses = biped.step_poses("right", start, end, hm, n_frames=60)
    half_l = robot.foot_length_m / 2
    over = 0
    for pose in poses:
        biped.apply(pose)
        xyz, _ = biped.foot_pose_in_world("left")
        if xyz[0] + half_l > obstacle[0] and xyz[0] - half_l < obstacle[2]:  # footprint above the bar
            over += 1
            assert xyz[2] >= obstacle[4] + 0.02, (pose.phase, xyz)
        assert_within_limits(biped, pose)
    assert over >= 5
    assert max(pose.feet["left"].z_m for pose in poses) < obstacle[4] + 0.25  # no needless high lift
    assert_feet_on(biped, {"left": end})


def test_swing_on_a_flat_floor_lifts_the_minimum() -> None:
    cfg = SwingConfig()
    phase = np.linspace(0.0, 1.0, 41)
    traj = swing_trajectory(FootPose(0, 0, 0.0, 0), FootPose(0.3, 0, 0.05, 0.4), box_heightmap([]), 0.12,
                            0.2, 0.1, phase, cfg)
    assert traj.lift_m == pytest.approx(cfg.min_lift_m)
    assert 0.025 + cfg.min_lift_m <= traj.apex_z_m <= 0.05 + cfg.min_lift_m
    assert traj.feasible and traj.within_step_over
    np.testing.assert_allclose(traj.position_sole_in_world[0], [0.0, 0.0, 0.0], atol=1e-12)
    np.testing.assert_allclose(traj.position_sole_in_world[-1], [0.3, 0.0, 0.05], atol=1e-12)
    assert traj.yaw_rad[-1] == pytest.approx(0.4)
    # unknown cells are not terrain
    unknown = box_heightmap([(0.1, -1.0, 0.2, 1.0, 0.5)])
    unknown.state[:] = 0
    assert swing_trajectory(FootPose(0, 0, 0.0, 0), FootPose(0.3, 0, 0.0, 0), unknown, 0.12, 0.2, 0.1, phase,
                            cfg).lift_m == pytest.approx(cfg.min_lift_m)


def test_swing_clears_the_edge_of_a_step_up_and_flags_tall_terrain() -> None:
    phase = np.linspace(0.0, 1.0, 201)
    step = box_heightmap([(0.30, -1.0, 2.0, 1.0, 0.15)])
    cfg = SwingConfig()
    traj = swing_trajectory(FootPose(0, 0, 0.0, 0), FootPose(0.45, 0, 0.15, 0), step, 0.12, 0.2, 0.1, phase, cfg)
    toe = traj.position_sole_in_world[:, 0] + 0.1
    heel = toe - 0.2
    # toe above the step while the heel is still outside the (inflated) landing footprint
    over_edge = (toe > 0.30 - cfg.footprint_margin_m) & (heel < 0.35 - cfg.footprint_margin_m - 1e-3)
    assert np.count_nonzero(over_edge) > 10
    assert np.all(traj.position_sole_in_world[over_edge, 2] >= 0.15 + cfg.margin_m - 1e-6)
    assert traj.feasible and traj.within_step_over
    wall = box_heightmap([(0.15, -1.0, 0.20, 1.0, 0.3)])
    tall = swing_trajectory(FootPose(0, 0, 0.0, 0), FootPose(0.40, 0, 0.0, 0), wall, 0.12, 0.2, 0.1, phase, cfg)
    assert not tall.within_step_over
    assert tall.apex_z_m >= 0.3 + cfg.margin_m


# --------------------------------------------------------------------------------------------- rays

def test_rays_pass_through_the_robot(biped: KinematicBiped) -> None:
    client = biped.client
    floor = p.createMultiBody(0, p.createCollisionShape(p.GEOM_BOX, halfExtents=[3, 3, 0.01],
                                                        physicsClientId=client),
                              basePosition=[0, 0, -0.01], physicsClientId=client)
    try:
        biped.set_stance((0.0, 0.09, 0.0, 0.0), (0.0, -0.09, 0.0, 0.0))
        for j in range(-1, p.getNumJoints(biped.body_id, physicsClientId=client)):
            assert p.getCollisionShapeData(biped.body_id, j, physicsClientId=client) == ()
        # straight down through the head, torso, pelvis and both feet: every ray reaches the floor
        xy = np.array([[0.0, 0.0], [0.05, 0.0], [0.0, 0.09], [0.0, -0.09], [0.08, 0.09], [-0.08, -0.09]])
        a = np.column_stack([xy, np.full(len(xy), 2.0)])
        b = np.column_stack([xy, np.full(len(xy), -0.5)])
        hits = cast_rays(client, a, b)
        assert np.all(hits.body == floor)
        np.testing.assert_allclose(hits.position[:, 2], 0.0, atol=1e-6)
        # sideways through the legs, torso and head: nothing is hit
        z = np.array([0.03, 0.3, 0.6, 0.9, 1.15])
        a = np.column_stack([np.full(len(z), -1.0), np.zeros(len(z)), z])
        b = np.column_stack([np.full(len(z), 1.0), np.zeros(len(z)), z])
        assert not np.any(cast_rays(client, a, b).hit)
    finally:
        p.removeBody(floor, physicsClientId=client)
