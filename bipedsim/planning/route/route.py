"""What the route tier hands on: a :class:`Route` (a polyline from start to goal) or the failure :class:`NoRoute`."""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from functools import cached_property

import numpy as np

from bipedsim.planning.route.blocks import BlockedEdge


@dataclass(frozen=True)
class RouteProjection:
    """Where a position projects onto a route polyline.

    Attributes:
        s_m: arc length from the route start to the projected point [m].
        segment: index of the route segment (``vertices[segment] -> vertices[segment + 1]``).
        point_xy: (2,) float64 projected point [m].
        lateral_m: distance from the position to the projected point [m].
    """

    s_m: float
    segment: int
    point_xy: np.ndarray
    lateral_m: float


@dataclass(frozen=True, eq=False)
class Route:
    """A route from the robot to the goal.

    Attributes:
        vertices: vertex names, from ``start`` to ``goal`` (the pseudo-vertices included).
        waypoints_xy: (n, 2) float64 positions of ``vertices`` [m].
        length_m: length of the polyline [m].
        planned_at_s: simulated time of planning [s].
    """

    vertices: tuple[str, ...]
    waypoints_xy: np.ndarray
    length_m: float
    planned_at_s: float = 0.0

    @cached_property
    def cumulative_m(self) -> np.ndarray:
        """(n,) float64 arc length from the start to each waypoint [m]."""
        seg = np.linalg.norm(np.diff(self.waypoints_xy, axis=0), axis=1)
        return np.concatenate([[0.0], np.cumsum(seg)])

    @property
    def edges(self) -> tuple[tuple[str, str], ...]:
        """Consecutive vertex pairs, pseudo-vertex edges included."""
        return tuple(zip(self.vertices[:-1], self.vertices[1:], strict=True))

    @property
    def goal_xy(self) -> np.ndarray:
        """(2,) float64 the last waypoint [m]."""
        return self.waypoints_xy[-1]

    def project(self, xy: Sequence[float] | np.ndarray, s_min_m: float = 0.0,
                s_max_m: float = math.inf) -> RouteProjection:
        """The nearest point of the polyline to ``xy`` among arc lengths in ``[s_min_m, s_max_m]``.

        Ties go to the earlier segment.
        """
        p = np.asarray(xy, dtype=float)[:2]
        pts = self.waypoints_xy
        cum = self.cumulative_m
        if len(pts) == 1:
            return RouteProjection(0.0, 0, pts[0].copy(), float(np.linalg.norm(p - pts[0])))
        a, b = pts[:-1], pts[1:]
        d = b - a
        seg_len = cum[1:] - cum[:-1]
        l2 = np.einsum("ij,ij->i", d, d)
        with np.errstate(invalid="ignore", divide="ignore"):
            t = np.where(l2 > 0, np.einsum("ij,ij->i", p - a, d) / np.where(l2 > 0, l2, 1.0), 0.0)
        s = np.clip(cum[:-1] + np.clip(t, 0.0, 1.0) * seg_len, max(0.0, s_min_m), min(self.length_m, s_max_m))
        ok = (cum[1:] >= s_min_m) & (cum[:-1] <= s_max_m)
        if not ok.any():
            ok[:] = True
        s = np.clip(s, cum[:-1], cum[1:])
        frac = np.where(seg_len > 0, (s - cum[:-1]) / np.where(seg_len > 0, seg_len, 1.0), 0.0)
        proj = a + frac[:, None] * d
        dist = np.linalg.norm(proj - p, axis=1)
        dist[~ok] = np.inf
        i = int(np.argmin(dist))
        return RouteProjection(float(s[i]), i, proj[i].copy(), float(dist[i]))

    def point_at(self, s_m: float) -> np.ndarray:
        """(2,) float64 point at arc length ``s_m`` (clamped to the route) [m]."""
        cum = self.cumulative_m
        s = min(max(s_m, 0.0), float(cum[-1]))
        x = np.interp(s, cum, self.waypoints_xy[:, 0])
        y = np.interp(s, cum, self.waypoints_xy[:, 1])
        return np.array([x, y])

    def segment_at(self, s_m: float) -> int:
        """Index of the segment containing arc length ``s_m`` (the later one at a shared vertex)."""
        n_seg = len(self.vertices) - 1
        if n_seg <= 0:
            return 0
        i = int(np.searchsorted(self.cumulative_m, s_m, side="right")) - 1
        return min(max(i, 0), n_seg - 1)

    def cost_to_go_m(self, xy: Sequence[float] | np.ndarray,
                     sees: Callable[[np.ndarray, np.ndarray], bool] | None = None, within_m: float = 0.0) -> float:
        """Distance from ``xy`` to the goal along the route [m].

        The position is projected onto the nearest point of the polyline; the result is the distance to
        that point plus the route length remaining from it (so at the start it is :attr:`length_m`). Given
        ``sees`` (a line-of-sight test), it is also the least, over the route vertices ahead within
        ``within_m`` of ``xy`` that it sees, of the straight distance to the vertex plus the route remaining
        from it: a robot heading straight for a vertex ahead then progresses by the length of each step,
        where its lateral distance from the route would cancel its gain along it.
        """
        p = np.asarray(xy, dtype=float)[:2]
        pr = self.project(p)
        best = pr.lateral_m + (self.length_m - pr.s_m)
        if sees is None or within_m <= 0:
            return best
        ahead = self.waypoints_xy[pr.segment + 1:]
        d = np.linalg.norm(ahead - p, axis=1)
        via = d + (self.length_m - self.cumulative_m[pr.segment + 1:])
        candidates = np.flatnonzero((d <= within_m) & (via < best))
        for j in candidates[np.argsort(via[candidates], kind="stable")]:
            if sees(p, ahead[j]):
                return float(via[j])
        return best

    def edge_at(self, xy: Sequence[float] | np.ndarray) -> tuple[str, str]:
        """The route edge the robot at ``xy`` is on or heading along (pseudo-vertex edges included).

        A position that projects onto a vertex is heading along the edge leaving it.
        """
        pr = self.project(xy)
        i = pr.segment
        if i + 1 < len(self.vertices) - 1 and pr.s_m >= self.cumulative_m[i + 1] - 1e-9:
            i += 1
        return (self.vertices[i], self.vertices[i + 1])


@dataclass(frozen=True)
class NoRoute:
    """The outcome ``no_route``: no route joins start and goal avoiding the blocked edges.

    Attributes:
        blocked_edges: the edges blocked at planning time.
        reason: why, in words.
        start_xy: where the plan started [m].
        goal_xy: the goal [m].
    """

    blocked_edges: tuple[BlockedEdge, ...]
    reason: str
    start_xy: tuple[float, float] = (0.0, 0.0)
    goal_xy: tuple[float, float] = (0.0, 0.0)

    failure: str = field(default="no_route", init=False)
