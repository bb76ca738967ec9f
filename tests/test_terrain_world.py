"""Ramps, pits, heightfields and stepping stones: parsing errors, meshes and the ground-truth height map."""

from __future__ import annotations

import textwrap
from pathlib import Path

import numpy as np
import pytest

from bipedsim.errors import WorldSpecError
from bipedsim.sensing.ground_truth import ground_truth_heightmap
from bipedsim.world import load_world
from bipedsim.world.building import build_meshes
from bipedsim.world.scene import BuildingScene

WORLD = textwrap.dedent("""\
    name: rough
    size: [12.0, 4.0]
    ramps:
      - {id: r1, from: [1.0, 2.0], to: [4.0, 2.0], width: 1.5, rise: 0.25}
    pits:
      - {id: p1, center: [6.0, 2.0], size: [1.2, 3.0], depth: 0.8}
    obstacles:
      - {shape: box, center: [6.0, 2.0], size: [0.3, 0.3, 0.85], base: -0.8}
    heightfields:
      - {id: h1, center: [9.5, 1.0], size: [2.0, 1.0], rubble: {seed: 3, max_height: 0.08, bump_size: 0.15}}
      - {id: h2, center: [9.5, 3.0], size: [2.0, 1.0], file: bumps.npy, scale: 0.5}
    start: {position: [0.5, 0.5]}
    goal: {position: [11.0, 3.0]}
    """)


def write(tmp_path: Path, text: str) -> Path:
    np.save(tmp_path / "bumps.npy", np.array([[0.0, 0.1, 0.2], [0.0, 0.1, 0.2]]))
    p = tmp_path / "w.yaml"
    p.write_text(text)
    return p


def test_terrain_world_parses(tmp_path: Path) -> None:
    w = load_world(write(tmp_path, WORLD))
    assert w.ramps[0].rise_m == 0.25 and w.ramps[0].length_m == 3.0
    assert w.pits[0].depth_m == 0.8 and w.max_pit_depth_m == 0.8
    assert w.obstacles[0].base_z_m == -0.8
    assert w.heightfields[0].rubble is not None and w.heightfields[1].source == tmp_path / "bumps.npy"
    assert np.allclose(w.heightfields[1].heights_m[0], [0.0, 0.05, 0.1])
    again = load_world(write(tmp_path, WORLD))
    assert np.array_equal(w.heightfields[0].heights_m, again.heightfields[0].heights_m)  # seeded
    assert w.heightfields[0].heights_m.min() >= 0.0 and w.heightfields[0].heights_m.max() <= 0.08
    assert w.max_height_m >= 0.25


@pytest.mark.parametrize(("old", "new", "key", "line"), [
    ("width: 1.5, rise: 0.25}", "width: 1.5, rise: -0.25}", "ramps[0].rise", 4),
    ("to: [4.0, 2.0]", "to: [1.0, 2.0]", "ramps[0]", 4),
    ("width: 1.5,", "width: -1.5,", "ramps[0].width", 4),
    ("depth: 0.8}", "depth: 0}", "pits[0].depth", 6),
    ("depth: 0.8}", "depth: 0.8, tilt: 1}", "pits[0].tilt", 6),
    ("size: [1.2, 3.0]", "size: [1.2]", "pits[0].size", 6),
    ("base: -0.8}", "base: -0.9}", "obstacles[0].base", 8),
    ("center: [6.0, 2.0], size: [0.3", "center: [3.0, 2.0], size: [0.3", "obstacles[0].base", 8),
    ("file: bumps.npy", "file: missing.npy", "heightfields[1].file", 11),
    ("file: bumps.npy", "file: bumps.txt", "heightfields[1].file", 11),
    ("rubble: {seed: 3,", "rubble: {seed: -3,", "heightfields[0].rubble.seed", 10),
    ("max_height: 0.08", "max_height: 0.08, spikes: 2", "heightfields[0].rubble.spikes", 10),
    ("file: bumps.npy, scale: 0.5", "scale: 0.5", "heightfields[1]", 11),
    ("  - {id: p1, center: [6.0, 2.0], size: [1.2, 3.0], depth: 0.8}\n", "  3\n", "pits", 5),
])
def test_bad_terrain_values_name_key_and_line(tmp_path: Path, old: str, new: str, key: str, line: int) -> None:
    assert old in WORLD
    text = WORLD.replace(old, new, 1)
    with pytest.raises(WorldSpecError) as err:
        load_world(write(tmp_path, text))
    assert err.value.key == key, str(err.value)
    assert err.value.line == line, str(err.value)


def test_bad_grid_file_contents(tmp_path: Path) -> None:
    p = write(tmp_path, WORLD)
    np.save(tmp_path / "bumps.npy", np.array([1.0, 2.0, 3.0]))
    with pytest.raises(WorldSpecError, match="2-D grid") as err:
        load_world(p)
    assert err.value.key == "heightfields[1].file"
    np.save(tmp_path / "bumps.npy", -np.ones((3, 3)))
    with pytest.raises(WorldSpecError, match="negative"):
        load_world(p)


def test_png_grid_reads_grey_levels_as_heights(tmp_path: Path) -> None:
    from PIL import Image

    img = np.zeros((2, 3), np.uint8)
    img[0, :] = 255  # the image's top row is the rectangle's high-y edge
    Image.fromarray(img).save(tmp_path / "g.png")
    w = load_world(write(tmp_path, WORLD.replace("bumps.npy", "g.png")))
    h = w.heightfields[1].heights_m
    assert np.allclose(h[-1], 0.5) and np.allclose(h[0], 0.0)


def test_pits_carve_the_floor_mesh(tmp_path: Path) -> None:
    w = load_world(write(tmp_path, WORLD))
    m = build_meshes(w)
    # the floor is a mesh with a hole: its top face lacks the pit's area
    top = m.floor.area_faces[np.abs(m.floor.triangles_center[:, 2]) < 1e-9].sum()
    assert top == pytest.approx(12.0 * 4.0 - 1.2 * 3.0, rel=1e-6)
    assert m.floor.bounds[0][2] == pytest.approx(-0.9)
    assert m.pits is not None and m.pits.bounds[1][2] == pytest.approx(-0.8)
    assert m.ramps is not None and m.terrain is not None


def test_ground_truth_over_ramp_pit_stone_and_heightfield(tmp_path: Path) -> None:
    w = load_world(write(tmp_path, WORLD))
    with BuildingScene.create(w) as scene:
        hm = ground_truth_heightmap(scene)

    def at(x: float, y: float) -> float:
        return float(hm.height_at(np.array([[x, y]]))[0])

    for x in (1.5, 2.5, 3.5):  # the ramp rises linearly: 0.25 m over 3 m
        assert at(x, 2.0) == pytest.approx(0.25 * (x - 1.0) / 3.0, abs=0.005)
    assert at(2.5, 2.9) == pytest.approx(0.0, abs=1e-6)  # beside the ramp
    assert at(5.6, 2.0) == pytest.approx(-0.8, abs=1e-4)  # the pit's bottom
    assert at(6.0, 2.0) == pytest.approx(0.05, abs=1e-4)  # the stepping stone in it
    assert at(7.0, 2.0) == pytest.approx(0.0, abs=1e-6)
    h2 = w.heightfields[1]  # linear in x from 0 to 0.1 m across its 2 m
    for x in (8.9, 9.5, 10.1):
        assert at(x, 3.0) == pytest.approx(0.1 * (x - 8.5) / 2.0, abs=0.002)
    assert h2.top_z_m == pytest.approx(0.1)
    rubble = hm.heights_m[(hm.frame.cell_centers()[1][:, None] > 0.6) & (hm.frame.cell_centers()[1][:, None] < 1.4)
                          & (np.abs(hm.frame.cell_centers()[0][None, :] - 9.5) < 0.9)]
    assert rubble.max() > 0.02 and rubble.max() <= 0.08 + 1e-6 and rubble.std() > 0.005


RAMP = textwrap.dedent("""\
    name: ramp
    size: [8.0, 2.0]
    ramps:
      - {from: [1.5, 1.0], to: [4.0, 1.0], width: 2.0, rise: 0.4}
      - {from: [4.0, 1.0], to: [6.5, 1.0], width: 2.0, rise: -0.4, base: 0.4}
    start: {position: [0.7, 1.0]}
    goal: {position: [7.3, 1.0]}
    """)


def test_footholds_on_a_ramp_follow_its_plane_and_the_ankles_follow_them(tmp_path: Path) -> None:
    import math

    from bipedsim.planning.world_plan import plan
    from bipedsim.robot.biped import KinematicBiped
    from bipedsim.robot.spec import load_robot

    w = load_world(write(tmp_path, RAMP))
    slope = w.ramps[0].slope_rad
    wp = plan(w, heuristic="costtogo")
    assert wp.reached_goal
    report = wp.to_dict()
    on_ramp = [f for f in wp.plan.footholds if 1.7 < f.x_m < 3.8]
    assert on_ramp
    for f in on_ramp:  # heading +x up the ramp: toe up (negative pitch) by the slope, no roll, z on the plane
        assert f.pitch_rad == pytest.approx(-slope, abs=0.01) and abs(f.roll_rad) < 0.01
        assert f.z_m == pytest.approx(0.4 * (f.x_m - 1.5) / 2.5, abs=0.003)
    down = [f for f in wp.plan.footholds if 4.2 < f.x_m < 6.3]
    assert down and all(f.pitch_rad == pytest.approx(slope, abs=0.01) for f in down)
    rows = report["footholds"]
    assert all(len(r) == 7 for r, f in zip(rows, wp.plan.footholds, strict=True) if f.tilted)
    assert all(len(r) == 5 for r, f in zip(rows, wp.plan.footholds, strict=True) if not f.tilted)
    terms = report["foothold_terms"]
    i = wp.plan.footholds.index(on_ramp[0])
    assert terms[i]["slope_rad"] == pytest.approx(slope, abs=0.01)
    assert set(terms[i]) == {"support", "slope_rad", "roughness_m", "bump_m", "cost"}

    robot = load_robot("biped")
    with BuildingScene.create(w) as scene:
        biped = KinematicBiped(scene.client, robot)
        f = on_ramp[0]
        other = wp.plan.footholds[i - 1]
        left, right = (f, other) if f.side == "left" else (other, f)
        biped.set_stance(left, right)
        _, orn = biped.link_pose_in_world(f"{f.side}_sole")
        import pybullet as p

        sole_x = np.array(p.getMatrixFromQuaternion(orn)).reshape(3, 3)[:, 0]
        assert math.atan2(sole_x[2], math.hypot(sole_x[0], sole_x[1])) == pytest.approx(slope, abs=0.02)


def test_per_footstep_limits_default_to_the_robot_and_may_only_lower_it(tmp_path: Path) -> None:
    from bipedsim.errors import RobotSpecError
    from bipedsim.resources import resolve_robot
    from bipedsim.robot.spec import load_robot

    src = resolve_robot("biped")
    text = src.read_text().replace("urdf: biped.urdf", f"urdf: {src.parent / 'biped.urdf'}")
    long_step = "  - {dx: 0.40, dy: 0.20, dyaw: 0.0, cost: 0.47}"
    assert long_step in text
    p = tmp_path / "r.yaml"
    p.write_text(text.replace(long_step, long_step[:-1] + ", max_step_up: 0.05, clearance: 0.06}"))
    robot = load_robot(p)
    limits = robot.step_limits()
    i = next(k for k, f in enumerate(robot.footsteps) if f.dx_m == 0.40)
    assert limits[i].tolist() == [0.05, 0.15, 0.06]
    assert limits[0].tolist() == [robot.max_step_up_m, robot.max_step_down_m, robot.step_over_height_m]
    p.write_text(text.replace(long_step, long_step[:-1] + ", clearance: 0.3}"))
    with pytest.raises(RobotSpecError, match="exceeds the robot's step_over_height") as err:
        load_robot(p)
    assert err.value.key.endswith(".clearance") and err.value.line is not None


CLASSES = textwrap.dedent("""\
    name: classes
    size: [12.0, 3.0]
    walls: [[[0, 0], [12, 0]], [[0, 3], [12, 3]]]
    obstacles:
      - {shape: box, center: [1.5, 1.5], size: [0.6, 0.6, 0.1], yaw: 0.5}
      - {shape: box, center: [3.0, 1.5], size: [0.06, 2.95, 0.08]}
      - {shape: box, center: [6.4, 1.5], size: [0.3, 0.5, 0.65], base: -0.6}
      - {shape: box, center: [6.8, 1.5], size: [0.3, 0.5, 0.65], base: -0.6}
    pits:
      - {center: [6.6, 1.5], size: [1.2, 3.0], depth: 0.6}
    ramps:
      - {from: [9.0, 1.5], to: [11.0, 1.5], width: 2.8, rise: 0.3}
    start: {position: [0.5, 1.5]}
    goal: {position: [11.5, 1.5]}
    """)


def test_costtogo_classes_of_terrain(tmp_path: Path) -> None:
    from bipedsim.grid import GridFrame
    from bipedsim.planning.costtogo.classes import TerrainClassifier
    from bipedsim.planning.costtogo.config import CostToGoConfig
    from bipedsim.robot.spec import load_robot

    w = load_world(write(tmp_path, CLASSES))
    with BuildingScene.create(w) as scene:
        hm = ground_truth_heightmap(scene)
    frame = GridFrame.covering(w.size_xy, 0.1)
    t = TerrainClassifier(load_robot(), CostToGoConfig()).classify(hm, frame)

    def cells(x0: float, x1: float, y0: float = 0.4, y1: float = 2.6) -> tuple[slice, slice]:
        return slice(int(y0 / 0.1), int(y1 / 0.1)), slice(int(x0 / 0.1), int(x1 / 0.1))

    box = cells(1.0, 2.0)
    assert not t.straddle[box].any() and not t.impassable[box].any()  # a rotated wide low box: floor
    bar = cells(2.9, 3.1)
    assert t.straddle[bar].any(axis=1).all()  # a thin bar touching the walls: step over it, all along
    trench = cells(6.0, 7.2, 0.4, 1.1)  # beside the stones the pit is wider than a step: impassable
    assert t.impassable[trench].all()
    stones = cells(6.3, 6.9, 1.35, 1.65)  # on the stone row: stones are floor, the 0.1 m gap between is crossed
    assert not t.impassable[stones].any() and t.straddle[stones].any()
    ramp = cells(9.3, 10.4)  # (it ends in a 0.3 m drop at x = 11)
    assert (t.weight[ramp] > 1.1).all() and not t.impassable[ramp].any()  # ramps are walkable and slower
    assert (t.weight[cells(4.0, 5.0)] == 1.0).all()  # flat floor
