"""Regenerate the bundled worlds in ``worlds/`` from their layout rules (run from the repository root).

The YAML files are the source of truth that users read and edit; this script records how they were laid
out so a layout change is one edit here. ``python scripts/make_worlds.py [NAME ...]`` rewrites them.
"""

from __future__ import annotations

import math
import sys
from pathlib import Path
from typing import Any

import numpy as np
import yaml

OUT = Path(__file__).resolve().parents[1] / "worlds"
DOOR_M = 1.2  # gap between wall segments; walls extend 0.1 m into it on each side


def r(x: float) -> float:
    return round(float(x), 3)


def seg(a: tuple[float, float], b: tuple[float, float]) -> list[list[float]]:
    return [[r(a[0]), r(a[1])], [r(b[0]), r(b[1])]]


def outer(sx: float, sy: float) -> list[Any]:
    return [seg((0, 0), (sx, 0)), seg((sx, 0), (sx, sy)), seg((sx, sy), (0, sy)), seg((0, sy), (0, 0))]


def block(x0: float, y0: float, x1: float, y1: float) -> list[Any]:
    """A closed solid block (four walls): a part of the building the halls go around."""
    return [seg((x0, y0), (x1, y0)), seg((x1, y0), (x1, y1)), seg((x1, y1), (x0, y1)), seg((x0, y1), (x0, y0))]


def wall_with_doors(a: float, b: float, fixed: float, doors: list[float], horizontal: bool) -> list[Any]:
    """Wall from a to b along x (horizontal) or y at ``fixed``, with door gaps centred at ``doors``."""
    cuts = [a]
    for d in sorted(doors):
        cuts += [d - DOOR_M / 2, d + DOOR_M / 2]
    cuts.append(b)
    out = []
    for s, e in zip(cuts[::2], cuts[1::2], strict=True):
        if e - s > 1e-6:
            out.append(seg((s, fixed), (e, fixed)) if horizontal else seg((fixed, s), (fixed, e)))
    return out


def office() -> dict[str, Any]:
    sx, sy = 40.0, 24.0
    hy0, hy1 = 10.0, 12.0  # east-west hall
    hx0, hx1 = 19.0, 21.0  # north-south hall
    walls = outer(sx, sy)
    vertices: dict[str, list[float]] = {}
    edges: list[list[str]] = []
    west_rooms = [(0.0 + 4.75 * i, 4.75 * (i + 1)) for i in range(4)]
    east_rooms = [(21.0 + 4.75 * i, 21.0 + 4.75 * (i + 1)) for i in range(4)]
    door = {}
    for name, rooms in (("w", west_rooms), ("e", east_rooms)):
        door[name] = [(a + b) / 2 for a, b in rooms]
    # hall walls with doors into the rooms on both sides
    walls += wall_with_doors(0, hx0, hy0, door["w"], True) + wall_with_doors(hx1, sx, hy0, door["e"], True)
    walls += wall_with_doors(0, hx0, hy1, door["w"], True) + wall_with_doors(hx1, sx, hy1, door["e"], True)
    walls += [seg((hx0, 0), (hx0, hy0)), seg((hx1, 0), (hx1, hy0)), seg((hx0, hy1), (hx0, sy)),
              seg((hx1, hy1), (hx1, sy))]
    for rooms in (west_rooms, east_rooms):
        for a, _b in rooms[1:]:
            walls += [seg((a, 0), (a, hy0)), seg((a, hy1), (a, sy))]
    hall_y = (hy0 + hy1) / 2
    # hall spine, west to east
    vertices["hall_w"] = [1.2, hall_y]
    spine = ["hall_w"]
    # dense corner (south-west): hall point, door, room centre for every office
    for i, dx in enumerate(door["w"]):
        h, d, rm = f"hall_sw{i}", f"door_sw{i}", f"office_sw{i}"
        vertices[h], vertices[d], vertices[rm] = [dx, hall_y], [dx, hy0 - 0.6], [dx, 5.0]
        edges += [[h, d], [d, rm]]
        spine.append(h)
        # north-west offices: hall point shared, one vertex inside each room
        nw = f"office_nw{i}"
        vertices[nw] = [dx, 16.0]
        edges.append([h, nw])
    vertices["cross"] = [20.0, hall_y]
    spine.append("cross")
    vertices["hall_n"], vertices["hall_s"] = [20.0, 22.8], [20.0, 1.2]
    edges += [["cross", "hall_n"], ["cross", "hall_s"]]
    # south-east offices: a hall point at each door and a room vertex
    for i, dx in enumerate(door["e"][:2]):
        h = f"hall_se{i}"
        vertices[h], vertices[f"office_se{i}"] = [dx, hall_y], [dx, 5.0]
        edges.append([h, f"office_se{i}"])
        spine.append(h)
    # sparse corner (north-east): two hall vertices far apart, none inside the rooms
    vertices["hall_e"] = [38.8, hall_y]
    spine.append("hall_e")
    edges += [[a, b] for a, b in zip(spine, spine[1:], strict=False)]
    obstacles = [
        {"shape": "box", "center": [8.0, 11.3], "size": [0.5, 0.4, 0.08], "yaw": 0.3},
        {"shape": "cylinder", "center": [13.0, 10.45], "radius": 0.2, "height": 0.9},
        {"shape": "box", "center": [26.0, 11.45], "size": [0.9, 0.5, 1.0]},
        {"shape": "box", "center": [20.4, 17.0], "size": [0.4, 0.4, 0.1]},
        {"shape": "box", "center": [33.0, 10.6], "size": [0.6, 0.6, 0.05], "yaw": 0.6},
    ]
    return {
        "name": "office",
        "description": "Offices on both sides of a cross of hallways; dense graph in the south-west corner, "
                       "sparse graph in the north-east (no vertices inside its offices).",
        "size": [sx, sy], "wall_height": 2.5, "wall_thickness": 0.2, "walls": walls, "obstacles": obstacles,
        "graph": {"vertices": vertices, "edges": edges},
        "start": {"position": [7.1, 4.0], "yaw": r(math.pi / 2)},
        "goal": {"position": [37.6, 18.0]},
    }


def ring(name: str, description: str, sx: float, sy: float, halls_y: list[float], blocked: list[float],
         start_y: float, goal_y: float) -> dict[str, Any]:
    """Parallel east-west halls joined by a west and an east hall; ``blocked`` halls get a crate wall."""
    w = 2.0
    walls = outer(sx, sy)
    xs0, xs1 = w + 0.0, sx - w
    ys = sorted(halls_y)
    bottoms = [0.0] + [y + w / 2 for y in ys]
    tops = [y - w / 2 for y in ys] + [sy]
    for b, t in zip(bottoms, tops, strict=True):
        if t - b > 0.3:
            walls += block(xs0, b, xs1, t)
    vertices: dict[str, list[float]] = {}
    edges: list[list[str]] = []
    for i, y in enumerate(ys):
        vertices[f"w{i}"], vertices[f"e{i}"] = [w / 2, y], [sx - w / 2, y]
        vertices[f"m{i}"] = [sx / 2, y]
        edges += [[f"w{i}", f"m{i}"], [f"m{i}", f"e{i}"]]
        if i:
            edges += [[f"w{i - 1}", f"w{i}"], [f"e{i - 1}", f"e{i}"]]
    obstacles = []
    for y in blocked:
        for k, dx in enumerate((-0.45, 0.45)):
            obstacles.append({"shape": "box", "center": [r(sx / 2 - 3.0 + dx), r(y)], "size": [0.8, w - 0.2, 1.4],
                              "id": f"crates_{ys.index(y)}_{k}"})
    return {
        "name": name, "description": description, "size": [sx, sy], "wall_height": 2.5, "wall_thickness": 0.2,
        "walls": walls, "obstacles": obstacles, "graph": {"vertices": vertices, "edges": edges},
        "start": {"position": [w / 2 + 0.2, start_y], "yaw": 0.0},
        "goal": {"position": [sx - w / 2 - 0.2, goal_y]},
    }


def blocked_hallway() -> dict[str, Any]:
    return ring("blocked_hallway",
                "Two east-west halls; the short one is blocked wall to wall by crates too tall to step over.",
                30.0, 12.0, [1.0, 11.0], [11.0], 11.0, 11.0)


def double_blocked() -> dict[str, Any]:
    return ring("double_blocked",
                "Three east-west halls; the middle and the north one are blocked, so the robot must backtrack "
                "to reach the south one.", 30.0, 17.0, [1.0, 10.0, 16.0], [10.0, 16.0], 10.0, 10.0)


def cluttered() -> dict[str, Any]:
    sx, sy = 30.0, 20.0
    w = 3.0
    walls = outer(sx, sy)
    cols = [(w, 13.5), (16.5, sx - w)]
    rows = [(w, 8.5), (11.5, sy - w)]
    for x0, x1 in cols:
        for y0, y1 in rows:
            walls += block(x0, y0, x1, y1)
    hx = [w / 2, 15.0, sx - w / 2]
    hy = [w / 2, 10.0, sy - w / 2]
    vertices = {f"x{i}y{j}": [x, y] for i, x in enumerate(hx) for j, y in enumerate(hy)}
    edges = [[f"x{i}y{j}", f"x{i + 1}y{j}"] for i in range(2) for j in range(3)]
    edges += [[f"x{i}y{j}", f"x{i}y{j + 1}"] for i in range(3) for j in range(2)]
    rng = np.random.default_rng(9)
    obstacles: list[dict[str, Any]] = []
    hall = w - 0.2  # free width between the walls

    def box(c: np.ndarray, along_x: bool, u: float, v: float, size: tuple[float, float, float], yaw: float = 0.0
            ) -> None:
        """A box at ``u`` along the hall and ``v`` across it from station ``c``; size (along, across, height)."""
        x, y = (c[0] + u, c[1] + v) if along_x else (c[0] + v, c[1] + u)
        sx_, sy_ = (size[0], size[1]) if along_x else (size[1], size[0])
        obstacles.append({"shape": "box", "center": [r(x), r(y)], "size": [r(sx_), r(sy_), r(size[2])],
                          "yaw": r(yaw)})

    # Paper Fig. 9: every station strews the whole hall width with low obstacles, so that stepping onto and
    # over them is the cheap way: a long thin bar across the hall, a row of low platforms, or low boxes beside
    # a tall one (which must be walked around).
    for (a, b) in edges:
        pa, pb = np.array(vertices[a]), np.array(vertices[b])
        along_x = abs(pb[0] - pa[0]) > 0
        for t in (0.3, 0.55, 0.8):
            c = pa + (pb - pa) * t
            kind = int(rng.integers(3))
            if kind == 0:  # a thin bar across the hall: step over it
                box(c, along_x, 0.0, 0.0, (0.06, hall - 0.1, r(rng.uniform(0.05, 0.1))), r(rng.uniform(-0.1, 0.1)))
            elif kind == 1:  # low platforms side by side, gaps narrower than the body: step onto them
                n = 3
                width = (hall - 0.1 - (n - 1) * 0.15) / n
                for k in range(n):
                    v = -hall / 2 + 0.05 + width / 2 + k * (width + 0.15)
                    box(c, along_x, r(rng.uniform(-0.1, 0.1)), v, (r(rng.uniform(0.6, 0.9)), width,
                                                                   r(rng.uniform(0.06, 0.12))),
                        r(rng.uniform(-0.15, 0.15)))
            else:  # a tall box at one side, low bars and a low box across the rest
                side = 1.0 if rng.uniform() < 0.5 else -1.0
                box(c, along_x, 0.0, side * (hall / 2 - 0.35), (0.6, 0.6, 0.9))
                rest = hall - 0.7 - 0.55
                box(c, along_x, -0.5, -side * (hall / 2 - 0.05 - rest / 2), (0.06, rest, 0.08))
                box(c, along_x, 0.5, -side * (hall / 2 - 0.05 - rest / 2), (0.5, rest, 0.1),
                    r(rng.uniform(-0.2, 0.2)))
    return {
        "name": "cluttered",
        "description": "A grid of 3 m halls densely strewn with low obstacles across their width (paper Fig. 9): "
                       "thin bars to step over, low platforms to step onto, and a few tall boxes to walk round.",
        "size": [sx, sy], "wall_height": 2.5, "wall_thickness": 0.2, "walls": walls, "obstacles": obstacles,
        "graph": {"vertices": vertices, "edges": edges},
        "start": {"position": [1.5, 1.5], "yaw": 0.0}, "goal": {"position": [28.5, 18.5]},
    }


def trap() -> dict[str, Any]:
    sx, sy = 14.0, 12.0
    h, t = 1.0, 0.2
    cup = [  # a U open towards the start: a local minimum for a straight-line heuristic
        {"shape": "box", "center": [6.5, 3.0], "size": [3.0, t, h]},
        {"shape": "box", "center": [6.5, 9.0], "size": [3.0, t, h]},
        {"shape": "box", "center": [8.0, 6.0], "size": [t, 6.2, h]},
    ]
    return {
        "name": "trap",
        "description": "Open floor with a cup-shaped obstacle between start and goal (paper Fig. 6).",
        "size": [sx, sy], "wall_height": 2.5, "wall_thickness": 0.2, "walls": outer(sx, sy), "obstacles": cup,
        "graph": {"vertices": {"west": [2.0, 6.0], "north": [7.0, 10.8], "east": [12.5, 6.0]},
                  "edges": [["west", "north"], ["north", "east"]]},
        "start": {"position": [3.0, 6.0], "yaw": 0.0}, "goal": {"position": [11.5, 6.0]},
    }


def terrain() -> dict[str, Any]:
    sx, sy = 17.0, 4.0
    return {
        "name": "terrain",
        "description": "A corridor with a low bar that must be stepped over, stairs up and down filling its "
                       "width, and a platform to step onto.",
        "size": [sx, sy], "wall_height": 2.0, "wall_thickness": 0.2, "walls": outer(sx, sy),
        "obstacles": [
            {"shape": "box", "center": [3.5, 2.0], "size": [0.06, 3.9, 0.08], "id": "bar"},
            {"shape": "box", "center": [13.5, 2.0], "size": [1.2, 1.2, 0.1], "id": "platform"},
        ],
        "stairs": [{"start": [6.0, 2.0], "yaw": 0.0, "width": 3.9, "steps": 4, "rise": 0.08, "run": 0.3,
                    "landing": 1.2, "down": True}],
        "graph": {"vertices": {"west": [1.0, 2.0], "east": [16.0, 2.0]}, "edges": [["west", "east"]]},
        "start": {"position": [1.0, 2.0], "yaw": 0.0}, "goal": {"position": [15.8, 2.0]},
    }


def _stones(x0: float, x1: float, y: float, size: tuple[float, float], depth: float, pitch: float,
            top: float = 0.05) -> list[dict[str, Any]]:
    """Stepping stones in a pit: boxes standing on its bottom, tops ``top`` above the floor, every ``pitch``."""
    n = int(math.floor((x1 - x0 - size[0]) / pitch + 1e-9)) + 1
    start = (x0 + x1) / 2 - (n - 1) * pitch / 2
    return [{"shape": "box", "center": [r(start + i * pitch), r(y)], "size": [size[0], size[1], r(depth + top)],
             "base": -depth} for i in range(n)]


def rough_terrain() -> dict[str, Any]:
    sx, sy = 17.0, 3.0
    cy = sy / 2
    slope = 0.19  # just below the default footsteps.terrain.max_slope_rad (0.2)
    rise = r(2.4 * math.tan(slope))
    depth = 0.5
    return {
        "name": "rough_terrain",
        "description": "A corridor over rough ground: a ramp up near the robot's slope limit and back down, a "
                       "rubble field, and a trench crossed on stepping stones.",
        "size": [sx, sy], "wall_height": 2.0, "wall_thickness": 0.2, "walls": outer(sx, sy),
        "ramps": [{"id": "up", "from": [2.0, cy], "to": [4.4, cy], "width": sy, "rise": rise},
                  {"id": "down", "from": [4.4, cy], "to": [6.8, cy], "width": sy, "rise": -rise, "base": rise}],
        "heightfields": [{"id": "rubble", "center": [9.0, cy], "size": [2.4, sy],
                          "rubble": {"seed": 3, "max_height": 0.07, "bump_size": 0.3}}],
        "pits": [{"id": "trench", "center": [12.6, cy], "size": [1.2, sy], "depth": depth}],
        "obstacles": _stones(12.0, 13.2, cy, (0.3, 0.5), depth, 0.4),
        "graph": {"vertices": {"west": [1.0, cy], "east": [16.0, cy]}, "edges": [["west", "east"]]},
        "start": {"position": [1.0, cy], "yaw": 0.0}, "goal": {"position": [15.8, cy]},
    }


def stepping_stones() -> dict[str, Any]:
    sx, sy = 9.0, 3.0
    cy = sy / 2
    depth = 0.6
    return {
        "name": "stepping_stones",
        "description": "A pit wider than any step across the hall, crossable only on a row of stepping stones.",
        "size": [sx, sy], "wall_height": 2.0, "wall_thickness": 0.2, "walls": outer(sx, sy),
        "pits": [{"id": "pit", "center": [4.5, cy], "size": [2.0, sy], "depth": depth}],
        "obstacles": _stones(3.5, 5.5, cy, (0.3, 0.5), depth, 0.4),
        "graph": {"vertices": {"west": [1.0, cy], "east": [8.0, cy]}, "edges": [["west", "east"]]},
        "start": {"position": [1.0, cy], "yaw": 0.0}, "goal": {"position": [8.0, cy]},
    }


def sealed_room() -> dict[str, Any]:
    sx, sy = 16.0, 8.0
    return {
        "name": "sealed_room",
        "description": "Unreachable by design: the goal lies in a room with no door (the run must end with "
                       "no_route in bounded steps).",
        "size": [sx, sy], "wall_height": 2.5, "wall_thickness": 0.2,
        "walls": outer(sx, sy) + [seg((10.0, 0.0), (10.0, sy))],
        "graph": {"vertices": {"west": [1.0, 4.0], "mid": [5.0, 4.0], "east": [9.0, 4.0]},
                  "edges": [["west", "mid"], ["mid", "east"]]},
        "start": {"position": [1.5, 4.0], "yaw": 0.0}, "goal": {"position": [13.0, 4.0]},
    }


def temporary_blockage() -> dict[str, Any]:
    """The short north hall is blocked by a crowd for a while; then the crowd leaves."""
    w = ring("temporary_blockage",
             "Two east-west halls; a crowd stands in the short (north) one from 1 s to 35 s and then leaves. "
             "With route.expiry_s set (e.g. 20) the robot comes back to the short hall.",
             16.0, 12.0, [1.0, 11.0], [], 11.0, 11.0)
    w["start"] = {"position": [1.0, 8.0], "yaw": r(math.pi / 2)}
    w["events"] = [
        {"at": 1.0, "add": {"shape": "box", "center": [5.0, 11.0], "size": [1.0, 1.8, 1.7]}, "id": "crowd"},
        {"at": 35.0, "remove": "crowd"},
    ]
    return w


def moving_goal() -> dict[str, Any]:
    """A room around a central block; the goal jumps twice during the run."""
    sx, sy = 12.0, 8.0
    return {
        "name": "moving_goal",
        "description": "A room around a central block; the goal jumps to the north-east corner at 12 s and to "
                       "the north-west corner at 30 s.",
        "size": [sx, sy], "wall_height": 2.5, "wall_thickness": 0.2,
        "walls": outer(sx, sy) + block(4.0, 3.0, 8.0, 5.0),
        "graph": {"vertices": {"sw": [2.0, 1.5], "se": [10.0, 1.5], "ne": [10.0, 6.5], "nw": [2.0, 6.5]},
                  "edges": [["sw", "se"], ["se", "ne"], ["ne", "nw"], ["nw", "sw"]]},
        "start": {"position": [1.5, 1.5], "yaw": 0.0}, "goal": {"position": [10.5, 1.5]},
        "events": [{"at": 12.0, "goal": {"position": [10.5, 6.5]}},
                   {"at": 30.0, "goal": {"position": [1.5, 6.5]}}],
    }


WORLDS = {f.__name__: f for f in (office, blocked_hallway, double_blocked, cluttered, trap, terrain, sealed_room)}
WORLDS.update({f.__name__: f for f in (temporary_blockage, moving_goal, rough_terrain, stepping_stones)})


class _Dumper(yaml.SafeDumper):
    pass


def _depth(x: Any) -> int:
    if isinstance(x, list):
        return 1 + max((_depth(v) for v in x), default=0)
    return 100 if isinstance(x, dict) else 0


def _flow_list(dumper: yaml.SafeDumper, data: list[Any]) -> yaml.Node:
    flat = _depth(data) <= 1 or (_depth(data) == 2 and len(data) <= 3)
    return dumper.represent_sequence("tag:yaml.org,2002:seq", data, flow_style=flat)


_Dumper.add_representer(list, _flow_list)


def dump(world: dict[str, Any]) -> str:
    head = "# Laid out by scripts/make_worlds.py.\nversion: 1\n"
    return head + yaml.dump(world, Dumper=_Dumper, sort_keys=False, width=200, default_flow_style=None)


def main(names: list[str]) -> None:
    for name in names or list(WORLDS):
        path = OUT / f"{name}.yaml"
        path.write_text(dump(WORLDS[name]()))
        print(f"wrote {path}")


if __name__ == "__main__":
    main(sys.argv[1:])
