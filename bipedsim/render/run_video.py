"""Recording a run: an executive observer that poses the biped frame by frame and streams video frames."""

from __future__ import annotations

from typing import Any

from bipedsim.execution.report import CycleRecord
from bipedsim.render.hud import hud_text
from bipedsim.render.overlays import OverlayState
from bipedsim.render.video import VideoRecorder
from bipedsim.robot.biped import BipedPose


def _fh(f: list[Any]) -> tuple[float, float, float, float, str]:
    return (float(f[0]), float(f[1]), float(f[2]), float(f[3]), str(f[4]))


class RunVideo:
    """Observer for :class:`bipedsim.execution.executive.Executive` writing every step as video frames.

    Args:
        recorder: an open, checked recorder on the executive's client.
    """

    def __init__(self, recorder: VideoRecorder) -> None:
        self.recorder = recorder

    def state(self, ex: Any, record: CycleRecord | None, text: str) -> OverlayState:
        """What a frame shows right now."""
        vertices = {n: tuple(xy) for n, xy in ex.report.graph["vertices"].items()}
        route: tuple[str, ...] = ()
        if ex.route is not None:
            route = tuple(ex.route.vertices)
            for name, xy in zip(ex.route.vertices, ex.route.waypoints_xy, strict=True):
                vertices.setdefault(name, (float(xy[0]), float(xy[1])))
        edges = tuple((u, v) for u, v in ex.report.graph["edges"])
        blocked = tuple((u, v) for u, v in ex.report.blocked_edges if u in vertices and v in vertices)
        plan = tuple(_fh(f) for f in record.plan) if record is not None else ()
        x, y = ex.midpoint_xy
        z = (ex.stance.left.z_m + ex.stance.right.z_m) / 2
        return OverlayState(
            plan_footholds=plan, plan_partial=bool(record.partial) if record is not None else False,
            executed_footholds=tuple(_fh(f) for f in ex.report.footholds), graph_vertices=vertices,
            graph_edges=edges, route=route, blocked_edges=blocked,
            subgoal_xy=(record.subgoal_xy[0], record.subgoal_xy[1]) if record is not None else None,
            robot_xy=(x, y), robot_yaw_rad=ex.yaw_rad, robot_z_m=z, hud_text=text)

    def __call__(self, ex: Any, record: CycleRecord, poses: list[BipedPose]) -> None:
        text = hud_text(record.step, record.sim_time_s, record.state)
        if not poses:  # no step taken: hold the frame for the step's duration
            for _ in range(ex.frames_per_step):
                self.recorder.frame(self.state(ex, record, text))
        for pose in poses:
            ex.biped.apply(pose)
            self.recorder.frame(self.state(ex, record, text))
