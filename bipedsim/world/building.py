"""Building geometry as trimesh meshes, in the world frame (or an obstacle's own frame).

Walls are boxes along their segment, extended by half their thickness at both ends so that corners close
(a door gap therefore narrows by one wall thickness), unless a wall has ``extend_ends=False``. Stairs are
solid blocks, one per step. Ramps are solid wedges down to the floor, heightfields a triangulated surface
with skirts down to the floor. Pits carve the floor: with pits, the floor is the floor rectangle minus the pits,
extruded from z = 0 down past the deepest pit (its inner faces are the pits' sides), and each pit has a bottom
slab at its depth.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass

import numpy as np
import trimesh

from bipedsim.world.model import (
    Heightfield,
    MoveObstacle,
    Obstacle,
    Pit,
    Ramp,
    RemoveObstacle,
    Stairs,
    Wall,
    World,
)

FLOOR_THICKNESS_M = 0.1

#: RGBA colours of each part of the building, chosen to read well in renders and figures.
COLORS: dict[str, tuple[float, float, float, float]] = {
    "floor": (0.82, 0.82, 0.80, 1.0),
    "walls": (0.93, 0.86, 0.70, 1.0),
    "obstacles": (0.90, 0.40, 0.20, 1.0),
    "stairs": (0.35, 0.55, 0.85, 1.0),
    "ramps": (0.45, 0.70, 0.55, 1.0),
    "terrain": (0.60, 0.52, 0.42, 1.0),
    "pits": (0.30, 0.28, 0.26, 1.0),
}


def _box(extents: tuple[float, float, float], center: tuple[float, float, float], yaw_rad: float = 0.0
         ) -> trimesh.Trimesh:
    transform = trimesh.transformations.rotation_matrix(yaw_rad, (0, 0, 1))
    transform[:3, 3] = center
    return trimesh.creation.box(extents=extents, transform=transform)


def floor_mesh(world: World) -> trimesh.Trimesh:
    """The floor slab: top face at z = 0 spanning ``(0, 0)..size``, with the pits cut out of it (then it reaches
    :data:`FLOOR_THICKNESS_M` below the deepest pit)."""
    sx, sy = world.size_xy
    if not world.pits:
        return _box((sx, sy, FLOOR_THICKNESS_M), (sx / 2, sy / 2, -FLOOR_THICKNESS_M / 2))
    from shapely.geometry import Polygon, box
    from shapely.ops import unary_union

    holes = unary_union([Polygon(p.corners_xy()) for p in world.pits])
    floor = box(0.0, 0.0, sx, sy).difference(holes)
    thickness = world.max_pit_depth_m + FLOOR_THICKNESS_M
    polygons = list(getattr(floor, "geoms", [floor]))
    parts = [trimesh.creation.extrude_polygon(poly, thickness) for poly in polygons if poly.area > 0]
    out = _concatenate(parts)
    out.apply_translation((0.0, 0.0, -thickness))
    return out


def pit_bottom_mesh(pit: Pit, world: World) -> trimesh.Trimesh | None:
    """The bottom of a pit: a slab of :data:`FLOOR_THICKNESS_M` whose top is at ``-depth`` (None when the pit
    lies outside the floor)."""
    from shapely.geometry import Polygon, box

    shape = Polygon(pit.corners_xy()).intersection(box(0.0, 0.0, *world.size_xy))
    polygons = [g for g in getattr(shape, "geoms", [shape]) if isinstance(g, Polygon) and g.area > 0]
    if not polygons:
        return None
    out = _concatenate([trimesh.creation.extrude_polygon(g, FLOOR_THICKNESS_M) for g in polygons])
    out.apply_translation((0.0, 0.0, -pit.depth_m - FLOOR_THICKNESS_M))
    return out


def ramp_mesh(ramp: Ramp) -> trimesh.Trimesh:
    """A ramp as a solid wedge: its top plane from ``base`` at ``from`` to ``base + rise`` at ``to``, sides
    down to the floor."""
    (ax, ay), (bx, by) = ramp.start_xy, ramp.end_xy
    ux, uy = (bx - ax) / ramp.length_m, (by - ay) / ramp.length_m
    nx, ny = -uy * ramp.width_m / 2, ux * ramp.width_m / 2
    z0, z1 = ramp.base_z_m, ramp.base_z_m + ramp.rise_m
    pts = []
    for (px, py), z in (((ax, ay), z0), ((bx, by), z1)):
        for sgn in (-1.0, 1.0):
            x, y = px + sgn * nx, py + sgn * ny
            pts += [(x, y, z), (x, y, 0.0)]
    out = trimesh.convex.convex_hull(np.array(pts, dtype=np.float64))
    assert isinstance(out, trimesh.Trimesh)
    return out


def heightfield_points(field: Heightfield) -> np.ndarray:
    """World positions of a heightfield's grid points: (ny, nx, 2) float64 [m]."""
    ny, nx = field.heights_m.shape
    u = np.linspace(-field.size_xy[0] / 2, field.size_xy[0] / 2, nx)
    v = np.linspace(-field.size_xy[1] / 2, field.size_xy[1] / 2, ny)
    gu, gv = np.meshgrid(u, v)
    c, s = math.cos(field.yaw_rad), math.sin(field.yaw_rad)
    return np.stack([field.center_xy[0] + c * gu - s * gv, field.center_xy[1] + s * gu + c * gv], axis=-1)


def heightfield_mesh(field: Heightfield) -> trimesh.Trimesh:
    """A heightfield as its triangulated top surface (two triangles per grid square) and skirts down to the
    floor along its border."""
    h = np.asarray(field.heights_m, dtype=np.float64)
    ny, nx = h.shape
    xy = heightfield_points(field)
    top = np.concatenate([xy.reshape(-1, 2), h.reshape(-1, 1)], axis=1)
    idx = np.arange(ny * nx).reshape(ny, nx)
    a, b, c, d = idx[:-1, :-1].ravel(), idx[:-1, 1:].ravel(), idx[1:, 1:].ravel(), idx[1:, :-1].ravel()
    faces = [np.stack([a, b, c], 1), np.stack([a, c, d], 1)]
    ring = np.concatenate([idx[0, :], idx[1:, -1], idx[-1, -2::-1], idx[-2:0:-1, 0]])  # counter-clockwise
    base = top[ring].copy()
    base[:, 2] = 0.0
    lower = len(top) + np.arange(len(ring))
    nxt = np.roll(np.arange(len(ring)), -1)
    faces += [np.stack([ring, lower, lower[nxt]], 1), np.stack([ring, lower[nxt], ring[nxt]], 1)]
    return trimesh.Trimesh(np.concatenate([top, base]), np.concatenate(faces), process=False)


def wall_mesh(wall: Wall) -> trimesh.Trimesh:
    (ax, ay), (bx, by) = wall.start_xy, wall.end_xy
    yaw = math.atan2(by - ay, bx - ax)
    length = wall.length_m + (wall.thickness_m if wall.extend_ends else 0.0)
    center = ((ax + bx) / 2, (ay + by) / 2, wall.height_m / 2)
    return _box((length, wall.thickness_m, wall.height_m), center, yaw)


def walls_mesh(walls: Sequence[Wall]) -> trimesh.Trimesh:
    """All walls as one mesh, the same boxes as :func:`wall_mesh` built in one vectorised pass.

    Imported floor plans have thousands of walls; one trimesh box each takes about 0.3 ms.
    """
    unit = trimesh.creation.box(extents=(1.0, 1.0, 1.0))
    a = np.array([w.start_xy for w in walls], dtype=np.float64).reshape(-1, 2)
    b = np.array([w.end_xy for w in walls], dtype=np.float64).reshape(-1, 2)
    thickness = np.array([w.thickness_m for w in walls], dtype=np.float64)
    height = np.array([w.height_m for w in walls], dtype=np.float64)
    extend = np.array([w.extend_ends for w in walls], dtype=bool)
    d = b - a
    yaw = np.arctan2(d[:, 1], d[:, 0])
    length = np.hypot(d[:, 0], d[:, 1]) + np.where(extend, thickness, 0.0)
    local = np.asarray(unit.vertices)[None, :, :] * np.stack([length, thickness, height], axis=1)[:, None, :]
    c, s = np.cos(yaw)[:, None], np.sin(yaw)[:, None]
    center = (a + b) / 2
    vertices = np.stack([c * local[:, :, 0] - s * local[:, :, 1] + center[:, :1],
                         s * local[:, :, 0] + c * local[:, :, 1] + center[:, 1:],
                         local[:, :, 2] + height[:, None] / 2], axis=2)
    faces = np.asarray(unit.faces)[None, :, :] + 8 * np.arange(len(a))[:, None, None]
    return trimesh.Trimesh(vertices.reshape(-1, 3), faces.reshape(-1, 3), process=False)


def obstacle_mesh_local(obstacle: Obstacle) -> trimesh.Trimesh:
    """An obstacle in its own frame: footprint centred on the origin, bottom face at z = 0."""
    sx, sy, sz = obstacle.size_xyz
    if obstacle.shape == "box":
        return _box((sx, sy, sz), (0.0, 0.0, sz / 2))
    cyl = trimesh.creation.cylinder(radius=obstacle.radius_m, height=sz, sections=32)
    cyl.apply_translation((0.0, 0.0, sz / 2))
    return cyl


def obstacles_mesh(obstacles: Sequence[Obstacle]) -> trimesh.Trimesh:
    """Obstacles as one mesh in the world frame: the shapes of :func:`obstacle_mesh_local` placed at their poses,
    built in one vectorised pass per shape (a trimesh primitive each takes about 1 ms; worlds may hold 100k)."""
    parts = []
    for shape, template in (("box", trimesh.creation.box(extents=(1.0, 1.0, 1.0))),
                            ("cylinder", trimesh.creation.cylinder(radius=1.0, height=1.0, sections=32))):
        group = [o for o in obstacles if o.shape == shape]
        if not group:
            continue
        size = np.array([o.size_xyz for o in group], dtype=np.float64).reshape(-1, 3)
        if shape == "cylinder":
            size[:, 0] = size[:, 1] = [o.radius_m for o in group]
        center = np.array([o.center_xy for o in group], dtype=np.float64).reshape(-1, 2)
        base = np.array([o.base_z_m for o in group], dtype=np.float64)
        yaw = np.array([o.yaw_rad for o in group], dtype=np.float64)
        unit = np.asarray(template.vertices)
        local = unit[None, :, :] * size[:, None, :]
        c, s = np.cos(yaw)[:, None], np.sin(yaw)[:, None]
        vertices = np.stack([c * local[:, :, 0] - s * local[:, :, 1] + center[:, :1],
                             s * local[:, :, 0] + c * local[:, :, 1] + center[:, 1:],
                             local[:, :, 2] + size[:, 2:] / 2 + base[:, None]], axis=2)
        faces = np.asarray(template.faces)[None, :, :] + len(unit) * np.arange(len(group))[:, None, None]
        parts.append(trimesh.Trimesh(vertices.reshape(-1, 3), faces.reshape(-1, 3), process=False))
    return _concatenate(parts) if len(parts) > 1 else parts[0]


def obstacle_pose(obstacle: Obstacle) -> tuple[tuple[float, float, float], float]:
    """Base position (x, y, z of the bottom face) and yaw of an obstacle in the world frame."""
    return (obstacle.center_xy[0], obstacle.center_xy[1], obstacle.base_z_m), obstacle.yaw_rad


def stairs_mesh(stairs: Stairs) -> trimesh.Trimesh:
    """All steps (and the landing) of one flight as solid blocks standing on the floor."""
    c, s = math.cos(stairs.yaw_rad), math.sin(stairs.yaw_rad)
    x0, y0 = stairs.start_xy
    parts: list[trimesh.Trimesh] = []

    def block(u0: float, u1: float, top: float) -> None:
        u = (u0 + u1) / 2
        parts.append(_box((u1 - u0, stairs.width_m, top), (x0 + c * u, y0 + s * u, top / 2), stairs.yaw_rad))

    for i in range(stairs.steps):
        block(i * stairs.run_m, (i + 1) * stairs.run_m, (i + 1) * stairs.rise_m)
    top_u = stairs.steps * stairs.run_m
    if stairs.landing_m > 0:
        block(top_u, top_u + stairs.landing_m, stairs.steps * stairs.rise_m)
    if stairs.down:
        u = top_u + stairs.landing_m
        for i in range(stairs.steps):
            block(u + i * stairs.run_m, u + (i + 1) * stairs.run_m, (stairs.steps - i) * stairs.rise_m)
    return _concatenate(parts)


def _concatenate(meshes: list[trimesh.Trimesh]) -> trimesh.Trimesh:
    out = trimesh.util.concatenate(meshes)
    assert isinstance(out, trimesh.Trimesh)
    return out


def stairs_height_at(stairs: Stairs, xy: np.ndarray) -> np.ndarray:
    """Analytic tread height of a flight at points ``xy`` (n, 2) float; NaN where off the flight."""
    c, s = math.cos(stairs.yaw_rad), math.sin(stairs.yaw_rad)
    d = np.asarray(xy, dtype=float) - np.asarray(stairs.start_xy)
    u = d[:, 0] * c + d[:, 1] * s
    v = -d[:, 0] * s + d[:, 1] * c
    out = np.full(len(d), np.nan)
    inside = (u >= 0) & (u <= stairs.length_m) & (np.abs(v) <= stairs.width_m / 2)
    up_len = stairs.steps * stairs.run_m
    k_up = np.floor(u / stairs.run_m) + 1
    h = np.minimum(k_up, stairs.steps) * stairs.rise_m
    if stairs.down:
        u_down = u - up_len - stairs.landing_m
        k_down = stairs.steps - np.floor(u_down / stairs.run_m)
        h = np.where(u_down > 0, np.clip(k_down, 0, stairs.steps) * stairs.rise_m, h)
    out[inside] = h[inside]
    return out


@dataclass(frozen=True)
class BuildingMeshes:
    """The static parts of a world as meshes in the world frame, plus each movable obstacle in its own frame.

    Attributes:
        obstacles: the obstacles that stay where they are, merged into one mesh (None: there are none).
        movable: ``(obstacle, mesh in its own frame)`` of each obstacle that events may move or remove.
    """

    floor: trimesh.Trimesh
    walls: trimesh.Trimesh | None
    stairs: trimesh.Trimesh | None
    obstacles: trimesh.Trimesh | None = None
    movable: tuple[tuple[Obstacle, trimesh.Trimesh], ...] = ()
    ramps: trimesh.Trimesh | None = None
    terrain: trimesh.Trimesh | None = None
    pits: trimesh.Trimesh | None = None

    def parts(self) -> dict[str, trimesh.Trimesh | None]:
        """The static parts by name (the keys of :data:`COLORS`)."""
        return {"floor": self.floor, "walls": self.walls, "stairs": self.stairs, "obstacles": self.obstacles,
                "ramps": self.ramps, "terrain": self.terrain, "pits": self.pits}


def event_obstacle_ids(world: World) -> frozenset[str]:
    """Ids of the obstacles that the world's events move or remove."""
    return frozenset(e.id for e in world.events if isinstance(e, RemoveObstacle | MoveObstacle))


def build_meshes(world: World, movable_ids: Iterable[str] | None = None) -> BuildingMeshes:
    """The world's meshes; the obstacles named in ``movable_ids`` (default: those the world's events move or
    remove) stay separate, every other obstacle is merged into one static mesh."""
    walls = walls_mesh(world.walls) if world.walls else None
    stairs = _concatenate([stairs_mesh(s) for s in world.stairs]) if world.stairs else None
    ramps = _concatenate([ramp_mesh(r) for r in world.ramps]) if world.ramps else None
    terrain = _concatenate([heightfield_mesh(f) for f in world.heightfields]) if world.heightfields else None
    bottoms = [m for m in (pit_bottom_mesh(p, world) for p in world.pits) if m is not None]
    movable = event_obstacle_ids(world) if movable_ids is None else frozenset(movable_ids)
    fixed = [o for o in world.obstacles if o.id is None or o.id not in movable]
    return BuildingMeshes(
        floor=floor_mesh(world),
        walls=walls,
        stairs=stairs,
        obstacles=obstacles_mesh(fixed) if fixed else None,
        movable=tuple((o, obstacle_mesh_local(o)) for o in world.obstacles if o.id is not None and o.id in movable),
        ramps=ramps,
        terrain=terrain,
        pits=_concatenate(bottoms) if bottoms else None,
    )
