"""The low tier: footstep planning over the height map (paper section 3.4).

An A* search over the robot's fixed footstep set (``robots/biped.yaml``), compiled with numba
(:mod:`bipedsim.planning.kernels.footstep_astar`), on a lattice of foot poses (:mod:`.lattice`) inside a
planning window of the map.

Costs, per step: the transition's own cost + the new foothold's location cost + ``height_change_weight`` per
metre of height change from the stance foot (:mod:`bipedsim.planning.footsteps.terrain`). Rejected: infeasible
footholds, height changes beyond ``max_step_up``/``max_step_down``, swings whose swept terrain rises more
than ``step_over_height`` above the higher of the two footholds.

Heuristic (:class:`bipedsim.planning.heuristic.Heuristic`): the estimate in metres for the midpoint between
the feet, minus the goal tolerance, times the cost per metre of the cheapest straight step, times
``heuristic_weight`` (an epsilon as in ARA*; values above :attr:`FootstepPlanner.admissible_weight` make the
search greedier and the plan possibly costlier). The compiled search looks the estimate up in the heuristic's
grid (``heuristic.grid()``; None: the straight line to the search goal); the planner asks ``estimate_m`` for
the start (:attr:`FootstepPlan.start_estimate_m`: ``inf`` when the heuristic sees no way to the goal).

Goal: the midpoint between the feet within ``goal_tolerance_m`` of the goal, any yaw.

Budget (:class:`SearchBudget`): seconds (a wall-clock cap, terrain preparation included, plus the config's
``max_expansions``) or expansions (an expansion cap and no clock: the same inputs give the same plan on any
machine under any load).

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
as an incumbent complete plan returned if the search runs out of budget first. A replan after one executed
step thus starts from the previous plan's work.

Dead ends: a partial plan never ends at a stance from which no step is feasible (e.g. facing a wall with the
swing foot on the wall's side): the robot would have to stand there for good.
"""

from __future__ import annotations

import logging
import math
import time
from dataclasses import dataclass, field

import numpy as np

from bipedsim.errors import OptionsError
from bipedsim.planning.footsteps.config import FootstepConfig, SearchBudget, check_search_weight
from bipedsim.planning.footsteps.lattice import (
    admissible_cost_per_m,
    lattice_transitions,
    straight_cost_per_m,
    transition_costs,
)
from bipedsim.planning.footsteps.terrain import (
    TerrainConfig,
    TerrainModel,
    build_terrain_model,
    foothold_is_feasible,
    lattice_tilt_rad,
    map_frame,
)
from bipedsim.planning.footsteps.types import SIDES, Foothold, FootstepPlan, PlanStatus, Stance
from bipedsim.planning.heuristic import Heuristic
from bipedsim.planning.kernels import footstep_astar as fs
from bipedsim.robot.spec import RobotSpec
from bipedsim.sensing.tiled_heightmap import AnyHeightMap

log = logging.getLogger(__name__)

_SIDE_INDEX = {"left": 0, "right": 1}
_STATUS = {fs.STATUS_COMPLETE: PlanStatus.COMPLETE, fs.STATUS_PARTIAL: PlanStatus.PARTIAL,
           fs.STATUS_NO_PLAN: PlanStatus.NO_PLAN}
#: The compiled search's heuristic grid when the heuristic has none (the straight line is used).
_NO_GRID = np.zeros((1, 1), np.float64)


@dataclass
class FootstepPlanner:
    """Plans footholds from a stance towards a goal position on a height map.

    Keeps the last window's terrain model and the search's index array between calls (reuse across step
    cycles); not thread-safe.

    Args:
        robot: the robot (footstep set, sole, step limits).
        config: the tier's settings (default: a run's).
    """

    robot: RobotSpec
    config: FootstepConfig = field(default_factory=FootstepConfig)
    _model: TerrainModel | None = field(default=None, init=False, repr=False)
    _index: np.ndarray | None = field(default=None, init=False, repr=False)
    _trans: dict[float, np.ndarray] = field(default_factory=dict, init=False, repr=False)

    def __post_init__(self) -> None:
        self._trans_cost = transition_costs(self.robot)
        self._step_limits = np.ascontiguousarray(self.robot.step_limits(), dtype=np.float64)

    @property
    def terrain(self) -> TerrainConfig:
        """The foothold and swing settings (``config.terrain``)."""
        return self.config.terrain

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

    def window_box(self, heightmap: AnyHeightMap, start: Stance,
                   window_box_xy: tuple[float, float, float, float] | None = None) -> tuple[int, int, int, int]:
        """The map-cell box (ix0, iy0, ix1, iy1) of the planning window (see the window rule above)."""
        frame = map_frame(heightmap)
        k = self.terrain.lattice_cells
        if window_box_xy is None and self.config.window_m is None:
            return (0, 0, frame.nx, frame.ny)
        if window_box_xy is None:
            snap = self.config.window_snap_m
            mx, my = start.midpoint_xy
            if snap > 0:
                mx, my = round(mx / snap) * snap, round(my / snap) * snap
            half = float(self.config.window_m or 0.0) / 2
            window_box_xy = (mx - half, my - half, mx + half, my + half)
        fx0, fy0 = frame.cell_coords(window_box_xy[0], window_box_xy[1])
        fx1, fy1 = frame.cell_coords(window_box_xy[2], window_box_xy[3])
        ix0, iy0 = int(math.floor(fx0)), int(math.floor(fy0))
        ix1, iy1 = int(math.ceil(fx1)), int(math.ceil(fy1))
        ix0, iy0 = max(0, ix0 - ix0 % k), max(0, iy0 - iy0 % k)
        return (ix0, iy0, min(frame.nx, ix1), min(frame.ny, iy1))

    def prepare(self, heightmap: AnyHeightMap, box: tuple[int, int, int, int]) -> TerrainModel:
        """The terrain model of ``box`` (reused when unchanged)."""
        model = build_terrain_model(heightmap, box, self.robot, self.terrain, self._model)
        if model is not self._model:
            self._model = model
            shape = (2, *model.lattice_shape, self.terrain.yaw_bins)
            if self._index is None or self._index.shape != shape:
                self._index = np.full(shape, -1, np.int32)
        return model

    def plan(self, heightmap: AnyHeightMap, start: Stance, goal_xy: tuple[float, float], heuristic: Heuristic,
             *, budget: SearchBudget | None = None, goal_tolerance_m: float | None = None,
             heuristic_weight: float | None = None, seed: FootstepPlan | None = None,
             window_box_xy: tuple[float, float, float, float] | None = None,
             max_expansions: int | None = None, anytime_weight: float | None = None) -> FootstepPlan:
        """Plan footholds from ``start`` until the feet's midpoint is within the goal tolerance.

        Per-call values override the config's (None: the config's).

        Args:
            heightmap: the map to plan on (sensed or ground truth).
            start: the current stance; its swing foot moves first.
            goal_xy: goal position for the midpoint between the feet [m].
            heuristic: cost-to-go estimate in metres (module docstring, "Heuristic").
            budget: the search budget; None: ``config.budget``.
            goal_tolerance_m: goal radius [m] (>= 0); None: ``config.goal_tolerance_m``.
            heuristic_weight: heuristic weight (any finite value >= 0, e.g. below 1 for optimal plans with an
                admissible heuristic); None: ``config.heuristic_weight``.
            seed: the previous plan's unused remainder (module docstring, "Seeding").
            window_box_xy: (xmin, ymin, xmax, ymax) planning window [m], overriding ``config.window_m``.
            max_expansions: a further expansion cap of this search (None: only the budget's).
            anytime_weight: the anytime search's first weight (None: ``config.anytime_weight``; at or below the
                weight: plain A*).

        Returns:
            the plan: COMPLETE (goal reached), PARTIAL (best partial: the expanded state with the lowest
            heuristic, at least one step and a feasible step after it), NO_PLAN (no feasible step) or START_INVALID.

        Raises:
            OptionsError: a per-call weight or tolerance out of range.
        """
        t0 = time.perf_counter()
        cfg, tcfg = self.config, self.terrain
        budget = cfg.budget if budget is None else budget
        tolerance = cfg.goal_tolerance_m if goal_tolerance_m is None else _check_tolerance(goal_tolerance_m)
        weight = cfg.heuristic_weight if heuristic_weight is None else check_search_weight(heuristic_weight)
        start_estimate_m = float(heuristic.estimate_m(*start.midpoint_xy))
        if not math.isfinite(start_estimate_m):
            log.debug("footstep plan: the heuristic sees no way from %s to the goal", start.midpoint_xy)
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
            return FootstepPlan(PlanStatus.START_INVALID, (), 0.0, 0, time.perf_counter() - t0, start,
                                start_estimate_m=start_estimate_m)

        trans = self._trans.get(c)
        if trans is None:
            trans = self._trans[c] = lattice_transitions(self.robot, tcfg, c)
        root_f, root_i, root_succ = self._root(model, start)
        seeds = self._seed_array(model, seed, start)
        grid = heuristic.grid()
        gx, gy = model.to_cells(goal_xy[0], goal_xy[1])
        if budget.expansions is not None:
            cap, budget_s = budget.expansions, math.inf
        else:
            assert budget.seconds is not None
            cap, budget_s = cfg.max_expansions, max(0.0, budget.seconds - (time.perf_counter() - t0))
        if max_expansions is not None:
            cap = min(cap, max(1, int(max_expansions)))
        if grid is not None:
            hvals = np.ascontiguousarray(grid.values_m, dtype=np.float64)
            off_x, off_y = model.frame.cell_coords(*grid.origin_xy)
            ratio, inv_c = grid.cell_size_m / c, 1.0 / c
        else:
            hvals, off_x, off_y, ratio, inv_c = _NO_GRID, 0.0, 0.0, 0.0, 0.0
        params = fs.SearchParams(
            support_tol_m=model.support_tol_m, min_support=tcfg.min_support_fraction,
            max_unknown=tcfg.max_unknown_fraction, support_weight=tcfg.support_weight,
            roughness_weight=tcfg.roughness_weight, height_change_weight=tcfg.height_change_weight,
            max_step_up_m=self.robot.max_step_up_m, max_step_down_m=self.robot.max_step_down_m,
            step_over_height_m=self.robot.step_over_height_m, goal_x=gx, goal_y=gy, goal_tol=tolerance / c,
            h_scale=weight * self.cost_per_m * c, h_unreachable=cfg.unreachable_penalty, budget_s=budget_s,
            grid_off_x=off_x, grid_off_y=off_y, grid_ratio=ratio, grid_inv_cell=inv_c, cell_size_m=c,
            max_slope_rad=tcfg.max_slope_rad, slope_weight=tcfg.slope_weight, bump_weight=tcfg.bump_weight,
            step_limits=self._step_limits)

        w0 = cfg.anytime_weight if anytime_weight is None else check_search_weight(anytime_weight)
        eps0 = w0 / weight if w0 is not None and weight > 0 and w0 > weight else 1.0
        eps_step = cfg.anytime_weight_step / weight if weight > 0 else 1.0
        (status, expansions, _elapsed, cost, path_i, path_z, generated, n_seeds, exhausted,
         bound) = fs.footstep_astar(model.arrays, params, trans, self._trans_cost, root_f, root_i, root_succ,
                                    seeds, hvals, grid is not None, self._index, int(cap), int(cfg.check_every),
                                    float(eps0), float(eps_step))
        footholds = tuple(self._foothold(model, r, float(z)) for r, z in zip(path_i, path_z, strict=True))
        st = _STATUS[int(status)]
        if st is PlanStatus.PARTIAL and not footholds:
            st = PlanStatus.NO_PLAN
        # the kernel's bound is relative to the heuristic at this weight; the plan's, to the admissible one (a
        # weight above the admissible one multiplies the bound by their ratio)
        epsilon = (float(bound) * max(1.0, weight / self.admissible_weight)
                   if st is PlanStatus.COMPLETE and math.isfinite(bound) else None)
        elapsed = time.perf_counter() - t0
        log.debug("footstep plan: %s, %d steps, %d expansions, %.1f ms", st.value, len(footholds), expansions,
                  elapsed * 1000)
        return FootstepPlan(st, footholds, float(cost), int(expansions), elapsed, start, int(generated),
                            int(n_seeds), bool(exhausted), start_estimate_m, epsilon)

    def _foothold(self, model: TerrainModel, row: np.ndarray, z_m: float) -> Foothold:
        """The foothold of a path row ``[i, j, bin, side]``, tilted as its resting plane is."""
        i, j, b = int(row[0]), int(row[1]), int(row[2])
        yaw = self.terrain.bin_yaw_rad(b)
        pitch, roll = lattice_tilt_rad(model, i, j, b, self.terrain)
        return Foothold(*model.lattice_xy(i, j), z_m, yaw, SIDES[int(row[3])], pitch_rad=pitch, roll_rad=roll)

    def _root(self, model: TerrainModel, start: Stance) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The start stance for the compiled search: ``root_f`` (6,) float64, ``root_i`` (3,) int32 and the
        lattice poses ``root_succ`` (T, 3) int32 of every transition from the stance foot's exact pose."""
        tcfg = self.terrain
        stance, swing = start.stance_foot, start.swing_foot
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
        return root_f, root_i, root_succ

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
            rows.append((i, j, self.terrain.yaw_bin(f.yaw_rad)))
        return np.array(rows, np.int32).reshape(-1, 3)


def _check_tolerance(goal_tolerance_m: float) -> float:
    if not (math.isfinite(goal_tolerance_m) and goal_tolerance_m >= 0):
        raise OptionsError(f"goal_tolerance_m must be a finite number >= 0, got {goal_tolerance_m}")
    return float(goal_tolerance_m)
