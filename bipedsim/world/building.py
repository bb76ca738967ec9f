"""Building geometry as trimesh meshes, in the world frame (or an obstacle's own frame).

Walls are boxes along their segment, extended by half their thickness at both ends so that corners close
(a door gap therefore narrows by one wall thickness), unless a wall has ``extend_ends=False``. Stairs are
solid blocks, one per step.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import trimesh

from bipedsim.world.model import Obstacle, Stairs, Wall, World

FLOOR_THICKNESS_M = 0.1

#: RGBA colours of each part of the building, chosen to read well in renders and figures.
COLORS: dict[str, tuple[float, float, float, float]] = {
    "floor": (0.82, 0.82, 0.80, 1.0),
    "walls": (0.93, 0.86, 0.70, 1.0),
    "obstacles": (0.90, 0.40, 0.20, 1.0),
    "stairs": (0.35, 0.55, 0.85, 1.0),
}


def _box(extents: tuple[float, float, float], center: tuple[float, float, float], yaw_rad: float = 0.0
         ) -> trimesh.Trimesh:
    transform = trimesh.transformations.rotation_matrix(yaw_rad, (0, 0, 1))
    transform[:3, 3] = center
    return trimesh.creation.box(extents=extents, transform=transform)


def floor_mesh(world: World) -> trimesh.Trimesh:
    """The floor slab: top face at z = 0 spanning ``(0, 0)..size``."""
    sx, sy = world.size_xy
    return _box((sx, sy, FLOOR_THICKNESS_M), (sx / 2, sy / 2, -FLOOR_THICKNESS_M / 2))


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
    """The static parts of a world as meshes in the world frame, plus each obstacle in its own frame."""

    floor: trimesh.Trimesh
    walls: trimesh.Trimesh | None
    stairs: trimesh.Trimesh | None
    obstacles: tuple[trimesh.Trimesh, ...]


def build_meshes(world: World) -> BuildingMeshes:
    walls = walls_mesh(world.walls) if world.walls else None
    stairs = _concatenate([stairs_mesh(s) for s in world.stairs]) if world.stairs else None
    return BuildingMeshes(
        floor=floor_mesh(world),
        walls=walls,
        stairs=stairs,
        obstacles=tuple(obstacle_mesh_local(o) for o in world.obstacles),
    )
