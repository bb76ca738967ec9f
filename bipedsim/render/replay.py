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
from bipedsim.world.events import EventPlayer
from bipedsim.world.scene import BuildingScene
from bipedsim.world.spec import World, load_world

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
    """A recorded run re-enacted in a PyBullet client: the scene, the biped and the report's per-cycle data.

    Create it after the renderer and the recorder (:meth:`VideoRecorder.check`) are open on ``client``, as
    the live run does, so the scene's bodies are created in the same order.

    Args:
        run: the recorded run.
        client: the PyBullet client to build the scene in.
    """

    def __init__(self, run: RecordedRun, client: int) -> None:
        self.run = run
        r = run.report
        self.scene = BuildingScene.create(run.world, client)
        robot = load_robot(r["options"].get("robot", "biped"))
        self.biped = KinematicBiped(self.scene.client, robot)
        self.feet = {"left": _foothold(r["start_footholds"][0]), "right": _foothold(r["start_footholds"][1])}
        self.biped.set_stance(self.feet["left"], self.feet["right"])
        self.events = EventPlayer(run.world.events, self.scene)
        self.footholds: list[list[Any]] = []
        self._blocks = [(float(e["sim_time_s"]), e["edge"]) for e in r.get("escalations", [])
                        if e.get("kind") == "block_edge"]
        self._waypoints = r.get("route_waypoints_xy") or []
        if not self._waypoints:
            log.info("%s has no route_waypoints_xy (an older report): start/goal links drawn approximately",
                     run.path)

    def _route(self, index: int) -> tuple[list[str], list[Any]]:
        r = self.run.report
        names = list(r["routes"][index])
        if index < len(self._waypoints):
            return names, list(self._waypoints[index])
        vertices = dict(r["graph"]["vertices"])
        vertices.setdefault("start", list(self.midpoint_xy))
        vertices.setdefault("goal", r.get("goal_xy") or list(self.midpoint_xy))
        return names, [vertices[n] for n in names]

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
        blocked = [edge for t, edge in self._blocks if t <= blocked_until_s + 1e-6]
        left, right = self.feet["left"], self.feet["right"]
        return overlay_state(self.run.report["graph"], names, waypoints, blocked, record, self.footholds,
                             self.midpoint_xy, _yaw(left, right), (left.z_m + right.z_m) / 2, text)

    def play(self, recorder: VideoRecorder, frames_per_step: int,
             on_cycle: Callable[[int, int], None] | None = None) -> None:
        """Write the title card, every cycle's frames and the end card to ``recorder``.

        Args:
            recorder: an open, checked recorder on this replay's client.
            frames_per_step: frames per cycle (the biped's poses along its step).
            on_cycle: called after each cycle with (cycles done, frames written), e.g. for a progress bar.
        """
        run = self.run
        title = title_lines(run.world.name, run.report["options"], run.world.description)
        recorder.card(self.state(None, 0, ""), title, recorder.config.title_s)
        previous_s = 0.0
        for i, record in enumerate(run.cycles):
            self.events.apply_due(previous_s)  # the live run applies due events at the start of each cycle
            previous_s = record.sim_time_s
            text = hud_text(record.step, record.sim_time_s, record.state)
            poses = []
            if record.executed is not None:
                to = _foothold(record.executed)
                side = to.side
                stance = self.feet["right" if side == "left" else "left"]
                poses = self.biped.step_poses(stance, self.feet[side], to, None, frames_per_step,
                                              lift_m=record.swing_lift_m)
                self.biped.apply(poses[-1])
                self.feet[side] = to
                self.footholds.append(list(record.executed))
            if not poses:
                for _ in range(frames_per_step):
                    recorder.frame(self.state(record, record.route_index, text))
            for pose in poses:
                self.biped.apply(pose)
                recorder.frame(self.state(record, record.route_index, text))
            if on_cycle is not None:
                on_cycle(i + 1, recorder.frames_written)
        last = max(0, len(run.report["routes"]) - 1)
        recorder.card(self.state(None, last, "", math.inf), end_lines(run.report), recorder.config.end_s)
