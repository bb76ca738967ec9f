"""Measures of an executed run's path, read from its report: where the feet went, how the path relates to the
route graph, the obstacles and the path the robot came along.

Every measure takes a :class:`~bipedsim.execution.report.RunReport` or its JSON form
(``RunReport.to_dict()``), so records of finished sweeps can be measured later.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
import shapely
from shapely.geometry import LineString, Point, Polygon

from bipedsim.execution.report import RunReport, foothold_of, polyline_length_m
from bipedsim.planning.footsteps import Foothold
from bipedsim.world import Obstacle, World

__all__ = ["ON_TOP_TOLERANCE_M", "ObstacleContacts", "ObstacleUse", "backtracked_m", "midpoints_xy",
           "obstacle_footprint", "obstacle_use", "polyline_length_m", "replan_steps", "route_polyline_xy",
           "walk_contacts", "walk_obstacle_use"]

#: Tolerance for "standing on top of an obstacle": foothold height within this of the obstacle's top [m].
ON_TOP_TOLERANCE_M = 0.02

Report = RunReport | Mapping[str, Any]


def midpoints_xy(report: Report) -> np.ndarray:
    """Feet midpoints of a run: the start stance, then after every step.

    Returns:
        (steps + 1, 2) float64 [m].
    """
    return RunReport.coerce(report).foot_midpoints_xy()


def route_polyline_xy(report: Report, index: int, start_xy: tuple[float, float] | None = None) -> np.ndarray:
    """Waypoints of the report's route ``index``, from where it was planned to the goal.

    Args:
        report: the run's report.
        index: which route (0: the first).
        start_xy: where the route starts [m], in place of the recorded ``start`` (None: as recorded).

    Returns:
        (n, 2) float64 [m].
    """
    route = RunReport.coerce(report).route_record(index)
    xy = route.waypoints_xy.copy()
    if start_xy is not None and route.vertices[:1] == ("start",):
        xy[0] = start_xy
    return xy


def obstacle_footprint(obstacle: Obstacle) -> Polygon:
    """The obstacle's footprint on the floor, a shapely polygon [m]."""
    cx, cy = obstacle.center_xy
    if obstacle.shape == "cylinder":
        return Point(cx, cy).buffer(obstacle.radius_m, quad_segs=16)
    hx, hy = obstacle.size_xyz[0] / 2, obstacle.size_xyz[1] / 2
    c, s = math.cos(obstacle.yaw_rad), math.sin(obstacle.yaw_rad)
    return Polygon([(cx + c * u - s * v, cy + s * u + c * v) for u, v in ((hx, hy), (-hx, hy), (-hx, -hy), (hx, -hy))])


@dataclass(frozen=True)
class ObstacleUse:
    """How a run dealt with the obstacles the graph route runs into (paper Fig. 9).

    Attributes:
        on_route: obstacles whose footprint lies within ``clearance_m`` of the first graph route.
        on_route_too_high: of those, the ones too high to step onto or over (they must be walked around).
        stepped_onto: obstacles (anywhere) the robot put a foot on top of.
        steps_onto: footholds on top of obstacles.
        stepped_over: obstacles no higher than the step-over limit that a swing crossed without landing on them.
        steps_over: swings crossing such an obstacle's footprint.
        walked_around: route obstacles neither stepped onto nor over.
        footholds_inside_tall: footholds inside the footprint of an obstacle too high to stand on (must be 0).
        swings_through_tall: swings crossing the footprint of an obstacle too high to step over (must be 0).
    """

    on_route: int
    on_route_too_high: int
    stepped_onto: int
    steps_onto: int
    stepped_over: int
    steps_over: int
    walked_around: int
    footholds_inside_tall: int
    swings_through_tall: int


def obstacle_use(world: World, report: Report, max_step_up_m: float, step_over_height_m: float,
                 clearance_m: float = 0.25) -> ObstacleUse:
    """Count a run's steps onto and over obstacles, and its first graph route's obstacles it walked around.

    Args:
        world: the run's world (its obstacles).
        report: the run's report.
        max_step_up_m: highest obstacle top the robot may step onto [m].
        step_over_height_m: highest obstacle the robot may step over [m].
        clearance_m: an obstacle within this distance of the graph route lies on it [m] (the body radius).
    """
    r = RunReport.coerce(report)
    return walk_obstacle_use(world, r.start_foothold_records(), r.foothold_records(), r.route_record(0).waypoints_xy,
                             max_step_up_m, step_over_height_m, clearance_m)


@dataclass(frozen=True)
class ObstacleContacts:
    """Where a walk met each obstacle of the world (:func:`walk_contacts`), obstacles in world order.

    Attributes:
        onto_steps: footholds on top of each obstacle.
        over_steps: swings that stepped over each obstacle (no higher than the step-over limit) without landing on it.
        on_top: indices into the walk's footholds of those on top of an obstacle, in order.
        inside_tall: footholds inside the footprint of an obstacle too high to stand on.
        through_tall: swings crossing the footprint of an obstacle too high to step over.
    """

    onto_steps: tuple[int, ...]
    over_steps: tuple[int, ...]
    on_top: tuple[int, ...]
    inside_tall: int
    through_tall: int


def walk_contacts(world: World, start: Sequence[Foothold | Sequence[Any]],
                  footholds: Sequence[Foothold | Sequence[Any]], max_step_up_m: float,
                  step_over_height_m: float) -> ObstacleContacts:
    """The footholds on top of and the swings over each obstacle of a walk (a run's, or a plan's).

    Args:
        world: the world (its obstacles).
        start: the start stance, left foot then right foot.
        footholds: the footholds stepped to, in order.
        max_step_up_m: highest obstacle top the robot may step onto [m].
        step_over_height_m: highest obstacle the robot may step over [m].
    """
    left, right = (foothold_of(f) for f in start)
    feet = {"left": left, "right": right}
    shapes = [obstacle_footprint(o) for o in world.obstacles]
    onto_steps = [0] * len(shapes)
    over_steps = [0] * len(shapes)
    on_top: list[int] = []
    inside_tall = through_tall = 0
    for k, f in enumerate(foothold_of(row) for row in footholds):
        prev = feet[f.side]
        feet[f.side] = f
        here, swing = Point(f.x_m, f.y_m), LineString([(prev.x_m, prev.y_m), (f.x_m, f.y_m)])
        for i, (o, shape) in enumerate(zip(world.obstacles, shapes, strict=True)):
            if shape.contains(here):
                if abs(f.z_m - o.top_z_m) <= ON_TOP_TOLERANCE_M:
                    onto_steps[i] += 1
                    if not on_top or on_top[-1] != k:
                        on_top.append(k)
                elif o.top_z_m > max_step_up_m:
                    inside_tall += 1
            elif swing.intersects(shape) and not shape.contains(Point(prev.x_m, prev.y_m)):
                if o.top_z_m <= step_over_height_m + ON_TOP_TOLERANCE_M:
                    over_steps[i] += 1
                else:
                    through_tall += 1
    return ObstacleContacts(tuple(onto_steps), tuple(over_steps), tuple(on_top), inside_tall, through_tall)


def walk_obstacle_use(world: World, start: Sequence[Foothold | Sequence[Any]],
                      footholds: Sequence[Foothold | Sequence[Any]], route_xy: np.ndarray, max_step_up_m: float,
                      step_over_height_m: float, clearance_m: float = 0.25) -> ObstacleUse:
    """:func:`obstacle_use` of any walk (a run's, or a plan's) along a route.

    Args:
        world: the world (its obstacles).
        start: the start stance, left foot then right foot.
        footholds: the footholds stepped to, in order.
        route_xy: (k, 2) the route's waypoints [m].
        max_step_up_m, step_over_height_m, clearance_m: as for :func:`obstacle_use`.
    """
    route = LineString(np.asarray(route_xy, dtype=np.float64).reshape(-1, 2))
    c = walk_contacts(world, start, footholds, max_step_up_m, step_over_height_m)
    shapes = [obstacle_footprint(o) for o in world.obstacles]
    on_route = [i for i, s in enumerate(shapes) if shapely.distance(route, s) <= clearance_m]
    too_high = [i for i in on_route
                if world.obstacles[i].top_z_m > max(max_step_up_m, step_over_height_m)]
    around = [i for i in on_route if c.onto_steps[i] == 0 and c.over_steps[i] == 0]
    return ObstacleUse(on_route=len(on_route), on_route_too_high=len(too_high),
                       stepped_onto=sum(1 for n in c.onto_steps if n), steps_onto=sum(c.onto_steps),
                       stepped_over=sum(1 for n in c.over_steps if n), steps_over=sum(c.over_steps),
                       walked_around=len(around), footholds_inside_tall=c.inside_tall,
                       swings_through_tall=c.through_tall)


def replan_steps(report: Report) -> list[int]:
    """The step numbers at which the route was replanned after a block (the report's escalations)."""
    return [e.step for e in RunReport.coerce(report).escalation_records() if e.kind == "replan"]


def backtracked_m(report: Report, corridor_m: float = 1.0) -> list[float]:
    """For each replan, the distance walked back along the path the robot came by (paper Fig. 11).

    After a replan at step ``s`` the walk counts while the feet midpoint stays within ``corridor_m`` of the
    path walked before ``s`` (and before the next replan).

    Returns:
        One distance per replan [m], in order.
    """
    r = RunReport.coerce(report)
    mids = r.foot_midpoints_xy()
    steps = replan_steps(r)
    out = []
    for k, s in enumerate(steps):
        if s < 2:
            out.append(0.0)
            continue
        came = LineString(mids[: s + 1]).buffer(corridor_m)
        end = steps[k + 1] if k + 1 < len(steps) else len(mids) - 1
        walked = 0.0
        for i in range(s, end):
            if not came.contains(Point(mids[i + 1])):
                break
            walked += float(np.linalg.norm(mids[i + 1] - mids[i]))
        out.append(walked)
    return out
