"""Re-rendering a finished run from its ``report.json``, without planning again.

The report holds the world (``world_path``, else the bundled name ``world``), the options, the start stance
and per cycle the plan shown, the subgoal, the route index, the state text, the foothold stepped to and the
swing lift. :class:`RunReplay` rebuilds the scene, replays the world events by simulated time, walks the URDF
biped through the executed footholds with the same swing and pelvis kinematics as the live run, and writes
the same frames through :func:`bipedsim.render.run_video.overlay_state` (title card, cycles, end card).
"""

from __future__ import annotations

import dataclasses
import logging
import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from bipedsim.execution.report import CycleRecord, RunReport
from bipedsim.planning.footsteps import Foothold
from bipedsim.render.cards import end_lines, title_lines
from bipedsim.render.overlays import XYZ, OverlayState
from bipedsim.render.run_video import overlay_state
from bipedsim.render.status import StatusLine, along_route_m
from bipedsim.render.video import VideoRecorder
from bipedsim.robot.biped import KinematicBiped
from bipedsim.robot.spec import load_robot
from bipedsim.world import World, load_world
from bipedsim.world.event_player import EventPlayer
from bipedsim.world.scene import BuildingScene

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class RecordedRun:
    """A finished run as its report tells it.

    Attributes:
        path: the ``report.json`` read.
        report: the report.
        world: the world it ran in.
    """

    path: Path
    report: RunReport
    world: World

    @property
    def cycles(self) -> tuple[CycleRecord, ...]:
        """The per-cycle records, in order."""
        return tuple(self.report.cycles)

    @classmethod
    def load(cls, run: str | Path) -> RecordedRun:
        """Read ``RUN_DIR/report.json`` (or a report file given directly) and load its world.

        Raises:
            ReportError: no report there, not JSON, or a key the video needs is missing or malformed.
            WorldSpecError: the report's world cannot be loaded.
        """
        given = Path(run)
        path = given / "report.json" if given.is_dir() else given
        report = RunReport.load(given)
        world_ref = report.world_path or report.world
        if report.world_path and not Path(report.world_path).is_file():
            log.warning("%s: world file %s is gone; using the bundled world %r", path, report.world_path,
                        report.world)
            world_ref = report.world
        world = load_world(world_ref)
        if world.name != report.world:
            log.warning("%s: the report is of world %r but %s describes world %r; the video may not match the run",
                        path, report.world, world_ref, world.name)
        return cls(path=path, report=report, world=world)


def _yaw(left: Foothold, right: Foothold) -> float:
    return math.atan2(math.sin(left.yaw_rad) + math.sin(right.yaw_rad),
                      math.cos(left.yaw_rad) + math.cos(right.yaw_rad))


class RunReplay:
    """A run re-enacted in a PyBullet client from its report: the scene, the biped and the per-cycle data.

    Create it after the renderer and the recorder (:meth:`VideoRecorder.check`) are open on ``client``, as
    the live run does, so the scene's bodies are created in the same order. A finished run is written by
    :meth:`play`; a run still going is fed piece by piece (:meth:`extend`, :meth:`title`, :meth:`cycle`,
    :meth:`end`), as :mod:`bipedsim.render.background` does.

    Args:
        world: the world of the run.
        report: the report; its ``graph``, ``start_footholds`` and ``options`` are read now, and its
            ``routes``, ``route_waypoints_xy`` and ``escalations`` give what is known so far.
        client: the PyBullet client to build the scene in.
        source: where the report came from (for log messages).
    """

    def __init__(self, world: World, report: RunReport, client: int, source: str = "report") -> None:
        self.world = world
        self.known = dataclasses.replace(report, footholds=[], routes=[], route_waypoints_xy=[], escalations=[],
                                         cycles=[])
        self.scene = BuildingScene.create(world, client)
        robot = load_robot(report.option("robot", "biped"))
        self.biped = KinematicBiped(self.scene.client, robot)
        left, right = report.start_foothold_records()
        self.feet = {"left": left, "right": right}
        self.biped.set_stance(left, right)
        self.events = EventPlayer(world.events, self.scene)
        self._previous_s = 0.0
        self.status = StatusLine()
        self.extend(report.routes, report.route_waypoints_xy, report.escalations)
        if report.routes and not report.route_waypoints_xy:
            log.info("%s has no route_waypoints_xy (an older report): start/goal links drawn approximately", source)

    def extend(self, routes: Sequence[list[str]], waypoints_xy: Sequence[list[list[float]]],
               escalations: Sequence[dict[str, Any]]) -> None:
        """Add routes (vertex names, and their waypoints when known) and escalations made since the last call."""
        self.known.routes.extend(list(r) for r in routes)
        self.known.route_waypoints_xy.extend(waypoints_xy)
        self.known.escalations.extend(escalations)

    @property
    def blocks(self) -> list[tuple[float, tuple[str, str]]]:
        """The edges blocked so far, with the simulated time they were found blocked [s]."""
        return [(e.sim_time_s, e.edge) for e in self.known.escalation_records() if e.edge is not None]

    def _route(self, index: int) -> tuple[tuple[str, ...], list[list[float]]]:
        if not self.known.routes:
            return (), []
        route = self.known.route_record(index)
        return route.vertices, route.waypoints_xy.tolist()

    @property
    def midpoint_xy(self) -> tuple[float, float]:
        left, right = self.feet["left"], self.feet["right"]
        return ((left.x_m + right.x_m) / 2, (left.y_m + right.y_m) / 2)

    def state(self, record: CycleRecord | None, route_index: int, text: str,
              blocked_until_s: float | None = None, rays: tuple[tuple[XYZ, XYZ], ...] = ()) -> OverlayState:
        """What a frame shows now (the biped already posed); blocks made by ``blocked_until_s`` (default:
        the record's time; none without a record) are drawn, and the sensor ``rays`` given."""
        names, waypoints = self._route(route_index)
        if blocked_until_s is None:
            blocked_until_s = record.sim_time_s if record is not None else -1.0
        blocked = [edge for t, edge in self.blocks if t <= blocked_until_s + 1e-6]
        left, right = self.feet["left"], self.feet["right"]
        return overlay_state(self.known.graph, names, waypoints, blocked, record, self.known.footholds,
                             self.midpoint_xy,
                             _yaw(left, right), (left.z_m + right.z_m) / 2, text, rays)

    def title(self, recorder: VideoRecorder) -> None:
        """The title card: the world, its first route and the options."""
        lines = title_lines(self.world.name, self.known.options, self.world.description)
        recorder.card(self.state(None, 0, ""), lines, recorder.config.title_s)

    def cycle(self, recorder: VideoRecorder, record: CycleRecord, rays: tuple[tuple[XYZ, XYZ], ...] = ()) -> None:
        """The frames of one cycle: world events due at its start, then the step (or the held stance), with
        the sensor ``rays`` of the cycle's scan (a live run sends them; a report does not record them)."""
        self.events.apply_due(self._previous_s)  # the live run applies due events at the start of each cycle
        self._previous_s = record.sim_time_s
        self.status.cycle(record, recorder.config.fps)
        n = recorder.config.frames_per_step
        poses = []
        to = record.executed_foothold()
        if to is not None:
            stance = self.feet["right" if to.side == "left" else "left"]
            poses = self.biped.step_poses(stance, self.feet[to.side], to, None, n, lift_m=record.swing_lift_m)
            self.biped.apply(poses[-1])
            self.feet[to.side] = to
            self.known.footholds.append(to.as_list())
        _, waypoints = self._route(record.route_index)
        goal_m = along_route_m(waypoints, self.midpoint_xy) if waypoints else None
        for i in range(len(poses) if poses else n):
            if i < len(poses):
                self.biped.apply(poses[i])
            recorder.frame(self.state(record, record.route_index, self.status.frame_text(record, goal_m),
                                      rays=rays))

    def end(self, recorder: VideoRecorder, report: RunReport) -> None:
        """The end card: outcome, steps, path length and replans of the finished ``report``."""
        last = max(0, len(self.known.routes) - 1)
        recorder.card(self.state(None, last, "", math.inf), end_lines(report), recorder.config.end_s)

    def play(self, run: RecordedRun, recorder: VideoRecorder,
             on_cycle: Callable[[int, int], None] | None = None) -> None:
        """Write the title card, every cycle's frames and the end card of ``run`` to ``recorder``.

        Args:
            run: the recorded run this replay was made from.
            recorder: an open, checked recorder on this replay's client.
            on_cycle: called after each cycle with (cycles done, frames written), e.g. for a progress bar.
        """
        self.title(recorder)
        for i, record in enumerate(run.cycles):
            self.cycle(recorder, record)
            if on_cycle is not None:
                on_cycle(i + 1, recorder.frames_written)
        self.end(recorder, run.report)
