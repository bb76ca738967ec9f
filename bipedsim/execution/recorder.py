"""The recorder: builds a run's report as the executive's loop goes (cycles, routes, escalations, timings).

Stage timings go into the report's ``timing_ms``: ``sense`` (perception), ``costtogo`` (subgoal and heuristic),
``footstep`` (the footstep search), ``step``, ``monitor`` and ``cycle`` (all stages), each as median, 95th
percentile and maximum [ms].
"""

from __future__ import annotations

import logging
import time
from collections.abc import Iterator, Mapping
from contextlib import contextmanager
from typing import Any

from bipedsim import __version__
from bipedsim.execution.options import RunOptions
from bipedsim.execution.report import CycleRecord, RunReport, foot_midpoints_xy, polyline_length_m, timing_summary
from bipedsim.planning.footsteps import Foothold, FootstepPlan, PlanStatus, Stance
from bipedsim.planning.route import Route, RouteGraph
from bipedsim.world import AppliedEvent, World

log = logging.getLogger(__name__)

#: The stages timed every cycle, in loop order.
STAGES = ("perception", "subgoal", "heuristic", "footstep_search", "step", "monitor")


class Recorder:
    """Fills one :class:`~bipedsim.execution.report.RunReport`.

    Args:
        world: the world run.
        options: the run's options (echoed into the report).
        goal_xy: the goal at the start [m].
        start: the start stance.
        graph: the route graph (vertices and edges go into the report).
    """

    def __init__(self, world: World, options: RunOptions, goal_xy: tuple[float, float], start: Stance,
                 graph: RouteGraph) -> None:
        self.report = RunReport(world=world.name, seed=options.seed, options=options.to_dict(), version=__version__,
                                goal_xy=list(goal_xy),
                                world_path=str(world.source) if world.source is not None else "")
        self.report.start_footholds = [start.left.as_list(), start.right.as_list()]
        self.report.graph = {"vertices": {n: list(graph.position(n)) for n in graph.names},
                             "edges": [list(e) for e in graph.edges()]}
        self.timings_s: dict[str, list[float]] = {name: [] for name in (*STAGES, "cycle")}
        self._t_start = time.perf_counter()

    # -- as the run goes --------------------------------------------------------------------------------
    @contextmanager
    def timed(self, stage: str) -> Iterator[None]:
        """Time the block as one run of ``stage`` (a name of :data:`STAGES`, or ``cycle``)."""
        t0 = time.perf_counter()
        try:
            yield
        finally:
            self.timings_s[stage].append(time.perf_counter() - t0)

    def route(self, route: Route) -> None:
        """A new route (its vertices, waypoints and length)."""
        r = self.report
        r.routes.append(list(route.vertices))
        r.route_waypoints_xy.append([[round(float(x), 4), round(float(y), 4)] for x, y in route.waypoints_xy])
        r.route_lengths_m.append(round(route.length_m, 3))

    def replanned(self) -> None:
        self.report.replans += 1

    def blocked_edge(self, u: str, v: str) -> None:
        self.report.blocked_edges.append([u, v])

    def escalation(self, kind: str, data: Mapping[str, Any], step: int, sim_time_s: float) -> None:
        entry = {"step": step, "sim_time_s": round(sim_time_s, 3), "kind": kind, **data}
        self.report.escalations.append(entry)
        log.info("step %d: %s %s", step, kind, dict(data) or "")

    def events(self, applied: list[AppliedEvent]) -> None:
        self.report.events.extend(a.to_json() for a in applied)

    def goal(self, goal_xy: tuple[float, float]) -> None:
        self.report.goal_xy = list(goal_xy)

    def searched(self, plan: FootstepPlan) -> None:
        self.report.expansions += plan.expansions

    def stepped(self, foothold: Foothold) -> None:
        self.report.footholds.append(foothold.as_list())

    def reached_goal(self) -> None:
        self.report.reached_goal = True

    def failed(self, reason: str) -> None:
        self.report.failure = reason

    @property
    def cycles_recorded(self) -> int:
        return len(self.report.cycles)

    def cycle(self, *, step: int, sim_time_s: float, state: str, plan: FootstepPlan, executed: Foothold | None,
              subgoal_xy: tuple[float, float], swing_lift_m: float | None, look_around_scans: int) -> CycleRecord:
        """Record one cycle; returns its record."""
        record = CycleRecord(
            step=step, sim_time_s=round(sim_time_s, 3), state=state, status=plan.status.value,
            partial=plan.status != PlanStatus.COMPLETE, plan=[f.as_list() for f in plan.footholds],
            executed=executed.as_list() if executed is not None else None,
            subgoal_xy=[round(subgoal_xy[0], 3), round(subgoal_xy[1], 3)], route_index=len(self.report.routes) - 1,
            expansions=plan.expansions, swing_lift_m=swing_lift_m, look_around_scans=look_around_scans,
            epsilon=None if plan.epsilon is None else round(plan.epsilon, 4))
        self.report.cycles.append(record)
        return record

    # -- at the end -------------------------------------------------------------------------------------
    def finish(self, *, steps: int, sim_time_s: float, edge_history: list[dict[str, Any]]) -> RunReport:
        """Fill the summary fields: steps, path length, edge history, timings, simulated and wall time."""
        r = self.report
        r.steps = steps
        r.path_length_m = round(polyline_length_m(foot_midpoints_xy(r.start_footholds, r.footholds)), 4)
        r.edge_history = edge_history
        t = self.timings_s
        costtogo = [a + b for a, b in zip(t["subgoal"], t["heuristic"], strict=True)]
        r.timing_ms = {"sense": timing_summary(t["perception"]), "costtogo": timing_summary(costtogo),
                       "footstep": timing_summary(t["footstep_search"]), "step": timing_summary(t["step"]),
                       "monitor": timing_summary(t["monitor"]), "cycle": timing_summary(t["cycle"])}
        r.sim_time_s = round(sim_time_s, 3)
        r.wall_time_s = round(time.perf_counter() - self._t_start, 3)
        return r
