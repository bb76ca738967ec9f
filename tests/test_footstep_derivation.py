"""``bipedsim robot footsteps``: a footstep set derived from the robot's kinematics.

The bundled biped's derived set is written by the CLI, read back as a robot description, checked by
``bipedsim robot check``, derived again (printed to stdout) to the same values, and planned through the
office with full knowledge: its path must be within 5 % of the hand-written set's.
"""

from __future__ import annotations

import contextlib
import io
import math
from pathlib import Path

import pytest

from bipedsim.cli import main
from bipedsim.errors import RobotSpecError
from bipedsim.planning.footsteps import TerrainConfig
from bipedsim.robot.footstep_derivation import feet_collide
from bipedsim.robot.footstep_yaml import footsteps_block
from bipedsim.robot.spec import RobotSpec, load_robot
from bipedsim.robot.spec_types import Footstep
from bipedsim.specio import SpecReader

ROBOTS = Path(__file__).resolve().parent.parent / "robots"


def _cli(*argv: str) -> tuple[int, str]:
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        rc = main(list(argv))
    return rc, out.getvalue()


@pytest.fixture(scope="module")
def derived(tmp_path_factory: pytest.TempPathFactory) -> RobotSpec:
    """The bundled biped with its derived footstep set, written by the CLI into another folder."""
    path = tmp_path_factory.mktemp("derived") / "sub" / "biped-derived.yaml"
    rc, out = _cli("robot", "footsteps", "biped", "--out", str(path))
    assert rc == 0 and f"wrote {path}" in out
    return load_robot(path)


def test_derived_set_is_a_spread_reachable_lattice_set(derived: RobotSpec, tmp_path: Path) -> None:
    hand = load_robot("biped")
    assert derived.urdf_path.resolve() == hand.urdf_path.resolve()
    assert derived.legs == hand.legs and derived.foot_length_m == hand.foot_length_m  # only the set changed
    steps = derived.footsteps
    assert len(steps) == 20 and len(set(steps)) == 20
    lattice, yaw_step = 0.04, TerrainConfig().yaw_step_rad
    for f in steps:
        assert abs(f.dx_m / lattice - round(f.dx_m / lattice)) < 1e-6
        assert abs(f.dy_m / lattice - round(f.dy_m / lattice)) < 1e-6
        assert abs(f.dyaw_rad / yaw_step - round(f.dyaw_rad / yaw_step)) < 1e-3
        assert not feet_collide(f.dx_m, f.dy_m, f.dyaw_rad, hand.foot_length_m, hand.foot_width_m, 0.0)
    nominal = 0.20  # the stance width 0.18 m on the 0.04 m lattice
    assert (0.0, nominal, 0.0) in {(f.dx_m, f.dy_m, f.dyaw_rad) for f in steps}  # stepping in place
    ahead = [f.dx_m for f in steps if f.dy_m == nominal and f.dyaw_rad == 0.0]
    assert max(ahead) >= 0.36 and min(ahead) < 0  # a long step forward and one back
    assert max(f.dyaw_rad for f in steps) > 0.7 and min(f.dyaw_rad for f in steps) < -0.7  # both ways round
    assert len({f.dy_m for f in steps}) >= 4  # side steps in and out
    cheapest_straight = min((f for f in steps if f.dyaw_rad == 0.0 and f.dx_m > 0), key=lambda f: f.cost / f.dx_m)
    assert all(f.cost > 0 for f in steps) and cheapest_straight.dx_m == max(ahead)
    # every derived step passes the same check as a hand-written set (level, up and down)
    assert _cli("robot", "check", str(derived.source), "--out", str(tmp_path / "check"))[0] == 0


def test_derivation_is_deterministic_and_prints_the_block(derived: RobotSpec) -> None:
    rc, out = _cli("robot", "footsteps", "biped", "--out", "-")
    assert rc == 0 and out.startswith("# Derived by `bipedsim robot footsteps`")
    r = SpecReader.from_text(out, "stdout.yaml", RobotSpecError)
    printed = tuple(Footstep(float(s["dx"]), float(s["dy"]), float(s["dyaw"]), float(s["cost"]))
                    for s in r.data["footsteps"])
    assert printed == derived.footsteps


def test_footsteps_block_reads_back() -> None:
    steps = (Footstep(0.0, 0.2, 0.0, 0.1), Footstep(-0.12, 0.24, -0.3927, 0.284), Footstep(0.4, 0.2, 0.7854, 1.0))
    data = SpecReader.from_text(footsteps_block(steps, "two\nlines"), "x.yaml", RobotSpecError).data
    assert [tuple(float(v) for v in (s["dx"], s["dy"], s["dyaw"], s["cost"])) for s in data["footsteps"]] == [
        (f.dx_m, f.dy_m, f.dyaw_rad, f.cost) for f in steps]


def test_feet_collide_with_a_gap() -> None:
    # feet 0.20 x 0.10 m: side by side 0.10 m apart touch; 0.13 m apart leave a 0.03 m gap
    assert feet_collide(0.0, 0.10, 0.0, 0.20, 0.10, 0.0)
    assert not feet_collide(0.0, 0.13, 0.0, 0.20, 0.10, 0.02)
    assert feet_collide(0.0, 0.13, 0.0, 0.20, 0.10, 0.04)
    assert not feet_collide(0.24, 0.0, 0.0, 0.20, 0.10, 0.02)  # ahead, in line
    assert not feet_collide(0.0, 0.14, 0.0, 0.20, 0.10, 0.0)
    assert feet_collide(0.0, 0.14, math.pi / 2, 0.20, 0.10, 0.0)  # turned across: its length reaches over


def test_footsteps_refuses_to_write_over_its_input(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    for target in (ROBOTS / "biped.yaml", ROBOTS / "biped.urdf"):
        assert main(["robot", "footsteps", str(ROBOTS / "biped.yaml"), "--out", str(target)]) == 2
        err = capsys.readouterr().err.strip()
        assert err.count("\n") == 0 and "is an input of this command" in err


def test_derived_set_plans_the_office_within_5_percent_of_the_hand_written(derived: RobotSpec) -> None:
    from bipedsim.planning.full_knowledge import plan_with_full_knowledge
    from bipedsim.sensing.ground_truth import ground_truth_heightmap
    from bipedsim.world import load_world
    from bipedsim.world.scene import BuildingScene

    world = load_world("office")
    scene = BuildingScene.create(world)
    try:
        heightmap = ground_truth_heightmap(scene, 0.02)
    finally:
        scene.close()
    lengths = []
    for robot in (load_robot("biped"), derived):
        # the expansion cap, not the clock, bounds the search: the plans are the same on any machine
        fk = plan_with_full_knowledge(world, heightmap, robot, budget_s=900.0, max_expansions=400_000)
        assert fk.plan.reached_goal, fk.plan.status
        lengths.append(fk.plan.path_length_m)
    hand_m, derived_m = lengths
    assert derived_m <= 1.05 * hand_m, (derived_m, hand_m)


def test_description_copy_keeps_the_text_and_finds_the_urdf(tmp_path: Path) -> None:
    from bipedsim.robot.footstep_yaml import description_with_footsteps

    src = tmp_path / "robot"
    src.mkdir()
    (src / "biped.urdf").write_text((ROBOTS / "biped.urdf").read_text())
    text = (ROBOTS / "biped.yaml").read_text().replace("footsteps:\n", "footsteps:   # typed by hand\n")
    text += "# about the body\nbody_box: {length: 0.3, width: 0.5}\n"  # a key after the set, with its comment
    (src / "robot.yaml").write_text(text)
    robot = load_robot(src / "robot.yaml")
    steps = (Footstep(0.0, 0.2, 0.0, 0.1), Footstep(0.24, 0.2, 0.0, 0.34))
    beside = description_with_footsteps(robot, steps, src / "derived.yaml")
    assert "urdf: biped.urdf" in beside and "typed by hand" not in beside
    assert beside.split("footsteps:")[0] == text.split("footsteps:")[0]  # everything before the set is kept
    assert beside.endswith("# about the body\nbody_box: {length: 0.3, width: 0.5}\n")
    (tmp_path / "elsewhere").mkdir()
    away = tmp_path / "elsewhere" / "derived.yaml"
    away.write_text(description_with_footsteps(robot, steps, away))
    copy = load_robot(away)
    assert copy.footsteps == steps and copy.body_box_m == (0.3, 0.5)
    assert copy.urdf_path.resolve() == (src / "biped.urdf").resolve()
