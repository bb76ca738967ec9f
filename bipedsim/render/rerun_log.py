"""A run as a Rerun recording (``.rrd``): scrub through it on a timeline in the Rerun viewer.

:class:`RerunLog` is an executive observer (like the video) that needs the optional extra
``pip install 'bipedsim[rerun]'`` (the ``rerun-sdk`` package). Every cycle is logged on two timelines: ``step``
(the steps taken, a sequence) and ``sim_time`` (simulated time). Entities, all in the world frame [m] (z up):

- ``world/walls`` (boxes), ``world/graph`` (edges, vertices with names), ``world/start``, ``world/goal``
  (the goal again when an event moves it): the floor plan;
- ``map/sensed``: the sensed height map as a grid map on the floor, in the figures' terrain colours (unknown
  cells transparent, cells taller than the terrain scale grey); logged when it changed and at least
  ``map_every`` cycles after the last one, and at the end, so the file stays small;
- ``robot/pelvis``: the pelvis pose (a transform; ``robot/pelvis/body`` is a box in it), every pose the step
  produced; ``robot/feet``: the two soles standing;
- ``plan/footholds`` (boxes), ``plan/path`` (one line strip per foot), ``plan/subgoal``: the cycle's plan;
- ``footholds/executed``: every foothold stepped to so far (the executed colours);
- ``route/current`` (line strip), ``route/blocked`` (the blocked stretches, red): the route tier;
- ``events``: a text log of escalations, the world's events, state changes and the end of the run;
- ``stats/expansions``, ``stats/distance_to_goal_m``: scalars per cycle.

Left and right feet, planned and executed, route and blocked use :mod:`bipedsim.render.style`. The file is
written to a temporary name beside the target and renamed when the log closes (a reader never sees half a
recording); a log closed after an error leaves nothing.

Usage from Python (``bipedsim run WORLD --rerun FILE.rrd`` does the same)::

    with RerunLog("runs/trap.rrd") as rerun_log:
        report = bipedsim.run(bipedsim.load_world("trap"), observers=[rerun_log])
"""

from __future__ import annotations

import logging
import math
import os
import tempfile
from pathlib import Path
from types import ModuleType, TracebackType
from typing import Any

import numpy as np
from matplotlib import colormaps
from scipy.spatial.transform import Rotation

from bipedsim.atomic import default_file_mode
from bipedsim.errors import OptionsError
from bipedsim.execution.report import CycleRecord, foothold_of
from bipedsim.render import style
from bipedsim.robot.biped import BipedPose
from bipedsim.sensing.heightmap import SIDE, SURFACE

log = logging.getLogger(__name__)

#: How to get the extra, in the error when it is missing.
INSTALL_HINT = "pip install 'bipedsim[rerun]' (or pip install rerun-sdk)"
#: The application id of the recordings (the viewer groups recordings by it).
APPLICATION_ID = "bipedsim"
#: Least cycles between two logs of the height map.
MAP_EVERY_CYCLES = 10
#: Thickness of a logged sole box [m].
SOLE_THICKNESS_M = 0.02
#: The pelvis box: length, width, height [m].
PELVIS_BOX_M = (0.12, 0.22, 0.10)


def import_rerun() -> ModuleType:
    """The ``rerun`` module of ``rerun-sdk``.

    Raises:
        OptionsError: rerun-sdk is not installed (the message says how to install it).
    """
    try:
        import rerun
    except ImportError:
        raise OptionsError(f"--rerun needs the Rerun SDK, which is not installed: {INSTALL_HINT}") from None
    return rerun


def _rgba8(rgb: tuple[float, float, float], alpha: float = 1.0) -> list[int]:
    return [int(round(255 * c)) for c in style.rgba(rgb, alpha)]


def _quat_xyzw(yaw_rad: float, pitch_rad: float = 0.0, roll_rad: float = 0.0) -> list[float]:
    """Quaternion (x, y, z, w) of ``Rz(yaw) @ Ry(pitch) @ Rx(roll)`` (the sole frame of a foot pose)."""
    return [float(q) for q in Rotation.from_euler("ZYX", [yaw_rad, pitch_rad, roll_rad]).as_quat()]


def sole_boxes(footholds: list[Any], length_m: float, width_m: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Boxes of sole rectangles: centres (n, 3) [m] (the box on the sole), half sizes (n, 3) [m] and
    quaternions (n, 4) (x, y, z, w) of the sole frames, all float32 in the world frame."""
    if not footholds:
        empty = np.zeros((0, 3), np.float32)
        return empty, empty, np.zeros((0, 4), np.float32)
    f = np.array([[h.x_m, h.y_m, h.z_m, h.yaw_rad, h.pitch_rad, h.roll_rad] for h in footholds], np.float64)
    centres = f[:, :3] + [0.0, 0.0, SOLE_THICKNESS_M / 2]
    halves = np.tile([length_m / 2, width_m / 2, SOLE_THICKNESS_M / 2], (len(footholds), 1))
    quats = Rotation.from_euler("ZYX", f[:, 3:6]).as_quat()
    return centres.astype(np.float32), halves.astype(np.float32), quats.astype(np.float32)


def height_map_rgba(heights_m: np.ndarray, state: np.ndarray) -> np.ndarray:
    """The sensed map in the figures' colours, as the grid map's pixels.

    Args:
        heights_m: (ny, nx) float heights [m].
        state: (ny, nx) uint8 cell states (unknown, surface, side).

    Returns:
        (ny, nx, 4) uint8 RGBA: surface cells in :data:`style.HEIGHT_CMAP` scaled to the terrain, those taller
        than the scale grey, cells seen only from the side pink, unknown cells transparent. Row ``iy`` is cell
        row ``iy``.
    """
    h = np.asarray(heights_m, dtype=np.float64)
    surface = state == SURFACE
    top_m = style.terrain_top_m(h[surface])
    rgba = (colormaps[style.HEIGHT_CMAP](np.clip(h / top_m, 0.0, 1.0)) * 255).astype(np.uint8)
    rgba[surface & (h > style.TERRAIN_CEILING_M)] = _rgba8(style.TALL)
    rgba[state == SIDE] = _rgba8(style.SIDE_HIT)
    rgba[~surface & (state != SIDE), 3] = 0
    return rgba


class RerunLog:
    """Executive observer writing the run to ``path`` (a ``.rrd`` file), atomically when closed.

    Args:
        path: the recording to write.
        map_every: least cycles between two logs of the height map.

    Raises:
        OptionsError: rerun-sdk is not installed.
    """

    def __init__(self, path: str | Path, map_every: int = MAP_EVERY_CYCLES) -> None:
        self.rr = import_rerun()
        self.path = Path(path)
        self.map_every = max(1, int(map_every))
        self.path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(prefix=f".{self.path.stem}.", suffix=".rrd", dir=self.path.parent)
        os.close(fd)
        self._tmp = Path(tmp)
        rr = self.rr
        self.stream = rr.RecordingStream(APPLICATION_ID)
        self.stream.set_log_time_enabled(False)  # only the run's own timelines: step and sim_time
        self.stream.save(str(self._tmp))
        self.cycles_logged = 0
        self.map_logs = 0
        self._started = False
        self._closed = False
        self._ex: Any = None
        self._map_version = -1
        self._map_cycle = -self.map_every
        self._routes = 0
        self._escalations = 0
        self._events = 0
        self._blocked: tuple[tuple[float, ...], ...] = ()
        self._goal: tuple[float, float] | None = None
        self._state: str | None = None
        self._executed = [np.zeros((0, 3), np.float32), np.zeros((0, 3), np.float32), np.zeros((0, 4), np.float32)]
        self._executed_colours: list[list[int]] = []

    # -- the timeline ------------------------------------------------------------------------------------
    def _at(self, step: int, sim_time_s: float) -> None:
        self.stream.set_time("step", sequence=int(step))
        self.stream.set_time("sim_time", duration=float(sim_time_s))

    def _text(self, text: str, level: str = "INFO") -> None:
        self.stream.log("events", self.rr.TextLog(text, level=level))

    # -- once, before the first cycle ---------------------------------------------------------------------
    def _log_world(self, ex: Any) -> None:
        rr, s = self.rr, self.stream
        world = ex.world
        s.log("/", rr.ViewCoordinates.RIGHT_HAND_Z_UP, static=True)
        if world.walls:
            centers, halves, quats = [], [], []
            for w in world.walls:
                (x0, y0), (x1, y1) = w.start_xy, w.end_xy
                length = math.hypot(x1 - x0, y1 - y0) + (w.thickness_m if w.extend_ends else 0.0)
                centers.append([(x0 + x1) / 2, (y0 + y1) / 2, w.height_m / 2])
                halves.append([length / 2, w.thickness_m / 2, w.height_m / 2])
                quats.append(_quat_xyzw(math.atan2(y1 - y0, x1 - x0)))
            s.log("world/walls", rr.Boxes3D(centers=centers, half_sizes=halves, quaternions=quats,
                                            colors=_rgba8(style.WALL)), static=True)
        graph = ex.routes.graph
        names = list(graph.names)
        if names:
            s.log("world/graph", rr.LineStrips3D(
                [[[*graph.position(u), 0.01], [*graph.position(v), 0.01]] for u, v in graph.edges()],
                colors=_rgba8(style.GRAPH), radii=0.01), static=True)
            s.log("world/graph/vertices", rr.Points3D([[*graph.position(n), 0.01] for n in names], labels=names,
                                                      colors=_rgba8(style.GRAPH), radii=0.04), static=True)
        start = ex.report.start_footholds
        mid = [(start[0][0] + start[1][0]) / 2, (start[0][1] + start[1][1]) / 2, 0.02]
        s.log("world/start", rr.Points3D([mid], colors=_rgba8(style.START), radii=0.08, labels=["start"]),
              static=True)
        self._text(f"{world.name}: {world.description}" if world.description else world.name)

    # -- every cycle --------------------------------------------------------------------------------------
    def __call__(self, ex: Any, record: CycleRecord, poses: list[BipedPose]) -> None:
        self._ex = ex
        if not self._started:
            self._started = True
            self._at(0, 0.0)
            self._log_world(ex)
        self._at(record.step, record.sim_time_s)
        self._log_news(ex)
        self._log_goal(ex.goal_xy)
        self._log_map(ex)
        self._log_robot(ex, record, poses)
        self._log_plan(ex, record)
        if record.state != self._state:
            level = "WARN" if record.state != "walking" else "INFO"
            self._text(f"step {record.step}: {record.state}", level=level)
            self._state = record.state
        rr = self.rr
        self.stream.log("stats/expansions", rr.Scalars(float(record.expansions)))
        self.stream.log("stats/distance_to_goal_m", rr.Scalars(float(math.dist(ex.midpoint_xy, ex.goal_xy))))
        self.cycles_logged += 1

    def _log_news(self, ex: Any) -> None:
        """New routes, escalations and world events since the last cycle; the blocked stretches if they changed."""
        rr, s, r = self.rr, self.stream, ex.report
        for waypoints in r.route_waypoints_xy[self._routes:]:
            s.log("route/current", rr.LineStrips3D([[[x, y, 0.03] for x, y in waypoints]],
                                                   colors=_rgba8(style.ROUTE), radii=0.03))
            self._text(f"route {len(r.routes)}: {' - '.join(r.routes[-1])}")
        self._routes = len(r.route_waypoints_xy)
        for e in r.escalations[self._escalations:]:
            data = {k: v for k, v in e.items() if k not in ("step", "sim_time_s", "kind")}
            self._text(f"step {e['step']}: {e['kind']} {data}" if data else f"step {e['step']}: {e['kind']}",
                       level="WARN")
        self._escalations = len(r.escalations)
        for e in r.events[self._events:]:
            self._text(f"world event: {e}")
        self._events = len(r.events)
        blocked = tuple(tuple(float(c) for xy in b.stretch_xy for c in xy)
                        for b in ex.routes.blocked_edges(ex.sim_time_s) if b.stretch_xy is not None)
        if blocked != self._blocked:
            if blocked:
                s.log("route/blocked", rr.LineStrips3D([[[b[0], b[1], 0.04], [b[2], b[3], 0.04]] for b in blocked],
                                                       colors=_rgba8(style.BLOCKED), radii=0.06))
            else:
                s.log("route/blocked", rr.Clear(recursive=False))
            self._blocked = blocked

    def _log_goal(self, goal_xy: tuple[float, float]) -> None:
        goal = (float(goal_xy[0]), float(goal_xy[1]))
        if goal != self._goal:
            self.stream.log("world/goal", self.rr.Points3D([[*goal, 0.02]], colors=_rgba8(style.GOAL), radii=0.1,
                                                           labels=["goal"]))
            self._goal = goal

    def _log_map(self, ex: Any, force: bool = False) -> None:
        if ex.map is None or ex.map.version == self._map_version:
            return
        if not force and self.cycles_logged - self._map_cycle < self.map_every:
            return
        hm = ex.map.overview()  # a tiled map: a dense copy of its allocated tiles, pooled when very large
        if hm is None:
            return
        seen_rows, seen_cols = np.flatnonzero(hm.seen.any(axis=1)), np.flatnonzero(hm.seen.any(axis=0))
        if not seen_rows.size:
            return
        # cropped to the cells seen so far, which keeps the recording small while the map fills in
        iy0, iy1, ix0, ix1 = seen_rows[0], seen_rows[-1] + 1, seen_cols[0], seen_cols[-1] + 1
        rgba = height_map_rgba(hm.heights_m[iy0:iy1, ix0:ix1], hm.state[iy0:iy1, ix0:ix1])
        rgba = np.ascontiguousarray(rgba[::-1])  # a grid map's first pixel row is its top edge (largest y)
        rr, cell = self.rr, float(hm.cell_size_m)
        self.stream.log("map/sensed", rr.GridMap(
            data=rgba.tobytes(), format=rr.components.ImageFormat(width=int(ix1 - ix0), height=int(iy1 - iy0),
                                                                 color_model="RGBA", channel_datatype="U8"),
            cell_size=cell, translation=[float(hm.origin_xy[0]) + ix0 * cell, float(hm.origin_xy[1]) + iy0 * cell,
                                         0.0]))
        self._map_version = hm.version
        self._map_cycle = self.cycles_logged
        self.map_logs += 1

    def _sole_boxes(self, ex: Any, footholds: list[Any], colours: list[list[int]]) -> Any:
        centres, halves, quats = sole_boxes(footholds, ex.robot.foot_length_m, ex.robot.foot_width_m)
        return self.rr.Boxes3D(centers=centres, half_sizes=halves, quaternions=quats, colors=colours)

    def _log_robot(self, ex: Any, record: CycleRecord, poses: list[BipedPose]) -> None:
        rr, s = self.rr, self.stream
        if not self.cycles_logged:
            s.log("robot/pelvis/body", rr.Boxes3D(half_sizes=[[d / 2 for d in PELVIS_BOX_M]],
                                                  colors=_rgba8(style.GRAPH)), static=True)
        step_s = ex.options.step_duration_s
        for pose in poses:
            s.set_time("sim_time", duration=float(record.sim_time_s - step_s * (1.0 - pose.phase)))
            s.log("robot/pelvis", rr.Transform3D(translation=[float(c) for c in pose.position_pelvis_in_world],
                                                 quaternion=rr.Quaternion(xyzw=_quat_xyzw(pose.yaw_pelvis_rad))))
        s.set_time("sim_time", duration=float(record.sim_time_s))
        feet = [ex.stance.left, ex.stance.right]
        s.log("robot/feet", self._sole_boxes(ex, feet, [_rgba8(style.foot_colour(f.side, executed=True))
                                                        for f in feet]))
        if record.executed is not None:
            f = foothold_of(record.executed)
            centre, half, quat = sole_boxes([f], ex.robot.foot_length_m, ex.robot.foot_width_m)
            self._executed = [np.concatenate([a, b]) for a, b in zip(self._executed, (centre, half, quat),
                                                                          strict=True)]
            self._executed_colours.append(_rgba8(style.foot_colour(f.side, executed=True)))
            centres, halves, quats = self._executed
            s.log("footholds/executed", rr.Boxes3D(centers=centres, half_sizes=halves, quaternions=quats,
                                                   colors=np.array(self._executed_colours, np.uint8)))

    def _log_plan(self, ex: Any, record: CycleRecord) -> None:
        rr, s = self.rr, self.stream
        plan = ex.plan
        footholds = list(plan.footholds) if plan is not None else []
        if footholds:
            colours = [_rgba8(style.foot_colour(f.side, partial=record.partial)) for f in footholds]
            s.log("plan/footholds", self._sole_boxes(ex, footholds, colours))
            strips, strip_colours = [], []
            for side in ("left", "right"):
                pts = [[f.x_m, f.y_m, f.z_m + SOLE_THICKNESS_M] for f in footholds if f.side == side]
                if len(pts) >= 2:
                    strips.append(pts)
                    strip_colours.append(_rgba8(style.foot_colour(side)))
            if strips:
                s.log("plan/path", rr.LineStrips3D(strips, colors=strip_colours, radii=0.01))
            else:
                s.log("plan/path", rr.Clear(recursive=False))
        else:
            s.log("plan/footholds", rr.Clear(recursive=False))
            s.log("plan/path", rr.Clear(recursive=False))
        sx, sy = record.subgoal_xy
        s.log("plan/subgoal", rr.Points3D([[sx, sy, 0.03]], colors=_rgba8(style.SUBGOAL), radii=0.06))

    # -- the end -----------------------------------------------------------------------------------------
    def close(self) -> Path:
        """Log the end of the run and the final map, flush, and rename the recording onto ``path``."""
        if self._closed:
            return self.path
        ex = self._ex
        if ex is not None:
            self._at(ex.step, ex.sim_time_s)
            self._log_news(ex)
            self._log_map(ex, force=True)
            r = ex.report
            outcome = "reached the goal" if r.reached_goal else f"did not reach the goal ({r.failure})"
            self._text(f"step {ex.step}: {outcome}", level="INFO" if r.reached_goal else "WARN")
        self.stream.flush()
        self.stream.disconnect()
        self._closed = True
        os.chmod(self._tmp, default_file_mode())
        os.replace(self._tmp, self.path)
        log.info("Rerun recording %s: %d cycles, %d height maps", self.path, self.cycles_logged, self.map_logs)
        return self.path

    def discard(self) -> None:
        """Stop logging and remove the unfinished recording."""
        if not self._closed:
            self.stream.disconnect()
            self._closed = True
        self._tmp.unlink(missing_ok=True)

    def __enter__(self) -> RerunLog:
        return self

    def __exit__(self, exc_type: type[BaseException] | None, exc: BaseException | None,
                 tb: TracebackType | None) -> None:
        if exc_type is None:
            self.close()
        else:
            self.discard()
