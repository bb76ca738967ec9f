"""The world file format (YAML, version 1), read into the validated world model (:mod:`bipedsim.world.model`).

Units are metres and radians; yaw is about +z from +x. The floor spans ``(0, 0)..size`` at height 0.
See ``docs/manual/world_format.md`` for every key. The parts of a document are read by
:mod:`bipedsim.world.element_parse`, its ``events`` by :mod:`bipedsim.world.event_parse`; walls of a
``floorplan`` map come from :mod:`bipedsim.maps`.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from bipedsim import limits
from bipedsim.errors import OptionsError, WorldSpecError
from bipedsim.specio import SpecReader, join, paused_collection
from bipedsim.world.element_parse import (
    parse_floorplan,
    parse_graph,
    parse_heightfield,
    parse_map_frame,
    parse_obstacle,
    parse_pit,
    parse_pose,
    parse_ramp,
    parse_stairs,
    parse_wall,
)
from bipedsim.world.event_parse import parse_events
from bipedsim.world.model import AddObstacle, Obstacle, Pit, Wall, World, footprint_contains

TOP_KEYS = (
    "name", "version", "description", "size", "wall_height", "wall_thickness", "walls", "obstacles",
    "stairs", "graph", "start", "goal", "floorplan", "map_frame", "events", "ramps", "pits", "heightfields",
)


def load_world(path: str | Path) -> World:
    """Load and validate a world file; a bundled world may be named without a path (``"office"``).

    Raises:
        WorldSpecError: the file is missing or any value is invalid (the message names file, key and line).
    """
    from bipedsim.resources import resolve_world

    reader = SpecReader.from_file(resolve_world(path), WorldSpecError)
    with paused_collection():  # large worlds: one model object per element, none in a cycle
        return parse_world(reader)


def _check_inside(r: SpecReader, key: str, points_xy: tuple[tuple[float, float], ...], size: tuple[float, ...],
                  slack_m: float) -> None:
    """A wall's ends must lie on the building's floor ``(0, 0)..size`` (within ``slack_m``)."""
    for x, y in points_xy:
        if not (-slack_m <= x <= size[0] + slack_m and -slack_m <= y <= size[1] + slack_m):
            r.fail(key, f"end ({x:g}, {y:g}) lies outside the building (0, 0)..({size[0]:g}, {size[1]:g}); "
                   "enlarge size or move the wall")


def parse_world(r: SpecReader) -> World:
    """Validate a parsed world document.

    Raises:
        WorldSpecError: (or the reader's error) any value is invalid, naming file, key and line.
    """
    d = r.mapping(r.data, "", TOP_KEYS)
    version = d.get("version", 1)
    if version != 1:
        r.fail("version", f"unsupported world format version {version!r} (this bipedsim reads version 1)")
    name = r.string(r.require(d, "name"), "name")
    wall_h = r.number(d.get("wall_height", 2.5), "wall_height", positive=True)
    wall_t = r.number(d.get("wall_thickness", 0.2), "wall_thickness", positive=True)
    floorplan = parse_floorplan(r, d["floorplan"]) if "floorplan" in d else None
    plan_walls: tuple[Wall, ...] = ()
    map_frame = parse_map_frame(r, d["map_frame"]) if "map_frame" in d else None
    if floorplan is not None:
        # Imported here, not at the top: the map readers sit above the world model (they import it, so
        # bipedsim.world must be importable before them) and pull in numba, which plain worlds never need.
        from bipedsim.maps.floorplan import load_floorplan_grid

        if map_frame is not None:
            r.fail("map_frame", "taken from the floorplan map; remove one of floorplan and map_frame")
        try:
            grid = load_floorplan_grid(floorplan)
        except OptionsError as exc:
            r.fail("floorplan.cell_size", str(exc))
        plan_walls = grid.walls(wall_h)
        map_frame = grid.map_frame if floorplan.kind == "ros_map" else None
        if "size" in d:
            size = r.vector(d["size"], "size", 2, positive=True)
            if size[0] < grid.size_xy[0] - 1e-9 or size[1] < grid.size_xy[1] - 1e-9:
                r.fail("size", f"smaller than the floorplan map ({grid.size_xy[0]:g}, {grid.size_xy[1]:g})")
        else:
            size = grid.size_xy
    else:
        size = r.vector(r.require(d, "size"), "size", 2, positive=True)
    too_big = limits.WORLD_SIDE_M.exceeded(max(size))
    if too_big is not None:
        r.fail("size", too_big)

    user_walls = tuple(parse_wall(r, w, join("walls", i), wall_t, wall_h)
                       for i, w in enumerate(r.sequence(d.get("walls", []) or [], "walls")))
    for i, w in enumerate(user_walls):
        _check_inside(r, join("walls", i), (w.start_xy, w.end_xy), size, w.thickness_m)
    walls = plan_walls + user_walls
    obstacles = tuple(parse_obstacle(r, o, join("obstacles", i))
                      for i, o in enumerate(r.sequence(d.get("obstacles", []) or [], "obstacles")))
    seen: dict[str, int] = {}
    for i, o in enumerate(obstacles):  # one pass: 100k obstacles with ids load in linear time
        if o.id is None:
            continue
        if o.id in seen:
            r.fail(join(join("obstacles", i), "id"), f"duplicate obstacle id {o.id!r} (also obstacles[{seen[o.id]}])")
        seen[o.id] = i
    stairs = tuple(parse_stairs(r, s, join("stairs", i))
                   for i, s in enumerate(r.sequence(d.get("stairs", []) or [], "stairs")))
    ramps = tuple(parse_ramp(r, v, join("ramps", i))
                  for i, v in enumerate(r.sequence(d.get("ramps", []) or [], "ramps")))
    pits = tuple(parse_pit(r, v, join("pits", i))
                 for i, v in enumerate(r.sequence(d.get("pits", []) or [], "pits")))
    heightfields = tuple(parse_heightfield(r, v, join("heightfields", i))
                         for i, v in enumerate(r.sequence(d.get("heightfields", []) or [], "heightfields")))
    for i, o in enumerate(obstacles):
        _check_base(r, o, pits, join(join("obstacles", i), "base"))
    graph = parse_graph(r, d.get("graph", "auto"), size)
    start = parse_pose(r, r.require(d, "start"), "start", size)
    goal = parse_pose(r, r.require(d, "goal"), "goal", size)
    events = parse_events(r, d.get("events", []), obstacles, size)
    for i, e in enumerate(events):
        if isinstance(e, AddObstacle):
            _check_base(r, e.obstacle, pits, join(join(join("events", i), "add"), "base"))
    return World(
        name=name, size_xy=(size[0], size[1]), wall_height_m=wall_h, wall_thickness_m=wall_t, walls=walls,
        obstacles=obstacles, stairs=stairs, graph=graph, start=start, goal=goal,
        description=_description(r, d), source=r.path, map_frame=map_frame, floorplan=floorplan,
        events=events, ramps=ramps, pits=pits, heightfields=heightfields,
    )


def _description(r: SpecReader, d: Any) -> str:
    """The world's one-line ``description`` (optional; a string on one line, listed by ``bipedsim worlds``)."""
    if d.get("description") is None:
        return ""
    text = r.string(d["description"], "description").strip()
    if "\n" in text:
        r.fail("description", "must be one line (it is listed by `bipedsim worlds`)")
    return text


def _check_base(r: SpecReader, o: Obstacle, pits: tuple[Pit, ...], key: str) -> None:
    """An obstacle below the floor (negative base) must stand in a pit at least that deep."""
    if o.base_z_m >= 0:
        return
    for pit in pits:
        box = Obstacle("box", pit.center_xy, (pit.size_xy[0], pit.size_xy[1], 1.0), pit.yaw_rad)
        if footprint_contains(box, *o.center_xy) and pit.depth_m >= -o.base_z_m - 1e-9:
            return
    r.fail(key, f"{o.base_z_m:g} puts the obstacle below the floor; a negative base stands in a pit at least "
           f"{-o.base_z_m:g} m deep under its centre")
