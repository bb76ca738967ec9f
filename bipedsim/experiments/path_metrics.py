"""Measures of an executed run's path, read from its report: where the feet went, how the path relates to the
route graph, the obstacles and the path the robot came along.

Everything works on the report's JSON form (``RunReport.to_dict()``), so records of finished sweeps can be
measured later. Footholds are ``[x, y, z, yaw, side]`` in the world frame [m, rad].
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np
import shapely
from shapely.geometry import LineString, Point, Polygon

from bipedsim.execution.midpoints import foot_midpoints_xy
from bipedsim.world.spec import Obstacle, World

#: Tolerance for "standing on top of an obstacle": foothold height within this of the obstacle's top [m].
ON_TOP_TOLERANCE_M = 0.02


def midpoints_xy(report: dict[str, Any]) -> np.ndarray:
    """Feet midpoints of a run: the start stance, then after every step.

    Returns:
        (steps + 1, 2) float64 [m].
    """
    return foot_midpoints_xy(report["start_footholds"], report["footholds"])


def polyline_length_m(xy: np.ndarray) -> float:
    """Length of a polyline (n, 2) [m]."""
    pts = np.asarray(xy, dtype=np.float64).reshape(-1, 2)
    return float(np.linalg.norm(np.diff(pts, axis=0), axis=1).sum()) if len(pts) > 1 else 0.0


def route_polyline_xy(report: dict[str, Any], index: int, start_xy: tuple[float, float]) -> np.ndarray:
    """Waypoints of the report's route ``index``: ``start_xy`` (where it was planned), its vertices, the goal.

    Returns:
        (n, 2) float64 [m].
    """
    vertices = report["graph"]["vertices"]
    pts = [start_xy]
    for name in report["routes"][index]:
        if name == "start":
            continue
        pts.append(tuple(report["goal_xy"]) if name == "goal" else tuple(vertices[name]))
    return np.asarray(pts, dtype=np.float64)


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


def obstacle_use(world: World, report: dict[str, Any], max_step_up_m: float, step_over_height_m: float,
                 clearance_m: float = 0.25) -> ObstacleUse:
    """Count steps onto and over obstacles, and the graph route's obstacles the run walked around.

    Args:
        world: the run's world (its obstacles).
        report: the run's report dict.
        max_step_up_m: highest obstacle top the robot may step onto [m].
        step_over_height_m: highest obstacle the robot may step over [m].
        clearance_m: an obstacle within this distance of the graph route lies on it [m] (the body radius).
    """
    start = midpoints_xy(report)[0]
    route = LineString(route_polyline_xy(report, 0, (float(start[0]), float(start[1]))))
    feet = {"left": report["start_footholds"][0], "right": report["start_footholds"][1]}
    shapes = [obstacle_footprint(o) for o in world.obstacles]
    onto_steps = [0] * len(shapes)
    over_steps = [0] * len(shapes)
    inside_tall = through_tall = 0
    for f in report["footholds"]:
        prev = feet[f[4]]
        feet[f[4]] = f
        here, swing = Point(f[0], f[1]), LineString([(prev[0], prev[1]), (f[0], f[1])])
        for i, (o, shape) in enumerate(zip(world.obstacles, shapes, strict=True)):
            if shape.contains(here):
                if abs(f[2] - o.top_z_m) <= ON_TOP_TOLERANCE_M:
                    onto_steps[i] += 1
                elif o.top_z_m > max_step_up_m:
                    inside_tall += 1
            elif swing.intersects(shape) and not shape.contains(Point(prev[0], prev[1])):
                if o.top_z_m <= step_over_height_m + ON_TOP_TOLERANCE_M:
                    over_steps[i] += 1
                else:
                    through_tall += 1
    on_route = [i for i, s in enumerate(shapes) if shapely.distance(route, s) <= clearance_m]
    too_high = [i for i in on_route
                if world.obstacles[i].top_z_m > max(max_step_up_m, step_over_height_m)]
    around = [i for i in on_route if onto_steps[i] == 0 and over_steps[i] == 0]
    return ObstacleUse(on_route=len(on_route), on_route_too_high=len(too_high),
                       stepped_onto=sum(1 for n in onto_steps if n), steps_onto=sum(onto_steps),
                       stepped_over=sum(1 for n in over_steps if n), steps_over=sum(over_steps),
                       walked_around=len(around), footholds_inside_tall=inside_tall,
                       swings_through_tall=through_tall)


def replan_steps(report: dict[str, Any]) -> list[int]:
    """The step numbers at which the route was replanned after a block (the report's escalations)."""
    return [int(e["step"]) for e in report["escalations"] if e["kind"] == "replan"]


def backtracked_m(report: dict[str, Any], corridor_m: float = 1.0) -> list[float]:
    """For each replan, the distance walked back along the path the robot came by (paper Fig. 11).

    After a replan at step ``s`` the walk counts while the feet midpoint stays within ``corridor_m`` of the
    path walked before ``s`` (and before the next replan).

    Returns:
        One distance per replan [m], in order.
    """
    mids = midpoints_xy(report)
    steps = replan_steps(report)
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
