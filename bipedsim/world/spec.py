"""The world file format (YAML, version 1), loaded into validated frozen dataclasses.

Units are metres and radians; yaw is about +z from +x. The floor spans ``(0, 0)..size`` at height 0.
See ``README.md`` ("World format") for every key.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any, Literal

from bipedsim.errors import OptionsError, WorldSpecError
from bipedsim.specio import SpecReader, join

if TYPE_CHECKING:
    from bipedsim.world.events import WorldEvent

ShapeName = Literal["box", "cylinder"]

TOP_KEYS = (
    "name", "version", "description", "size", "wall_height", "wall_thickness", "walls", "obstacles",
    "stairs", "graph", "start", "goal", "floorplan", "map_frame", "events",
)


@dataclass(frozen=True)
class Wall:
    """A straight wall segment of the given thickness, standing on the floor.

    Attributes:
        start_xy: (2,) segment start in the world frame [m].
        end_xy: (2,) segment end [m].
        thickness_m: full thickness across the segment [m].
        height_m: height of the wall top above the floor [m].
        extend_ends: when True (the default) the box reaches half the thickness past both ends so corners
            close; when False it spans exactly start..end (walls made from imported map rectangles).
    """

    start_xy: tuple[float, float]
    end_xy: tuple[float, float]
    thickness_m: float
    height_m: float
    extend_ends: bool = True

    @property
    def length_m(self) -> float:
        return math.dist(self.start_xy, self.end_xy)


@dataclass(frozen=True)
class Obstacle:
    """An obstacle the route graph does not know about; the robot learns of it only by sensing.

    Attributes:
        shape: ``box`` or ``cylinder``.
        center_xy: (2,) centre of the footprint [m].
        size_xyz: box extent along its own x, y and its height [m]; for a cylinder (2r, 2r, height).
        yaw_rad: rotation of a box about +z.
        base_z_m: height of its bottom above the floor [m].
        id: optional name, so world events can refer to it.
    """

    shape: ShapeName
    center_xy: tuple[float, float]
    size_xyz: tuple[float, float, float]
    yaw_rad: float = 0.0
    base_z_m: float = 0.0
    id: str | None = None

    @property
    def radius_m(self) -> float:
        """Radius of a cylinder (half its x size)."""
        return self.size_xyz[0] / 2.0

    @property
    def top_z_m(self) -> float:
        return self.base_z_m + self.size_xyz[2]


@dataclass(frozen=True)
class Stairs:
    """A flight of solid steps climbing along ``yaw_rad`` from ``start_xy``.

    Step ``i`` (0-based) spans ``[i*run, (i+1)*run]`` along the flight and its tread is at ``(i+1)*rise``.
    A flat landing of ``landing_m`` follows at ``steps*rise``; with ``down`` a mirrored descending flight
    follows the landing.
    """

    start_xy: tuple[float, float]
    yaw_rad: float
    width_m: float
    steps: int
    rise_m: float
    run_m: float
    landing_m: float = 1.0
    down: bool = False

    @property
    def length_m(self) -> float:
        return self.steps * self.run_m * (2 if self.down else 1) + self.landing_m


@dataclass(frozen=True)
class GraphSpec:
    """The high-level floor-plan graph. ``auto`` means: generate it from the walls."""

    vertices: dict[str, tuple[float, float]] = field(default_factory=dict)
    edges: tuple[tuple[str, str], ...] = ()
    auto: bool = False


@dataclass(frozen=True)
class Pose2D:
    """A planar pose: position [m] and yaw [rad]."""

    position_xy: tuple[float, float]
    yaw_rad: float = 0.0


@dataclass(frozen=True)
class MapFrame:
    """Pose of the world frame in an imported map's own frame (e.g. a ROS map's ``origin``).

    ``map_xy = origin_xy + R(yaw_rad) @ world_xy``; the world frame is the map's grid, axis-aligned, with
    its floor at ``(0, 0)..size`` (see :mod:`bipedsim.maps.occupancy`).
    """

    origin_xy: tuple[float, float]
    yaw_rad: float = 0.0

    def to_map(self, xy: Any) -> Any:
        """World points (n, 2) float -> map frame (n, 2) float64 (numpy arrays)."""
        import numpy as np

        c, s = math.cos(self.yaw_rad), math.sin(self.yaw_rad)
        q = np.asarray(xy, dtype=np.float64)
        return np.stack([self.origin_xy[0] + c * q[..., 0] - s * q[..., 1],
                         self.origin_xy[1] + s * q[..., 0] + c * q[..., 1]], axis=-1)

    def to_world(self, xy: Any) -> Any:
        """Map-frame points (n, 2) float -> world frame (n, 2) float64 (numpy arrays)."""
        import numpy as np

        c, s = math.cos(self.yaw_rad), math.sin(self.yaw_rad)
        q = np.asarray(xy, dtype=np.float64)
        dx, dy = q[..., 0] - self.origin_xy[0], q[..., 1] - self.origin_xy[1]
        return np.stack([c * dx + s * dy, -s * dx + c * dy], axis=-1)


@dataclass(frozen=True)
class FloorplanSpec:
    """A world's ``floorplan`` key: walls imported from a map file.

    Attributes:
        kind: ``ros_map`` (map_server YAML) or ``movingai`` (``.map``).
        path: the map file, resolved against the world file.
        unknown: ``wall`` or ``free``: how cells of unknown occupancy are read (ROS maps).
        cell_size_m: MovingAI: metres per cell (default 1). ROS: coarsen to this cell size, an integer
            multiple of the map resolution (None: the map's own resolution).
    """

    kind: Literal["ros_map", "movingai"]
    path: Path
    unknown: Literal["wall", "free"] = "wall"
    cell_size_m: float | None = None


@dataclass(frozen=True)
class World:
    """A validated world. ``source`` is the file it was loaded from (None when built in code).

    ``map_frame`` is set for worlds imported from a map that has a pose of its own; ``floorplan`` when the
    walls came from a ``floorplan`` key.
    """

    name: str
    size_xy: tuple[float, float]
    wall_height_m: float
    wall_thickness_m: float
    walls: tuple[Wall, ...]
    obstacles: tuple[Obstacle, ...]
    stairs: tuple[Stairs, ...]
    graph: GraphSpec
    start: Pose2D
    goal: Pose2D
    description: str = ""
    source: Path | None = None
    map_frame: MapFrame | None = None
    floorplan: FloorplanSpec | None = None
    events: tuple[WorldEvent, ...] = ()

    @property
    def max_height_m(self) -> float:
        """The tallest thing in the world [m] (for placing vertical rays above everything)."""
        h = [self.wall_height_m] + [w.height_m for w in self.walls] + [o.top_z_m for o in self.obstacles]
        h += [s.steps * s.rise_m for s in self.stairs]
        h += [e.obstacle.top_z_m for e in self.events if e.kind == "add"]  # type: ignore[union-attr]
        return max(h)


def load_world(path: str | Path) -> World:
    """Load and validate a world file; a bundled world may be named without a path (``"office"``).

    Raises:
        WorldSpecError: the file is missing or any value is invalid (the message names file, key and line).
    """
    from bipedsim.resources import resolve_world

    return parse_world(SpecReader.from_file(resolve_world(path), WorldSpecError))


def parse_world(r: SpecReader) -> World:
    """Validate a parsed world document."""
    d = r.mapping(r.data, "", TOP_KEYS)
    version = d.get("version", 1)
    if version != 1:
        r.fail("version", f"unsupported world format version {version!r} (this bipedsim reads version 1)")
    name = r.string(r.require(d, "name"), "name")
    wall_h = r.number(d.get("wall_height", 2.5), "wall_height", positive=True)
    wall_t = r.number(d.get("wall_thickness", 0.2), "wall_thickness", positive=True)
    floorplan = _floorplan(r, d["floorplan"]) if "floorplan" in d else None
    plan_walls: tuple[Wall, ...] = ()
    map_frame = _map_frame(r, d["map_frame"]) if "map_frame" in d else None
    if floorplan is not None:
        from bipedsim.maps.floorplan import load_floorplan_grid

        if map_frame is not None:
            r.fail("map_frame", "taken from the floorplan map; remove one of floorplan and map_frame")
        try:
            grid = load_floorplan_grid(floorplan)
        except OptionsError as exc:
            r.fail("floorplan.cell_size", str(exc))
        plan_walls = grid.walls(wall_h)
        map_frame = grid.frame if floorplan.kind == "ros_map" else None
        if "size" in d:
            size = r.vector(d["size"], "size", 2, positive=True)
            if size[0] < grid.size_xy[0] - 1e-9 or size[1] < grid.size_xy[1] - 1e-9:
                r.fail("size", f"smaller than the floorplan map ({grid.size_xy[0]:g}, {grid.size_xy[1]:g})")
        else:
            size = grid.size_xy
    else:
        size = r.vector(r.require(d, "size"), "size", 2, positive=True)

    walls = plan_walls + tuple(_wall(r, w, join("walls", i), wall_t, wall_h)
                               for i, w in enumerate(r.sequence(d.get("walls", []) or [], "walls")))
    obstacles = tuple(_obstacle(r, o, join("obstacles", i))
                      for i, o in enumerate(r.sequence(d.get("obstacles", []) or [], "obstacles")))
    ids = [o.id for o in obstacles if o.id is not None]
    for i, o in enumerate(obstacles):
        if o.id is not None and ids.count(o.id) > 1:
            r.fail(join(join("obstacles", i), "id"), f"duplicate obstacle id {o.id!r}")
    stairs = tuple(_stairs(r, s, join("stairs", i))
                   for i, s in enumerate(r.sequence(d.get("stairs", []) or [], "stairs")))
    graph = _graph(r, d.get("graph", "auto"), size)
    start = _pose(r, r.require(d, "start"), "start", size)
    goal = _pose(r, r.require(d, "goal"), "goal", size)
    from bipedsim.world.events import parse_events

    events = parse_events(r, d.get("events", []), obstacles, size)
    return World(
        name=name, size_xy=(size[0], size[1]), wall_height_m=wall_h, wall_thickness_m=wall_t, walls=walls,
        obstacles=obstacles, stairs=stairs, graph=graph, start=start, goal=goal,
        description=str(d.get("description", "")), source=r.path, map_frame=map_frame, floorplan=floorplan,
        events=events,
    )


def _floorplan(r: SpecReader, f: Any) -> FloorplanSpec:
    m = r.mapping(f, "floorplan", ("ros_map", "movingai", "unknown", "cell_size"))
    kinds = [k for k in ("ros_map", "movingai") if k in m]
    if len(kinds) != 1:
        r.fail("floorplan", "needs exactly one of ros_map: PATH or movingai: PATH")
    kind = kinds[0]
    key = join("floorplan", kind)
    path = r.resolve_path(m[kind], key)
    if not path.is_file():
        r.fail(key, f"map file not found: {path}")
    unknown = r.string(m.get("unknown", "wall"), "floorplan.unknown", ("wall", "free"))
    if "unknown" in m and kind != "ros_map":
        r.fail("floorplan.unknown", "only a ros_map has unknown cells")
    cell = r.number(m["cell_size"], "floorplan.cell_size", positive=True) if "cell_size" in m else None
    return FloorplanSpec(kind, path, "free" if unknown == "free" else "wall", cell)  # type: ignore[arg-type]


def _map_frame(r: SpecReader, f: Any) -> MapFrame:
    m = r.mapping(f, "map_frame", ("origin", "yaw"))
    origin = r.vector(r.require(m, "origin", "map_frame"), "map_frame.origin", 2)
    return MapFrame(_xy(origin), r.number(m.get("yaw", 0.0), "map_frame.yaw"))


def _xy(v: tuple[float, ...]) -> tuple[float, float]:
    return (v[0], v[1])


def _wall(r: SpecReader, w: Any, key: str, thickness: float, height: float) -> Wall:
    extend = True
    if isinstance(w, list):
        if len(w) != 2:
            r.fail(key, f"short form is [from, to], got {len(w)} items")
        a, b = r.vector(w[0], join(key, 0), 2), r.vector(w[1], join(key, 1), 2)
    else:
        m = r.mapping(w, key, ("from", "to", "thickness", "height", "extend_ends"))
        a = r.vector(r.require(m, "from", key), join(key, "from"), 2)
        b = r.vector(r.require(m, "to", key), join(key, "to"), 2)
        thickness = r.number(m.get("thickness", thickness), join(key, "thickness"), positive=True)
        height = r.number(m.get("height", height), join(key, "height"), positive=True)
        extend = r.boolean(m.get("extend_ends", True), join(key, "extend_ends"))
    if math.dist(a, b) <= 0:
        r.fail(key, "wall has zero length (from == to)")
    return Wall(_xy(a), _xy(b), thickness, height, extend)


def _obstacle(r: SpecReader, o: Any, key: str) -> Obstacle:
    m = r.mapping(o, key, ("shape", "center", "size", "radius", "height", "yaw", "base", "id"))
    shape = r.string(r.require(m, "shape", key), join(key, "shape"), ("box", "cylinder"))
    center = r.vector(r.require(m, "center", key), join(key, "center"), 2)
    base = r.number(m.get("base", 0.0), join(key, "base"), nonneg=True)
    yaw = r.number(m.get("yaw", 0.0), join(key, "yaw"))
    oid = r.string(m["id"], join(key, "id")) if "id" in m else None
    if shape == "box":
        for bad in ("radius", "height"):
            if bad in m:
                r.fail(join(key, bad), "a box takes size: [x, y, height], not radius/height")
        size = r.vector(r.require(m, "size", key), join(key, "size"), 3, positive=True)
        return Obstacle("box", _xy(center), (size[0], size[1], size[2]), yaw, base, oid)
    if "size" in m:
        r.fail(join(key, "size"), "a cylinder takes radius and height, not size")
    radius = r.number(r.require(m, "radius", key), join(key, "radius"), positive=True)
    height = r.number(r.require(m, "height", key), join(key, "height"), positive=True)
    return Obstacle("cylinder", _xy(center), (2 * radius, 2 * radius, height), 0.0, base, oid)


def _stairs(r: SpecReader, s: Any, key: str) -> Stairs:
    m = r.mapping(s, key, ("start", "yaw", "width", "steps", "rise", "run", "landing", "down"))
    return Stairs(
        start_xy=_xy(r.vector(r.require(m, "start", key), join(key, "start"), 2)),
        yaw_rad=r.number(m.get("yaw", 0.0), join(key, "yaw")),
        width_m=r.number(r.require(m, "width", key), join(key, "width"), positive=True),
        steps=r.integer(r.require(m, "steps", key), join(key, "steps"), minimum=1),
        rise_m=r.number(r.require(m, "rise", key), join(key, "rise"), positive=True),
        run_m=r.number(r.require(m, "run", key), join(key, "run"), positive=True),
        landing_m=r.number(m.get("landing", 1.0), join(key, "landing"), nonneg=True),
        down=r.boolean(m.get("down", False), join(key, "down")),
    )


def _graph(r: SpecReader, g: Any, size: tuple[float, ...]) -> GraphSpec:
    if g == "auto":
        return GraphSpec(auto=True)
    m = r.mapping(g, "graph", ("vertices", "edges"))
    vm = r.mapping(r.require(m, "vertices", "graph"), "graph.vertices")
    if not vm:
        r.fail("graph.vertices", "needs at least one vertex")
    vertices: dict[str, tuple[float, float]] = {}
    for name, pos in vm.items():
        k = join("graph.vertices", str(name))
        xy = _xy(r.vector(pos, k, 2))
        _inside(r, xy, k, size)
        vertices[str(name)] = xy
    edges: list[tuple[str, str]] = []
    for i, e in enumerate(r.sequence(m.get("edges", []) or [], "graph.edges")):
        k = join("graph.edges", i)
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


def _inside(r: SpecReader, xy: tuple[float, float], key: str, size: tuple[float, ...]) -> None:
    if not (0.0 <= xy[0] <= size[0] and 0.0 <= xy[1] <= size[1]):
        r.fail(key, f"({xy[0]:g}, {xy[1]:g}) is outside the building (0, 0)..({size[0]:g}, {size[1]:g})")


def _pose(r: SpecReader, p: Any, key: str, size: tuple[float, ...]) -> Pose2D:
    m = r.mapping(p, key, ("position", "yaw"))
    xy = _xy(r.vector(r.require(m, "position", key), join(key, "position"), 2))
    _inside(r, xy, join(key, "position"), size)
    return Pose2D(xy, r.number(m.get("yaw", 0.0), join(key, "yaw")))
