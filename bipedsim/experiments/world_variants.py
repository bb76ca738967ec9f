"""World variants for experiments: a bundled world with another start and goal or fewer graph edges, and
generated long-hall buildings of any length, written as world files so any run (or sweep worker) can load them.

Variants are plain world documents (the YAML mapping of the world format), edited and validated by loading
them back with :func:`bipedsim.world.load_world`.
"""

from __future__ import annotations

import copy
import math
from collections.abc import Iterable
from pathlib import Path
from typing import Any

import yaml

from bipedsim.atomic import write_text_atomic
from bipedsim.errors import OptionsError, WorldSpecError
from bipedsim.resources import resolve_world
from bipedsim.specio import SpecReader
from bipedsim.world import World, load_world

#: Width of a generated hall [m].
HALL_WIDTH_M = 3.0
#: Distance between the cross walls (each with a centred door) of a generated hall [m].
HALL_BAY_M = 10.0
#: Door width in a cross wall [m]; the door's centre is half a door off the hall's centre line.
HALL_DOOR_M = 1.2


def world_document(name_or_path: str | Path) -> dict[str, Any]:
    """The YAML document of a bundled world (by name) or a world file, as a plain mapping."""
    path = resolve_world(name_or_path)
    return dict(SpecReader.from_file(path, WorldSpecError).data)


def with_start_goal(doc: dict[str, Any], name: str, start_xy: tuple[float, float], goal_xy: tuple[float, float],
                    start_yaw_rad: float | None = None) -> dict[str, Any]:
    """A copy of ``doc`` named ``name`` with a new start (facing the goal unless a yaw is given) and goal [m]."""
    out = copy.deepcopy(doc)
    yaw = math.atan2(goal_xy[1] - start_xy[1], goal_xy[0] - start_xy[0]) if start_yaw_rad is None else start_yaw_rad
    out["name"] = name
    out["start"] = {"position": [float(start_xy[0]), float(start_xy[1])], "yaw": round(float(yaw), 4)}
    out["goal"] = {"position": [float(goal_xy[0]), float(goal_xy[1])]}
    out.pop("events", None)
    return out


def without_edges(doc: dict[str, Any], name: str, edges: Iterable[tuple[str, str]]) -> dict[str, Any]:
    """A copy of ``doc`` named ``name`` whose route graph lacks ``edges`` (a robot that knew they are blocked).

    Raises:
        OptionsError: an edge is not in the graph.
    """
    out = copy.deepcopy(doc)
    graph = out.get("graph")
    if not isinstance(graph, dict):
        raise OptionsError(f"world {doc.get('name')!r}: has no explicit graph to remove edges from")
    have = [tuple(e) for e in graph["edges"]]
    drop = {frozenset(e) for e in edges}
    missing = drop - {frozenset(e) for e in have}
    if missing:
        raise OptionsError(f"world {doc.get('name')!r}: no graph edge {sorted(next(iter(missing)))}")
    graph["edges"] = [list(e) for e in have if frozenset(e) not in drop]
    out["name"] = name
    return out


def with_known_blockage(doc: dict[str, Any], name: str, obstacle_ids: Iterable[str],
                        edges: Iterable[tuple[str, str]]) -> dict[str, Any]:
    """A copy of ``doc`` in which the route tier knows of a blockage: walls where the given box obstacles stand
    (so start/goal links see them) and the graph ``edges`` through it removed. The obstacles stay as they are.

    Raises:
        OptionsError: an id names no box obstacle, or an edge is not in the graph.
    """
    out = without_edges(doc, name, edges)
    boxes = {o.get("id"): o for o in out.get("obstacles", []) if o.get("shape") == "box"}
    for oid in obstacle_ids:
        if oid not in boxes:
            raise OptionsError(f"world {doc.get('name')!r}: no box obstacle with id {oid!r}")
        o = boxes[oid]
        (cx, cy), (lx, ly, h) = o["center"], o["size"]
        yaw = float(o.get("yaw", 0.0)) + (0.0 if lx >= ly else math.pi / 2)
        half = max(lx, ly) / 2
        dx, dy = half * math.cos(yaw), half * math.sin(yaw)
        out["walls"].append({"from": [round(cx - dx, 4), round(cy - dy, 4)],
                             "to": [round(cx + dx, 4), round(cy + dy, 4)], "thickness": float(min(lx, ly)),
                             "height": float(h) + float(o.get("base", 0.0)), "extend_ends": False})
    return out


def _clip_segment(a: tuple[float, float], b: tuple[float, float], lo: tuple[float, float],
                  hi: tuple[float, float]) -> tuple[tuple[float, float], tuple[float, float]] | None:
    """The part of segment ``a``-``b`` inside the rectangle ``lo``-``hi`` (Liang-Barsky), None when none is."""
    t0, t1 = 0.0, 1.0
    d = (b[0] - a[0], b[1] - a[1])
    for k in (0, 1):
        for p, q in ((-d[k], a[k] - lo[k]), (d[k], hi[k] - a[k])):
            if p == 0.0:
                if q < 0.0:
                    return None
                continue
            t = q / p
            if p < 0.0:
                t0 = max(t0, t)
            else:
                t1 = min(t1, t)
    if t1 - t0 <= 1e-9:
        return None
    return ((a[0] + t0 * d[0], a[1] + t0 * d[1]), (a[0] + t1 * d[0], a[1] + t1 * d[1]))


def cropped(doc: dict[str, Any], name: str, lo_xy: tuple[float, float], hi_xy: tuple[float, float],
            start_xy: tuple[float, float], goal_xy: tuple[float, float],
            start_yaw_rad: float | None = None) -> dict[str, Any]:
    """The part of ``doc`` inside the rectangle ``lo_xy``-``hi_xy`` [m] as a world of its own, walled round.

    Everything is shifted by ``-lo_xy`` (the floor of a world starts at ``(0, 0)``): walls are clipped to the
    rectangle, obstacles and stairs whose centre or start lies inside it are kept (whole), graph vertices inside
    it are kept with the edges between them (with none inside, the graph is one edge from start to goal; an
    ``auto`` graph stays ``auto``), events are dropped. Start and
    goal are given in the coordinates of ``doc`` (the start faces the goal unless a yaw is given).

    Raises:
        OptionsError: the world has a ``floorplan`` map, the rectangle is empty, or the start or the goal lies
            outside it.
    """
    (x0, y0), (x1, y1) = (float(lo_xy[0]), float(lo_xy[1])), (float(hi_xy[0]), float(hi_xy[1]))
    if "floorplan" in doc:
        raise OptionsError(f"world {doc.get('name')!r}: a world with a floorplan map cannot be cropped")
    if not (x1 > x0 and y1 > y0):
        raise OptionsError(f"world {doc.get('name')!r}: empty crop {lo_xy} - {hi_xy}")
    for label, (px, py) in (("start", start_xy), ("goal", goal_xy)):
        if not (x0 < px < x1 and y0 < py < y1):
            raise OptionsError(f"world {doc.get('name')!r}: the {label} {(px, py)} lies outside the crop "
                               f"{lo_xy} - {hi_xy}")

    def shift(p: Any) -> list[float]:
        return [round(float(p[0]) - x0, 4), round(float(p[1]) - y0, 4)]

    def inside(p: Any) -> bool:
        return x0 <= float(p[0]) <= x1 and y0 <= float(p[1]) <= y1

    out = with_start_goal(doc, name, start_xy, goal_xy, start_yaw_rad)
    sx, sy = round(x1 - x0, 4), round(y1 - y0, 4)
    walls: list[Any] = [[[0.0, 0.0], [sx, 0.0]], [[sx, 0.0], [sx, sy]], [[sx, sy], [0.0, sy]], [[0.0, sy], [0.0, 0.0]]]
    for w in doc.get("walls", []) or []:
        a, b = (w[0], w[1]) if isinstance(w, list) else (w["from"], w["to"])
        seg = _clip_segment((float(a[0]), float(a[1])), (float(b[0]), float(b[1])), (x0, y0), (x1, y1))
        if seg is None or math.dist(shift(seg[0]), shift(seg[1])) <= 1e-3:
            continue
        if isinstance(w, list):
            walls.append([shift(seg[0]), shift(seg[1])])
        else:
            walls.append({**w, "from": shift(seg[0]), "to": shift(seg[1])})
    out["walls"] = walls
    out["size"] = [sx, sy]
    out["obstacles"] = [{**o, "center": shift(o["center"])} for o in doc.get("obstacles", []) or []
                        if inside(o["center"])]
    out["stairs"] = [{**s, "start": shift(s["start"])} for s in doc.get("stairs", []) or [] if inside(s["start"])]
    graph = doc.get("graph", "auto")
    if isinstance(graph, dict):
        verts = {k: shift(v) for k, v in graph["vertices"].items() if inside(v)}
        edges = [list(e) for e in graph["edges"] if e[0] in verts and e[1] in verts]
        if not verts:
            verts, edges = {"crop_start": shift(start_xy), "crop_goal": shift(goal_xy)}, [["crop_start", "crop_goal"]]
        out["graph"] = {"vertices": verts, "edges": edges}
    out["start"]["position"] = shift(start_xy)
    out["goal"]["position"] = shift(goal_xy)
    out["description"] = (f"{doc.get('name')} from ({x0:g}, {y0:g}) to ({x1:g}, {y1:g}), shifted to the origin. "
                          + str(doc.get("description", "")))
    return out


def long_hall(length_m: float) -> dict[str, Any]:
    """A straight hall building for a traverse of ``length_m`` metres from start to goal.

    The hall is :data:`HALL_WIDTH_M` wide; every :data:`HALL_BAY_M` a cross wall divides it into bays, its door
    off centre, alternately south and north (so no straight line runs from start to goal, and the route
    follows the door vertices), each bay with a low box to step over or onto and a tall pillar to walk around.
    The route graph has a vertex in every door and at both ends. The start is 1 m from the west end, the goal
    1 m from the east.

    Raises:
        OptionsError: ``length_m`` below 2 m.
    """
    if not length_m >= 2.0:
        raise OptionsError(f"a hall traverse must be at least 2 m long, got {length_m}")
    sx, sy = float(length_m) + 2.0, HALL_WIDTH_M
    cy = sy / 2
    walls: list[Any] = [[[0.0, 0.0], [sx, 0.0]], [[sx, 0.0], [sx, sy]], [[sx, sy], [0.0, sy]], [[0.0, sy], [0.0, 0.0]]]
    vertices: dict[str, list[float]] = {"west": [1.0, cy]}
    obstacles: list[dict[str, Any]] = []
    doors = [x for x in _frange(1.0 + HALL_BAY_M, sx - 1.0) if sx - 1.0 - x > 1.0]
    for i, x in enumerate(doors):
        dy = cy + (HALL_DOOR_M / 2 if i % 2 else -HALL_DOOR_M / 2)
        walls += [[[x, 0.0], [x, dy - HALL_DOOR_M / 2]], [[x, dy + HALL_DOOR_M / 2], [x, sy]]]
        vertices[f"door{i}"] = [x, dy]
    vertices["east"] = [sx - 1.0, cy]
    names = list(vertices)
    for k, x0 in enumerate([1.0, *doors]):
        bay_end = min(x0 + HALL_BAY_M, sx - 1.0)
        if bay_end - x0 < 4.0:
            continue
        side = 1.0 if k % 2 == 0 else -1.0
        obstacles.append({"shape": "box", "center": [round(x0 + 0.4 * (bay_end - x0), 3), round(cy - 0.5 * side, 3)],
                          "size": [0.5, 1.2, 0.06], "id": f"low{k}"})
        obstacles.append({"shape": "cylinder", "center": [round(x0 + 0.75 * (bay_end - x0), 3),
                                                          round(cy + 0.6 * side, 3)],
                          "radius": 0.3, "height": 1.0, "id": f"pillar{k}"})
    return {
        "version": 1,
        "name": f"hall_{length_m:g}m",
        "description": f"A straight {HALL_WIDTH_M:g} m hall, {length_m:g} m from start to goal, doors every "
                       f"{HALL_BAY_M:g} m, a low box and a pillar in every bay.",
        "size": [sx, sy], "wall_height": 2.5, "wall_thickness": 0.2, "walls": walls, "obstacles": obstacles,
        "graph": {"vertices": vertices, "edges": [[a, b] for a, b in zip(names, names[1:], strict=False)]},
        "start": {"position": [1.0, cy], "yaw": 0.0},
        "goal": {"position": [sx - 1.0, cy]},
    }


def _frange(start: float, stop: float) -> list[float]:
    out, x = [], start
    while x < stop:
        out.append(round(x, 6))
        x += HALL_BAY_M
    return out


def write_world(doc: dict[str, Any], path: str | Path) -> World:
    """Write ``doc`` as a world file (atomically) and load it back, which validates it.

    Raises:
        WorldSpecError: the document is not a valid world (file, key and line in the message).
    """
    target = Path(path)
    write_text_atomic(target, yaml.safe_dump(doc, sort_keys=False, default_flow_style=None, width=120))
    return load_world(target)
