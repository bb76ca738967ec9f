"""Monitor stage (paper section 3.5): goal reached, progress along the route, and the escalations.

Without progress the first escalation is a longer search (and a look-around, when the options ask for one);
the next blocks the route edge the robot stands on and replans the route.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from bipedsim.execution.intents import BlockEdge, Escalate, GoalReached, Intent, LookAround, Replan
from bipedsim.execution.monitor import Escalation, ProgressMonitor
from bipedsim.execution.options import MonitorOptions
from bipedsim.planning.route import Route


@dataclass(frozen=True)
class MonitorResult:
    """The cycle's state text and what the loop is to do.

    Attributes:
        state: ``walking``, ``looking around``, ``longer search``, ``replanning: edge U-V blocked`` or
            ``goal reached``.
        intents: the escalations, in order.
    """

    state: str
    intents: tuple[Intent, ...] = ()


class MonitorStage:
    """Watches the route cost-to-go after every step.

    Args:
        options: progress window, threshold and longer-search factor.
        goal_tolerance_m: the goal is reached when the feet's midpoint is this close to it [m].
        sees: line of sight for progress measured via route vertices ahead (see ``Route.cost_to_go_m``), the
            one the subgoal skips ahead with; None: progress along the route alone.
        sight_range_m: how far ahead of the robot such a vertex may be [m].
    """

    def __init__(self, options: MonitorOptions, goal_tolerance_m: float,
                 sees: Callable[[np.ndarray, np.ndarray], bool] | None = None, sight_range_m: float = 0.0) -> None:
        self.options = options
        self.goal_tolerance_m = goal_tolerance_m
        self.sees = sees
        self.sight_range_m = sight_range_m
        self.progress = ProgressMonitor(options)

    @property
    def budget_factor(self) -> float:
        """Multiplier of the footstep budget at the current escalation level."""
        return self.progress.budget_factor

    @property
    def level(self) -> int:
        """The escalation level (0: normal search, 1: longer search)."""
        return self.progress.level

    def reset(self) -> None:
        """Back to normal search with a fresh window (after a new route)."""
        self.progress.reset()

    def restart_window(self) -> None:
        """Measure progress afresh from the next step, keeping the escalation level."""
        self.progress.restart_window()

    def __call__(self, midpoint_xy: tuple[float, float], goal_xy: tuple[float, float], route: Route,
                 looked_around: bool) -> MonitorResult:
        """Judge the step just taken: feet's midpoint ``midpoint_xy``, the goal, the route followed [m]."""
        state = "looking around" if looked_around else "longer search" if self.progress.level >= 1 else "walking"
        if math.dist(midpoint_xy, goal_xy) <= self.goal_tolerance_m:
            return MonitorResult("goal reached", (GoalReached(),))
        escalation = self.progress.record(route.cost_to_go_m(midpoint_xy, self.sees, self.sight_range_m))
        if escalation == Escalation.LONGER_SEARCH:
            factor = self.options.longer_search_factor
            return MonitorResult("longer search", (Escalate("longer_search", {"budget_factor": factor}), LookAround()))
        if escalation == Escalation.BLOCK_EDGE:
            u, v = route.edge_at(midpoint_xy)
            return MonitorResult(f"replanning: edge {u}-{v} blocked",
                                 (BlockEdge(u, v, midpoint_xy, "no progress"), Replan(), LookAround()))
        return MonitorResult(state)
