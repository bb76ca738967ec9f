"""The low tier: footstep planning over the height map (paper section 3.4).

An A* search over the robot's fixed footstep set (``robots/biped.yaml``), compiled with numba
(:mod:`bipedsim.planning.kernels.footstep_astar`), on a lattice of foot poses (``TerrainConfig.lattice_cells`` map
cells, ``TerrainConfig.yaw_bins`` yaws) inside a planning window of the map.

Costs, per step: the transition's own cost + the new foothold's location cost + ``height_change_weight`` per
metre of height change from the stance foot (:mod:`bipedsim.planning.footsteps.terrain`). Rejected: infeasible
footholds, height changes beyond ``max_step_up``/``max_step_down``, swings whose swept terrain rises more
than ``step_over_height`` above the higher of the two footholds.

Heuristic: the estimate in metres for the midpoint between the feet, minus the goal tolerance, times the
cost per metre of the cheapest straight step, times ``heuristic_weight`` (an epsilon as in ARA*; values
above :attr:`FootstepPlanner.admissible_weight` make the search greedier and the plan possibly costlier).

Goal: the midpoint between the feet within ``goal_tolerance_m`` of the goal, any yaw.

Window rule: with ``window_m`` set, the search and the per-yaw foothold grids cover a square of that side
centred on the start stance's midpoint, the centre snapped to multiples of ``window_snap_m`` so that
consecutive step cycles reuse the same window; ``window_box_xy`` in :meth:`FootstepPlanner.plan` overrides
it; ``window_m=None`` plans on the whole map. The foothold grids are reused while the map's identity,
version and window are unchanged.

Seeding (paper section 3): ``seed`` is the unused remainder of the previous plan (see
:meth:`FootstepPlan.remainder`). Its footholds are re-validated, in order, on the new map from the new start
(each must be a transition of the set from the one before, feasible, within the height limits and with a
clear swing); the valid prefix enters the open list with its costs, counts as a candidate for the best
partial plan (all but its last foothold, which counts once expanded), and, if it reaches the goal, is kept
as an incumbent complete plan returned if the search runs out of time first. A replan after one executed
step thus starts from the previous plan's work.

Dead ends: a partial plan never ends at a stance from which no step is feasible (e.g. facing a wall with the
swing foot on the wall's side): the robot would have to stand there for good.
"""

from __future__ import annotations

import enum
import logging
import math
from dataclasses import dataclass, field, replace
from typing import Literal

import numpy as np

from bipedsim.planning.footsteps.config import SearchBudget
from bipedsim.planning.footsteps.terrain import (
    TerrainConfig,
    TerrainModel,
    build_terrain_model,
    evaluate_pose,
    swing_clear,
    swing_grid,
)
from bipedsim.planning.heuristic import Heuristic
from bipedsim.planning.kernels import footstep_astar as fs
from bipedsim.robot.spec import RobotSpec
from bipedsim.sensing.heightmap import HeightMap

log = logging.getLogger(__name__)

Side = Literal["left", "right"]
_SIDE_INDEX = {"left": 0, "right": 1}
_SIDES: tuple[Side, Side] = ("left", "right")


@dataclass(frozen=True)
class Foothold:
    """A sole placement: centre of the sole in the world frame [m], its height [m] and yaw [rad]."""

    x_m: float
    y_m: float
    z_m: float
    yaw_rad: float
    side: Side

    def as_list(self) -> list[float | str]:
        """``[x, y, z, yaw, side]`` for reports."""
        return [round(self.x_m, 4), round(self.y_m, 4), round(self.z_m, 4), round(self.yaw_rad, 4), self.side]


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
                heightmap: HeightMap | None = None, swing: Side = "left") -> Stance:
        """Feet side by side, ``stance_width_m`` apart, centred on ``(x_m, y_m)`` and facing ``yaw_rad``.

        Heights come from ``heightmap`` at the sole centres (0 where unknown or without a map).
        """
        ox, oy = -math.sin(yaw_rad) * stance_width_m / 2, math.cos(yaw_rad) * stance_width_m / 2
        pts = np.array([[x_m + ox, y_m + oy], [x_m - ox, y_m - oy]])
        z = np.zeros(2) if heightmap is None else np.nan_to_num(heightmap.height_at(pts), nan=0.0)
        return cls(Foothold(float(pts[0, 0]), float(pts[0, 1]), float(z[0]), yaw_rad, "left"),
                   Foothold(float(pts[1, 0]), float(pts[1, 1]), float(z[1]), yaw_rad, "right"), swing)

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


@dataclass(frozen=True)
class FootstepPlannerConfig:
    """Search settings.

    Attributes:
        budget_s: wall-clock budget per search [s] (terrain preparation included).
        max_expansions: expansion cap.
        goal_tolerance_m: goal radius for the midpoint between the feet [m].
        heuristic_weight: multiplies the heuristic (1 = cost per metre of the cheapest straight step).
        window_m: side of the square planning window around the start [m]; None = the whole map.
        window_snap_m: the window centre is snapped to multiples of this [m] (reuse across cycles).
        check_every: expansions between wall-clock checks.
        unreachable_penalty: heuristic added for positions the heuristic grid marks unreachable (cost units);
            such states are searched last rather than pruned (the mid tier's body inflation is conservative).
        check_start_feasible: reject a start whose stance foot is not a feasible foothold (START_INVALID).
    """

    budget_s: float = 1.0
    max_expansions: int = 5_000_000
    goal_tolerance_m: float = 0.25
    heuristic_weight: float = 1.2
    window_m: float | None = None
    window_snap_m: float = 1.0
    check_every: int = 256
    unreachable_penalty: float = 1000.0
    check_start_feasible: bool = False

    def __post_init__(self) -> None:
        if not self.budget_s > 0 or self.max_expansions < 1 or self.goal_tolerance_m < 0:
            raise ValueError("budget_s and max_expansions must be positive, goal_tolerance_m non-negative")
        if self.heuristic_weight < 0 or (self.window_m is not None and self.window_m <= 0):
            raise ValueError("heuristic_weight must be >= 0 and window_m positive")


def straight_cost_per_m(robot: RobotSpec) -> float:
    """Cost per metre of the cheapest straight step (the heuristic's unit)."""
    rates = [f.cost / f.dx_m for f in robot.footsteps if f.dx_m > 0 and abs(f.dyaw_rad) < 1e-9]
    if not rates:
        rates = [f.cost / math.hypot(f.dx_m, f.dy_m) for f in robot.footsteps]
    return min(rates)


def admissible_cost_per_m(robot: RobotSpec) -> float:
    """A cost per metre of feet-midpoint motion no step can beat.

    A step moves the midpoint by half the swing foot's travel, at most ``(|offset| + longest reach) / 2``.
    """
    reach = robot.max_step_length_m
    return min(2 * f.cost / (math.hypot(f.dx_m, f.dy_m) + reach) for f in robot.footsteps)


def lattice_transitions(robot: RobotSpec, terrain: TerrainConfig, cell_size_m: float) -> np.ndarray:
    """Lattice offsets of the footstep set.

    Returns:
        (2, yaw_bins, T, 3) int32 ``(di, dj, dbin)`` for a new LEFT (index 0) or RIGHT (1) foot relative to
        the stance foot at each yaw bin.
    """
    lat = terrain.lattice_cells * cell_size_m
    out = np.zeros((2, terrain.yaw_bins, len(robot.footsteps), 3), np.int32)
    for side in (0, 1):
        sgn = 1.0 if side == 0 else -1.0
        for b in range(terrain.yaw_bins):
            yaw = b * terrain.yaw_step_rad
            c, s = math.cos(yaw), math.sin(yaw)
            for t, f in enumerate(robot.footsteps):
                dx, dy = f.dx_m, sgn * f.dy_m
                out[side, b, t] = (_round((c * dx - s * dy) / lat), _round((s * dx + c * dy) / lat),
                                   _round(sgn * f.dyaw_rad / terrain.yaw_step_rad))
    return out


def _round(v: float) -> int:
    """Round half away from zero (Python's ``round`` rounds half to even, which would bias the lattice)."""
    return int(math.copysign(math.floor(abs(v) + 0.5), v))


def foothold_is_feasible(heightmap: HeightMap, foothold: Foothold, robot: RobotSpec,
                         terrain: TerrainConfig | None = None) -> bool:
    """Whether the sole at ``foothold`` is a feasible foothold on ``heightmap`` (the search's own test)."""
    return evaluate_pose(heightmap, foothold.x_m, foothold.y_m, foothold.yaw_rad, robot,
                         terrain or TerrainConfig())[0]


def foothold_cost(heightmap: HeightMap, foothold: Foothold, robot: RobotSpec,
                  terrain: TerrainConfig | None = None) -> tuple[float, float] | None:
    """``(z_m, location cost)`` of a feasible foothold, None when infeasible."""
    ok, z, c = evaluate_pose(heightmap, foothold.x_m, foothold.y_m, foothold.yaw_rad, robot,
                             terrain or TerrainConfig())
    return (z, c) if ok else None


def swing_is_clear(heightmap: HeightMap, start: Foothold, end: Foothold, robot: RobotSpec,
                   terrain: TerrainConfig | None = None) -> bool:
    """Whether the swing from ``start`` to ``end`` clears the terrain (the search's own test).

    The foothold heights are taken from the feet themselves (``z_m``).
    """
    cfg = terrain or TerrainConfig()
    c = heightmap.cell_size_m
    r = cfg.swing_radius_for(robot, c)
    margin = int(math.ceil(r / c)) + 2
    ox, oy = heightmap.origin_xy
    ax, ay = (start.x_m - ox) / c, (start.y_m - oy) / c
    bx, by = (end.x_m - ox) / c, (end.y_m - oy) / c
    ny, nx = heightmap.shape
    ix0 = max(0, int(math.floor(min(ax, bx))) - margin)
    iy0 = max(0, int(math.floor(min(ay, by))) - margin)
    ix1 = min(nx, int(math.floor(max(ax, bx))) + margin + 1)
    iy1 = min(ny, int(math.floor(max(ay, by))) + margin + 1)
    if ix1 <= ix0 or iy1 <= iy0:
        return False
    grid = swing_grid(heightmap.heights_m[iy0:iy1, ix0:ix1], heightmap.state[iy0:iy1, ix0:ix1], r, c,
                      cfg.unknown_swing_height_m, cfg.low_side_height_m)
    limit = max(start.z_m, end.z_m) + robot.step_over_height_m
    return bool(swing_clear(grid, ax - ix0, ay - iy0, bx - ix0, by - iy0, limit))


@dataclass
class FootstepPlanner:
    """Plans footholds from a stance towards a goal position on a height map.

    Keeps the last window's terrain model and the search's index array between calls (reuse across step
    cycles); not thread-safe.
    """

    robot: RobotSpec
    config: FootstepPlannerConfig | None = None
    terrain: TerrainConfig | None = None
    _model: TerrainModel | None = field(default=None, init=False, repr=False)
    _index: np.ndarray | None = field(default=None, init=False, repr=False)
    _trans: dict[float, np.ndarray] = field(default_factory=dict, init=False, repr=False)

    def __post_init__(self) -> None:
        if self.config is None:
            self.config = FootstepPlannerConfig()
        if self.terrain is None:
            self.terrain = TerrainConfig()
        self._trans_cost = np.array([f.cost for f in self.robot.footsteps], np.float64)

    @property
    def cfg(self) -> FootstepPlannerConfig:
        assert self.config is not None
        return self.config

    @property
    def tcfg(self) -> TerrainConfig:
        assert self.terrain is not None
        return self.terrain

    @property
    def cost_per_m(self) -> float:
        """Cost per metre of the cheapest straight step: the heuristic's scale at weight 1."""
        return straight_cost_per_m(self.robot)

    @property
    def admissible_weight(self) -> float:
        """The largest ``heuristic_weight`` for which the heuristic never overestimates (optimal plans)."""
        return admissible_cost_per_m(self.robot) / self.cost_per_m

    @property
    def model(self) -> TerrainModel | None:
        """The terrain model of the last search."""
        return self._model

    def window_box(self, heightmap: HeightMap, start: Stance,
                   window_box_xy: tuple[float, float, float, float] | None = None) -> tuple[int, int, int, int]:
        """The map-cell box (ix0, iy0, ix1, iy1) of the planning window (see the window rule above)."""
        c = heightmap.cell_size_m
        ny, nx = heightmap.shape
        k = self.tcfg.lattice_cells
        if window_box_xy is None and self.cfg.window_m is None:
            return (0, 0, nx, ny)
        if window_box_xy is None:
            snap = self.cfg.window_snap_m
            mx, my = start.midpoint_xy
            if snap > 0:
                mx, my = round(mx / snap) * snap, round(my / snap) * snap
            half = float(self.cfg.window_m or 0.0) / 2
            window_box_xy = (mx - half, my - half, mx + half, my + half)
        ox, oy = heightmap.origin_xy
        ix0 = int(math.floor((window_box_xy[0] - ox) / c))
        iy0 = int(math.floor((window_box_xy[1] - oy) / c))
        ix1 = int(math.ceil((window_box_xy[2] - ox) / c))
        iy1 = int(math.ceil((window_box_xy[3] - oy) / c))
        ix0, iy0 = max(0, ix0 - ix0 % k), max(0, iy0 - iy0 % k)
        return (ix0, iy0, min(nx, ix1), min(ny, iy1))

    def prepare(self, heightmap: HeightMap, box: tuple[int, int, int, int]) -> TerrainModel:
        """The terrain model of ``box`` (reused when unchanged)."""
        model = build_terrain_model(heightmap, box, self.robot, self.tcfg, self._model)
        if model is not self._model:
            self._model = model
            shape = (2, self.tcfg.yaw_bins, *model.lattice_shape)
            if self._index is None or self._index.shape != shape:
                self._index = np.full(shape, -1, np.int32)
        return model

    def plan(self, heightmap: HeightMap, start: Stance, goal_xy: tuple[float, float], heuristic: Heuristic,
             *, budget: SearchBudget | None = None, goal_tolerance_m: float | None = None,
             heuristic_weight: float | None = None, budget_s: float | None = None,
             max_expansions: int | None = None, seed: FootstepPlan | None = None,
             window_box_xy: tuple[float, float, float, float] | None = None) -> FootstepPlan:
        """Plan footholds from ``start`` until the feet's midpoint is within the goal tolerance.

        Args:
            heightmap: the map to plan on (sensed or ground truth).
            start: the current stance; its swing foot moves first.
            goal_xy: goal position for the midpoint between the feet [m].
            heuristic: cost-to-go estimate in metres; ``heuristic.grid()`` None means Euclidean to ``goal_xy``.
            budget: the search budget; seconds: ``budget_s`` with ``config.max_expansions`` as the cap;
                expansions: that many at most and no wall-clock cap. None: ``budget_s`` and ``max_expansions``.
            goal_tolerance_m: goal radius for the feet's midpoint [m], default ``config.goal_tolerance_m``.
            heuristic_weight: weight of the heuristic, default ``config.heuristic_weight``.
            budget_s: wall-clock budget, default ``config.budget_s`` (ignored with ``budget``).
            max_expansions: expansion cap, default ``config.max_expansions`` (ignored with ``budget``).
            seed: the previous plan's unused remainder (module docstring, "Seeding").
            window_box_xy: (xmin, ymin, xmax, ymax) planning window [m], overriding ``config.window_m``.

        Returns:
            the plan: COMPLETE (goal reached), PARTIAL (best partial: the expanded state with the lowest
            heuristic, at least one step and a feasible step after it), NO_PLAN (no feasible step) or START_INVALID.
        """
        import time

        t0 = time.perf_counter()
        cfg, tcfg = self.cfg, self.tcfg
        if budget is not None:
            budget_s = math.inf if budget.expansions is not None else budget.seconds
            max_expansions = budget.expansions
        wall_s = cfg.budget_s if budget_s is None else budget_s
        cap = cfg.max_expansions if max_expansions is None else max_expansions
        tolerance_m = cfg.goal_tolerance_m if goal_tolerance_m is None else goal_tolerance_m
        weight = cfg.heuristic_weight if heuristic_weight is None else heuristic_weight
        box = self.window_box(heightmap, start, window_box_xy)
        model = self.prepare(heightmap, box)
        assert self._index is not None
        c = model.cell_size_m
        stance, swing = start.stance_foot, start.swing_foot
        si, sj = model.lattice_index(stance.x_m, stance.y_m)
        invalid = not model.in_lattice(si, sj) or swing.side == stance.side
        if not invalid and cfg.check_start_feasible:
            invalid = not foothold_is_feasible(heightmap, stance, self.robot, tcfg)
        if invalid:
            return FootstepPlan(PlanStatus.START_INVALID, (), 0.0, 0, time.perf_counter() - t0, start)

        trans = self._trans.get(c)
        if trans is None:
            trans = self._trans[c] = lattice_transitions(self.robot, tcfg, c)
        new_sign = 1.0 if swing.side == "left" else -1.0
        root_succ = np.zeros((len(self.robot.footsteps), 3), np.int32)
        cy_, sy_ = math.cos(stance.yaw_rad), math.sin(stance.yaw_rad)
        for t, f in enumerate(self.robot.footsteps):
            dx, dy = f.dx_m, new_sign * f.dy_m
            i, j = model.lattice_index(stance.x_m + cy_ * dx - sy_ * dy, stance.y_m + sy_ * dx + cy_ * dy)
            root_succ[t] = (i, j, tcfg.yaw_bin(stance.yaw_rad + new_sign * f.dyaw_rad))
        sx, sy = model.to_cells(stance.x_m, stance.y_m)
        wx, wy = model.to_cells(swing.x_m, swing.y_m)
        root_f = np.array([sx, sy, stance.z_m, wx, wy, swing.z_m], np.float64)
        root_i = np.array([tcfg.yaw_bin(stance.yaw_rad), _SIDE_INDEX[stance.side], tcfg.yaw_bin(swing.yaw_rad)],
                          np.int32)
        seeds = self._seed_array(model, seed, start)

        p = np.zeros(fs.N_PARAMS, np.float64)
        p[fs.P_SUPPORT_TOL] = model.support_tol_m
        p[fs.P_MIN_SUPPORT] = tcfg.min_support_fraction
        p[fs.P_MAX_UNKNOWN] = tcfg.max_unknown_fraction
        p[fs.P_W_SUPPORT] = tcfg.support_weight
        p[fs.P_W_ROUGH] = tcfg.roughness_weight
        p[fs.P_W_HEIGHT] = tcfg.height_change_weight
        p[fs.P_MAX_UP] = self.robot.max_step_up_m
        p[fs.P_MAX_DOWN] = self.robot.max_step_down_m
        p[fs.P_STEP_OVER] = self.robot.step_over_height_m
        gx, gy = model.to_cells(goal_xy[0], goal_xy[1])
        p[fs.P_GOAL_X], p[fs.P_GOAL_Y] = gx, gy
        p[fs.P_GOAL_TOL] = tolerance_m / c
        p[fs.P_H_SCALE] = weight * self.cost_per_m * c
        p[fs.P_H_UNREACHABLE] = cfg.unreachable_penalty
        grid = heuristic.grid()
        if grid is not None:
            hvals = np.ascontiguousarray(grid.values_m, dtype=np.float64)
            p[fs.P_HG_OFF_X] = (grid.origin_xy[0] - model.origin_xy[0]) / c
            p[fs.P_HG_OFF_Y] = (grid.origin_xy[1] - model.origin_xy[1]) / c
            p[fs.P_HG_RATIO] = grid.cell_size_m / c
            p[fs.P_HG_INV_C] = 1.0 / c
        else:
            hvals = np.zeros((1, 1), np.float64)
        p[fs.P_BUDGET_S] = max(0.0, wall_s - (time.perf_counter() - t0))

        (status, expansions, _elapsed, cost, path_i, path_z, generated, n_seeds,
         exhausted) = fs.footstep_astar(
            model.heights, model.state, model.swing, model.fp_off, model.fp_n, model.fh_status, model.fh_z,
            model.fh_cost, model.k, p, trans, self._trans_cost, root_f, root_i, root_succ, seeds, hvals,
            grid is not None, self._index, int(cap), int(max(1, cfg.check_every)))
        footholds = tuple(
            Foothold(*model.lattice_xy(int(r[0]), int(r[1])), float(z), tcfg.bin_yaw_rad(int(r[2])),
                     _SIDES[int(r[3])])
            for r, z in zip(path_i, path_z, strict=True))
        st = {fs.STATUS_COMPLETE: PlanStatus.COMPLETE, fs.STATUS_PARTIAL: PlanStatus.PARTIAL,
              fs.STATUS_NO_PLAN: PlanStatus.NO_PLAN}[int(status)]
        if st is PlanStatus.PARTIAL and not footholds:
            st = PlanStatus.NO_PLAN
        elapsed = time.perf_counter() - t0
        log.debug("footstep plan: %s, %d steps, %d expansions, %.1f ms", st.value, len(footholds), expansions,
                  elapsed * 1000)
        return FootstepPlan(st, footholds, float(cost), int(expansions), elapsed, start, int(generated),
                            int(n_seeds), bool(exhausted))

    def _seed_array(self, model: TerrainModel, seed: FootstepPlan | None, start: Stance) -> np.ndarray:
        """The seed's footholds as lattice ``(i, j, bin)`` rows, cut at the first that is off the lattice."""
        rows: list[tuple[int, int, int]] = []
        if seed is None or not seed.footholds or seed.footholds[0].side != start.swing:
            return np.zeros((0, 3), np.int32)
        tol = 1e-6 + 1e-3 * model.cell_size_m
        for f in seed.footholds:
            i, j = model.lattice_index(f.x_m, f.y_m)
            x, y = model.lattice_xy(i, j)
            if abs(x - f.x_m) > tol or abs(y - f.y_m) > tol or not model.in_lattice(i, j):
                break
            rows.append((i, j, self.tcfg.yaw_bin(f.yaw_rad)))
        return np.array(rows, np.int32).reshape(-1, 3)
