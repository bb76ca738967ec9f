"""Line of sight on the floor plan: straight segments tested against the world's walls only.

The top tier knows the building, not the clutter in it, so obstacles and stairs are ignored here. A wall is
the rectangle its mesh is built from (:mod:`bipedsim.world.building`): the segment thickened by its thickness
and, unless ``extend_ends`` is False, extended by half its thickness at both ends.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
import shapely
from shapely import LineString, Polygon
from shapely.strtree import STRtree

from bipedsim.world import Wall, World


def wall_polygon(wall: Wall, inflate_m: float = 0.0) -> Polygon:
    """The footprint of a wall as a rectangle, optionally grown by ``inflate_m`` on every side.

    Args:
        wall: the wall.
        inflate_m: extra margin added on all four sides [m].

    Returns:
        The rectangle in world coordinates [m].
    """
    (ax, ay), (bx, by) = wall.start_xy, wall.end_xy
    length = math.hypot(bx - ax, by - ay)
    ux, uy = (bx - ax) / length, (by - ay) / length
    nx, ny = -uy, ux
    ext = (wall.thickness_m / 2.0 if getattr(wall, "extend_ends", True) else 0.0) + inflate_m
    half_t = wall.thickness_m / 2.0 + inflate_m
    p0 = (ax - ux * ext, ay - uy * ext)
    p1 = (bx + ux * ext, by + uy * ext)
    return Polygon([
        (p0[0] + nx * half_t, p0[1] + ny * half_t),
        (p1[0] + nx * half_t, p1[1] + ny * half_t),
        (p1[0] - nx * half_t, p1[1] - ny * half_t),
        (p0[0] - nx * half_t, p0[1] - ny * half_t),
    ])


class WallVisibility:
    """Line-of-sight queries against wall rectangles (an STRtree over the wall polygons).

    Args:
        walls: the walls of the floor plan.
        inflate_m: grow every wall by this margin before testing [m] (0: the exact footprint).
    """

    def __init__(self, walls: Sequence[Wall], inflate_m: float = 0.0) -> None:
        self.polygons: tuple[Polygon, ...] = tuple(wall_polygon(w, inflate_m) for w in walls)
        self._tree = STRtree(list(self.polygons)) if self.polygons else None

    @classmethod
    def from_world(cls, world: World, inflate_m: float = 0.0) -> WallVisibility:
        """Visibility against the walls of ``world``."""
        return cls(world.walls, inflate_m)

    def visible(self, a_xy: Sequence[float] | np.ndarray, b_xy: Sequence[float] | np.ndarray) -> bool:
        """True when the straight segment from ``a_xy`` to ``b_xy`` touches no wall.

        Args:
            a_xy: (2,) segment start [m].
            b_xy: (2,) segment end [m].
        """
        if self._tree is None:
            return True
        a = (float(a_xy[0]), float(a_xy[1]))
        b = (float(b_xy[0]), float(b_xy[1]))
        geom = shapely.Point(a) if a == b else LineString([a, b])
        return len(self._tree.query(geom, predicate="intersects")) == 0

    def visible_from(self, a_xy: Sequence[float] | np.ndarray, points_xy: np.ndarray) -> np.ndarray:
        """Visibility from one point to many.

        Args:
            a_xy: (2,) the viewpoint [m].
            points_xy: (n, 2) float targets [m].

        Returns:
            (n,) bool, True where the segment to that target touches no wall.
        """
        pts = np.asarray(points_xy, dtype=float).reshape(-1, 2)
        return np.array([self.visible(a_xy, p) for p in pts], dtype=bool)

    def inside_wall(self, xy: Sequence[float] | np.ndarray) -> bool:
        """True when the point lies in (or on) a wall footprint."""
        if self._tree is None:
            return False
        return len(self._tree.query(shapely.Point(float(xy[0]), float(xy[1])), predicate="intersects")) > 0
