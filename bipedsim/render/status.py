"""The video's status line over a run: step, time, distance to the goal, state, and state changes held on screen.

A state change (``longer search``, ``looking around``, ``replanning: edge a-b blocked``) often lasts one cycle,
a few frames; :class:`StatusLine` keeps it in the line, with the step it happened at, for at least
:data:`EVENT_HOLD_S` seconds of video. The live recorder and the replay (``bipedsim render``, the background
video) use the same class, so their frames are the same.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np

from bipedsim.render.hud import hud_text

#: Least time a state change stays in the status line [s of video].
EVENT_HOLD_S = 2.0


def along_route_m(waypoints_xy: Sequence[Sequence[float]] | np.ndarray, xy: Sequence[float]) -> float:
    """Distance from ``xy`` to the end of the polyline ``waypoints_xy`` (k, 2): to its nearest point, then along
    it [m]."""
    pts = np.asarray(waypoints_xy, dtype=np.float64).reshape(-1, 2)
    p = np.asarray(xy, dtype=np.float64)
    if len(pts) == 1:
        return float(np.hypot(*(pts[0] - p)))
    a, seg = pts[:-1], pts[1:] - pts[:-1]
    length = np.hypot(seg[:, 0], seg[:, 1])
    t = np.clip(np.einsum("ij,ij->i", p - a, seg) / np.maximum(length**2, 1e-12), 0.0, 1.0)
    gap = np.hypot(*(a + seg * t[:, None] - p).T)
    i = int(np.argmin(gap))
    return float(gap[i] + length[i] * (1 - t[i]) + length[i + 1:].sum())


class StatusLine:
    """Tracks state changes over a run's cycles and writes each frame's status line."""

    def __init__(self, hold_s: float = EVENT_HOLD_S) -> None:
        self.hold_s = hold_s
        self._previous = "walking"
        self.event = ""
        self._frames_left = 0

    def cycle(self, record: Any, fps: float) -> None:
        """Start a cycle (a :class:`~bipedsim.execution.report.CycleRecord`): a new state other than walking is
        held for ``hold_s`` seconds of video at ``fps``."""
        if record.state != self._previous and record.state != "walking":
            self.event = f"step {record.step}: {record.state}"
            self._frames_left = math.ceil(self.hold_s * fps)
        self._previous = record.state

    def frame_text(self, record: Any, goal_m: float | None) -> str:
        """The status line of the next frame of ``record``'s cycle, ``goal_m`` from the goal [m]."""
        event = self.event if self._frames_left > 0 else ""
        self._frames_left -= 1
        return hud_text(record.step, record.sim_time_s, record.state, goal_m, event)
