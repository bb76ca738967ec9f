"""Recording a run: an executive observer that poses the biped frame by frame and streams video frames.

:func:`overlay_state` turns what a run shows at one moment (graph, route, blocks, plan, footholds, robot pose)
into an :class:`OverlayState`; the live observer :class:`RunVideo` and the re-rendering of a finished run
(:mod:`bipedsim.render.replay`) both go through it, so their frames agree.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from bipedsim.execution.report import CycleRecord
from bipedsim.render.cards import end_lines, title_lines
from bipedsim.render.overlays import XYZ, Foothold, OverlayState
from bipedsim.render.status import StatusLine, along_route_m
from bipedsim.render.video import VideoRecorder
from bipedsim.robot.biped import BipedPose


def _fh(f: Sequence[Any]) -> Foothold:
    return (float(f[0]), float(f[1]), float(f[2]), float(f[3]), str(f[4]))


#: Rays of the last scan a video frame draws (an even sample of those that hit).
RAYS_SHOWN = 24


def scan_rays(scan: Any, count: int = RAYS_SHOWN) -> tuple[tuple[XYZ, XYZ], ...]:
    """``(sensor position, hit point)`` of ``count`` rays of ``scan`` that hit, evenly spread over the scan
    (none for None)."""
    if scan is None or len(scan.points_xyz) == 0:
        return ()
    origin = (float(scan.origin_xyz[0]), float(scan.origin_xyz[1]), float(scan.origin_xyz[2]))
    picks = np.unique(np.linspace(0, len(scan.points_xyz) - 1, min(count, len(scan.points_xyz))).astype(int))
    return tuple((origin, (float(q[0]), float(q[1]), float(q[2]))) for q in scan.points_xyz[picks])


def overlay_state(graph: Mapping[str, Any], route_vertices: Sequence[str], route_waypoints_xy: Sequence[Any],
                  blocked_edges: Sequence[Sequence[str]], record: CycleRecord | None,
                  footholds: Sequence[Sequence[Any]], robot_xy: tuple[float, float], robot_yaw_rad: float,
                  robot_z_m: float, text: str, rays: tuple[tuple[XYZ, XYZ], ...] = ()) -> OverlayState:
    """What a frame shows.

    Args:
        graph: the report's route graph, ``{"vertices": {name: [x, y]}, "edges": [[u, v], ...]}``.
        route_vertices: the route followed (may name the pseudo-vertices ``start`` and ``goal``).
        route_waypoints_xy: (len(route_vertices), 2) positions of the route's vertices [m].
        blocked_edges: edges blocked so far; those naming a vertex not shown are left out.
        record: the cycle shown (its plan, partial flag and subgoal), or None (title card).
        footholds: executed footholds so far, ``[x, y, z, yaw, side]`` each.
        robot_xy, robot_yaw_rad, robot_z_m: the robot's base (feet midpoint, heading, mean sole height).
        text: the heads-up line.
        rays: sensor rays to draw (see :func:`scan_rays`).
    """
    vertices = {n: (float(xy[0]), float(xy[1])) for n, xy in graph["vertices"].items()}
    for name, xy in zip(route_vertices, route_waypoints_xy, strict=True):
        vertices.setdefault(name, (float(xy[0]), float(xy[1])))
    edges = tuple((u, v) for u, v in graph["edges"])
    blocked = tuple((u, v) for u, v in blocked_edges if u in vertices and v in vertices)
    plan = tuple(_fh(f) for f in record.plan) if record is not None else ()
    return OverlayState(
        plan_footholds=plan, plan_partial=bool(record.partial) if record is not None else False,
        executed_footholds=tuple(_fh(f) for f in footholds), graph_vertices=vertices, graph_edges=edges,
        route=tuple(route_vertices), blocked_edges=blocked,
        subgoal_xy=(record.subgoal_xy[0], record.subgoal_xy[1]) if record is not None else None,
        robot_xy=robot_xy, robot_yaw_rad=robot_yaw_rad, robot_z_m=robot_z_m, hud_text=text, rays=rays)


def executive_state(ex: Any, record: CycleRecord | None, text: str) -> OverlayState:
    """What a frame of a live run shows now, from the executive ``ex`` (its route, report and stance)."""
    route = ex.route
    x, y = ex.midpoint_xy
    return overlay_state(
        ex.report.graph, tuple(route.vertices) if route is not None else (),
        route.waypoints_xy if route is not None else (), ex.report.blocked_edges, record, ex.report.footholds,
        (x, y), ex.yaw_rad, (ex.stance.left.z_m + ex.stance.right.z_m) / 2, text,
        scan_rays(ex.stages.perception.last_scan) if record is not None else ())


class RunVideo:
    """Observer for :class:`bipedsim.execution.executive.Executive` writing every step as video frames.

    Call :meth:`title` before the run and :meth:`end` after it for the title and end cards.

    Args:
        recorder: an open, checked recorder on the executive's client.
    """

    def __init__(self, recorder: VideoRecorder) -> None:
        self.recorder = recorder
        self.status = StatusLine()

    def state(self, ex: Any, record: CycleRecord | None, text: str) -> OverlayState:
        """What a frame shows right now."""
        return executive_state(ex, record, text)

    def title(self, ex: Any) -> None:
        """The title card: the world, its first route and the options (plans the first route if needed)."""
        if ex.route is None:
            ex.start()
        lines = title_lines(ex.world.name, ex.report.options, ex.world.description)
        self.recorder.card(self.state(ex, None, ""), lines, self.recorder.config.title_s)

    def end(self, ex: Any, report: Any) -> None:
        """The end card: outcome, steps, path length and replans of the finished ``report``."""
        self.recorder.card(self.state(ex, None, ""), end_lines(report.to_dict()), self.recorder.config.end_s)

    def __call__(self, ex: Any, record: CycleRecord, poses: list[BipedPose]) -> None:
        self.status.cycle(record, self.recorder.config.fps)
        route = ex.report.route_records()[record.route_index] if ex.report.routes else None
        goal_m = along_route_m(route.waypoints_xy, ex.midpoint_xy) if route is not None else None
        for i in range(len(poses) if poses else ex.frames_per_step):  # no step taken: hold the stance
            if i < len(poses):
                ex.biped.apply(poses[i])
            self.recorder.frame(self.state(ex, record, self.status.frame_text(record, goal_m)))
