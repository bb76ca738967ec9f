"""Tests of the footstep planner (low tier)."""

from __future__ import annotations

import heapq
import math
import time

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from bipedsim.planning.footsteps import (
    Foothold,
    FootstepConfig,
    FootstepPlan,
    FootstepPlanner,
    PlanStatus,
    SearchBudget,
    Stance,
    TerrainConfig,
    body_is_clear,
    foothold_cost,
    foothold_is_feasible,
    lattice_transitions,
    swing_is_clear,
)
from bipedsim.planning.heuristic import EuclideanHeuristic
from bipedsim.planning.kernels.body import body_clear
from bipedsim.planning.kernels.foothold import eval_foothold, swing_clear
from bipedsim.robot.spec import RobotSpec, load_robot
from bipedsim.sensing.heightmap import SIDE, SURFACE, UNKNOWN, HeightMap


@pytest.fixture(scope="module")
def robot() -> RobotSpec:
    return load_robot()


def whole_map(**kw: object) -> FootstepConfig:
    """Planner settings for these tests: the whole map as the window, weight 1.2, swings blocked by unknown and
    SIDE cells (overridden by ``kw``)."""
    base: dict[str, object] = {"window_m": None, "heuristic_weight": 1.2, "terrain": TerrainConfig.strict_swing()}
    return FootstepConfig(**{**base, **kw})  # type: ignore[arg-type]


def flat_map(size_xy: tuple[float, float], cell: float = 0.02) -> HeightMap:
    hm = HeightMap.empty(size_xy, cell)
    hm.state[:] = SURFACE
    hm.version = 1
    return hm


def add_box(hm: HeightMap, x0: float, y0: float, x1: float, y1: float, h: float) -> None:
    c = hm.cell_size_m
    hm.heights_m[int(y0 / c):int(math.ceil(y1 / c)), int(x0 / c):int(math.ceil(x1 / c))] = h
    hm.version += 1


def check_plan(plan: FootstepPlan, hm: HeightMap, robot: RobotSpec, planner: FootstepPlanner) -> None:
    """Every step is a transition of the set, feet alternate, footholds feasible, swings clear, limits hold."""
    assert plan.start is not None
    tcfg = planner.terrain
    lat = tcfg.lattice_cells * hm.cell_size_m
    stance = plan.start
    for n, f in enumerate(plan.footholds):
        assert f.side == stance.swing, f"step {n}: feet do not alternate"
        fixed, moving = stance.stance_foot, stance.swing_foot
        assert foothold_is_feasible(hm, f, robot, tcfg), f"step {n}: infeasible foothold {f}"
        zc = foothold_cost(hm, f, robot, tcfg)
        assert zc is not None and abs(zc[0] - f.z_m) < 1e-5
        dz = f.z_m - fixed.z_m
        assert -robot.max_step_down_m - 1e-6 <= dz <= robot.max_step_up_m + 1e-6
        assert swing_is_clear(hm, moving, f, robot, tcfg), f"step {n}: swing from {moving} to {f} not clear"
        assert body_is_clear(hm, fixed, f, robot, tcfg), f"step {n}: body of stance {fixed}, {f} not clear"
        # relative pose in the stance foot's frame, mirrored for a right swing
        c, s = math.cos(fixed.yaw_rad), math.sin(fixed.yaw_rad)
        rx, ry = f.x_m - fixed.x_m, f.y_m - fixed.y_m
        u, v = c * rx + s * ry, -s * rx + c * ry
        sgn = 1.0 if f.side == "left" else -1.0
        dyaw = math.remainder(f.yaw_rad - fixed.yaw_rad, 2 * math.pi) * sgn
        tol = lat * 0.75 if n > 0 else lat * 0.75 + 0.45 * tcfg.yaw_step_rad / 2
        assert any(math.hypot(u - t.dx_m, sgn * v - t.dy_m) <= tol
                   and abs(math.remainder(dyaw - t.dyaw_rad, 2 * math.pi)) <= tcfg.yaw_step_rad / 2 + 1e-6
                   for t in robot.footsteps), f"step {n}: ({u:.3f}, {v:.3f}, {dyaw:.3f}) is no transition"
        stance = stance.after(f)


@st.composite
def terrains(draw: st.DrawFn) -> HeightMap:
    hm = flat_map((2.0, 1.2))
    for _ in range(draw(st.integers(0, 4))):
        x0 = draw(st.floats(0.5, 1.6))
        y0 = draw(st.floats(0.0, 1.0))
        w = draw(st.floats(0.04, 0.4))
        d = draw(st.floats(0.04, 0.6))
        h = draw(st.sampled_from([0.03, 0.06, 0.1, 0.14, 0.3, 1.0]))
        add_box(hm, x0, y0, x0 + w, y0 + d, h)
    if draw(st.booleans()):
        x0 = draw(st.floats(0.6, 1.5))
        hm.state[:, int(x0 / 0.02):int(x0 / 0.02) + 3] = UNKNOWN
    return hm


@settings(max_examples=12, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(hm=terrains(), yaw=st.sampled_from([0.0, 0.3, -0.2]))
def test_property_plans_are_valid(robot: RobotSpec, hm: HeightMap, yaw: float) -> None:
    planner = FootstepPlanner(robot, whole_map(budget_s=5.0, max_expansions=100_000))
    start = Stance.initial(0.3, 0.6, yaw, robot.stance_width_m, hm)
    plan = planner.plan(hm, start, (1.8, 0.6), EuclideanHeuristic((1.8, 0.6)))
    assert plan.status in (PlanStatus.COMPLETE, PlanStatus.PARTIAL, PlanStatus.NO_PLAN)
    check_plan(plan, hm, robot, planner)
    if plan.reached_goal:
        mid = plan.midpoints_xy()[-1]
        assert math.dist(mid, (1.8, 0.6)) <= 0.25 + 1e-9
    # unknown cells are never stood on
    for f in plan.footholds:
        ix, iy = hm.cell_index(np.array([[f.x_m, f.y_m]]))
        assert hm.state[iy[0], ix[0]] == SURFACE


def reference_cost(planner: FootstepPlanner, hm: HeightMap, start: Stance, goal: tuple[float, float],
                   path: list[tuple[int, int, int, int]] | None = None) -> float:
    """Exhaustive uniform-cost search (pure Python, heapq) over the same successor model; inf if none.

    ``path``, when given, receives the optimal lattice states ``(i, j, bin, side)``.
    """
    robot, tcfg = planner.robot, planner.terrain
    model = planner.prepare(hm, (0, 0, hm.shape[1], hm.shape[0]))
    c = hm.cell_size_m
    k = tcfg.lattice_cells
    trans = lattice_transitions(robot, tcfg, c)
    heights = np.ascontiguousarray(hm.heights_m, np.float32)
    state = np.ascontiguousarray(hm.state, np.uint8)
    foot_cache: dict[tuple[int, int, int], tuple[bool, float, float]] = {}
    nly, nlx = model.lattice_shape

    def foot(i: int, j: int, b: int) -> tuple[bool, float, float]:
        key = (i, j, b)
        if key not in foot_cache:
            if not (0 <= i < nlx and 0 <= j < nly):
                foot_cache[key] = (False, 0.0, 0.0)
            else:
                ok, z, cost = eval_foothold(heights, state, k * i, k * j, b, model.fp_off, model.fp_n,
                                            tcfg.support_tol_m, tcfg.min_support_fraction,
                                            tcfg.max_unknown_fraction, tcfg.support_weight, tcfg.roughness_weight,
                                            c, tcfg.max_slope_rad, tcfg.slope_weight, tcfg.bump_weight)
                foot_cache[key] = (ok, float(np.float32(z)), float(np.float32(cost)))
        return foot_cache[key]

    sf, wf = start.stance_foot, start.swing_foot
    # node: (x_cells, y_cells, z, i, j, b, side); the swing foot of a node is its parent's foot
    root = ((sf.x_m / c, sf.y_m / c, sf.z_m, -1, -1, tcfg.yaw_bin(sf.yaw_rad), 0 if sf.side == "left" else 1),
            (wf.x_m / c, wf.y_m / c, wf.z_m))
    sgn = 1.0 if wf.side == "left" else -1.0
    root_succ = []
    for f in robot.footsteps:
        cy, sy = math.cos(sf.yaw_rad), math.sin(sf.yaw_rad)
        i, j = model.lattice_index(sf.x_m + cy * f.dx_m - sy * sgn * f.dy_m, sf.y_m + sy * f.dx_m + cy * sgn * f.dy_m)
        root_succ.append((i, j, tcfg.yaw_bin(sf.yaw_rad + sgn * f.dyaw_rad)))
    gx, gy = goal[0] / c, goal[1] / c
    tol = planner.config.goal_tolerance_m / c
    best: dict[object, float] = {"root": 0.0}
    parent: dict[object, object] = {}
    info: dict[object, tuple[tuple[float, ...], tuple[float, float, float]]] = {"root": root}
    heap: list[tuple[float, int, object]] = [(0.0, 0, "root")]
    closed: set[object] = set()
    counter = 1
    while heap:
        g, _, key = heapq.heappop(heap)
        if key in closed:
            continue
        closed.add(key)
        (x, y, z, i0, j0, b0, side0), (px, py, pz) = info[key]
        if math.hypot((x + px) / 2 - gx, (y + py) / 2 - gy) <= tol:
            while path is not None and key != "root":
                path.insert(0, key)  # type: ignore[arg-type]
                key = parent[key]
            return g
        side = 1 - int(side0)
        for t, fstep in enumerate(robot.footsteps):
            if key == "root":
                i, j, b = root_succ[t]
            else:
                di, dj, db = trans[side, int(b0), t]
                i, j, b = int(i0) + int(di), int(j0) + int(dj), (int(b0) + int(db)) % tcfg.yaw_bins
            nkey = (i, j, b, side)
            if nkey in closed:
                continue
            ok, zn, lc = foot(i, j, b)
            if not ok:
                continue
            dz = zn - z
            if dz > robot.max_step_up_m + 1e-9 or -dz > robot.max_step_down_m + 1e-9:
                continue
            gn = g + fstep.cost + lc + tcfg.height_change_weight * abs(dz)
            if gn >= best.get(nkey, math.inf) - 1e-12:
                continue
            xn, yn = k * i + 0.5, k * j + 0.5
            if not swing_clear(model.swing, px, py, xn, yn, max(pz, zn) + robot.step_over_height_m):
                continue
            if not body_clear(model.body, x, y, z, int(b0), xn, yn, zn, b, tcfg.yaw_bins):
                continue
            best[nkey] = gn
            parent[nkey] = key
            info[nkey] = ((xn, yn, zn, i, j, b, side), (x, y, z))
            heapq.heappush(heap, (gn, counter, nkey))
            counter += 1
    return math.inf


@pytest.mark.parametrize("case", range(3))
def test_cost_equals_exhaustive_search(robot: RobotSpec, case: int) -> None:
    rng = np.random.default_rng(case)
    hm = flat_map((1.2, 1.2 if case == 1 else 0.8))  # case 1: room for the body beside the tall box
    hm.heights_m[:] = rng.uniform(0.0, 0.006, hm.shape).astype(np.float32)   # rough: breaks cost ties
    add_box(hm, 0.5 + 0.05 * case, 0.0, 0.56 + 0.05 * case, 0.5 + 0.1 * case, [0.08, 0.3, 0.11][case])
    if case == 2:
        add_box(hm, 0.7, 0.5, 0.8, 0.8, 0.1)
    planner = FootstepPlanner(robot, whole_map(budget_s=60.0))
    start = Stance.initial(0.2, 0.4, 0.0, robot.stance_width_m, hm)
    goal = (1.0, 0.4)
    ref = reference_cost(planner, hm, start, goal)
    plan = planner.plan(hm, start, goal, EuclideanHeuristic(goal), heuristic_weight=0.0)  # uniform-cost search
    assert math.isfinite(ref) and plan.reached_goal
    assert plan.cost == pytest.approx(ref, rel=1e-6, abs=1e-6)
    # an admissible heuristic finds the same optimal cost with fewer expansions
    fast = FootstepPlanner(robot, whole_map(budget_s=60.0))
    plan2 = fast.plan(hm, start, goal, EuclideanHeuristic(goal), heuristic_weight=planner.admissible_weight)
    assert plan2.cost == pytest.approx(ref, rel=1e-6, abs=1e-6)
    assert plan2.expansions <= plan.expansions
    check_plan(plan, hm, robot, planner)


@pytest.mark.parametrize("case", range(3))
def test_anytime_plans_hold_their_bound(robot: RobotSpec, case: int) -> None:
    """The anytime search's plans cost at most epsilon x the optimum (a uniform-cost search), per first weight."""
    rng = np.random.default_rng(10 + case)
    hm = flat_map((1.6, 1.3 if case == 1 else 0.9))  # case 1: room for the body beside the tall box
    hm.heights_m[:] = rng.uniform(0.0, 0.006, hm.shape).astype(np.float32)
    add_box(hm, 0.6 + 0.05 * case, 0.0, 0.66 + 0.05 * case, 0.55 + 0.1 * case, [0.08, 0.3, 0.11][case])
    start = Stance.initial(0.2, 0.45, 0.0, robot.stance_width_m, hm)
    goal = (1.35, 0.45)
    optimal = FootstepPlanner(robot, whole_map(budget_s=60.0)).plan(hm, start, goal, EuclideanHeuristic(goal),
                                                                    heuristic_weight=0.0)
    assert optimal.reached_goal and optimal.epsilon == 1.0
    planner = FootstepPlanner(robot, whole_map(budget_s=60.0))
    aw = planner.admissible_weight
    for first in (3.0, 2.0):
        # one round only (the cap stops it after the first plan), then every round down to the admissible weight
        greedy = planner.plan(hm, start, goal, EuclideanHeuristic(goal), heuristic_weight=aw,
                              anytime_weight=first * aw, budget=SearchBudget.of_expansions(10_000_000))
        assert greedy.reached_goal and greedy.epsilon is not None and greedy.epsilon >= 1.0
        assert greedy.cost <= greedy.epsilon * optimal.cost + 1e-9
        # the last round is at epsilon 1; feasibility that depends on the parent (swing, body) makes the lattice
        # search inexact, so reopening states may even end a little below the uniform-cost plan
        assert greedy.cost <= optimal.cost * (1 + 1e-6)
        assert greedy.epsilon == pytest.approx(1.0)
        check_plan(greedy, hm, robot, planner)
    # a weighted first plan alone: the bound is the weight, and it holds
    one = FootstepPlanner(robot, whole_map(budget_s=60.0))
    w0 = 2.5 * aw
    rough = one.plan(hm, start, goal, EuclideanHeuristic(goal), heuristic_weight=w0)
    assert rough.reached_goal and rough.epsilon == pytest.approx(2.5)
    assert optimal.cost <= rough.cost <= rough.epsilon * optimal.cost + 1e-9


def test_anytime_search_improves_within_the_budget(robot: RobotSpec) -> None:
    """Capped after its first round, the anytime search returns a plan no worse than weighted A*'s, with its
    bound; given room it reaches epsilon 1 with fewer expansions than the rounds would take from scratch."""
    hm = flat_map((2.0, 1.4))  # room for the body beside the tall box
    add_box(hm, 0.9, 0.0, 0.96, 0.65, 0.3)
    start = Stance.initial(0.2, 0.5, 0.0, robot.stance_width_m, hm)
    goal = (1.7, 0.5)
    planner = FootstepPlanner(robot, whole_map(budget_s=60.0))
    aw = planner.admissible_weight
    h = EuclideanHeuristic(goal)
    rounds = [planner.plan(hm, start, goal, h, heuristic_weight=w * aw) for w in (3.0, 2.5, 2.0, 1.5, 1.0)]
    ara = planner.plan(hm, start, goal, h, heuristic_weight=aw, anytime_weight=3.0 * aw)
    assert ara.reached_goal and ara.epsilon == pytest.approx(1.0)
    assert ara.cost == pytest.approx(rounds[-1].cost, rel=1e-6)
    assert ara.expansions < sum(r.expansions for r in rounds)
    first = planner.plan(hm, start, goal, h, heuristic_weight=aw, anytime_weight=3.0 * aw,
                         budget=SearchBudget.of_expansions(rounds[0].expansions + 5))
    assert first.reached_goal and first.epsilon is not None and first.epsilon <= 3.0 + 1e-9
    assert first.cost <= rounds[0].cost + 1e-9


def test_terrain_world_bar_stairs(robot: RobotSpec, terrain_truth: HeightMap, terrain_world: object) -> None:
    from bipedsim.world import World

    assert isinstance(terrain_world, World)
    planner = FootstepPlanner(robot, whole_map(budget_s=20.0))
    start = Stance.initial(*terrain_world.start.position_xy, terrain_world.start.yaw_rad, robot.stance_width_m,
                           terrain_truth)
    goal = terrain_world.goal.position_xy
    plan = planner.plan(terrain_truth, start, goal, EuclideanHeuristic(goal))
    assert plan.reached_goal
    check_plan(plan, terrain_truth, robot, planner)
    xs = np.array([f.x_m for f in plan.footholds])
    zs = np.array([f.z_m for f in plan.footholds])
    # the bar (x 3.47..3.53, 0.08 high) is stepped over: no sole on it, feet on both sides
    assert not np.any((np.abs(xs - 3.5) < 0.13) & (zs > 0.01))
    assert np.any(xs < 3.4) and np.any(xs > 3.6)
    # stairs up and down: every tread height appears, and the top landing
    for tread in (0.08, 0.16, 0.24, 0.32):
        assert np.any(np.abs(zs - tread) < 0.01), f"no foothold on the tread at {tread} m"


def test_steps_onto_platform(robot: RobotSpec, terrain_truth: HeightMap) -> None:
    planner = FootstepPlanner(robot, whole_map(budget_s=10.0))
    start = Stance.initial(12.0, 2.0, 0.0, robot.stance_width_m, terrain_truth)
    plan = planner.plan(terrain_truth, start, (13.5, 2.0), EuclideanHeuristic((13.5, 2.0)), )
    assert plan.reached_goal
    check_plan(plan, terrain_truth, robot, planner)
    assert plan.footholds[-1].z_m == pytest.approx(0.1, abs=0.01)
    assert plan.footholds[-2].z_m == pytest.approx(0.1, abs=0.01)


def test_budget_honoured(robot: RobotSpec, terrain_truth: HeightMap) -> None:
    planner = FootstepPlanner(robot, whole_map(budget_s=0.1))
    start = Stance.initial(1.0, 2.0, 0.0, robot.stance_width_m, terrain_truth)
    goal = (15.8, 2.0)
    planner.plan(terrain_truth, start, goal, EuclideanHeuristic(goal), budget=SearchBudget.of_seconds(0.05),
                 heuristic_weight=0.5)  # warm-up
    t0 = time.perf_counter()
    plan = planner.plan(terrain_truth, start, goal, EuclideanHeuristic(goal), heuristic_weight=0.5)
    wall = time.perf_counter() - t0
    assert wall <= 0.15, wall
    assert plan.status is PlanStatus.PARTIAL and plan.steps >= 1
    assert plan.expansions > 1000
    check_plan(plan, terrain_truth, robot, planner)


def test_seed_is_reused_and_window_cached(robot: RobotSpec, terrain_truth: HeightMap) -> None:
    planner = FootstepPlanner(robot, whole_map(budget_s=5.0, window_m=4.0))
    start = Stance.initial(1.0, 2.0, 0.0, robot.stance_width_m, terrain_truth)
    goal = (2.6, 2.2)
    first = planner.plan(terrain_truth, start, goal, EuclideanHeuristic(goal))
    assert first.reached_goal and first.steps >= 3
    model = planner.model
    seed = first.remainder(1)
    second = planner.plan(terrain_truth, seed.start, goal, EuclideanHeuristic(goal), seed=seed)  # type: ignore[arg-type]
    assert planner.model is model            # same map version and (snapped) window: grids reused
    assert second.reached_goal
    assert second.seeded_steps == first.steps - 1
    assert second.cost <= first.cost - robot.footsteps[0].cost * 0.5
    # a seed that no longer fits (an obstacle appeared on its footholds) is cut where it breaks
    hm = terrain_truth.copy()
    assert len(seed.footholds) >= 4
    f = seed.footholds[3]
    add_box(hm, f.x_m - 0.04, f.y_m - 0.04, f.x_m + 0.04, f.y_m + 0.04, 1.0)
    third = planner.plan(hm, seed.start, goal, EuclideanHeuristic(goal), seed=seed)  # type: ignore[arg-type]
    assert 1 <= third.seeded_steps <= 3
    check_plan(third, hm, robot, planner)
    # everything stays in the window
    box = planner.window_box(hm, seed.start)  # type: ignore[arg-type]
    for g in third.footholds:
        assert box[0] * 0.02 <= g.x_m <= box[2] * 0.02 and box[1] * 0.02 <= g.y_m <= box[3] * 0.02


def test_start_invalid_and_no_plan(robot: RobotSpec) -> None:
    hm = flat_map((1.0, 1.0))
    planner = FootstepPlanner(robot, whole_map(budget_s=1.0, check_start_feasible=True))
    outside = Stance.initial(5.0, 5.0, 0.0, robot.stance_width_m)
    assert planner.plan(hm, outside, (0.5, 0.5), EuclideanHeuristic((0.5, 0.5))).status is PlanStatus.START_INVALID
    hm.state[:, :] = UNKNOWN
    hm.version += 1
    boxed = Stance.initial(0.5, 0.5, 0.0, robot.stance_width_m, hm)
    plan = planner.plan(hm, boxed, (0.9, 0.5), EuclideanHeuristic((0.9, 0.5)))
    assert plan.status is PlanStatus.START_INVALID    # standing on unknown terrain
    hm.state[10:40, 10:40] = SURFACE                  # an island 0.6 m square; the goal lies off it
    hm.version += 1
    plan = planner.plan(hm, boxed, (1.4, 0.5), EuclideanHeuristic((1.4, 0.5)))
    assert not plan.reached_goal and plan.exhausted
    for f in plan.footholds:
        assert foothold_is_feasible(hm, f, robot)


def test_foothold_rules(robot: RobotSpec) -> None:
    hm = flat_map((1.0, 1.0))
    cfg = TerrainConfig()
    on_flat = Foothold(0.51, 0.51, 0.0, 0.0, "left")
    assert foothold_is_feasible(hm, on_flat, robot, cfg)
    add_box(hm, 0.5, 0.0, 1.0, 1.0, 0.1)            # an edge under the sole: overhang -> infeasible
    assert not foothold_is_feasible(hm, on_flat, robot, cfg)
    assert foothold_is_feasible(hm, Foothold(0.65, 0.51, 0.1, 0.0, "left"), robot, cfg)
    hm.state[25, 32] = UNKNOWN                      # one unknown cell under the sole
    assert not foothold_is_feasible(hm, Foothold(0.65, 0.51, 0.1, 0.0, "left"), robot, cfg)
    low = Foothold(0.31, 0.51, 0.0, 0.0, "left")
    high = Foothold(0.71, 0.71, 0.1, 0.0, "left")
    assert swing_is_clear(hm, low, high, robot, cfg)
    add_box(hm, 0.4, 0.0, 0.45, 1.0, 0.3)           # a wall between them
    assert not swing_is_clear(hm, low, high, robot, cfg)


@pytest.mark.parametrize("yaw_deg", [-45, -15, 0, 30, 60])
def test_partial_plans_never_end_in_a_dead_end(robot: RobotSpec, yaw_deg: int) -> None:
    """Facing a wall it cannot pass, the best partial plan still ends where some step is feasible."""
    hm = flat_map((3.0, 2.0))
    add_box(hm, 1.5, 0.0, 1.6, 2.0, 1.0)  # a wall across the whole floor; the goal lies behind it
    goal, back = (2.5, 1.0), (0.2, 1.0)
    start = Stance.initial(0.6, 1.0, math.radians(yaw_deg), robot.stance_width_m, hm)
    for budget in (50, 200, 1000, 5000):
        plan = FootstepPlanner(robot, whole_map()).plan(hm, start, goal, EuclideanHeuristic(goal),
                                                   budget=SearchBudget.of_expansions(budget))
        assert plan.status is PlanStatus.PARTIAL and plan.footholds
        end = start
        for f in plan.footholds:
            end = end.after(f)
        onward = FootstepPlanner(robot, whole_map()).plan(hm, end, back, EuclideanHeuristic(back),
                                                            budget=SearchBudget.of_expansions(200))
        assert onward.status is not PlanStatus.NO_PLAN, f"budget {budget}: the plan ends in a dead end"


def test_swing_over_a_low_face_seen_from_the_side(robot: RobotSpec) -> None:
    """With ``low_side_fraction`` a SIDE cell seen no higher than that is no wall for the swing; a tall one is."""
    left = Foothold(0.3, 0.5, 0.0, 0.0, "left")
    ahead = Foothold(0.7, 0.5, 0.0, 0.0, "left")
    for face_m, clear in ((0.08, True), (0.5, False)):
        hm = flat_map((1.0, 1.0))
        add_box(hm, 0.48, 0.0, 0.52, 1.0, face_m)
        hm.state[:, 24:26] = SIDE
        low = TerrainConfig(unknown_swing_fraction=0.8, low_side_fraction=1.0)
        assert swing_is_clear(hm, left, ahead, robot, low) == clear, face_m
        assert swing_is_clear(hm, left, ahead, robot, TerrainConfig()) == clear, face_m  # a run's settings
        assert not swing_is_clear(hm, left, ahead, robot, TerrainConfig.strict_swing())  # SIDE is a wall
        assert not swing_is_clear(hm, left, ahead, robot)  # the strict settings by default


def test_heap_pops_in_key_order_and_grows() -> None:
    from bipedsim.planning.kernels.heap import heap_new, heap_pop, heap_push, heap_reserve

    rng = np.random.default_rng(3)
    keys_in = rng.integers(0, 50, 300).astype(np.float64)  # many ties
    keys, items = heap_new(4)
    size = 0
    for n, k in enumerate(keys_in):
        keys, items = heap_reserve(keys, items, size, 1)
        size = heap_push(keys, items, size, float(k), n)
    assert keys.shape[0] >= 300
    out = []
    while size > 0:
        top_key = float(keys[0])
        item, size = heap_pop(keys, items, size)
        assert keys_in[item] == top_key
        out.append(item)
    assert sorted(out) == list(range(300))
    assert np.all(np.diff(keys_in[out]) >= 0)


def test_configs_refuse_bad_values_with_options_errors() -> None:
    from bipedsim.errors import OptionsError

    for kwargs in ({"heuristic_weight": 0.9}, {"far_heuristic_weight": 0.5}, {"budget_s": 0.0},
                   {"budget_expansions": 0}, {"window_m": -1.0}, {"heuristic": "dijkstra"}, {"check_every": 0},
                   {"local_goal_tolerance_m": 0.0}, {"min_local_goal_distance_m": -0.1}):
        with pytest.raises(OptionsError):
            FootstepConfig(**kwargs)  # type: ignore[arg-type]
    for kwargs in ({"yaw_bins": 0}, {"min_support_fraction": 1.5}, {"unknown_swing_fraction": -1.0}):
        with pytest.raises(OptionsError):
            TerrainConfig(**kwargs)  # type: ignore[arg-type]
    for seconds, expansions in ((None, None), (1.0, 10), (0.0, None), (None, 0)):
        with pytest.raises(OptionsError):
            SearchBudget(seconds, expansions)
    assert FootstepConfig().budget == SearchBudget.of_seconds(1.0)
    assert FootstepConfig(budget_expansions=300).budget == SearchBudget.of_expansions(300)
    assert SearchBudget.of_expansions(300).scaled(4.0) == SearchBudget.of_expansions(1200)
    assert SearchBudget.of_seconds(0.5).scaled(4.0) == SearchBudget.of_seconds(2.0)


def test_run_options_hold_the_footstep_config(tmp_path: object) -> None:
    from pathlib import Path

    from bipedsim.execution.options import RunOptions, load_options

    assert isinstance(RunOptions().footsteps, FootstepConfig)
    o = RunOptions().with_overrides({"footsteps.terrain.low_side_fraction": None, "footsteps.budget_expansions": 50})
    assert o.footsteps.terrain.low_side_fraction is None and o.deterministic
    assert o.footsteps.terrain.unknown_swing_fraction == TerrainConfig().unknown_swing_fraction
    path = Path(str(tmp_path)) / "options.yaml"
    path.write_text("footsteps:\n  window_m: 5.0\n  terrain:\n    yaw_bins: 8\n")
    loaded = load_options(path)
    assert loaded.footsteps.window_m == 5.0 and loaded.footsteps.terrain == TerrainConfig(yaw_bins=8)


def test_the_run_terrain_settings_are_the_robot_derived_heights(robot: RobotSpec) -> None:
    t = TerrainConfig()
    assert t.unknown_swing_height_for(robot) == 0.8 * robot.step_over_height_m
    assert t.low_side_height_for(robot) == robot.step_over_height_m
    strict = TerrainConfig.strict_swing()
    assert math.isinf(strict.unknown_swing_height_for(robot)) and strict.low_side_height_for(robot) is None


def test_an_expansion_budget_never_reads_the_clock(robot: RobotSpec, terrain_truth: HeightMap) -> None:
    """With an expansion budget the config's wall-clock budget (here far too small) caps nothing."""
    planner = FootstepPlanner(robot, whole_map(budget_s=1e-9))
    start = Stance.initial(1.0, 2.0, 0.0, robot.stance_width_m, terrain_truth)
    goal = (15.8, 2.0)
    timed = planner.plan(terrain_truth, start, goal, EuclideanHeuristic(goal), heuristic_weight=1.0)
    assert timed.expansions < 3000
    plans = [planner.plan(terrain_truth, start, goal, EuclideanHeuristic(goal), heuristic_weight=1.0,
                          budget=SearchBudget.of_expansions(3000)) for _ in range(2)]
    assert plans[0].expansions == plans[1].expansions == 3000
    assert plans[0].footholds == plans[1].footholds
    assert plans[0].start_estimate_m == pytest.approx(14.8)


def _walk(name: str, overrides: dict[str, object]) -> list[list[float | str]]:
    from bipedsim.execution.executive import Executive
    from bipedsim.execution.options import RunOptions
    from bipedsim.world import load_world

    ex = Executive(load_world(name), RunOptions().with_overrides(overrides))
    try:
        return ex.run().footholds
    finally:
        ex.close()


def test_a_deterministic_run_gives_the_same_footholds_on_a_loaded_machine() -> None:
    """Deterministic by construction: two busy processes on the cores change no foothold of the run."""
    import subprocess
    import sys

    overrides: dict[str, object] = {"seed": 1, "max_steps": 30, "footsteps.budget_expansions": 20000}
    quiet = _walk("trap", overrides)
    busy = [subprocess.Popen([sys.executable, "-c", "while True: pass"]) for _ in range(2)]
    try:
        loaded = _walk("trap", overrides)
    finally:
        for proc in busy:
            proc.kill()
            proc.wait()
    assert len(quiet) == 30
    assert loaded == quiet
