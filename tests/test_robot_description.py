"""Robot descriptions: what a URDF must contain, and the one-line errors when it does not."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from bipedsim.errors import RobotSpecError
from bipedsim.robot.numeric_ik import solve_leg_ik
from bipedsim.robot.spec import load_robot

ROBOTS = Path(__file__).resolve().parent.parent / "robots"


def _copy_biped(folder: Path, urdf_edit: tuple[str, str] | None = None, yaml_edit: tuple[str, str] | None = None
                ) -> Path:
    urdf = (ROBOTS / "biped.urdf").read_text()
    if urdf_edit is not None:
        assert urdf_edit[0] in urdf
        urdf = urdf.replace(*urdf_edit)
    (folder / "biped.urdf").write_text(urdf)
    text = (ROBOTS / "biped.yaml").read_text()
    if yaml_edit is not None:
        assert yaml_edit[0] in text
        text = text.replace(*yaml_edit)
    (folder / "robot.yaml").write_text(text)
    return folder / "robot.yaml"


def _line_of(path: Path, needle: str) -> int:
    return next(i for i, line in enumerate(path.read_text().splitlines(), 1) if needle in line)


def test_bundled_robots_load_with_their_chains() -> None:
    biped = load_robot("biped")
    assert biped.closed_form and biped.chains["left"].n == 6
    g1 = load_robot("g1")
    assert not g1.closed_form
    assert g1.chains["left"].joint_names[0] == "left_hip_pitch_joint"
    assert g1.sensor_link == "mid360_link"


def test_missing_joint_is_one_line_naming_key_and_line(tmp_path: Path) -> None:
    path = _copy_biped(tmp_path, yaml_edit=("left_hip_pitch, left_knee,", "left_hip_pitch, left_kneee,"))
    with pytest.raises(RobotSpecError) as e:
        load_robot(path)
    msg = str(e.value)
    assert "legs.left.joints[3]" in msg and "'left_kneee' is not in the URDF" in msg
    assert f":{_line_of(path, 'left_kneee')}:" in msg


def test_chain_that_does_not_reach_the_named_foot(tmp_path: Path) -> None:
    path = _copy_biped(tmp_path, yaml_edit=("    sole_link: left_sole", "    sole_link: right_sole"))
    with pytest.raises(RobotSpecError, match=r"legs\.left\.joints.*do not form the leg chain from 'pelvis' to "
                                             r"'right_sole'"):
        load_robot(path)


def test_prismatic_knee_is_refused(tmp_path: Path) -> None:
    path = _copy_biped(tmp_path, urdf_edit=('<joint name="left_knee" type="revolute">',
                                            '<joint name="left_knee" type="prismatic">'))
    with pytest.raises(RobotSpecError, match=r"legs\.left\.joints\[3\].*'left_knee' is prismatic.*must be revolute"):
        load_robot(path)


def test_foot_rectangle_must_match_the_sole(tmp_path: Path) -> None:
    path = _copy_biped(tmp_path, yaml_edit=("foot: {length: 0.20, width: 0.10}", "foot: {length: 0.30, width: 0.10}"))
    with pytest.raises(RobotSpecError, match=r"foot\.length.*does not match the sole of 'left_foot'"):
        load_robot(path)


def test_missing_sensor_link_and_unknown_home_joint(tmp_path: Path) -> None:
    path = _copy_biped(tmp_path, yaml_edit=("sensor_link: sensor", "sensor_link: lidar"))
    with pytest.raises(RobotSpecError, match=r"sensor_link.*'lidar' is not in the URDF"):
        load_robot(path)
    path = _copy_biped(tmp_path, yaml_edit=("footsteps:\n", "home: {left_elbo: 0.2}\nfootsteps:\n"))
    with pytest.raises(RobotSpecError, match=r"home\.left_elbo"):
        load_robot(path)


def test_cli_prints_one_line_and_exits_2(tmp_path: Path) -> None:
    path = _copy_biped(tmp_path, urdf_edit=('<joint name="left_knee" type="revolute">',
                                            '<joint name="left_knee" type="prismatic">'))
    out = subprocess.run([sys.executable, "-m", "bipedsim", "plan", "office", "--robot", str(path),
                          "--out", str(tmp_path / "o")], capture_output=True, text=True, timeout=120)
    assert out.returncode == 2
    lines = [line for line in out.stderr.splitlines() if line.strip()]
    assert len(lines) == 1 and "prismatic" in lines[0] and "Traceback" not in out.stderr


def test_numeric_ik_matches_the_closed_form_biped() -> None:
    """The numerical IK, forced on the bundled biped, reaches the targets the closed form reaches."""
    biped = load_robot("biped")
    chain = biped.chains["left"]
    rng = np.random.default_rng(3)
    q_prev = np.array([0.0, 0.0, -0.3, 0.6, -0.3, 0.0])
    for _ in range(20):
        q = q_prev + rng.uniform(-0.15, 0.15, 6)
        target = chain.sole_in_base(q)
        res = solve_leg_ik(chain, target, q_prev)
        got = chain.sole_in_base(res.angles_rad)
        assert res.reachable
        assert np.linalg.norm(got[:3, 3] - target[:3, 3]) < 1e-3
        q_prev = res.angles_rad


def test_numeric_ik_reports_an_unreachable_target() -> None:
    chain = load_robot("g1").chains["left"]
    target = chain.sole_in_base(np.zeros(chain.n))
    target[2, 3] -= 0.3  # 30 cm below the stretched leg
    res = solve_leg_ik(chain, target, np.zeros(chain.n))
    assert not res.reachable and res.position_error_m > 0.1


def test_robot_check_passes_the_bundled_robots_and_names_an_unreachable_step(tmp_path: Path) -> None:
    from bipedsim.cli import main

    for name in ("biped", "g1"):
        assert main(["robot", "check", str(ROBOTS / f"{name}.yaml"), "--out", str(tmp_path / name)]) == 0
        assert (tmp_path / name / "robot.png").is_file() and (tmp_path / name / "footsteps.png").is_file()
    path = _copy_biped(tmp_path, yaml_edit=("  - {dx: 0.00, dy: 0.20, dyaw: 0.0, cost: 0.10}",
                                            "  - {dx: 0.00, dy: 0.20, dyaw: 0.0, cost: 0.10}\n"
                                            "  - {dx: 1.10, dy: 0.20, dyaw: 0.0, cost: 1.10}"))
    import contextlib
    import io

    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        assert main(["robot", "check", str(path), "--out", str(tmp_path / "x")]) == 1
    assert "unreachable: footsteps[1] (dx 1.1" in out.getvalue()


def test_closed_form_ik_reports_a_pose_beyond_the_joint_limits() -> None:
    """The closed form reaches a foot yawed 1.2 rad out, but the hip yaw limit is 0.9 rad: infeasible."""
    import pybullet as p

    from bipedsim.pbclient import connect
    from bipedsim.robot.biped import KinematicBiped
    from bipedsim.robot.footpose import FootPose
    from bipedsim.robot.leg_ik import leg_inverse_kinematics, rot_z

    robot = load_robot("biped")
    assert robot.closed_form
    client = connect()
    try:
        biped = KinematicBiped(client, robot)
        w = robot.stance_width_m / 2
        right = FootPose(0.0, -w, 0.0, 0.0)
        level = biped.stance_pose(FootPose(0.0, w, 0.0, 0.0), right)
        assert level.reachable
        for yaw, feasible in ((0.5, True), (1.2, False)):
            left = FootPose(0.0, w, 0.0, yaw)
            geometric = leg_inverse_kinematics(robot.legs, "left", level.position_pelvis_in_world, np.eye(3),
                                               left.position_in_world, rot_z(yaw))
            assert geometric.reachable  # the leg is long enough either way
            pose = biped.solve(level.position_pelvis_in_world, 0.0, {"left": left, "right": right})
            assert pose.reachable is feasible
            assert (abs(pose.joint_angles_rad["left_hip_yaw"]) <= biped.joint_limits_rad["left_hip_yaw"][1]) \
                is feasible
    finally:
        p.disconnect(physicsClientId=client)
