"""Subgoal selection along a route (paper section 3.2), two methods chosen by configuration.

``vertex``: the next route vertex is the subgoal; the selector switches to the following one when the robot
comes within ``switch_radius_m`` of it (or has passed it along the route), well before reaching it. Given the
floor plan's line of sight, the early switch also waits until the robot sees the way on: the following
vertex, or the route ``sight_ahead_m`` past the current vertex. A vertex in a door is otherwise left while
the robot is still in front of the door, and the lower tiers, which take the walls they have not sensed yet
for free floor, head for the next subgoal along the wrong side of the wall. Sight of the route just past the
vertex (not only of the next vertex) keeps the corner cutting at hall corners and at a door whose frame
hides the next vertex. Within ``reach_radius_m`` the vertex counts as reached, in sight or not. Given a
line of sight that keeps the body's clearance from the walls, the subgoal also skips ahead to the farthest
route vertex within ``skip_range_m`` that the robot sees with that clearance: a route over a generated
graph follows the medial axis of open ground, and walking it vertex by vertex is longer than the straight
line the robot can take.

``carrot``: a point ``lookahead_m`` ahead of the robot along the route polyline, pulled back when needed so
that it stays within ``sensor_range_m`` of the robot (the lower tiers plan only on what was sensed).

With either method the last subgoal is the goal itself, and progress along the route never goes backwards
until :meth:`SubgoalSelector.reset` is called with a new route.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Literal

import numpy as np

from bipedsim.errors import OptionsError
from bipedsim.planning.route.route import Route

SubgoalMethod = Literal["vertex", "carrot"]

#: Line of sight on the floor plan between two points (x, y) [m], e.g. ``WallVisibility.visible``.
SightTest = Callable[[np.ndarray, np.ndarray], bool]


@dataclass(frozen=True)
class SubgoalConfig:
    """Settings of subgoal selection.

    Attributes:
        method: ``vertex`` or ``carrot``.
        switch_radius_m: ``vertex``: switch to the next vertex within this distance of the current one [m]
            (with a line-of-sight test: once the robot also sees the next one).
        reach_radius_m: ``vertex``: within this distance of the current vertex switch to the next even out of
            its sight [m]; keep it above the footstep search's ``local_goal_tolerance_m``, the nearest the
            search brings the robot to a subgoal.
        sight_ahead_m: ``vertex``: with a line-of-sight test, the early switch also happens once the robot
            sees the route this far past the current vertex [m] (or the whole next leg, if shorter); 0: only sight of
            the next vertex counts.
        skip_range_m: ``vertex``: with a clear-sight test, skip to route vertices up to this far from the robot
            that it sees with the body's clearance [m]; 0: never skip.
        lookahead_m: ``carrot``: distance of the subgoal ahead of the robot along the route [m].
        sensor_range_m: ``carrot``: the subgoal is kept within this straight-line distance of the robot [m];
            None: no limit.
    """

    method: SubgoalMethod = "vertex"
    switch_radius_m: float = 1.5
    reach_radius_m: float = 0.5
    sight_ahead_m: float = 1.0
    skip_range_m: float = 8.0
    lookahead_m: float = 3.0
    sensor_range_m: float | None = None

    def __post_init__(self) -> None:
        if self.method not in ("vertex", "carrot"):
            raise OptionsError(f"subgoal method must be 'vertex' or 'carrot', got {self.method!r}")
        if not self.switch_radius_m >= 0:
            raise OptionsError(f"subgoal switch_radius_m must be >= 0, got {self.switch_radius_m}")
        if not self.reach_radius_m >= 0:
            raise OptionsError(f"subgoal reach_radius_m must be >= 0, got {self.reach_radius_m}")
        if not self.sight_ahead_m >= 0:
            raise OptionsError(f"subgoal sight_ahead_m must be >= 0, got {self.sight_ahead_m}")
        if not self.skip_range_m >= 0:
            raise OptionsError(f"subgoal skip_range_m must be >= 0, got {self.skip_range_m}")
        if not self.lookahead_m > 0:
            raise OptionsError(f"subgoal lookahead_m must be > 0, got {self.lookahead_m}")
        if self.sensor_range_m is not None and not self.sensor_range_m > 0:
            raise OptionsError(f"subgoal sensor_range_m must be > 0 or None, got {self.sensor_range_m}")


@dataclass(frozen=True, eq=False)
class Subgoal:
    """The point the lower tiers plan towards.

    Attributes:
        position_xy: (2,) float64 subgoal position [m].
        route_index: ``vertex``: index in ``route.vertices`` of the subgoal vertex; ``carrot``: index of the
            vertex ending the segment the carrot lies on.
        vertex: the name of ``route.vertices[route_index]``.
        is_goal: True when the subgoal is the goal itself.
        s_m: arc length of the subgoal along the route [m].
    """

    position_xy: np.ndarray
    route_index: int
    vertex: str
    is_goal: bool
    s_m: float


class SubgoalSelector:
    """Chooses the subgoal for each step cycle; call :meth:`reset` with every new route.

    Args:
        config: selection settings.
        sees: line of sight on the floor plan; None: every point sees every other (``vertex`` switches on
            distance alone).
        sees_clear: line of sight that keeps the body's clearance from the walls (e.g. a ``WallVisibility``
            with walls grown by the body radius); None: ``vertex`` never skips vertices.
    """

    def __init__(self, config: SubgoalConfig | None = None, sees: SightTest | None = None,
                 sees_clear: SightTest | None = None) -> None:
        self.config = config or SubgoalConfig()
        self.sees = sees
        self.sees_clear = sees_clear
        self._route: Route | None = None
        self._index = 1
        self._s_m = 0.0

    @property
    def route(self) -> Route | None:
        return self._route

    def reset(self, route: Route) -> None:
        """Start following ``route`` from its start."""
        self._route = route
        self._index = 1 if len(route.vertices) > 1 else 0
        self._s_m = 0.0

    def update(self, robot_xy: Sequence[float] | np.ndarray) -> Subgoal:
        """The subgoal for a robot at ``robot_xy`` [m].

        Raises:
            RuntimeError: called before :meth:`reset`.
        """
        if self._route is None:
            raise RuntimeError("SubgoalSelector.update() called before reset(route)")
        p = np.asarray(robot_xy, dtype=float)[:2]
        if self.config.method == "vertex":
            return self._vertex(self._route, p)
        return self._carrot(self._route, p)

    def _progress_m(self, route: Route, p: np.ndarray) -> float:
        """Monotone arc-length progress of the robot, projected within a window ahead of the last one."""
        window = 2.0 * (self.config.lookahead_m + self.config.switch_radius_m)
        pr = route.project(p, s_min_m=self._s_m, s_max_m=self._s_m + window)
        self._s_m = max(self._s_m, pr.s_m)
        return self._s_m

    def _vertex(self, route: Route, p: np.ndarray) -> Subgoal:
        last = len(route.vertices) - 1
        s = self._progress_m(route, p)
        cum = route.cumulative_m
        while self._index < last and (s >= cum[self._index] or self._near_enough(route, p)):
            self._index += 1
        while self._index < last and self._skippable(route, p):
            self._index += 1
        i = self._index
        return Subgoal(route.waypoints_xy[i].copy(), i, route.vertices[i], i == last, float(cum[i]))

    def _near_enough(self, route: Route, p: np.ndarray) -> bool:
        """Whether the robot at ``p`` may leave the current vertex for the next: within the reach radius, or
        within the switch radius and in sight of the next vertex or of the route just past the current one."""
        here, there = route.waypoints_xy[self._index], route.waypoints_xy[self._index + 1]
        d = float(np.linalg.norm(here - p))
        if d <= self.config.reach_radius_m:
            return True
        if d > self.config.switch_radius_m:
            return False
        if self.sees is None or self.sees(p, there):
            return True
        if self.config.sight_ahead_m <= 0:
            return False
        leg_m = float(np.linalg.norm(there - here))
        ahead = here + (there - here) * min(1.0, self.config.sight_ahead_m / leg_m) if leg_m > 0 else there
        return bool(self.sees(p, ahead))

    def _skippable(self, route: Route, p: np.ndarray) -> bool:
        """Whether the robot at ``p`` sees the vertex after the current one with the body's clearance, within
        the skip range."""
        if self.sees_clear is None or self.config.skip_range_m <= 0:
            return False
        there = route.waypoints_xy[self._index + 1]
        if float(np.linalg.norm(there - p)) > self.config.skip_range_m:
            return False
        return bool(self.sees_clear(p, there))

    def _carrot(self, route: Route, p: np.ndarray) -> Subgoal:
        s0 = self._progress_m(route, p)
        s1 = min(s0 + self.config.lookahead_m, route.length_m)
        limit = self.config.sensor_range_m
        if limit is not None and float(np.linalg.norm(route.point_at(s1) - p)) > limit:
            # Pull the carrot back to the farthest arc length in [s0, s1] still within range (bisection).
            lo, hi = s0, s1
            if float(np.linalg.norm(route.point_at(lo) - p)) > limit:
                s1 = lo
            else:
                for _ in range(40):
                    mid = 0.5 * (lo + hi)
                    if float(np.linalg.norm(route.point_at(mid) - p)) <= limit:
                        lo = mid
                    else:
                        hi = mid
                s1 = lo
        is_goal = math.isclose(s1, route.length_m, abs_tol=1e-9) or s1 >= route.length_m
        seg = route.segment_at(s1)
        index = len(route.vertices) - 1 if is_goal else seg + 1
        pos = route.goal_xy.copy() if is_goal else route.point_at(s1)
        return Subgoal(pos, index, route.vertices[index], is_goal, float(s1))
