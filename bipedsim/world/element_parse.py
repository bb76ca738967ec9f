"""Parsers of the parts of a world document: walls, obstacles, stairs, graph, poses, floorplan and map frame.

Each takes the :class:`~bipedsim.specio.SpecReader` of the document, the raw YAML value and the key path it
sits at, and returns a model value from :mod:`bipedsim.world.model`. A bad value raises the reader's error
(:class:`~bipedsim.errors.WorldSpecError` for world files) naming file, key and line. World parsing
(:mod:`bipedsim.world.parse`) and event parsing (:mod:`bipedsim.world.event_parse`) share them.
"""

from __future__ import annotations

import math
from typing import Any

from bipedsim.specio import SpecReader, join
from bipedsim.world.heightfield_grid import GridFileError, read_grid, rubble_grid
from bipedsim.world.model import (
    FloorplanSpec,
    GraphSpec,
    Heightfield,
    MapFrame,
    Obstacle,
    Pit,
    Pose2D,
    Ramp,
    RubbleSpec,
    Stairs,
    Wall,
)

OBSTACLE_KEYS = ("shape", "center", "size", "radius", "height", "yaw", "base", "id")
WALL_KEYS = ("from", "to", "thickness", "height", "extend_ends")
STAIRS_KEYS = ("start", "yaw", "width", "steps", "rise", "run", "landing", "down")
FLOORPLAN_KEYS = ("ros_map", "movingai", "unknown", "cell_size")
RAMP_KEYS = ("id", "from", "to", "width", "rise", "base")
PIT_KEYS = ("id", "center", "size", "yaw", "depth")
HEIGHTFIELD_KEYS = ("id", "center", "size", "yaw", "file", "scale", "rubble")
RUBBLE_KEYS = ("seed", "max_height", "bump_size")


def as_xy(v: tuple[float, ...]) -> tuple[float, float]:
    """The first two numbers of a validated vector, as an ``(x, y)`` pair."""
    return (v[0], v[1])


def check_inside(r: SpecReader, xy: tuple[float, float], key: str, size_xy: tuple[float, ...]) -> None:
    """Fail at ``key`` unless ``xy`` [m] lies on the floor ``(0, 0)..size_xy``."""
    if not (0.0 <= xy[0] <= size_xy[0] and 0.0 <= xy[1] <= size_xy[1]):
        r.fail(key, f"({xy[0]:g}, {xy[1]:g}) is outside the building (0, 0)..({size_xy[0]:g}, {size_xy[1]:g})")


def parse_pose(r: SpecReader, p: Any, key: str, size_xy: tuple[float, ...]) -> Pose2D:
    """A ``{position: [x, y], yaw: rad}`` mapping whose position lies on the floor ``(0, 0)..size_xy``."""
    m = r.mapping(p, key, ("position", "yaw"))
    xy = as_xy(r.vector(r.require(m, "position", key), join(key, "position"), 2))
    check_inside(r, xy, join(key, "position"), size_xy)
    return Pose2D(xy, r.number(m.get("yaw", 0.0), join(key, "yaw")))


def parse_floorplan(r: SpecReader, f: Any, key: str = "floorplan") -> FloorplanSpec:
    """A ``floorplan`` mapping: exactly one of ``ros_map``/``movingai`` naming an existing map file."""
    m = r.mapping(f, key, FLOORPLAN_KEYS)
    kinds = [k for k in ("ros_map", "movingai") if k in m]
    if len(kinds) != 1:
        r.fail(key, "needs exactly one of ros_map: PATH or movingai: PATH")
    kind = kinds[0]
    path_key = join(key, kind)
    path = r.resolve_path(m[kind], path_key)
    if not path.is_file():
        r.fail(path_key, f"map file not found: {path}")
    unknown = r.string(m.get("unknown", "wall"), join(key, "unknown"), ("wall", "free"))
    if "unknown" in m and kind != "ros_map":
        r.fail(join(key, "unknown"), "only a ros_map has unknown cells")
    cell = r.number(m["cell_size"], join(key, "cell_size"), positive=True) if "cell_size" in m else None
    return FloorplanSpec(kind, path, "free" if unknown == "free" else "wall", cell)  # type: ignore[arg-type]


def parse_map_frame(r: SpecReader, f: Any, key: str = "map_frame") -> MapFrame:
    """A ``{origin: [x, y], yaw: rad}`` mapping: the world frame's pose in a map's own frame."""
    m = r.mapping(f, key, ("origin", "yaw"))
    origin = r.vector(r.require(m, "origin", key), join(key, "origin"), 2)
    return MapFrame(as_xy(origin), r.number(m.get("yaw", 0.0), join(key, "yaw")))


def parse_wall(r: SpecReader, w: Any, key: str, thickness_m: float, height_m: float) -> Wall:
    """A wall: the short form ``[from, to]`` or a mapping with ``from``, ``to`` and optional overrides.

    Args:
        r: the document's reader.
        w: the raw value.
        key: its key path, e.g. ``walls[3]``.
        thickness_m: the world's default wall thickness [m].
        height_m: the world's default wall height [m].
    """
    extend = True
    if isinstance(w, list):
        if len(w) != 2:
            r.fail(key, f"short form is [from, to], got {len(w)} items")
        a, b = r.vector(w[0], join(key, 0), 2), r.vector(w[1], join(key, 1), 2)
    else:
        m = r.mapping(w, key, WALL_KEYS)
        a = r.vector(r.require(m, "from", key), join(key, "from"), 2)
        b = r.vector(r.require(m, "to", key), join(key, "to"), 2)
        thickness_m = r.number(m.get("thickness", thickness_m), join(key, "thickness"), positive=True)
        height_m = r.number(m.get("height", height_m), join(key, "height"), positive=True)
        extend = r.boolean(m.get("extend_ends", True), join(key, "extend_ends"))
    if math.dist(a, b) <= 0:
        r.fail(key, "wall has zero length (from == to)")
    return Wall(as_xy(a), as_xy(b), thickness_m, height_m, extend)


def parse_obstacle(r: SpecReader, o: Any, key: str) -> Obstacle:
    """An obstacle mapping: a box (``size: [x, y, height]``, ``yaw``) or a cylinder (``radius``, ``height``)."""
    m = r.mapping(o, key, OBSTACLE_KEYS)
    shape = r.string(r.require(m, "shape", key), join(key, "shape"), ("box", "cylinder"))
    center = r.vector(r.require(m, "center", key), join(key, "center"), 2)
    base = r.number(m.get("base", 0.0), join(key, "base"))
    yaw = r.number(m.get("yaw", 0.0), join(key, "yaw"))
    oid = r.string(m["id"], join(key, "id")) if "id" in m else None
    if shape == "box":
        for bad in ("radius", "height"):
            if bad in m:
                r.fail(join(key, bad), "a box takes size: [x, y, height], not radius/height")
        size = r.vector(r.require(m, "size", key), join(key, "size"), 3, positive=True)
        return Obstacle("box", as_xy(center), (size[0], size[1], size[2]), yaw, base, oid)
    if "size" in m:
        r.fail(join(key, "size"), "a cylinder takes radius and height, not size")
    radius = r.number(r.require(m, "radius", key), join(key, "radius"), positive=True)
    height = r.number(r.require(m, "height", key), join(key, "height"), positive=True)
    return Obstacle("cylinder", as_xy(center), (2 * radius, 2 * radius, height), 0.0, base, oid)


def _optional_id(r: SpecReader, m: Any, key: str) -> str | None:
    return r.string(m["id"], join(key, "id")) if "id" in m else None


def parse_ramp(r: SpecReader, v: Any, key: str) -> Ramp:
    """A ramp: ``from``, ``to`` (centre line [m]), ``width``, ``rise`` and optional ``base`` (height at ``from``)."""
    m = r.mapping(v, key, RAMP_KEYS)
    a = as_xy(r.vector(r.require(m, "from", key), join(key, "from"), 2))
    b = as_xy(r.vector(r.require(m, "to", key), join(key, "to"), 2))
    if math.dist(a, b) <= 0:
        r.fail(key, "ramp has zero length (from == to)")
    width = r.number(r.require(m, "width", key), join(key, "width"), positive=True)
    rise = r.number(r.require(m, "rise", key), join(key, "rise"))
    base = r.number(m.get("base", 0.0), join(key, "base"), nonneg=True)
    if base + rise < 0:
        r.fail(join(key, "rise"), f"the ramp would end {-(base + rise):g} m below the floor (base + rise < 0)")
    if base == 0 and rise == 0:
        r.fail(join(key, "rise"), "a ramp with base 0 and rise 0 is the floor itself")
    return Ramp(a, b, width, rise, base, _optional_id(r, m, key))


def parse_pit(r: SpecReader, v: Any, key: str) -> Pit:
    """A pit: ``center``, ``size: [x, y]``, ``depth`` and optional ``yaw``."""
    m = r.mapping(v, key, PIT_KEYS)
    center = as_xy(r.vector(r.require(m, "center", key), join(key, "center"), 2))
    size = as_xy(r.vector(r.require(m, "size", key), join(key, "size"), 2, positive=True))
    depth = r.number(r.require(m, "depth", key), join(key, "depth"), positive=True)
    return Pit(center, size, depth, r.number(m.get("yaw", 0.0), join(key, "yaw")), _optional_id(r, m, key))


def parse_heightfield(r: SpecReader, v: Any, key: str) -> Heightfield:
    """Uneven ground: ``center``, ``size: [x, y]``, optional ``yaw``, and either ``file`` (``.npy`` metres or
    ``.png``, with ``scale``) or ``rubble: {seed, max_height, bump_size}``."""
    m = r.mapping(v, key, HEIGHTFIELD_KEYS)
    center = as_xy(r.vector(r.require(m, "center", key), join(key, "center"), 2))
    size = as_xy(r.vector(r.require(m, "size", key), join(key, "size"), 2, positive=True))
    yaw = r.number(m.get("yaw", 0.0), join(key, "yaw"))
    oid = _optional_id(r, m, key)
    if ("file" in m) == ("rubble" in m):
        r.fail(key, "needs exactly one of file: PATH or rubble: {seed, max_height, bump_size}")
    if "rubble" in m:
        if "scale" in m:
            r.fail(join(key, "scale"), "scale applies to a grid file, not to rubble")
        rk = join(key, "rubble")
        rm = r.mapping(m["rubble"], rk, RUBBLE_KEYS)
        spec = RubbleSpec(
            seed=r.integer(r.require(rm, "seed", rk), join(rk, "seed"), minimum=0),
            max_height_m=r.number(r.require(rm, "max_height", rk), join(rk, "max_height"), positive=True),
            bump_size_m=r.number(r.require(rm, "bump_size", rk), join(rk, "bump_size"), positive=True))
        grid = rubble_grid(size, spec.seed, spec.max_height_m, spec.bump_size_m)
        return Heightfield(center, size, grid, yaw, None, spec, oid)
    path = r.resolve_path(m["file"], join(key, "file"))
    scale = r.number(m.get("scale", 1.0), join(key, "scale"), positive=True)
    try:
        grid = read_grid(path, scale)
    except GridFileError as exc:
        r.fail(join(key, "file"), str(exc))
    return Heightfield(center, size, grid, yaw, path, None, oid)


def parse_stairs(r: SpecReader, s: Any, key: str) -> Stairs:
    """A flight of stairs: ``start``, ``width``, ``steps``, ``rise``, ``run`` and optional ``yaw``, ``landing``,
    ``down``."""
    m = r.mapping(s, key, STAIRS_KEYS)
    return Stairs(
        start_xy=as_xy(r.vector(r.require(m, "start", key), join(key, "start"), 2)),
        yaw_rad=r.number(m.get("yaw", 0.0), join(key, "yaw")),
        width_m=r.number(r.require(m, "width", key), join(key, "width"), positive=True),
        steps=r.integer(r.require(m, "steps", key), join(key, "steps"), minimum=1),
        rise_m=r.number(r.require(m, "rise", key), join(key, "rise"), positive=True),
        run_m=r.number(r.require(m, "run", key), join(key, "run"), positive=True),
        landing_m=r.number(m.get("landing", 1.0), join(key, "landing"), nonneg=True),
        down=r.boolean(m.get("down", False), join(key, "down")),
    )


def parse_graph(r: SpecReader, g: Any, size_xy: tuple[float, ...], key: str = "graph") -> GraphSpec:
    """``auto`` or a mapping of ``vertices`` (name -> [x, y] on the floor) and ``edges`` (pairs of names)."""
    if g == "auto":
        return GraphSpec(auto=True)
    m = r.mapping(g, key, ("vertices", "edges"))
    vertices_key, edges_key = join(key, "vertices"), join(key, "edges")
    vm = r.mapping(r.require(m, "vertices", key), vertices_key)
    if not vm:
        r.fail(vertices_key, "needs at least one vertex")
    vertices: dict[str, tuple[float, float]] = {}
    for name, pos in vm.items():
        k = join(vertices_key, str(name))
        xy = as_xy(r.vector(pos, k, 2))
        check_inside(r, xy, k, size_xy)
        vertices[str(name)] = xy
    edges: list[tuple[str, str]] = []
    for i, e in enumerate(r.sequence(m.get("edges", []) or [], edges_key)):
        k = join(edges_key, i)
        pair = r.sequence(e, k)
        if len(pair) != 2:
            r.fail(k, f"an edge names two vertices, got {len(pair)} items")
        u, v = str(pair[0]), str(pair[1])
        for j, name in enumerate((u, v)):
            if name not in vertices:
                r.fail(join(k, j), f"edge names unknown vertex {name!r}")
        if u == v:
            r.fail(k, f"edge joins vertex {u!r} to itself")
        edges.append((u, v))
    return GraphSpec(vertices=vertices, edges=tuple(edges))
