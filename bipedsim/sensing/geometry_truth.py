"""The ground-truth height map of a world rasterised from its geometry: what a vertical ray would hit, no rays cast.

Every part of the building (:mod:`bipedsim.world.building`) is a footprint with a top surface: walls, box
obstacles, stair blocks and ramps are convex polygons (a cylinder is the 32-gon of its mesh) with a flat or
planar top, a heightfield a rotated rectangle with its triangulated grid, the floor the rectangle ``(0, 0)..size``
at height 0, except inside pits, where it is each pit's bottom at ``-depth``. Each cell centre takes the highest
surface over it in the range a vertical ray of :func:`bipedsim.sensing.ground_truth.ground_truth_heightmap`
spans; cells nothing covers stay UNKNOWN at height 0, and heights are clamped to the floor the same way.

A cell centre on a footprint's boundary counts as covered. A ray that grazes an edge may go either way, so the
raycast map can differ there: :func:`boundary_cells` names the cells within a tolerance of any footprint's edge.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass

import numpy as np

from bipedsim.grid import GridFrame
from bipedsim.sensing.footprint_raster import (
    finish_heights,
    mark_near_edges,
    rasterise_heightfield,
    rasterise_polygons,
)
from bipedsim.sensing.heightmap import SURFACE, HeightMap
from bipedsim.world.model import Obstacle, Stairs, World

DEFAULT_CELL_SIZE_M = 0.02
#: Sides of a cylinder obstacle's mesh (:func:`bipedsim.world.building.obstacles_mesh`).
CYLINDER_SECTIONS = 32
#: Margin below the lowest floor that vertical truth rays reach [m].
RAY_BOTTOM_MARGIN_M = 0.05
#: Margin above the tallest part of the world that vertical truth rays start from [m].
RAY_TOP_MARGIN_M = 1.0

#: Cell centres this close to a footprint's edge [m] ...
BOUNDARY_TOLERANCE_M = 1e-6
#: ... or this fraction of the footprint's size, may be hit or missed by a ray (module notes).
GRAZING_TOLERANCE = 1e-4

CellBox = tuple[int, int, int, int]


@dataclass(frozen=True)
class Footprints:
    """Convex polygons with planar tops, in the world frame.

    Attributes:
        vertices: (m, 2) float64 vertices, counter-clockwise per polygon [m].
        starts: (n + 1,) int64; polygon ``k`` has vertices ``starts[k]:starts[k + 1]``.
        planes: (n, 3) float64 ``(a, b, c)`` of each top ``z = a + b x + c y`` [m].
    """

    vertices: np.ndarray
    starts: np.ndarray
    planes: np.ndarray

    @classmethod
    def of(cls, polygons: Sequence[np.ndarray], planes: Sequence[np.ndarray]) -> Footprints:
        """From groups of same-sized polygons: ``polygons[g]`` (n_g, k_g, 2), ``planes[g]`` (n_g, 3)."""
        verts = [p.reshape(-1, 2) for p in polygons if len(p)]
        sizes = np.concatenate([np.full(len(p), p.shape[1], np.int64) for p in polygons if len(p)] or
                               [np.zeros(0, np.int64)])
        starts = np.concatenate([[0], np.cumsum(sizes)]).astype(np.int64)
        return cls(np.ascontiguousarray(np.concatenate(verts) if verts else np.zeros((0, 2)), dtype=np.float64),
                   starts, np.ascontiguousarray(np.concatenate([p for p in planes if len(p)] or [np.zeros((0, 3))]),
                                                dtype=np.float64))

    def __len__(self) -> int:
        return len(self.starts) - 1


def _boxes(center: np.ndarray, half: np.ndarray, yaw: np.ndarray) -> np.ndarray:
    """(n, 4, 2) counter-clockwise corners of rectangles: centres (n, 2), half extents (n, 2), yaw (n,)."""
    local = np.array([(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)])[None, :, :] * half[:, None, :]
    c, s = np.cos(yaw)[:, None], np.sin(yaw)[:, None]
    return np.stack([c * local[:, :, 0] - s * local[:, :, 1] + center[:, :1],
                     s * local[:, :, 0] + c * local[:, :, 1] + center[:, 1:]], axis=2)


def _flat(z: np.ndarray) -> np.ndarray:
    """(n, 3) planes of flat tops at heights ``z`` (n,)."""
    out = np.zeros((len(z), 3))
    out[:, 0] = z
    return out


def unit_cylinder_ring() -> np.ndarray:
    """(k, 2) rim of a unit cylinder's mesh, counter-clockwise from +x: the polygon trimesh revolves."""
    theta = np.linspace(0.0, 2 * np.pi, CYLINDER_SECTIONS + 1)[:-1]
    return np.stack([np.cos(theta), np.sin(theta)], axis=1)


def _wall_boxes(world: World) -> tuple[np.ndarray, np.ndarray]:
    if not world.walls:
        return np.zeros((0, 4, 2)), np.zeros((0, 3))
    a = np.array([w.start_xy for w in world.walls], dtype=np.float64).reshape(-1, 2)
    b = np.array([w.end_xy for w in world.walls], dtype=np.float64).reshape(-1, 2)
    thickness = np.array([w.thickness_m for w in world.walls], dtype=np.float64)
    height = np.array([w.height_m for w in world.walls], dtype=np.float64)
    extend = np.array([w.extend_ends for w in world.walls], dtype=bool)
    d = b - a
    length = np.hypot(d[:, 0], d[:, 1]) + np.where(extend, thickness, 0.0)
    half = np.stack([length, thickness], axis=1) / 2
    return _boxes((a + b) / 2, half, np.arctan2(d[:, 1], d[:, 0])), _flat(height)


def _obstacle_shapes(obstacles: Sequence[Obstacle]) -> tuple[list[np.ndarray], list[np.ndarray]]:
    polygons, planes = [], []
    boxes = [o for o in obstacles if o.shape == "box"]
    if boxes:
        center = np.array([o.center_xy for o in boxes], dtype=np.float64).reshape(-1, 2)
        half = np.array([o.size_xyz[:2] for o in boxes], dtype=np.float64).reshape(-1, 2) / 2
        yaw = np.array([o.yaw_rad for o in boxes], dtype=np.float64)
        polygons.append(_boxes(center, half, yaw))
        planes.append(_flat(np.array([o.top_z_m for o in boxes], dtype=np.float64)))
    cylinders = [o for o in obstacles if o.shape == "cylinder"]
    if cylinders:
        ring = unit_cylinder_ring()
        center = np.array([o.center_xy for o in cylinders], dtype=np.float64).reshape(-1, 2)
        radius = np.array([o.radius_m for o in cylinders], dtype=np.float64)[:, None]
        yaw = np.array([o.yaw_rad for o in cylinders], dtype=np.float64)
        c, s = np.cos(yaw)[:, None], np.sin(yaw)[:, None]
        ux, uy = radius * ring[None, :, 0], radius * ring[None, :, 1]
        polygons.append(np.stack([c * ux - s * uy + center[:, :1], s * ux + c * uy + center[:, 1:]], axis=2))
        planes.append(_flat(np.array([o.top_z_m for o in cylinders], dtype=np.float64)))
    return polygons, planes


def _stair_blocks(flights: Iterable[Stairs]) -> tuple[np.ndarray, np.ndarray]:
    """The blocks of :func:`bipedsim.world.building.stairs_mesh`: (n, 4, 2) corners and (n, 3) planes."""
    centers, halves, yaws, tops = [], [], [], []
    for st in flights:
        c, s = math.cos(st.yaw_rad), math.sin(st.yaw_rad)
        blocks = [(i * st.run_m, (i + 1) * st.run_m, (i + 1) * st.rise_m) for i in range(st.steps)]
        top_u = st.steps * st.run_m
        if st.landing_m > 0:
            blocks.append((top_u, top_u + st.landing_m, st.steps * st.rise_m))
        if st.down:
            u = top_u + st.landing_m
            blocks += [(u + i * st.run_m, u + (i + 1) * st.run_m, (st.steps - i) * st.rise_m) for i in range(st.steps)]
        for u0, u1, top in blocks:
            u = (u0 + u1) / 2
            centers.append((st.start_xy[0] + c * u, st.start_xy[1] + s * u))
            halves.append(((u1 - u0) / 2, st.width_m / 2))
            yaws.append(st.yaw_rad)
            tops.append(top)
    if not centers:
        return np.zeros((0, 4, 2)), np.zeros((0, 3))
    return (_boxes(np.array(centers), np.array(halves), np.array(yaws)), _flat(np.array(tops)))


def _ramps(world: World) -> tuple[np.ndarray, np.ndarray]:
    """Ramps as footprints: the top of :func:`bipedsim.world.building.ramp_mesh`'s hull, which runs from
    ``max(z, 0)`` at one end of the centre line to the same at the other (the wedge's points reach z = 0)."""
    polygons, planes = [], []
    for r in world.ramps:
        (ax, ay), (bx, by) = r.start_xy, r.end_xy
        length = r.length_m
        ux, uy = (bx - ax) / length, (by - ay) / length
        nx, ny = -uy * r.width_m / 2, ux * r.width_m / 2
        polygons.append(((ax - nx, ay - ny), (bx - nx, by - ny), (bx + nx, by + ny), (ax + nx, ay + ny)))
        t0, t1 = max(r.base_z_m, 0.0), max(r.base_z_m + r.rise_m, 0.0)
        k = (t1 - t0) / (length * length)
        planes.append((t0 - k * (ax * (bx - ax) + ay * (by - ay)), k * (bx - ax), k * (by - ay)))
    if not polygons:
        return np.zeros((0, 4, 2)), np.zeros((0, 3))
    return np.array(polygons, dtype=np.float64), np.array(planes, dtype=np.float64)


def solid_footprints(world: World, obstacles: Sequence[Obstacle] | None = None) -> Footprints:
    """Walls, obstacles, stair blocks and ramps of ``world`` as footprints.

    Args:
        world: the world.
        obstacles: the obstacles standing now (None: the world's own, at their poses in the file).
    """
    polygons, planes = _obstacle_shapes(world.obstacles if obstacles is None else obstacles)
    for p, q in (_wall_boxes(world), _stair_blocks(world.stairs), _ramps(world)):
        polygons.append(p)
        planes.append(q)
    return Footprints.of(polygons, planes)


def _floor(world: World) -> Footprints:
    sx, sy = world.size_xy
    return Footprints.of([np.array([[(0.0, 0.0), (sx, 0.0), (sx, sy), (0.0, sy)]])], [np.zeros((1, 3))])


def _pits(world: World) -> Footprints:
    corners = np.array([p.corners_xy() for p in world.pits], dtype=np.float64).reshape(-1, 4, 2)
    return Footprints.of([corners], [_flat(-np.array([p.depth_m for p in world.pits], dtype=np.float64))])


def _heightfield_rects(world: World) -> Footprints:
    rects = []
    for f in world.heightfields:
        rects.append(_boxes(np.array([f.center_xy], dtype=np.float64), np.array([f.size_xy]) / 2,
                            np.array([f.yaw_rad]))[0])
    return Footprints.of([np.array(rects).reshape(-1, 4, 2)], [np.zeros((len(rects), 3))])


def world_frame(world: World, cell_size_m: float) -> GridFrame:
    """The frame of a whole world's height map: cells of ``cell_size_m`` covering ``(0, 0)..size``."""
    return GridFrame.covering(world.size_xy, cell_size_m)


def truth_frame(world: World, cell_size_m: float, box: CellBox | None = None) -> GridFrame:
    """The frame of the cell box ``(ix0, iy0, ix1, iy1)`` of :func:`world_frame`, clipped to it (None: all).

    Raises:
        ValueError: the box does not overlap the world's cells.
    """
    full = world_frame(world, cell_size_m)
    return full if box is None else full.window(_clip(box, full))


def ray_range_m(world: World) -> tuple[float, float]:
    """``(bottom, top)`` heights a vertical truth ray spans [m]: from above the tallest part of the world to
    :data:`RAY_BOTTOM_MARGIN_M` below the lowest floor (the deepest pit's bottom, or 0)."""
    floor_z = -world.max_pit_depth_m if world.pits else 0.0
    return floor_z - RAY_BOTTOM_MARGIN_M, world.max_height_m + RAY_TOP_MARGIN_M


def _placement(world: World, frame: GridFrame) -> tuple[float, float, float, int, int]:
    """``(x0, y0, cell, ix0, iy0)`` of a window of the world's frame: the whole grid's corner and cell size and
    the window's first cell in it (the kernels compute cell centres as the whole grid does)."""
    whole = world_frame(world, frame.cell_size_m)
    c = frame.cell_size_m
    ix0 = round((frame.origin_xy[0] - whole.origin_xy[0]) / c)
    iy0 = round((frame.origin_xy[1] - whole.origin_xy[1]) / c)
    if frame != whole.window((ix0, iy0, ix0 + frame.nx, iy0 + frame.ny)):
        raise ValueError(f"frame {frame} is not a window of the world's {whole}")
    return whole.origin_xy[0], whole.origin_xy[1], c, ix0, iy0


def _raster(fp: Footprints, top: np.ndarray, place: tuple[float, float, float, int, int], z_low: float,
            z_high: float) -> None:
    if len(fp):
        rasterise_polygons(top, *place, fp.vertices, fp.starts, fp.planes, z_low, z_high)


def topmost_surface(world: World, frame: GridFrame, obstacles: Sequence[Obstacle] | None = None) -> np.ndarray:
    """The highest surface of the world over each cell centre of ``frame``.

    Args:
        world: the world.
        frame: the cells: :func:`world_frame` or a window of it (:func:`truth_frame`).
        obstacles: the obstacles standing now (None: the world's own).

    Returns:
        (ny, nx) float32 heights [m] in the range of a truth ray (:func:`ray_range_m`); ``-inf`` where nothing
        lies there (outside the floor).
    """
    z_low, z_high = ray_range_m(world)
    place = _placement(world, frame)
    x0, y0, c, ix0, iy0 = place
    # the floor rectangle, as rasterise_polygons would fill it (centres on its edges count)
    xs = x0 + (ix0 + np.arange(frame.nx) + 0.5) * c
    ys = y0 + (iy0 + np.arange(frame.ny) + 0.5) * c
    floor = np.full(frame.shape, -np.inf, np.float32)
    floor[np.ix_((ys >= 0) & (ys <= world.size_xy[1]), (xs >= 0) & (xs <= world.size_xy[0]))] = 0.0
    if world.pits:
        pit_bottom = np.full(frame.shape, -np.inf, np.float32)
        _raster(_pits(world), pit_bottom, place, z_low, z_high)
        in_pit = np.isfinite(pit_bottom) & np.isfinite(floor)
        floor[in_pit] = pit_bottom[in_pit]
    top = floor
    _raster(solid_footprints(world, obstacles), top, place, z_low, z_high)
    for f in world.heightfields:
        rasterise_heightfield(top, *place, float(f.center_xy[0]), float(f.center_xy[1]),
                              float(f.yaw_rad), float(f.size_xy[0]), float(f.size_xy[1]),
                              np.ascontiguousarray(f.heights_m, dtype=np.float64), z_low, z_high)
    return top


def geometric_heightmap(world: World, cell_size_m: float = DEFAULT_CELL_SIZE_M, box: CellBox | None = None,
                        obstacles: Sequence[Obstacle] | None = None) -> HeightMap:
    """The ground-truth height map of ``world`` from its geometry (module notes).

    Args:
        world: the world.
        cell_size_m: cell size [m].
        box: half-open cell box ``(ix0, iy0, ix1, iy1)`` of :func:`world_frame` to build (clipped to it); None:
            the whole world. The map's frame is that window.
        obstacles: the obstacles standing now (None: the world's own, at their poses in the file).

    Returns:
        The map: SURFACE wherever something lies below (heights never below the floor, except in pits), UNKNOWN
        at height 0 elsewhere; ``version`` 1 and ``changed_box`` the whole map.
    """
    frame = truth_frame(world, cell_size_m, box)
    heights = topmost_surface(world, frame, obstacles)
    state = np.empty(frame.shape, np.uint8)
    # in place (each cell is read before it is written): no second map-sized array
    finish_heights(heights, ray_range_m(world)[0] + RAY_BOTTOM_MARGIN_M, heights, state, int(SURFACE))
    hm = HeightMap(frame, heights, state)
    hm.version = 1
    hm.changed_box = (0, 0, hm.shape[1], hm.shape[0])
    return hm


def _clip(box: CellBox, frame: GridFrame) -> CellBox:
    ix0, iy0, ix1, iy1 = box
    ix0, iy0 = max(0, ix0), max(0, iy0)
    ix1, iy1 = min(frame.nx, ix1), min(frame.ny, iy1)
    if ix1 <= ix0 or iy1 <= iy0:
        raise ValueError(f"cell box {box} does not overlap the world's {frame.nx} x {frame.ny} cells")
    return ix0, iy0, ix1, iy1


def boundary_cells(world: World, frame: GridFrame, tolerance_m: float = BOUNDARY_TOLERANCE_M,
                   relative_tolerance: float = GRAZING_TOLERANCE,
                   obstacles: Sequence[Obstacle] | None = None) -> np.ndarray:
    """Cells whose centre lies near the edge of any footprint (module notes): the floor, the pits, every solid
    and every heightfield's rectangle.

    A cell counts when its centre lies within ``max(tolerance_m, relative_tolerance * d)`` of an edge of a
    footprint whose bounding box has diagonal ``d``; a pit's edges also take the floor's ``d`` (the floor's
    triangles end there).

    Returns:
        (ny, nx) bool over ``frame``.
    """
    mask = np.zeros(frame.shape, bool)
    place = _placement(world, frame)
    floor = _floor(world)
    floor_d = float(_diagonals(floor)[0])
    for fp, least_d in ((floor, 0.0), (_pits(world), floor_d), (solid_footprints(world, obstacles), 0.0),
                        (_heightfield_rects(world), 0.0)):
        if len(fp):
            tol = np.maximum(tolerance_m, relative_tolerance * np.maximum(_diagonals(fp), least_d))
            mark_near_edges(mask, *place, fp.vertices, fp.starts, tol)
    return mask


def _diagonals(fp: Footprints) -> np.ndarray:
    """(n,) diagonal of each footprint's bounding box [m]."""
    k = np.repeat(np.arange(len(fp)), np.diff(fp.starts))
    lo = np.full((len(fp), 2), np.inf)
    hi = np.full((len(fp), 2), -np.inf)
    np.minimum.at(lo, k, fp.vertices)
    np.maximum.at(hi, k, fp.vertices)
    return np.hypot(*(hi - lo).T)
