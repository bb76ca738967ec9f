"""Dynamic worlds in the step cycle: world events, goal changes, and blocked edges that expire.

At the start of every cycle the executive calls :meth:`DynamicWorld.before_cycle`, which

- applies the world events due by the cycle's simulated time to the scene (the robot learns of obstacle
  changes only by sensing them) and records them in the report's ``events``;
- on a goal event replaces the goal and replans the route from where the robot stands at once;
- when a blocked edge's block has just expired, replans the route too, so the route planner may try the edge
  again (the robot comes back to it when it is now the shorter way).

At the end :meth:`DynamicWorld.finish` writes, for every block, when it was made, when its edge was retried
and when the robot went through the blocked stretch and on after a retry (``cleared_at_s``) into ``edge_history``.
"""

from __future__ import annotations

import logging
import math
from typing import TYPE_CHECKING, Any

from bipedsim.planning.route import NoRoute, edge_key
from bipedsim.world import AppliedEvent, GoalChange
from bipedsim.world.event_player import EventPlayer

if TYPE_CHECKING:
    from bipedsim.execution.executive import Executive
    from bipedsim.execution.report import RunReport
    from bipedsim.planning.route import BlockedEdge

log = logging.getLogger(__name__)

#: The robot counts as having entered a blocked stretch within this distance beyond its half width [m].
CLEARED_SLACK_M = 0.5


class DynamicWorld:
    """World events and block expiry for one :class:`~bipedsim.execution.executive.Executive`.

    Args:
        executive: the run it serves (its scene, routes, goal and report).

    Attributes:
        player: the world's event player.
        track: ``(sim_time_s, midpoint_xy)`` at the start of every cycle.
    """

    def __init__(self, executive: Executive) -> None:
        self.ex = executive
        self.player = EventPlayer(executive.world.events, executive.scene)
        self.track: list[tuple[float, tuple[float, float]]] = []
        self._active: set[tuple[str, str]] = set()

    def before_cycle(self) -> list[AppliedEvent]:
        """Apply due events and react to goal changes and expired blocks; returns the events applied."""
        ex = self.ex
        now = ex.sim_time_s
        self.track.append((now, ex.midpoint_xy))
        applied = self.player.apply_due(now)
        ex.report.events.extend(a.to_json() for a in applied)
        goals = [a.event for a in applied if isinstance(a.event, GoalChange)]
        active = {b.key for b in ex.routes.blocked_edges(now)}
        expired = self._active - active
        self._active = active
        if goals:
            goal = goals[-1].goal.position_xy
            ex.goal_xy = (float(goal[0]), float(goal[1]))
            ex.report.goal_xy = list(ex.goal_xy)
            ex._escalation("goal_change", goal_xy=[round(ex.goal_xy[0], 3), round(ex.goal_xy[1], 3)])
            self._replan("goal_change")
        elif expired and ex.route is not None:
            ex._escalation("block_expired", edges=[list(k) for k in sorted(expired)])
            self._replan("block_expired")
        return applied

    def _replan(self, why: str) -> None:
        ex = self.ex
        if ex.route is None or ex.done:
            return  # the first route is planned by start(), towards the current goal
        result = ex._plan_route()
        ex.plan = None
        if isinstance(result, NoRoute):
            ex._fail("no_route")
            return
        ex.report.replans += 1
        ex._escalation("replan", route=list(result.vertices), why=why)

    def finish(self, report: RunReport) -> None:
        """Write ``edge_history``: per block edge, blocked_at_s, reason, expires_at_s, retried_at_s, cleared_at_s."""
        self.track.append((self.ex.sim_time_s, self.ex.midpoint_xy))
        history = self.ex.routes.block_history
        retries = self.ex.routes.retries
        entries: list[dict[str, Any]] = []
        for i, b in enumerate(history):
            mine = [t for t in retries if edge_key(t.u, t.v) == b.key and t.blocked_at_s == b.blocked_at_s]
            retried = mine[0].retried_at_s if mine else None
            reblocked = next((later.blocked_at_s for later in history[i + 1:]
                              if later.key == b.key and retried is not None and later.blocked_at_s >= retried),
                             math.inf)
            cleared = self._cleared_at(b, retried, reblocked)
            entries.append({"edge": [b.u, b.v], "blocked_at_s": b.blocked_at_s, "reason": b.reason,
                            "expires_at_s": b.expires_at_s, "retried_at_s": retried, "cleared_at_s": cleared})
        report.edge_history = entries

    def _cleared_at(self, block: BlockedEdge, retried_s: float | None, until_s: float) -> float | None:
        """When the robot, after the retry and before any new block of the edge, went through the blocked
        stretch and on to ``block_stretch_m`` beyond it (it had stood still there before the block)."""
        if retried_s is None or block.stretch_xy is None:
            return None
        cfg = self.ex.routes.config
        (x0, y0), (x1, y1) = block.stretch_xy
        inside = False
        for t, xy in self.track:
            if t < retried_s or t > until_s:
                continue
            d = _segment_distance_m(xy, (x0, y0), (x1, y1))
            inside = inside or d <= 0.5 * cfg.block_width_m + CLEARED_SLACK_M
            if inside and d >= cfg.block_stretch_m:
                return round(t, 3)
        return None


def _segment_distance_m(p: tuple[float, float], a: tuple[float, float], b: tuple[float, float]) -> float:
    ax, ay = b[0] - a[0], b[1] - a[1]
    n = ax * ax + ay * ay
    t = 0.0 if n <= 0 else max(0.0, min(1.0, ((p[0] - a[0]) * ax + (p[1] - a[1]) * ay) / n))
    return math.dist(p, (a[0] + t * ax, a[1] + t * ay))
