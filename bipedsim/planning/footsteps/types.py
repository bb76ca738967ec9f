"""What the footstep tier takes and gives: footholds, stances, plan status and the plan itself."""

from __future__ import annotations

import enum
import math
from collections.abc import Callable
from dataclasses import dataclass, replace
from typing import Literal

import numpy as np

from bipedsim.robot.footpose import FootPose
from bipedsim.sensing.heightmap import HeightMap
from bipedsim.sensing.tiled_heightmap import AnyHeightMap, TiledHeightMap

Side = Literal["left", "right"]
SIDES: tuple[Side, Side] = ("left", "right")

#: Ground height [m] at a world position ``(x_m, y_m)``.
GroundHeight = Callable[[float, float], float]


@dataclass(frozen=True)
class Foothold(FootPose):
    """A sole placement: a :class:`~bipedsim.robot.footpose.FootPose` (sole centre in the world frame [m],
    height [m], yaw [rad]) of one foot."""

    side: Side

    def as_list(self) -> list[float | str]:
        """``[x, y, z, yaw, side]`` for reports, with ``pitch, roll`` appended for a tilted sole."""
        row: list[float | str] = [round(self.x_m, 4), round(self.y_m, 4), round(self.z_m, 4), round(self.yaw_rad, 4),
                                  self.side]
        if self.tilted:
            row += [round(self.pitch_rad, 4), round(self.roll_rad, 4)]
        return row


@dataclass(frozen=True)
class Stance:
    """Both feet on the ground, and which one swings next."""

    left: Foothold
    right: Foothold
    swing: Side = "left"

    @property
    def swing_foot(self) -> Foothold:
        return self.left if self.swing == "left" else self.right

    @property
    def stance_foot(self) -> Foothold:
        return self.right if self.swing == "left" else self.left

    @property
    def midpoint_xy(self) -> tuple[float, float]:
        return ((self.left.x_m + self.right.x_m) / 2, (self.left.y_m + self.right.y_m) / 2)

    @classmethod
    def initial(cls, x_m: float, y_m: float, yaw_rad: float, stance_width_m: float,
                ground: AnyHeightMap | GroundHeight | None = None, swing: Side = "left") -> Stance:
        """Feet side by side, ``stance_width_m`` apart, centred on ``(x_m, y_m)`` and facing ``yaw_rad``.

        Args:
            x_m, y_m: the midpoint between the soles [m].
            yaw_rad: heading of both feet [rad].
            stance_width_m: distance between the sole centres [m].
            ground: where the sole heights come from: a height map (0 where unknown), a function of the
                position (e.g. a raycast into the scene), or None (0).
            swing: the foot that moves first.
        """
        ox, oy = -math.sin(yaw_rad) * stance_width_m / 2, math.cos(yaw_rad) * stance_width_m / 2
        pts = np.array([[x_m + ox, y_m + oy], [x_m - ox, y_m - oy]])
        if ground is None:
            z = [0.0, 0.0]
        elif isinstance(ground, HeightMap | TiledHeightMap):
            z = [float(v) for v in np.nan_to_num(ground.height_at(pts), nan=0.0)]
        else:
            z = [float(ground(float(p[0]), float(p[1]))) for p in pts]
        return cls(Foothold(float(pts[0, 0]), float(pts[0, 1]), z[0], yaw_rad, "left"),
                   Foothold(float(pts[1, 0]), float(pts[1, 1]), z[1], yaw_rad, "right"), swing)

    def after(self, foothold: Foothold) -> Stance:
        """The stance once ``foothold`` (of the swing side) has been stepped to."""
        if foothold.side == "left":
            return Stance(foothold, self.right, "right")
        return Stance(self.left, foothold, "left")


class PlanStatus(enum.Enum):
    COMPLETE = "complete"
    PARTIAL = "partial"
    NO_PLAN = "no_plan"
    START_INVALID = "start_invalid"


@dataclass(frozen=True)
class FootstepPlan:
    """A footstep plan from ``start``.

    Attributes:
        status: see :class:`PlanStatus`.
        footholds: the new footholds, in order (sides alternate, the first is ``start.swing``).
        cost: total cost of the plan (cost units).
        expansions: states expanded.
        elapsed_s: wall-clock time of the search [s] (terrain preparation included).
        start: the stance planned from.
        generated: states generated.
        seeded_steps: how many of the seed's footholds were still valid and reused.
        exhausted: the search ran out of states (the goal is unreachable in the window).
        start_estimate_m: the heuristic's estimate at the start stance's midpoint [m]; ``inf``: the heuristic
            sees no way from the start to the goal (the search still runs, such states cost a penalty).
        epsilon: the suboptimality bound of a complete plan: its cost is at most ``epsilon`` times the optimal
            cost, relative to the heuristic at the planner's admissible weight (exact where that heuristic never
            overestimates: the Euclidean one); None for a partial plan or an anytime round cut by the budget.
    """

    status: PlanStatus
    footholds: tuple[Foothold, ...]
    cost: float
    expansions: int
    elapsed_s: float
    start: Stance | None = None
    generated: int = 0
    seeded_steps: int = 0
    exhausted: bool = False
    start_estimate_m: float = math.nan
    epsilon: float | None = None

    @property
    def reached_goal(self) -> bool:
        return self.status is PlanStatus.COMPLETE

    @property
    def steps(self) -> int:
        return len(self.footholds)

    def midpoints_xy(self) -> np.ndarray:
        """(n + 1, 2) midpoints between the feet: the start's, then after each step."""
        if self.start is None:
            pts = [(f.x_m, f.y_m) for f in self.footholds]
            return np.array(pts, dtype=float).reshape(-1, 2)
        st = self.start
        out = [st.midpoint_xy]
        for f in self.footholds:
            st = st.after(f)
            out.append(st.midpoint_xy)
        return np.array(out, dtype=float)

    @property
    def path_length_m(self) -> float:
        """Sum of distances between consecutive midpoints of the feet [m]."""
        m = self.midpoints_xy()
        return float(np.linalg.norm(np.diff(m, axis=0), axis=1).sum()) if len(m) > 1 else 0.0

    def remainder(self, executed_steps: int = 1) -> FootstepPlan:
        """The plan after its first ``executed_steps`` footholds were taken, as a seed for the next search."""
        start = self.start
        if start is not None:
            for f in self.footholds[:executed_steps]:
                start = start.after(f)
        return replace(self, footholds=self.footholds[executed_steps:], start=start)
