"""Dynamic worlds in the step cycle: world events, goal changes, and blocked edges that expire.

At the start of every cycle the executive calls :meth:`DynamicWorld.before_cycle`, which

- applies the world events due by the cycle's simulated time to the scene (the robot learns of obstacle
  changes only by sensing them); the executive records them in the report's ``events``;
- on a goal event asks for the new goal and a new route from where the robot stands at once;
- when a blocked edge's block has just expired, asks for a new route too, so the route planner may try the edge
  again (the robot comes back to it when it is now the shorter way).

It changes nothing of the run itself: it returns intents (:mod:`bipedsim.execution.intents`) that the
executive's loop applies. At the end :meth:`DynamicWorld.edge_history` gives, for every block, when it was made,
when its edge was retried and when the robot went through the blocked stretch and on after a retry
(``cleared_at_s``).
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass
from typing import Any

from bipedsim.execution.intents import ChangeGoal, Escalate, Intent, Replan
from bipedsim.planning.route import BlockedEdge, RoutePlanner, edge_key
from bipedsim.world import AppliedEvent, GoalChange, World
from bipedsim.world.event_player import EventPlayer
from bipedsim.world.scene import BuildingScene

log = logging.getLogger(__name__)

#: The robot counts as having entered a blocked stretch within this distance beyond its half width [m].
CLEARED_SLACK_M = 0.5


@dataclass(frozen=True)
class WorldUpdate:
    """What changed in the world at the start of a cycle.

    Attributes:
        applied: the world events applied to the scene.
        intents: a goal change and its replan, or the replan after a block expired (empty: nothing to do).
    """

    applied: list[AppliedEvent]
    intents: tuple[Intent, ...] = ()


class DynamicWorld:
    """World events and block expiry for one run.

    Args:
        world: the world run (its events).
        scene: the scene the events change.
        routes: the run's route planner (its blocks and retries).

    Attributes:
        player: the world's event player.
        track: ``(sim_time_s, midpoint_xy)`` at the start of every cycle, and at the end.
    """

    def __init__(self, world: World, scene: BuildingScene, routes: RoutePlanner) -> None:
        self.player = EventPlayer(world.events, scene)
        self.routes = routes
        self.track: list[tuple[float, tuple[float, float]]] = []
        self._active: set[tuple[str, str]] = set()

    def before_cycle(self, sim_time_s: float, midpoint_xy: tuple[float, float], has_route: bool) -> WorldUpdate:
        """Apply the events due by ``sim_time_s``; goal changes and expired blocks become intents.

        Args:
            sim_time_s: the simulated time at the start of the cycle [s].
            midpoint_xy: the feet's midpoint [m].
            has_route: whether the run follows a route yet (before it, an expired block needs no replan).
        """
        now = sim_time_s
        self.track.append((now, midpoint_xy))
        applied = self.player.apply_due(now)
        goals = [a.event for a in applied if isinstance(a.event, GoalChange)]
        active = {b.key for b in self.routes.blocked_edges(now)}
        expired = self._active - active
        self._active = active
        intents: tuple[Intent, ...] = ()
        if goals:
            goal = goals[-1].goal.position_xy
            goal_xy = (float(goal[0]), float(goal[1]))
            intents = (ChangeGoal(goal_xy),
                       Escalate("goal_change", {"goal_xy": [round(goal_xy[0], 3), round(goal_xy[1], 3)]}),
                       Replan("goal_change"))
        elif expired and has_route:
            intents = (Escalate("block_expired", {"edges": [list(k) for k in sorted(expired)]}),
                       Replan("block_expired"))
        return WorldUpdate(applied, intents)

    def edge_history(self, sim_time_s: float, midpoint_xy: tuple[float, float]) -> list[dict[str, Any]]:
        """Per block: edge, blocked_at_s, reason, expires_at_s, retried_at_s, cleared_at_s and stretch_xy (the
        blocked stretch of floor ``[[x0, y0], [x1, y1]]`` [m], or None) (call once, at the end)."""
        self.track.append((sim_time_s, midpoint_xy))
        history = self.routes.block_history
        retries = self.routes.retries
        entries: list[dict[str, Any]] = []
        for i, b in enumerate(history):
            mine = [t for t in retries if edge_key(t.u, t.v) == b.key and t.blocked_at_s == b.blocked_at_s]
            retried = mine[0].retried_at_s if mine else None
            reblocked = next((later.blocked_at_s for later in history[i + 1:]
                              if later.key == b.key and retried is not None and later.blocked_at_s >= retried),
                             math.inf)
            cleared = self._cleared_at(b, retried, reblocked)
            entries.append({"edge": [b.u, b.v], "blocked_at_s": b.blocked_at_s, "reason": b.reason,
                            "expires_at_s": b.expires_at_s, "retried_at_s": retried, "cleared_at_s": cleared,
                            "stretch_xy": ([list(map(float, b.stretch_xy[0])), list(map(float, b.stretch_xy[1]))]
                                           if b.stretch_xy is not None else None)})
        return entries

    def _cleared_at(self, block: BlockedEdge, retried_s: float | None, until_s: float) -> float | None:
        """When the robot, after the retry and before any new block of the edge, went through the blocked
        stretch and on to ``block_stretch_m`` beyond it (it had stood still there before the block)."""
        if retried_s is None or block.stretch_xy is None:
            return None
        cfg = self.routes.config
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
