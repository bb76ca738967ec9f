"""``bipedsim import-map``: turn a ROS map_server or MovingAI map into a world file with merged wall boxes."""

from __future__ import annotations

import argparse
import math
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from bipedsim import limits
from bipedsim.commands.common import parse_pose, positive_float, refuse_overwriting_inputs
from bipedsim.errors import OptionsError

if TYPE_CHECKING:
    from bipedsim.world import Wall

NAME = "import-map"
HELP = "Import a ROS map_server (.yaml) or MovingAI (.map) floor plan as a world file."

#: Radius of the robot's body used to choose default start and goal cells [m].
BODY_RADIUS_M = 0.3


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("map", help="ROS map_server YAML file or MovingAI .map file")
    p.add_argument("--out", required=True, help="world YAML file to write")
    p.add_argument("--name", default=None, help="world name (default: the map file's stem)")
    p.add_argument("--cell-size", type=positive_float, default=None,
                   help="MovingAI: metres per cell (default 1). ROS: coarsen to this cell size, an integer "
                        "multiple of the resolution (default: the map's resolution)")
    p.add_argument("--wall-height", type=positive_float, default=2.5, help="height of the walls [m]")
    p.add_argument("--unknown", choices=("wall", "free"), default=None,
                   help="ROS maps: read unknown pixels as walls (default) or free floor")
    p.add_argument("--start", type=parse_pose, default=None, metavar="X,Y[,YAW]",
                   help="start pose; default: far from the goal in the largest free region")
    p.add_argument("--goal", type=parse_pose, default=None, metavar="X,Y[,YAW]",
                   help="goal pose; default: far from the start in the largest free region")
    p.add_argument("--map-frame", action="store_true",
                   help="--start and --goal are in the ROS map's own frame (its origin's frame), not the world's")


def _num(v: float) -> str:
    """A float as YAML reads it back exactly to 1e-6 (never exponent notation, always with a dot)."""
    text = f"{v:.6f}".rstrip("0")
    text = text + "0" if text.endswith(".") else text
    return "0.0" if text in ("-0.0", "0.0") else text


def _pose_yaml(xy: tuple[float, float], yaw: float) -> str:
    return f"{{position: [{_num(xy[0])}, {_num(xy[1])}], yaw: {_num(yaw)}}}"


def world_yaml(name: str, description: str, grid_size_xy: tuple[float, float], wall_height_m: float,
               walls: Sequence[Wall], start: tuple[tuple[float, float], float], goal: tuple[tuple[float, float], float],
               map_frame: tuple[tuple[float, float], float] | None) -> str:
    """The text of an imported world file (walls as flush boxes, ``graph: auto``)."""
    lines = [
        "# Imported by `bipedsim import-map`; walls are the map's occupied cells merged into boxes.",
        "version: 1",
        f"name: {_quote(name)}",
        f"description: {_quote(description)}",
        f"size: [{_num(grid_size_xy[0])}, {_num(grid_size_xy[1])}]",
        f"wall_height: {_num(wall_height_m)}",
    ]
    if map_frame is not None:
        (ox, oy), yaw = map_frame
        lines.append(f"map_frame: {{origin: [{_num(ox)}, {_num(oy)}], yaw: {_num(yaw)}}}")
    lines.append("walls:" if walls else "walls: []")
    for w in walls:
        lines.append(f"- {{from: [{_num(w.start_xy[0])}, {_num(w.start_xy[1])}], "
                     f"to: [{_num(w.end_xy[0])}, {_num(w.end_xy[1])}], thickness: {_num(w.thickness_m)}, "
                     "extend_ends: false}")
    lines += ["graph: auto", f"start: {_pose_yaml(*start)}", f"goal: {_pose_yaml(*goal)}", ""]
    return "\n".join(lines)


def _quote(text: str) -> str:
    return "'" + text.replace("'", "''") + "'"


def _images_of(src: Path, kind: str) -> list[Path]:
    """The image a ROS map YAML names (an input too), when it can be read; else none."""
    if kind != "ros_map":
        return []
    try:
        from bipedsim.maps.rosmap import read_ros_map_info

        return [read_ros_map_info(src).image_path]
    except Exception:  # noqa: BLE001 - a bad map is reported by the loader itself
        return []


def main(args: argparse.Namespace) -> int:
    from bipedsim.atomic import write_text_atomic
    from bipedsim.errors import WorldSpecError
    from bipedsim.maps.endpoints import pick_far_apart
    from bipedsim.maps.floorplan import load_map_grid, map_kind
    from bipedsim.specio import SpecReader
    from bipedsim.world import parse_world

    src = Path(args.map)
    kind = map_kind(src)
    if kind != "ros_map" and args.unknown is not None:
        raise OptionsError("--unknown applies to ROS maps only (MovingAI maps have no unknown cells)")
    if kind != "ros_map" and args.map_frame:
        raise OptionsError("--map-frame applies to ROS maps only")
    out = Path(args.out)
    refuse_overwriting_inputs(out, [src, *_images_of(src, kind)], "--out")
    grid = load_map_grid(src, kind=kind, unknown=args.unknown or "wall", cell_size_m=args.cell_size)
    too_big = limits.WORLD_SIDE_M.exceeded(max(grid.size_xy))
    if too_big is not None:
        raise OptionsError(f"{src}: the map covers {grid.size_xy[0]:g} x {grid.size_xy[1]:g} m: {too_big}; "
                           "check its resolution (or --cell-size)")
    rects = grid.rectangles()
    walls = grid.walls(args.wall_height, rects)

    poses: dict[str, tuple[tuple[float, float], float]] = {}
    for opt in ("start", "goal"):
        value = getattr(args, opt)
        if value is None:
            continue
        x, y, yaw = value
        if args.map_frame:
            x, y = (float(v) for v in grid.map_to_world(np.array([x, y])))
            yaw -= grid.map_frame.yaw_rad
        sx, sy = grid.size_xy
        if not (0 <= x <= sx and 0 <= y <= sy):
            raise OptionsError(f"--{opt} {value[0]:g},{value[1]:g}: outside the map (world frame "
                               f"(0, 0)..({sx:g}, {sy:g}))")
        ix, iy = (int(v) for v in grid.cell_of(np.array([[x, y]]))[0])
        ix, iy = min(ix, grid.shape[1] - 1), min(iy, grid.shape[0] - 1)
        if grid.occupied[iy, ix]:
            raise OptionsError(f"--{opt} {value[0]:g},{value[1]:g}: inside a wall cell of the map")
        poses[opt] = ((x, y), math.remainder(yaw, 2 * math.pi))
    if len(poses) < 2:
        floor = grid
        if kind == "ros_map":  # start and goal on floor the map's sensor saw clearly, never on grey surroundings
            floor = load_map_grid(src, kind=kind, cell_size_m=args.cell_size, floor_only=True)
        ends = pick_far_apart(floor, BODY_RADIUS_M)
        poses.setdefault("start", (ends.start_xy, 0.0))
        poses.setdefault("goal", (ends.goal_xy, 0.0))

    name = args.name or src.stem
    ny, nx = grid.shape
    description = (f"Imported from {src.name}: {nx}x{ny} cells of {grid.cell_size_m:g} m, "
                   f"{int(grid.occupied.sum())} occupied cells in {len(walls)} wall boxes")
    frame = (grid.map_frame.origin_xy, grid.map_frame.yaw_rad) if kind == "ros_map" else None
    text = world_yaml(name, description, grid.size_xy, args.wall_height, walls, poses["start"], poses["goal"],
                      frame)
    parse_world(SpecReader.from_text(text, out, WorldSpecError))
    try:
        write_text_atomic(out, text)
    except OSError as exc:
        raise OptionsError(f"--out {out}: cannot write ({exc.strerror or exc.__class__.__name__})") from None
    (gx, gy), (hx, hy) = poses["start"][0], poses["goal"][0]
    print(f"{src.name}: {nx}x{ny} cells of {grid.cell_size_m:g} m, {int(grid.occupied.sum())} occupied cells "
          f"-> {len(walls)} wall boxes; size {grid.size_xy[0]:g} x {grid.size_xy[1]:g} m")
    print(f"start ({gx:.2f}, {gy:.2f})  goal ({hx:.2f}, {hy:.2f})")
    print(f"wrote {out}")
    return 0
