"""One error hierarchy: whatever a user gets wrong (a world, robot, options, sweep or map file, an option value)
raises an :class:`~bipedsim.errors.InputError`, never a bare ValueError, TypeError, KeyError or RuntimeError."""

from __future__ import annotations

import ast
import builtins
import inspect
from collections.abc import Callable
from pathlib import Path

import numpy as np
import pytest

import bipedsim
from bipedsim import errors
from bipedsim.errors import (
    BipedsimError,
    InputError,
    MapError,
    OptionsError,
    RobotSpecError,
    SpecError,
    SweepSpecError,
    WorldSpecError,
)
from bipedsim.execution.options import RunOptions, load_options
from bipedsim.experiments.sweep_spec import load_sweep
from bipedsim.maps.floorplan import load_map_grid, map_kind
from bipedsim.maps.movingai import read_movingai_map, read_scenarios
from bipedsim.maps.occupancy import OccupancyGrid
from bipedsim.maps.rosmap import read_ros_map_info
from bipedsim.robot.spec import load_robot
from bipedsim.world import load_world
from bipedsim.world.tiling import repeat_along_x

PACKAGE = Path(bipedsim.__file__).parent

ROOM = """\
name: room
size: [4, 4]
walls: [[[0, 0], [4, 0]]]
start: {position: [1, 1]}
goal: {position: [3, 3]}
"""

ROS_MAP = "image: m.pgm\nresolution: 0.5\norigin: [0, 0, 0]\noccupied_thresh: 0.65\nfree_thresh: 0.196\n"
MOVINGAI_MAP = "type octile\nheight 2\nwidth 2\nmap\n..\n.@\n"


def _write(folder: Path, name: str, text: str) -> Path:
    path = folder / name
    path.write_text(text)
    return path


def _ros_map(folder: Path, text: str) -> Path:
    (folder / "m.pgm").write_bytes(b"P5 2 2 255\n" + bytes([254, 0, 254, 254]))
    return _write(folder, "m.yaml", text)


def _robot_text() -> str:
    text = (PACKAGE.parent / "robots" / "biped.yaml").read_text()
    return text.replace("urdf: biped.urdf", f"urdf: {PACKAGE.parent / 'robots' / 'biped.urdf'}")


#: (what the user got wrong, the error class it must raise, a call that makes the mistake in a folder).
BAD_INPUTS: list[tuple[str, type[InputError], Callable[[Path], object]]] = [
    ("world: missing file", WorldSpecError, lambda d: load_world(d / "none.yaml")),
    ("world: not YAML", WorldSpecError, lambda d: load_world(_write(d, "w.yaml", "name: [unclosed\n"))),
    ("world: unknown key", WorldSpecError, lambda d: load_world(_write(d, "w.yaml", ROOM + "colour: red\n"))),
    ("world: goal off the floor", WorldSpecError,
     lambda d: load_world(_write(d, "w.yaml", ROOM.replace("[3, 3]", "[5, 3]")))),
    ("world: event on an unknown id", WorldSpecError,
     lambda d: load_world(_write(d, "w.yaml", ROOM + "events: [{at: 1, remove: cart}]\n"))),
    ("world: event of two kinds", WorldSpecError,
     lambda d: load_world(_write(d, "w.yaml", ROOM + "events: [{at: 1, remove: a, move: a}]\n"))),
    ("world: floorplan cell size not a multiple", WorldSpecError,
     lambda d: (_ros_map(d, ROS_MAP), load_world(_write(d, "w.yaml", ROOM.replace(
         "size: [4, 4]\nwalls: [[[0, 0], [4, 0]]]\n", "floorplan: {ros_map: m.yaml, cell_size: 0.7}\n")
         .replace("[1, 1]", "[0.2, 0.2]").replace("[3, 3]", "[0.8, 0.8]"))))),
    ("world: floorplan map invalid", MapError,
     lambda d: (_write(d, "m.map", "type octile\nheight 2\n"),
                load_world(_write(d, "w.yaml", "name: w\nfloorplan: {movingai: m.map}\n"
                                               "start: {position: [0.5, 0.5]}\ngoal: {position: [1, 1]}\n")))),
    ("robot: missing file", RobotSpecError, lambda d: load_robot(d / "none.yaml")),
    ("robot: negative foot", RobotSpecError,
     lambda d: load_robot(_write(d, "r.yaml", _robot_text().replace("length: ", "length: -", 1)))),
    ("options: unknown key", SpecError, lambda d: load_options(_write(d, "o.yaml", "sensor: {range: 2}\n"))),
    ("options: value out of range", SpecError,
     lambda d: load_options(_write(d, "o.yaml", "monitor: {window_steps: 1}\n"))),
    ("options: override of an unknown key", OptionsError, lambda d: RunOptions().with_overrides({"nope.x": 1})),
    ("options: override out of range", OptionsError,
     lambda d: RunOptions().with_overrides({"footsteps.heuristic_weight": 0.5})),
    ("options: override of the wrong type", OptionsError,
     lambda d: RunOptions().with_overrides({"sensor.range_m": "far"})),
    ("sweep: missing file", SweepSpecError, lambda d: load_sweep(d / "none.yaml")),
    ("sweep: no such world", SweepSpecError, lambda d: load_sweep(_write(d, "s.yaml", "worlds: [nowhere]\n"))),
    ("sweep: bad option value", SweepSpecError,
     lambda d: load_sweep(_write(d, "s.yaml", "worlds: [trap]\noptions: {monitor.window_steps: [1]}\n"))),
    ("ros map: negative resolution", MapError,
     lambda d: read_ros_map_info(_ros_map(d, ROS_MAP.replace("0.5", "-0.5")))),
    ("ros map: image not an image", MapError,
     lambda d: (_ros_map(d, ROS_MAP), (d / "m.pgm").write_text("no"), load_map_grid(d / "m.yaml"))),
    ("ros map: coarsening not a multiple", OptionsError,
     lambda d: load_map_grid(_ros_map(d, ROS_MAP), cell_size_m=0.7)),
    ("map file: unknown kind", OptionsError, lambda d: map_kind(d / "plan.txt")),
    ("movingai map: bad row", MapError,
     lambda d: read_movingai_map(_write(d, "m.map", MOVINGAI_MAP.replace(".@\n", ".#\n")))),
    ("movingai scenarios: bad field", MapError,
     lambda d: read_scenarios(_write(d, "m.scen", "version 1\n0\tm.map\t2\t2\tx\t0\t1\t1\t1.4\n"))),
    ("occupancy grid: cell size not positive", OptionsError,
     lambda d: OccupancyGrid.of(np.zeros((2, 2), dtype=bool), 0.0)),
    ("occupancy grid: coarsening below 1", OptionsError,
     lambda d: OccupancyGrid.of(np.zeros((2, 2), dtype=bool), 1.0).coarsen(0)),
    ("tiling: no copies", OptionsError, lambda d: repeat_along_x(load_world("office"), 0)),
]


@pytest.mark.parametrize(("what", "error", "mistake"), BAD_INPUTS, ids=[b[0] for b in BAD_INPUTS])
def test_bad_input_raises_its_input_error(tmp_path: Path, what: str, error: type[InputError],
                                          mistake: Callable[[Path], object]) -> None:
    with pytest.raises(InputError) as info:
        mistake(tmp_path)
    assert isinstance(info.value, error), f"{what}: {type(info.value).__name__}: {info.value}"
    assert str(info.value)


def test_every_error_class_derives_from_the_root() -> None:
    classes = [c for _, c in inspect.getmembers(errors, inspect.isclass) if c.__module__ == errors.__name__]
    assert all(issubclass(c, BipedsimError) for c in classes)
    for c in (SpecError, WorldSpecError, RobotSpecError, MapError, SweepSpecError, OptionsError):
        assert issubclass(c, InputError)


#: Modules that read what a user writes: world, robot, options, sweep and map files, and their parsers.
USER_INPUT_MODULES = sorted(
    [*(PACKAGE / "world").glob("*.py"), *(PACKAGE / "maps").glob("*.py"), PACKAGE / "robot" / "spec.py",
     PACKAGE / "specio.py", PACKAGE / "execution" / "options.py", PACKAGE / "experiments" / "sweep_spec.py",
     PACKAGE / "experiments" / "world_variants.py", PACKAGE / "resources.py"])

#: Guards against programming errors, not against input: (module, exception class, words of the message).
INTERNAL_GUARDS = {
    ("maps/occupancy.py", "ValueError", "occupied must be"),
    ("maps/occupancy.py", "ValueError", "frame shape"),
}


def _raised(path: Path) -> list[tuple[str, str]]:
    """(exception class name, message source) of every ``raise Name(...)`` in a module."""
    out = []
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Raise) and isinstance(node.exc, ast.Call) and isinstance(node.exc.func, ast.Name):
            message = ast.unparse(node.exc.args[0]) if node.exc.args else ""
            out.append((node.exc.func.id, message))
    return out


@pytest.mark.parametrize("path", USER_INPUT_MODULES, ids=lambda p: str(p.relative_to(PACKAGE)))
def test_user_input_modules_raise_only_input_errors(path: Path) -> None:
    module = str(path.relative_to(PACKAGE))
    for name, message in _raised(path):
        cls = getattr(errors, name, None) or getattr(builtins, name, None)
        if not (isinstance(cls, type) and issubclass(cls, BaseException)):
            continue  # a local name holding an error class (SpecReader's ``error``)
        if any(module == m and name == n and words in message for m, n, words in INTERNAL_GUARDS):
            continue
        assert issubclass(cls, InputError), f"{module} raises {name}({message})"
