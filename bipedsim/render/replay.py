"""Re-rendering a finished run from its ``report.json``, without planning again.

The report holds the world (``world_path``, else the bundled name ``world``), the options, the start stance
and per cycle the plan shown, the subgoal, the route index, the state text, the foothold stepped to and the
swing lift. :class:`RunReplay` rebuilds the scene, replays the world events by simulated time, walks the URDF
biped through the executed footholds with the same swing and pelvis kinematics as the live run, and writes
the same frames through :func:`bipedsim.render.run_video.overlay_state` (title card, cycles, end card).
"""

from __future__ import annotations

import dataclasses
import json
import logging
import math
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from bipedsim.errors import ReportError
from bipedsim.execution.report import CycleRecord
from bipedsim.planning.footsteps import Foothold
from bipedsim.render.cards import end_lines, title_lines
from bipedsim.render.hud import hud_text
from bipedsim.render.overlays import OverlayState
from bipedsim.render.run_video import overlay_state
from bipedsim.render.video import VideoRecorder
from bipedsim.robot.biped import KinematicBiped
from bipedsim.robot.spec import load_robot
from bipedsim.world import World, load_world
from bipedsim.world.event_player import EventPlayer
from bipedsim.world.scene import BuildingScene

log = logging.getLogger(__name__)

REQUIRED_KEYS = ("world", "start_footholds", "footholds", "routes", "graph", "options", "cycles")
_CYCLE_FIELDS = {f.name for f in dataclasses.fields(CycleRecord)}


def _foothold(value: Any) -> Foothold:
    x, y, z, yaw, side = value
    return Foothold(float(x), float(y), float(z), float(yaw), str(side))  # type: ignore[arg-type]


@dataclass(frozen=True)
class RecordedRun:
    """A finished run as its report tells it.

    Attributes:
        path: the ``report.json`` read.
        report: the report as a dict.
        world: the world it ran in.
        cycles: the per-cycle records, in order.
    """

    path: Path
    report: dict[str, Any]
    world: World
    cycles: tuple[CycleRecord, ...]

    @classmethod
    def load(cls, run: str | Path) -> RecordedRun:
        """Read ``RUN_DIR/report.json`` (or a report file given directly) and load its world.

        Raises:
            ReportError: no report there, not JSON, or a key the video needs is missing or malformed.
            WorldSpecError: the report's world cannot be loaded.
        """
        given = Path(run)
        path = given / "report.json" if given.is_dir() else given
        if not given.exists():
            raise ReportError(str(given), "", "no such run folder or report file")
        if not path.is_file():
            raise ReportError(str(path), "", "no report.json in this folder (is it a bipedsim run folder?)")
        try:
            report = json.loads(path.read_text())
        except (OSError, UnicodeDecodeError) as exc:
            raise ReportError(str(path), "", f"cannot read ({exc})") from None
        except json.JSONDecodeError as exc:
            raise ReportError(str(path), "", f"not valid JSON ({exc.msg})", line=exc.lineno) from None
        if not isinstance(report, dict):
            raise ReportError(str(path), "", "not a run report (expected a JSON object)")
        for key in REQUIRED_KEYS:
            if key not in report:
                raise ReportError(str(path), key, "missing (a report of bipedsim run is needed)")
        cycles = []
        for i, c in enumerate(report["cycles"]):
            try:
                record = CycleRecord(**{k: v for k, v in c.items() if k in _CYCLE_FIELDS})
                if record.executed is not None:
                    _foothold(record.executed)
                if not 0 <= record.route_index < len(report["routes"]):
                    raise ValueError(f"route_index {record.route_index} names no route")
            except (TypeError, ValueError, AttributeError) as exc:
                raise ReportError(str(path), f"cycles[{i}]", f"malformed cycle record ({exc})") from None
            cycles.append(record)
        try:
            for f in (*report["start_footholds"], *report["footholds"]):
                _foothold(f)
        except (TypeError, ValueError) as exc:
            raise ReportError(str(path), "footholds", f"malformed foothold ({exc})") from None
        world_ref = report.get("world_path") or report["world"]
        if report.get("world_path") and not Path(report["world_path"]).is_file():
            log.warning("%s: world file %s is gone; using the bundled world %r", path, report["world_path"],
                        report["world"])
            world_ref = report["world"]
        world = load_world(world_ref)
        return cls(path=path, report=report, world=world, cycles=tuple(cycles))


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
        report: the report as a dict; ``graph``, ``start_footholds`` and ``options`` are read now, and
            ``routes``, ``route_waypoints_xy`` and ``escalations`` give what is known so far.
        client: the PyBullet client to build the scene in.
        source: where the report came from (for log messages).
    """

    def __init__(self, world: World, report: dict[str, Any], client: int, source: str = "report") -> None:
        self.world = world
        self.graph = report["graph"]
        self.options = report["options"]
        self.goal_xy = report.get("goal_xy")
        self.scene = BuildingScene.create(world, client)
        robot = load_robot(self.options.get("robot", "biped"))
        self.biped = KinematicBiped(self.scene.client, robot)
        self.feet = {"left": _foothold(report["start_footholds"][0]),
                     "right": _foothold(report["start_footholds"][1])}
        self.biped.set_stance(self.feet["left"], self.feet["right"])
        self.events = EventPlayer(world.events, self.scene)
        self.footholds: list[list[Any]] = []
        self.routes: list[list[str]] = []
        self.waypoints: list[list[Any]] = []
        self.blocks: list[tuple[float, list[str]]] = []
        self._previous_s = 0.0
        self.extend(report.get("routes", []), report.get("route_waypoints_xy") or [], report.get("escalations", []))
        if self.routes and not self.waypoints:
            log.info("%s has no route_waypoints_xy (an older report): start/goal links drawn approximately", source)

    def extend(self, routes: list[list[str]], waypoints_xy: list[list[Any]], escalations: list[dict[str, Any]]
               ) -> None:
        """Add routes (vertex names, and their waypoints when known) and escalations made since the last call."""
        self.routes.extend(list(r) for r in routes)
        self.waypoints.extend(waypoints_xy)
        self.blocks.extend((float(e["sim_time_s"]), list(e["edge"])) for e in escalations
                           if e.get("kind") == "block_edge")

    def _route(self, index: int) -> tuple[list[str], list[Any]]:
        if not self.routes:
            return [], []
        names = list(self.routes[index])
        if index < len(self.waypoints):
            return names, list(self.waypoints[index])
        vertices = dict(self.graph["vertices"])
        vertices.setdefault("start", list(self.midpoint_xy))
        vertices.setdefault("goal", self.goal_xy or list(self.midpoint_xy))
        known = [n for n in names if n in vertices]  # an older report: link waypoints have no position
        return known, [vertices[n] for n in known]

    @property
    def midpoint_xy(self) -> tuple[float, float]:
        left, right = self.feet["left"], self.feet["right"]
        return ((left.x_m + right.x_m) / 2, (left.y_m + right.y_m) / 2)

    def state(self, record: CycleRecord | None, route_index: int, text: str,
              blocked_until_s: float | None = None) -> OverlayState:
        """What a frame shows now (the biped already posed); blocks made by ``blocked_until_s`` (default:
        the record's time; none without a record) are drawn."""
        names, waypoints = self._route(route_index)
        if blocked_until_s is None:
            blocked_until_s = record.sim_time_s if record is not None else -1.0
        blocked = [edge for t, edge in self.blocks if t <= blocked_until_s + 1e-6]
        left, right = self.feet["left"], self.feet["right"]
        return overlay_state(self.graph, names, waypoints, blocked, record, self.footholds, self.midpoint_xy,
                             _yaw(left, right), (left.z_m + right.z_m) / 2, text)

    def title(self, recorder: VideoRecorder) -> None:
        """The title card: the world, its first route and the options."""
        lines = title_lines(self.world.name, self.options, self.world.description)
        recorder.card(self.state(None, 0, ""), lines, recorder.config.title_s)

    def cycle(self, recorder: VideoRecorder, record: CycleRecord) -> None:
        """The frames of one cycle: world events due at its start, then the step (or the held stance)."""
        self.events.apply_due(self._previous_s)  # the live run applies due events at the start of each cycle
        self._previous_s = record.sim_time_s
        text = hud_text(record.step, record.sim_time_s, record.state)
        n = recorder.config.frames_per_step
        poses = []
        if record.executed is not None:
            to = _foothold(record.executed)
            stance = self.feet["right" if to.side == "left" else "left"]
            poses = self.biped.step_poses(stance, self.feet[to.side], to, None, n, lift_m=record.swing_lift_m)
            self.biped.apply(poses[-1])
            self.feet[to.side] = to
            self.footholds.append(list(record.executed))
        if not poses:
            for _ in range(n):
                recorder.frame(self.state(record, record.route_index, text))
        for pose in poses:
            self.biped.apply(pose)
            recorder.frame(self.state(record, record.route_index, text))

    def end(self, recorder: VideoRecorder, report: dict[str, Any]) -> None:
        """The end card: outcome, steps, path length and replans of the finished ``report``."""
        last = max(0, len(self.routes) - 1)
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
