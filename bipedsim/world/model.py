"""The world model: frozen dataclasses for a building, its obstacles, stairs, route graph, poses and events.

Units are metres and radians; yaw is about +z from +x. The floor spans ``(0, 0)..size`` at height 0. This
module holds data only: :mod:`bipedsim.world.parse` reads the YAML world format into it, and everything else
(map readers, planners, the PyBullet scene) builds on it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Literal

ShapeName = Literal["box", "cylinder"]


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
        base_z_m: height of its bottom above the floor [m]; negative in a pit (a stepping stone standing on the
            pit's bottom).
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


def footprint_contains(obstacle: Obstacle, x_m: float, y_m: float, margin_m: float = 0.0) -> bool:
    """Whether the point lies on the obstacle's footprint grown by ``margin_m`` [m]."""
    dx, dy = x_m - obstacle.center_xy[0], y_m - obstacle.center_xy[1]
    if obstacle.shape == "cylinder":
        return math.hypot(dx, dy) <= obstacle.radius_m + margin_m
    c, s = math.cos(obstacle.yaw_rad), math.sin(obstacle.yaw_rad)
    u, v = c * dx + s * dy, -s * dx + c * dy
    return abs(u) <= obstacle.size_xyz[0] / 2 + margin_m and abs(v) <= obstacle.size_xyz[1] / 2 + margin_m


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
class Ramp:
    """A planar slope: the surface rises linearly from ``base_z_m`` at ``start_xy`` to ``base_z_m + rise_m`` at
    ``end_xy``, ``width_m`` wide across the line; a solid wedge down to the floor.

    Attributes:
        start_xy, end_xy: (2,) ends of the ramp's centre line [m].
        width_m: full width across the centre line [m].
        rise_m: height gained from start to end [m] (negative: the ramp descends).
        base_z_m: surface height at ``start_xy`` [m].
        id: optional name.
    """

    start_xy: tuple[float, float]
    end_xy: tuple[float, float]
    width_m: float
    rise_m: float
    base_z_m: float = 0.0
    id: str | None = None

    @property
    def length_m(self) -> float:
        return math.dist(self.start_xy, self.end_xy)

    @property
    def slope_rad(self) -> float:
        """Inclination of the surface [rad] (positive)."""
        return math.atan2(abs(self.rise_m), self.length_m)

    @property
    def top_z_m(self) -> float:
        return max(self.base_z_m, self.base_z_m + self.rise_m)


@dataclass(frozen=True)
class Pit:
    """A hole in the floor: over a rectangle the surface drops by ``depth_m`` (a trench, a hole).

    Attributes:
        center_xy: (2,) centre of the rectangle [m].
        size_xy: extent along its own x and y [m].
        yaw_rad: rotation about +z.
        depth_m: depth of its bottom below the floor [m].
        id: optional name.
    """

    center_xy: tuple[float, float]
    size_xy: tuple[float, float]
    depth_m: float
    yaw_rad: float = 0.0
    id: str | None = None

    def corners_xy(self) -> list[tuple[float, float]]:
        """The rectangle's four corners, counter-clockwise [m]."""
        c, s = math.cos(self.yaw_rad), math.sin(self.yaw_rad)
        hx, hy = self.size_xy[0] / 2, self.size_xy[1] / 2
        return [(self.center_xy[0] + c * u - s * v, self.center_xy[1] + s * u + c * v)
                for u, v in ((-hx, -hy), (hx, -hy), (hx, hy), (-hx, hy))]


@dataclass(frozen=True)
class RubbleSpec:
    """Procedural rubble: random bumps of about ``bump_size_m`` across, up to ``max_height_m`` high, from ``seed``."""

    seed: int
    max_height_m: float
    bump_size_m: float


@dataclass(frozen=True)
class Heightfield:
    """Uneven ground over a rectangle, added to the floor.

    Attributes:
        center_xy: (2,) centre of the rectangle [m].
        size_xy: extent along its own x and y [m].
        yaw_rad: rotation about +z.
        heights_m: (ny, nx) float64 heights above the floor [m], >= 0, row ``j`` at local
            ``y = -size_y/2 + j * size_y/(ny-1)``, column ``i`` at local ``x = -size_x/2 + i * size_x/(nx-1)``.
        source: the grid file (None for procedural rubble).
        rubble: the procedural recipe (None for a grid file).
        id: optional name.
    """

    center_xy: tuple[float, float]
    size_xy: tuple[float, float]
    heights_m: Any = field(compare=False, repr=False)
    yaw_rad: float = 0.0
    source: Path | None = None
    rubble: RubbleSpec | None = None
    id: str | None = None

    @property
    def top_z_m(self) -> float:
        return float(self.heights_m.max())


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


# -- world events: obstacles that appear, vanish or move, and goals that jump, at given simulated times ----------
# A world's ``events`` list (:mod:`bipedsim.world.event_parse`); applied to a PyBullet scene by
# :class:`bipedsim.world.event_player.EventPlayer`.


@dataclass(frozen=True)
class AddObstacle:
    """An obstacle appears at ``at_s`` [s]; its ``id`` lets later events remove or move it."""

    at_s: float
    obstacle: Obstacle
    kind: str = "add"

    def as_dict(self) -> dict[str, Any]:
        o = self.obstacle
        return {"id": o.id, "shape": o.shape, "center_xy": list(o.center_xy), "size_xyz": list(o.size_xyz),
                "yaw_rad": o.yaw_rad}


@dataclass(frozen=True)
class RemoveObstacle:
    """The obstacle ``id`` vanishes at ``at_s`` [s]."""

    at_s: float
    id: str
    kind: str = "remove"

    def as_dict(self) -> dict[str, Any]:
        return {"id": self.id}


@dataclass(frozen=True)
class MoveObstacle:
    """The obstacle ``id`` jumps to centre ``to_xy`` [m] and ``yaw_rad`` at ``at_s`` [s]."""

    at_s: float
    id: str
    to_xy: tuple[float, float]
    yaw_rad: float = 0.0
    kind: str = "move"

    def as_dict(self) -> dict[str, Any]:
        return {"id": self.id, "to_xy": list(self.to_xy), "yaw_rad": self.yaw_rad}


@dataclass(frozen=True)
class GoalChange:
    """The goal becomes ``goal`` at ``at_s`` [s]."""

    at_s: float
    goal: Pose2D
    kind: str = "goal"

    def as_dict(self) -> dict[str, Any]:
        return {"goal_xy": list(self.goal.position_xy)}


WorldEvent = AddObstacle | RemoveObstacle | MoveObstacle | GoalChange


@dataclass(frozen=True)
class AppliedEvent:
    """An event and the simulated time it was applied at (the first cycle at or after its time) [s]."""

    event: WorldEvent
    applied_at_s: float

    def to_json(self) -> dict[str, Any]:
        """``{at_s, applied_at_s, kind, ...}`` for the run report."""
        return {"at_s": self.event.at_s, "applied_at_s": round(self.applied_at_s, 3), "kind": self.event.kind,
                **self.event.as_dict()}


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
    ramps: tuple[Ramp, ...] = ()
    pits: tuple[Pit, ...] = ()
    heightfields: tuple[Heightfield, ...] = ()

    @property
    def max_pit_depth_m(self) -> float:
        """Depth of the deepest pit [m] (0 without pits)."""
        return max((p.depth_m for p in self.pits), default=0.0)

    @property
    def max_height_m(self) -> float:
        """The tallest thing in the world [m] (for placing vertical rays above everything)."""
        h = [self.wall_height_m] + [w.height_m for w in self.walls] + [o.top_z_m for o in self.obstacles]
        h += [s.steps * s.rise_m for s in self.stairs]
        h += [e.obstacle.top_z_m for e in self.events if isinstance(e, AddObstacle)]
        h += [r.top_z_m for r in self.ramps] + [f.top_z_m for f in self.heightfields]
        return max(h)
