"""Execution monitoring (paper section 3.5): detect lack of progress and escalate.

Progress is the drop in route cost-to-go to the goal over the last ``window_steps`` steps. Without progress the
monitor escalates one level: first a longer search (the planning budget times ``longer_search_factor``); if the
next window still shows no progress, the current route edge is to be blocked and the route replanned. Any
window with progress, and every new route, resets the ladder.
"""

from __future__ import annotations

import enum
from collections import deque

from bipedsim.execution.options import MonitorOptions


class Escalation(enum.Enum):
    """What the executive should do after a step."""

    NONE = "none"
    LONGER_SEARCH = "longer_search"
    BLOCK_EDGE = "block_edge"


class ProgressMonitor:
    """Tracks route cost-to-go per step and decides escalations.

    Args:
        options: window, threshold and longer-search factor.
    """

    def __init__(self, options: MonitorOptions) -> None:
        self.options = options
        self._history: deque[float] = deque(maxlen=options.window_steps + 1)
        self.level = 0

    @property
    def budget_factor(self) -> float:
        """Multiplier of the planning budget at the current escalation level."""
        return self.options.longer_search_factor if self.level >= 1 else 1.0

    def reset(self) -> None:
        """Forget the history and drop back to normal search (after a new route)."""
        self._history.clear()
        self.level = 0

    def restart_window(self) -> None:
        """Measure progress afresh from the next step, keeping the escalation level (after a look-around: the
        robot may need a few steps to turn towards floor it has only now seen)."""
        self._history.clear()

    def progress_m(self) -> float | None:
        """Drop in route cost-to-go over the full window, or None before the window has filled."""
        if len(self._history) <= self.options.window_steps:
            return None
        return self._history[0] - self._history[-1]

    def record(self, route_cost_to_go_m: float) -> Escalation:
        """Record the route cost-to-go after a step; returns the escalation to carry out now."""
        self._history.append(route_cost_to_go_m)
        progress = self.progress_m()
        if progress is None:
            return Escalation.NONE
        if progress >= self.options.min_progress_m:
            self.level = 0
            return Escalation.NONE
        self._history.clear()
        self._history.append(route_cost_to_go_m)
        if self.level == 0:
            self.level = 1
            return Escalation.LONGER_SEARCH
        self.level = 0
        return Escalation.BLOCK_EDGE
