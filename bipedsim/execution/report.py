"""The run report: everything a run did, JSON-ready, written atomically, and read back typed.

Writing: the executive fills a :class:`RunReport` as the run goes (one :class:`CycleRecord` per step cycle)
and writes :meth:`RunReport.to_dict` as ``report.json``. Per-cycle records (``cycles``) hold what a video needs
to be re-rendered later without replanning: the plan shown, the subgoal, the route index and the state text of
every step. Footholds are stored as rows ``[x, y, z, yaw, side]`` in the world frame [m, rad].

Reading: :meth:`RunReport.load` (a file or a run folder) and :meth:`RunReport.from_dict` validate a report and
raise :class:`~bipedsim.errors.ReportError` naming the file and the key of what is missing or malformed.
Reports written before a field was added still load (the field takes its default). The accessors give typed
views of the stored rows: footholds as :class:`~bipedsim.planning.footsteps.Foothold` records, the feet
midpoints, the route polylines, the route graph, escalations and world events as records.
:class:`ReportSummary` reads just the outcome fields of a report dict whose bulky parts may have been dropped
(sweep and scenario tables).
"""

from __future__ import annotations

import dataclasses
import json
import math
from collections.abc import Iterator, Mapping, Sequence
from dataclasses import asdict, dataclass, field, fields
from pathlib import Path
from typing import Any

import numpy as np

from bipedsim.atomic import atomic_path
from bipedsim.errors import ReportError
from bipedsim.planning.footsteps import Foothold

#: Keys every report of ``bipedsim run`` holds, in the order they are checked.
REQUIRED_KEYS = ("world", "start_footholds", "footholds", "routes", "graph", "options", "cycles", "seed")

#: A foothold as the report stores it: ``[x, y, z, yaw, side]`` [m, rad], with ``pitch, roll`` [rad] appended
#: for a sole tilted on a slope.
FootholdRow = list[Any]


def timing_summary(values_s: list[float]) -> dict[str, float]:
    """Median, 95th percentile and maximum of durations, in milliseconds."""
    if not values_s:
        return {"median": 0.0, "p95": 0.0, "max": 0.0}
    ms = np.asarray(values_s) * 1e3
    return {"median": round(float(np.median(ms)), 3), "p95": round(float(np.percentile(ms, 95)), 3),
            "max": round(float(ms.max()), 3)}


# -- footholds, midpoints, lengths ---------------------------------------------------------------------------
def foothold_of(value: Foothold | Sequence[Any]) -> Foothold:
    """A foothold record from a report row ``[x, y, z, yaw, side]`` or ``[x, y, z, yaw, side, pitch, roll]``
    (a record is returned as it is).

    Raises:
        ValueError: not five or seven values, a value that is not a finite number, or a side other than
            left/right.
    """
    if isinstance(value, Foothold):
        return value
    if isinstance(value, str | bytes) or not isinstance(value, Sequence) or len(value) not in (5, 7):
        raise ValueError(f"expected [x, y, z, yaw, side] or [x, y, z, yaw, side, pitch, roll], got {_short(value)}")
    side = value[4]
    if side not in ("left", "right"):
        raise ValueError(f"side must be 'left' or 'right', got {side!r}")
    x, y, z, yaw = (_finite(v) for v in value[:4])
    pitch, roll = (_finite(v) for v in value[5:]) if len(value) == 7 else (0.0, 0.0)
    return Foothold(x, y, z, yaw, side, pitch_rad=pitch, roll_rad=roll)


def _finite(value: Any) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value):
        raise ValueError(f"expected a finite number, got {_short(value)}")
    return float(value)


def foot_midpoints_xy(start_footholds: Sequence[Foothold | Sequence[Any]],
                      footholds: Sequence[Foothold | Sequence[Any]]) -> np.ndarray:
    """Midpoints between the feet: the start stance's, then after every step.

    Args:
        start_footholds: the start stance, left foot then right foot (records or report rows).
        footholds: the footholds stepped to, in order (records or report rows).

    Returns:
        (len(footholds) + 1, 2) float64 [m].
    """
    left, right = (foothold_of(f) for f in start_footholds)
    feet = {"left": left, "right": right}
    out = [((left.x_m + right.x_m) / 2, (left.y_m + right.y_m) / 2)]
    for row in footholds:
        f = foothold_of(row)
        feet[f.side] = f
        out.append(((feet["left"].x_m + feet["right"].x_m) / 2, (feet["left"].y_m + feet["right"].y_m) / 2))
    return np.asarray(out, dtype=np.float64)


def polyline_length_m(xy: np.ndarray | Sequence[Sequence[float]]) -> float:
    """Length of a polyline, the sum of its segments' lengths [m].

    Args:
        xy: (n, 2) positions [m].
    """
    pts = np.asarray(xy, dtype=np.float64).reshape(-1, 2).tolist()
    return float(sum(math.dist(a, b) for a, b in zip(pts, pts[1:], strict=False)))


def option_value(options: Mapping[str, Any], path: str, default: Any = None) -> Any:
    """A value of a run's options as stored in its report, by dotted path (``footsteps.budget_s``).

    Returns:
        The value, or ``default`` when a key on the path is missing.
    """
    node: Any = options
    for key in path.split("."):
        if not isinstance(node, Mapping) or key not in node:
            return default
        node = node[key]
    return node


# -- typed records --------------------------------------------------------------------------------------------
@dataclass(frozen=True, eq=False)
class RouteRecord:
    """One route the run planned.

    Attributes:
        vertices: the names along it (``start`` and ``goal`` are the pseudo-vertices where it was planned from
            and the goal; links may add waypoints of other names).
        waypoints_xy: (len(vertices), 2) float64 positions [m].
        recorded: whether the positions are the recorded ones; False for reports older than
            ``route_waypoints_xy``, whose positions come from the graph's vertices with ``start`` at the run's
            start and ``goal`` at its goal (vertices of unknown position are left out of ``vertices`` too).
    """

    vertices: tuple[str, ...]
    waypoints_xy: np.ndarray
    recorded: bool


@dataclass(frozen=True)
class RouteGraphRecord:
    """The route graph a run started with.

    Attributes:
        vertices_xy: vertex name -> position [m].
        edges: the edges, as vertex-name pairs.
    """

    vertices_xy: Mapping[str, tuple[float, float]]
    edges: tuple[tuple[str, str], ...]


@dataclass(frozen=True)
class EscalationRecord:
    """One escalation of the run (a look-around, a longer search, a blocked edge, a replan, ...).

    Attributes:
        step: the step it was made at.
        sim_time_s: simulated time then [s].
        kind: ``look_around``, ``longer_search``, ``block_edge``, ``replan``, ``goal_change``, ``block_expired``.
        data: the kind's own fields (``edge``, ``instead_of`` (the edge a block could not close), ``route``, ``why``,
            ``budget_factor``, ...).
    """

    step: int
    sim_time_s: float
    kind: str
    data: Mapping[str, Any]

    @property
    def edge(self) -> tuple[str, str] | None:
        """The edge of a ``block_edge`` escalation (None for other kinds)."""
        edge = self.data.get("edge")
        return (str(edge[0]), str(edge[1])) if self.kind == "block_edge" and edge is not None else None


@dataclass(frozen=True)
class EventRecord:
    """A world event the run applied.

    Attributes:
        at_s: when the world file schedules it [s].
        applied_at_s: simulated time it was applied at [s].
        kind: the event kind.
        data: the event's own fields.
    """

    at_s: float
    applied_at_s: float
    kind: str
    data: Mapping[str, Any]


@dataclass
class CycleRecord:
    """One step cycle.

    Attributes:
        step: 1-based step number.
        sim_time_s: simulated time at the end of the cycle [s].
        state: ``walking``, ``looking around``, ``longer search``, ``replanning: edge X-Y blocked``,
            ``goal reached`` or ``failed: REASON``.
        status: footstep plan status.
        partial: whether the plan shown was partial.
        plan: the plan's footholds ``[[x, y, z, yaw, side], ...]``.
        executed: the foothold stepped to this cycle (None when no step was taken).
        subgoal_xy: the subgoal planned towards.
        route_index: index into ``RunReport.routes`` of the route followed.
        expansions: footstep search expansions this cycle.
        swing_lift_m: the swing foot's lift of the step taken [m] (None: no step; lets a video of the run be
            re-rendered with the same swing arcs without the sensed map).
        look_around_scans: extra scans the head panned for before planning this cycle (0: none).
        epsilon: the suboptimality bound of this cycle's complete plan (``FootstepPlan.epsilon``; None: a
            partial plan, or a report written before the bound was recorded).
    """

    step: int
    sim_time_s: float
    state: str
    status: str
    partial: bool
    plan: list[list[Any]]
    executed: list[Any] | None
    subgoal_xy: list[float]
    route_index: int
    expansions: int
    swing_lift_m: float | None = None
    look_around_scans: int = 0
    epsilon: float | None = None

    def to_dict(self) -> dict[str, Any]:
        """The cycle's JSON form (as in :meth:`RunReport.to_dict`: no ``epsilon`` key when it is None)."""
        d = asdict(self)
        if d.get("epsilon") is None:
            d.pop("epsilon", None)
        return d

    def plan_footholds(self) -> tuple[Foothold, ...]:
        """The plan shown this cycle, as foothold records."""
        return tuple(foothold_of(f) for f in self.plan)

    def executed_foothold(self) -> Foothold | None:
        """The foothold stepped to this cycle, None when no step was taken."""
        return foothold_of(self.executed) if self.executed is not None else None

    @property
    def subgoal_position_xy(self) -> tuple[float, float]:
        """The subgoal planned towards [m]."""
        return (float(self.subgoal_xy[0]), float(self.subgoal_xy[1]))

    @classmethod
    def from_dict(cls, d: Any, source: str = "report", key: str = "cycle") -> CycleRecord:
        """A cycle record from its JSON form (unknown keys are ignored; later fields may be missing).

        Raises:
            ReportError: not an object, a field missing or of the wrong type (named ``KEY.FIELD``).
        """
        r = _Reader(source)
        obj = r.mapping(d, key)
        for name in ("step", "sim_time_s", "state", "status", "partial", "plan", "executed", "subgoal_xy",
                     "route_index", "expansions"):
            r.require(obj, name, key)
        k = f"{key}."
        executed = obj["executed"]
        if executed is not None:
            r.foothold_row(executed, k + "executed")
        lift = obj.get("swing_lift_m")
        eps = obj.get("epsilon")
        return cls(step=r.integer(obj["step"], k + "step"), sim_time_s=r.number(obj["sim_time_s"], k + "sim_time_s"),
                   state=r.string(obj["state"], k + "state"), status=r.string(obj["status"], k + "status"),
                   partial=r.boolean(obj["partial"], k + "partial"),
                   plan=r.foothold_rows(obj["plan"], k + "plan"), executed=executed,
                   subgoal_xy=r.xy(obj["subgoal_xy"], k + "subgoal_xy"),
                   route_index=r.integer(obj["route_index"], k + "route_index"),
                   expansions=r.integer(obj["expansions"], k + "expansions"),
                   swing_lift_m=None if lift is None else r.number(lift, k + "swing_lift_m"),
                   look_around_scans=r.integer(obj.get("look_around_scans", 0), k + "look_around_scans"),
                   epsilon=None if eps is None else r.number(eps, k + "epsilon"))


@dataclass
class RunReport:
    """What a run did (docs/manual/step_cycle.md describes the fields)."""

    world: str
    seed: int
    reached_goal: bool = False
    failure: str | None = None
    steps: int = 0
    path_length_m: float = 0.0
    footholds: list[list[Any]] = field(default_factory=list)
    start_footholds: list[list[Any]] = field(default_factory=list)
    routes: list[list[str]] = field(default_factory=list)
    route_waypoints_xy: list[list[list[float]]] = field(default_factory=list)
    route_lengths_m: list[float] = field(default_factory=list)
    replans: int = 0
    blocked_edges: list[list[str]] = field(default_factory=list)
    edge_history: list[dict[str, Any]] = field(default_factory=list)
    events: list[dict[str, Any]] = field(default_factory=list)
    escalations: list[dict[str, Any]] = field(default_factory=list)
    expansions: int = 0
    timing_ms: dict[str, dict[str, float]] = field(default_factory=dict)
    sim_time_s: float = 0.0
    wall_time_s: float = 0.0
    goal_xy: list[float] = field(default_factory=list)
    options: dict[str, Any] = field(default_factory=dict)
    graph: dict[str, Any] = field(default_factory=dict)
    cycles: list[CycleRecord] = field(default_factory=list)
    version: str = ""
    world_path: str = ""
    video: dict[str, Any] | None = None

    # -- writing -------------------------------------------------------------------------------------------
    def to_dict(self) -> dict[str, Any]:
        """The report's JSON form; a cycle without a suboptimality bound has no ``epsilon`` key (as before it
        was recorded)."""
        d = asdict(dataclasses.replace(self, cycles=[]))
        d["cycles"] = [c.to_dict() for c in self.cycles]
        if d["video"] is None:  # only runs with a video say how it went
            del d["video"]
        return d

    def without_timing(self) -> dict[str, Any]:
        """The report with wall-clock fields removed (for comparing runs)."""
        d = self.to_dict()
        d.pop("timing_ms", None)
        d.pop("wall_time_s", None)
        return d

    def write(self, path: str | Path) -> None:
        """Write the report as JSON, atomically: the text of ``json.dumps(self.to_dict(), indent=1)`` and a
        newline, encoded cycle by cycle (no dict of the whole report, nor its whole text, is held at once)."""
        with atomic_path(path) as tmp, open(tmp, "w", encoding="utf-8") as f:
            for chunk in self.json_chunks():
                f.write(chunk)

    def json_chunks(self) -> Iterator[str]:
        """Pieces of the report's JSON text (:meth:`write`); joined, they are ``json.dumps(self.to_dict(),
        indent=1) + "\\n"``."""
        head = dataclasses.replace(self, cycles=[]).to_dict()  # everything but the cycles: small
        yield "{"
        for i, (key, value) in enumerate(head.items()):
            yield ("," if i else "") + "\n " + json.dumps(key) + ": "
            if key != "cycles":
                yield _indented_json(value, 1)
            elif self.cycles:
                for j, cycle in enumerate(self.cycles):
                    yield ("[" if j == 0 else ",") + "\n  " + _indented_json(cycle.to_dict(), 2)
                yield "\n ]"
            else:
                yield "[]"
        yield "\n}\n"

    @property
    def exit_status(self) -> int:
        """0 when the goal was reached, 1 otherwise."""
        return 0 if self.reached_goal else 1

    # -- reading -------------------------------------------------------------------------------------------
    @classmethod
    def load(cls, path: str | Path) -> RunReport:
        """Read a report: ``RUN_DIR/report.json``, or a report file given directly.

        Raises:
            ReportError: nothing there, not readable, not JSON, or a field missing or malformed (the message
                names the file and the key).
        """
        given = Path(path)
        file = given / "report.json" if given.is_dir() else given
        if not given.exists():
            raise ReportError(str(given), "", "no such run folder or report file")
        if not file.is_file():
            raise ReportError(str(file), "", "no report.json in this folder (is it a bipedsim run folder?)")
        try:
            data = json.loads(file.read_text())
        except (OSError, UnicodeDecodeError) as exc:
            raise ReportError(str(file), "", f"cannot read ({exc})") from None
        except json.JSONDecodeError as exc:
            raise ReportError(str(file), "", f"not valid JSON ({exc.msg})", line=exc.lineno) from None
        except (ValueError, RecursionError):  # an integer of more than 4300 digits, nesting too deep
            raise ReportError(str(file), "", "not a valid report (a number too long or nesting too deep)") from None
        return cls.from_dict(data, source=str(file))

    @classmethod
    def from_dict(cls, d: Any, source: str = "report") -> RunReport:
        """A report from its JSON form (:meth:`to_dict`), validated.

        Keys the report type does not know are ignored; fields added after a report was written take their
        defaults (``route_waypoints_xy``, ``world_path``, ``events``, a cycle's ``swing_lift_m``, ...).

        Args:
            d: the report dict.
            source: where it came from (the file), for error messages.

        Raises:
            ReportError: not an object, a required key missing, or a field of the wrong shape or type.
        """
        r = _Reader(source)
        if not isinstance(d, Mapping):
            raise ReportError(source, "", "not a run report (expected a JSON object)")
        for key in REQUIRED_KEYS:
            r.require(d, key, "")
        routes = [r.string_list(v, f"routes[{i}]") for i, v in enumerate(r.sequence(d["routes"], "routes"))]
        waypoints = [[r.xy(p, f"route_waypoints_xy[{i}][{j}]")
                      for j, p in enumerate(r.sequence(w, f"route_waypoints_xy[{i}]"))]
                     for i, w in enumerate(r.sequence(d.get("route_waypoints_xy") or [], "route_waypoints_xy"))]
        if len(waypoints) > len(routes):
            raise ReportError(source, "route_waypoints_xy", f"{len(waypoints)} waypoint lists for {len(routes)} routes")
        for i, w in enumerate(waypoints):
            if len(w) != len(routes[i]):
                raise ReportError(source, f"route_waypoints_xy[{i}]",
                                  f"{len(w)} waypoints for the {len(routes[i])} vertices of routes[{i}]")
        start = r.foothold_rows(d["start_footholds"], "start_footholds")
        if [f[4] for f in start] != ["left", "right"]:
            raise ReportError(source, "start_footholds", "expected the left foot, then the right foot")
        cycles = [CycleRecord.from_dict(c, source, f"cycles[{i}]")
                  for i, c in enumerate(r.sequence(d["cycles"], "cycles"))]
        for i, c in enumerate(cycles):
            if not 0 <= c.route_index < len(routes):
                raise ReportError(source, f"cycles[{i}].route_index", f"{c.route_index} names no route "
                                  f"(the report has {len(routes)})")
        failure = d.get("failure")
        goal = d.get("goal_xy") or []
        report = cls(
            world=r.string(d["world"], "world"), seed=r.integer(d["seed"], "seed"),
            reached_goal=r.boolean(d.get("reached_goal", False), "reached_goal"),
            failure=None if failure is None else r.string(failure, "failure"),
            steps=r.integer(d.get("steps", 0), "steps"),
            path_length_m=r.number(d.get("path_length_m", 0.0), "path_length_m"),
            footholds=r.foothold_rows(d["footholds"], "footholds"), start_footholds=start,
            routes=routes, route_waypoints_xy=waypoints,
            route_lengths_m=[r.number(v, f"route_lengths_m[{i}]")
                             for i, v in enumerate(r.sequence(d.get("route_lengths_m", []), "route_lengths_m"))],
            replans=r.integer(d.get("replans", 0), "replans"),
            blocked_edges=[r.edge(e, f"blocked_edges[{i}]")
                           for i, e in enumerate(r.sequence(d.get("blocked_edges", []), "blocked_edges"))],
            edge_history=r.records(d.get("edge_history", []), "edge_history", ()),
            events=r.records(d.get("events", []), "events", ("at_s", "applied_at_s", "kind")),
            escalations=r.records(d.get("escalations", []), "escalations", ("step", "sim_time_s", "kind")),
            expansions=r.integer(d.get("expansions", 0), "expansions"),
            timing_ms=r.timing(d.get("timing_ms", {}), "timing_ms"),
            sim_time_s=r.number(d.get("sim_time_s", 0.0), "sim_time_s"),
            wall_time_s=r.number(d.get("wall_time_s", 0.0), "wall_time_s"),
            goal_xy=r.xy(goal, "goal_xy") if goal else [],
            options=_checked_options(r, d["options"]), graph=r.graph(d["graph"], "graph"),
            cycles=cycles, version=r.string(d.get("version", ""), "version"),
            world_path=r.string(d.get("world_path") or "", "world_path"),
            video=_video_outcome(r, d.get("video")))
        for i, e in enumerate(report.escalations):
            r.integer(e["step"], f"escalations[{i}].step")
            r.number(e["sim_time_s"], f"escalations[{i}].sim_time_s")
            r.string(e["kind"], f"escalations[{i}].kind")
            if e["kind"] == "block_edge":
                r.edge(e.get("edge"), f"escalations[{i}].edge")
        for i, e in enumerate(report.events):
            r.number(e["at_s"], f"events[{i}].at_s")
            r.number(e["applied_at_s"], f"events[{i}].applied_at_s")
            r.string(e["kind"], f"events[{i}].kind")
        return report

    @classmethod
    def coerce(cls, report: RunReport | Mapping[str, Any]) -> RunReport:
        """``report`` itself, or the report its dict form (:meth:`to_dict`) describes (see :meth:`from_dict`)."""
        return report if isinstance(report, RunReport) else cls.from_dict(report)

    # -- typed views -----------------------------------------------------------------------------------------
    def foothold_records(self) -> tuple[Foothold, ...]:
        """The footholds stepped to, in order."""
        return tuple(foothold_of(f) for f in self.footholds)

    def start_foothold_records(self) -> tuple[Foothold, Foothold]:
        """The start stance: the left foot, then the right foot."""
        left, right = (foothold_of(f) for f in self.start_footholds)
        return left, right

    def foot_midpoints_xy(self) -> np.ndarray:
        """Midpoints between the feet: the start stance's, then after every step.

        Returns:
            (steps + 1, 2) float64 [m].
        """
        return foot_midpoints_xy(self.start_footholds, self.footholds)

    def walked_length_m(self) -> float:
        """Length of the path of the feet midpoints [m] (``path_length_m`` is this, rounded to 0.1 mm)."""
        return polyline_length_m(self.foot_midpoints_xy())

    @property
    def start_xy(self) -> tuple[float, float]:
        """The start stance's feet midpoint [m]."""
        left, right = self.start_foothold_records()
        return ((left.x_m + right.x_m) / 2, (left.y_m + right.y_m) / 2)

    @property
    def goal_position_xy(self) -> tuple[float, float] | None:
        """The goal [m] (the last one when a world event moved it); None when not recorded."""
        return (float(self.goal_xy[0]), float(self.goal_xy[1])) if self.goal_xy else None

    def route_graph(self) -> RouteGraphRecord:
        """The route graph the run started with."""
        vertices = self.graph.get("vertices", {})
        return RouteGraphRecord(vertices_xy={str(n): (float(p[0]), float(p[1])) for n, p in vertices.items()},
                                edges=tuple((str(u), str(v)) for u, v in self.graph.get("edges", [])))

    def route_record(self, index: int) -> RouteRecord:
        """Route ``index`` (0: the first route; -1: the last) with its waypoints.

        Raises:
            IndexError: no such route.
        """
        names = self.routes[index]
        index = index % len(self.routes)
        if index < len(self.route_waypoints_xy):
            xy = np.asarray(self.route_waypoints_xy[index], dtype=np.float64).reshape(-1, 2)
            return RouteRecord(tuple(names), xy, recorded=True)
        named = dict(self.route_graph().vertices_xy)
        named["start"] = self.start_xy
        goal = self.goal_position_xy
        if goal is not None:
            named["goal"] = goal
        known = tuple(n for n in names if n in named)
        return RouteRecord(known, np.asarray([named[n] for n in known], dtype=np.float64).reshape(-1, 2),
                           recorded=False)

    def route_records(self) -> tuple[RouteRecord, ...]:
        """Every route planned, in order."""
        return tuple(self.route_record(i) for i in range(len(self.routes)))

    def route_polylines_xy(self) -> list[np.ndarray]:
        """The waypoints of every route, (k_i, 2) float64 each [m]."""
        return [r.waypoints_xy for r in self.route_records()]

    def blocked_edge_pairs(self) -> tuple[tuple[str, str], ...]:
        """The edges found blocked, in order."""
        return tuple((str(u), str(v)) for u, v in self.blocked_edges)

    def escalation_records(self) -> tuple[EscalationRecord, ...]:
        """The escalations, in order."""
        return tuple(EscalationRecord(int(e["step"]), float(e["sim_time_s"]), str(e["kind"]),
                                      {k: v for k, v in e.items() if k not in ("step", "sim_time_s", "kind")})
                     for e in self.escalations)

    def event_records(self) -> tuple[EventRecord, ...]:
        """The world events applied, in order."""
        return tuple(EventRecord(float(e["at_s"]), float(e["applied_at_s"]), str(e["kind"]),
                                 {k: v for k, v in e.items() if k not in ("at_s", "applied_at_s", "kind")})
                     for e in self.events)

    def option(self, path: str, default: Any = None) -> Any:
        """One of the run's options by dotted path (``footsteps.budget_expansions``), ``default`` if absent."""
        return option_value(self.options, path, default)

    def summary(self) -> ReportSummary:
        """The outcome fields."""
        return ReportSummary(reached_goal=self.reached_goal, failure=self.failure, steps=self.steps,
                             path_length_m=self.path_length_m, replans=self.replans, expansions=self.expansions,
                             wall_time_s=self.wall_time_s, timing_ms=self.timing_ms)


@dataclass(frozen=True)
class ReportSummary:
    """The outcome of a run, read from a report dict that may lack its bulky parts (sweep and scenario
    records keep reports without cycles or footholds; a field not there is None).

    Attributes:
        reached_goal, failure, steps, path_length_m, replans, expansions, wall_time_s: as in :class:`RunReport`.
        timing_ms: phase (``sense``, ``costtogo``, ``footstep``, ``cycle``) -> ``median``/``p95``/``max`` [ms].
    """

    reached_goal: bool | None = None
    failure: str | None = None
    steps: int | None = None
    path_length_m: float | None = None
    replans: int | None = None
    expansions: int | None = None
    wall_time_s: float | None = None
    timing_ms: Mapping[str, Mapping[str, float]] = field(default_factory=dict)

    @classmethod
    def from_dict(cls, d: Mapping[str, Any] | None) -> ReportSummary:
        """The summary of a report dict (None: no report, every field None)."""
        if d is None:
            return cls()
        return cls(**{f.name: d[f.name] for f in fields(cls) if f.name in d})

    def timing_stat_ms(self, phase: str, stat: str = "median") -> float | None:
        """A timing statistic of one phase [ms], None when not recorded."""
        return self.timing_ms.get(phase, {}).get(stat)

    def value(self, name: str) -> Any:
        """An outcome field by name (``reached_goal``, ``steps``, ...)."""
        return getattr(self, name)


# -- validation -------------------------------------------------------------------------------------------------
#: Suffixes of option names whose values are quantities (numbers, or null where an option allows it).
_QUANTITY_SUFFIXES = ("_m", "_s", "_rad", "_m2", "_factor", "_weight", "_penalty")


def _checked_options(r: _Reader, value: Any) -> dict[str, Any]:
    """The report's ``options``: a mapping whose quantities (``range_m``, ``budget_s``, ...) are numbers."""
    stack: list[tuple[Mapping[str, Any], str]] = [(r.mapping(value, "options"), "options")]
    while stack:
        node, key = stack.pop()
        for k, v in node.items():
            child = f"{key}.{k}"
            if isinstance(v, Mapping):
                stack.append((v, child))
            elif isinstance(k, str) and k.endswith(_QUANTITY_SUFFIXES) and v is not None:
                items = v if isinstance(v, list) else [v]
                for item in items:
                    r.number(item, child)
    return dict(value)


#: ``report.video.status`` values: every frame written / a playable video of fewer frames / no video.
VIDEO_STATUSES = ("ok", "interrupted", "failed")


def _video_outcome(r: _Reader, value: Any) -> dict[str, Any] | None:
    """``video: {status, frames, expected_frames, error}`` validated (None: the run had no video)."""
    if value is None:
        return None
    obj = r.mapping(value, "video")
    for name in ("status", "frames", "expected_frames"):
        r.require(obj, name, "video")
    status = r.string(obj["status"], "video.status")
    if status not in VIDEO_STATUSES:
        raise r.fail("video.status", f"must be one of {', '.join(VIDEO_STATUSES)}, got {status!r}")
    error = obj.get("error")
    return {"status": status, "frames": r.integer(obj["frames"], "video.frames"),
            "expected_frames": r.integer(obj["expected_frames"], "video.expected_frames"),
            "error": None if error is None else r.string(error, "video.error")}


def _indented_json(value: Any, level: int) -> str:
    """``value`` as ``json.dumps(..., indent=1)`` writes it nested ``level`` deep in a larger document (JSON
    text holds no raw newline inside a string, so each line break just gains ``level`` spaces)."""
    return json.dumps(value, indent=1).replace("\n", "\n" + " " * level)


def _short(value: Any) -> str:
    """``repr(value)`` cut to one short line (a report may hold anything)."""
    text = repr(value).replace("\n", " ")
    return text if len(text) <= 80 else text[:77] + "..."


class _Reader:
    """Checks the values of one report, raising :class:`ReportError` with the file and the key."""

    def __init__(self, source: str) -> None:
        self.source = source

    def fail(self, key: str, reason: str) -> ReportError:
        return ReportError(self.source, key, reason)

    def require(self, d: Mapping[str, Any], name: str, key: str) -> None:
        if name not in d:
            raise self.fail(f"{key}.{name}" if key else name, "missing (a report of bipedsim run is needed)")

    def mapping(self, value: Any, key: str) -> Mapping[str, Any]:
        if not isinstance(value, Mapping):
            raise self.fail(key, f"expected an object, got {type(value).__name__}")
        return value

    def sequence(self, value: Any, key: str) -> list[Any]:
        if isinstance(value, str | bytes) or not isinstance(value, Sequence):
            raise self.fail(key, f"expected a list, got {type(value).__name__}")
        return list(value)

    def number(self, value: Any, key: str) -> float:
        if isinstance(value, bool) or not isinstance(value, int | float):
            raise self.fail(key, f"expected a number, got {_short(value)}")
        return value

    def integer(self, value: Any, key: str) -> int:
        if isinstance(value, bool) or not isinstance(value, int):
            raise self.fail(key, f"expected an integer, got {_short(value)}")
        return value

    def boolean(self, value: Any, key: str) -> bool:
        if not isinstance(value, bool):
            raise self.fail(key, f"expected true or false, got {_short(value)}")
        return value

    def string(self, value: Any, key: str) -> str:
        if not isinstance(value, str):
            raise self.fail(key, f"expected a string, got {_short(value)}")
        return value

    def string_list(self, value: Any, key: str) -> list[str]:
        return [self.string(v, f"{key}[{i}]") for i, v in enumerate(self.sequence(value, key))]

    def edge(self, value: Any, key: str) -> list[str]:
        names = self.string_list(value, key)
        if len(names) != 2:
            raise self.fail(key, f"expected an edge [u, v], got {_short(value)}")
        return names

    def xy(self, value: Any, key: str) -> list[float]:
        values = self.sequence(value, key)
        if len(values) != 2:
            raise self.fail(key, f"expected [x, y], got {_short(value)}")
        return [self.number(v, f"{key}[{i}]") for i, v in enumerate(values)]

    def foothold_row(self, value: Any, key: str) -> list[Any]:
        try:
            foothold_of(value)
        except ValueError as exc:
            raise self.fail(key, f"malformed foothold ({exc})") from None
        return list(value)

    def foothold_rows(self, value: Any, key: str) -> list[list[Any]]:
        return [self.foothold_row(v, f"{key}[{i}]") for i, v in enumerate(self.sequence(value, key))]

    def records(self, value: Any, key: str, required: tuple[str, ...]) -> list[dict[str, Any]]:
        out = []
        for i, v in enumerate(self.sequence(value, key)):
            entry = self.mapping(v, f"{key}[{i}]")
            for name in required:
                self.require(entry, name, f"{key}[{i}]")
            out.append(dict(entry))
        return out

    def timing(self, value: Any, key: str) -> dict[str, dict[str, float]]:
        return {str(phase): {str(s): self.number(v, f"{key}.{phase}.{s}")
                             for s, v in self.mapping(stats, f"{key}.{phase}").items()}
                for phase, stats in self.mapping(value, key).items()}

    def graph(self, value: Any, key: str) -> dict[str, Any]:
        g = self.mapping(value, key)
        vertices = {str(n): self.xy(p, f"{key}.vertices.{n}")
                    for n, p in self.mapping(g.get("vertices", {}), f"{key}.vertices").items()}
        edges = [self.edge(e, f"{key}.edges[{i}]")
                 for i, e in enumerate(self.sequence(g.get("edges", []), f"{key}.edges"))]
        for i, (u, v) in enumerate(edges):
            for name in (u, v):
                if name not in vertices:
                    raise self.fail(f"{key}.edges[{i}]", f"names no vertex {name!r}")
        return {**g, "vertices": vertices, "edges": edges}
