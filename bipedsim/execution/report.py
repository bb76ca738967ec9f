"""The run report: everything a run did, JSON-ready, written atomically.

Per-cycle records (``cycles``) hold what a video needs to be re-rendered later without replanning: the plan
shown, the subgoal, the route index and the state text of every step.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from bipedsim.atomic import write_json_atomic


def timing_summary(values_s: list[float]) -> dict[str, float]:
    """Median, 95th percentile and maximum of durations, in milliseconds."""
    if not values_s:
        return {"median": 0.0, "p95": 0.0, "max": 0.0}
    ms = np.asarray(values_s) * 1e3
    return {"median": round(float(np.median(ms)), 3), "p95": round(float(np.percentile(ms, 95)), 3),
            "max": round(float(ms.max()), 3)}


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


@dataclass
class RunReport:
    """What a run did (see the README for every field)."""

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

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)

    def without_timing(self) -> dict[str, Any]:
        """The report with wall-clock fields removed (for comparing runs)."""
        d = self.to_dict()
        d.pop("timing_ms", None)
        d.pop("wall_time_s", None)
        return d

    def write(self, path: str | Path) -> None:
        """Write the report as JSON, atomically."""
        write_json_atomic(path, self.to_dict())

    @property
    def exit_status(self) -> int:
        """0 when the goal was reached, 1 otherwise."""
        return 0 if self.reached_goal else 1
