"""World file loading: every bundled world loads; every kind of bad input gets one clear error."""

from __future__ import annotations

import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

from bipedsim.errors import WorldSpecError
from bipedsim.resources import bundled_worlds
from bipedsim.world import load_world

GOOD = textwrap.dedent("""\
    name: tiny
    size: [10.0, 6.0]
    walls:
      - [[0, 0], [10, 0]]
      - {from: [0, 3], to: [6, 3], thickness: 0.15, height: 2.0}
    obstacles:
      - {shape: box, center: [2.0, 1.0], size: [0.6, 0.4, 0.12], yaw: 0.3}
      - {shape: cylinder, center: [4.0, 1.0], radius: 0.2, height: 0.9}
      - {shape: box, center: [6.0, 1.5], size: [1.0, 1.0, 0.1], base: 0.1}
    stairs:
      - {start: [7.0, 1.0], yaw: 0.0, width: 1.2, steps: 4, rise: 0.08, run: 0.3, landing: 1.0, down: true}
    graph:
      vertices: {a: [1.0, 1.0], b: [9.0, 1.0]}
      edges: [[a, b]]
    start: {position: [1.0, 1.0], yaw: 0.0}
    goal: {position: [9.0, 5.0]}
    """)


def write(tmp_path: Path, text: str) -> Path:
    p = tmp_path / "w.yaml"
    p.write_text(text)
    return p


def test_every_bundled_world_loads() -> None:
    names = bundled_worlds()
    for required in ("office", "blocked_hallway", "double_blocked", "cluttered", "trap", "terrain"):
        assert required in names
    for name in names:
        w = load_world(name)
        assert w.name == name
        assert w.graph.auto or len(w.graph.vertices) >= 2


def test_good_world_parses(tmp_path: Path) -> None:
    w = load_world(write(tmp_path, GOOD))
    assert w.size_xy == (10.0, 6.0)
    assert len(w.walls) == 2 and w.walls[1].thickness_m == 0.15 and w.walls[0].height_m == 2.5
    assert [o.shape for o in w.obstacles] == ["box", "cylinder", "box"]
    assert w.obstacles[1].size_xyz == (0.4, 0.4, 0.9)
    assert w.obstacles[2].base_z_m == 0.1
    assert w.stairs[0].down and w.stairs[0].steps == 4
    assert w.graph.edges == (("a", "b"),)


@pytest.mark.parametrize(
    ("old", "new", "key", "line"),
    [
        ("shape: cylinder", "shape: cone", "obstacles[1].shape", 8),
        ("size: [0.6, 0.4, 0.12]", "size: [0.6, -0.4, 0.12]", "obstacles[0].size[1]", 7),
        ("edges: [[a, b]]", "edges: [[a, c]]", "graph.edges[0][1]", 14),
        ("goal: {position: [9.0, 5.0]}", "goal: {position: [19.0, 5.0]}", "goal.position", 16),
        ("start: {position: [1.0, 1.0], yaw: 0.0}", "start: {position: [-1.0, 1.0], yaw: 0.0}",
         "start.position", 15),
        ("steps: 4", "steps: four", "stairs[0].steps", 11),
        ("size: [10.0, 6.0]", "size: 10", "size", 2),
        ("name: tiny", "nom: tiny", "nom", 1),
    ],
)
def test_bad_values_name_key_and_line(tmp_path: Path, old: str, new: str, key: str, line: int) -> None:
    assert old in GOOD
    with pytest.raises(WorldSpecError) as info:
        load_world(write(tmp_path, GOOD.replace(old, new)))
    err = info.value
    assert err.key == key
    assert err.line == line
    assert str(tmp_path / "w.yaml") in str(err)


def test_missing_required_key(tmp_path: Path) -> None:
    with pytest.raises(WorldSpecError, match="name: required key is missing"):
        load_world(write(tmp_path, GOOD.replace("name: tiny\n", "")))


def test_missing_file(tmp_path: Path) -> None:
    with pytest.raises(WorldSpecError, match="file not found"):
        load_world(tmp_path / "nope.yaml")


def test_not_yaml(tmp_path: Path) -> None:
    with pytest.raises(WorldSpecError, match="not valid YAML") as info:
        load_world(write(tmp_path, "name: [unclosed\nsize: {\n"))
    assert info.value.line is not None


def test_empty_file(tmp_path: Path) -> None:
    with pytest.raises(WorldSpecError, match="empty"):
        load_world(write(tmp_path, "\n# nothing\n"))


def test_top_level_not_mapping(tmp_path: Path) -> None:
    with pytest.raises(WorldSpecError, match="mapping"):
        load_world(write(tmp_path, "- 1\n- 2\n"))


def test_cli_bad_world_exits_2_without_traceback(tmp_path: Path) -> None:
    bad = write(tmp_path, GOOD.replace("shape: cylinder", "shape: cone"))
    proc = subprocess.run([sys.executable, "-m", "bipedsim", "sense", str(bad)], capture_output=True, text=True,
                          timeout=120)
    assert proc.returncode == 2
    assert "Traceback" not in proc.stderr
    lines = [ln for ln in proc.stderr.splitlines() if ln.strip()]
    assert len(lines) == 1 and "obstacles[1].shape" in lines[0] and ":8:" in lines[0]


def test_package_exports_the_model_and_loading() -> None:
    import bipedsim.world as world
    from bipedsim.world import model

    for name in world.__all__:
        assert getattr(world, name) is not None
    for name in ("World", "Wall", "Obstacle", "Stairs", "GraphSpec", "Pose2D", "MapFrame", "FloorplanSpec",
                 "AddObstacle", "RemoveObstacle", "MoveObstacle", "GoalChange", "AppliedEvent"):
        assert getattr(world, name) is getattr(model, name)
    assert {"load_world", "parse_world", "parse_events"} <= set(world.__all__)


def test_parsing_helpers_read_one_part(tmp_path: Path) -> None:
    from bipedsim.specio import SpecReader
    from bipedsim.world import Obstacle, Pose2D, parse_obstacle, parse_pose

    r = SpecReader.from_text("o: {shape: cylinder, center: [1, 2], radius: 0.5, height: 1, id: bin}\n"
                             "p: {position: [3, 4]}\n", tmp_path / "x.yaml", WorldSpecError)
    assert parse_obstacle(r, r.data["o"], "o") == Obstacle("cylinder", (1.0, 2.0), (1.0, 1.0, 1.0), 0.0, 0.0, "bin")
    assert parse_pose(r, r.data["p"], "p", (5.0, 5.0)) == Pose2D((3.0, 4.0))
    with pytest.raises(WorldSpecError, match=r"x.yaml:2: p.position: \(3, 4\) is outside"):
        parse_pose(r, r.data["p"], "p", (2.0, 2.0))
