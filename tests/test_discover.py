"""Discoverability: ``bipedsim worlds``, suggestions for unknown names, the package's public API."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

import bipedsim
from bipedsim.cli import main
from bipedsim.commands.worlds import catalogue
from bipedsim.errors import RobotSpecError, WorldSpecError
from bipedsim.resources import bundled_robots, bundled_worlds, suggest
from bipedsim.robot.spec import load_robot


def test_worlds_lists_every_bundled_world_and_robot_with_its_description(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["worlds"]) == 0
    out = capsys.readouterr().out
    for name in bundled_worlds() + bundled_robots():
        assert f"  {name} " in out
    assert "stairs up and down" in out  # terrain's description
    assert main(["worlds", "--json"]) == 0
    cat = json.loads(capsys.readouterr().out)
    assert set(cat["worlds"]) == set(bundled_worlds()) and set(cat["robots"]) == {"biped", "g1"}
    assert all(cat["worlds"].values()) and all(cat["robots"].values()), "every bundled file has a description"


def test_catalogue_matches_the_loaded_files() -> None:
    cat = catalogue()
    assert cat["worlds"]["terrain"] == bipedsim.load_world("terrain").description
    assert cat["robots"]["biped"] == load_robot("biped").description


@pytest.mark.parametrize(("argv", "hint"), [
    (["run", "terain"], "did you mean terrain?"),
    (["plan", "ofice"], "did you mean office?"),
    (["plan", "trap", "--robot", "bipd"], "did you mean biped?"),
])
def test_unknown_name_suggests_the_closest_and_lists_the_rest(capsys: pytest.CaptureFixture[str], argv: list[str],
                                                              hint: str) -> None:
    assert main(argv) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "Traceback" not in err
    assert hint in err
    kind = "robots" if "--robot" in argv else "worlds"
    for name in (bundled_robots() if kind == "robots" else bundled_worlds()):
        assert name in err


def test_no_close_name_still_lists_them() -> None:
    text = suggest("zzzzzz", ["office", "terrain"], "world")
    assert "did you mean" not in text and "bundled worlds: office, terrain" in text
    with pytest.raises(WorldSpecError, match="did you mean trap"):
        bipedsim.load_world("trapp")
    with pytest.raises(WorldSpecError, match="file not found; did you mean terrain"):
        bipedsim.load_world("terain.yaml")
    with pytest.raises(RobotSpecError, match="bundled robots: biped"):
        load_robot("humanoid")


def test_description_must_be_one_line_text(tmp_path: Path) -> None:
    text = (Path(__file__).parents[1] / "worlds" / "trap.yaml").read_text()
    lines = [ln for ln in text.splitlines() if not ln.startswith("description:")]
    for bad, reason in (("description: [1, 2]", "expected a non-empty string"),
                        ('description: "two\\nlines"', "must be one line")):
        p = tmp_path / "w.yaml"
        p.write_text("\n".join([lines[0], bad, *lines[1:]]) + "\n")
        with pytest.raises(WorldSpecError, match=f"description: {reason}"):
            bipedsim.load_world(p)


def test_package_exports_its_public_api() -> None:
    names = dir(bipedsim)
    for public in ("run", "plan", "RunOptions", "RunReport", "load_world", "load_robot", "RobotSpec",
                   "KinematicBiped", "World", "BipedsimError", "InputError", "WorldSpecError", "OptionsError",
                   "RerunLog"):
        assert public in names and public in bipedsim.__all__
        assert getattr(bipedsim, public) is not None
    for private in ("annotations", "logging", "TYPE_CHECKING", "import_quietly", "pbclient"):
        assert private not in names
    assert names == sorted(bipedsim.__all__)
    assert issubclass(bipedsim.WorldSpecError, bipedsim.InputError)


def test_plan_defaults_to_the_costtogo_heuristic() -> None:
    import inspect

    from bipedsim.cli import build_parser

    assert build_parser().parse_args(["plan", "trap"]).heuristic == "costtogo"
    assert inspect.signature(bipedsim.plan).parameters["heuristic"].default == "costtogo"
